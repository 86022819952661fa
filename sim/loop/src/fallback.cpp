#include "sim/loop/fallback.hpp"

#include "sim/loop/ego.hpp"

namespace sim {

void FallbackPolicy::adopt(const std::vector<planner::Control>& controls, double t0) {
  active_ = controls;
  t0_ = t0;
  failed_in_row_ = 0;
}

bool FallbackPolicy::exhausted(double t) const {
  bool out = false;
  plan_control(active_, dt_, t - t0_, &out);
  return out;
}

planner::Control FallbackPolicy::control(const planner::State& s, double t, double h) const {
  bool out = false;
  const planner::Control u = plan_control(active_, dt_, t - t0_, &out);
  return out ? brake_control(s, brake_a_, brake_j_, h) : u;
}

}  // namespace sim
