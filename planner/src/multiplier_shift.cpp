// The previous cycle's multipliers, moved with the states.

#include "multiplier_shift.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace planner {
namespace {

// Index of each current obstacle among the previous ones (-1: new).
std::vector<int> previous_index(const NlpData& d, const WarmStart& warm) {
  std::vector<int> out;
  for (const MovingObstacle& o : d.obstacles) {
    const auto it = std::find(warm.obstacle_ids.begin(), warm.obstacle_ids.end(), o.id);
    out.push_back(it == warm.obstacle_ids.end()
                      ? -1
                      : static_cast<int>(std::distance(warm.obstacle_ids.begin(), it)));
  }
  return out;
}

}  // namespace

bool shift_multipliers(const TrajectoryNlp& nlp, const WarmStart& warm, double elapsed_s,
                       std::vector<double>* zl, std::vector<double>* zu,
                       std::vector<double>* lambda) {
  const NlpData& d = nlp.data();
  const int n = d.n, nv = nlp.num_vars(), m = nlp.num_constraints(), nc = d.num_circles();
  const int prev_obstacles = static_cast<int>(warm.obstacle_ids.size());
  const int obstacle_rows = (n - 1) * nc * d.num_obstacles();
  const int prev_m = m - obstacle_rows + (n - 1) * nc * prev_obstacles;
  if (static_cast<int>(warm.lambda.size()) != prev_m ||
      static_cast<int>(warm.z_lower.size()) != nv || static_cast<int>(warm.z_upper.size()) != nv)
    return false;
  const int shift = static_cast<int>(std::lround(elapsed_s / d.dt));
  zl->resize(nv);
  zu->resize(nv);
  lambda->resize(m);
  for (int i = 1; i < n; ++i) {
    const int src = std::min(i + shift, n - 1);
    for (int c = 0; c < kBlockSize; ++c) {
      (*zl)[var_index(i, c)] = warm.z_lower[var_index(src, c)];
      (*zu)[var_index(i, c)] = warm.z_upper[var_index(src, c)];
    }
  }
  // A step beyond the previous horizon gets zero dynamics multipliers: the previous last
  // step's costates balanced its end state alone, and copying them would count them twice.
  const std::vector<int> prev_index = previous_index(d, warm);
  int off = 0;
  for (const auto& set : nlp.constraint_sets()) {
    const int rows = set->rows(d);
    const bool dynamics = off == 0;
    const bool obstacles = std::string(set->name()) == kMovingObstacleSet;
    const int k = rows / (n - 1);
    for (int i = 1; i < n; ++i) {
      const int src = std::min(i + shift, n - 1);
      const bool beyond = i + shift > n - 1;
      for (int q = 0; q < k; ++q) {
        double value = 0.0;
        if (obstacles) {
          const int o = prev_index[q / nc];
          if (o >= 0) value = warm.lambda[off + (src - 1) * prev_obstacles * nc + o * nc + q % nc];
        } else if (!(dynamics && beyond)) {
          value = warm.lambda[off + (src - 1) * k + q];
        }
        (*lambda)[off + (i - 1) * k + q] = value;
      }
    }
    off += rows;
  }
  return true;
}

}  // namespace planner
