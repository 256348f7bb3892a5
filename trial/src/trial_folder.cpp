#include "autoscan/trial/trial_folder.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/version.h"
#include "autoscan/trial/metrics.h"
#include "file_hash.h"
#include "localization_json.h"
#include "recorder.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json ParamsObject(const ParamValues& values) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : values) out[key] = value;
  return out;
}

// The plans: how many, how many refined, and how much the adopted paths turn.
nlohmann::json PlansJson(const TrialResult& r) {
  std::vector<std::vector<Eigen::Vector3f>> paths;
  long refined = 0, smoothed = 0;
  for (const PlanRecord& p : r.plans) {
    paths.push_back(p.path);
    refined += p.refined;
    smoothed += p.smoothed;
  }
  const PathTurns turns = TurnsOf(paths);
  return {{"cycles", r.plan_cycles},
          {"adopted", r.plans_adopted},
          {"last_status", r.last_plan_status},
          {"refined", refined},
          {"smoothed", smoothed},
          {"turn_rad_per_m_median", turns.median_rad_per_m},
          {"turns_over_30_deg", turns.sharp},
          {"turns", turns.vertices}};
}

nlohmann::json FaultsJson(const TrialResult& r) {
  nlohmann::json events = nlohmann::json::array();
  for (const FaultEvent& f : r.faults) {
    nlohmann::json e = {{"t", f.t}, {"fault", f.fault}, {"action", f.action}};
    if (f.site) e["site"] = {f.site->x(), f.site->y(), f.site->z()};
    if (!f.reason.empty()) e["reason"] = f.reason;
    events.push_back(std::move(e));
  }
  return {{"stalls", r.stalls}, {"blocked", r.blocks}, {"events", std::move(events)}};
}

nlohmann::json CollisionsJson(const TrialResult& r) {
  nlohmann::json events = nlohmann::json::array();
  for (const CollisionEvent& c : r.collision_events)
    events.push_back({{"t", c.t}, {"body", c.body}});
  return {{"count", r.collisions}, {"contact_time_s", r.contact_time_s}, {"events", events}};
}

}  // namespace

std::string TimeCapWarning(const TrialResult& r) {
  if (r.compute.time_capped_plans == 0) return "";
  return std::to_string(r.compute.time_capped_plans) + " of " + std::to_string(r.plan_cycles) +
         " plans stopped at a time limit (the tour heuristic's planner.tour-time-limit): this " +
         "trial's results depend on the machine's speed; raise the limit for results that do not";
}

namespace {

nlohmann::json ComputeJson(const ComputeFigures& c) {
  nlohmann::json planner_ms = nlohmann::json::object();
  for (const ComputeFigures::Stage& s : c.planner_ms) {
    planner_ms[s.name] = {{"median", s.median},
                          {"p95", s.p95},
                          {"max", s.max},
                          {"mean", s.mean},
                          {"cycles", s.cycles}};
  }
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, seconds] : c.stage_wall_s) stages[name] = seconds;
  return {
      {"wall_time_s", c.wall_time_s},
      {"real_time_factor", c.real_time_factor},
      {"planner_ms", std::move(planner_ms)},
      {"stage_wall_s", std::move(stages)},
      {"registration_ms", {{"median", c.registration_ms_median}, {"p95", c.registration_ms_p95}}},
      {"time_capped_plans", c.time_capped_plans}};
}

std::string PlanCsv(const std::vector<PlanRecord>& plans) {
  std::string out = "t,plan,x,y,z\n";
  char row[160];
  long index = 0;
  for (const PlanRecord& plan : plans) {
    for (const Eigen::Vector3f& q : plan.path) {
      std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f\n", plan.t, index, q.x(), q.y(),
                    q.z());
      out += row;
    }
    ++index;
  }
  return out;
}

