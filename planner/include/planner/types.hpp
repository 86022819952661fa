#pragma once
/// @file types.hpp
/// Plain value types of the planner's interface: states, controls, vehicle, limits, weights,
/// options, the problem and the result. SI units throughout; angles in radians.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace planner {

/// pi, the one definition of the code base.
inline constexpr double kPi = 3.14159265358979323846;

/// The planning horizon T [s] and step [s] unless a problem or scenario says otherwise.
inline constexpr double kDefaultHorizon = 6.0;
inline constexpr double kDefaultDt = 0.1;

/// A point in the map frame [m].
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};
using Polyline2 = std::vector<Point2>;

/// Vehicle state at the rear-axle centre, map frame.
struct State {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< heading [rad], counter-clockwise from +x
  double kappa = 0.0;  ///< curvature [1/m], positive turning left
  double v = 0.0;      ///< speed [m/s]
  double a = 0.0;      ///< longitudinal acceleration [m/s^2]
};

/// Constant controls of one step.
struct Control {
  double j = 0.0;       ///< jerk [m/s^3]
  double dkappa = 0.0;  ///< curvature rate [1/(m s)]
};

/// Vehicle geometry. The reference point is the rear-axle centre.
struct VehicleParams {
  double length = 4.9;         ///< [m]
  double width = 1.9;          ///< [m]
  double wheelbase = 3.0;      ///< [m]
  double rear_overhang = 0.9;  ///< rear bumper to rear axle [m]; front overhang is the rest

  double front_overhang() const { return length - wheelbase - rear_overhang; }
  /// Distance from the rear axle forward to the centre of the footprint [m].
  double rear_axle_to_center() const { return 0.5 * length - rear_overhang; }
};

/// The rear overhang of a vehicle given by its length and wheelbase alone (scenario, family and
/// problem files that leave rear_overhang out): the default car's share of the two overhangs
/// (0.9 m of 1.9 m, a measured car), so that the default car's length and wheelbase give exactly
/// its rear_overhang. The default car above is the one source of these numbers.
inline double default_rear_overhang(double length, double wheelbase) {
  const VehicleParams car;
  return car.rear_overhang * ((length - wheelbase) / (car.length - car.wheelbase));
}

/// Kinematic bounds.
struct Limits {
  double steer_max = 0.55;  ///< max steering angle [rad]; kappa_max = tan(steer_max)/wheelbase
  double steer_rate_max =
      0.6;              ///< max steering rate [rad/s]; dkappa_max = steer_rate_max/wheelbase
  double a_min = -4.0;  ///< [m/s^2]
  double a_max = 2.5;   ///< [m/s^2]
  double j_min = -4.0;  ///< [m/s^3]
  double j_max = 4.0;   ///< [m/s^3]
  double centri_acc_max = 3.0;   ///< |v^2 kappa| [m/s^2]
  double centri_jerk_max = 5.0;  ///< |2 v a kappa + v^2 dkappa| [m/s^3]
  double theta_diff_max = 1.2;   ///< |theta - heading of the reference at the projection| [rad]

  double kappa_max(const VehicleParams& veh) const { return std::tan(steer_max) / veh.wheelbase; }
  /// A conservative bound: d(kappa)/dt = steer_rate / (L cos^2(steer)) >= steer_rate / L.
  double dkappa_max(const VehicleParams& veh) const { return steer_rate_max / veh.wheelbase; }
};

/// Objective weights and Huber widths.
struct Weights {
  double centri_acc = 0.3;   ///< on (v^2 kappa)^2
  double centri_jerk = 0.3;  ///< on (2 v a kappa + v^2 dkappa)^2
  double dkappa = 50.0;      ///< on dkappa^2
  double jerk = 0.5;         ///< on j^2
  double lat = 1.0;          ///< on Huber(distance to the reference line)
  double speed = 1.0;        ///< on Huber(v - target speed)
  double huber_lat = 0.5;    ///< Huber width of the lateral term [m]
  double huber_speed = 1.0;  ///< Huber width of the speed term [m/s]
  double terminal = 0.0;     ///< terminal heading/curvature alignment (not in the paper; 0 = off)
};

/// Spatial projection onto polylines.
enum class ProjectionMethod { kIndex, kLinear };

