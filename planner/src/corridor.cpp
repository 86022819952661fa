#include "planner/corridor.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "planner/initial_guess.hpp"

namespace planner {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BLine = bg::model::linestring<BPoint>;

BLine to_boost(const Polyline2& pts) {
  BLine l;
  for (const auto& p : pts) l.push_back(BPoint(p.x, p.y));
  return l;
}

Polyline make_polyline(const Polyline2& pts, bool index, const char* field) {
  try {
    return Polyline(pts, index);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(field) + ": " + e.what());
  }
}

}  // namespace

namespace {

// Tangent length of the fillet at a corner, given its signed turn and the available half edge.
using FilletRule = std::function<double(double turn, double half, double* bulge)>;

// The corners of a chain of lines (corner i between lines i - 1 and i, 0 < i < lines.size()):
// the signed turn, the tangent length the rule wants with unlimited room (0: a corner below
// min_angle or a reversal, not filleted) and whether the turn is sharper than sharp_angle.
void measure_corners(const std::vector<PathElement>& lines, const FilletRule& rule,
                     double min_angle, double sharp_angle, std::vector<double>& turn,
                     std::vector<double>& want, std::vector<char>& sharp) {
  for (size_t i = 1; i < lines.size(); ++i) {
    turn[i] = std::remainder(lines[i].heading_a - lines[i - 1].heading_a, 2.0 * kPi);
    const double a = std::abs(turn[i]);
    if (a < min_angle || a >= 3.0) continue;
    double unused = 0.0;
    want[i] = rule(turn[i], std::numeric_limits<double>::infinity(), &unused);
    sharp[i] = a > sharp_angle;
  }
}

// The tangent length of each corner's fillet, within the room its edges leave. Sharp corners (an
// obstacle's face meeting a road edge) are filleted first and may take all of an edge whose
// other corner is gentle (half of one shared with another sharp corner); gentle corners
// (polygonal bends) then use what is left, half of an edge shared with a gentle one.
std::vector<double> fillet_tangents(const std::vector<PathElement>& lines, const FilletRule& rule,
                                    const std::vector<double>& turn,
                                    const std::vector<double>& want, const std::vector<char>& sharp,
                                    double* bulge) {
  const size_t ne = lines.size();
  std::vector<double> tangent(ne + 1, 0.0);
  auto wants = [&](size_t i) { return i > 0 && i < ne && want[i] > 1e-9; };
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 1; i < ne; ++i) {
      if (!wants(i) || static_cast<bool>(sharp[i]) != (pass == 0)) continue;
      auto room = [&](double len, size_t other) {
        if (!wants(other)) return len;
        if (pass == 0) return sharp[other] ? 0.5 * len : len;
        return sharp[other] ? std::max(0.0, len - tangent[other]) : 0.5 * len;
      };
      tangent[i] = rule(
          turn[i], std::min(room(lines[i - 1].length, i - 1), room(lines[i].length, i + 1)), bulge);
    }
  }
  return tangent;
}

// The lines with each corner of tangent length t > 0 replaced by the arc tangent to both edges
// t before and after the corner.
std::vector<PathElement> lines_and_arcs(const std::vector<PathElement>& lines,
                                        const std::vector<double>& turn,
                                        const std::vector<double>& tangent) {
  const size_t ne = lines.size();
  std::vector<PathElement> out;
  Point2 cur = lines[0].a;
  auto add_line = [&out](Point2 a, Point2 b) {
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) return;
    out.push_back({a, b, len, 0.0, std::atan2(b.y - a.y, b.x - a.x)});
  };
  for (size_t i = 1; i < ne; ++i) {
    const PathElement& e1 = lines[i - 1];
    const Point2 v = e1.b;
    const double t = tangent[i];
    if (t <= 1e-9) {
      add_line(cur, v);
      cur = v;
      continue;
    }
    const double h1 = e1.heading_a, h2 = h1 + turn[i];
    const Point2 a{v.x - t * std::cos(h1), v.y - t * std::sin(h1)};
    const Point2 b{v.x + t * std::cos(h2), v.y + t * std::sin(h2)};
    add_line(cur, a);
    const double r = t / std::tan(0.5 * std::abs(turn[i]));
    PathElement arc;
    arc.a = a;
    arc.b = b;
    arc.length = r * std::abs(turn[i]);
    arc.kappa = (turn[i] > 0.0 ? 1.0 : -1.0) / r;
    arc.heading_a = h1;
    out.push_back(arc);
    cur = b;
  }
  add_line(cur, lines[ne - 1].b);
  return out;
}

