#include <algorithm>
#include <mutex>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/scanning_planner.h"
#include "builtins.h"

namespace autoscan::trial {
namespace {

// Entries by name, the built-in ones first; entries are never removed, so pointers to them stay
// valid (a re-registered name replaces the entry's contents in place).
template <class Entry>
struct Registry {
  std::mutex mutex;
  std::vector<std::unique_ptr<Entry>> entries;

  void Add(Entry entry) {
    const std::lock_guard lock(mutex);
    for (auto& e : entries) {
      if (e->name == entry.name) {
        *e = std::move(entry);
        return;
      }
    }
    entries.push_back(std::make_unique<Entry>(std::move(entry)));
  }
  std::vector<const Entry*> All() {
    const std::lock_guard lock(mutex);
    std::vector<const Entry*> out;
    for (const auto& e : entries) out.push_back(e.get());
    return out;
  }
  const Entry& Find(const std::string& name, const char* what) {
    std::vector<std::string> names;
    for (const Entry* e : All()) {
      if (e->name == name) return *e;
      names.push_back(e->name);
    }
    throw core::InputError(std::string("--") + what + " " + name + ": unknown " + what +
                           core::DidYouMeanSuffix(name, names) + "; the " + what +
                           "s are: " + core::JoinNames(names));
  }
};

Registry<PlannerEntry>& PlannerRegistry() {
  static Registry<PlannerEntry>* registry = [] {
    auto* r = new Registry<PlannerEntry>;  // never destroyed: entries outlive static users
    r->Add(PaperPlannerEntry());
    r->Add(GreedyPlannerEntry());
    r->Add(RandomWalkPlannerEntry());
    r->Add(NextBestViewPlannerEntry());
    r->Add(FrontierPlannerEntry());
    r->Add(FermatSpiralPlannerEntry());
    return r;
  }();
  return *registry;
}

Registry<TrackerEntry>& TrackerRegistry() {
  static Registry<TrackerEntry>* registry = [] {
    auto* r = new Registry<TrackerEntry>;
    r->Add(PurePursuitTrackerEntry());
    r->Add(StanleyTrackerEntry());
    return r;
  }();
  return *registry;
}

}  // namespace

void RegisterPlanner(PlannerEntry entry) { PlannerRegistry().Add(std::move(entry)); }
std::vector<const PlannerEntry*> Planners() { return PlannerRegistry().All(); }

std::pair<std::vector<Eigen::Vector3f>, std::size_t> ScanningPlanner::MapSample(
    std::size_t at_most) const {
  const sim::FieldCloud map = Map();
  return {EveryKth(map.points, at_most, [](const Eigen::Vector3f& p) { return p; }),
          map.points.size()};
}
const PlannerEntry& FindPlanner(const std::string& name) {
  return PlannerRegistry().Find(name, "planner");
}

void RegisterTracker(TrackerEntry entry) { TrackerRegistry().Add(std::move(entry)); }
std::vector<const TrackerEntry*> Trackers() { return TrackerRegistry().All(); }
const TrackerEntry& FindTracker(const std::string& name) {
  return TrackerRegistry().Find(name, "tracker");
}

}  // namespace autoscan::trial
