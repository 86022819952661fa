// The field table of the planner settings: every field written and read back through it, the
// kinds' checks, and the terminal weight through a problem file.

#include <gtest/gtest.h>

#include <set>

#include "planner/builtin_problems.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/planner_settings.hpp"
#include "sim/io/problem_io.hpp"
#include "sim/io/problem_log.hpp"

namespace sim {
namespace {

using nlohmann::json;

const SettingGroups kAll = {SettingGroup::kOption, SettingGroup::kLimit, SettingGroup::kWeight,
                            SettingGroup::kProblem};

std::string error_of(const SettingField& f, const json& v) {
  PlannerSettings s;
  try {
    read_setting(f, v, "f.json", f.name(), &s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A value of the field's kind that differs from the default (so that a field read into the
// wrong member, or not at all, shows).
json changed(const SettingField& f, const PlannerSettings& s) {
  const json v = f.get(s);
  switch (f.kind) {
    case SettingKind::kNumber:
      return v.get<double>() + 0.125;
    case SettingKind::kOptionalNumber:
      return v.is_null() ? json(40.0) : json(v.get<double>() + 0.125);
    case SettingKind::kCount:
    case SettingKind::kInteger:
      return v.get<int>() + 3;
    case SettingKind::kFlag:
      return !v.get<bool>();
    case SettingKind::kChoice:
      return f.choices.back() == v.get<std::string>() ? f.choices.front() : f.choices.back();
    case SettingKind::kText:
      return v.get<std::string>() + "x";
  }
  return v;
}

TEST(PlannerSettings, NamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const SettingField& f : setting_fields()) {
    EXPECT_TRUE(names.insert(f.name()).second) << f.name();
    EXPECT_EQ(find_setting(f.name()), &f);
  }
  EXPECT_EQ(find_setting("limits.a_max")->key, std::string("a_max"));
  EXPECT_EQ(find_setting("weights.terminal")->group, SettingGroup::kWeight);
  EXPECT_EQ(find_setting("a_max"), nullptr);  // limits are nested
  EXPECT_EQ(find_setting("no_such_field"), nullptr);
}

TEST(PlannerSettings, EveryFieldRoundTripsThroughJsonOnItsOwn) {
  for (const SettingField& f : setting_fields()) {
    PlannerSettings s;
    const json v = changed(f, s);
    read_setting(f, v, "f.json", f.name(), &s);
    EXPECT_EQ(f.get(s), v) << f.name();
    // Only this field changed: every other field still has its default.
    const PlannerSettings d;
    for (const SettingField& g : setting_fields()) {
      if (&g != &f) {
        EXPECT_EQ(g.get(s), g.get(d)) << f.name() << " changed " << g.name();
      }
    }
    // Written with its group and read back into fresh settings.
    PlannerSettings r;
    read_settings_json(settings_json(s, {f.group}), {f.group}, "f.json", "", true, {}, &r);
    EXPECT_EQ(f.get(r), v) << f.name();
  }
}

TEST(PlannerSettings, KindsAreCheckedWithTheFieldInTheMessage) {
  EXPECT_EQ(error_of(*find_setting("tol"), "small"),
            "f.json: tol: expected a number, got \"small\"");
  EXPECT_EQ(error_of(*find_setting("max_iterations"), 0),
            "f.json: max_iterations: expected a positive integer");
  EXPECT_EQ(error_of(*find_setting("max_iterations"), 2.5),
            "f.json: max_iterations: expected a positive integer");
  EXPECT_EQ(error_of(*find_setting("warm_start"), 1),
            "f.json: warm_start: expected true or false, got 1");
  EXPECT_EQ(error_of(*find_setting("linear_solver"), "pardiso"),
            "f.json: linear_solver: expected ldl, mumps, ma27, ma57 or ma97, got 'pardiso'");
  EXPECT_EQ(error_of(*find_setting("projection"), "nearest"),
            "f.json: projection: expected index or linear, got 'nearest'");
  EXPECT_EQ(error_of(*find_setting("limits.a_max"), 3.0), "");
}

// "No cutoff" is an absent time budget, null in files; a number (also an old file's 1e9, the
// sentinel before the budget became optional) is read as that budget.
TEST(PlannerSettings, AnAbsentTimeBudgetIsNullAndOldNumbersStillLoad) {
  const SettingField& f = *find_setting("time_budget_ms");
  EXPECT_EQ(f.kind, SettingKind::kOptionalNumber);
  PlannerSettings s;
  EXPECT_EQ(f.get(s), json(50.0));
  s.options.time_budget_ms.reset();
  const json j = settings_json(s, {SettingGroup::kOption});
  ASSERT_TRUE(j.contains("time_budget_ms"));
  EXPECT_TRUE(j["time_budget_ms"].is_null());
  PlannerSettings r;  // 50 ms by default
  read_settings_json(j, {SettingGroup::kOption}, "run.json", "planner.", true, {}, &r);
  EXPECT_FALSE(r.options.time_budget_ms.has_value());
  read_setting(f, 1e9, "run.json", "planner.time_budget_ms", &r);
  EXPECT_EQ(r.options.time_budget_ms, 1e9);
  EXPECT_EQ(error_of(f, "fast"), "f.json: time_budget_ms: expected a number or null, got \"fast\"");
  EXPECT_EQ(error_of(f, json::array()),
            "f.json: time_budget_ms: expected a number or null, got []");
  // Through the problem log's options, as planner_bench --replay reads them.
  planner::SolverOptions o;
  o.time_budget_ms.reset();
  EXPECT_FALSE(options_from_json(options_to_json(o), "problems.bin").time_budget_ms.has_value());
}

TEST(PlannerSettings, GroupsRejectUnknownKeysAndMayRequireAll) {
  PlannerSettings s;
  auto error = [&](const json& j, bool all) {
    try {
      read_settings_json(j, {SettingGroup::kLimit}, "r.json", "limits.", all, {"kappa_max"}, &s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"jerk_max", 3}}, false), "r.json: limits.jerk_max: unknown key");
  EXPECT_EQ(error({{"kappa_max", 3}, {"a_max", 2.0}}, false), "");
  EXPECT_EQ(s.limits.a_max, 2.0);
  EXPECT_EQ(error({{"a_max", 2.0}}, true), "r.json: limits.steer_max: missing");
  EXPECT_EQ(error(json::array(), false), "r.json: limits: expected an object");
}

TEST(PlannerSettings, ClosedLoopDefaultsDifferOnlyInTheGuessAndTheCircles) {
  const PlannerSettings c = closed_loop_defaults(), d;
  for (const SettingField& f : setting_fields()) {
    if (std::string(f.key) == "guess_follows_corridor") {
      EXPECT_EQ(f.get(c), true);
      EXPECT_EQ(f.get(d), false);
    } else if (std::string(f.key) == "num_circles") {
      EXPECT_EQ(f.get(c), 6);
      EXPECT_EQ(f.get(d), 2);  // the paper's
    } else {
      EXPECT_EQ(f.get(c), f.get(d)) << f.name();
    }
  }
  EXPECT_EQ(d.horizon, planner::PlanningProblem{}.horizon);
  EXPECT_EQ(d.dt, planner::PlanningProblem{}.dt);
}

TEST(PlannerSettings, TerminalWeightRoundTripsThroughAProblemFile) {
  planner::PlanningProblem p = planner::builtin_problem("u_turn").problem;
  p.weights.terminal = 2.75;
  p.limits.theta_diff_max = 1.05;
  const json j = problem_to_json("u", p);
  EXPECT_EQ(j["weights"]["terminal"], 2.75);
  const NamedProblem q = problem_from_json(j, "u.json");
  EXPECT_EQ(q.problem.weights.terminal, 2.75);
  EXPECT_EQ(q.problem.limits.theta_diff_max, 1.05);
  // Every limit and weight, compared through the table (as written, as read).
  PlannerSettings a, b;
  a.limits = p.limits;
  a.weights = p.weights;
  b.limits = q.problem.limits;
  b.weights = q.problem.weights;
  EXPECT_EQ(settings_json(a, {SettingGroup::kLimit, SettingGroup::kWeight}),
            settings_json(b, {SettingGroup::kLimit, SettingGroup::kWeight}));
}

TEST(PlannerSettings, ProblemFileWithoutRearOverhangUsesTheOneRule) {
  json j = problem_to_json("u", planner::builtin_problem("u_turn").problem);
  j["vehicle"].erase("rear_overhang");
  j.erase("circle_offsets");  // derived from it
  j.erase("circle_radius");
  const NamedProblem q = problem_from_json(j, "u.json");
  const double L = j["vehicle"]["length"], wb = j["vehicle"]["wheelbase"];
  // The default car's share of its overhangs: 0.9 m of 4.9 - 3.0 m.
  EXPECT_NEAR(q.problem.vehicle.rear_overhang, 0.9 / 1.9 * (L - wb), 1e-12);
  // A vehicle of other dimensions: the same share (without the derived copies of the old one).
  for (const char* k : {"length", "wheelbase", "kappa_max", "dkappa_max"}) j.erase(k);
  j["vehicle"]["length"] = 4.0;
  j["vehicle"]["wheelbase"] = 2.5;
  EXPECT_NEAR(problem_from_json(j, "u.json").problem.vehicle.rear_overhang, 0.9 / 1.9 * 1.5, 1e-12);
  // The default car's length and wheelbase give exactly its rear overhang: one default.
  j["vehicle"]["length"] = 4.9;
  j["vehicle"]["wheelbase"] = 3.0;
  EXPECT_EQ(problem_from_json(j, "u.json").problem.vehicle.rear_overhang, 0.9);
  EXPECT_EQ(planner::VehicleParams{}.rear_overhang, 0.9);
}

TEST(PlannerSettings, SolverOptionsRoundTripThroughTheProblemLogsJson) {
  planner::SolverOptions o;
  o.tol = 3e-6;
  o.print_level = 5;
  o.projection = planner::ProjectionMethod::kLinear;
  o.ipopt_options = {{"mu_oracle", "probing"}};
  const planner::SolverOptions r = options_from_json(options_to_json(o), "log.bin");
  PlannerSettings a, b;
  a.options = o;
  b.options = r;
  EXPECT_EQ(settings_json(a, kAll), settings_json(b, kAll));
  EXPECT_EQ(r.ipopt_options, o.ipopt_options);
  json j = options_to_json(o);
  j.erase("tol");
  EXPECT_THROW(options_from_json(j, "log.bin"), InputError);
}

}  // namespace
}  // namespace sim
