#include "planner/polyline.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace planner {
namespace {

constexpr double kDuplicate = 1e-6;    // points closer than this are one point [m]
constexpr double kSmoothJoint = 1e-6;  // heading jump below which a joint is tangent-continuous

double wrap_to_pi(double a) { return std::remainder(a, 2.0 * kPi); }

double squared_distance_to_segment(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

Point2 arc_center(const PathElement& e) {
  const double r = 1.0 / e.kappa;
  return {e.a.x - r * std::sin(e.heading_a), e.a.y + r * std::cos(e.heading_a)};
}

// The point at arc length sigma along e, given cos and sin of its start heading (ux, uy) and,
// for an arc, its centre c (arc_center(e)).
Point2 point_on(const PathElement& e, double ux, double uy, Point2 c, double sigma) {
  if (e.kappa == 0.0) return {e.a.x + sigma * ux, e.a.y + sigma * uy};
  const double ang = e.kappa * sigma;
  const double ax = e.a.x - c.x, ay = e.a.y - c.y;
  const double cs = std::cos(ang), sn = std::sin(ang);
  return {c.x + cs * ax - sn * ay, c.y + sn * ax + cs * ay};
}

Point2 point_on(const PathElement& e, double sigma) {
  return point_on(e, std::cos(e.heading_a), std::sin(e.heading_a),
                  e.kappa == 0.0 ? Point2{} : arc_center(e), sigma);
}

// Signed angle from the arc's start radius to p's radius, and p's radius vector (c: the
// arc's centre, arc_center(e)).
double arc_angle(const PathElement& e, Point2 c, Point2 p, Point2* u) {
  const double ax = e.a.x - c.x, ay = e.a.y - c.y;
  const Point2 v{p.x - c.x, p.y - c.y};
  if (u != nullptr) *u = v;
  return std::atan2(ax * v.y - ay * v.x, ax * v.x + ay * v.y);
}

// Squared distance from p to sample segment k (pts[k] to pts[k + 1]).
double squared_distance_to_sample(const Polyline2& pts, Point2 p, int k) {
  return squared_distance_to_segment(p, pts[k], pts[k + 1]);
}

// From segment `best` (at squared distance best_d2), walk downhill along the samples in each
// direction, at most max_steps segments per direction.
void walk_downhill(const Polyline2& pts, Point2 p, int max_steps, int& best, double& best_d2) {
  const int ns = static_cast<int>(pts.size()) - 1;
  for (int dir : {1, -1}) {
    for (int k = best + dir, steps = 0; k >= 0 && k < ns && steps < max_steps; k += dir) {
      const double d = squared_distance_to_sample(pts, p, k);
      if (!(d < best_d2)) break;
      best = k;
      best_d2 = d;
      ++steps;
    }
  }
}

// The paper's naive search: every sample segment (ties: the first).
int nearest_segment_by_scan(const Polyline2& pts, Point2 p) {
  const int ns = static_cast<int>(pts.size()) - 1;
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < ns; ++k) {
    const double d = squared_distance_to_sample(pts, p, k);
    if (d < best_d2) {
      best_d2 = d;
      best = k;
    }
  }
  return best;
}

// The tangent direction at an element's end point b.
double heading_at_end(const PathElement& e) { return e.heading_a + e.kappa * e.length; }

// Whether each joint of an element is a sharp corner, and its mean heading.
struct ElementJoints {
  bool sharp_a, sharp_b;
  double heading_a, heading_b;
};

// The foot on straight element e (unit direction (ux, uy), arc length s0 at its start; an
// element that starts (first) or ends (last) the path is extended beyond that end): fills r and
// returns -1, or returns the sharp corner the foot sits on (0: e's start, 1: its end).
int project_on_line(Point2 p, const PathElement& e, bool first, bool last, double ux, double uy,
                    double s0, const ElementJoints& joints, Projection& r) {
  const double wx = p.x - e.a.x, wy = p.y - e.a.y;
  const double sigma = wx * ux + wy * uy;
  const bool before = sigma <= 0.0, after = sigma >= e.length;
  const bool extended = (before && first) || (after && last);
  if (before && !extended && joints.sharp_a) return 0;
  if (after && !extended && joints.sharp_b) return 1;
  // Distance to the element's line: affine in p, zero Hessian.
  const double sc = extended ? sigma : std::clamp(sigma, 0.0, e.length);
  r.foot = {e.a.x + sc * ux, e.a.y + sc * uy};
  r.dist = ux * wy - uy * wx;
  r.grad[0] = -uy;
  r.grad[1] = ux;
  r.s = s0 + sc;
  if (extended || (!before && !after)) {
    r.s = s0 + sigma;
    r.s_grad[0] = ux;
    r.s_grad[1] = uy;
  }
  // Between sharp corners the heading is interpolated between their mean headings.
  const double hs = joints.sharp_a ? joints.heading_a : e.heading_a;
  const double he = joints.sharp_b ? joints.heading_b : e.heading_a;
  const double f = std::clamp(sigma / e.length, 0.0, 1.0);
  r.heading = hs + f * (he - hs);
  if (sigma > 0.0 && sigma < e.length) {
    r.heading_grad[0] = (he - hs) / e.length * ux;
    r.heading_grad[1] = (he - hs) / e.length * uy;
  }
  r.curvature = (he - hs) / e.length;
  return -1;
}

// The foot on arc e (centre c, p's angle phi on it, its distance rho from c, arc length s0 at
// its start) when it lies within the arc: fills r and returns -1; else returns the nearer end
// (0: e.a at distance da, 1: e.b at db).
int project_on_arc(Point2 p, const PathElement& e, Point2 c, double phi, double rho, double da,
                   double db, double s0, Projection& r) {
  const Point2 u{p.x - c.x, p.y - c.y};
  const double sigma = phi / e.kappa;
  if (!(sigma >= 0.0 && sigma <= e.length)) return da <= db ? 0 : 1;
  const double sg = e.kappa > 0.0 ? 1.0 : -1.0;
  const double radius = 1.0 / std::abs(e.kappa);
  const double ex = u.x / rho, ey = u.y / rho;
  r.foot = {p.x - (rho - radius) * ex, p.y - (rho - radius) * ey};
  r.dist = sg * (radius - rho);
  r.grad[0] = -sg * ex;
  r.grad[1] = -sg * ey;
  r.hess[0] = -sg * (1.0 - ex * ex) / rho;
  r.hess[1] = -sg * (-ex * ey) / rho;
  r.hess[2] = -sg * (1.0 - ey * ey) / rho;
  // heading = heading_a + phi; phi is the polar angle of u (plus a constant).
  const double r2 = rho * rho, r4 = r2 * r2;
  const double hg[2] = {-u.y / r2, u.x / r2};
  const double hh[3] = {2.0 * u.x * u.y / r4, (u.y * u.y - u.x * u.x) / r4, -2.0 * u.x * u.y / r4};
  r.heading = e.heading_a + phi;
  r.s = s0 + sigma;
  for (int q = 0; q < 2; ++q) {
    r.heading_grad[q] = hg[q];
    r.s_grad[q] = hg[q] / e.kappa;
  }
  for (int q = 0; q < 3; ++q) {
    r.heading_hess[q] = hh[q];
    r.s_hess[q] = hh[q] / e.kappa;
  }
  r.curvature = e.kappa;
  return -1;
}

// The foot is the corner v (or an end of the path) between headings h_in and h_out: Euclidean
// distance to it, signed by the side of the corner's pseudo-normal (the sum of the two
// normals). The distance is C1 across the element/corner regions. Sets foot, dist and its
// derivatives.
void project_on_corner(Point2 p, Point2 v, double h_in, double h_out, Projection& r) {
  r.at_vertex = true;
  r.foot = v;
  const double dx = p.x - v.x, dy = p.y - v.y;
  const double rr = std::hypot(dx, dy);
  double nx = -std::sin(h_in) - std::sin(h_out), ny = std::cos(h_in) + std::cos(h_out);
  if (std::hypot(nx, ny) < 1e-12) {  // a cusp: the incoming normal
    nx = -std::sin(h_in);
    ny = std::cos(h_in);
  }
  const double sign = (dx * nx + dy * ny) >= 0.0 ? 1.0 : -1.0;
  r.dist = sign * rr;
  if (rr > 1e-12) {
    const double ex = dx / rr, ey = dy / rr;
    r.grad[0] = sign * ex;
    r.grad[1] = sign * ey;
    r.hess[0] = sign * (1.0 - ex * ex) / rr;
    r.hess[1] = sign * (-ex * ey) / rr;
    r.hess[2] = sign * (1.0 - ey * ey) / rr;
  } else {
    const double nn = std::hypot(nx, ny);
    r.grad[0] = nx / nn;
    r.grad[1] = ny / nn;
  }
}

}  // namespace

