#include "planner/builtin_problems.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planner/polyline.hpp"

namespace planner {
namespace {

constexpr double kRawStep = 1.0;  // corridors come at the paper's 1 m resolution
constexpr double kMargin = 0.2;   // obstacle footprint margin [m]

// A profile at constant offset with rectangular notches [s0, s1] pushed to `level`.
struct Notch {
  double s0, s1, level;
};
OffsetProfile notched(double length, double base, std::vector<Notch> notches, bool left) {
  std::sort(notches.begin(), notches.end(),
            [](const Notch& a, const Notch& b) { return a.s0 < b.s0; });
  OffsetProfile p{{0.0, base}};
  for (const auto& n : notches) {
    const double lvl = left ? std::min(base, n.level) : std::max(base, n.level);
    p.push_back({n.s0, base});
    p.push_back({n.s0, lvl});
    p.push_back({n.s1, lvl});
    p.push_back({n.s1, base});
  }
  p.push_back({length, base});
  return p;
}

Box box_on_straight(double s0, double s1, double y0, double y1) {
  return {0.5 * (s0 + s1), 0.5 * (y0 + y1), 0.0, s1 - s0, y1 - y0};
}

PlanningProblem base_problem(const Polyline2& ref, const OffsetProfile& left,
                             const OffsetProfile& right, double v0, double v_target) {
  PlanningProblem p;
  p.reference = ref;
  p.left = offset_polyline(ref, left, kRawStep);
  p.right = offset_polyline(ref, right, kRawStep);
  const Polyline r(ref, false);
  p.start = {ref[0].x, ref[0].y, r.heading_at(0.0), 0.0, v0, 0.0};
  p.target_speed = v_target;
  p.reference_id = "ref";
  return p;
}

}  // namespace

Polyline2 offset_polyline(const Polyline2& reference, const OffsetProfile& profile, double step) {
  const Polyline ref(reference, false);
  Polyline2 out;
  auto emit = [&](double s, double l) {
    const Point2 c = ref.point_at(s);
    const double h = ref.heading_at(s);
    out.push_back({c.x - l * std::sin(h), c.y + l * std::cos(h)});
  };
  for (size_t k = 0; k + 1 < profile.size(); ++k) {
    const auto [s0, l0] = profile[k];
    const auto [s1, l1] = profile[k + 1];
    emit(s0, l0);
    if (s1 - s0 > step) {
      const int pieces = static_cast<int>(std::ceil((s1 - s0) / step));
      for (int q = 1; q < pieces; ++q) {
        const double f = static_cast<double>(q) / pieces;
        emit(s0 + f * (s1 - s0), l0 + f * (l1 - l0));
      }
    }
  }
  emit(profile.back().first, profile.back().second);
  return out;
}

Polyline2 make_path(Point2 start, double heading,
                    const std::vector<std::pair<double, double>>& pieces, double step) {
  Polyline2 out{start};
  Point2 p = start;
  double h = heading;
  for (const auto& [len, k] : pieces) {
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    const double ds = len / n;
    for (int i = 0; i < n; ++i) {
      if (std::abs(k) < 1e-12) {
        p = {p.x + ds * std::cos(h), p.y + ds * std::sin(h)};
      } else {
        const double h1 = h + k * ds;
        p = {p.x + (std::sin(h1) - std::sin(h)) / k, p.y - (std::cos(h1) - std::cos(h)) / k};
        h = h1;
      }
      out.push_back(p);
    }
  }
  return out;
}

namespace {

// The built-in problems, one function each, in the order of builtin_problems().

constexpr double kLane = 3.5;  // lane width [m]
constexpr double kHalfLane = 0.5 * kLane;

// A straight reference line of length L from (0, y) along x, sampled every 0.5 m.
Polyline2 straight_reference(double L, double y = 0.0) {
  return make_path({0, y}, 0.0, {{L, 0.0}}, 0.5);
}

// A problem on reference ref (of length L) between boundaries at +-half, without notches.
PlanningProblem plain_corridor(const Polyline2& ref, double L, double half, double v0,
                               double v_target) {
  return base_problem(ref, notched(L, half, {}, true), notched(L, -half, {}, false), v0, v_target);
}

// The paper's Fig. 5: on a straight road the car starts at a moderate 3 m/s, a parked car ahead
// cuts into its lane, the P-controller's guess runs into it, and the optimum slows down while it
// moves sideways; 8 s horizon. The paper gives no target speed, road or obstacle: the target is
// the start speed (with a higher one the optimum accelerates, the opposite of the figure), the
// road two 3.5 m lanes, the car 5 m long from 20 m ahead, reaching 0.4 m past the lane centre
// (2.15 m into the lane), with the 0.2 m footprint margin. v_target 3: fig5_obstacle; 8:
// obstacle_accelerate.
BuiltinProblem fig5_road(double v_target) {
  const double obstacle_s0 = 20.0, obstacle_s1 = 25.0, obstacle_reach = 0.4;
  BuiltinProblem b;
  if (v_target == 3.0) {
    b.name = "fig5_obstacle";
    b.description =
        "the paper's Fig. 5: straight road, obstacle in the lane, 3 m/s start and "
        "target, 8 s horizon";
  } else {
    b.name = "obstacle_accelerate";
    b.description = "Fig. 5's road and obstacle, but accelerating from 3 to 8 m/s";
  }
  const double L = 160.0;
  const Polyline2 ref = straight_reference(L);
  b.obstacles = {box_on_straight(obstacle_s0, obstacle_s1, -2.0, obstacle_reach)};
  b.problem = base_problem(
      ref, notched(L, kHalfLane + kLane, {}, true),
      notched(L, -kHalfLane,
              {{obstacle_s0 - kMargin, obstacle_s1 + kMargin, obstacle_reach + kMargin}}, false),
      3.0, v_target);
  b.problem.horizon = 8.0;
  return b;
}

// 6 s cruise at 10 m/s in one lane.
BuiltinProblem cruise_6s() {
  BuiltinProblem b;
  b.name = "cruise_6s";
  b.description = "straight lane, 10 m/s cruise, 6 s horizon";
  const double L = 200.0;
  b.problem = plain_corridor(straight_reference(L), L, kHalfLane, 10.0, 10.0);
  return b;
}

// Narrow passage between parked cars on both sides of a street.
BuiltinProblem narrow_passage() {
  BuiltinProblem b;
  b.name = "narrow_passage";
  b.description = "parked cars on both sides leave a 3.1 m corridor (3.5 m between the cars)";
  const double L = 120.0, half = 3.25;
  const Polyline2 ref = straight_reference(L);
  const Box right_car = box_on_straight(25.0, 30.0, -3.55, -1.75);
  const Box left_car = box_on_straight(28.0, 33.0, 1.75, 3.55);
  b.obstacles = {right_car, left_car};
  b.problem = base_problem(
      ref, notched(L, half, {{28.0 - kMargin, 33.0 + kMargin, 1.75 - kMargin}}, true),
      notched(L, -half, {{25.0 - kMargin, 30.0 + kMargin, -1.75 + kMargin}}, false), 5.0, 6.0);
  return b;
}

// S-curve: 25 m radius left, then right.
BuiltinProblem s_curve() {
  BuiltinProblem b;
  b.name = "s_curve";
  b.description = "S-curve of 25 m radii at 8 m/s";
  const double R = 25.0;
  const Polyline2 ref = make_path(
      {0, 0}, 0.0, {{10.0, 0.0}, {0.5 * kPi * R, 1.0 / R}, {0.5 * kPi * R, -1.0 / R}, {80.0, 0.0}},
      0.5);
  b.problem = plain_corridor(ref, polyline_length(ref), kHalfLane, 8.0, 8.0);
  return b;
}

// U-turn like the paper's Fig. 7.
BuiltinProblem u_turn() {
  BuiltinProblem b;
  b.name = "u_turn";
  b.description = "U-turn of 8 m radius at 4-5 m/s in a 4.4 m wide corridor";
  const double R = 8.0;
  const Polyline2 ref = make_path({0, 0}, 0.0, {{8.0, 0.0}, {kPi * R, 1.0 / R}, {60.0, 0.0}}, 0.5);
  b.problem = plain_corridor(ref, polyline_length(ref), 2.2, 4.0, 5.0);
  return b;
}

// The paper's Fig. 4: a corridor given as a coarse polygon (here of a bend: vertices every 4 m on
// the lane's edges, 0.09 m chord sag outside), so that smoothing and resampling matter.
BuiltinProblem coarse_bend() {
  BuiltinProblem b;
  b.name = "coarse_bend";
  b.description = "90-degree bend of 20 m radius at 6 m/s, lane edges a polygon of 4 m chords";
  const double R = 20.0;
  const Polyline2 ref =
      make_path({0, 0}, 0.0, {{10.0, 0.0}, {0.5 * kPi * R, 1.0 / R}, {60.0, 0.0}}, 0.5);
  const double L = polyline_length(ref);
  b.problem = plain_corridor(ref, L, kHalfLane, 6.0, 6.0);
  b.problem.left = offset_polyline(ref, notched(L, kHalfLane, {}, true), 4.0);
  b.problem.right = offset_polyline(ref, notched(L, -kHalfLane, {}, false), 4.0);
  return b;
}

// Lane change by switching the reference line to the left lane.
BuiltinProblem lane_change() {
  BuiltinProblem b;
  b.name = "lane_change";
  b.description = "two lanes at 15 m/s, reference switched to the left lane";
  const double L = 300.0;
  const Polyline2 ref = straight_reference(L, kLane);
  b.problem = base_problem(ref, notched(L, kHalfLane, {}, true),
                           notched(L, -kHalfLane - kLane, {}, false), 15.0, 15.0);
  b.problem.start.y = 0.0;
  return b;
}

// Start from standstill.
BuiltinProblem standstill_start() {
  BuiltinProblem b;
  b.name = "standstill_start";
  b.description = "start at rest, target 10 m/s";
  const double L = 150.0;
  b.problem = plain_corridor(straight_reference(L), L, kHalfLane, 0.0, 10.0);
  return b;
}

// 25 m/s on a gentle curve.
BuiltinProblem high_speed_curve() {
  BuiltinProblem b;
  b.name = "high_speed_curve";
  b.description = "25 m/s on a 400 m radius curve";
  const double R = 400.0;
  const Polyline2 ref = make_path({0, 0}, 0.0, {{20.0, 0.0}, {300.0, 1.0 / R}, {60.0, 0.0}}, 0.5);
  b.problem = plain_corridor(ref, polyline_length(ref), kHalfLane, 25.0, 25.0);
  return b;
}

// The corridor narrows below the car's width closer than the car can stop.
BuiltinProblem infeasible_narrow() {
  BuiltinProblem b;
  b.name = "infeasible_narrow";
  b.description = "corridor narrows to 2.2 m five metres ahead at 10 m/s";
  const double L = 120.0;
  b.problem =
      base_problem(straight_reference(L), notched(L, kHalfLane, {{8.0, L - 2.0, 1.1}}, true),
                   notched(L, -kHalfLane, {{8.0, L - 2.0, -1.1}}, false), 10.0, 10.0);
  b.feasible = false;
  return b;
}

// Oncoming traffic beside a parked car: wait for it, then pass (issue 8, class 6).
BuiltinProblem yield_oncoming() {
  BuiltinProblem b;
  b.name = "yield_oncoming";
  b.description =
      "a car parked in the lane 35 m ahead while an oncoming car passes it at 9 m/s: slow "
      "down, let it pass, then use its lane";
  const double L = 160.0;
  const Polyline2 ref = straight_reference(L);
  b.obstacles = {box_on_straight(35.0, 40.0, -2.0, 0.2)};
  b.problem = base_problem(
      ref, notched(L, kHalfLane + kLane, {}, true),
      notched(L, -kHalfLane, {{35.0 - kMargin, 40.0 + kMargin, 0.2 + kMargin}}, false), 6.0, 9.0);
  b.problem.moving_obstacles = {
      constant_velocity("oncoming", {75.0, kLane, kPi, 4.6, 1.8}, 9.0, b.problem)};
  return b;
}

}  // namespace

std::vector<BuiltinProblem> builtin_problems() {
  std::vector<BuiltinProblem> all;
  all.push_back(fig5_road(3.0));
  all.push_back(fig5_road(8.0));
  all.push_back(cruise_6s());
  all.push_back(narrow_passage());
  all.push_back(s_curve());
  all.push_back(u_turn());
  all.push_back(coarse_bend());
  all.push_back(lane_change());
  all.push_back(standstill_start());
  all.push_back(high_speed_curve());
  all.push_back(infeasible_narrow());
  all.push_back(yield_oncoming());
  return all;
}

MovingObstacle constant_velocity(const std::string& id, const Box& box, double speed,
                                 const PlanningProblem& p, double margin) {
  MovingObstacle o;
  o.id = id;
  const int n = static_cast<int>(std::lround(p.horizon / p.dt)) + 1;
  for (int i = 0; i < n; ++i) {
    const double d = speed * i * p.dt;
    o.boxes.push_back({box.x + d * std::cos(box.heading), box.y + d * std::sin(box.heading),
                       box.heading, box.length + 2.0 * margin, box.width + 2.0 * margin});
  }
  return o;
}

void advance_obstacles(PlanningProblem& p, int steps) {
  for (MovingObstacle& o : p.moving_obstacles) {
    const int n = static_cast<int>(o.boxes.size());
    if (n < 2 || steps <= 0) continue;
    std::vector<PredictedBox> next(n);
    const PredictedBox& a = o.boxes[n - 2];
    const PredictedBox& z = o.boxes[n - 1];
    for (int i = 0; i < n; ++i) {
      const int src = i + steps;
      if (src < n) {
        next[i] = o.boxes[src];
      } else {  // beyond the old horizon: on at the last step's velocity
        const double k = src - (n - 1);
        next[i] = z;
        next[i].x += k * (z.x - a.x);
        next[i].y += k * (z.y - a.y);
      }
    }
    o.boxes = std::move(next);
  }
}

BuiltinProblem builtin_problem(const std::string& name) {
  for (auto& b : builtin_problems()) {
    if (b.name == name) return b;
  }
  throw std::invalid_argument("unknown built-in problem '" + name + "'");
}

}  // namespace planner
