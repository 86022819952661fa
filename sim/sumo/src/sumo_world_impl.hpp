#pragma once
// The SUMO adapter, written once for libsumo and libtraci (the same static API in two
// namespaces; their headers cannot be included in one translation unit).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/planner.hpp"
#include "sim/loop/corridor_builder.hpp"
#include "sim/sumo/sumo_world.hpp"

namespace sim {
namespace sumo_detail {

using planner::kPi;
inline const char* const kEgo = "ego";

// SUMO: position is the front bumper's middle, angle in degrees clockwise from north.
inline double to_sumo_angle(double heading) {
  double a = 90.0 - heading * 180.0 / kPi;
  a = std::fmod(a, 360.0);
  return a < 0 ? a + 360.0 : a;
}
inline double from_sumo_angle(double deg) { return (90.0 - deg) * kPi / 180.0; }

inline std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// The API is libsumo or libtraci: the same static classes in two namespaces.
template <class Simulation, class Vehicle, class VehicleType, class Route,
          class Exception = libsumo::TraCIException>
class SumoWorldT final : public World {
 public:
  explicit SumoWorldT(const SumoOptions& o) : opt_(o) {}
  ~SumoWorldT() override { close(); }

  void start(const Scenario& s, const RoadNetwork& net, const EgoPlacement& ego) override {
    ensure_sumo_home();
    try {
      Simulation::start(command(s));
      started_ = true;
      add_ego(s);
      add_parked(s, net);
      add_flow_routes(s, net);
      duration_ = s.duration;
      ego_front_ = s.ego.vehicle.wheelbase + s.ego.vehicle.front_overhang();
      ego_length_ = s.ego.vehicle.length;
      set_ego(ego);
      pin_parked();
      // The ego is in the network before any flow departs (the first flows are added at the next
      // step), so that SUMO's insertion respects it: a flow vehicle that would be inserted on top
      // of the ego waits in SUMO's insertion queue until there is room.
      Simulation::step();
      pin_parked();
      clear_stale_further_lanes();
    } catch (const Exception& e) {
      throw std::runtime_error(std::string("SUMO: ") + e.what());
    }
  }

  double time() const override { return started_ ? Simulation::getTime() : 0.0; }

  void set_ego(const EgoPlacement& e) override {
    const planner::State& s = e.state;
    const double front = ego_front_;
    const double fx = s.x + front * std::cos(s.theta), fy = s.y + front * std::sin(s.theta);
    ego_xy_ = {s.x, s.y};
    ego_heading_ = s.theta;
    try {
      // Keep the ego on its route (traffic lights ahead stay known); off the route's lanes,
      // place it freely.
      try {
        Vehicle::moveToXY(kEgo, e.edge, e.lane, fx, fy, to_sumo_angle(s.theta), 1);
      } catch (const Exception&) {
        Vehicle::moveToXY(kEgo, e.edge, e.lane, fx, fy, to_sumo_angle(s.theta), 2);
      }
      refresh_lane_continuations();
      Vehicle::setSpeed(kEgo, s.v);
    } catch (const Exception& ex) {
      throw std::runtime_error(std::string("SUMO: ") + ex.what());
    }
  }

  /// moveToXY can leave SUMO's lane continuations of a lane the ego left behind: placed past a
  /// 0.2 m route edge inside a junction cluster, the ego kept the continuations of that edge and
  /// SUMO 1.15 aborted in MSVehicle::planMoveInternal (`bestLaneConts.size() > 0`). They are
  /// rebuilt whenever the ego arrives on another (normal) lane.
  void refresh_lane_continuations() {
    // getRoadID dereferences the lane of a car not yet inserted; getLaneID returns "" for it.
    std::string lane = Vehicle::getLaneID(kEgo);
    if (lane == ego_lane_ || lane.empty() || lane[0] == ':') return;
    ego_lane_ = std::move(lane);
    Vehicle::updateBestLanes(kEgo);
  }

