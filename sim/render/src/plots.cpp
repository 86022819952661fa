#include "sim/render/plots.hpp"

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

namespace {

// One panel of the profile figure: its plot area, the ranges it shows and the mapping to pixels.
struct Panel {
  cv::Rect area;
  int left = 0;  // the panel's left edge (value labels)
  double t0 = 0, t1 = 1, v0 = -1, v1 = 1;
  double X(double t) const { return area.x + (t - t0) / (t1 - t0) * area.width; }
  double Y(double v) const { return area.y + area.height - (v - v0) / (v1 - v0) * area.height; }
};

// The ranges of a series' panel: both curves' and the limits' (so that they are visible), padded.
void fit_ranges(const Series& s, Panel* p) {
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
  p->t0 = t0;
  p->t1 = t1;
  p->v0 = v0 - pad;
  p->v1 = v1 + pad;
}

// The panel's ticks, grid lines and tick labels on both axes.
void draw_ticks(cv::Mat& img, const Panel& p) {
  const cv::Rect& area = p.area;
  const double tstep = nice((p.t1 - p.t0) / 5), vstep = nice((p.v1 - p.v0) / 4);
  for (double tt = std::ceil(p.t0 / tstep) * tstep; tt <= p.t1 + 1e-9; tt += tstep) {
    const int x = static_cast<int>(std::lround(p.X(tt)));
    cv::line(img, cv::Point(x, area.y + area.height), cv::Point(x, area.y + area.height + 4),
             cv::Scalar(0, 0, 0), 1);
    cv::line(img, cv::Point(x, area.y), cv::Point(x, area.y + area.height),
             cv::Scalar(230, 230, 230), 1);
    text(img, fmt(tt, tstep < 1 ? 1 : 0), cv::Point(x - 10, area.y + area.height + 17), 0.38,
         cv::Scalar(0, 0, 0), false);
  }
  for (double vv = std::ceil(p.v0 / vstep) * vstep; vv <= p.v1 + 1e-9; vv += vstep) {
    const int y = static_cast<int>(std::lround(p.Y(vv)));
    cv::line(img, cv::Point(area.x - 4, y), cv::Point(area.x, y), cv::Scalar(0, 0, 0), 1);
    cv::line(img, cv::Point(area.x, y), cv::Point(area.x + area.width, y),
             cv::Scalar(230, 230, 230), 1);
    const int prec = vstep >= 1 ? 0 : vstep >= 0.1 ? 1 : vstep >= 0.01 ? 2 : 3;
    text(img, fmt(std::abs(vv) < 1e-12 ? 0.0 : vv, prec), cv::Point(p.left + 4, y + 4), 0.38,
         cv::Scalar(0, 0, 0), false);
  }
}

// One curve of a panel (non-finite values left out).
void draw_curve(cv::Mat& img, const Panel& p, const std::vector<double>& ts,
                const std::vector<double>& vs, const cv::Scalar& c) {
  std::vector<cv::Point> pts;
  for (size_t q = 0; q < ts.size() && q < vs.size(); ++q) {
    if (!std::isfinite(vs[q])) continue;
    pts.emplace_back(static_cast<int>(std::lround(p.X(ts[q]))),
                     static_cast<int>(std::lround(p.Y(vs[q]))));
  }
  if (pts.size() >= 2) cv::polylines(img, pts, false, c, 2, cv::LINE_AA);
}

// One series' panel in the cell whose top left corner is (cx, cy): frame, ticks, limits in red,
// the initial guess, the plan and the labels.
void draw_panel(cv::Mat& img, const Series& s, int cx, int cy, int cell_w, int cell_h) {
  Panel p;
  p.area = cv::Rect(cx + 62, cy + 20, cell_w - 80, cell_h - 48);
  p.left = cx;
  fit_ranges(s, &p);
  const cv::Rect& area = p.area;
  cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
  draw_ticks(img, p);
  cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
  for (double l : {s.lo, s.hi}) {
    if (!std::isfinite(l)) continue;
    const int y = static_cast<int>(std::lround(p.Y(l)));
    cv::line(img, cv::Point(area.x, y), cv::Point(area.x + area.width, y), cv::Scalar(0, 0, 220), 1,
             cv::LINE_AA);
  }
  draw_curve(img, p, s.t2, s.values2, colors::kGuess);
  draw_curve(img, p, s.t, s.values, colors::kPlan);
  text(img, s.name + " [" + s.unit + "]", cv::Point(area.x, area.y - 5), 0.45, cv::Scalar(0, 0, 0),
       false);
  text(img, "t [s]", cv::Point(area.x + area.width - 28, area.y + area.height + 30), 0.38,
       cv::Scalar(0, 0, 0), false);
}

// The bars of a histogram of `data` in bins of `bin` up to `xmax`; returns the largest count.
int draw_bars(cv::Mat& img, const std::vector<double>& data, double bin, double xmax,
              const cv::Rect& area) {
  const int nb = std::max(1, static_cast<int>(std::ceil(xmax / bin)));
  std::vector<int> counts(nb, 0);
  for (double x : data) counts[std::clamp(static_cast<int>(std::floor(x / bin)), 0, nb - 1)]++;
  const int cmax = std::max(1, *std::max_element(counts.begin(), counts.end()));
  cv::rectangle(img, area, cv::Scalar(0, 0, 0), 1);
  for (int b = 0; b < nb; ++b) {
    const int x0 = area.x + static_cast<int>(std::lround(static_cast<double>(b) / nb * area.width));
    const int x1 =
        area.x + static_cast<int>(std::lround(static_cast<double>(b + 1) / nb * area.width));
    const int h =
        static_cast<int>(std::lround(static_cast<double>(counts[b]) / cmax * (area.height - 4)));
    if (h > 0)
      cv::rectangle(img, cv::Point(x0 + 1, area.y + area.height - h),
                    cv::Point(std::max(x0 + 1, x1 - 1), area.y + area.height), colors::kPlan,
                    cv::FILLED);
  }
  return cmax;
}

// A histogram: bars, axes with ticks, the cutoff `mark` (if finite and in range) and the labels.
void draw_histogram(cv::Mat& img, const std::vector<double>& data, double bin, double xmax,
                    const cv::Rect& area, const std::string& label, double mark) {
  const int cmax = draw_bars(img, data, bin, xmax, area);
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
    cv::line(img, cv::Point(px, area.y), cv::Point(px, area.y + area.height), cv::Scalar(0, 0, 220),
             2);
    text(img, "cutoff " + fmt(mark, 0) + " ms", cv::Point(px - 90, area.y + 16), 0.45,
         cv::Scalar(0, 0, 220), false);
  }
  text(img, label, cv::Point(area.x, area.y - 6), 0.5, cv::Scalar(0, 0, 0), false);
  text(img, std::to_string(data.size()) + " cycles",
       cv::Point(area.x + area.width - 90, area.y - 6), 0.45, cv::Scalar(0, 0, 0), false);
}

}  // namespace

