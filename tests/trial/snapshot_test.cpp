// `autoscan render` as a library call: TUM trajectories, the trail, and poses that overlap.

#include "autoscan/trial/snapshot.h"

#include <gtest/gtest.h>

#include <fstream>

#include "autoscan/render/image.h"
#include "autoscan/render/render_errors.h"
#include "autoscan/render/renderer.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/scene.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

using test::ErrorOf;

TEST(TumTrajectory, ReadsPosesSkippingCommentsAndNormalisingQuaternions) {
  test::ScratchDir dir;
  const std::string file = dir.Write("t.tum",
                                     "# t x y z qx qy qz qw\n"
                                     "0.5 1 2 0.13 0 0 0 2\n"
                                     "\n"
                                     "1.5 -3.25 4 0.2 0 0 0.7071067811865476 0.7071067811865476\n");
  const std::vector<TumPose> poses = ReadTumTrajectory(file);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].t, 0.5);
  EXPECT_EQ(poses[0].p, Eigen::Vector3d(1, 2, 0.13));
  EXPECT_NEAR(poses[0].q.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  EXPECT_EQ(poses[1].p, Eigen::Vector3d(-3.25, 4, 0.2));
  EXPECT_NEAR(poses[1].q.norm(), 1.0, 1e-12);
  EXPECT_NEAR((poses[1].q * Eigen::Vector3d::UnitX()).y(), 1.0, 1e-12);  // yaw 90 degrees
}

TEST(TumTrajectory, RefusesWhatIsNotATrajectoryNamingTheLine) {
  test::ScratchDir dir;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0\n", "t.tum:2: 7 numbers; a TUM line is t x y z qx qy qz qw"},
      {"0 0 0 0 0 0 0 1\n1 nan 0 0 0 0 0 1\n", "t.tum:2: 'nan' is not a finite number"},
      {"0 0 0 0 0 0 0 0\n", "t.tum:1: the quaternion is zero"},
      {"1 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n", "t.tum:2: time 1 does not increase"},
      {"# nothing\n", "t.tum: no pose"},
  };
  for (const auto& [text, expected] : bad) {
    const std::string file = dir.Write("t.tum", text);
    const std::string e = ErrorOf<core::InputError>([&] { ReadTumTrajectory(file); });
    EXPECT_NE(e.find(expected), std::string::npos) << e;
  }
  const std::string none = ErrorOf<core::InputError>([&] { ReadTumTrajectory(dir.Path("no")); });
  EXPECT_NE(none.find("file not found"), std::string::npos) << none;
}

bool EglOpens() {
  try {
    render::Renderer probe(16, 16);
    return true;
  } catch (const render::RenderError&) {
    return false;
  }
}

// Whether any pixel within `r` of `px` passes `test`.
template <typename Test>
bool Near(const render::Image& image, const Eigen::Vector3f& px, int r, Test test) {
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int x = static_cast<int>(px.x()) + dx, y = static_cast<int>(px.y()) + dy;
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && test(image.At(x, y))) {
        return true;
      }
    }
  }
  return false;
}

bool Orange(const std::uint8_t* p) { return p[0] > 200 && p[1] > 50 && p[1] < 130 && p[2] < 60; }
bool Yellow(const std::uint8_t* p) { return p[0] > 150 && p[1] > 140 && p[2] < 60; }

TEST(Snapshot, DrawsATrajectoryAsATrailWithTheRobotAtItsEnd) {
  if (!EglOpens()) GTEST_SKIP() << "no EGL display can be opened on this machine";
  test::ScratchDir dir;
  std::ofstream tum(dir.Path("trajectory.tum"));
  for (int i = 0; i <= 20; ++i) tum << i << " " << i - 10 << " -10 0.13 0 0 0 1\n";
  tum.close();
  SnapshotSpec s;
  s.world = test::SourcePath("worlds/flat.yaml");
  s.trajectory = dir.Path("trajectory.tum");
  s.camera = "top";
  s.width = 640;
  s.height = 480;
  s.out = dir.Path("shot.png");
  const SnapshotSummary summary = RenderSnapshot(s);
  EXPECT_TRUE(summary.note.empty()) << summary.note;
  const render::Image image = render::ReadPng(s.out);
  const sim::WorldSpec spec = sim::LoadWorldSpec(s.world);
  const render::Camera camera =
      MakeCamera("top", spec, Eigen::Isometry3d::Identity(), s.width, s.height);
  EXPECT_TRUE(Near(image, camera.Project({-5.0f, -10.0f, 0.18f}), 2, Orange)) << "the trail";
  EXPECT_TRUE(Near(image, camera.Project({9.8f, -10.0f, 0.38f}), 2, Yellow)) << "robot at its end";
  EXPECT_FALSE(Near(image, camera.Project({0.0f, 0.0f, 0.38f}), 4, Yellow)) << "not at the spawn";
}

