#pragma once
/// @file actor.hpp
/// Another vehicle as the closed loop sees it (the world's output, the corridor builder's and the
/// monitors' input).

#include <optional>
#include <string>

#include "sim/io/geometry.hpp"

namespace sim {

/// Parked cars are part of the scenario's static scene; traffic moves.
enum class ActorKind { kParked, kTraffic };

/// "parked" or "traffic" (the `kind` column of actors.csv).
const char* to_string(ActorKind k);
/// The kind named by to_string, or nothing for any other text.
std::optional<ActorKind> actor_kind_from_string(const std::string& s);

/// Another vehicle: its footprint and speed.
struct Actor {
  using Kind = ActorKind;
  std::string id;
  Kind kind = Kind::kTraffic;
  OrientedBox box;     ///< footprint (centre, heading, length, width)
  double speed = 0.0;  ///< along the heading [m/s]
};

}  // namespace sim
