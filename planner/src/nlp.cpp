// Assembly of the NLP: the constraint families in order, the per-x evaluation (projections),
// the global sparsity and the evaluation into preallocated buffers. The terms themselves are in
// nlp_costs.cpp, nlp_constraints.cpp and nlp_dynamics.cpp.
#include "planner/nlp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "moving_obstacles.hpp"
#include "nlp_blocks.hpp"

namespace planner {

using nlp_detail::kInf;

std::vector<std::unique_ptr<ConstraintSet>> make_constraint_sets() {
  std::vector<std::unique_ptr<ConstraintSet>> c;
  c.push_back(nlp_detail::make_dynamics_constraints());
  c.push_back(nlp_detail::make_corridor_constraints());
  c.push_back(nlp_detail::make_centri_acc_constraint());
  c.push_back(nlp_detail::make_centri_jerk_constraint());
  c.push_back(nlp_detail::make_heading_constraint());
  c.push_back(nlp_detail::make_travel_constraint());
  c.push_back(make_moving_obstacle_constraints());
  return c;
}

// ---------------------------------------------------------------------------------------------
Evaluation::Evaluation(const NlpData& d) : data(&d) {
  ref.resize(std::max(0, d.n - 1));
  cos_theta.resize(ref.size());
  sin_theta.resize(ref.size());
  left.resize(std::max(0, d.n - 1) * d.num_circles());
  right.resize(left.size());
  ref_nearby.resize(ref.size());
  left_nearby.resize(left.size());
  right_nearby.resize(left.size());
  obstacle.resize(left.size() * d.num_obstacles());
}

void Evaluation::update(const double* x_new) {
  x = x_new;
  const auto t0 = std::chrono::steady_clock::now();
  const NlpData& d = *data;
  const int nc = d.num_circles(), nk = d.num_obstacles();
  // Each projection starts its search at the previous point's segment and among the segments
  // that were near it (Ipopt's iterates move little): the result is the same, the search
  // shorter.
  for (int i = 1; i < d.n; ++i) {
    const double* b = x + var_index(i, 0);
    Projection& pr = ref[i - 1];
    pr = d.reference->project({b[kX], b[kY]}, d.projection, pr.segment, &ref_nearby[i - 1]);
    const double c = std::cos(b[kTheta]), s = std::sin(b[kTheta]);
    cos_theta[i - 1] = c;
    sin_theta[i - 1] = s;
    for (int k = 0; k < nc; ++k) {
      const double o = d.circles.offsets[k];
      const Point2 centre{b[kX] + o * c, b[kY] + o * s};
      const int slot = (i - 1) * nc + k;
      Projection& pl = left[slot];
      Projection& pq = right[slot];
      pl = d.left->project(centre, d.projection, pl.segment, &left_nearby[slot]);
      pq = d.right->project(centre, d.projection, pq.segment, &right_nearby[slot]);
      for (int q = 0; q < nk; ++q)
        obstacle[((i - 1) * nk + q) * nc + k] = box_distance(centre, d.obstacles[q].boxes[i]);
    }
  }
  projection_ms +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

State Evaluation::state(int i) const {
  if (i == 0) return data->start;
  const double* b = x + var_index(i, 0);
  return {b[kX], b[kY], b[kTheta], b[kKappa], b[kV], b[kA]};
}

Control Evaluation::control(int i) const {
  const double* b = x + var_index(i, 0);
  return {b[kJ], b[kDkappa]};
}

// ---------------------------------------------------------------------------------------------
namespace {

using CostTerms = std::vector<std::unique_ptr<CostTerm>>;
using ConstraintSets = std::vector<std::unique_ptr<ConstraintSet>>;

// The constraint sets' rows one after the other (blocks) and their Jacobian pattern in global
// rows, with the offset of each set's first entry in it: the number of constraint rows.
int lay_out_constraints(const NlpData& data, const ConstraintSets& sets,
                        std::vector<ConstraintBlock>& blocks, std::vector<int>& jac_offset,
                        std::vector<int>& jac_rows, std::vector<int>& jac_cols) {
  int m = 0;
  std::vector<JacEntry> jac;
  for (const auto& c : sets) {
    blocks.push_back({c.get(), m, c->rows(data)});
    jac_offset.push_back(static_cast<int>(jac_rows.size()));
    jac.clear();
    c->jacobian_pattern(data, jac);
    for (const auto& e : jac) {
      jac_rows.push_back(m + e.row);
      jac_cols.push_back(e.col);
    }
    m += blocks.back().rows;
  }
  return m;
}

// The Hessian entries each term declares: the cost terms', then the constraint sets'.
std::vector<std::vector<HessEntry>> hessian_patterns(const NlpData& data, const CostTerms& costs,
                                                     const ConstraintSets& sets) {
  std::vector<std::vector<HessEntry>> pats;
  for (const auto& c : costs) {
    pats.emplace_back();
    c->hessian_pattern(data, pats.back());
  }
  for (const auto& c : sets) {
    pats.emplace_back();
    c->hessian_pattern(data, pats.back());
  }
  return pats;
}

// The union of the patterns, one slot per entry in (row, col) order; a sorted vector rather
// than a map (a new NLP per cold start).
std::vector<std::pair<int, int>> hessian_slots(const std::vector<std::vector<HessEntry>>& pats) {
  std::vector<std::pair<int, int>> slot;
  for (const auto& p : pats) {
    for (const auto& e : p) slot.emplace_back(e.row, e.col);
  }
  std::sort(slot.begin(), slot.end());
  slot.erase(std::unique(slot.begin(), slot.end()), slot.end());
  return slot;
}

// Each pattern's map to its global slots: the first num_costs patterns' into cost_maps, the
// rest into con_maps. Returns the largest pattern's size.
size_t map_to_slots(const std::vector<std::vector<HessEntry>>& pats,
                    const std::vector<std::pair<int, int>>& slot, size_t num_costs,
                    std::vector<std::vector<int>>& cost_maps,
                    std::vector<std::vector<int>>& con_maps) {
  size_t max_block = 0;
  for (size_t b = 0; b < pats.size(); ++b) {
    std::vector<int> map;
    map.reserve(pats[b].size());
    for (const auto& e : pats[b]) {
      const auto it = std::lower_bound(slot.begin(), slot.end(), std::make_pair(e.row, e.col));
      map.push_back(static_cast<int>(it - slot.begin()));
    }
    max_block = std::max(max_block, map.size());
    if (b < num_costs)
      cost_maps.push_back(std::move(map));
    else
      con_maps.push_back(std::move(map));
  }
  return max_block;
}

}  // namespace

TrajectoryNlp::TrajectoryNlp(NlpData data)
    : data_(std::move(data)),
      costs_(make_cost_terms()),
      cons_(make_constraint_sets()),
      eval_(data_) {
  if (data_.n < 2) throw std::invalid_argument("n: needs at least two states");
  if (data_.reference == nullptr || data_.left == nullptr || data_.right == nullptr) {
    throw std::invalid_argument("corridor: polylines missing");
  }
  m_ = lay_out_constraints(data_, cons_, blocks_, con_jac_offset_, jac_rows_, jac_cols_);
  if (static_cast<int>(data_.corridor_lower.size()) != (data_.n - 1) * 2 * data_.num_circles()) {
    throw std::invalid_argument("corridor_lower: wrong size");
  }
  // Hessian: union of all declared entries; each block keeps a map to the global slots.
  const std::vector<std::vector<HessEntry>> pats = hessian_patterns(data_, costs_, cons_);
  const std::vector<std::pair<int, int>> slot = hessian_slots(pats);
  for (const auto& [row, col] : slot) {
    hess_rows_.push_back(row);
    hess_cols_.push_back(col);
  }
  scratch_.resize(map_to_slots(pats, slot, costs_.size(), cost_hess_map_, con_hess_map_));
  g_tmp_.resize(m_);
  glo_.resize(m_);
  ghi_.resize(m_);
  constraint_bounds(glo_.data(), ghi_.data());
  xlo_.resize(num_vars());
  xhi_.resize(num_vars());
  variable_bounds(xlo_.data(), xhi_.data());
}

void TrajectoryNlp::reset_data(NlpData data) {
  if (data.n != data_.n || data.num_circles() != data_.num_circles() ||
      data.corridor_lower.size() != data_.corridor_lower.size() ||
      data.num_obstacles() != data_.num_obstacles()) {
    throw std::invalid_argument("reset_data: structure differs");
  }
  data_ = std::move(data);
  eval_.data = &data_;
  constraint_bounds(glo_.data(), ghi_.data());
  variable_bounds(xlo_.data(), xhi_.data());
}

void TrajectoryNlp::variable_bounds(double* lo, double* hi) const {
  const Limits& l = data_.limits;
  const double kmax = l.kappa_max(data_.vehicle), dkmax = l.dkappa_max(data_.vehicle);
  for (int i = 1; i < data_.n; ++i) {
    double* bl = lo + var_index(i, 0);
    double* bh = hi + var_index(i, 0);
    bl[kX] = bl[kY] = bl[kTheta] = -kInf;
    bh[kX] = bh[kY] = bh[kTheta] = kInf;
    bl[kKappa] = -kmax;
    bh[kKappa] = kmax;
    bl[kV] = 0.0;
    bh[kV] = kInf;
    bl[kA] = l.a_min;
    bh[kA] = l.a_max;
    bl[kJ] = l.j_min;
    bh[kJ] = l.j_max;
    bl[kDkappa] = -dkmax;
    bh[kDkappa] = dkmax;
  }
}

void TrajectoryNlp::constraint_bounds(double* lo, double* hi) const {
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->bounds(data_, lo + blocks_[c].offset, hi + blocks_[c].offset);
  }
}

const ConstraintBlock* TrajectoryNlp::constraint_block(const std::string& name) const {
  for (const ConstraintBlock& b : blocks_) {
    if (name == b.set->name()) return &b;
  }
  return nullptr;
}

int TrajectoryNlp::num_equality_rows() const {
  int count = 0;
  for (int r = 0; r < m_; ++r) count += glo_[r] == ghi_[r] ? 1 : 0;
  return count;
}

void TrajectoryNlp::set_x(const double* x) {
  eval_.update(x);
  g_valid_ = false;
}

double TrajectoryNlp::objective() {
  double f = 0.0;
  for (const auto& c : costs_) f += c->value(eval_);
  return f;
}

void TrajectoryNlp::objective_gradient(double* grad) {
  std::fill(grad, grad + num_vars(), 0.0);
  for (const auto& c : costs_) c->add_gradient(eval_, grad);
}

const std::vector<double>& TrajectoryNlp::constraint_values() {
  if (!g_valid_) {
    for (size_t c = 0; c < cons_.size(); ++c)
      cons_[c]->values(eval_, g_tmp_.data() + blocks_[c].offset);
    g_valid_ = true;
  }
  return g_tmp_;
}

void TrajectoryNlp::constraints(double* g) {
  const auto& v = constraint_values();
  std::copy(v.begin(), v.end(), g);
}

void TrajectoryNlp::jacobian(double* values) {
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->fill_jacobian(eval_, values + con_jac_offset_[c]);
  }
}

