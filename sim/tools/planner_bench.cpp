// planner_bench: solves the built-in problems (or one problem file) cold, each time from a new
// Planner (so preparation is included), replans each for 50 cycles along its own executed plan
// (self-replay, warm), and repeats both for the ablations; or (--replay) re-solves the recorded
// cycles of closed-loop runs in order. Writes summary.csv and per-problem trajectory.csv,
// corridor.csv, problem.json.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/planner_settings.hpp"
#include "sim/io/problem_io.hpp"
#include "sim/io/problem_log.hpp"
#include "sim/io/stats.hpp"
#include "sim/render/render.hpp"

namespace {

using planner::PlanningProblem;
using planner::PlanResult;
using planner::PlanStatus;
using planner::SolverOptions;

struct Config {
  std::string name;
  std::function<void(SolverOptions&)> apply;
};

std::vector<Config> all_configs() {
  return {
      {"default", [](SolverOptions&) {}},
      {"linear_projection",
       [](SolverOptions& o) { o.projection = planner::ProjectionMethod::kLinear; }},
      // The paper's two preprocessing steps, together and each alone.
      {"raw_corridor",
       [](SolverOptions& o) {
         o.smooth_corridor = false;
         o.resample_corridor = false;
       }},
      {"no_smoothing", [](SolverOptions& o) { o.smooth_corridor = false; }},
      {"no_resampling", [](SolverOptions& o) { o.resample_corridor = false; }},
      {"exact_huber", [](SolverOptions& o) { o.smooth_huber = false; }},
      {"lbfgs", [](SolverOptions& o) { o.exact_hessian = false; }},
      {"no_warm_start", [](SolverOptions& o) { o.warm_start = false; }},
      // Ipopt's tol before issue 10 (see SolverOptions::tol).
      {"tol_1e-5", [](SolverOptions& o) { o.tol = 1e-5; }},
      // A reference for the plans' quality (first in --configs, it is what dpos_m and dobj
      // measure against): the same start solved to tol 1e-8 with up to 500 iterations.
      {"tight",
       [](SolverOptions& o) {
         o.tol = 1e-8;
         o.max_iterations = 500;
       }},
      {"mumps", [](SolverOptions& o) { o.linear_solver = "mumps"; }},
      {"no_solver_reuse", [](SolverOptions& o) { o.reuse_solver = false; }},
      {"no_structure_reuse", [](SolverOptions& o) { o.reuse_structure = false; }},
      // Without Ipopt's gradient-based NLP scaling (the default since issue 10: every re-solve
      // keeps its structure); gradient_scaling: with it (the default before).
      {"no_nlp_scaling", [](SolverOptions& o) { o.nlp_scaling = "none"; }},
      {"gradient_scaling", [](SolverOptions& o) { o.nlp_scaling = "gradient-based"; }},
      {"corridor_guess", [](SolverOptions& o) { o.guess_follows_corridor = true; }},
      {"rusage_clock", [](SolverOptions& o) { o.fast_ipopt_clock = false; }},
      // The collision circles (issue 8, class 7): the paper's two, or 3 or 4 covering the car.
      {"circles2", [](SolverOptions& o) { o.num_circles = 2; }},
      {"circles3", [](SolverOptions& o) { o.num_circles = 3; }},
      {"circles4", [](SolverOptions& o) { o.num_circles = 4; }},
      {"circles6", [](SolverOptions& o) { o.num_circles = 6; }},
      // The default with planner_bench --set's options (with --replay): a candidate next to
      // "default" on the same cycles.
      {"set", [](SolverOptions&) {}},
      // "tight" with the --set options: the reference for "set"'s plans from set's own start.
      {"tight_set",
       [](SolverOptions& o) {
         o.tol = 1e-8;
         o.max_iterations = 500;
       }},
  };
}

// --budget-ms: < 0 keeps the options' cutoff, 0 lifts it.
void apply_budget(double budget_ms, SolverOptions* o) {
  if (budget_ms > 0.0) o->time_budget_ms = budget_ms;
  if (budget_ms == 0.0) o->time_budget_ms.reset();
}

struct Case {
  std::string name;
  PlanningProblem problem;
  bool feasible = true;
  std::vector<planner::Box> obstacles;
};

struct Sample {
  bool success = false;
  double iterations = 0, ms = 0, prepare_ms = 0, guess_ms = 0, solve_ms = 0, eval_ms = 0,
         proj_ms = 0;
};

Sample sample_of(const PlanResult& r, bool feasible) {
  Sample s;
  s.success = feasible ? planner::has_trajectory(r.status) : r.status == PlanStatus::kInfeasible;
  s.iterations = r.iterations;
  s.ms = r.timing.total_ms;
  s.prepare_ms = r.timing.prepare_ms;
  s.guess_ms = r.timing.guess_ms;
  s.solve_ms = r.timing.solve_ms;
  s.eval_ms = r.timing.eval_ms;
  s.proj_ms = r.timing.projection_ms;
  return s;
}

struct Row {
  std::string problem, config, mode;
  std::vector<Sample> samples;
};

// Every run from a new Planner: corridor preparation, the Ipopt application and the NLP's
// structure are built again, as for the first problem a planner ever sees.
std::vector<Sample> run_cold(const Case& c, const SolverOptions& o, int runs) {
  std::vector<Sample> out;
  for (int k = 0; k < runs; ++k) {
    planner::Planner pl(o);
    out.push_back(sample_of(pl.plan(c.problem), c.feasible));
  }
  return out;
}

// Replans `cycles` times, 0.1 s apart, each time starting from the previous plan's state after
// 0.1 s (the executed plan), warm-started unless the options say otherwise.
std::vector<Sample> run_warm(const Case& c, const SolverOptions& o, int cycles) {
  std::vector<Sample> out;
  if (!c.feasible) return out;
  planner::Planner pl(o);
  PlanResult prev = pl.plan(c.problem);
  if (!planner::has_trajectory(prev.status)) return out;
  const double step = 0.1;
  const int shift = static_cast<int>(std::lround(step / c.problem.dt));
  PlanningProblem p = c.problem;
  for (int k = 0; k < cycles; ++k) {
    p.start = prev.states[std::min<size_t>(shift, prev.states.size() - 1)];
    planner::advance_obstacles(p, shift);  // the predicted vehicles move on too
    PlanResult r = pl.plan(p, &prev.warm_start, step);
    out.push_back(sample_of(r, true));
    if (planner::has_trajectory(r.status)) {
      prev = std::move(r);
    } else {
      // Keep executing the last good plan: drop its first step.
      prev.states.erase(prev.states.begin(),
                        prev.states.begin() + std::min<size_t>(shift, prev.states.size() - 1));
      prev.warm_start.valid = false;
      if (prev.states.size() < 2) break;
    }
  }
  return out;
}

// The cold solution drawn like the paper's figures: scene and profiles.
void render_problem(const std::string& dir, const Case& c, const PlanResult& r,
                    const std::vector<planner::Box>& obstacles, int num_circles) {
  sim::SceneInput s;
  s.reference = r.used_reference;
  s.left = r.used_left;
  s.right = r.used_right;
  s.plan = r.states;
  s.guess = r.guess_states;
  s.has_ego = true;
  s.ego = c.problem.start;
  s.vehicle = c.problem.vehicle;
  s.circles = planner::collision_circles(c.problem.vehicle, num_circles);
  for (const auto& b : obstacles)
    s.actors.push_back({"obstacle", "parked", {b.x, b.y, b.heading, b.length, b.width}, 0.0});
  std::ostringstream cap;
  cap << c.name << ": " << planner::to_string(r.status) << ", " << r.iterations << " iterations, "
      << std::fixed << std::setprecision(2) << r.timing.total_ms << " ms";
  s.caption.push_back(cap.str());
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto* st : {&r.states, &r.guess_states}) {
    for (const auto& x : *st) {
      x0 = std::min(x0, x.x);
      y0 = std::min(y0, x.y);
      x1 = std::max(x1, x.x);
      y1 = std::max(y1, x.y);
    }
  }
  if (!std::isfinite(x0)) {
    x0 = c.problem.start.x - 20;
    x1 = c.problem.start.x + 20;
    y0 = c.problem.start.y - 10;
    y1 = c.problem.start.y + 10;
  }
  const cv::Mat scene = sim::render_scene(s, sim::View::fit(x0, y0, x1, y1, 1200, 600, 6.0));
  if (!cv::imwrite(dir + "/scene.png", scene))
    throw std::runtime_error(dir + "/scene.png: cannot write");
  if (!r.states.empty()) {
    const planner::Limits& lim = c.problem.limits;
    const planner::VehicleParams& veh = c.problem.vehicle;
    auto series = sim::trajectory_series(r.t, r.states, r.controls, lim, veh);
    const auto guess = sim::trajectory_series(r.t, r.guess_states, r.guess_controls, lim, veh);
    for (size_t q = 0; q < series.size(); ++q) {
      series[q].t2 = guess[q].t;
      series[q].values2 = guess[q].values;
    }
    const cv::Mat prof =
        sim::render_profile(series, c.name + ": plan (dark) and initial guess (light)", 1000, 900);
    if (!cv::imwrite(dir + "/profile.png", prof))
      throw std::runtime_error(dir + "/profile.png: cannot write");
  }
}

