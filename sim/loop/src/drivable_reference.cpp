#include "sim/loop/drivable_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {

namespace {

double menger_curvature(Point2 a, Point2 b, Point2 c) {
  const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double la = std::hypot(b.x - a.x, b.y - a.y), lb = std::hypot(c.x - b.x, c.y - b.y),
               lc = std::hypot(c.x - a.x, c.y - a.y);
  const double den = la * lb * lc;
  return den > 1e-12 ? std::abs(2.0 * cross) / den : 0.0;
}

// Unit tangents of the original samples (central differences; one-sided at the ends).
std::vector<Point2> tangents(const std::vector<Point2>& p) {
  const size_t n = p.size();
  std::vector<Point2> t(n);
  for (size_t i = 0; i < n; ++i) {
    const Point2 a = p[i == 0 ? 0 : i - 1], b = p[i + 1 < n ? i + 1 : n - 1];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    t[i] = l > 1e-12 ? Point2{(b.x - a.x) / l, (b.y - a.y) / l} : Point2{1.0, 0.0};
  }
  return t;
}

// Marks the samples within two of every sample sharper than kappa_max; false if there is none.
bool mark_sharp(const std::vector<Point2>& x, double kappa_max, std::vector<char>& active) {
  const int n = static_cast<int>(x.size());
  std::fill(active.begin(), active.end(), 0);
  bool any = false;
  for (int i = 2; i + 2 < n; ++i) {
    if (menger_curvature(x[i - 2], x[i], x[i + 2]) <= kappa_max) continue;
    any = true;
    for (int j = std::max(1, i - 2); j <= std::min(n - 2, i + 2); ++j) active[j] = 1;
  }
  return any;
}

}  // namespace

double max_curvature(const std::vector<Point2>& points, int span) {
  double k = 0.0;
  for (size_t i = span; i + span < points.size(); ++i)
    k = std::max(k, menger_curvature(points[i - span], points[i], points[i + span]));
  return k;
}

std::vector<Point2> bend_to_curvature(const std::vector<Point2>& points,
                                      const std::vector<double>& room_left,
                                      const std::vector<double>& room_right, double kappa_max,
                                      int max_iterations) {
  const size_t n = points.size();
  if (n < 5) return points;
  const std::vector<Point2> t = tangents(points);
  std::vector<Point2> x = points, next = points;
  std::vector<char> active(n, 0);
  for (int it = 0; it < max_iterations; ++it) {
    if (!mark_sharp(x, kappa_max, active)) break;
    double moved = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) {
      next[i] = x[i];
      if (!active[i]) continue;
      const Point2 mean{0.5 * (x[i - 1].x + x[i + 1].x), 0.5 * (x[i - 1].y + x[i + 1].y)};
      const Point2 want{x[i].x + 0.5 * (mean.x - x[i].x), x[i].y + 0.5 * (mean.y - x[i].y)};
      // The move from the original sample, as long as the room on its side allows.
      const double dx = want.x - points[i].x, dy = want.y - points[i].y;
      const double len = std::hypot(dx, dy);
      const double room = (-dx * t[i].y + dy * t[i].x) >= 0.0 ? room_left[i] : room_right[i];
      const double f = len > room ? room / len : 1.0;
      next[i] = {points[i].x + f * dx, points[i].y + f * dy};
      moved = std::max(moved, std::hypot(next[i].x - x[i].x, next[i].y - x[i].y));
    }
    std::swap(x, next);
    if (moved < 1e-6) break;  // held by the room: as bent as it gets
  }
  return x;
}

DrivableReference::DrivableReference(const RoutePath& path, const RoadReach* reach,
                                     const DrivableReferenceOptions& o)
    : step_(o.step), length_(path.length()), moved_m_(o.moved_m) {
  const int m = std::max(1, static_cast<int>(std::ceil(length_ / step_ - 1e-9)));
  std::vector<Point2> pts;
  std::vector<double> left, right;
  for (int k = 0; k <= m; ++k) {
    const double s = std::min(k * step_, length_);
    s_.push_back(s);
    pts.push_back(path.point_at(s));
    auto room = [&](int side) {
      if (reach == nullptr) return 0.0;
      const double r = reach->least(s - 0.5 * step_, s + 0.5 * step_, side);
      return std::clamp(std::isfinite(r) ? r - o.clearance : o.max_shift, 0.0, o.max_shift);
    };
    left.push_back(room(1));
    right.push_back(room(-1));
  }
  line_ = bend_to_curvature(pts, left, right, o.kappa_max, o.max_iterations);
  arc_.assign(line_.size(), 0.0);
  shift_.assign(line_.size(), 0.0);
  for (size_t k = 0; k < line_.size(); ++k) {
    shift_[k] = std::hypot(line_[k].x - pts[k].x, line_[k].y - pts[k].y);
    if (k > 0)
      arc_[k] = arc_[k - 1] + std::hypot(line_[k].x - line_[k - 1].x, line_[k].y - line_[k - 1].y);
  }
}

bool DrivableReference::moved_within(double s0, double s1) const {
  for (size_t k = 0; k < s_.size(); ++k) {
    if (s_[k] >= s0 - step_ && s_[k] <= s1 + step_ && shift_[k] > moved_m_) return true;
  }
  return false;
}

Point2 DrivableReference::at(double s) const {
  if (line_.empty()) return {0.0, 0.0};
  s = std::clamp(s, 0.0, length_);
  const size_t b =
      std::min(line_.size() - 1,
               static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()));
  if (b == 0) return line_[0];
  const size_t a = b - 1;
  const double f = s_[b] > s_[a] ? std::clamp((s - s_[a]) / (s_[b] - s_[a]), 0.0, 1.0) : 0.0;
  return {line_[a].x + f * (line_[b].x - line_[a].x), line_[a].y + f * (line_[b].y - line_[a].y)};
}

Polyline2 DrivableReference::slice(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, length_);
  s1 = std::clamp(s1, s0, length_);
  Polyline2 out{at(s0)};
  for (size_t k = 0; k < s_.size(); ++k) {
    if (s_[k] > s0 + 1e-6 && s_[k] < s1 - 1e-6) out.push_back(line_[k]);
  }
  out.push_back(at(s1));
  return out;
}

double DrivableReference::arc_at(double s) const {
  if (line_.empty()) return 0.0;
  const Point2 p = at(s);
  s = std::clamp(s, 0.0, length_);
  const size_t b =
      std::min(line_.size() - 1,
               static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()));
  if (b == 0) return 0.0;
  return arc_[b - 1] + std::hypot(p.x - line_[b - 1].x, p.y - line_[b - 1].y);
}

}  // namespace sim
