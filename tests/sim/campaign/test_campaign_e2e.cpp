// The campaign driver end to end, through the testbed executable: a straight-through run and its
// statistics checked against the run folders, a killed and resumed campaign, crashed and hung
// runs, shards merged, a changed campaign file, a run re-run by its id, bad campaign files, and
// the report opened in headless Chromium.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "sim/render/plots.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kExe = TESTBED_EXE;
const std::string kData = TESTBED_DATA "/campaign";
const std::string kTiny = kData + "/tiny.yaml";
const std::string kSmoke = TESTBED_SCENARIOS "/campaigns/smoke.yaml";

// The tests' folder, removed at exit when every test passed (kept to look at otherwise).
struct Root {
  std::string dir;
  ~Root() {
    if (!dir.empty() && ::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(dir);
  }
};

std::string root() {
  static Root keeper;
  static const std::string r = [] {
    const std::string d =
        (fs::temp_directory_path() / ("campaign_e2e_" + std::to_string(::getpid()))).string();
    fs::remove_all(d);
    fs::create_directories(d);
    keeper.dir = d;
    return d;
  }();
  return r;
}

int sh(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json json_of(const std::string& p) { return nlohmann::json::parse(slurp(p)); }

std::vector<std::vector<std::string>> csv(const std::string& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> r;
    std::string c;
    std::istringstream ls(line);
    while (std::getline(ls, c, ',')) r.push_back(c);
    if (!line.empty() && line.back() == ',') r.emplace_back();
    rows.push_back(r);
  }
  return rows;
}

// runs.csv without the columns that measure wall time (the only ones that may differ).
std::vector<std::vector<std::string>> deterministic_rows(const std::string& p) {
  auto rows = csv(p);
  std::vector<size_t> keep;
  for (size_t k = 0; k < rows.at(0).size(); ++k)
    if (rows[0][k].find("latency") == std::string::npos) keep.push_back(k);
  for (auto& r : rows) {
    std::vector<std::string> out;
    for (size_t k : keep) out.push_back(k < r.size() ? r[k] : "");
    r = out;
  }
  return rows;
}

nlohmann::json without_wall_times(nlohmann::json j) {
  static const std::set<std::string> wall = {
      "latency_ms", "deadline_misses", "disk_bytes_per_run_mean", "latency_ratio_b_over_a_p50"};
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!wall.count(it.key())) out[it.key()] = without_wall_times(it.value());
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : j) out.push_back(without_wall_times(v));
    return out;
  }
  return j;
}

std::string campaign(const std::string& file, const std::string& out,
                     const std::string& extra = "") {
  return kExe + " campaign " + file + " --out " + out + " --jobs 2 " + extra + " > " + out +
         ".log 2>&1";
}

// The straight-through run of the tiny campaign, shared by the tests.
const std::string& baseline() {
  static const std::string dir = [] {
    const std::string d = root() + "/whole";
    EXPECT_EQ(sh(campaign(kTiny, d)), 0) << slurp(d + ".log");
    return d;
  }();
  return dir;
}

// Pids of `testbed run` processes writing into `dir`'s runs (from /proc, not pkill: a shell
// running pkill would match its own pattern).
std::vector<pid_t> processes_with(const std::string& a, const std::string& b) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmd = slurp(e.path().string() + "/cmdline");
    for (char& ch : cmd)
      if (ch == '\0') ch = ' ';
    if (cmd.find(a) != std::string::npos && cmd.find(b) != std::string::npos &&
        cmd.find("/bin/sh") == std::string::npos)
      out.push_back(std::stoi(name));
  }
  return out;
}

std::vector<pid_t> runs_in_flight(const std::string& dir) {
  return processes_with(" run ", "--out " + dir + "/runs/");
}

int finished_runs(const std::string& dir) {
  int n = 0;
  if (!fs::exists(dir + "/runs")) return 0;
  for (const auto& e : fs::directory_iterator(dir + "/runs"))
    n += fs::exists(e.path() / "record.json");
  return n;
}

}  // namespace

