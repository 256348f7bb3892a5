#include "autoscan/sim/point_cloud_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/field_cloud.h"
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

// As PCL keeps it: VIEWPOINT is the acquisition pose and the points stay as stored, unless the
// reader is asked to place them by it.
TEST(PointCloudIo, PcdKeepsItsViewpointAndPlacesByItWhenAsked) {
  test::ScratchDir dir;
  const Eigen::Isometry3d X_WL =
      Eigen::Translation3d(5, -2, 1) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  WriteScan(TwoPoints(), dir.Path("s.pcd"), ScanFrame::kSensor, X_WL);
  const FieldCloud stored = ReadCloudFile(dir.Path("s.pcd"));
  ASSERT_EQ(stored.points.size(), 2u);
  EXPECT_EQ(stored.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_LT((stored.viewpoint.matrix() - X_WL.matrix()).norm(), 1e-6);
  const FieldCloud placed =
      ReadCloudFile(dir.Path("s.pcd"), {.origin = std::nullopt, .apply_viewpoint = true});
  const Eigen::Vector3f expected = (X_WL * Eigen::Vector3d(1, 2, 3)).cast<float>();
  EXPECT_LT((placed.points[0] - expected).norm(), 1e-5f);
  EXPECT_TRUE(placed.viewpoint.isApprox(Eigen::Isometry3d::Identity()));
  std::vector<std::string> names;
  for (const CloudField& f : placed.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"intensity", "ring", "time", "label"}));
  EXPECT_EQ(placed.Find("ring")->type, (FieldType{'U', 2, 1}));
  EXPECT_EQ(placed.Floats("ring"), (std::vector<float>{7, 39}));
  EXPECT_EQ(placed.Floats("label")[0], static_cast<float>(SemanticClass::kBuilding));
  EXPECT_NEAR(placed.Find("time")->values[1], 0.025, 1e-12);
  const std::string e = test::ErrorOf<InputError>([&] { placed.Floats("confidence"); });
  EXPECT_NE(e.find("it has x, y, z, intensity, ring"), std::string::npos) << e;
  // The header says what the file holds.
  EXPECT_NE(Read(dir.Path("s.pcd")).find("sensor frame, VIEWPOINT the sensor pose"),
            std::string::npos);
}

