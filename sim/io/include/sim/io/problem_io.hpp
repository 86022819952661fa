#pragma once
/// @file problem_io.hpp
/// Planning problems as JSON files: the format `planner_bench --problem` reads and the closed
/// loop writes for a failing cycle.
///
/// Keys: name, dt, horizon, start {x, y, theta, kappa, v, a}, target_speed,
/// vehicle {length, width, wheelbase[, rear_overhang]}, reference, left, right (lists of [x, y]),
/// optional reference_id, max_travel, limits {steer_max, steer_rate_max, a_min, a_max, j_min,
/// j_max, centri_acc_max, centri_jerk_max, theta_diff_max} and weights {centri_acc, centri_jerk,
/// dkappa, jerk, lat, speed, huber_lat, huber_speed, terminal} by the names of
/// planner_settings.hpp (a missing one keeps its default), optional num_circles (the solver
/// option the problem is meant for, 2..4: the circle geometry of the derived keys; a missing
/// one is the default). rear_overhang defaults to
/// planner::default_rear_overhang. Keys that
/// write_problem_json adds for readers (n, length, width, wheelbase, circle_offsets,
/// circle_radius, kappa_max, dkappa_max and the limits repeated at top level) are accepted and
/// checked for consistency; any other key is an error.

#include <nlohmann/json.hpp>
#include <string>

#include "planner/types.hpp"

namespace sim {

struct NamedProblem {
  std::string name;
  planner::PlanningProblem problem;
  int num_circles = planner::SolverOptions{}.num_circles;  ///< the solver option it carries
};

/// Throws InputError naming the file and the field.
NamedProblem load_problem_json(const std::string& path);
NamedProblem problem_from_json(const nlohmann::json& j, const std::string& file);

/// The full problem, the number of collision circles it is solved with, and the derived keys (n,
/// the geometry of those circles, limits in SI units).
nlohmann::json problem_to_json(const std::string& name, const planner::PlanningProblem& p,
                               int num_circles = planner::SolverOptions{}.num_circles);
/// Writes atomically (temporary file, then rename).
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace sim