  /// SUMO 1.15 does not update the lanes behind a car that moveToXY keeps on the same lane
  /// (MSVehicle's "further lanes", those its back still covers): they stay as they were when the
  /// car entered its lane. A lane its back has left keeps listing the car as partly on it, and a
  /// follower that looks at it (the middle one of two or more such lanes, as behind Bad
  /// Hersfeld's 0.2 m edges) aborts SUMO in MSVehicle::getBackPositionOnLane (`assert(false)`;
  /// issue 8: hersfeld_passable-4, -30, -35). While the ego's back may be on the lanes behind
  /// its lane (it was after the last step), it is re-inserted where it stands, which rebuilds
  /// them. moveTo onto the car's own lane only sets its position, so it steps onto the next lane
  /// of its route and back; it keeps its speed and route.
  void clear_stale_further_lanes() {
    std::string lane = Vehicle::getLaneID(kEgo);
    if (lane.empty()) return;  // not inserted yet
    const double pos = Vehicle::getLanePosition(kEgo);
    if (lane == back_lane_ && back_pos_ < ego_length_) {
      const std::vector<std::string> route = Vehicle::getRoute(kEgo);
      const size_t next = static_cast<size_t>(Vehicle::getRouteIndex(kEgo)) + 1;
      if (next < route.size()) {
        try {
          Vehicle::moveTo(kEgo, route[next] + "_0", 0.0);
        } catch (const Exception&) {
          return;  // the ego stays where it is (placed off its route's lanes)
        }
        Vehicle::moveTo(kEgo, lane, pos);
      }
    }
    back_lane_ = std::move(lane);
    back_pos_ = pos;
  }

  void hold_traffic(const std::vector<TrafficHold>& holds) override {
    try {
      for (const std::string& id : held_) {
        const bool still = std::any_of(holds.begin(), holds.end(),
                                       [&](const TrafficHold& h) { return h.id == id; });
        if (!still && vehicle_exists(id)) Vehicle::setSpeed(id, -1.0);  // drives on by itself
      }
      held_.clear();
      for (const TrafficHold& h : holds) {
        if (!vehicle_exists(h.id)) continue;
        Vehicle::setSpeed(h.id, hold_speed(h));
        held_.push_back(h.id);
      }
    } catch (const Exception& e) {
      throw std::runtime_error(std::string("SUMO: ") + e.what());
    }
  }

  void step() override {
    try {
      insert_flows();
      guard_ego();
      Simulation::step();
      pin_parked();
      clear_stale_further_lanes();
    } catch (const Exception& e) {
      throw std::runtime_error(std::string("SUMO: ") + e.what());
    }
  }

  std::vector<Actor> actors() override {
    std::vector<Actor> out;
    try {
      for (const std::string& id : Vehicle::getIDList()) {
        if (id == kEgo) continue;
        const auto p = Vehicle::getPosition(id);
        const double h = from_sumo_angle(Vehicle::getAngle(id));
        const double L = Vehicle::getLength(id), W = Vehicle::getWidth(id);
        Actor a;
        a.id = id;
        a.kind = id.rfind("parked_", 0) == 0 ? Actor::Kind::kParked : Actor::Kind::kTraffic;
        a.box = {p.x - 0.5 * L * std::cos(h), p.y - 0.5 * L * std::sin(h), h, L, W};
        a.speed = Vehicle::getSpeed(id);
        if (a.kind == Actor::Kind::kTraffic) {
          const std::vector<std::string> route = Vehicle::getRoute(id);
          const int index = Vehicle::getRouteIndex(id);
          if (index >= 0 && index < static_cast<int>(route.size()))
            a.route_ahead.assign(route.begin() + index, route.end());
          if (Vehicle::getLaneID(id).rfind(':', 0) != 0) a.lane_index = Vehicle::getLaneIndex(id);
        }
        out.push_back(a);
      }
    } catch (const Exception& e) {
      throw std::runtime_error(std::string("SUMO: ") + e.what());
    }
    return out;
  }

  SignalAhead signal_ahead() override {
    SignalAhead a;
    try {
      const auto tls = Vehicle::getNextTLS(kEgo);
      if (!tls.empty()) {
        a.present = true;
        a.id = tls.front().id;
        a.distance = tls.front().dist;
        a.state = tls.front().state;
      }
    } catch (const Exception&) {
      // The ego is not on a route SUMO knows (it left the road): no signal.
    }
    return a;
  }

  void close() override {
    if (!started_) return;
    started_ = false;
    try {
      Simulation::close();
    } catch (...) {
    }
  }

