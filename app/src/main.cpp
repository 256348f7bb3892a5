// The autoscan command: scripted drives, world checks, benchmarks and mesh tools.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "autoscan/render/render_errors.h"
#include "autoscan/sim/errors.h"
#include "commands.h"

namespace {

/// Exit codes: 0 done, 1 internal failure, 2 bad input (files, flags), 3 run ended early.
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace autoscan::app;
  CLI::App app{"autoscan: a testbed for autonomous outdoor LiDAR scanning (Husky, Bullet, URDF)"};
  app.set_version_flag("--version", VersionString());
  app.require_subcommand(1);
  app.get_formatter()->column_width(34);

  DriveOptions drive;
  CLI::App* drive_cmd = app.add_subcommand(
      "drive", "Drive a scripted course and write trajectory.tum, timeline.csv, metrics.json");
  drive_cmd->add_option("world", drive.world, "World YAML file (see worlds/README.md)")->required();
  drive_cmd->add_option("--cmd", drive.course, "Course as \"v,w,seconds;...\" in m/s, rad/s, s")
      ->required();
  drive_cmd
      ->add_option("--out", drive.out, "Output folder (created; must not exist unless --overwrite)")
      ->required();
  drive_cmd->add_option("--log-hz", drive.log_hz, "Timeline rows per simulated second")
      ->capture_default_str();
  drive_cmd->add_flag("--overwrite", drive.overwrite, "Replace a non-empty output folder");
  drive_cmd->add_flag("--quiet", drive.quiet, "No progress lines on stderr");
  drive_cmd->add_option("--scans", drive.scans,
                        "Also save each LiDAR revolution as a PCD in this folder");
  drive_cmd->add_option("--sensor", drive.sensor,
                        "Sensor preset or spec file for --scans; default: the world's");
  drive_cmd
      ->add_option("--threads", drive.threads, "Ray-casting threads for --scans (0: every core)")
      ->capture_default_str();
  drive_cmd->add_option("--video", drive.video,
                        "Also record an H.264 MP4 of the drive (EGL, off-screen)");
  drive_cmd->add_option("--fps", drive.fps, "Video frames per simulated second")
      ->capture_default_str();
  drive_cmd->add_option("--camera", drive.camera, "Video camera: chase, top, orbit or fixed")
      ->capture_default_str();
  drive_cmd->add_option("--width", drive.width, "Video and snapshot width [px]")
      ->capture_default_str();
  drive_cmd->add_option("--height", drive.height, "Video and snapshot height [px]")
      ->capture_default_str();
  drive_cmd
      ->add_option("--snapshot-every", drive.snapshot_every,
                   "Also save a PNG into DIR/snapshots every so many simulated seconds (0: none)")
      ->capture_default_str();
  drive_cmd
      ->add_option("--display-points", drive.display_points,
                   "Most scanned points drawn per frame (a voxel-thinned display cloud)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}))
      ->capture_default_str();
  drive_cmd->add_flag("--no-overlay", drive.no_overlay,
                      "Leave the text panel (sim time, distance, speed, points) out of frames");

  CLI::App* world_cmd = app.add_subcommand("world", "Inspect world files");
  world_cmd->require_subcommand(1);
  WorldCheckOptions check;
  CLI::App* check_cmd = world_cmd->add_subcommand(
      "check",
      "Validate a world and print its summary (extent, triangles, objects, region, spawn)");
  check_cmd->add_option("world", check.world, "World YAML file")->required();
  bool no_spawn = false;
  check_cmd->add_flag("--no-spawn", no_spawn, "Skip spawning and settling the robot");

  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmarks");
  bench_cmd->require_subcommand(1);
  BenchPhysicsOptions bench;
  CLI::App* physics_cmd = bench_cmd->add_subcommand(
      "physics", "Real-time factor of the Husky driving at the physics rate, one thread");
  physics_cmd->add_option("--world", bench.world, "World YAML file (default: worlds/hills.yaml)");
  physics_cmd->add_option("--runs", bench.runs, "Repetitions; the median is reported")
      ->capture_default_str();
  physics_cmd->add_option("--seconds", bench.seconds, "Simulated seconds per run")
      ->capture_default_str();
  physics_cmd->add_option("--json", bench.json, "Also write the figures to this JSON file");

  BenchLidarOptions bench_lidar;
  CLI::App* lidar_bench_cmd =
      bench_cmd->add_subcommand("lidar",
                                "Ray-casting rate of full Pandar40P revolutions on a 200 x 200 m "
                                "scene, 1 and 2 threads, vs rayTest");
  lidar_bench_cmd
      ->add_option("--revolutions", bench_lidar.revolutions, "Timed revolutions per configuration")
      ->capture_default_str();
  lidar_bench_cmd->add_option("--json", bench_lidar.json,
                              "Also write the figures to this JSON file");

  BenchRenderOptions bench_render;
  CLI::App* render_bench_cmd =
      bench_cmd->add_subcommand("render",
                                "ms per 1280x720 frame of the default world with 0, 100k, 300k and "
                                "1M points, and encode fps");
  render_bench_cmd
      ->add_option("--display-points", bench_render.display_points,
                   "Display cloud budget for the trial-like case")
      ->capture_default_str();
  render_bench_cmd->add_option("--frames", bench_render.frames, "Timed frames per case")
      ->capture_default_str();

  ScanOptions scan;
  CLI::App* scan_cmd = app.add_subcommand(
      "scan", "One LiDAR sweep from a robot pose; writes .pcd, .ply or KITTI .bin");
  scan_cmd->add_option("world", scan.world, "World YAML file")->required();
  scan_cmd->add_option("--pose", scan.pose, "Robot pose x,y,yaw_deg (placed on the terrain)")
      ->required();
  scan_cmd->add_option(
      "--sensor", scan.sensor,
      "Sensor preset (pandar40p, vlp16, paper) or spec file; default: the world's");
  scan_cmd->add_option("--out", scan.out, "Point cloud file: .pcd, .ply or .bin")->required();
  scan_cmd->add_option("--frame", scan.frame, "Coordinates to write: sensor or world")
      ->capture_default_str();
  scan_cmd->add_option("--threads", scan.threads, "Ray-casting threads (0: every core)")
      ->capture_default_str();

  RenderOptions render_opts;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Draw a snapshot of a world with the robot (and a cloud) off-screen: PNG");
  render_cmd->add_option("world", render_opts.world, "World YAML file")->required();
  render_cmd->add_option("--pose", render_opts.pose,
                         "Robot pose x,y,yaw_deg (default: the world's spawn)");
  render_cmd
      ->add_option("--color", render_opts.color,
                   "Cloud colouring: height, label, or a scalar field: a PCD field of --cloud "
                   "(confidence maps [0, 1], others their range) or intensity with --scan")
      ->capture_default_str();
  render_cmd
      ->add_option("--camera", render_opts.camera,
                   "chase, top, orbit or fixed (the world's camera)")
      ->capture_default_str();
  render_cmd->add_option("--cloud", render_opts.cloud,
                         "PCD file to draw (sensor-frame files are placed by their VIEWPOINT)");
  render_cmd->add_flag("--scan", render_opts.scan,
                       "Take one LiDAR sweep from the pose and draw it");
  render_cmd->add_option("--path", render_opts.path,
                         "Path CSV to draw as a line: x,y[,z] columns; with t, the latest plan");
  render_cmd->add_option("--sites", render_opts.sites,
                         "Sites CSV to draw as markers: x,y[,z,tau,kind]; with t, the latest set");
  render_cmd->add_flag("--overlay", render_opts.overlay,
                       "Add a text panel: world, sim time, point and site counts");
  render_cmd->add_option("--out", render_opts.out, "PNG file to write")->required();
  render_cmd->add_option("--width", render_opts.width, "Image width [px]")->capture_default_str();
  render_cmd->add_option("--height", render_opts.height, "Image height [px]")
      ->capture_default_str();

  CalibrateOptions calibrate;
  CLI::App* calibrate_cmd = app.add_subcommand(
      "calibrate", "Measure the effective track width of the skid-steer drive (turn in place)");
  calibrate_cmd
      ->add_option("world", calibrate.world, "World YAML file (flat ground: worlds/flat.yaml)")
      ->required();
  calibrate_cmd->add_option("--wheel-speed", calibrate.wheel_speed, "Wheel surface speed [m/s]")
      ->capture_default_str();
  calibrate_cmd->add_option("--seconds", calibrate.seconds, "Measured turning time [s]")
      ->capture_default_str();

  CLI::App* mesh_cmd =
      app.add_subcommand("mesh", "Mesh tools that make the project's generated meshes");
  mesh_cmd->require_subcommand(1);
  std::string terrain_world, terrain_out, husky_out;
  CLI::App* terrain_cmd =
      mesh_cmd->add_subcommand("terrain", "Write a world's terrain as a Wavefront OBJ file");
  terrain_cmd->add_option("world", terrain_world, "World YAML file")->required();
  terrain_cmd->add_option("--out", terrain_out, "OBJ file to write")->required();
  CLI::App* husky_cmd =
      mesh_cmd->add_subcommand("husky", "Write the project's Husky visual meshes (OBJ)");
  husky_cmd
      ->add_option("--out", husky_out, "Folder for chassis.obj, wheel.obj, mast.obj, lidar.obj")
      ->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "autoscan: error: %s (see autoscan --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    if (*drive_cmd) return RunDrive(drive);
    if (*check_cmd) {
      check.spawn = !no_spawn;
      return RunWorldCheck(check);
    }
    if (*physics_cmd) return RunBenchPhysics(bench);
    if (*lidar_bench_cmd) return RunBenchLidar(bench_lidar);
    if (*render_bench_cmd) return RunBenchRender(bench_render);
    if (*scan_cmd) return RunScan(scan);
    if (*render_cmd) return RunRender(render_opts);
    if (*calibrate_cmd) return RunCalibrate(calibrate);
    if (*terrain_cmd) return RunMeshTerrain(terrain_world, terrain_out);
    if (*husky_cmd) return RunMeshHusky(husky_out);
  } catch (const autoscan::sim::InputError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "autoscan: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const autoscan::render::RenderInputError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "autoscan: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "autoscan: failed: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}
