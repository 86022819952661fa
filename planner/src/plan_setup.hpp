#pragma once
// Problem set-up of one plan() call (private to the planner): the NLP's data from the problem,
// the options and the prepared corridor, with the two relaxations that keep a problem whose start
// is at a bound feasible: the travel limit moved out to the earliest stop, and the start band of
// the corridor's bounds.

#include <vector>

#include "planner/corridor.hpp"
#include "planner/nlp.hpp"
#include "planner/types.hpp"

namespace planner {

/// A start within this distance of a circle's corridor bound (inside), now or after the first
/// step, is treated like one just outside [m].
inline constexpr double kStartBand = 0.02;
/// A travel limit that the hardest stop reaches with less room than this is moved out to it [m].
inline constexpr double kTravelBand = 0.25;
/// The end of the horizon must be able to stop before a travel limit at this deceleration
/// [m/s^2].
inline constexpr double kTerminalDecel = 2.0;

/// The travel limit as the NLP gets it.
struct TravelLimitSetup {
  bool limited = false;
  double limit_s = 0.0;    ///< arc length on the reference the front bumper must not pass [m]
  double stop_coef = 0.0;  ///< NlpData::travel_stop_coef
  bool moved = false;      ///< moved out to the earliest stop (the problem's limit was closer)
};

/// The travel limit of a start whose front bumper is at arc length `front_s` and whose shortest
/// stop takes `d_stop` metres and `t_stop` seconds: `max_travel` (negative or NaN: none) ahead of
/// `start_s`, moved out to front_s + d_stop + kTravelBand if that is further, and a terminal
/// stopping term when the hardest stop ends at least 0.5 s before the horizon.
TravelLimitSetup travel_limit_setup(double max_travel, double start_s, double front_s,
                                    double d_stop, double t_stop, double horizon);

/// The lower bounds of the corridor rows and how far the start is outside.
struct StartBand {
  std::vector<double> corridor_lower;  ///< NlpData::corridor_lower, (n - 1) * 2 * circles
  double worst = 0.0;  ///< the start's largest deficit against a bound [m] (> 0: outside)
  bool outside() const { return worst > 1e-9; }
};

/// The corridor bounds for d's circles (radius plus the smoothing margin of each side): where a
/// circle of d.start, now or after a first step with zero controls, comes within kStartBand of its
/// bound (or beyond), its bound starts at that deficit plus the band below and fades back to
/// the full bound along a smootherstep over clamp(deficit / recovery_rate + 1.5, 2, 0.8 horizon)
/// seconds. d's n, dt, start, circles, left, right, projection and quadrature_order must be set.
StartBand start_band(const NlpData& d, double left_margin, double right_margin,
                     double recovery_rate, double horizon);

/// Everything plan() derives from the problem before the pre-check and the guess.
struct ProblemSetup {
  NlpData nlp;
  Projection start_projection;  ///< of the start onto the reference
  double front_s = 0.0;         ///< arc length of the start's front bumper [m]
  double stop_distance = 0.0;   ///< min_stopping_distance of the start [m]
  TravelLimitSetup travel;
  double start_deficit = 0.0;  ///< StartBand::worst
  bool start_outside() const { return start_deficit > 1e-9; }
};

/// The NLP's data for problem p with options opt on the prepared corridor cor (which must outlive
/// the result): the start's heading unwrapped onto the reference's branch, the travel limit, the
/// corridor's start band and the moving obstacles' bounds.
ProblemSetup set_up_problem(const PlanningProblem& p, const SolverOptions& opt,
                            const PreparedCorridor& cor);

}  // namespace planner
