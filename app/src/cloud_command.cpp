// `autoscan cloud`: the planner's stages on any point cloud file, the results as PCD fields.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/params.h"
#include "autoscan/planner/fractal.h"
#include "autoscan/planner/ground.h"
#include "autoscan/planner/guidance.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/visibility.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/field_cloud.h"
#include "autoscan/sim/world_spec.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Eigen::Vector3d ParseVector3(const std::string& text, const std::string& flag) {
  std::stringstream in(text);
  std::string token;
  Eigen::Vector3d v;
  int k = 0;
  while (std::getline(in, token, ',')) {
    if (k == 3) throw core::InputError(flag + " '" + text + "': give x,y,z (three numbers)");
    v[k++] = core::ParseFiniteNumber(token, flag);
  }
  if (k != 3) throw core::InputError(flag + " '" + text + "': give x,y,z (three numbers)");
  return v;
}

// A position given in the file's coordinates, as an offset from the cloud's origin.
Eigen::Vector3f InCloud(const sim::FieldCloud& cloud, const std::string& text,
                        const std::string& flag) {
  return (ParseVector3(text, flag) - cloud.origin).cast<float>();
}

std::vector<Eigen::Vector3f> ParseHistory(const sim::FieldCloud& cloud, const std::string& text) {
  std::vector<Eigen::Vector3f> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ';');) {
    if (item.find_first_not_of(" ") != std::string::npos)
      out.push_back(InCloud(cloud, item, "--history"));
  }
  return out;
}

// Every action's options; the parameter flags come from the planner's tables.
struct CloudOptions {
  std::string action;            // ground, visibility, fractal or guidance
  std::string in, out;           // input cloud (.pcd, .ply, .bin, .xyz), output PCD
  std::string viewpoint;         // x,y,z: visibility (required), guidance (default: the robot)
  std::string robot;             // x,y,z: guidance
  std::string history;           // past viewpoints "x,y,z;x,y,z": guidance
  std::string sites;             // guidance: sites CSV to write
  std::string origin = "auto";   // x,y,z or auto: where the points' float offsets start
  bool apply_viewpoint = false;  // place a sensor-frame PCD by its VIEWPOINT
  bool compress = false;         // write DATA binary_compressed
  TableFlags<planner::GroundParams> ground{planner::GroundParamTable(), "ground-"};
  TableFlags<planner::VisibilityParams> visibility{planner::VisibilityParamTable(), ""};
  TableFlags<planner::FractalParams> fractal{planner::FractalParamTable(), "fractal-"};
  TableFlags<planner::GuidanceParams> guidance{planner::GuidanceParamTable(), ""};
  TableFlags<planner::SiteParams> site{planner::SiteParamTable(), ""};
};

std::vector<float> AsFloats(const std::vector<bool>& flags) {
  std::vector<float> v(flags.size());
  for (std::size_t i = 0; i < flags.size(); ++i) v[i] = flags[i] ? 1.0f : 0.0f;
  return v;
}

// With simulator labels in the input, how the split compares with them (the planner never sees
// the labels).
void ReportGroundAgainstLabels(const sim::FieldCloud& cloud, const std::vector<bool>& ground) {
  const sim::CloudField* labels = cloud.Find("label");
  if (labels == nullptr || labels->type.count != 1) return;
  const double ground_label = static_cast<double>(sim::SemanticClass::kGround);
  long tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const bool truth = labels->values[i] == ground_label;
    tp += ground[i] && truth;
    fp += ground[i] && !truth;
    fn += !ground[i] && truth;
  }
  std::printf("against the input's labels: ground precision %.4f, recall %.4f (%ld points)\n",
              tp + fp > 0 ? double(tp) / double(tp + fp) : 0.0,
              tp + fn > 0 ? double(tp) / double(tp + fn) : 0.0, static_cast<long>(ground.size()));
}

// What reading left out or shifted, before the stage runs.
void ReportRead(const sim::FieldCloud& cloud) {
  if (cloud.dropped > 0) {
    std::printf("%s: dropped %zu points whose x, y or z is not finite (NaN placeholders)%s\n",
                cloud.file.c_str(), cloud.dropped,
                cloud.height > 1 ? "" : "; the output is unorganised");
  }
  if (!cloud.origin.isZero()) {
    std::printf(
        "%s: origin %.3f,%.3f,%.3f (points kept as offsets from it; --robot, --viewpoint "
        "and the output are in the file's coordinates)\n",
        cloud.file.c_str(), cloud.origin.x(), cloud.origin.y(), cloud.origin.z());
  }
}

