#pragma once
/// @file world.hpp
/// What the closed loop needs from a traffic simulation, in the project's own value types. The
/// SUMO adapter (sumo_world.hpp) implements it over libsumo (in-process) or libtraci (a separate
/// sumo / sumo-gui process); tests implement it with a small fake.

#include <string>
#include <vector>

#include "sim/loop/actor.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

/// Where the ego is in the network, for the simulation's lane mapping.
struct EgoPlacement {
  planner::State state;  ///< rear-axle centre
  std::string edge;      ///< edge the corridor builder says it is on
  int lane = 0;
};

/// The next traffic light on the ego's route.
struct SignalAhead {
  bool present = false;
  std::string id;
  double distance = 0.0;  ///< from the ego's front bumper to the stop line [m]
  char state = 'G';  ///< SUMO's link state: r/R red, y/Y yellow, g/G green, o/O off, u red-yellow
};

/// An oncoming vehicle asked to wait for the ego: it stops with its front bumper at (x, y)
/// (issue 8: oncoming traffic lets an ego through that is already passing parked cars in its
/// lane, as a driver does who sees a car in his lane).
struct TrafficHold {
  std::string id;
  double x = 0.0, y = 0.0;
};

class World {
 public:
  virtual ~World() = default;
  /// Loads the network and traffic, places the parked cars and the ego. Throws std::runtime_error
  /// with the simulator's message on failure.
  virtual void start(const Scenario& s, const RoadNetwork& net, const EgoPlacement& ego) = 0;
  /// Simulated time [s].
  virtual double time() const = 0;
  /// Puts the ego at its new pose (other traffic reacts to it).
  virtual void set_ego(const EgoPlacement& ego) = 0;
  /// The vehicles to hold from now on (each until it is no longer listed); others drive on.
  virtual void hold_traffic(const std::vector<TrafficHold>& holds) = 0;
  /// Advances by one period.
  virtual void step() = 0;
  /// How many vehicles the simulation's own guard has kept from driving into the ego so far
  /// (slowed behind it or kept in their lanes beside it); 0 where there is none.
  virtual int traffic_yields() const { return 0; }
  /// Every other vehicle, footprint centre and heading in radians counter-clockwise from +x.
  virtual std::vector<Actor> actors() = 0;
  /// The next traffic light on the ego's route (present = false if none).
  virtual SignalAhead signal_ahead() = 0;
  virtual void close() = 0;
  /// Simulator name and version, for the run's provenance.
  virtual std::string version() = 0;
};

}  // namespace sim