TEST(PointCloudIo, AsciiPcdAndBrokenFiles) {
  test::ScratchDir dir;
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.Path(name)) << text;
    return dir.Path(name);
  };
  const std::string ascii =
      write("a.pcd",
            "VERSION 0.7\nFIELDS x y z confidence\nSIZE 4 4 4 4\nTYPE F F F F\n"
            "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3 0.5\n4 5 6 0.25\n");
  const FieldCloud cloud = ReadCloudFile(ascii);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(cloud.Floats("confidence"), (std::vector<float>{0.5f, 0.25f}));
  const auto error_of = [](const std::string& path) {
    return test::ErrorOf<InputError>([&] { ReadCloudFile(path); });
  };
  EXPECT_NE(error_of(dir.Path("missing.pcd")).find("not found"), std::string::npos);
  EXPECT_NE(error_of(write("n.pcd", "# a comment\n")).find("no DATA line"), std::string::npos);
  // Found by fuzzing (fuzz/corpus/pcd/finding-mangled-header-line.pcd): PCL's reader stops its
  // header at a line it does not know and then crashed reading the data.
  EXPECT_NE(error_of(write("h.pcd", "VERSION 0.7\nFIELDS x y z\nVERSxON 0.7\nDATA ascii\n"))
                .find("h.pcd:3: 'VERSxON' is not a PCD header line"),
            std::string::npos);
  EXPECT_NE(error_of(write("hello.pcd", "hello\n")).find("'hello' is not a PCD header line"),
            std::string::npos);
  // Found by fuzzing (finding-blank-header-line.pcd): a header line of blanks crashed PCL's
  // reader; an empty one it skips.
  EXPECT_NE(error_of(write("b.pcd",
                           "FIELDS x y z\n \t\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\n"
                           "DATA ascii\n1 2 3\n"))
                .find("b.pcd:2: a PCD header line holds only blanks"),
            std::string::npos);
  EXPECT_NE(error_of(write("cr.pcd",
                           "FIELDS x y z\n\r\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\n"
                           "DATA ascii\n1 2 3\n"))
                .find("cr.pcd:2: a PCD header line holds only blanks"),
            std::string::npos);
  EXPECT_EQ(ReadCloudFile(write("empty_line.pcd",
                                "FIELDS x y z\n\nSIZE 4 4 4\nTYPE F F F\n"
                                "POINTS 1\nDATA ascii\n1 2 3\n"))
                .points.size(),
            1u);
  // Found by fuzzing (finding-vertical-tab.pcd): "DATA\vascii" is one word to PCL, which then
  // threw std::out_of_range from its header reader (exit 1).
  EXPECT_NE(error_of(write("vt.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA\vascii\n"
                           "1 2 3\n"))
                .find("vt.pcd:5: a PCD header line holds a control character (byte 11)"),
            std::string::npos);
  // Found by fuzzing (finding-fields-line-in-the-data.pcd): PCL parses a header line after DATA
  // (past empty lines and comments), and a FIELDS line without names there crashed it.
  for (const std::string after : {"COLUMNS", "\n#c\nFIELDS", "  SIZE 4"}) {
    const std::string file = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary\n" +
                             after + std::string(12, '\0');
    EXPECT_NE(error_of(write("d.pcd", file)).find("which PCL's reader takes for a header line"),
              std::string::npos)
        << after;
  }
  // Found by fuzzing (finding-count-beyond-int.pcd): PCL reads COUNT into an int, and
  // 199999999999 sized the cloud by what it wrapped to (2 GB).
  for (const std::string count : {"199999999999", "0", "-1", "1.5", "x"}) {
    const std::string file = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT " + count +
                             " 1 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
    EXPECT_NE(
        error_of(write("n.pcd", file))
            .find("n.pcd:4: COUNT '" + count + "' is not a whole number from 1 to 2147483647"),
        std::string::npos)
        << count;
  }
  // Found by fuzzing (finding-points-of-120-digits.pcd): PCL's header reader threw on a POINTS
  // beyond an int, which autoscan's check had passed over.
  EXPECT_NE(error_of(write("p.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS " +
                                        std::string(120, '1') + "\nDATA ascii\n"))
                .find("p.pcd:5: POINTS '1111"),
            std::string::npos);
  EXPECT_NE(error_of(write("w2.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0 1 0\nPOINTS "
                           "0\nDATA ascii\n"))
                .find("w2.pcd:4: WIDTH needs one whole number (it has 3)"),
            std::string::npos);
  // Data that only looks like text is read.
  EXPECT_EQ(ReadCloudFile(write("t.pcd",
                                "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA "
                                "binary\nXFIELDS00000\n"))
                .points.size(),
            1u);
  EXPECT_NE(error_of(write("c.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA "
                           "ascii\n1 2 3\n4 5\n"))
                .find("point 1 field z is missing"),
            std::string::npos);
  EXPECT_NE(error_of(write("w.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA "
                           "ascii\n1 2 3\n4 5 abc\n"))
                .find("point 1 field z: 'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(write("s.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA "
                           "binary\n123"))
                .find("shorter than its POINTS 2"),
            std::string::npos);
  // A count beyond what the file holds is refused before anything is sized by it; one beyond
  // what PCL reads, by its line.
  EXPECT_NE(error_of(write("big2.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2000000000\n"
                           "HEIGHT 1\nPOINTS 2000000000\nDATA binary\n1 2 3\n"))
                .find("shorter than its POINTS 2000000000"),
            std::string::npos);
  for (const std::string data : {"binary", "ascii"}) {
    EXPECT_NE(error_of(write("big.pcd",
                             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 16000000000000000000\n"
                             "HEIGHT 1\nPOINTS 16000000000000000000\nDATA " +
                                 data + "\n1 2 3\n"))
                  .find("big.pcd:4: WIDTH '16000000000000000000' is not a whole number from 0 "
                        "to 2147483647"),
              std::string::npos)
        << data;
  }
  // The last ascii value may end the file.
  EXPECT_EQ(ReadCloudFile(
                write("e.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n7 8 9"))
                .points[0],
            Eigen::Vector3f(7, 8, 9));
  // x y z may come in any order, among other fields.
  EXPECT_EQ(ReadCloudFile(write("z.pcd",
                                "FIELDS i y x z\nSIZE 4 4 4 4\nTYPE F F F F\nPOINTS 1\nDATA "
                                "ascii\n9 2 1 3\n"))
                .points[0],
            Eigen::Vector3f(1, 2, 3));
  EXPECT_NE(
      error_of(write("n3.pcd", "FIELDS x y i\nSIZE 4 4 4\nTYPE F F F\nPOINTS 0\nDATA ascii\n"))
          .find("needs fields x, y and z"),
      std::string::npos);
  EXPECT_NE(error_of(write("l.pcd",
                           "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 0\nDATA "
                           "zipped\n"))
                .find("DATA 'zipped' is not an encoding PCD has"),
            std::string::npos);
  EXPECT_NE(error_of(write("t.pcd", "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nPOINTS 0\nDATA ascii\n"))
                .find("field z (TYPE F, SIZE 3, COUNT 1) is not a PCD type"),
            std::string::npos);
}

