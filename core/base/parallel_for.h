// A loop over independent tasks spread over a few threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace gdch {

/// The number of threads to use when `requested` are asked for: itself when positive, else one
/// per core (at least one).
inline int ThreadCount(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Calls task(index, worker) once for every index in [0, count), on `threads` threads (0: one
/// per core; never more than count), worker in [0, threads) naming the thread so a task can
/// use that thread's own buffers. Threads take the next index as they finish. The first
/// exception a task throws is rethrown on the calling thread once every thread has stopped
/// (the remaining indices are skipped). When `stop` is given and returns true before an
/// index is taken, the remaining indices are skipped too (an interrupted job); it is called
/// from every thread.
template <typename Task>
void ParallelFor(size_t count, int threads, const Task& task,
                 const std::function<bool()>& stop = {}) {
  if (count == 0) return;
  threads = static_cast<int>(std::min<size_t>(size_t(ThreadCount(threads)), count));
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int worker) {
    while (!failed && !(stop && stop())) {
      const size_t k = next++;
      if (k >= count) break;
      try {
        task(k, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work, t);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the running ones take the remaining indices
    }
  }
  work(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace gdch
