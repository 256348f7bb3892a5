// The files of a tuning run (docs/tuning.md).

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/params.h"
#include "autoscan/core/version.h"
#include "autoscan/trial/tracker_settings.h"
#include "autoscan/trial/tuning.h"

namespace autoscan::trial {
namespace {

std::string Number(double v) { return core::FormatExact(v); }

std::string EvaluationsCsv(const TuneSpec& spec, const TuneResult& r) {
  std::string csv = "evaluation,objective,best_objective";
  for (const TuneBound& b : spec.bounds) csv += "," + b.key;
  for (const TuneCourse& c : spec.training) csv += ",cost:" + c.name;
  csv += "\n";
  double best = 0.0;
  for (const TuneEvaluation& e : r.history) {
    best = e.index == 0 ? e.objective : std::min(best, e.objective);
    csv += std::to_string(e.index) + "," + Number(e.objective) + "," + Number(best);
    for (const double x : e.x) csv.append(",").append(Number(x));
    for (const TrackingSummary& s : e.courses) {
      csv.append(",").append(Number(spec.objective.Cost(s)));
    }
    csv += "\n";
  }
  return csv;
}

// One row per course and params (default, tuned), training courses first.
struct CourseRow {
  const char* set;
  const TuneCourse* course;
  const char* params;
  const TrackingSummary* summary;
};

std::vector<CourseRow> CourseRows(const TuneSpec& spec, const TuneResult& r) {
  std::vector<CourseRow> rows;
  const std::vector<TrackingSummary>& best_training = r.history[r.best].courses;
  for (std::size_t i = 0; i < spec.training.size(); ++i) {
    rows.push_back({"training", &spec.training[i], "default", &r.default_training[i]});
    rows.push_back({"training", &spec.training[i], "tuned", &best_training[i]});
  }
  for (std::size_t i = 0; i < spec.held_out.size(); ++i) {
    rows.push_back({"held-out", &spec.held_out[i], "default", &r.default_held_out[i]});
    if (i < r.best_held_out.size()) {
      rows.push_back({"held-out", &spec.held_out[i], "tuned", &r.best_held_out[i]});
    }
  }
  return rows;
}

std::string CoursesCsv(const TuneSpec& spec, const std::vector<CourseRow>& rows) {
  std::string csv =
      "set,course,world,path,params,status,cross_track_rms_m,cross_track_max_m,"
      "heading_error_rms_rad,time_s,energy_j,mean_slip_m_s,cost\n";
  for (const CourseRow& row : rows) {
    const TrackingSummary& s = *row.summary;
    csv += std::string(row.set) + "," + row.course->name + "," + row.course->world + "," +
           row.course->path_file + "," + row.params + "," + s.status + "," +
           Number(s.cross_track_rms_m) + "," + Number(s.cross_track_max_m) + "," +
           Number(s.heading_error_rms_rad) + "," + Number(s.time_s) + "," + Number(s.energy_j) +
           "," + Number(s.mean_slip_m_s) + "," + Number(spec.objective.Cost(s)) + "\n";
  }
  return csv;
}

std::string ReportMd(const TuneSpec& spec, const TuneResult& r,
                     const std::vector<CourseRow>& rows) {
  const TuneEvaluation& best = r.history[r.best];
  std::string md = "# Tuning " + spec.name + ": " + spec.tracker + "\n\n";
  char line[512];
  std::snprintf(line, sizeof line,
                "%s, %zu evaluations (%s). Objective on the %zu training course%s: **%.4f with "
                "the defaults, %.4f tuned** (evaluation %d).\n\n",
                spec.algorithm.c_str(), r.history.size() - 1, r.stop_reason.c_str(),
                spec.training.size(), spec.training.size() == 1 ? "" : "s",
                spec.objective.Cost(r.default_training), best.objective, best.index);
  md += line;
  if (r.best == 0) md += "No evaluation beat the defaults: best.yaml holds them.\n\n";
  if (!spec.held_out.empty() && !r.best_held_out.empty()) {
    std::snprintf(line, sizeof line,
                  "On the %zu held-out course%s: %.4f with the defaults, %.4f tuned.\n\n",
                  spec.held_out.size(), spec.held_out.size() == 1 ? "" : "s",
                  spec.objective.Cost(r.default_held_out), spec.objective.Cost(r.best_held_out));
    md += line;
  }
  md += "| param | default | tuned | bounds |\n| --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    const TuneBound& b = spec.bounds[i];
    std::snprintf(line, sizeof line, "| `%s` | %.4g | %.4g | [%g, %g] |\n", b.key.c_str(),
                  r.default_params[spec.fixed.size() + i].second, best.x[i], b.lower, b.upper);
    md += line;
  }
  md +=
      "\n| set | course | params | status | RMS cross-track [m] | max [m] | heading RMS [rad] | "
      "time [s] | energy [kJ] | slip [m/s] | cost |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CourseRow& row : rows) {
    const TrackingSummary& s = *row.summary;
    std::snprintf(line, sizeof line,
                  "| %s | %s | %s | %s | %.3f | %.3f | %.3f | %.1f | %.2f | %.3f | %.3f |\n",
                  row.set, row.course->name.c_str(), row.params, s.status.c_str(),
                  s.cross_track_rms_m, s.cross_track_max_m, s.heading_error_rms_rad, s.time_s,
                  s.energy_j / 1000.0, s.mean_slip_m_s, spec.objective.Cost(s));
    md += line;
  }
  return md;
}

