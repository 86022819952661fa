#pragma once
/// @file sumo_world.hpp
/// The one adapter to SUMO: turns libsumo's string ids, front-bumper positions and compass
/// angles into the project's value types. In-process libsumo by default; libtraci drives a
/// separate sumo or sumo-gui process with the same API, so that a run can be watched live.
/// libsumo holds one simulation per process.

#include <memory>
#include <string>

#include "sim/loop/world.hpp"

namespace sim {

struct SumoOptions {
  bool traci = false;  ///< use libtraci and a separate process
  bool gui = false;    ///< with libtraci: sumo-gui instead of sumo
  double step = 0.1;   ///< SUMO step length [s]
};

std::unique_ptr<World> make_sumo_world(const SumoOptions& options);

/// SUMO_HOME for Debian's sumo-tools if unset (so SUMO neither warns nor looks up schemas).
void ensure_sumo_home();

}  // namespace sim
