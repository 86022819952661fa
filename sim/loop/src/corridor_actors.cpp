// The actors in the corridor: parked cars (and oncoming traffic swept over the horizon, where
// it is not predicted) cut out of the extents, moving vehicles predicted for the planner, and
// the lead vehicle for the car-following rule.

#include <algorithm>
#include <cmath>
#include <optional>

#include "corridor_parts.hpp"
#include "sim/loop/prediction.hpp"

namespace sim::corridor {
namespace {

using planner::kPi;

// Oncoming vehicles predicted for the planner: the nearest few (each adds a row per state and
// circle to the NLP).
constexpr size_t kMaxPredicted = 6;
// An oncoming vehicle within this of the route's reverse heading is predicted along the route;
// one more askew (turning at a junction) straight on [rad].
constexpr double kAlongPath = 0.35;
// Same-direction vehicles in the lanes beside the ego's are predicted from this far behind the
// ego's rear axle on [m].
constexpr double kBesideBehind = 15.0;
// How far beyond the window oncoming traffic is predicted from [m].
constexpr double kOncomingReach = 60.0;

// The approach to a parked car's cut-out at `s_cut` narrows in steps of 1 m over kTaper metres
// instead of at a wall, but only ahead of `s_front` (the ego's front bumper, so that the
// corridor never moves onto the car; for a car first cut out in this build, plus the distance in
// which the ego can stop, so that a taper first seen within it asks for no swerve the car cannot
// make: hersfeld_passable-90 started at 3.9 m/s, 6 m behind a parked car, and every solve failed
// against the taper's first steps, though braking or swerving beside the car was possible;
// a taper seen before is kept as the plans have kept to it). A car waiting behind a parked car
// for oncoming traffic stopped with its front circle at the wall, 0.6-1.7 m behind it, where it
// could no longer steer out beside it from standstill (issue 8, class 1); the taper keeps it a car
// length back, on a slope it can drive along.
void taper_before(Extents& iv, double s_cut, bool right_side, double level, double s_front,
                  double min_width) {
  constexpr double kTaper = 5.0, kStep = 1.0;  // [m]
  const int steps = static_cast<int>(kTaper / kStep);
  for (int k = 1; k <= steps; ++k) {
    const double a = s_cut - kTaper + (k - 1) * kStep, b = a + kStep;
    if (a < s_front + 0.5 || a < 0.0) continue;
    const double base = outermost(iv, a, b, right_side);
    if (!std::isfinite(base)) continue;
    double step = base + (level - base) * k / (steps + 1.0);
    // At least 1 m wider than the car passes: a taper must neither block a chicane of parked
    // cars nor squeeze the plan into a channel between the tapers of cars on both sides.
    constexpr double kRoom = 1.0;  // [m]
    double other = right_side ? INFINITY : -INFINITY;
    for (const Interval& x : iv) {
      if (x.b <= a || x.a >= b) continue;
      other = right_side ? std::min(other, x.min_left()) : std::max(other, x.max_right());
    }
    step = right_side ? std::min(step, other - min_width - kRoom)
                      : std::max(step, other + min_width + kRoom);
    if (right_side ? step > base : step < base) apply_notch(iv, a, b, right_side, step);
  }
}

// A parked car's cut-out: along the window [m], its side, and the level the side moved to.
struct Notch {
  double s0, s1;
  bool right;
  double level;
};

// Gaps between parked cars on the same side shorter than kBay are closed at the lower of the two
// cut-outs' levels, unless the route is inside a junction there: a careful driver passing a row
// of parked cars stays out of the short bays between them. Left open, the lateral cost pulled
// the plan into each bay, and the car stopped in one with its front 0.8 m behind the next car
// and too little room to swerve out (issue 8, class 1: 10 of the 14 stalls on the Berlin map).
void close_bays(Extents& iv, std::vector<Notch> notches, const RoutePath& path, double s0) {
  std::sort(notches.begin(), notches.end(),
            [](const Notch& a, const Notch& b) { return a.s0 < b.s0; });
  auto in_junction = [&](double a, double b) {
    for (const PathPiece& p : path.pieces()) {
      if (p.lane->internal && p.s0 < b + s0 && p.s0 + p.length > a + s0) return true;
    }
    return false;
  };
  for (size_t i = 0; i < notches.size(); ++i) {
    for (size_t j = i + 1; j < notches.size(); ++j) {
      const Notch &a = notches[i], &b = notches[j];
      if (b.s0 - a.s1 > kBay) break;
      if (a.right != b.right) continue;
      if (b.s0 > a.s1 && !in_junction(a.s1, b.s0)) {
        apply_notch(iv, a.s1, b.s0, a.right,
                    a.right ? std::min(a.level, b.level) : std::max(a.level, b.level));
      }
      break;  // the next car on this side
    }
  }
}

// What the actors are placed against, fixed for one build.
struct Scene {
  const CorridorRequest& r;
  const Window& w;
  planner::Polyline ref;        // the path over the window
  double s_far;                 // oncoming traffic is looked for up to here on the path [m]
  planner::Polyline far_ref;    // the path from the window's start to s_far
  planner::Polyline sight_ref;  // ... to kSight ahead of the ego (to s_far at least)
  double lane_half;             // half the width of the ego's lane [m]
  double reach_lat;             // how far from the reference the corridor reaches [m]
};

// A vehicle to predict over the horizon.
struct Moving {
  double s;  // on the path [m]
  const Actor* actor;
  double lateral;      // [m], left positive
  bool along_path;     // predicted along the path (oncoming, same direction), else straight on
  int direction = -1;  // along the path: -1 oncoming, +1 the same direction
};

// What the actors' loop collects besides the cut-outs.
struct Placing {
  std::vector<Moving> moving;
  std::vector<Notch> parked_notches;
  ActorsPlaced out;
};

Scene scene_of(const CorridorRequest& r, const Window& w, const Extents& iv) {
  const RoutePath& path = *r.path;
  // Oncoming traffic is looked for further ahead than the window reaches: at 10 m/s it covers
  // 60 m of the horizon towards the ego (a car first seen 63 m ahead met a passing ego head-on).
  const double s_far = std::min(path.length(), w.s1 + (r.predict_oncoming ? kOncomingReach : 0.0));
  const double lane_half = 0.5 * path.pieces()[path.piece_at(w.ego_s)].lane->width;
  const double s_sight = std::max(s_far, std::min(path.length(), w.ego_s + kSight));
  return {r,
          w,
          planner::Polyline(path.slice(w.s0, w.s1), false),
          s_far,
          planner::Polyline(path.slice(w.s0, s_far), false),
          planner::Polyline(path.slice(w.s0, s_sight), false),
          lane_half,
          lateral_reach(iv)};
}

// Whether traffic `dist` off the reference is beyond the corridor's reach.
bool beyond_reach(const Scene& sc, const Actor& a, double dist) {
  return std::abs(dist) > sc.reach_lat + 0.5 * std::hypot(a.box.length, a.box.width) + 1.0;
}

// Oncoming traffic past the window's end (projected onto its end), predicted if it is within
// reach of the path further on.
bool predicted_beyond_window(const Scene& sc, const Actor& a, const planner::Projection& pc,
                             Placing& pl) {
  if (a.kind != Actor::Kind::kTraffic || !sc.r.predict_oncoming || sc.s_far <= sc.w.s1 ||
      pc.s < sc.ref.length() - 1e-6)
    return false;
  const planner::Projection q =
      sc.far_ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
  const double rel_far = std::remainder(
      a.box.heading - sc.far_ref.heading_at(std::clamp(q.s, 0.0, sc.far_ref.length())), 2.0 * kPi);
  if (std::abs(rel_far) > 0.75 * kPi && q.s > sc.ref.length() && !beyond_reach(sc, a, q.dist)) {
    pl.moving.push_back({q.s + sc.w.s0, &a, q.dist, std::abs(rel_far) > kPi - kAlongPath});
    return true;
  }
  return false;
}

// Oncoming traffic beyond where it is predicted but within sight: seen for the decision to pass
// (ActorsPlaced::oncoming); the rest of place_actors treats it as before.
void see_beyond_prediction(const Scene& sc, const Actor& a, const planner::Projection& pc,
                           Placing& pl) {
  if (a.kind != Actor::Kind::kTraffic || pc.s < sc.ref.length() - 1e-6 ||
      sc.sight_ref.length() <= sc.far_ref.length() + 1e-6)
    return;
  const planner::Projection q =
      sc.sight_ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
  if (q.s <= sc.far_ref.length() || beyond_reach(sc, a, q.dist)) return;
  const double rel = std::remainder(
      a.box.heading - sc.sight_ref.heading_at(std::min(q.s, sc.sight_ref.length())), 2.0 * kPi);
  if (std::abs(rel) < kPi - kAlongPath) return;
  pl.out.oncoming.push_back({a.id, false, q.s + sc.w.s0, a.speed, a.box.length, q.dist});
}

// Oncoming traffic's box swept towards the ego only as far as where the two will have passed
// each other: the places it sweeps after that the ego has already left. Sweeping the whole
// horizon (at 10 m/s, 60 m) moved the corridor's side onto an ego in the middle of passing a
// parked car and left the planner no feasible plan (issue 8). The meeting is taken at half the
// ego's speed (the plan may slow down), and the ego's length is passed too.
OrientedBox swept_oncoming(const Scene& sc, const Actor& a, const planner::Projection& pc) {
  const CorridorRequest& r = sc.r;
  OrientedBox box = a.box;
  const double gap = (pc.s + sc.w.s0 - 0.5 * a.box.length) - (sc.w.ego_s + sc.w.front);
  const double v_ego = 0.5 * std::max(0.0, r.ego.v);
  const double meet =
      a.speed > 0.0 ? a.speed * (std::max(0.0, gap) + r.vehicle.length) / (a.speed + v_ego) : 0.0;
  const double sweep = std::min(a.speed * r.horizon, meet + 2.0);
  box.x += 0.5 * sweep * std::cos(box.heading);
  box.y += 0.5 * sweep * std::sin(box.heading);
  box.length += sweep;
  return box.inflated(r.obstacle_margin);
}

// Traffic in our lane ahead is the lead vehicle for the car-following rule; same-direction
// traffic in the lanes beside is avoided in time where the plan swerves into those lanes
// (issue 8: hersfeld_passable-13 swerved around a parked car into a car driving beside it).
void follow_or_predict_beside(const Scene& sc, const Actor& a, const planner::Projection& pa,
                              bool oncoming, Placing& pl) {
  const double s_a = pa.s + sc.w.s0;
  const bool in_lane = std::abs(pa.dist) < sc.lane_half + 0.5 * a.box.width - 0.3;
  if (!oncoming && s_a > sc.w.ego_s && in_lane) {
    const double rear = s_a - 0.5 * a.box.length;
    if (rear < pl.out.lead.s) pl.out.lead = {rear, a.speed, a.id};
  } else if (!oncoming && !in_lane && sc.r.predict_oncoming &&
             s_a + 0.5 * a.box.length > sc.w.ego_s - kBesideBehind) {
    pl.moving.push_back({s_a, &a, pa.dist, true, +1});
  }
}

// The box to cut out of the corridor for actor `a` (projected at pc), or nothing where it is
// predicted, followed or no obstacle.
std::optional<OrientedBox> obstacle_box(const Scene& sc, const Actor& a,
                                        const planner::Projection& pc, Placing& pl) {
  const CorridorRequest& r = sc.r;
  const double rel = std::remainder(
      a.box.heading - sc.ref.heading_at(std::clamp(pc.s, 0.0, sc.ref.length())), 2.0 * kPi);
  const bool oncoming = std::abs(rel) > 0.75 * kPi;
  if (a.kind == Actor::Kind::kParked) return a.box.inflated(parked_margin(r, a));
  // An oncoming car standing ahead (at its red light, in a queue) is an obstacle as a parked car
  // is for now: where the corridor beside it is too narrow, the ego waits for it to go
  // (limit_at_block: blocked by oncoming traffic). Predicted, it left the ego creeping up to it
  // with no plan to stop, into the junction before it (hersfeld_passable-5).
  constexpr double kStanding = 0.3;  // [m/s]
  const bool ahead = pc.s + sc.w.s0 - 0.5 * a.box.length > sc.w.ego_s + sc.w.front;
  if (oncoming && r.mode == CorridorMode::kWholeRoad && a.speed < kStanding && ahead)
    return a.box.inflated(r.obstacle_margin);
  if (oncoming && r.mode == CorridorMode::kWholeRoad && r.predict_oncoming) {
    // Behind the ego's rear bumper it has passed; else the planner avoids it in time.
    if (pc.s + sc.w.s0 + 0.5 * a.box.length > sc.w.ego_s - r.vehicle.rear_overhang - 1.0)
      pl.moving.push_back({pc.s + sc.w.s0, &a, pc.dist, std::abs(rel) > kPi - kAlongPath});
    return std::nullopt;
  }
  if (r.predict_oncoming && std::abs(rel) > 0.25 * kPi && std::abs(rel) < 0.75 * kPi) {
    // Crossing the route (at a junction): avoided in time, going straight on.
    pl.moving.push_back({pc.s + sc.w.s0, &a, pc.dist, false});
    return std::nullopt;
  }
  if (oncoming && r.mode == CorridorMode::kWholeRoad) return swept_oncoming(sc, a, pc);
  follow_or_predict_beside(sc, a, pc, oncoming, pl);
  return std::nullopt;
}

// Cuts `box` of actor `a` out of the side of the corridor with less room lost, where it reaches
// into the corridor.
void cut_out(const Scene& sc, const Actor& a, const OrientedBox& box, Extents& iv, Placing& pl) {
  const auto [smin, smax, lmin, lmax] = span_on(sc.ref, box);
  if (smax < 0.0 || smin > sc.w.s1 - sc.w.s0) return;
  // Corners landing far apart along the reference (a box across a bend's two legs) are not
  // one obstacle beside the reference; a cut-out spanning them would close the window.
  if (smax - smin > box.length + box.width + 2.0) return;
  // Does it reach into the corridor anywhere along its extent?
  bool touches = false;
  double room_if_right = INFINITY, room_if_left = INFINITY;
  for (const Interval& x : iv) {
    if (x.b <= smin || x.a >= smax) continue;
    if (lmax > std::min(x.right, x.right_b) && lmin < std::max(x.left, x.left_b)) touches = true;
    room_if_right = std::min(room_if_right, x.min_left() - std::max(x.max_right(), lmax));
    room_if_left = std::min(room_if_left, std::min(x.min_left(), lmin) - x.max_right());
  }
  if (!touches) return;
  bool right_side = room_if_right >= room_if_left;
  double level = right_side ? lmax : lmin;
  if (a.kind == Actor::Kind::kTraffic) {
    // Oncoming traffic keeps to its side: its swept box (straight, while the road may bend)
    // narrows the corridor from the left down to the ego's own lane, never across it.
    right_side = false;
    level = std::max(lmin, sc.lane_half);
  }
  if (a.kind == Actor::Kind::kParked) {
    const std::vector<std::string>* before = sc.r.cut_before;
    const bool seen =
        before == nullptr || std::find(before->begin(), before->end(), a.id) != before->end();
    const double lead = seen ? 0.0 : sc.r.stop_distance;
    taper_before(iv, smin, right_side, level, sc.w.ego_s - sc.w.s0 + sc.w.front + lead,
                 sc.r.min_width);
  }
  apply_notch(iv, smin, smax, right_side, level);
  pl.out.cut.push_back(a.id);
  if (a.kind == Actor::Kind::kTraffic) pl.out.oncoming_cuts.push_back({smin, smax});
  if (a.kind == Actor::Kind::kParked) pl.parked_notches.push_back({smin, smax, right_side, level});
}

// One vehicle over the horizon with margins m (the terminal reach for oncoming traffic only).
planner::MovingObstacle predict_one(const Scene& sc, const Moving& o, PredictionMargins m) {
  const CorridorRequest& r = sc.r;
  if (o.direction > 0) m.terminal = 0.0;
  const int n_states = static_cast<int>(std::lround(r.horizon / r.dt)) + 1;
  // Oncoming and crossing traffic where it will drive, through its turns; traffic beside the
  // ego in its direction keeps to its lane (its own path would change lanes where SUMO's
  // lanes connect, at once and into the ego: hersfeld_passable-13).
  if (o.actor->path != nullptr && o.direction < 0) {
    planner::MovingObstacle out = predict_on_own_path(*o.actor->path, *o.actor, n_states, r.dt, m);
    hold_behind(*r.path, sc.w.ego_s, sc.w.ego_s - r.vehicle.rear_overhang, sc.lane_half, &out);
    return out;
  }
  return o.along_path
             ? predict_along(*r.path, *o.actor, o.s, o.lateral, o.direction, n_states, r.dt, m)
             : predict_straight(*o.actor, n_states, r.dt, m);
}

// The nearest oncoming and crossing vehicles, predicted over the horizon with the obstacle
// margin and with the tight margins.
void predict_nearest(const Scene& sc, std::vector<Moving> moving, ActorsPlaced* out) {
  const CorridorRequest& r = sc.r;
  const auto ego_distance = [&](const Moving& o) {
    return std::hypot(o.actor->box.x - r.ego.x, o.actor->box.y - r.ego.y);
  };
  std::sort(moving.begin(), moving.end(),
            [&](const Moving& a, const Moving& b) { return ego_distance(a) < ego_distance(b); });
  PredictionMargins margins;
  margins.side = r.obstacle_margin;
  margins.terminal = r.oncoming_terminal;
  const PredictionMargins tight = PredictionMargins::tight();
  for (size_t k = 0; k < moving.size() && k < kMaxPredicted; ++k) {
    out->moving.push_back(predict_one(sc, moving[k], margins));
    out->moving_tight.push_back(predict_one(sc, moving[k], tight));
  }
}

// How far from the path a parked car may be and still stand beside the road [m]: two lanes of
// 3.5 m either side and a parking bay.
constexpr double kBesideRoad = 10.0;

// Parked car `a` within sight (ActorsPlaced::parked), for the decision to pass a row of them.
void see_parked(const Scene& sc, const Actor& a, Placing& pl) {
  const OrientedBox box = a.box.inflated(sc.r.obstacle_margin);
  const auto [smin, smax, lmin, lmax] = span_on(sc.sight_ref, box);
  if (smax <= 0.0 || smin >= sc.sight_ref.length()) return;
  if (smax - smin > box.length + box.width + 2.0) return;  // across a bend's two legs
  // Not beside the road: a car 140 m off, projected onto the sight's end, was taken as the next
  // car after a row, and no oncoming car was held for it (hersfeld_passable-83).
  if (lmin > kBesideRoad || lmax < -kBesideRoad) return;
  const bool squeezed = parked_margin(sc.r, a) < sc.r.obstacle_margin;
  pl.out.parked.push_back({smin + sc.w.s0, smax + sc.w.s0, lmin, lmax, a.id, squeezed});
}

// The hold for actor `a` (CorridorRequest::holds), or null.
const TrafficHold* hold_of(const CorridorRequest& r, const Actor& a) {
  if (r.holds == nullptr || a.kind != Actor::Kind::kTraffic) return nullptr;
  for (const TrafficHold& h : *r.holds) {
    if (h.id == a.id) return &h;
  }
  return nullptr;
}

// A held oncoming vehicle is cut out where it will stand, with its front at the hold's point
// (or where it is, if it is past that already), instead of predicted.
void place_held(const Scene& sc, const Actor& a, const TrafficHold& h, Extents& iv, Placing& pl) {
  OrientedBox box = a.box;
  const double c = std::cos(box.heading), s = std::sin(box.heading);
  const double ahead =
      (h.x - box.x - 0.5 * box.length * c) * c + (h.y - box.y - 0.5 * box.length * s) * s;
  if (ahead > 0.0) {
    box.x += ahead * c;
    box.y += ahead * s;
  }
  const planner::Projection q =
      sc.far_ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
  pl.out.oncoming.push_back({a.id, true, q.s + sc.w.s0, a.speed, a.box.length, q.dist});
  cut_out(sc, a, box.inflated(sc.r.obstacle_margin), iv, pl);
}

}  // namespace

BoxSpan span_on(const planner::Polyline& ref, const OrientedBox& box) {
  BoxSpan b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Point2& c : box.corners()) {
    const planner::Projection q = ref.project(c, planner::ProjectionMethod::kLinear);
    b.smin = std::min(b.smin, q.s);
    b.smax = std::max(b.smax, q.s);
    b.lmin = std::min(b.lmin, q.dist);
    b.lmax = std::max(b.lmax, q.dist);
  }
  return b;
}

