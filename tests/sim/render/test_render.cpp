// What is on the pictures: known scenes drawn at a known scale must put known things at the pixels
// computed here by hand; a run's images drawn from its files equal the ones drawn with the run; a
// broken run folder gives an error naming the file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "planner/builtin_problems.hpp"
#include "planner/corridor.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/geometry.hpp"
#include "sim/io/plan_io.hpp"
#include "sim/io/problem_io.hpp"
#include "sim/render/render.hpp"
#include "sim/render/run_data.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

bool same_color(const cv::Mat& img, int col, int row, const cv::Scalar& c, int tol = 0) {
  const cv::Vec3b p = img.at<cv::Vec3b>(row, col);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(int(p[k]) - int(c[k])) > tol) return false;
  }
  return true;
}

// A straight road scene at 10 px/m: view 40 m x 30 m centred at (100, 50), image 400 x 300.
// Map point (x, y) lands on column (x - 100) * 10 + 200 and row 150 - (y - 50) * 10.
struct KnownScene {
  SceneInput in;
  View view;
  KnownScene() {
    view = View::around({100.0, 50.0}, 40.0, 400, 300);
    for (double x = 80; x <= 120; x += 1.0) {
      in.reference.push_back({x, 50.0});
      in.left.push_back({x, 53.0});
      in.right.push_back({x, 47.0});
    }
    for (int k = 0; k <= 20; ++k) {
      planner::State s;
      s.x = 95.0 + k;  // plan along y = 51.2, every metre
      s.y = 51.2;
      in.plan.push_back(s);
      planner::State g = s;
      g.y = 48.0;  // the guess below the reference
      in.guess.push_back(g);
    }
    in.has_ego = true;
    in.ego.x = 88.0;  // rear-axle centre; heading +x
    in.ego.y = 50.0;
    in.ego.theta = 0.0;
    in.vehicle = planner::VehicleParams{};  // 4.9 x 1.9, rear overhang 0.9
    in.circles = planner::default_circles(in.vehicle);
  }
};

