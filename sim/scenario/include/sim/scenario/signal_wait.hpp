#pragma once
/// @file signal_wait.hpp
/// How long traffic lights may hold a car on its route: a scenario's duration must cover the
/// drive and the waits at red lights (a drawn run that stood 20 s at a red light timed out
/// 2 s after it turned green: hersfeld_passable-91).

#include <string>
#include <vector>

#include "sim/scenario/road_network.hpp"

namespace sim {

/// The longest a car may wait at link `link` of a light with these phases: the longest run of
/// consecutive phases (around the cycle) in which the link is not green [s]; 0 for a link that
/// is green in every phase, never green, or beyond the states. Green is SUMO's G, g, s (stop,
/// then go), o and O (off).
double longest_red(const std::vector<SignalPhase>& phases, int link);

/// The sum over a route's consecutive edges of the longest red of the connections between
/// them (the greatest over their lanes) [s].
double route_signal_wait(const RoadNetwork& net, const std::vector<std::string>& route);

}  // namespace sim
