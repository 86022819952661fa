#include "sim/render/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/stats.hpp"

namespace sim {
namespace {

using planner::kPi;
const int kFont = cv::FONT_HERSHEY_SIMPLEX;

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

}  // namespace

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

std::vector<Series> trajectory_series(const std::vector<double>& t,
                                      const std::vector<planner::State>& s,
                                      const std::vector<planner::Control>& u,
                                      const planner::Limits& lim,
                                      const planner::VehicleParams& veh) {
  const double k_max = lim.kappa_max(veh), dk_max = lim.dkappa_max(veh);
  std::vector<Series> out(8);
  out[0] = {"heading", "rad", {}, {}, {}, {}, NAN, NAN};
  out[1] = {"curvature", "1/m", {}, {}, {}, {}, -k_max, k_max};
  out[2] = {"curvature rate", "1/(m s)", {}, {}, {}, {}, -dk_max, dk_max};
  out[3] = {"speed", "m/s", {}, {}, {}, {}, 0.0, NAN};
  out[4] = {"acceleration", "m/s^2", {}, {}, {}, {}, lim.a_min, lim.a_max};
  out[5] = {"jerk", "m/s^3", {}, {}, {}, {}, lim.j_min, lim.j_max};
  out[6] = {"centripetal acc.", "m/s^2", {}, {}, {}, {}, -lim.centri_acc_max, lim.centri_acc_max};
  out[7] = {"centripetal jerk", "m/s^3", {}, {}, {}, {}, -lim.centri_jerk_max, lim.centri_jerk_max};
  for (size_t k = 0; k < s.size() && k < t.size(); ++k) {
    const planner::State& x = s[k];
    planner::Control c = k < u.size() ? u[k] : (u.empty() ? planner::Control{} : u.back());
    const double vals[8] = {x.theta,
                            x.kappa,
                            c.dkappa,
                            x.v,
                            x.a,
                            c.j,
                            x.v * x.v * x.kappa,
                            2 * x.v * x.a * x.kappa + x.v * x.v * c.dkappa};
    for (int q = 0; q < 8; ++q) {
      out[q].t.push_back(t[k]);
      out[q].values.push_back(vals[q]);
    }
  }
  return out;
}

cv::Mat render_profile(const std::vector<Series>& series, const std::string& title, int width,
                       int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, cv::Point(10, 22), 0.6, cv::Scalar(0, 0, 0), false);
  const int cols = 2, rows = static_cast<int>((series.size() + 1) / 2);
  const int top = 34, cell_w = width / cols, cell_h = (height - top) / std::max(rows, 1);
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const int cx = static_cast<int>(k % cols) * cell_w,
              cy = top + static_cast<int>(k / cols) * cell_h;
    const cv::Rect area(cx + 62, cy + 20, cell_w - 80, cell_h - 48);
    // Ranges include the limits so they are visible.
    double t0 = INFINITY, t1 = -INFINITY, v0 = INFINITY, v1 = -INFINITY;
    for (const auto* ts : {&s.t, &s.t2}) {
      for (double x : *ts) {
        t0 = std::min(t0, x);
        t1 = std::max(t1, x);
      }
    }
    for (const auto* vs : {&s.values, &s.values2}) {
      for (double x : *vs) {
        if (!std::isfinite(x)) continue;
        v0 = std::min(v0, x);
        v1 = std::max(v1, x);
      }
    }
    for (double l : {s.lo, s.hi}) {
      if (std::isfinite(l)) {
        v0 = std::min(v0, l);
        v1 = std::max(v1, l);
      }
    }
    if (!std::isfinite(t0)) t0 = 0, t1 = 1;
    if (!std::isfinite(v0)) v0 = -1, v1 = 1;
    if (t1 - t0 < 1e-9) t1 = t0 + 1;
    if (v1 - v0 < 1e-9) {
      v0 -= 0.5;
      v1 += 0.5;
    }
    const double pad = 0.06 * (v1 - v0);
    v0 -= pad;
    v1 += pad;
    auto X = [&](double t) { return area.x + (t - t0) / (t1 - t0) * area.width; };
    auto Y = [&](double v) { return area.y + area.height - (v - v0) / (v1 - v0) * area.height; };
    cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
    // Ticks and labels.
    const double tstep = nice((t1 - t0) / 5), vstep = nice((v1 - v0) / 4);
    for (double tt = std::ceil(t0 / tstep) * tstep; tt <= t1 + 1e-9; tt += tstep) {
      const int x = static_cast<int>(std::lround(X(tt)));
      cv::line(img, cv::Point(x, area.y + area.height), cv::Point(x, area.y + area.height + 4),
               cv::Scalar(0, 0, 0), 1);
      cv::line(img, cv::Point(x, area.y), cv::Point(x, area.y + area.height),
               cv::Scalar(230, 230, 230), 1);
      text(img, fmt(tt, tstep < 1 ? 1 : 0), cv::Point(x - 10, area.y + area.height + 17), 0.38,
           cv::Scalar(0, 0, 0), false);
    }
    for (double vv = std::ceil(v0 / vstep) * vstep; vv <= v1 + 1e-9; vv += vstep) {
      const int y = static_cast<int>(std::lround(Y(vv)));
      cv::line(img, cv::Point(area.x - 4, y), cv::Point(area.x, y), cv::Scalar(0, 0, 0), 1);
      cv::line(img, cv::Point(area.x, y), cv::Point(area.x + area.width, y),
               cv::Scalar(230, 230, 230), 1);
      const int prec = vstep >= 1 ? 0 : vstep >= 0.1 ? 1 : vstep >= 0.01 ? 2 : 3;
      text(img, fmt(std::abs(vv) < 1e-12 ? 0.0 : vv, prec), cv::Point(cx + 4, y + 4), 0.38,
           cv::Scalar(0, 0, 0), false);
    }
    cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
    for (double l : {s.lo, s.hi}) {
      if (!std::isfinite(l)) continue;
      const int y = static_cast<int>(std::lround(Y(l)));
      cv::line(img, cv::Point(area.x, y), cv::Point(area.x + area.width, y), cv::Scalar(0, 0, 220),
               1, cv::LINE_AA);
    }
    auto curve = [&](const std::vector<double>& ts, const std::vector<double>& vs,
                     const cv::Scalar& c) {
      std::vector<cv::Point> pts;
      for (size_t q = 0; q < ts.size() && q < vs.size(); ++q) {
        if (!std::isfinite(vs[q])) continue;
        pts.emplace_back(static_cast<int>(std::lround(X(ts[q]))),
                         static_cast<int>(std::lround(Y(vs[q]))));
      }
      if (pts.size() >= 2) cv::polylines(img, pts, false, c, 2, cv::LINE_AA);
    };
    curve(s.t2, s.values2, colors::kGuess);
    curve(s.t, s.values, colors::kPlan);
    text(img, s.name + " [" + s.unit + "]", cv::Point(area.x, area.y - 5), 0.45,
         cv::Scalar(0, 0, 0), false);
    text(img, "t [s]", cv::Point(area.x + area.width - 28, area.y + area.height + 30), 0.38,
         cv::Scalar(0, 0, 0), false);
  }
  return img;
}

