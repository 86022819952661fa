#pragma once
/// @file polyline.hpp
/// A directed path made of straight and circular elements, with the projection function P of
/// the paper: nearest point, signed lateral distance, arc length and heading at the foot, each
/// with exact first and second derivatives with respect to the query point.
///
/// The path is sampled densely (the resampled polyline of the paper); a tree of bounding boxes
/// over runs of consecutive sample segments (an R-tree packed in path order, O(log n) per
/// query), or the paper's naive linear scan, finds the nearest sample segment, and the projection
/// is then computed exactly on the element it belongs to (or a neighbour). Arcs matter: the
/// distance to a polyline that approximates a bend is faceted (its gradient turns in steps at every
/// vertex), and Newton steps oscillate between the facets.

#include <cstdint>
#include <memory>

#include "planner/types.hpp"

namespace planner {

/// Result of projecting a point onto a path.
struct Projection {
  int segment = 0;             ///< index of the nearest sample segment
  int element = 0;             ///< index of the element of the foot
  bool at_vertex = false;      ///< nearest feature is a sharp corner between elements
  Point2 foot;                 ///< nearest point
  double dist = 0.0;           ///< signed distance, positive to the left of the direction [m]
  double grad[2] = {0, 0};     ///< d dist / d (x, y)
  double hess[3] = {0, 0, 0};  ///< d2 dist / (dx dx, dx dy, dy dy)
  double s = 0.0;              ///< arc length of the foot from the start [m]
  double s_grad[2] = {0, 0};
  double s_hess[3] = {0, 0, 0};
  double heading = 0.0;  ///< direction at the foot [rad], unwrapped along the path
  double heading_grad[2] = {0, 0};
  double heading_hess[3] = {0, 0, 0};
  double curvature = 0.0;  ///< d heading / d s at the foot [1/m]
};

/// A straight segment (kappa == 0) or a circular arc of signed curvature kappa.
struct PathElement {
  Point2 a, b;             ///< start and end point
  double length = 0.0;     ///< [m], > 0
  double kappa = 0.0;      ///< signed curvature [1/m], positive turning left
  double heading_a = 0.0;  ///< tangent direction at a [rad]
};

/// What a full search of the index learnt about the sample segments near a point, so that the
/// next search for a point nearby can skip the tree: no segment outside the listed runs (the
/// index's leaves, runs of consecutive sample segments) is nearer to `centre` than `reach`.
/// Owned by the caller, one per query point that moves a little between searches (the NLP keeps
/// one per rear axle, circle and side); it belongs to the polyline that filled it, and a search on
/// another polyline (or with an empty one) searches the tree and fills it anew. It only makes the
/// search cheaper: the nearest segment is the one found without it.
struct NearbySegments {
  static constexpr int kMaxRuns = 16;
  std::uint64_t polyline = 0;  ///< Polyline::id() of the polyline searched; 0: empty
  Point2 centre;
  double reach = 0.0;  ///< [m]
  int count = 0;
  int runs[kMaxRuns] = {};
};

/// Immutable directed path with an optional spatial index over its samples.
///
/// A first or last straight element is extended to infinity, so that points beyond the ends get
/// a lateral distance rather than a distance to an end point. Headings are unwrapped along the
/// path. On a straight element between two sharp corners the heading is interpolated between
/// the corners' mean headings (as for a plain polyline); on arcs it is the exact tangent.
/// Construction throws std::invalid_argument when there are fewer than two distinct points or a
/// coordinate is not finite; points closer than 1 micrometre to their predecessor are dropped.
class Polyline {
 public:
  /// A plain polyline: one straight element per segment, sampled at its own points.
  explicit Polyline(const Polyline2& points, bool build_index = true);
  /// Elements joined end to start, sampled every `step` metres for the index and for output.
  Polyline(const std::vector<PathElement>& elements, double step, bool build_index = true);
  ~Polyline();
  Polyline(Polyline&&) noexcept;
  Polyline& operator=(Polyline&&) noexcept;
  Polyline(const Polyline&) = delete;
  Polyline& operator=(const Polyline&) = delete;

  /// The dense samples.
  const Polyline2& points() const { return pts_; }
  const std::vector<PathElement>& elements() const { return elems_; }
  int num_segments() const { return static_cast<int>(pts_.size()) - 1; }
  double length() const { return elem_s_.back(); }
  bool has_index() const { return static_cast<bool>(index_); }

  /// Sample segment whose closed extent is nearest to p (ties: any of them). With kIndex, a
  /// `hint` (a segment index, e.g. the previous result for a point nearby) and `nearby` (what the
  /// last search for a point nearby found, updated here) only speed the search up: the result
  /// is the nearest segment whatever they hold; hint -1 or out of range: none.
  int nearest_segment(Point2 p, ProjectionMethod method, int hint = -1,
                      NearbySegments* nearby = nullptr) const;
  /// Full projection with derivatives. kIndex falls back to the scan if no index was built.
  Projection project(Point2 p, ProjectionMethod method, int hint = -1,
                     NearbySegments* nearby = nullptr) const;
  /// Identifies this polyline's samples among all polylines built in the process (never 0).
  std::uint64_t id() const { return id_; }

  /// Parameters u in [0, 1] at which the segment a + u (b - a) crosses the samples.
  std::vector<double> crossings(Point2 a, Point2 b) const;

  /// Point and heading at arc length s (clamped to [0, length]).
  Point2 point_at(double s) const;
  double heading_at(double s) const;

 private:
  void build(double step, bool build_index);
  /// What element_distance computed on an arc that projecting onto it needs again: p's angle
  /// on it, and p's distance from its centre (foot within the arc) or from its ends (beyond).
  struct ArcAt {
    double phi = 0.0, rho = 0.0, da = 0.0, db = 0.0;
  };
  /// arc: element_distance(p, e, &arc)'s, if e is an arc.
  Projection project_on_element(Point2 p, int e, const ArcAt& arc) const;
  double element_distance(Point2 p, int e, ArcAt* arc) const;
  /// A lower bound of element_distance(p, e)^2 (within rounding), without trigonometry or
  /// division.
  double distance_bound2(Point2 p, int e) const;
  struct Index;
  /// Per element, what every query needs: the direction at the start and an arc's centre.
  struct ElementFrame {
    double ux = 1.0, uy = 0.0;  ///< cos and sin of heading_a
    Point2 centre;              ///< arcs only
    /// Lines only: the unit vector and the distance from a to b (for bounds on the segment
    /// element_distance measures, whatever heading_a and length say).
    double ax = 1.0, ay = 0.0, chord = 0.0;
  };
  std::vector<PathElement> elems_;
  std::vector<ElementFrame> frames_;
  std::vector<double> elem_s_;         ///< arc length at each element's start, and the total
  std::vector<double> joint_heading_;  ///< mean heading at each joint (size elements + 1)
  std::vector<bool> joint_sharp_;      ///< joint is a corner (not tangent-continuous)
  Polyline2 pts_;                      ///< samples
  std::vector<int> seg_elem_;          ///< element of each sample segment
  std::unique_ptr<Index> index_;
  std::uint64_t id_ = 0;
};

/// Densify: keep every vertex and split each segment into equal pieces no longer than step.
Polyline2 resample(const Polyline2& pts, double step);

/// Arc length of a polyline [m].
double polyline_length(const Polyline2& pts);

/// Straight elements through the points (consecutive duplicates dropped).
std::vector<PathElement> line_elements(const Polyline2& pts);

}  // namespace planner