// Found while writing the fuzz targets (replayed from fuzz/corpus/ply/finding-*): a PLY count was
// PCL's to size its cloud by, and a lying one ended in std::bad_alloc (exit 1).
TEST(PointCloudIo, APlyCountBeyondTheFileIsRefusedBeforeAnythingIsSized) {
  test::ScratchDir dir;
  const auto error_of = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.Path(name), std::ios::binary) << text;
    return test::ErrorOf<InputError>([&] { ReadCloudFile(dir.Path(name)); });
  };
  const std::string vertex = "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (const std::string format : {"ascii", "binary_little_endian"}) {
    const std::string e =
        error_of("v.ply", "ply\nformat " + format + " 1.0\nelement vertex 4000000000\n" + vertex +
                              "1 2 3\n");
    EXPECT_NE(e.find("v.ply:3: PLY element 'vertex' says 4000000000 records, more than the 6 "
                     "bytes after the header can hold"),
              std::string::npos)
        << e;
  }
  EXPECT_NE(
      error_of("h.ply", "ply\nformat ascii 1.0\nelement vertex 18446744073709551616\n" + vertex)
          .find("says 18446744073709551615 records"),
      std::string::npos);
  EXPECT_NE(error_of("n.ply", "ply\nformat ascii 1.0\nelement vertex -1\n" + vertex)
                .find("has count '-1'"),
            std::string::npos);
  EXPECT_NE(error_of("e.ply", "ply\nformat ascii 1.0\nelement vertex 1\n").find("no end_header"),
            std::string::npos);
  // Found by fuzzing (finding-records-without-properties.ply): PCL's parser looped over the
  // records of an element without properties, for ever at a count of 2^64 - 1.
  EXPECT_NE(error_of("p.ply",
                     "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\n"
                     "end_header\n")
                .find("p.ply:3: PLY element 'vertex' has 18446744073709551615 records but no "
                      "properties"),
            std::string::npos);
  EXPECT_NE(error_of("k.ply", "ply\nformat ascii 1.0\nelement vertex 1\npropet z\nend_header\n")
                .find("k.ply:4: 'propet' is not a PLY header line"),
            std::string::npos);
  // Counts that fit read as before.
  std::ofstream(dir.Path("ok.ply")) << "ply\nformat ascii 1.0\nelement vertex 2\n"
                                    << vertex << "1 2 3\n4 5 6\n";
  EXPECT_EQ(ReadCloudFile(dir.Path("ok.ply")).points.size(), 2u);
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
