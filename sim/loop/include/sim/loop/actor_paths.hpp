#pragma once
/// @file actor_paths.hpp
/// The lanes each vehicle of the traffic will drive along, from its route as the world reports
/// it: the prediction follows them through its turns at junctions, where going straight on (or
/// against the ego's route) drove predicted boxes through the ego's path while the real car
/// turned away, and missed the ones turning into it (issue 8: every collision of the default
/// campaign at 80d8109 was with oncoming or turning traffic).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/loop/actor.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

class ActorPaths {
 public:
  explicit ActorPaths(const RoadNetwork& net) : net_(net) {}
  /// Sets each traffic actor's path from its route_ahead and lane_index (reusing the last one
  /// while they stay the same); actors without a known route, or whose route does not connect,
  /// keep a null path.
  void attach(std::vector<Actor>& actors);

 private:
  struct Entry {
    std::vector<std::string> route;
    int lane = -1;
    std::shared_ptr<const RoutePath> path;
  };
  const RoadNetwork& net_;
  std::map<std::string, Entry> cache_;
};

}  // namespace sim
