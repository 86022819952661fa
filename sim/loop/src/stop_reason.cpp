#include "sim/loop/stop_reason.hpp"

#include <utility>

namespace sim {
namespace {

// The sentences of corridor_builder.cpp start with these (the first match wins: the oncoming
// variant is recognised by its ending below).
constexpr std::pair<StopReason, const char*> kPrefixes[] = {
    {StopReason::kBlocked, "corridor blocked"},    {StopReason::kTightTurn, "turn of radius"},
    {StopReason::kEndOfRoute, "end of the route"}, {StopReason::kBehindLead, "behind"},
    {StopReason::kRedLight, "red light"},          {StopReason::kYellowLight, "yellow light"},
    {StopReason::kCorridorFolds, "corridor folds"}};
constexpr const char* kOncoming = " by oncoming traffic";

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kBlockedByOncoming:
      return "corridor blocked by oncoming traffic";
    case StopReason::kOther:
      return "other";
    default:
      break;
  }
  for (const auto& [reason, prefix] : kPrefixes) {
    if (reason == r) return prefix;
  }
  return "other";
}

StopReason stop_reason_of(const std::string& sentence) {
  if (sentence.empty()) return StopReason::kNone;
  for (const auto& [reason, prefix] : kPrefixes) {
    if (!starts_with(sentence, prefix)) continue;
    if (reason == StopReason::kBlocked && ends_with(sentence, kOncoming))
      return StopReason::kBlockedByOncoming;
    return reason;
  }
  return StopReason::kOther;
}

}  // namespace sim
