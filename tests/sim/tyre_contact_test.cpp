// The tyre contact of sim/src/tyre_contact.h, held to the model it states, at two physics rates.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

constexpr double kSideSlopeRad = 18.0 * std::numbers::pi / 180.0;  // worlds/tuning/side_slope

WorldSpec World(const std::string& path, double step_hz = 240.0) {
  WorldSpec spec = LoadWorldSpec(test::SourcePath(path));
  spec.physics.step_hz = step_hz;
  return spec;
}

Eigen::Vector3d Position(const Simulation& s) { return s.vehicle().state().X_WR.translation(); }

void RunFor(Simulation& sim, double seconds) {
  const double end = sim.time() + seconds;
  while (sim.time() < end - 0.5 * sim.world().step()) sim.Step();
}

// Height of the standing robot's root link on flat ground with the given tyre stiffness.
double StandingHeight(double stiffness) {
  WorldSpec spec = World("worlds/flat.yaml");
  spec.robot.drive.tyre_stiffness = stiffness;
  Simulation sim(spec);
  sim.Settle();
  RunFor(sim, 1.0);
  return Position(sim).z();
}

TEST(TyreContact, AStandingTyreDeflectsByItsLoadOverItsStiffness) {
  // Doubling the stiffness halves the deflection: the heights differ by load / (2 k).
  const double k = VehicleParams().tyre_stiffness;
  Simulation sim(World("worlds/flat.yaml"));
  const double load = sim.vehicle().mass() * 9.81 / 4.0;
  const double rise = StandingHeight(2.0 * k) - StandingHeight(k);
  std::printf("k %.0f -> %.0f N/m: the robot rises %.5f m, load / (2 k) %.5f m\n", k, 2.0 * k, rise,
              load / (2.0 * k));
  EXPECT_NEAR(rise, load / (2.0 * k), 0.1 * load / (2.0 * k));
}

TEST(TyreContact, ATyreTooSoftForTheRobotsWeightIsRefusedWithTheStiffnessToSet) {
  WorldSpec spec = World("worlds/flat.yaml");
  spec.robot.drive.payload_mass = 500.0;  // 546 kg on 25 kN/m tyres: 5.4 cm of sinkage
  std::string error;
  try {
    Simulation sim(spec);
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("flat.yaml: robot.drive.tyre_stiffness 25000 N/m sinks the tyres"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("set robot.drive.tyre_stiffness to about 297"), std::string::npos) << error;
  spec.robot.drive.tyre_stiffness = 300000.0;  // as the message says
  EXPECT_NO_THROW(Simulation{spec});
}

// Driving straight along the side slope, the tyres slip downhill at the speed at which their
// friction, c v with c = mu N_nominal / stiction_speed on each, carries the weight's downhill
// part: v = stiction_speed sin(slope) / mu (mu 1 here), whatever the physics rate.
double DownhillDriftSpeed(double step_hz) {
  Simulation sim(World("worlds/tuning/side_slope.yaml", step_hz));
  sim.Settle();
  sim.vehicle().SetCommand({0.3, 0.0});
  RunFor(sim, 2.0);
  // The robot's sideways speed (its y axis points uphill), so that a slow yaw does not count.
  double sum = 0.0;
  int steps = 0;
  const double end = sim.time() + 10.0;
  while (sim.time() < end - 0.5 * sim.world().step()) {
    sim.Step();
    const VehicleState& s = sim.vehicle().state();
    sum -= s.v_W.dot(s.X_WR.linear().col(1));
    ++steps;
  }
  return sum / steps;
}

TEST(TyreContact, ARollingRobotSlipsDownASideSlopeAtTheStictionSpeedTimesTheSlope) {
  const double expected = VehicleParams().stiction_speed * std::sin(kSideSlopeRad);
  for (const double hz : {240.0, 960.0}) {
    const double drift = DownhillDriftSpeed(hz);
    std::printf("%.0f Hz: downhill drift %.5f m/s, stiction_speed sin(slope) %.5f m/s\n", hz, drift,
                expected);
    EXPECT_NEAR(drift, expected, 0.15 * expected) << hz;
  }
}

TEST(TyreContact, AHeldRobotStaysOnTheSideSlope) {
  Simulation sim(World("worlds/tuning/side_slope.yaml"));
  sim.Settle();
  const Eigen::Vector3d p0 = Position(sim);
  RunFor(sim, 10.0);
  const double creep = (Position(sim) - p0).norm() / 10.0;
  const double rolling = VehicleParams().stiction_speed * std::sin(kSideSlopeRad);
  std::printf("held on 18 deg: creep %.6f m/s (rolling robots slip %.5f m/s)\n", creep, rolling);
  EXPECT_LT(creep, 0.03 * rolling);
}

// An open-loop arc across the hills: where it ends converges as the physics step halves. With
// rigid wheels (Bullet's contact) the four contacts share the load as the solver converges, and
// the ends wander instead (printed beside).
Eigen::Vector3d EndOfArc(double step_hz, const VehicleParams& drive) {
  WorldSpec spec = World("worlds/hills.yaml", step_hz);
  spec.robot.drive = drive;
  Simulation sim(spec);
  sim.Settle();
  sim.vehicle().SetCommand({0.8, 0.25});
  RunFor(sim, 30.0);
  return Position(sim);
}

// How far apart the arc ends at 240 and 480, 480 and 960, 960 and 1920 Hz.
std::vector<double> PartingsAsTheStepHalves(const VehicleParams& drive) {
  std::vector<Eigen::Vector3d> ends;
  for (const double hz : {240.0, 480.0, 960.0, 1920.0}) ends.push_back(EndOfArc(hz, drive));
  return {(ends[0] - ends[1]).norm(), (ends[1] - ends[2]).norm(), (ends[2] - ends[3]).norm()};
}

TEST(TyreContact, AnArcOnTheHillsConvergesAsThePhysicsStepHalves) {
  VehicleParams rigid;
  rigid.tyre_stiffness = 0.0;
  rigid.stiction_speed = 0.0;
  const std::vector<double> tyres = PartingsAsTheStepHalves(VehicleParams());
  const std::vector<double> bullet = PartingsAsTheStepHalves(rigid);
  std::printf(
      "30 s arcs, ends apart 240|480|960|1920 Hz: tyres %.3f %.3f %.3f m, rigid %.3f "
      "%.3f %.3f m\n",
      tyres[0], tyres[1], tyres[2], bullet[0], bullet[1], bullet[2]);
  // First order: each halving of the step about halves the difference.
  EXPECT_LT(tyres[1], 0.75 * tyres[0]);
  EXPECT_LT(tyres[2], 0.75 * tyres[1]);
}

}  // namespace
}  // namespace autoscan::sim
