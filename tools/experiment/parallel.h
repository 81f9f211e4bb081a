// Work spread over threads, for sweeps and calibrations.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vfsim {

// Calls work(i) for i in [0, n) on `jobs` threads; stops handing out work once
// `stop` (may be null) is set. If a call throws, no further work is handed
// out, the calls running finish, and the first exception is rethrown here
// after every thread has joined (never std::terminate from a worker).
template <typename Work>
void ParallelFor(std::size_t n, int jobs, const std::atomic<bool>* stop, Work work) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex mutex;
  const auto worker = [&] {
    for (std::size_t i; !failed.load() && (i = next++) < n;) {
      if (stop && stop->load()) break;
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first) first = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace vfsim
