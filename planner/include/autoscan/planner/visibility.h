#pragma once
/// Which points of a cloud a viewpoint sees, without surfaces or normals: the generalized hidden
/// point removal operator (GHPR, Katz and Tal 2015) of Sec. IV-A.

#include <Eigen/Core>
#include <vector>

namespace autoscan::planner {

struct VisibilityParams {
  /// Kernel scale of Eq. (5): h(d) = gamma - d with gamma = alpha x the largest distance from the
  /// viewpoint. The paper uses 1e4; against exact visibility on a wall-and-ground scene (see
  /// tests/planner/visibility_test.cpp, 0.3 m voxel) alpha 1e4 gives precision 0.565 and recall
  /// 0.999, 1e3 0.722 / 0.987, 300 0.911 / 0.953, 100 0.974 / 0.893 and 10 1.000 / 0.602; against
  /// ray casts in the simulator (`autoscan bench planner`) 300 keeps both above 0.85 on valley,
  /// hills and ramps where 100 and 200 miss recall on ramps: the default is 300.
  double alpha = 300.0;
  /// The hull is taken over one point per voxel of this edge [m] (0: every point); each point
  /// gets its voxel's answer. Keeps the hull small on dense maps.
  float voxel = 0.3f;
};

struct Visibility {
  std::vector<bool> visible;   // one per input point
  bool degenerate = false;     // the hull could not be built (flat or tiny set): all marked visible
  std::size_t hull_input = 0;  // points given to the hull after thinning
};

/// GHPR from `viewpoint`: every point is moved along its ray from the viewpoint by Eq. (5),
/// f(p) = v + (p - v) / |p - v| h(|p - v|); a point is visible when its image is a vertex of
/// the convex hull of the images and the viewpoint. Non-finite points are never visible. Throws
/// PlannerInputError for a non-finite viewpoint, alpha <= 1 or a negative voxel.
Visibility VisibleFrom(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint,
                       const VisibilityParams& params = {});

}  // namespace autoscan::planner
