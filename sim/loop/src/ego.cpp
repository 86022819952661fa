#include "sim/loop/ego.hpp"

#include <algorithm>
#include <cmath>

namespace sim {
namespace {

planner::State derivative(const planner::State& x, const planner::Control& u) {
  return {x.v * std::cos(x.theta), x.v * std::sin(x.theta), x.kappa * x.v, u.dkappa, x.a, u.j};
}

planner::State add(const planner::State& a, const planner::State& b, double k) {
  return {a.x + k * b.x,         a.y + k * b.y, a.theta + k * b.theta,
          a.kappa + k * b.kappa, a.v + k * b.v, a.a + k * b.a};
}

}  // namespace

void EgoVehicle::step(const planner::Control& u, double h) {
  if (s_.v <= 0.0 && s_.a <= 0.0 && u.j <= 0.0) {
    // Standing: a braking command only holds the car; steering may still turn the wheels.
    s_.v = 0.0;
    s_.a = 0.0;
    s_.kappa += h * u.dkappa;
    return;
  }
  const planner::State k1 = derivative(s_, u);
  const planner::State k2 = derivative(add(s_, k1, h / 2), u);
  const planner::State k3 = derivative(add(s_, k2, h / 2), u);
  const planner::State k4 = derivative(add(s_, k3, h), u);
  planner::State n = s_;
  n.x += h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x);
  n.y += h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y);
  n.theta += h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta);
  n.kappa += h * u.dkappa;
  n.v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
  n.a += h * u.j;
  if (n.v < 0.0) {
    // The car stops within this step; it does not roll backwards.
    n.v = 0.0;
    n.a = std::max(0.0, n.a);
  }
  s_ = n;
}

planner::Control plan_control(const std::vector<planner::Control>& controls, double dt, double tau,
                              bool* exhausted) {
  const int k = static_cast<int>(std::floor(tau / dt + 1e-9));
  *exhausted = controls.empty() || k >= static_cast<int>(controls.size());
  if (*exhausted) return {0.0, 0.0};
  return controls[std::max(0, k)];
}

planner::Control brake_control(const planner::State& s, double a_brake, double j_abs, double h) {
  const double target = s.v > 0.0 ? a_brake : 0.0;
  const double j = std::clamp((target - s.a) / h, -j_abs, j_abs);
  return {j, 0.0};
}

}  // namespace sim
