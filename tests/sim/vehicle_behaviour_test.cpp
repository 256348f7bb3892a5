// Behaviour of the skid-steer Husky in Bullet, each test printing its figure.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

WorldSpec World(const std::string& name) {
  return LoadWorldSpec(test::SourcePath("worlds/" + name + ".yaml"));
}

double Yaw(const Simulation& s) {
  return core::RpyFromRotation(s.vehicle().state().X_WR.linear()).z();
}
Eigen::Vector3d Position(const Simulation& s) { return s.vehicle().state().X_WR.translation(); }

void RunFor(Simulation& sim, double seconds) {
  const double end = sim.time() + seconds;
  while (sim.time() < end - 0.5 * sim.world().step()) sim.Step();
}

TEST(VehicleBehaviour, SettlesWithinOneSecondOnFlatAndHills) {
  for (const char* name : {"flat", "hills", "valley"}) {
    Simulation sim(World(name));
    const double t = sim.Settle(1.0);
    // Then it stays put: mean speed over the next second under 1 cm/s.
    const Eigen::Vector3d p0 = Position(sim);
    RunFor(sim, 1.0);
    const double mean_speed = (Position(sim) - p0).norm() / 1.0;
    std::printf("%s: settled in %.3f s, then mean speed %.5f m/s\n", name, t, mean_speed);
    EXPECT_LT(t, 1.0) << name;
    EXPECT_LT(mean_speed, 0.01) << name;
  }
}

TEST(VehicleBehaviour, DrivesStraightOnFlatGround) {
  Simulation sim(World("flat"));
  sim.Settle();
  const Eigen::Vector3d start = Position(sim);
  const double yaw0 = Yaw(sim);
  sim.vehicle().SetCommand({1.0, 0.0});
  RunFor(sim, 10.0);
  const Eigen::Vector3d d = Position(sim) - start;
  const double mean_speed = d.x() / 10.0;
  const double heading = core::WrapAngle(Yaw(sim) - yaw0);
  std::printf(
      "straight 1.0 m/s x 10 s: mean speed %.4f m/s, lateral drift %.4f m, heading drift %.3f "
      "deg\n",
      mean_speed, d.y(), heading / kDeg);
  EXPECT_NEAR(mean_speed, 1.0, 0.03);  // within 3 % (includes the 0.33 s spin-up at 3 m/s^2)
  EXPECT_LT(std::abs(d.y()), 0.2);
  EXPECT_LT(std::abs(heading), 2.0 * kDeg);
}

TEST(VehicleBehaviour, TurnsInPlaceAtTheCommandedRate) {
  Simulation sim(World("flat"));
  sim.Settle();
  const Eigen::Vector3d centre = Position(sim);
  sim.vehicle().SetCommand({0.0, 1.0});
  RunFor(sim, 1.0);  // spin-up
  const int turns = 2;
  double yaw = 0.0, last = Yaw(sim);
  const double t0 = sim.time();
  double drift = 0.0;
  while (yaw < turns * 2 * std::numbers::pi) {
    sim.Step();
    const double now = Yaw(sim);
    yaw += core::WrapAngle(now - last);
    last = now;
    drift = std::max(drift, (Position(sim) - centre).head<2>().norm());
    ASSERT_LT(sim.time() - t0, 60.0) << "not turning";
  }
  const double rate = yaw / (sim.time() - t0);
  std::printf(
      "turn in place at 1.0 rad/s: yaw rate %.4f rad/s, centre drift %.4f m over %d turns\n", rate,
      drift, turns);
  EXPECT_NEAR(rate, 1.0, 0.1);    // within 10 %
  EXPECT_LT(drift, 0.3 * turns);  // < 0.3 m per turn
}

