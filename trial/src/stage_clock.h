#pragma once
// Wall-clock time spent per stage of a trial, for metrics.json's "compute" block: where a run's
// real time goes (ray casting, the planner, ...), to compare machines and settings.

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace autoscan::trial {

class StageClock {
 public:
  enum Stage : std::size_t {
    kPhysics,
    kLidar,
    kMap,
    kCoverage,
    kPlanner,
    kRecorder,
    kLocalization,
    kCount
  };
  static constexpr std::array<std::string_view, kCount> kNames = {
      "physics", "lidar", "map", "coverage", "planner", "video", "localization"};

  /// Adds the wall time from its construction to its destruction to one stage.
  class Scope {
   public:
    Scope(StageClock& clock, Stage stage)
        : clock_(clock), stage_(stage), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      clock_.seconds_[stage_] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StageClock& clock_;
    Stage stage_;
    std::chrono::steady_clock::time_point start_;
  };

  /// Adds wall time measured elsewhere (on another thread) to one stage.
  void Add(Stage stage, double seconds) { seconds_[stage] += seconds; }

  double seconds(Stage stage) const { return seconds_[stage]; }

  /// (stage, wall seconds) for every stage, in the order above.
  std::vector<std::pair<std::string, double>> Seconds() const {
    std::vector<std::pair<std::string, double>> out;
    for (std::size_t k = 0; k < kCount; ++k) out.emplace_back(kNames[k], seconds_[k]);
    return out;
  }

 private:
  std::array<double, kCount> seconds_{};
};

}  // namespace autoscan::trial
