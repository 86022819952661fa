#pragma once
// Helpers shared by the planner tests.

#include <memory>
#include <random>
#include <vector>

#include "planner/builtin_problems.hpp"
#include "planner/corridor.hpp"
#include "planner/initial_guess.hpp"
#include "planner/nlp.hpp"
#include "planner/planner.hpp"

namespace planner::testing {

// A problem's NLP with its prepared corridor kept alive.
struct NlpFixture {
  std::unique_ptr<PreparedCorridor> corridor;
  std::unique_ptr<TrajectoryNlp> nlp;
  std::vector<double> guess;  // P-controller rollout, packed
};

inline NlpFixture make_fixture(const PlanningProblem& p, bool travel_limit = false,
                               int num_circles = SolverOptions{}.num_circles) {
  NlpFixture f;
  CorridorOptions co;
  f.corridor = prepare_corridor(p.reference, p.left, p.right, co);
  NlpData d;
  d.n = num_states(p);
  d.dt = p.dt;
  d.start = p.start;
  d.vehicle = p.vehicle;
  d.circles = collision_circles(p.vehicle, num_circles);
  d.limits = p.limits;
  d.weights = p.weights;
  d.weights.terminal = 1.0;  // exercise the optional terminal term too
  d.target_speed = p.target_speed;
  d.reference = &f.corridor->reference;
  d.left = &f.corridor->left;
  d.right = &f.corridor->right;
  d.corridor_lower.resize((d.n - 1) * 2 * d.num_circles());
  for (size_t q = 0; q < d.corridor_lower.size(); ++q) {
    d.corridor_lower[q] =
        d.circles.radius + (q % 2 == 0 ? f.corridor->left_margin : f.corridor->right_margin);
  }
  d.obstacles = p.moving_obstacles;
  d.obstacle_lower.assign((d.n - 1) * d.num_circles() * d.num_obstacles(), d.circles.radius);
  d.travel_limited = travel_limit;
  d.travel_limit_s = 30.0;
  d.travel_stop_coef = travel_limit ? 0.25 : 0.0;  // the last state's stopping distance at 2 m/s^2
  const StepModel step(p.dt, 10);
  const Trajectory t =
      p_controller_rollout(p.start, f.corridor->reference, p.vehicle, p.limits, p.target_speed, d.n,
                           step, ProjectionMethod::kIndex, PControllerParams{});
  f.guess.resize(kBlockSize * (d.n - 1));
  for (int i = 1; i < d.n; ++i) {
    double* b = f.guess.data() + var_index(i, 0);
    const State& s = t.states[i];
    b[kX] = s.x;
    b[kY] = s.y;
    b[kTheta] = s.theta;
    b[kKappa] = s.kappa;
    b[kV] = s.v;
    b[kA] = s.a;
    b[kJ] = t.controls[i - 1].j;
    b[kDkappa] = t.controls[i - 1].dkappa;
  }
  f.nlp = std::make_unique<TrajectoryNlp>(std::move(d));
  return f;
}

}  // namespace planner::testing
