#pragma once
/// @file corridor_builder.hpp
/// Builds the planner's input from the map each cycle: the reference line (centre of the ego's
/// lane along its route, through the junctions' internal lanes), the corridor's left and right
/// boundaries (lane or road edges per the corridor mode) with parked cars' footprints cut out, a
/// limit on travel where the way is blocked or the route ends, and a car-following (IDM) cap on
/// the target speed behind a lead vehicle.

#include <optional>
#include <string>
#include <vector>

#include "sim/io/geometry.hpp"
#include "sim/loop/actor.hpp"
#include "sim/loop/junction_clear.hpp"
#include "sim/loop/line_up.hpp"
#include "sim/loop/road_reach.hpp"
#include "sim/loop/stop_reason.hpp"
#include "sim/loop/world.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

/// Intelligent Driver Model parameters for the lead vehicle.
struct IdmParams {
  double time_headway = 1.2;  ///< T [s]
  double min_gap = 2.5;       ///< s0 [m]
  double accel = 1.5;         ///< a [m/s^2]
  double decel = 2.0;         ///< comfortable b [m/s^2]
  double horizon = 1.0;       ///< the capped target speed is v + a_IDM * horizon [s]
};

/// IDM acceleration behind a lead (gap [m] from front bumper to its rear, speeds [m/s]).
double idm_acceleration(double v, double v_desired, double gap, double v_lead, const IdmParams& p);

struct CorridorRequest {
  const RoadNetwork* net = nullptr;
  const RoutePath* path = nullptr;
  planner::State ego;
  planner::VehicleParams vehicle;
  double s_hint = 0.0;  ///< the ego's arc length on the path last cycle
  CorridorMode mode = CorridorMode::kSameDirection;
  double target_speed = 10.0;
  double horizon = planner::kDefaultHorizon;  ///< [s]
  double dt = planner::kDefaultDt;  ///< the planner's step, for the predicted obstacles [s]
  /// Oncoming traffic as predicted boxes per state (the planner avoids them in time) instead of
  /// a box swept over the horizon and cut out of the corridor.
  bool predict_oncoming = true;
  /// How long after the horizon the last predicted box of oncoming traffic reaches
  /// (PredictionMargins::terminal) [s].
  double oncoming_terminal = 0.0;
  double obstacle_margin = 0.3;  ///< parked footprints inflated by this [m]
  /// Where parked cars block the corridor at obstacle_margin, they are passed with this margin
  /// instead, at most at squeeze_speed, as a careful driver squeezes through a narrow gap
  /// (squeeze.cpp) [m]; < 0 or >= obstacle_margin: never.
  double squeeze_margin = -1.0;
  double squeeze_speed = 5.0;  ///< the target speed while a squeezed car is ahead [m/s]
  /// Parked cars beside an open gap narrower than min_width + squeeze_slack at obstacle_margin
  /// that the reference runs into are squeezed too, unless oncoming traffic is cut out beside
  /// them (then the gap is the traffic's to give) [m]; <= 0: only where the corridor is blocked.
  double squeeze_slack = 0.0;
  /// The parked cars squeezed so far (the last build's CorridorBuild::squeezed; null: none).
  const std::vector<std::string>* squeezed = nullptr;
  double min_width = 3.0;  ///< a corridor narrower than this is blocked [m]
  /// A junction passage tighter than this (RoutePath::turns) is blocked [m]; 0: no check.
  double min_turn_radius = 0.0;
  /// The shortest distance in which the ego can come to rest from its state (min_stopping_
  /// distance): the tapers before parked cars first cut out in this build begin beyond it [m].
  double stop_distance = 0.0;
  /// The actors cut out in the last build (its CorridorBuild::cut; null: every parked car counts
  /// as cut before, and stop_distance is not used).
  const std::vector<std::string>* cut_before = nullptr;
  std::vector<Actor> actors;
  /// The road surface's reach beside `path`; the corridor's sides are clipped to it (null: not
  /// clipped).
  const RoadReach* road_reach = nullptr;
  /// `path`'s stretches inside junctions (junction_spans), for the rule not to stop in one
  /// (limit_before_junction; null: no such rule).
  const std::vector<JunctionSpan>* junctions = nullptr;
  /// The oncoming vehicles held for the ego (the last build's CorridorBuild::holds): each is cut
  /// out where it will stand instead of predicted (null: none).
  const std::vector<TrafficHold>* holds = nullptr;
  /// The car has stood at a limit before a row of parked cars for oncoming traffic for longer
  /// than the loop's patience: the planner judges the pass against the traffic it predicts
  /// (a flow of oncoming cars may never leave the gap the rule asks for).
  bool pass_patience_over = false;
  IdmParams idm;
  /// Next traffic light: distance from the front bumper to its stop line [m] and its state;
  /// distance < 0 for none.
  double signal_distance = -1.0;
  char signal_state = 'G';
  std::string signal_id;
};

struct CorridorBuild {
  Polyline2 reference, left, right;
  double ego_s = 0.0;  ///< rear axle's arc length on the path [m]
  double window_s0 = 0.0, window_s1 = 0.0;
  double max_travel = -1.0;      ///< front bumper limit from the ego's projection [m]; < 0: none
  TravelStop stop;               ///< why there is a travel limit (kNone: none)
  double target_speed = 0.0;     ///< after the IDM cap
  std::string lead_id;           ///< the vehicle ahead in the ego's lane, if any
  double lead_gap = -1.0;        ///< [m]
  std::vector<std::string> cut;  ///< actors cut into the corridor
  /// Oncoming vehicles the planner checks state by state (predict_oncoming), nearest first.
  std::vector<planner::MovingObstacle> moving;
  /// The same vehicles with PredictionMargins::tight(), for the yield rescue.
  std::vector<planner::MovingObstacle> moving_tight;
  /// Oncoming vehicles to hold for the ego while it passes a row of parked cars in their lane
  /// (limit_before_pass).
  std::vector<TrafficHold> holds;
  /// The parked cars passed with CorridorRequest::squeeze_margin: the request's and those that
  /// blocked this build at the full margin.
  std::vector<std::string> squeezed;
  /// Where the reference was moved over to a squeezed gap's middle (line_up.hpp); the loop moves
  /// the drivable reference the same way.
  std::optional<LineUp> line_up;
};

/// Lateral extent of the corridor around a lane's centre line: (left, right) offsets [m].
std::pair<double, double> lane_extent(const RoadNetwork& net, const Lane& lane, CorridorMode mode);

CorridorBuild build_corridor(const CorridorRequest& r);

/// How far the corridor reaches to each side of the route's centre line with no actor on the
/// road (the lanes of r.mode and the junctions' outlines, clipped to r.road_reach), at s = k step
/// for k = 0 .. ceil(length / step) (the last at the route's end): (left, right), both >= 0 [m].
std::vector<std::pair<double, double>> road_extents(const CorridorRequest& r, double step);

}  // namespace sim
