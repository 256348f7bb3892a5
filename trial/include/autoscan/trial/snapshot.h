#pragma once
/// One off-screen picture of a world with the robot at a pose, and optionally a cloud (a cloud
/// file or a LiDAR sweep from the pose), a path and sites from CSV files and a driven trajectory
/// (TUM): `autoscan render`.

#include <optional>
#include <string>

#include "autoscan/core/pose.h"

namespace autoscan::trial {

struct SnapshotSpec {
  std::string world;                // world file
  std::optional<core::Pose2> pose;  // the robot's pose; default: the trajectory's last pose, else
                                    // the world's spawn
  std::string camera = "chase";     // chase, top, orbit, fixed or course (framed on path, trail)
  std::string cloud;                // optional cloud file to draw (.pcd, .ply, .bin, .xyz)
  bool apply_viewpoint = false;     // place a sensor-frame PCD by its VIEWPOINT
  bool scan = false;                // take one LiDAR sweep from the pose and draw it
  std::string color = "height";     // height, label or a scalar field (a PCD field, intensity)
  std::string path;                 // optional path CSV (x,y[,z]; the latest t) drawn as a line
  std::string sites;                // optional sites CSV (x,y[,z,tau,kind]) drawn as markers
  std::string trajectory;           // optional TUM file (a trial's trajectory.tum): the trail
  bool overlay = false;             // text panel with the world, sim time and counts
  std::string out;                  // PNG file
  int width = 1280, height = 720;   // [px]
};

struct SnapshotSummary {
  std::size_t points = 0;  // cloud points drawn
  double render_ms = 0.0;  // the frame's render time
  std::string renderer;    // the GL renderer that drew it
  std::string note;        // set when the robot overlaps the world at the asked pose
};

/// Draws and writes the PNG. The robot stands settled on the terrain; at a pose that was asked
/// for (`pose`, or the trajectory's end) and overlaps an object or the terrain, it is drawn
/// there unsettled and `note` says so. Throws core::InputError for bad input (checked before EGL
/// and the physics start; the world's own spawn must be clear), render errors when no EGL
/// display opens.
SnapshotSummary RenderSnapshot(const SnapshotSpec& spec);

}  // namespace autoscan::trial
