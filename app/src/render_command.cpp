// `autoscan render`: one off-screen PNG of a world with the robot, a cloud, a path and sites.

#include <cstdio>
#include <memory>

#include "autoscan/trial/snapshot.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct RenderOptions {
  trial::SnapshotSpec spec;
  std::string pose;  // "x,y,yaw_deg"; default: the trajectory's end, else the world's spawn
};

int Run(RenderOptions& o) {
  if (!o.pose.empty()) o.spec.pose = ParsePose(o.pose);
  const trial::SnapshotSummary s = trial::RenderSnapshot(o.spec);
  if (!s.note.empty()) std::fprintf(stderr, "autoscan render: %s\n", s.note.c_str());
  std::printf("%s: %d x %d, %s camera, %zu points, %.0f ms (%s)\n", o.spec.out.c_str(),
              o.spec.width, o.spec.height, o.spec.camera.c_str(), s.points, s.render_ms,
              s.renderer.c_str());
  return kExitDone;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<RenderOptions>();
  trial::SnapshotSpec& s = o->spec;
  CLI::App* cmd = Subcommand(
      app, "render", "Draw a snapshot of a world with the robot (and a cloud) off-screen: PNG");
  Required(*cmd, "world", s.world, "World YAML file");
  Optional(*cmd, "--pose", o->pose,
           "Robot pose x,y,yaw_deg, drawn there even where the robot overlaps an object "
           "(default: the end of --trajectory, else the world's spawn)");
  WithDefault(*cmd, "--color", s.color,
              "Cloud colouring: height, label, or a scalar field: a field of --cloud "
              "(confidence maps [0, 1], others their range) or intensity with --scan");
  WithDefault(*cmd, "--camera", s.camera,
              "chase, top (the world's region from above), orbit, fixed (the world's camera) or "
              "course (from above, framed on --path and --trajectory)");
  Optional(*cmd, "--cloud", s.cloud,
           "Cloud file to draw: .pcd, .ply, .bin (KITTI) or .xyz, in the world's coordinates");
  Flag(*cmd, "--apply-viewpoint", s.apply_viewpoint,
       "Place a sensor-frame PCD (autoscan scan --frame sensor, drive --scans) by its VIEWPOINT");
  Flag(*cmd, "--scan", s.scan, "Take one LiDAR sweep from the pose and draw it");
  Optional(*cmd, "--path", s.path,
           "Path CSV to draw as a line: x,y[,z] columns; with t, the latest plan");
  Optional(*cmd, "--sites", s.sites,
           "Sites CSV to draw as markers: x,y[,z,tau,kind]; with t, the latest set");
  Optional(*cmd, "--trajectory", s.trajectory,
           "TUM file to draw as the driven trail (a trial's trajectory.tum: t x y z qx qy qz qw)");
  Flag(*cmd, "--overlay", s.overlay, "Add a text panel: world, sim time, point and site counts");
  Required(*cmd, "--out", s.out, "PNG file to write");
  WithDefault(*cmd, "--width", s.width, "Image width [px]");
  WithDefault(*cmd, "--height", s.height, "Image height [px]");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app
