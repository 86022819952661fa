#pragma once
/// @file loop/junction_clear.hpp
/// "Don't block the junction": a car that would come to a stop with part of its body inside a
/// junction it has not yet entered waits before the junction instead, so that the traffic that
/// crosses or leaves the junction is not held up by the car (hersfeld_passable-5, issue 8: the
/// ego turned into a street and stopped in the junction behind a parked car, beside which an
/// oncoming car waited at its red light). The corridor builder moves such a travel limit before
/// the junction (corridor_limits.cpp, limit_before_junction).
#include <vector>

#include "sim/scenario/route_path.hpp"

namespace sim {

/// A stretch [a, b] of a route path inside a junction [m along the path].
struct JunctionSpan {
  double a = 0.0, b = 0.0;
};

/// The path's internal lanes as spans, joined across normal pieces shorter than `join` [m]
/// (Bad Hersfeld's 0.2 m edges between the junctions of one crossing).
std::vector<JunctionSpan> junction_spans(const RoutePath& path, double join = 1.0);

/// Where the car will stop (the corridor builder's travel limit), and the ego now (all along
/// the path) [m].
struct PlannedStop {
  double ego_front = 0.0;   ///< the ego's front bumper now
  double speed = 0.0;       ///< the ego's speed now [m/s]
  double stop_front = 0.0;  ///< the front bumper where the car stops
  double stop_rear = 0.0;   ///< the rear bumper there
  double route_end = 0.0;   ///< the path's length
};

/// The junction ahead of the ego's front bumper `front` (the first span starting after it, or
/// less than `slack` [m] before it), or -1 for none or if the front is inside a junction.
int junction_ahead(const std::vector<JunctionSpan>& spans, double front, double slack);

/// The index of the first junction span that the stop reaches into, or -1: none, or the stop is
/// at the route's end, or the ego has entered the junction already, or it cannot stop before the
/// junction's start less `margin` [m] at `decel` [m/s^2]. A car standing (below 0.5 m/s) up to
/// 2 m past a junction's start counts as before it (a hold leaves its bumper there: the planner
/// holds the front circle, along its reference line, bent in a turn).
int junction_blocked(const std::vector<JunctionSpan>& spans, const PlannedStop& stop,
                     double decel = 3.0, double margin = 0.5);

}  // namespace sim