// Replaces corners by circular arcs tangent to both edges; returns lines and arcs.
std::vector<PathElement> fillet_path(const Polyline2& raw, const FilletRule& rule, double min_angle,
                                     double sharp_angle, double* bulge) {
  // Consecutive duplicates would have no direction.
  const std::vector<PathElement> lines = line_elements(raw);
  const size_t ne = lines.size();
  std::vector<double> turn(ne + 1, 0.0), want(ne + 1, 0.0);
  std::vector<char> sharp(ne + 1, 0);
  measure_corners(lines, rule, min_angle, sharp_angle, turn, want, sharp);
  const std::vector<double> tangent = fillet_tangents(lines, rule, turn, want, sharp, bulge);
  return lines_and_arcs(lines, turn, tangent);
}

// True when p[i+1 .. j-1] all lie on the obstacle's side of the chord p[i] -> p[j] (or on it) and
// within max_depth of it: then the chain lies in the chord's closed obstacle-side half-plane,
// and replacing it by the chord only removes drivable area.
bool chain_behind_chord(const Polyline2& p, size_t i, size_t j, double towards, double max_depth) {
  const double dx = p[j].x - p[i].x, dy = p[j].y - p[i].y, len = std::hypot(dx, dy);
  if (len < 1e-6) return false;
  for (size_t m = i + 1; m < j; ++m) {
    const double side = towards * (dx * (p[m].y - p[i].y) - dy * (p[m].x - p[i].x)) / len;
    if (side > 1e-9 || side < -max_depth) return false;
  }
  return true;
}

// Bridges small dents of a boundary. Where the boundary between two of its protruding corners
// (sharp corners that turn away from the corridor, or reversals, or its ends) lies entirely on the
// obstacle's side of the straight chord between them, no deeper than fill_depth and no longer than
// fill_span, the chord replaces it. The chain then lies in the chord's closed obstacle-side
// half-plane, so the swap only removes drivable area. What it removes: the gap between two parked
// cars, and the jagged inner corners that road outlines make at junctions, which otherwise give
// Ipopt a new active vertex at every step of a circle along them.
Polyline2 fill_dents(const Polyline2& raw, double towards, const SmoothingOptions& o) {
  Polyline2 p;
  for (const Point2& q : raw) {
    if (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-9) p.push_back(q);
  }
  const size_t n = p.size();
  if (n < 4 || !(o.fill_depth > 0.0) || !(o.fill_span > 0.0)) return p;
  std::vector<double> s(n, 0.0);
  std::vector<char> candidate(n, 0);
  for (size_t k = 1; k < n; ++k)
    s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  for (size_t k = 1; k + 1 < n; ++k) {
    const double h1 = std::atan2(p[k].y - p[k - 1].y, p[k].x - p[k - 1].x);
    const double h2 = std::atan2(p[k + 1].y - p[k].y, p[k + 1].x - p[k].x);
    const double turn = std::remainder(h2 - h1, 2.0 * kPi);
    candidate[k] =
        std::abs(turn) >= 3.0 || (turn * towards < 0.0 && std::abs(turn) > o.gentle_angle);
  }
  candidate[0] = candidate[n - 1] = 1;  // the ends are cut points of the window
  auto chord_ok = [&](size_t i, size_t j) {
    return chain_behind_chord(p, i, j, towards, o.fill_depth);
  };
  Polyline2 out;
  size_t i = 0;
  while (i + 1 < n) {
    out.push_back(p[i]);
    size_t next = i + 1;
    if (candidate[i]) {
      for (size_t j = i + 2; j < n && s[j] - s[i] <= o.fill_span; ++j) {
        if (candidate[j] && chord_ok(i, j)) next = j;
      }
    }
    i = next;
  }
  out.push_back(p[n - 1]);
  return out;
}