/// Solver options.
struct SolverOptions {
  int quadrature_order = 2;  ///< Gauss-Legendre nodes per step (2: < 1 mm over 8 s, see README)
  /// Linear solver: "ldl" (ours, see sparse_ldl.hpp), "mumps" (Debian's Ipopt default), or
  /// "ma27"/"ma57"/"ma97" with a user's HSL library (libhsl.so, loaded by Ipopt at run time).
  std::string linear_solver = "ldl";
  bool exact_hessian = true;  ///< false: Ipopt's limited-memory quasi-Newton
  ProjectionMethod projection = ProjectionMethod::kIndex;
  bool smooth_corridor = true;        ///< round the corridor's sharp corners
  bool resample_corridor = true;      ///< densify polylines to resample_step
  double resample_step = 0.1;         ///< [m]
  double smoothing_max_cut = 0.3;     ///< fillets cut corridor corners at most this [m]
  double smoothing_max_bulge = 0.01;  ///< gentle reflex fillets bulge at most this [m]
  /// Corners turning towards the corridor are rounded to at least this radius [m]; < 0: the
  /// collision circles' radius + 0.5 m (see corridor_min_radius).
  double smoothing_min_radius = -1.0;
  /// Collision circles of the body (see collision_circles): 2 is the paper's pair at the axles;
  /// 3 or 4 cover the footprint with smaller circles (narrower gaps passable, more NLP rows).
  int num_circles = 2;
  bool smooth_huber = true;  ///< pseudo-Huber instead of the exact Huber loss
  /// Wall-clock cutoff of one plan() call [ms]; absent: none (the iteration limit alone ends a
  /// solve, so that a run is reproducible on any machine).
  std::optional<double> time_budget_ms = 50.0;
  int max_iterations = 300;
  /// Ipopt tol (its scaled overall error). 1e-4: on the closed-loop replay the plans differ
  /// from those at 1e-5 by at most a few mm, and a warm cycle needs fewer iterations (README
  /// "Warm starts"); constr_viol_tol keeps the returned trajectory's feasibility.
  double tol = 1e-4;
  double constr_viol_tol = 1e-5;  ///< feasibility of the returned trajectory
  bool warm_start = true;         ///< use WarmStart data when offered
  bool reuse_solver = true;       ///< ReOptimizeTNLP on a kept application
  /// A re-solve keeps Ipopt's vector spaces and NLP scaling (its warm_start_same_structure)
  /// while the NLP's bound pattern is the one they were built for and Ipopt's gradient-based
  /// scaling is the identity both for them and at the new start: the same iterates without
  /// Ipopt's rebuilding and its scaling evaluations. false: every solve rebuilds them.
  bool reuse_structure = true;
  /// Ipopt's nlp_scaling_method: "none" (the problem as stated; with reuse_structure every
  /// re-solve keeps Ipopt's structure; the default since the nlp_scaling campaign, README
  /// "Per-solve overhead") or "gradient-based" (Ipopt's default: rows and objective whose
  /// gradient at the start exceeds 100 are scaled down, decided anew for every solve).
  std::string nlp_scaling = "none";
  /// Ipopt's task timers read the monotonic clock instead of making two getrusage() calls each
  /// (process-wide while a solve runs; Ipopt's max_cpu_time then counts wall time).
  bool fast_ipopt_clock = true;
  std::string mu_strategy = "monotone";  ///< Ipopt mu_strategy
  double warm_mu_init = 1e-6;            ///< barrier parameter of a warm start
  double cold_bound_push = 1e-4;         ///< cold start: Ipopt bound_push/bound_frac
  double warm_bound_push = 1e-9;         ///< warm start: Ipopt warm_start_bound_push/frac
  double warm_slack_push = 1e-2;         ///< ... warm_start_slack_bound_push/frac
  double warm_mult_push = 1e-9;          ///< ... warm_start_mult_bound_push
  /// Warm start: the shifted plan and its multipliers keep the previous plan's last
  /// warm_tail_steps steps at the same time to go and are extended before them (see
  /// shift_trajectory, shift_multipliers); 0: extended at the end. 3: the end's multipliers
  /// (inequality rows active at the horizon's end) stay at the end, where the new optimum has
  /// them; closed-loop replay 45.5 -> 76.4 % of warm cycles in <= 3 iterations (README).
  int warm_tail_steps = 3;
  int mumps_mem_percent = 10;
  /// Initial guess: the paper's P-controller tracks the reference line; with this set it tracks
  /// the reference clamped into the corridor (moving over before an obstacle).
  bool guess_follows_corridor = false;
  double p_gain_speed = 0.6;    ///< initial guess: a = k (v_target - v) [1/s]
  double p_preview_min = 6.0;   ///< initial guess lateral preview [m]
  double p_preview_time = 1.2;  ///< preview = max(min, v * time) [s]
  double recovery_rate = 0.5;   ///< start outside corridor: relax at [m/s]
  int print_level = 0;          ///< Ipopt print_level
  /// Record each Ipopt iteration's termination measures in PlanResult::trace (diagnosis).
  bool trace_iterations = false;
  /// Further Ipopt options by name, applied last (integers, numbers or strings by their text).
  std::vector<std::pair<std::string, std::string>> ipopt_options;
};

/// An oriented box at one time: its centre [m], heading [rad] and extents [m].
struct PredictedBox {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double length = 0.0;  ///< along the heading
  double width = 0.0;
};