// A bounding-volume tree over runs of consecutive sample segments, in path order: leaves hold
// the boxes of kLeaf segments, each inner node the union of its two children (an implicit
// binary heap, node 1 the root). The samples are a path, so neighbours in the order are
// neighbours in the plane and the boxes are tight without sorting: building it is one pass
// over the samples (a bulk-loaded R-tree over every sample cost 0.15 ms for a 100 m corridor).
struct Polyline::Index {
  static constexpr int kLeaf = 8;
  struct Box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
    void add(Point2 p) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    void add(const Box& b) {
      x0 = std::min(x0, b.x0);
      y0 = std::min(y0, b.y0);
      x1 = std::max(x1, b.x1);
      y1 = std::max(y1, b.y1);
    }
    // Squared distance from p (infinite for an empty box).
    double distance2(Point2 p) const {
      if (x0 > x1) return std::numeric_limits<double>::infinity();
      const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
      const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
      return dx * dx + dy * dy;
    }
    bool overlaps(const Box& b) const {
      return x0 <= b.x1 && b.x0 <= x1 && y0 <= b.y1 && b.y0 <= y1;
    }
  };
  // A leaf's chord (its first to its last sample) and the largest distance of its samples from
  // it: a point's distance from any of the leaf's segments is at least its distance from the
  // chord less `deviation` (the distance to a segment is convex along each sample segment, so
  // the samples bound it). Much tighter than the box where the path runs diagonally.
  struct Chord {
    Point2 a;
    double ux = 1.0, uy = 0.0;  // unit direction (any if the chord is a point)
    double length = 0.0;        // [m]
    double deviation = 0.0;     // [m]
    // Squared distance from p (a bound, so a division-free form of its own).
    double distance2(Point2 p) const {
      const double wx = p.x - a.x, wy = p.y - a.y;
      const double t = std::clamp(wx * ux + wy * uy, 0.0, length);
      const double ex = wx - t * ux, ey = wy - t * uy;
      return ex * ex + ey * ey;
    }
  };
  int first_leaf = 1;  // heap index of leaf 0 (a power of two)
  std::vector<Box> nodes;
  std::vector<Chord> chords;  // per leaf
  // Per leaf, its samples' coordinates along its chord (kLeaf + 1 each): a sample segment lies
  // within the band of the chord's deviation between its ends' coordinates.
  std::vector<double> along;

  explicit Index(const Polyline2& pts) {
    const int ns = static_cast<int>(pts.size()) - 1;
    const int leaves = std::max(1, (ns + kLeaf - 1) / kLeaf);
    while (first_leaf < leaves) first_leaf *= 2;
    nodes.assign(2 * first_leaf, Box{});
    for (int k = 0; k < ns; ++k) {
      Box& b = nodes[first_leaf + k / kLeaf];
      b.add(pts[k]);
      b.add(pts[k + 1]);
    }
    chords.resize(leaves);
    for (int leaf = 0; leaf < leaves; ++leaf) {
      const int k0 = leaf * kLeaf, k1 = std::min(ns, k0 + kLeaf);
      Chord& c = chords[leaf];
      c.a = pts[k0];
      const double cx = pts[k1].x - c.a.x, cy = pts[k1].y - c.a.y;
      c.length = std::sqrt(cx * cx + cy * cy);
      if (c.length > 0.0) {
        c.ux = cx / c.length;
        c.uy = cy / c.length;
      }
      double dev2 = 0.0;
      for (int k = k0 + 1; k < k1; ++k) dev2 = std::max(dev2, c.distance2(pts[k]));
      c.deviation = std::sqrt(dev2);
    }
    along.assign(static_cast<size_t>(leaves) * (kLeaf + 1), 0.0);
    for (int leaf = 0; leaf < leaves; ++leaf) {
      const Chord& c = chords[leaf];
      const int k0 = leaf * kLeaf, k1 = std::min(ns, k0 + kLeaf);
      for (int k = k0; k <= k1; ++k) {
        along[leaf * (kLeaf + 1) + (k - k0)] =
            (pts[k].x - c.a.x) * c.ux + (pts[k].y - c.a.y) * c.uy;
      }
    }
    for (int q = first_leaf - 1; q >= 1; --q) {
      nodes[q] = nodes[2 * q];
      nodes[q].add(nodes[2 * q + 1]);
    }
  }

  // Whether no segment of the leaf can be nearer to p than best_d2 (squared) by its chord: then
  // scanning it could not change the search's result (it keeps a segment only if strictly
  // nearer), so skipping it leaves the search's every step as it was. The margin covers the
  // rounding of both distances (about 1e-12 m at map coordinates of 1e4 m).
  static constexpr double kMargin = 1e-7;  // [m]
  bool chord_farther(Point2 p, int leaf, double best_d) const {
    const Chord& c = chords[leaf];
    const double reach = best_d + c.deviation + kMargin;
    return c.distance2(p) >= reach * reach;
  }

  // Lowers (best, best_d2) to any segment of the leaf nearer to p, in order (ties: the first),
  // unless its chord shows that none is.
  void scan_leaf(const Polyline2& pts, Point2 p, int leaf, int& best, double& best_d2) const {
    if (chord_farther(p, leaf, std::sqrt(best_d2))) return;
    scan_segments(pts, p, leaf, best, best_d2);
  }
  // The same, skipping each segment whose band in the chord's frame (see `along`) is farther
  // than the best by the margin: it could not be kept either.
  void scan_segments(const Polyline2& pts, Point2 p, int leaf, int& best, double& best_d2) const {
    const int ns = static_cast<int>(pts.size()) - 1;
    const int k0 = leaf * kLeaf, k1 = std::min(ns, k0 + kLeaf);
    const Chord& c = chords[leaf];
    const double wx = p.x - c.a.x, wy = p.y - c.a.y;
    const double u = wx * c.ux + wy * c.uy;
    const double beside = std::max(0.0, std::abs(c.ux * wy - c.uy * wx) - c.deviation);
    const double beside2 = beside * beside;
    const double* s = &along[leaf * (kLeaf + 1)];
    double reach = std::sqrt(best_d2) + kMargin;
    for (int k = k0; k < k1; ++k) {
      const double lo = std::min(s[k - k0], s[k - k0 + 1]), hi = std::max(s[k - k0], s[k - k0 + 1]);
      const double gap = u < lo ? lo - u : (u > hi ? u - hi : 0.0);
      if (beside2 + gap * gap >= reach * reach) continue;
      const double d = squared_distance_to_sample(pts, p, k);
      if (d < best_d2) {
        best_d2 = d;
        best = k;
        reach = std::sqrt(d) + kMargin;
      }
    }
  }

  // Depth-first branch and bound below node q0, nearer child first (the depth is at most
  // log2(leaves)): lowers (best, best_d2) to any of its segments nearer to p.
  void search(const Polyline2& pts, Point2 p, int q0, int& best, double& best_d2) const {
    int stack[2 * 64];
    int top = 0;
    stack[top++] = q0;
    while (top > 0) {
      const int q = stack[--top];
      if (!(nodes[q].distance2(p) < best_d2)) continue;
      if (q >= first_leaf) {
        scan_leaf(pts, p, q - first_leaf, best, best_d2);
        continue;
      }
      const double da = nodes[2 * q].distance2(p), db = nodes[2 * q + 1].distance2(p);
      stack[top++] = da <= db ? 2 * q + 1 : 2 * q;
      stack[top++] = da <= db ? 2 * q : 2 * q + 1;
    }
  }

  // Scans the leaves `nearby` lists (lowering best, best_d2) and returns whether that settles
  // the search: no unlisted segment is nearer to p than nearby.reach less p's distance from
  // nearby.centre (the distance to a set is 1-Lipschitz), and that is beyond the best by more
  // than the margin, so the tree search could find no segment nearer, nor one as near.
  bool settle_among(const Polyline2& pts, Point2 p, const NearbySegments& nearby, int& best,
                    double& best_d2) const {
    const double mx = p.x - nearby.centre.x, my = p.y - nearby.centre.y;
    const double unlisted = nearby.reach - std::sqrt(mx * mx + my * my) - kMargin;
    if (!(unlisted > 0.0)) return false;
    double best_d = std::sqrt(best_d2);
    for (int i = 0; i < nearby.count; ++i) {
      if (chord_farther(p, nearby.runs[i], best_d)) continue;
      const double before = best_d2;
      scan_segments(pts, p, nearby.runs[i], best, best_d2);
      if (best_d2 != before) best_d = std::sqrt(best_d2);
    }
    return best_d2 < unlisted * unlisted;
  }

  // Lists in `nearby` the leaves that may hold a segment nearer to p than `reach` (by their
  // boxes and chords); empties it if there are more than it holds.
  void collect(Point2 p, double reach, NearbySegments& nearby) const {
    nearby.polyline = 0;
    nearby.centre = p;
    nearby.reach = reach;
    nearby.count = 0;
    const double reach2 = reach * reach;
    int stack[2 * 64];
    int top = 0;
    stack[top++] = 1;
    while (top > 0) {
      const int q = stack[--top];
      if (!(nodes[q].distance2(p) < reach2)) continue;
      if (q < first_leaf) {
        stack[top++] = 2 * q + 1;
        stack[top++] = 2 * q;
        continue;
      }
      if (chord_farther(p, q - first_leaf, reach)) continue;
      if (nearby.count == NearbySegments::kMaxRuns) {
        nearby.count = 0;
        return;
      }
      nearby.runs[nearby.count++] = q - first_leaf;
    }
  }

  // The nearest segment to p, given a candidate `best` at squared distance best_d2 (-1: none).
  int nearest(const Polyline2& pts, Point2 p, int best, double best_d2) const {
    if (best < 0) {
      search(pts, p, 1, best, best_d2);
      return best;
    }
    // From the candidate's leaf up to the root: each ancestor's other child is searched unless
    // its box is already farther than the best, so every leaf is either searched or pruned.
    int q = first_leaf + best / kLeaf;
    search(pts, p, q, best, best_d2);
    for (; q > 1; q /= 2) search(pts, p, q ^ 1, best, best_d2);
    return best;
  }
};

