#include "sim/closed_loop.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "planner/planner.hpp"
#include "sim/ego.hpp"
#include "sim/errors.hpp"
#include "sim/plan_io.hpp"
#include "sim/problem_io.hpp"
#include "sim/problem_log.hpp"
#include "sim/road_surface.hpp"
#include "sim/route_path.hpp"
#include "sim/stall.hpp"
#include "sim/stats.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using planner::Control;
using planner::PlanResult;
using planner::State;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::ofstream open_csv(const std::string& path, const char* header) {
  std::ofstream out(path);
  if (!out) throw OutputError(path, std::string("cannot write (") + std::strerror(errno) + ")");
  out << std::setprecision(9) << header << '\n';
  return out;
}

// Set by SIGINT or SIGTERM; the loop finishes the cycle and ends the run as interrupted.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

const char* kind_name(Actor::Kind k) { return k == Actor::Kind::kParked ? "parked" : "traffic"; }

// Everything a run writes besides the summary.
struct Recorder {
  std::string dir;
  std::ofstream traj, actors, cycles, plans, corridors;
  bool write_plans;
  int cycle_rows = 0;  ///< rows written to cycles.csv

  Recorder(const std::string& d, bool plans_too) : dir(d), write_plans(plans_too) {
    traj = open_csv(d + "/trajectory.csv", "t,x,y,theta,kappa,v,a");
    actors = open_csv(d + "/actors.csv", "t,id,kind,x,y,theta,length,width,speed");
    cycles = open_csv(d + "/cycles.csv",
                      "cycle,t,status,iterations,solve_ms,warm_start,fallback,corridor_ms,"
                      "target_speed,max_travel,ego_s,lead,start_outside,retry_iterations,kept,"
                      "cut_off,message");
    if (write_plans) {
      plans = open_csv(d + "/plans.csv", "cycle,kind,k,t,x,y,theta,kappa,v,a,j,dkappa");
      corridors = open_csv(d + "/corridors.csv", "cycle,kind,x,y");
    }
  }
  void state(double t, const State& s) {
    traj << t << ',' << s.x << ',' << s.y << ',' << s.theta << ',' << s.kappa << ',' << s.v << ','
         << s.a << '\n';
  }
  void actor_rows(double t, const std::vector<Actor>& a) {
    for (const Actor& x : a) {
      actors << t << ',' << x.id << ',' << kind_name(x.kind) << ',' << x.box.x << ',' << x.box.y
             << ',' << x.box.heading << ',' << x.box.length << ',' << x.box.width << ',' << x.speed
             << '\n';
    }
  }
  void plan_rows(int cycle, const char* kind, const std::vector<State>& st,
                 const std::vector<Control>& u, double dt) {
    if (!write_plans) return;
    for (size_t k = 0; k < st.size(); ++k) {
      const Control c = k < u.size() ? u[k] : Control{};
      const State& s = st[k];
      plans << cycle << ',' << kind << ',' << k << ',' << k * dt << ',' << s.x << ',' << s.y << ','
            << s.theta << ',' << s.kappa << ',' << s.v << ',' << s.a << ',' << c.j << ','
            << c.dkappa << '\n';
    }
  }
  void corridor_rows(int cycle, const CorridorBuild& c) {
    if (!write_plans) return;
    for (const auto& p : c.reference)
      corridors << cycle << ",reference," << p.x << ',' << p.y << '\n';
    for (const auto& p : c.left) corridors << cycle << ",left," << p.x << ',' << p.y << '\n';
    for (const auto& p : c.right) corridors << cycle << ",right," << p.x << ',' << p.y << '\n';
  }
  // Every stream's state, after each cycle: a full disk stops the run at the first failed write
  // (within a buffer's worth of data), naming the file.
  void check() const {
    const std::pair<const std::ofstream*, const char*> files[] = {{&traj, "trajectory.csv"},
                                                                  {&actors, "actors.csv"},
                                                                  {&cycles, "cycles.csv"},
                                                                  {&plans, "plans.csv"},
                                                                  {&corridors, "corridors.csv"}};
    for (const auto& [f, name] : files) {
      if (f->is_open() && !*f)
        throw OutputError(dir + "/" + name,
                          std::string("write failed (") + std::strerror(errno) + ")");
    }
  }
  void close() {
    for (std::ofstream* f : {&traj, &actors, &cycles, &plans, &corridors}) {
      if (f->is_open()) f->flush();
    }
    check();
    for (std::ofstream* f : {&traj, &actors, &cycles, &plans, &corridors}) {
      if (f->is_open()) f->close();
    }
    check();
  }
};

