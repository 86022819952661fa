#pragma once
/// @file scenario_parts.hpp
/// The parts of load_scenario (private to sim_scenario), one per section of a scenario file:
/// each reads its section of `root` into `s` and fails naming the file and the field.

#include <yaml-cpp/yaml.h>

#include "scenario_reader.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim::scenario_yaml {

/// ego: route, start, goal, target_speed, vehicle, lane_change (scenario_ego.cpp).
void read_ego(const Reader& r, const YAML::Node& ego, Scenario& s);
/// parked: the parked cars (scenario_actors.cpp).
void read_parked(const Reader& r, const YAML::Node& parked, Scenario& s);
/// traffic: route_file and flows (scenario_actors.cpp).
void read_traffic(const Reader& r, const YAML::Node& traffic, Scenario& s);
/// planner: the overrides of the planner's settings, in file order (scenario_planner.cpp).
void read_planner_overrides(const Reader& r, const YAML::Node& planner, PlannerSettings* s);

}  // namespace sim::scenario_yaml
