#include "sim/loop/outcome.hpp"

#include <utility>

namespace sim {
namespace {

constexpr std::pair<Outcome, const char*> kOutcomeNames[] = {
    {Outcome::kSuccess, "success"},  {Outcome::kCollision, "collision"},
    {Outcome::kOffRoad, "off_road"}, {Outcome::kTimeout, "timeout"},
    {Outcome::kStuck, "stuck"},      {Outcome::kPlannerFailure, "planner_failure"},
    {Outcome::kError, "error"}};

}  // namespace

const char* to_string(Outcome o) {
  for (const auto& [outcome, name] : kOutcomeNames) {
    if (outcome == o) return name;
  }
  return "?";
}

std::optional<Outcome> outcome_from_string(const std::string& s) {
  for (const auto& [outcome, name] : kOutcomeNames) {
    if (s == name) return outcome;
  }
  return std::nullopt;
}

}  // namespace sim
