#pragma once
// The planners and trackers that ship with autoscan, registered before any other.

#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

PlannerEntry PaperPlannerEntry();
PlannerEntry GreedyPlannerEntry();
PlannerEntry RandomWalkPlannerEntry();
PlannerEntry NextBestViewPlannerEntry();
PlannerEntry FrontierPlannerEntry();
PlannerEntry FermatSpiralPlannerEntry();
TrackerEntry PurePursuitTrackerEntry();
TrackerEntry StanleyTrackerEntry();

}  // namespace autoscan::trial
