#pragma once
/// @file builtin_problems.hpp
/// The synthetic problems of the test suite and the benchmark, after the paper's figures, with
/// the obstacles their corridors were cut from (for independent collision checks).

#include <string>
#include <vector>

#include "planner/types.hpp"

namespace planner {

/// An oriented rectangle (centre, heading [rad], length along the heading, width) [m].
struct Box {
  double x = 0, y = 0, heading = 0, length = 0, width = 0;
};

struct BuiltinProblem {
  std::string name;
  std::string description;
  PlanningProblem problem;
  std::vector<Box> obstacles;  ///< static obstacles the corridor was cut from
  bool feasible = true;        ///< false: the planner must report infeasible
};

/// Breakpoints (s, lateral offset) of a boundary along a reference line; equal s make a wall.
using OffsetProfile = std::vector<std::pair<double, double>>;

/// Points of the reference line offset laterally by the profile (positive left), sampled at the
/// breakpoints and every `step` metres between them.
Polyline2 offset_polyline(const Polyline2& reference, const OffsetProfile& profile, double step);

/// A path from `start` heading `heading`, made of pieces (length [m], curvature [1/m]), sampled
/// every `step` metres.
Polyline2 make_path(Point2 start, double heading,
                    const std::vector<std::pair<double, double>>& pieces, double step);

/// A vehicle driving on from `box` along its heading at `speed` [m/s]: its box, enlarged by
/// `margin` on every side, at the time of each of p's states.
MovingObstacle constant_velocity(const std::string& id, const Box& box, double speed,
                                 const PlanningProblem& p, double margin = 0.2);

/// Moves p's predicted obstacles `steps` states on in time (for replanning the same problem a
/// few cycles later): box i becomes box i + steps, continued at the last step's velocity.
void advance_obstacles(PlanningProblem& p, int steps);

/// All built-in problems: fig5_obstacle, obstacle_accelerate, cruise_6s, narrow_passage, s_curve,
/// u_turn, coarse_bend, lane_change, standstill_start, high_speed_curve, infeasible_narrow,
/// yield_oncoming.
std::vector<BuiltinProblem> builtin_problems();
/// One of them by name; throws std::invalid_argument for an unknown name.
BuiltinProblem builtin_problem(const std::string& name);

}  // namespace planner
