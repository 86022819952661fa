#pragma once
/// @file ego.hpp
/// The kinematic ego vehicle the harness integrates itself (classical RK4 of the continuous
/// model at a fine step), from the plan's controls. This is deliberately not the planner's
/// quadrature model, so that a mismatch between the two would show.

#include "planner/types.hpp"

namespace sim {

class EgoVehicle {
 public:
  EgoVehicle(const planner::State& s, const planner::VehicleParams& v) : s_(s), vehicle_(v) {}
  const planner::State& state() const { return s_; }
  const planner::VehicleParams& vehicle() const { return vehicle_; }
  /// Advances by h [s] with constant jerk and curvature rate. The speed never goes below zero:
  /// at standstill a braking acceleration is held at zero (the car stands).
  void step(const planner::Control& u, double h);
  /// Overrides the state (tests).
  void set_state(const planner::State& s) { s_ = s; }

 private:
  planner::State s_;
  planner::VehicleParams vehicle_;
};

/// The control a plan commands `tau` seconds after its start (constant per step of `dt`);
/// `exhausted` is set beyond the plan's horizon.
planner::Control plan_control(const std::vector<planner::Control>& controls, double dt, double tau,
                              bool* exhausted);

/// Comfortable braking: jerk towards `a_brake` (< 0), straight steering rate towards zero
/// curvature change.
planner::Control brake_control(const planner::State& s, double a_brake, double j_abs, double h);

}  // namespace sim
