#pragma once
// An experiment's output folder: experiment.json (what wrote it), spec.yaml (a copy of the
// spec), trials/<id>/ (each trial's folder, or <id>.error when it failed) and index.csv.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "autoscan/trial/experiment.h"
#include "trial_workers.h"

namespace autoscan::app {

std::string ReadText(const std::filesystem::path& file);

/// Refuses a folder that is neither new, empty nor an experiment's (InputError), then creates
/// it with trials/, spec.yaml and experiment.json.
void PrepareExperimentFolder(const std::filesystem::path& out, const trial::Experiment& e);

/// What index.csv says of one trial.
struct TrialState {
  std::string status = "pending";  // the trial's status, "error" or "pending"
  std::string reason;
  nlohmann::json metrics;  // null unless its folder is written
};

/// From the trial's folder (metrics.json, or a tracking run's summary.json) or its DIR.error.
TrialState StateOf(const std::string& dir);

/// The job that runs `trial` into `dir` (its error file beside it) with `threads`, recording
/// dir/video.mp4 when `video_fps` > 0.
TrialJob JobFor(const trial::ExperimentTrial& trial, const std::string& dir, int threads,
                int video_fps);

/// OUT/index.csv, one row per trial in the spec's order (docs/experiments.md), atomically.
void WriteIndex(const std::filesystem::path& out, const trial::Experiment& e,
                const std::vector<TrialState>& states);

/// "12 min 05 s", "1 h 02 min".
std::string Duration(double seconds);

}  // namespace autoscan::app