  std::string version() override {
    try {
      return Simulation::getVersion().second;
    } catch (...) {
      return "unknown";
    }
  }

 private:
  // SUMO's command line for the scenario (its map, step, seed, routes file).
  std::vector<std::string> command(const Scenario& s) const {
    std::vector<std::string> cmd = {opt_.gui ? "sumo-gui" : "sumo",
                                    "-n",
                                    s.map,
                                    "--step-length",
                                    num(opt_.step),
                                    "--seed",
                                    std::to_string(s.seed),
                                    "--no-step-log",
                                    "true",
                                    "--no-warnings",
                                    "true",
                                    "--xml-validation",
                                    "never",
                                    "--collision.action",
                                    "none",
                                    "--time-to-teleport",
                                    "-1",
                                    "--begin",
                                    "0"};
    if (!s.route_file.empty()) {
      cmd.push_back("-r");
      cmd.push_back(s.route_file);
    }
    if (opt_.gui) {
      cmd.push_back("--start");
      cmd.push_back("--quit-on-end");
    }
    return cmd;
  }

  // The ego: its own type, and SUMO does not steer or brake it; and the flows' type.
  void add_ego(const Scenario& s) {
    VehicleType::copy("DEFAULT_VEHTYPE", "ego_type");
    VehicleType::setLength("ego_type", s.ego.vehicle.length);
    VehicleType::setWidth("ego_type", s.ego.vehicle.width);
    VehicleType::setColor("ego_type", libsumo::TraCIColor(40, 90, 220, 255));
    // Every speed a scenario may give (SUMO's default type stops at 55.6 m/s and refuses a
    // faster departure as an error).
    VehicleType::setMaxSpeed("ego_type", planner::kMaxSpeed);
    VehicleType::copy("DEFAULT_VEHTYPE", "flow_type");
    VehicleType::setMaxSpeed("flow_type", planner::kMaxSpeed);
    Route::add("ego_route", s.ego.route);
    Vehicle::add(kEgo, "ego_route", "ego_type", "now", std::to_string(s.ego.start_lane),
                 num(std::max(0.0, s.ego.start_pos)), num(s.ego.start_speed));
    Vehicle::setSpeedMode(kEgo, 0);
    Vehicle::setLaneChangeMode(kEgo, 0);
  }

  // Parked cars stand where the scenario puts them, as stopped vehicles on their lanes.
  void add_parked(const Scenario& s, const RoadNetwork& net) {
    for (const ParkedCar& c : s.parked) {
      const std::string type = c.id + "_type";
      VehicleType::copy("DEFAULT_VEHTYPE", type);
      VehicleType::setLength(type, c.length);
      VehicleType::setWidth(type, c.width);
      VehicleType::setColor(type, libsumo::TraCIColor(120, 120, 120, 255));
      Route::add(c.id + "_route", {c.edge});
      Vehicle::add(c.id, c.id + "_route", type, "now", std::to_string(c.lane),
                   num(std::max(0.0, c.pos)), "0");
      Vehicle::setSpeedMode(c.id, 0);
      Vehicle::setLaneChangeMode(c.id, 0);
      parked_.push_back({c, parked_box(net, c)});
    }
  }

  // The flows' routes, and their state (first departure, entry point); vehicles are added as
  // they depart (insert_flows).
  void add_flow_routes(const Scenario& s, const RoadNetwork& net) {
    for (size_t i = 0; i < s.flows.size(); ++i) {
      Route::add("flow_route_" + std::to_string(i), s.flows[i].route);
      const Flow& fl = s.flows[i];
      const Lane* entry = net.lane(fl.route.front(), fl.lane);
      double h = 0.0;
      const Point2 at = entry != nullptr ? lane_point(*entry, std::max(0.0, fl.pos), 0.0, &h)
                                         : Point2{INFINITY, INFINITY};
      flows_.push_back({fl, fl.begin, 0, at, h});
    }
  }

  struct Parked {
    ParkedCar car;
    OrientedBox box;
  };
  struct FlowState {
    Flow flow;
    double next = 0.0;
    int count = 0;
    Point2 depart;         ///< where its vehicles enter the network
    double heading = 0.0;  ///< their heading there [rad]
  };