void Guidance(const CloudOptions& o, sim::FieldCloud& cloud) {
  if (o.robot.empty()) throw core::InputError("cloud guidance needs --robot x,y,z");
  const Eigen::Vector3f robot = InCloud(cloud, o.robot, "--robot");
  const Eigen::Vector3f viewpoint =
      o.viewpoint.empty() ? robot : InCloud(cloud, o.viewpoint, "--viewpoint");
  const std::vector<Eigen::Vector3f> history = ParseHistory(cloud, o.history);
  const planner::GuidanceParams params = o.guidance.Apply();
  const std::vector<bool> ground = planner::SegmentGround(cloud.points, o.ground.Apply());
  // The planning area: ground within sigma of the robot; obstacles within 2 sigma occlude and
  // shape phi_m.
  std::vector<std::size_t> area;
  std::vector<Eigen::Vector3f> area_ground, obstacles;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const float d = (cloud.points[i] - robot).head<2>().norm();
    if (ground[i] && d <= params.sigma) {
      area.push_back(i);
      area_ground.push_back(cloud.points[i]);
    } else if (!ground[i] && d <= 2.0f * params.sigma) {
      obstacles.push_back(cloud.points[i]);
    }
  }
  const planner::GuidanceField f =
      planner::ComputeGuidance(area_ground, obstacles, robot, viewpoint, history, params);
  const auto spread = [&](const std::vector<float>& values) {
    std::vector<float> all(cloud.points.size(), kNaN);
    for (std::size_t k = 0; k < area.size(); ++k) all[area[k]] = values[k];
    return all;
  };
  cloud.Set("ground", AsFloats(ground));
  cloud.Set("phi_d", spread(f.phi_d));
  cloud.Set("phi_m", spread(f.phi_m));
  cloud.Set("phi", spread(f.phi));
  cloud.Set("rho", spread(f.rho));
  cloud.Set("rho_smooth", spread(f.rho_smooth));
  cloud.Set("tau", spread(f.tau));
  const std::vector<planner::Site> sites = planner::ExtractSites(area_ground, f, o.site.Apply());
  std::printf(
      "guidance: %zu ground points in the %.0f m planning area, %zu obstacle points, %zu sites\n",
      area.size(), params.sigma, obstacles.size(), sites.size());
  if (!o.sites.empty()) {
    std::string csv = "site,x,y,z,tau,kind,phi_m,rho_smooth,point\n";
    char row[256];
    for (std::size_t s = 0; s < sites.size(); ++s) {
      const planner::Site& site = sites[s];
      const Eigen::Vector3d p = cloud.origin + site.p.cast<double>();  // the file's coordinates
      std::snprintf(row, sizeof row, "%zu,%.4f,%.4f,%.4f,%.5f,%s,%.5f,%.5f,%zu\n", s, p.x(), p.y(),
                    p.z(), site.tau, planner::SiteKindName(site.kind).c_str(), site.phi_m,
                    site.rho_smooth, area[site.point]);
      csv += row;
    }
    core::WriteFileAtomically(o.sites, csv);
  }
}

