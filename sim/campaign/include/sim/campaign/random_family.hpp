#pragma once
/// @file random_family.hpp
/// Random scenario families: a campaign entry that draws whole scenarios from a seed on a map (a
/// random drivable route, cars parked at the curb along it, traffic behind and oncoming, start
/// and target speeds). A draw is the text of an ordinary scenario file (sim::load_scenario), so
/// it can be re-run and debugged alone. Its expected outcome follows from the geometry (see the
/// README, "Random scenario families"): `passable` families keep only parked cars that leave a
/// gap the paper's two collision circles can pass (kFamilyCircles; the closed loop runs with four,
/// which pass narrower gaps still) and routes whose turns the car can make; `narrow` families draw
/// gaps between the car's width and that, which a careful driver still passes.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <random>
#include <string>

#include "planner/types.hpp"
#include "sim/io/loop_settings.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/route_path.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim {

/// A closed interval [min, max] to draw uniformly from (min == max: a constant).
struct Range {
  double min = 0.0;
  double max = 0.0;
};

/// A flow of traffic drawn per scenario, or none.
struct TrafficDraw {
  bool enabled = false;
  Range period{4.0, 10.0};  ///< [s] between insertions
  Range speed{6.0, 11.0};   ///< [m/s]
};

enum class GapClass { kPassable, kNarrow };

struct RandomFamily {
  std::string name = "random";
  std::string map;                        ///< network path, resolved
  Range route_length{150.0, 300.0};       ///< from the ego's start to the goal [m]
  Range parked_density{1.0, 3.0};         ///< parked cars per 100 m of route
  Range parked_length{4.2, 5.2};          ///< [m]
  Range parked_width{1.7, 1.95};          ///< [m]
  Range parked_lateral_offset{0.0, 0.3};  ///< curb to the car's near side [m], + into the lane
  Range parked_angle_deg{-4.0, 4.0};      ///< to the lane direction, + nose to the left [deg]
  GapClass gap = GapClass::kPassable;
  CorridorMode corridor = CorridorMode::kWholeRoad;
  TrafficDraw behind, oncoming;
  Range start_speed{0.0, 6.0};    ///< [m/s]
  Range target_speed{6.0, 10.0};  ///< [m/s]
  /// duration = duration_plus_s + duration_factor * route length (start to goal) / target speed
  /// + the longest red of every light on the route (route_signal_wait) [s]
  double duration_factor = 2.5;
  double duration_plus_s = 20.0;
  double obstacle_margin = LoopSettings{}.obstacle_margin;  ///< written as loop.obstacle_margin [m]
  planner::VehicleParams vehicle;                  ///< the planner's default vehicle unless given
  double steer_max = planner::Limits{}.steer_max;  ///< [rad]; sets the minimum turning radius
  int max_attempts = 200;                          ///< draws tried before giving up
};

/// Parses one family entry (a mapping). `map` is resolved relative to `base_dir`. Unknown keys,
/// bad ranges (min > max, not finite, out of plausible bounds) and a missing map throw
/// InputError(file, where + ".field", what was expected).
RandomFamily parse_random_family(const YAML::Node& node, const std::string& file,
                                 const std::string& where, const std::string& base_dir);

/// Reads a file whose root is one family entry (map relative to the file).
RandomFamily load_random_family(const std::string& path);

/// One drawn scenario.
struct DrawnScenario {
  std::string yaml;    ///< the scenario file's text
  std::string expect;  ///< the expected outcome written into it
  std::string note;    ///< what was drawn, and why the outcome is expected (one line)
  int attempts = 0;    ///< draws tried (1 = the first was kept)
};

/// The circles the families' thresholds are drawn for: the paper's two. Kept at two when the closed
/// loop moved to four, so that a seed draws the same scenario as before and campaigns compare run
/// by run across revisions; four circles pass every gap two pass.
inline constexpr int kFamilyCircles = 2;

/// The width a parked car must leave free for kFamilyCircles collision circles to pass: the
/// circles' diameter plus twice the obstacle margin [m].
double passable_gap(const planner::VehicleParams& veh, double obstacle_margin);
/// The narrowest gap of a `narrow` family: the car's width plus twice the margin [m].
double narrow_gap(const planner::VehicleParams& veh, double obstacle_margin);
/// The smallest radius the car can drive: wheelbase / tan(steer_max) [m].
double min_turning_radius(const planner::VehicleParams& veh, double steer_max);

/// The fastest a careful driver would start at `s_start` along `path`: a speed from which it
/// slows at 1.5 m/s^2 to the speed of 1.5 m/s^2 lateral acceleration in every turn ahead
/// (v^2 <= 1.5 R + 3 d for a turn of radius R whose internal lanes begin d ahead; 0 inside it).
/// A drawn start speed is capped to it: a car drawn at 5.9 m/s on the first metre of a turn of
/// 14.6 m cannot follow it (hersfeld_passable-12), and no driver would arrive so fast.
double approach_speed(const RoutePath& path, double s_start);

/// Draws one scenario of family `f` on `net` (loaded from f.map) from `seed`; the same seed
/// gives byte-identical text on any platform. `map_ref` is written as the scenario's `map:`
/// (relative to where the file will be written), `name` as its name ([a-z0-9_-]+). Throws
/// std::runtime_error naming the family if no acceptable draw is found within f.max_attempts.
DrawnScenario draw_scenario(const RandomFamily& f, const RoadNetwork& net, std::uint64_t seed,
                            const std::string& map_ref, const std::string& name);

/// A uniform double in [0, 1) from one output of the generator (53 high bits), the same on any
/// platform (std::uniform_real_distribution is implementation-defined).
double unit_uniform(std::mt19937_64& g);

}  // namespace sim
