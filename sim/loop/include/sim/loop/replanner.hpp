#pragma once
/// @file replanner.hpp
/// The plan phase of the closed loop: one planner call per cycle, warm-started from the last
/// successful plan, and the rescue policy that re-solves a cycle cold when the warm solve failed
/// or its plan stalled (issue 8, class 1), keeping the better plan.

#include <deque>
#include <functional>
#include <optional>
#include <utility>

#include "planner/types.hpp"
#include "sim/loop/stall.hpp"

namespace sim {

/// One planner call: the problem, the warm start to offer (may be null) and the time since the
/// plan it came from [s] (planner::Planner::plan's signature).
using PlanFunction = std::function<planner::PlanResult(
    const planner::PlanningProblem&, const planner::WarmStart*, double elapsed_s)>;

/// Why a cycle is re-solved cold: the warm solve failed, a cold solve ran out of iterations
/// without a feasible iterate (the rescue's budget is larger), or the plan stalled.
enum class RescueTrigger { kNone, kWarmFailed, kColdTimedOut, kStalled };
/// Which plan a re-solved cycle kept ("", "warm", "cold", "other_guess", "tight", "bend_speed":
/// the `kept` column of cycles.csv; "other_guess" and "tight" are the rescues of Replanner::plan
/// with moving obstacles, "bend_speed" its rescues before a bend).
enum class KeptPlan { kNotRetried, kWarm, kCold, kOtherGuess, kTight, kBendSpeed };
const char* to_string(KeptPlan k);

/// The speed the road's curvature allows near a point of the reference: the largest three-point
/// curvature (points 1.5 m apart) from `behind` metres before the point's nearest sample to
/// `ahead` metres after it, against the centripetal limit (infinite on a straight).
double curve_speed(const planner::Polyline2& ref, planner::Point2 p, double behind, double ahead,
                   double centri_max);

/// The target speed of the bend-speed rescue: the speed that half the centripetal limit allows
/// on the sharpest part of p's reference within the plan's reach (5 m behind the start to
/// max(start speed, target speed) * horizon ahead), if that is below 90 % of p's target speed;
/// otherwise infinity (no rescue: the bend does not ask for a slower plan).
double bend_rescue_speed(const planner::PlanningProblem& p, double centri_acc_max);

/// A plan ending below 30 % of the target speed with no lead vehicle ahead and no travel limit
/// within 10 m of where it ends, unless slow for a bend: the stall rule that catches a car that
/// still rolls.
bool plan_ends_slow(const planner::PlanResult& r, const planner::PlanningProblem& p, bool has_lead,
                    double centri_acc_max);

/// When to re-solve a cycle cold, and which plan to keep. The first kFreeRescues stalled cycles in
/// a row are all rescued (in `oncoming_while_passing` the fourth rescue is the one that drives
/// on; a pause after three skipped it); after that many fruitless ones, every kRescueEvery-th
/// stalled cycle is (a standing car whose cold solve finds nothing better paid for a 180-iteration
/// solve every cycle: 90 % of the wall time of the default campaign's stuck runs).
class RescuePolicy {
 public:
  static constexpr int kFreeRescues = 10;
  static constexpr int kRescueEvery = 5;
  /// `front_m`: rear axle to front bumper [m] (the travel limit is the front bumper's).
  RescuePolicy(const StallCheck& check, double front_m, double centri_acc_max)
      : check_(check), front_m_(front_m), centri_acc_max_(centri_acc_max) {}
  /// Why this cycle's plan `r` should be solved cold too (kNone: it should not); `s_ego` is the
  /// ego's arc length on the route at cycle time t.
  RescueTrigger trigger(const planner::PlanResult& r, const planner::PlanningProblem& p,
                        bool has_lead, double t, double s_ego);
  /// Keeps `cold` in *r if it has a trajectory and the warm one failed or is worse; *r then
  /// counts both solves' iterations and time.
  KeptPlan merge(planner::PlanResult* r, planner::PlanResult cold, RescueTrigger why);
  /// p with its target speed lowered to bend_rescue_speed(), or nothing if the bends within
  /// reach ask for no slower plan.
  std::optional<planner::PlanningProblem> slowed_for_bend(const planner::PlanningProblem& p) const;
  /// True if `slow` (a plan of the problem slowed for a bend) has a trajectory that covers more
  /// than the `stalled` plan in the stall check's window (planned_distance, states dt [s] apart),
  /// and then the stall counts as rescued (no stalled cycle is skipped after it). Any plan of the
  /// slowed problem is a plan of the real one, but their objectives differ in the speed term, so
  /// the distance decides.
  bool drives_farther(const planner::PlanResult& slow, const planner::PlanResult& stalled,
                      double dt);
  /// The ego's progress, after each cycle.
  void record_progress(double t, double s_ego) { progress_.emplace_back(t, s_ego); }

