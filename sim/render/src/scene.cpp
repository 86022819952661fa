#include "sim/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "draw.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/stats.hpp"

namespace sim {

using namespace draw;  // NOLINT: the drawing helpers of this folder

View View::around(Point2 c, double window_m, int width, int height) {
  View v;
  v.center = c;
  v.width = width;
  v.height = height;
  v.px_per_m = width / std::max(window_m, 1.0);
  return v;
}

View View::fit(double x0, double y0, double x1, double y1, int width, int height, double margin) {
  View v;
  v.width = width;
  v.height = height;
  v.center = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
  const double w = std::max(x1 - x0 + 2 * margin, 1.0), h = std::max(y1 - y0 + 2 * margin, 1.0);
  v.px_per_m = std::min(width / w, height / h);
  return v;
}

cv::Mat render_scene(const SceneInput& s, const View& v) {
  cv::Mat img(v.height, v.width, CV_8UC3, colors::kBackground);
  if (s.road) draw_road(img, *s.road, v);
  for (const ActorSample& a : s.actors) {
    box(img, a.box, v, a.kind == "parked" ? colors::kParked : colors::kTraffic,
        cv::Scalar(60, 60, 60));
  }
  polyline(img, s.reference, v, colors::kReference, 2);
  polyline(img, s.left, v, colors::kLeft, 2);
  polyline(img, s.right, v, colors::kRight, 2);
  auto states_line = [](const std::vector<planner::State>& st) {
    planner::Polyline2 p;
    for (const auto& x : st) p.push_back({x.x, x.y});
    return p;
  };
  polyline(img, states_line(s.guess), v, colors::kGuess, 2);
  if (s.has_ego) {
    box(img, footprint(s.ego, s.vehicle), v, cv::Scalar(255, 255, 255), colors::kEgo);
    for (double o : s.circles.offsets) {
      const cv::Point2d c =
          v.px({s.ego.x + o * std::cos(s.ego.theta), s.ego.y + o * std::sin(s.ego.theta)});
      cv::circle(img, cv::Point(std::lround(c.x), std::lround(c.y)),
                 static_cast<int>(std::lround(s.circles.radius * v.px_per_m)), colors::kCircles, 1,
                 cv::LINE_AA);
    }
  }
  polyline(img, states_line(s.plan), v, colors::kPlan, 2);
  for (const auto& x : s.plan) {
    const cv::Point2d c = v.px({x.x, x.y});
    cv::circle(img, cv::Point(std::lround(c.x), std::lround(c.y)), 2, colors::kPlan, cv::FILLED,
               cv::LINE_AA);
  }
  scale_bar_and_north(img, v);
  int y = 22;
  for (const auto& line : s.caption) {
    text(img, line, cv::Point(10, y), 0.55, cv::Scalar(0, 0, 0), true);
    y += 22;
  }
  return img;
}

}  // namespace sim
