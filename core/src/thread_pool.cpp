#include "autoscan/core/thread_pool.h"

namespace autoscan::core {

int ResolveThreads(int threads) {
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ThreadPool::ThreadPool(int threads) {
  const int n = ResolveThreads(threads);
  for (int t = 1; t < n; ++t) workers_.emplace_back([this, t] { Work(t); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::Drain(const std::function<void(int, int)>& task, int tasks, int thread) {
  for (int t = next_++; t < tasks; t = next_++) {
    try {
      task(t, thread);
    } catch (...) {
      const std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_ = tasks;  // no new tasks
    }
  }
}

void ThreadPool::Work(int thread) {
  unsigned seen = 0;
  while (true) {
    const std::function<void(int, int)>* task = nullptr;
    int tasks = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      task = task_;
      tasks = tasks_;
    }
    Drain(*task, tasks, thread);
    bool last = false;
    {
      const std::lock_guard lock(mutex_);
      last = --pending_ == 0;
    }
    if (last) done_.notify_all();
  }
}

void ThreadPool::Run(int tasks, const std::function<void(int, int)>& task) {
  if (workers_.empty() || tasks <= 1) {
    for (int t = 0; t < tasks; ++t) task(t, 0);
    return;
  }
  const std::lock_guard turn(run_mutex_);
  {
    const std::lock_guard lock(mutex_);
    task_ = &task;
    tasks_ = tasks;
    next_ = 0;
    error_ = nullptr;
    pending_ = workers_.size();
    ++generation_;
  }
  wake_.notify_all();
  Drain(task, tasks, 0);
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    task_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace autoscan::core
