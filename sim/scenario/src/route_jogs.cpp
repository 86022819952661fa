#include "route_jogs.hpp"

#include <algorithm>
#include <cmath>

namespace sim::jogs {
namespace {

using planner::kPi;

double heading(Point2 a, Point2 b) { return std::atan2(b.y - a.y, b.x - a.x); }

// Whether the lane `side` (+1 left, -1 right) of `lane` on its edge is a passenger lane.
bool room_beside(const RoadNetwork& net, const Lane& lane, int side) {
  const Lane* l = net.lane(lane.edge, lane.index + side);
  return l != nullptr && l->passenger;
}

// Eases the step from normal piece `a` to normal piece `b` (internal pieces between), if any.
void ease_step(const RoadNetwork& net, PathPiece& a, PathPiece& b) {
  const Polyline2 &pa = a.lane->shape, &pb = b.lane->shape;
  if (pa.size() < 2 || pb.size() < 2) return;
  const Point2 q = pa.back(), r = pb.front();
  const double h1 = heading(pa[pa.size() - 2], q), h2 = heading(r, pb[1]);
  if (std::abs(std::remainder(h2 - h1, 2.0 * kPi)) > kMaxAngle) return;
  const double dx = r.x - q.x, dy = r.y - q.y;
  const double lat = -std::sin(h1) * dx + std::cos(h1) * dy;
  const double lon = std::cos(h1) * dx + std::sin(h1) * dy;
  if (std::abs(lat) < kMinStep || std::abs(lat) > kMaxStep || lon > kMaxJunction ||
      std::abs(lat) <= kMaxSlope * std::max(lon, 0.0))
    return;
  const double ramp = std::clamp(kRampPerStep * std::abs(lat), kMinRamp, kMaxRamp);
  const int side = lat > 0.0 ? 1 : -1;
  const double len_a = planner::polyline_length(pa), len_b = planner::polyline_length(pb);
  double share_a = 0.5;  // of the step eased on a
  if (room_beside(net, *a.lane, side))
    share_a = 1.0;
  else if (room_beside(net, *b.lane, -side))
    share_a = 0.0;
  if (share_a > 0.0) {
    a.shift_end = share_a * lat;
    a.ramp_end = std::min(ramp, 0.9 * len_a);
  }
  if (share_a < 1.0) {
    b.shift_start = -(1.0 - share_a) * lat;
    b.ramp_start = std::min(ramp, 0.9 * len_b);
  }
}

// The fade of a shift over its ramp: 1 at the lane's end, 0 a ramp away, and level at both (a
// smoothstep, steepest in the middle at 1.5 x the mean slope), so that the line leaves and
// joins the lanes in their direction and the sides, offset along its normals, do not reverse.
double fade(double dist, double ramp) {
  if (ramp <= 0.0) return 0.0;
  const double t = std::max(0.0, 1.0 - dist / ramp);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

void ease_steps(const RoadNetwork& net, std::vector<PathPiece>& pieces) {
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].lane->internal) continue;
    size_t e = k + 1;
    while (e < pieces.size() && pieces[e].lane->internal) ++e;
    if (e >= pieces.size()) return;
    ease_step(net, pieces[k], pieces[e]);
    if (pieces[k].ramp_end > 0.0 || pieces[e].ramp_start > 0.0) {
      for (size_t v = k + 1; v < e; ++v) {
        pieces[v].skipped = true;
        pieces[v].length = 0.0;
      }
    }
    k = e - 1;
  }
}

double piece_offset(const PathPiece& piece, double u, double span) {
  return piece.shift_start * fade(u, piece.ramp_start) +
         piece.shift_end * fade(span - u, piece.ramp_end);
}

Polyline2 eased_shape(const PathPiece& piece) {
  const Polyline2& in = piece.lane->shape;
  if (piece.ramp_start <= 0.0 && piece.ramp_end <= 0.0) return in;
  const double len = planner::polyline_length(in);
  // Stations: the shape's points, plus every kRampStep inside the ramps.
  std::vector<double> s_pts{0.0};
  for (size_t k = 1; k < in.size(); ++k)
    s_pts.push_back(s_pts.back() + std::hypot(in[k].x - in[k - 1].x, in[k].y - in[k - 1].y));
  std::vector<double> st = s_pts;
  for (double u = kRampStep; u < piece.ramp_start; u += kRampStep) st.push_back(u);
  for (double u = kRampStep; u < piece.ramp_end; u += kRampStep) st.push_back(len - u);
  st.push_back(piece.ramp_start);
  st.push_back(len - piece.ramp_end);
  std::sort(st.begin(), st.end());
  Polyline2 out;
  size_t seg = 1;
  for (const double s : st) {
    if (s < 0.0 || s > len) continue;
    while (seg + 1 < in.size() && s_pts[seg] < s) ++seg;
    const Point2 p0 = in[seg - 1], p1 = in[seg];
    const double l = s_pts[seg] - s_pts[seg - 1];
    const double f = l > 0.0 ? std::clamp((s - s_pts[seg - 1]) / l, 0.0, 1.0) : 0.0;
    const double h = heading(p0, p1), d = piece_offset(piece, s, len);
    const Point2 p{p0.x + f * (p1.x - p0.x) - d * std::sin(h),
                   p0.y + f * (p1.y - p0.y) + d * std::cos(h)};
    if (!out.empty() && std::hypot(p.x - out.back().x, p.y - out.back().y) < 1e-6) continue;
    out.push_back(p);
  }
  return out;
}

}  // namespace sim::jogs
