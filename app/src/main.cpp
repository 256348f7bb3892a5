// The autoscan command: closed-loop trials, scripted drives, world checks, benchmarks and mesh
// tools.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <tuple>
#include <utility>
#include <vector>

#include "autoscan/core/errors.h"
#include "commands.h"
#include "run_cli.h"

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

  RunCli run;
  AddRunCommand(app, run);

  DriveOptions drive;
  CLI::App* drive_cmd = app.add_subcommand(
      "drive", "Drive a scripted course and write trajectory.tum, timeline.csv, metrics.json");
  drive_cmd->add_option("world", drive.world, "World YAML file (see worlds/README.md)")->required();
  drive_cmd->add_option("--cmd", drive.course, "Course as \"v,w,seconds;...\" in m/s, rad/s, s")
      ->required();
  drive_cmd
      ->add_option("--out", drive.out, "Output folder (created; must not exist unless --force)")
      ->required();
  drive_cmd->add_option("--log-hz", drive.log_hz, "Timeline rows per simulated second")
      ->capture_default_str();
  drive_cmd->add_flag("--force,--overwrite", drive.force,
                      "Replace a non-empty output folder (--overwrite: the old name)");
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
  BenchPlannerOptions bench_planner;
  CLI::App* planner_bench_cmd = bench_cmd->add_subcommand(
      "planner", "Per-stage planner time per cycle on scans recorded in the simulator");
  planner_bench_cmd->add_option("--world", bench_planner.world,
                                "World YAML file (default: worlds/valley.yaml)");
  planner_bench_cmd
      ->add_option("--cmd", bench_planner.course,
                   "Scripted drive \"v,w,seconds;...\" whose scans are replayed (default: the "
                   "demo's loop)")
      ->capture_default_str();
  planner_bench_cmd
      ->add_option("--plan-every", bench_planner.plan_every,
                   "Simulated seconds between planning cycles")
      ->capture_default_str();
  planner_bench_cmd->add_option("--json", bench_planner.json,
                                "Also write the figures to this JSON file");
  planner_bench_cmd->add_flag("--quiet", bench_planner.quiet, "No per-cycle lines on stderr");
  planner_bench_cmd->add_flag(
      "--closed-loop", bench_planner.closed_loop,
      "Drive along the plans with the pure-pursuit tracker instead of --cmd");
  planner_bench_cmd
      ->add_option("--seconds", bench_planner.seconds, "Simulated seconds of a closed-loop drive")
      ->capture_default_str();
  planner_bench_cmd
      ->add_option("--threads", bench_planner.threads,
                   "The planner's threads (GHPR, box counting, ground split, path graph); the "
                   "plans are the same whatever their number")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));

  BenchTrialsCli bench_trials;
  AddBenchTrialsCommand(*bench_cmd, bench_trials);

  CLI::App* lidar_bench_cmd =
      bench_cmd->add_subcommand("lidar",
                                "Ray-casting rate of full Pandar40P revolutions on a 200 x 200 m "
                                "scene, 1 and 2 threads, vs rayTest");
  lidar_bench_cmd
      ->add_option("--revolutions", bench_lidar.revolutions, "Timed revolutions per configuration")
      ->capture_default_str();
  lidar_bench_cmd->add_option(
      "--world", bench_lidar.world,
      "Cast in this world, from 1 m above its spawn point, instead of the built-in scene");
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

  TrackOptions track;
  CLI::App* track_cmd = app.add_subcommand(
      "track", "Drive a given path with the pure-pursuit tracker and write its error series");
  track_cmd->add_option("world", track.world, "World YAML file")->required();
  track_cmd
      ->add_option("--path", track.path, "Path CSV (x,y[,z]); the robot starts on its first point")
      ->required();
  track_cmd
      ->add_option("--out", track.out, "Output folder: tracking.csv, trajectory.tum, summary.json")
      ->required();
  track_cmd->add_flag("--force,--overwrite", track.force,
                      "Replace a non-empty output folder (--overwrite: the old name)");
  track_cmd->add_flag("--quiet", track.quiet, "No summary line on stderr");
  track_cmd->add_option("--timeout", track.timeout, "Simulated seconds before giving up")
      ->capture_default_str();
  track_cmd->add_option("--tracker.rate", track.rate, "Tracker rate [Hz]")->capture_default_str();
  const std::vector<std::tuple<std::string, double*, std::string>> tracker_flags = {
      {"--tracker.speed", &track.tracker.speed, "Desired speed [m/s]"},
      {"--tracker.lookahead-time", &track.tracker.lookahead_time, "Lookahead = speed x this [s]"},
      {"--tracker.min-lookahead", &track.tracker.min_lookahead, "Shortest lookahead [m]"},
      {"--tracker.max-lookahead", &track.tracker.max_lookahead, "Longest lookahead [m]"},
      {"--tracker.slow-radius", &track.tracker.slow_radius,
       "Curves tighter than this slow down [m]"},
      {"--tracker.min-speed", &track.tracker.min_speed, "Slowest regulated speed [m/s]"},
      {"--tracker.approach", &track.tracker.approach_distance,
       "Slow down within this of the goal [m]"},
      {"--tracker.goal-tolerance", &track.tracker.goal_tolerance,
       "Arrived within this of the end [m]"},
      {"--tracker.rotate-angle", &track.tracker.rotate_angle,
       "Rotate in place beyond this bearing [rad]"},
      {"--tracker.rotate-speed", &track.tracker.rotate_speed, "Yaw rate of that rotation [rad/s]"},
      {"--tracker.max-yaw-rate", &track.tracker.max_yaw_rate, "Largest yaw rate [rad/s]"},
  };
  for (const auto& [flag, value, help] : tracker_flags) {
    track_cmd->add_option(flag, *value, help)->capture_default_str();
  }

  CloudOptions cloud;
  CLI::App* cloud_cmd = app.add_subcommand(
      "cloud", "Run planner stages on any point cloud (a real robot's scans too): PCD out");
  cloud_cmd->require_subcommand(1);
  std::vector<CLI::App*> cloud_actions;
  for (const auto& [name, help] : std::vector<std::pair<std::string, std::string>>{
           {"ground",
            "Ground/obstacle split: adds 'ground' (1/0); reports precision and recall "
            "when the input has simulator labels"},
           {"visibility", "GHPR visibility from --viewpoint: adds 'visible' (1/0)"},
           {"fractal", "Box-counting dimension per point: adds 'dimension'"},
           {"guidance",
            "Guidance field around --robot: adds ground, phi_d, phi_m, phi, rho, "
            "rho_smooth, tau (NaN outside the planning area); --sites writes sites"}}) {
    CLI::App* a = cloud_cmd->add_subcommand(name, help);
    a->add_option("in", cloud.in, "Input cloud: .pcd, .ply, .bin (KITTI) or .xyz")->required();
    a->add_option("-o,--out", cloud.out,
                  "Output PCD: every input point and field, plus the new ones")
        ->required();
    a->callback([&cloud, name = name] { cloud.action = name; });
    cloud_actions.push_back(a);
  }
  for (CLI::App* a : {cloud_actions[0], cloud_actions[3]}) {
    a->add_option("--cell", cloud.ground.cell, "Ground grid cell [m]")->capture_default_str();
    a->add_option("--max-slope", cloud.ground.max_slope_deg, "Steepest ground slope [deg]")
        ->capture_default_str();
    a->add_option("--window", cloud.ground.window, "Ground envelope radius [m]")
        ->capture_default_str();
    a->add_option("--tolerance", cloud.ground.tolerance,
                  "Height above the envelope still ground [m]")
        ->capture_default_str();
  }
  for (CLI::App* a : {cloud_actions[1], cloud_actions[3]}) {
    a->add_option("--viewpoint", cloud.viewpoint, "Sensor position x,y,z [m]");
    a->add_option("--alpha", cloud.visibility.alpha, "GHPR kernel scale (Eq. 5)")
        ->capture_default_str();
    a->add_option("--voxel", cloud.visibility.voxel, "GHPR thinning voxel [m] (0: every point)")
        ->capture_default_str();
  }
  cloud_actions[2]
      ->add_option("--radius", cloud.fractal.radius, "Neighbourhood half-width [m]")
      ->capture_default_str();
  cloud_actions[2]
      ->add_option("--finest-box", cloud.fractal.finest_box, "Smallest box [m]")
      ->capture_default_str();
  CLI::App* guidance_cmd = cloud_actions[3];
  guidance_cmd->add_option("--robot", cloud.robot, "Robot position x,y,z [m]")->required();
  guidance_cmd->add_option("--history", cloud.history, "Past viewpoints \"x,y,z;x,y,z\" (k = 2)");
  guidance_cmd->add_option("--sites", cloud.sites, "Write the visit sites to this CSV");
  guidance_cmd->add_option("--sigma", cloud.guidance.sigma, "Planning radius, Eq. 2 scale [m]")
      ->capture_default_str();
  guidance_cmd->add_option("--omega", cloud.guidance.omega, "Eq. 4 weight")->capture_default_str();
  guidance_cmd->add_option("--lambda", cloud.guidance.lambda, "Eq. 6 weight")
      ->capture_default_str();
  guidance_cmd->add_option("--nms-radius", cloud.site.nms_radius, "Site NMS radius r_n [m]")
      ->capture_default_str();
  guidance_cmd
      ->add_option("--smoothing-sigma", cloud.guidance.smoothing_sigma,
                   "Gaussian of the smoothed observability rho~ [m]")
      ->capture_default_str();
  guidance_cmd->add_option("--min-tau", cloud.site.min_tau, "Sites below this tau are dropped")
      ->capture_default_str();
  guidance_cmd
      ->add_option("--open-area-phi-m", cloud.site.open_area_phi_m,
                   "A site is open-area (OA) above this phi_m (or with rho~ = 1)")
      ->capture_default_str();
  guidance_cmd->add_option("--graph-k", cloud.site.graph_k, "Neighbours in the site graph")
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
    if (*run.command) return RunRunCli(run);
    if (*bench_trials.command) return RunBenchTrialsCli(bench_trials);
    if (*drive_cmd) return RunDrive(drive);
    if (*check_cmd) {
      check.spawn = !no_spawn;
      return RunWorldCheck(check);
    }
    if (*physics_cmd) return RunBenchPhysics(bench);
    if (*lidar_bench_cmd) return RunBenchLidar(bench_lidar);
    if (*render_bench_cmd) return RunBenchRender(bench_render);
    if (*planner_bench_cmd) return RunBenchPlanner(bench_planner);
    if (*scan_cmd) return RunScan(scan);
    if (*cloud_cmd) return RunCloud(cloud);
    if (*track_cmd) return RunTrack(track);
    if (*render_cmd) return RunRender(render_opts);
    if (*calibrate_cmd) return RunCalibrate(calibrate);
    if (*terrain_cmd) return RunMeshTerrain(terrain_world, terrain_out);
    if (*husky_cmd) return RunMeshHusky(husky_out);
  } catch (const autoscan::core::InputError& e) {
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
