#include "sim/loop/run_settings.hpp"

#include "sim/closed_loop.hpp"
#include "sim/plan_io.hpp"

namespace sim {

PlannerSetup planner_setup(const Scenario& s, int iteration_budget) {
  PlannerSetup p;
  // In closed loop the cold guess tracks the reference clamped into the corridor (it moves over
  // before a parked car instead of driving into it, as the paper's guess does).
  p.options.guess_follows_corridor = true;
  apply_planner_overrides(s, &p.options, &p.limits, &p.weights, &p.horizon, &p.dt);
  if (iteration_budget > 0) {
    p.options.max_iterations = iteration_budget;
    p.options.time_budget_ms = 1e9;  // no wall clock: the run is reproducible on any machine
  }
  // The stall rescue's cold solve has its own budget (three times the cycle's): a cold start
  // from the P-controller needs more iterations than a warm one, and cutting it short at the
  // cycle's budget kept the stalled plan (issue 8, class 1).
  p.rescue_options = p.options;
  p.rescue_options.max_iterations = 3 * p.options.max_iterations;
  if (iteration_budget <= 0) p.rescue_options.time_budget_ms = 3.0 * p.options.time_budget_ms;
  return p;
}

nlohmann::json run_json(const Scenario& sc, const RunOptions& opt, const PlannerSetup& p) {
  const planner::VehicleParams& veh = sc.ego.vehicle;
  const planner::SolverOptions& popt = p.options;
  const planner::Limits& limits = p.limits;
  nlohmann::json run = provenance();
  run["scenario"] = sc.name;
  run["scenario_file"] = sc.file;
  run["map"] = sc.map;
  run["seed"] = sc.seed;
  run["command_line"] = opt.command_line;
  run["plan_period_s"] = sc.loop.plan_period;
  run["ego_step_s"] = sc.loop.ego_step;
  run["linear_solver"] = popt.linear_solver;
  // Enough for a renderer to redraw the run from its files alone.
  run["vehicle"] = {{"length", veh.length},
                    {"width", veh.width},
                    {"wheelbase", veh.wheelbase},
                    {"rear_overhang", veh.rear_overhang}};
  run["circles"] = {{"offsets", planner::default_circles(veh).offsets},
                    {"radius", planner::default_circles(veh).radius}};
  run["limits"] = {{"a_min", limits.a_min},
                   {"a_max", limits.a_max},
                   {"j_min", limits.j_min},
                   {"j_max", limits.j_max},
                   {"kappa_max", limits.kappa_max(veh)},
                   {"dkappa_max", limits.dkappa_max(veh)},
                   {"centri_acc_max", limits.centri_acc_max},
                   {"centri_jerk_max", limits.centri_jerk_max},
                   {"theta_diff_max", limits.theta_diff_max}};
  run["planner"] = {{"dt", p.dt},
                    {"horizon", p.horizon},
                    {"time_budget_ms", popt.time_budget_ms},
                    {"max_iterations", popt.max_iterations},
                    {"iteration_budget", opt.iteration_budget},
                    {"smooth_corridor", popt.smooth_corridor},
                    {"resample_step", popt.resample_step},
                    {"smoothing_max_cut", popt.smoothing_max_cut},
                    {"smoothing_max_bulge", popt.smoothing_max_bulge},
                    {"smoothing_min_radius", planner::corridor_min_radius(popt, veh)}};
  return run;
}

}  // namespace sim