TEST(RenderScene, HasTheAskedSizeAndIsDeterministic) {
  KnownScene k;
  const cv::Mat a = render_scene(k.in, k.view), b = render_scene(k.in, k.view);
  EXPECT_EQ(a.cols, 400);
  EXPECT_EQ(a.rows, 300);
  EXPECT_EQ(a.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(RenderScene, TrajectoryPointsLandWhereTheScaleSays) {
  KnownScene k;
  const cv::Mat img = render_scene(k.in, k.view);
  // Plan points at x = 95..115, y = 51.2: column 150 + 10 i, row 150 - 12 = 138.
  for (int i = 0; i <= 20; i += 5) {
    const int col = 150 + 10 * i, row = 138;
    EXPECT_TRUE(same_color(img, col, row, colors::kPlan))
        << "plan point " << i << " at " << col << "," << row;
  }
  // Between the points the plan line keeps its colour (2 px thick, anti-aliased at the edges).
  EXPECT_TRUE(same_color(img, 155, 138, colors::kPlan, 30));
  // The guess at y = 48 (row 170), the reference at y = 50 (row 150), left boundary at y = 53
  // (row 120) and right at y = 47 (row 180), away from the ego and the plan.
  EXPECT_TRUE(same_color(img, 300, 170, colors::kGuess, 30));
  EXPECT_TRUE(same_color(img, 330, 150, colors::kReference, 30));
  EXPECT_TRUE(same_color(img, 330, 120, colors::kLeft, 30));
  EXPECT_TRUE(same_color(img, 330, 180, colors::kRight, 30));
  // Nothing of the plan far from its line.
  EXPECT_FALSE(same_color(img, 250, 100, colors::kPlan, 30));
  // Moving the plan 1 m up moves its pixels 10 rows up.
  KnownScene up;
  for (auto& s : up.in.plan) s.y += 1.0;
  const cv::Mat img2 = render_scene(up.in, up.view);
  EXPECT_TRUE(same_color(img2, 200, 128, colors::kPlan));
  EXPECT_FALSE(same_color(img2, 200, 138, colors::kPlan, 30));
}

TEST(RenderScene, EgoBoxCoversItsFootprint) {
  KnownScene k;
  k.in.plan.clear();
  k.in.guess.clear();
  k.in.reference.clear();
  k.in.left.clear();
  k.in.right.clear();
  const cv::Mat img = render_scene(k.in, k.view);
  // Footprint: x in [88 - 0.9, 88 + 4.0] = [87.1, 92.0], y in [49.05, 50.95]
  // -> columns [71, 120], rows [140.5, 159.5].
  const double c0 = 71, c1 = 120, r0 = 140.5, r1 = 159.5;
  const cv::Scalar white(255, 255, 255);
  int inside = 0, inside_filled = 0, outside_white = 0;
  for (int row = 120; row < 180; ++row) {
    for (int col = 50; col < 140; ++col) {
      const double x = col + 0.5, y = row + 0.5;
      const bool in_box = x > c0 + 2 && x < c1 - 2 && y > r0 + 2 && y < r1 - 2;
      const bool out_box = x < c0 - 2 || x > c1 + 2 || y < r0 - 2 || y > r1 + 2;
      const bool is_white = same_color(img, col, row, white);
      if (in_box) {
        ++inside;
        // The box is white inside, except where the collision circles' rings cross it.
        // (anti-aliased: a blend of white and magenta has blue = red >= green).
        const cv::Vec3b p = img.at<cv::Vec3b>(row, col);
        const bool ring = std::abs(int(p[0]) - int(p[2])) <= 3 && p[1] <= p[0] && p[0] >= 195;
        if (is_white || ring) ++inside_filled;
      }
      if (out_box && is_white) ++outside_white;
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_EQ(inside_filled, inside);
  EXPECT_EQ(outside_white, 0);
  // The rings of the two circles: centres at the axle midpoints' offsets, radius r.
  for (double o : k.in.circles.offsets) {
    const double cx = (88.0 + o - 100.0) * 10 + 200, cy = 150;
    const int r = static_cast<int>(std::lround(k.in.circles.radius * 10));
    // The ring's top (above the box) is magenta-ish, the centre is not.
    bool ring = false;
    for (int d = -1; d <= 1 && !ring; ++d) {
      ring = same_color(img, static_cast<int>(std::lround(cx)), static_cast<int>(cy) - r + d,
                        colors::kCircles, 100);
    }
    EXPECT_TRUE(ring) << "circle at offset " << o;
  }
}

TEST(RenderScene, ActorsAreOrientedBoxesInTheirColours) {
  KnownScene k;
  k.in.plan.clear();
  k.in.guess.clear();
  k.in.has_ego = false;
  ActorSample parked;
  parked.kind = "parked";
  parked.box = OrientedBox{110.0, 45.0, 0.0, 4.0, 2.0};
  ActorSample car;
  car.kind = "traffic";
  car.box = OrientedBox{90.0, 58.0, M_PI / 2, 4.0, 2.0};  // pointing north: tall in the image
  k.in.actors = {parked, car};
  const cv::Mat img = render_scene(k.in, k.view);
  EXPECT_TRUE(same_color(img, 300, 200, colors::kParked));       // centre of the parked car
  EXPECT_TRUE(same_color(img, 315, 200, colors::kParked));       // 1.5 m ahead along x
  EXPECT_FALSE(same_color(img, 300, 215, colors::kParked, 10));  // 1.5 m to the side: outside
  EXPECT_TRUE(same_color(img, 100, 70, colors::kTraffic));       // centre of the car
  EXPECT_TRUE(same_color(img, 100, 55, colors::kTraffic));       // 1.5 m north
  EXPECT_FALSE(same_color(img, 115, 70, colors::kTraffic, 10));  // 1.5 m east: outside
}

TEST(RenderProfile, LimitsAreRedLinesAtTheirValues) {
  std::vector<double> t, v;
  for (int k = 0; k <= 60; ++k) {
    t.push_back(0.1 * k);
    v.push_back(std::sin(0.1 * k));
  }
  Series s{"speed", "m/s", t, v, {}, {}, -1.5, 1.5};
  const cv::Mat img = render_profile({s}, "test", 600, 400);
  EXPECT_EQ(img.cols, 600);
  EXPECT_EQ(img.rows, 400);
  // Where the limits are: rows with a long red run, and the columns they span (the plot area).
  auto red_run = [&](const cv::Mat& m, int row, int* first = nullptr, int* last = nullptr) {
    int n = 0;
    for (int c = 0; c < m.cols; ++c) {
      if (!same_color(m, c, row, cv::Scalar(0, 0, 220), 40)) continue;
      if (first && n == 0) *first = c;
      if (last) *last = c;
      ++n;
    }
    return n;
  };
  std::vector<int> red_rows;
  for (int row = 0; row < img.rows; ++row) {
    if (red_run(img, row) > img.cols / 4) red_rows.push_back(row);
  }
  ASSERT_GE(red_rows.size(), 2u);
  const double r_hi = red_rows.front(), r_lo = red_rows.back();  // +1.5 and -1.5
  int c0 = 0, c1 = 0;
  red_run(img, red_rows.front(), &c0, &c1);
  // Both limits span the same time axis, 0..6 s; the value scale follows from their rows.
  int c0b = 0, c1b = 0;
  red_run(img, red_rows.back(), &c0b, &c1b);
  EXPECT_NEAR(c0b, c0, 1);
  EXPECT_NEAR(c1b, c1, 1);
  const double px_per_unit = (r_lo - r_hi) / 3.0;
  EXPECT_GT(px_per_unit, 50.0);
  // Nothing red half-way between the limits.
  EXPECT_LT(red_run(img, static_cast<int>(0.5 * (r_hi + r_lo))), 10);
  // The curve where the data put it in that frame: sin(t) at t = 1, 3 and 5 s.
  for (double tt : {1.0, 3.0, 5.0}) {
    const int col = static_cast<int>(std::lround(c0 + tt / 6.0 * (c1 - c0)));
    const int row = static_cast<int>(std::lround(r_hi + (1.5 - std::sin(tt)) * px_per_unit));
    bool hit = false;
    for (int dr = -1; dr <= 1; ++dr) hit |= same_color(img, col, row + dr, colors::kPlan, 60);
    EXPECT_TRUE(hit) << "t = " << tt << " at " << col << "," << row;
  }
  // Without limits there is no red line.
  Series none = s;
  none.lo = none.hi = NAN;
  const cv::Mat img2 = render_profile({none}, "test", 600, 400);
  for (int row = 0; row < img2.rows; ++row) EXPECT_LT(red_run(img2, row), 10) << row;
}

TEST(RenderHistograms, BarsAndCutoffWhereTheDataSay) {
  // 100 times: 25 in [0.5, 1), 50 in [1, 2), 25 in [2, 2.5).
  std::vector<double> ms, it;
  for (int k = 0; k < 100; ++k) {
    ms.push_back(0.5 + 0.1 * (k % 20));
    it.push_back(3 + k % 7);
  }
  const cv::Mat img = render_histograms(ms, it, 50.0, "t", 800, 400);
  EXPECT_EQ(img.cols, 800);
  EXPECT_EQ(img.rows, 400);
  // Geometry from the image itself: a column's bar height (plan-coloured pixels), the bars'
  // edges, and the red cutoff line; checked against the data: time bins of 1 ms starting at 0
  // with 25, 50, 25 counts (then empty), iteration bins of 1 with 15, 15, 14, ... for 3..9.
  auto height = [&](int col) {
    int n = 0;
    for (int r = 0; r < img.rows; ++r) n += same_color(img, col, r, colors::kPlan) ? 1 : 0;
    return n;
  };
  std::vector<std::pair<int, int>> runs;  // [first, last] columns of consecutive bars
  for (int c = 0; c < img.cols; ++c) {
    if (height(c) == 0) continue;
    if (!runs.empty() && runs.back().second >= c - 3)  // bins are 1 px apart
      runs.back().second = c;
    else
      runs.push_back({c, c});
  }
  ASSERT_EQ(runs.size(), 2u) << "one group of bars per panel";
  // Time panel: three 1 ms bins from 0 ms.
  // A bar of the bin [x0, x1) covers the columns x0 + 1 .. x1 - 1.
  const double x0 = runs[0].first - 1, w = (runs[0].second + 1 - x0) / 3.0;
  const int mid0 = static_cast<int>(x0 + 0.5 * w), mid1 = static_cast<int>(x0 + 1.5 * w),
            mid2 = static_cast<int>(x0 + 2.5 * w);
  EXPECT_NEAR(height(mid0), 0.5 * height(mid1), 1.0);
  EXPECT_NEAR(height(mid2), 0.5 * height(mid1), 1.0);
  EXPECT_GT(height(mid1), 100);
  // The cutoff: a red line at 50 ms on the same axis.
  const int cut = static_cast<int>(std::lround(x0 + 50.0 * w));
  int red = 0;
  for (int dc = -2; dc <= 2; ++dc) {
    int n = 0;
    for (int r = 0; r < img.rows; ++r)
      n += same_color(img, cut + dc, r, cv::Scalar(0, 0, 220), 40) ? 1 : 0;
    red = std::max(red, n);
  }
  EXPECT_GT(red, height(mid1) * 0.8);
  // Iterations panel: bars for 3..9 iterations, seven bins of equal width.
  const double wi = (runs[1].second + 1 - (runs[1].first - 1)) / 7.0;
  auto it_height = [&](int b) {  // bin of b iterations
    return height(static_cast<int>(runs[1].first - 1 + (b - 3 + 0.5) * wi));
  };
  EXPECT_EQ(it_height(3), it_height(4));
  EXPECT_EQ(it_height(3), height(mid1));  // both panels scale their tallest bar alike
  EXPECT_NEAR(it_height(5), it_height(3) * 14.0 / 15.0, 1.0);
  EXPECT_NEAR(it_height(9), it_height(3) * 14.0 / 15.0, 1.0);
}

// ---- run folders -------------------------------------------------------------------------

struct RunFolder {
  fs::path dir;
  int exit_code = -1;
};

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WEXITSTATUS(rc);
}

// One short closed-loop run rendered as it finishes, shared by the tests below. With the
// iteration budget instead of the 50 ms wall clock, so that it plans the same on any machine
// under any load (the tests compare it with another run and assert its outcome).
const char* const kBudget = " --iteration-budget 60";
const RunFolder& rendered_run() {
  static RunFolder r = [] {
    RunFolder f;
    f.dir = fs::path(testing::TempDir()) / ("render_run_" + std::to_string(::getpid()));
    fs::remove_all(f.dir);
    f.exit_code = sh(std::string(TESTBED_EXE) + " run " + TESTBED_SCENARIOS +
                     "/straight_parked_car.yaml --out " + f.dir.string() + kBudget +
                     " --render --size 500x350 --window 50 > " + f.dir.string() + ".log 2>&1");
    return f;
  }();
  return r;
}

fs::path copy_run(const fs::path& from, const std::string& name) {
  const fs::path to = fs::path(testing::TempDir()) / (name + std::to_string(::getpid()));
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
  fs::remove_all(to / "images");
  fs::remove(to / "video.avi");
  return to;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RenderRun, ImagesDrawnWithTheRunEqualImagesDrawnFromItsFiles) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0) << slurp(r.dir.string() + ".log");
  const fs::path images = r.dir / "images";
  for (const char* f : {"overview.png", "profile_run.png", "latency_hist.png"}) {
    EXPECT_TRUE(fs::exists(images / f)) << f;
  }
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(images)) {
    scenes += e.path().filename().string().rfind("cycle_", 0) == 0 ? 1 : 0;
  }
  EXPECT_GE(scenes, 2);
  // The same run, drawn later from a copy of its files alone.
  const fs::path copy = copy_run(r.dir, "render_copy_");
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " render " + copy.string() +
               " --size 500x350 --window 50 > /dev/null"),
            0);
  int compared = 0;
  for (const auto& e : fs::directory_iterator(images)) {
    const cv::Mat a = cv::imread(e.path().string()),
                  b = cv::imread((copy / "images" / e.path().filename()).string());
    ASSERT_FALSE(a.empty()) << e.path();
    ASSERT_FALSE(b.empty()) << e.path().filename();
    ASSERT_EQ(a.size(), b.size()) << e.path().filename();
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << e.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 5);
  // A scene image has the asked size, and the ego (white box) is at the centre of the view.
  const cv::Mat scene = cv::imread((images / "cycle_0000.png").string());
  ASSERT_FALSE(scene.empty());
  EXPECT_EQ(scene.cols, 500);
  EXPECT_EQ(scene.rows, 350);
  // The view follows the ego with the rear axle at the centre; the box reaches 4 m ahead: at 10
  // px/m, 20 px ahead of the centre is inside the box.
  EXPECT_TRUE(same_color(scene, 270, 175, cv::Scalar(255, 255, 255), 0) ||
              same_color(scene, 270, 175, colors::kPlan, 60) ||
              same_color(scene, 270, 175, colors::kReference, 60));
}

