// The radius at the tightest part of a bend (RoutePath::turns): a junction passage whose lanes
// turn mostly within a few metres (a V-shaped fork, a corner between two short internal lanes)
// is as tight as that part, whatever the passage's length.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sim/scenario/route_path.hpp"

namespace sim {

using planner::kPi;

double tightest_turn_radius(const std::vector<double>& s, const std::vector<double>& heading,
                            double room) {
  double best = std::numeric_limits<double>::infinity();
  if (s.size() < 2 || s.size() != heading.size()) return best;
  // Unwrapped headings, so that a run's heading change is the sum of its steps.
  std::vector<double> h(heading.size());
  h[0] = heading[0];
  for (size_t k = 1; k < h.size(); ++k)
    h[k] = h[k - 1] + std::remainder(heading[k] - heading[k - 1], 2.0 * kPi);
  // Beyond 178 deg the tangent arc would have to swing out without bound: no widening.
  constexpr double kNoWidening = 0.5 * (kPi - 0.035);
  for (size_t a = 0; a + 1 < s.size(); ++a) {
    for (size_t b = a + 1; b < s.size(); ++b) {
      const double d = std::abs(h[b] - h[a]);
      if (d < kTurnKinkAngle) continue;
      const double own = (s[b] - s[a]) / d;
      const double half = 0.5 * d;
      const double wider = half < kNoWidening ? room / (1.0 / std::cos(half) - 1.0) : 0.0;
      best = std::min(best, own + wider);
    }
  }
  return best;
}

}  // namespace sim
