#include "draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace sim::draw {

using planner::kPi;

std::vector<cv::Point> to_px(const planner::Polyline2& pts, const View& v) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  for (const auto& p : pts) {
    const cv::Point2d q = v.px(p);
    out.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  }
  return out;
}

void polyline(cv::Mat& img, const planner::Polyline2& pts, const View& v, const cv::Scalar& c,
              int thick) {
  if (pts.size() < 2) return;
  const auto px = to_px(pts, v);
  cv::polylines(img, px, false, c, thick, cv::LINE_AA);
}

void polygon(cv::Mat& img, const planner::Polyline2& pts, const View& v, const cv::Scalar& c) {
  if (pts.size() < 3) return;
  const std::vector<std::vector<cv::Point>> poly = {to_px(pts, v)};
  cv::fillPoly(img, poly, c, cv::LINE_AA);
}

// Both edges of a lane: its centre line offset by half its width (vertex normals averaged).
planner::Polyline2 offset(const planner::Polyline2& p, double d) {
  planner::Polyline2 out;
  const size_t n = p.size();
  for (size_t k = 0; k < n; ++k) {
    const Point2 a = p[k == 0 ? 0 : k - 1], b = p[k + 1 < n ? k + 1 : n - 1];
    double dx = b.x - a.x, dy = b.y - a.y;
    const double l = std::hypot(dx, dy);
    if (l < 1e-9) {
      dx = 1;
      dy = 0;
    } else {
      dx /= l;
      dy /= l;
    }
    out.push_back({p[k].x - d * dy, p[k].y + d * dx});
  }
  return out;
}

void box(cv::Mat& img, const OrientedBox& b, const View& v, const cv::Scalar& fill,
         const cv::Scalar& edge) {
  const auto c = b.corners();
  const planner::Polyline2 pts(c.begin(), c.end());
  polygon(img, pts, v, fill);
  auto px = to_px(pts, v);
  cv::polylines(img, px, true, edge, 1, cv::LINE_AA);
  // A tick at the front shows the heading.
  const Point2 f1 = c[1], f2 = c[2];
  polyline(img, {f1, f2}, v, edge, 2);
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c,
          bool backdrop) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  if (backdrop) {
    cv::rectangle(img, cv::Point(at.x - 3, at.y - sz.height - 3),
                  cv::Point(at.x + sz.width + 3, at.y + base + 1), cv::Scalar(255, 255, 255),
                  cv::FILLED);
  }
  cv::putText(img, s, at, kFont, scale, c, 1, cv::LINE_AA);
}

std::string fmt(double v, int prec) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

// 1, 2 or 5 times a power of ten near x.
double nice(double x) {
  if (!(x > 0)) return 1.0;
  const double e = std::pow(10.0, std::floor(std::log10(x)));
  const double f = x / e;
  return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * e;
}

void scale_bar_and_north(cv::Mat& img, const View& v) {
  const double len = nice(0.2 * v.width / v.px_per_m);
  const int px = static_cast<int>(std::lround(len * v.px_per_m));
  const cv::Point a(20, v.height - 25), b(20 + px, v.height - 25);
  cv::line(img, a, b, cv::Scalar(0, 0, 0), 3);
  cv::line(img, a + cv::Point(0, -6), a + cv::Point(0, 6), cv::Scalar(0, 0, 0), 2);
  cv::line(img, b + cv::Point(0, -6), b + cv::Point(0, 6), cv::Scalar(0, 0, 0), 2);
  text(img, fmt(len, len < 1 ? 1 : 0) + " m", cv::Point(20, v.height - 33), 0.5,
       cv::Scalar(0, 0, 0), false);
  const cv::Point n0(v.width - 30, 60), n1(v.width - 30, 25);
  cv::arrowedLine(img, n0, n1, cv::Scalar(0, 0, 0), 2, cv::LINE_AA, 0, 0.3);
  text(img, "N", cv::Point(v.width - 36, 78), 0.55, cv::Scalar(0, 0, 0), false);
}

void draw_road(cv::Mat& img, const RoadGeometry& road, const View& v) {
  for (const auto& j : road.junctions) polygon(img, j, v, colors::kRoad);
  for (const auto& l : road.lanes) {
    if (l.shape.size() < 2) continue;
    planner::Polyline2 poly = offset(l.shape, 0.5 * l.width);
    const planner::Polyline2 right = offset(l.shape, -0.5 * l.width);
    poly.insert(poly.end(), right.rbegin(), right.rend());
    polygon(img, poly, v, l.passenger ? colors::kRoad : cv::Scalar(220, 225, 225));
  }
  // Lane markings: the edges of every car lane.
  for (const auto& l : road.lanes) {
    if (!l.passenger || l.shape.size() < 2 || l.id.rfind(':', 0) == 0) continue;
    polyline(img, offset(l.shape, 0.5 * l.width), v, cv::Scalar(255, 255, 255), 1);
    polyline(img, offset(l.shape, -0.5 * l.width), v, cv::Scalar(255, 255, 255), 1);
  }
}

}  // namespace sim::draw
