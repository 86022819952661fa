#pragma once
// The free width beside parked cars, as the random families decide passability (internal).

#include <vector>

#include "sim/io/geometry.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

/// The corridor builder's uncut extents at arc length s of the path: the lane extents for `mode`,
/// clipped to the road surface's reach (as build_corridor clips them) when `reach` is given.
std::pair<double, double> uncut_extent(const RoadNetwork& net, const RoutePath& path,
                                       CorridorMode mode, const RoadReach* reach, double s);

/// The narrowest free gap beside `target` [m]: at stations every 0.1 m along the path in
/// [s_from, s_to], the normal to the path is cut by every box (uncut width: uncut_extent), and
/// the widest free piece counts; the minimum over the stations whose normal crosses `target`.
/// Infinite if no station's normal crosses it.
double curb_gap(const RoadNetwork& net, const RoutePath& path, CorridorMode mode,
                const RoadReach* reach, const std::vector<OrientedBox>& boxes,
                const OrientedBox& target, double s_from, double s_to);

}  // namespace sim