cv::Mat render_histograms(const std::vector<double>& solve_ms,
                          const std::vector<double>& iterations, double cutoff_ms,
                          const std::string& title, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, cv::Point(10, 22), 0.6, cv::Scalar(0, 0, 0), false);
  auto hist = [&](const std::vector<double>& data, double bin, double xmax, const cv::Rect& area,
                  const std::string& label, double mark) {
    const int nb = std::max(1, static_cast<int>(std::ceil(xmax / bin)));
    std::vector<int> counts(nb, 0);
    for (double x : data) counts[std::clamp(static_cast<int>(std::floor(x / bin)), 0, nb - 1)]++;
    const int cmax = std::max(1, *std::max_element(counts.begin(), counts.end()));
    cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
    for (int b = 0; b < nb; ++b) {
      const int x0 =
          area.x + static_cast<int>(std::lround(static_cast<double>(b) / nb * area.width));
      const int x1 =
          area.x + static_cast<int>(std::lround(static_cast<double>(b + 1) / nb * area.width));
      const int h =
          static_cast<int>(std::lround(static_cast<double>(counts[b]) / cmax * (area.height - 4)));
      if (h > 0)
        cv::rectangle(img, cv::Point(x0 + 1, area.y + area.height - h),
                      cv::Point(std::max(x0 + 1, x1 - 1), area.y + area.height), colors::kPlan,
                      cv::FILLED);
    }
    const double xs = nice(xmax / 6);
    for (double x = 0; x <= xmax + 1e-9; x += xs) {
      const int px = area.x + static_cast<int>(std::lround(x / xmax * area.width));
      cv::line(img, cv::Point(px, area.y + area.height), cv::Point(px, area.y + area.height + 4),
               cv::Scalar(0, 0, 0), 1);
      text(img, fmt(x, xs < 1 ? 1 : 0), cv::Point(px - 8, area.y + area.height + 18), 0.4,
           cv::Scalar(0, 0, 0), false);
    }
    const double ys = std::max(1.0, nice(cmax / 4.0));
    for (double c = 0; c <= cmax + 1e-9; c += ys) {
      const int py =
          area.y + area.height - static_cast<int>(std::lround(c / cmax * (area.height - 4)));
      cv::line(img, cv::Point(area.x - 4, py), cv::Point(area.x, py), cv::Scalar(0, 0, 0), 1);
      text(img, fmt(c, 0), cv::Point(area.x - 40, py + 4), 0.4, cv::Scalar(0, 0, 0), false);
    }
    if (std::isfinite(mark) && mark <= xmax) {
      const int px = area.x + static_cast<int>(std::lround(mark / xmax * area.width));
      cv::line(img, cv::Point(px, area.y), cv::Point(px, area.y + area.height),
               cv::Scalar(0, 0, 220), 2);
      text(img, "cutoff " + fmt(mark, 0) + " ms", cv::Point(px - 90, area.y + 16), 0.45,
           cv::Scalar(0, 0, 220), false);
    }
    text(img, label, cv::Point(area.x, area.y - 6), 0.5, cv::Scalar(0, 0, 0), false);
    text(img, std::to_string(data.size()) + " cycles",
         cv::Point(area.x + area.width - 90, area.y - 6), 0.45, cv::Scalar(0, 0, 0), false);
  };
  const int half = width / 2;
  const double tmax = std::max(
      cutoff_ms * 1.1, max_of(solve_ms.empty() ? std::vector<double>{1.0} : solve_ms) * 1.02);
  hist(solve_ms, std::max(0.5, nice(tmax / 60)), tmax, cv::Rect(60, 60, half - 90, height - 110),
       "computation time [ms]", cutoff_ms);
  const double imax =
      std::max(10.0, max_of(iterations.empty() ? std::vector<double>{1.0} : iterations) + 1);
  hist(iterations, 1.0, imax, cv::Rect(half + 60, 60, half - 90, height - 110),
       "iterations per cycle", NAN);
  return img;
}

