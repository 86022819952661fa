#include "sim/loop/stop_reason.hpp"

#include <sstream>
#include <utility>

#include "sim/io/enum_names.hpp"

namespace sim {
namespace {

constexpr EnumName<StopReason> kStopReasonNames[] = {
    {StopReason::kNone, "none"},
    {StopReason::kBlocked, "blocked"},
    {StopReason::kBlockedByOncoming, "blocked_by_oncoming"},
    {StopReason::kTightTurn, "tight_turn"},
    {StopReason::kEndOfRoute, "end_of_route"},
    {StopReason::kBehindLead, "behind_lead"},
    {StopReason::kRedLight, "red_light"},
    {StopReason::kYellowLight, "yellow_light"},
    {StopReason::kCorridorFolds, "corridor_folds"}};

}  // namespace

const char* to_string(StopReason r) { return enum_name(kStopReasonNames, r); }

std::optional<StopReason> stop_reason_from_string(const std::string& s) {
  return enum_value(kStopReasonNames, s);
}

TravelStop TravelStop::of(StopReason reason) {
  TravelStop s;
  s.reason = reason;
  return s;
}

TravelStop TravelStop::ahead(StopReason reason, double distance) {
  TravelStop s = of(reason);
  s.distance = distance;
  return s;
}

TravelStop TravelStop::tight_turn(double distance, double turn_radius, double turning_radius) {
  TravelStop s = ahead(StopReason::kTightTurn, distance);
  s.turn_radius = turn_radius;
  s.turning_radius = turning_radius;
  return s;
}

TravelStop TravelStop::named(StopReason reason, std::string id) {
  TravelStop s = of(reason);
  s.id = std::move(id);
  return s;
}

std::string sentence(const TravelStop& stop) {
  switch (stop.reason) {
    case StopReason::kNone:
      return "";
    case StopReason::kBlocked:
      return "corridor blocked " + std::to_string(stop.distance) + " m ahead";
    case StopReason::kBlockedByOncoming:
      return "corridor blocked " + std::to_string(stop.distance) + " m ahead by oncoming traffic";
    case StopReason::kTightTurn: {
      std::ostringstream os;
      os << "turn of radius " << stop.turn_radius << " m " << stop.distance
         << " m ahead, tighter than the car's turning radius " << stop.turning_radius << " m";
      return os.str();
    }
    case StopReason::kEndOfRoute:
      return "end of the route";
    case StopReason::kBehindLead:
      return "behind " + stop.id;
    case StopReason::kRedLight:
      return "red light " + stop.id;
    case StopReason::kYellowLight:
      return "yellow light " + stop.id;
    case StopReason::kCorridorFolds:
      return "corridor folds " + std::to_string(stop.distance) + " m ahead";
  }
  return "";
}

}  // namespace sim