cv::Mat render_profile(const std::vector<Series>& series, const std::string& title, int width,
                       int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, cv::Point(10, 22), 0.6, cv::Scalar(0, 0, 0), false);
  const int cols = 2, rows = static_cast<int>((series.size() + 1) / 2);
  const int top = 34, cell_w = width / cols, cell_h = (height - top) / std::max(rows, 1);
  for (size_t k = 0; k < series.size(); ++k) {
    const int cx = static_cast<int>(k % cols) * cell_w,
              cy = top + static_cast<int>(k / cols) * cell_h;
    draw_panel(img, series[k], cx, cy, cell_w, cell_h);
  }
  return img;
}

cv::Mat render_histograms(const std::vector<double>& solve_ms,
                          const std::vector<double>& iterations, std::optional<double> cutoff_ms,
                          const std::string& title, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, title, cv::Point(10, 22), 0.6, cv::Scalar(0, 0, 0), false);
  const int half = width / 2;
  const double tmax =
      std::max(cutoff_ms.value_or(0.0) * 1.1,
               max_of(solve_ms.empty() ? std::vector<double>{1.0} : solve_ms) * 1.02);
  draw_histogram(img, solve_ms, std::max(0.5, nice(tmax / 60)), tmax,
                 cv::Rect(60, 60, half - 90, height - 110), "computation time [ms]",
                 cutoff_ms.value_or(NAN));
  const double imax =
      std::max(10.0, max_of(iterations.empty() ? std::vector<double>{1.0} : iterations) + 1);
  draw_histogram(img, iterations, 1.0, imax, cv::Rect(half + 60, 60, half - 90, height - 110),
                 "iterations per cycle", NAN);
  return img;
}

}  // namespace sim
