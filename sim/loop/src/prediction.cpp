// Constant-speed prediction of traffic along the ego's route (oncoming or in the same direction)
// and straight on.

#include "sim/loop/prediction.hpp"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

// How far the route's heading may turn from where the vehicle is before it stops following it.
constexpr double kRouteTurnsAway = 0.5;  // [rad]
// The furthest the last box reaches beyond the horizon (PredictionMargins::terminal): as far
// as oncoming traffic is looked for beyond the corridor's window [m].
constexpr double kMaxReach = 60.0;
// A vehicle off its lane's centre (swinging wide in a turn) is back on it after this long [s].
constexpr double kBackToCentre = 2.0;

// Along the path from s at `lateral` in `direction` at the actor's speed; where the path's
// heading turns more than `turns_away` from its heading at s (or ends), straight on.
// The lateral offset fades linearly to 0 over `fade_s` (infinite: kept).
planner::MovingObstacle follow(const RoutePath& path, const Actor& a, double s, double lateral,
                               int direction, int n, double dt, const PredictionMargins& m,
                               double turns_away, double fade_s = INFINITY);

// Half the length of a box on the path at s (heading h there) that grows from `half0` towards
// `half1` only as far as the path stays within kBendSlack of the box's centre line (the whole
// growth where it does). Used for a box on a junction's internal lane (a vehicle turning): a
// long straight box there reached across the inside of the turn into the lane beside it
// (berlin_passable-15: an oncoming car turning in at a corner ahead of an ego passing a parked
// car). Not on the bends of normal lanes: there the growth stays (on every bend, it changed
// real_hersfeld_flow_entry_ahead's path by 0.3 m and SUMO aborted at its 0.2 m edge).
double half_length_on_bend(const RoutePath& path, double s, double h, double half0, double half1);

// Lengthens `box` (on the path at s, heading h there) forwards by up to `reach` metres in the
// vehicle's direction of travel along the path (`direction`), as far as the path stays within
// kBendSlack of the box's centre line; by all of it where the vehicle has gone `straight` on off
// the path, and beyond the path's ends (PredictionMargins::terminal).
void reach_forwards(const RoutePath& path, double s, double h, int direction, double reach,
                    bool straight, planner::PredictedBox* box);

}  // namespace

planner::MovingObstacle predict_oncoming(const RoutePath& path, const Actor& a, double s,
                                         double lateral, int n, double dt,
                                         const PredictionMargins& m) {
  return predict_along(path, a, s, lateral, -1, n, dt, m);
}

planner::MovingObstacle predict_along(const RoutePath& path, const Actor& a, double s,
                                      double lateral, int direction, int n, double dt,
                                      const PredictionMargins& m) {
  return follow(path, a, s, lateral, direction, n, dt, m, kRouteTurnsAway);
}

planner::MovingObstacle predict_on_own_path(const RoutePath& own, const Actor& a, int n, double dt,
                                            const PredictionMargins& m) {
  const planner::Projection p = own.project_near({a.box.x, a.box.y}, 0.0, 0.0, own.length());
  // Its offset from its lane's centre, at most a metre (a car swinging wide in a turn), back to
  // the centre over kBackToCentre: kept all along, the offset of a car seen cutting a bend moved
  // its whole prediction a metre towards the ego's lane, onto a waiting ego
  // (hersfeld_passable-3).
  const double lateral = std::clamp(p.dist, -1.0, 1.0);
  return follow(own, a, p.s, lateral, +1, n, dt, m, INFINITY, kBackToCentre);
}

namespace {

planner::MovingObstacle follow(const RoutePath& path, const Actor& a, double s, double lateral0,
                               int direction, int n, double dt, const PredictionMargins& m,
                               double turns_away, double fade_s) {
  planner::MovingObstacle o;
  o.id = a.id;
  o.boxes.reserve(n);
  const double speed = std::max(0.0, a.speed);
  const double h0 = path.heading_at(std::clamp(s, 0.0, path.length()));
  // Along the route while it keeps its direction; where it turns away (the route came from a
  // side street), the vehicle goes on straight, as on the road it is on.
  double s_last = std::clamp(s, 0.0, path.length());
  bool straight = false;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const double si = s + direction * speed * t;
    const double on = std::clamp(si, 0.0, path.length());
    if (!straight &&
        std::abs(std::remainder(path.heading_at(on) - h0, 2.0 * planner::kPi)) > turns_away)
      straight = true;
    if (!straight) s_last = on;
    const Point2 c = path.point_at(s_last);
    const double h = path.heading_at(s_last);
    const double along = si - s_last;  // beyond the followed part: straight on (signed)
    const double lateral = lateral0 * std::max(0.0, 1.0 - t / fade_s);
    const double nx = -std::sin(h), ny = std::cos(h);
    const double half0 = 0.5 * a.box.length + m.side, half1 = half0 + m.growth * t;
    const bool turning = path.pieces()[path.piece_at(s_last)].lane->internal;
    const double half =
        straight || !turning ? half1 : half_length_on_bend(path, s_last, h, half0, half1);
    o.boxes.push_back(
        {c.x + along * std::cos(h) + lateral * nx, c.y + along * std::sin(h) + lateral * ny,
         direction < 0 ? h + planner::kPi : h, 2.0 * half, a.box.width + 2.0 * m.side});
  }
  if (m.terminal > 0.0 && !o.boxes.empty()) {
    // Gone straight on past the path: straight on further.
    reach_forwards(path, s_last, path.heading_at(s_last), direction, speed * m.terminal, straight,
                   &o.boxes.back());
  }
  return o;
}

