#pragma once
/// @file scenario.hpp
/// Scenario files (YAML): the map, the ego's route, start, goal and vehicle, parked cars,
/// traffic, planner overrides and the expected outcome. One loader maps the file onto these
/// structs; unknown keys are errors, and every error names the file and the field.

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/io/geometry.hpp"
#include "sim/io/loop_settings.hpp"
#include "sim/io/planner_settings.hpp"
#include "sim/scenario/road_network.hpp"

namespace sim {

enum class CorridorMode { kOwnLane, kSameDirection, kWholeRoad };
const char* to_string(CorridorMode m);

struct ParkedCar {
  std::string id;  ///< "parked_<k>"
  std::string edge;
  int lane = 0;
  double pos = 0.0;        ///< along the lane to the car's centre [m]
  double lat = 0.0;        ///< centre's offset from the lane centre, + left [m]
  double length = 4.6;     ///< [m]
  double width = 1.8;      ///< [m]
  double angle_deg = 0.0;  ///< relative to the lane direction [deg]
};

struct Flow {
  std::vector<std::string> route;
  double period = 5.0;  ///< [s] between insertions
  int lane = 0;         ///< departure lane on route[0]
  double speed = 10.0;  ///< departure and cruising (maximum) speed [m/s]
  double pos = -1.0;    ///< departure position on route[0] [m]; < 0: SUMO's "base"
  double begin = 0.0;   ///< first insertion [s]
  double end = std::numeric_limits<double>::infinity();  ///< no insertions after [s]
};

struct LaneChange {
  double time = -1.0;  ///< switch the reference lane at this time [s]; < 0: none
  int lane = 0;        ///< to this lane index (on the current and following edges)
};

struct EgoSpec {
  std::vector<std::string> route;
  int start_lane = 0;
  double start_pos = 0.0;    ///< rear axle, along the lane [m]
  double start_speed = 0.0;  ///< [m/s]
  std::string goal_edge;
  double goal_pos = 0.0;       ///< [m]
  double target_speed = 10.0;  ///< [m/s]
  planner::VehicleParams vehicle;
  LaneChange lane_change;
};

struct Scenario {
  std::string file;  ///< the YAML file it came from
  std::string name;
  std::string map;         ///< network path, resolved relative to the file
  double duration = 40.0;  ///< [s]
  std::uint64_t seed = 0;
  EgoSpec ego;
  CorridorMode corridor = CorridorMode::kSameDirection;
  std::vector<ParkedCar> parked;
  std::string route_file;  ///< SUMO routes file, resolved (may be empty)
  std::vector<Flow> flows;
  /// The closed loop's defaults with the scenario's `planner:` overrides applied (parsed and
  /// checked at load time).
  PlannerSettings planner = closed_loop_defaults();
  std::string expect = "success";
  LoopSettings loop;
};

/// The footprint where the scenario puts a parked car (empty if its lane is not in `net`).
OrientedBox parked_box(const RoadNetwork& net, const ParkedCar& car);

/// Reads and checks a scenario file (syntax, types, ranges; not the map). Throws InputError.
Scenario load_scenario(const std::string& path);

/// Checks the scenario against its network: edges exist and connect, lanes exist, positions are
/// on their lanes, parked cars are on their lanes. Throws InputError naming the scenario file.
void validate_scenario(const Scenario& s, const RoadNetwork& net);

/// Checks the planner settings a run of the scenario would use (`planner`, its vehicle and
/// speeds) with the planner's own checks, and that the linear solver can be
/// loaded. Throws InputError naming the scenario field. load_scenario calls it.
void check_planner_settings(const Scenario& s);

/// The outcomes a run can end with.
bool is_outcome(const std::string& s);

}  // namespace sim
