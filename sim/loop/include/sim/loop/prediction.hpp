#pragma once
/// @file prediction.hpp
/// Where oncoming traffic will be over the planning horizon: each vehicle keeps its speed and its
/// lateral offset from the ego's route and drives against the route's direction. The planner
/// checks the predicted boxes state by state (a vehicle passed need not be avoided before it
/// comes), instead of one box swept over the whole horizon.

#include <vector>

#include "planner/types.hpp"
#include "sim/loop/actor.hpp"
#include "sim/scenario/route_path.hpp"

namespace sim {

/// How the predicted footprints are enlarged around the actor's own box.
struct PredictionMargins {
  double side = 0.3;  ///< on every side [m]
  /// Added before and behind the box per second of prediction (its speed is uncertain) [m/s].
  /// Along a path (predict_along, predict_on_own_path), on a junction's internal lane (a turn),
  /// the box grows only as far as the path stays within 0.25 m of the box's centre line: a long
  /// straight box in a turn reached across its inside into the lane beside (berlin_passable-15).
  double growth = 0.5;
  /// The last state's box also covers where the vehicle drives in this long after the horizon
  /// (along its path, as far as the path stays within 0.25 m of the box's centre line) [s]. A
  /// plan may then not end where oncoming traffic arrives just after it: plans that stopped
  /// beside a parked car in the oncoming lane were feasible until the oncoming car's box reached
  /// them at the horizon's end, too late to stop behind it (berlin_passable-53). 0: none.
  double terminal = 0.0;
  /// The margins of the yield rescue (Replanner), for a cycle that no plan solves with the full
  /// ones: 0.1 m on every side, half the growth, no terminal reach.
  static PredictionMargins tight() { return {0.1, 0.25, 0.0}; }
};

/// The actor at the time of each of n states (t = i dt), driving against the path's direction
/// from arc length s at lateral offset `lateral` (left positive) at its current speed. Where the
/// path turns more than 0.5 rad away from its heading at s (a junction where the route came from
/// another street), and before the path's start, it goes on straight instead.
planner::MovingObstacle predict_oncoming(const RoutePath& path, const Actor& a, double s,
                                         double lateral, int n, double dt,
                                         const PredictionMargins& m);

/// The same along the path's direction (direction +1: same-direction traffic in the lanes beside
/// the ego's) or against it (direction -1, as predict_oncoming).
planner::MovingObstacle predict_along(const RoutePath& path, const Actor& a, double s,
                                      double lateral, int direction, int n, double dt,
                                      const PredictionMargins& m);

/// The actor at the time of each of n states along its own lanes (Actor::path, here `own`) at its
/// current speed, through their turns, keeping its offset from their centre (at most 1 m).
planner::MovingObstacle predict_on_own_path(const RoutePath& own, const Actor& a, int n, double dt,
                                            const PredictionMargins& m);

/// The actor at the time of each of n states, going straight on along its heading at its
/// current speed (crossing traffic at a junction).
planner::MovingObstacle predict_straight(const Actor& a, int n, double dt,
                                         const PredictionMargins& m);

/// A vehicle predicted into the ego's lane behind the ego, in the ego's direction, follows it
/// (SUMO's car-following sees the ego on that lane): from the first box whose centre is within
/// `lane_half` of `route` (projected near `s_hint`), heading within 0.5 rad of the route's, and
/// whose front is behind `s_rear` (the ego's rear bumper now, which it never comes back behind),
/// every box stays where the one before it was (all where the first is one). Predicted on through
/// the ego, a car turning in behind it claimed the place of a ego slowing down to wait
/// (hersfeld_passable-36).
void hold_behind(const RoutePath& route, double s_hint, double s_rear, double lane_half,
                 planner::MovingObstacle* o);

/// Whether every corner of `footprint` lies within its lane of `path` (the lane's half width of
/// the path's centre line, projected near `s_hint`): where traffic that keeps to its own lanes
/// does not come. The yield rescue (Replanner::plan) trusts the predictions with tight margins
/// only for an ego there: one standing with its nose in the oncoming lane at a sharp bend
/// (hersfeld_passable-18) was hit by a car that cut the corner closer than predicted.
bool footprint_in_lane(const RoutePath& path, double s_hint, const OrientedBox& footprint);

}  // namespace sim
