#include <gtest/gtest.h>

#include "autoscan/sim/vehicle.h"

namespace autoscan::sim {
namespace {

constexpr double kTol = 1e-12;  // arithmetic round-off

TEST(SkidSteer, StraightDriveTurnsBothSidesEqually) {
  const WheelSpeeds w = WheelSpeedsFromTwist({1.0, 0.0}, 1.0, 0.2);
  EXPECT_NEAR(w.left, 5.0, kTol);  // 1 m/s / 0.2 m
  EXPECT_NEAR(w.right, 5.0, kTol);
}

TEST(SkidSteer, TurnInPlaceUsesTheEffectiveTrack) {
  // w = 1 rad/s with B = 0.8 m: the wheels run at -+0.4 m/s.
  const WheelSpeeds w = WheelSpeedsFromTwist({0.0, 1.0}, 0.8, 0.1);
  EXPECT_NEAR(w.left, -4.0, kTol);
  EXPECT_NEAR(w.right, 4.0, kTol);
}

TEST(SkidSteer, OdometryInvertsTheMapping) {
  const Twist t{0.7, -0.3};
  const Twist back = TwistFromWheelSpeeds(WheelSpeedsFromTwist(t, 1.1, 0.165), 1.1, 0.165);
  EXPECT_NEAR(back.v, t.v, kTol);
  EXPECT_NEAR(back.w, t.w, kTol);
}

}  // namespace
}  // namespace autoscan::sim
