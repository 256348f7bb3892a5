#pragma once
/// Automatic tuning of a path tracker: a derivative-free optimiser from NLopt searches bounded
/// tracker parameters for the lowest cost summed over training courses (a world and a path
/// each), and the best parameters are scored again on held-out courses. Spec format and method:
/// docs/tuning.md.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "autoscan/trial/tracking.h"

namespace autoscan::trial {

/// One course: a path driven in a world.
struct TuneCourse {
  std::string world;      // world file
  std::string path_file;  // path CSV
  std::vector<Eigen::Vector2d> path;
  std::string name;  // WORLD-PATH, by the files' stems
};

/// A parameter the optimiser moves, within [lower, upper].
struct TuneBound {
  std::string key;  // a key of the spec's tracker ("stanley.gain")
  double lower = 0.0, upper = 0.0;
};

/// A course's cost: rms x RMS cross-track [m] + max x largest cross-track [m] + time x seconds
/// to the end + energy x kJ, plus `unfinished` when the tracker did not arrive.
struct TuneObjective {
  double rms = 1.0;
  double max = 0.25;
  double time = 0.0;
  double energy = 0.0;
  double unfinished = 10.0;
  double Cost(const TrackingSummary& s) const;
  /// The sum over several courses.
  double Cost(const std::vector<TrackingSummary>& courses) const;
};

struct TuneSpec {
  std::string file;
  std::string name;
  std::string tracker = "pure-pursuit";
  ParamOverrides fixed;           // held at these values
  std::vector<TuneBound> bounds;  // searched, in the file's order
  std::vector<TuneCourse> training, held_out;
  TuneObjective objective;
  std::string algorithm = "neldermead";  // TuneAlgorithms()
  int evaluations = 60;                  // the optimiser's budget of objective evaluations
  double tolerance = 1e-3;  // stop when a step moves every param by less than this x its range
  std::uint64_t seed = 1;   // for the global method's draws
  double rate = 50.0;       // tracker ticks per simulated second
  double timeout = 300.0;   // simulated seconds per course
};

/// The optimisers a spec may name: neldermead, sbplx, bobyqa (local), crs2 (global).
const std::vector<std::string>& TuneAlgorithms();

/// Reads and checks a spec: every course's world and path, the tracker and each key, the
/// bounds within each key's range and around nothing empty, the objective. Throws
/// core::InputError "FILE:LINE: FIELD: problem; fix".
TuneSpec LoadTuneSpec(const std::string& file);

/// One point the optimiser tried.
struct TuneEvaluation {
  int index = 0;           // 0: the defaults, then the optimiser's points in its order
  std::vector<double> x;   // parallel to TuneSpec::bounds
  double objective = 0.0;  // the training courses' summed cost
  std::vector<TrackingSummary> courses;  // parallel to TuneSpec::training
};

struct TuneResult {
  std::vector<TuneEvaluation> history;
  std::size_t best = 0;                        // index into history
  ParamOverrides default_params, best_params;  // every searched and fixed key's value
  std::vector<TrackingSummary> default_training, default_held_out, best_held_out;
  std::string stop_reason;  // NLopt's, or "interrupted"
  bool interrupted = false;
};

/// What a run reports as it goes: after every evaluation.
using TuneProgress = std::function<void(const TuneEvaluation& e, const TuneEvaluation& best)>;

/// Scores the defaults (evaluation 0, a candidate too), runs the optimiser from them (clamped into
/// the bounds), scores the best on the held-out courses. The courses of one evaluation run on
/// `jobs` threads; the result is the same whatever `jobs`. A stop request ends the search after the
/// current evaluation: the result then holds the best so far.
TuneResult Tune(const TuneSpec& spec, int jobs, const TuneProgress& progress = {},
                std::stop_token stop = {});

/// The tracking spec of one course under `params`.
TrackingSpec CourseTrackingSpec(const TuneSpec& spec, const TuneCourse& course,
                                const ParamOverrides& params);

/// Tune() into folder `out` (staged: a failed or refused run leaves none; an existing non-empty
/// `out` needs `force`): best.yaml (the tracker and its best params, for --tracker-params),
/// evaluations.csv, courses.csv (defaults and best on every course), summary.json and report.md
/// (docs/tuning.md). `finish`, when given, adds files to the staged folder (the plots) before it
/// is committed. Throws core::InputError for bad input before anything runs.
TuneResult RunTuneToFolder(const TuneSpec& spec, const std::string& out, bool force, int jobs,
                           const TuneProgress& progress, std::stop_token stop,
                           const std::function<void(const std::string& staged)>& finish = {});

}  // namespace autoscan::trial
