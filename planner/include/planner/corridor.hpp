#pragma once
/// @file corridor.hpp
/// Corridor preprocessing: validation, rounding of sharp corners on the safe side, densification
/// to a fine step, and the R-tree index of each polyline.

#include <memory>
#include <string>

#include "planner/polyline.hpp"
#include "planner/types.hpp"

namespace planner {

/// Which side of a directed boundary the drivable corridor lies on.
enum class CorridorSide { kLeftOfBoundary, kRightOfBoundary };

/// Rounds every corner of `pts` that is convex as seen from the corridor (the corridor's interior
/// angle is below 180 degrees, e.g. where a parked car's end meets the road edge) with a circular
/// fillet of `radius` tangent to both edges, sampled at `step`. A fillet lies inside the
/// corridor's wedge, so the smoothed boundary only ever removes drivable area: it never moves
/// into an obstacle. The fillet's tangent length is limited to half of each adjacent edge so that
/// neighbouring fillets never overlap. Corners convex towards the obstacle (its protruding
/// corners) are kept: rounding them safely would cut corridor width, and the exact signed distance
/// to a vertex is already continuously differentiable there, so the collision constraint's
/// feasible set is round around them anyway. Corners turning less than `min_angle` are kept.
Polyline2 smooth_boundary(const Polyline2& pts, CorridorSide corridor, double radius,
                          double min_angle, double step);

/// True when the two polylines intersect or touch.
bool polylines_intersect(const Polyline2& a, const Polyline2& b);

struct CorridorOptions {
  bool smooth = true;
  bool resample = true;
  double step = 0.1;
  double radius = 2.0;
  double min_angle = 0.05;
  bool build_index = true;
};

/// The three polylines as the optimizer uses them.
struct PreparedCorridor {
  Polyline reference;
  Polyline left;
  Polyline right;
};

/// Validates and preprocesses a corridor. Throws std::invalid_argument with a message naming the
/// field ("reference", "left", "right") on fewer than two distinct points, non-finite
/// coordinates, or crossing sides.
std::unique_ptr<PreparedCorridor> prepare_corridor(const Polyline2& reference, const Polyline2& left,
                                                   const Polyline2& right,
                                                   const CorridorOptions& options);

/// Width of the corridor measured along the reference line's normal at arc length s: the distance
/// between the nearest crossings of the normal with the left and the right boundary (up to
/// `reach` on each side). Returns +inf where a side is not crossed within reach.
double corridor_width_at(const PreparedCorridor& c, double s, double reach = 30.0);

}  // namespace planner
