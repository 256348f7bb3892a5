#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/pose.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/tracker.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "commands.h"
#include "plan_files.h"
#include "trial_log.h"

namespace autoscan::app {
namespace {

std::atomic<bool> g_track_interrupted{false};
extern "C" void OnTrackInterrupt(int) { g_track_interrupted = true; }

double Yaw(const Eigen::Isometry3d& X) { return core::RpyFromRotation(X.linear()).z(); }

double Wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Direction of the path at its segment `i`.
double PathHeading(const std::vector<Eigen::Vector2d>& path, std::size_t i) {
  const Eigen::Vector2d d =
      path[std::min(i + 1, path.size() - 1)] - path[std::min(i, path.size() - 2)];
  return std::atan2(d.y(), d.x());
}

}  // namespace

int RunTrack(const TrackOptions& o) {
  g_track_interrupted = false;
  std::signal(SIGINT, OnTrackInterrupt);
  std::signal(SIGTERM, OnTrackInterrupt);
  if (!(o.rate > 0)) throw core::InputError("--tracker.rate must be > 0 Hz");
  if (!(o.timeout > 0)) throw core::InputError("--timeout must be > 0 seconds");
  sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Vector3d& p : ReadPathCsv(o.path)) path.push_back(p.head<2>());
  if (path.size() < 2) throw core::InputError(o.path + ": a path needs at least 2 points");
  std::unique_ptr<planner::PurePursuit> tracker;
  try {
    tracker = std::make_unique<planner::PurePursuit>(path, o.tracker);
  } catch (const planner::PlannerInputError& e) {
    throw core::InputError(std::string("--tracker.*: ") + e.what());
  }
  // The robot starts on the path's first point, facing its second.
  spec.robot.spawn = {path[0].x(), path[0].y(),
                      std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x())};
  core::StagedDir out(o.out, o.force);
  sim::Simulation simulation(spec);
  simulation.Settle();
  const sim::Vehicle& vehicle = simulation.vehicle();
  const auto wall_start = std::chrono::steady_clock::now();
  std::string csv =
      "t,x,y,yaw,v_cmd,w_cmd,v,w,cross_track,heading_error,speed_error,progress,rotating,blocked\n";
  std::vector<TimelineRow> rows;
  const double start = simulation.time();
  double next = start, sum_ct2 = 0, sum_he2 = 0, sum_se2 = 0, max_ct = 0, slip_sum = 0;
  long samples = 0, steps = 0;
  std::string status = "timeout", reason = "did not reach the end within --timeout";
  planner::TrackerCommand c;
  while (simulation.time() - start < o.timeout) {
    const Eigen::Isometry3d& X = vehicle.state().X_WR;
    if (simulation.time() >= next - 1e-9) {
      next += 1.0 / o.rate;
      c = tracker->Compute({X.translation().head<2>(), Yaw(X)});
      if (c.arrived) {
        status = "arrived";
        reason = "within " + std::to_string(o.tracker.goal_tolerance) + " m of the path's end";
        break;
      }
      simulation.vehicle().SetCommand({c.v, c.w});
      const double ct = planner::CrossTrackError(path, X.translation().head<2>());
      const double he = c.rotating ? 0.0 : Wrap(Yaw(X) - PathHeading(path, c.progress));
      const double se = c.v - vehicle.state().forward_speed;
      char row[320];
      std::snprintf(row, sizeof row,
                    "%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%zu,%d,%d\n",
                    simulation.time() - start, X.translation().x(), X.translation().y(), Yaw(X),
                    c.v, c.w, vehicle.state().forward_speed, vehicle.state().yaw_rate, ct, he, se,
                    c.progress, c.rotating ? 1 : 0, c.blocked ? 1 : 0);
      csv += row;
      sum_ct2 += ct * ct;
      sum_he2 += he * he;
      sum_se2 += se * se;
      max_ct = std::max(max_ct, ct);
      ++samples;
      rows.push_back({simulation.time(), vehicle.state(), {}});
    }
    simulation.Step();
    slip_sum += vehicle.state().slip;
    ++steps;
    if (!vehicle.state().upright) {
      status = "flipped";
      reason = "chassis turned over";
      break;
    }
    if (g_track_interrupted) {
      status = "interrupted";
      reason = "stopped by a signal";
      break;
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  rows.push_back({simulation.time(), vehicle.state(), {}});
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double n = samples > 0 ? static_cast<double>(samples) : 1.0;
  double path_length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) path_length += (path[i] - path[i - 1]).norm();
  const nlohmann::json summary = {
      {"autoscan_version", VersionString()},
      {"world", spec.file},
      {"path", o.path},
      {"path_length_m", path_length},
      {"status", status},
      {"reason", reason},
      {"time_to_finish_s", simulation.time() - start},
      {"distance_m", vehicle.state().distance},
      {"cross_track_rms_m", std::sqrt(sum_ct2 / n)},
      {"cross_track_max_m", max_ct},
      {"heading_error_rms_rad", std::sqrt(sum_he2 / n)},
      {"speed_error_rms_m_s", std::sqrt(sum_se2 / n)},
      {"mean_slip_m_s", steps > 0 ? slip_sum / static_cast<double>(steps) : 0.0},
      {"energy_j", vehicle.state().energy},
      {"tracker_hz", o.rate},
      {"tracker",
       {{"speed", o.tracker.speed},
        {"lookahead_time", o.tracker.lookahead_time},
        {"min_lookahead", o.tracker.min_lookahead},
        {"max_lookahead", o.tracker.max_lookahead},
        {"slow_radius", o.tracker.slow_radius},
        {"min_speed", o.tracker.min_speed},
        {"approach_distance", o.tracker.approach_distance},
        {"goal_tolerance", o.tracker.goal_tolerance},
        {"rotate_angle", o.tracker.rotate_angle},
        {"rotate_speed", o.tracker.rotate_speed},
        {"max_yaw_rate", o.tracker.max_yaw_rate}}},
      {"wall_time_s", wall},
  };
  core::WriteFileAtomically(out.File("tracking.csv"), csv);
  core::WriteFileAtomically(out.File("trajectory.tum"), TrajectoryTum(rows));
  core::WriteFileAtomically(out.File("summary.json"), summary.dump(2) + "\n");
  out.Commit();
  if (!o.quiet) {
    std::fprintf(
        stderr, "autoscan track: %s after %.1f s: cross-track RMS %.3f m, max %.3f m -> %s\n",
        status.c_str(), simulation.time() - start, std::sqrt(sum_ct2 / n), max_ct, o.out.c_str());
  }
  return status == "arrived" ? 0 : 3;
}

}  // namespace autoscan::app
