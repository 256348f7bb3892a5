#pragma once
/// An experiment: one YAML spec naming what to vary (worlds, planners, trackers, sensors,
/// budgets, seeds, a grid or a list of parameter settings), expanded into trials, each with a
/// stable id made from its settings, so that a second run of the same spec finds the trials
/// already done. The spec's schema and the index's columns: docs/experiments.md.

#include <string>
#include <vector>

#include "autoscan/trial/tracking.h"
#include "autoscan/trial/trial.h"

namespace autoscan::trial {

/// One trial of an experiment.
struct ExperimentTrial {
  /// "<world>-<planner>-seed<N>-<8 hex digits>" (kind track: "<world>-<path>-<tracker>-..."):
  /// the digits from the SHA-256 of every setting (the world's, the sensor's and the path's file
  /// contents, not their paths), so the same settings give the same id on every machine and a
  /// changed world a new one.
  std::string id;
  std::string world_name;  // the world file's stem
  std::string path_name;   // a tracking run's path file's stem
  TrialSpec spec;          // kind run (threads left at 0: the runner shares the cores out)
  TrackingSpec tracking;   // kind track
  /// The parameter settings that vary, as "key=value;key=value" (empty: the defaults).
  std::string settings;
};

struct Experiment {
  std::string file;  // the spec file
  std::string kind;  // "run" (closed-loop trials) or "track" (tracking runs on given paths)
  std::string name;  // the spec's `name`, or its file's stem
  int threads = 0;   // ray-casting threads per trial (0: the cores shared out among the jobs)
  /// Kind run: each trial's video (trials/<id>/video.mp4) at this many frames per simulated
  /// second; 0: none (the default). An output, not a setting: it is not in the ids.
  int video_fps = 0;
  std::vector<ExperimentTrial> trials;  // in the spec's order: worlds, then planners, ... seeds
};

/// Reads and expands a spec. Every problem (malformed YAML, an unknown key, an empty list, a
/// world or sensor that does not load, a parameter key or value a trial would refuse) is one
/// core::InputError naming the file, its line and the key, before anything runs.
Experiment LoadExperiment(const std::string& file);

/// The trial's folder inside an experiment's output folder: OUT/trials/<id>.
std::string ExperimentTrialDir(const std::string& out, const ExperimentTrial& trial);

}  // namespace autoscan::trial