// The road around the route (lanes and junction outlines) so that a run renders from its files.
void write_road_csv(const std::string& file, const RoadNetwork& net, const RoutePath& path) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Point2& p : path.centerline()) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double m = 120.0;
  auto near = [&](const Polyline2& pts) {
    for (const Point2& p : pts) {
      if (p.x > x0 - m && p.x < x1 + m && p.y > y0 - m && p.y < y1 + m) return true;
    }
    return false;
  };
  std::ofstream out = open_csv(file, "kind,id,width,x,y");
  for (const Lane& l : net.lanes()) {
    if (!near(l.shape)) continue;
    const char* kind = l.passenger ? "lane" : "lane_other";
    for (const Point2& p : l.shape)
      out << kind << ',' << l.id << ',' << l.width << ',' << p.x << ',' << p.y << '\n';
  }
  for (const Junction& j : net.junctions()) {
    if (j.shape.size() < 3 || !near(j.shape)) continue;
    for (const Point2& p : j.shape)
      out << "junction," << j.id << ",0," << p.x << ',' << p.y << '\n';
  }
  out.close();
  if (!out) throw OutputError(file, std::string("write failed (") + std::strerror(errno) + ")");
}

// The speed the road's curvature allows near a point of the reference: the largest three-point
// curvature (points 1.5 m apart) from `behind` metres before the point's nearest sample to
// `ahead` metres after it, against the centripetal limit.
double curve_speed(const Polyline2& ref, Point2 p, double behind, double ahead, double centri_max) {
  if (ref.size() < 3) return INFINITY;
  size_t near = 0;
  double best = INFINITY;
  for (size_t k = 0; k < ref.size(); ++k) {
    const double d = std::hypot(ref[k].x - p.x, ref[k].y - p.y);
    if (d < best) {
      best = d;
      near = k;
    }
  }
  // Arc length of each sample.
  std::vector<double> s(ref.size(), 0.0);
  for (size_t k = 1; k < ref.size(); ++k)
    s[k] = s[k - 1] + std::hypot(ref[k].x - ref[k - 1].x, ref[k].y - ref[k - 1].y);
  auto at = [&](double q) {
    q = std::clamp(q, 0.0, s.back());
    const size_t i = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin());
    const size_t b = std::min(std::max<size_t>(i, 1), ref.size() - 1), a = b - 1;
    const double f = s[b] > s[a] ? (q - s[a]) / (s[b] - s[a]) : 0.0;
    return Point2{ref[a].x + f * (ref[b].x - ref[a].x), ref[a].y + f * (ref[b].y - ref[a].y)};
  };
  double kmax = 0.0;
  const double h = 1.5;
  for (double q = s[near] - behind; q <= s[near] + ahead; q += 0.5) {
    if (q - h < 0.0 || q + h > s.back()) continue;
    const Point2 a = at(q - h), b = at(q), c = at(q + h);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double la = std::hypot(b.x - a.x, b.y - a.y), lb = std::hypot(c.x - b.x, c.y - b.y),
                 lc = std::hypot(c.x - a.x, c.y - a.y);
    if (la * lb * lc > 1e-9) kmax = std::max(kmax, std::abs(2.0 * cross) / (la * lb * lc));
  }
  return kmax > 1e-6 ? std::sqrt(centri_max / kmax) : INFINITY;
}

