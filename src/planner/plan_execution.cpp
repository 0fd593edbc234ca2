#include "vcrf/plan_execution.h"

#include <algorithm>
#include <sched.h>
#include <thread>

namespace vcrf {

namespace {

/// The CPUs this process may run on (its affinity mask: `taskset -c 1` or a container's cpuset gives
/// fewer than the machine has); 0 if the system does not say.
int usable_cpu_count() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return 0;
  return CPU_COUNT(&set);
}

}  // namespace

int resolve_thread_count(int threads) {
  if (threads > 0) return threads;
  const int usable = usable_cpu_count();
  if (usable > 0) return usable;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace vcrf
