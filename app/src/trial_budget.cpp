#include "trial_budget.h"

#include <algorithm>
#include <cmath>

#include "autoscan/sim/errors.h"

namespace autoscan::app {

BudgetMeter::BudgetMeter(const TrialBudget& budget, double idle_power_w)
    : budget_(budget), idle_w_(idle_power_w) {
  if (!(budget.value > 0) || !std::isfinite(budget.value)) {
    throw core::InputError(std::string("--budget-") +
                           (budget.kind == BudgetKind::kDistance ? "m"
                            : budget.kind == BudgetKind::kTime   ? "s"
                                                                 : "wh") +
                           ": must be a positive number");
  }
}

void BudgetMeter::Update(double time, double distance, double motor_energy) {
  time_ = time;
  distance_ = distance;
  motor_j_ = motor_energy;
}

double BudgetMeter::used() const {
  switch (budget_.kind) {
    case BudgetKind::kDistance:
      return distance_;
    case BudgetKind::kTime:
      return time_;
    case BudgetKind::kEnergy:
      return energy_j() / 3600.0;
  }
  return 0.0;
}

double BudgetMeter::RemainingMetres() const {
  const double left = std::max(0.0, budget_.value - used());
  if (budget_.kind == BudgetKind::kDistance) return left;
  const bool measured = distance_ >= 5.0;
  if (budget_.kind == BudgetKind::kTime) {
    const double seconds_per_metre = measured ? time_ / distance_ : 2.0;
    return left / seconds_per_metre;
  }
  const double wh_per_metre =
      measured ? energy_j() / 3600.0 / distance_ : (idle_w_ + 40.0) * 2.0 / 3600.0;
  return left / wh_per_metre;
}

const char* BudgetMeter::unit() const {
  return budget_.kind == BudgetKind::kDistance ? "m"
         : budget_.kind == BudgetKind::kTime   ? "s"
                                               : "Wh";
}

const char* BudgetMeter::kind() const {
  return budget_.kind == BudgetKind::kDistance ? "distance"
         : budget_.kind == BudgetKind::kTime   ? "time"
                                               : "energy";
}

}  // namespace autoscan::app