/// Another road user whose motion over the horizon is predicted (the paper's outlook: moving
/// obstacles as time-indexed constraints). `boxes[i]` is its footprint, margins included, at the
/// time of state i (t = i dt, i = 0..n-1). Every collision circle of every state i >= 1 keeps at
/// least its radius from the box of that time.
struct MovingObstacle {
  std::string id;
  std::vector<PredictedBox> boxes;
};

struct SmoothingOptions {
  double min_angle = 0.002;   ///< corners turning less [rad] stay as they are
  double max_cut = 0.3;       ///< a fillet cuts at most this far into the corridor [m]
  double max_bulge = 0.01;    ///< ... and a gentle reflex corner's fillet bulges at most this [m]
  double gentle_angle = 0.5;  ///< reflex corners turning more [rad] (obstacle corners) stay sharp
  double step = 0.1;          ///< arcs are sampled at this spacing [m]
  /// Corners turning towards the corridor are rounded to at least this radius [m] (as the edges
  /// allow). Larger than the collision circles, it keeps their clearance smooth in the corner (a
  /// smaller fillet leaves the distance's kink along the corner's bisector where a circle touches
  /// both edges); the area lost is small (a 90-degree corner: the circle's closest approach moves
  /// (radius - circle radius)(sqrt 2 - 1) along the bisector).
  double min_radius = 0.0;
  double fill_depth = 1.0;  ///< dents between protruding corners are bridged up to this deep [m]
  double fill_span = 10.0;  ///< ... and this long along the boundary [m] (0: no bridging)
};

/// Corridor preprocessing (see corridor.hpp): rounding, resampling, indexing.
struct CorridorOptions {
  bool smooth = true;
  bool resample = true;
  double step = 0.1;
  SmoothingOptions smoothing;
  bool build_index = true;
};

/// The trajectory planning problem (the paper's "Trajectory Planning Problem Input").
struct PlanningProblem {
  State start;  ///< s0, fixed
  VehicleParams vehicle;
  Limits limits;
  Weights weights;
  Polyline2 reference;               ///< directed reference line
  Polyline2 left;                    ///< left corridor boundary, same direction
  Polyline2 right;                   ///< right corridor boundary, same direction
  std::string reference_id;          ///< identity of the reference line for warm starts
  double target_speed = 10.0;        ///< [m/s]
  double horizon = kDefaultHorizon;  ///< T [s]
  double dt = kDefaultDt;            ///< step [s]
  /// Optional limit on travel: the front circle's arc length along the reference line, measured
  /// from the projection of the start, must stay <= this [m]. Negative or NaN: no limit.
  double max_travel = -1.0;
  /// Predicted road users, each checked against the collision circles state by state.
  std::vector<MovingObstacle> moving_obstacles;
};

/// Offsets along the heading from the rear axle [m] and radius [m] of the collision circles.
struct CollisionCircles {
  std::vector<double> offsets;
  double radius = 0.0;
};

/// The collision circles of `count` (2..8; otherwise std::invalid_argument) circles of equal
/// radius along the body's axis.
/// - 2: the paper's circles at the rear- and front-axle midpoints. The radius covers the
///   footprint's corners from the nearer axle; against a straight or outward-bending boundary this
///   keeps the whole rectangle inside (the distance to a line is affine along the body), but parts
///   of the body between the axles are outside both circles (with the default car, 0.24 m of its
///   axis and more of its sides).
/// - k >= 3: the k circles cover the whole length x width rectangle: each covers a sub-rectangle
///   of length / k x width about its centre, so the centres sit at (i + 1/2) length / k from the
///   rear bumper (offsets from the rear axle: minus rear_overhang) and the radius is
///   hypot(length / (2k), width / 2), the smallest with which they cover it.
CollisionCircles collision_circles(const VehicleParams& veh, int count);

/// The circles of the default options (collision_circles with SolverOptions{}.num_circles).
CollisionCircles default_circles(const VehicleParams& veh);

/// The radius to which corridor corners turning towards the corridor are rounded at least:
/// `smoothing_min_radius`, or if that is < 0 the radius of the options' circles plus 0.5 m. A
/// fillet larger than the circles keeps their clearance smooth in the corner: with a smaller one,
/// the distance to the boundary has a kink along the corner's bisector exactly where a circle
/// touches both edges, and Ipopt cycles between the two edges' normals (measured: 300 iterations
/// without converging when the horizon ends behind a parked car, 13 with the larger fillet).
double corridor_min_radius(const SolverOptions& o, const VehicleParams& veh);

