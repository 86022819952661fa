#pragma once
/// @file run_data.hpp
/// A finished run read back from its folder (summary.json, run.json, trajectory.csv, actors.csv,
/// cycles.csv, plans.csv, corridors.csv, road.csv): everything a renderer needs, without the map
/// or SUMO.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/io/geometry.hpp"
#include "sim/io/loop_settings.hpp"
#include "sim/io/planner_settings.hpp"

namespace sim {

struct TimedState {
  double t = 0.0;
  planner::State s;
};

struct ActorSample {
  std::string id, kind;  ///< kind: parked or traffic
  OrientedBox box;
  double speed = 0.0;
};

struct CycleRecord {
  int cycle = 0;
  double t = 0.0;
  std::string status;
  int iterations = 0;
  double solve_ms = 0.0;
  bool warm_start = false, fallback = false;
};

struct PlanRecord {
  std::vector<planner::State> states, guess;
  std::vector<planner::Control> controls;
};

struct CorridorRecord {
  planner::Polyline2 reference, left, right;
};

struct RoadLane {
  std::string id;
  bool passenger = true;
  double width = 3.2;
  planner::Polyline2 shape;
};

struct RoadGeometry {
  std::vector<RoadLane> lanes;
  std::vector<planner::Polyline2> junctions;
};

struct RunData {
  std::string dir;
  nlohmann::json summary, run;
  std::vector<TimedState> trajectory;
  std::vector<double> actor_times;               ///< sorted sample times
  std::vector<std::vector<ActorSample>> actors;  ///< per actor time
  std::vector<CycleRecord> cycles;
  std::map<int, PlanRecord> plans;
  std::map<int, CorridorRecord> corridors;       ///< as the corridor builder made them (raw)
  std::map<int, CorridorRecord> used_corridors;  ///< as the planner used them (corridors_used.csv)
  RoadGeometry road;
  planner::VehicleParams vehicle;
  planner::CollisionCircles circles;
  /// run.json's planner, limits and weights (a field an older run did not record keeps its
  /// default).
  PlannerSettings settings;
  /// run.json's loop, through the table of loop_settings.hpp (a run before it was recorded
  /// keeps the defaults).
  LoopSettings loop;

  /// The actors at the sample time closest to t (empty if none).
  const std::vector<ActorSample>& actors_at(double t) const;
  /// The executed state at time t (nearest sample).
  planner::State ego_at(double t) const;
};

/// Reads a run folder. Throws InputError naming the file (and line or field) when a file is
/// missing or malformed; plans.csv, corridors.csv and corridors_used.csv may be absent (runs
/// with --no-plans, or runs before corridors_used.csv), and
/// are not read with `with_plans = false` (what the score needs is in the other files).
RunData load_run(const std::string& dir, bool with_plans = true);

}  // namespace sim