TEST(RenderRun, RenderingChangesNothingThePlannerDid) {
  // Drawing happens after the run: the same scenario without --render plans the same cycles with
  // the same statuses and iterations (solve times are wall clock and vary). Both runs use the
  // iteration budget: with the wall-clock cutoff, a loaded machine could cut off a cycle in one
  // run and not in the other.
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  const fs::path plain =
      fs::path(testing::TempDir()) / ("render_plain_" + std::to_string(::getpid()));
  fs::remove_all(plain);
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " run " + TESTBED_SCENARIOS +
               "/straight_parked_car.yaml --out " + plain.string() + kBudget + " > /dev/null 2>&1"),
            0);
  EXPECT_FALSE(fs::exists(plain / "images"));
  const RunData a = load_run(r.dir.string()), b = load_run(plain.string());
  ASSERT_EQ(a.cycles.size(), b.cycles.size());
  for (size_t k = 0; k < a.cycles.size(); ++k) {
    EXPECT_EQ(a.cycles[k].status, b.cycles[k].status) << k;
    EXPECT_EQ(a.cycles[k].iterations, b.cycles[k].iterations) << k;
    EXPECT_EQ(a.cycles[k].warm_start, b.cycles[k].warm_start) << k;
  }
  EXPECT_EQ(slurp(r.dir / "trajectory.csv"), slurp(plain / "trajectory.csv"));
}

