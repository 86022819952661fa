#pragma once
/// @file actor.hpp
/// Another vehicle as the closed loop sees it (the world's output, the corridor builder's and the
/// monitors' input).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/io/geometry.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// Parked cars are part of the scenario's static scene; traffic moves.
enum class ActorKind { kParked, kTraffic };

/// "parked" or "traffic" (the `kind` column of actors.csv).
const char* to_string(ActorKind k);
/// The kind named by to_string, or nothing for any other text.
std::optional<ActorKind> actor_kind_from_string(const std::string& s);

/// Another vehicle: its footprint and speed, and where it will drive where the world knows it.
struct Actor {
  using Kind = ActorKind;
  std::string id;
  Kind kind = Kind::kTraffic;
  OrientedBox box;     ///< footprint (centre, heading, length, width)
  double speed = 0.0;  ///< along the heading [m/s]
  /// The edges of its route from the one it is on (or leaving, inside a junction) on; empty if
  /// the world does not know it.
  std::vector<std::string> route_ahead;
  int lane_index = -1;  ///< its lane on route_ahead's first edge; -1 inside a junction
  /// Its lanes along route_ahead (ActorPaths), which the prediction follows; null if unknown.
  std::shared_ptr<const RoutePath> path;
};

}  // namespace sim
