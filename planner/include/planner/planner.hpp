#pragma once
/// @file planner.hpp
/// The trajectory planner: validates the problem, prepares the corridor, builds the initial
/// guess (P-controller or shifted warm start), solves the NLP with Ipopt under a wall-clock
/// budget, and returns a typed result. Never throws for bad problems or failed solves: those are
/// statuses in the result.

#include <memory>
#include <string>

#include "planner/types.hpp"

namespace planner {

/// Checks every scalar and polyline of the problem. Returns an empty string if it is valid, else
/// a message that names the field (e.g. "dt: must be > 0 and finite, got -0.1").
std::string validate_problem(const PlanningProblem& p);

/// Number of states (including the start) of a problem: round(horizon / dt) + 1.
int num_states(const PlanningProblem& p);

class Planner {
 public:
  explicit Planner(SolverOptions options = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans one cycle. `warm` is the previous cycle's result.warm_start (may be null);
  /// it is used when options.warm_start is set, it is valid, and its reference_id, n and dt match
  /// the problem's; the previous solution is then shifted by `elapsed_s` seconds. The solve is
  /// cut off after options.time_budget_ms of wall clock.
  PlanResult plan(const PlanningProblem& problem, const WarmStart* warm = nullptr,
                  double elapsed_s = 0.0);

  const SolverOptions& options() const;
  void set_options(const SolverOptions& options);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planner