TEST(RenderRun, ChosenCyclesAndTheirProfiles) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  const fs::path copy = copy_run(r.dir, "render_cycles_");
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " render " + copy.string() +
               " --cycle 7 --cycle 42 --size 300x200 > /dev/null"),
            0);
  for (const char* f :
       {"cycle_0007.png", "cycle_0042.png", "profile_cycle_0007.png", "profile_cycle_0042.png"}) {
    EXPECT_TRUE(fs::exists(copy / "images" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(copy / "images" / "cycle_0000.png"));
  const cv::Mat s = cv::imread((copy / "images" / "cycle_0042.png").string());
  EXPECT_EQ(s.cols, 300);
  EXPECT_EQ(s.rows, 200);
  // A cycle that the run does not have is an error, not an empty picture.
  EXPECT_EQ(
      sh(std::string(TESTBED_EXE) + " render " + copy.string() + " --cycle 99999 > /dev/null 2>&1"),
      2);
}

// The scale bar's length in pixels: between its two end ticks, 5 rows above the bar.
int scale_bar_px(const cv::Mat& img) {
  std::vector<int> starts;
  const int row = img.rows - 30;
  for (int c = 1; c < img.cols / 2; ++c) {
    const bool k = same_color(img, c, row, cv::Scalar(0, 0, 0), 30);
    const bool prev = same_color(img, c - 1, row, cv::Scalar(0, 0, 0), 30);
    if (k && !prev) starts.push_back(c);
  }
  return starts.size() == 2 ? starts[1] - starts[0] : -1;
}

TEST(RenderRun, ViewScaleIsTheAskedOne) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  // --ppm 8 on a 500 px image: a 10 m bar (1-2-5 of 0.2 * 500 / 8 = 12.5 m) of 80 px in every
  // scene.
  const fs::path a = copy_run(r.dir, "render_ppm_");
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " render " + a.string() +
               " --ppm 8 --size 500x300 --cycle 0 --cycle 200 > /dev/null"),
            0);
  for (const char* f : {"cycle_0000.png", "cycle_0200.png"}) {
    const cv::Mat img = cv::imread((a / "images" / f).string());
    ASSERT_FALSE(img.empty()) << f;
    EXPECT_EQ(scale_bar_px(img), 80) << f;
  }
  // --window 0: the whole route, with 30 m margins, at the largest scale that fits.
  const fs::path b = copy_run(r.dir, "render_whole_");
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " render " + b.string() +
               " --window 0 --size 600x400 --cycle 100 > /dev/null"),
            0);
  const RunData run = load_run(b.string());
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& s : run.trajectory) {
    x0 = std::min(x0, s.s.x);
    x1 = std::max(x1, s.s.x);
    y0 = std::min(y0, s.s.y);
    y1 = std::max(y1, s.s.y);
  }
  const double ppm = std::min(600 / (x1 - x0 + 60), 400 / (y1 - y0 + 60));
  const double want_m = 0.2 * 600 / ppm;  // the bar is the 1-2-5 value near this
  const cv::Mat img = cv::imread((b / "images" / "cycle_0100.png").string());
  ASSERT_FALSE(img.empty());
  const double bar_m = scale_bar_px(img) / ppm;
  EXPECT_GT(bar_m, want_m / 2.5);
  EXPECT_LT(bar_m, want_m * 2.5);
  const double e = std::pow(10.0, std::floor(std::log10(bar_m + 1e-9)));
  const double mant = bar_m / e;
  EXPECT_TRUE(std::abs(mant - 1) < 0.05 || std::abs(mant - 2) < 0.1 || std::abs(mant - 5) < 0.2 ||
              std::abs(mant - 10) < 0.5)
      << bar_m;
}