int Run(const CloudOptions& o) {
  if (std::filesystem::path(o.out).extension() != ".pcd") {
    throw core::InputError("-o " + o.out + ": the output is a PCD file; name it *.pcd");
  }
  sim::ReadOptions read;
  if (o.origin != "auto") read.origin = ParseVector3(o.origin, "--origin");
  read.apply_viewpoint = o.apply_viewpoint;
  sim::FieldCloud cloud = sim::ReadCloudFile(o.in, read);
  ReportRead(cloud);
  const auto start = std::chrono::steady_clock::now();
  if (o.action == "ground") {
    const std::vector<bool> ground = planner::SegmentGround(cloud.points, o.ground.Apply());
    ReportGroundAgainstLabels(cloud, ground);
    cloud.Set("ground", AsFloats(ground));
  } else if (o.action == "visibility") {
    if (o.viewpoint.empty()) throw core::InputError("cloud visibility needs --viewpoint x,y,z");
    const planner::VisibilityParams params = o.visibility.Apply();
    const bool ghpr = params.method == planner::VisibilityMethod::kGhpr ||
                      params.method == planner::VisibilityMethod::kGhprExp;
    // The depth buffer and the rays lay ground flat: split it first, as the planner does.
    const std::vector<bool> ground =
        ghpr ? std::vector<bool>{} : planner::SegmentGround(cloud.points, o.ground.Apply());
    const planner::Visibility v = planner::VisibleFrom(
        cloud.points, InCloud(cloud, o.viewpoint, "--viewpoint"), params, ground);
    if (v.degenerate) std::printf("visibility: degenerate hull; every point marked visible\n");
    cloud.Set("visible", AsFloats(v.visible));
  } else if (o.action == "fractal") {
    cloud.Set("dimension", planner::BoxCountingDimension(cloud.points, o.fractal.Apply()));
  } else {
    Guidance(o, cloud);
  }
  const double ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sim::WriteCloudPcd(cloud, o.out,
                     o.compress ? sim::PcdEncoding::kBinaryCompressed : sim::PcdEncoding::kBinary);
  std::printf("%s: %zu points, %s in %.0f ms -> %s\n", o.in.c_str(), cloud.points.size(),
              o.action.c_str(), ms, o.out.c_str());
  return kExitDone;
}

struct Action {
  const char* name;
  const char* help;
};

}  // namespace

void AddCloudCommand(CLI::App& app, Commands& commands) {
  CLI::App* cloud = Subcommand(
      app, "cloud", "Run planner stages on any point cloud (a real robot's scans too): PCD out");
  NeedsSubcommand(*cloud);
  for (const Action& action : std::vector<Action>{
           {"ground",
            "Ground/obstacle split: adds 'ground' (1/0); reports precision and recall when the "
            "input has simulator labels"},
           {"visibility",
            "Visibility from --viewpoint (--visibility: depth, rays, ghpr, ghpr-exp; ground split "
            "first for depth and rays): adds 'visible' (1/0)"},
           {"fractal", "Box-counting dimension per point: adds 'dimension'"},
           {"guidance",
            "Guidance field around --robot: adds ground, phi_d, phi_m, phi, rho, rho_smooth, tau "
            "(NaN outside the planning area); --sites writes sites"}}) {
    auto o = std::make_shared<CloudOptions>();
    o->action = action.name;
    CLI::App* a = Subcommand(*cloud, action.name, action.help);
    Required(*a, "in", o->in, "Input cloud: .pcd, .ply, .bin (KITTI) or .xyz");
    Required(*a, "-o,--out", o->out, "Output PCD: every input point and field, plus the new ones");
    WithDefault(*a, "--origin", o->origin,
                "x,y,z or auto: coordinates are kept as float offsets from it (auto: zero within "
                "1 km of zero, else the cloud's centre in whole metres)");
    Flag(*a, "--apply-viewpoint", o->apply_viewpoint,
         "Place a sensor-frame PCD by its VIEWPOINT (autoscan scan --frame sensor, drive --scans)");
    Flag(*a, "--compress", o->compress, "Write the output as DATA binary_compressed");
    const std::string name = action.name;
    if (name == "visibility" || name == "guidance") {
      Optional(*a, "--viewpoint", o->viewpoint, "Sensor position x,y,z [m]");
    }
    if (name == "guidance") {
      Required(*a, "--robot", o->robot, "Robot position x,y,z [m]");
      Optional(*a, "--history", o->history, "Past viewpoints \"x,y,z;x,y,z\" (k = 2)");
      Optional(*a, "--sites", o->sites, "Write the visit sites to this CSV");
    }
    if (name == "ground" || name == "guidance" || name == "visibility") o->ground.Add(*a);
    if (name == "visibility") o->visibility.Add(*a);
    if (name == "fractal") o->fractal.Add(*a);
    if (name == "guidance") {
      o->guidance.Add(*a);
      o->site.Add(*a);
    }
    commands.push_back({a, [o](Interrupts&) { return Run(*o); }});
  }
}

}  // namespace autoscan::app
