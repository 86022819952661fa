#include "fake_world.hpp"

#include <algorithm>
#include <cmath>

#include "sim/loop/corridor_builder.hpp"

namespace sim::fake {

void FakeWorld::start(const Scenario& s, const RoadNetwork& net, const EgoPlacement& ego) {
  t_ = 0.0;
  steps_ = 0;
  closed_ = false;
  parked_.clear();
  for (const ParkedCar& c : s.parked) {
    Actor a;
    a.id = c.id;
    a.kind = ActorKind::kParked;
    a.box = parked_box(net, c);
    parked_.push_back(a);
  }
  route_ =
      std::make_unique<RoutePath>(RoutePath::build(net, s.ego.route, s.ego.start_lane, s.file));
  front_m_ = s.ego.vehicle.wheelbase + s.ego.vehicle.front_overhang();
  egos_ = {ego};
}

void FakeWorld::hold_traffic(const std::vector<TrafficHold>& holds) {
  holds_ = holds;
  for (const TrafficHold& h : holds) hold_log_.push_back({t_, h});
}

namespace {

Actor now_of(const ScriptedActor& s, double t) {
  Actor a = s.start;
  const double d = a.speed * t - s.lost;
  a.box.x += d * std::cos(a.box.heading);
  a.box.y += d * std::sin(a.box.heading);
  a.speed = s.speed;
  return a;
}

}  // namespace

void FakeWorld::step() {
  const double t0 = t_;
  ++steps_;
  t_ = steps_ * step_;
  for (ScriptedActor& s : scripted_) {
    const auto h = std::find_if(holds_.begin(), holds_.end(),
                                [&](const TrafficHold& x) { return x.id == s.start.id; });
    s.speed = s.start.speed;
    if (h == holds_.end()) continue;
    const Actor a = now_of(s, t0);
    const double c = std::cos(a.box.heading), sn = std::sin(a.box.heading);
    const double front_x = a.box.x + 0.5 * a.box.length * c,
                 front_y = a.box.y + 0.5 * a.box.length * sn;
    const double d = (h->x - front_x) * c + (h->y - front_y) * sn;
    const double dt = t_ - t0;  // no further than the point within the step
    s.speed =
        std::min({s.start.speed, std::sqrt(2.0 * 3.0 * std::max(0.0, d)), std::max(0.0, d) / dt});
    s.lost += (s.start.speed - s.speed) * (t_ - t0);
  }
}

std::vector<Actor> FakeWorld::actors() {
  std::vector<Actor> out = parked_;
  for (const ScriptedActor& s : scripted_) out.push_back(now_of(s, t_));
  return out;
}

SignalAhead FakeWorld::signal_ahead() {
  SignalAhead a;
  if (signal_.phases.empty() || route_ == nullptr || egos_.empty()) return a;
  const planner::State& e = egos_.back().state;
  const double s_front = route_->project_near({e.x, e.y}, 0.0, 1e9, 1e9).s + front_m_;
  if (s_front > signal_.stop_s) return a;  // passed it
  a.present = true;
  a.id = signal_.id;
  a.distance = signal_.stop_s - s_front;
  for (const auto& [from, state] : signal_.phases) {
    if (t_ >= from - 1e-9) a.state = state;
  }
  return a;
}

}  // namespace sim::fake
