// `autoscan bench planner`: the paper's planner's stage times on scans from the simulator.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string_view>
#include <unordered_set>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/statistics.h"
#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/scan_planner.h"
#include "autoscan/planner/tracker.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/ground_truth.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/ray_caster.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/course.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct BenchPlannerOptions {
  std::string world;  // default: worlds/valley.yaml in the data folder
  // The scripted drive whose scans are replayed: the demo's loop on the default world.
  std::string course = "0.8,0,5;0.8,-0.2,15.7;0.8,0,10;0.8,-0.2,15.7;0.8,0,5;0,0.8,4;0,0,1";
  double plan_every = 2.0;          // simulated seconds between planning cycles
  bool closed_loop = false;         // drive along the plans with the tracker instead of the script
  double seconds = 90.0;            // simulated seconds of a closed-loop drive
  int threads = 1;                  // the planner's threads (PlannerParams::threads)
  std::string json;                 // optional JSON report file
  bool quiet = false;               // no per-cycle lines on stderr
  std::vector<std::string> params;  // --param planner.KEY=VALUE
};

// The planner's params with the --param planner.* assignments applied.
planner::PlannerParams PlannerParamsFrom(const BenchPlannerOptions& o) {
  planner::PlannerParams params;
  constexpr std::string_view kPrefix = "planner.";
  for (const auto& [key, value] : ParseParams(o.params)) {
    if (key.rfind(kPrefix, 0) != 0 ||
        !planner::PlannerParamTable().Set(params, key.substr(kPrefix.size()), value,
                                          std::string(kPrefix))) {
      throw core::InputError("--param " + key +
                             ": bench planner takes the paper planner's keys (planner.*; "
                             "`autoscan params` lists them)");
    }
  }
  params.threads = o.threads;
  planner::PlannerParamTable().Validate(params, std::string(kPrefix));
  return params;
}

// True-positive, false-positive and false-negative counts of a binary estimate.
struct Confusion {
  long tp = 0, fp = 0, fn = 0;
  void Add(bool estimate, bool truth) {
    tp += estimate && truth;
    fp += estimate && !truth;
    fn += !estimate && truth;
  }
  double Precision() const { return tp + fp > 0 ? double(tp) / double(tp + fp) : 0.0; }
  double Recall() const { return tp + fn > 0 ? double(tp) / double(tp + fn) : 0.0; }
};

// The visibility estimate's scores: overall, by range from the viewpoint and by the class of the
// surface a point lies on (its nearest world body's).
struct VisibilityScore {
  static constexpr std::array<float, 4> kBands = {0.0f, 6.0f, 12.0f, 24.0f};  // lower edges [m]
  Confusion all;
  std::array<Confusion, kBands.size()> by_band;
  std::map<std::string, Confusion> by_class;
  void Add(bool estimate, bool truth, float range, const std::string& surface) {
    all.Add(estimate, truth);
    std::size_t band = 0;
    while (band + 1 < kBands.size() && range >= kBands[band + 1]) ++band;
    by_band[band].Add(estimate, truth);
    by_class[surface].Add(estimate, truth);
  }
  static std::string BandName(std::size_t band) {
    const auto edge = [](float m) { return std::to_string(static_cast<int>(m)); };
    return band + 1 < kBands.size() ? edge(kBands[band]) + "-" + edge(kBands[band + 1]) + " m"
                                    : edge(kBands[band]) + "+ m";
  }
};

// One visibility method's score and its time per call.
struct MethodScore {
  planner::VisibilityMethod method;
  std::string name;
  VisibilityScore score;
  std::vector<double> ms;
};

