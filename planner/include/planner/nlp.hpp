#pragma once
/// @file nlp.hpp
/// The nonlinear program of the paper, assembled from small units. Each cost term and each
/// constraint family declares its sparsity once and fills values, gradients/Jacobians and
/// Hessians on every call; all of them are pure functions of the variable vector (the shared
/// projections are recomputed from x by Evaluation::update).
///
/// Variables: for each state i = 1..n-1 a block of 8: (x, y, theta, kappa, v, a, j, dkappa),
/// where (j, dkappa) are the constant controls of the step from state i-1 to state i.
/// State 0 is the fixed start.

#include <memory>
#include <string>
#include <vector>

#include "planner/box_distance.hpp"
#include "planner/kinematics.hpp"
#include "planner/polyline.hpp"
#include "planner/types.hpp"

namespace planner {

enum BlockVar { kX = 0, kY, kTheta, kKappa, kV, kA, kJ, kDkappa, kBlockSize };

/// Index of variable c of state i (1 <= i <= n-1), or -1 for the fixed start (i == 0).
inline int var_index(int i, int c) { return i == 0 ? -1 : kBlockSize * (i - 1) + c; }

/// Everything the NLP needs, fixed during one solve.
struct NlpData {
  int n = 0;  ///< number of states including the start
  double dt = kDefaultDt;
  State start;
  VehicleParams vehicle;
  CollisionCircles circles;
  Limits limits;
  Weights weights;
  double target_speed = 0.0;
  const Polyline* reference = nullptr;
  const Polyline* left = nullptr;
  const Polyline* right = nullptr;
  ProjectionMethod projection = ProjectionMethod::kIndex;
  /// Lower bound of each corridor row (state-major: state, circle, side), normally the radius.
  std::vector<double> corridor_lower;
  /// Arc length on the reference the front bumper must not pass; +inf for none.
  double travel_limit_s = 0.0;
  bool travel_limited = false;
  /// 1 / (2 b): the last state's travel row adds v^2 / (2 b), so that the end of the horizon can
  /// still stop before the limit at deceleration b (0: off).
  double travel_stop_coef = 0.0;
  int quadrature_order = 2;
  bool smooth_huber = true;
  /// Predicted road users (one box per state each); rows state-major: (state, obstacle, circle).
  std::vector<MovingObstacle> obstacles;
  /// Lower bound of each obstacle row, normally the radius (relaxed near an unavoidable start).
  std::vector<double> obstacle_lower;

  int num_vars() const { return kBlockSize * (n - 1); }
  int num_circles() const { return static_cast<int>(circles.offsets.size()); }
  int num_obstacles() const { return static_cast<int>(obstacles.size()); }
};

/// Per-x derived quantities shared by the terms (the projections, the headings' sines and
/// cosines). update() is the only place that projects; the terms read from here. The previous
/// x's nearest segments, and the segments near them, seed the next searches, which changes their
/// cost, not their results.
struct Evaluation {
  const NlpData* data = nullptr;
  const double* x = nullptr;
  std::vector<Projection> ref;          ///< rear axle of state i onto the reference (index i-1)
  std::vector<Projection> left, right;  ///< circle centres onto the boundaries, (i-1)*nc + c
  std::vector<double> cos_theta, sin_theta;  ///< of state i's heading (index i-1)
  /// What each projection's last search found near its point (ref, left, right's indices).
  std::vector<NearbySegments> ref_nearby, left_nearby, right_nearby;
  /// Circle centres from the moving obstacles' boxes of their state's time, ((i-1)*nk + k)*nc + c.
  std::vector<BoxDistance> obstacle;
  double projection_ms = 0.0;  ///< accumulated time spent projecting

  explicit Evaluation(const NlpData& d);
  /// Recomputes the projections (and obstacle distances) at x (which must outlive the use of this
  /// object).
  void update(const double* x_new);

  State state(int i) const;      ///< state i (the start for i == 0)
  Control control(int i) const;  ///< controls of the step ending at state i (i >= 1)
};

struct HessEntry {
  int row, col;  ///< row >= col
};
struct JacEntry {
  int row, col;  ///< row local to the constraint set
};

/// A term of the objective.
class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual const char* name() const = 0;
  /// Lower-triangle entries it may touch, in the order fill_hessian writes them.
  virtual void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const = 0;
  virtual double value(const Evaluation& e) const = 0;
  /// Adds its gradient into grad (num_vars long).
  virtual void add_gradient(const Evaluation& e, double* grad) const = 0;
  /// Writes scale * Hessian values in pattern order.
  virtual void fill_hessian(const Evaluation& e, double scale, double* values) const = 0;
};

/// A family of constraints lo <= g(x) <= hi.
class ConstraintSet {
 public:
  virtual ~ConstraintSet() = default;
  virtual const char* name() const = 0;
  virtual int rows(const NlpData& d) const = 0;
  virtual void bounds(const NlpData& d, double* lo, double* hi) const = 0;
  virtual void jacobian_pattern(const NlpData& d, std::vector<JacEntry>& out) const = 0;
  virtual void hessian_pattern(const NlpData& d, std::vector<HessEntry>& out) const = 0;
  virtual void values(const Evaluation& e, double* g) const = 0;
  /// Jacobian values in pattern order.
  virtual void fill_jacobian(const Evaluation& e, double* values) const = 0;
  /// sum_r lambda[r] * Hessian(g_r) in pattern order; lambda holds this set's rows.
  virtual void fill_hessian(const Evaluation& e, const double* lambda, double* values) const = 0;
};

