#pragma once
/// @file box_distance.hpp
/// Signed distance from a point to an oriented rectangle, with its first and second derivatives
/// in the point: the clearance of a collision circle's centre from a moving obstacle's box.

#include "planner/types.hpp"

namespace planner {

/// Distance and derivatives of one point from a box.
struct BoxDistance {
  double dist = 0.0;           ///< > 0 outside, < 0 inside (minus the depth) [m]
  double grad[2] = {0, 0};     ///< d dist / d (x, y)
  double hess[3] = {0, 0, 0};  ///< d2 dist / (dx dx, dx dy, dy dy)
};

/// Signed distance of p from the box. Outside, it is the Euclidean distance to the nearest edge or
/// corner: continuously differentiable, its Hessian zero beside an edge and (I - n n^T) / dist
/// beside a corner. Inside, it is the larger of the two (negative) distances to the edges.
BoxDistance box_distance(Point2 p, const PredictedBox& box);

}  // namespace planner