void write_problem_outputs(const std::string& dir, const Case& c, const SolverOptions& o,
                           PlanResult* result) {
  sim::make_dirs(dir);
  planner::Planner pl(o);
  *result = pl.plan(c.problem);
  const PlanResult& r = *result;
  sim::write_trajectory_csv(dir + "/trajectory.csv", r.t, r.states, r.controls);
  sim::write_corridor_csv(dir + "/corridor.csv", r.used_reference, r.used_left, r.used_right);
  sim::write_json_file(dir + "/problem.json",
                       sim::problem_to_json(c.name, c.problem, o.num_circles));
  // The initial guess too, for the figures.
  std::vector<double> tg(r.guess_states.size());
  for (size_t k = 0; k < tg.size(); ++k) tg[k] = k * c.problem.dt;
  sim::write_trajectory_csv(dir + "/guess.csv", tg, r.guess_states, r.guess_controls);
}

// The resolved options pass the planner's own checks, and the linear solver can be loaded.
void check_options(const SolverOptions& o, const std::string& where) {
  std::string e = planner::validate_options(o);
  if (e.empty()) e = planner::linear_solver_unavailable(o.linear_solver);
  if (!e.empty()) throw sim::InputError(where, "", e);
}

// The output folder must be new or empty: a benchmark never overwrites another one's results.
void claim_out_dir(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) &&
      (!std::filesystem::is_directory(dir, ec) || !std::filesystem::is_empty(dir, ec)))
    throw sim::InputError(dir, "--out", "exists and is not an empty folder; choose a new one");
  sim::make_dirs(dir);
}

