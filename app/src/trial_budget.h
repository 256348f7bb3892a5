#pragma once
// A trial's budget: distance, time or energy (the wheel motors' mechanical energy plus a constant
// idle power), and what is left of it in metres of path for the planner (Algorithm 1 ends when
// the next planned path costs more than that).

#include <string>

#include "trial.h"

namespace autoscan::app {

class BudgetMeter {
 public:
  /// Throws core::InputError for a budget that is not a positive finite number.
  BudgetMeter(const TrialBudget& budget, double idle_power_w);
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
  const char* unit() const;
  const char* kind() const;

 private:
  TrialBudget budget_;
  double idle_w_;
  double time_ = 0, distance_ = 0, motor_j_ = 0;
};

}  // namespace autoscan::app
