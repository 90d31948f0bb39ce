#include "agpush/base/parallel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <list>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace agpush::base {
namespace {

using Task = std::function<void(std::int64_t, int)>;

// One ParallelFor call. Indices are claimed from `next`; the pool mutex
// guards the participant counts and the first error.
struct Loop {
  std::int64_t n = 0;
  int max_workers = 1;
  const Task* task = nullptr;
  std::atomic<std::int64_t> next{0};
  std::atomic<bool> failed{false};
  int joined = 1;  // the caller holds slot 0
  int active = 1;
  std::int64_t error_index = -1;
  std::exception_ptr error;

  bool Open() const { return joined < max_workers && next.load() < n && !failed.load(); }
};

class Pool {
 public:
  static Pool& Shared() {
    // Never destroyed: worker threads may outlive static destruction order.
    static Pool* pool = new Pool;
    return *pool;
  }

  int Threads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(threads_.size());
  }

  void Run(std::int64_t n, int workers, const Task& task) {
    auto loop = std::make_shared<Loop>();
    loop->n = n;
    loop->max_workers = workers;
    loop->task = &task;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      Grow(workers - 1);
      loops_.push_back(loop);
    }
    work_.notify_all();
    Work(*loop, 0);
    std::unique_lock<std::mutex> lock(mutex_);
    loops_.remove(loop);
    --loop->active;
    done_.wait(lock, [&] { return loop->active == 0; });
    if (loop->error) std::rethrow_exception(loop->error);
  }

 private:
  // Caller holds mutex_.
  void Grow(int threads) {
    while (static_cast<int>(threads_.size()) < threads) threads_.emplace_back([this] { Serve(); });
  }

  void Serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      std::shared_ptr<Loop> loop;
      work_.wait(lock, [&] {
        for (const auto& l : loops_) {
          if (l->Open()) {
            loop = l;
            return true;
          }
        }
        return false;
      });
      const int slot = loop->joined++;
      ++loop->active;
      lock.unlock();
      Work(*loop, slot);
      lock.lock();
      if (--loop->active == 0) done_.notify_all();
    }
  }

  void Work(Loop& loop, int slot) {
    for (std::int64_t i = loop.next++; i < loop.n && !loop.failed; i = loop.next++) {
      try {
        (*loop.task)(i, slot);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!loop.error || i < loop.error_index) {
          loop.error = std::current_exception();
          loop.error_index = i;
        }
        loop.failed = true;
      }
    }
  }

  std::mutex mutex_;
  std::condition_variable work_;
  std::condition_variable done_;
  std::list<std::shared_ptr<Loop>> loops_;
  std::vector<std::thread> threads_;
};

}  // namespace

int ResolveJobs(int jobs, std::int64_t tasks) {
  std::int64_t resolved = jobs;
  if (resolved <= 0) resolved = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<std::int64_t>(1, std::min(resolved, tasks)));
}

void ParallelForWorkers(std::int64_t n, int jobs, const std::function<void(std::int64_t, int)>& task) {
  if (n <= 0) return;
  const int workers = ResolveJobs(jobs, n);
  if (workers == 1) {
    for (std::int64_t i = 0; i < n; ++i) task(i, 0);
    return;
  }
  Pool::Shared().Run(n, workers, task);
}

int WorkerPoolThreads() { return Pool::Shared().Threads(); }

void ParallelFor(std::int64_t n, int jobs, const std::function<void(std::int64_t)>& task) {
  ParallelForWorkers(n, jobs, [&](std::int64_t i, int) { task(i); });
}

}  // namespace agpush::base
