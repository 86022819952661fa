#pragma once
/// @file scene.hpp
/// One scene drawn off-screen with OpenCV: the road, the corridor, the plan and its guess, the ego
/// and the other vehicles, in a view of the map. Deterministic: the same inputs give the same
/// pixels.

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

}  // namespace sim
