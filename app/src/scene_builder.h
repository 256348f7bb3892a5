#pragma once
// Turns simulator state into the plain data the renderer draws (the one place that knows both).

#include <string>
#include <vector>

#include "autoscan/render/scene.h"
#include "autoscan/sim/simulation.h"

namespace autoscan::app {

/// Colour of a semantic class for drawing.
Eigen::Vector3f ClassColor(sim::SemanticClass c);

/// Terrain and objects coloured by class (static: build once per world).
std::vector<render::MeshItem> WorldItems(const sim::World& world);

/// The robot from its URDF visuals at its current pose.
void AppendRobot(const sim::Vehicle& vehicle, render::Scene& scene);

/// WorldItems and AppendRobot together.
render::Scene BuildScene(const sim::World& world, const sim::Vehicle& vehicle);

/// Points coloured by height (blue low, red high) over their own z range.
render::PointItem HeightColoredCloud(const std::vector<Eigen::Vector3f>& points_W,
                                     float size_px = 2.0f);

/// Points coloured by their semantic class (a lighter shade of the surface colour).
render::PointItem LabelColoredCloud(const std::vector<Eigen::Vector3f>& points_W,
                                    const std::vector<sim::SemanticClass>& labels,
                                    float size_px = 2.0f);

/// Throws render::RenderInputError unless `name` is one of the cameras MakeCamera knows; used to
/// refuse a bad flag before any work.
void CheckCameraName(const std::string& name);

/// Named cameras: "chase" (behind and above the robot), "top" (orthographic over the scan
/// region), "orbit" (45 degrees off the robot's left rear), "fixed" (the world file's camera).
/// Throws render::RenderInputError for another name or a world without a camera.
render::Camera MakeCamera(const std::string& name, const sim::WorldSpec& spec,
                          const Eigen::Isometry3d& X_WR, int width, int height);

/// Reads the x y z of a binary PCD file (as autoscan writes it). Throws sim::InputError.
std::vector<Eigen::Vector3f> ReadPcdPoints(const std::string& path);

}  // namespace autoscan::app