std::string fmt(double v, int prec = 3) {
  if (std::isnan(v)) return "";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

// One row per (problem, config, mode): iterations, whole plan() times, and where the time went
// (medians of preparation, guess, Ipopt, absolute projection time, Ipopt time per iteration).
void write_summary(const std::string& file, const std::vector<Row>& rows) {
  std::ofstream csv(file);
  if (!csv) throw std::runtime_error(file + ": cannot write");
  csv << "problem,config,mode,runs,success,iter_p50,iter_p90,iter_max,le3_share,ms_p50,ms_p90,"
         "ms_p99,ms_max,prep_ms_p50,guess_ms_p50,solve_ms_p50,proj_ms_p50,ms_per_iter_p50,"
         "eval_share,proj_share\n";
  std::cout << std::left << std::setw(22) << "problem" << std::setw(18) << "config" << std::setw(12)
            << "mode" << std::right << std::setw(6) << "runs" << std::setw(8) << "success"
            << std::setw(7) << "it_p50" << std::setw(7) << "it_max" << std::setw(7) << "le3"
            << std::setw(8) << "ms_p50" << std::setw(8) << "ms_p99" << std::setw(8) << "prep"
            << std::setw(8) << "ms/it" << std::setw(7) << "eval" << std::setw(7) << "proj"
            << "\n";
  for (const Row& row : rows) {
    std::vector<double> it, ms, prep, guess, solve, proj, per_it;
    double ok = 0, le3 = 0, solve_sum = 0, eval = 0, proj_sum = 0;
    for (const Sample& s : row.samples) {
      it.push_back(s.iterations);
      ms.push_back(s.ms);
      prep.push_back(s.prepare_ms);
      guess.push_back(s.guess_ms);
      solve.push_back(s.solve_ms);
      proj.push_back(s.proj_ms);
      if (s.iterations > 0) per_it.push_back(s.solve_ms / s.iterations);
      ok += s.success;
      le3 += s.iterations <= 3;
      solve_sum += s.solve_ms;
      eval += s.eval_ms;
      proj_sum += s.proj_ms;
    }
    const double n = static_cast<double>(row.samples.size());
    const double success = n > 0 ? ok / n : NAN, le3s = n > 0 ? le3 / n : NAN;
    const double es = solve_sum > 0 ? eval / solve_sum : NAN;
    const double ps = solve_sum > 0 ? proj_sum / solve_sum : NAN;
    auto p50 = [](const std::vector<double>& v) { return sim::percentile(v, 50); };
    csv << row.problem << ',' << row.config << ',' << row.mode << ',' << row.samples.size() << ','
        << fmt(success) << ',' << fmt(p50(it), 1) << ',' << fmt(sim::percentile(it, 90), 1) << ','
        << fmt(sim::max_of(it), 0) << ',' << fmt(le3s) << ',' << fmt(p50(ms)) << ','
        << fmt(sim::percentile(ms, 90)) << ',' << fmt(sim::percentile(ms, 99)) << ','
        << fmt(sim::max_of(ms)) << ',' << fmt(p50(prep)) << ',' << fmt(p50(guess)) << ','
        << fmt(p50(solve)) << ',' << fmt(p50(proj)) << ',' << fmt(p50(per_it), 4) << ',' << fmt(es)
        << ',' << fmt(ps) << '\n';
    std::cout << std::left << std::setw(22) << row.problem << std::setw(18) << row.config
              << std::setw(12) << row.mode << std::right << std::setw(6) << row.samples.size()
              << std::setw(8) << fmt(success, 2) << std::setw(7) << fmt(p50(it), 1) << std::setw(7)
              << fmt(sim::max_of(it), 0) << std::setw(7) << fmt(le3s, 2) << std::setw(8)
              << fmt(p50(ms), 2) << std::setw(8) << fmt(sim::percentile(ms, 99), 2) << std::setw(8)
              << fmt(p50(prep), 2) << std::setw(8) << fmt(p50(per_it), 3) << std::setw(7)
              << fmt(es, 2) << std::setw(7) << fmt(ps, 2) << "\n";
  }
}

// A recorded cycle's warm-start data is usable by plan() (same reference line and size).
bool warm_usable(const sim::LoggedCycle& c) {
  return c.has_warm && c.warm.valid && c.warm.reference_id == c.problem.reference_id &&
         c.warm.n == planner::num_states(c.problem) && std::abs(c.warm.dt - c.problem.dt) < 1e-12;
}

// --set NAME=VALUE: a planner option by its settings name (tol=1e-4, mu_strategy=adaptive), or
// ipopt.NAME=VALUE for a further Ipopt option; applied after the config.
void apply_sets(const std::vector<std::string>& sets, SolverOptions* o) {
  for (const std::string& kv : sets) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos) throw sim::InputError("--set", kv, "expected NAME=VALUE");
    const std::string name = kv.substr(0, eq), value = kv.substr(eq + 1);
    if (name.rfind("ipopt.", 0) == 0) {
      o->ipopt_options.emplace_back(name.substr(6), value);
      continue;
    }
    const sim::SettingField* f = sim::find_setting(name);
    if (f == nullptr || f->group != sim::SettingGroup::kOption)
      throw sim::InputError("--set", name, "not a planner option");
    nlohmann::json v = nlohmann::json::parse(value, nullptr, false);
    if (v.is_discarded()) v = value;  // text
    sim::PlannerSettings s;
    s.options = *o;
    sim::read_setting(*f, v, "--set", name, &s);
    *o = s.options;
  }
}

