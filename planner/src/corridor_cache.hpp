#pragma once
// The prepared corridor of the last plan() call (private to the planner), reused while the raw
// polylines and the preprocessing options stay the same.

#include <memory>

#include "planner/corridor.hpp"
#include "planner/types.hpp"

namespace planner {

class CorridorCache {
 public:
  /// The corridor of p prepared with `options`: the kept one if p's polylines and the options
  /// are those it was prepared from, else a new one (checked with check_corridor_orientation).
  /// Throws std::invalid_argument for a corridor that cannot be prepared.
  const PreparedCorridor& prepare(const PlanningProblem& p, const CorridorOptions& options);
  /// The options the kept corridor was prepared with.
  const CorridorOptions& options() const { return options_; }

 private:
  Polyline2 reference_, left_, right_;
  CorridorOptions options_;
  std::unique_ptr<PreparedCorridor> corridor_;
};

}  // namespace planner