enum class PlanStatus {
  kOptimal,         ///< converged to tol
  kAcceptable,      ///< converged to Ipopt's acceptable level
  kFeasibleCutoff,  ///< stopped by the time budget or iteration limit; best feasible iterate
  kTimeout,         ///< stopped by the time budget or iteration limit without a feasible iterate
  kInfeasible,      ///< no trajectory satisfies the constraints (solver or pre-check)
  kInvalidInput,    ///< the problem is malformed; message names the field
  kSolverError,     ///< Ipopt failed for another reason
};
const char* to_string(PlanStatus s);
/// True for the statuses whose trajectory may be executed.
bool has_trajectory(PlanStatus s);

/// Data to warm-start the next cycle (primal and dual values of a solved problem).
struct WarmStart {
  bool valid = false;
  std::string reference_id;
  int n = 0;
  double dt = 0.0;
  std::vector<State> states;      ///< n states, states[0] = start
  std::vector<Control> controls;  ///< n-1 controls
  std::vector<double> z_lower;    ///< bound multipliers, NLP layout
  std::vector<double> z_upper;
  std::vector<double> lambda;  ///< constraint multipliers, NLP layout
  /// The moving obstacles' ids in the order of their rows (the last constraint family).
  std::vector<std::string> obstacle_ids;
};

/// Where the time of one plan() went [ms, wall clock].
struct PlanTiming {
  double total_ms = 0.0;       ///< the whole plan() call
  double prepare_ms = 0.0;     ///< validation, corridor smoothing, resampling, indexing
  double guess_ms = 0.0;       ///< initial guess or warm-start shift
  double solve_ms = 0.0;       ///< inside Ipopt's OptimizeTNLP / ReOptimizeTNLP
  double eval_ms = 0.0;        ///< inside our callbacks (function evaluations)
  double projection_ms = 0.0;  ///< projections, part of eval_ms
};

/// One Ipopt iteration's termination measures, as Ipopt tests them (in its scaled problem;
/// SolverOptions::trace_iterations). The solve ends when nlp_error <= tol (and the unscaled
/// measures are within their tolerances).
struct IterationTrace {
  int iter = 0;
  double mu = 0.0;
  double nlp_error = 0.0;      ///< max(dual_inf, constr_viol, compl_inf)
  double dual_inf = 0.0;       ///< max-norm dual infeasibility, divided by Ipopt's s_d
  double constr_viol = 0.0;    ///< max-norm primal infeasibility (slacks included)
  double compl_inf = 0.0;      ///< max-norm complementarity (to mu = 0), divided by s_c
  double dual_inf_x = 0.0;     ///< dual_inf's part in x (the rest: in the slacks)
  int dual_inf_at = -1;        ///< the x index (NLP layout) of dual_inf_x
  double compl_x = 0.0;        ///< compl_inf's part of the variable bounds (the rest: slacks)
  double barrier_error = 0.0;  ///< the barrier problem's error at mu
  double alpha_pr = 0.0;       ///< the step sizes that led here (0 at iteration 0)
  double alpha_du = 0.0;
  /// Iteration 0: how far Ipopt moved the offered start into the bounds, max |x - x0| [1]
  double x_push = 0.0;
};

/// Outcome of one plan() call.
struct PlanResult {
  PlanStatus status = PlanStatus::kSolverError;
  std::string message;
  std::vector<double> t;            ///< times of the states [s]
  std::vector<State> states;        ///< n states, states[0] = start (empty if none)
  std::vector<Control> controls;    ///< n-1 controls, controls[k] from state k to k+1
  std::vector<State> guess_states;  ///< initial guess (P-controller or shifted warm start)
  /// Without a trajectory to return (timeout, infeasible): Ipopt's last iterate, for diagnosis
  /// only (it violates constraints; the message names the worst).
  std::vector<State> last_iterate;
  std::vector<Control> guess_controls;
  int iterations = 0;
  bool warm_started = false;
  /// Ipopt kept its vector spaces and NLP scaling from the previous solve
  /// (SolverOptions::reuse_structure).
  bool solver_structure_kept = false;
  bool cut_off_by_time = false;  ///< the wall-clock budget ended the solve (not reproducible)
  bool start_outside_corridor = false;  ///< constraints were relaxed near the start
  double start_violation_m = 0.0;       ///< how far the start's circles were outside
  double objective = 0.0;
  double max_violation = 0.0;  ///< max constraint violation of the returned trajectory
  PlanTiming timing;
  WarmStart warm_start;               ///< valid when has_trajectory(status)
  std::vector<IterationTrace> trace;  ///< with SolverOptions::trace_iterations
  /// The polylines as the optimizer used them (after smoothing and resampling), empty if the
  /// corridor was not prepared (invalid input), and the options it was prepared with.
  Polyline2 used_reference, used_left, used_right;
  double used_left_margin = 0.0;  ///< added to the circles' clearance from used_left [m]
  double used_right_margin = 0.0;
  CorridorOptions corridor_options;
};

}  // namespace planner