TEST(RenderRun, VideoHasOneFramePerCycle) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  const fs::path copy = copy_run(r.dir, "render_video_");
  ASSERT_EQ(sh(std::string(TESTBED_EXE) + " render " + copy.string() +
               " --video --size 320x240 > /dev/null"),
            0);
  cv::VideoCapture cap((copy / "video.avi").string());
  ASSERT_TRUE(cap.isOpened());
  const RunData run = load_run(copy.string());
  int frames = 0;
  cv::Mat f;
  while (cap.read(f)) {
    if (frames == 0) {
      EXPECT_EQ(f.cols, 320);
      EXPECT_EQ(f.rows, 240);
    }
    ++frames;
  }
  EXPECT_EQ(frames, static_cast<int>(run.cycles.size()));
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
}

// Each broken folder: the exit code is 2, the message names the file, no images are written.
void expect_render_error(const fs::path& dir, const std::string& names) {
  const std::string log = dir.string() + ".err";
  EXPECT_EQ(sh(std::string(TESTBED_EXE) + " render " + dir.string() + " > /dev/null 2> " + log), 2)
      << names;
  const std::string err = slurp(log);
  EXPECT_NE(err.find(names), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "images" / "overview.png"));
  EXPECT_THROW(load_run(dir.string()), InputError);
}

