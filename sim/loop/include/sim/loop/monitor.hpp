#pragma once
/// @file monitor.hpp
/// The closed loop's judges, each a small rule on what the harness itself computed (never on
/// what the planner claims): collision and road departure at every fine step of the ego, goal,
/// time limit, planner failures and lack of progress once per period. A rule returns a Verdict
/// when the run ends.

#include <optional>
#include <string>
#include <vector>

#include "sim/io/geometry.hpp"
#include "sim/loop/actor.hpp"
#include "sim/loop/stop_reason.hpp"
#include "sim/scenario/outcome.hpp"
#include "sim/scenario/road_surface.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// The smallest distance seen between the ego's rectangle and a parked car's or a moving
/// vehicle's [m] (infinite while none came close enough to measure).
struct Clearance {
  double parked = INFINITY;
  double traffic = INFINITY;
};

/// A collision found by check_collision.
struct Collision {
  std::string other;  ///< the actor's id
  ActorKind kind = ActorKind::kTraffic;
  double time = 0.0;  ///< [s]
};

/// An actor's footprint `dt` seconds after it was observed, driving straight on at its speed.
OrientedBox predicted_box(const Actor& a, double dt);

/// Checks the ego's rectangle `ego` at time `t` against every actor predicted `dt_since_seen`
/// after it was observed; updates `clearance` and returns the first actor it touches.
std::optional<Collision> check_collision(const OrientedBox& ego, const std::vector<Actor>& actors,
                                         double dt_since_seen, double t, Clearance* clearance);
Verdict collision_verdict(const Collision& c);

/// Off the road as soon as a corner of the ego's rectangle is more than 0.1 m off the drivable
/// surface (lanes and junction outlines).
std::optional<Verdict> check_road_departure(const OrientedBox& ego, const RoadSurface& road,
                                            double t);

/// The goal is reached within `tolerance` metres before it (s_goal < 0: no goal on the path).
std::optional<Verdict> check_goal(double s_ego, double s_goal, double tolerance, double t);

/// The scenario's duration is over.
std::optional<Verdict> check_time_limit(double t, double duration);

/// `max_failed` planner failures in a row end the run; the reason names the last status.
std::optional<Verdict> check_planner_failures(int failed_in_row, int max_failed,
                                              const std::string& last_status,
                                              const std::string& last_message);

/// Waiting at a red or yellow light or behind a vehicle is not being stuck; neither is waiting
/// for oncoming traffic while standing (v < 0.1 m/s) within 1 m of the travel limit
/// (`max_travel_m` of the front bumper, `front_m` from the rear axle to it), or short of it with
/// an oncoming vehicle between the front bumper and the limit (`oncoming_in_reach`: a queue
/// standing beside the parked car the ego waits behind keeps it metres short of the limit).
bool is_waiting(StopReason reason, double max_travel_m, double front_m, double v,
                bool oncoming_in_reach = false);

/// What a car that makes no progress does, for stuck_cause.
struct StuckScene {
  std::string stop_sentence;   ///< the corridor builder's stop (sentence(), "" for none)
  double max_travel_m = -1.0;  ///< its travel limit from the rear axle (< 0: none) [m]
  double front_m = 0.0;        ///< rear axle to front bumper [m]
  double rear_m = 0.0;         ///< rear axle to rear bumper [m]
  double s_ego = 0.0;          ///< the rear axle's arc length on the route [m]
  double kappa = 0.0;          ///< the car's curvature [1/m]
  double kappa_max = 0.0;      ///< the car's tightest curvature [1/m]
};

/// The car steers at this share of its tightest curvature or more: at full lock.
constexpr double kFullLock = 0.8;

/// Why a car that makes no progress is stuck, for the verdict's reason: the corridor builder's
/// stop where the front bumper stands within 2 m of its travel limit (a limit farther ahead does
/// not hold the car); else, at full lock (kFullLock) with its footprint within 5 m of a turn of
/// `turns` (RoutePath::turns), "at full lock (P % of the car's tightest curvature) in the turn at
/// s A-B m, radius R m"; else "".
std::string stuck_cause(const StuckScene& scene, const std::vector<PathTurn>& turns);

/// No progress along the route (0.5 m) for `stuck_time` seconds, unless waiting, is stuck.
class ProgressMonitor {
 public:
  ProgressMonitor(double s_start, double stuck_time) : best_s_(s_start), stuck_time_(stuck_time) {}
  /// The clock of the rule starts at t (the world's start time).
  void start(double t) { best_s_time_ = t; }
  /// Once per period, with the ego's arc length on the route; `stop_sentence` (stuck_cause's)
  /// is quoted in the reason.
  std::optional<Verdict> update(double t, double s_ego, bool waiting, double s_goal,
                                const std::string& stop_sentence);

 private:
  double best_s_;
  double best_s_time_ = 0.0;
  double stuck_time_;
};

}  // namespace sim
