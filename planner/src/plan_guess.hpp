#pragma once
// The initial guess of one plan() call (private to the planner): the previous solution shifted
// by the elapsed time when it can be used, else the P-controller's rollout, yielding to the
// moving obstacles.

#include "plan_setup.hpp"
#include "planner/corridor.hpp"
#include "planner/deadline.hpp"
#include "planner/initial_guess.hpp"
#include "planner/kinematics.hpp"
#include "planner/types.hpp"

namespace planner {

/// Can `warm` start a problem of n states at step dt, `elapsed_s` after it was planned? Only
/// with opt.warm_start, for the same reference line, n and dt, and bound multipliers of n's size.
bool warm_start_usable(const SolverOptions& opt, const WarmStart* warm, const PlanningProblem& p,
                       int n, double elapsed_s);

struct InitialGuess {
  Trajectory trajectory;  ///< n states, or fewer if the budget ran out while rolling out
  bool warm = false;      ///< the shifted previous solution (else the P-controller)
};

/// The initial guess for the set-up problem s: `warm` shifted by `elapsed_s` if
/// warm_start_usable and the shifted plan does not run into a moving obstacle, else
/// yielding_guess over the P-controller (tracking the corridor's lateral target with
/// opt.guess_follows_corridor). `gl` is the quadrature of opt.quadrature_order.
InitialGuess initial_guess(const ProblemSetup& s, const PlanningProblem& p,
                           const SolverOptions& opt, const PreparedCorridor& cor,
                           const WarmStart* warm, double elapsed_s, const GaussLegendre& gl,
                           const Deadline& budget);

}  // namespace planner