std::vector<PathElement> line_elements(const Polyline2& points) {
  Polyline2 pts;
  pts.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Point2& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
    }
    if (!pts.empty() && std::hypot(p.x - pts.back().x, p.y - pts.back().y) < kDuplicate) continue;
    pts.push_back(p);
  }
  if (pts.size() < 2) {
    throw std::invalid_argument("needs at least two distinct points (has " +
                                std::to_string(pts.size()) + ")");
  }
  std::vector<PathElement> out;
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    PathElement e;
    e.a = pts[k];
    e.b = pts[k + 1];
    e.length = std::hypot(e.b.x - e.a.x, e.b.y - e.a.y);
    e.heading_a = std::atan2(e.b.y - e.a.y, e.b.x - e.a.x);
    out.push_back(e);
  }
  return out;
}

Polyline::Polyline(const Polyline2& points, bool build_index) : elems_(line_elements(points)) {
  build(std::numeric_limits<double>::infinity(), build_index);
}

Polyline::Polyline(const std::vector<PathElement>& elements, double step, bool build_index) {
  for (const auto& e : elements) {
    if (!std::isfinite(e.a.x) || !std::isfinite(e.a.y) || !std::isfinite(e.b.x) ||
        !std::isfinite(e.b.y) || !std::isfinite(e.kappa) || !std::isfinite(e.heading_a) ||
        !std::isfinite(e.length)) {
      throw std::invalid_argument("element is not finite");
    }
    if (e.length >= kDuplicate) elems_.push_back(e);
  }
  if (elems_.empty()) throw std::invalid_argument("needs at least two distinct points (has 1)");
  build(step, build_index);
}

