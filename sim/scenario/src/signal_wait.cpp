#include "sim/scenario/signal_wait.hpp"

#include <algorithm>
#include <string_view>

namespace sim {
namespace {

bool is_green(char c) { return std::string_view("GgsoO").find(c) != std::string_view::npos; }

}  // namespace

double longest_red(const std::vector<SignalPhase>& phases, int link) {
  if (link < 0 || phases.empty()) return 0.0;
  const size_t n = phases.size(), k = static_cast<size_t>(link);
  auto red = [&](size_t i) { return k < phases[i].state.size() && !is_green(phases[i].state[k]); };
  size_t start = n;  // a green phase to start the cycle from
  for (size_t i = 0; i < n && start == n; ++i) {
    if (!red(i)) start = i;
  }
  if (start == n) return 0.0;  // never green: not a wait that ends (SUMO's program as given)
  double longest = 0.0, run = 0.0;
  for (size_t j = 1; j <= n; ++j) {
    const size_t i = (start + j) % n;
    run = red(i) ? run + phases[i].duration : 0.0;
    longest = std::max(longest, run);
  }
  return longest;
}

double route_signal_wait(const RoadNetwork& net, const std::vector<std::string>& route) {
  double wait = 0.0;
  for (size_t e = 0; e + 1 < route.size(); ++e) {
    double here = 0.0;
    for (const Connection* c : net.connections(route[e], -1, route[e + 1])) {
      const std::vector<SignalPhase>* s = c->tl.empty() ? nullptr : net.signal(c->tl);
      if (s != nullptr) here = std::max(here, longest_red(*s, c->link_index));
    }
    wait += here;
  }
  return wait;
}

}  // namespace sim
