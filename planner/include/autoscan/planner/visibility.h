#pragma once
/// Which points of a cloud a viewpoint sees, without surfaces or normals (Sec. IV-A's theta).
/// Four methods, measured side by side against the simulator's ray casts in docs/planner.md
/// (#observability): the paper's generalized hidden point removal (GHPR, Katz and Tal 2015) with
/// its linear kernel, GHPR with the exponential kernel, a spherical depth buffer and a ray
/// traversal of the points' voxels over their ground's height map.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::core {
class ThreadPool;
}  // namespace autoscan::core

namespace autoscan::planner {

/// How VisibleFrom decides.
enum class VisibilityMethod {
  kGhpr = 0,     // the paper's Eq. (5): h(d) = gamma - d
  kGhprExp = 1,  // Katz and Tal's exponential kernel: h(d) = d (d / R)^gamma_exp, gamma_exp < 0
  kDepth = 2,    // a spherical depth buffer of the points' splats
  kRays = 3,     // rays through the points' voxels and over their ground's height map
};

/// The visibility params. Key, unit, range, meaning and source of each: VisibilityParamTable().
struct VisibilityParams {
  VisibilityMethod method = VisibilityMethod::kDepth;
  /// Kernel scale of Eq. (5): h(d) = gamma - d with gamma = alpha x the largest distance from the
  /// viewpoint. The paper's 1e4 marks much of what is hidden as visible; docs/planner.md gives
  /// the measurements behind 300.
  double alpha = 300.0;
  /// The exponential kernel's exponent (Katz and Tal 2015, Sec. 4): closer to 0 marks more
  /// points visible; docs/planner.md gives the measurements behind -0.002.
  double exponent = -0.002;
  /// GHPR's hull is taken over one point per voxel (0: every point); each point gets its voxel's
  /// answer. Keeps the hull small on dense maps.
  float voxel = 0.3f;
  /// The depth buffer and the rays work on one point per voxel of this size (ground and the
  /// rest apart), each point getting its voxel's answer; splats and occupied voxels are this
  /// size.
  float surface_voxel = 0.3f;
  /// The depth buffer's pixel [deg].
  float pixel_deg = 0.25f;
  /// A point is hidden when something lies nearer than its range minus this along its ray [m].
  float tolerance = 0.3f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of VisibilityParams.
const core::ParamTable<VisibilityParams>& VisibilityParamTable();

struct Visibility {
  std::vector<bool> visible;   // one per input point
  bool degenerate = false;     // GHPR: the hull could not be built (flat or tiny set): all visible
  std::size_t hull_input = 0;  // points the method decided on after thinning
};

/// Which of `points` `viewpoint` sees, by params.method. `ground` labels each point on ground
/// or not (empty: none is; the depth buffer and the rays need it: ground's surface faces up, the
/// depth buffer lays it flat and the rays test it against the height map). Non-finite points are
/// never visible. Throws PlannerInputError for a non-finite viewpoint, params out of range or
/// labels that are not one per point.
Visibility VisibleFrom(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& viewpoint,
                       const VisibilityParams& params = {}, const std::vector<bool>& ground = {});

/// VisibleFrom for each of `viewpoints`, the points thinned (and their surfaces found) once, the
/// viewpoints on the pool's threads (the answers do not depend on their number).
std::vector<Visibility> VisibleFromEach(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<Eigen::Vector3f>& viewpoints,
                                        const VisibilityParams& params = {},
                                        const std::vector<bool>& ground = {},
                                        core::ThreadPool* pool = nullptr);

}  // namespace autoscan::planner
