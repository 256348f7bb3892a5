#include "autoscan/sim/field_cloud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "autoscan/core/errors.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
void PutBigEndian(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  for (std::size_t k = sizeof(T); k > 0; --k) out.push_back(bytes[k - 1]);
}

std::string WriteText(const test::ScratchDir& dir, const std::string& name,
                      const std::string& content) {
  std::ofstream(dir.Path(name), std::ios::binary) << content;
  return dir.Path(name);
}

float FloatOfBits(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

// Six points as a 3 x 2 organised cloud with a field of every PCD type, one of COUNT 3 and a
// NaN value in a field (not in x y z).
FieldCloud EveryType() {
  FieldCloud c;
  for (int i = 0; i < 6; ++i) c.points.emplace_back(0.5f * i, -1.25f * i, 0.125f + i);
  c.width = 3;
  c.height = 2;
  const auto six = [](double a, double step) {
    std::vector<double> v;
    for (int i = 0; i < 6; ++i) v.push_back(a + step * i);
    return v;
  };
  std::vector<double> f4 = six(0.1f, 0.0);
  f4[2] = std::numeric_limits<double>::quiet_NaN();
  for (double& v : f4) v = static_cast<float>(v);
  c.Set("intensity", {'F', 4, 1}, f4);
  c.Set("time", {'F', 8, 1}, six(1234.000000123, 1e-7));
  c.Set("label", {'U', 1, 1}, six(250, 1));
  c.Set("ring", {'U', 2, 1}, six(65000, 100));
  c.Set("rgba", {'U', 4, 1}, six(4278190335.0, 1));  // 0xFF0000FF + i: not exact in float
  c.Set("offset", {'I', 1, 1}, six(-128, 1));
  c.Set("depth", {'I', 2, 1}, six(-32768, 7));
  c.Set("index", {'I', 4, 1}, six(-2147483647.0, 3));
  c.Set("stamp", {'U', 8, 1}, six(9007199254740000.0, 2));
  c.Set("signed", {'I', 8, 1}, six(-9007199254740000.0, 2));
  std::vector<double> normal;
  for (int i = 0; i < 18; ++i) normal.push_back(static_cast<float>(0.01 * i));
  c.Set("normal", {'F', 4, 3}, normal);
  return c;
}

void ExpectSameValues(const FieldCloud& a, const FieldCloud& b, const std::string& what) {
  ASSERT_EQ(a.points.size(), b.points.size()) << what;
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]) << what;
  ASSERT_EQ(a.fields.size(), b.fields.size()) << what;
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    const CloudField& fa = a.fields[k];
    const CloudField& fb = b.fields[k];
    EXPECT_EQ(fa.name, fb.name) << what;
    EXPECT_EQ(fa.type, fb.type) << what << " " << fa.name;
    ASSERT_EQ(fa.values.size(), fb.values.size()) << what << " " << fa.name;
    for (std::size_t i = 0; i < fa.values.size(); ++i) {
      if (std::isnan(fa.values[i])) {
        EXPECT_TRUE(std::isnan(fb.values[i])) << what << " " << fa.name << " " << i;
      } else {
        EXPECT_EQ(fa.values[i], fb.values[i]) << what << " " << fa.name << " " << i;
      }
    }
  }
}

TEST(FieldCloud, EveryEncodingRoundTripsEveryTypeAndTheLayout) {
  test::ScratchDir dir;
  FieldCloud original = EveryType();
  // A georeferenced acquisition pose: PCL prints VIEWPOINT to 6 digits, autoscan exactly.
  original.viewpoint = Eigen::Translation3d(512345.678901, 4123456.789012, 12.5) *
                       Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.1, 0.2, 1).normalized());
  for (const auto& [encoding, name] : std::vector<std::pair<PcdEncoding, std::string>>{
           {PcdEncoding::kBinary, "binary"},
           {PcdEncoding::kBinaryCompressed, "binary_compressed"},
           {PcdEncoding::kAscii, "ascii"}}) {
    const std::string path = dir.Path(name + ".pcd");
    WriteCloudPcd(original, path, encoding);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("DATA " + name + "\n"), std::string::npos) << name;
    const FieldCloud back = ReadCloudFile(path);
    ExpectSameValues(original, back, name);
    EXPECT_EQ(back.width, 3u) << name;
    EXPECT_EQ(back.height, 2u) << name;
    EXPECT_EQ(back.dropped, 0u) << name;
    EXPECT_FALSE(back.double_xyz) << name;
    EXPECT_EQ(back.viewpoint.translation(), original.viewpoint.translation()) << name;
    EXPECT_LT((back.viewpoint.linear() - original.viewpoint.linear()).norm(), 1e-15) << name;
  }
}

