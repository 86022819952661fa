// The previous cycle's multipliers, moved with the states.

#include "multiplier_shift.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "planner/initial_guess.hpp"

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

// Row offset of each of nlp's constraint blocks in the previous solve's lambda: the same blocks
// in the same order, only the moving obstacles' block had prev_obstacles obstacles.
std::vector<int> previous_offsets(const TrajectoryNlp& nlp, int prev_obstacles) {
  const NlpData& d = nlp.data();
  std::vector<int> out;
  int off = 0;
  for (const ConstraintBlock& b : nlp.constraint_blocks()) {
    out.push_back(off);
    const bool obstacles = std::string(b.set->name()) == kMovingObstacleSet;
    off += obstacles ? (d.n - 1) * d.num_circles() * prev_obstacles : b.rows;
  }
  out.push_back(off);  // the previous number of rows
  return out;
}

// The old block that block i takes: i + shift (the last one beyond the old horizon), or i in
// the kept tail (blocks after state j).
int source_block(int i, int shift, int n, int j) {
  return shift >= 1 && i > j ? i : std::min(i + shift, n - 1);
}

// The bound multipliers of block i take those of block source_block(i).
void shift_bound_multipliers(const WarmStart& warm, int n, int shift, int j,
                             std::vector<double>* zl, std::vector<double>* zu) {
  for (int i = 1; i < n; ++i) {
    const int src = source_block(i, shift, n, j);
    for (int c = 0; c < kBlockSize; ++c) {
      (*zl)[var_index(i, c)] = warm.z_lower[var_index(src, c)];
      (*zu)[var_index(i, c)] = warm.z_upper[var_index(src, c)];
    }
  }
}

}  // namespace

bool shift_multipliers(const TrajectoryNlp& nlp, const WarmStart& warm, double elapsed_s,
                       int tail_steps, std::vector<double>* zl, std::vector<double>* zu,
                       std::vector<double>* lambda) {
  const NlpData& d = nlp.data();
  const int n = d.n, nv = nlp.num_vars(), m = nlp.num_constraints(), nc = d.num_circles();
  const int prev_obstacles = static_cast<int>(warm.obstacle_ids.size());
  const std::vector<int> prev_offset = previous_offsets(nlp, prev_obstacles);
  if (static_cast<int>(warm.lambda.size()) != prev_offset.back() ||
      static_cast<int>(warm.z_lower.size()) != nv || static_cast<int>(warm.z_upper.size()) != nv)
    return false;
  const int shift = static_cast<int>(std::lround(elapsed_s / d.dt));
  zl->resize(nv);
  zu->resize(nv);
  lambda->resize(m);
  const int j = kept_tail_start(n, tail_steps);
  shift_bound_multipliers(warm, n, shift, j, zl, zu);
  // Without a kept tail, a step beyond the previous horizon gets zero dynamics multipliers: the
  // previous last step's costates balanced its end state alone, and copying them would count
  // them twice. With one, the end's blocks (rows active at the horizon's end: travel limit,
  // corridor) keep their multipliers at the end instead of moving them one step inwards, where
  // their rows are not active in the new optimum (a complementarity error Ipopt must remove).
  const std::vector<int> prev_index = previous_index(d, warm);
  const std::vector<ConstraintBlock>& blocks = nlp.constraint_blocks();
  for (size_t b = 0; b < blocks.size(); ++b) {
    const int off = blocks[b].offset, prev_off = prev_offset[b];
    const std::string name = blocks[b].set->name();
    const bool dynamics = name == kDynamicsSet;
    const bool obstacles = name == kMovingObstacleSet;
    const int k = blocks[b].rows / (n - 1);
    for (int i = 1; i < n; ++i) {
      const int src = source_block(i, shift, n, j);
      const bool beyond = i + shift > n - 1 && !(shift >= 1 && i > j);
      for (int q = 0; q < k; ++q) {
        double value = 0.0;
        if (obstacles) {
          const int o = prev_index[q / nc];
          if (o >= 0)
            value = warm.lambda[prev_off + (src - 1) * prev_obstacles * nc + o * nc + q % nc];
        } else if (!(dynamics && beyond)) {
          value = warm.lambda[prev_off + (src - 1) * k + q];
        }
        (*lambda)[off + (i - 1) * k + q] = value;
      }
    }
  }
  return true;
}

}  // namespace planner
