#pragma once
/// @file score.hpp
/// The closed-loop score of a run, in the form nuPlan uses: a product of multipliers (an at-fault
/// collision, leaving the drivable area, no progress: each sets the score to 0) times the
/// weighted mean of sub-scores (progress along the route 5, time to collision within bound 5,
/// speed-limit compliance 4, comfort 2). The metrics are measured from the run's own files
/// (executed trajectory, actors) and the map; the score is a pure function of the metrics.

#include <nlohmann/json.hpp>

#include "sim/render/run_data.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim::campaign {

/// Comfort thresholds (nuPlan's, from its closed-loop metrics).
struct ComfortLimits {
  double lon_acc_min = -4.05;  ///< [m/s^2]
  double lon_acc_max = 2.40;   ///< [m/s^2]
  double lat_acc_max = 4.89;   ///< |v^2 kappa| [m/s^2]
  double jerk_max = 4.13;      ///< |da/dt| [m/s^3]
  double yaw_rate_max = 0.95;  ///< |v kappa| [rad/s]
  double yaw_acc_max = 1.93;   ///< |d(v kappa)/dt| [rad/s^2]
};

struct ComfortMaxima {
  double lon_acc_min = 0, lon_acc_max = 0, lat_acc = 0, jerk = 0, yaw_rate = 0, yaw_acc = 0;
};

struct RunMetrics {
  bool collision = false;       ///< the ego's rectangle touched another vehicle's
  bool off_road = false;        ///< the ego left the drivable surface
  double progress = 0.0;        ///< share of the route from start to goal covered, [0, 1]
  double min_ttc_s = 1e9;       ///< least time to collision at constant velocities (1e9: none)
  double overspeed_mean = 0.0;  ///< mean over time of max(0, v - lane limit) [m/s]
  ComfortMaxima comfort;
};

/// Time-to-collision bound, projection horizon and the overspeed that zeroes speed compliance.
struct ScoreSettings {
  double ttc_bound_s = 0.95;
  double ttc_horizon_s = 1.0;
  double ttc_step_s = 0.1;
  double min_progress = 0.2;    ///< below this share of the route: "no progress"
  double max_overspeed = 2.23;  ///< [m/s] (5 mph)
  double moving_speed = 0.1;    ///< TTC only while the ego moves [m/s]
  ComfortLimits comfort;
};

struct RunScore {
  double no_collision = 1, drivable = 1, making_progress = 1;  ///< multipliers, 0 or 1
  double progress = 0, ttc = 0, speed_limit = 0, comfort = 0;  ///< sub-scores in [0, 1]
  double total = 0;
};

/// The score of a run's metrics (a pure function; see the file comment for the weights).
RunScore score(const RunMetrics& m, const ScoreSettings& s = {});

/// True if every comfort maximum is within its limit.
bool comfortable(const ComfortMaxima& c, const ComfortLimits& l);

/// Comfort maxima of an executed trajectory sampled at a fixed step: longitudinal and lateral
/// acceleration, jerk and yaw acceleration by central differences over `window_s`.
ComfortMaxima comfort_maxima(const std::vector<TimedState>& trajectory, double window_s = 0.1);

/// Least time to a collision between the ego and any vehicle ahead of its rear axle, both moved
/// on at their current speed and heading, over every actor sample while the ego moves.
double min_time_to_collision(const RunData& run, const ScoreSettings& s);

/// Measures a finished run against its scenario and map.
RunMetrics measure_run(const RunData& run, const Scenario& scenario, const RoadNetwork& net,
                       const ScoreSettings& s = {});

nlohmann::json to_json(const RunMetrics& m, const RunScore& sc);

}  // namespace sim::campaign
