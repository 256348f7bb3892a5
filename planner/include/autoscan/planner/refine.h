#pragma once
/// Quality-driven path refinement (Sec. V-B): the shortest path between sites reshaped into a
/// cubic B-spline whose control points are pulled toward under-scanned points.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/point_index.h"

namespace autoscan::planner {

/// The path refinement's params. Key, unit, range, meaning and source of each:
/// RefineParamTable().
struct RefineParams {
  float pull = 1.5f;
  float removal_radius = 2.0f;
  float sample_step = 0.25f;
  float control_step = 1.0f;
  float max_dimension = 2.0f;
  float search_radius = 3.0f;
  float clearance = 1.0f;
  float ground_reach = 0.6f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of RefineParams.
const core::ParamTable<RefineParams>& RefineParamTable();

/// Points of a polyline every `step` metres along it, both ends included.
std::vector<Eigen::Vector3f> Resample(const std::vector<Eigen::Vector3f>& polyline, float step);

/// A clamped uniform cubic B-spline through the ends of `control` (at least 2 points), sampled
/// about every `step` metres of its control polygon.
std::vector<Eigen::Vector3f> CubicBSpline(const std::vector<Eigen::Vector3f>& control, float step);

struct RefinedPath {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> control;  // the B-spline's control points (empty on fallback)
  // Neither set: the shortest path came back.
  bool refined = false;   // pulled toward under-scanned points (Sec. V-B)
  bool smoothed = false;  // not pulled (nothing to pull toward, or the pulled curve broke a
                          // rule): the path's corners rounded by the B-spline alone
  double length = 0.0;
};

/// Sec. V-B: under-scanned points (dimension < max_dimension within search_radius of the path)
/// are taken in ascending order of dimension; each picks the closest remaining path sample p_c,
/// moves it `pull` toward itself across the ground (x, y) to form a control point, and removes the
/// samples within r_c of p_c, until no sample is left (samples no point claimed stay as control
/// points, one per control_step). Control points are ordered along the path, the ends kept; with
/// nothing under-scanned, or where the pulled curve breaks the clearance against `obstacles`,
/// leaves the ground or fails `drivable` (when given), the B-spline of the path's own samples
/// rounds its corners (control points every control_step, then every half of it); where that
/// breaks a rule too, the shortest path comes back.
RefinedPath RefinePath(const std::vector<Eigen::Vector3f>& shortest,
                       const std::vector<Eigen::Vector3f>& candidates,
                       const std::vector<float>& dimension, const PointIndex& obstacles,
                       const PointIndex& ground, const RefineParams& params = {},
                       const std::function<bool(const Eigen::Vector3f&)>& drivable = {});

/// The path with corners cut: from each kept vertex, the farthest later vertex whose straight
/// segment is `drivable` at every `step` along it is kept next (greedy string pulling, as
/// any-angle planners shorten a grid path). The ends are kept; a path of fewer than three
/// vertices comes back as it is.
std::vector<Eigen::Vector3f> Shortcut(const std::vector<Eigen::Vector3f>& path, float step,
                                      const std::function<bool(const Eigen::Vector3f&)>& drivable);

/// Length of a polyline [m].
double PolylineLength(const std::vector<Eigen::Vector3f>& polyline);

}  // namespace autoscan::planner
