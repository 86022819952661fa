#pragma once
/// @file plan_io.hpp
/// CSV files of planned trajectories and corridors, and the provenance record of a run.

#include <nlohmann/json.hpp>
#include <string>

#include "planner/types.hpp"

namespace sim {

/// `t,x,y,theta,kappa,v,a,j,dkappa`: j and dkappa of the step that starts at that row, 0 on the
/// last row.
void write_trajectory_csv(const std::string& path, const std::vector<double>& t,
                          const std::vector<planner::State>& states,
                          const std::vector<planner::Control>& controls);

/// `kind,x,y` with kind reference, left or right.
void write_corridor_csv(const std::string& path, const planner::Polyline2& reference,
                        const planner::Polyline2& left, const planner::Polyline2& right);

/// corridors_used.csv leaves out the points of the planner's corridor that lie within this of
/// the line through the points it keeps [m]: a fifth of a pixel at 100 px/m. The file then has
/// about as many rows as corridors.csv (curvy_parked: 157k rows, corridors.csv 123k; 627k rows
/// at 0.1 mm).
inline constexpr double kUsedCorridorTolerance = 2e-3;

/// The name of a cycle's files: cycle_0042 (images, problem files).
std::string cycle_name(int cycle);

/// The corridor options as JSON (run.json's `corridor`: what the planner prepares corridors
/// with).
nlohmann::json corridor_options_json(const planner::CorridorOptions& c);

/// Versions of everything that determines a result: git revision, Ipopt and SUMO versions,
/// compiler, build type, host CPU.
nlohmann::json provenance();

/// Creates a directory (and parents); throws std::runtime_error naming it on failure.
void make_dirs(const std::string& path);

}  // namespace sim
