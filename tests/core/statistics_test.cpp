// The spread of a series: median (the upper middle value), p95, maximum and mean.

#include "autoscan/core/statistics.h"

#include <gtest/gtest.h>

namespace autoscan::core {
namespace {

TEST(Spread, OfASeriesInAnyOrder) {
  std::vector<double> v;
  for (int k = 20; k >= 1; --k) v.push_back(k);  // 1..20, reversed
  const Spread s = SpreadOf(v);
  EXPECT_EQ(s.median, 11.0);
  EXPECT_EQ(s.p95, 19.0);  // the 19th smallest of 20
  EXPECT_EQ(s.max, 20.0);
  EXPECT_DOUBLE_EQ(s.mean, 10.5);
  const Spread none = SpreadOf({});
  EXPECT_EQ(none.mean, 0.0);
  EXPECT_EQ(none.max, 0.0);
}

}  // namespace
}  // namespace autoscan::core
