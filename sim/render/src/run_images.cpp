#include "sim/render/run_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <sstream>

#include "draw.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/stats.hpp"

namespace sim {

using namespace draw;  // NOLINT: the drawing helpers of this folder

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

namespace {

// The colour of `speed` on the overview's scale (jet, 0 to vmax).
cv::Scalar speed_color(double speed, double vmax) {
  cv::Mat one(
      1, 1, CV_8UC1,
      cv::Scalar(static_cast<int>(std::lround(255.0 * std::clamp(speed / vmax, 0.0, 1.0)))));
  cv::Mat c;
  cv::applyColorMap(one, c, cv::COLORMAP_JET);
  const cv::Vec3b b = c.at<cv::Vec3b>(0, 0);
  return cv::Scalar(b[0], b[1], b[2]);
}

// Where the planner fell back (x), and the collision spots (o).
void draw_fallbacks_and_collisions(cv::Mat& img, const RunData& run, const View& v) {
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
}

// The speed scale at the right edge, 0 to vmax.
void draw_speed_bar(cv::Mat& img, const View& v, double vmax) {
  const cv::Rect bar(v.width - 60, 100, 18, std::max(60, v.height - 220));
  for (int y = 0; y < bar.height; ++y) {
    cv::line(img, cv::Point(bar.x, bar.y + y), cv::Point(bar.x + bar.width, bar.y + y),
             speed_color(vmax * (1.0 - static_cast<double>(y) / bar.height), vmax), 1);
  }
  cv::rectangle(img, bar, cv::Scalar(0, 0, 0), 1);
  text(img, fmt(vmax, 1), cv::Point(bar.x - 6, bar.y - 6), 0.45, cv::Scalar(0, 0, 0), false);
  text(img, "0", cv::Point(bar.x + 4, bar.y + bar.height + 16), 0.45, cv::Scalar(0, 0, 0), false);
  text(img, "m/s", cv::Point(bar.x - 4, bar.y + bar.height + 34), 0.45, cv::Scalar(0, 0, 0), false);
}

}  // namespace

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
  for (size_t k = 1; k < run.trajectory.size(); ++k) {
    const cv::Point2d a = v.px({run.trajectory[k - 1].s.x, run.trajectory[k - 1].s.y});
    const cv::Point2d b = v.px({run.trajectory[k].s.x, run.trajectory[k].s.y});
    cv::line(img, cv::Point(std::lround(a.x), std::lround(a.y)),
             cv::Point(std::lround(b.x), std::lround(b.y)),
             speed_color(run.trajectory[k].s.v, vmax), 3, cv::LINE_AA);
  }
  draw_fallbacks_and_collisions(img, run, v);
  draw_speed_bar(img, v, vmax);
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

namespace {

// Asked cycles must exist: checked before anything is written.
void check_cycles(const RunData& run, const RenderOptions& o) {
  for (int c : o.cycles) {
    const bool known = std::any_of(run.cycles.begin(), run.cycles.end(),
                                   [c](const CycleRecord& r) { return r.cycle == c; });
    if (!known) {
      throw InputError(run.dir + "/cycles.csv", "cycle",
                       "no cycle " + std::to_string(c) + " in this run (it has " +
                           std::to_string(run.cycles.size()) + " cycles)");
    }
  }
}

// The bounding box of the drive (the unit square for an empty trajectory).
struct Bounds {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
};

Bounds drive_bounds(const RunData& run) {
  Bounds b;
  for (const auto& s : run.trajectory) {
    b.x0 = std::min(b.x0, s.s.x);
    b.y0 = std::min(b.y0, s.s.y);
    b.x1 = std::max(b.x1, s.s.x);
    b.y1 = std::max(b.y1, s.s.y);
  }
  if (!std::isfinite(b.x0)) b.x0 = b.y0 = 0, b.x1 = b.y1 = 1;
  return b;
}

View fit(const Bounds& b, const RenderOptions& o) {
  return View::fit(b.x0, b.y0, b.x1, b.y1, o.width, o.height, 30.0);
}

// A scene's view: around the ego at the asked scale, or the whole drive.
View scene_view(const RenderOptions& o, const Bounds& b, const planner::State& e) {
  const double ppm = o.px_per_m > 0 ? o.px_per_m : o.width / std::max(o.window_m, 1.0);
  return o.window_m > 0 || o.px_per_m > 0
             ? View::around({e.x, e.y}, o.width / ppm, o.width, o.height)
             : fit(b, o);
}

// Profiles of the executed trajectory (jerk and curvature rate by differences).
cv::Mat run_profile(const RunData& run, const RenderOptions& o) {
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
  return render_profile(trajectory_series(t, st, u, run.settings.limits, run.vehicle),
                        run.summary.value("scenario", std::string("run")) + ": executed trajectory",
                        o.width, static_cast<int>(o.width * 0.9));
}

// The planner's solve times and iterations per cycle.
cv::Mat latency_histograms(const RunData& run, const RenderOptions& o) {
  std::vector<double> ms, it;
  for (const CycleRecord& c : run.cycles) {
    ms.push_back(c.solve_ms);
    it.push_back(c.iterations);
  }
  const std::optional<double> cutoff = run.settings.options.time_budget_ms;
  return render_histograms(
      ms, it, cutoff, run.summary.value("scenario", std::string("run")) + ": planner per cycle",
      o.width, o.width / 2);
}

// The cycles to draw: the asked ones, or the first, the hardest and the last.
std::vector<int> scene_cycles(const RunData& run, const RenderOptions& o) {
  if (!o.cycles.empty() || run.cycles.empty()) return o.cycles;
  int hardest = run.cycles.front().cycle, most = -1;
  for (const CycleRecord& c : run.cycles) {
    if (c.iterations > most) {
      most = c.iterations;
      hardest = c.cycle;
    }
  }
  return {run.cycles.front().cycle, hardest, run.cycles.back().cycle};
}

// The plan of cycle `c` against its initial guess, if the run recorded one.
std::optional<cv::Mat> plan_profile(const RunData& run, int c, const std::string& caption,
                                    const RenderOptions& o) {
  const auto pl = run.plans.find(c);
  if (pl == run.plans.end() || pl->second.states.empty()) return std::nullopt;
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
  return render_profile(series, caption + ": plan (dark) and initial guess (light)", o.width,
                        static_cast<int>(o.width * 0.9));
}

// Every cycle's scene as a frame of video.avi (10 frames a second); returns the file.
std::string write_video(const RunData& run, const RenderOptions& o, const Bounds& b) {
  const std::string f = run.dir + "/video.avi";
  cv::VideoWriter vw(f, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                     cv::Size(o.width, o.height));
  if (!vw.isOpened()) throw std::runtime_error(f + ": cannot open a video writer (MJPG)");
  for (const CycleRecord& c : run.cycles) {
    const SceneInput s = cycle_scene(run, c.cycle);
    vw.write(render_scene(s, scene_view(o, b, s.ego)));
  }
  vw.release();
  return f;
}

}  // namespace

std::vector<std::string> render_run(const RunData& run, const RenderOptions& o) {
  check_cycles(run, o);
  std::vector<std::string> files;
  const std::string dir = run.dir + "/images";
  make_dirs(dir);
  auto save = [&](const std::string& name, const cv::Mat& img) {
    const std::string f = dir + "/" + name;
    if (!cv::imwrite(f, img)) throw std::runtime_error(f + ": cannot write the image");
    files.push_back(f);
  };
  const Bounds b = drive_bounds(run);
  save("overview.png", render_overview(run, fit(b, o)));
  save("profile_run.png", run_profile(run, o));
  save("latency_hist.png", latency_histograms(run, o));
  for (int c : scene_cycles(run, o)) {
    const SceneInput s = cycle_scene(run, c);
    const std::string name = cycle_name(c);
    save(name + ".png", render_scene(s, scene_view(o, b, s.ego)));
    if (const std::optional<cv::Mat> p = plan_profile(run, c, s.caption.front(), o))
      save("profile_" + name + ".png", *p);
  }
  if (o.video) files.push_back(write_video(run, o, b));
  return files;
}

}  // namespace sim
