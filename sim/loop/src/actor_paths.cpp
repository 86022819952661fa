#include "sim/loop/actor_paths.hpp"

#include "sim/io/errors.hpp"

namespace sim {

void ActorPaths::attach(std::vector<Actor>& actors) {
  std::map<std::string, Entry> next;
  for (Actor& a : actors) {
    if (a.kind != Actor::Kind::kTraffic || a.route_ahead.empty()) continue;
    Entry e;
    if (const auto it = cache_.find(a.id); it != cache_.end() &&
                                           it->second.route == a.route_ahead &&
                                           it->second.lane == a.lane_index) {
      e = it->second;
    } else {
      e.route = a.route_ahead;
      e.lane = a.lane_index;
      try {
        e.path = std::make_shared<const RoutePath>(
            RoutePath::build(net_, a.route_ahead, std::max(0, a.lane_index), "route of " + a.id));
      } catch (const InputError&) {
        e.path = nullptr;  // a route the map does not connect: predicted as before
      }
    }
    a.path = e.path;
    next.emplace(a.id, std::move(e));
  }
  cache_ = std::move(next);  // vehicles that left are forgotten
}

}  // namespace sim
