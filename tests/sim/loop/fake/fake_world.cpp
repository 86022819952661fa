#include "fake_world.hpp"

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

void FakeWorld::step() {
  ++steps_;
  t_ = steps_ * step_;
}

std::vector<Actor> FakeWorld::actors() {
  std::vector<Actor> out = parked_;
  for (const ScriptedActor& s : scripted_) {
    Actor a = s.start;
    a.box.x += a.speed * t_ * std::cos(a.box.heading);
    a.box.y += a.speed * t_ * std::sin(a.box.heading);
    out.push_back(a);
  }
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
