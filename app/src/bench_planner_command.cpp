#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/statistics.h"
#include "autoscan/planner/scan_planner.h"
#include "autoscan/planner/tracker.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/ray_caster.h"
#include "autoscan/sim/simulation.h"
#include "command_script.h"
#include "commands.h"

namespace autoscan::app {
namespace {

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

// GHPR from a past viewpoint against the simulator's truth: a point is visible when the segment
// from the viewpoint reaches it (a hit within 0.15 m of the point counts: the point's own
// surface). The points are the map's voxels in the planning area, one per 0.25 m.
void ScoreVisibility(const planner::ScanMap& map, const Eigen::Vector3f& robot,
                     const Eigen::Vector3f& viewpoint, float radius, sim::RayCaster& caster,
                     Confusion& score) {
  std::vector<Eigen::Vector3f> points;
  std::unordered_set<std::uint64_t> seen;
  for (const planner::MapPoint& m : map.points()) {
    if ((m.p - robot).head<2>().norm() > radius) continue;
    const Eigen::Vector3i c = (m.p / 0.25f).array().floor().cast<int>();
    const std::uint64_t key = (std::uint64_t(c.x() & 0x1FFFFF) << 42) |
                              (std::uint64_t(c.y() & 0x1FFFFF) << 21) |
                              std::uint64_t(c.z() & 0x1FFFFF);
    if (seen.insert(key).second) points.push_back(m.p);
  }
  const planner::Visibility estimate = planner::VisibleFrom(points, viewpoint);
  std::vector<sim::Ray> rays;
  for (const Eigen::Vector3f& p : points) rays.push_back({viewpoint, p});
  std::vector<sim::RayHit> hits;
  caster.Cast(rays, hits);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float length = (points[i] - viewpoint).norm();
    const bool reaches = hits[i].body < 0 || hits[i].fraction * length >= length - 0.15f;
    score.Add(estimate.visible[i], reaches);
  }
}

}  // namespace

