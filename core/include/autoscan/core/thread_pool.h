#pragma once
/// The one thread pool of autoscan: a fixed set of workers that run one parallel loop at a time
/// (the LiDAR's ray batches, the planner's map-wide passes and per-item stages, the trial's
/// accuracy metric), and the fork-join loops built on it. Results written per item never depend
/// on which thread ran it, so everything built on these loops is the same whatever the thread
/// count.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace autoscan::core {

class ThreadPool {
 public:
  /// `threads` in all, the calling thread included (1: no extra threads; <= 0: every core).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls task(t, thread) for every t in [0, tasks) across the threads and waits for all of
  /// them; `thread` in [0, size()) says which thread runs it (for per-thread scratch state). The
  /// first exception a task throws is rethrown here once every thread has stopped (no new tasks
  /// start after it). Calls from several threads take turns; a task must not call Run itself.
  void Run(int tasks, const std::function<void(int task, int thread)>& task);

 private:
  void Work(int thread);
  void Drain(const std::function<void(int, int)>& task, int tasks, int thread);

  std::vector<std::thread> workers_;
  std::mutex run_mutex_;  // one loop at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int tasks_ = 0;
  std::atomic<int> next_{0};
  // Workers yet to finish the current loop: Run returns only once every worker has taken part
  // in it, so no worker is still in one loop when the next begins.
  std::size_t pending_ = 0;
  unsigned generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

/// The number of threads `threads` means: itself when > 0, else every core of the machine.
int ResolveThreads(int threads);

/// Runs body(k) once for every k in [0, n) on the pool (inline when `pool` is null).
template <class Body>
void ParallelFor(ThreadPool* pool, int n, const Body& body) {
  if (pool == nullptr || pool->size() == 1 || n <= 1) {
    for (int k = 0; k < n; ++k) body(k);
    return;
  }
  pool->Run(n, [&](int k, int) { body(k); });
}

/// Runs body(begin, end) over [0, n) in contiguous blocks of `block` items, the blocks shared out
/// as ParallelFor shares its items.
template <class Body>
void ParallelForBlocks(ThreadPool* pool, std::size_t n, std::size_t block, const Body& body) {
  const int blocks = static_cast<int>((n + block - 1) / block);
  ParallelFor(pool, blocks, [&](int b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    body(begin, std::min(n, begin + block));
  });
}

/// The k in [0, n) for which keep(k) holds, in increasing order, tested in blocks of `block`:
/// the same list whatever the thread count. keep is called once for each k, so it may also fill
/// a per-item output.
template <class Keep>
std::vector<std::size_t> ParallelFilter(ThreadPool* pool, std::size_t n, std::size_t block,
                                        const Keep& keep) {
  // Per block, each k written and counted only when kept (no branch to mispredict where the
  // answers mix), into storage left uninitialised.
  struct Kept {
    std::unique_ptr<std::size_t[]> k;
    std::size_t count = 0;
  };
  std::vector<Kept> kept((n + block - 1) / block);
  ParallelForBlocks(pool, n, block, [&](std::size_t begin, std::size_t end) {
    Kept& mine = kept[begin / block];
    mine.k = std::make_unique_for_overwrite<std::size_t[]>(end - begin);
    for (std::size_t k = begin; k < end; ++k) {
      mine.k[mine.count] = k;
      mine.count += keep(k) ? 1 : 0;
    }
  });
  std::size_t total = 0;
  for (const Kept& part : kept) total += part.count;
  std::vector<std::size_t> out;
  out.reserve(total);
  for (const Kept& part : kept) out.insert(out.end(), part.k.get(), part.k.get() + part.count);
  return out;
}

}  // namespace autoscan::core
