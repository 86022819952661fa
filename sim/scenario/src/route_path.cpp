#include "sim/scenario/route_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "route_jogs.hpp"
#include "sim/io/errors.hpp"

namespace sim {
namespace {

using planner::kPi;

double shape_length(const Polyline2& p) { return planner::polyline_length(p); }

// Corners at which the line turns back (by more than kFilletAngle) between segments long enough
// for an arc of at least kFilletMinRadius become circular arcs of radius up to kFilletRadius
// (real corners, e.g. a living street's 96 degrees, which dropping the vertex cut across); the
// arc's tangent points stay within kFilletShare of each adjacent segment. Shorter ones are
// dropped (SUMO's glitches) and corners under kFilletAngle stay sharp: an arc tighter than the
// corridor's offsets folds the side just as the corner does (issue 8, class 2).
constexpr double kFilletAngle = 1.5707963267948966;  // 90 deg: the corners that turn back
constexpr double kFilletRadius = 8.0;                // [m]
constexpr double kFilletMinRadius = 5.0;             // [m] about the corridor's widest offset
constexpr double kFilletShare = 0.45;
constexpr double kFilletStep = 0.0872664625997165;  // 5 deg per arc segment

struct Fillet {
  size_t first = 0, last = 0;  ///< indices of the arc's end points in the new line
  double angle = 0.0, radius = 0.0;
};

// Returns the rounded line; index[i] is the new index of old point i (for a rounded corner, its
// arc's first point).
Polyline2 fillet_corners(const Polyline2& in, std::vector<size_t>* index,
                         std::vector<Fillet>* fillets) {
  Polyline2 out;
  index->assign(in.size(), 0);
  for (size_t i = 0; i < in.size(); ++i) {
    index->at(i) = out.size();
    if (i == 0 || i + 1 == in.size()) {
      out.push_back(in[i]);
      continue;
    }
    const Point2 a = in[i - 1], b = in[i], c = in[i + 1];
    const double l1 = std::hypot(b.x - a.x, b.y - a.y), l2 = std::hypot(c.x - b.x, c.y - b.y);
    const double h1 = std::atan2(b.y - a.y, b.x - a.x), h2 = std::atan2(c.y - b.y, c.x - b.x);
    const double phi = std::remainder(h2 - h1, 2.0 * kPi);
    if (std::abs(phi) <= kFilletAngle || l1 <= 0.0 || l2 <= 0.0) {
      out.push_back(b);
      continue;
    }
    const double tan_half = std::tan(0.5 * std::abs(phi));
    const double tangent = std::min(kFilletRadius * tan_half, kFilletShare * std::min(l1, l2));
    const double radius = tangent / tan_half;
    if (radius < kFilletMinRadius) {
      // An arc tighter than the corridor's offsets would fold its inner side just the same: a
      // corner that turns back is dropped (the line cuts it, as SUMO's glitches are), any other
      // stays sharp.
      if (std::abs(phi) <= 0.5 * kPi) out.push_back(b);
      continue;
    }
    const Point2 start{b.x - tangent * std::cos(h1), b.y - tangent * std::sin(h1)};
    const double side = phi > 0.0 ? 1.0 : -1.0;  // centre to the left for a left turn
    const Point2 centre{start.x - side * radius * std::sin(h1),
                        start.y + side * radius * std::cos(h1)};
    const int steps = std::max(2, static_cast<int>(std::ceil(std::abs(phi) / kFilletStep)));
    Fillet f;
    f.first = out.size();
    f.angle = phi;
    f.radius = radius;
    for (int k = 0; k <= steps; ++k) {
      const double h = h1 + phi * k / steps;
      out.push_back(
          {centre.x + side * radius * std::sin(h), centre.y - side * radius * std::cos(h)});
    }
    f.last = out.size() - 1;
    fillets->push_back(f);
  }
  return out;
}

// The connection from edge route[i] to route[i + 1] for passenger cars nearest to lane
// `current`.
const Connection* next_connection(const RoadNetwork& net, const std::vector<std::string>& route,
                                  size_t i, int current, const std::string& file) {
  // Prefer the current lane if it continues; else the connecting lane nearest to it.
  const auto cons = net.connections(route[i], -1, route[i + 1]);
  if (cons.empty()) {
    throw InputError(file, "ego.route",
                     "edge '" + route[i + 1] + "' does not connect to '" + route[i] + "'");
  }
  const Connection* next = nullptr;
  int best = 1 << 30;
  for (const Connection* c : cons) {
    const int d = std::abs(c->from_lane - current);
    const Lane* fl = net.lane(route[i], c->from_lane);
    if (fl && fl->passenger && d < best) {
      best = d;
      next = c;
    }
  }
  if (next == nullptr)
    throw InputError(file, "ego.route", "no passenger connection from '" + route[i] + "'");
  return next;
}

// The passenger lane of `e` nearest to index `current` (the edge has fewer lanes than the index
// we came with).
const Lane& nearest_passenger_lane(const RoadNetwork& net, const Edge& e, int current,
                                   const std::string& file) {
  const Lane* l = nullptr;
  for (int k : e.lanes) {
    const Lane& c = net.lanes()[k];
    if (c.passenger && (l == nullptr || std::abs(c.index - current) < std::abs(l->index - current)))
      l = &c;
  }
  if (l == nullptr)
    throw InputError(file, "ego.route", "edge '" + e.id + "' has no passenger lane");
  return *l;
}

// The lanes the route drives, in order: on each edge the lane that connects to the next edge
// (nearest to the one it came on), and the junctions' internal lanes between (s0 still 0).
std::vector<PathPiece> route_pieces(const RoadNetwork& net, const std::vector<std::string>& route,
                                    int start_lane, const std::string& file, int lane_from,
                                    int lane) {
  std::vector<PathPiece> pieces;
  int current = start_lane;
  for (size_t i = 0; i < route.size(); ++i) {
    const Edge* e = net.edge(route[i]);
    if (e == nullptr)
      throw InputError(file, "ego.route", "edge '" + route[i] + "' is not in the map");
    if (lane_from >= 0 && static_cast<int>(i) >= lane_from && net.lane(route[i], lane) != nullptr) {
      current = lane;
    }
    const Lane* l = net.lane(route[i], current);
    const Connection* next = nullptr;
    if (i + 1 < route.size()) {
      next = next_connection(net, route, i, current, file);
      l = net.lane(route[i], next->from_lane);
    }
    if (l == nullptr) l = &nearest_passenger_lane(net, *e, current, file);
    pieces.push_back({l, 0.0, shape_length(l->shape), static_cast<int>(i)});
    if (next != nullptr) {
      for (const Lane* v : net.via_lanes(*next))
        pieces.push_back({v, 0.0, shape_length(v->shape), -1});
      current = next->to_lane;
    }
  }
  return pieces;
}

// A polyline and the arc length at each of its points.
struct Line {
  Polyline2 points;
  std::vector<double> s;
};

// Appends p to the line, sanitised: real maps have internal lanes of a few cm that point
// backwards and end segments of a few dm at a sharp angle, which offsetting the line by metres
// turns into spikes across the corridor. Points closer than kMinSegment to the last kept one are
// skipped (the path's end point, `last`, replaces the last kept one), and a kept point at which
// the line turns back by more than 90 degrees is dropped.
void add_point(Line& line, Point2 p, bool last) {
  constexpr double kMinSegment = 0.2;  // [m]
  constexpr double kShortPiece = 1.0;  // [m] a backward turn next to a piece this short is a glitch
  auto& L = line.points;
  while (L.size() >= 2) {
    const Point2 a = L[L.size() - 2], b = L.back();
    if ((b.x - a.x) * (p.x - b.x) + (b.y - a.y) * (p.y - b.y) >= 0.0) break;
    // A real corner between long segments stays (and is rounded below).
    if (std::min(std::hypot(b.x - a.x, b.y - a.y), std::hypot(p.x - b.x, p.y - b.y)) >= kShortPiece)
      break;
    L.pop_back();
    line.s.pop_back();
  }
  if (!L.empty() && std::hypot(p.x - L.back().x, p.y - L.back().y) < kMinSegment) {
    if (!last || L.size() < 2) return;
    L.pop_back();  // the path's last point is its end: keep it instead
    line.s.pop_back();
  }
  const double d = L.empty() ? 0.0 : std::hypot(p.x - L.back().x, p.y - L.back().y);
  line.s.push_back(line.s.empty() ? 0.0 : line.s.back() + d);
  L.push_back(p);
}

// Joins the pieces' shapes into `line`; returns the index of each piece's first point in it (the
// line's point that its first point became, or the kept point it was too close to).
std::vector<size_t> join_shapes(const std::vector<PathPiece>& pieces, Line& line) {
  std::vector<size_t> first(pieces.size());
  for (size_t k = 0; k < pieces.size(); ++k) {
    if (pieces[k].skipped) {
      first[k] = line.points.size() - 1;
      continue;
    }
    const Polyline2 shape = jogs::eased_shape(pieces[k]);
    for (size_t q = 0; q < shape.size(); ++q) {
      add_point(line, shape[q], k + 1 == pieces.size() && q + 1 == shape.size());
      if (q == 0) first[k] = line.points.size() - 1;  // its point, or the one it was close to
    }
    first[k] = std::min(first[k], line.points.size() - 1);
  }
  return first;
}

// Rounds the line's sharp corners (fillet_corners), moves the pieces' first points along and
// recomputes the arc lengths; returns the rounded corners.
std::vector<PathTurn> round_corners(Line& line, std::vector<size_t>& first) {
  std::vector<size_t> index;
  std::vector<Fillet> fillets;
  line.points = fillet_corners(line.points, &index, &fillets);
  for (size_t& f : first) f = index[std::min(f, index.size() - 1)];
  line.s.assign(1, 0.0);
  for (size_t k = 1; k < line.points.size(); ++k) {
    line.s.push_back(line.s.back() + std::hypot(line.points[k].x - line.points[k - 1].x,
                                                line.points[k].y - line.points[k - 1].y));
  }
  std::vector<PathTurn> corners;
  for (const Fillet& f : fillets)
    corners.push_back({line.s[f.first], line.s[f.last], f.angle, f.radius});
  return corners;
}

}  // namespace

RoutePath RoutePath::build(const RoadNetwork& net, const std::vector<std::string>& route,
                           int start_lane, const std::string& file, int lane_from, int lane) {
  RoutePath path;
  path.pieces_ = route_pieces(net, route, start_lane, file, lane_from, lane);
  jogs::ease_steps(net, path.pieces_);
  for (const PathPiece& p : path.pieces_) path.id_ += (path.id_.empty() ? "" : ">") + p.lane->id;
  Line line;
  std::vector<size_t> first = join_shapes(path.pieces_, line);
  path.corners_ = round_corners(line, first);
  path.line_ = std::move(line.points);
  path.line_s_ = std::move(line.s);
  double s = 0.0;
  for (size_t k = 0; k < path.pieces_.size(); ++k) {
    s = std::max(s, path.line_s_[std::min(first[k], path.line_.size() - 1)]);
    path.pieces_[k].s0 = s;
  }
  path.length_ = path.line_s_.back();
  if (path.line_.size() < 2)
    throw InputError(file, "ego.route", "the route's lanes have no length");
  return path;
}

double RoutePath::s_of(const std::string& edge, double pos) const {
  for (const auto& piece : pieces_) {
    if (piece.lane->edge == edge && piece.route_index >= 0) {
      const double scale = piece.lane->length > 0 ? piece.length / piece.lane->length : 1.0;
      return piece.s0 + std::clamp(pos * scale, 0.0, piece.length);
    }
  }
  return -1.0;
}

double RoutePath::offset_at(double s, int piece) const {
  const size_t k = static_cast<size_t>(std::clamp(piece, 0, static_cast<int>(pieces_.size()) - 1));
  const PathPiece& p = pieces_[k];
  if (p.ramp_start <= 0.0 && p.ramp_end <= 0.0) return 0.0;
  const double end = k + 1 < pieces_.size() ? pieces_[k + 1].s0 : length_;
  return jogs::piece_offset(p, std::clamp(s - p.s0, 0.0, end - p.s0), end - p.s0);
}

int RoutePath::piece_at(double s) const {
  int k = 0;
  for (size_t i = 0; i < pieces_.size(); ++i) {
    if (pieces_[i].s0 <= s) k = static_cast<int>(i);
  }
  return k;
}

Point2 RoutePath::point_at(double s) const {
  s = std::clamp(s, 0.0, length_);
  const auto it = std::upper_bound(line_s_.begin(), line_s_.end(), s);
  const size_t k = std::clamp<size_t>(it - line_s_.begin(), 1, line_.size() - 1);
  const double seg = line_s_[k] - line_s_[k - 1];
  const double f = seg > 0 ? (s - line_s_[k - 1]) / seg : 0.0;
  return {line_[k - 1].x + f * (line_[k].x - line_[k - 1].x),
          line_[k - 1].y + f * (line_[k].y - line_[k - 1].y)};
}

double RoutePath::heading_at(double s) const {
  s = std::clamp(s, 0.0, length_);
  const auto it = std::upper_bound(line_s_.begin(), line_s_.end(), s);
  const size_t k = std::clamp<size_t>(it - line_s_.begin(), 1, line_.size() - 1);
  return std::atan2(line_[k].y - line_[k - 1].y, line_[k].x - line_[k - 1].x);
}

std::vector<PathTurn> RoutePath::turns() const {
  // Headings from chords over 1 m, so that SUMO's tiny end segments do not count as turns.
  auto chord = [this](double a, double b) {
    const Point2 p = point_at(a), q = point_at(b);
    return std::atan2(q.y - p.y, q.x - p.x);
  };
  // The passage's tightest part, from chord headings every 0.5 m over it and 0.5 m either side
  // (the span of the chords of its entry and exit headings).
  auto tightest_part = [&](const PathTurn& t) {
    std::vector<double> s, h;
    for (double u = t.s0 - 0.5; u <= t.s1 + 0.5 + 1e-9; u += 0.5) {
      s.push_back(u);
      h.push_back(chord(u - 0.5, u + 0.5));
    }
    return tightest_turn_radius(s, h);
  };
  std::vector<PathTurn> out;
  for (size_t k = 0; k < pieces_.size(); ++k) {
    if (!pieces_[k].lane->internal) continue;
    size_t e = k;
    while (e + 1 < pieces_.size() && pieces_[e + 1].lane->internal) ++e;
    PathTurn t;
    t.s0 = pieces_[k].s0;
    t.s1 = pieces_[e].s0 + pieces_[e].length;
    t.radius = std::numeric_limits<double>::infinity();
    out.push_back(t);
    k = e;
  }
  // A rounded corner (it turned back) at a junction's ends is part of that turn, which then spans
  // it and is at most as wide as its arc; corners elsewhere are turns alone.
  const size_t junction_turns = out.size();
  std::vector<double> cusp_radius(junction_turns, std::numeric_limits<double>::infinity());
  for (const PathTurn& c : corners_) {
    bool covered = false;
    for (size_t k = 0; k < junction_turns; ++k) {
      PathTurn& t = out[k];
      if (c.s0 >= t.s1 + 1.0 || c.s1 <= t.s0 - 1.0) continue;
      covered = true;
      t.s0 = std::min(t.s0, c.s0);
      t.s1 = std::max(t.s1, c.s1);
      cusp_radius[k] = std::min(cusp_radius[k], c.radius);
    }
    if (!covered) out.push_back(c);
  }
  for (size_t k = 0; k < junction_turns; ++k) {
    PathTurn& t = out[k];
    const double in = chord(t.s0 - 1.0, t.s0), outh = chord(t.s1, t.s1 + 1.0);
    t.angle = std::remainder(outh - in, 2.0 * kPi);
    t.radius = std::abs(t.angle) < kTurnKinkAngle ? std::numeric_limits<double>::infinity()
                                                  : (t.s1 - t.s0) / std::abs(t.angle);
    t.radius = std::min({t.radius, cusp_radius[k], tightest_part(t)});
  }
  std::sort(out.begin(), out.end(),
            [](const PathTurn& a, const PathTurn& b) { return a.s0 < b.s0; });
  return out;
}

Polyline2 slice_samples(const Polyline2& line, const std::vector<double>& s, double s0, double s1,
                        Point2 first, Point2 last) {
  Polyline2 out{first};
  const auto a = std::upper_bound(s.begin(), s.end(), s0 + 1e-6);
  const auto b = std::lower_bound(a, s.end(), s1 - 1e-6);
  out.insert(out.end(), line.begin() + (a - s.begin()), line.begin() + (b - s.begin()));
  out.push_back(last);
  return out;
}

Polyline2 RoutePath::slice(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, length_);
  s1 = std::clamp(s1, s0, length_);
  return slice_samples(line_, line_s_, s0, s1, point_at(s0), point_at(s1));
}

planner::Projection RoutePath::project_near(Point2 p, double s_hint, double back,
                                            double ahead) const {
  return PathWindow(*this, s_hint, back, ahead).project(p);
}

PathWindow::PathWindow(const RoutePath& path, double s_hint, double back, double ahead)
    : s0_(std::max(0.0, s_hint - back)), line_(path.slice(s0_, s_hint + ahead), false) {}

planner::Projection PathWindow::project(Point2 p) const {
  planner::Projection pr = line_.project(p, planner::ProjectionMethod::kLinear);
  pr.s += s0_;
  return pr;
}

}  // namespace sim
