#pragma once
/// @file render.hpp
/// Off-screen images of scenes, runs, profiles and histograms, drawn with OpenCV (no display).
/// Rendering is deterministic: the same inputs give the same pixels.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/render/run_data.hpp"

namespace sim {

/// Map frame to pixels: a fixed scale, a centre, an image size. y points up in the map.
struct View {
  Point2 center;
  double px_per_m = 10.0;
  int width = 1000, height = 700;
  cv::Point2d px(Point2 p) const {
    return {(p.x - center.x) * px_per_m + 0.5 * width, 0.5 * height - (p.y - center.y) * px_per_m};
  }
  /// A window of `window_m` metres across, centred at c.
  static View around(Point2 c, double window_m, int width, int height);
  /// The box [x0, x1] x [y0, y1] with a margin, at the largest scale that fits.
  static View fit(double x0, double y0, double x1, double y1, int width, int height,
                  double margin_m);
};

/// The paper's colours (BGR).
namespace colors {
const cv::Scalar kReference(0, 0, 230);  ///< red
const cv::Scalar kLeft(0, 210, 255);     ///< yellow
const cv::Scalar kRight(0, 170, 0);      ///< green
const cv::Scalar kPlan(140, 40, 0);      ///< dark blue
const cv::Scalar kGuess(245, 190, 110);  ///< light blue
const cv::Scalar kEgo(40, 40, 40);
const cv::Scalar kCircles(200, 0, 200);  ///< magenta
const cv::Scalar kParked(150, 150, 150);
const cv::Scalar kTraffic(0, 140, 255);  ///< orange
const cv::Scalar kRoad(205, 205, 205);
const cv::Scalar kBackground(236, 243, 236);
}  // namespace colors

struct SceneInput {
  const RoadGeometry* road = nullptr;
  planner::Polyline2 reference, left, right;  ///< the corridor as the optimizer used it
  std::vector<planner::State> plan, guess;
  bool has_ego = false;
  planner::State ego;
  planner::VehicleParams vehicle;
  planner::CollisionCircles circles;
  std::vector<ActorSample> actors;
  std::vector<std::string> caption;
};

cv::Mat render_scene(const SceneInput& s, const View& v);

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

/// Histograms of computation time (with the cutoff marked) and of iterations per cycle.
cv::Mat render_histograms(const std::vector<double>& solve_ms,
                          const std::vector<double>& iterations, double cutoff_ms,
                          const std::string& title, int width, int height);

/// The whole run: map around the route, the executed path coloured by speed (with a colour
/// bar), parked cars, where the planner failed or fell back, the collision spot.
cv::Mat render_overview(const RunData& run, const View& v);

/// The scene of one cycle of a run (corridor re-smoothed as the planner does).
SceneInput cycle_scene(const RunData& run, int cycle);

struct RenderOptions {
  double window_m = 60.0;  ///< view across, following the ego; <= 0: the whole route
  int width = 1000, height = 700;
  double px_per_m = 0.0;    ///< if > 0 overrides window_m (same scale for every image of a run)
  std::vector<int> cycles;  ///< scene images of these cycles (empty: a few chosen ones)
  bool video = false;
};

/// Writes images/ (overview.png, profile_run.png, latency_hist.png, cycle_NNNN.png,
/// profile_cycle_NNNN.png) and, with video, video.avi into the run's folder. Returns the files.
std::vector<std::string> render_run(const RunData& run, const RenderOptions& o);

}  // namespace sim
