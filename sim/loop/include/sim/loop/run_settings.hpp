#pragma once
/// @file run_settings.hpp
/// The planner settings of a run (defaults, the scenario's overrides, the iteration budget) and
/// run.json, the record of the settings that a renderer needs to redraw the run.

#include <nlohmann/json.hpp>

#include "planner/types.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

struct RunOptions;

/// The planner settings of a run: the scenario's (the closed loop's defaults with its
/// overrides), with the iteration budget that replaces the wall clock, and the stall rescue's.
struct PlannerSetup : PlannerSettings {
  planner::SolverOptions rescue_options;  ///< the stall rescue's cold solve
  /// The rescue's, from the other guess (guess_follows_corridor flipped; Replanner::plan).
  planner::SolverOptions other_guess_options;
};

PlannerSetup planner_setup(const Scenario& s, int iteration_budget);

/// run.json without the simulator's version: the scenario, the vehicle, `planner` (every
/// option, horizon, dt, and the iteration budget), `limits` (with the derived kappa_max and
/// dkappa_max) and `weights`, by the names of planner_settings.hpp.
nlohmann::json run_json(const Scenario& s, const RunOptions& o, const PlannerSetup& p);

}  // namespace sim
