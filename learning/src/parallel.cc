#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace agpush::learning::internal {

int ResolveJobs(int jobs, int tasks) {
  int resolved = jobs;
  if (resolved == 0) resolved = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(resolved, tasks));
}

void ParallelFor(int n, int jobs, const std::function<void(int)>& task) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(std::max(n, 0)));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&]() {
    for (int i = next++; i < n && !failed; i = next++) {
      try {
        task(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  if (jobs <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    threads.reserve(jobs);
    std::exception_ptr spawn_error;
    try {
      for (int t = 0; t < jobs; ++t) threads.emplace_back(worker);
    } catch (...) {
      // Joinable threads must not be destroyed: stop and join them first.
      spawn_error = std::current_exception();
      failed = true;
    }
    for (std::thread& thread : threads) thread.join();
    if (spawn_error) std::rethrow_exception(spawn_error);
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace agpush::learning::internal