struct ReplayArgs {
  double budget_ms = -1.0;
  std::vector<std::string> sets;
  bool trace = false;
};

// The largest distance between the positions of two plans' states (NaN if either has none).
double max_position_difference(const std::vector<planner::State>& a,
                               const std::vector<planner::State>& b) {
  if (a.empty() || a.size() != b.size()) return NAN;
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  return d;
}

void write_trace(std::ofstream& f, int cycle, const PlanResult& r) {
  for (const planner::IterationTrace& t : r.trace)
    f << cycle << ',' << t.iter << ',' << std::setprecision(6) << t.mu << ',' << t.nlp_error << ','
      << t.dual_inf << ',' << t.constr_viol << ',' << t.compl_inf << ',' << t.barrier_error << ','
      << t.alpha_pr << ',' << t.alpha_du << ',' << t.x_push << ',' << t.dual_inf_x << ','
      << t.dual_inf_at << ',' << t.compl_x << '\n';
}

// Re-solves a closed-loop run's recorded cycles in order with one Planner, each from the
// warm-start data the closed loop offered it (the stall retries' cold solves are not repeated).
// Adds a replay_warm and a replay_cold row per config and writes each cycle's figures, with the
// plan's largest position difference and objective difference to the first config's plan of
// the same cycle (the quality of an ablation), and with --trace each iteration's measures.
void run_replay(const std::string& run_dir, const std::vector<Config>& configs,
                const ReplayArgs& ra, const std::string& out_dir, std::vector<Row>* rows) {
  const std::string file = run_dir + "/problems.bin";
  const sim::ProblemLog log = sim::read_problem_log(file);
  if (!log.header.contains("options")) throw sim::InputError(file, "header", "missing options");
  const std::string name = log.header.value("scenario", std::string("run"));
  const std::string dir = out_dir + "/replay/" + name;
  sim::make_dirs(dir);
  std::vector<std::vector<planner::State>> ref_states(log.cycles.size());
  std::vector<double> ref_objective(log.cycles.size(), NAN);
  for (size_t k = 0; k < configs.size(); ++k) {
    const Config& cfg = configs[k];
    SolverOptions o = sim::options_from_json(log.header["options"], file);
    cfg.apply(o);
    apply_budget(ra.budget_ms, &o);
    if (cfg.name == "set" || cfg.name == "tight_set") apply_sets(ra.sets, &o);
    o.trace_iterations = ra.trace;
    check_options(o, "--configs/--set");
    planner::Planner pl(o);
    Row warm{name, cfg.name, "replay_warm", {}}, cold{name, cfg.name, "replay_cold", {}};
    std::ofstream csv(dir + "/cycles_" + cfg.name + ".csv");
    if (!csv) throw std::runtime_error(dir + ": cannot write");
    csv << "cycle,warm_offered,warm_started,status,iterations,ms,prepare_ms,guess_ms,solve_ms,"
           "eval_ms,proj_ms,cut_off,retried,objective,dpos_m,dobj,structure_kept\n";
    std::ofstream trace;
    if (ra.trace) {
      trace.open(dir + "/trace_" + cfg.name + ".csv");
      trace << "cycle,iter,mu,nlp_error,dual_inf,constr_viol,compl_inf,barrier_error,alpha_pr,"
               "alpha_du,x_push,dual_inf_x,dual_inf_at,compl_x\n";
    }
    for (size_t ci = 0; ci < log.cycles.size(); ++ci) {
      const sim::LoggedCycle& c = log.cycles[ci];
      const PlanResult r = pl.plan(c.problem, c.has_warm ? &c.warm : nullptr, c.elapsed_s);
      if (ra.trace) write_trace(trace, c.cycle, r);
      const bool has = planner::has_trajectory(r.status);
      if (k == 0 && has) {
        ref_states[ci] = r.states;
        ref_objective[ci] = r.objective;
      }
      const double dpos = has ? max_position_difference(r.states, ref_states[ci]) : NAN;
      const double dobj = has ? r.objective - ref_objective[ci] : NAN;
      const Sample s = sample_of(r, true);
      (warm_usable(c) ? warm : cold).samples.push_back(s);
      csv << c.cycle << ',' << warm_usable(c) << ',' << r.warm_started << ','
          << planner::to_string(r.status) << ',' << r.iterations << ',' << fmt(s.ms, 4) << ','
          << fmt(s.prepare_ms, 4) << ',' << fmt(s.guess_ms, 4) << ',' << fmt(s.solve_ms, 4) << ','
          << fmt(s.eval_ms, 4) << ',' << fmt(s.proj_ms, 4) << ',' << r.cut_off_by_time << ','
          << c.retried << ',' << std::setprecision(17) << r.objective << std::setprecision(6) << ','
          << (std::isnan(dpos) ? "" : fmt(dpos, 6)) << ',' << (std::isnan(dobj) ? "" : fmt(dobj, 9))
          << ',' << r.solver_structure_kept << '\n';
    }
    rows->push_back(std::move(warm));
    rows->push_back(std::move(cold));
    std::cerr << "." << std::flush;
  }
}

