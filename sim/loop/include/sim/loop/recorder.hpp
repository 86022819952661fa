#pragma once
/// @file recorder.hpp
/// The record phase: everything a run writes besides run.json and summary.json, as CSV files in
/// the run's folder (trajectory, actors, cycles; plans, the built corridors and the corridors
/// the planner used unless turned off; the road around the route). Every stream is checked after
/// each cycle: a full disk stops the run at the first failed write (within a buffer's worth of
/// data), naming the file (OutputError).

#include <fstream>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/loop/actor.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// One row of cycles.csv.
struct CycleRow {
  int cycle = 0;
  double t = 0.0;
  const planner::PlanResult* result = nullptr;
  bool fallback = false;  ///< the plan failed; the previous one is driven
  double corridor_ms = 0.0;
  const CorridorBuild* corridor = nullptr;
  int retry_iterations = 0;
  const char* kept = "";  ///< which plan a rescued cycle kept ("", "warm", "cold")
};

/// Replaces the characters that would break a CSV field (comma, newline, quote) by ';'.
std::string csv_text(std::string s);

class Recorder {
 public:
  /// Creates the CSV files in `dir` with their headers; `plans_too`: plans.csv, corridors.csv,
  /// corridors_used.csv.
  Recorder(const std::string& dir, bool plans_too);
  void state(double t, const planner::State& s);
  void actor_rows(double t, const std::vector<Actor>& actors);
  void cycle(const CycleRow& row);
  /// A plan's states and controls (`kind` plan or guess), if plans are written.
  void plan_rows(int cycle, const char* kind, const std::vector<planner::State>& states,
                 const std::vector<planner::Control>& controls, double dt);
  void corridor_rows(int cycle, const CorridorBuild& c);
  /// The corridor as the planner used it (PlanResult::used_*, after its smoothing and
  /// resampling), without the points that lie within kUsedCorridorTolerance (plan_io.hpp) of the
  /// line through their neighbours: a renderer draws it as it is.
  void used_corridor_rows(int cycle, const planner::PlanResult& r);
  /// Throws OutputError naming the first stream whose write failed.
  void check() const;
  /// Hands every row written so far to the files (a process that aborts loses nothing before).
  void flush();
  void close();
  int cycle_rows() const { return cycle_rows_; }

 private:
  std::string dir_;
  std::ofstream traj_, actors_, cycles_, plans_, corridors_, used_corridors_;
  bool write_plans_;
  int cycle_rows_ = 0;
};

/// The road around the route (lanes and junction outlines within 120 m of its bounding box) into
/// `file`, so that a run renders from its files.
void write_road_csv(const std::string& file, const RoadNetwork& net, const RoutePath& path);

}  // namespace sim
