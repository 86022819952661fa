#pragma once
/// @file fallback.hpp
/// What the ego drives: the last successful plan's controls from the time it was made; when the
/// planner fails, the rest of that plan; beyond its horizon, comfortable braking to a stand.

#include <vector>

#include "planner/types.hpp"

namespace sim {

class FallbackPolicy {
 public:
  /// `dt`: the plans' step [s]; braking towards `brake_a` [m/s^2] with jerk `brake_j` [m/s^3].
  explicit FallbackPolicy(double dt, double brake_a = -2.0, double brake_j = 2.0)
      : dt_(dt), brake_a_(brake_a), brake_j_(brake_j) {}
  /// A successful plan made at time t0 [s] replaces the one driven.
  void adopt(const std::vector<planner::Control>& controls, double t0);
  /// The cycle's plan failed: the previous one goes on.
  void plan_failed() { ++failed_in_row_; }
  int failed_in_row() const { return failed_in_row_; }
  /// True if time t [s] is beyond the driven plan's horizon (or there is none yet).
  bool exhausted(double t) const;
  /// The control for the ego in state s over the fine step [t, t + h].
  planner::Control control(const planner::State& s, double t, double h) const;

 private:
  double dt_, brake_a_, brake_j_;
  std::vector<planner::Control> active_;
  double t0_ = 0.0;
  int failed_in_row_ = 0;
};

}  // namespace sim
