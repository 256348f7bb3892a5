#include "autoscan/trial/course.h"

#include <cmath>
#include <sstream>

#include "autoscan/core/params.h"
#include "autoscan/sim/errors.h"

namespace autoscan::trial {
namespace {

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\n");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

std::vector<CourseSegment> ParseCourse(const std::string& text, const sim::VehicleParams& limits) {
  std::vector<CourseSegment> course;
  std::stringstream segments(text);
  std::string segment;
  int index = 0;
  while (std::getline(segments, segment, ';')) {
    ++index;
    segment = Trim(segment);
    if (segment.empty()) continue;
    const std::string where = "--cmd segment " + std::to_string(index) + " '" + segment + "'";
    std::vector<std::string> fields;
    std::stringstream parts(segment);
    std::string field;
    while (std::getline(parts, field, ',')) fields.push_back(Trim(field));
    if (fields.size() != 3) {
      throw core::InputError(where + ": expected v,w,seconds (e.g. 0.5,0,10)");
    }
    CourseSegment s;
    s.twist.v = core::ParseFiniteNumber(fields[0], where);
    s.twist.w = core::ParseFiniteNumber(fields[1], where);
    s.duration = core::ParseFiniteNumber(fields[2], where);
    if (!(s.duration > 0)) throw core::InputError(where + ": seconds must be > 0");
    if (std::abs(s.twist.v) > limits.max_speed + 1e-12) {
      std::ostringstream msg;
      msg << where << ": |v| = " << std::abs(s.twist.v) << " m/s exceeds robot.drive.max_speed "
          << limits.max_speed << " m/s";
      throw core::InputError(msg.str());
    }
    if (std::abs(s.twist.w) > limits.max_yaw_rate + 1e-12) {
      std::ostringstream msg;
      msg << where << ": |w| = " << std::abs(s.twist.w)
          << " rad/s exceeds robot.drive.max_yaw_rate " << limits.max_yaw_rate << " rad/s";
      throw core::InputError(msg.str());
    }
    course.push_back(s);
  }
  if (course.empty())
    throw core::InputError("--cmd: no segments; give v,w,seconds;... e.g. \"0.5,0,10;0,0.5,6\"");
  return course;
}

double CourseDuration(const std::vector<CourseSegment>& course) {
  double t = 0;
  for (const CourseSegment& s : course) t += s.duration;
  return t;
}

}  // namespace autoscan::trial
