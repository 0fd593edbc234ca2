// How a whole footprint is executed: threads and progress. Kept apart from PlanOptions, which says
// what is computed: nothing here changes a single number of the result.
#pragma once

#include <cstddef>
#include <functional>

namespace vcrf {

/// Called with the positions done so far and the total, always from the thread that called plan().
using PlanProgress = std::function<void(std::size_t done, std::size_t total)>;

struct PlanExecution {
  /// Worker threads (including the caller's); 0 means one per CPU this process may run on. The result is
  /// identical whatever the count: every position is planned on its own, into its own slot.
  int threads = 1;
  PlanProgress progress;  ///< may be empty
};

/// The worker count `threads` asks for: itself if positive, else the CPUs of this process's affinity
/// mask (what `taskset` or a cpuset allows), at least 1.
[[nodiscard]] int resolve_thread_count(int threads);

}  // namespace vcrf
