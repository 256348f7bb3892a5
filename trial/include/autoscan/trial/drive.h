#pragma once
/// A scripted drive: the robot holds each twist of a course for its duration, on the physics
/// clock, with an optional LiDAR (one PCD per revolution) and recording. Writes a drive folder:
/// timeline.csv, trajectory.tum, trajectory_estimated.tum, metrics.json (docs/cli.md#drive).

#include <functional>
#include <stop_token>
#include <string>

#include "autoscan/trial/localization.h"
#include "autoscan/trial/recording.h"

namespace autoscan::trial {

struct DriveSpec {
  std::string world;         // world file
  std::string course;        // "v,w,seconds;..." (course.h)
  double log_hz = 50.0;      // timeline rows per simulated second, in (0, physics rate]
  std::string scans;         // folder for one PCD per LiDAR revolution; empty: no LiDAR
  std::string sensor;        // sensor preset or spec file for the scans; empty: the world's
  int threads = 0;           // ray-casting threads, 0: every core
  RecorderOptions recorder;  // video and snapshots
  /// Where the robot believes it is (logged beside the truth: trajectory_estimated.tum and
  /// metrics.json's "localization"); the gyro's draws take seed 0.
  LocalizationParams localization;
};

struct DriveHooks {
  /// (simulated seconds driven, the course's total) every `every` simulated seconds.
  std::function<void(double t, double total)> progress;
  double every = 10.0;
  /// What the robot's loader warned about (a missing visual mesh, say), before the drive.
  std::function<void(const std::string& warning)> warning;
  /// A stop request ends the drive "interrupted" with its outputs whole.
  std::stop_token stop;
};

/// What a drive ended as and where.
struct DriveSummary {
  std::string status;  // "completed", "flipped" or "interrupted"
  std::string reason;
  double sim_time_s = 0.0, distance_m = 0.0, energy_j = 0.0, real_time_factor = 0.0;
};

/// Runs the drive into folder `out` (staged: a failed run leaves none). Refuses a non-empty
/// `out` unless `force`. Throws core::InputError for bad input before the physics starts.
DriveSummary RunDriveToFolder(const DriveSpec& spec, const std::string& out, bool force,
                              const DriveHooks& hooks = {});

}  // namespace autoscan::trial
