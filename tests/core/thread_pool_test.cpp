#include "autoscan/core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace autoscan::core {
namespace {

// Every third item and a few others: a pattern that no block boundary lines up with.
bool Kept(std::size_t k) { return k % 3 == 0 || k == 7 || k == 1000; }

TEST(ThreadPool, RunsEveryTaskOnceOnAThreadOfThePool) {
  for (const int threads : {1, 2, 3, 8}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    // Many loops in a row: no task of one loop may run in the next, none may be lost.
    for (int loop = 0; loop < 200; ++loop) {
      const int tasks = loop % 17;
      std::vector<std::atomic<int>> runs(static_cast<std::size_t>(tasks));
      std::atomic<bool> thread_in_range{true};
      pool.Run(tasks, [&](int task, int thread) {
        ++runs[static_cast<std::size_t>(task)];
        if (thread < 0 || thread >= threads) thread_in_range = false;
      });
      for (int t = 0; t < tasks; ++t) {
        ASSERT_EQ(runs[static_cast<std::size_t>(t)], 1) << threads << " threads, loop " << loop;
      }
      ASSERT_TRUE(thread_in_range);
    }
  }
}

TEST(ThreadPool, ZeroThreadsMeansEveryCore) {
  EXPECT_EQ(ThreadPool(0).size(), ResolveThreads(0));
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_EQ(ResolveThreads(3), 3);
}

TEST(ThreadPool, RethrowsTheFirstErrorAndStaysUsable) {
  ThreadPool pool(3);
  EXPECT_THROW(pool.Run(500,
                        [](int task, int) {
                          if (task == 100) throw std::runtime_error("task 100");
                        }),
               std::runtime_error);
  std::atomic<int> ran{0};
  pool.Run(50, [&](int, int) { ++ran; });
  EXPECT_EQ(ran, 50);
}

TEST(ParallelFilter, KeepsWhatASerialLoopKeepsInOrderWhateverTheThreadsAndBlocks) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{2049}}) {
    std::vector<std::size_t> expected;
    for (std::size_t k = 0; k < n; ++k) {
      if (Kept(k)) expected.push_back(k);
    }
    for (const int threads : {1, 2, 3, 8}) {
      ThreadPool pool(threads);
      for (const std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
        EXPECT_EQ(ParallelFilter(&pool, n, block, Kept), expected)
            << n << " items, " << threads << " threads, blocks of " << block;
      }
    }
    EXPECT_EQ(ParallelFilter(nullptr, n, 7, Kept), expected) << "inline, " << n << " items";
  }
}

TEST(ParallelFilter, RethrowsWhatATestThrows) {
  const auto throws_at_100 = [](std::size_t k) {
    if (k == 100) throw std::runtime_error("item 100");
    return true;
  };
  ThreadPool pool(2);
  EXPECT_THROW(ParallelFilter(&pool, 500, 16, throws_at_100), std::runtime_error);
}

}  // namespace
}  // namespace autoscan::core
