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

// Reserving room rehashes what is stored: every key is still found, with its value, and the keys
// added after it are found too.
TEST(VoxelIndex, ReserveKeepsTheStoredKeys) {
  VoxelIndex index;
  bool added = false;
  const auto key = [](std::uint32_t i) {
    return VoxelKey({0.3f * static_cast<float>(i % 97) + 0.15f,
                     0.3f * static_cast<float>(i / 97) + 0.15f, 1.0f},
                    0.3f);
  };
  for (std::uint32_t i = 0; i < 500; ++i) index.FindOrAdd(key(i), i, added);
  index.Reserve(3000);
  const std::size_t reserved = index.capacity();
  EXPECT_GE(reserved, 6000u);
  for (std::uint32_t i = 500; i < 3000; ++i) index.FindOrAdd(key(i), i, added);
  EXPECT_EQ(index.capacity(), reserved);  // no growth on the way
  EXPECT_EQ(index.size(), 3000u);
  for (std::uint32_t i = 0; i < 3000; ++i) {
    const std::uint32_t* v = index.Find(key(i));
    ASSERT_NE(v, nullptr) << i;
    EXPECT_EQ(*v, i);
  }
  EXPECT_EQ(index.Find(key(3000)), nullptr);
  index.Reserve(10);  // less than it holds: nothing changes
  EXPECT_EQ(index.capacity(), reserved);
  EXPECT_EQ(index.size(), 3000u);
  EXPECT_NE(index.Find(key(2999)), nullptr);
}

}  // namespace
}  // namespace autoscan::core