Polyline::~Polyline() = default;
Polyline::Polyline(Polyline&&) noexcept = default;
Polyline& Polyline::operator=(Polyline&&) noexcept = default;

void Polyline::build(double step, bool build_index) {
  const int ne = static_cast<int>(elems_.size());
  // Unwrap headings along the path.
  for (int k = 1; k < ne; ++k) {
    const double end_prev = elems_[k - 1].heading_a + elems_[k - 1].kappa * elems_[k - 1].length;
    elems_[k].heading_a = end_prev + wrap_to_pi(elems_[k].heading_a - end_prev);
  }
  frames_.resize(ne);
  for (int k = 0; k < ne; ++k) {
    frames_[k].ux = std::cos(elems_[k].heading_a);
    frames_[k].uy = std::sin(elems_[k].heading_a);
    if (elems_[k].kappa != 0.0) {
      frames_[k].centre = arc_center(elems_[k]);
      continue;
    }
    const double dx = elems_[k].b.x - elems_[k].a.x, dy = elems_[k].b.y - elems_[k].a.y;
    frames_[k].chord = std::sqrt(dx * dx + dy * dy);
    if (frames_[k].chord > 0.0) {
      frames_[k].ax = dx / frames_[k].chord;
      frames_[k].ay = dy / frames_[k].chord;
    }
  }
  elem_s_.assign(ne + 1, 0.0);
  for (int k = 0; k < ne; ++k) elem_s_[k + 1] = elem_s_[k] + elems_[k].length;
  joint_heading_.assign(ne + 1, 0.0);
  joint_sharp_.assign(ne + 1, false);
  joint_heading_[0] = elems_[0].heading_a;
  joint_heading_[ne] = elems_[ne - 1].heading_a + elems_[ne - 1].kappa * elems_[ne - 1].length;
  for (int k = 1; k < ne; ++k) {
    const double h1 = elems_[k - 1].heading_a + elems_[k - 1].kappa * elems_[k - 1].length;
    const double h2 = elems_[k].heading_a;
    joint_heading_[k] = 0.5 * (h1 + h2);
    joint_sharp_[k] = std::abs(h2 - h1) > kSmoothJoint;
  }
  // Samples: every element's end, and points at most `step` apart in between.
  pts_.clear();
  seg_elem_.clear();
  pts_.push_back(elems_[0].a);
  for (int k = 0; k < ne; ++k) {
    const PathElement& e = elems_[k];
    const int pieces =
        std::isfinite(step) ? std::max(1, static_cast<int>(std::ceil(e.length / step - 1e-9))) : 1;
    for (int q = 1; q <= pieces; ++q) {
      pts_.push_back(q == pieces ? e.b
                                 : point_on(e, frames_[k].ux, frames_[k].uy, frames_[k].centre,
                                            e.length * q / pieces));
      seg_elem_.push_back(k);
    }
  }
  index_.reset();
  if (build_index) index_ = std::make_unique<Index>(pts_);
  static std::atomic<std::uint64_t> built{0};
  id_ = ++built;
}

