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

/// Versions of everything that determines a result: git revision, Ipopt and SUMO versions,
/// compiler, build type, host CPU.
nlohmann::json provenance();

/// Creates a directory (and parents); throws std::runtime_error naming it on failure.
void make_dirs(const std::string& path);

}  // namespace sim
