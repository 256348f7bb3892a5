#pragma once
/// The points a frame draws from a growing map: voxel-downsampled under a fixed budget, so that
/// frames cost the same however long a trial runs (software GL draws about 4 M points/s).

#include <cstddef>
#include <cstdint>
#include <unordered_set>

#include "autoscan/core/params.h"
#include "autoscan/render/scene.h"

namespace autoscan::render {

/// The display cloud's params. Key, unit, range, meaning and source of each:
/// DisplayCloudParamTable().
struct DisplayCloudParams {
  std::size_t budget = 250000;
  float voxel = 0.05f;
  float size_px = 2.0f;

  /// Throws RenderInputError naming the key, the value and the rule.
  void Validate() const;
};
const core::ParamTable<DisplayCloudParams>& DisplayCloudParamTable();

/// Keeps the first point of every voxel. When a new voxel would exceed the budget the voxel
/// edge grows by sqrt(2) and the kept points are thinned again to one per coarser voxel (in the
/// order they came), so the result depends only on the points and their order.
class DisplayCloud {
 public:
  /// Throws RenderInputError for a zero budget or a voxel edge that is not positive and finite.
  explicit DisplayCloud(const DisplayCloudParams& params = {});

  /// Adds a point with its colour unless its voxel already holds one. Non-finite points are
  /// ignored.
  void Add(const Eigen::Vector3f& p_W, const Eigen::Vector3f& rgb);
  void Clear();

  std::size_t size() const { return item_.positions.size(); }
  float voxel() const { return voxel_; }
  /// The kept points, ready to draw.
  const PointItem& item() const { return item_; }

 private:
  std::uint64_t Key(const Eigen::Vector3f& p) const;
  void Coarsen();

  DisplayCloudParams params_;
  float voxel_;
  PointItem item_;
  std::unordered_set<std::uint64_t> occupied_;
};

}  // namespace autoscan::render