TEST(RenderRun, MissingOrMalformedFilesAreNamed) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  for (const char* f : {"trajectory.csv", "summary.json", "run.json", "cycles.csv", "road.csv"}) {
    const fs::path d = copy_run(r.dir, std::string("render_missing_") + f);
    fs::remove(d / f);
    expect_render_error(d, f);
  }
  {
    const fs::path d = copy_run(r.dir, "render_badjson_");
    std::ofstream(d / "run.json") << "{\"vehicle\": [1, 2";
    expect_render_error(d, "run.json");
  }
  {
    const fs::path d = copy_run(r.dir, "render_badcsv_");
    std::ofstream(d / "cycles.csv", std::ios::app) << "12,zero,optimal,x\n";
    expect_render_error(d, "cycles.csv");
  }
  {
    const fs::path d = copy_run(r.dir, "render_nan_");
    std::string t = slurp(d / "trajectory.csv");
    const auto nl = t.find('\n');
    const auto comma = t.find(',', nl + 1);
    t.replace(nl + 1, comma - nl - 1, "nan");
    std::ofstream(d / "trajectory.csv") << t;
    expect_render_error(d, "trajectory.csv");
  }
  {
    const fs::path d = copy_run(r.dir, "render_plans_");
    std::ofstream(d / "plans.csv", std::ios::app) << "3,banana,0,1,2,3,4,5,6\n";
    expect_render_error(d, "plans.csv");
  }
  EXPECT_EQ(sh(std::string(TESTBED_EXE) + " render /nonexistent/run > /dev/null 2>&1"), 2);
}

