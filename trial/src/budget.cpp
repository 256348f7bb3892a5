#include "autoscan/trial/budget.h"

#include <algorithm>
#include <cmath>

#include "autoscan/core/errors.h"

namespace autoscan::trial {

const char* BudgetKindName(BudgetKind kind) {
  switch (kind) {
    case BudgetKind::kDistance:
      return "distance";
    case BudgetKind::kTime:
      return "time";
    case BudgetKind::kEnergy:
      return "energy";
  }
  return "?";
}

const char* BudgetUnit(BudgetKind kind) {
  switch (kind) {
    case BudgetKind::kDistance:
      return "m";
    case BudgetKind::kTime:
      return "s";
    case BudgetKind::kEnergy:
      return "Wh";
  }
  return "?";
}

BudgetKind ParseBudgetKind(const std::string& name) {
  for (const BudgetKind k : {BudgetKind::kDistance, BudgetKind::kTime, BudgetKind::kEnergy}) {
    if (name == BudgetKindName(k)) return k;
  }
  throw core::InputError("budget kind '" + name + "': must be distance, time or energy");
}

BudgetMeter::BudgetMeter(const Budget& budget, double idle_power_w)
    : budget_(budget), idle_w_(idle_power_w) {
  if (!(budget.value > 0) || !std::isfinite(budget.value)) {
    const char* flag = budget.kind == BudgetKind::kDistance ? "m"
                       : budget.kind == BudgetKind::kTime   ? "s"
                                                            : "wh";
    throw core::InputError(std::string("--budget-") + flag + ": must be a positive number");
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

}  // namespace autoscan::trial