// PCL's PointXYZRGB layout: padding fields "_" and rgb packed in a float's bits.
TEST(FieldCloud, PaddingFieldsAreLeftOutAndPackedColoursKeepTheirBits) {
  test::ScratchDir dir;
  std::string pcd =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z _ rgb _\n"
      "SIZE 4 4 4 1 4 1\nTYPE F F F U F U\nCOUNT 1 1 1 4 1 12\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  const std::uint32_t colours[2] = {0x00FF8000u, 0x000102FFu};
  for (int i = 0; i < 2; ++i) {
    Put(pcd, 1.0f + i);
    Put(pcd, 2.0f);
    Put(pcd, 3.0f);
    pcd.append(4, '\0');
    Put(pcd, FloatOfBits(colours[i]));
    pcd.append(12, '\0');
  }
  const FieldCloud c = ReadCloudFile(WriteText(dir, "rgb.pcd", pcd));
  ASSERT_EQ(c.fields.size(), 1u);
  EXPECT_EQ(c.fields[0].name, "rgb");
  EXPECT_EQ(c.points[1], Eigen::Vector3f(2, 2, 3));
  WriteCloudPcd(c, dir.Path("again.pcd"));
  const FieldCloud again = ReadCloudFile(dir.Path("again.pcd"));
  for (int i = 0; i < 2; ++i) {
    const float rgb = static_cast<float>(again.fields[0].values[i]);
    std::uint32_t bits = 0;
    std::memcpy(&bits, &rgb, 4);
    EXPECT_EQ(bits, colours[i]);
  }
}

TEST(FieldCloud, NanPointsAreDroppedAndCounted) {
  test::ScratchDir dir;
  const std::string path =
      WriteText(dir, "nan.pcd",
                "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
                "WIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n1 2 3 10\nnan nan nan 20\n4 5 6 30\n"
                "7 nan 9 40\n");
  const FieldCloud c = ReadCloudFile(path);
  EXPECT_EQ(c.dropped, 2u);
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(c.Floats("intensity"), (std::vector<float>{10, 30}));
  // The layout no longer holds: written unorganised.
  EXPECT_EQ(c.height, 1u);
  WriteCloudPcd(c, dir.Path("out.pcd"));
  const FieldCloud out = ReadCloudFile(dir.Path("out.pcd"));
  EXPECT_EQ(out.width, 2u);
  EXPECT_EQ(out.height, 1u);
}

// A georeferenced survey (UTM-sized coordinates in double) keeps millimetres through a read and
// a write: float offsets from an origin of its own.
TEST(FieldCloud, LargeCoordinatesKeepMillimetres) {
  test::ScratchDir dir;
  std::string pcd =
      "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "POINTS 3\nDATA binary\n";
  const double xyz[3][3] = {{512345.678, 4123456.789, 312.345},
                            {512395.001, 4123406.002, 318.003},
                            {512301.999, 4123500.5, 299.999}};
  for (const auto& p : xyz) {
    for (const double v : p) Put(pcd, v);
  }
  const std::string path = WriteText(dir, "utm.pcd", pcd);
  const FieldCloud c = ReadCloudFile(path);
  EXPECT_TRUE(c.double_xyz);
  // The centre of the bounds in whole metres.
  EXPECT_EQ(c.origin, Eigen::Vector3d(512349, 4123453, 309));
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((c.Stored(i) - Eigen::Vector3d(xyz[i][0], xyz[i][1], xyz[i][2])).norm(), 1e-5) << i;
  }
  WriteCloudPcd(c, dir.Path("back.pcd"));
  const FieldCloud back = ReadCloudFile(dir.Path("back.pcd"), {.origin = Eigen::Vector3d::Zero()});
  EXPECT_TRUE(back.double_xyz);
  EXPECT_TRUE(back.origin.isZero());
  for (int i = 0; i < 3; ++i) {
    // Read without an origin, float itself is 3 cm coarse out here: the file held double.
    EXPECT_NEAR(back.points[i].x(), xyz[i][0], 0.04) << i;
  }
  const FieldCloud given = ReadCloudFile(path, {.origin = Eigen::Vector3d(512000, 4123000, 0)});
  EXPECT_NEAR(given.points[0].x(), 345.678, 1e-4);
  EXPECT_NEAR(given.points[0].y(), 456.789, 1e-4);
  // A cloud near zero is kept as it is.
  FieldCloud small;
  small.points = {{1, 2, 3}};
  WriteCloudPcd(small, dir.Path("small.pcd"));
  const FieldCloud near = ReadCloudFile(dir.Path("small.pcd"));
  EXPECT_TRUE(near.origin.isZero());
  EXPECT_FALSE(near.double_xyz);
}

std::string PlyHeader(const std::string& format, const std::string& elements,
                      const std::string& newline = "\n") {
  std::string h = "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
  std::string out;
  for (const char ch : h) {
    if (ch == '\n') {
      out += newline;
    } else {
      out += ch;
    }
  }
  return out;
}