TEST(CampaignE2E, StraightThroughHasEveryRunAndItsStatistics) {
  const std::string d = baseline();
  const auto rows = csv(d + "/runs.csv");
  ASSERT_EQ(rows.size(), 7u);  // header + 6 runs
  const auto s = json_of(d + "/summary.json");
  EXPECT_EQ(s["runs_total"], 6);
  EXPECT_EQ(s["runs_finished"], 6);
  int cycles = 0, le3 = 0, total = 0;
  for (const auto& e : fs::directory_iterator(d + "/runs")) {
    ASSERT_TRUE(fs::exists(e.path() / "record.json")) << e.path();
    ASSERT_TRUE(fs::exists(e.path() / "score.json")) << e.path();
    const auto rec = json_of((e.path() / "record.json").string());
    EXPECT_EQ(rec["outcome"], rec["expect"]) << e.path();
    EXPECT_FALSE(fs::exists(e.path() / "plans.csv")) << "kept plans of a successful run";
    if (rec["config"] != "default") continue;
    cycles += rec["cycles"].get<int>();
    // Iterations counted from cycles.csv directly, against the summary's share.
    const auto cy = csv((e.path() / "cycles.csv").string());
    size_t it = 0;
    while (cy[0][it] != "iterations") ++it;
    for (size_t r = 1; r < cy.size(); ++r, ++total) le3 += std::stod(cy[r][it]) <= 3.0;
  }
  const auto& c = s["configurations"]["default"];
  EXPECT_EQ(c["runs"], 3);
  EXPECT_EQ(c["successes"], 3);
  EXPECT_DOUBLE_EQ(c["success_rate"].get<double>(), 1.0);
  EXPECT_EQ(c["cycles"], cycles);
  EXPECT_EQ(total, cycles);
  EXPECT_NEAR(c["iterations"]["le3_share"].get<double>(), double(le3) / total, 1e-12);
  int hist = 0;
  for (int h : c["iterations"]["histogram"]) hist += h;
  EXPECT_EQ(hist, cycles);
  EXPECT_EQ(s["comparisons"].size(), 1u);
  EXPECT_EQ(s["comparisons"][0]["pairs"], 3);
  EXPECT_DOUBLE_EQ(s["comparisons"][0]["mcnemar_p"].get<double>(), 1.0);
  EXPECT_TRUE(fs::exists(d + "/report.html"));
  EXPECT_TRUE(fs::exists(d + "/report.md"));
}

namespace {
// The cutoff's red line (plots.cpp draws it in BGR (0, 0, 220)).
int cutoff_pixels(const cv::Mat& img) {
  int n = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) n += img.at<cv::Vec3b>(r, c) == cv::Vec3b(0, 0, 220);
  }
  return n;
}
}  // namespace

// Runs under an iteration budget have no wall-clock cutoff: the campaign's histograms mark none
// (they marked 50 ms whatever the runs had).
TEST(CampaignE2E, HistogramsMarkNoCutoffUnderAnIterationBudget) {
  const std::string d = baseline();
  const cv::Mat img = cv::imread(d + "/report/hist_default.png");
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(cutoff_pixels(img), 0);
  // The check sees a cutoff where there is one.
  const cv::Mat marked = sim::render_histograms({1.0, 2.0, 3.0}, {1, 2, 3}, 50.0, "t", 900, 420);
  EXPECT_GT(cutoff_pixels(marked), 100);
}

TEST(CampaignE2E, RunAgainSkipsEverythingAndChangesNothing) {
  const std::string d = root() + "/again";
  fs::copy(baseline(), d, fs::copy_options::recursive);
  ASSERT_EQ(sh(campaign(kTiny, d)), 0) << slurp(d + ".log");
  const auto drv = json_of(d + "/driver.json");
  EXPECT_EQ(drv["started"], 0);
  EXPECT_EQ(drv["skipped"], 6);
  EXPECT_EQ(slurp(d + "/runs.csv"), slurp(baseline() + "/runs.csv"));
}

