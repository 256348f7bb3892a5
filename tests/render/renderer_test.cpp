// Off-screen rendering against scenes whose pixels are known.

#include "autoscan/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "autoscan/render/render_errors.h"
#include "test_support.h"

namespace autoscan::render {
namespace {

/// Colour tolerance per channel [0-255]: llvmpipe and GPU drivers round differently.
constexpr int kColorTol = 3;
/// Rasterised edges may sit a pixel off the analytic projection.
constexpr float kEdgePx = 2.0f;

std::unique_ptr<Renderer> MakeRenderer(int w, int h) {
  try {
    return std::make_unique<Renderer>(w, h);
  } catch (const RenderInputError&) {
    throw;
  } catch (const RenderError& e) {
    return nullptr;  // no EGL display at all: the caller skips, saying why
  }
}

MeshItem Box(const Eigen::Vector3f& centre, const Eigen::Vector3f& size,
             const Eigen::Vector3f& rgb) {
  MeshItem m;
  const Eigen::Vector3f h = 0.5f * size;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back(centre + Eigen::Vector3f((i & 1) ? h.x() : -h.x(),
                                                     (i & 2) ? h.y() : -h.y(),
                                                     (i & 4) ? h.z() : -h.z()));
  }
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  m.rgb = rgb;
  return m;
}

// A red box 10 m ahead of a camera 1 m above grey ground, sky behind.
struct RedBoxScene {
  Scene scene;
  Camera camera;
  RedBoxScene() {
    scene.meshes.push_back(Box({0, 0, -0.05f}, {200, 200, 0.1f}, {0.5f, 0.5f, 0.5f}));
    scene.meshes.push_back(Box({10, 0, 1}, {2, 2, 2}, {1, 0, 0}));
    camera.eye = {0, 0, 1};
    camera.target = {10, 0, 1};
    camera.width = 320;
    camera.height = 240;
  }
};

TEST(Renderer, RedBoxInFrontOfTheCamera) {
  auto renderer = MakeRenderer(320, 240);
  if (!renderer) GTEST_SKIP() << "no EGL display can be opened on this machine";
  std::printf("renderer: %s\n", renderer->Description().c_str());
  RedBoxScene s;
  const Image image = renderer->Render(s.scene, s.camera);
  ASSERT_EQ(image.width, 320);
  const std::uint8_t* centre = image.At(160, 120);
  EXPECT_GT(centre[0], 100);  // red, lit
  EXPECT_LT(centre[1], 10);
  EXPECT_LT(centre[2], 10);
  const std::uint8_t* corner = image.At(2, 2);  // above the horizon: sky
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(corner[k], std::lround(255 * s.scene.sky[k]), kColorTol) << k;
  const std::uint8_t* ground = image.At(160, 235);  // below the box: grey ground
  EXPECT_NEAR(ground[0], ground[1], kColorTol);
  EXPECT_GT(ground[0], 40);

  // The box's near face spans y in [-1, 1] at x = 9: find its left and right edges on the centre
  // row.
  const float left = s.camera.Project({9, 1, 1}).x(), right = s.camera.Project({9, -1, 1}).x();
  int first = -1, last = -1;
  for (int x = 0; x < image.width; ++x) {
    const std::uint8_t* p = image.At(x, 120);
    if (p[0] > 100 && p[1] < 10) {
      if (first < 0) first = x;
      last = x;
    }
  }
  EXPECT_NEAR(static_cast<float>(first), left, kEdgePx);
  EXPECT_NEAR(static_cast<float>(last + 1), right, kEdgePx);
  const float top = s.camera.Project({9, 0, 2}).y();
  int top_row = -1;
  for (int y = 0; y < image.height && top_row < 0; ++y) {
    if (image.At(160, y)[0] > 100 && image.At(160, y)[1] < 10) top_row = y;
  }
  EXPECT_NEAR(static_cast<float>(top_row), top, kEdgePx);
}

TEST(Renderer, PointsAndLinesAreDrawnUnlit) {
  auto renderer = MakeRenderer(64, 64);
  if (!renderer) GTEST_SKIP() << "no EGL display can be opened on this machine";
  Scene scene;
  PointItem points;
  points.positions = {{10, 0, 0}};
  points.colors = {{0, 1, 0}};
  points.size_px = 9;
  scene.points.push_back(points);
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {10, 0, 0};
  camera.width = camera.height = 64;
  const Image image = renderer->Render(scene, camera);
  const std::uint8_t* p = image.At(32, 32);
  EXPECT_EQ(p[1], 255);  // exactly the point's colour: no shading on points
  EXPECT_EQ(p[0], 0);
}

TEST(Renderer, LinesAndMarkersLandWhereTheyProject) {
  auto renderer = MakeRenderer(160, 120);
  if (!renderer) GTEST_SKIP() << "no EGL display can be opened on this machine";
  Scene scene;
  scene.lines.push_back({{{10, -3, -1}, {10, 3, -1}}, {1, 0, 1}, 3.0f});
  scene.markers.push_back({{10, 2, 1}, {1, 1, 0}, 0.5f});
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.target = {10, 0, 0};
  camera.width = 160;
  camera.height = 120;
  const Image image = renderer->Render(scene, camera);
  // The line: unlit magenta on the row it projects to.
  const Eigen::Vector3f on_line = camera.Project({10, 0, -1});
  const std::uint8_t* l = image.At(std::lround(on_line.x()), std::lround(on_line.y()));
  EXPECT_EQ(l[0], 255);
  EXPECT_EQ(l[1], 0);
  EXPECT_EQ(l[2], 255);
  // The marker: a lit yellow diamond around its projected centre, sky just outside its radius.
  const Eigen::Vector3f centre = camera.Project({10, 2, 1});
  const std::uint8_t* m = image.At(std::lround(centre.x()), std::lround(centre.y()));
  EXPECT_GT(m[0], 60);
  EXPECT_NEAR(m[0], m[1], kColorTol);
  EXPECT_LT(m[2], 10);
  const Eigen::Vector3f outside = camera.Project({10, 2, 1.8f});
  const std::uint8_t* sky = image.At(std::lround(outside.x()), std::lround(outside.y()));
  EXPECT_NEAR(sky[2], std::lround(255 * scene.sky[2]), kColorTol);
}

TEST(Renderer, OverlayTextIsDrawnInTheTopLeftCorner) {
  auto renderer = MakeRenderer(320, 240);
  if (!renderer) GTEST_SKIP() << "no EGL display can be opened on this machine";
  RedBoxScene s;
  const Image plain = renderer->Render(s.scene, s.camera);
  s.scene.overlay = {"T 12.5 S", "DIST 3.0 M"};
  const Image with_text = renderer->Render(s.scene, s.camera);
  int white = 0, changed_outside = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const bool differs = std::memcmp(plain.At(x, y), with_text.At(x, y), 3) != 0;
      const bool in_panel = x < 120 && y < 40;
      if (differs && !in_panel) ++changed_outside;
      if (in_panel && with_text.At(x, y)[0] == 255 && with_text.At(x, y)[2] == 255) ++white;
    }
  }
  EXPECT_GT(white, 50);  // glyph pixels
  EXPECT_EQ(changed_outside, 0);
}

TEST(Renderer, RejectsSizesOutOfRange) {
  EXPECT_THROW(Renderer(0, 100), RenderInputError);
  EXPECT_THROW(Renderer(100, 100000), RenderInputError);
}

TEST(Png, RoundTripKeepsSizeAndPixels) {
  Image image;
  image.width = 7;
  image.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) image.rgb.push_back(static_cast<std::uint8_t>(i * 37));
  test::ScratchDir dir;
  WritePng(image, dir.Path("a.png"), {{"sim_time", "1.25"}});
  const Image back = ReadPng(dir.Path("a.png"));
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_THROW(WritePng(image, "/nonexistent/dir/a.png"), RenderInputError);
  EXPECT_THROW(ReadPng(dir.Path("missing.png")), RenderInputError);
}

}  // namespace
}  // namespace autoscan::render