// The command line.
struct BenchArgs {
  std::string out_dir, problem_file, only, configs_arg;
  int cold_runs = 20, warm_cycles = 50;
  bool quick = false, render = false;
  double budget_ms = -1.0;
  std::vector<std::string> replay_dirs;
  std::vector<std::string> sets;
  bool trace = false;
};

void add_options(CLI::App& app, BenchArgs& a) {
  app.add_option("--out", a.out_dir, "output folder")->required();
  app.add_option("--problem", a.problem_file, "solve one problem file (JSON) instead");
  app.add_option("--only", a.only, "comma-separated problem names");
  app.add_option("--configs", a.configs_arg, "comma-separated configs (default: all)");
  app.add_option("--cold-runs", a.cold_runs, "repetitions of each cold solve")
      ->check(CLI::PositiveNumber);
  app.add_option("--warm-cycles", a.warm_cycles, "warm replanning cycles")
      ->check(CLI::PositiveNumber);
  app.add_flag("--quick", a.quick, "5 cold runs, 20 warm cycles");
  app.add_option("--budget-ms", a.budget_ms,
                 "the wall-clock cutoff instead of 50 ms (0: none; with --replay instead of the "
                 "run's)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--render", a.render, "draw each problem's cold solution (scene.png, profile.png)");
  app.add_option("--replay", a.replay_dirs,
                 "re-solve the recorded cycles of these closed-loop runs (testbed run "
                 "--record-problems) in order, warm, instead of the built-in problems");
  app.add_option("--set", a.sets,
                 "with --replay: NAME=VALUE, a planner option by its settings name "
                 "(warm_mu_init=1e-4) or ipopt.NAME=VALUE, for the config \"set\"");
  app.add_flag("--trace", a.trace,
               "with --replay: write each Ipopt iteration's termination measures "
               "(replay/<run>/trace_<config>.csv)");
}

