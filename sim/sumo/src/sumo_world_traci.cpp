#include <libsumo/libtraci.h>

#include "sim/sumo/sumo_world.hpp"
#include "sumo_world_impl.hpp"

namespace sim {

std::unique_ptr<World> make_traci_world(const SumoOptions& o) {
  using TraciWorld = sumo_detail::SumoWorldT<libtraci::Simulation, libtraci::Vehicle,
                                             libtraci::VehicleType, libtraci::Route>;
  return std::make_unique<TraciWorld>(o);
}

}  // namespace sim
