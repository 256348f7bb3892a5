// Stanley's law for a skid-steer base (planner::Stanley) behind the tracker interface: keys
// "stanley.*", registered as "stanley".

#include "autoscan/planner/stanley.h"
#include "builtins.h"
#include "tracker_entry.h"

namespace autoscan::trial {

TrackerEntry StanleyTrackerEntry() {
  return LawTrackerEntry<planner::Stanley>(
      "stanley",
      "Stanley's law (Thrun et al. 2006) as a yaw rate for skid steer: heading error plus "
      "atan(k e / (k_soft + v)), the path's curvature fed forward; the pure pursuit's speed "
      "regulations, turn in place and forward check",
      "stanley.", &planner::StanleyParamTable);
}

}  // namespace autoscan::trial