bool listed(const std::string& list, const std::string& name) {
  return ("," + list + ",").find("," + name + ",") != std::string::npos;
}

// --problem: solves one problem file with the options of the named configs; exit status 0 if
// it has a trajectory.
int solve_problem_file(const BenchArgs& a) {
  const sim::NamedProblem np = sim::load_problem_json(a.problem_file);
  Case c{np.name, np.problem, true, {}};
  PlanResult r;
  const std::string dir = a.out_dir + "/" + c.name;
  SolverOptions o;
  o.num_circles = np.num_circles;
  if (!a.configs_arg.empty()) {
    bool found = false;
    for (auto& cfg : all_configs()) {
      if (listed(a.configs_arg, cfg.name)) {
        cfg.apply(o);
        found = true;
      }
    }
    if (!found) throw std::runtime_error("--configs: no config named " + a.configs_arg);
  }
  apply_budget(a.budget_ms, &o);
  check_options(o, "--configs/--budget-ms");
  claim_out_dir(a.out_dir);
  write_problem_outputs(dir, c, o, &r);
  if (a.render) render_problem(dir, c, r, {}, o.num_circles);
  nlohmann::json res = {{"status", planner::to_string(r.status)},
                        {"message", r.message},
                        {"iterations", r.iterations},
                        {"solve_ms", r.timing.total_ms},
                        {"max_violation", r.max_violation},
                        {"objective", r.objective},
                        {"start_outside_corridor", r.start_outside_corridor}};
  sim::write_json_file(dir + "/result.json", res);
  std::cout << c.name << ": " << planner::to_string(r.status) << " in " << r.iterations
            << " iterations, " << fmt(r.timing.total_ms, 2) << " ms"
            << (r.message.empty() ? "" : " (" + r.message + ")") << "\n";
  return planner::has_trajectory(r.status) ? 0 : 1;
}

