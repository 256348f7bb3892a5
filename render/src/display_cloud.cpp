#include "autoscan/render/display_cloud.h"

#include <cmath>
#include <string>

#include "autoscan/render/render_errors.h"

namespace autoscan::render {

const core::ParamTable<DisplayCloudParams>& DisplayCloudParamTable() {
  using P = DisplayCloudParams;
  using core::Range;
  static const auto table =
      core::ParamTable<P>()
          .Add("budget", &P::budget, "points", Range::AtLeast(1),
               "most points kept and drawn per frame",
               "ours: llvmpipe draws about 4 M points/s; 250k keep a frame near 60 ms")
          .Add("voxel", &P::voxel, "m", Range::Positive(),
               "starting voxel edge; grows by sqrt(2) whenever the budget is reached",
               "ours: the scan map's finest useful detail")
          .Add("size-px", &P::size_px, "px", Range::Positive(), "drawn point diameter", "ours");
  return table;
}

void DisplayCloudParams::Validate() const {
  try {
    DisplayCloudParamTable().Validate(*this, "display cloud ");
  } catch (const core::InputError& e) {
    throw RenderInputError(e.what());
  }
}

DisplayCloud::DisplayCloud(const DisplayCloudParams& params) : params_(params) {
  params_.Validate();
  voxel_ = params_.voxel;
  item_.size_px = params_.size_px;
}

// 21 bits per axis around the origin: unique within +-2^20 voxels, which at the finest 0.05 m
// edge is +-52 km; beyond that distinct far-away voxels may share a key (a drawing detail only).
std::uint64_t DisplayCloud::Key(const Eigen::Vector3f& p) const {
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) {
    const auto cell = static_cast<std::int64_t>(std::floor(p[k] / voxel_));
    key = (key << 21) | (static_cast<std::uint64_t>(cell + (1 << 20)) & 0x1FFFFFu);
  }
  return key;
}

void DisplayCloud::Add(const Eigen::Vector3f& p_W, const Eigen::Vector3f& rgb) {
  if (!p_W.allFinite()) return;
  if (occupied_.count(Key(p_W)) != 0) return;
  // Points either side of a voxel boundary at every scale (the origin) never merge, so a tiny
  // budget can stay full however coarse the grid: then the new point is dropped.
  for (int doublings = 0; size() >= params_.budget; ++doublings) {
    if (doublings == 64) return;
    Coarsen();
    if (occupied_.count(Key(p_W)) != 0) return;
  }
  occupied_.insert(Key(p_W));
  item_.positions.push_back(p_W);
  item_.colors.push_back(rgb);
}

void DisplayCloud::Coarsen() {
  // A factor of sqrt(2): a surface keeps about half its points per step, a volume about a third.
  voxel_ *= 1.41421356f;
  PointItem old = std::move(item_);
  item_ = PointItem{};
  item_.size_px = params_.size_px;
  occupied_.clear();
  for (std::size_t i = 0; i < old.positions.size(); ++i) {
    if (occupied_.insert(Key(old.positions[i])).second) {
      item_.positions.push_back(old.positions[i]);
      item_.colors.push_back(old.colors[i]);
    }
  }
}

void DisplayCloud::Clear() {
  item_.positions.clear();
  item_.colors.clear();
  occupied_.clear();
  voxel_ = params_.voxel;
}

}  // namespace autoscan::render