// robot.drive.command_latency holds each command back that long: the plant a tracker can be
// tuned against. Without it the wheels answer at the next step.
TEST(VehicleBehaviour, ACommandLatencyDelaysTheMotors) {
  for (const double latency : {0.0, 0.3}) {
    WorldSpec spec = World("flat");
    spec.robot.drive.command_latency = latency;
    Simulation sim(spec);
    sim.Settle(1.0);
    sim.vehicle().SetCommand({1.0, 0.0});
    RunFor(sim, 0.25);
    const double early = sim.vehicle().state().command.v;
    RunFor(sim, 0.35);  // 0.6 s after the command
    const double later = sim.vehicle().state().command.v;
    std::printf("latency %.1f s: ramped command %.3f m/s after 0.25 s, %.3f after 0.6 s\n", latency,
                early, later);
    if (latency == 0.0) {
      EXPECT_GT(early, 0.7);  // 3 m/s^2 for 0.25 s
    } else {
      EXPECT_EQ(early, 0.0);  // not arrived yet
      EXPECT_GT(later, 0.8);  // 0.3 s of ramp
    }
  }
  WorldSpec bad = World("flat");
  bad.robot.drive.command_latency = -0.1;
  EXPECT_THROW(bad.robot.drive.Validate(), core::InputError);
}

// A friction zone acts at the wheel contacts inside its polygon and nowhere else: on ice
// (mu 0.1) the 3 m/s^2 ramp to 1 m/s asks for more grip than there is (0.31 g) and the wheels
// spin; the same zone away from the robot changes nothing, bit for bit.
TEST(VehicleBehaviour, AFrictionZoneSlipsTheWheelsInsideItOnly) {
  struct Run {
    double max_slip = 0.0;
    Eigen::Vector3d end;
  };
  auto drive = [](const std::vector<Eigen::Vector2d>& ice) {
    WorldSpec spec = World("flat");
    if (!ice.empty()) spec.terrain.zones.push_back({"ice", ice, 0.1});
    Simulation sim(spec);
    sim.Settle(1.0);
    sim.vehicle().SetCommand({1.0, 0.0});
    Run r;
    const double end = sim.time() + 3.0;
    while (sim.time() < end) {
      sim.Step();
      r.max_slip = std::max(r.max_slip, sim.vehicle().state().slip);
    }
    r.end = Position(sim);
    return r;
  };
  const Run dry = drive({});
  const Run on_ice = drive({{-5, -5}, {30, -5}, {30, 5}, {-5, 5}});
  const Run ice_elsewhere = drive({{-30, 20}, {-20, 20}, {-20, 30}});
  std::printf(
      "1 m/s from rest, 3 s: largest wheel slip %.3f m/s dry, %.3f on ice; %.2f m, %.2f m\n",
      dry.max_slip, on_ice.max_slip, dry.end.x(), on_ice.end.x());
  EXPECT_GT(on_ice.max_slip, 3.0 * dry.max_slip);
  EXPECT_LT(on_ice.end.x(), dry.end.x() - 0.1);  // it got away slower
  EXPECT_EQ(ice_elsewhere.end, dry.end);
  EXPECT_EQ(ice_elsewhere.max_slip, dry.max_slip);
}

TEST(VehicleBehaviour, StopsWithinOneSecond) {
  Simulation sim(World("flat"));
  sim.Settle();
  sim.vehicle().SetCommand({1.0, 0.0});
  RunFor(sim, 3.0);
  sim.vehicle().SetCommand({0.0, 0.0});
  const double t0 = sim.time();
  double stopped_after = -1.0;
  while (sim.time() - t0 < 2.0) {
    sim.Step();
    if (stopped_after < 0 && sim.vehicle().state().v_W.norm() < 0.01)
      stopped_after = sim.time() - t0;
  }
  std::printf("stop from 1.0 m/s: below 0.01 m/s after %.3f s, %.5f m/s at 2 s\n", stopped_after,
              sim.vehicle().state().v_W.norm());
  ASSERT_GE(stopped_after, 0.0);
  EXPECT_LT(stopped_after, 1.0);
  EXPECT_LT(sim.vehicle().state().v_W.norm(), 0.01);  // and stays stopped
}

