#include "experiment_folder.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "table_text.h"

namespace autoscan::app {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

constexpr const char* kExperimentKind = "autoscan experiment";

// An output folder is new, empty, or one an experiment wrote (its experiment.json says so).
void CheckOutputFolder(const fs::path& out) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) {
    throw core::InputError("--out " + out.string() + ": is a file; give a folder");
  }
  if (fs::is_empty(out, ec)) return;
  const nlohmann::json marker =
      nlohmann::json::parse(ReadText(out / "experiment.json"), nullptr, false);
  if (!marker.is_object() || marker.value("kind", "") != kExperimentKind) {
    throw core::InputError("--out " + out.string() +
                           ": a folder that no experiment wrote; give a new or empty one");
  }
}

}  // namespace

void PrepareExperimentFolder(const fs::path& out, const trial::Experiment& e) {
  CheckOutputFolder(out);
  fs::create_directories(out / "trials");
  core::WriteFileAtomically((out / "spec.yaml").string(), ReadText(e.file));
  const nlohmann::json marker = {{"kind", kExperimentKind},
                                 {"name", e.name},
                                 {"experiment_kind", e.kind},
                                 {"spec", fs::absolute(e.file).lexically_normal().string()},
                                 {"trials", e.trials.size()}};
  core::WriteFileAtomically((out / "experiment.json").string(), marker.dump(2) + "\n");
}

TrialJob JobFor(const trial::ExperimentTrial& trial, const std::string& dir, int threads,
                int video_fps) {
  TrialJob job{trial.spec, dir, dir + ".error", std::nullopt};
  job.spec.threads = threads;
  if (video_fps > 0) {
    job.spec.recorder.video = (fs::path(dir) / "video.mp4").string();
    job.spec.recorder.fps = video_fps;
  }
  if (!trial.path_name.empty()) job.tracking = trial.tracking;
  return job;
}

TrialState StateOf(const std::string& dir) {
  TrialState s;
  nlohmann::json m =
      nlohmann::json::parse(ReadText(fs::path(dir) / "metrics.json"), nullptr, false);
  if (!m.is_object()) {  // a tracking run's
    m = nlohmann::json::parse(ReadText(fs::path(dir) / "summary.json"), nullptr, false);
  }
  if (m.is_object() && m.contains("status")) {
    s.status = m["status"].get<std::string>();
    s.reason = m.value("reason", "");
    s.metrics = m;
    return s;
  }
  std::error_code ec;
  const fs::path error = dir + ".error";
  if (fs::is_regular_file(error, ec)) {
    s.status = "error";
    s.reason = ReadText(error);
    while (!s.reason.empty() && s.reason.back() == '\n') s.reason.pop_back();
  }
  return s;
}

namespace {

// A number at `path` in a JSON object, scaled, as text ("" where it is missing).
std::string Field(const nlohmann::json& m, std::initializer_list<const char*> path,
                  const char* format, double scale = 1.0) {
  const nlohmann::json* v = &m;
  for (const char* key : path) {
    if (!v->is_object() || !v->contains(key)) return "";
    v = &(*v)[key];
  }
  return v->is_number() ? Number(v->get<double>() * scale, format) : "";
}

}  // namespace

void WriteIndex(const fs::path& out, const trial::Experiment& e,
                const std::vector<TrialState>& states) {
  std::string csv =
      "id,world,planner,tracker,sensor,seed,budget_kind,budget,settings,status,reason,"
      "coverage_percent,distance_m,sim_time_s,wall_time_s,path,cross_track_rms_m,"
      "cross_track_max_m,folder\n";
  for (std::size_t k = 0; k < e.trials.size(); ++k) {
    const trial::ExperimentTrial& t = e.trials[k];
    const TrialState& s = states[k];
    const nlohmann::json& m = s.metrics;
    const bool track = !t.path_name.empty();
    const std::vector<std::string> cells = {
        t.id,
        t.world_name,
        track ? "" : t.spec.planner,
        track ? t.tracking.tracker : t.spec.tracker,
        t.spec.sensor,
        track ? "" : std::to_string(t.spec.seed),
        track ? "" : trial::BudgetKindName(t.spec.budget.kind),
        track ? "" : Number(t.spec.budget.value, "%.17g"),
        t.settings,
        s.status,
        s.reason,
        Field(m, {"coverage", "fraction"}, "%.2f", 100.0),
        Field(m, {"distance_m"}, "%.2f"),
        track ? Field(m, {"time_to_finish_s"}, "%.2f") : Field(m, {"sim_time_s"}, "%.2f"),
        Field(m, {"compute", "wall_time_s"}, "%.1f"),
        t.path_name,
        Field(m, {"cross_track_rms_m"}, "%.4f"),
        Field(m, {"cross_track_max_m"}, "%.4f"),
        (fs::path("trials") / t.id).string()};
    for (std::size_t c = 0; c < cells.size(); ++c) csv += (c ? "," : "") + Cell(cells[c]);
    csv += "\n";
  }
  core::WriteFileAtomically((out / "index.csv").string(), csv);
}

std::string Duration(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, s / 60 % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  }
  return text;
}

}  // namespace autoscan::app
