#pragma once
/// Two runs of a benchmark suite side by side, scene by scene: whether the second loses coverage
/// or drives farther than the first by more than the first's own seeds vary (`autoscan bench
/// compare`, docs/cli.md#bench-compare).

#include <string>
#include <vector>

namespace autoscan::trial {

/// What a comparison reads of one trial folder's metrics.json.
struct TrialFigures {
  std::string scene;  // the world file's stem
  int seed = 0;
  std::string status;
  double coverage_percent = 0.0;
  long missed_cells = 0;  // drivable coverage cells no ground return fell in
  double distance_m = 0.0;
  double curvature_rad = 0.0;
  long collisions = 0;
};

/// One trial folder's metrics.json. Throws core::InputError naming the file when it does not parse,
/// is not a trial's or lacks a figure.
TrialFigures ReadTrialFigures(const std::string& metrics_json);

/// Every trial folder directly inside each of `dirs` (a folder holding metrics.json of kind
/// "autoscan trial"), sorted by scene and seed. Throws core::InputError naming the file for a
/// folder that holds no trial, a metrics.json that does not parse or lacks a figure, and two
/// trials of one scene and seed.
std::vector<TrialFigures> ReadSuiteTrials(const std::vector<std::string>& dirs);

/// One figure over a scene's seeds.
struct SeedRange {
  double mean = 0.0, min = 0.0, max = 0.0;
  double range() const { return max - min; }
};
SeedRange RangeOf(const std::vector<double>& values);

/// One scene of both runs, over the seeds both ran (the same spawns).
struct SceneComparison {
  std::string scene;
  std::vector<int> seeds;
  SeedRange coverage_before, coverage_after;             // [%]
  long missed_before = 0, missed_after = 0;              // coverage cells, summed over the seeds
  SeedRange distance_before, distance_after;             // [m]
  double curvature_before = 0.0, curvature_after = 0.0;  // summed over the seeds [rad]
  long collisions_before = 0, collisions_after = 0;
  int abnormal_before = 0, abnormal_after = 0;  // trials that neither completed nor ran out
  /// The after run's mean coverage under the before run's by more than the before seeds' range.
  bool LosesCoverage() const;
  /// The after run's mean distance over the before run's by more than the before seeds' range.
  bool DrivesFarther() const;
};

/// The scenes both runs hold, in scene order, each over the seeds both ran. Throws
/// core::InputError when no scene and seed is in both.
std::vector<SceneComparison> CompareSuites(const std::vector<TrialFigures>& before,
                                           const std::vector<TrialFigures>& after);

}  // namespace autoscan::trial
