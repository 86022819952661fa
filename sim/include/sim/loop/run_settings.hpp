#pragma once
/// @file run_settings.hpp
/// The planner settings of a run (defaults, the scenario's overrides, the iteration budget) and
/// run.json, the record of the settings that a renderer needs to redraw the run.

#include <nlohmann/json.hpp>

#include "planner/types.hpp"
#include "sim/scenario.hpp"

namespace sim {

struct RunOptions;

/// The planner settings of a run: the defaults, the scenario's overrides, and the iteration
/// budget that replaces the wall clock.
struct PlannerSetup {
  planner::SolverOptions options;
  planner::SolverOptions rescue_options;  ///< the stall rescue's cold solve
  planner::Limits limits;
  planner::Weights weights;
  double horizon = 6.0;  ///< [s]
  double dt = 0.1;       ///< [s]
};

/// Throws InputError for a bad override (load_scenario has checked them already).
PlannerSetup planner_setup(const Scenario& s, int iteration_budget);

/// run.json without the simulator's version.
nlohmann::json run_json(const Scenario& s, const RunOptions& o, const PlannerSetup& p);

}  // namespace sim