// Makes room for the large fillet of a sharp corner that turns towards the corridor (where a
// parked car's face meets a road edge sampled along a bend): the boundary within the fillet's
// tangent length on either side is replaced by the chord to the corner when it lies wholly on the
// obstacle's side of that chord (the outer side of a bend, at most fill_depth from it), which
// again only removes drivable area.
Polyline2 straighten_at_concave_corners(const Polyline2& p, double towards,
                                        const SmoothingOptions& o) {
  const size_t n = p.size();
  if (n < 4 || !(o.min_radius > 0.0)) return p;
  std::vector<double> s(n, 0.0), turn(n, 0.0);
  for (size_t k = 1; k < n; ++k)
    s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  for (size_t k = 1; k + 1 < n; ++k) {
    turn[k] = std::remainder(std::atan2(p[k + 1].y - p[k].y, p[k + 1].x - p[k].x) -
                                 std::atan2(p[k].y - p[k - 1].y, p[k].x - p[k - 1].x),
                             2.0 * kPi);
  }
  auto sharp = [&](size_t k) { return k > 0 && k + 1 < n && std::abs(turn[k]) > o.gentle_angle; };
  auto chord_ok = [&](size_t i, size_t j) {
    return chain_behind_chord(p, i, j, towards, o.fill_depth);
  };
  std::vector<char> drop(n, 0);
  for (size_t i = 1; i + 1 < n; ++i) {
    if (!(turn[i] * towards > 0.0 && sharp(i)) || std::abs(turn[i]) >= 3.0) continue;
    const double need = o.min_radius * std::tan(0.5 * std::abs(turn[i]));
    // Backwards: the farthest vertex within `need` (plus one sample) over gentle vertices only.
    size_t b = i - 1;
    for (size_t k = i - 1; k > 0 && !sharp(k) && s[i] - s[k] < need; --k) {
      if (chord_ok(k - 1, i)) b = k - 1;
    }
    for (size_t m = b + 1; m < i; ++m) drop[m] = 1;
    size_t e = i + 1;
    for (size_t k = i + 1; k + 1 < n && !sharp(k) && s[k] - s[i] < need; ++k) {
      if (chord_ok(i, k + 1)) e = k + 1;
    }
    for (size_t m = i + 1; m < e; ++m) drop[m] = 1;
  }
  Polyline2 out;
  for (size_t k = 0; k < n; ++k) {
    if (!drop[k]) out.push_back(p[k]);
  }
  return out;
}

// Drops the vertices of (nearly) straight runs: each output segment passes within `tol` of every
// input vertex it replaces (the admissible chord directions from the run's first vertex are the
// intersection of each vertex's cone of half-angle asin(tol / distance)). Fillets may then use
// the whole straight run instead of one sample spacing.
Polyline2 merge_straight_runs(const Polyline2& p, double tol) {
  if (p.size() < 3) return p;
  Polyline2 out{p[0]};
  size_t a = 0;
  while (a + 1 < p.size()) {
    const Point2 o = p[a];
    const double h0 = std::atan2(p[a + 1].y - o.y, p[a + 1].x - o.x);
    double lo = -INFINITY, hi = INFINITY, last_d = 0.0;
    size_t end = a + 1;
    for (size_t k = a + 1; k < p.size(); ++k) {
      const double dx = p[k].x - o.x, dy = p[k].y - o.y, d = std::hypot(dx, dy);
      const double phi = std::remainder(std::atan2(dy, dx) - h0, 2.0 * kPi);
      if (d <= last_d || phi < lo || phi > hi) break;
      end = k;
      last_d = d;
      const double half = d > tol ? std::asin(tol / d) : kPi;
      lo = std::max(lo, phi - half);
      hi = std::min(hi, phi + half);
    }
    out.push_back(p[end]);
    a = end;
  }
  return out;
}

}  // namespace

SmoothedPath smooth_boundary(const Polyline2& pts, CorridorSide corridor,
                             const SmoothingOptions& o) {
  // Turning towards the corridor: the corridor's interior angle is below 180 degrees there.
  const double towards = corridor == CorridorSide::kLeftOfBoundary ? 1.0 : -1.0;
  SmoothedPath out;
  const FilletRule rule = [&](double turn, double half, double* bulge) {
    const double q = std::tan(0.25 * std::abs(turn));  // cut (or bulge) = tangent * tan(turn / 4)
    // Towards the corridor: cut at most max_cut, but round at least to min_radius (tangent =
    // radius * tan(turn / 2)), area that the collision circles of that radius cannot reach.
    if (turn * towards > 0.0)
      return std::min(half, std::max(o.max_cut / q, o.min_radius * std::tan(0.5 * std::abs(turn))));
    if (std::abs(turn) > o.gentle_angle) return 0.0;
    const double t = std::min(half, o.max_bulge / q);
    *bulge = std::max(*bulge, t * q);
    return t;
  };
  constexpr double kStraightTol = 1e-3;  // [m], added to the margin below
  const Polyline2 clean = merge_straight_runs(
      straighten_at_concave_corners(fill_dents(pts, towards, o), towards, o), kStraightTol);
  out.elements = fillet_path(clean, rule, o.min_angle, o.gentle_angle, &out.margin);
  if (clean.size() < pts.size()) out.margin = std::max(out.margin, kStraightTol);
  return out;
}

SmoothedPath smooth_reference(const Polyline2& pts, const SmoothingOptions& o) {
  // Not a safety boundary: both kinds of corners are rounded as far as the edges allow.
  SmoothedPath out;
  const FilletRule rule = [&](double turn, double half, double*) {
    return std::min(half, o.max_cut / std::tan(0.25 * std::abs(turn)));
  };
  out.elements = fillet_path(pts, rule, o.min_angle, o.gentle_angle, &out.margin);
  out.margin = 0.0;
  return out;
}

