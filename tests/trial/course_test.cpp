#include "autoscan/trial/course.h"

#include <gtest/gtest.h>

#include "autoscan/sim/errors.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

using test::ErrorOf;

TEST(CourseScript, ParsesSegmentsWithSpaces) {
  const auto course = ParseCourse(" 0.5, 0, 10 ; 0,0.5,6;", sim::VehicleParams{});
  ASSERT_EQ(course.size(), 2u);
  EXPECT_EQ(course[0].twist.v, 0.5);
  EXPECT_EQ(course[0].duration, 10.0);
  EXPECT_EQ(course[1].twist.w, 0.5);
  EXPECT_EQ(CourseDuration(course), 16.0);
}

TEST(CourseScript, RejectsMalformedSegments) {
  const sim::VehicleParams limits;
  EXPECT_NE(ErrorOf<core::InputError>([&] {
              ParseCourse("1,0", limits);
            }).find("segment 1 '1,0': expected v,w,seconds"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf<core::InputError>([&] { ParseCourse("1,0,5;x,0,1", limits); }).find("segment 2"),
      std::string::npos);
  EXPECT_NE(ErrorOf<core::InputError>([&] {
              ParseCourse("0,0,nan", limits);
            }).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf<core::InputError>([&] { ParseCourse("0,0,-1", limits); }).find("seconds must be > 0"),
      std::string::npos);
  EXPECT_NE(ErrorOf<core::InputError>([&] { ParseCourse("", limits); }).find("no segments"),
            std::string::npos);
}

TEST(CourseScript, RejectsSpeedsBeyondTheDriveLimits) {
  const std::string e =
      ErrorOf<core::InputError>([] { ParseCourse("1.5,0,3", sim::VehicleParams{}); });
  EXPECT_NE(e.find("exceeds robot.drive.max_speed 1 m/s"), std::string::npos) << e;
}

}  // namespace
}  // namespace autoscan::trial
