// LiDAR odometry's registration on scans the simulator makes: a known offset recovered in a
// structured scene; a featureless plane reported degenerate instead of inventing motion.

#include "scan_registration.h"

#include <gtest/gtest.h>

#include "autoscan/sim/lidar.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

Eigen::Isometry3d SensorAt(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, 1.2);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

std::vector<Eigen::Vector3f> SweepFrom(const sim::World& world, const sim::LidarSpec& spec,
                                       const Eigen::Isometry3d& X_WL) {
  sim::Lidar lidar(world, spec, 1);
  sim::LidarScan scan;
  lidar.Sweep(X_WL, 0.0, scan);
  std::vector<Eigen::Vector3f> points_L;
  for (const sim::LidarPoint& p : scan.points) points_L.push_back(p.p_L);
  return points_L;
}

struct Scene {
  sim::WorldSpec spec;
  std::unique_ptr<sim::World> world;
  sim::LidarSpec lidar;
  explicit Scene(const std::string& file)
      : spec(sim::LoadWorldSpec(test::SourcePath(file))),
        world(std::make_unique<sim::World>(spec)),
        lidar(sim::SensorFor(spec)) {}
};

// The second scan 0.4 m and 3 degrees from where the prediction puts it: each registration
// method finds where it was taken within 5 cm and half a degree.
TEST(ScanRegistration, RecoversAKnownOffsetInAStructuredScene) {
  const Scene scene("worlds/bench/courtyard.yaml");
  const Eigen::Isometry3d first = SensorAt(0, 0, 0.2);
  const Eigen::Isometry3d second = SensorAt(0.3, -0.25, 0.25);
  const std::vector<Eigen::Vector3f> a = SweepFrom(*scene.world, scene.lidar, first);
  const std::vector<Eigen::Vector3f> b = SweepFrom(*scene.world, scene.lidar, second);
  for (const RegistrationMethod method : {RegistrationMethod::kNdt, RegistrationMethod::kGicp}) {
    LocalizationParams params;
    params.registration = method;
    ScanRegistration registration(params);
    EXPECT_FALSE(registration.HasSubmap());
    registration.AddKeyframe(a, first);
    ASSERT_TRUE(registration.HasSubmap());
    const Registration r = registration.Register(b, first);  // predicted: not moved at all
    EXPECT_TRUE(r.converged);
    EXPECT_FALSE(r.degenerate);
    const Eigen::Isometry3d error = second.inverse() * r.X_WL;
    EXPECT_LT(error.translation().norm(), 0.05) << static_cast<int>(method);
    EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 0.5 * 3.14159 / 180)
        << static_cast<int>(method);
    EXPECT_LT(r.fitness, params.max_fitness);
  }
}

// On open flat ground nothing holds a scan along the ground: degenerate, and the prediction
// stands along it (however well the points would fit 0.3 m away), while the height is held.
TEST(ScanRegistration, AFeaturelessPlaneIsDegenerate) {
  const Scene flat("worlds/flat.yaml");
  const std::vector<Eigen::Vector3f> plane = SweepFrom(*flat.world, flat.lidar, SensorAt(0, 0, 0));
  ASSERT_GT(plane.size(), 1000u);
  LocalizationParams params;
  ScanRegistration registration(params);
  registration.AddKeyframe(plane, SensorAt(0, 0, 0));
  Eigen::Isometry3d guess = SensorAt(0.3, 0, 0);
  guess.translation().z() += 0.2;
  const Registration r = registration.Register(plane, guess);
  EXPECT_TRUE(r.degenerate);
  EXPECT_NEAR(r.X_WL.translation().x(), 0.3, 1e-3);
  EXPECT_NEAR(r.X_WL.translation().y(), 0.0, 1e-3);
  EXPECT_NEAR(r.X_WL.translation().z(), 1.2, 0.05);  // the ground holds the height
  const Scene courtyard("worlds/bench/courtyard.yaml");
  const double structured =
      TranslationConditioning(SweepFrom(*courtyard.world, courtyard.lidar, SensorAt(0, 0, 0)));
  EXPECT_GT(structured, 10 * TranslationConditioning(plane));
  EXPECT_GT(structured, params.min_conditioning);
}

}  // namespace
}  // namespace autoscan::trial
