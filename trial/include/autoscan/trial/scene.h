#pragma once
// Turns simulator state into the plain data the renderer draws (the one place that knows both).

#include <string>
#include <utility>
#include <vector>

#include "autoscan/render/scene.h"
#include "autoscan/sim/simulation.h"

namespace autoscan::trial {

/// Colour of a semantic class for drawing.
Eigen::Vector3f ClassColor(sim::SemanticClass c);

/// Terrain and objects coloured by class (static: build once per world).
std::vector<render::MeshItem> WorldItems(const sim::World& world);

/// Pose of a URDF link in the world as drawn: the robot's pose and the URDF's fixed joints, with
/// wheel links turned by their rolling angle about the robot's y axis (forward roll > 0).
Eigen::Isometry3d DrawnLinkPose(const sim::Vehicle& vehicle, const std::string& link);

/// The robot from its URDF visuals at its current pose, wheels turned by their rolling angle.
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

/// An orthographic camera looking straight down on the x-y box [lo, hi] (and a tenth more around
/// it) from 200 m above height z: the "top" camera over a region, render's "course" camera.
render::Camera TopCamera(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, float z, int width,
                         int height);

/// Named cameras: "chase" (behind and above the robot), "top" (orthographic over the scan
/// region), "orbit" (45 degrees off the robot's left rear), "fixed" (the world file's camera).
/// Throws render::RenderInputError for another name or a world without a camera.
render::Camera MakeCamera(const std::string& name, const sim::WorldSpec& spec,
                          const Eigen::Isometry3d& X_WR, int width, int height);

/// Marker colour of a visit site by kind: BE orange, OA blue, visited grey, else white.
Eigen::Vector3f SiteColor(const std::string& kind);

/// The driven trail: an orange line 5 cm above the robot's root-link positions.
void AppendTrail(const std::vector<Eigen::Vector3f>& root_positions_W, render::Scene& scene);

/// The planned path (a cyan line) and visit sites (diamonds floating 0.8 m above each site).
void AppendPlan(const std::vector<Eigen::Vector3f>& path_W,
                const std::vector<std::pair<Eigen::Vector3f, std::string>>& sites_W,
                render::Scene& scene);

}  // namespace autoscan::trial
