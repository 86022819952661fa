// Checks of the planner's inputs: every number within a range that keeps the work of one plan()
// call bounded and the problem physically plausible, the polylines' sizes, the corridor's
// orientation, the options, and whether the chosen linear solver can be loaded.

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "planner/corridor.hpp"
#include "planner/planner.hpp"

namespace planner {
namespace {

// Collects the first failed check; each check says the range it wanted.
struct Checks {
  std::string first;

  void fail(const std::string& m) {
    if (first.empty()) first = m;
  }
  // lo_open / hi_open: the bound itself is excluded.
  void range(const char* field, double v, double lo, double hi, bool lo_open = false,
             bool hi_open = false, const char* unit = "") {
    const bool ok =
        std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (ok) return;
    std::ostringstream os;
    os << field << ": must be in " << (lo_open ? "(" : "[") << lo << ", " << hi
       << (hi_open ? ")" : "]") << unit << ", got " << v;
    fail(os.str());
  }
  void finite(const char* field, double v, double bound, const char* unit) {
    range(field, v, -bound, bound, false, false, unit);
  }
  void polyline(const char* field, const Polyline2& pts) {
    if (!first.empty()) return;
    if (pts.size() > kMaxPolylinePoints) {
      fail(std::string(field) + ": has " + std::to_string(pts.size()) + " points, at most " +
           std::to_string(kMaxPolylinePoints) + " allowed");
      return;
    }
    double length = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y)) {
        fail(std::string(field) + ": point " + std::to_string(i) + " is not finite");
        return;
      }
      if (std::abs(pts[i].x) > kMaxCoordinate || std::abs(pts[i].y) > kMaxCoordinate) {
        std::ostringstream os;
        os << field << ": point " << i << " must be within [-" << kMaxCoordinate << ", "
           << kMaxCoordinate << "] m, got (" << pts[i].x << ", " << pts[i].y << ")";
        fail(os.str());
        return;
      }
      if (i > 0) length += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
    }
    int distinct = pts.empty() ? 0 : 1;
    for (size_t i = 1; i < pts.size(); ++i) {
      if (std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y) >= 1e-9) ++distinct;
    }
    if (distinct < 2) {
      fail(std::string(field) + ": needs at least two distinct points, has " +
           std::to_string(distinct));
      return;
    }
    if (length > kMaxPolylineLength) {
      std::ostringstream os;
      os << field << ": " << length << " m long, at most " << kMaxPolylineLength
         << " m allowed (it is resampled every few centimetres)";
      fail(os.str());
    }
  }
};

// Evenly spaced sample indices of a polyline (at most k).
std::vector<size_t> sample_indices(size_t n, size_t k) {
  std::vector<size_t> out;
  if (n == 0) return out;
  const size_t m = std::min(n, k);
  for (size_t q = 0; q < m; ++q) out.push_back(m == 1 ? 0 : q * (n - 1) / (m - 1));
  return out;
}

// How far the side's arc length along the reference falls in total, and how far it rises.
void travel_along(const Polyline& ref, const Polyline2& side, double* rise, double* fall,
                  double* mean_offset) {
  *rise = *fall = *mean_offset = 0.0;
  const std::vector<size_t> idx = sample_indices(side.size(), 16);
  double prev = 0.0;
  for (size_t q = 0; q < idx.size(); ++q) {
    const Projection pr = ref.project(side[idx[q]], ProjectionMethod::kIndex);
    if (q > 0) (pr.s > prev ? *rise : *fall) += std::abs(pr.s - prev);
    prev = pr.s;
    *mean_offset += pr.dist / static_cast<double>(idx.size());
  }
}

// Each predicted obstacle: a plausible box and one finite pose per state.
void check_moving_obstacles(const PlanningProblem& p, Checks& c) {
  if (p.moving_obstacles.size() > kMaxMovingObstacles) {
    c.fail("moving_obstacles: " + std::to_string(p.moving_obstacles.size()) + " given, at most " +
           std::to_string(kMaxMovingObstacles) + " allowed");
    return;
  }
  const size_t n = static_cast<size_t>(num_states(p));
  for (size_t k = 0; k < p.moving_obstacles.size() && c.first.empty(); ++k) {
    const MovingObstacle& o = p.moving_obstacles[k];
    const std::string field = "moving_obstacles[" + std::to_string(k) + "]";
    if (o.boxes.size() != n) {
      c.fail(field + ".boxes: " + std::to_string(o.boxes.size()) + " given, one per state (" +
             std::to_string(n) + ") expected");
    }
    for (size_t i = 0; i < o.boxes.size() && c.first.empty(); ++i) {
      const std::string bf = field + ".boxes[" + std::to_string(i) + "]";
      c.finite((bf + ".x").c_str(), o.boxes[i].x, kMaxCoordinate, " m");
      c.finite((bf + ".y").c_str(), o.boxes[i].y, kMaxCoordinate, " m");
      c.finite((bf + ".heading").c_str(), o.boxes[i].heading, 1e3, " rad");
      c.range((bf + ".length").c_str(), o.boxes[i].length, 0.0, 100.0, true, false, " m");
      c.range((bf + ".width").c_str(), o.boxes[i].width, 0.0, 20.0, true, false, " m");
    }
  }
}

}  // namespace

