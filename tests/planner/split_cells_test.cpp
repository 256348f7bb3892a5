// The ground split's cells: map voxels grouped by where they were first seen.

#include "autoscan/planner/split_cells.h"

#include <gtest/gtest.h>

#include <vector>

namespace autoscan::planner {
namespace {

TEST(SplitCells, GroupsVoxelsByTheCellTheyWereFirstSeenIn) {
  SplitCells cells(0.2f);
  std::vector<Eigen::Vector3f> positions = {
      {0.05f, 0.05f, 0.05f}, {0.15f, 0.05f, 0.05f}, {0.25f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f}};
  cells.Add(positions);
  ASSERT_EQ(cells.cell_of().size(), 4u);
  EXPECT_EQ(cells.cell_of()[0], cells.cell_of()[1]);
  EXPECT_EQ(cells.cell_of()[0], cells.cell_of()[3]);
  EXPECT_NE(cells.cell_of()[0], cells.cell_of()[2]);
  // Each cell's representative is its first voxel.
  EXPECT_EQ(cells.representatives(), (std::vector<std::uint32_t>{0, 2}));
  // A voxel that moves into another cell keeps its own; a new one joins the cell it is in now.
  positions[1] = {0.35f, 0.05f, 0.05f};
  positions.emplace_back(0.35f, 0.05f, 0.05f);
  cells.Add(positions);
  ASSERT_EQ(cells.cell_of().size(), 5u);
  EXPECT_EQ(cells.cell_of()[1], cells.cell_of()[0]);
  EXPECT_EQ(cells.cell_of()[4], cells.cell_of()[2]);
  EXPECT_EQ(cells.representatives().size(), 2u);
}

TEST(SplitCells, AddingInStepsGivesTheSameCellsAsAtOnce) {
  std::vector<Eigen::Vector3f> positions;
  for (int i = 0; i < 200; ++i) {
    positions.emplace_back(0.037f * i, 0.011f * (i % 17), 0.003f * (i % 5));
  }
  SplitCells once(0.2f), steps(0.2f);
  once.Add(positions);
  for (std::size_t n = 0; n <= positions.size(); n += 30) {
    steps.Add(std::vector<Eigen::Vector3f>(positions.begin(), positions.begin() + n));
  }
  steps.Add(positions);
  EXPECT_EQ(once.cell_of(), steps.cell_of());
  EXPECT_EQ(once.representatives(), steps.representatives());
  EXPECT_LT(once.representatives().size(), positions.size());
}

TEST(SplitCells, ASizeOfZeroMakesEveryVoxelItsOwnCell) {
  SplitCells cells(0.0f);
  const std::vector<Eigen::Vector3f> positions(3, Eigen::Vector3f::Zero());
  cells.Add(positions);
  EXPECT_EQ(cells.cell_of(), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(cells.representatives(), (std::vector<std::uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace autoscan::planner