// planner_bench --render draws the cold solution: the plan's states land on plan-coloured pixels
// of a 1200 x 600 scene that fits the plan and its guess with 6 m margins.
TEST(PlannerBenchRender, SceneShowsThePlanWhereItIs) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("bench_render_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_json_file((dir / "p.json").string(),
                  problem_to_json("curve", planner::builtin_problem("s_curve").problem));
  ASSERT_EQ(sh(std::string(PLANNER_BENCH) + " --problem " + (dir / "p.json").string() + " --out " +
               (dir / "out").string() + " --render --budget-ms 2000 > /dev/null"),
            0);
  const cv::Mat scene = cv::imread((dir / "out/curve/scene.png").string());
  const cv::Mat prof = cv::imread((dir / "out/curve/profile.png").string());
  ASSERT_FALSE(scene.empty());
  ASSERT_FALSE(prof.empty());
  EXPECT_EQ(scene.cols, 1200);
  EXPECT_EQ(scene.rows, 600);
  // The plan's states from trajectory.csv (t,x,y,...) and the guess from guess.csv.
  auto read_xy = [](const fs::path& f) {
    std::vector<Point2> out;
    std::ifstream in(f);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string t, x, y;
      std::getline(ss, t, ',');
      std::getline(ss, x, ',');
      std::getline(ss, y, ',');
      out.push_back({std::stod(x), std::stod(y)});
    }
    return out;
  };
  const auto plan = read_xy(dir / "out/curve/trajectory.csv"),
             guess = read_xy(dir / "out/curve/guess.csv");
  ASSERT_GT(plan.size(), 10u);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const auto* v : {&plan, &guess}) {
    for (const auto& p : *v) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  }
  const double ppm = std::min(1200 / (x1 - x0 + 12), 600 / (y1 - y0 + 12));
  int hits = 0, tried = 0;
  for (size_t k = plan.size() / 2; k < plan.size(); k += 5) {  // ahead of the ego box
    const int col = static_cast<int>(std::lround((plan[k].x - 0.5 * (x0 + x1)) * ppm + 600));
    const int row = static_cast<int>(std::lround(300 - (plan[k].y - 0.5 * (y0 + y1)) * ppm));
    ++tried;
    hits += same_color(scene, col, row, colors::kPlan, 40) ? 1 : 0;
  }
  EXPECT_EQ(hits, tried);
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

double distance_to_polyline(const planner::Point2& p, const planner::Polyline2& line) {
  double d = INFINITY;
  for (size_t i = 0; i + 1 < line.size(); ++i)
    d = std::min(d, point_segment_distance(p, line[i], line[i + 1]));
  return d;
}

TEST(RenderRun, SceneShowsTheCorridorThePlannerUsed) {
  const RunFolder& r = rendered_run();
  ASSERT_EQ(r.exit_code, 0);
  const RunData run = load_run(r.dir.string());
  ASSERT_FALSE(run.used_corridors.empty());
  // The planner's preprocessing of the raw corridor, redone here with the options run.json
  // recorded: every point of it lies within the recording's tolerance of the recorded corridor.
  const nlohmann::json& c = run.run.at("corridor");
  planner::CorridorOptions co;
  co.smooth = c.at("smooth");
  co.resample = c.at("resample");
  co.step = c.at("step");
  co.build_index = false;
  const nlohmann::json& sm = c.at("smoothing");
  co.smoothing.min_angle = sm.at("min_angle");
  co.smoothing.max_cut = sm.at("max_cut");
  co.smoothing.max_bulge = sm.at("max_bulge");
  co.smoothing.gentle_angle = sm.at("gentle_angle");
  co.smoothing.step = sm.at("step");
  co.smoothing.min_radius = sm.at("min_radius");
  co.smoothing.fill_depth = sm.at("fill_depth");
  co.smoothing.fill_span = sm.at("fill_span");
  int checked = 0;
  for (const int cycle : {0, static_cast<int>(run.cycles.size()) / 2}) {
    const CorridorRecord& raw = run.corridors.at(cycle);
    const CorridorRecord& used = run.used_corridors.at(cycle);
    const auto prepared = planner::prepare_corridor(raw.reference, raw.left, raw.right, co);
    double worst = 0.0;
    for (const auto& p : prepared->left.points())
      worst = std::max(worst, distance_to_polyline(p, used.left));
    for (const auto& p : prepared->right.points())
      worst = std::max(worst, distance_to_polyline(p, used.right));
    EXPECT_LE(worst, kUsedCorridorTolerance + 1e-9) << "cycle " << cycle;
    // Fewer points than the resampled corridor: straight runs are not written point by point.
    EXPECT_LT(used.left.size(), prepared->left.points().size());
    // The scene draws the recorded corridor as it is.
    const SceneInput s = cycle_scene(run, cycle);
    ASSERT_EQ(s.left.size(), used.left.size());
    EXPECT_EQ(s.left.back().x, used.left.back().x);
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // A run recorded before corridors_used.csv shows the corridor as it was built.
  RunData old = run;
  old.used_corridors.clear();
  EXPECT_EQ(cycle_scene(old, 0).left.size(), run.corridors.at(0).left.size());
}

}  // namespace
}  // namespace sim
