#include "autoscan/planner/visibility.h"

#include <cstdint>
#include <string>

#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"
#include "visibility_methods.h"

namespace autoscan::planner {

Visibility VisibleFrom(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint,
                       const VisibilityParams& params, const std::vector<bool>& ground_labels) {
  if (!viewpoint.allFinite()) throw PlannerInputError("visibility: the viewpoint is not finite");
  params.Validate();
  if (!ground_labels.empty() && ground_labels.size() != points.size()) {
    throw PlannerInputError("visibility: " + std::to_string(ground_labels.size()) +
                            " ground labels for " + std::to_string(points.size()) + " points");
  }
  Visibility out;
  out.visible.assign(points.size(), false);
  // One representative per voxel (the first point in it); ground and the rest apart, except for
  // GHPR, which knows no ground (one voxel set, as the paper's method has always been run here).
  const bool ghpr =
      params.method == VisibilityMethod::kGhpr || params.method == VisibilityMethod::kGhprExp;
  const float voxel = ghpr ? params.voxel : params.surface_voxel;
  detail::ThinnedCloud cloud;
  std::vector<std::uint32_t> representative(points.size(), UINT32_MAX);
  core::VoxelIndex voxels[2];  // open addressing: no allocation per voxel
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const bool ground = !ground_labels.empty() && ground_labels[i];
    const auto next = static_cast<std::uint32_t>(cloud.points.size());
    bool added = true;
    representative[i] = voxel > 0.0f ? voxels[ground && !ghpr].FindOrAdd(
                                           core::VoxelKey(points[i], voxel), next, added)
                                     : next;
    if (added) {
      cloud.points.push_back(points[i]);
      cloud.ground.push_back(ground);
    }
  }
  out.hull_input = cloud.points.size();
  if (cloud.points.empty()) return out;
  std::vector<bool> seen;
  switch (params.method) {
    case VisibilityMethod::kGhpr:
    case VisibilityMethod::kGhprExp:
      seen = detail::GhprVisible(cloud, viewpoint, params, out.degenerate);
      break;
    case VisibilityMethod::kDepth:
      seen = detail::DepthBufferVisible(cloud, viewpoint, params);
      break;
    case VisibilityMethod::kRays:
      seen = detail::RayTraversalVisible(cloud, viewpoint, params);
      break;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (representative[i] != UINT32_MAX) out.visible[i] = seen[representative[i]];
  }
  return out;
}

}  // namespace autoscan::planner