int Polyline::nearest_segment(Point2 p, ProjectionMethod method, int hint,
                              NearbySegments* nearby) const {
  if (method != ProjectionMethod::kIndex || !index_) return nearest_segment_by_scan(pts_, p);
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  if (hint >= 0 && hint < num_segments()) {
    // A nearby point's segment: walk downhill along the path; the tree search then prunes
    // everything farther than this and only confirms it.
    best = hint;
    best_d2 = squared_distance_to_sample(pts_, p, hint);
    walk_downhill(pts_, p, 2 * Index::kLeaf, best, best_d2);
  }
  if (nearby == nullptr) return index_->nearest(pts_, p, best, best_d2);
  // Room for p to move before the next search [m].
  constexpr double kSkin = 0.5;
  if (nearby->polyline == id_) {
    int b = best;
    double b2 = best_d2;
    if (index_->settle_among(pts_, p, *nearby, b, b2)) return b;
  }
  // What is near p: within the walk's distance (and the skin) lies every segment nearer than
  // the walk's, so scanning the list settles the search unless it is too long to keep.
  if (best >= 0) {
    index_->collect(p, std::sqrt(best_d2) + kSkin, *nearby);
    if (nearby->count > 0) {
      nearby->polyline = id_;
      int b = best;
      double b2 = best_d2;
      if (index_->settle_among(pts_, p, *nearby, b, b2)) return b;
    }
  }
  // The tree, from the walk's result as without `nearby`; then the list for its distance.
  best = index_->nearest(pts_, p, best, best_d2);
  index_->collect(p, std::sqrt(squared_distance_to_sample(pts_, p, best)) + kSkin, *nearby);
  if (nearby->count > 0) nearby->polyline = id_;
  return best;
}

