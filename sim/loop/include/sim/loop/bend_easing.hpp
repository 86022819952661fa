#pragma once
/// @file bend_easing.hpp
/// A line eased through its sharp bends inside a band (the geometry of the drivable reference,
/// drivable_reference.hpp): the least-bending line through a bend inside a band goes wide before
/// it, hugs the inside at its apex and goes wide after it, as a driver takes a bend tighter than
/// the car turns comfortably.

#include <vector>

#include "sim/scenario/road_network.hpp"

namespace sim {

/// Where and how a line is eased (ease_sharp_bends).
struct EaseOptions {
  double kappa_max = 0.14;  ///< samples sharper than this [1/m] ...
  int reach = 40;           ///< ... and this many samples either side of them are eased
  double weight = 1e-4;     ///< on the squared offset from the original, against the bending
  double trust_m = 0.25;    ///< sideways step of one linearised solve at most [m]
  int max_steps = 80;       ///< linearised solves per stretch at most
  int max_rounds = 300;     ///< active-set solves per linearised solve at most
};

/// `points` (about a constant step apart) eased near its sharp bends: where the three-point
/// curvature (neighbours two samples apart) exceeds o.kappa_max, and o.reach samples either side
/// (never the first or last two), the samples move to minimise the sum of squared second
/// differences (the bending) plus o.weight times the squared offsets from the original line,
/// while each stays beside the original line within its band (room_left[i] to the left of the
/// original line's direction at the nearest point, room_right[i] to the right, interpolated).
/// Sequential convex steps: the box-constrained QP of sideways moves along the current line's
/// normals (at most o.trust_m each, a primal active set with a dense Cholesky: a stretch is a few
/// hundred samples at most), then the stretch's samples spread evenly again. Every sample outside
/// the eased stretches is returned unchanged. Pure function of its inputs.
std::vector<Point2> ease_sharp_bends(const std::vector<Point2>& points,
                                     const std::vector<double>& room_left,
                                     const std::vector<double>& room_right, const EaseOptions& o);

/// Largest three-point curvature (neighbours `span` samples apart) of a polyline [1/m].
double max_curvature(const std::vector<Point2>& points, int span = 2);

/// For each sample of `eased` (ease_sharp_bends of `original`, index by index), the arc length
/// along `original` of its nearest point there, made non-decreasing; unmoved samples keep their
/// own arc length.
std::vector<double> arc_along(const std::vector<Point2>& original,
                              const std::vector<Point2>& eased);

}  // namespace sim