std::string validate_problem(const PlanningProblem& p) {
  Checks c;
  c.range("dt", p.dt, kMinDt, kMaxDt, false, false, " s");
  c.range("horizon", p.horizon, 0.0, kMaxHorizon, true, false, " s");
  if (c.first.empty()) {
    const double n = std::round(p.horizon / p.dt) + 1;
    if (n < 2) c.fail("horizon: gives n = " + std::to_string(static_cast<int>(n)) + " < 2 states");
    if (n > 2001) c.fail("horizon: gives n > 2001 states");
  }
  c.finite("start.x", p.start.x, kMaxCoordinate, " m");
  c.finite("start.y", p.start.y, kMaxCoordinate, " m");
  c.finite("start.theta", p.start.theta, 1e3, " rad");
  c.finite("start.kappa", p.start.kappa, 10.0, " 1/m");
  c.range("start.v", p.start.v, 0.0, kMaxSpeed, false, false, " m/s");
  c.finite("start.a", p.start.a, 30.0, " m/s^2");
  c.range("target_speed", p.target_speed, 0.0, kMaxSpeed, false, false, " m/s");
  c.range("vehicle.length", p.vehicle.length, 0.0, 25.0, true, false, " m");
  c.range("vehicle.width", p.vehicle.width, 0.0, 5.0, true, false, " m");
  c.range("vehicle.wheelbase", p.vehicle.wheelbase, 0.0, 20.0, true, false, " m");
  c.range("vehicle.rear_overhang", p.vehicle.rear_overhang, 0.0, 10.0, false, false, " m");
  if (c.first.empty() && p.vehicle.front_overhang() < 0.0) {
    c.fail("vehicle.length: shorter than wheelbase + rear_overhang");
  }
  const Limits& l = p.limits;
  c.range("limits.steer_max", l.steer_max, 0.0, 0.5 * kPi, true, true, " rad");
  c.range("limits.steer_rate_max", l.steer_rate_max, 0.0, 10.0, true, false, " rad/s");
  c.range("limits.a_min", l.a_min, -20.0, 0.0, false, true, " m/s^2");
  c.range("limits.a_max", l.a_max, 0.0, 20.0, true, false, " m/s^2");
  c.range("limits.j_min", l.j_min, -100.0, 0.0, false, true, " m/s^3");
  c.range("limits.j_max", l.j_max, 0.0, 100.0, true, false, " m/s^3");
  c.range("limits.centri_acc_max", l.centri_acc_max, 0.0, 30.0, true, false, " m/s^2");
  c.range("limits.centri_jerk_max", l.centri_jerk_max, 0.0, 100.0, true, false, " m/s^3");
  c.range("limits.theta_diff_max", l.theta_diff_max, 0.0, kPi, true, false, " rad");
  const Weights& w = p.weights;
  c.range("weights.centri_acc", w.centri_acc, 0.0, kMaxWeight);
  c.range("weights.centri_jerk", w.centri_jerk, 0.0, kMaxWeight);
  c.range("weights.dkappa", w.dkappa, 0.0, kMaxWeight);
  c.range("weights.jerk", w.jerk, 0.0, kMaxWeight);
  c.range("weights.lat", w.lat, 0.0, kMaxWeight);
  c.range("weights.speed", w.speed, 0.0, kMaxWeight);
  c.range("weights.terminal", w.terminal, 0.0, kMaxWeight);
  c.range("weights.huber_lat", w.huber_lat, 0.0, 100.0, true, false, " m");
  c.range("weights.huber_speed", w.huber_speed, 0.0, 100.0, true, false, " m/s");
  if (!std::isnan(p.max_travel)) {
    c.range("max_travel", p.max_travel, -kMaxPolylineLength, kMaxPolylineLength, false, false,
            " m (negative for no limit)");
  }
  c.polyline("reference", p.reference);
  c.polyline("left", p.left);
  c.polyline("right", p.right);
  if (c.first.empty()) check_moving_obstacles(p, c);
  return c.first;
}

