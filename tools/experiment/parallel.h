// Work spread over threads, for sweeps and calibrations.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace vfsim {

// Calls work(i) for i in [0, n) on `jobs` threads; stops handing out work once
// `stop` (may be null) is set.
template <typename Work>
void ParallelFor(std::size_t n, int jobs, const std::atomic<bool>* stop, Work work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < n;) {
      if (stop && stop->load()) break;
      work(i);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
}

}  // namespace vfsim