bool polylines_intersect(const Polyline2& a, const Polyline2& b) {
  if (a.size() < 2 || b.size() < 2) return false;
  return bg::intersects(to_boost(a), to_boost(b));
}

std::unique_ptr<PreparedCorridor> prepare_corridor(const Polyline2& reference,
                                                   const Polyline2& left, const Polyline2& right,
                                                   const CorridorOptions& o) {
  // Validate the raw input first so that errors name what the caller passed.
  make_polyline(reference, false, "reference");
  make_polyline(left, false, "left");
  make_polyline(right, false, "right");
  if (polylines_intersect(left, right)) {
    throw std::invalid_argument("left/right: the corridor's sides cross or touch");
  }
  auto c = std::unique_ptr<PreparedCorridor>(new PreparedCorridor{
      make_polyline(reference, false, "reference"), make_polyline(left, false, "left"),
      make_polyline(right, false, "right"), 0.0, 0.0});
  if (o.smooth) {
    const SmoothedPath l = smooth_boundary(left, CorridorSide::kRightOfBoundary, o.smoothing);
    const SmoothedPath r = smooth_boundary(right, CorridorSide::kLeftOfBoundary, o.smoothing);
    const SmoothedPath ref = smooth_reference(reference, o.smoothing);
    c->reference = Polyline(ref.elements, o.step, o.build_index);
    c->left = Polyline(l.elements, o.step, o.build_index);
    c->right = Polyline(r.elements, o.step, o.build_index);
    c->left_margin = l.margin;
    c->right_margin = r.margin;
  } else if (o.resample) {
    c->reference = Polyline(line_elements(reference), o.step, o.build_index);
    c->left = Polyline(line_elements(left), o.step, o.build_index);
    c->right = Polyline(line_elements(right), o.step, o.build_index);
  } else {
    c->reference = make_polyline(reference, o.build_index, "reference");
    c->left = make_polyline(left, o.build_index, "left");
    c->right = make_polyline(right, o.build_index, "right");
  }
  return c;
}

double corridor_width_at(const PreparedCorridor& c, double s, double reach) {
  const Point2 p = c.reference.point_at(s);
  const double h = c.reference.heading_at(s);
  const Point2 n{-std::sin(h), std::cos(h)};
  const Point2 a{p.x - reach * n.x, p.y - reach * n.y};
  const Point2 b{p.x + reach * n.x, p.y + reach * n.y};
  const auto lu = c.left.crossings(a, b);
  const auto ru = c.right.crossings(a, b);
  if (lu.empty() || ru.empty()) return std::numeric_limits<double>::infinity();
  // Offsets along the normal; the widest span between any right and left crossing bounds the
  // drivable cross-section from above.
  const double lmax = (*std::max_element(lu.begin(), lu.end()) - 0.5) * 2.0 * reach;
  const double rmin = (*std::min_element(ru.begin(), ru.end()) - 0.5) * 2.0 * reach;
  return lmax - rmin;
}

LateralTarget corridor_target(const PreparedCorridor& c, double s_from, double s_to,
                              double clearance, double preview, const Deadline* deadline) {
  LateralTarget t;
  t.s0 = s_from;
  t.step = 1.0;
  const double reach = 30.0;
  std::vector<double> raw;
  for (double s = s_from; s <= s_to + 1e-9; s += t.step) {
    if (deadline != nullptr && deadline->passed()) break;
    const Point2 p = c.reference.point_at(s);
    const double h = c.reference.heading_at(s);
    const Point2 n{-std::sin(h), std::cos(h)};
    const Point2 a{p.x - reach * n.x, p.y - reach * n.y}, b{p.x + reach * n.x, p.y + reach * n.y};
    // Offsets of the crossings nearest to the reference on each side.
    auto nearest = [&](const Polyline& side, double fallback) {
      double best = fallback;
      for (double u : side.crossings(a, b)) {
        const double o = (u - 0.5) * 2.0 * reach;
        if (std::abs(o) < std::abs(best)) best = o;
      }
      return best;
    };
    const double left = nearest(c.left, reach), right = nearest(c.right, -reach);
    const double lo = right + clearance, hi = left - clearance;
    raw.push_back(lo <= hi ? std::clamp(0.0, lo, hi) : 0.5 * (lo + hi));
  }
  // Anticipate: at each station, the largest shift needed within the preview ahead.
  if (raw.empty()) raw.push_back(0.0);
  const int ahead = static_cast<int>(std::ceil(preview / t.step));
  t.offset.resize(raw.size());
  for (size_t k = 0; k < raw.size(); ++k) {
    double v = raw[k];
    for (size_t q = k; q < std::min(raw.size(), k + ahead + 1); ++q) {
      if (std::abs(raw[q]) > std::abs(v)) v = raw[q];
    }
    t.offset[k] = v;
  }
  return t;
}

}  // namespace planner
