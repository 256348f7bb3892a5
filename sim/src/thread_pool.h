#pragma once
// A fixed set of worker threads that run one parallel loop at a time.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace autoscan::sim::detail {

class ThreadPool {
 public:
  /// `threads` workers in all, the calling thread included (1 = no extra threads).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls task(t, thread) for t in [0, tasks) across the threads and waits for all of them.
  /// `thread` in [0, size()) says which thread runs it (for per-thread scratch state).
  void Run(int tasks, const std::function<void(int task, int thread)>& task);

 private:
  void Work(int thread);
  void Drain(int thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int tasks_ = 0;
  int next_ = 0;
  int running_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
};

}  // namespace autoscan::sim::detail