// Every visibility method from a past viewpoint against the simulator's truth: a point is
// visible when the segment from the viewpoint reaches it (a hit within 0.15 m of the point
// counts: the point's own surface). The points are the map's voxels in the planning area, one per
// 0.25 m, with the planner's ground labels; each is scored in its range band and under
// the class of its nearest world body. Each method runs with the planner's params but its own
// `method`, timed per call.
void ScoreVisibility(const planner::ScanMap& map, const Eigen::Vector3f& robot,
                     const Eigen::Vector3f& viewpoint, float radius,
                     const planner::VisibilityParams& params, sim::RayCaster& caster,
                     const sim::World& world, const sim::SurfaceDistance& surfaces,
                     std::vector<MethodScore>& scores) {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
  std::unordered_set<std::uint64_t> seen;
  for (const planner::MapPoint& m : map.points()) {
    if ((m.p - robot).head<2>().norm() > radius) continue;
    if (seen.insert(core::VoxelKey(m.p, 0.25f)).second) {
      points.push_back(m.p);
      ground.push_back(m.ground);
    }
  }
  std::vector<sim::Ray> rays;
  for (const Eigen::Vector3f& p : points) rays.push_back({viewpoint, p});
  std::vector<sim::RayHit> hits;
  caster.Cast(rays, hits);
  std::vector<std::string> surface(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    int body = -1;
    surfaces(points[i].cast<double>(), 1.0, &body);
    surface[i] =
        body < 0 ? "none within 1 m"
                 : sim::SemanticClassName(world.bodies()[static_cast<std::size_t>(body)].semantic);
  }
  for (MethodScore& score : scores) {
    planner::VisibilityParams own = params;
    own.method = score.method;
    const auto start = std::chrono::steady_clock::now();
    const planner::Visibility estimate = planner::VisibleFrom(points, viewpoint, own, ground);
    score.ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const float length = (points[i] - viewpoint).norm();
      const bool reaches = hits[i].body < 0 || hits[i].fraction * length >= length - 0.15f;
      score.score.Add(estimate.visible[i], reaches, length, surface[i]);
    }
  }
}

// Replays a drive's scans into the paper's planner and times its stages; scores the ground split
// and every visibility method against the simulator's truth on the side.
class PlannerBench {
 public:
  explicit PlannerBench(const BenchPlannerOptions& o);
  void Run();
  int Report() const;

 private:
  void Command();
  void OnRevolution(const Eigen::Isometry3d& X_WL);
  void Plan();
  void ScoreQuality(const Eigen::Vector3f& robot);

  const BenchPlannerOptions& o_;
  std::string world_;
  sim::WorldSpec spec_;
  std::vector<trial::CourseSegment> course_;
  double seconds_ = 0;
  sim::LidarSpec lidar_spec_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::unique_ptr<sim::Lidar> lidar_;
  Eigen::Isometry3d X_RL_ = Eigen::Isometry3d::Identity();
  planner::PlannerParams planner_params_;
  std::unique_ptr<planner::ScanPlanner> planner_;
  std::unique_ptr<sim::RayCaster> caster_;
  std::vector<std::vector<double>> ms_ =
      std::vector<std::vector<double>>(planner::StageTimes::kNames.size());
  // Per part of the ground stage and of the path graph's build (planner::PartTimes), per cycle.
  std::vector<std::vector<double>> ground_parts_ =
      std::vector<std::vector<double>>(planner::PartTimes::kGroundNames.size());
  std::vector<std::vector<double>> graph_parts_ =
      std::vector<std::vector<double>>(planner::PartTimes::kGraphNames.size());
  std::vector<double> area_ground_, area_obstacles_, map_points_, split_voxels_, split_points_;
  std::vector<std::string> statuses_;
  double start_ = 0, next_plan_ = 0;
  std::unique_ptr<sim::SurfaceDistance> surfaces_;
  Confusion ground_score_;
  std::vector<MethodScore> visibility_;       // the planner's method first, then the others
  std::map<std::string, long> false_ground_;  // obstacle points taken for ground, by class
  std::vector<std::pair<double, Eigen::Vector3f>> sensor_history_;
  std::vector<Eigen::Vector3f> last_points_;
  std::vector<sim::SemanticClass> last_labels_;
  std::size_t segment_ = 0;
  double segment_end_ = 0;
  // --closed-loop: the tracker drives each new plan at 50 Hz instead of the script.
  std::unique_ptr<planner::PurePursuit> tracker_;
  double next_track_ = 0;
};

