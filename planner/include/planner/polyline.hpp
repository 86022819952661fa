#pragma once
/// @file polyline.hpp
/// A directed polyline with the projection function P of the paper: nearest point, signed
/// lateral distance, arc length and interpolated heading, each with its exact derivatives with
/// respect to the query point. The nearest segment is found through an R-tree (O(log n)) or by
/// the paper's naive linear scan; both give the same distance.

#include <memory>

#include "planner/types.hpp"

namespace planner {

/// Result of projecting a point onto a polyline.
struct Projection {
  int segment = 0;          ///< index of the nearest segment
  double t = 0.0;           ///< parameter on it, 0..1 (beyond only on the extended end segments)
  bool at_vertex = false;   ///< nearest feature is an interior vertex (not a segment's interior)
  Point2 foot;              ///< nearest point
  double dist = 0.0;        ///< signed distance, positive to the left of the direction [m]
  double grad[2] = {0, 0};  ///< d dist / d (x, y)
  double hess[3] = {0, 0, 0};  ///< d2 dist / (dx dx, dx dy, dy dy)
  double s = 0.0;           ///< arc length of the foot from the first point [m]
  double s_grad[2] = {0, 0};
  double heading = 0.0;     ///< direction at the foot, interpolated between vertices [rad]
  double heading_grad[2] = {0, 0};
  double curvature = 0.0;   ///< d heading / d s on the segment [1/m]
};

/// Immutable directed polyline with an optional R-tree over its segments.
///
/// The first and last segments are extended to infinity, so that points beyond the ends get a
/// lateral distance rather than a distance to an end point. Headings are unwrapped along the
/// polyline (they may leave [-pi, pi]). Construction throws std::invalid_argument when there are
/// fewer than two distinct points or a coordinate is not finite; consecutive duplicate points are
/// dropped.
class Polyline {
 public:
  explicit Polyline(const Polyline2& points, bool build_index = true);
  ~Polyline();
  Polyline(Polyline&&) noexcept;
  Polyline& operator=(Polyline&&) noexcept;
  Polyline(const Polyline&) = delete;
  Polyline& operator=(const Polyline&) = delete;

  const Polyline2& points() const { return pts_; }
  int num_segments() const { return static_cast<int>(pts_.size()) - 1; }
  double length() const { return cum_s_.back(); }
  bool has_index() const { return static_cast<bool>(index_); }

  /// Segment whose closed extent is nearest to p (ties: any of them).
  int nearest_segment(Point2 p, ProjectionMethod method) const;
  /// Full projection with derivatives. kIndex falls back to the scan if no index was built.
  Projection project(Point2 p, ProjectionMethod method) const;
  /// Projection given the nearest segment.
  Projection project_on(Point2 p, int segment) const;

  /// Parameters u in [0, 1] at which the segment a + u (b - a) crosses the polyline.
  std::vector<double> crossings(Point2 a, Point2 b) const;

  /// Point and heading at arc length s (clamped to [0, length]).
  Point2 point_at(double s) const;
  double heading_at(double s) const;
  /// Heading of segment k (unwrapped).
  double segment_heading(int k) const { return seg_heading_[k]; }
  double vertex_s(int k) const { return cum_s_[k]; }

 private:
  struct Index;
  Polyline2 pts_;
  std::vector<double> seg_len_;
  std::vector<double> cum_s_;
  std::vector<Point2> tangent_;
  std::vector<double> seg_heading_;
  std::vector<double> vertex_heading_;
  std::unique_ptr<Index> index_;
};

/// Densify: keep every vertex and split each segment into equal pieces no longer than step.
Polyline2 resample(const Polyline2& pts, double step);

/// Arc length of a polyline [m].
double polyline_length(const Polyline2& pts);

}  // namespace planner
