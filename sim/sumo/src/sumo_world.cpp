#include "sim/sumo/sumo_world.hpp"

#include <libsumo/libsumo.h>

#include "sumo_world_impl.hpp"

namespace sim {

std::unique_ptr<World> make_traci_world(const SumoOptions& o);  // sumo_world_traci.cpp

void ensure_sumo_home() {
  const char* h = std::getenv("SUMO_HOME");
  if (h == nullptr || *h == '\0') setenv("SUMO_HOME", "/usr/share/sumo", 1);
}

std::unique_ptr<World> make_sumo_world(const SumoOptions& o) {
  if (o.traci) return make_traci_world(o);
  using LibsumoWorld = sumo_detail::SumoWorldT<libsumo::Simulation, libsumo::Vehicle,
                                               libsumo::VehicleType, libsumo::Route>;
  return std::make_unique<LibsumoWorld>(o);
}

}  // namespace sim
