#include "sim/loop/perceive.hpp"

#include "sim/io/errors.hpp"

namespace sim {

std::vector<Actor> perceive(World& world) { return world.actors(); }

void check_start_clear(const std::vector<Actor>& actors, const OrientedBox& ego, double t,
                       const std::string& file) {
  for (const Actor& a : actors) {
    if (a.kind == ActorKind::kTraffic && distance(ego, a.box) <= 0.0)
      throw InputError(file, "",
                       "vehicle '" + a.id + "' is inserted at t = " + std::to_string(t) +
                           " s on the ego's start footprint; let it depart later or elsewhere");
  }
}

}  // namespace sim
