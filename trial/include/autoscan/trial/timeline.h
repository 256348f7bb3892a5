#pragma once
// Per-step records of a drive and the files made from them (formats: docs/outputs.md).

#include <string>
#include <vector>

#include "autoscan/sim/vehicle.h"

namespace autoscan::trial {

/// One timeline row: the vehicle state at simulated time t.
struct TimelineRow {
  double t = 0;  // [s]
  sim::VehicleState state;
  std::vector<double> extra;  // values of TimelineCsv's extra columns, in order
};

/// timeline.csv content; wheel columns are named after the wheel joints.
/// `extra_columns` are appended after the vehicle's, filled from each row's `extra`.
std::string TimelineCsv(const std::vector<TimelineRow>& rows,
                        const std::vector<sim::WheelInfo>& wheels,
                        const std::vector<std::string>& extra_columns = {});
/// trajectory.tum content: "t x y z qx qy qz qw" of the root link.
std::string TrajectoryTum(const std::vector<TimelineRow>& rows);

}  // namespace autoscan::trial