int RunBenchPlanner(const BenchPlannerOptions& o) {
  const std::string world =
      o.world.empty() ? (std::filesystem::path(sim::DataDir()) / "worlds/valley.yaml").string()
                      : o.world;

  if (!(o.plan_every > 0)) throw core::InputError("--plan-every must be > 0 seconds");
  const sim::WorldSpec spec = sim::LoadWorldSpec(world);
  const std::vector<CourseSegment> course = ParseCourse(o.course, spec.robot.drive);
  const double seconds = o.closed_loop ? o.seconds : CourseDuration(course);
  if (!(seconds > 0)) throw core::InputError("--seconds must be > 0");
  const sim::LidarSpec lidar_spec = SensorFor(spec, "");
  sim::Simulation simulation(spec);
  simulation.Settle();
  sim::Lidar lidar(simulation.world(), lidar_spec);
  const Eigen::Isometry3d X_RL = sim::LidarMount(lidar_spec, simulation.vehicle().model());
  planner::PlannerParams planner_params;
  planner_params.threads = o.threads;
  planner::ScanPlanner scan_planner(planner_params);
  std::printf(
      "bench planner: %s, %s, scans of a %.0f s %s in the simulator, a plan every %.1f s, %d "
      "planner thread%s\n",
      world.c_str(), lidar_spec.name.c_str(), seconds,
      o.closed_loop ? "drive along the plans (pure pursuit, 0.8 m/s)" : "scripted drive (--cmd)",
      o.plan_every, o.threads, o.threads == 1 ? "" : "s");
  const auto& names = planner::StageTimes::kNames;
  std::vector<std::vector<double>> ms(10);
  std::vector<double> area_ground, area_obstacles, map_points;
  std::vector<std::string> statuses;
  const double start = simulation.time();
  double next_plan = start + o.plan_every;
  sim::RayCaster caster(simulation.world(), 0);
  Confusion ground_score, visibility_score;
  std::map<std::string, long> false_ground;  // obstacle points taken for ground, by class
  std::vector<std::pair<double, Eigen::Vector3f>> sensor_history;
  std::vector<Eigen::Vector3f> last_points;
  std::vector<sim::SemanticClass> last_labels;
  std::size_t segment = 0;
  double segment_end = start + course.front().duration;
  // --closed-loop: the tracker drives each new plan at 50 Hz instead of the script.
  std::unique_ptr<planner::PurePursuit> tracker;
  double next_track = start;
  while (simulation.time() - start < seconds - 0.5 * simulation.world().step()) {
    if (!o.closed_loop) {
      while (simulation.time() >= segment_end && segment + 1 < course.size()) {
        segment_end += course[++segment].duration;
      }
      simulation.vehicle().SetCommand(course[segment].twist);
    } else if (simulation.time() >= next_track - 1e-9) {
      next_track += 1.0 / 50.0;
      sim::Twist command;
      if (tracker) {
        const Eigen::Isometry3d& X = simulation.vehicle().state().X_WR;
        const planner::TrackerCommand c = tracker->Compute(
            {X.translation().head<2>(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))});
        if (c.arrived) tracker.reset();
        command = {c.v, c.w};
      }
      simulation.vehicle().SetCommand(command);
    }
    simulation.Step();
    const Eigen::Isometry3d X_WL = simulation.vehicle().state().X_WR * X_RL;
    if (lidar.Update(X_WL, simulation.time())) {
      std::vector<Eigen::Vector3f> points;
      points.reserve(lidar.revolution().points.size());
      last_labels.clear();
      for (const sim::LidarPoint& p : lidar.revolution().points) {
        points.push_back(p.p_W);
        last_labels.push_back(p.label);
      }
      scan_planner.Integrate(points, X_WL.translation().cast<float>(), simulation.time());
      sensor_history.emplace_back(simulation.time(), X_WL.translation().cast<float>());
      last_points = std::move(points);
    }
    if (simulation.time() >= next_plan) {
      next_plan += o.plan_every;
      const Eigen::Vector3f robot = simulation.vehicle().state().X_WR.translation().cast<float>();
      const planner::PlanResult r = scan_planner.Plan(robot, simulation.time(), 1e9);
      const planner::StageTimes& s = r.ms;
      const std::array<double, 10> values = s.Values();
      for (std::size_t k = 0; k < values.size(); ++k) ms[k].push_back(values[k]);
      area_ground.push_back(static_cast<double>(r.area_ground));
      area_obstacles.push_back(static_cast<double>(r.area_obstacles));
      map_points.push_back(static_cast<double>(scan_planner.map().size()));
      statuses.push_back(planner::PlanStatusName(r.status));
      if (o.closed_loop) {
        std::vector<Eigen::Vector2d> path;
        for (const Eigen::Vector3f& q : r.path) path.push_back(q.head<2>().cast<double>());
        if (r.status == planner::PlanStatus::kPath && path.size() >= 2) {
          tracker =
              std::make_unique<planner::PurePursuit>(path, planner::TrackerParams{.speed = 0.8});
        } else {
          tracker.reset();
        }
      }
      // Quality, outside the timed stages: the ground split on the last revolution against its
      // labels, and GHPR from the viewpoint 8 s back against ray casts.
      const std::vector<bool> ground = planner::SegmentGround(last_points);
      for (std::size_t i = 0; i < ground.size(); ++i) {
        const bool truth = last_labels[i] == sim::SemanticClass::kGround;
        ground_score.Add(ground[i], truth);
        if (ground[i] && !truth) ++false_ground[sim::SemanticClassName(last_labels[i])];
      }
      for (auto it = sensor_history.rbegin(); it != sensor_history.rend(); ++it) {
        if (it->first <= simulation.time() - 8.0) {
          ScoreVisibility(scan_planner.map(), robot, it->second, 12.0f, caster, visibility_score);
          break;
        }
      }
      if (!o.quiet) {
        std::fprintf(
            stderr, "  t %5.1f s at (%6.1f, %6.1f): %-20s %3zu sites, %6.1f m, %7.1f ms, map %zu\n",
            simulation.time() - start, robot.x(), robot.y(), statuses.back().c_str(),
            r.sites.size(), r.length, s.total, scan_planner.map().size());
      }
    }
  }
  nlohmann::json report = {{"world", world}, {"cycles", ms[9].size()}, {"sensor", lidar_spec.name}};
  std::printf("  %-14s %9s %9s %9s   (ms over %zu planning cycles)\n", "stage", "median", "p95",
              "max", ms[9].size());
  for (int k = 0; k < 10; ++k) {
    const core::Spread m = core::SpreadOf(ms[k]);
    std::printf("  %-14s %9.1f %9.1f %9.1f\n", names[k], m.median, m.p95, m.max);
    report["ms"][names[k]] = {{"median", m.median}, {"p95", m.p95}, {"max", m.max}};
  }
  const core::Spread g = core::SpreadOf(area_ground), ob = core::SpreadOf(area_obstacles),
                     mp = core::SpreadOf(map_points);
  std::printf(
      "  planning area: median %.0f ground and %.0f obstacle points; map %.0f-%.0f voxels\n",
      g.median, ob.median, map_points.empty() ? 0.0 : map_points.front(), mp.max);
  std::printf("  ground split vs labels (last revolution per cycle): precision %.4f, recall %.4f\n",
              ground_score.Precision(), ground_score.Recall());
  std::printf(
      "  GHPR from the viewpoint 8 s back vs ray casts: precision %.4f, recall %.4f (%ld "
      "visible of %ld)\n",
      visibility_score.Precision(), visibility_score.Recall(),
      visibility_score.tp + visibility_score.fn,
      visibility_score.tp + visibility_score.fp + visibility_score.fn);
  std::string by_class;
  for (const auto& [name, count] : false_ground)
    by_class += " " + name + " " + std::to_string(count);
  if (!by_class.empty())
    std::printf("  obstacle points taken for ground, by class:%s\n", by_class.c_str());
  report["threads"] = o.threads;
  report["ground_precision"] = ground_score.Precision();
  report["ground_recall"] = ground_score.Recall();
  report["visibility_precision"] = visibility_score.Precision();
  report["visibility_recall"] = visibility_score.Recall();
  report["area_ground_median"] = g.median;
  report["area_obstacles_median"] = ob.median;
  report["map_voxels_max"] = mp.max;
  report["statuses"] = statuses;
  if (!o.json.empty()) core::WriteFileAtomically(o.json, report.dump(2) + "\n");
  return 0;
}

}  // namespace autoscan::app
