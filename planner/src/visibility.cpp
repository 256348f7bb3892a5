#include "autoscan/planner/visibility.h"

#include <cstdint>
#include <string>

#include "autoscan/core/thread_pool.h"
#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"
#include "visibility_methods.h"

namespace autoscan::planner {

namespace {

// One representative per voxel (the first point in it); ground and the rest apart, except for
// GHPR, which knows no ground (one voxel set, as the paper's method has always been run here).
// `representative` maps each input point to its voxel's point (UINT32_MAX: not finite).
detail::ThinnedCloud Thin(const std::vector<Eigen::Vector3f>& points,
                          const VisibilityParams& params, const std::vector<bool>& ground_labels,
                          std::vector<std::uint32_t>& representative) {
  const bool ghpr =
      params.method == VisibilityMethod::kGhpr || params.method == VisibilityMethod::kGhprExp;
  const float voxel = ghpr ? params.voxel : params.surface_voxel;
  detail::ThinnedCloud cloud;
  representative.assign(points.size(), UINT32_MAX);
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
  // The depth buffer's splats lie on the points' surfaces, the same from every viewpoint.
  if (params.method == VisibilityMethod::kDepth) {
    cloud.normals = detail::SurfaceNormals(cloud, detail::SurfaceSize(params));
  }
  return cloud;
}

}  // namespace

std::vector<Visibility> VisibleFromEach(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<Eigen::Vector3f>& viewpoints,
                                        const VisibilityParams& params,
                                        const std::vector<bool>& ground_labels,
                                        core::ThreadPool* pool) {
  for (const Eigen::Vector3f& v : viewpoints) {
    if (!v.allFinite()) throw PlannerInputError("visibility: the viewpoint is not finite");
  }
  params.Validate();
  if (!ground_labels.empty() && ground_labels.size() != points.size()) {
    throw PlannerInputError("visibility: " + std::to_string(ground_labels.size()) +
                            " ground labels for " + std::to_string(points.size()) + " points");
  }
  std::vector<std::uint32_t> representative;
  const detail::ThinnedCloud cloud = Thin(points, params, ground_labels, representative);
  std::vector<Visibility> all(viewpoints.size());
  core::ParallelFor(pool, static_cast<int>(viewpoints.size()), [&](int k) {
    Visibility& out = all[static_cast<std::size_t>(k)];
    const Eigen::Vector3f& viewpoint = viewpoints[static_cast<std::size_t>(k)];
    out.visible.assign(points.size(), false);
    out.hull_input = cloud.points.size();
    if (cloud.points.empty()) return;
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
  });
  return all;
}

Visibility VisibleFrom(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint,
                       const VisibilityParams& params, const std::vector<bool>& ground_labels) {
  return std::move(VisibleFromEach(points, {viewpoint}, params, ground_labels).front());
}

}  // namespace autoscan::planner