PlannerBench::PlannerBench(const BenchPlannerOptions& o)
    : o_(o),
      world_(o.world.empty()
                 ? (std::filesystem::path(sim::DataDir()) / "worlds/valley.yaml").string()
                 : o.world) {
  if (!(o.plan_every > 0)) throw core::InputError("--plan-every must be > 0 seconds");
  spec_ = sim::LoadWorldSpec(world_);
  course_ = trial::ParseCourse(o.course, spec_.robot.drive);
  seconds_ = o.closed_loop ? o.seconds : trial::CourseDuration(course_);
  if (!(seconds_ > 0)) throw core::InputError("--seconds must be > 0");
  lidar_spec_ = sim::SensorFor(spec_);
  simulation_ = std::make_unique<sim::Simulation>(spec_);
  simulation_->Settle();
  lidar_ = std::make_unique<sim::Lidar>(simulation_->world(), lidar_spec_);
  X_RL_ = sim::LidarMount(lidar_spec_, simulation_->vehicle().model());
  planner_params_ = PlannerParamsFrom(o);
  planner_ = std::make_unique<planner::ScanPlanner>(planner_params_);
  core::ParamDoc method;
  for (const core::ParamDoc& d : planner::VisibilityParamTable().Docs()) {
    if (d.key == "visibility") method = d;
  }
  const auto own = planner_params_.guidance.visibility.method;
  visibility_.push_back({own, core::FormatValue(method, static_cast<double>(own)), {}, {}});
  for (std::size_t k = 0; k < method.choices.size(); ++k) {
    if (static_cast<std::size_t>(own) != k) {
      visibility_.push_back({static_cast<planner::VisibilityMethod>(k), method.choices[k], {}, {}});
    }
  }
  caster_ = std::make_unique<sim::RayCaster>(simulation_->world(), 0);
  surfaces_ = std::make_unique<sim::SurfaceDistance>(simulation_->world());
  start_ = simulation_->time();
  next_plan_ = start_ + o.plan_every;
  segment_end_ = start_ + course_.front().duration;
  next_track_ = start_;
  std::printf(
      "bench planner: %s, %s, scans of a %.0f s %s in the simulator, a plan every %.1f s, %d "
      "planner thread%s\n",
      world_.c_str(), lidar_spec_.name.c_str(), seconds_,
      o.closed_loop ? "drive along the plans (pure pursuit, 0.8 m/s)" : "scripted drive (--cmd)",
      o.plan_every, o.threads, o.threads == 1 ? "" : "s");
}

void PlannerBench::Run() {
  sim::Simulation& simulation = *simulation_;
  while (simulation.time() - start_ < seconds_ - 0.5 * simulation.world().step()) {
    Command();
    simulation.Step();
    const Eigen::Isometry3d X_WL = simulation.vehicle().state().X_WR * X_RL_;
    if (lidar_->Update(X_WL, simulation.time())) OnRevolution(X_WL);
    if (simulation.time() >= next_plan_) Plan();
  }
}

// The script's twist, or the tracker's along the latest plan.
void PlannerBench::Command() {
  sim::Simulation& simulation = *simulation_;
  if (!o_.closed_loop) {
    while (simulation.time() >= segment_end_ && segment_ + 1 < course_.size()) {
      segment_end_ += course_[++segment_].duration;
    }
    simulation.vehicle().SetCommand(course_[segment_].twist);
    return;
  }
  if (simulation.time() < next_track_ - 1e-9) return;
  next_track_ += 1.0 / 50.0;
  sim::Twist command;
  if (tracker_) {
    const Eigen::Isometry3d& X = simulation.vehicle().state().X_WR;
    const planner::TrackerCommand c =
        tracker_->Compute({X.translation().head<2>(), core::YawOf(X), simulation.time()});
    if (c.arrived) tracker_.reset();
    command = {c.v, c.w};
  }
  simulation.vehicle().SetCommand(command);
}

void PlannerBench::OnRevolution(const Eigen::Isometry3d& X_WL) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(lidar_->revolution().points.size());
  last_labels_.clear();
  for (const sim::LidarPoint& p : lidar_->revolution().points) {
    points.push_back(p.p_W);
    last_labels_.push_back(p.label);
  }
  planner_->Integrate(points, X_WL.translation().cast<float>(), simulation_->time());
  sensor_history_.emplace_back(simulation_->time(), X_WL.translation().cast<float>());
  last_points_ = std::move(points);
}

