#pragma once
// The autoscan subcommands. Each returns the process exit code and throws core::InputError for
// bad input (the caller prints it and exits with 2).

#include <string>

#include "autoscan/planner/fractal.h"
#include "autoscan/planner/ground.h"
#include "autoscan/planner/guidance.h"
#include "autoscan/planner/tracker.h"
#include "autoscan/render/display_cloud.h"
#include "autoscan/sim/lidar_spec.h"
#include "autoscan/sim/world_spec.h"

namespace autoscan::app {

struct TrackOptions {
  std::string world;
  std::string path;    // CSV with x,y[,z] columns; the robot starts on its first point
  std::string out;     // output folder
  bool force = false;  // replace a non-empty output folder
  bool quiet = false;
  double timeout = 300.0;  // simulated seconds before giving up
  double rate = 50.0;      // tracker rate [Hz]
  planner::TrackerParams tracker;
};
int RunTrack(const TrackOptions& options);

struct CloudOptions {
  std::string action;     // ground, visibility, fractal or guidance
  std::string in, out;    // input cloud (.pcd, .ply, .bin, .xyz), output PCD
  std::string viewpoint;  // x,y,z: visibility (required), guidance (default: the robot)
  std::string robot;      // x,y,z: guidance
  std::string history;    // past viewpoints "x,y,z;x,y,z": guidance
  std::string sites;      // guidance: sites CSV to write
  planner::GroundParams ground;
  planner::VisibilityParams visibility;
  planner::FractalParams fractal;
  planner::GuidanceParams guidance;
  planner::SiteParams site;
};
int RunCloud(const CloudOptions& options);

struct DriveOptions {
  std::string world;               // world YAML file
  std::string course;              // "v,w,seconds;..."
  std::string out;                 // output folder
  double log_hz = 50.0;            // timeline rows per simulated second, (0, physics rate]
  bool force = false;              // replace a non-empty output folder
  bool quiet = false;              // no progress on stderr
  std::string scans;               // folder for one PCD per LiDAR revolution; empty: no LiDAR
  std::string sensor;              // sensor spec override for --scans
  int threads = 0;                 // ray-casting threads, 0 = every core
  std::string video;               // MP4 of the drive; empty: none
  int fps = 10;                    // video frames per simulated second
  std::string camera = "chase";    // chase, top or orbit
  int width = 1280, height = 720;  // video and snapshot size [px]
  double snapshot_every = 0.0;     // PNG into DIR/snapshots every so many simulated seconds
  std::size_t display_points =
      render::DisplayCloudParams{}.budget;  // points drawn per frame, at most
  bool no_overlay = false;                  // leave the text panel out of frames
};
int RunDrive(const DriveOptions& options);

struct WorldCheckOptions {
  std::string world;
  bool spawn = true;  // also spawn and settle the robot
};
int RunWorldCheck(const WorldCheckOptions& options);

struct BenchPhysicsOptions {
  std::string world;      // default: worlds/hills.yaml in the data folder
  int runs = 5;           // repetitions, the median is reported
  double seconds = 30.0;  // simulated seconds per run
  std::string json;       // optional JSON report file
};
int RunBenchPhysics(const BenchPhysicsOptions& options);

struct CalibrateOptions {
  std::string world;
  double wheel_speed = 1.0;  // wheel surface speed during the turn [m/s]
  double seconds = 6.0;      // measured turning time [s]
};
int RunCalibrate(const CalibrateOptions& options);

struct ScanOptions {
  std::string world;
  std::string pose;              // "x,y,yaw_deg"
  std::string sensor;            // spec name or file; default: the world's
  std::string out;               // .pcd, .ply or .bin
  std::string frame = "sensor";  // coordinates written: sensor or world
  int threads = 0;               // ray-casting threads, 0 = every core
};
int RunScan(const ScanOptions& options);

struct RenderOptions {
  std::string world;
  std::string pose;              // "x,y,yaw_deg"; default: the world's spawn
  std::string camera = "chase";  // chase, top or orbit
  std::string cloud;             // optional PCD file to draw
  bool scan = false;             // take one LiDAR sweep from the pose and draw it
  std::string color = "height";  // height, label or a scalar field (a PCD field, or intensity)
  std::string path;              // optional path CSV (x,y[,z]; latest t) drawn as a line
  std::string sites;             // optional sites CSV (x,y[,z,tau,kind]) drawn as markers
  bool overlay = false;          // text panel with the world, sim time and counts
  std::string out;               // PNG file
  int width = 1280;              // [px]
  int height = 720;              // [px]
};
int RunRender(const RenderOptions& options);

struct BenchRenderOptions {
  int frames = 9;  // timed frames per case; the median is reported
  std::size_t display_points = render::DisplayCloudParams{}.budget;  // display cloud budget
};
int RunBenchRender(const BenchRenderOptions& options);

struct BenchPlannerOptions {
  std::string world;  // default: worlds/valley.yaml in the data folder
  // The scripted drive whose scans are replayed: the demo's loop on the default world.
  std::string course = "0.8,0,5;0.8,-0.2,15.7;0.8,0,10;0.8,-0.2,15.7;0.8,0,5;0,0.8,4;0,0,1";
  double plan_every = 2.0;   // simulated seconds between planning cycles
  bool closed_loop = false;  // drive along the plans with the tracker instead of the script
  double seconds = 90.0;     // simulated seconds of a closed-loop drive
  int threads = 1;           // the planner's threads (PlannerParams::threads)
  std::string json;          // optional JSON report file
  bool quiet = false;        // no per-cycle lines on stderr
};
int RunBenchPlanner(const BenchPlannerOptions& options);

struct BenchLidarOptions {
  int revolutions = 5;  // timed revolutions per configuration; the median is reported
  std::string json;     // optional JSON report file
  std::string world;    // a world file to cast in, from its spawn point; empty: the built-in scene
};
int RunBenchLidar(const BenchLidarOptions& options);

/// The world's sensor spec, or `override_name` (a preset or a .yaml file) when not empty.
sim::LidarSpec SensorFor(const sim::WorldSpec& spec, const std::string& override_name);

int RunMeshTerrain(const std::string& world, const std::string& out);
int RunMeshHusky(const std::string& out_dir);

/// "autoscan 0.1.0".
std::string VersionString();

}  // namespace autoscan::app
