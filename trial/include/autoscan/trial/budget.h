#pragma once
/// A trial's budget: distance, time or energy (the wheel motors' mechanical energy plus a constant
/// idle power), and what is left of it in metres of path for the planner (Algorithm 1 of the
/// paper ends when the next planned path costs more than that).

#include <string>

namespace autoscan::trial {

enum class BudgetKind { kDistance, kTime, kEnergy };

struct Budget {
  BudgetKind kind = BudgetKind::kTime;
  double value = 600.0;  // [m], [s] or [Wh]
};

/// "distance", "time" or "energy"; and the unit "m", "s" or "Wh".
const char* BudgetKindName(BudgetKind kind);
const char* BudgetUnit(BudgetKind kind);
/// The kind named `name` ("distance", "time", "energy"); throws core::InputError otherwise.
BudgetKind ParseBudgetKind(const std::string& name);

class BudgetMeter {
 public:
  /// Throws core::InputError for a budget that is not a positive finite number.
  BudgetMeter(const Budget& budget, double idle_power_w);
  /// Totals since the trial started: time [s], distance [m], wheel-motor energy [J].
  void Update(double time, double distance, double motor_energy);
  /// In the budget's unit: m, s or Wh.
  double used() const;
  double limit() const { return budget_.value; }
  bool exhausted() const { return used() >= budget_.value; }
  /// What is left as metres of path, at the cost per metre measured so far (after the first
  /// 5 m; before that at 2 s/m, i.e. with 40 W of motor power over the idle power).
  double RemainingMetres() const;
  /// Motor energy plus idle energy so far [J].
  double energy_j() const { return motor_j_ + idle_w_ * time_; }
  const char* unit() const { return BudgetUnit(budget_.kind); }
  const char* kind() const { return BudgetKindName(budget_.kind); }

 private:
  Budget budget_;
  double idle_w_;
  double time_ = 0, distance_ = 0, motor_j_ = 0;
};

}  // namespace autoscan::trial
