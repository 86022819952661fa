#pragma once
// Lateral steps between consecutive lanes of a route, and the eased line through them.
//
// Real maps join lanes whose centres do not line up: where a one-way street becomes two-way the
// lane moves half a lane to the side inside a junction 3 m long, and where a sidewalk widens
// SUMO's lanes step 1.6 m sideways at a node of no length (issue 8: hersfeld_passable-7,
// berlin_passable-32). The joined centre line then has a sideways piece (up to 90 degrees to the
// road) that the corridor's sides, offset along its normals, fold at, and that no car follows.
// The line is eased instead: it moves over the step along a ramp of a few metres on the lane that
// has room for it (before the step if the road there reaches as far as the next lane, after it if
// the next road reaches back to the previous lane, else half on each), and the lanes' extents
// are kept where they are (corridor_extents subtracts RoutePath::offset_at).

#include <vector>

#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim::jogs {

/// A step is eased when the next lane's start lies at least this far to the side of the
/// previous lane's end [m]...
constexpr double kMinStep = 0.3;
/// ... the two lanes' directions differ by less than this [rad] (20 deg) ...
constexpr double kMaxAngle = 0.3490658503988659;
/// ... the step is steeper than this (sideways over along the junction: tan 10 deg) ...
/// ... within a junction at most kMaxJunction long, and at most kMaxStep to the side (the ramp
/// is then at most kMaxRamp long); wider offsets are junctions that the lanes cross, whose
/// internal lanes are the line.
constexpr double kMaxSlope = 0.17632698070846498;
constexpr double kMaxJunction = 4.0;  // [m]
constexpr double kMaxStep = 2.5;      // [m]
/// The ramp is this many times the step long, within [kMinRamp, kMaxRamp] [m] (1:8, at most
/// 11 degrees in its middle: a lane shift at urban speed).
constexpr double kRampPerStep = 8.0;
constexpr double kMinRamp = 5.0, kMaxRamp = 20.0;
/// Points along a ramp are this far apart [m].
constexpr double kRampStep = 1.0;

/// Marks the steps of `pieces` (their ramps and shifts; internal lanes across a step `skipped`).
void ease_steps(const RoadNetwork& net, std::vector<PathPiece>& pieces);

/// The lane's centre line shifted sideways by the piece's ramps (left positive), resampled every
/// kRampStep along them.
Polyline2 eased_shape(const PathPiece& piece);

/// The line's offset from the piece's lane centre at `u` metres into a piece whose line is `span`
/// long (left positive): each shift fades over its ramp as a smoothstep.
double piece_offset(const PathPiece& piece, double u, double span);

}  // namespace sim::jogs
