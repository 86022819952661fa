#include "sim/loop/monitor.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sim {

OrientedBox predicted_box(const Actor& a, double dt) {
  OrientedBox b = a.box;
  b.x += a.speed * dt * std::cos(b.heading);
  b.y += a.speed * dt * std::sin(b.heading);
  return b;
}

std::optional<Collision> check_collision(const OrientedBox& ego, const std::vector<Actor>& actors,
                                         double dt_since_seen, double t, Clearance* clearance) {
  for (const Actor& a : actors) {
    const OrientedBox b = predicted_box(a, dt_since_seen);
    const double centre = std::hypot(b.x - ego.x, b.y - ego.y);
    const double reach =
        0.5 * std::hypot(b.length, b.width) + 0.5 * std::hypot(ego.length, ego.width);
    double& mc = a.kind == ActorKind::kParked ? clearance->parked : clearance->traffic;
    // Farther than the closest one so far even if the rectangles' corners met.
    if (centre - reach > mc) continue;
    const double d = distance(ego, b);
    mc = std::min(mc, d);
    if (d <= 0.0) return Collision{a.id, a.kind, t};
  }
  return std::nullopt;
}

Verdict collision_verdict(const Collision& c) {
  return {Outcome::kCollision,
          "ego collided with " + c.other + " at t = " + std::to_string(c.time) + " s"};
}

std::optional<Verdict> check_road_departure(const OrientedBox& ego, const RoadSurface& road,
                                            double t) {
  for (const Point2& c : ego.corners()) {
    if (road.on_road(c, 0.1)) continue;
    std::ostringstream os;
    os << "a corner of the ego left the road at (" << c.x << ", " << c.y << "), t = " << t << " s";
    return Verdict{Outcome::kOffRoad, os.str()};
  }
  return std::nullopt;
}

std::optional<Verdict> check_goal(double s_ego, double s_goal, double tolerance, double t) {
  if (s_goal < 0 || s_ego < s_goal - tolerance) return std::nullopt;
  return Verdict{Outcome::kSuccess, "reached the goal at t = " + std::to_string(t) + " s"};
}

std::optional<Verdict> check_time_limit(double t, double duration) {
  if (t < duration - 1e-9) return std::nullopt;
  return Verdict{Outcome::kTimeout,
                 "the goal was not reached within " + std::to_string(duration) + " s"};
}

std::optional<Verdict> check_planner_failures(int failed_in_row, int max_failed,
                                              const std::string& last_status,
                                              const std::string& last_message) {
  if (failed_in_row < max_failed) return std::nullopt;
  return Verdict{Outcome::kPlannerFailure,
                 std::to_string(failed_in_row) + " planner failures in a row, last: " +
                     last_status + (last_message.empty() ? "" : " (" + last_message + ")")};
}

bool is_waiting(StopReason reason, double max_travel_m, double front_m, double v,
                bool oncoming_in_reach) {
  const bool standing = max_travel_m >= 0.0 && v < 0.1;
  const bool at_limit = standing && (max_travel_m - front_m < 1.0 || oncoming_in_reach);
  return reason == StopReason::kRedLight || reason == StopReason::kYellowLight ||
         reason == StopReason::kBehindLead ||
         (at_limit && reason == StopReason::kBlockedByOncoming);
}

std::string stuck_cause(const StuckScene& scene, const std::vector<PathTurn>& turns) {
  // A stop the car stands at holds it (the block, the tight turn); one 33 m ahead did not
  // (berlin_passable-94: stuck in a bend, its reason named the route's end beyond it).
  constexpr double kAtStop = 2.0;  // [m]
  if (!scene.stop_sentence.empty() && scene.max_travel_m >= 0.0 &&
      scene.max_travel_m - scene.front_m < kAtStop)
    return scene.stop_sentence;
  // At full lock in a turn: the bend the car cannot take forwards (berlin_passable-51, -66, -90,
  // -94 stand at the same right turn, steering at 84-91 %, their fronts at the exit road's kerb).
  constexpr double kNearTurn = 5.0;  // [m]
  const double lock = std::abs(scene.kappa) / scene.kappa_max;
  if (!(scene.kappa_max > 0.0) || lock < kFullLock) return "";
  for (const PathTurn& t : turns) {
    if (scene.s_ego - scene.rear_m > t.s1 + kNearTurn ||
        scene.s_ego + scene.front_m < t.s0 - kNearTurn)
      continue;
    std::ostringstream os;
    os << std::fixed << std::setprecision(0) << "at full lock (" << 100.0 * lock
       << " % of the car's tightest curvature) in the turn at s " << std::setprecision(1) << t.s0
       << "-" << t.s1 << " m, radius " << std::setprecision(2) << t.radius << " m";
    return os.str();
  }
  return "";
}

std::optional<Verdict> ProgressMonitor::update(double t, double s_ego, bool waiting, double s_goal,
                                               const std::string& stop_sentence) {
  if (s_ego > best_s_ + 0.5 || waiting) {
    best_s_ = std::max(best_s_, s_ego);
    best_s_time_ = t;
    return std::nullopt;
  }
  if (t - best_s_time_ < stuck_time_) return std::nullopt;
  std::ostringstream os;
  os << "no progress for " << stuck_time_ << " s, " << std::max(0.0, s_goal - s_ego)
     << " m before the goal";
  if (!stop_sentence.empty()) os << " (" << stop_sentence << ")";
  return Verdict{Outcome::kStuck, os.str()};
}

}  // namespace sim
