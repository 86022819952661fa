// Result interpretation of one plan() call.

#include "plan_result.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "planner/initial_guess.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

Trajectory unpack(const State& start, const std::vector<double>& x, int n) {
  Trajectory t;
  t.states.resize(n);
  t.controls.resize(n - 1);
  t.states[0] = start;
  for (int i = 1; i < n; ++i) {
    const double* b = x.data() + var_index(i, 0);
    t.states[i] = {b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
    t.controls[i - 1] = {b[kJ], b[kDkappa]};
  }
  return t;
}

std::string joined(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

// Evaluates the chosen iterate (unless the NLP is evaluated there already); one that is not
// finite is a solver error.
void check_iterate(TrajectoryNlp& nlp, const IpoptAdapter& a, StatusMapping* m, PlanResult* r) {
  if (m->x == nullptr || static_cast<int>(m->x->size()) != nlp.num_vars()) {
    m->x = nullptr;
    if (has_trajectory(m->status)) m->status = PlanStatus::kSolverError;
    return;
  }
  if (!a.evaluated_at(*m->x)) nlp.set_x(m->x->data());
  r->max_violation = nlp.max_violation();
  r->objective = nlp.objective();
  if (!std::isfinite(r->max_violation) || !std::isfinite(r->objective)) {
    m->status = PlanStatus::kSolverError;
    m->why = "non-finite values in the solution";
    m->x = nullptr;
  }
}

// Where the last iterate fails: the worst violated constraints, for the message.
void describe_last_iterate(TrajectoryNlp& nlp, const IpoptAdapter& a, StatusMapping* m,
                           PlanResult* r) {
  if (!a.evaluated_at(a.x)) nlp.set_x(a.x.data());
  r->last_iterate = unpack(nlp.data().start, a.x, nlp.data().n).states;
  std::ostringstream os;
  os << "last iterate violates";
  bool any = false;
  for (const auto& v : nlp.worst_violations(2)) {
    os << (any ? ";" : "") << " " << v.what << " by " << v.amount;
    any = true;
  }
  if (any) m->why = joined(m->why, os.str());
}

// The trajectory, and with the final multipliers the next cycle's warm start.
void set_solution(const NlpData& d, const std::vector<double>& x, const IpoptAdapter& a,
                  const PlanningProblem& p, PlanResult* r) {
  Trajectory sol = unpack(d.start, x, d.n);
  r->states = sol.states;
  r->controls = sol.controls;
  r->t.resize(d.n);
  for (int k = 0; k < d.n; ++k) r->t[k] = k * d.dt;
  if (!a.finalized || a.z_l.size() != static_cast<size_t>(d.num_vars())) return;
  WarmStart& w = r->warm_start;
  w.valid = true;
  w.reference_id = p.reference_id;
  w.n = d.n;
  w.dt = d.dt;
  w.states = std::move(sol.states);
  w.controls = std::move(sol.controls);
  w.z_lower = a.z_l;
  w.z_upper = a.z_u;
  w.lambda = a.lambda;
  for (const MovingObstacle& o : p.moving_obstacles) w.obstacle_ids.push_back(o.id);
}

}  // namespace

StatusMapping map_status(Ipopt::ApplicationReturnStatus status, const IpoptAdapter& a) {
  StatusMapping m;
  const std::vector<double>* best = a.have_best ? &a.best_x : nullptr;
  switch (status) {
    case Ipopt::Solve_Succeeded:
      m.status = PlanStatus::kOptimal;
      m.x = &a.x;
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      m.status = PlanStatus::kAcceptable;
      m.x = &a.x;
      break;
    case Ipopt::User_Requested_Stop:
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      m.why = status == Ipopt::User_Requested_Stop ? "time budget reached"
                                                   : "iteration or CPU limit reached";
      m.status = a.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kTimeout;
      m.x = best;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      m.status = PlanStatus::kInfeasible;
      m.why = "Ipopt: converged to a point of local infeasibility";
      break;
    case Ipopt::Restoration_Failed:
      m.status = a.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kInfeasible;
      m.x = best;
      m.why = "Ipopt: restoration phase failed";
      break;
    default:
      m.status = a.have_best ? PlanStatus::kFeasibleCutoff : PlanStatus::kSolverError;
      m.x = best;
      m.why = "Ipopt return status " + std::to_string(static_cast<int>(status));
      break;
  }
  return m;
}

PlanStatus interpret_result(Ipopt::ApplicationReturnStatus status, const IpoptAdapter& a,
                            TrajectoryNlp& nlp, const PlanningProblem& p, PlanResult* r) {
  StatusMapping m = map_status(status, a);
  check_iterate(nlp, a, &m, r);
  if (m.x == nullptr && a.finalized && static_cast<int>(a.x.size()) == nlp.num_vars())
    describe_last_iterate(nlp, a, &m, r);
  if (m.x != nullptr) set_solution(nlp.data(), *m.x, a, p, r);
  std::string msg = joined(m.why, r->message);
  if (r->start_outside_corridor) {
    std::ostringstream os;
    os << "start outside the corridor by " << r->start_violation_m
       << " m: clearance relaxed near the start";
    msg = joined(msg, os.str());
  }
  r->message = msg;
  return m.status;
}

}  // namespace planner
