#include "parallel.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace autoscan::planner::detail {
namespace {

// Every third item and a few others: a pattern that no block boundary lines up with.
bool Kept(std::size_t k) { return k % 3 == 0 || k == 7 || k == 1000; }

TEST(ParallelFilter, KeepsWhatASerialLoopKeepsInOrderWhateverTheThreadsAndBlocks) {
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{5}, std::size_t{2049}}) {
    std::vector<std::size_t> expected;
    for (std::size_t k = 0; k < n; ++k) {
      if (Kept(k)) expected.push_back(k);
    }
    for (const int threads : {1, 2, 3, 8}) {
      for (const std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
        EXPECT_EQ(ParallelFilter(threads, n, block, Kept), expected)
            << n << " items, " << threads << " threads, blocks of " << block;
      }
    }
  }
}

TEST(ParallelFilter, RethrowsWhatATestThrows) {
  const auto throws_at_100 = [](std::size_t k) {
    if (k == 100) throw std::runtime_error("item 100");
    return true;
  };
  EXPECT_THROW(ParallelFilter(2, 500, 16, throws_at_100), std::runtime_error);
}

}  // namespace
}  // namespace autoscan::planner::detail
