#pragma once
/// Steps in the ground the robot cannot drive over: roots, kerbs, rock edges, the rim of a drop.
///
/// The ground split keeps everything within its tolerance (0.15 m) of the lower envelope, which
/// lets a 13 cm root or a 15 cm kerb pass as ground; the Husky climbs 8 cm. On square cells of
/// radius / 2, the ground points of the cells whose centres lie within `radius` of a cell's centre
/// are fitted with a plane by least squares: a slope is no step. Where their residuals spread
/// over more than `max_step`, each of the cell's points whose own residual is at least a quarter
/// of that spread sits on a step (the top of a root or kerb, the foot beside it, the rim of a drop
/// whose lower ground was seen): it is an obstacle, so that paths keep their clearance from it.
/// Noise on the ground (Pandar40P: 2 cm in range, under 1 cm in height on ground seen at low
/// elevation) spreads far less than a step.

#include <Eigen/Core>
#include <vector>

namespace autoscan::core {
class ThreadPool;
}  // namespace autoscan::core

namespace autoscan::planner {

/// One flag per point, true for a ground point (ground[i]) on a step higher than `max_step` [m]
/// within `radius` [m]; false for every other. The same whatever the pool's thread count.
std::vector<bool> FindSteps(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float radius, float max_step,
                            core::ThreadPool* pool = nullptr);

/// Drops: a cliff's lower ground is seen metres beyond its rim (the face and foot are hidden
/// from above), too far for the step test. On square cells of `cell` [m], a ground point is on a
/// drop's rim when ground within `reach` [m] lies lower than the robot could get to: more than
/// max_step + tan(max_slope) x distance below it (the distance between the cells' centres plus
/// a cell's diagonal, so that no slope the robot drives is called a drop). One flag per point,
/// false for points that are not ground.
std::vector<bool> FindDrops(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float cell, float reach,
                            float max_step, float max_slope_deg);

}  // namespace autoscan::planner