SceneInput cycle_scene(const RunData& run, int cycle) {
  SceneInput s;
  s.road = &run.road;
  double t = 0.0;
  std::string status;
  int iters = 0;
  double ms = 0.0;
  for (const CycleRecord& c : run.cycles) {
    if (c.cycle == cycle) {
      t = c.t;
      status = c.status;
      iters = c.iterations;
      ms = c.solve_ms;
    }
  }
  // The corridor as the optimizer used it; a run without that record (before
  // corridors_used.csv) shows the corridor as it was built.
  for (const auto* recorded : {&run.used_corridors, &run.corridors}) {
    const auto cor = recorded->find(cycle);
    if (cor == recorded->end() || cor->second.reference.size() < 2) continue;
    s.reference = cor->second.reference;
    s.left = cor->second.left;
    s.right = cor->second.right;
    break;
  }
  const auto pl = run.plans.find(cycle);
  if (pl != run.plans.end()) {
    s.plan = pl->second.states;
    s.guess = pl->second.guess;
  }
  s.has_ego = true;
  s.ego = run.ego_at(t);
  s.vehicle = run.vehicle;
  s.circles = run.circles;
  s.actors = run.actors_at(t);
  std::ostringstream cap;
  cap << run.summary.value("scenario", std::string("run")) << "   t = " << fmt(t, 1)
      << " s   cycle " << cycle;
  s.caption.push_back(cap.str());
  std::ostringstream st;
  st << "planner: " << status << ", " << iters << " iterations, " << fmt(ms, 2) << " ms";
  s.caption.push_back(st.str());
  return s;
}