std::string ProgressCsv(const std::vector<ProgressRow>& rows) {
  std::string out =
      "t,distance_m,coverage,iou,map_points,accuracy_points,rmse_m,p95_m,hausdorff_m,mean_m,"
      "integrated_curvature_rad\n";
  char row[320];
  for (const ProgressRow& r : rows) {
    std::snprintf(row, sizeof row, "%.3f,%.3f,%.6f,%.6f,%zu,%zu,%.6f,%.6f,%.6f,%.6f,%.4f\n", r.t,
                  r.distance_m, r.coverage, r.iou, r.map_points, r.accuracy.points, r.accuracy.rmse,
                  r.accuracy.p95, r.accuracy.hausdorff, r.accuracy.mean,
                  r.integrated_curvature_rad);
    out += row;
  }
  return out;
}

std::string RouteCsv(const std::vector<Eigen::Vector3f>& route) {
  std::string out = "x,y,z\n";
  char row[120];
  for (const Eigen::Vector3f& q : route) {
    std::snprintf(row, sizeof row, "%.3f,%.3f,%.3f\n", q.x(), q.y(), q.z());
    out += row;
  }
  return out;
}

std::string UnscannedCsv(const std::vector<Eigen::Vector2d>& cells) {
  std::string out = "x,y\n";
  char row[80];
  for (const Eigen::Vector2d& c : cells) {
    std::snprintf(row, sizeof row, "%.3f,%.3f\n", c.x(), c.y());
    out += row;
  }
  return out;
}

// A site's path length for sites.csv: metres, "unreachable", or empty where none was measured.
std::string PathCell(double path_m) {
  if (std::isnan(path_m)) return "";
  if (std::isinf(path_m)) return "unreachable";
  char cell[32];
  std::snprintf(cell, sizeof cell, "%.2f", path_m);
  return cell;
}

std::string SitesCsv(const std::vector<SitesRecord>& sets) {
  std::string out = "t,site,x,y,z,tau,kind,path_m\n";
  char row[200];
  for (const SitesRecord& set : sets) {
    long i = 0;
    for (const PlannerSite& s : set.sites) {
      std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f,%.4f,%s,%s\n", set.t, i++, s.p.x(),
                    s.p.y(), s.p.z(), s.value, s.kind.c_str(), PathCell(s.path_m).c_str());
      out += row;
    }
    for (const Eigen::Vector3f& v : set.visited) {
      std::snprintf(row, sizeof row, "%.3f,%ld,%.3f,%.3f,%.3f,0,visited,\n", set.t, i++, v.x(),
                    v.y(), v.z());
      out += row;
    }
  }
  return out;
}

// The files a trial read, to tell a replay whether they are still the same.
nlohmann::json InputsJson(const TrialResult& r) {
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& [role, file] : r.inputs) {
    const std::string path = fs::absolute(file).lexically_normal().string();
    inputs.push_back({{"role", role}, {"file", path}, {"sha256", FileSha256(path)}});
  }
  return inputs;
}

std::string SpecJson(const TrialSpec& spec, const TrialResult& r) {
  const nlohmann::json j = {
      {"kind", "autoscan trial spec"},
      {"schema_version", kTrialSchemaVersion},
      {"autoscan_version", core::VersionString()},
      {"world", fs::absolute(spec.world).lexically_normal().string()},
      {"world_as_named", spec.world},
      {"robot", spec.robot.empty() ? "" : fs::absolute(spec.robot).lexically_normal().string()},
      {"sensor", spec.sensor},
      {"planner", spec.planner},
      {"tracker", spec.tracker},
      {"seed", spec.seed},
      {"budget", {{"kind", BudgetKindName(spec.budget.kind)}, {"value", spec.budget.value}}},
      {"params", ParamsObject(r.params)},
      {"inputs", InputsJson(r)},
  };
  return j.dump(2) + "\n";
}

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file.string() + ": not found; is this a trial folder?");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    throw core::InputError(file.string() + ": not JSON; was it written by autoscan run?");
  }
  return j;
}

}  // namespace

