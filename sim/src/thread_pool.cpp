#include "thread_pool.h"

namespace autoscan::sim::detail {

ThreadPool::ThreadPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { Work(t); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::Drain(int thread) {
  std::unique_lock lock(mutex_);
  while (next_ < tasks_) {
    const int t = next_++;
    lock.unlock();
    (*task_)(t, thread);
    lock.lock();
  }
}

void ThreadPool::Work(int thread) {
  unsigned seen = 0;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++running_;
    }
    Drain(thread);
    {
      std::lock_guard lock(mutex_);
      --running_;
    }
    done_.notify_all();
  }
}

void ThreadPool::Run(int tasks, const std::function<void(int, int)>& task) {
  if (workers_.empty() || tasks <= 1) {
    for (int t = 0; t < tasks; ++t) task(t, 0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    tasks_ = tasks;
    next_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  Drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return next_ >= tasks_ && running_ == 0; });
  task_ = nullptr;
}

}  // namespace autoscan::sim::detail
