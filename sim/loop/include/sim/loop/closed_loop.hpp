#pragma once
/// @file loop/closed_loop.hpp
/// One closed-loop run as an object that owns its state and advances one planning period per
/// step(), through the phases perceive (world -> actors), corridor (the map around the ego),
/// plan (Replanner: warm start, cold rescue), record, execute (the ego's fine steps under the
/// FallbackPolicy, with the collision and road monitors) and judge (goal, time limit, progress).
/// run_scenario (sim/closed_loop.hpp) drives it; tests drive it against a fake world.

#include <memory>
#include <optional>
#include <vector>

#include "planner/planner.hpp"
#include "sim/io/problem_log.hpp"
#include "sim/loop/actor_paths.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/loop/drivable_reference.hpp"
#include "sim/loop/ego.hpp"
#include "sim/loop/fallback.hpp"
#include "sim/loop/monitor.hpp"
#include "sim/loop/recorder.hpp"
#include "sim/loop/replanner.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/loop/run_scenario.hpp"
#include "sim/loop/run_settings.hpp"
#include "sim/loop/run_summary.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// The planner calls of a run; empty ones are planner::Planner objects with the scenario's
/// settings (tests put scripted planners here).
struct LoopPlanners {
  PlanFunction cycle;        ///< every cycle
  PlanFunction rescue;       ///< the cold re-solve of a stalled or failed warm cycle
  PlanFunction other_guess;  ///< the rescue from the other guess (Replanner::plan)
};

class ClosedLoop {
 public:
  /// Creates the run's files in options.out_dir (which must exist) and the planners; throws
  /// OutputError or InputError.
  ClosedLoop(const Scenario& scenario, const RoadNetwork& net, World& world,
             const RunOptions& options, LoopPlanners planners = {});
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// Starts the world, writes run.json and the first rows. Throws InputError if a vehicle of a
  /// routes file is inserted on the ego's start footprint.
  void start();
  /// One planning period. Returns true once the run has ended (verdict() says how).
  bool step();
  /// Ends the run as an error (an exception from the world, a signal).
  void end_with_error(const std::string& reason) { verdict_ = Verdict{Outcome::kError, reason}; }
  /// Closes the world and the files and writes summary.json.
  RunResult finish();

  double time() const { return t_; }
  const planner::State& ego() const { return ego_.state(); }
  const std::optional<Verdict>& verdict() const { return verdict_; }
  const RunStats& stats() const { return stats_; }

 private:
  void change_lane_if_due();
  CorridorBuild build_corridor_now(double* ms);
  planner::PlanningProblem problem_for(const CorridorBuild& cb) const;
  DrivableReference drivable_reference() const;
  void use_drivable_reference(const CorridorBuild& cb, planner::PlanningProblem& prob) const;
  PlannedCycle plan(const planner::PlanningProblem& p, const CorridorBuild& cb);
  void record(const planner::PlanningProblem& p, const PlannedCycle& pc, const CorridorBuild& cb,
              double corridor_ms);
  void execute();
  void advance_world();
  void judge(const CorridorBuild& cb);
  bool oncoming_in_reach(const CorridorBuild& cb) const;
  EgoPlacement placement() const;

  const Scenario& sc_;
  const RoadNetwork& net_;
  World& world_;
  RunOptions opt_;
  std::chrono::steady_clock::time_point wall0_;
  Recorder rec_;
  PlannerSetup setup_;
  std::unique_ptr<planner::Planner> planner_, rescue_planner_, other_guess_planner_;
  Replanner replanner_;
  FallbackPolicy fallback_;
  const planner::VehicleParams veh_;
  const double front_m_;  ///< rear axle to front bumper
  RoadSurface road_;
  EgoVehicle ego_;
  RoutePath path_;
  RoadReach reach_;             ///< of road_ beside path_, to clip the corridor to
  DrivableReference drivable_;  ///< path_'s centre line bent where the car cannot follow it
  std::vector<JunctionSpan> junctions_;  ///< path_'s stretches inside junctions
  std::vector<TrafficHold> holds_;       ///< oncoming vehicles waiting for the ego (last build)
  std::vector<std::string> cut_;         ///< actors cut out of the corridor (last build)
  std::vector<std::string> squeezed_;    ///< parked cars passed with the squeeze margin
  double oncoming_wait_since_ = -1.0;    ///< standing for oncoming traffic since [s]; < 0: not
  ActorPaths actor_paths_;               ///< the lanes the traffic will drive along
  int lane_epoch_ = 0;
  const double s_goal_;
  double s_ego_;
  ProgressMonitor progress_;
  std::unique_ptr<ProblemLogWriter> problem_log_;
  nlohmann::json run_;
  int substeps_;
  double h_;  ///< fine step [s]

  RunStats stats_;
  std::optional<Verdict> verdict_;
  double t_ = 0.0;
  int cycle_ = 0;
  int problem_files_ = 0;
  std::vector<Actor> actors_;
};

}  // namespace sim
