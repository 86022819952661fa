#pragma once
/// @file line_up.hpp
/// Lining up with a squeezed gap (squeeze.cpp): the plan's lateral term pulls the car to the
/// reference, which runs along the lane and into the parked car; before a gap barely wider than
/// the car the reference moves over to the gap's middle, eased in before the car and out after
/// it, so that the plan lines up early instead of swerving in at the last metres. A window with
/// such a gap plans on this line, not on the drivable reference (drivable_reference.hpp).

namespace sim {

/// A gap to line up with, along a corridor's window (arc length of the route's centre line from
/// the window's start).
struct LineUp {
  double s0 = 0.0, s1 = 0.0;  ///< the parked car's extent along the window [m]
  double centre = 0.0;        ///< the gap's middle, left of the centre line [m]
  /// How far the reference is moved over at s, as a share of `centre`: 1 beside the car, easing
  /// to 0 over kEase before and after it (half a cosine).
  double weight(double s) const;
  static constexpr double kEase = 30.0;  ///< [m]
};

}  // namespace sim
