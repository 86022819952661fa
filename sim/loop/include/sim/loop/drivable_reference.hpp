#pragma once
/// @file drivable_reference.hpp
/// The planner's reference line at bends the car cannot follow (issue 8, stalls at sharp bends).
/// The lane's centre line turns sharper than the car's turning radius at many junctions of the
/// real maps (a corner of 60-100 degrees between two straight lanes, or a junction's internal
/// lane bent to 3-4 m). The lateral cost pulls the car onto that centre line up to the corner;
/// there it turns at its tightest, swings out, arrives pointing past the turn with its front at
/// the outer side, and stands (no forward motion keeps it inside the corridor). A driver takes
/// such a bend wide before it, at the inner side at its apex and wide after it. The drivable
/// reference is the centre line eased so (ease_sharp_bends) within the corridor's actor-free
/// extents less half the car's width and a margin. It only places the lateral cost; the corridor
/// (the constraints), the travel limits and the collision and road-departure checks are
/// unchanged.

#include <utility>
#include <vector>

#include "planner/types.hpp"
#include "sim/loop/bend_easing.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

struct DrivableReferenceOptions {
  double step = 0.5;        ///< samples along the centre line [m]
  double max_shift = 2.0;   ///< a sample moves at most this far sideways [m]
  double clearance = 1.25;  ///< ... and stays this far inside the road's extents [m]
  double moved_m = 1e-3;    ///< samples moved less than this count as unmoved [m]
  EaseOptions ease;         ///< ease.kappa_max: the curvature the car drives comfortably
};

/// A route's centre line eased through its sharp bends (ease_sharp_bends) within the room the
/// road leaves beside it, once per route: every sample carries the route's arc length where it
/// came from, so that every cycle's window slices the same line (warm starts see the same
/// reference from cycle to cycle).
class DrivableReference {
 public:
  DrivableReference() = default;
  /// `extents`: how far the road reaches to the (left, right) of the centre line at s = k o.step
  /// (road_extents); a sample missing there has no room (the line stays the centre line).
  DrivableReference(const RoutePath& path, const std::vector<std::pair<double, double>>& extents,
                    const DrivableReferenceOptions& o);

  /// True if some sample between the route's arc lengths s0 and s1 was moved.
  bool moved_within(double s0, double s1) const;
  /// The bent line between the route's arc lengths s0 and s1 (clamped to the route).
  Polyline2 slice(double s0, double s1) const;
  /// Arc length along the bent line at the route's arc length s (clamped) [m].
  double arc_at(double s) const;

 private:
  double step_ = 0.5, length_ = 0.0, moved_m_ = 1e-3;
  std::vector<Point2> line_;   ///< at s = k step_, the last at length_
  std::vector<double> s_;      ///< route arc length of each sample
  std::vector<double> arc_;    ///< arc length along line_
  std::vector<double> shift_;  ///< how far each sample moved [m]
  Point2 at(double s) const;
  /// Index of the first sample whose route arc length is past s (at most the last).
  size_t sample_after(double s) const;
};

}  // namespace sim
