#pragma once
/// What a frame draws: plain data, world frame, metres.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace autoscan::render {

/// A triangle mesh with one colour, drawn lit and flat-shaded.
struct MeshItem {
  std::vector<Eigen::Vector3f> vertices;                   // [m]
  std::vector<std::array<std::uint32_t, 3>> triangles;     // counter-clockwise seen from outside
  Eigen::Vector3f rgb = {0.7f, 0.7f, 0.7f};                // colour in [0, 1]
  Eigen::Isometry3f X_WM = Eigen::Isometry3f::Identity();  // mesh pose in the world
};

/// Points with a colour each, drawn unlit.
struct PointItem {
  std::vector<Eigen::Vector3f> positions;  // [m]
  std::vector<Eigen::Vector3f> colors;     // in [0, 1], one per position
  float size_px = 2.0f;                    // point diameter [px]
};

/// A connected line through points, one colour.
struct LineItem {
  std::vector<Eigen::Vector3f> points;  // [m]
  Eigen::Vector3f rgb = {1.0f, 1.0f, 1.0f};
  float width_px = 2.0f;  // line width [px]
};

/// A marker (a visit site, a goal): a lit diamond centred on `position`.
struct MarkerItem {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // [m]
  Eigen::Vector3f rgb = {1.0f, 0.85f, 0.1f};
  float radius = 0.4f;  // half the diamond's height and width [m]
};

struct Scene {
  std::vector<MeshItem> meshes;
  std::vector<PointItem> points;
  std::vector<LineItem> lines;
  std::vector<MarkerItem> markers;
  std::vector<std::string> overlay;             // text lines drawn in the top-left corner
  Eigen::Vector3f sky = {0.62f, 0.76f, 0.92f};  // background colour
  Eigen::Vector3f sun = Eigen::Vector3f(0.4f, 0.3f, 0.85f).normalized();  // towards the sun
};

/// A pinhole or orthographic camera. REP-103 world; the image's x to the right, y down.
struct Camera {
  Eigen::Vector3f eye = {-8.0f, 0.0f, 4.0f};    // [m]
  Eigen::Vector3f target = {0.0f, 0.0f, 0.0f};  // [m]
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  float fov_y = 0.9f;  // vertical field of view [rad], perspective only
  bool orthographic = false;
  float ortho_height = 50.0f;                    // visible height [m], orthographic only
  float near_plane = 0.1f, far_plane = 1000.0f;  // [m]
  int width = 1280, height = 720;                // [px]

  /// Projection times view (OpenGL clip space).
  Eigen::Matrix4f ViewProjection() const;
  /// Pixel (x right, y down, from the top-left corner) of a world point; z <= 0 behind.
  Eigen::Vector3f Project(const Eigen::Vector3f& p_W) const;
};

}  // namespace autoscan::render