/// Name of the vehicle dynamics' constraint family (the equality constraints).
inline constexpr const char* kDynamicsSet = "dynamics";
/// Name of the moving obstacles' constraint family.
inline constexpr const char* kMovingObstacleSet = "moving_obstacles";

/// The objective's terms in the paper's order.
std::vector<std::unique_ptr<CostTerm>> make_cost_terms();
/// The constraint families: dynamics, corridor, centripetal acceleration and jerk, heading
/// difference, travel limit, moving obstacles (last: its row count varies between cycles).
std::vector<std::unique_ptr<ConstraintSet>> make_constraint_sets();

/// Huber loss L(r) = r^2/2 for |r| <= delta, delta (|r| - delta/2) beyond, and its derivatives.
/// With smooth = true the pseudo-Huber delta^2 (sqrt(1 + (r/delta)^2) - 1): the same quadratic
/// core and linear tails, but a continuous second derivative (the exact loss's jumps at delta
/// make Newton steps cycle when the optimum sits near it).
double huber(double r, double delta, bool smooth);
double huber_d1(double r, double delta, bool smooth);
double huber_d2(double r, double delta, bool smooth);

/// Where a constraint family's rows sit in g, recorded when the NLP is built: rows
/// [offset, offset + rows). Readers locate a family by this table, never by its position.
struct ConstraintBlock {
  const ConstraintSet* set = nullptr;
  int offset = 0;
  int rows = 0;
};

/// The assembled NLP: global sparsity, bounds and evaluation into preallocated buffers.
class TrajectoryNlp {
 public:
  explicit TrajectoryNlp(NlpData data);
  TrajectoryNlp(const TrajectoryNlp&) = delete;
  TrajectoryNlp& operator=(const TrajectoryNlp&) = delete;

  const NlpData& data() const { return data_; }
  /// Replaces the problem data keeping the sparsity (same n and number of circles); cheaper than
  /// a new TrajectoryNlp. Throws std::invalid_argument if the structure would change.
  void reset_data(NlpData data);
  int num_vars() const { return data_.num_vars(); }
  int num_constraints() const { return m_; }
  int jacobian_nnz() const { return static_cast<int>(jac_rows_.size()); }
  int hessian_nnz() const { return static_cast<int>(hess_rows_.size()); }
  const std::vector<int>& jacobian_rows() const { return jac_rows_; }
  const std::vector<int>& jacobian_cols() const { return jac_cols_; }
  const std::vector<int>& hessian_rows() const { return hess_rows_; }
  const std::vector<int>& hessian_cols() const { return hess_cols_; }

  void variable_bounds(double* lo, double* hi) const;
  void constraint_bounds(double* lo, double* hi) const;
  /// The bounds variable_bounds and constraint_bounds write, as kept for the current data.
  const std::vector<double>& variable_lower() const { return xlo_; }
  const std::vector<double>& variable_upper() const { return xhi_; }
  const std::vector<double>& constraint_lower() const { return glo_; }
  const std::vector<double>& constraint_upper() const { return ghi_; }
  /// The constraint families' rows in g, in the order of constraint_sets().
  const std::vector<ConstraintBlock>& constraint_blocks() const { return blocks_; }
  /// The block of the constraint family `name`, or null if there is none.
  const ConstraintBlock* constraint_block(const std::string& name) const;
  /// Rows whose lower and upper bounds are equal: the equality constraints as Ipopt counts them.
  int num_equality_rows() const;

  /// Sets the evaluation point; all following calls use it.
  void set_x(const double* x);
  double objective();
  void objective_gradient(double* grad);
  void constraints(double* g);
  /// Constraint values at the current x, computed once per x.
  const std::vector<double>& constraint_values();
  void jacobian(double* values);
  void hessian(double obj_factor, const double* lambda, double* values);

  /// Max violation of the constraints and variable bounds at the current x.
  double max_violation();
  /// The `top` most violated constraint rows at the current x, worst first, described for a
  /// reader ("corridor: state 60 circle 1 right boundary").
  struct Violation {
    std::string what;
    double amount = 0.0;
  };
  std::vector<Violation> worst_violations(int top);
  double projection_ms() const { return eval_.projection_ms; }
  void reset_projection_time() { eval_.projection_ms = 0.0; }

  const std::vector<std::unique_ptr<CostTerm>>& cost_terms() const { return costs_; }
  const std::vector<std::unique_ptr<ConstraintSet>>& constraint_sets() const { return cons_; }

 private:
  NlpData data_;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  std::vector<std::unique_ptr<ConstraintSet>> cons_;
  std::vector<ConstraintBlock> blocks_;
  int m_ = 0;
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<int>> cost_hess_map_, con_hess_map_;
  std::vector<int> con_jac_offset_;
  std::vector<double> scratch_;
  std::vector<double> g_tmp_, glo_, ghi_, xlo_, xhi_;
  Evaluation eval_;
  bool g_valid_ = false;
};

}  // namespace planner
