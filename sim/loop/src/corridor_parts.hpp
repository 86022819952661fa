#pragma once
/// @file corridor_parts.hpp
/// The corridor builder's parts (private to sim_loop): the lateral extents along the window
/// (corridor_extents.cpp), the actors cut out of them, predicted or followed
/// (corridor_actors.cpp), the travel limits (corridor_limits.cpp) and the sides offset from the
/// reference (corridor_sides.cpp). corridor_builder.cpp assembles them.

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/polyline.hpp"
#include "sim/loop/corridor_builder.hpp"

namespace sim::corridor {

// Piecewise-linear lateral extents along the window, in window arc length: left/right at a,
// left_b/right_b at b (equal on lanes; varying inside junctions).
struct Interval {
  double a, b, left, right, left_b, right_b;
  double left_at(double s) const {
    return b > a ? left + (s - a) / (b - a) * (left_b - left) : left;
  }
  double right_at(double s) const {
    return b > a ? right + (s - a) / (b - a) * (right_b - right) : right;
  }
  double min_left() const { return std::min(left, left_b); }
  double max_right() const { return std::max(right, right_b); }
  Interval cut(double s0, double s1) const {
    return {s0, s1, left_at(s0), right_at(s0), left_at(s1), right_at(s1)};
  }
};
using Extents = std::vector<Interval>;

/// Moves one side over [s0, s1) of the window to `level` where it reaches further.
void apply_notch(Extents& iv, double s0, double s1, bool right_side, double level);
/// How far out a side reaches anywhere over [a, b] of the window (left: highest, right: lowest).
double outermost(const Extents& iv, double a, double b, bool right_side);
/// How far from the reference the corridor reaches anywhere in the window [m].
double lateral_reach(const Extents& iv);

/// The window along the path and the ego's place in it, fixed for one build.
struct Window {
  double ego_s = 0.0;  ///< the ego's rear axle on the path [m]
  double front = 0.0;  ///< rear axle to front bumper [m]
  double s0 = 0.0, s1 = 0.0;
};

/// The window: from behind the ego to as far as it can drive in the horizon, and more.
Window window_of(const CorridorRequest& r, double ego_s);
/// The extents along the window: per lane of the path, per junction its outline, clipped to the
/// road surface.
Extents path_extents(const CorridorRequest& r, const Window& w);

/// The nearest vehicle ahead in the ego's lane (s: its rear on the path, infinite for none).
struct Lead {
  double s = std::numeric_limits<double>::infinity();
  double speed = 0.0;
  std::string id;
};

/// A car waiting for oncoming traffic before a narrowing stops with its front bumper this far
/// behind it, where it can still steer out beside a parked car from standstill [m].
constexpr double kHoldBack = 4.0;

/// Parked cars on the same side closer than this form one row: the car does not get back into
/// its lane between them (the corridor closes such bays; the pass rule takes the row as one) [m].
constexpr double kBay = 15.0;

/// How far ahead of the ego parked cars and oncoming traffic are seen for the decision to pass
/// a row of parked cars (limit_before_pass), beyond the window and where traffic is not
/// predicted [m]. A standing ego's window is short: a car first seen 60 m beyond it came 4.7 s
/// before the pass of a single parked car would have been done (real_berlin_island_tip).
constexpr double kSight = 150.0;

/// A box's corners projected onto a polyline: their extent along it and from it (left
/// positive) [m].
struct BoxSpan {
  double smin, smax, lmin, lmax;
};
BoxSpan span_on(const planner::Polyline& ref, const OrientedBox& box);

/// A parked car within sight ahead (the window and beyond), its box inflated by the obstacle
/// margin projected onto the path: along it [m] and from it, left positive [m].
struct ParkedSeen {
  double s0, s1;
  double lmin, lmax;
  std::string id;
  bool squeezed = false;  ///< passed with CorridorRequest::squeeze_margin
};

/// An oncoming vehicle predicted for the planner (or held for the ego), as it is now.
struct OncomingSeen {
  std::string id;
  bool held;       ///< held (CorridorRequest::holds): cut out where it will stand
  double s;        ///< its centre on the path [m]
  double speed;    ///< [m/s]
  double length;   ///< [m]
  double lateral;  ///< from the path, left positive [m]
};

/// What the actors make of the corridor besides the cut-outs in the extents.
struct ActorsPlaced {
  std::vector<std::string> cut;                          ///< actors cut into the corridor
  std::vector<std::pair<double, double>> oncoming_cuts;  ///< along the window [m]
  std::vector<planner::MovingObstacle> moving;           ///< predicted, nearest first
  std::vector<planner::MovingObstacle> moving_tight;     ///< the same, tight margins
  Lead lead;
  std::vector<ParkedSeen> parked;      ///< the parked cars within sight
  std::vector<OncomingSeen> oncoming;  ///< the oncoming vehicles predicted or seen
};

/// Cuts parked cars (and swept oncoming traffic) out of `iv`, predicts the nearest moving
/// vehicles over the horizon and finds the lead.
ActorsPlaced place_actors(const CorridorRequest& r, const Window& w, Extents& iv);

/// A limit on the front bumper's travel from the ego's projection [m] and why.
struct TravelLimit {
  double limit = std::numeric_limits<double>::infinity();
  TravelStop stop;
  /// Takes `limit` with `stop` if it is lower than the one so far.
  void lower(double l, const TravelStop& s) {
    if (l < limit) {
      limit = l;
      stop = s;
    }
  }
};

/// Don't block the junction (junction_clear.hpp): a limit where the car stops with its body in a
/// junction it has not entered (blocked beyond it, a standing queue) moves before the junction;
/// the reason stays the one that stops the car there.
void limit_before_junction(const CorridorRequest& r, const Window& w, const Lead& lead,
                           TravelLimit& limit);

/// Where the corridor is too narrow for the car: its narrow piece along the path [m], and
/// whether oncoming traffic narrows it there.
struct Block {
  double s0, s1;
  bool by_oncoming;
};
/// Where the corridor is too narrow for the car; shortens the window past the block.
std::optional<Block> limit_at_block(const CorridorRequest& r, Window& w, const Extents& iv,
                                    const ActorsPlaced& actors, TravelLimit& limit);

/// The margin parked car `a` is cut out with: squeeze_margin if it is squeezed.
double parked_margin(const CorridorRequest& r, const Actor& a);
/// The parked cars within sight that narrow `block` and are not squeezed yet (squeeze.cpp).
std::vector<std::string> squeeze_candidates(const CorridorRequest& r, const ActorsPlaced& actors,
                                            const Block& block);
/// The nearest squeezed car ahead of the ego's rear within the window: its extent along the
/// window and the corridor's narrowest reach beside it [m]. While there is one, the target speed
/// is at most squeeze_speed.
struct SqueezedGap {
  double s0, s1;
  double left, right;
};
std::optional<SqueezedGap> next_squeezed_gap(const CorridorRequest& r, const Window& w,
                                             const Extents& iv, const ActorsPlaced& actors);
/// The parked cars within the window beside an open gap narrower than min_width + squeeze_slack
/// that the reference runs into, with no oncoming traffic cut out beside them: a careful driver
/// squeezes past them slowly, lined up, rather than swerving in at the margin the circles barely
/// fit (hersfeld_narrow-9: a stall 3 m behind the car at a bend of the road's edge).
std::vector<std::string> tight_gap_candidates(const CorridorRequest& r, const Window& w,
                                              const Extents& iv, const ActorsPlaced& actors);
/// Moves out.reference (built by offset_sides) over to the middle of gap g, eased in before it
/// and out after it, so that the plan lines up with the gap early (the lateral term pulls the
/// plan to the reference, which may run into the car); out.line_up says how.
void line_up_for_squeeze(const SqueezedGap& g, CorridorBuild& out);
/// Before a row of parked cars whose passing takes the oncoming lane, while the car could not
/// pass the row before the oncoming traffic in sight arrives there and that traffic could not
/// wait for it; the oncoming vehicles that can wait are held while the car passes
/// (out.holds; pass_gap.cpp). Called after the limits that stop the car for other reasons.
void limit_before_pass(const CorridorRequest& r, const Window& w, const ActorsPlaced& actors,
                       TravelLimit& limit, CorridorBuild& out);
/// Before a turn tighter than the car can drive.
void limit_at_tight_turn(const CorridorRequest& r, const Window& w, TravelLimit& limit);
/// Before the route's end, where the window reaches it.
void limit_at_route_end(const CorridorRequest& r, const Window& w, TravelLimit& limit);
/// Behind the lead (IDM); sets out's target speed and lead gap.
void limit_behind_lead(const CorridorRequest& r, const Window& w, const Lead& lead,
                       CorridorBuild& out, TravelLimit& limit);
/// At a red light's stop line, or a yellow one's where the car can still stop comfortably.
void limit_at_light(const CorridorRequest& r, const Window& w, TravelLimit& limit);

/// The reference over the window and the sides offset from it (out.reference, left, right,
/// window_s0/s1); where the sides still cross, the corridor ends before and out.max_travel
/// says so.
void offset_sides(const CorridorRequest& r, const Window& w, const Extents& iv, CorridorBuild& out);

}  // namespace sim::corridor
