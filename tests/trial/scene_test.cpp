// The trial library's bridge from simulator state to rendered pixels.

#include "autoscan/trial/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "autoscan/render/render_errors.h"
#include "autoscan/render/renderer.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

TEST(SceneBuilder, TheRobotIsDrawnWhereTheSimulationSaysItIs) {
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>(640, 480);
  } catch (const render::RenderError& e) {
    GTEST_SKIP() << "no EGL display can be opened on this machine: " << e.what();
  }
  sim::WorldSpec spec = sim::LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  spec.robot.spawn = {7.0, -4.0, 0.6};  // off-centre, turned: a wrong pose would miss
  sim::Simulation sim(spec);
  sim.Settle();
  const render::Scene scene = BuildScene(sim.world(), sim.vehicle());
  const render::Camera camera = MakeCamera("top", spec, sim.vehicle().state().X_WR, 640, 480);
  const render::Image image = renderer->Render(scene, camera);
  // The chassis top (0.2475 m above base_link) at the base position: the Husky's yellow, lit from
  // above.
  const Eigen::Vector3f top =
      (sim.vehicle().state().X_WR * Eigen::Vector3d(-0.2, 0.0, 0.2475)).cast<float>();
  const Eigen::Vector3f px = camera.Project(top);
  const std::uint8_t* p = image.At(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_GT(p[0], 150) << "pixel " << px.transpose();
  EXPECT_GT(p[1], 110);
  EXPECT_LT(p[2], 60);
  // And the ground 3 m away is ground-coloured, not robot.
  const Eigen::Vector3f away = camera.Project({10.0f, -4.0f, 0.0f});
  const std::uint8_t* g = image.At(static_cast<int>(away.x()), static_cast<int>(away.y()));
  EXPECT_GT(g[1], g[0]);  // green over red: ground
}

TEST(SceneBuilder, WheelsAreDrawnTurnedByHowFarTheyRolled) {
  sim::Simulation sim(sim::LoadWorldSpec(test::SourcePath("worlds/flat.yaml")));
  sim.Settle();
  const sim::Vehicle& v = std::as_const(sim).vehicle();
  const Eigen::Vector3d start = v.state().X_WR.translation();
  sim.vehicle().SetCommand({0.5, 0.0});
  for (int i = 0; i < 480; ++i) sim.Step();  // 2 s
  const double travelled = (v.state().X_WR.translation() - start).norm();
  ASSERT_GT(travelled, 0.5);
  ASSERT_FALSE(v.wheels().empty());
  for (std::size_t i = 0; i < v.wheels().size(); ++i) {
    const sim::WheelInfo& wheel = v.wheels()[i];
    const double angle = v.state().wheel_angle[i];
    EXPECT_NEAR(angle * wheel.radius, travelled, 0.1 * travelled)
        << wheel.link;  // rolled, little slip
    // Relative to the undriven pose the wheel link turned about the root's y axis by that angle,
    // around its own centre.
    const Eigen::Isometry3d X_RL = v.state().X_WR.inverse() * DrawnLinkPose(v, wheel.link);
    const Eigen::Isometry3d X_RL0 = v.model().LinkPoseInRoot(wheel.link);
    const Eigen::AngleAxisd turn((X_RL.linear() * X_RL0.linear().transpose()).eval());
    EXPECT_NEAR(std::abs(turn.axis().y()), 1.0, 1e-9) << wheel.link;
    EXPECT_NEAR(std::remainder(turn.angle() * turn.axis().y() - angle, 2 * M_PI), 0.0, 1e-9);
    const Eigen::Vector3d centre_L = X_RL0.inverse() * wheel.p_RC;
    EXPECT_LT((X_RL * centre_L - wheel.p_RC).norm(), 1e-9) << "the hub stays put";
  }
  // The chassis is not turned.
  const std::string& root = v.model().root_link;
  EXPECT_TRUE(DrawnLinkPose(v, root).isApprox(v.state().X_WR * v.model().LinkPoseInRoot(root)));
}

TEST(SceneBuilder, UnknownCameraIsAnInputError) {
  const sim::WorldSpec spec = sim::LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  EXPECT_THROW(MakeCamera("fisheye", spec, Eigen::Isometry3d::Identity(), 64, 64),
               render::RenderInputError);
  // flat.yaml has no camera: the fixed camera says how to add one.
  try {
    MakeCamera("fixed", spec, Eigen::Isometry3d::Identity(), 64, 64);
    ADD_FAILURE() << "fixed camera without a world camera";
  } catch (const render::RenderInputError& e) {
    EXPECT_NE(std::string(e.what()).find("add camera: {position:"), std::string::npos) << e.what();
  }
}

TEST(SceneBuilder, FixedCameraComesFromTheWorldFile) {
  const sim::WorldSpec spec = sim::LoadWorldSpec(test::SourcePath("worlds/valley.yaml"));
  ASSERT_TRUE(spec.camera.given);
  const render::Camera c = MakeCamera("fixed", spec, Eigen::Isometry3d::Identity(), 64, 64);
  EXPECT_EQ(c.eye, spec.camera.position.cast<float>());
  EXPECT_EQ(c.target, spec.camera.target.cast<float>());
}

TEST(SceneBuilder, LabelColoursFollowTheClass) {
  const render::PointItem cloud = LabelColoredCloud(
      {{0, 0, 0}, {1, 0, 0}}, {sim::SemanticClass::kGround, sim::SemanticClass::kBuilding});
  ASSERT_EQ(cloud.colors.size(), 2u);
  EXPECT_NE(cloud.colors[0], cloud.colors[1]);
  EXPECT_GT(cloud.colors[0].y(), cloud.colors[0].x());  // ground: green
}

TEST(SceneBuilder, HeightColoursRunFromBlueToRed) {
  const render::PointItem cloud = HeightColoredCloud({{0, 0, 0}, {0, 0, 10}});
  EXPECT_GT(cloud.colors[0].z(), cloud.colors[0].x());  // low: blue
  EXPECT_GT(cloud.colors[1].x(), cloud.colors[1].z());  // high: red
}

}  // namespace
}  // namespace autoscan::trial
