#pragma once
/// A tracker and its parameters as one YAML file: what `autoscan tune` writes and
/// `--tracker-params FILE` reads (docs/tuning.md):
///
///   tracker: stanley
///   params:
///     stanley.gain: 1.8
///     stanley.heading-gain: 3.2

#include <string>

#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

struct TrackerSettings {
  std::string tracker;    // a registered tracker (path_tracker.h)
  ParamOverrides params;  // its keys, each within its range, in the file's order
};

/// Reads and checks a settings file: a registered tracker, every key one of its parameters
/// (with a did-you-mean), every value a finite number (or a choice's name) in the key's range.
/// Throws core::InputError "FILE:LINE: FIELD: problem; fix".
TrackerSettings ReadTrackerSettings(const std::string& file);

/// The file's text, `comment` (may be empty, several lines) as '#' lines at its top; every value
/// in full precision, so that reading it back gives the same doubles.
std::string TrackerSettingsYaml(const TrackerSettings& settings, const std::string& comment);

/// Reads `file` into a spec's tracker and params: the tracker it names (an error when
/// `tracker_given` and `tracker` names another one), its params placed before `params` (the
/// command line's, which win). Throws core::InputError.
void ApplyTrackerSettings(const std::string& file, bool tracker_given, std::string& tracker,
                          ParamOverrides& params);

}  // namespace autoscan::trial