void TrajectoryNlp::hessian(double obj_factor, const double* lambda, double* values) {
  std::fill(values, values + hessian_nnz(), 0.0);
  for (size_t c = 0; c < costs_.size(); ++c) {
    costs_[c]->fill_hessian(eval_, obj_factor, scratch_.data());
    const auto& map = cost_hess_map_[c];
    for (size_t k = 0; k < map.size(); ++k) values[map[k]] += scratch_[k];
  }
  for (size_t c = 0; c < cons_.size(); ++c) {
    cons_[c]->fill_hessian(eval_, lambda + blocks_[c].offset, scratch_.data());
    const auto& map = con_hess_map_[c];
    for (size_t k = 0; k < map.size(); ++k) values[map[k]] += scratch_[k];
  }
}

double TrajectoryNlp::max_violation() {
  constraint_values();
  double v = 0.0;
  for (int r = 0; r < m_; ++r) {
    v = std::max(v, glo_[r] - g_tmp_[r]);
    v = std::max(v, g_tmp_[r] - ghi_[r]);
    if (!std::isfinite(g_tmp_[r])) return INFINITY;
  }
  for (int k = 0; k < num_vars(); ++k) {
    v = std::max(v, xlo_[k] - eval_.x[k]);
    v = std::max(v, eval_.x[k] - xhi_[k]);
  }
  return v;
}

