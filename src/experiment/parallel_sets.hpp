#pragma once
// A campaign's sets on `jobs` threads: each set on one thread, so that its results do not
// depend on the number of jobs; the first failure, named by its set, stops the handing out.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace freefloat {

inline void runSetsInParallel(int total, int jobs, const std::function<void(int)>& run_set,
                              const std::function<std::string(int)>& set_name,
                              const std::function<void(int, int)>& progress) {
  std::atomic<int> next{0};
  std::mutex mutex;
  int done = 0;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (int i = next++; i < total; i = next++) {
      try {
        run_set(i);
      } catch (const std::exception& e) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::make_exception_ptr(std::runtime_error(set_name(i) + ": " + e.what()));
        next = total;  // stop handing out sets
      }
      const std::lock_guard lock(mutex);
      ++done;
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < std::max(1, jobs); ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace freefloat
