#pragma once
// Result interpretation of one plan() call (private to the planner): Ipopt's return status
// mapped to a PlanStatus and the iterate to return, the solution checked, unpacked and kept as
// the next cycle's warm start, and the message.

#include <IpReturnCodes.hpp>
#include <string>
#include <vector>

#include "ipopt_adapter.hpp"
#include "planner/nlp.hpp"
#include "planner/types.hpp"

namespace planner {

/// What an Ipopt return status means for the plan.
struct StatusMapping {
  PlanStatus status = PlanStatus::kSolverError;
  const std::vector<double>* x = nullptr;  ///< the iterate to return (the adapter's), or null
  std::string why;                         ///< for the message; empty for a solved problem
};

/// Solved (optimal or acceptable) returns the final x; a cut-off (time, iterations, CPU), a
/// failed restoration or another error returns the best feasible iterate if there was one
/// (feasible_cutoff); local infeasibility returns nothing.
StatusMapping map_status(Ipopt::ApplicationReturnStatus status, const IpoptAdapter& a);

/// The plan of problem p from the solve Ipopt returned with `status` on nlp: the status, the
/// trajectory (and warm start) or, without one, where the last iterate fails; r's message is
/// the status's reason, then r's own message (set up before), then the relaxed start.
PlanStatus interpret_result(Ipopt::ApplicationReturnStatus status, const IpoptAdapter& a,
                            TrajectoryNlp& nlp, const PlanningProblem& p, PlanResult* r);

}  // namespace planner
