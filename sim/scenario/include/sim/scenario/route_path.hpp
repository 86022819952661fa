#pragma once
/// @file route_path.hpp
/// The ego's lane sequence along its route (normal lanes joined by the junctions' internal
/// lanes) and its centre line: the reference line of the planner.

#include <memory>
#include <string>
#include <vector>

#include "planner/polyline.hpp"
#include "sim/scenario/road_network.hpp"

namespace sim {

/// A turn through a junction: a run of internal lanes between two normal lanes of the path.
struct PathTurn {
  double s0 = 0.0, s1 = 0.0;  ///< arc length of the internal lanes' start and end [m]
  double angle = 0.0;         ///< heading change [rad], + left (headings over 1 m either side)
  /// (s1 - s0) / |angle| [m]; infinite for |angle| < kink_angle (a kink the car cuts); at most
  /// the tightest part's (tightest_turn_radius over the passage and 0.5 m either side).
  double radius = 0.0;
};

/// Heading changes below this are kinks a car cuts within its lane, not turns [rad] (30 deg:
/// at the minimum turning radius of 4.9 m the cut is under 0.17 m).
constexpr double kTurnKinkAngle = 0.5235987755982988;

/// How far a car may swing off the centre line to take a bend on a wider arc [m]: as far as the
/// corridor builder widens a junction beyond its lanes (2.5 m). With 0.5 m (a 3.2 m lane less
/// the four circles' 2.26 m) three junction turns that the closed loop drives at 4b182ec
/// (hersfeld_passable-50, -51, -76) would count as too tight; from 1.5 m on none does.
constexpr double kTurnCutRoom = 2.5;

/// The radius a car needs at the tightest part of a bend, from the centre line's headings
/// `heading` [rad] at increasing arc lengths `s` [m]: over every run [a, b] that turns by d of at
/// least kTurnKinkAngle, the widest arc tangent to the headings at a and b that stays within
/// `room` of the run (taken as an arc of (b - a) / |d|) at its middle,
/// (b - a) / |d| + room / (1 / cos(|d| / 2) - 1) (no widening for |d| near or over 180 deg);
/// the smallest over the runs. Infinite if no run turns by kTurnKinkAngle or the input has
/// fewer than two samples or sizes that differ.
double tightest_turn_radius(const std::vector<double>& s, const std::vector<double>& heading,
                            double room = kTurnCutRoom);

struct PathPiece {
  const Lane* lane = nullptr;
  double s0 = 0.0;       ///< arc length of the piece's start on the path [m]
  double length = 0.0;   ///< geometric length of the lane's shape [m]
  int route_index = -1;  ///< index in the route for normal lanes, -1 for internal lanes
  /// Where the centre line eases a sideways step between two lanes (route_jogs.hpp), its offset
  /// from the lane's centre at the piece's start, fading to 0 over `ramp_start` metres, and at
  /// its end over `ramp_end` [m], left positive.
  double shift_start = 0.0, ramp_start = 0.0, shift_end = 0.0, ramp_end = 0.0;
  /// An internal lane across such a step: the line does not follow it (its length is then 0).
  bool skipped = false;
};

class RoutePath {
 public:
  /// Lanes along `route`: on each edge the lane continuing from the previous one if it connects
  /// onwards, else the nearest lane that does; from edge `lane_from` on, lane `lane` is preferred
  /// (a lane change by switching the reference line). Throws InputError (naming `file`) if the
  /// route does not connect.
  static RoutePath build(const RoadNetwork& net, const std::vector<std::string>& route,
                         int start_lane, const std::string& file, int lane_from = -1,
                         int lane = -1);

  const std::vector<PathPiece>& pieces() const { return pieces_; }
  const Polyline2& centerline() const { return line_; }
  double length() const { return length_; }
  /// Identity for warm starts: the lane ids joined.
  const std::string& id() const { return id_; }

  /// Arc length of a lane position (SUMO's position along a lane of `edge`), -1 if not on the path.
  double s_of(const std::string& edge, double pos) const;
  /// Piece that contains s (clamped).
  int piece_at(double s) const;
  /// The centre line between s0 and s1 (clamped to the path).
  Polyline2 slice(double s0, double s1) const;
  /// Point on the centre line at s (clamped).
  Point2 point_at(double s) const;
  double heading_at(double s) const;
  /// The centre line's sideways offset at s from the centre of the lane it runs along: 0 except
  /// where it eases a step between lanes (PathPiece::shift_start, shift_end) [m], left positive.
  double offset_at(double s) const { return offset_at(s, piece_at(s)); }
  /// The same along piece `piece` (s clamped to it; at the boundary between two pieces each has
  /// its own offset).
  double offset_at(double s, int piece) const;
  /// The junction passages and the rounded sharp corners inside lanes, with their radius, in
  /// order.
  std::vector<PathTurn> turns() const;
  /// Projection of p onto the path near s_hint (searches [s_hint - back, s_hint + ahead]).
  planner::Projection project_near(Point2 p, double s_hint, double back = 30.0,
                                   double ahead = 60.0) const;

 private:
  std::vector<PathPiece> pieces_;
  Polyline2 line_;
  std::vector<double> line_s_;     ///< cumulative arc length of line_ points
  std::vector<PathTurn> corners_;  ///< sharp corners inside lanes, rounded into arcs
  double length_ = 0.0;
  std::string id_;
};

/// A sampled line (`line` at arc lengths `s`, non-decreasing) between s0 and s1: `first`, the
/// samples strictly inside (by more than 1 um), `last` (the caller's points at s0 and s1).
Polyline2 slice_samples(const Polyline2& line, const std::vector<double>& s, double s0, double s1,
                        Point2 first, Point2 last);

/// The path's centre line between s_hint - back and s_hint + ahead, built once for many
/// projections (RoutePath::project_near builds it per call).
class PathWindow {
 public:
  PathWindow(const RoutePath& path, double s_hint, double back, double ahead);
  /// As RoutePath::project_near with the same s_hint, back and ahead.
  planner::Projection project(Point2 p) const;

 private:
  double s0_;
  planner::Polyline line_;
};

}  // namespace sim
