#pragma once
/// \file parallel.hpp
/// A tiny std::thread helper: runs body(begin, end, thread_id) over chunks of [0, count) taken
/// from a shared counter, so uneven work spreads over the threads. An exception thrown by the
/// body on any thread is rethrown on the caller's after every thread has joined. Targets that
/// use it link Threads::Threads.
///
/// \code
///   core::parallelFor(n, threads, 256, [&](std::size_t begin, std::size_t end, int thread_id) {
///     for (std::size_t i = begin; i < end; ++i) out[i] = work(i);
///   });
///   core::parallelForEach(pairs, threads, [&](int k) { result[k] = solvePair(k); });
/// \endcode
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace discern::core {

/// Number of threads for a request: 0 means std::thread::hardware_concurrency().
inline int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

template <class Body>
void parallelFor(std::size_t count, int threads, std::size_t chunk, Body body) {
  threads = std::max(1, std::min<int>(resolveThreads(threads), static_cast<int>((count + chunk - 1) / std::max<std::size_t>(chunk, 1))));
  if (threads <= 1) {
    if (count > 0) body(std::size_t{0}, count, 0);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&](int id) {
    try {
      for (;;) {
        const std::size_t begin = next.fetch_add(chunk);
        if (begin >= count) break;
        body(begin, std::min(count, begin + chunk), id);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

/// work(k) for every k in [0, count), one index at a time from the shared counter: for few,
/// long tasks (a T search per model pair, a feasibility check per model).
template <class Work>
void parallelForEach(int count, int threads, Work work) {
  parallelFor(static_cast<std::size_t>(std::max(count, 0)), threads, 1,
              [&](std::size_t begin, std::size_t end, int) {
                for (std::size_t k = begin; k < end; ++k) work(static_cast<int>(k));
              });
}

}  // namespace discern::core
