#pragma once
/// @file road_surface.hpp
/// Which points are on the road: within half a lane width of a passenger lane's centre line, in
/// the mitred outer corner of a lane's bend (SUMO offsets lanes with mitred corners, so two lanes
/// side by side meet there without a gap), or inside a junction. The harness's road-departure
/// check, independent of the corridor.

#include <memory>
#include <optional>
#include <vector>

#include "sim/scenario/road_network.hpp"

namespace sim {

/// The part of a lane's surface that its mitred outer corner at v (between the segments a-v and
/// v-b, half width h) adds to the capsules of the two segments: the polygon from v over the two
/// sides' corners to where the sides meet, clipped at 2 h along each side for turns over 127
/// degrees. None where the lane runs straight on.
std::optional<std::vector<Point2>> miter_wedge(Point2 a, Point2 v, Point2 b, double h);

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
