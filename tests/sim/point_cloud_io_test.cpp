#include "autoscan/sim/point_cloud_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

LidarScan TwoPoints() {
  LidarScan scan;
  scan.start_time = 10.0;
  LidarPoint a;
  a.p_L = {1.0f, 2.0f, 3.0f};
  a.p_W = {11.0f, 12.0f, 13.0f};
  a.intensity = 0.5f;
  a.ring = 7;
  a.time = 10.025;
  a.label = SemanticClass::kBuilding;
  LidarPoint b = a;
  b.p_L = {-1.0f, 0.0f, 0.25f};
  b.ring = 39;
  scan.points = {a, b};
  return scan;
}

// Record layout shared by PCD and PLY: x y z intensity (4 x F4), ring (U2), time (F8), label (U1).
constexpr std::size_t kRecordBytes = 4 * 4 + 2 + 8 + 1;

TEST(PointCloudIo, PcdHasAHeaderAndPackedRecords) {
  test::ScratchDir dir;
  WriteScan(TwoPoints(), dir.Path("s.pcd"), ScanFrame::kSensor, Eigen::Isometry3d::Identity());
  const std::string data = Read(dir.Path("s.pcd"));
  const std::size_t body = data.find("DATA binary\n") + std::strlen("DATA binary\n");
  ASSERT_NE(body, std::string::npos);
  EXPECT_NE(data.find("FIELDS x y z intensity ring time label\n"), std::string::npos);
  EXPECT_NE(data.find("POINTS 2\n"), std::string::npos);
  ASSERT_EQ(data.size() - body, 2 * kRecordBytes);
  float x = 0;
  std::uint16_t ring = 0;
  double t = 0;
  std::memcpy(&x, data.data() + body, 4);
  std::memcpy(&ring, data.data() + body + kRecordBytes + 16, 2);
  std::memcpy(&t, data.data() + body + 18, 8);
  EXPECT_EQ(x, 1.0f);            // sensor frame
  EXPECT_EQ(ring, 39);           // second point
  EXPECT_NEAR(t, 0.025, 1e-12);  // relative to the scan start
  EXPECT_EQ(static_cast<std::uint8_t>(data[body + 26]),
            static_cast<std::uint8_t>(SemanticClass::kBuilding));
}

TEST(PointCloudIo, PlyAndKittiBinLayouts) {
  test::ScratchDir dir;
  WriteScan(TwoPoints(), dir.Path("s.ply"), ScanFrame::kWorld, Eigen::Isometry3d::Identity());
  const std::string ply = Read(dir.Path("s.ply"));
  const std::size_t body = ply.find("end_header\n") + std::strlen("end_header\n");
  EXPECT_NE(ply.find("element vertex 2\n"), std::string::npos);
  EXPECT_EQ(ply.size() - body, 2 * kRecordBytes);
  float x = 0;
  std::memcpy(&x, ply.data() + body, 4);
  EXPECT_EQ(x, 11.0f);  // world frame
  WriteScan(TwoPoints(), dir.Path("s.bin"), ScanFrame::kSensor, Eigen::Isometry3d::Identity());
  const std::string bin = Read(dir.Path("s.bin"));
  ASSERT_EQ(bin.size(), 2u * 16u);  // KITTI: x y z intensity, float32
  float v[4];
  std::memcpy(v, bin.data() + 16, sizeof v);
  EXPECT_EQ(v[0], -1.0f);
  EXPECT_EQ(v[2], 0.25f);
  EXPECT_EQ(v[3], 0.5f);
}

TEST(PointCloudIo, UnknownExtensionIsAnInputError) {
  test::ScratchDir dir;
  const std::string e = test::ErrorOf<InputError>([&] {
    WriteScan(TwoPoints(), dir.Path("s.xyz"), ScanFrame::kSensor, Eigen::Isometry3d::Identity());
  });
  EXPECT_NE(e.find("use .pcd, .ply or .bin"), std::string::npos) << e;
  EXPECT_FALSE(std::filesystem::exists(dir.Path("s.xyz")));
}

}  // namespace
}  // namespace autoscan::sim