std::vector<TrajectoryNlp::Violation> TrajectoryNlp::worst_violations(int top) {
  constraint_values();
  std::vector<std::pair<double, int>> rows;  // (amount, row); rows >= m_ are variable bounds
  for (int r = 0; r < m_; ++r) {
    const double v = std::max(glo_[r] - g_tmp_[r], g_tmp_[r] - ghi_[r]);
    if (v > 0.0 || !std::isfinite(g_tmp_[r])) rows.push_back({std::isfinite(v) ? v : INFINITY, r});
  }
  for (int k = 0; k < num_vars(); ++k) {
    const double v = std::max(xlo_[k] - eval_.x[k], eval_.x[k] - xhi_[k]);
    if (v > 0.0) rows.push_back({v, m_ + k});
  }
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  static const char* kVarNames[] = {"x", "y", "theta", "kappa", "v", "a", "j", "dkappa"};
  std::vector<Violation> out;
  const int nc = data_.num_circles();
  for (const auto& [amount, row] : rows) {
    if (static_cast<int>(out.size()) >= top) break;
    std::ostringstream os;
    if (row >= m_) {
      const int k = row - m_;
      os << "bound on " << kVarNames[k % kBlockSize] << " of state " << k / kBlockSize + 1;
    } else {
      size_t c = 0;
      while (c + 1 < blocks_.size() && blocks_[c + 1].offset <= row) ++c;
      const int local = row - blocks_[c].offset;
      const std::string name = blocks_[c].set->name();
      os << name << ": ";
      if (name == "corridor") {
        os << "state " << local / (2 * nc) + 1 << " circle " << (local % (2 * nc)) / 2 << " "
           << (local % 2 == 0 ? "left" : "right") << " boundary";
      } else if (name == kMovingObstacleSet && data_.num_obstacles() > 0) {
        const int per_state = data_.num_obstacles() * nc;
        const int q = local % per_state;
        os << "state " << local / per_state + 1 << " circle " << q % nc << " against "
           << data_.obstacles[q / nc].id;
      } else {
        os << "row " << local;
      }
    }
    out.push_back({os.str(), amount});
  }
  return out;
}

}  // namespace planner
