// Runs independent jobs 0..n-1 in chunks on worker threads, each worker with its own scratch.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "vcrf/error.h"
#include "vcrf/plan_execution.h"

namespace vcrf {

/// The message of a worker's failure to build its scratch space.
inline std::string scratch_failure(int worker, const char* cause) {
  return "worker thread " + std::to_string(worker) + " could not build its scratch space: " + cause;
}

/// Calls run(scratch, begin, end) over consecutive chunks of [0, n) on `threads` workers (the caller is
/// one of them), each holding the scratch make_scratch() gave it. Chunks are handed out in order from a
/// shared counter; which worker runs a chunk never matters to a result written to its own slot.
/// `progress` is called from the calling thread only. The first exception thrown by a job is rethrown
/// once every worker has stopped; one thrown by make_scratch() (out of memory for a worker's scratch)
/// is caught in its worker as well (an exception leaving a thread would end the process) and reaches the
/// caller with that context: an InputError stays an InputError, anything else becomes a
/// std::runtime_error naming the worker and the cause.
template <class MakeScratch, class Run>
void for_each_chunk(std::size_t n, int threads, const PlanProgress& progress, MakeScratch make_scratch, Run run) {
  // No more workers than jobs: each would build its scratch for nothing.
  threads = static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(n, 1)));
  // Small enough to balance 2-16 workers on a 760-position footprint, large enough that the shared
  // counter is touched rarely.
  const std::size_t chunk = std::clamp<std::size_t>(n / (16 * static_cast<std::size_t>(threads)), 1, 64);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto keep_first = [&](std::exception_ptr e) {
    const std::lock_guard lock(error_mutex);
    if (!error) error = std::move(e);
    failed = true;
  };
  const auto work = [&](int worker) {
    const bool report = worker == 0;
    decltype(make_scratch()) scratch;
    try {
      scratch = make_scratch();
    } catch (const InputError& e) {
      keep_first(std::make_exception_ptr(InputError(scratch_failure(worker, e.what()))));
      return;
    } catch (const std::exception& e) {
      keep_first(std::make_exception_ptr(std::runtime_error(scratch_failure(worker, e.what()))));
      return;
    } catch (...) {
      keep_first(std::make_exception_ptr(std::runtime_error(scratch_failure(worker, "unknown error"))));
      return;
    }
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t begin = next.fetch_add(chunk);
      if (begin >= n) break;
      const std::size_t end = std::min(n, begin + chunk);
      try {
        run(*scratch, begin, end);
      } catch (...) {
        keep_first(std::current_exception());
      }
      const std::size_t now = done.fetch_add(end - begin) + (end - begin);
      if (report && progress) progress(now, n);
    }
  };
  std::vector<std::jthread> workers;
  for (int k = 1; k < threads; ++k) workers.emplace_back(work, k);
  work(0);
  for (std::jthread& w : workers) w.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(n, n);
}

}  // namespace vcrf