cv::Mat render_overview(const RunData& run, const View& v) {
  cv::Mat img(v.height, v.width, CV_8UC3, colors::kBackground);
  draw_road(img, run.road, v);
  if (!run.actors.empty()) {
    for (const ActorSample& a : run.actors.front()) {
      if (a.kind == "parked") box(img, a.box, v, colors::kParked, cv::Scalar(60, 60, 60));
    }
  }
  double vmax = 0.1;
  for (const auto& s : run.trajectory) vmax = std::max(vmax, s.s.v);
  auto color_of = [&](double speed) {
    cv::Mat one(
        1, 1, CV_8UC1,
        cv::Scalar(static_cast<int>(std::lround(255.0 * std::clamp(speed / vmax, 0.0, 1.0)))));
    cv::Mat c;
    cv::applyColorMap(one, c, cv::COLORMAP_JET);
    const cv::Vec3b b = c.at<cv::Vec3b>(0, 0);
    return cv::Scalar(b[0], b[1], b[2]);
  };
  for (size_t k = 1; k < run.trajectory.size(); ++k) {
    const cv::Point2d a = v.px({run.trajectory[k - 1].s.x, run.trajectory[k - 1].s.y});
    const cv::Point2d b = v.px({run.trajectory[k].s.x, run.trajectory[k].s.y});
    cv::line(img, cv::Point(std::lround(a.x), std::lround(a.y)),
             cv::Point(std::lround(b.x), std::lround(b.y)), color_of(run.trajectory[k].s.v), 3,
             cv::LINE_AA);
  }
  // Where the planner fell back, and the collision spot.
  for (const CycleRecord& c : run.cycles) {
    if (!c.fallback) continue;
    const planner::State e = run.ego_at(c.t);
    const cv::Point2d p = v.px({e.x, e.y});
    const cv::Point q(std::lround(p.x), std::lround(p.y));
    cv::line(img, q + cv::Point(-5, -5), q + cv::Point(5, 5), cv::Scalar(0, 0, 200), 2);
    cv::line(img, q + cv::Point(-5, 5), q + cv::Point(5, -5), cv::Scalar(0, 0, 200), 2);
  }
  if (run.summary.contains("collisions")) {
    for (const auto& c : run.summary["collisions"]) {
      const planner::State e = run.ego_at(c.value("time", 0.0));
      const cv::Point2d p = v.px({e.x, e.y});
      cv::circle(img, cv::Point(std::lround(p.x), std::lround(p.y)), 12, cv::Scalar(0, 0, 255), 3,
                 cv::LINE_AA);
    }
  }
  // Colour bar.
  const cv::Rect bar(v.width - 60, 100, 18, std::max(60, v.height - 220));
  for (int y = 0; y < bar.height; ++y) {
    cv::line(img, cv::Point(bar.x, bar.y + y), cv::Point(bar.x + bar.width, bar.y + y),
             color_of(vmax * (1.0 - static_cast<double>(y) / bar.height)), 1);
  }
  cv::rectangle(img, bar, cv::Scalar(0, 0, 0), 1);
  text(img, fmt(vmax, 1), cv::Point(bar.x - 6, bar.y - 6), 0.45, cv::Scalar(0, 0, 0), false);
  text(img, "0", cv::Point(bar.x + 4, bar.y + bar.height + 16), 0.45, cv::Scalar(0, 0, 0), false);
  text(img, "m/s", cv::Point(bar.x - 4, bar.y + bar.height + 34), 0.45, cv::Scalar(0, 0, 0), false);
  scale_bar_and_north(img, v);
  std::ostringstream cap;
  cap << run.summary.value("scenario", std::string("run")) << ": "
      << run.summary.value("outcome", std::string("?")) << " after "
      << fmt(run.summary.value("sim_time_s", 0.0), 1) << " s";
  text(img, cap.str(), cv::Point(10, 22), 0.6, cv::Scalar(0, 0, 0), true);
  text(img, "x: planner fell back   o: collision", cv::Point(10, 46), 0.5, cv::Scalar(0, 0, 0),
       true);
  return img;
}

