// The regulated pure pursuit (planner::PurePursuit) behind the tracker interface: keys
// "tracker.*", registered as "pure-pursuit".

#include "autoscan/planner/tracker.h"
#include "builtins.h"
#include "tracker_entry.h"

namespace autoscan::trial {

TrackerEntry PurePursuitTrackerEntry() {
  return LawTrackerEntry<planner::PurePursuit>(
      "pure-pursuit",
      "regulated pure pursuit (Coulter 1992; nav2's regulations): speed-scaled lookahead, "
      "curvature and approach slow-down, rotation in place, forward collision check",
      "tracker.", &planner::TrackerParamTable);
}

}  // namespace autoscan::trial