double Polyline::element_distance(Point2 p, int k, ArcAt* arc) const {
  const PathElement& e = elems_[k];
  if (e.kappa == 0.0) return std::sqrt(squared_distance_to_segment(p, e.a, e.b));
  Point2 u;
  arc->phi = arc_angle(e, frames_[k].centre, p, &u);
  const double sigma = arc->phi / e.kappa;
  if (sigma >= 0.0 && sigma <= e.length) {
    arc->rho = std::hypot(u.x, u.y);
    return std::abs(arc->rho - 1.0 / std::abs(e.kappa));
  }
  arc->da = std::hypot(p.x - e.a.x, p.y - e.a.y);
  arc->db = std::hypot(p.x - e.b.x, p.y - e.b.y);
  return std::min(arc->da, arc->db);
}

double Polyline::distance_bound2(Point2 p, int k) const {
  const PathElement& e = elems_[k];
  const ElementFrame& f = frames_[k];
  if (e.kappa == 0.0) {
    // The distance to the segment in its own frame, without a division.
    const double wx = p.x - e.a.x, wy = p.y - e.a.y;
    const double along = wx * f.ax + wy * f.ay, across = f.ax * wy - f.ay * wx;
    const double beyond = along < 0.0 ? along : (along > f.chord ? along - f.chord : 0.0);
    return across * across + beyond * beyond;
  }
  // Distance to the whole circle: no farther than to any point of the arc on it.
  const double dx = p.x - f.centre.x, dy = p.y - f.centre.y;
  const double d = std::abs(std::sqrt(dx * dx + dy * dy) - 1.0 / std::abs(e.kappa));
  return d * d;
}