std::vector<std::string> render_run(const RunData& run, const RenderOptions& o) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  // Asked cycles must exist: checked before anything is written.
  for (int c : o.cycles) {
    const bool known = std::any_of(run.cycles.begin(), run.cycles.end(),
                                   [c](const CycleRecord& r) { return r.cycle == c; });
    if (!known) {
      throw InputError(run.dir + "/cycles.csv", "cycle",
                       "no cycle " + std::to_string(c) + " in this run (it has " +
                           std::to_string(run.cycles.size()) + " cycles)");
    }
  }
  const std::string dir = run.dir + "/images";
  make_dirs(dir);
  auto save = [&](const std::string& name, const cv::Mat& img) {
    const std::string f = dir + "/" + name;
    if (!cv::imwrite(f, img)) throw std::runtime_error(f + ": cannot write the image");
    files.push_back(f);
  };
  // Bounds of the drive.
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const auto& s : run.trajectory) {
    x0 = std::min(x0, s.s.x);
    y0 = std::min(y0, s.s.y);
    x1 = std::max(x1, s.s.x);
    y1 = std::max(y1, s.s.y);
  }
  if (!std::isfinite(x0)) x0 = y0 = 0, x1 = y1 = 1;
  save("overview.png", render_overview(run, View::fit(x0, y0, x1, y1, o.width, o.height, 30.0)));
  // Profiles of the executed trajectory (jerk and curvature rate by differences).
  {
    std::vector<double> t;
    std::vector<planner::State> st;
    std::vector<planner::Control> u;
    for (size_t k = 0; k < run.trajectory.size(); ++k) {
      t.push_back(run.trajectory[k].t);
      st.push_back(run.trajectory[k].s);
      if (k + 1 < run.trajectory.size()) {
        const double dt = std::max(1e-9, run.trajectory[k + 1].t - run.trajectory[k].t);
        u.push_back({(run.trajectory[k + 1].s.a - run.trajectory[k].s.a) / dt,
                     (run.trajectory[k + 1].s.kappa - run.trajectory[k].s.kappa) / dt});
      }
    }
    save("profile_run.png",
         render_profile(trajectory_series(t, st, u, run.settings.limits, run.vehicle),
                        run.summary.value("scenario", std::string("run")) + ": executed trajectory",
                        o.width, static_cast<int>(o.width * 0.9)));
  }
  {
    std::vector<double> ms, it;
    for (const CycleRecord& c : run.cycles) {
      ms.push_back(c.solve_ms);
      it.push_back(c.iterations);
    }
    const double cutoff = run.settings.options.time_budget_ms;
    save("latency_hist.png", render_histograms(ms, it, cutoff,
                                               run.summary.value("scenario", std::string("run")) +
                                                   ": planner per cycle",
                                               o.width, o.width / 2));
  }
  // Scene images: the asked cycles, or the first, the hardest and the last.
  std::vector<int> cycles = o.cycles;
  if (cycles.empty() && !run.cycles.empty()) {
    int hardest = run.cycles.front().cycle, most = -1;
    for (const CycleRecord& c : run.cycles) {
      if (c.iterations > most) {
        most = c.iterations;
        hardest = c.cycle;
      }
    }
    cycles = {run.cycles.front().cycle, hardest, run.cycles.back().cycle};
  }
  const double ppm = o.px_per_m > 0 ? o.px_per_m : o.width / std::max(o.window_m, 1.0);
  auto scene_view = [&](const planner::State& e) {
    View v = o.window_m > 0 || o.px_per_m > 0
                 ? View::around({e.x, e.y}, o.width / ppm, o.width, o.height)
                 : View::fit(x0, y0, x1, y1, o.width, o.height, 30.0);
    return v;
  };
  for (int c : cycles) {
    const SceneInput s = cycle_scene(run, c);
    const std::string name = cycle_name(c);
    save(name + ".png", render_scene(s, scene_view(s.ego)));
    const auto pl = run.plans.find(c);
    if (pl != run.plans.end() && !pl->second.states.empty()) {
      const double dt = run.settings.dt;
      std::vector<double> t(pl->second.states.size());
      for (size_t k = 0; k < t.size(); ++k) t[k] = k * dt;
      const planner::Limits& lim = run.settings.limits;
      auto series = trajectory_series(t, pl->second.states, pl->second.controls, lim, run.vehicle);
      const auto guess = trajectory_series(t, pl->second.guess, {}, lim, run.vehicle);
      for (size_t q = 0; q < series.size(); ++q) {
        if (q == 2 || q == 5 || q == 7) continue;  // rates of the guess are not recorded
        series[q].t2 = guess[q].t;
        series[q].values2 = guess[q].values;
      }
      save("profile_" + name + ".png",
           render_profile(series, s.caption.front() + ": plan (dark) and initial guess (light)",
                          o.width, static_cast<int>(o.width * 0.9)));
    }
  }
  if (o.video) {
    const std::string f = run.dir + "/video.avi";
    cv::VideoWriter vw(f, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                       cv::Size(o.width, o.height));
    if (!vw.isOpened()) throw std::runtime_error(f + ": cannot open a video writer (MJPG)");
    for (const CycleRecord& c : run.cycles) {
      const SceneInput s = cycle_scene(run, c.cycle);
      vw.write(render_scene(s, scene_view(s.ego)));
    }
    vw.release();
    files.push_back(f);
  }
  return files;
}

}  // namespace sim
