#pragma once
/// @file corridor.hpp
/// Corridor preprocessing: validation, rounding of sharp corners on the safe side, densification
/// to a fine step, and the R-tree index of each polyline.

#include <memory>
#include <string>

#include "planner/deadline.hpp"
#include "planner/polyline.hpp"
#include "planner/types.hpp"

namespace planner {

/// Which side of a directed boundary the drivable corridor lies on.
enum class CorridorSide { kLeftOfBoundary, kRightOfBoundary };

/// Lines and arcs, and how far the path may lie on the obstacle's side of the raw polygon.
struct SmoothedPath {
  std::vector<PathElement> elements;
  double margin = 0.0;  ///< [m]; the collision constraint adds it to the circle radius
};

/// Rounds the corners of a corridor boundary without ever moving it into an obstacle.
///
/// - First, small dents are bridged: where the boundary between two protruding corners lies
///   entirely on the obstacle's side of the chord between them (at most `fill_depth` deep and
///   `fill_span` long), the chord replaces it (the gap between two parked cars, the jagged inner
///   corner of a junction outline). That only removes drivable area.
/// - A corner that turns towards the corridor (its interior angle is below 180 degrees, e.g.
///   where a parked car's end meets the road edge, or the outer side of a bend) gets a circular
///   fillet tangent to both edges. The fillet lies inside the corridor's wedge, so it only
///   removes drivable area; it is as large as half of each adjacent edge allows (all of an edge
///   whose other end keeps a sharp corner; neighbouring fillets join at the edge midpoints),
///   cuts at most `max_cut` from the corner unless `min_radius` asks for a larger radius.
/// - A gentle corner that turns away from the corridor (the inner side of a bend sampled as a
///   polygon) gets the same fillet limited to a bulge of `max_bulge` onto the obstacle's side;
///   the largest such bulge is returned as a margin that the collision constraint adds to the
///   circles' radius, which is the same as moving the whole boundary that far into the
///   corridor: the result is again on the safe side everywhere.
/// - Sharp corners that turn away from the corridor (an obstacle's protruding corner) are kept:
///   rounding them safely would cut corridor width, and the exact signed distance to a vertex is
///   continuously differentiable there, so the collision constraint is round around them anyway.
///
/// The result is made of lines and arcs, tangent-continuous along bends; on a polygon, Ipopt meets
/// a kink of the feasible set at every vertex of a sampled curve and cycles between them
/// (measured on the 1 m S-curve).
SmoothedPath smooth_boundary(const Polyline2& pts, CorridorSide corridor,
                             const SmoothingOptions& o);

/// Rounds every corner of a reference line (both directions) with fillets as large as the edges
/// allow, cutting at most max_cut.
SmoothedPath smooth_reference(const Polyline2& pts, const SmoothingOptions& o);

/// True when the two polylines intersect or touch.
bool polylines_intersect(const Polyline2& a, const Polyline2& b);

/// The corridor options of a plan() call with these solver options and this vehicle (the
/// planner's own choice, recorded in PlanResult::corridor_options).
CorridorOptions corridor_options(const SolverOptions& o, const VehicleParams& veh);

/// The three paths as the optimizer uses them.
struct PreparedCorridor {
  Polyline reference;
  Polyline left;
  Polyline right;
  double left_margin = 0.0;   ///< added to the clearance the circles keep from `left` [m]
  double right_margin = 0.0;  ///< ... and from `right`
};

/// Validates and preprocesses a corridor. Throws std::invalid_argument with a message naming the
/// field ("reference", "left", "right") on fewer than two distinct points, non-finite
/// coordinates, or crossing sides.
std::unique_ptr<PreparedCorridor> prepare_corridor(const Polyline2& reference,
                                                   const Polyline2& left, const Polyline2& right,
                                                   const CorridorOptions& options);

/// Width of the corridor measured along the reference line's normal at arc length s: the distance
/// between the nearest crossings of the normal with the left and the right boundary (up to
/// `reach` on each side). Returns +inf where a side is not crossed within reach.
double corridor_width_at(const PreparedCorridor& c, double s, double reach = 30.0);

/// Where along the reference the car can drive: for stations every metre in [s_from, s_to], the
/// reference's own offset (0) clamped into the band that keeps `clearance` from both boundaries
/// (the band's middle where it is narrower), then stretched `preview` metres ahead so that a
/// controller tracking it moves over before an obstacle, not at it.
struct LateralTarget;
/// Stops early (with the stations so far) once `deadline` has passed.
LateralTarget corridor_target(const PreparedCorridor& c, double s_from, double s_to,
                              double clearance, double preview, const Deadline* deadline = nullptr);

/// Throws std::invalid_argument naming the side if a raw boundary runs against the reference
/// line, if the left boundary lies right of the right one, or if the reference stays more than
/// kMaxReferenceOutside metres outside the corridor.
void check_corridor_orientation(const PreparedCorridor& c, const Polyline2& left,
                                const Polyline2& right);

}  // namespace planner