// Whether the path at q lies more than kBendSlack off the line through c with normal (nx, ny);
// beyond the path's ends it goes on straight.
bool off_line(const RoutePath& path, Point2 c, double nx, double ny, double q) {
  constexpr double kBendSlack = 0.25;  // [m]
  if (q < 0.0 || q > path.length()) return false;
  const Point2 p = path.point_at(q);
  return std::abs((p.x - c.x) * nx + (p.y - c.y) * ny) > kBendSlack;
}

void reach_forwards(const RoutePath& path, double s, double h, int direction, double reach,
                    bool straight, planner::PredictedBox* box) {
  constexpr double kStep = 0.25;  // [m]
  const Point2 c = path.point_at(s);
  const double nx = -std::sin(h), ny = std::cos(h);
  const double front = 0.5 * box->length;
  reach = std::min(reach, kMaxReach);
  double ext = straight ? reach : 0.0;
  while (ext + kStep <= reach + 1e-9 &&
         !off_line(path, c, nx, ny, s + direction * (front + ext + kStep)))
    ext += kStep;
  box->x += 0.5 * ext * std::cos(box->heading);
  box->y += 0.5 * ext * std::sin(box->heading);
  box->length += ext;
}

double half_length_on_bend(const RoutePath& path, double s, double h, double half0, double half1) {
  constexpr double kStep = 0.25;  // [m]
  const Point2 c = path.point_at(s);
  const double nx = -std::sin(h), ny = std::cos(h);
  double half = half0;
  while (half + kStep <= half1 + 1e-9 && !off_line(path, c, nx, ny, s + half + kStep) &&
         !off_line(path, c, nx, ny, s - half - kStep))
    half += kStep;
  return half1 - half < kStep ? half1 : half;
}

}  // namespace

planner::MovingObstacle predict_straight(const Actor& a, int n, double dt,
                                         const PredictionMargins& m) {
  planner::MovingObstacle o;
  o.id = a.id;
  o.boxes.reserve(n);
  const double speed = std::max(0.0, a.speed);
  const double c = std::cos(a.box.heading), s = std::sin(a.box.heading);
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    o.boxes.push_back({a.box.x + speed * t * c, a.box.y + speed * t * s, a.box.heading,
                       a.box.length + 2.0 * (m.side + m.growth * t), a.box.width + 2.0 * m.side});
  }
  return o;
}

void hold_behind(const RoutePath& route, double s_hint, double s_rear, double lane_half,
                 planner::MovingObstacle* o) {
  constexpr double kAligned = 0.5;  // [rad]
  const PathWindow near(route, s_hint, 60.0, 60.0);
  for (size_t i = 0; i < o->boxes.size(); ++i) {
    const planner::PredictedBox& b = o->boxes[i];
    const planner::Projection p = near.project({b.x, b.y});
    const double on = std::clamp(p.s, 0.0, route.length());
    const double rel = std::remainder(b.heading - route.heading_at(on), 2.0 * planner::kPi);
    if (std::abs(p.dist) < lane_half && std::abs(rel) < kAligned && p.s + 0.5 * b.length < s_rear) {
      const planner::PredictedBox held = o->boxes[i > 0 ? i - 1 : 0];
      for (size_t j = i; j < o->boxes.size(); ++j) o->boxes[j] = held;
      return;
    }
  }
}

bool footprint_in_lane(const RoutePath& path, double s_hint, const OrientedBox& footprint) {
  for (const Point2& c : footprint.corners()) {
    const planner::Projection p = path.project_near(c, s_hint, 10.0, 10.0);
    const double on = std::clamp(p.s, 0.0, path.length());
    const double half = 0.5 * path.pieces()[path.piece_at(on)].lane->width;
    if (std::abs(p.dist) > half) return false;
  }
  return true;
}

}  // namespace sim
