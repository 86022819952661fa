#pragma once
// The checks of one plan() call before the initial guess (private to the planner): a corridor
// too narrow to pass within the shortest stop is infeasible without solving, and a car at rest
// against its travel limit stands.

#include <string>

#include "plan_setup.hpp"
#include "planner/corridor.hpp"
#include "planner/deadline.hpp"
#include "planner/types.hpp"

namespace planner {

/// What the corridor width check found.
struct WidthCheck {
  enum class Outcome { kPassable, kTooNarrow, kCutOff } outcome = Outcome::kPassable;
  std::string message;  ///< kTooNarrow: where and how wide
};

/// Is the corridor narrower than the collision circles somewhere the car cannot avoid reaching
/// (up to where its front circle's centre gets within the shortest stop, and not beyond the
/// travel limit)? Sampled every 0.5 m along the reference; kCutOff once `budget` has passed.
/// For a start inside the corridor (s.start_outside() false).
WidthCheck check_corridor_width(const ProblemSetup& s, const PlanningProblem& p,
                                const PreparedCorridor& cor, const Deadline& budget);

/// At rest (|v|, |a| < 0.05) against the travel limit (front bumper less than 0.3 m from it),
/// inside the corridor: the standing plan is optimal.
bool standing_at_travel_limit(const ProblemSetup& s, const PlanningProblem& p);

/// The standing plan of d's start (v = a = 0 at every later state, zero controls) into r's
/// trajectory and guess.
void set_standing_plan(const NlpData& d, PlanResult* r);

}  // namespace planner
