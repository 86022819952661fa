#pragma once
/// @file deadline.hpp
/// A wall-clock deadline that the planner's loops check, so that the time budget bounds the whole
/// plan() call (preparation and initial guess too, not only Ipopt).

#include <chrono>

namespace planner {

struct Deadline {
  std::chrono::steady_clock::time_point at = std::chrono::steady_clock::time_point::max();
  bool passed() const { return std::chrono::steady_clock::now() >= at; }
};

}  // namespace planner