nlohmann::json SummaryJson(const TuneSpec& spec, const TuneResult& r, double wall_s) {
  nlohmann::json defaults = nlohmann::json::object(), tuned = nlohmann::json::object();
  for (const auto& [k, v] : r.default_params) defaults[k] = v;
  for (const auto& [k, v] : r.best_params) tuned[k] = v;
  const TuneObjective& o = spec.objective;
  nlohmann::json json = {
      {"kind", "autoscan tune"},
      {"autoscan_version", core::VersionString()},
      {"spec", spec.file},
      {"tracker", spec.tracker},
      {"algorithm", spec.algorithm},
      {"status", r.interrupted ? "interrupted" : "done"},
      {"stop_reason", r.stop_reason},
      {"evaluations", r.history.size() - 1},
      {"best_evaluation", r.history[r.best].index},
      {"objective_weights",
       {{"rms", o.rms},
        {"max", o.max},
        {"time", o.time},
        {"energy", o.energy},
        {"unfinished", o.unfinished}}},
      {"training",
       {{"default", o.Cost(r.default_training)}, {"tuned", r.history[r.best].objective}}},
      {"default_params", defaults},
      {"tuned_params", tuned},
      {"compute", {{"wall_time_s", wall_s}}},
  };
  if (!spec.held_out.empty()) {
    json["held_out"] = {{"default", o.Cost(r.default_held_out)}};
    if (!r.best_held_out.empty()) json["held_out"]["tuned"] = o.Cost(r.best_held_out);
  }
  return json;
}

}  // namespace

TuneResult RunTuneToFolder(const TuneSpec& spec, const std::string& out, bool force, int jobs,
                           const TuneProgress& progress, std::stop_token stop,
                           const std::function<void(const std::string& staged)>& finish) {
  core::StagedDir dir(out, force);
  const auto start = std::chrono::steady_clock::now();
  const TuneResult r = Tune(spec, jobs, progress, stop);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<CourseRow> rows = CourseRows(spec, r);
  const std::string comment = "autoscan tune " + spec.name + ": " + spec.algorithm + ", " +
                              std::to_string(r.history.size() - 1) + " evaluations (" +
                              r.stop_reason + ")\nuse with --tracker-params FILE";
  core::WriteFileAtomically(dir.File("best.yaml"),
                            TrackerSettingsYaml({spec.tracker, r.best_params}, comment));
  core::WriteFileAtomically(dir.File("evaluations.csv"), EvaluationsCsv(spec, r));
  core::WriteFileAtomically(dir.File("courses.csv"), CoursesCsv(spec, rows));
  core::WriteFileAtomically(dir.File("report.md"), ReportMd(spec, r, rows));
  core::WriteFileAtomically(dir.File("summary.json"), SummaryJson(spec, r, wall).dump(2) + "\n");
  if (finish) finish(dir.path());
  dir.Commit();
  return r;
}

}  // namespace autoscan::trial
