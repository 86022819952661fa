// Gap acceptance before passing a row of parked cars in the oncoming lane: a careful driver
// starts the pass only if it can be back in its own lane before the oncoming traffic in sight
// arrives there, and otherwise waits in its lane behind the row (issue 8, class 6). The planner's
// horizon (6 s) is shorter than such a pass and the wait for the gap: plans that set out with an
// oncoming car 100 m away ended beside the row, feasible until the car's predicted box reached
// them, then no plan was (berlin_passable-53, -47). An oncoming car that can still stop waits
// beyond the row while the ego passes (CorridorBuild::holds), as a driver does who sees a car
// passing parked cars in his lane.

#include <algorithm>
#include <cmath>

#include "corridor_parts.hpp"

namespace sim::corridor {
namespace {

// The pace assumed for the pass: accelerating at kPassAccel up to the target speed [m/s^2].
constexpr double kPassAccel = 1.5;
// The oncoming car may arrive at the row's end no sooner than this after the car is back [s].
constexpr double kGapMargin = 1.0;
// Comfortable braking for the decision to stop before the row, after a ramp of kStopRamp at the
// present speed [m/s^2, s]. Taken at 3 m/s^2 without the ramp, the limit came at 8.8 m/s 16 m
// ahead, closer than the planner's own stopping distance, and the car braked into the parked
// car of a turn (real_hersfeld_fast_start_turn).
constexpr double kStopDecel = 2.0;
constexpr double kStopRamp = 0.5;
// An oncoming vehicle that can stop at this deceleration before where the car will be back in
// its lane is held there while the car passes, its front kMergeRoom past the car's length
// beyond the row: the room to steer back into the lane (with 3 m past where the car's rear is
// back, the held car's cut-out left no room to steer back in: hersfeld_passable-63) [m/s^2, m].
constexpr double kYieldDecel = 2.0;
constexpr double kMergeRoom = 10.0;
constexpr double kPastJunction = 1.0;  // [m]
// What a held vehicle takes along the path from its front: its 5 m and the margins [m].
constexpr double kHeldRoom = 6.0;
// The decision is taken within this of where the car would have to start braking for the place
// to wait [m].
constexpr double kDecideWithin = 10.0;

// A row ahead whose passing takes the oncoming lane, [s0, s1] on the path, and where the next
// car on the right after it begins (`next_s0`, infinite: none in sight).
struct Row {
  double s0 = 0.0, s1 = -1.0;
  double next_s0 = INFINITY;
};

// A parked car on the ego's side: its centre right of half the ego lane's half width.
bool on_the_right(const ParkedSeen& p, double lane_half) { return p.lmin + p.lmax < lane_half; }
// ... whose inner side (with the margin) leaves the car too little room in its own lane (its left
// edge at lane_half): passing it takes the oncoming lane.
bool takes_oncoming_lane(const CorridorRequest& r, const ParkedSeen& p, double lane_half) {
  return on_the_right(p, lane_half) &&
         lane_half - p.lmax < r.vehicle.width + 2.0 * r.obstacle_margin;
}

// The rows ahead (of cars on the right, less than kBay apart), in order, each beginning with a
// car that takes the oncoming lane, not yet passed by the ego's rear bumper.
std::vector<Row> rows_ahead(const CorridorRequest& r, const Window& w,
                            std::vector<ParkedSeen> parked, double lane_half) {
  std::sort(parked.begin(), parked.end(),
            [](const ParkedSeen& a, const ParkedSeen& b) { return a.s0 < b.s0; });
  const double rear = w.ego_s - r.vehicle.rear_overhang;
  std::vector<Row> rows;
  bool open = false;  // the last row may still grow
  for (const ParkedSeen& p : parked) {
    if (!on_the_right(p, lane_half)) continue;
    if (open && p.s0 - rows.back().s1 <= kBay) {
      rows.back().s1 = std::max(rows.back().s1, p.s1);
      continue;
    }
    if (open) rows.back().next_s0 = p.s0;
    open = p.s1 > rear && takes_oncoming_lane(r, p, lane_half);
    if (open) rows.push_back({p.s0, p.s1});
  }
  return rows;
}

// Time to drive `d` metres from speed v0, accelerating at kPassAccel up to v_max [s].
double time_to_cover(double d, double v0, double v_max) {
  if (d <= 0.0) return 0.0;
  v_max = std::max(v_max, v0);
  const double d_acc = (v_max * v_max - v0 * v0) / (2.0 * kPassAccel);
  if (d <= d_acc) return (std::sqrt(v0 * v0 + 2.0 * kPassAccel * d) - v0) / kPassAccel;
  return (v_max - v0) / kPassAccel + (d - d_acc) / std::max(v_max, 0.1);
}

// Whether the path runs through a junction between a and b: an oncoming vehicle may turn there,
// so it is not held (its hold's point would be off its way).
bool junction_between(const RoutePath& path, double a, double b) {
  for (const PathPiece& p : path.pieces()) {
    if (p.lane->internal && p.s0 < b && p.s0 + p.length > a) return true;
  }
  return false;
}

// Where a held vehicle's front waits: the car's length and kMergeRoom past the row's end, or,
// where that place is in a junction or within 5 m of one, kPastJunction past the junction, on the
// oncoming vehicle's lane before it enters the junction (a row that ends before a junction
// holds its oncoming traffic on the far side: every plan of berlin_passable-14, committed to its
// 50 m row before a junction when the oncoming car came into sight, ended infeasible beside the
// row).
double hold_place(const RoutePath& path, double row_end, double length) {
  double wait_s = row_end + length + kMergeRoom;
  for (const PathPiece& p : path.pieces()) {  // in order along the path: a junction's lanes too
    if (p.lane->internal && p.s0 < wait_s + 5.0 && p.s0 + p.length > row_end)
      wait_s = std::max(wait_s, p.s0 + p.length + kPastJunction);
  }
  return wait_s;
}

// The oncoming vehicles the pass of `row` meets: moving, on the left, not held (for this row or,
// in `placed`, for a row before it), and not past the row's start or the ego's front already:
// such a car passes the ego in its own lane before the ego steers out (a car 3 m ahead of the
// ego, beside nothing, made the ego wait beyond a V-bend and released the car held for the pass:
// hersfeld_passable-18).
std::vector<const OncomingSeen*> oncoming_met(const ActorsPlaced& actors, double from_s,
                                              const std::vector<TrafficHold>& placed) {
  std::vector<const OncomingSeen*> met;
  for (const OncomingSeen& o : actors.oncoming) {
    if (o.held || o.speed < 0.5 || o.lateral <= 0.0) continue;  // standing ones are cut out
    if (o.s + 0.5 * o.length < from_s) continue;
    if (std::none_of(placed.begin(), placed.end(),
                     [&](const TrafficHold& h) { return h.id == o.id; }))
      met.push_back(&o);
  }
  return met;
}

// The times and places of a pass, for meet_oncoming.
struct PassTiming {
  double t_clear;    ///< the pass from now [s]
  double t_restart;  ///< the pass from standstill where the ego is [s]
  double back_s;     ///< where its rear axle is back in its lane [m]
  double from_s;     ///< the met vehicles' rear passes the ego here [m]
};

// What the vehicles `met` make of the pass of a row: the ego waits for those that arrive before
// `t_clear` (its pass from now) and cannot stop before the hold's place `wait_s` (or may not be
// held), and its pass begins once the last of them is past it; those that can stop and would
// arrive before the pass is done are held, also while the ego still waits. Holding them only
// once the ego could go let a flow that never leaves the gap keep it waiting for good: each car
// was past the place to stop when the one before had passed the ego (berlin_passable-98, a flow
// every 12.3 s at 2.8 m/s). Returns whether the ego waits.
bool meet_oncoming(const std::vector<const OncomingSeen*>& met, const PassTiming& p,
                   double front_offset, double wait_s, bool may_hold,
                   std::vector<const OncomingSeen*>* to_hold) {
  const auto can_hold = [&](const OncomingSeen& o) {
    const double nose = o.s - 0.5 * o.length;
    return may_hold && nose - wait_s >= o.speed * o.speed / (2.0 * kYieldDecel) + 1.0;
  };
  const auto arrives_within = [&](const OncomingSeen& o, double t) {
    return (o.s - 0.5 * o.length - (p.back_s + front_offset)) / o.speed < t + kGapMargin;
  };
  bool wait = false;
  double t_start = 0.0;  // when the last one the ego waits for is past it [s]
  for (const OncomingSeen* o : met) {
    if (can_hold(*o) || !arrives_within(*o, p.t_clear)) continue;
    wait = true;
    t_start = std::max(t_start, (o->s + 0.5 * o->length - p.from_s) / o->speed);
  }
  const double t_done = wait ? t_start + p.t_restart : p.t_clear;
  for (const OncomingSeen* o : met) {
    if (can_hold(*o) && arrives_within(*o, t_done)) to_hold->push_back(o);
  }
  return wait;
}

// The decision before `row` (see limit_before_pass): false where the car waits (the limit
// lowered), else true; the vehicles to hold are added to `to_hold` either way. Nothing is decided
// where the car stops before the row for another reason, is still far from it or the row is
// short enough for the planner to judge; then the vehicles held already stay held. Where the row
// begins at a junction, oncoming vehicles are only held, the car never waits. A vehicle in
// `placed` (held for a row before this one) is not decided again.
bool decide_pass(const CorridorRequest& r, const Window& w, const ActorsPlaced& actors,
                 const Row& row, double wait_s, const std::vector<TrafficHold>& placed,
                 TravelLimit& limit, std::vector<const OncomingSeen*>* to_hold) {
  const RoutePath& path = *r.path;
  const double front = w.ego_s + w.front, hold = row.s0 - kHoldBack;
  // Stopped before the row for another reason (a light, a lead vehicle): nothing to decide.
  if (w.ego_s + limit.limit < hold) return true;
  // Committed: past the place to wait, or unable to stop there comfortably.
  const double v = std::max(0.0, r.ego.v);
  const double stop = v * v / (2.0 * kStopDecel) + kStopRamp * v;
  const bool committed = front > hold + 0.5 || stop > hold - front + 0.5;
  // Decided on the approach, not from afar: a limit for a car 170 m away, 50 m before the row,
  // slowed the ego early and changed what it met later (hersfeld_passable-62).
  if (hold - front > stop + kDecideWithin) return true;
  // Where the row begins at a junction (the ego turning in), whether to wait is the planner's,
  // against the traffic it predicts (hersfeld_passable-5: oncoming cars that queue at their light
  // beside the row were taken as coming, and the ego waited for good). Oncoming cars that can
  // still stop are held all the same: the ego that turned in beside a 39 m row met one coming at
  // 9.5 m/s and had neither a way past nor a place to stop (hersfeld_passable-56).
  const bool may_wait =
      !committed && !r.pass_patience_over && !junction_between(path, hold - 5.0, row.s1);
  // Back in its lane when its rear bumper is 1 m past the row's end (its rear axle at back_s).
  PassTiming timing;
  timing.back_s = row.s1 + r.vehicle.rear_overhang + 1.0;
  timing.t_clear = time_to_cover(timing.back_s - w.ego_s, v, r.target_speed);
  // Committed, the ego does not wait for anything: its pass is the one from now.
  timing.t_restart =
      committed ? timing.t_clear : time_to_cover(timing.back_s - w.ego_s, 0.0, r.target_speed);
  timing.from_s = std::max(front, row.s0);
  // A row whose pass from standstill at the place to wait the horizon covers with its margin is
  // the planner's to judge against the predicted traffic (as it did before this rule:
  // real_berlin_island_tip passes a single parked car in the gaps of a flow every 8.3 s); only
  // longer rows are decided here. Once the ego is committed to such a row, oncoming cars that
  // can still stop are held for it all the same (hersfeld_passable-83: beside a single parked
  // car in the oncoming lane, its plans stopped there, and the car coming reached that place).
  if (time_to_cover(timing.back_s - (hold - w.front), 0.0, r.target_speed) + kGapMargin <=
          r.horizon &&
      !committed)
    return true;
  // Not where the held car would stand beside the next parked car, which would leave the ego no
  // way (berlin_passable-53, with a row seen only as far as the window reached), nor beyond sight.
  const double held_end = wait_s + kHeldRoom;
  const bool may_hold =
      row.next_s0 > held_end && held_end < std::min(path.length(), w.ego_s + kSight);
  const bool wait = meet_oncoming(oncoming_met(actors, timing.from_s, placed), timing, w.front,
                                  wait_s, may_hold, to_hold);
  if (!wait || !may_wait) return true;
  limit.lower(std::max(0.0, hold - w.ego_s),
              TravelStop::ahead(StopReason::kBlockedByOncoming, row.s0 - w.ego_s));
  return false;
}

// The holds of `to_hold`: each in its lane at wait_s along the path.
void hold_at(const RoutePath& path, double wait_s, double lane_half,
             const std::vector<const OncomingSeen*>& to_hold, CorridorBuild& out) {
  const Point2 c = path.point_at(std::min(wait_s, path.length()));
  const double h = path.heading_at(std::min(wait_s, path.length()));
  for (const OncomingSeen* o : to_hold) {
    const double lat = std::min(o->lateral, 2.0 * lane_half);
    out.holds.push_back({o->id, c.x - lat * std::sin(h), c.y + lat * std::cos(h)});
  }
}

// A row whose held vehicle would stand beside the next row holds it beyond that row instead, as
// far as the rows go on so: the ego passes both in the oncoming lane. On berlin_passable-98's
// living street two rows 20 m apart round a corner (the first one's place 3 m before the second):
// no oncoming car could be held, and the ego waited behind the first row for good.
void hold_beyond_next_rows(std::vector<Row>& rows, std::vector<double>& wait_s) {
  for (size_t k = rows.size(); k-- > 1;) {
    Row& row = rows[k - 1];
    if (row.next_s0 != rows[k].s0 || wait_s[k - 1] + kHeldRoom < row.next_s0) continue;
    wait_s[k - 1] = wait_s[k];
    row.next_s0 = rows[k].next_s0;
  }
}

}  // namespace

void limit_before_pass(const CorridorRequest& r, const Window& w, const ActorsPlaced& actors,
                       TravelLimit& limit, CorridorBuild& out) {
  if (actors.oncoming.empty() || actors.parked.empty()) return;
  const RoutePath& path = *r.path;
  const double lane_half = 0.5 * path.pieces()[path.piece_at(w.ego_s)].lane->width;
  const double front = w.ego_s + w.front;
  // Every row ahead is decided, in order, until one makes the ego wait: a row that begins
  // 22 m after the one the ego passes was decided only once the first was behind it, when the
  // ego was long committed to it and the oncoming car too close to be held (berlin_passable-14).
  std::vector<Row> rows = rows_ahead(r, w, actors.parked, lane_half);
  std::vector<double> wait_s;  // each row's place for a held vehicle's front
  for (const Row& row : rows) wait_s.push_back(hold_place(path, row.s1, r.vehicle.length));
  hold_beyond_next_rows(rows, wait_s);
  // A vehicle held already keeps waiting until the ego's rear has passed the row it waits
  // beyond (the last whose place is not beyond it), whatever the rest of the row now looks like
  // (with two of its three cars passed, the row was short and the held car was let go into the
  // ego beside the third: berlin_passable-53).
  std::vector<std::vector<const OncomingSeen*>> to_hold(rows.size());
  for (const OncomingSeen& o : actors.oncoming) {
    if (rows.empty() || !o.held || o.s + 0.5 * o.length < front) continue;
    size_t k = 0;
    while (k + 1 < rows.size() && wait_s[k + 1] <= o.s - 0.5 * o.length + 1.0) ++k;
    to_hold[k].push_back(&o);
  }
  // Beyond a row that makes the ego wait nothing is decided, but what is held stays held.
  bool go = true;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (go) go = decide_pass(r, w, actors, rows[k], wait_s[k], out.holds, limit, &to_hold[k]);
    hold_at(path, wait_s[k], lane_half, to_hold[k], out);
  }
}

}  // namespace sim::corridor
