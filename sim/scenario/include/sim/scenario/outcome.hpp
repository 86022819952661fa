#pragma once
/// @file outcome.hpp
/// How a closed-loop run ends: the outcome and the sentence that says why.

#include <optional>
#include <string>

namespace sim {

enum class Outcome { kSuccess, kCollision, kOffRoad, kTimeout, kStuck, kPlannerFailure, kError };

/// The name in summary.json and scenario files: success, collision, off_road, timeout, stuck,
/// planner_failure, error.
const char* to_string(Outcome o);
/// The outcome named by to_string, or nothing for any other text.
std::optional<Outcome> outcome_from_string(const std::string& s);
/// "success, collision, ... or error", for error messages.
std::string outcome_names();

/// A monitor's finding that ends the run.
struct Verdict {
  Outcome outcome = Outcome::kError;
  std::string reason;
};

}  // namespace sim
