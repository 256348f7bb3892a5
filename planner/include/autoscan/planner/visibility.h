#pragma once
/// Which points of a cloud a viewpoint sees, without surfaces or normals: the generalized hidden
/// point removal operator (GHPR, Katz and Tal 2015) of Sec. IV-A.

#include <Eigen/Core>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::planner {

/// GHPR's params. Key, unit, range, meaning and source of each: VisibilityParamTable().
struct VisibilityParams {
  /// Kernel scale of Eq. (5): h(d) = gamma - d with gamma = alpha x the largest distance from the
  /// viewpoint. The paper's 1e4 marks much of what is hidden as visible; docs/planner.md gives
  /// the measurements behind 300.
  double alpha = 300.0;
  /// The hull is taken over one point per voxel (0: every point); each point gets its voxel's
  /// answer. Keeps the hull small on dense maps.
  float voxel = 0.3f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of VisibilityParams.
const core::ParamTable<VisibilityParams>& VisibilityParamTable();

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
