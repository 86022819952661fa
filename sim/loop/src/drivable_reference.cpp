#include "sim/loop/drivable_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {

DrivableReference::DrivableReference(const RoutePath& path,
                                     const std::vector<std::pair<double, double>>& extents,
                                     const DrivableReferenceOptions& o)
    : step_(o.step), length_(path.length()), moved_m_(o.moved_m) {
  const int m = std::max(1, static_cast<int>(std::ceil(length_ / step_ - 1e-9)));
  std::vector<Point2> pts;
  std::vector<double> left, right;
  for (int k = 0; k <= m; ++k) {
    const double s = std::min(k * step_, length_);
    pts.push_back(path.point_at(s));
    const auto e = k < static_cast<int>(extents.size()) ? extents[k] : std::pair{0.0, 0.0};
    left.push_back(std::clamp(e.first - o.clearance, 0.0, o.max_shift));
    right.push_back(std::clamp(e.second - o.clearance, 0.0, o.max_shift));
  }
  line_ = ease_sharp_bends(pts, left, right, o.ease);
  s_ = arc_along(pts, line_);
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

size_t DrivableReference::sample_after(double s) const {
  return std::min(line_.size() - 1,
                  static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()));
}

Point2 DrivableReference::at(double s) const {
  if (line_.empty()) return {0.0, 0.0};
  s = std::clamp(s, 0.0, length_);
  const size_t b = sample_after(s);
  if (b == 0) return line_[0];
  const size_t a = b - 1;
  const double f = s_[b] > s_[a] ? std::clamp((s - s_[a]) / (s_[b] - s_[a]), 0.0, 1.0) : 0.0;
  return {line_[a].x + f * (line_[b].x - line_[a].x), line_[a].y + f * (line_[b].y - line_[a].y)};
}

Polyline2 DrivableReference::slice(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, length_);
  s1 = std::clamp(s1, s0, length_);
  return slice_samples(line_, s_, s0, s1, at(s0), at(s1));
}

double DrivableReference::arc_at(double s) const {
  if (line_.empty()) return 0.0;
  const Point2 p = at(s);
  const size_t b = sample_after(std::clamp(s, 0.0, length_));
  if (b == 0) return 0.0;
  return arc_[b - 1] + std::hypot(p.x - line_[b - 1].x, p.y - line_[b - 1].y);
}

}  // namespace sim
