#pragma once
// A World (sim/world.hpp) in memory, for tests of the closed loop without SUMO: the scenario's
// parked cars where the scenario puts them, scripted vehicles that drive straight on at
// constant speed, and a scripted traffic light at an arc length of the ego's route. It records
// what the loop told it.

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/loop/world.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim::fake {

/// A vehicle that is at `start` (footprint centre) at time 0 and drives along its heading at
/// start.speed from then on, except while held (World::hold_traffic): then it brakes at 3 m/s^2
/// to stop with its front bumper at the hold's point (never past it).
struct ScriptedActor {
  Actor start;
  double lost = 0.0;   ///< how far it is behind its unheld self [m]
  double speed = 0.0;  ///< its speed now [m/s]
};

/// A traffic light whose stop line is at arc length `stop_s` of the ego's route; its state is
/// phases[i].second from time phases[i].first on (the first phase from time 0).
struct ScriptedSignal {
  std::string id = "tl0";
  double stop_s = 0.0;                          ///< [m]
  std::vector<std::pair<double, char>> phases;  ///< (from time [s], SUMO link state)
};

class FakeWorld : public World {
 public:
  explicit FakeWorld(double step = 0.1) : step_(step) {}
  void add_actor(const Actor& a) { scripted_.push_back({a, 0.0, a.speed}); }
  void set_signal(const ScriptedSignal& s) { signal_ = s; }

  void start(const Scenario& s, const RoadNetwork& net, const EgoPlacement& ego) override;
  double time() const override { return t_; }
  void set_ego(const EgoPlacement& ego) override { egos_.push_back(ego); }
  void hold_traffic(const std::vector<TrafficHold>& holds) override;
  void step() override;
  std::vector<Actor> actors() override;
  SignalAhead signal_ahead() override;
  void close() override { closed_ = true; }
  std::string version() override { return "fake world"; }

  /// Every placement of the ego the loop reported, the start's first.
  const std::vector<EgoPlacement>& ego_log() const { return egos_; }
  int steps() const { return steps_; }
  bool closed() const { return closed_; }
  /// Every hold the loop asked for, by time.
  const std::vector<std::pair<double, TrafficHold>>& hold_log() const { return hold_log_; }

 private:
  double step_;
  double t_ = 0.0;
  int steps_ = 0;
  bool closed_ = false;
  std::vector<Actor> parked_;
  std::vector<ScriptedActor> scripted_;
  ScriptedSignal signal_;
  std::unique_ptr<RoutePath> route_;
  double front_m_ = 0.0;  ///< the ego's rear axle to its front bumper
  std::vector<EgoPlacement> egos_;
  std::vector<TrafficHold> holds_;
  std::vector<std::pair<double, TrafficHold>> hold_log_;
};

}  // namespace sim::fake