  // A flow's vehicle enters at full speed at the start of its first lane; with the ego there
  // (in the middle of passing a parked car on that lane, which SUMO does not see it occupy),
  // it appeared 5 m from the ego at 8 m/s and hit it (issue 8: hersfeld_passable-62). It waits
  // until the ego is kEntryClear from the entry [m]: as far as the corridor builder looks for
  // oncoming traffic beyond its window, so that no car appears where a real one would have been
  // seen coming. At 20 m, oncoming cars appeared 22-36 m ahead of an ego passing a parked car
  // in their lane, closing at 15-19 m/s, where no plan could avoid them (berlin_passable-46,
  // hersfeld_passable-4, -28). A car entering ahead of the ego in its direction drives away
  // from it (the ego follows it, traffic_ahead_behind) and needs only kLeadEntryClear.
  static constexpr double kEntryClear = 60.0;
  static constexpr double kLeadEntryClear = 20.0;

  bool entry_clear(const FlowState& f) const {
    const double dx = f.depart.x - ego_xy_.x, dy = f.depart.y - ego_xy_.y;
    const bool ahead = dx * std::cos(ego_heading_) + dy * std::sin(ego_heading_) > 0.0;
    const bool along = std::cos(f.heading - ego_heading_) > 0.0;
    return std::hypot(dx, dy) >= (ahead && along ? kLeadEntryClear : kEntryClear);
  }

  void insert_flows() {
    const double t = Simulation::getTime();
    for (size_t i = 0; i < flows_.size(); ++i) {
      FlowState& f = flows_[i];
      const bool clear = entry_clear(f);
      while (clear && f.next <= t + 1e-9 && f.next <= f.flow.end && f.next <= duration_) {
        const std::string id = "flow" + std::to_string(i) + "." + std::to_string(f.count++);
        Vehicle::add(id, "flow_route_" + std::to_string(i), "flow_type", "now",
                     std::to_string(f.flow.lane), f.flow.pos >= 0 ? num(f.flow.pos) : "base",
                     num(f.flow.speed));
        // The flow's speed is its vehicles' cruising speed, not only their departure speed.
        Vehicle::setMaxSpeed(id, std::max(0.1, f.flow.speed));
        f.next += f.flow.period;
      }
    }
  }

  // Parked cars keep exactly the pose of the scenario (lateral offset and angle included).
  // moveToXY also inserts a car SUMO has not inserted yet (its lane space is taken by another
  // parked car, which SUMO's insertion would refuse).
  void pin_parked() {
    for (const Parked& p : parked_) {
      const double h = p.box.heading, L = p.box.length;
      Vehicle::moveToXY(p.car.id, p.car.edge, p.car.lane, p.box.x + 0.5 * L * std::cos(h),
                        p.box.y + 0.5 * L * std::sin(h), to_sumo_angle(h), 2);
      Vehicle::setSpeed(p.car.id, 0.0);
    }
  }

  static bool vehicle_exists(const std::string& id) {
    const std::vector<std::string> ids = Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  }

  int traffic_yields() const override { return static_cast<int>(yielded_ever_.size()); }

