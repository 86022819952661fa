#pragma once
/// @file line_up.hpp
/// Lining up with a squeezed gap (squeeze.cpp): the plan's lateral term pulls the car to the
/// reference, which runs along the lane and into the parked car; before a gap barely wider than
/// the car the reference moves over to the gap's middle, eased in before the car and out after
/// it, so that the plan lines up early instead of swerving in at the last metres. Where the loop
/// plans on the drivable reference (drivable_reference.hpp, the centre line eased through sharp
/// bends), that line is moved over the same way, so that a gap at a bend is lined up with too.

#include <functional>

#include "sim/io/geometry.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// A gap to line up with, along a corridor's window (arc length of the route's centre line from
/// the window's start).
struct LineUp {
  double s0 = 0.0, s1 = 0.0;  ///< the parked car's extent along the window [m]
  double centre = 0.0;        ///< the gap's middle, left of the centre line [m]
  /// How far the reference is moved over at s: 1 beside the car, easing to 0 over kEase before
  /// and after it (half a cosine).
  double weight(double s) const;
  static constexpr double kEase = 30.0;  ///< [m]
};

/// The line `base` (its point at each window arc length s in [0, len], the window starting at
/// the route's arc length window_s0) moved over to the gap's middle by the weight w(s):
/// (1 - w) base(s) + w (the centre line's point at s moved `centre` to its left), every `step`.
Polyline2 lined_up(const LineUp& g, const RoutePath& path, double window_s0, double len,
                   const std::function<Point2(double)>& base, double step = 0.5);

}  // namespace sim
