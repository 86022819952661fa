#pragma once
// Road networks made in memory (no SUMO, no files) for tests of the loop: one edge "E0" whose
// lanes follow a straight line or a circular arc.

#include "sim/scenario/road_network.hpp"

namespace sim::fake {

/// A straight road along +x from (0, 0), `lanes` lanes of `width` metres, lane 0 rightmost with
/// its centre line on y = 0 (lane k at y = k * width).
RoadNetwork straight_road(double length, int lanes = 1, double width = 3.2);

/// A left-hand bend: lane 0's centre line is an arc of `radius` metres around (0, radius) from
/// (0, 0), heading +x, through `angle` radians (sampled every metre); further lanes inside it.
RoadNetwork curved_road(double radius, double angle, int lanes = 1, double width = 3.2);

}  // namespace sim::fake