struct RampResult {
  double max_z = 0;      // highest base height reached [m]
  double max_x = -1e9;   // furthest base x [m]
  double max_speed = 0;  // fastest [m/s]
  bool upright = true;
  bool reached_top = false;
};

// Drives at 0.5 m/s up the ramp of the lane at y, until the base is on its flat top.
RampResult ClimbRamp(const std::string& ramp_name, double payload_mass = 0.0) {
  WorldSpec spec = World("ramps");
  spec.robot.drive.payload_mass = payload_mass;
  const ObjectSpec* ramp = nullptr;
  for (const ObjectSpec& o : spec.objects) {
    if (o.name == ramp_name) ramp = &o;
  }
  EXPECT_NE(ramp, nullptr);
  spec.robot.spawn = {ramp->position.x() - 4.0, ramp->position.y(), 0.0};
  Simulation sim(spec);
  sim.Settle();
  sim.vehicle().SetCommand({0.5, 0.0});
  RampResult r;
  const double top_x = ramp->position.x() + ramp->length + 0.6;
  const double t0 = sim.time();
  while (sim.time() - t0 < 40.0) {
    sim.Step();
    const Eigen::Vector3d p = Position(sim);
    r.max_z = std::max(r.max_z, p.z());
    r.max_x = std::max(r.max_x, p.x());
    r.max_speed = std::max(r.max_speed, sim.vehicle().state().v_W.norm());
    r.upright = r.upright && sim.vehicle().state().upright;
    if (p.x() > top_x) {
      r.reached_top = true;
      break;
    }
  }
  std::printf(
      "%s at 0.5 m/s: %s, max height %.2f m, max x %.2f m, max speed %.2f m/s, upright %d\n",
      ramp_name.c_str(), r.reached_top ? "reached the top" : "did not climb", r.max_z, r.max_x,
      r.max_speed, r.upright);
  return r;
}

TEST(VehicleBehaviour, ClimbsTenTwentyAndThirtyDegreeRamps) {
  // 30 degrees is within friction (tan 30 = 0.58 < 1.0) and torque (9.3 of 20 N m per wheel).
  for (const char* name : {"ramp_10", "ramp_20", "ramp_30"}) {
    const RampResult r = ClimbRamp(name);
    EXPECT_TRUE(r.reached_top) << name;
    EXPECT_TRUE(r.upright) << name;
  }
}

// A 75 kg payload (the Husky's rated maximum) on the top plate: 121 kg on 30 degrees needs
// 121 x 9.81 x sin 30 x 0.1651 / 4 = 24.5 N m per wheel, more than the motors' 20.
TEST(VehicleBehaviour, APayloadWeighsTheRobotDownToItsTorqueLimit) {
  WorldSpec spec = World("flat");
  const double bare = Simulation(spec).vehicle().mass();
  spec.robot.drive.payload_mass = 75.0;
  EXPECT_NEAR(Simulation(spec).vehicle().mass(), bare + 75.0, 1e-9);
  EXPECT_TRUE(ClimbRamp("ramp_20", 75.0).reached_top);
  EXPECT_FALSE(ClimbRamp("ramp_30", 75.0).reached_top);
}

TEST(VehicleBehaviour, CannotClimbARampSteeperThanFriction) {
  // 50 degrees > atan(1.0) = 45 degrees: the wheels slip, the robot stalls at the foot.
  const RampResult r = ClimbRamp("ramp_50");
  EXPECT_FALSE(r.reached_top);
  EXPECT_LT(r.max_z, 0.132 + 1.0);  // base (0.132 m at rest) stays well below the 2.4 m top
  EXPECT_LT(r.max_x,
            2.0 + 1.0);  // no tunnelling: the base stays within 1 m of the ramp's foot at x = 2
  EXPECT_LT(r.max_speed, 1.5);  // no explosion: never faster than the top speed allows
  EXPECT_TRUE(r.upright);
}