  /// SUMO 1.15 does not always see the ego it is given by moveToXY: standing at a stop line
  /// (hersfeld_passable-91, t = 68-86 s), the car behind it on its lane had no leader
  /// (getLeader) although the ego's follower was that car (getFollower), and cars beside it
  /// changed into its lane onto it (keepRight) or behind it (speedGain) and drove into it. A
  /// driver does neither, so each step before SUMO's: the car behind the ego on its lane is
  /// slowed to a speed at which it can still stop kFollowGap behind the ego's back braking at
  /// kFollowDecel, and the nearest cars beside it (within kBesideGap) do not change lanes. SUMO
  /// takes over again when the car is no longer behind or beside the ego.
  void guard_ego() {
    std::vector<std::string> capped, kept;
    const auto f = Vehicle::getFollower(kEgo, kFollowSight);
    if (!f.first.empty() && !is_parked(f.first) && !is_held(f.first)) {
      const double gap = f.second + VehicleType::getMinGap(Vehicle::getTypeID(f.first));
      const double v_ego = Vehicle::getSpeed(kEgo);
      const double v_safe =
          std::sqrt(v_ego * v_ego + 2.0 * kFollowDecel * std::max(0.0, gap - kFollowGap));
      if (v_safe < Vehicle::getSpeed(f.first) + kFollowDecel * opt_.step) {
        Vehicle::setSpeed(f.first, v_safe);
        capped.push_back(f.first);
      }
    }
    for (int mode = 0; mode < 4; ++mode) {  // left/right followers, left/right leaders
      for (const auto& n : Vehicle::getNeighbors(kEgo, mode)) {
        if (n.second >= kBesideGap || is_parked(n.first)) continue;
        Vehicle::setLaneChangeMode(n.first, 0);
        kept.push_back(n.first);
      }
    }
    release(capped_, capped, [](const std::string& id) { Vehicle::setSpeed(id, -1.0); });
    release(kept_, kept,
            [](const std::string& id) { Vehicle::setLaneChangeMode(id, kDefaultLaneChange); });
    yielded_ever_.insert(capped.begin(), capped.end());
    yielded_ever_.insert(kept.begin(), kept.end());
    capped_ = std::move(capped);
    kept_ = std::move(kept);
  }

  // Hands the vehicles of `before` that are not in `now` (and still exist) back to SUMO.
  template <class Give>
  void release(const std::vector<std::string>& before, const std::vector<std::string>& now,
               Give give) {
    for (const std::string& id : before) {
      if (std::find(now.begin(), now.end(), id) == now.end() && vehicle_exists(id) && !is_held(id))
        give(id);
    }
  }

  bool is_parked(const std::string& id) const {
    return std::any_of(parked_.begin(), parked_.end(),
                       [&](const Parked& p) { return p.car.id == id; });
  }
  bool is_held(const std::string& id) const {
    return std::find(held_.begin(), held_.end(), id) != held_.end();
  }

  // The speed at which a held vehicle (its front bumper is SUMO's position) stops at the hold's
  // point braking at kHoldDecel, never faster than it may drive.
  static double hold_speed(const TrafficHold& h) {
    constexpr double kHoldDecel = 3.0;  // [m/s^2]
    const auto p = Vehicle::getPosition(h.id);
    const double a = from_sumo_angle(Vehicle::getAngle(h.id));
    const double d = (h.x - p.x) * std::cos(a) + (h.y - p.y) * std::sin(a);
    const double v = std::sqrt(2.0 * kHoldDecel * std::max(0.0, d - 0.2));
    return std::min({v, Vehicle::getAllowedSpeed(h.id), Vehicle::getMaxSpeed(h.id)});
  }

  // guard_ego: how far behind the ego a follower is looked for, the gap it keeps to the ego's
  // back, the deceleration of its safe speed, and how close beside the ego a car keeps its lane
  // [m, m, m/s^2, m (SUMO's gap: bumper to bumper less the minGap)]; SUMO's default lane-change
  // mode.
  static constexpr double kFollowSight = 50.0;
  static constexpr double kFollowGap = 1.0;
  static constexpr double kFollowDecel = 3.0;
  static constexpr double kBesideGap = 5.0;
  static constexpr int kDefaultLaneChange = 0b011001010101;

  SumoOptions opt_;
  std::vector<std::string> held_;       ///< the vehicles held at the last hold_traffic
  std::vector<std::string> capped_;     ///< followers slowed by guard_ego at the last step
  std::vector<std::string> kept_;       ///< cars beside kept in their lanes at the last step
  std::set<std::string> yielded_ever_;  ///< every car guard_ego slowed or kept in its lane
  bool started_ = false;
  std::vector<Parked> parked_;
  std::vector<FlowState> flows_;
  double duration_ = 0.0;
  double ego_front_ = 0.0;
  double ego_length_ = 0.0;
  std::string ego_lane_;               ///< the (normal) lane of the ego's last placement
  double ego_heading_ = 0.0;           ///< [rad]
  Point2 ego_xy_{INFINITY, INFINITY};  ///< the ego's rear axle at its last placement
  std::string back_lane_;              ///< the ego's lane in SUMO after the last step
  double back_pos_ = INFINITY;         ///< its front's position on that lane [m]
};

}  // namespace sumo_detail
}  // namespace sim
