// Hostile and careless inputs fed to the executables (issue 9): each case checks the exit code,
// the message (file and field named, the range given) and what is on disk afterwards.

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const std::string kTestbed = TESTBED_EXE;
const std::string kBench = PLANNER_BENCH;
const std::string kScenarios = TESTBED_SCENARIOS;
const std::string kMaps = TESTBED_SCENARIOS "/../maps";

struct Result {
  int exit_code = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Result sh(const std::string& cmd, const fs::path& log) {
  const int rc = std::system(("(" + cmd + ") > /dev/null 2> " + log.string()).c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(log)};
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("bad_" + name + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A scenario on the straight two-lane road, 3.5 m lanes, E0 and E1 each 100 m or more.
std::string scenario(const std::string& extra = "", const std::string& ego_extra = "",
                     const std::string& goal = "{edge: E1, pos: 50.0}", double duration = 30.0) {
  return "name: t\nmap: " + kMaps +
         "/straight_2lane.net.xml\nduration: " + std::to_string(duration) +
         "\nseed: 7\nego:\n  route: [E0, E1]\n  start: {lane: 0, pos: 5.0, speed: 3.0}\n"
         "  goal: " +
         goal + "\n  target_speed: 10.0\n" + ego_extra + extra;
}

std::string sub(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

bool hsl_installed() {
  void* h = dlopen("libhsl.so", RTLD_LAZY);
  if (h != nullptr) dlclose(h);
  return h != nullptr;
}

// Each input is refused before anything is written: exit 2, the file and field named, no
// output folder.
TEST(BadInput, ScenarioValuesAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = fresh("values");
  struct Case {
    std::string yaml, message;
  };
  std::vector<Case> cases = {
      // 1: unbounded work from one number.
      {scenario("planner: {resample_step: 1e-9}\n"),
       "planner.resample_step: must be in [0.02, 1] m, got 1e-09"},
      {scenario("traffic: {flows: [{route: [E0, E1], period: 1e-6}]}\n"),
       "traffic.flows[0].period: expected a number in [0.5, 3600] s, got 1e-06"},
      {scenario("planner: {smoothing_max_cut: 1e9}\n"), "planner.smoothing_max_cut: must be in"},
      {scenario("planner: {max_iterations: 1e9}\n"), "planner.max_iterations: must be in"},
      {scenario("loop: {stuck_time: 1e9}\n"), "loop.stuck_time: expected a number in"},
      {scenario("parked: [{edge: E1, pos: 40, length: 1e6}]\n"),
       "parked[0].length: expected a number in [0.5, 20] m"},
      // 2: plausible ranges.
      {sub(scenario(), "target_speed: 10.0", "target_speed: 1e6"),
       "ego.target_speed: expected a number in [0, 70] m/s, got 1e+06"},
      {sub(scenario(), "speed: 3.0", "speed: 100"),
       "ego.start.speed: expected a number in [0, 70]"},
      // 4: impossible scenarios.
      {scenario("", "", "{edge: E0, pos: 3.0}"),
       "ego.goal.pos: the goal (3 m) is not ahead of the start (5 m)"},
      {scenario("", "", "{edge: E0, pos: 5.5}"), "ego.goal.pos: the goal (5.5 m) is not ahead"},
      {scenario("parked: [{edge: E0, lane: 0, pos: 7.0}]\n"),
       "parked[0]: overlaps the ego's footprint at its start"},
      {scenario("", "  vehicle: {length: 100}\n"),
       "ego.vehicle.length: expected a number in [1, 20] m, got 100"},
      {scenario("", "  vehicle: {width: 0.01}\n"), "ego.vehicle.width: expected a number in"},
      {scenario("", "  vehicle: {width: 4.0}\n"),
       "ego.start: the ego's footprint at the start leaves the road"},
      // 5: planner overrides, checked by the planner's own checks.
      {scenario("planner: {dt: 0}\n"), "planner.dt: must be in [0.01, 1] s, got 0"},
      {scenario("planner: {dt: 1e-9}\n"), "planner.dt: must be in [0.01, 1] s, got 1e-09"},
      {scenario("planner: {horizon: 0}\n"), "planner.horizon: must be in (0, 30] s, got 0"},
      {scenario("planner: {horizon: 1e6}\n"), "planner.horizon: must be in (0, 30] s, got 1e+06"},
      {scenario("planner: {limits: {a_max: -2}}\n"), "planner.limits.a_max: must be in (0, 20]"},
      {scenario("planner: {weights: {lat: -1}}\n"), "planner.weights.lat: must be in [0, 1e+06]"},
      {scenario("planner: {time_budget_ms: -1}\n"),
       "planner.time_budget_ms: must be in (0, 1e+09] ms, got -1"},
      {scenario("planner: {quadrature_order: 1000}\n"),
       "planner.quadrature_order: must be in [1, 64], got 1000"},
      {scenario("planner: {num_circles: 9}\n"), "planner.num_circles: must be in [2, 8], got 9"},
      {scenario("planner: {num_circles: 1}\n"), "planner.num_circles: must be in [2, 8], got 1"},
      {scenario("planner: {tol: 0}\n"), "planner.tol: must be in (0, 1]"},
      {scenario("planner: {weights: {terminal: -1}}\n"), "planner.weights.terminal: must be in"},
      // 12: smaller ones.
      {sub(scenario(), "map: " + kMaps + "/straight_2lane.net.xml", "map: \"\""),
       "map: expected the path of a SUMO network file"},
      {sub(scenario(), "/straight_2lane.net.xml", ""), "is a folder, expected a SUMO network"},
      {scenario("seed: 8\n"), "seed: duplicate key"},
      {scenario("planner: {dt: 0.1, dt: 0.2}\n"), "planner.dt: duplicate key"},
      {scenario("", "  target_speed: 5.0\n"), "ego.target_speed: duplicate key"},
      {scenario("parked: [{edge: E1, pos: 40, angle: 1e30}]\n"),
       "parked[0].angle: expected a number in [-360, 360] deg, got 1e+30"},
      {scenario("", "", "{edge: E1, pos: 50.0}", 1e-9), "duration: expected a number in [1, 3600]"},
      {scenario("loop: {plan_period: 0}\n"), "loop.plan_period: expected a number in [0.02, 1]"},
      // YAML aliases that multiply nested maps (found by hand after the fuzz test: it hung).
      {scenario("planner:\n  l0: &a {x: 1, y: 1}\n  l1: &b {a: *a, b: *a}\n  l2: {a: *b, b: *b}\n"),
       "planner.l1.a: expected a value (overrides nest one level"},
      {scenario("loop: {ego_step: 0.5}\n"), "loop.ego_step: expected a number in [0.001, 0.1]"},
  };
  if (!hsl_installed()) {
    // 6: an HSL solver that is not there.
    cases.push_back({scenario("planner: {linear_solver: ma97}\n"),
                     "planner.linear_solver: ma97 needs the HSL library libhsl.so"});
    cases.push_back(
        {scenario("planner: {linear_solver: ma27}\n"), "or choose linear_solver ldl or mumps"});
  }
  for (size_t k = 0; k < cases.size(); ++k) {
    const fs::path file = dir / ("case_" + std::to_string(k) + ".yaml");
    std::ofstream(file) << cases[k].yaml;
    const fs::path out = dir / ("out_" + std::to_string(k));
    const Result r = sh(kTestbed + " run " + file.string() + " --out " + out.string(),
                        dir / ("case_" + std::to_string(k) + ".log"));
    EXPECT_EQ(r.exit_code, 2) << cases[k].message;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cases[k].message), std::string::npos)
        << "expected '" << cases[k].message << "', got " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "wrote " << out << " for " << cases[k].message;
  }
}

// A flow on the ego's own start lane departing at t = 0 where the ego stands: the ego is in the
// network first, and the flow's first vehicle waits until there is room behind it.
TEST(BadInput, FlowOnTheEgoWaitsForRoom) {
  const fs::path dir = fresh("flow");
  std::ofstream(dir / "s.yaml") << scenario(
      "traffic: {flows: [{route: [E0, E1], period: 5.0, lane: 0, speed: 8.0, pos: 5.0, begin: "
      "0.0}]}\n",
      "", "{edge: E1, pos: 50.0}", 40.0);
  const Result r = sh(kTestbed + " run " + (dir / "s.yaml").string() + " --out " +
                          (dir / "out").string() + " --no-plans",
                      dir / "log");
  const json sum = json::parse(slurp(dir / "out/summary.json"));
  EXPECT_EQ(r.exit_code, 0) << sum.dump(2);
  EXPECT_EQ(sum["outcome"], "success");
  EXPECT_TRUE(sum["collisions"].empty());
  // flow0.0 appears only once the ego has moved more than a car length on from its start.
  std::ifstream in(dir / "out/actors.csv");
  std::string line;
  double first = -1.0;
  while (std::getline(in, line)) {
    if (line.find(",flow0.0,") != std::string::npos) {
      first = std::stod(line.substr(0, line.find(',')));
      break;
    }
  }
  ASSERT_GT(first, 0.0);
  std::ifstream tr(dir / "out/trajectory.csv");
  std::getline(tr, line);
  double x0 = NAN, x_at = NAN;
  while (std::getline(tr, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double x = std::stod(line.substr(line.find(',') + 1));
    if (std::isnan(x0)) x0 = x;
    if (t <= first + 1e-9) x_at = x;
  }
  EXPECT_GT(x_at - x0, 5.0) << "flow vehicle inserted at t = " << first;
}

// A routes file's vehicle departing at t = 0 where the ego starts: SUMO inserts it in the same
// step as the ego without seeing it, so it is refused as an impossible scenario, and the output
// folder is left empty.
TEST(BadInput, RoutesFileVehicleOnTheEgoAtTheStartIsRefused) {
  const fs::path dir = fresh("routes");
  std::ofstream(dir / "r.rou.xml") << "<routes>\n  <vehicle id=\"v0\" depart=\"0\" "
                                      "departLane=\"0\" departPos=\"5\"><route edges=\"E0 "
                                      "E1\"/></vehicle>\n</routes>\n";
  std::ofstream(dir / "s.yaml") << scenario("traffic: {route_file: r.rou.xml}\n");
  fs::create_directories(dir / "out");
  const Result r =
      sh(kTestbed + " run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(),
         dir / "log");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "r.rou.xml").string() +
                       ": vehicle 'v0' is inserted at t = 0.100000 s on the ego's start footprint"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_empty(dir / "out"));
}

// Two runs started into one folder at the same moment: exactly one runs, the other exits 2, and
// the folder holds the one run's files only.
TEST(BadInput, TwoRunsIntoOneFolderOneWins) {
  const fs::path dir = fresh("race");
  // 3 s are not enough for the goal: both expect a timeout.
  const std::string base = scenario("expect: timeout\n", "", "{edge: E1, pos: 50.0}", 3.0);
  std::ofstream(dir / "a.yaml") << sub(base, "name: t", "name: run_a");
  std::ofstream(dir / "b.yaml") << sub(base, "name: t", "name: run_b");
  for (int k = 0; k < 5; ++k) {
    const fs::path out = dir / ("out_" + std::to_string(k));
    const std::string a = kTestbed + " run " + (dir / "a.yaml").string() + " --out " +
                          out.string() + " > /dev/null 2> " + out.string() + ".a.log";
    const std::string b = kTestbed + " run " + (dir / "b.yaml").string() + " --out " +
                          out.string() + " > /dev/null 2> " + out.string() + ".b.log";
    const std::string cmd = "(" + a + "; echo $? > " + out.string() + ".a.rc) & (" + b +
                            "; echo $? > " + out.string() + ".b.rc) & wait";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const int ra = std::stoi(slurp(out.string() + ".a.rc"));
    const int rb = std::stoi(slurp(out.string() + ".b.rc"));
    EXPECT_EQ(std::min(ra, rb), 0) << ra << " " << rb;
    EXPECT_EQ(std::max(ra, rb), 2) << ra << " " << rb;
    const std::string loser_log = slurp(out.string() + (ra == 2 ? ".a.log" : ".b.log"));
    EXPECT_TRUE(loser_log.find("another run is writing into this folder") != std::string::npos ||
                loser_log.find("already holds files") != std::string::npos)
        << loser_log;
    const json sum = json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(sum["scenario"], ra == 0 ? "run_a" : "run_b");
    EXPECT_NE(slurp(out / "scenario.yaml").find(ra == 0 ? "run_a" : "run_b"), std::string::npos);
  }
}

// A write that fails (here: a file-size limit, with SIGXFSZ ignored, so writes fail with EFBIG as
// on a full disk) stops the run at once: exit 2 naming the file, no summary.json, no .tmp.
TEST(BadInput, FailedWriteStopsTheRunNamingTheFile) {
  const fs::path dir = fresh("write");
  std::ofstream(dir / "s.yaml") << scenario();
  const Result r = sh("trap '' XFSZ; ulimit -f 100; " + kTestbed + " run " +
                          (dir / "s.yaml").string() + " --out " + (dir / "out").string(),
                      dir / "log");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "out/plans.csv").string() + ": write failed"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out/summary.json"));
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  // The cycles written before the failure are far fewer than the run would have had.
  EXPECT_LT(
      std::count(std::istreambuf_iterator<char>(std::ifstream(dir / "out/cycles.csv").rdbuf()), {},
                 '\n'),
      100);
}