std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '"') c = ';';
  }
  return s;
}

}  // namespace

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir, "--out", "exists and is not a folder");
    if (!fs::is_empty(dir, ec)) {
      throw InputError(dir, "--out", "already holds files (another run?); choose a new folder");
    }
  }
  try {
    make_dirs(dir);
  } catch (const OutputError& e) {
    throw InputError(dir, "--out", e.what());
  }
  // The claim: of two runs that both found the folder empty, only one creates the lock file.
  const std::string lock = dir + "/run.lock";
  const int fd = ::open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST)
      throw InputError(dir, "--out", "another run is writing into this folder; choose a new one");
    throw InputError(dir, "--out", std::string("cannot claim the folder: ") + std::strerror(errno));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool ok = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
  ::close(fd);
  if (!ok) throw InputError(dir, "--out", "cannot write " + lock);
}

void install_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // A second signal ends the process at once (the default action).
  sa.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() { return g_stop_signal; }

int exit_code(const Scenario& s, const RunResult& r) {
  if (r.outcome == "error") return 2;
  return r.outcome == s.expect ? 0 : 1;
}

RunResult run_scenario(const Scenario& sc, const RoadNetwork& net, World& world,
                       const RunOptions& opt) {
  const auto wall0 = Clock::now();
  RunResult res;
  Recorder rec(opt.out_dir, opt.write_plans);
  {
    std::error_code ec;
    fs::copy_file(sc.file, opt.out_dir + "/scenario.yaml", fs::copy_options::overwrite_existing,
                  ec);
    if (ec) throw OutputError(opt.out_dir + "/scenario.yaml", "cannot copy: " + ec.message());
  }

  // Planner set-up from the scenario's overrides.
  planner::SolverOptions popt;
  // In closed loop the cold guess tracks the reference clamped into the corridor (it moves over
  // before a parked car instead of driving into it, as the paper's guess does).
  popt.guess_follows_corridor = true;
  planner::Limits limits;
  planner::Weights weights;
  double horizon = 6.0, dt = 0.1;
  apply_planner_overrides(sc, &popt, &limits, &weights, &horizon, &dt);
  if (opt.iteration_budget > 0) {
    popt.max_iterations = opt.iteration_budget;
    popt.time_budget_ms = 1e9;  // no wall clock: the run is reproducible on any machine
  }
  planner::Planner planner(popt);
  // The stall rescue's cold solve has its own budget (three times the cycle's): a cold start
  // from the P-controller needs more iterations than a warm one, and cutting it short at the
  // cycle's budget kept the stalled plan (issue 8, class 1).
  planner::SolverOptions rescue_opt = popt;
  rescue_opt.max_iterations = 3 * popt.max_iterations;
  if (opt.iteration_budget <= 0) rescue_opt.time_budget_ms = 3.0 * popt.time_budget_ms;
  planner::Planner rescue_planner(rescue_opt);
  const StallCheck stall_check;
  std::deque<std::pair<double, double>> progress;  // (t, s_ego) over the last stall window
  const planner::VehicleParams& veh = sc.ego.vehicle;
  const double R = planner::default_circles(veh).radius;
  const RoadSurface road(net);

  // The ego starts on its lane, rear axle at the start position.
  const Lane* l0 = net.lane(sc.ego.route[0], sc.ego.start_lane);
  double h0 = 0.0;
  const Point2 p0 = lane_point(*l0, sc.ego.start_pos, 0.0, &h0);
  EgoVehicle ego({p0.x, p0.y, h0, 0.0, sc.ego.start_speed, 0.0}, veh);
  RoutePath path = RoutePath::build(net, sc.ego.route, sc.ego.start_lane, sc.file);
  int lane_epoch = 0;
  const double s_goal = path.s_of(sc.ego.goal_edge, sc.ego.goal_pos);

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
  run["circles"] = {{"offsets", planner::default_circles(veh).offsets}, {"radius", R}};
  run["limits"] = {{"a_min", limits.a_min},
                   {"a_max", limits.a_max},
                   {"j_min", limits.j_min},
                   {"j_max", limits.j_max},
                   {"kappa_max", limits.kappa_max(veh)},
                   {"dkappa_max", limits.dkappa_max(veh)},
                   {"centri_acc_max", limits.centri_acc_max},
                   {"centri_jerk_max", limits.centri_jerk_max},
                   {"theta_diff_max", limits.theta_diff_max}};
  run["planner"] = {{"dt", dt},
                    {"horizon", horizon},
                    {"time_budget_ms", popt.time_budget_ms},
                    {"max_iterations", popt.max_iterations},
                    {"iteration_budget", opt.iteration_budget},
                    {"smooth_corridor", popt.smooth_corridor},
                    {"resample_step", popt.resample_step},
                    {"smoothing_max_cut", popt.smoothing_max_cut},
                    {"smoothing_max_bulge", popt.smoothing_max_bulge},
                    {"smoothing_min_radius", planner::corridor_min_radius(popt, veh)}};
  write_road_csv(opt.out_dir + "/road.csv", net, path);
  std::unique_ptr<ProblemLogWriter> problem_log;
  if (opt.record_problems) {
    problem_log = std::make_unique<ProblemLogWriter>(
        opt.out_dir + "/problems.bin",
        nlohmann::json{{"scenario", sc.name}, {"options", options_to_json(popt)}});
  }

  // Outcome state.
  std::string outcome, reason;
  int cycles = 0, failed = 0, failed_in_row = 0, problem_files = 0, retried_cycles = 0;
  int cutoff_feasible = 0, cutoff_none = 0;  // cycles the wall clock ended, with/without a plan
  std::vector<double> latency, iterations;
  double min_parked = INFINITY, min_traffic = INFINITY;
  nlohmann::json collisions = nlohmann::json::array();
  double max_abs_a = 0, max_abs_j = 0, max_lat = 0, max_dk = 0;
  double t_corridor = 0, t_plan = 0, t_world = 0;
  double s_ego = path.s_of(sc.ego.route[0], sc.ego.start_pos);
  double best_s = s_ego, best_s_time = 0.0;
  std::vector<Control> active;  // the plan being executed
  double active_t0 = 0.0;
  bool have_prev = false;
  double prev_t = 0.0;
  PlanResult prev;
  const int substeps =
      std::max(1, static_cast<int>(std::lround(sc.loop.plan_period / sc.loop.ego_step)));
  const double h = sc.loop.plan_period / substeps;
  double t = 0.0;

  auto placement = [&](const State& s) {
    const PathPiece& p = path.pieces()[path.piece_at(s_ego)];
    EgoPlacement e{s, p.lane->edge, p.lane->index};
    if (p.lane->internal) {
      // SUMO maps internal lanes itself; hint the route's edge before the junction.
      for (int k = path.piece_at(s_ego); k >= 0; --k) {
        if (!path.pieces()[k].lane->internal) {
          e.edge = path.pieces()[k].lane->edge;
          e.lane = path.pieces()[k].lane->index;
          break;
        }
      }
    }
    return e;
  };

  try {
    {
      const auto tw = Clock::now();
      world.start(sc, net, placement(ego.state()));
      t_world += ms_since(tw);
    }
    run["sumo_version"] = world.version();
    write_json_file(opt.out_dir + "/run.json", run);
    t = world.time();
    rec.state(t, ego.state());
    std::vector<Actor> actors = world.actors();
    // SUMO inserts a routes file's vehicles departing at 0 in the same step as the ego, without
    // seeing it: one on the ego's start footprint is an impossible scenario, not a collision.
    for (const Actor& a : actors) {
      if (a.kind == Actor::Kind::kTraffic && distance(footprint(ego.state(), veh), a.box) <= 0.0)
        throw InputError(sc.route_file.empty() ? sc.file : sc.route_file, "",
                         "vehicle '" + a.id + "' is inserted at t = " + std::to_string(t) +
                             " s on the ego's start footprint; let it depart later or elsewhere");
    }
    rec.actor_rows(t, actors);
    best_s_time = t;

    for (; outcome.empty(); ++cycles) {
      // A scheduled lane change switches the reference line (a cold start of the planner).
      if (sc.ego.lane_change.time >= 0 && lane_epoch == 0 && t >= sc.ego.lane_change.time) {
        const int ri = std::max(0, path.pieces()[path.piece_at(s_ego)].route_index);
        path = RoutePath::build(net, sc.ego.route, sc.ego.start_lane, sc.file, ri,
                                sc.ego.lane_change.lane);
        lane_epoch = 1;
      }
      // Corridor from the map around the ego.
      const auto tc = Clock::now();
      CorridorRequest req;
      req.net = &net;
      req.path = &path;
      req.ego = ego.state();
      req.vehicle = veh;
      req.s_hint = s_ego;
      req.mode = sc.corridor;
      req.target_speed = sc.ego.target_speed;
      req.horizon = horizon;
      req.obstacle_margin = sc.loop.obstacle_margin;
      req.min_width = 2.0 * R + 0.2;
      req.min_turn_radius = 1.0 / limits.kappa_max(veh);
      req.actors = actors;
      const SignalAhead sig = world.signal_ahead();
      if (sig.present) {
        req.signal_distance = sig.distance;
        req.signal_state = sig.state;
        req.signal_id = sig.id;
      }
      const CorridorBuild cb = build_corridor(req);
      const double corridor_ms = ms_since(tc);
      t_corridor += corridor_ms;
      s_ego = cb.ego_s;

      planner::PlanningProblem prob;
      prob.start = ego.state();
      prob.vehicle = veh;
      prob.limits = limits;
      prob.weights = weights;
      prob.reference = cb.reference;
      prob.left = cb.left;
      prob.right = cb.right;
      prob.reference_id = path.id() + "#" + std::to_string(lane_epoch);
      prob.target_speed = cb.target_speed;
      prob.horizon = horizon;
      prob.dt = dt;
      prob.max_travel = cb.max_travel;
      const auto tp = Clock::now();
      // Warm start from the last successful plan, shifted by the time since it (one period
      // normally, more after failed cycles).
      const double elapsed = have_prev ? t - prev_t : 0.0;
      PlanResult r = planner.plan(prob, have_prev ? &prev.warm_start : nullptr, elapsed);
      int retry_iterations = 0;
      const char* kept = "";
      // A warm start can stay in the local optimum of stopping before an obstacle it could pass
      // (the previous plans approached it slowing down). When the plan barely moves in its first
      // seconds although the target speed and the travel limit allow it, and the ego has not
      // been getting anywhere either, try a cold start too and keep the better plan.
      const double lf = veh.wheelbase + veh.front_overhang();
      const double room = prob.max_travel >= 0.0 ? std::max(0.0, prob.max_travel - lf) : -1.0;
      while (!progress.empty() && progress.front().first < t - stall_check.window_s - 0.05)
        progress.pop_front();
      const bool full_window =
          !progress.empty() && progress.front().first <= t - stall_check.window_s + 0.05;
      const double ego_progress = full_window ? s_ego - progress.front().second : INFINITY;
      // The earlier rule too: a plan ending slow with no limit ahead, unless slow for a bend
      // (it catches a stall while the car still rolls, where a cold solve still finds a way).
      const bool ends_slow =
          prob.max_travel < 0.0 && cb.lead_id.empty() && planner::has_trajectory(r.status) &&
          r.states.back().v < 0.3 * prob.target_speed &&
          r.states.back().v < 0.3 * curve_speed(r.used_reference,
                                                {r.states.back().x, r.states.back().y}, 5.0, 15.0,
                                                limits.centri_acc_max);
      // A warm start that fails (it timed out or converged to an infeasible point) gets the
      // same cold retry: the shifted plan can sit in a basin the P-controller guess avoids.
      const bool warm_failed = r.warm_started && !planner::has_trajectory(r.status);
      const bool stalled = planner::has_trajectory(r.status) && r.warm_started &&
                           (ends_slow || is_stall(planned_distance(r.states, dt, stall_check),
                                                  stall_allowance(prob.start.v, prob.target_speed,
                                                                  room, stall_check),
                                                  ego_progress, stall_check));
      if (warm_failed || stalled) {
        PlanResult cold = rescue_planner.plan(prob, nullptr, 0.0);
        const double both_ms = r.timing.total_ms + cold.timing.total_ms;
        const int both_it = r.iterations + cold.iterations;
        const bool any_cut = r.cut_off_by_time || cold.cut_off_by_time;
        retry_iterations = cold.iterations;
        kept = "warm";
        if (planner::has_trajectory(cold.status) && (warm_failed || cold.objective < r.objective)) {
          r = std::move(cold);
          kept = "cold";
        }
        // The cycle's latency and iterations include both solves.
        r.timing.total_ms = both_ms;
        r.iterations = both_it;
        r.cut_off_by_time = any_cut;
        ++retried_cycles;
      }
      progress.emplace_back(t, s_ego);
      t_plan += ms_since(tp);
      if (r.cut_off_by_time) ++(planner::has_trajectory(r.status) ? cutoff_feasible : cutoff_none);
      if (problem_log) {
        problem_log->write(cycles, t, elapsed, *kept != '\0', prob,
                           have_prev ? &prev.warm_start : nullptr);
      }
      const bool ok = planner::has_trajectory(r.status);
      latency.push_back(r.timing.total_ms);
      iterations.push_back(r.iterations);
      bool fallback = false;
      if (ok) {
        active = r.controls;
        active_t0 = t;
        failed_in_row = 0;
        prev = r;
        prev_t = t;
        have_prev = true;
      } else {
        ++failed;
        ++failed_in_row;
        fallback = true;
        // Too old to help after a second of failures.
        if (t - prev_t > 1.0) have_prev = false;
        if (problem_files < opt.max_failed_problem_files) {
          make_dirs(opt.out_dir + "/failed");
          std::ostringstream name;
          name << "cycle_" << std::setw(4) << std::setfill('0') << cycles;
          write_json_file(opt.out_dir + "/failed/" + name.str() + ".json",
                          problem_to_json(name.str(), prob));
          ++problem_files;
        }
      }
      if (std::find(opt.dump_cycles.begin(), opt.dump_cycles.end(), cycles) !=
          opt.dump_cycles.end()) {
        make_dirs(opt.out_dir + "/problems");
        std::ostringstream name;
        name << "cycle_" << std::setw(4) << std::setfill('0') << cycles;
        nlohmann::json pj = problem_to_json(name.str(), prob);
        write_json_file(opt.out_dir + "/problems/" + name.str() + ".json", pj);
      }
      rec.cycles << cycles << ',' << t << ',' << planner::to_string(r.status) << ',' << r.iterations
                 << ',' << r.timing.total_ms << ',' << (r.warm_started ? 1 : 0) << ','
                 << (fallback ? 1 : 0) << ',' << corridor_ms << ',' << cb.target_speed << ','
                 << cb.max_travel << ',' << cb.ego_s << ',' << cb.lead_id << ','
                 << (r.start_outside_corridor ? 1 : 0) << ',' << retry_iterations << ',' << kept
                 << ',' << (r.cut_off_by_time ? 1 : 0) << ',' << csv_text(r.message) << '\n';
      ++rec.cycle_rows;
      rec.corridor_rows(cycles, cb);
      if (ok) {
        rec.plan_rows(cycles, "plan", r.states, r.controls, dt);
        rec.plan_rows(cycles, "guess", r.guess_states, r.guess_controls, dt);
      }
      rec.check();
      if (failed_in_row >= sc.loop.max_failed_cycles) {
        outcome = "planner_failure";
        reason = std::to_string(failed_in_row) +
                 " planner failures in a row, last: " + planner::to_string(r.status) +
                 (r.message.empty() ? "" : " (" + r.message + ")");
        break;
      }

      // Execute on the ego at the fine step, checking collisions and the road.
      for (int k = 1; k <= substeps && outcome.empty(); ++k) {
        bool exhausted = false;
        Control u = plan_control(active, dt, t + (k - 1) * h - active_t0, &exhausted);
        if (exhausted) u = brake_control(ego.state(), -2.0, 2.0, h);
        const State before = ego.state();
        ego.step(u, h);
        const State& s = ego.state();
        const double tk = t + k * h;
        rec.state(tk, s);
        max_abs_a = std::max(max_abs_a, std::abs(s.a));
        max_abs_j = std::max(max_abs_j, std::abs(u.j));
        max_lat = std::max(max_lat, std::abs(s.v * s.v * s.kappa));
        if (s.v > 0.0 || before.v > 0.0) max_dk = std::max(max_dk, std::abs(u.dkappa));
        const OrientedBox fp = footprint(s, veh);
        for (const Actor& a : actors) {
          OrientedBox b = a.box;
          const double dtk = k * h;
          b.x += a.speed * dtk * std::cos(b.heading);
          b.y += a.speed * dtk * std::sin(b.heading);
          const double centre = std::hypot(b.x - fp.x, b.y - fp.y);
          const double reach =
              0.5 * std::hypot(b.length, b.width) + 0.5 * std::hypot(fp.length, fp.width);
          double& mc = a.kind == Actor::Kind::kParked ? min_parked : min_traffic;
          if (centre - reach > mc) continue;
          const double d = distance(fp, b);
          mc = std::min(mc, d);
          if (d <= 0.0) {
            collisions.push_back({{"time", tk}, {"other", a.id}, {"kind", kind_name(a.kind)}});
            outcome = "collision";
            reason = "ego collided with " + a.id + " at t = " + std::to_string(tk) + " s";
            break;
          }
        }
        if (outcome.empty()) {
          for (const Point2& c : fp.corners()) {
            if (!road.on_road(c, 0.1)) {
              outcome = "off_road";
              std::ostringstream os;
              os << "a corner of the ego left the road at (" << c.x << ", " << c.y
                 << "), t = " << tk << " s";
              reason = os.str();
              break;
            }
          }
        }
      }
      if (!outcome.empty()) break;

      // Back into the simulation; step it.
      const auto tw = Clock::now();
      const planner::Projection pr = path.project_near({ego.state().x, ego.state().y}, s_ego);
      s_ego = std::clamp(pr.s, 0.0, path.length());
      world.set_ego(placement(ego.state()));
      world.step();
      t = world.time();
      actors = world.actors();
      t_world += ms_since(tw);
      rec.actor_rows(t, actors);
      rec.check();

      if (s_goal >= 0 && s_ego >= s_goal - sc.loop.goal_tolerance) {
        outcome = "success";
        reason = "reached the goal at t = " + std::to_string(t) + " s";
      } else if (t >= sc.duration - 1e-9) {
        outcome = "timeout";
        reason = "the goal was not reached within " + std::to_string(sc.duration) + " s";
      } else {
        // Waiting at a red light, behind a vehicle or for oncoming traffic to pass is not being
        // stuck, while the car stands at that limit (within 1 m of it).
        const bool at_limit = cb.max_travel >= 0.0 && ego.state().v < 0.1 &&
                              cb.max_travel - (veh.wheelbase + veh.front_overhang()) < 1.0;
        const bool waiting =
            cb.stop_reason.rfind("red", 0) == 0 || cb.stop_reason.rfind("yellow", 0) == 0 ||
            cb.stop_reason.rfind("behind", 0) == 0 ||
            (at_limit && cb.stop_reason.find("by oncoming traffic") != std::string::npos);
        if (s_ego > best_s + 0.5 || waiting) {
          best_s = std::max(best_s, s_ego);
          best_s_time = t;
        } else if (t - best_s_time >= sc.loop.stuck_time) {
          outcome = "stuck";
          std::ostringstream os;
          os << "no progress for " << sc.loop.stuck_time << " s, " << std::max(0.0, s_goal - s_ego)
             << " m before the goal";
          if (!cb.stop_reason.empty()) os << " (" << cb.stop_reason << ")";
          reason = os.str();
        }
      }
      if (outcome.empty() && stop_signal() != 0) {
        outcome = "error";
        reason = "interrupted";
      }
    }
  } catch (const OutputError&) {
    world.close();
    throw;
  } catch (const InputError&) {
    world.close();
    throw;
  } catch (const std::exception& e) {
    outcome = "error";
    // A signal also ends a separate sumo process (--traci), whose loss is then the error.
    reason = stop_signal() != 0 ? "interrupted" : e.what();
  }
  world.close();
  if (problem_log) problem_log->flush();
  rec.close();

  const double wall_s = ms_since(wall0) / 1000.0;
  const double sim_time = t;
  nlohmann::json sj;
  sj["scenario"] = sc.name;
  sj["outcome"] = outcome;
  sj["reason"] = reason;
  sj["expected"] = sc.expect;
  sj["sim_time_s"] = sim_time;
  sj["cycles"] = rec.cycle_rows;  // = the rows of cycles.csv, whichever way the run ended
  if (stop_signal() != 0) sj["signal"] = stop_signal() == SIGINT ? "SIGINT" : "SIGTERM";
  sj["planner_failed_cycles"] = failed;
  // Cycles that the wall clock cut off: with any, the run depends on the machine's speed. The
  // car drives the best feasible iterate of a cut-off cycle if there is one, else the previous
  // plan.
  sj["time_cutoff_cycles"] = cutoff_feasible + cutoff_none;
  sj["time_cutoff_with_feasible_iterate"] = cutoff_feasible;
  sj["time_cutoff_without_feasible_iterate"] = cutoff_none;
  sj["reproducible"] = cutoff_feasible + cutoff_none == 0;
  // Cycles whose warm plan stalled and were solved cold too (both solves counted above).
  sj["retried_cycles"] = retried_cycles;
  auto pct = [](const std::vector<double>& v, double p) {
    const double x = percentile(v, p);
    return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
  };
  sj["latency_ms"] = {
      {"p50", pct(latency, 50)},
      {"p90", pct(latency, 90)},
      {"p99", pct(latency, 99)},
      {"max", latency.empty() ? nlohmann::json(nullptr) : nlohmann::json(max_of(latency))}};
  sj["iterations"] = {
      {"p50", pct(iterations, 50)},
      {"p90", pct(iterations, 90)},
      {"max", iterations.empty() ? nlohmann::json(nullptr) : nlohmann::json(max_of(iterations))}};
  auto finite_or_null = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  sj["min_clearance_m"] = {{"parked", finite_or_null(min_parked)},
                           {"traffic", finite_or_null(min_traffic)}};
  sj["collisions"] = collisions;
  sj["comfort"] = {{"max_abs_a", max_abs_a},
                   {"max_abs_j", max_abs_j},
                   {"max_lat_acc", max_lat},
                   {"max_abs_dkappa", max_dk}};
  sj["ego"] = {{"length", veh.length},
               {"width", veh.width},
               {"wheelbase", veh.wheelbase},
               {"rear_axle_to_center", veh.rear_axle_to_center()}};
  sj["time_split_ms"] = {{"planner", t_plan},
                         {"corridor", t_corridor},
                         {"world", t_world},
                         {"wall_total", wall_s * 1000.0}};
  sj["realtime_factor"] = wall_s > 0 ? sim_time / wall_s : 0.0;
  write_json_file(opt.out_dir + "/summary.json", sj);
  res.outcome = outcome;
  res.reason = reason;
  res.summary = sj;
  return res;
}

}  // namespace sim
