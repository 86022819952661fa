#pragma once
/// @file plots.hpp
/// Plots: the profiles of a trajectory against its limits, and histograms of solve times and
/// iterations.

#include <cmath>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planner/types.hpp"

namespace sim {

/// A time series with its limits for the profile figure.
struct Series {
  std::string name, unit;
  std::vector<double> t, values;
  std::vector<double> t2, values2;  ///< optional second curve (the initial guess)
  double lo = NAN, hi = NAN;        ///< limits drawn in red (NaN: none)
};

/// Panels of time series in a grid (the paper's Fig. 5 profiles).
cv::Mat render_profile(const std::vector<Series>& series, const std::string& title, int width,
                       int height);

/// The eight profiles of a trajectory: heading, curvature, curvature rate, speed, acceleration,
/// jerk, centripetal acceleration and jerk, with the limits (curvature and its rate for `veh`).
std::vector<Series> trajectory_series(const std::vector<double>& t,
                                      const std::vector<planner::State>& s,
                                      const std::vector<planner::Control>& u,
                                      const planner::Limits& limits,
                                      const planner::VehicleParams& veh);

/// Histograms of computation time (with the cutoff marked, if there was one) and of iterations
/// per cycle.
cv::Mat render_histograms(const std::vector<double>& solve_ms,
                          const std::vector<double>& iterations, std::optional<double> cutoff_ms,
                          const std::string& title, int width, int height);

}  // namespace sim
