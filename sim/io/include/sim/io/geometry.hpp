#pragma once
/// @file geometry.hpp
/// Oriented rectangles for the harness's own collision checks (separating axes), independent of
/// the planner's circles.

#include <array>

#include "planner/types.hpp"

namespace sim {

using planner::Point2;

/// Centre, heading [rad], length along the heading, width [m].
struct OrientedBox {
  double x = 0, y = 0, heading = 0, length = 0, width = 0;
  std::array<Point2, 4> corners() const;  ///< counter-clockwise from rear right
  OrientedBox inflated(double margin) const {
    return {x, y, heading, length + 2 * margin, width + 2 * margin};
  }
};

/// The footprint of a vehicle whose rear-axle centre is at state s.
OrientedBox footprint(const planner::State& s, const planner::VehicleParams& v);

/// True if the rectangles overlap (touching counts), by the separating-axis theorem.
bool overlap(const OrientedBox& a, const OrientedBox& b);

/// Distance between two rectangles (0 if they overlap).
double distance(const OrientedBox& a, const OrientedBox& b);

/// Distance from p to segment ab.
double point_segment_distance(Point2 p, Point2 a, Point2 b);

/// The polyline with the points dropped that lie within `tol` [m] of the line through the
/// points kept around them (Douglas-Peucker; the ends are kept). A densely resampled line keeps
/// its corners and arcs and loses its straight runs.
planner::Polyline2 simplify_polyline(const planner::Polyline2& pts, double tol);

/// Point in polygon (even-odd rule); the polygon is closed implicitly.
bool inside_polygon(Point2 p, const std::vector<Point2>& poly);

}  // namespace sim