void CheckTrialFolder(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) return;
  bool trial = false;
  const fs::path metrics = fs::path(dir) / "metrics.json";
  if (fs::is_directory(dir, ec) && fs::is_regular_file(metrics, ec)) {
    std::ifstream in(metrics);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    trial = j.is_object() && j.value("kind", "") == "autoscan trial";
  }
  if (!trial) {
    throw core::InputError("--out " + dir +
                           ": exists and is not a trial folder (no metrics.json from autoscan "
                           "run); choose a new folder");
  }
  if (!force) {
    throw core::InputError("--out " + dir + ": holds a trial already; pass --force to replace it");
  }
}

std::string MetricsJson(const TrialSpec& spec, const TrialResult& r) {
  nlohmann::json m = {
      {"kind", "autoscan trial"},
      {"schema_version", kTrialSchemaVersion},
      {"autoscan_version", core::VersionString()},
      {"world", r.world_file},
      {"robot", r.robot_file},
      {"sensor", r.sensor},
      {"planner", r.planner},
      {"planner_knows_scene", r.planner_knows_scene},
      {"tracker", r.tracker},
      {"seed", r.seed},
      {"spawn", {{"x", r.spawn.x}, {"y", r.spawn.y}, {"yaw", r.spawn.yaw}}},
      {"status", TrialStatusName(r.status)},
      {"reason", r.reason},
      {"budget",
       {{"kind", r.budget_kind},
        {"unit", r.budget_unit},
        {"limit", r.budget_limit},
        {"used", r.budget_used}}},
      {"sim_time_s", r.sim_time_s},
      {"distance_m", r.distance_m},
      {"energy",
       {{"motor_j", r.motor_energy_j},
        {"idle_j", r.idle_energy_j},
        {"total_wh", r.total_energy_wh}}},
      {"coverage",
       {{"fraction", r.coverage},
        {"iou", r.iou},
        {"cell_m", r.coverage_cell_m},
        {"drivable_cells", r.drivable_cells},
        {"scanned_cells", r.scanned_cells},
        {"time_to_90_s", Optional(r.time_to_90_s)},
        {"distance_to_90_m", Optional(r.distance_to_90_m)}}},
      {"accuracy",
       {{"points", r.accuracy.points},
        {"hausdorff_m", r.accuracy.hausdorff},
        {"rmse_m", r.accuracy.rmse},
        {"p95_m", r.accuracy.p95},
        {"mean_m", r.accuracy.mean}}},
      {"localization", LocalizationJson(r.localization, r.localization_error, r.registrations)},
      {"integrated_curvature_rad", r.integrated_curvature_rad},
      {"collisions", CollisionsJson(r)},
      {"faults", FaultsJson(r)},
      {"plans", PlansJson(r)},
      {"sites", r.planner_counters},
      {"revolutions", r.revolutions},
      {"map_points", r.map.points.size()},
      {"end_state",
       {{"x", r.end_position.x()},
        {"y", r.end_position.y()},
        {"z", r.end_position.z()},
        {"yaw", r.end_yaw},
        {"upright", r.end_upright}}},
      {"params", ParamsObject(r.params)},
      // Wall-clock figures: everything outside "compute" is a function of the spec alone.
      {"compute", ComputeJson(r.compute)},
  };
  if (r.video) {
    m["video"] = {{"file", r.video->file},
                  {"frames", r.video->frames},
                  {"snapshots", r.video->snapshots},
                  {"points_drawn", r.video->points_drawn}};
  }
  (void)spec;
  return m.dump(2) + "\n";
}

