#pragma once
/// A tracker driving a given path on the physics clock, for controller tuning: the robot starts
/// on the path's first point facing its second, and the tracker drives until it arrives, times
/// out, flips or is stopped. Writes tracking.csv (errors per tick, against the truth),
/// trajectory.tum, trajectory_estimated.tum and summary.json (docs/cli.md#track), and a video
/// of the run with the path drawn when asked.

#include <Eigen/Core>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "autoscan/trial/localization.h"
#include "autoscan/trial/recording.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

struct TrackingSpec {
  std::string world;                     // world file
  std::string path_file;                 // the path's CSV (for the summary)
  std::vector<Eigen::Vector2d> path;     // at least two points [m]
  std::string tracker = "pure-pursuit";  // a registered tracker (path_tracker.h)
  ParamOverrides params;                 // its params, by full key
  double rate = 50.0;                    // tracker ticks per simulated second
  double timeout = 300.0;                // simulated seconds before giving up
  double physics_hz = 0.0;               // the physics rate, in [30, 10000]; 0: the world's
  /// Where the tracker believes the robot is; the errors are the truth's. Gyro draws: seed 0.
  LocalizationParams localization;
  RecorderOptions recorder;  // video and snapshots of the run (none by default)
};

struct TrackingSummary {
  std::string status;  // "arrived", "timeout", "flipped" or "interrupted"
  std::string reason;
  double time_s = 0.0, cross_track_rms_m = 0.0, cross_track_max_m = 0.0;
  double heading_error_rms_rad = 0.0, speed_error_rms_m_s = 0.0;
  double mean_slip_m_s = 0.0;  // the wheels' slip (VehicleState::slip) over every physics step
  double energy_j = 0.0, distance_m = 0.0;
};

/// Checks the spec without running it (the tracker and its params, the rate, the timeout, the
/// path's length, the localization's params); returns every tracker parameter's value. Throws
/// core::InputError.
ParamValues ValidateTrackingSpec(const TrackingSpec& spec);

/// Runs the tracker and writes nothing: summary.json's figures. Throws core::InputError for bad
/// input before the physics starts. Runs on the calling thread; several may run at once.
TrackingSummary RunTracking(const TrackingSpec& spec, std::stop_token stop = {});

/// Runs the tracker into folder `out` (staged: a failed run leaves none). Refuses a non-empty
/// `out` unless `force`. Throws core::InputError for bad input before the physics starts.
TrackingSummary RunTrackingToFolder(const TrackingSpec& spec, const std::string& out, bool force,
                                    std::stop_token stop = {});

}  // namespace autoscan::trial
