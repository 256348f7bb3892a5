#pragma once
/// The trial folder: metrics.json, timeline.csv, trajectory.tum, map.pcd, plan.csv, sites.csv,
/// spec.json (the fully resolved spec, to replay the trial bit for bit), and the video and
/// snapshots when recorded. Formats: docs/trial.md#the-trial-folder.

#include <string>
#include <vector>

#include "autoscan/trial/trial.h"

namespace autoscan::trial {

/// The version of metrics.json's and spec.json's layout (their "schema_version"); version 1
/// added "schema_version", "tracker" and spec.json to the unversioned layout before it.
constexpr int kTrialSchemaVersion = 1;

/// A folder is written over only when it holds a trial (a metrics.json with "kind": "autoscan
/// trial") and `force` is set; any other non-empty folder or file is refused. Throws
/// core::InputError.
void CheckTrialFolder(const std::string& dir, bool force);

/// Writes every file of the trial into `dir` (an existing folder), each atomically.
void WriteTrialFolder(const TrialSpec& spec, const TrialResult& result, const std::string& dir);

/// CheckTrialFolder, then RunTrial with the folder built beside its final place (a video or
/// snapshots asked for inside it go into that staging folder too), WriteTrialFolder and the move
/// into place: a run that fails leaves no folder, one that ends early (even interrupted) leaves
/// a whole one.
TrialResult RunTrialToFolder(const TrialSpec& spec, const std::string& dir, bool force,
                             const TrialHooks& hooks = {});

/// metrics.json's text.
std::string MetricsJson(const TrialSpec& spec, const TrialResult& result);

/// The spec a trial folder's spec.json holds, every parameter given. Throws core::InputError
/// when spec.json is missing or unreadable, or when an input file it lists (the world, the
/// robot, the sensor, the meshes) is gone or changed since (its SHA-256 differs), naming the
/// file: such a replay would not reproduce the trial.
TrialSpec ReadTrialSpec(const std::string& dir);

}  // namespace autoscan::trial