void WriteTrialFolder(const TrialSpec& spec, const TrialResult& r, const std::string& dir) {
  const auto file = [&](const char* name) { return (fs::path(dir) / name).string(); };
  sim::WriteCloudPcd(r.map, file("map.pcd"));
  core::WriteFileAtomically(file("timeline.csv"),
                            TimelineCsv(r.timeline, r.wheels, r.timeline_extra));
  core::WriteFileAtomically(file("trajectory.tum"), TrajectoryTum(r.timeline));
  core::WriteFileAtomically(file("trajectory_estimated.tum"), TrajectoryTum(r.timeline, true));
  core::WriteFileAtomically(file("plan.csv"), PlanCsv(r.plans));
  core::WriteFileAtomically(file("sites.csv"), SitesCsv(r.site_sets));
  core::WriteFileAtomically(file("progress.csv"), ProgressCsv(r.progress));
  core::WriteFileAtomically(file("unscanned.csv"), UnscannedCsv(r.unscanned_cells));
  if (r.route.empty()) {
    std::error_code ec;
    fs::remove(file("route.csv"), ec);  // a replaced trial's, if it had one
  } else {
    core::WriteFileAtomically(file("route.csv"), RouteCsv(r.route));
  }
  core::WriteFileAtomically(file("spec.json"), SpecJson(spec, r));
  core::WriteFileAtomically(file("metrics.json"), MetricsJson(spec, r));
}

TrialResult RunTrialToFolder(const TrialSpec& spec, const std::string& dir, bool force,
                             const TrialHooks& hooks) {
  CheckTrialFolder(dir, force);
  ValidateSpec(spec);
  core::StagedDir out(dir, true);
  TrialSpec staged = spec;
  // A video asked for inside the trial folder is written into the staged folder and moves with
  // it; snapshots always go there.
  staged.recorder.video = VideoInStaging(spec.recorder.video, dir, out);
  if (spec.recorder.snapshot_every > 0) staged.recorder.snapshot_dir = out.File("snapshots");
  TrialResult result = RunTrial(staged, hooks);
  if (result.video) result.video->file = spec.recorder.video;
  WriteTrialFolder(spec, result, out.path());
  out.Commit();
  return result;
}

namespace {

// The world as the trial named it (what metrics.json records), where that still names the same
// file from here; else its absolute path.
std::string WorldForReplay(const std::string& absolute, const std::string& as_named) {
  std::error_code ec;
  if (!as_named.empty() && fs::equivalent(as_named, absolute, ec)) return as_named;
  return absolute;
}

}  // namespace

TrialSpec ReadTrialSpec(const std::string& dir) {
  const fs::path file = fs::path(dir) / "spec.json";
  const nlohmann::json j = ReadJson(file);
  if (j.value("kind", "") != "autoscan trial spec") {
    throw core::InputError(file.string() +
                           ": not a trial spec (\"kind\" is not \"autoscan "
                           "trial spec\")");
  }
  TrialSpec spec;
  try {
    spec.world = WorldForReplay(j.at("world").get<std::string>(), j.value("world_as_named", ""));
    spec.robot = j.at("robot").get<std::string>();
    spec.sensor = j.at("sensor").get<std::string>();
    spec.planner = j.at("planner").get<std::string>();
    spec.tracker = j.at("tracker").get<std::string>();
    spec.seed = j.at("seed").get<std::uint64_t>();
    spec.budget.kind = ParseBudgetKind(j.at("budget").at("kind").get<std::string>());
    spec.budget.value = j.at("budget").at("value").get<double>();
    for (const auto& [key, value] : j.at("params").items()) {
      spec.params.emplace_back(key, value.get<double>());
    }
    for (const nlohmann::json& input : j.at("inputs")) {
      const std::string path = input.at("file").get<std::string>();
      const std::string role = input.at("role").get<std::string>();
      if (!fs::is_regular_file(path)) {
        throw core::InputError(file.string() + ": the trial's " + role + " " + path +
                               " is gone; a replay needs the inputs it ran on");
      }
      if (FileSha256(path) != input.at("sha256").get<std::string>()) {
        throw core::InputError(file.string() + ": the trial's " + role + " " + path +
                               " has changed since it ran (its SHA-256 differs); a replay "
                               "would not reproduce the trial: run it anew instead");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(file.string() + ": malformed (" + e.what() + ")");
  }
  return spec;
}

}  // namespace autoscan::trial