void PlannerBench::Plan() {
  next_plan_ += o_.plan_every;
  const double t = simulation_->time();
  const Eigen::Vector3f robot = simulation_->vehicle().state().X_WR.translation().cast<float>();
  const planner::PlanResult r = planner_->Plan(robot, t, 1e9);
  const auto values = r.ms.Values();
  for (std::size_t k = 0; k < values.size(); ++k) ms_[k].push_back(values[k]);
  for (std::size_t k = 0; k < r.parts.ground.size(); ++k)
    ground_parts_[k].push_back(r.parts.ground[k]);
  for (std::size_t k = 0; k < r.parts.graph.size(); ++k)
    graph_parts_[k].push_back(r.parts.graph[k]);
  area_ground_.push_back(static_cast<double>(r.area_ground));
  area_obstacles_.push_back(static_cast<double>(r.area_obstacles));
  split_voxels_.push_back(static_cast<double>(r.split_voxels));
  split_points_.push_back(static_cast<double>(r.split_points));
  map_points_.push_back(static_cast<double>(planner_->map().size()));
  statuses_.push_back(planner::PlanStatusName(r.status));
  if (o_.closed_loop) {
    std::vector<Eigen::Vector2d> path;
    for (const Eigen::Vector3f& q : r.path) path.push_back(q.head<2>().cast<double>());
    if (r.status == planner::PlanStatus::kPath && path.size() >= 2) {
      tracker_ = std::make_unique<planner::PurePursuit>(path, planner::TrackerParams{.speed = 0.8});
    } else {
      tracker_.reset();
    }
  }
  ScoreQuality(robot);
  if (!o_.quiet) {
    std::fprintf(stderr,
                 "  t %5.1f s at (%6.1f, %6.1f): %-20s %3zu sites, %6.1f m, %7.1f ms, map %zu\n",
                 t - start_, robot.x(), robot.y(), statuses_.back().c_str(), r.sites.size(),
                 r.length, r.ms.total, planner_->map().size());
  }
}

// Outside the timed stages: the ground split on the last revolution against its labels, and
// every visibility method from the viewpoint 8 s back against ray casts.
void PlannerBench::ScoreQuality(const Eigen::Vector3f& robot) {
  const std::vector<bool> ground = planner::SegmentGround(last_points_);
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const bool truth = last_labels_[i] == sim::SemanticClass::kGround;
    ground_score_.Add(ground[i], truth);
    if (ground[i] && !truth) ++false_ground_[sim::SemanticClassName(last_labels_[i])];
  }
  for (auto it = sensor_history_.rbegin(); it != sensor_history_.rend(); ++it) {
    if (it->first <= simulation_->time() - 8.0) {
      ScoreVisibility(planner_->map(), robot, it->second, 12.0f,
                      planner_params_.guidance.visibility, *caster_, simulation_->world(),
                      *surfaces_, visibility_);
      break;
    }
  }
}