// SIGINT or SIGTERM: the current cycle finishes, summary.json says outcome error, reason
// interrupted, and the exit code is 128 + the signal.
void interrupt_run(int sig, int expect_rc) {
  const fs::path dir = fresh("signal" + std::to_string(sig));
  // Slow (1 m/s over 120 s): a run faster than the signal would end before it (it did once the
  // planner got faster).
  std::ofstream(dir / "s.yaml") << sub(scenario("", "", "{edge: E1, pos: 50.0}", 120.0),
                                       "target_speed: 10.0", "target_speed: 1.0");
  const fs::path out = dir / "out";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen((dir / "log").c_str(), "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(kTestbed.c_str(), kTestbed.c_str(), "run", (dir / "s.yaml").c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Once the loop has started (run.json is written after SUMO started), let it run a while.
  for (int k = 0; k < 600 && !fs::exists(out / "run.json"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), expect_rc) << slurp(dir / "log");
  const json sum = json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(sum["outcome"], "error");
  EXPECT_EQ(sum["reason"], "interrupted");
  EXPECT_EQ(sum["signal"], sig == SIGINT ? "SIGINT" : "SIGTERM");
  EXPECT_GT(sum["cycles"].get<int>(), 0);
  EXPECT_LT(sum["sim_time_s"].get<double>(), 120.0);
  // The files are complete up to the last cycle: the cycles.csv rows are the summary's cycles.
  const std::string cyc = slurp(out / "cycles.csv");
  EXPECT_EQ(std::count(cyc.begin(), cyc.end(), '\n') - 1, sum["cycles"].get<int>());
  EXPECT_NE(slurp(dir / "log").find("interrupted"), std::string::npos);
}

TEST(BadInput, SigintEndsTheRunAsInterrupted) { interrupt_run(SIGINT, 130); }
TEST(BadInput, SigtermEndsTheRunAsInterrupted) { interrupt_run(SIGTERM, 143); }

// report names every folder it leaves out; a folder that is not a run is exit 2.
TEST(BadInput, ReportNamesSkippedFolders) {
  const fs::path dir = fresh("report");
  std::ofstream(dir / "s.yaml") << scenario("", "", "{edge: E0, pos: 30.0}", 3.0);
  ASSERT_EQ(sh(kTestbed + " run " + (dir / "s.yaml").string() + " --out " +
                   (dir / "good").string() + " --no-plans",
               dir / "run.log")
                .exit_code,
            1);  // timeout within 3 s, expected success
  fs::create_directories(dir / "killed");
  fs::copy_file(dir / "good/run.json", dir / "killed/run.json");
  const Result all = sh(kTestbed + " report /nonexistent /etc " + (dir / "killed").string() + " " +
                            (dir / "good").string(),
                        dir / "all.log");
  EXPECT_EQ(all.exit_code, 2);
  EXPECT_NE(all.err.find("skipped /nonexistent: no such folder"), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("skipped /etc: not a run (no run.json)"), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("skipped " + (dir / "killed").string() + ": unfinished run"),
            std::string::npos)
      << all.err;
  const Result unfinished = sh(kTestbed + " report " + (dir / "killed").string(), dir / "k.log");
  EXPECT_EQ(unfinished.exit_code, 1) << unfinished.err;
  const Result one = sh(kTestbed + " report " + (dir / "good").string(), dir / "g.log");
  EXPECT_EQ(one.exit_code, 1) << one.err;  // a run with another outcome than expected
  EXPECT_EQ(one.err, "");
  // A cycles.csv cut at a line boundary no longer matches summary.json: render says so.
  fs::copy(dir / "good", dir / "cut", fs::copy_options::recursive);
  std::string cyc = slurp(dir / "cut/cycles.csv");
  cyc.resize(cyc.rfind('\n', cyc.size() - 2) + 1);
  std::ofstream(dir / "cut/cycles.csv") << cyc;
  const Result cut = sh(kTestbed + " render " + (dir / "cut").string(), dir / "cut.log");
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_NE(cut.err.find("cycles.csv: has"), std::string::npos) << cut.err;
  EXPECT_NE(cut.err.find("summary.json says"), std::string::npos) << cut.err;
  EXPECT_FALSE(fs::exists(dir / "cut/images"));
  // View options out of their ranges.
  for (const char* opt : {"--size 1000x700junk", "--size 1000x", "--window -5", "--window nan",
                          "--ppm 0", "--ppm nan", "--ppm -3"}) {
    const Result v = sh(kTestbed + " render " + (dir / "good").string() + " " + opt, dir / "v.log");
    EXPECT_EQ(v.exit_code, 2) << opt;
    EXPECT_NE(v.err.find(std::string(opt).substr(0, std::string(opt).find(' '))), std::string::npos)
        << v.err;
  }
  EXPECT_FALSE(fs::exists(dir / "good/images"));
}

// planner_bench: an output folder that holds files is not overwritten, a failed input creates
// none, numbers out of range and duplicate keys name the file, reversed boundaries are refused.
TEST(BadInput, PlannerBenchProblemFiles) {
  const fs::path dir = fresh("bench");
  const std::string good =
      slurp(std::string(TESTBED_SCENARIOS) + "/../tests/data/" + "berlin_van_behind_horizon.json");
  json p = json::parse(good);
  std::ofstream(dir / "good.json") << p.dump();
  fs::create_directories(dir / "used");
  std::ofstream(dir / "used/keep.txt") << "mine";
  const Result used = sh(
      kBench + " --problem " + (dir / "good.json").string() + " --out " + (dir / "used").string(),
      dir / "used.log");
  EXPECT_EQ(used.exit_code, 2);
  EXPECT_NE(used.err.find("--out: exists and is not an empty folder"), std::string::npos)
      << used.err;
  EXPECT_EQ(slurp(dir / "used/keep.txt"), "mine");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "used"), {}), 1);
  struct Case {
    std::string name, text, message;
  };
  std::string dup = p.dump();
  dup.insert(1, "\"dt\": 0.1, ");
  std::string huge = p.dump();
  huge.replace(huge.find("\"target_speed\":") + 15, 0, "1e999, \"x\":");
  json fast = p;
  fast["target_speed"] = 1e6;
  json tiny = p;
  tiny["dt"] = 1e-9;
  const std::vector<Case> cases = {
      {"dup", dup, "dt: duplicate key"},
      {"huge", huge, "malformed JSON"},
      {"fast", fast.dump(), "target_speed: must be in [0, 70] m/s, got 1e+06"},
      {"tiny", tiny.dump(), "dt: must be in [0.01, 1] s, got 1e-09"},
  };
  for (const Case& c : cases) {
    const fs::path f = dir / (c.name + ".json");
    std::ofstream(f) << c.text;
    const fs::path out = dir / ("out_" + c.name);
    const Result r =
        sh(kBench + " --problem " + f.string() + " --out " + out.string(), dir / (c.name + ".log"));
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_NE(r.err.find(f.string() + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
  // Options resolved from the command line pass the planner's own checks before anything runs.
  const Result budget = sh(kBench + " --problem " + (dir / "good.json").string() + " --out " +
                               (dir / "out_budget").string() + " --budget-ms 1e12",
                           dir / "budget.log");
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_NE(budget.err.find("time_budget_ms: must be in (0, 1e+09] ms, got 1e+12"),
            std::string::npos)
      << budget.err;
  EXPECT_FALSE(fs::exists(dir / "out_budget"));
  // A left boundary given backwards: refused by the planner as invalid input, saying which.
  json rev = p;
  std::reverse(rev["left"].begin(), rev["left"].end());
  std::ofstream(dir / "rev.json") << rev.dump();
  const Result r = sh(kBench + " --problem " + (dir / "rev.json").string() + " --out " +
                          (dir / "out_rev").string() + " --budget-ms 0",
                      dir / "rev.log");
  EXPECT_EQ(r.exit_code, 1);
  const json res =
      json::parse(slurp(dir / "out_rev" / p["name"].get<std::string>() / "result.json"));
  EXPECT_EQ(res["status"], "invalid_input");
  EXPECT_NE(res["message"].get<std::string>().find("left: runs against the reference line"),
            std::string::npos)
      << res["message"];
}

}  // namespace
