#include "sim/loop/run_settings.hpp"

#include "planner/corridor.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/loop/run_scenario.hpp"

namespace sim {

PlannerSetup planner_setup(const Scenario& s, int iteration_budget) {
  PlannerSetup p;
  static_cast<PlannerSettings&>(p) = s.planner;
  if (iteration_budget > 0) {
    p.options.max_iterations = iteration_budget;
    p.options.time_budget_ms.reset();  // no wall clock: the run is reproducible on any machine
  }
  // The stall rescue's cold solve has its own budget (three times the cycle's): a cold start
  // from the P-controller needs more iterations than a warm one, and cutting it short at the
  // cycle's budget kept the stalled plan (issue 8, class 1).
  p.rescue_options = p.options;
  p.rescue_options.max_iterations = 3 * p.options.max_iterations;
  if (p.options.time_budget_ms) p.rescue_options.time_budget_ms = 3.0 * *p.options.time_budget_ms;
  p.other_guess_options = p.rescue_options;
  p.other_guess_options.guess_follows_corridor = !p.options.guess_follows_corridor;
  return p;
}

nlohmann::json run_json(const Scenario& sc, const RunOptions& opt, const PlannerSetup& p) {
  const planner::VehicleParams& veh = sc.ego.vehicle;
  nlohmann::json run = provenance();
  run["scenario"] = sc.name;
  run["scenario_file"] = sc.file;
  run["map"] = sc.map;
  run["seed"] = sc.seed;
  run["command_line"] = opt.command_line;
  run["plan_period_s"] = sc.loop.plan_period;
  run["ego_step_s"] = sc.loop.ego_step;
  run["loop"] = loop_settings_json(sc.loop);
  run["linear_solver"] = p.options.linear_solver;
  // Enough for a renderer to redraw the run from its files alone.
  run["vehicle"] = {{"length", veh.length},
                    {"width", veh.width},
                    {"wheelbase", veh.wheelbase},
                    {"rear_overhang", veh.rear_overhang}};
  const planner::CollisionCircles circles = planner::collision_circles(veh, p.options.num_circles);
  run["circles"] = {{"offsets", circles.offsets}, {"radius", circles.radius}};
  run["limits"] = settings_json(p, {SettingGroup::kLimit});
  run["limits"]["kappa_max"] = p.limits.kappa_max(veh);
  run["limits"]["dkappa_max"] = p.limits.dkappa_max(veh);
  run["weights"] = settings_json(p, {SettingGroup::kWeight});
  run["planner"] = settings_json(p, {SettingGroup::kOption, SettingGroup::kProblem});
  run["planner"]["iteration_budget"] = opt.iteration_budget;
  // What the planner prepares every corridor with (the function it calls itself); each cycle's
  // corridor as it came out is in corridors_used.csv.
  run["corridor"] = corridor_options_json(planner::corridor_options(p.options, veh));
  return run;
}

}  // namespace sim