// The configs named by --configs in its order (the first is the replay's reference for dpos_m
// and dobj), all without it.
std::vector<Config> selected_configs(const BenchArgs& a) {
  const std::vector<Config> all = all_configs();
  if (a.configs_arg.empty()) return all;
  std::vector<Config> configs;
  std::stringstream list(a.configs_arg);
  for (std::string name; std::getline(list, name, ',');) {
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const Config& c) { return c.name == name; });
    if (it == all.end()) throw std::runtime_error("--configs: no config named " + name);
    configs.push_back(*it);
  }
  return configs;
}

// --replay: re-solves the recorded cycles of the runs.
void replay_runs(const BenchArgs& a, const std::vector<Config>& configs) {
  std::vector<Row> rows;
  const ReplayArgs ra{a.budget_ms, a.sets, a.trace};
  for (const std::string& d : a.replay_dirs) run_replay(d, configs, ra, a.out_dir, &rows);
  std::cerr << "\n";
  write_summary(a.out_dir + "/summary.csv", rows);
  nlohmann::json meta = sim::provenance();
  meta["replay"] = a.replay_dirs;
  meta["set"] = a.sets;
  sim::write_json_file(a.out_dir + "/meta.json", meta);
}

// The built-in problems (those --only names), cold and warm under each config.
void bench_builtins(const BenchArgs& a, const std::vector<Config>& configs) {
  std::vector<Case> cases;
  for (auto& b : planner::builtin_problems()) {
    if (!a.only.empty() && !listed(a.only, b.name)) continue;
    cases.push_back({b.name, b.problem, b.feasible, b.obstacles});
  }
  std::vector<Row> rows;
  for (const Case& c : cases) {
    PlanResult r;
    SolverOptions base;
    apply_budget(a.budget_ms, &base);
    write_problem_outputs(a.out_dir + "/" + c.name, c, base, &r);
    if (a.render) render_problem(a.out_dir + "/" + c.name, c, r, c.obstacles, base.num_circles);
    for (const Config& cfg : configs) {
      SolverOptions o;
      cfg.apply(o);
      apply_budget(a.budget_ms, &o);
      rows.push_back({c.name, cfg.name, "cold", run_cold(c, o, a.cold_runs)});
      rows.push_back({c.name, cfg.name, "self_replay", run_warm(c, o, a.warm_cycles)});
      std::cerr << "." << std::flush;
    }
  }
  std::cerr << "\n";
  write_summary(a.out_dir + "/summary.csv", rows);
  nlohmann::json meta = sim::provenance();
  meta["cold_runs"] = a.cold_runs;
  meta["warm_cycles"] = a.warm_cycles;
  SolverOptions budget;
  apply_budget(a.budget_ms, &budget);
  meta["budget_ms"] = budget.time_budget_ms ? nlohmann::json(*budget.time_budget_ms)
                                            : nlohmann::json(nullptr);  // null: no cutoff
  sim::write_json_file(a.out_dir + "/meta.json", meta);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark the trajectory planner on its built-in problems (cold, warm, ablations)"};
  BenchArgs a;
  add_options(app, a);
  CLI11_PARSE(app, argc, argv);
  if (a.quick) {
    a.cold_runs = 5;
    a.warm_cycles = 20;
  }
  try {
    if (!a.problem_file.empty()) return solve_problem_file(a);
    claim_out_dir(a.out_dir);
    const std::vector<Config> configs = selected_configs(a);
    if (!a.replay_dirs.empty()) {
      replay_runs(a, configs);
    } else {
      bench_builtins(a, configs);
    }
  } catch (const sim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
