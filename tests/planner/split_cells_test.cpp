// The ground split's cells: map voxels grouped by where they were first seen.

#include "autoscan/planner/split_cells.h"

#include <gtest/gtest.h>

#include <vector>

namespace autoscan::planner {
namespace {

// The cells of voxels 0 .. n-1 and the representative of each cell.
std::vector<std::uint32_t> CellsOf(const SplitCells& cells) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < cells.voxels(); ++i) out.push_back(cells.CellOf(i));
  return out;
}
std::vector<std::uint32_t> RepresentativesOf(const SplitCells& cells) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k < cells.cells(); ++k) out.push_back(cells.Representative(k));
  return out;
}

TEST(SplitCells, GroupsVoxelsByTheCellTheyWereFirstSeenIn) {
  SplitCells cells(0.2f);
  std::vector<Eigen::Vector3f> positions = {
      {0.05f, 0.05f, 0.05f}, {0.15f, 0.05f, 0.05f}, {0.25f, 0.05f, 0.05f}, {0.15f, 0.15f, 0.15f}};
  cells.Add(positions);
  ASSERT_EQ(cells.voxels(), 4u);
  EXPECT_EQ(CellsOf(cells), (std::vector<std::uint32_t>{0, 0, 1, 0}));
  // Each cell's representative is its first voxel.
  EXPECT_EQ(RepresentativesOf(cells), (std::vector<std::uint32_t>{0, 2}));
  // A voxel that moves into another cell keeps its own; a new one joins the cell it is in now.
  positions[1] = {0.35f, 0.05f, 0.05f};
  positions.emplace_back(0.35f, 0.05f, 0.05f);
  cells.Add(positions);
  EXPECT_EQ(CellsOf(cells), (std::vector<std::uint32_t>{0, 0, 1, 0, 1}));
  EXPECT_EQ(cells.cells(), 2u);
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
  EXPECT_EQ(CellsOf(once), CellsOf(steps));
  EXPECT_EQ(RepresentativesOf(once), RepresentativesOf(steps));
  EXPECT_LT(once.cells(), positions.size());
  EXPECT_GT(once.cells(), positions.size() / 10);
}

TEST(SplitCells, ASizeOfZeroMakesEveryVoxelItsOwnCell) {
  SplitCells cells(0.0f);
  const std::vector<Eigen::Vector3f> positions(3, Eigen::Vector3f::Zero());
  cells.Add(positions);
  EXPECT_EQ(CellsOf(cells), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(RepresentativesOf(cells), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(cells.VoxelsOf({0, 2}), (std::vector<std::size_t>{0, 2}));
}

TEST(SplitCells, TheVoxelsOfSomeCellsComeInMapOrder) {
  SplitCells cells(0.2f);
  // Cells 0, 1, 0, 2, 1 by voxel.
  cells.Add({{0.05f, 0.05f, 0.05f},
             {0.25f, 0.05f, 0.05f},
             {0.15f, 0.05f, 0.05f},
             {0.45f, 0.05f, 0.05f},
             {0.35f, 0.05f, 0.05f}});
  EXPECT_EQ(cells.VoxelsOf({0, 1}), (std::vector<std::size_t>{0, 1, 2, 4}));
  EXPECT_EQ(cells.VoxelsOf({2}), (std::vector<std::size_t>{3}));
  EXPECT_TRUE(cells.VoxelsOf({}).empty());
}

}  // namespace
}  // namespace autoscan::planner