ActorsPlaced place_actors(const CorridorRequest& r, const Window& w, Extents& iv) {
  const Scene sc = scene_of(r, w, iv);
  Placing pl;
  for (const Actor& a : r.actors) {
    if (a.kind == Actor::Kind::kParked) see_parked(sc, a, pl);
    if (const TrafficHold* h = hold_of(r, a)) {
      place_held(sc, a, *h, iv, pl);
      continue;
    }
    const planner::Projection pc =
        sc.ref.project({a.box.x, a.box.y}, planner::ProjectionMethod::kLinear);
    if (predicted_beyond_window(sc, a, pc, pl)) continue;
    see_beyond_prediction(sc, a, pc, pl);
    // Traffic beyond the corridor's reach is no obstacle and no lead: on a curved reference its
    // nearest point may be anywhere (issue 8, class 4: a car 77 m off matched the far end).
    if (a.kind == Actor::Kind::kTraffic && beyond_reach(sc, a, pc.dist)) continue;
    if (const std::optional<OrientedBox> box = obstacle_box(sc, a, pc, pl))
      cut_out(sc, a, *box, iv, pl);
  }
  close_bays(iv, pl.parked_notches, *r.path, w.s0);
  // The predicted ones, unless seen further on already (a car beyond the window is predicted
  // from the window's end, but it is where it is).
  const size_t seen = pl.out.oncoming.size();
  for (const Moving& o : pl.moving) {
    const auto same = [&](const OncomingSeen& x) { return x.id == o.actor->id; };
    if (o.direction > 0 || !o.along_path ||
        std::any_of(pl.out.oncoming.begin(), pl.out.oncoming.begin() + seen, same))
      continue;
    pl.out.oncoming.push_back(
        {o.actor->id, false, o.s, o.actor->speed, o.actor->box.length, o.lateral});
  }
  predict_nearest(sc, std::move(pl.moving), &pl.out);
  return std::move(pl.out);
}

}  // namespace sim::corridor
