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
  std::string pose;  // "x,y,yaw_deg"; default: the world's spawn
};

int Run(RenderOptions& o) {
  if (!o.pose.empty()) o.spec.pose = ParsePose(o.pose);
  const trial::SnapshotSummary s = trial::RenderSnapshot(o.spec);
  std::printf("%s: %d x %d, %s camera, %zu points, %.0f ms (%s)\n", o.spec.out.c_str(),
              o.spec.width, o.spec.height, o.spec.camera.c_str(), s.points, s.render_ms,
              s.renderer.c_str());
  return kExitDone;
}

}  // namespace

void AddRenderCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<RenderOptions>();
  trial::SnapshotSpec& s = o->spec;
  CLI::App* cmd = app.add_subcommand(
      "render", "Draw a snapshot of a world with the robot (and a cloud) off-screen: PNG");
  cmd->add_option("world", s.world, "World YAML file")->required();
  cmd->add_option("--pose", o->pose, "Robot pose x,y,yaw_deg (default: the world's spawn)");
  cmd->add_option("--color", s.color,
                  "Cloud colouring: height, label, or a scalar field: a PCD field of --cloud "
                  "(confidence maps [0, 1], others their range) or intensity with --scan")
      ->capture_default_str();
  cmd->add_option("--camera", s.camera, "chase, top, orbit or fixed (the world's camera)")
      ->capture_default_str();
  cmd->add_option("--cloud", s.cloud,
                  "PCD file to draw (sensor-frame files are placed by their VIEWPOINT)");
  cmd->add_flag("--scan", s.scan, "Take one LiDAR sweep from the pose and draw it");
  cmd->add_option("--path", s.path,
                  "Path CSV to draw as a line: x,y[,z] columns; with t, the latest plan");
  cmd->add_option("--sites", s.sites,
                  "Sites CSV to draw as markers: x,y[,z,tau,kind]; with t, the latest set");
  cmd->add_flag("--overlay", s.overlay, "Add a text panel: world, sim time, point and site counts");
  cmd->add_option("--out", s.out, "PNG file to write")->required();
  cmd->add_option("--width", s.width, "Image width [px]")->capture_default_str();
  cmd->add_option("--height", s.height, "Image height [px]")->capture_default_str();
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app