TEST(FieldCloud, PlyBigEndianCrlfListsAndElementOrderReadThroughPcl) {
  test::ScratchDir dir;
  const std::string vertex =
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property double time\n";
  std::string be = PlyHeader("binary_big_endian", vertex);
  for (int i = 0; i < 2; ++i) {
    PutBigEndian(be, 1.5f + i);
    PutBigEndian(be, -2.0f);
    PutBigEndian(be, 0.25f);
    PutBigEndian(be, 0.125 * (i + 1));
  }
  const FieldCloud big = ReadCloudFile(WriteText(dir, "be.ply", be));
  ASSERT_EQ(big.points.size(), 2u);
  EXPECT_EQ(big.points[1], Eigen::Vector3f(2.5f, -2.0f, 0.25f));
  EXPECT_EQ(big.Find("time")->values, (std::vector<double>{0.125, 0.25}));
  const FieldCloud crlf = ReadCloudFile(WriteText(
      dir, "crlf.ply",
      PlyHeader("ascii", "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n",
                "\r\n") +
          "1 2 3\r\n4 5 6\r\n"));
  ASSERT_EQ(crlf.points.size(), 2u);
  EXPECT_EQ(crlf.points[1], Eigen::Vector3f(4, 5, 6));
  // Faces first, and a list property among the vertex's: the vertices still read.
  const FieldCloud faces = ReadCloudFile(WriteText(
      dir, "faces.ply",
      PlyHeader("ascii",
                "element face 1\nproperty list uchar int vertex_indices\nelement vertex 3\n"
                "property float x\nproperty float y\nproperty float z\n"
                "property list uchar float extra\nproperty float intensity\n") +
          "3 0 1 2\n1 2 3 2 9 9 0.5\n4 5 6 0 0.25\n7 8 9 1 3 0.125\n"));
  ASSERT_EQ(faces.points.size(), 3u);
  EXPECT_EQ(faces.points[2], Eigen::Vector3f(7, 8, 9));
  EXPECT_EQ(faces.Floats("intensity"), (std::vector<float>{0.5f, 0.25f, 0.125f}));
}

TEST(FieldCloud, KittiAndXyzStillRead) {
  test::ScratchDir dir;
  std::string bin;
  for (const float v : {1.0f, 2.0f, 3.0f, 0.5f}) Put(bin, v);
  const FieldCloud kitti = ReadCloudFile(WriteText(dir, "s.bin", bin));
  EXPECT_EQ(kitti.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(kitti.Floats("intensity"), (std::vector<float>{0.5f}));
  const FieldCloud xyz = ReadCloudFile(WriteText(dir, "s.xyz", "# x y z\n1 2 3 7\n4 5 6\n"));
  EXPECT_EQ(xyz.points.size(), 2u);
  EXPECT_EQ(xyz.points[1], Eigen::Vector3f(4, 5, 6));
  const std::string e = test::ErrorOf<core::InputError>([&] {
    ReadCloudFile(WriteText(dir, "v.ply", "ply\nnot really\n"),
                  {.origin = std::nullopt, .apply_viewpoint = true});
  });
  EXPECT_NE(e.find("only PCD files carry a VIEWPOINT"), std::string::npos) << e;
  const std::string broken = test::ErrorOf<core::InputError>(
      [&] { ReadCloudFile(WriteText(dir, "b.ply", "ply\nformat ascii 1.0\nend\n")); });
  EXPECT_NE(broken.find("b.ply:3: 'end' is not a PLY header line"), std::string::npos) << broken;
  const std::string no_xyz = test::ErrorOf<core::InputError>([&] {
    ReadCloudFile(WriteText(dir, "i.ply",
                            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float i\n"
                            "end_header\n5\n"));
  });
  EXPECT_NE(no_xyz.find("i.ply: the cloud has no field x; it needs x, y and z"), std::string::npos)
      << no_xyz;
}

TEST(FieldCloud, AFailedWriteLeavesNoFile) {
  test::ScratchDir dir;
  for (const PcdEncoding encoding :
       {PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed, PcdEncoding::kAscii}) {
    const std::string path = dir.Path("missing/out.pcd");
    EXPECT_THROW(WriteCloudPcd(EveryType(), path, encoding), core::InputError);
    EXPECT_FALSE(fs::exists(path));
  }
  FieldCloud wrong = EveryType();
  wrong.fields[0].values.pop_back();
  EXPECT_THROW(WriteCloudPcd(wrong, dir.Path("wrong.pcd")), core::Error);
  EXPECT_FALSE(fs::exists(dir.Path("wrong.pcd")));
}

}  // namespace
}  // namespace autoscan::sim