Projection Polyline::project(Point2 p, ProjectionMethod method, int hint,
                             NearbySegments* nearby) const {
  const int seg = nearest_segment(p, method, hint, nearby);
  const int e = seg_elem_[seg];
  const int ne = static_cast<int>(elems_.size());
  // The samples lie within a hair of the path, so the nearest element is the sample's own or a
  // neighbour at a joint.
  int best = e;
  ArcAt arc, best_arc;  // for project_on_element
  double best_d = element_distance(p, e, &best_arc);
  // A neighbour whose lower bound is clearly farther cannot win (the margin covers the
  // rounding of both, which are computed differently).
  constexpr double kBoundMargin = 1e-9;  // [m]
  for (int c : {e - 1, e + 1}) {
    if (c < 0 || c >= ne) continue;
    const double reach = best_d + kBoundMargin;
    if (distance_bound2(p, c) > reach * reach) continue;
    const double d = element_distance(p, c, &arc);
    if (d < best_d) {
      best_d = d;
      best = c;
      best_arc = arc;
    }
  }
  Projection r = project_on_element(p, best, best_arc);
  r.segment = seg;
  return r;
}

Projection Polyline::project_on_element(Point2 p, int k, const ArcAt& arc) const {
  const PathElement& e = elems_[k];
  const int ne = static_cast<int>(elems_.size());
  Projection r;
  r.element = k;
  int end;  // -1: the foot is on the element (r is complete); 0 or 1: on its start or end corner
  if (e.kappa == 0.0) {
    const ElementJoints joints{joint_sharp_[k], joint_sharp_[k + 1], joint_heading_[k],
                               joint_heading_[k + 1]};
    end = project_on_line(p, e, k == 0, k == ne - 1, frames_[k].ux, frames_[k].uy, elem_s_[k],
                          joints, r);
  } else {
    end = project_on_arc(p, e, frames_[k].centre, arc.phi, arc.rho, arc.da, arc.db, elem_s_[k], r);
  }
  if (end < 0) return r;
  const int joint = k + end;
  const double h_in = joint > 0 ? heading_at_end(elems_[joint - 1]) : elems_[0].heading_a;
  const double h_out = joint < ne ? elems_[joint].heading_a : h_in;
  project_on_corner(p, end == 0 ? e.a : e.b, h_in, h_out, r);
  r.s = elem_s_[joint];
  r.heading = joint_heading_[joint];
  return r;
}

