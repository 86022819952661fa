#include "sim/loop/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>

#include "sim/closed_loop.hpp"
#include "sim/plan_io.hpp"
#include "sim/stats.hpp"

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

void RunStats::comfort(const planner::State& before, const planner::State& s,
                       const planner::Control& u) {
  max_abs_a = std::max(max_abs_a, std::abs(s.a));
  max_abs_j = std::max(max_abs_j, std::abs(u.j));
  max_lat = std::max(max_lat, std::abs(s.v * s.v * s.kappa));
  if (s.v > 0.0 || before.v > 0.0) max_dk = std::max(max_dk, std::abs(u.dkappa));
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

namespace {

nlohmann::json percentile_or_null(const std::vector<double>& v, double p) {
  const double x = percentile(v, p);
  return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
}

nlohmann::json max_or_null(const std::vector<double>& v) {
  return v.empty() ? nlohmann::json(nullptr) : nlohmann::json(max_of(v));
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json summary_json(const Scenario& sc, const Verdict& v, double sim_time, int cycles,
                            const RunStats& st, int signal, double wall_s) {
  const planner::VehicleParams& veh = sc.ego.vehicle;
  nlohmann::json sj;
  sj["scenario"] = sc.name;
  sj["outcome"] = to_string(v.outcome);
  sj["reason"] = v.reason;
  sj["expected"] = sc.expect;
  sj["sim_time_s"] = sim_time;
  sj["cycles"] = cycles;  // = the rows of cycles.csv, whichever way the run ended
  if (signal != 0) sj["signal"] = signal == SIGINT ? "SIGINT" : "SIGTERM";
  sj["planner_failed_cycles"] = st.failed_cycles;
  // Cycles that the wall clock cut off: with any, the run depends on the machine's speed. The
  // car drives the best feasible iterate of a cut-off cycle if there is one, else the previous
  // plan.
  sj["time_cutoff_cycles"] = st.cutoff_feasible + st.cutoff_none;
  sj["time_cutoff_with_feasible_iterate"] = st.cutoff_feasible;
  sj["time_cutoff_without_feasible_iterate"] = st.cutoff_none;
  sj["reproducible"] = st.cutoff_feasible + st.cutoff_none == 0;
  // Cycles whose warm plan stalled and were solved cold too (both solves counted above).
  sj["retried_cycles"] = st.retried_cycles;
  sj["latency_ms"] = {{"p50", percentile_or_null(st.latency_ms, 50)},
                      {"p90", percentile_or_null(st.latency_ms, 90)},
                      {"p99", percentile_or_null(st.latency_ms, 99)},
                      {"max", max_or_null(st.latency_ms)}};
  sj["iterations"] = {{"p50", percentile_or_null(st.iterations, 50)},
                      {"p90", percentile_or_null(st.iterations, 90)},
                      {"max", max_or_null(st.iterations)}};
  sj["min_clearance_m"] = {{"parked", finite_or_null(st.clearance.parked)},
                           {"traffic", finite_or_null(st.clearance.traffic)}};
  sj["collisions"] = st.collisions;
  sj["comfort"] = {{"max_abs_a", st.max_abs_a},
                   {"max_abs_j", st.max_abs_j},
                   {"max_lat_acc", st.max_lat},
                   {"max_abs_dkappa", st.max_dk}};
  sj["ego"] = {{"length", veh.length},
               {"width", veh.width},
               {"wheelbase", veh.wheelbase},
               {"rear_axle_to_center", veh.rear_axle_to_center()}};
  sj["time_split_ms"] = {{"planner", st.plan_ms},
                         {"corridor", st.corridor_ms},
                         {"world", st.world_ms},
                         {"wall_total", wall_s * 1000.0}};
  sj["realtime_factor"] = wall_s > 0 ? sim_time / wall_s : 0.0;
  return sj;
}

}  // namespace sim
