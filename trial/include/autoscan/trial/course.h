#pragma once
// Scripted drive courses: "v,w,seconds;v,w,seconds;...".

#include <string>
#include <vector>

#include "autoscan/sim/vehicle.h"

namespace autoscan::trial {

/// One segment of a scripted course: hold a twist for a duration.
struct CourseSegment {
  sim::Twist twist;     // [m/s], [rad/s]
  double duration = 0;  // [s], > 0
};

/// Parses "v,w,seconds;..." (spaces allowed, an empty segment after the last ';' ignored).
/// Throws core::InputError naming the segment and the fix, also when a speed exceeds the
/// drive's limits.
std::vector<CourseSegment> ParseCourse(const std::string& text, const sim::VehicleParams& limits);

/// Total duration of a course [s].
double CourseDuration(const std::vector<CourseSegment>& course);

}  // namespace autoscan::trial