std::vector<double> Polyline::crossings(Point2 a, Point2 b) const {
  std::vector<int> candidates;
  if (index_) {
    Index::Box box;
    box.add(a);
    box.add(b);
    const auto& nodes = index_->nodes;
    const int first_leaf = index_->first_leaf, ns = num_segments();
    std::vector<int> stack{1};
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      if (!nodes[q].overlaps(box)) continue;
      if (q < first_leaf) {
        stack.push_back(2 * q);
        stack.push_back(2 * q + 1);
        continue;
      }
      const int k0 = (q - first_leaf) * Index::kLeaf;
      for (int k = k0; k < std::min(ns, k0 + Index::kLeaf); ++k) candidates.push_back(k);
    }
  } else {
    for (int k = 0; k < num_segments(); ++k) candidates.push_back(k);
  }
  std::vector<double> out;
  const double rx = b.x - a.x, ry = b.y - a.y;
  for (int k : candidates) {
    const Point2 p = pts_[k], q = pts_[k + 1];
    const double sx = q.x - p.x, sy = q.y - p.y;
    const double den = rx * sy - ry * sx;
    if (std::abs(den) < 1e-15) continue;  // parallel
    const double u = ((p.x - a.x) * sy - (p.y - a.y) * sx) / den;
    const double w = ((p.x - a.x) * ry - (p.y - a.y) * rx) / den;
    if (u >= 0.0 && u <= 1.0 && w >= 0.0 && w <= 1.0) out.push_back(u);
  }
  return out;
}

Point2 Polyline::point_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const int ne = static_cast<int>(elems_.size());
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(elem_s_.begin(), elem_s_.end(), s) - elem_s_.begin()) - 1,
      0, ne - 1);
  return point_on(elems_[k], s - elem_s_[k]);
}

double Polyline::heading_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const int ne = static_cast<int>(elems_.size());
  const int k = std::clamp(
      static_cast<int>(std::upper_bound(elem_s_.begin(), elem_s_.end(), s) - elem_s_.begin()) - 1,
      0, ne - 1);
  const PathElement& e = elems_[k];
  const double sigma = s - elem_s_[k];
  if (e.kappa != 0.0) return e.heading_a + e.kappa * sigma;
  const double hs = joint_sharp_[k] ? joint_heading_[k] : e.heading_a;
  const double he = joint_sharp_[k + 1] ? joint_heading_[k + 1] : e.heading_a;
  return hs + (sigma / e.length) * (he - hs);
}

Polyline2 resample(const Polyline2& pts, double step) {
  if (pts.size() < 2 || !(step > 0.0)) return pts;
  Polyline2 out;
  out.push_back(pts.front());
  for (size_t i = 1; i < pts.size(); ++i) {
    const Point2 a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step - 1e-9)));
    for (int k = 1; k <= pieces; ++k) {
      const double f = static_cast<double>(k) / pieces;
      out.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
    }
  }
  return out;
}

double polyline_length(const Polyline2& pts) {
  double s = 0.0;
  for (size_t i = 1; i < pts.size(); ++i)
    s += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
  return s;
}

}  // namespace planner