TEST(CampaignE2E, KilledDriverAndRunThenResumedEqualsStraightThrough) {
  const std::string d = root() + "/killed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", (campaign(kTiny, d)).c_str(), nullptr);
    ::_exit(127);
  }
  // kill -9 one run in flight (the driver runs it again), then the driver after two runs.
  bool killed_run = false;
  for (int i = 0; i < 1200 && finished_runs(d) < 2; ++i) {
    if (!killed_run) {
      const auto p = runs_in_flight(d);
      if (!p.empty()) killed_run = ::kill(p.front(), SIGKILL) == 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(killed_run);
  for (pid_t p : processes_with(" campaign ", "--out " + d + " ")) ::kill(p, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const int before = finished_runs(d);
  EXPECT_GE(before, 2);
  EXPECT_LT(before, 6);
  ASSERT_EQ(sh(campaign(kTiny, d)), 0) << slurp(d + ".log");
  EXPECT_EQ(json_of(d + "/driver.json")["skipped"], before);
  EXPECT_EQ(deterministic_rows(d + "/runs.csv"), deterministic_rows(baseline() + "/runs.csv"));
  EXPECT_EQ(without_wall_times(json_of(d + "/summary.json")),
            without_wall_times(json_of(baseline() + "/summary.json")));
  for (const auto& e : fs::directory_iterator(d + "/runs"))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "left over " << e.path();
}

TEST(CampaignE2E, ShardsMergedEqualTheWhole) {
  const std::string a = root() + "/shard1", b = root() + "/shard2", m = root() + "/merged";
  ASSERT_EQ(sh(campaign(kTiny, a, "--shard 1/2")), 0) << slurp(a + ".log");
  ASSERT_EQ(sh(campaign(kTiny, b, "--shard 2/2")), 0) << slurp(b + ".log");
  EXPECT_EQ(finished_runs(a), 3);
  EXPECT_EQ(finished_runs(b), 3);
  ASSERT_EQ(sh(kExe + " merge " + a + " " + b + " --out " + m + " > " + m + ".log 2>&1"), 0)
      << slurp(m + ".log");
  EXPECT_EQ(deterministic_rows(m + "/runs.csv"), deterministic_rows(baseline() + "/runs.csv"));
  EXPECT_EQ(without_wall_times(json_of(m + "/summary.json")),
            without_wall_times(json_of(baseline() + "/summary.json")));
  // Folders of another campaign, or not campaigns at all, do not merge.
  const std::string f = kData + "/.e2e_other.yaml";
  std::ofstream(f) << "scenarios:\n  - files: short_pass.yaml\n";
  const std::string other = root() + "/other";
  const int rc = sh(campaign(f, other));
  fs::remove(f);
  ASSERT_EQ(rc, 0) << slurp(other + ".log");
  EXPECT_EQ(sh(kExe + " merge " + a + " " + other + " --out " + root() + "/m2 > " + root() +
               "/m2.log 2>&1"),
            2);
  EXPECT_NE(slurp(root() + "/m2.log").find("another campaign"), std::string::npos);
  EXPECT_EQ(sh(kExe + " merge " + a + " " + root() + "/nonexistent --out " + root() +
               "/m3 > /dev/null 2>&1"),
            2);
}

TEST(CampaignE2E, ChangedCampaignRunsOnlyWhatChanged) {
  const std::string d = root() + "/changed";
  fs::copy(baseline(), d, fs::copy_options::recursive);
  const std::string f = kData + "/.e2e_changed.yaml";
  std::ofstream(f) << std::regex_replace(slurp(kTiny), std::regex("\\[8, 10\\]"), "[8, 11]");
  const int rc = sh(campaign(f, d));
  fs::remove(f);
  ASSERT_EQ(rc, 0) << slurp(d + ".log");
  const auto drv = json_of(d + "/driver.json");
  EXPECT_EQ(drv["started"], 2);  // target_speed 11 under both configurations
  EXPECT_EQ(drv["skipped"], 4);
  const auto rows = csv(d + "/runs.csv");
  ASSERT_EQ(rows.size(), 7u);  // the old value's runs are not counted
  int eleven = 0;
  for (const auto& r : rows) eleven += r[5] == "ego.target_speed=11";
  EXPECT_EQ(eleven, 2);
  EXPECT_EQ(json_of(d + "/summary.json")["runs_finished"], 6);
}

// A full disk (a file-size limit with SIGXFSZ ignored: writes fail as with ENOSPC) stops the
// campaign with exit 2 naming the failed write; the runs already finished stay, and a resume
// with room again gives the straight-through result.
TEST(CampaignE2E, FullDiskStopsTheCampaignAndResumeCompletesIt) {
  const std::string d = root() + "/full";
  fs::copy(baseline(), d, fs::copy_options::recursive);
  const auto rows = csv(baseline() + "/runs.csv");
  fs::remove_all(d + "/runs/" + rows[1][0]);
  fs::remove_all(d + "/runs/" + rows[2][0]);
  const int rc = sh("trap '' XFSZ; ulimit -f 200; " + campaign(kTiny, d));
  EXPECT_EQ(rc, 2) << slurp(d + ".log");
  EXPECT_NE(slurp(d + ".log").find("write failed"), std::string::npos) << slurp(d + ".log");
  EXPECT_EQ(finished_runs(d), 4);
  ASSERT_EQ(sh(campaign(kTiny, d)), 0) << slurp(d + ".log");
  EXPECT_EQ(deterministic_rows(d + "/runs.csv"), deterministic_rows(baseline() + "/runs.csv"));
}

TEST(CampaignE2E, CrashedAndHungRunsAreRecordedAndTheRestFinish) {
  const std::string d = root() + "/crash";
  const int rc = sh("TESTBED_CAMPAIGN_FAULT=short_blocked.default:crash " + campaign(kTiny, d));
  EXPECT_EQ(rc, 1) << slurp(d + ".log");
  EXPECT_EQ(finished_runs(d), 6);
  int crashed = 0;
  for (const auto& e : fs::directory_iterator(d + "/runs")) {
    const auto rec = json_of((e.path() / "record.json").string());
    if (rec["scenario"] == "short_blocked" && rec["config"] == "default") {
      ++crashed;
      EXPECT_EQ(rec["outcome"], "error");
      EXPECT_NE(rec["reason"].get<std::string>().find("crashed: signal 11"), std::string::npos)
          << rec["reason"];
    } else {
      EXPECT_EQ(rec["outcome"], rec["expect"]);
    }
  }
  EXPECT_EQ(crashed, 1);
  EXPECT_EQ(json_of(d + "/summary.json")["configurations"]["default"]["outcomes"]["error"], 1);
  // A hung run is killed at the campaign's limit.
  const std::string f = kData + "/.e2e_timeout.yaml";
  std::ofstream(f) << std::regex_replace(slurp(kTiny), std::regex("run_timeout_s: 120"),
                                         "run_timeout_s: 40");
  const std::string h = root() + "/hang";
  const int rc2 = sh("TESTBED_CAMPAIGN_FAULT=short_pass.no_warm_start:hang " + campaign(f, h));
  fs::remove(f);
  EXPECT_EQ(rc2, 1) << slurp(h + ".log");
  int timeouts = 0;
  for (const auto& e : fs::directory_iterator(h + "/runs")) {
    const auto rec = json_of((e.path() / "record.json").string());
    const bool hung = rec["scenario"] == "short_pass" && rec["config"] == "no_warm_start";
    EXPECT_EQ(rec["outcome"], hung ? "error" : rec["expect"]) << e.path();
    if (hung) {
      ++timeouts;
      EXPECT_NE(rec["reason"].get<std::string>().find(
                    "timeout: over the campaign's run_timeout_s of 40 s"),
                std::string::npos)
          << rec["reason"];
    }
  }
  EXPECT_EQ(timeouts, 2);  // both swept values of short_pass under no_warm_start
}

TEST(CampaignE2E, RunByIdReproducesTheCampaignRun) {
  const auto rows = csv(baseline() + "/runs.csv");
  const std::string id = rows[1][0], out = root() + "/by_id", tmp = root() + "/by_id_tmp";
  fs::create_directories(tmp);
  ASSERT_EQ(sh("TMPDIR=" + tmp + " " + kExe + " run --campaign " + kTiny + " --id " + id +
               " --out " + out + " > " + out + ".log 2>&1"),
            0)
      << slurp(out + ".log");
  EXPECT_EQ(slurp(out + "/trajectory.csv"), slurp(baseline() + "/runs/" + id + "/trajectory.csv"));
  // The run's scenario, written to a temporary folder under $TMPDIR (where there is none, the
  // run cannot start), is kept in the run's folder and the temporary folder removed.
  EXPECT_TRUE(fs::exists(out + "/scenario.yaml"));
  EXPECT_TRUE(fs::is_empty(tmp));
  const std::string none = root() + "/no_such_tmp";
  EXPECT_EQ(sh("TMPDIR=" + none + " " + kExe + " run --campaign " + kTiny + " --id " + id +
               " --out " + out + "_none > " + out + "_none.log 2>&1"),
            2);
  EXPECT_NE(slurp(out + "_none.log").find(none + "/testbed_run_"), std::string::npos)
      << slurp(out + "_none.log");
  EXPECT_EQ(sh(kExe + " run --campaign " + kTiny + " --id nope --out " + root() +
               "/by_id2 > /dev/null 2>&1"),
            2);
}

TEST(CampaignE2E, BadCampaignFilesExitTwoBeforeAnyRun) {
  const std::string f = kData + "/.e2e_bad.yaml";
  std::ofstream(f) << "scenarios:\n  - files: short_pass.yaml\nconfigurations: {x: {warp: 1}}\n";
  const std::string d = root() + "/bad";
  EXPECT_EQ(sh(campaign(f, d)), 2);
  fs::remove(f);
  EXPECT_FALSE(fs::exists(d));
  EXPECT_NE(slurp(d + ".log").find(".e2e_bad.yaml: scenarios[0]"), std::string::npos)
      << slurp(d + ".log");
  EXPECT_EQ(
      sh(kExe + " campaign " + kTiny + " --out /proc/no_such_place > " + root() + "/proc.log 2>&1"),
      2);
  EXPECT_NE(slurp(root() + "/proc.log").find("/proc/no_such_place"), std::string::npos);
  EXPECT_EQ(sh(campaign(kTiny, root() + "/s", "--shard 3/2")), 2);
}

// The report as a person sees it: every image loads, no script error, and the summary table
// holds the numbers of summary.json. A run that misses its expected outcome gets its images.
TEST(CampaignE2E, ReportOpensInABrowserWithTheSummaryNumbers) {
  const std::string f = kData + "/.e2e_report.yaml";
  std::ofstream(f) << "scenarios:\n  - files: short_blocked.yaml\n    sweep: {expect: [success]}\n"
                      "  - files: short_pass.yaml\n";
  const std::string d = root() + "/report";
  const int rc = sh(campaign(f, d));
  fs::remove(f);
  ASSERT_EQ(rc, 1) << slurp(d + ".log");  // short_blocked does not succeed
  const std::string dom = root() + "/dom.html";
  ASSERT_EQ(sh("chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=5000 "
               "--dump-dom file://" +
               d + "/report.html > " + dom + " 2>/dev/null"),
            0);
  const std::string html = slurp(dom);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      html, m,
      std::regex(
          "id=\"status\" data-images=\"(\\d+)\" data-loaded=\"(\\d+)\" data-errors=\"(\\d+)\"")))
      << html.substr(0, 2000);
  EXPECT_GE(std::stoi(m[1]), 2);  // a histogram and the failed run's overview at least
  EXPECT_EQ(m[1], m[2]) << "images that did not load";
  EXPECT_EQ(m[3], "0") << "script errors";
  const auto s = json_of(d + "/summary.json");
  const auto& c = s["configurations"]["default"];
  auto cell = [&](const std::string& key) {
    std::smatch v;
    const std::regex re("data-key=\"" + key + "\" data-value=\"([^\"]*)\"");
    return std::regex_search(html, v, re) ? std::stod(v[1]) : -1.0;
  };
  EXPECT_NEAR(cell("success_rate"), c["success_rate"].get<double>(), 1e-9);
  EXPECT_NEAR(cell("wilson_low"), c["success_wilson95"][0].get<double>(), 1e-9);
  EXPECT_NEAR(cell("score"), c["score"].get<double>(), 1e-9);
  EXPECT_NEAR(cell("latency_p50"), c["latency_ms"]["p50"].get<double>(), 1e-6);
  EXPECT_NEAR(cell("le3_share"), c["iterations"]["le3_share"].get<double>(), 1e-9);
  EXPECT_DOUBLE_EQ(c["success_rate"].get<double>(), 0.5);
  EXPECT_NE(html.find("images/overview.png"), std::string::npos);
  EXPECT_NE(html.find("corridor blocked"), std::string::npos);  // the failed run's reason
}

// The shipped smoke campaign: shipped scenarios, a sweep and two configurations, every run as
// its scenario expects, the configurations paired on every case.
TEST(CampaignE2E, ShippedSmokeCampaignEndsAsExpected) {
  const std::string d = root() + "/smoke";
  ASSERT_EQ(sh(campaign(kSmoke, d)), 0) << slurp(d + ".log");
  const auto s = json_of(d + "/summary.json");
  EXPECT_EQ(s["runs_finished"], 8);
  for (const char* c : {"default", "no_warm_start"})
    EXPECT_EQ(s["configurations"][c]["successes"], 4) << c;
  EXPECT_EQ(s["comparisons"][0]["pairs"], 4);
  EXPECT_EQ(s["configurations"]["default"]["per_parameter"]["ego.target_speed"].size(), 2u);
}
