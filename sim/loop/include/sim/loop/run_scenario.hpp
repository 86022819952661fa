#pragma once
/// @file closed_loop.hpp
/// The testbed's closed loop: every period, read the world, build the corridor from the map,
/// plan (warm-started while the reference line stays the same), execute the plan on the
/// harness's own kinematic ego at a fine step with independent collision and road-departure
/// checks, put the ego back into the world, step it; record everything a run needs to be judged,
/// compared, rendered and reproduced.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/loop/world.hpp"
#include "sim/scenario/outcome.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

struct RunOptions {
  std::string out_dir;       ///< a new folder (or an empty one)
  std::string command_line;  ///< recorded for reproduction
  bool write_plans = true;   ///< plans.csv and corridors.csv for every cycle
  int max_failed_problem_files = 50;
  std::vector<int> dump_cycles;  ///< also write these cycles' planning problems (problems/)
  /// Every cycle's planning problem and warm-start data into problems.bin (problem_log.hpp),
  /// for `planner_bench --replay`.
  bool record_problems = false;
  /// > 0: the planner stops after this many iterations instead of at its wall-clock budget, so
  /// that the run depends on nothing but its inputs and seed (latency is still measured).
  int iteration_budget = 0;
};

struct RunResult {
  Outcome outcome = Outcome::kError;
  std::string reason;
  nlohmann::json summary;  ///< what summary.json holds
};

/// Runs a validated scenario against a not yet started world (a ClosedLoop, loop/closed_loop.hpp,
/// stepped to its end) and writes
/// the run's files into options.out_dir, summary.json last. Never throws for simulation or
/// planner failures: those are outcomes; throws OutputError at the first write that fails (then
/// no summary.json is written), and InputError if a routes file's vehicle is inserted on the
/// ego's start footprint.
RunResult run_scenario(const Scenario& scenario, const RoadNetwork& net, World& world,
                       const RunOptions& options);

/// Exit code of the testbed for a finished run: 0 if the outcome is the expected one, 1 if it is
/// another outcome, 2 for an error.
int exit_code(const Scenario& s, const RunResult& r);

/// Claims the output folder: refuses one that already holds files (another run's results), then
/// creates it and the lock file `run.lock` with O_EXCL, so that of two runs started into the same
/// folder exactly one proceeds. Throws InputError naming the folder.
void prepare_out_dir(const std::string& dir);

/// From now on SIGINT and SIGTERM do not end the process: run_scenario finishes the current
/// cycle and ends the run with outcome `error`, reason `interrupted` (summary.json written). A
/// second signal ends the process at once.
void install_stop_signals();
/// The signal that asked the run to stop (SIGINT or SIGTERM), or 0.
int stop_signal();

}  // namespace sim
