#include "sim/campaign/score.hpp"

#include <algorithm>
#include <cmath>

#include "sim/io/geometry.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim::campaign {

bool comfortable(const ComfortMaxima& c, const ComfortLimits& l) {
  return c.lon_acc_min >= l.lon_acc_min && c.lon_acc_max <= l.lon_acc_max &&
         c.lat_acc <= l.lat_acc_max && c.jerk <= l.jerk_max && c.yaw_rate <= l.yaw_rate_max &&
         c.yaw_acc <= l.yaw_acc_max;
}

RunScore score(const RunMetrics& m, const ScoreSettings& s) {
  RunScore r;
  r.no_collision = m.collision ? 0.0 : 1.0;
  r.drivable = m.off_road ? 0.0 : 1.0;
  r.making_progress = m.progress >= s.min_progress ? 1.0 : 0.0;
  r.progress = std::clamp(m.progress, 0.0, 1.0);
  r.ttc = m.min_ttc_s >= s.ttc_bound_s ? 1.0 : 0.0;
  r.speed_limit = std::max(0.0, 1.0 - m.overspeed_mean / s.max_overspeed);
  r.comfort = comfortable(m.comfort, s.comfort) ? 1.0 : 0.0;
  const double weighted =
      (5.0 * r.progress + 5.0 * r.ttc + 4.0 * r.speed_limit + 2.0 * r.comfort) / 16.0;
  r.total = r.no_collision * r.drivable * r.making_progress * weighted;
  return r;
}

ComfortMaxima comfort_maxima(const std::vector<TimedState>& tr, double window_s) {
  ComfortMaxima c;
  if (tr.empty()) return c;
  const double step = tr.size() > 1 ? (tr.back().t - tr.front().t) / (tr.size() - 1) : 1.0;
  const int h = std::max(1, static_cast<int>(std::lround(window_s / 2.0 / step)));
  const int n = static_cast<int>(tr.size());
  auto yaw_rate = [&](int i) { return tr[i].s.v * tr[i].s.kappa; };
  for (int i = 0; i < n; ++i) {
    const auto& s = tr[i].s;
    c.lon_acc_min = std::min(c.lon_acc_min, s.a);
    c.lon_acc_max = std::max(c.lon_acc_max, s.a);
    c.lat_acc = std::max(c.lat_acc, std::abs(s.v * s.v * s.kappa));
    c.yaw_rate = std::max(c.yaw_rate, std::abs(yaw_rate(i)));
    const int lo = std::max(0, i - h), hi = std::min(n - 1, i + h);
    const double dt = tr[hi].t - tr[lo].t;
    if (dt <= 0) continue;
    c.jerk = std::max(c.jerk, std::abs(tr[hi].s.a - tr[lo].s.a) / dt);
    c.yaw_acc = std::max(c.yaw_acc, std::abs(yaw_rate(hi) - yaw_rate(lo)) / dt);
  }
  return c;
}

namespace {

OrientedBox moved(const OrientedBox& b, double speed, double tau) {
  OrientedBox m = b;
  m.x += speed * tau * std::cos(b.heading);
  m.y += speed * tau * std::sin(b.heading);
  return m;
}

bool ahead(const OrientedBox& other, const planner::State& ego) {
  return (other.x - ego.x) * std::cos(ego.theta) + (other.y - ego.y) * std::sin(ego.theta) > 0.0;
}

}  // namespace

double min_time_to_collision(const RunData& run, const ScoreSettings& s) {
  double best = 1e9;
  for (size_t k = 0; k < run.actor_times.size(); ++k) {
    const planner::State ego = run.ego_at(run.actor_times[k]);
    if (ego.v < s.moving_speed) continue;
    const OrientedBox ego_box = footprint(ego, run.vehicle);
    for (const auto& a : run.actors[k]) {
      if (!ahead(a.box, ego)) continue;
      for (double tau = 0.0; tau <= s.ttc_horizon_s + 1e-9 && tau < best; tau += s.ttc_step_s) {
        if (overlap(moved(ego_box, ego.v, tau), moved(a.box, a.speed, tau))) {
          best = std::min(best, tau);
          break;
        }
      }
    }
  }
  return best;
}

namespace {

// Share of the route covered and the mean overspeed against the limits of the lanes driven on.
void measure_route(const RunData& run, const Scenario& sc, const RoadNetwork& net, RunMetrics* m) {
  const RoutePath path = RoutePath::build(net, sc.ego.route, sc.ego.start_lane, sc.file);
  const double s0 = std::max(0.0, path.s_of(sc.ego.route.front(), sc.ego.start_pos));
  const double s_goal = path.s_of(sc.ego.goal_edge, sc.ego.goal_pos);
  double s = s0, over = 0.0, far = s0;
  for (const auto& ts : run.trajectory) {
    const auto pr = path.project_near({ts.s.x, ts.s.y}, s, 5.0, 10.0);
    s = pr.s;
    far = std::max(far, s);
    const Lane* lane = path.pieces()[path.piece_at(s)].lane;
    over += std::max(0.0, ts.s.v - lane->speed);
  }
  m->overspeed_mean = run.trajectory.empty() ? 0.0 : over / run.trajectory.size();
  m->progress = s_goal > s0 ? std::clamp((far - s0) / (s_goal - s0), 0.0, 1.0) : 1.0;
}

}  // namespace

RunMetrics measure_run(const RunData& run, const Scenario& sc, const RoadNetwork& net,
                       const ScoreSettings& s) {
  RunMetrics m;
  const std::string outcome = run.summary.value("outcome", "");
  m.collision = outcome == "collision" ||
                (run.summary.contains("collisions") && !run.summary["collisions"].empty());
  m.off_road = outcome == "off_road";
  measure_route(run, sc, net, &m);
  if (outcome == "success") m.progress = 1.0;  // the goal counts within its tolerance
  m.min_ttc_s = min_time_to_collision(run, s);
  m.comfort = comfort_maxima(run.trajectory);
  return m;
}

nlohmann::json to_json(const RunMetrics& m, const RunScore& sc) {
  const auto& c = m.comfort;
  return {
      {"score", sc.total},
      {"multipliers",
       {{"no_collision", sc.no_collision},
        {"drivable_area", sc.drivable},
        {"making_progress", sc.making_progress}}},
      {"sub_scores",
       {{"progress", sc.progress},
        {"ttc_within_bound", sc.ttc},
        {"speed_limit", sc.speed_limit},
        {"comfort", sc.comfort}}},
      {"metrics",
       {{"progress", m.progress},
        {"min_ttc_s", m.min_ttc_s >= 1e9 ? nlohmann::json(nullptr) : nlohmann::json(m.min_ttc_s)},
        {"overspeed_mean", m.overspeed_mean},
        {"lon_acc_min", c.lon_acc_min},
        {"lon_acc_max", c.lon_acc_max},
        {"lat_acc_max", c.lat_acc},
        {"jerk_max", c.jerk},
        {"yaw_rate_max", c.yaw_rate},
        {"yaw_acc_max", c.yaw_acc}}}};
}

}  // namespace sim::campaign
