#pragma once
/// @file run_summary.hpp
/// What a run counts while it runs, and summary.json (outcome, counts, latency, clearance,
/// comfort).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/loop/monitor.hpp"
#include "sim/scenario/outcome.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

/// Counts and extremes of a run.
struct RunStats {
  int failed_cycles = 0;    ///< planner failures
  int cutoff_feasible = 0;  ///< cycles the wall clock ended, with a feasible iterate
  int cutoff_none = 0;      ///< ... without one
  int retried_cycles = 0;   ///< solved cold too
  int squeezed_parked = 0;  ///< parked cars passed with the squeeze margin
  int traffic_holds = 0;    ///< oncoming vehicles held for the ego (each hold counted once)
  int traffic_yields = 0;   ///< vehicles the simulation kept from driving into the ego (World)
  std::vector<double> latency_ms, iterations;
  Clearance clearance;
  nlohmann::json collisions = nlohmann::json::array();
  double max_abs_a = 0, max_abs_j = 0, max_lat = 0, max_dk = 0;
  double corridor_ms = 0, plan_ms = 0, world_ms = 0;  ///< time spent in each phase
  /// The comfort extremes of one fine step from `before` to `s` under control u.
  void comfort(const planner::State& before, const planner::State& s, const planner::Control& u);
};

/// summary.json. `cycles`: the rows of cycles.csv; `signal`: SIGINT, SIGTERM or 0.
nlohmann::json summary_json(const Scenario& s, const Verdict& v, double sim_time_s, int cycles,
                            const RunStats& st, int signal, double wall_s);

}  // namespace sim