// Ten minutes of random twists on `hills`, kept inside a 25 m geofence by steering home.
TEST(VehicleBehaviour, TenMinutesOfRandomCommandsOnHills) {
  Simulation sim(World("hills"));
  sim.Settle();
  std::mt19937_64 rng(42);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  double deepest = 0.0, lowest_up = 1.0;
  double next_change = 0.0;
  Twist command;
  const double t0 = sim.time();
  while (sim.time() - t0 < 600.0) {
    if (sim.time() >= next_change) {
      command = {uniform(-1.0, 1.0), uniform(-1.0, 1.0)};
      next_change = sim.time() + uniform(1.0, 5.0);
    }
    const Eigen::Vector3d p = Position(sim);
    Twist applied = command;
    if (p.head<2>().norm() > 25.0) {
      const double home = std::atan2(-p.y(), -p.x());
      applied = {0.6, std::clamp(2.0 * core::WrapAngle(home - Yaw(sim)), -1.0, 1.0)};
    }
    sim.vehicle().SetCommand(applied);
    sim.Step();
    deepest = std::max(deepest, sim.vehicle().state().max_penetration);
    lowest_up = std::min(lowest_up, sim.vehicle().state().X_WR.linear()(2, 2));
  }
  std::printf(
      "10 min random on hills: deepest penetration %.4f m, min up-axis z %.3f, distance %.1f m, "
      "energy %.0f J\n",
      deepest, lowest_up, sim.vehicle().state().distance, sim.vehicle().state().energy);
  // The tyres deflect (4.5 mm standing at 25 kN/m); 2.5 cm is 5.5 times the standing load.
  EXPECT_LT(deepest, 0.025);
  EXPECT_GT(lowest_up, 0.0);                         // never flipped
  EXPECT_GT(sim.vehicle().state().distance, 100.0);  // it really drove
}

TEST(VehicleBehaviour, SameCommandsGiveIdenticalPoses) {
  auto run = [] {
    Simulation sim(World("hills"));
    std::mt19937_64 rng(7);
    std::vector<Eigen::Matrix4d> poses;
    for (int i = 0; i < 2400; ++i) {
      if (i % 240 == 0) {
        const double v = static_cast<double>(rng() >> 11) * 0x1.0p-53;
        const double w = static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5;
        sim.vehicle().SetCommand({v, w});
      }
      sim.Step();
      poses.push_back(sim.vehicle().state().X_WR.matrix());
    }
    return poses;
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "step " << i;
  EXPECT_NE(a.front(), a.back());  // it moved
}

TEST(VehicleBehaviour, DefaultEffectiveTrackIsTheMeasuredOne) {
  // The default maps 1 rad/s to wheels at +-0.5 B; measure at that wheel speed.
  const VehicleParams defaults;
  const double measured =
      MeasureEffectiveTrack(World("flat"), 0.5 * defaults.effective_track, 20.0);
  std::printf("effective track: measured %.4f m, default %.4f m (geometric track 0.5708 m)\n",
              measured, defaults.effective_track);
  EXPECT_NEAR(measured, defaults.effective_track, 0.05 * defaults.effective_track);
}

TEST(VehicleBehaviour, OdometryFollowsTheTruthOnFlatGround) {
  Simulation sim(World("flat"));
  sim.Settle();
  sim.vehicle().SetCommand({0.8, 0.0});
  RunFor(sim, 5.0);
  const VehicleState& s = sim.vehicle().state();
  const double error =
      std::hypot(s.odometry.x - s.X_WR.translation().x(), s.odometry.y - s.X_WR.translation().y());
  std::printf("odometry after 4 m straight: %.4f m from the truth\n", error);
  EXPECT_LT(error, 0.05 * s.distance);  // within 5 % of the distance
  EXPECT_GT(s.energy, 0.0);
}

}  // namespace
}  // namespace autoscan::sim