TEST(Snapshot, APoseInsideAnObjectIsDrawnThereWithANote) {
  if (!EglOpens()) GTEST_SKIP() << "no EGL display can be opened on this machine";
  test::ScratchDir dir;
  SnapshotSpec s;
  s.world = test::SourcePath("worlds/valley.yaml");
  s.pose = core::Pose2{5.0, -6.0, 0.0};  // oak_1's trunk
  s.width = 64;
  s.height = 48;
  s.out = dir.Path("tree.png");
  const SnapshotSummary summary = RenderSnapshot(s);
  EXPECT_NE(summary.note.find("at (5, -6) the robot overlaps object 'oak_1'"), std::string::npos)
      << summary.note;
  EXPECT_TRUE(std::filesystem::exists(s.out));
  // The world's own spawn inside an object stays an error of the world file.
  const std::string world = dir.Write("boxed.yaml",
                                      "terrain:\n  plane: {size: [40, 40]}\n"
                                      "objects:\n  - {name: crate, type: box, position: [0, 0, 0],"
                                      " size: [3, 3, 2]}\n"
                                      "region:\n  disc: {center: [0, 0], radius: 15}\n");
  s.world = world;
  s.pose.reset();
  s.out = dir.Path("boxed.png");
  const std::string e = ErrorOf<sim::SpawnError>([&] { RenderSnapshot(s); });
  EXPECT_NE(e.find("overlaps object 'crate'"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(s.out));
}

TEST(Snapshot, TheCourseCameraFramesThePathAndTheTrail) {
  if (!EglOpens()) GTEST_SKIP() << "no EGL display can be opened on this machine";
  test::ScratchDir dir;
  // A 2 m square course near a corner of the flat world's 40 m region, and a trail along it.
  const std::string course = dir.Write("course.csv", "x,y\n10,10\n12,10\n12,12\n10,12\n");
  std::ofstream tum(dir.Path("trajectory.tum"));
  for (int i = 0; i <= 10; ++i) tum << i << " " << 10 + 0.2 * i << " 10.1 0.13 0 0 0 1\n";
  tum.close();
  SnapshotSpec s;
  s.world = test::SourcePath("worlds/flat.yaml");
  s.path = course;
  s.trajectory = dir.Path("trajectory.tum");
  s.camera = "course";
  s.width = 400;
  s.height = 300;
  s.out = dir.Path("course.png");
  RenderSnapshot(s);
  const render::Image image = render::ReadPng(s.out);
  // Framed on x, y in [9, 13]: the trail's middle (11, 10.1) lands left of the image's centre
  // and low, where the region's top camera would put all of it in a few pixels.
  const render::Camera camera = TopCamera({9.0, 9.0}, {13.0, 13.0}, 0.13f, s.width, s.height);
  const Eigen::Vector3f middle = camera.Project({11.0f, 10.1f, 0.18f});
  EXPECT_NEAR(middle.x(), 200.0f, 5.0f);
  EXPECT_GT(middle.y(), 200.0f);
  EXPECT_TRUE(Near(image, middle, 3, Orange)) << "the trail, framed on the course";
  const sim::WorldSpec spec = sim::LoadWorldSpec(s.world);
  const render::Camera region =
      MakeCamera("top", spec, Eigen::Isometry3d::Identity(), s.width, s.height);
  const Eigen::Vector3f a = region.Project({10.0f, 10.0f, 0.0f});
  const Eigen::Vector3f b = region.Project({12.0f, 10.0f, 0.0f});
  EXPECT_LT(b.x() - a.x(), 0.1f * (camera.Project({12.0f, 10.0f, 0.0f}).x() -
                                   camera.Project({10.0f, 10.0f, 0.0f}).x()));
}

TEST(Snapshot, TheCourseCameraWantsAPathOrATrajectory) {
  test::ScratchDir dir;
  SnapshotSpec s;
  s.world = test::SourcePath("worlds/flat.yaml");
  s.camera = "course";
  s.out = dir.Path("course.png");
  const std::string e = ErrorOf<core::InputError>([&] { RenderSnapshot(s); });
  EXPECT_NE(e.find("--camera course frames the --path and the --trajectory"), std::string::npos)
      << e;
  EXPECT_FALSE(std::filesystem::exists(s.out));
}

}  // namespace
}  // namespace autoscan::trial
