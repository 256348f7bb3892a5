#include "map_worker.h"

#include <chrono>
#include <utility>

namespace autoscan::trial {

MapWorker::MapWorker() : thread_([this] { Run(); }) {}

MapWorker::~MapWorker() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  queued_.notify_one();
  thread_.join();
}

void MapWorker::Push(std::function<void()> job) {
  {
    const std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  queued_.notify_one();
}

double MapWorker::Drain() {
  std::unique_lock lock(mutex_);
  drained_.wait(lock, [this] { return jobs_.empty() && !busy_; });
  const double seconds = seconds_;
  seconds_ = 0.0;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return seconds;
}

void MapWorker::Run() {
  std::unique_lock lock(mutex_);
  while (true) {
    queued_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stopped with nothing left to run
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    busy_ = false;
    seconds_ += took;
    if (error && !error_) error_ = error;
    if (jobs_.empty()) drained_.notify_all();
  }
}

}  // namespace autoscan::trial
