#pragma once
/// @file perceive.hpp
/// The perceive phase: what the loop reads from the world about the other vehicles.

#include <string>
#include <vector>

#include "sim/io/geometry.hpp"
#include "sim/loop/actor.hpp"
#include "sim/loop/world.hpp"

namespace sim {

/// Every other vehicle the world reports now.
std::vector<Actor> perceive(World& world);

/// SUMO inserts a routes file's vehicles departing at 0 in the same step as the ego, without
/// seeing it: one on the ego's start footprint is an impossible scenario, not a collision.
/// Throws InputError naming `file` (the routes file) and the vehicle.
void check_start_clear(const std::vector<Actor>& actors, const OrientedBox& ego, double t,
                       const std::string& file);

}  // namespace sim
