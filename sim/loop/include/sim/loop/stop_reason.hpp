#pragma once
/// @file stop_reason.hpp
/// Why the corridor builder limits the ego's travel (CorridorBuild::max_travel), as a type. The
/// builder writes a sentence (`red light J3`, `corridor blocked 12.5 m ahead by oncoming
/// traffic`); stop_reason_of maps it onto the enum, in this one place.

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
  kOther,          ///< a sentence this table does not know
};

/// The start of the builder's sentence for each reason (`corridor blocked`, `red light`, ...;
/// `none` and `other` for the two without one).
const char* to_string(StopReason r);

/// The reason a CorridorBuild::stop_reason sentence gives (kNone for an empty one).
StopReason stop_reason_of(const std::string& sentence);

}  // namespace sim
