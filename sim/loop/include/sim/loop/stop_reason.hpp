#pragma once
/// @file stop_reason.hpp
/// Why the corridor builder limits the ego's travel (CorridorBuild::max_travel), as a type: the
/// reason, with the numbers that go with it (how far ahead, the turn's radius, the light or lead
/// vehicle), and the one function that writes the sentence the run's files show (`red light J3`,
/// `corridor blocked 12.500000 m ahead by oncoming traffic`).

#include <optional>
#include <string>

namespace sim {

enum class StopReason {
  kNone,               ///< no travel limit
  kBlocked,            ///< the corridor is narrower than the car ahead
  kBlockedByOncoming,  ///< ... narrowed by oncoming traffic (the car waits for it to pass)
  kTightTurn,          ///< a junction turn tighter than the car's turning radius
  kEndOfRoute,
  kBehindLead,  ///< the vehicle ahead in the ego's lane
  kRedLight,
  kYellowLight,
  kCorridorFolds,  ///< the corridor's sides cross ahead
};

/// The reason's name: none, blocked, blocked_by_oncoming, tight_turn, end_of_route, behind_lead,
/// red_light, yellow_light, corridor_folds.
const char* to_string(StopReason r);
/// The reason named by to_string, or nothing for any other text.
std::optional<StopReason> stop_reason_from_string(const std::string& s);

/// A travel limit's reason and its details (those the reason does not use stay at their defaults).
struct TravelStop {
  StopReason reason = StopReason::kNone;
  /// How far ahead of the ego's rear axle the corridor narrows, the turn starts or the sides
  /// cross (kBlocked, kBlockedByOncoming, kTightTurn, kCorridorFolds) [m].
  double distance = 0.0;
  double turn_radius = 0.0;     ///< kTightTurn: the turn's radius [m]
  double turning_radius = 0.0;  ///< kTightTurn: the car's smallest turning radius [m]
  std::string id;               ///< kBehindLead: the lead vehicle; kRed/YellowLight: the light

  /// A reason with no details (kNone, kEndOfRoute).
  static TravelStop of(StopReason reason);
  /// A reason at `distance` ahead (kBlocked, kBlockedByOncoming, kCorridorFolds).
  static TravelStop ahead(StopReason reason, double distance);
  /// A turn of `turn_radius` at `distance` ahead, tighter than the car's `turning_radius`.
  static TravelStop tight_turn(double distance, double turn_radius, double turning_radius);
  /// A reason named by a vehicle or light (kBehindLead, kRedLight, kYellowLight).
  static TravelStop named(StopReason reason, std::string id);
};

/// The sentence for `stop` (empty for kNone): `corridor blocked D m ahead[ by oncoming traffic]`,
/// `turn of radius R m D m ahead, tighter than the car's turning radius Rmin m`, `end of the
/// route`, `behind ID`, `red light ID`, `yellow light ID`, `corridor folds D m ahead`.
std::string sentence(const TravelStop& stop);

}  // namespace sim
