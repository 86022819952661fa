// Problem files: round trip, and clear errors for every kind of bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planner/builtin_problems.hpp"
#include "planner/planner.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/problem_io.hpp"
#include "sim/io/problem_log.hpp"

namespace sim {
namespace {

using nlohmann::json;

json sample() { return problem_to_json("fig5", planner::builtin_problem("fig5_obstacle").problem); }

std::string error_of(const json& j) {
  try {
    problem_from_json(j, "p.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemIo, RoundTripKeepsEveryValue) {
  const planner::PlanningProblem p = planner::builtin_problem("u_turn").problem;
  const NamedProblem q = problem_from_json(problem_to_json("u", p), "x.json");
  EXPECT_EQ(q.name, "u");
  EXPECT_EQ(q.problem.reference.size(), p.reference.size());
  EXPECT_DOUBLE_EQ(q.problem.left[7].y, p.left[7].y);
  EXPECT_DOUBLE_EQ(q.problem.start.v, p.start.v);
  EXPECT_DOUBLE_EQ(q.problem.limits.j_max, p.limits.j_max);
  EXPECT_DOUBLE_EQ(q.problem.weights.huber_lat, p.weights.huber_lat);
  EXPECT_DOUBLE_EQ(q.problem.vehicle.rear_overhang, p.vehicle.rear_overhang);
  // The solver gives the same answer for the reloaded problem (no wall-clock cutoff: the answer
  // must not depend on the machine's speed, e.g. in a sanitizer build).
  planner::SolverOptions o;
  o.time_budget_ms = 1e6;
  planner::Planner a(o), b(o);
  const planner::PlanResult ra = a.plan(p), rb = b.plan(q.problem);
  ASSERT_FALSE(ra.states.empty()) << ra.message;
  ASSERT_FALSE(rb.states.empty()) << rb.message;
  EXPECT_EQ(ra.states.back().x, rb.states.back().x);
}

TEST(ProblemIo, MovingObstaclesRoundTripAndTheirErrorsNameTheField) {
  const planner::PlanningProblem p = planner::builtin_problem("yield_oncoming").problem;
  const json j = problem_to_json("y", p);
  const NamedProblem q = problem_from_json(j, "y.json");
  ASSERT_EQ(q.problem.moving_obstacles.size(), 1u);
  const planner::MovingObstacle &a = p.moving_obstacles[0], &b = q.problem.moving_obstacles[0];
  EXPECT_EQ(b.id, a.id);
  ASSERT_EQ(b.boxes.size(), a.boxes.size());
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(b.boxes[i].x, a.boxes[i].x);
    EXPECT_EQ(b.boxes[i].heading, a.boxes[i].heading);
    EXPECT_EQ(b.boxes[i].length, a.boxes[i].length);
  }
  json bad = j;
  bad["moving_obstacles"][0]["boxes"][4] = {1.0, 2.0, 3.0};
  EXPECT_NE(error_of(bad).find("moving_obstacles[0].boxes[4]: expected [x, y, heading, length, "
                               "width]"),
            std::string::npos)
      << error_of(bad);
  bad = j;
  bad["moving_obstacles"][0].erase("id");
  EXPECT_NE(error_of(bad).find("moving_obstacles[0].id: expected a string"), std::string::npos)
      << error_of(bad);
  bad = j;
  bad["moving_obstacles"][0]["speed"] = 3;
  EXPECT_NE(error_of(bad).find("moving_obstacles[0].speed: unknown key"), std::string::npos)
      << error_of(bad);
}

// num_circles: carried by the file, the derived circle keys follow it, bad values are named.
TEST(ProblemIo, NumCirclesIsCarriedAndChecked) {
  const planner::PlanningProblem p = planner::builtin_problem("cruise_6s").problem;
  const json j = problem_to_json("c", p, 4);
  EXPECT_EQ(j["num_circles"], 4);
  ASSERT_EQ(j["circle_offsets"].size(), 4u);
  // Four circles over 4.9 m: centres 0.6125 m into each 1.225 m slice from the rear bumper.
  EXPECT_NEAR(j["circle_offsets"][0].get<double>(), 0.6125 - 0.9, 1e-12);
  EXPECT_NEAR(j["circle_radius"].get<double>(), std::hypot(0.6125, 0.95), 1e-12);
  EXPECT_EQ(problem_from_json(j, "c.json").num_circles, 4);
  json missing = j;
  missing.erase("num_circles");
  missing.erase("circle_offsets");
  missing.erase("circle_radius");
  EXPECT_EQ(problem_from_json(missing, "c.json").num_circles, planner::SolverOptions{}.num_circles);
  json bad = j;
  bad["num_circles"] = 9;
  EXPECT_EQ(error_of(bad), "p.json: num_circles: must be in [2, 8], got 9");
  bad["num_circles"] = "four";
  EXPECT_NE(error_of(bad).find("p.json: num_circles: expected a positive integer"),
            std::string::npos)
      << error_of(bad);
  // Derived keys of another count than the file's disagree.
  bad = j;
  bad["num_circles"] = 3;
  EXPECT_NE(error_of(bad).find("circle_offsets: is derived"), std::string::npos) << error_of(bad);
}

TEST(ProblemIo, ErrorsNameTheFileAndTheField) {
  json j = sample();
  j.erase("dt");
  EXPECT_NE(error_of(j).find("p.json: dt: missing"), std::string::npos) << error_of(j);
  j = sample();
  j["start"]["v"] = "fast";
  EXPECT_NE(error_of(j).find("start.v: expected a number"), std::string::npos) << error_of(j);
  j = sample();
  j["tpyo"] = 1;
  EXPECT_NE(error_of(j).find("tpyo: unknown key"), std::string::npos);
  j = sample();
  j["limits"]["jerk_max"] = 3;
  EXPECT_NE(error_of(j).find("limits.jerk_max: unknown key"), std::string::npos);
  j = sample();
  j["left"] = json::array({json::array({0, 1})});
  EXPECT_NE(error_of(j).find("left: expected at least two points"), std::string::npos);
  j = sample();
  j["right"][2] = json::array({1, "y"});
  EXPECT_NE(error_of(j).find("right[2]"), std::string::npos);
  j = sample();
  j["dt"] = -0.1;
  EXPECT_NE(error_of(j).find("dt: must be in [0.01, 1] s, got -0.1"), std::string::npos)
      << error_of(j);
  j = sample();
  j["a_max"] = 9.0;  // a derived key edited instead of limits.a_max
  EXPECT_NE(error_of(j).find("a_max: is derived"), std::string::npos) << error_of(j);
  j = sample();
  j["name"] = "Bad Name";
  EXPECT_NE(error_of(j).find("name: expected [a-z0-9_-]{1,100}"), std::string::npos);
}

TEST(ProblemIo, MalformedAndMissingFiles) {
  const std::string dir = testing::TempDir();
  const std::string bad = dir + "/bad.json";
  std::ofstream(bad) << "{ \"name\": \"x\", ";
  try {
    load_problem_json(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
    EXPECT_EQ(e.file(), bad);
  }
  EXPECT_THROW(load_problem_json(dir + "/does_not_exist.json"), InputError);
}

// planner_bench --problem solves a file and writes the three outputs and the result.
TEST(PlannerBench, SolvesAProblemFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "bench_problem";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_json_file((dir / "cruise.json").string(),
                  problem_to_json("cruise", planner::builtin_problem("cruise_6s").problem));
  const std::string cmd = std::string(PLANNER_BENCH) + " --problem " +
                          (dir / "cruise.json").string() + " --out " + (dir / "out").string() +
                          " --budget-ms 2000 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* f : {"trajectory.csv", "corridor.csv", "problem.json", "result.json"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / "cruise" / f)) << f;
  }
  std::ifstream in(dir / "out" / "cruise" / "result.json");
  const json r = json::parse(in);
  EXPECT_EQ(r["status"], "optimal");
  // The written problem.json is itself a valid problem file.
  EXPECT_NO_THROW(load_problem_json((dir / "out" / "cruise" / "problem.json").string()));
  // A malformed file: exit code 2 and no result.
  std::ofstream(dir / "broken.json") << "[1, 2";
  const std::string bad = std::string(PLANNER_BENCH) + " --problem " +
                          (dir / "broken.json").string() + " --out " + (dir / "out2").string() +
                          " 2> /dev/null";
  const int rc = std::system(bad.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(fs::exists(dir / "out2" / "broken"));
}

// problems.bin gives back every value bit for bit (the replay's inputs are the closed loop's),
// the options too; a truncated file is an error naming the file and the record.
TEST(ProblemLog, RoundTripIsExactAndTruncationIsNamed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "problem_log";
  fs::create_directories(dir);
  const std::string file = (dir / "problems.bin").string();
  planner::SolverOptions o;
  o.quadrature_order = 7;
  o.smooth_corridor = false;
  o.ipopt_options = {{"max_soc", "2"}};
  o.time_budget_ms = 1e6;  // a warm start to record, whatever the machine's load
  // With a predicted vehicle, so that its boxes and the warm start's obstacle ids go through too.
  const planner::PlanningProblem p = planner::builtin_problem("yield_oncoming").problem;
  planner::Planner pl(o);
  const planner::PlanResult r = pl.plan(p);
  ASSERT_TRUE(r.warm_start.valid);
  {
    ProblemLogWriter w(file, {{"scenario", "u"}, {"options", options_to_json(o)}});
    w.write(0, 0.0, 0.0, false, p, nullptr);
    w.write(1, 0.1, 0.1, true, p, &r.warm_start);
  }
  const ProblemLog log = read_problem_log(file);
  ASSERT_EQ(log.cycles.size(), 2u);
  const planner::SolverOptions o2 = options_from_json(log.header["options"], file);
  EXPECT_EQ(options_to_json(o2), options_to_json(o));
  const LoggedCycle& c = log.cycles[1];
  EXPECT_EQ(c.cycle, 1);
  EXPECT_TRUE(c.has_warm && c.retried);
  EXPECT_FALSE(log.cycles[0].has_warm);
  EXPECT_EQ(problem_to_json("p", c.problem).dump(), problem_to_json("p", p).dump());
  EXPECT_EQ(c.problem.reference_id, p.reference_id);
  EXPECT_EQ(c.warm.lambda, r.warm_start.lambda);
  EXPECT_EQ(c.warm.obstacle_ids, std::vector<std::string>{"oncoming"});
  ASSERT_EQ(c.problem.moving_obstacles.size(), 1u);
  EXPECT_EQ(c.problem.moving_obstacles[0].boxes[37].x, p.moving_obstacles[0].boxes[37].x);
  EXPECT_EQ(c.warm.z_lower, r.warm_start.z_lower);
  ASSERT_EQ(c.warm.states.size(), r.warm_start.states.size());
  for (size_t k = 0; k < c.warm.states.size(); ++k) {
    EXPECT_EQ(c.warm.states[k].theta, r.warm_start.states[k].theta);
    EXPECT_EQ(c.warm.states[k].v, r.warm_start.states[k].v);
  }
  // The same plan from the logged inputs.
  planner::Planner pl2(o2);
  pl2.plan(c.problem);
  EXPECT_EQ(pl2.plan(c.problem, &c.warm, 0.1).iterations,
            pl.plan(p, &r.warm_start, 0.1).iterations);
  fs::resize_file(file, fs::file_size(file) - 9);
  try {
    read_problem_log(file);
    ADD_FAILURE() << "no error for a truncated file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file + ": record 1: truncated"), std::string::npos)
        << e.what();
  }
}

// A cycle of the Berlin run that used to fail: the end of the 6 s horizon lands behind a parked
// van, where the front circle touches both the road edge and the van's rear face. With corners
// rounded only to the cut limit, the clearance has a kink along the corner's bisector and Ipopt
// cycled for 300 iterations; rounded to more than the circles' radius, it converges quickly.
TEST(ClosedLoopProblems, HorizonEndingBehindAParkedVanConverges) {
  const NamedProblem np =
      load_problem_json(std::string(TESTBED_DATA) + "/berlin_van_behind_horizon.json");
  planner::SolverOptions o;
  o.guess_follows_corridor = true;  // as in the closed loop
  o.time_budget_ms = 1e6;           // iterations, not time
  for (bool corridor_guess : {true, false}) {
    o.guess_follows_corridor = corridor_guess;
    const planner::PlanResult r = planner::Planner(o).plan(np.problem);
    EXPECT_EQ(r.status, planner::PlanStatus::kOptimal) << r.message;
    // Measured 16 with the closed loop's corridor guess, 29 with the paper's; + 1 for rounding.
    EXPECT_LE(r.iterations, corridor_guess ? 17 : 30) << "corridor guess " << corridor_guess;
    EXPECT_LE(r.max_violation, 1e-5);
  }
}

// A cycle of the hairpin run that was reported infeasible: the start is inside the corridor by
// a fraction of a millimetre less than the circles need after one step, heading towards the
// boundary. The start band relaxes the first states' bounds by at most 2 cm (fading out).
TEST(ClosedLoopProblems, StartJustInsideTheBoundaryIsSolved) {
  // And one of Bad Hersfeld's: inside now, but heading at the boundary so that the first step
  // ends too close whatever the controls.
  for (const char* f : {"hairpin_start_at_boundary.json", "hersfeld_heading_at_boundary.json"}) {
    const NamedProblem np = load_problem_json(std::string(TESTBED_DATA) + "/" + f);
    planner::SolverOptions o;
    o.guess_follows_corridor = true;
    o.time_budget_ms = 1e6;
    const planner::PlanResult r = planner::Planner(o).plan(np.problem);
    EXPECT_EQ(r.status, planner::PlanStatus::kOptimal) << f << ": " << r.message;
    EXPECT_LE(r.iterations, 15) << f;  // measured 14 and 13
    EXPECT_FALSE(r.start_outside_corridor) << f;
  }
}

// Two Berlin cycles whose travel limit came closer than the car could stop in (the second at
// 0 m, at 8.3 m/s). The limit used to be moved to a stop that braked at a_min until v = 0, which
// the step model cannot do (it must release the brake at j_max before it stands), so the NLP was
// infeasible by a few centimetres and ran out of iterations. Now: the hardest stop that ends at
// rest plus a 0.25 m band.
TEST(ClosedLoopProblems, TravelLimitInsideTheStoppingDistanceIsSolved) {
  for (const char* f :
       {"berlin_travel_limit_inside_stop.json", "berlin_travel_limit_inside_stop_2.json"}) {
    const NamedProblem np = load_problem_json(std::string(TESTBED_DATA) + "/" + f);
    planner::SolverOptions o;
    o.guess_follows_corridor = true;
    o.time_budget_ms = 1e6;
    const planner::PlanResult r = planner::Planner(o).plan(np.problem);
    EXPECT_EQ(r.status, planner::PlanStatus::kOptimal) << f << ": " << r.message;
    EXPECT_LE(r.iterations, 30) << f;  // measured 22 and 27 (planner_bench --budget-ms 0)
    EXPECT_NE(r.message.find("closer than the stopping distance"), std::string::npos) << f;
    ASSERT_FALSE(r.states.empty()) << f;
    EXPECT_LT(r.states.back().v, 0.05) << f;  // at rest within the horizon
    EXPECT_LE(r.max_violation, 1e-5) << f;
  }
}

}  // namespace
}  // namespace sim
