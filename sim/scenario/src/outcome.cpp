#include "sim/scenario/outcome.hpp"

#include "sim/io/enum_names.hpp"

namespace sim {
namespace {

constexpr EnumName<Outcome> kOutcomeNames[] = {
    {Outcome::kSuccess, "success"},  {Outcome::kCollision, "collision"},
    {Outcome::kOffRoad, "off_road"}, {Outcome::kTimeout, "timeout"},
    {Outcome::kStuck, "stuck"},      {Outcome::kPlannerFailure, "planner_failure"},
    {Outcome::kError, "error"}};

}  // namespace

const char* to_string(Outcome o) { return enum_name(kOutcomeNames, o); }

std::optional<Outcome> outcome_from_string(const std::string& s) {
  return enum_value(kOutcomeNames, s);
}

std::string outcome_names() { return enum_names(kOutcomeNames); }

}  // namespace sim