 private:
  StallCheck check_;
  double front_m_, centri_acc_max_;
  std::deque<std::pair<double, double>> progress_;  ///< (t, s_ego) over the last window
  int fruitless_ = 0;  ///< stalled-cycle rescues in a row that kept the warm plan
  int skip_ = 0;       ///< stalled cycles still to pass over before the next rescue
};

/// The last successful plan's warm-start data; too old to help after a second of failures.
class WarmStartMemory {
 public:
  const planner::WarmStart* offer() const { return have_ ? &warm_ : nullptr; }
  double elapsed(double t) const { return have_ ? t - t_ : 0.0; }
  void keep(const planner::PlanResult& r, double t);
  void plan_failed(double t) {
    if (t - t_ > 1.0) have_ = false;
  }

 private:
  bool have_ = false;
  double t_ = 0.0;
  planner::WarmStart warm_;
};

/// What the plan phase produced for a cycle.
struct PlannedCycle {
  planner::PlanResult result;  ///< with a rescue, both solves' iterations and time
  double elapsed_s = 0.0;      ///< offered with the warm start
  int retry_iterations = 0;    ///< of the cold rescue solve
  KeptPlan kept = KeptPlan::kNotRetried;
};

class Replanner {
 public:
  /// `other_guess` (may be empty): the rescue's cold solve from the other of the P-controller's
  /// two guesses (planner::SolverOptions::guess_follows_corridor flipped).
  Replanner(PlanFunction cycle, PlanFunction rescue, RescuePolicy policy,
            PlanFunction other_guess = {})
      : cycle_(std::move(cycle)),
        rescue_(std::move(rescue)),
        other_guess_(std::move(other_guess)),
        policy_(std::move(policy)) {}
  /// Plans the cycle at time t; call accepted or failed after it. With moving obstacles in p, a
  /// cycle that neither its solve nor the rescue solved gets two more cold solves, until one has
  /// a plan: from the other guess (the corridor-following guess yields before a predicted
  /// vehicle where the ego has begun to pass a parked car, into a basin with no plan, while the
  /// one along the lane's centre finds the way on: berlin_passable-15, -63), then `tight` (p
  /// with the moving obstacles' tight margins, PredictionMargins::tight(); may be null) from
  /// the rescue's guess: where the predicted traffic leaves no plan with the full margins (a car
  /// turning past a waiting ego, hersfeld_passable-3), the ego gets a plan that keeps clear of
  /// the vehicles themselves instead of driving the rest of an old plan that does not. A cycle
  /// that had no warm start and is still without a plan is solved cold once more with the target
  /// speed lowered for the bend within reach (RescuePolicy::slowed_for_bend; any plan of that
  /// problem is one of p's, whose constraints are the same): where the target speed carries the
  /// iterates through a sharp bend, Ipopt ends at a point of local infeasibility or runs out of
  /// iterations although the problem is feasible (hersfeld_passable-45, -71, -80: optimal in 11-17
  /// iterations at the lowered speed). So is a stalled cycle whose cold rescue kept the warm plan,
  /// and the slowed plan replaces the stalled one if it drives farther
  /// (RescuePolicy::drives_farther): before a sharp turn the warm plans slow towards a pose the
  /// turn cannot be made from, and the cold solve at the target speed ends infeasible
  /// (hersfeld_passable-10, -63).
  PlannedCycle plan(const planner::PlanningProblem& p, bool has_lead, double t, double s_ego,
                    const planner::PlanningProblem* tight = nullptr);
  /// The warm start the last plan() offered (null: a cold start).
  const planner::WarmStart* warm_start() const { return memory_.offer(); }
  void accepted(const planner::PlanResult& r, double t) { memory_.keep(r, t); }
  void failed(double t) { memory_.plan_failed(t); }
  int retried_cycles() const { return retried_cycles_; }

 private:
  // Counts `y`'s solve into out and keeps its plan (as `kept`) if it has one / if `keep`.
  void absorb(planner::PlanResult y, KeptPlan kept, PlannedCycle* out);
  void absorb(planner::PlanResult y, KeptPlan kept, PlannedCycle* out, bool keep);
  // The stalled cycle's rescue at the bend's speed (see plan()).
  void slow_down_stall(const planner::PlanningProblem& p, PlannedCycle* out);

  PlanFunction cycle_, rescue_, other_guess_;
  RescuePolicy policy_;
  WarmStartMemory memory_;
  int retried_cycles_ = 0;
};

}  // namespace sim
