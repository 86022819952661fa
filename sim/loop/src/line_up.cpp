#include "sim/loop/line_up.hpp"

#include <cmath>

#include "planner/builtin_problems.hpp"

namespace sim {

double LineUp::weight(double s) const {
  const double d = s < s0 ? s0 - s : (s > s1 ? s - s1 : 0.0);
  return d >= kEase ? 0.0 : 0.5 * (1.0 + std::cos(planner::kPi * d / kEase));
}

}  // namespace sim
