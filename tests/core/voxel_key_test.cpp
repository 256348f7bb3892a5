#include "autoscan/core/voxel_key.h"

#include <gtest/gtest.h>

namespace autoscan::core {
namespace {

// Find sees every stored key wherever probing put it (past the first growth too), and no other.
TEST(VoxelIndex, FindSeesStoredKeysOnlyAfterGrowth) {
  VoxelIndex index;
  EXPECT_EQ(index.Find(VoxelKey({0, 0, 0}, 0.5f)), nullptr);
  bool added = false;
  for (std::uint32_t i = 0; i < 3000; ++i) {
    index.FindOrAdd(VoxelKey({0.5f * static_cast<float>(i), -1.0f, 0}, 0.5f), i, added);
  }
  for (std::uint32_t i = 0; i < 3000; ++i) {
    const std::uint32_t* v =
        index.Find(VoxelKey({0.5f * static_cast<float>(i) + 0.2f, -0.9f, 0}, 0.5f));
    ASSERT_NE(v, nullptr) << i;
    EXPECT_EQ(*v, i);
  }
  EXPECT_EQ(index.Find(VoxelKey({0, 1.0f, 0}, 0.5f)), nullptr);
  EXPECT_EQ(index.Find(VoxelKey({-0.1f, -1.0f, 0}, 0.5f)), nullptr);
}

}  // namespace
}  // namespace autoscan::core
