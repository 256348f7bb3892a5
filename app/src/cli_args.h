#pragma once
// Flags and values several subcommands share: poses, --param, the budget and the recording.

#include <optional>
#include <string>
#include <vector>

#include "autoscan/core/errors.h"
#include "autoscan/core/params.h"
#include "autoscan/core/pose.h"
#include "autoscan/trial/recording.h"
#include "autoscan/trial/trial.h"
#include "flags.h"

namespace autoscan::app {

/// "x,y,yaw_deg" (metres, degrees) as a planar pose; throws core::InputError naming --pose.
core::Pose2 ParsePose(const std::string& text);

/// "key=value" assignments as overrides, in order; throws core::InputError naming the bad one.
trial::ParamOverrides ParseParams(const std::vector<std::string>& assignments);

/// Adds the repeatable `--param key=value` option.
void AddParamOption(CLI::App& cmd, std::vector<std::string>& assignments);

/// --localization NAME (truth, odometry): where the planner, tracker and map believe the robot is.
void AddLocalizationOption(CLI::App& cmd, std::string& name);
/// The mode --localization names; InputError naming the valid ones otherwise.
trial::LocalizationMode LocalizationModeOf(const std::string& name);

/// The budget flags (--budget-m, --budget-s, --budget-wh; at most one).
struct BudgetFlags {
  std::optional<double> metres, seconds, watt_hours;
  /// The three flags, --help naming `fallback`, the budget when none is given.
  void Add(CLI::App& cmd, const trial::Budget& fallback = {});
  /// The budget they give, the fallback when none is given.
  trial::Budget Resolve() const;
  bool Given() const { return metres || seconds || watt_hours; }

 private:
  trial::Budget fallback_;
};

/// The recording flags of `run` and `drive`: --video, --camera, --fps, --width, --height,
/// --snapshot-every, --display-points and --no-overlay (stored as its negation in `overlay`).
void AddRecorderFlags(CLI::App& cmd, trial::RecorderOptions& recorder, bool& no_overlay);

/// One flag per field of a params table, named by its key with `prefix` ("--ground-cell"), with
/// its meaning, unit and default in --help; Apply() sets the ones given and validates.
template <class P>
class TableFlags {
 public:
  TableFlags(const core::ParamTable<P>& table, std::string prefix)
      : table_(table), prefix_(std::move(prefix)) {}
  TableFlags(const TableFlags&) = delete;
  TableFlags& operator=(const TableFlags&) = delete;

  void Add(CLI::App& cmd) {
    const std::vector<core::ParamDoc> docs = table_.Docs();
    values_.reserve(docs.size());  // the options hold pointers into it
    names_.reserve(docs.size());
    for (const core::ParamDoc& d : docs) {
      values_.emplace_back(d.key, d.default_value);
      names_.push_back(core::FormatValue(d, d.default_value));
      const std::string flag = "--" + prefix_ + d.key;
      if (d.type == core::ParamType::kChoice) {  // by name, read in Apply()
        std::string names;
        for (const std::string& c : d.choices) names += (names.empty() ? "" : ", ") + c;
        WithDefault(cmd, flag, names_.back(), d.meaning + " (one of " + names + ")");
      } else {
        WithDefault(cmd, flag, values_.back().second,
                    d.meaning + (d.unit.empty() ? "" : " [" + d.unit + "]") + " (" +
                        d.range.Describe() + ")");
      }
    }
    docs_ = docs;
    cmd_ = &cmd;
  }
  /// `params` with the given flags set. Throws core::InputError naming the flag.
  P Apply(P params = {}) const {
    try {
      for (std::size_t k = 0; k < values_.size(); ++k) {
        const std::string flag = "--" + prefix_ + values_[k].first;
        if (!Given(*cmd_, flag)) continue;
        const double value = docs_[k].type == core::ParamType::kChoice
                                 ? core::ParseValue(docs_[k], names_[k], flag)
                                 : values_[k].second;
        table_.Set(params, values_[k].first, value, "--" + prefix_);
      }
      table_.Validate(params, "--" + prefix_);
    } catch (const core::InputError& e) {
      throw core::InputError(NameOf(*cmd_) + ": " + e.what());
    }
    return params;
  }

 private:
  const core::ParamTable<P>& table_;
  std::string prefix_;
  std::vector<std::pair<std::string, double>> values_;
  std::vector<std::string> names_;  // a choice's value by name
  std::vector<core::ParamDoc> docs_;
  const CLI::App* cmd_ = nullptr;
};

/// The footer of --help listing the planners, the trackers and the parameter keys of the given
/// planner and tracker with their defaults.
std::string TrialHelpFooter(const std::string& planner, const std::string& tracker);

}  // namespace autoscan::app
