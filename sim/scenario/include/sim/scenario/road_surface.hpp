#pragma once
/// @file road_surface.hpp
/// Which points are on the road: within half a lane width of a passenger lane's centre line, or
/// inside a junction. The harness's road-departure check, independent of the corridor.

#include <memory>

#include "sim/scenario/road_network.hpp"

namespace sim {

class RoadSurface {
 public:
  explicit RoadSurface(const RoadNetwork& net);
  ~RoadSurface();
  /// True if p lies on a passenger lane (within width/2 + tolerance of its centre line) or
  /// inside a junction's outline.
  bool on_road(Point2 p, double tolerance = 0.05) const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace sim
