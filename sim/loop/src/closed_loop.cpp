#include "sim/loop/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/problem_io.hpp"
#include "sim/loop/perceive.hpp"
#include "sim/loop/prediction.hpp"

namespace sim {
namespace {

using Clock = std::chrono::steady_clock;
using planner::PlanResult;
using planner::State;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The ego starts on its lane, rear axle at the start position, heading along the lane.
State start_state(const Scenario& sc, const RoadNetwork& net) {
  const Lane* l0 = net.lane(sc.ego.route[0], sc.ego.start_lane);
  double h0 = 0.0;
  const Point2 p0 = lane_point(*l0, sc.ego.start_pos, 0.0, &h0);
  return {p0.x, p0.y, h0, 0.0, sc.ego.start_speed, 0.0};
}

PlanFunction planner_call(planner::Planner* p) {
  return [p](const planner::PlanningProblem& prob, const planner::WarmStart* warm, double elapsed) {
    return p->plan(prob, warm, elapsed);
  };
}

}  // namespace

ClosedLoop::ClosedLoop(const Scenario& sc, const RoadNetwork& net, World& world,
                       const RunOptions& opt, LoopPlanners planners)
    : sc_(sc),
      net_(net),
      world_(world),
      opt_(opt),
      wall0_(Clock::now()),
      rec_(opt.out_dir, opt.write_plans),
      setup_(planner_setup(sc, opt.iteration_budget)),
      planner_(std::make_unique<planner::Planner>(setup_.options)),
      rescue_planner_(std::make_unique<planner::Planner>(setup_.rescue_options)),
      other_guess_planner_(std::make_unique<planner::Planner>(setup_.other_guess_options)),
      replanner_(
          planners.cycle ? planners.cycle : planner_call(planner_.get()),
          planners.rescue ? planners.rescue : planner_call(rescue_planner_.get()),
          RescuePolicy(StallCheck{}, sc.ego.vehicle.wheelbase + sc.ego.vehicle.front_overhang(),
                       setup_.limits.centri_acc_max),
          planners.other_guess ? planners.other_guess : planner_call(other_guess_planner_.get())),
      fallback_(setup_.dt),
      veh_(sc.ego.vehicle),
      front_m_(veh_.wheelbase + veh_.front_overhang()),
      road_(net),
      ego_(start_state(sc, net)),
      path_(RoutePath::build(net, sc.ego.route, sc.ego.start_lane, sc.file)),
      reach_(path_, road_),
      drivable_(drivable_reference()),
      junctions_(junction_spans(path_)),
      actor_paths_(net),
      s_goal_(path_.s_of(sc.ego.goal_edge, sc.ego.goal_pos)),
      s_ego_(path_.s_of(sc.ego.route[0], sc.ego.start_pos)),
      progress_(s_ego_, sc.loop.stuck_time),
      substeps_(std::max(1, static_cast<int>(std::lround(sc.loop.plan_period / sc.loop.ego_step)))),
      h_(sc.loop.plan_period / substeps_) {
  std::error_code ec;
  std::filesystem::copy_file(sc.file, opt.out_dir + "/scenario.yaml",
                             std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw OutputError(opt.out_dir + "/scenario.yaml", "cannot copy: " + ec.message());
  run_ = run_json(sc, opt, setup_);
  write_road_csv(opt.out_dir + "/road.csv", net, path_);
  if (opt.record_problems) {
    problem_log_ = std::make_unique<ProblemLogWriter>(
        opt.out_dir + "/problems.bin",
        nlohmann::json{{"scenario", sc.name}, {"options", options_to_json(setup_.options)}});
  }
}

ClosedLoop::~ClosedLoop() = default;

// SUMO maps internal lanes itself; on one, hint the route's edge before the junction.
EgoPlacement ClosedLoop::placement() const {
  const int piece = path_.piece_at(s_ego_);
  const PathPiece& p = path_.pieces()[piece];
  EgoPlacement e{ego_.state(), p.lane->edge, p.lane->index};
  if (!p.lane->internal) return e;
  for (int k = piece; k >= 0; --k) {
    if (!path_.pieces()[k].lane->internal) {
      e.edge = path_.pieces()[k].lane->edge;
      e.lane = path_.pieces()[k].lane->index;
      break;
    }
  }
  return e;
}

void ClosedLoop::start() {
  const auto tw = Clock::now();
  world_.start(sc_, net_, placement());
  stats_.world_ms += ms_since(tw);
  run_["sumo_version"] = world_.version();
  write_json_file(opt_.out_dir + "/run.json", run_);
  t_ = world_.time();
  rec_.state(t_, ego_.state());
  actors_ = perceive(world_);
  actor_paths_.attach(actors_);
  check_start_clear(actors_, footprint(ego_.state(), veh_), t_,
                    sc_.route_file.empty() ? sc_.file : sc_.route_file);
  rec_.actor_rows(t_, actors_);
  progress_.start(t_);
}

bool ClosedLoop::step() {
  change_lane_if_due();
  double corridor_ms = 0.0;
  const CorridorBuild cb = build_corridor_now(&corridor_ms);
  const planner::PlanningProblem prob = problem_for(cb);
  const PlannedCycle pc = plan(prob, cb);
  record(prob, pc, cb, corridor_ms);
  verdict_ = check_planner_failures(fallback_.failed_in_row(), sc_.loop.max_failed_cycles,
                                    planner::to_string(pc.result.status), pc.result.message);
  if (verdict_) return true;
  execute();
  if (verdict_) return true;
  advance_world();
  judge(cb);
  ++cycle_;
  return verdict_.has_value();
}

// A scheduled lane change switches the reference line (a cold start of the planner).
void ClosedLoop::change_lane_if_due() {
  const LaneChange& lc = sc_.ego.lane_change;
  if (lc.time < 0 || lane_epoch_ != 0 || t_ < lc.time) return;
  const int ri = std::max(0, path_.pieces()[path_.piece_at(s_ego_)].route_index);
  path_ = RoutePath::build(net_, sc_.ego.route, sc_.ego.start_lane, sc_.file, ri, lc.lane);
  reach_ = RoadReach(path_, road_);
  drivable_ = drivable_reference();
  junctions_ = junction_spans(path_);
  lane_epoch_ = 1;
}

CorridorBuild ClosedLoop::build_corridor_now(double* ms) {
  const auto tc = Clock::now();
  CorridorRequest req;
  req.net = &net_;
  req.path = &path_;
  req.ego = ego_.state();
  req.vehicle = veh_;
  req.s_hint = s_ego_;
  req.mode = sc_.corridor;
  req.target_speed = sc_.ego.target_speed;
  req.horizon = setup_.horizon;
  req.dt = setup_.dt;
  req.obstacle_margin = sc_.loop.obstacle_margin;
  req.oncoming_terminal = sc_.loop.oncoming_terminal;
  req.squeeze_margin = sc_.loop.squeeze_margin;
  req.squeeze_speed = sc_.loop.squeeze_speed;
  req.squeeze_slack = sc_.loop.squeeze_slack;
  req.squeezed = &squeezed_;
  req.min_width = 2.0 * planner::collision_circles(veh_, setup_.options.num_circles).radius + 0.2;
  req.min_turn_radius = 1.0 / setup_.limits.kappa_max(veh_);
  req.stop_distance = planner::min_stopping_distance(req.ego.v, req.ego.a, setup_.limits);
  req.cut_before = &cut_;
  req.actors = actors_;
  req.road_reach = &reach_;
  req.junctions = &junctions_;
  req.holds = &holds_;
  // Patience before a row of parked cars: after 15 s standing for oncoming traffic the planner
  // judges the pass itself (real_berlin_oncoming_end_of_row: a flow every 14 s).
  constexpr double kPassPatience = 15.0;  // [s]
  req.pass_patience_over = oncoming_wait_since_ >= 0.0 && t_ - oncoming_wait_since_ > kPassPatience;
  const SignalAhead sig = world_.signal_ahead();
  if (sig.present) {
    req.signal_distance = sig.distance;
    req.signal_state = sig.state;
    req.signal_id = sig.id;
  }
  CorridorBuild cb = build_corridor(req);
  for (const TrafficHold& h : cb.holds) {
    const bool held = std::any_of(holds_.begin(), holds_.end(),
                                  [&](const TrafficHold& x) { return x.id == h.id; });
    if (!held) ++stats_.traffic_holds;
  }
  holds_ = cb.holds;
  cut_ = cb.cut;
  stats_.squeezed_parked += static_cast<int>(cb.squeezed.size() - squeezed_.size());
  squeezed_ = cb.squeezed;
  // The clock runs from the first cycle standing at such a limit until the car drives off.
  if (ego_.state().v > 1.0) {
    oncoming_wait_since_ = -1.0;
  } else if (oncoming_wait_since_ < 0.0 && cb.stop.reason == StopReason::kBlockedByOncoming &&
             ego_.state().v < 0.1) {
    oncoming_wait_since_ = t_;
  }
  *ms = ms_since(tc);
  stats_.corridor_ms += *ms;
  s_ego_ = cb.ego_s;
  return cb;
}

planner::PlanningProblem ClosedLoop::problem_for(const CorridorBuild& cb) const {
  planner::PlanningProblem prob;
  prob.start = ego_.state();
  prob.vehicle = veh_;
  prob.limits = setup_.limits;
  prob.weights = setup_.weights;
  prob.reference = cb.reference;
  prob.left = cb.left;
  prob.right = cb.right;
  prob.reference_id = path_.id() + "#" + std::to_string(lane_epoch_);
  prob.target_speed = cb.target_speed;
  prob.horizon = setup_.horizon;
  prob.dt = setup_.dt;
  prob.max_travel = cb.max_travel;
  prob.moving_obstacles = cb.moving;
  use_drivable_reference(cb, prob);
  return prob;
}

// Bends sharper than 70 % of the car's tightest curvature (radius 7 m for the default car) are
// eased, within the corridor's lanes and junction outlines (clipped to the road) less half the
// car's width and the obstacle margin.
DrivableReference ClosedLoop::drivable_reference() const {
  DrivableReferenceOptions o;
  o.ease.kappa_max = 0.7 * setup_.limits.kappa_max(veh_);
  o.clearance = 0.5 * veh_.width + sc_.loop.obstacle_margin;
  CorridorRequest req;
  req.net = &net_;
  req.path = &path_;
  req.mode = sc_.corridor;
  req.road_reach = &reach_;
  return DrivableReference(path_, road_extents(req, o.step), o);
}

// Only where the window has a bent sample: elsewhere the problem is the corridor builder's. A
// window with a gap the builder lined up with keeps the builder's reference (the lined-up centre
// line): the plan must line up with the gap, also where it lies at a bend (hersfeld_narrow-9,
// README issue 8 thirteenth round). The travel limit, measured along the centre line, is carried
// over to the bent line's arc length.
void ClosedLoop::use_drivable_reference(const CorridorBuild& cb,
                                        planner::PlanningProblem& prob) const {
  if (cb.line_up || !drivable_.moved_within(cb.window_s0, cb.window_s1)) return;
  const bool extended = cb.window_s1 >= path_.length() - 1e-6;
  prob.reference = drivable_.slice(cb.window_s0, cb.window_s1);
  if (extended && !cb.reference.empty()) prob.reference.push_back(cb.reference.back());
  if (cb.max_travel >= 0.0) {
    const double limit_s = cb.ego_s + cb.max_travel;
    prob.max_travel = std::max(0.0, drivable_.arc_at(limit_s) - drivable_.arc_at(cb.ego_s));
    // Past the route's end the extension is straight on both lines.
    if (limit_s > path_.length()) prob.max_travel += limit_s - std::max(cb.ego_s, path_.length());
  }
}

PlannedCycle ClosedLoop::plan(const planner::PlanningProblem& prob, const CorridorBuild& cb) {
  const auto tp = Clock::now();
  planner::PlanningProblem tight = prob;
  tight.moving_obstacles = cb.moving_tight;
  const bool in_lane = footprint_in_lane(path_, s_ego_, footprint(ego_.state(), veh_));
  PlannedCycle pc =
      replanner_.plan(prob, !cb.lead_id.empty(), t_, s_ego_, in_lane ? &tight : nullptr);
  stats_.plan_ms += ms_since(tp);
  const PlanResult& r = pc.result;
  const bool ok = planner::has_trajectory(r.status);
  if (r.cut_off_by_time) ++(ok ? stats_.cutoff_feasible : stats_.cutoff_none);
  stats_.retried_cycles = replanner_.retried_cycles();
  if (problem_log_) {
    problem_log_->write(cycle_, t_, pc.elapsed_s, pc.kept != KeptPlan::kNotRetried, prob,
                        replanner_.warm_start());
  }
  stats_.latency_ms.push_back(r.timing.total_ms);
  stats_.iterations.push_back(r.iterations);
  if (ok) {
    fallback_.adopt(r.controls, t_);
    replanner_.accepted(r, t_);
  } else {
    ++stats_.failed_cycles;
    fallback_.plan_failed();
    replanner_.failed(t_);
  }
  return pc;
}

void ClosedLoop::record(const planner::PlanningProblem& prob, const PlannedCycle& pc,
                        const CorridorBuild& cb, double corridor_ms) {
  const PlanResult& r = pc.result;
  const bool ok = planner::has_trajectory(r.status);
  const std::string name = cycle_name(cycle_);
  if (!ok && problem_files_ < opt_.max_failed_problem_files) {
    make_dirs(opt_.out_dir + "/failed");
    write_json_file(opt_.out_dir + "/failed/" + name + ".json",
                    problem_to_json(name, prob, setup_.options.num_circles));
    ++problem_files_;
  }
  if (std::find(opt_.dump_cycles.begin(), opt_.dump_cycles.end(), cycle_) !=
      opt_.dump_cycles.end()) {
    make_dirs(opt_.out_dir + "/problems");
    write_json_file(opt_.out_dir + "/problems/" + name + ".json",
                    problem_to_json(name, prob, setup_.options.num_circles));
  }
  rec_.cycle({cycle_, t_, &r, !ok, corridor_ms, &cb, pc.retry_iterations, to_string(pc.kept)});
  rec_.corridor_rows(cycle_, cb);
  rec_.used_corridor_rows(cycle_, r);
  if (ok) {
    rec_.plan_rows(cycle_, "plan", r.states, r.controls, setup_.dt);
    rec_.plan_rows(cycle_, "guess", r.guess_states, r.guess_controls, setup_.dt);
  }
  rec_.check();
}

// The plan on the ego at the fine step, with the collision and road checks after every step.
void ClosedLoop::execute() {
  for (int k = 1; k <= substeps_ && !verdict_; ++k) {
    const planner::Control u = fallback_.control(ego_.state(), t_ + (k - 1) * h_, h_);
    const State before = ego_.state();
    ego_.step(u, h_);
    const State& s = ego_.state();
    const double tk = t_ + k * h_;
    rec_.state(tk, s);
    stats_.comfort(before, s, u);
    const OrientedBox fp = footprint(s, veh_);
    if (const auto c = check_collision(fp, actors_, k * h_, tk, &stats_.clearance)) {
      stats_.collisions.push_back(
          {{"time", c->time}, {"other", c->other}, {"kind", to_string(c->kind)}});
      verdict_ = collision_verdict(*c);
    } else {
      verdict_ = check_road_departure(fp, road_, tk);
    }
  }
}

// The ego back into the simulation; step it; read the other vehicles.
void ClosedLoop::advance_world() {
  const auto tw = Clock::now();
  const planner::Projection pr = path_.project_near({ego_.state().x, ego_.state().y}, s_ego_);
  s_ego_ = std::clamp(pr.s, 0.0, path_.length());
  // SUMO 1.15's own assertions abort the process inside these calls (hersfeld_passable-75):
  // what the run wrote so far is on disk first.
  rec_.flush();
  if (problem_log_) problem_log_->flush();
  world_.set_ego(placement());
  world_.hold_traffic(holds_);
  world_.step();
  stats_.traffic_yields = world_.traffic_yields();
  t_ = world_.time();
  actors_ = perceive(world_);
  actor_paths_.attach(actors_);
  stats_.world_ms += ms_since(tw);
  rec_.actor_rows(t_, actors_);
  rec_.check();
}

// Whether, at a limit for oncoming traffic, a predicted vehicle stands or drives between the
// ego's front bumper and that limit (its box along the path there), for is_waiting.
bool ClosedLoop::oncoming_in_reach(const CorridorBuild& cb) const {
  if (cb.max_travel < 0.0 || cb.stop.reason != StopReason::kBlockedByOncoming) return false;
  const double front = s_ego_ + front_m_, limit = s_ego_ + cb.max_travel;
  for (const planner::MovingObstacle& m : cb.moving) {
    if (m.boxes.empty()) continue;
    const planner::PredictedBox& b = m.boxes.front();
    const double s = path_.project_near({b.x, b.y}, s_ego_).s;
    if (s + 0.5 * b.length > front && s - 0.5 * b.length < limit) return true;
  }
  return false;
}

void ClosedLoop::judge(const CorridorBuild& cb) {
  verdict_ = check_goal(s_ego_, s_goal_, sc_.loop.goal_tolerance, t_);
  if (!verdict_) verdict_ = check_time_limit(t_, sc_.duration);
  if (verdict_) return;
  const bool waiting =
      is_waiting(cb.stop.reason, cb.max_travel, front_m_, ego_.state().v, oncoming_in_reach(cb));
  StuckScene scene;
  scene.stop_sentence = sentence(cb.stop);
  scene.max_travel_m = cb.max_travel;
  scene.front_m = front_m_;
  scene.rear_m = veh_.rear_overhang;
  scene.s_ego = s_ego_;
  scene.kappa = ego_.state().kappa;
  scene.kappa_max = setup_.limits.kappa_max(veh_);
  verdict_ = progress_.update(t_, s_ego_, waiting, s_goal_, stuck_cause(scene, path_.turns()));
  if (!verdict_ && stop_signal() != 0) verdict_ = Verdict{Outcome::kError, "interrupted"};
}

RunResult ClosedLoop::finish() {
  world_.close();
  if (problem_log_) problem_log_->flush();
  rec_.close();
  const double wall_s = ms_since(wall0_) / 1000.0;
  const Verdict v = verdict_.value_or(Verdict{Outcome::kError, "the run did not end"});
  RunResult res;
  res.summary = summary_json(sc_, v, t_, rec_.cycle_rows(), stats_, stop_signal(), wall_s);
  write_json_file(opt_.out_dir + "/summary.json", res.summary);
  res.outcome = v.outcome;
  res.reason = v.reason;
  return res;
}

}  // namespace sim
