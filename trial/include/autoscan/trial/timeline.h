#pragma once
// Per-step records of a drive and the files made from them (formats: docs/outputs.md).

#include <optional>
#include <string>
#include <vector>

#include "autoscan/sim/vehicle.h"

namespace autoscan::trial {

/// One timeline row: the vehicle state at simulated time t.
struct TimelineRow {
  double t = 0;  // [s]
  sim::VehicleState state;
  std::vector<double> extra;  // values of TimelineCsv's extra columns, in order
  /// Where the robot believed its root link was (localization.h): the truth's unless a trial or
  /// a drive localizes otherwise.
  std::optional<Eigen::Isometry3d> believed;
};

/// timeline.csv content; wheel columns are named after the wheel joints.
/// `extra_columns` are appended after the vehicle's, filled from each row's `extra`.
std::string TimelineCsv(const std::vector<TimelineRow>& rows,
                        const std::vector<sim::WheelInfo>& wheels,
                        const std::vector<std::string>& extra_columns = {});
/// trajectory.tum content: "t x y z qx qy qz qw" of the root link: the true pose, or with
/// `believed` the believed one (trajectory_estimated.tum).
std::string TrajectoryTum(const std::vector<TimelineRow>& rows, bool believed = false);

}  // namespace autoscan::trial