int PlannerBench::Report() const {
  const auto& names = planner::StageTimes::kNames;
  nlohmann::json report = {
      {"world", world_}, {"cycles", ms_.back().size()}, {"sensor", lidar_spec_.name}};
  std::printf("  %-14s %9s %9s %9s   (ms over %zu planning cycles)\n", "stage", "median", "p95",
              "max", ms_.back().size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (std::string_view(names[k]) == "octree") continue;  // the frontier explorer's alone
    const core::Spread m = core::SpreadOf(ms_[k]);
    std::printf("  %-14s %9.1f %9.1f %9.1f\n", names[k], m.median, m.p95, m.max);
    report["ms"][names[k]] = {{"median", m.median}, {"p95", m.p95}, {"max", m.max}};
  }
  // The two stages' parts, medians on one line each.
  const auto parts = [&](const char* title, const auto& part_names,
                         const std::vector<std::vector<double>>& ms, nlohmann::json& out) {
    std::string line;
    for (std::size_t k = 0; k < part_names.size(); ++k) {
      const double median = core::SpreadOf(ms[k]).median;
      char part[64];
      std::snprintf(part, sizeof part, "%s%s %.1f", k == 0 ? "" : ", ", part_names[k], median);
      line += part;
      out[part_names[k]] = median;
    }
    std::printf("  %s by part (median ms): %s\n", title, line.c_str());
  };
  parts("ground", planner::PartTimes::kGroundNames, ground_parts_, report["ms_parts"]["ground"]);
  parts("path graph build (in geodesic)", planner::PartTimes::kGraphNames, graph_parts_,
        report["ms_parts"]["path_graph"]);
  const core::Spread g = core::SpreadOf(area_ground_), ob = core::SpreadOf(area_obstacles_),
                     mp = core::SpreadOf(map_points_);
  std::printf(
      "  planning area: median %.0f ground and %.0f obstacle points; map %.0f-%.0f voxels\n",
      g.median, ob.median, map_points_.empty() ? 0.0 : map_points_.front(), mp.max);
  const core::Spread sv = core::SpreadOf(split_voxels_), sp = core::SpreadOf(split_points_);
  std::printf("  ground split: median %.0f voxels near the robot, the envelope on %.0f of them\n",
              sv.median, sp.median);
  std::printf("  ground split vs labels (last revolution per cycle): precision %.4f, recall %.4f\n",
              ground_score_.Precision(), ground_score_.Recall());
  // Points the estimate or the truth calls visible, by range band and by surface class.
  const auto row = [](const std::string& name, const Confusion& c, nlohmann::json& out) {
    if (c.tp + c.fp + c.fn == 0) return;  // no point in the band
    std::printf("    %-18s precision %.4f, recall %.4f (%ld visible, %ld called visible)\n",
                name.c_str(), c.Precision(), c.Recall(), c.tp + c.fn, c.tp + c.fp);
    out[name] = {{"precision", c.Precision()},
                 {"recall", c.Recall()},
                 {"visible", c.tp + c.fn},
                 {"called_visible", c.tp + c.fp}};
  };
  for (const MethodScore& m : visibility_) {
    const Confusion& v = m.score.all;
    const core::Spread ms = core::SpreadOf(m.ms);
    std::printf(
        "  visibility '%s'%s from the viewpoint 8 s back vs ray casts: precision %.4f, recall "
        "%.4f (%ld visible of %ld), %.1f ms median\n",
        m.name.c_str(), &m == &visibility_.front() ? " (the planner's)" : "", v.Precision(),
        v.Recall(), v.tp + v.fn, v.tp + v.fp + v.fn, ms.median);
    nlohmann::json& out = report["visibility_methods"][m.name];
    out["precision"] = v.Precision();
    out["recall"] = v.Recall();
    out["ms_median"] = ms.median;
    for (std::size_t b = 0; b < VisibilityScore::kBands.size(); ++b) {
      row(VisibilityScore::BandName(b), m.score.by_band[b], out["by_range"]);
    }
    if (&m != &visibility_.front()) continue;  // the planner's method by class too
    for (const auto& [name, c] : m.score.by_class) row(name, c, out["by_class"]);
    report["visibility_method"] = m.name;
    report["visibility_precision"] = v.Precision();
    report["visibility_recall"] = v.Recall();
    report["visibility_by_range"] = out["by_range"];
    report["visibility_by_class"] = out["by_class"];
  }
  std::string by_class;
  for (const auto& [name, count] : false_ground_) {
    by_class += " " + name + " " + std::to_string(count);
  }
  if (!by_class.empty()) {
    std::printf("  obstacle points taken for ground, by class:%s\n", by_class.c_str());
  }
  report["threads"] = o_.threads;
  report["ground_precision"] = ground_score_.Precision();
  report["ground_recall"] = ground_score_.Recall();
  report["area_ground_median"] = g.median;
  report["area_obstacles_median"] = ob.median;
  report["map_voxels_max"] = mp.max;
  report["split_voxels_median"] = sv.median;
  report["split_points_median"] = sp.median;
  report["statuses"] = statuses_;
  if (!o_.json.empty()) core::WriteFileAtomically(o_.json, report.dump(2) + "\n");
  return kExitDone;
}

}  // namespace

void AddBenchPlannerCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchPlannerOptions>();
  CLI::App* cmd = Subcommand(bench, "planner",
                             "Per-stage planner time per cycle on scans recorded in the simulator");
  Optional(*cmd, "--world", o->world, "World YAML file (default: worlds/valley.yaml)");
  WithDefault(*cmd, "--cmd", o->course,
              "Scripted drive \"v,w,seconds;...\" whose scans are replayed (default: the "
              "demo's loop)");
  WithDefault(*cmd, "--plan-every", o->plan_every, "Simulated seconds between planning cycles");
  Optional(*cmd, "--json", o->json, "Also write the figures to this JSON file");
  AddParamOption(*cmd, o->params);
  Flag(*cmd, "--quiet", o->quiet, "No per-cycle lines on stderr");
  Flag(*cmd, "--closed-loop", o->closed_loop,
       "Drive along the plans with the pure-pursuit tracker instead of --cmd");
  WithDefault(*cmd, "--seconds", o->seconds, "Simulated seconds of a closed-loop drive");
  Bounded(*cmd, "--threads", o->threads,
          "The planner's threads (visibility, box counting, ground split, path graph); the "
          "plans are the same whatever their number",
          1, 256);
  commands.push_back({cmd, [o](Interrupts&) {
                        PlannerBench run(*o);
                        run.Run();
                        return run.Report();
                      }});
}

}  // namespace autoscan::app
