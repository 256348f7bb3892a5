#pragma once
// Per-step records of a drive and the files made from them (formats: docs/outputs.md).

#include <string>
#include <vector>

#include "autoscan/sim/vehicle.h"

namespace autoscan::app {

/// One timeline row: the vehicle state at simulated time t.
struct TimelineRow {
  double t = 0;  // [s]
  sim::VehicleState state;
};

/// timeline.csv content; wheel columns are named after the wheel joints.
std::string TimelineCsv(const std::vector<TimelineRow>& rows,
                        const std::vector<sim::WheelInfo>& wheels);
/// trajectory.tum content: "t x y z qx qy qz qw" of the root link.
std::string TrajectoryTum(const std::vector<TimelineRow>& rows);

}  // namespace autoscan::app
