#pragma once
/// @file planner.hpp
/// The trajectory planner: validates the problem, prepares the corridor, builds the initial
/// guess (P-controller or shifted warm start), solves the NLP with Ipopt under a wall-clock
/// budget, and returns a typed result. Never throws for bad problems or failed solves: those are
/// statuses in the result.

#include <cstddef>
#include <memory>
#include <string>

#include "planner/types.hpp"

namespace planner {

/// Ranges of the inputs: they keep the work of one plan() call bounded (the corridor is resampled
/// every resample_step metres, the guess samples up to max(v, target) * horizon metres) and the
/// problem physically plausible.
inline constexpr double kMinDt = 0.01, kMaxDt = 1.0;   ///< [s]
inline constexpr double kMaxHorizon = 30.0;            ///< [s]
inline constexpr double kMaxSpeed = 70.0;              ///< start and target speed [m/s]
inline constexpr double kMaxCoordinate = 1e7;          ///< |x|, |y| [m]
inline constexpr double kMaxPolylineLength = 10000.0;  ///< each polyline [m]
inline constexpr size_t kMaxPolylinePoints = 100000;
inline constexpr double kMaxWeight = 1e6;
inline constexpr double kMaxTimeBudgetMs = 1e9;  ///< a given time budget's upper end [ms]
/// Each moving obstacle adds (n - 1) x circles rows to the NLP.
inline constexpr size_t kMaxMovingObstacles = 16;
/// The reference line must come this close to the corridor somewhere [m].
inline constexpr double kMaxReferenceOutside = 20.0;

/// Checks every scalar and polyline of the problem against its range. Returns an empty string if
/// it is valid, else a message that names the field and the range
/// (e.g. "dt: must be in [0.01, 1] s, got -0.1").
std::string validate_problem(const PlanningProblem& p);

/// Checks the options against their ranges (same message format as validate_problem).
std::string validate_options(const SolverOptions& o);

/// Empty if the linear solver can be used here, else what to install or choose instead (the HSL
/// solvers need a user's libhsl.so; without it Ipopt would abort the process).
std::string linear_solver_unavailable(const std::string& name);

/// The version of the Ipopt the planner is built with ("3.14.10"), for provenance records.
const char* ipopt_version();

/// Number of states (including the start) of a problem: round(horizon / dt) + 1.
int num_states(const PlanningProblem& p);

/// Shortest distance [m] in which a car at speed v [m/s] and acceleration a [m/s^2] comes to
/// rest (v = 0 and a = 0) within the limits' deceleration and jerk bounds: the deceleration
/// ramps up at j_min to a_min and is released at j_max so that it reaches 0 when v does.
/// `time`, if given, receives how long that stop takes [s].
double min_stopping_distance(double v, double a, const Limits& limits, double* time = nullptr);

class Planner {
 public:
  explicit Planner(SolverOptions options = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans one cycle. `warm` is the previous cycle's result.warm_start (may be null);
  /// it is used when options.warm_start is set, it is valid, and its reference_id, n and dt match
  /// the problem's; the previous solution is then shifted by `elapsed_s` seconds. The whole call
  /// (preparation, guess and solve) is cut off after options.time_budget_ms of wall clock (when
  /// given; without it only options.max_iterations ends a solve); a cut-off before Ipopt is a
  /// `timeout` whose message says where. Invalid problems or options,
  /// and corridors whose sides run against the reference or are swapped, are `invalid_input`.
  PlanResult plan(const PlanningProblem& problem, const WarmStart* warm = nullptr,
                  double elapsed_s = 0.0);

  const SolverOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planner