std::string validate_options(const SolverOptions& o) {
  Checks c;
  c.range("quadrature_order", o.quadrature_order, 1, 64);
  c.range("resample_step", o.resample_step, 0.02, 1.0, false, false, " m");
  c.range("smoothing_max_cut", o.smoothing_max_cut, 0.0, 5.0, false, false, " m");
  c.range("smoothing_max_bulge", o.smoothing_max_bulge, 0.0, 0.5, false, false, " m");
  if (!(o.smoothing_min_radius < 0.0))
    c.range("smoothing_min_radius", o.smoothing_min_radius, 0.0, 100.0, false, false,
            " m (negative: the circles' radius + 0.5 m)");
  c.range("num_circles", o.num_circles, 2, 8);
  if (o.time_budget_ms)
    c.range("time_budget_ms", *o.time_budget_ms, 0.0, kMaxTimeBudgetMs, true, false, " ms");
  c.range("max_iterations", o.max_iterations, 1, 100000);
  c.range("tol", o.tol, 0.0, 1.0, true);
  c.range("constr_viol_tol", o.constr_viol_tol, 0.0, 1.0, true);
  c.range("warm_mu_init", o.warm_mu_init, 0.0, 1.0, true);
  c.range("cold_bound_push", o.cold_bound_push, 0.0, 0.5, true);
  c.range("warm_bound_push", o.warm_bound_push, 0.0, 0.5, true);
  c.range("warm_slack_push", o.warm_slack_push, 0.0, 0.5, true);
  c.range("warm_mult_push", o.warm_mult_push, 0.0, 0.5, true);
  c.range("warm_tail_steps", o.warm_tail_steps, 0, 100000);
  c.range("mumps_mem_percent", o.mumps_mem_percent, 0, 10000);
  c.range("p_gain_speed", o.p_gain_speed, 0.0, 10.0, true, false, " 1/s");
  c.range("p_preview_min", o.p_preview_min, 0.0, 100.0, true, false, " m");
  c.range("p_preview_time", o.p_preview_time, 0.0, 10.0, false, false, " s");
  c.range("recovery_rate", o.recovery_rate, 0.0, 10.0, true, false, " m/s");
  static const char* solvers[] = {"ldl", "mumps", "ma27", "ma57", "ma97"};
  if (std::find(std::begin(solvers), std::end(solvers), o.linear_solver) == std::end(solvers))
    c.fail("linear_solver: expected ldl, mumps, ma27, ma57 or ma97, got '" + o.linear_solver + "'");
  if (o.mu_strategy != "monotone" && o.mu_strategy != "adaptive")
    c.fail("mu_strategy: expected monotone or adaptive, got '" + o.mu_strategy + "'");
  if (o.nlp_scaling != "gradient-based" && o.nlp_scaling != "none")
    c.fail("nlp_scaling: expected gradient-based or none, got '" + o.nlp_scaling + "'");
  return c.first;
}

std::string linear_solver_unavailable(const std::string& name) {
  if (name == "ldl" || name == "mumps") return "";  // ours, and linked into Debian's Ipopt
  const char* symbol = name == "ma27" ? "ma27ad_" : name == "ma57" ? "ma57ad_" : "ma97_analyse_d";
  if (name != "ma27" && name != "ma57" && name != "ma97")
    return "linear_solver: unknown solver '" + name + "'";
  // Ipopt loads HSL's routines from libhsl.so at run time; without them it aborts the process.
  void* lib = dlopen("libhsl.so", RTLD_LAZY | RTLD_LOCAL);
  const std::string advice =
      "; build HSL's libhsl.so (https://www.hsl.rl.ac.uk/ipopt/) and put it on LD_LIBRARY_PATH, "
      "or choose linear_solver ldl or mumps";
  if (lib == nullptr) {
    const char* e = dlerror();
    return "linear_solver: " + name + " needs the HSL library libhsl.so, which cannot be loaded (" +
           (e ? e : "not found") + ")" + advice;
  }
  const bool found = dlsym(lib, symbol) != nullptr ||
                     dlsym(lib, std::string(symbol, std::strlen(symbol) - 1).c_str()) != nullptr;
  dlclose(lib);
  if (!found) return "linear_solver: " + name + ": libhsl.so has no " + symbol + advice;
  return "";
}

void check_corridor_orientation(const PreparedCorridor& c, const Polyline2& left,
                                const Polyline2& right) {
  double rise_l, fall_l, off_l, rise_r, fall_r, off_r;
  travel_along(c.reference, left, &rise_l, &fall_l, &off_l);
  travel_along(c.reference, right, &rise_r, &fall_r, &off_r);
  auto reversed = [](const char* side, double rise, double fall) {
    if (fall > rise && fall > 1.0) {
      std::ostringstream os;
      os << side << ": runs against the reference line (along it, it goes back " << fall
         << " m and forward " << rise << " m); give it in the reference's direction";
      throw std::invalid_argument(os.str());
    }
  };
  reversed("left", rise_l, fall_l);
  reversed("right", rise_r, fall_r);
  if (off_l < off_r) {
    std::ostringstream os;
    os << "left/right: the left boundary lies right of the right one (mean offsets from the "
          "reference "
       << off_l << " m and " << off_r << " m, positive left); are they swapped?";
    throw std::invalid_argument(os.str());
  }
  // The reference must run through the corridor somewhere.
  double nearest = INFINITY;
  for (size_t i : sample_indices(c.reference.points().size(), 16)) {
    const Point2 q = c.reference.points()[i];
    const double dl = c.left.project(q, ProjectionMethod::kIndex).dist;
    const double dr = c.right.project(q, ProjectionMethod::kIndex).dist;
    nearest = std::min(nearest, std::max(0.0, dl) + std::max(0.0, -dr));
  }
  if (nearest > kMaxReferenceOutside) {
    std::ostringstream os;
    os << "reference: " << nearest << " m outside the corridor at its closest sample (at most "
       << kMaxReferenceOutside << " m allowed)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace planner
