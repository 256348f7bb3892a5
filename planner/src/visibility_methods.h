#pragma once
// The visibility methods behind VisibleFrom, each on the thinned cloud: one point per voxel,
// ground and the rest thinned apart (a voxel holding both keeps one of each).

#include <Eigen/Core>
#include <vector>

#include "autoscan/planner/visibility.h"

namespace autoscan::planner::detail {

struct ThinnedCloud {
  std::vector<Eigen::Vector3f> points;   // finite, one per voxel
  std::vector<bool> ground;              // per point: on ground (its surface faces up)
  std::vector<Eigen::Vector3f> normals;  // the depth buffer's: SurfaceNormals
};

/// The depth buffer's splats and the rays' voxels: surface_voxel, or the tolerance where the
/// points are not thinned (surface_voxel 0).
inline float SurfaceSize(const VisibilityParams& params) {
  return params.surface_voxel > 0.0f ? params.surface_voxel : params.tolerance;
}

/// Each point's surface normal: up on ground; elsewhere the least-spread direction of the
/// non-ground points in its voxel and the 26 around it where they lie on a plane (the least
/// spread under a quarter of the middle one), else none (zero: vegetation, edges, lone points).
std::vector<Eigen::Vector3f> SurfaceNormals(const ThinnedCloud& cloud, float voxel);

/// GHPR with the linear kernel of Eq. (5) or the exponential one: a point is visible when its
/// image is a vertex of the hull of the images and the viewpoint. `degenerate` is set (and every
/// point marked visible) when the hull cannot be built.
std::vector<bool> GhprVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                              const VisibilityParams& params, bool& degenerate);

/// A spherical depth buffer: every non-ground point splatted as a disc of its voxel's size on
/// its surface (the plane of its neighbours; facing the viewpoint, at 0.4 of the size, where they
/// make none), every ground point lying flat; hidden when a splat nearer by more than the
/// tolerance covers its pixel, or when ground nearer by more than the tolerance rises above it
/// in its azimuth (the terrain's horizon) by more than 2 cm.
std::vector<bool> DepthBufferVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                                     const VisibilityParams& params);

/// Rays from the viewpoint through a grid of the non-ground points' voxels and over the ground's
/// height map (a cell's highest ground point): hidden when the ray meets an occupied voxel, or
/// passes below the height map by more than the tolerance, before it is within two voxels of
/// the point.
std::vector<bool> RayTraversalVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                                      const VisibilityParams& params);

}  // namespace autoscan::planner::detail
