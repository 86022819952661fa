#include "sim/loop/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>

#include "sim/io/stats.hpp"

namespace sim {

void RunStats::comfort(const planner::State& before, const planner::State& s,
                       const planner::Control& u) {
  max_abs_a = std::max(max_abs_a, std::abs(s.a));
  max_abs_j = std::max(max_abs_j, std::abs(u.j));
  max_lat = std::max(max_lat, std::abs(s.v * s.v * s.kappa));
  if (s.v > 0.0 || before.v > 0.0) max_dk = std::max(max_dk, std::abs(u.dkappa));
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
  // Oncoming vehicles that waited for the ego passing parked cars in their lane.
  sj["traffic_holds"] = st.traffic_holds;
  sj["traffic_yields"] = st.traffic_yields;
  sj["squeezed_parked"] = st.squeezed_parked;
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
