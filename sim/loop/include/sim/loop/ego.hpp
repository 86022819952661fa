#pragma once
/// @file ego.hpp
/// The kinematic ego vehicle the harness integrates itself (classical RK4 of the continuous
/// model at a fine step), from the plan's controls. This is deliberately not the planner's
/// quadrature model, so that a mismatch between the two would show.

#include "planner/types.hpp"

namespace sim {

class EgoVehicle {
 public:
  /// The rear-axle model needs no dimensions: the state's curvature is the path's.
  explicit EgoVehicle(const planner::State& s) : s_(s) {}
  const planner::State& state() const { return s_; }
  /// Advances by h [s] with constant jerk and curvature rate. The speed never goes below zero:
  /// at standstill a braking acceleration is held at zero (the car stands).
  void step(const planner::Control& u, double h);

 private:
  planner::State s_;
};

/// The control a plan commands `tau` seconds after its start (constant per step of `dt`);
/// `exhausted` is set beyond the plan's horizon.
planner::Control plan_control(const std::vector<planner::Control>& controls, double dt, double tau,
                              bool* exhausted);

/// Comfortable braking: jerk towards `a_brake` (< 0), straight steering rate towards zero
/// curvature change.
planner::Control brake_control(const planner::State& s, double a_brake, double j_abs, double h);

}  // namespace sim
