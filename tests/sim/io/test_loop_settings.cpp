// The loop settings' field table: every field in run.json's "loop", a round trip through it, and
// errors that name `loop.<field>` for values out of their range.

#include <gtest/gtest.h>

#include <set>

#include "sim/io/errors.hpp"
#include "sim/io/loop_settings.hpp"

namespace sim {
namespace {

LoopSettings non_defaults() {
  LoopSettings s;
  s.plan_period = 0.2;
  s.ego_step = 0.005;
  s.obstacle_margin = 0.45;
  s.squeeze_margin = 0.05;
  s.squeeze_speed = 2.0;
  s.squeeze_slack = 0.25;
  s.stuck_time = 7.5;
  s.max_failed_cycles = 3;
  s.goal_tolerance = 2.25;
  s.oncoming_terminal = 1.5;
  return s;
}

TEST(LoopSettings, TheTableHasEveryFieldOnceWithTheStructsDefault) {
  std::set<std::string> keys;
  for (const LoopField& f : loop_fields()) EXPECT_TRUE(keys.insert(f.key).second) << f.key;
  EXPECT_EQ(keys,
            (std::set<std::string>{"plan_period", "ego_step", "obstacle_margin", "squeeze_margin",
                                   "squeeze_speed", "squeeze_slack", "stuck_time",
                                   "max_failed_cycles", "goal_tolerance", "oncoming_terminal"}));
  const nlohmann::json j = loop_settings_json(LoopSettings{});
  EXPECT_EQ(j.at("plan_period"), 0.1);
  EXPECT_EQ(j.at("ego_step"), 0.01);
  EXPECT_EQ(j.at("obstacle_margin"), 0.3);
  EXPECT_EQ(j.at("squeeze_margin"), 0.1);
  EXPECT_EQ(j.at("squeeze_speed"), 5.0);
  EXPECT_EQ(j.at("squeeze_slack"), 0.5);
  EXPECT_EQ(j.at("stuck_time"), 10.0);
  EXPECT_EQ(j.at("max_failed_cycles"), 10);
  EXPECT_TRUE(j.at("max_failed_cycles").is_number_integer());
  EXPECT_EQ(j.at("goal_tolerance"), 1.0);
  EXPECT_EQ(j.at("oncoming_terminal"), 0.0);
  // Each default lies in its own range.
  for (const LoopField& f : loop_fields())
    EXPECT_EQ(f.check(LoopSettings{}, f.get(LoopSettings{})), "") << f.key;
}

TEST(LoopSettings, RoundTripThroughJson) {
  const LoopSettings s = non_defaults();
  const nlohmann::json j = loop_settings_json(s);
  EXPECT_EQ(j.size(), loop_fields().size());
  const LoopSettings back = loop_settings_from_json(j, "run.json");
  EXPECT_EQ(back.plan_period, 0.2);
  EXPECT_EQ(back.ego_step, 0.005);
  EXPECT_EQ(back.obstacle_margin, 0.45);
  EXPECT_EQ(back.squeeze_margin, 0.05);
  EXPECT_EQ(back.squeeze_speed, 2.0);
  EXPECT_EQ(back.squeeze_slack, 0.25);
  EXPECT_EQ(back.stuck_time, 7.5);
  EXPECT_EQ(back.max_failed_cycles, 3);
  EXPECT_EQ(back.goal_tolerance, 2.25);
  EXPECT_EQ(back.oncoming_terminal, 1.5);
  EXPECT_EQ(loop_settings_json(back), j);
  // Absent fields keep their defaults.
  EXPECT_EQ(loop_settings_from_json(nlohmann::json::object(), "f").stuck_time, 10.0);
}

std::pair<std::string, std::string> error_of(const nlohmann::json& j) {
  try {
    loop_settings_from_json(j, "run.json");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

TEST(LoopSettings, BadValuesAreErrorsNamingTheField) {
  using J = nlohmann::json;
  auto [field, what] = error_of(J{{"plan_period", 0.0}});
  EXPECT_EQ(field, "loop.plan_period");
  EXPECT_NE(what.find("expected a number in [0.02, 1] s, got 0"), std::string::npos) << what;
  // stuck_time's range is open at 0.
  std::tie(field, what) = error_of(J{{"stuck_time", 0.0}});
  EXPECT_EQ(field, "loop.stuck_time");
  EXPECT_NE(what.find("(0, 3600] s"), std::string::npos) << what;
  // ego_step at most plan_period.
  std::tie(field, what) = error_of(J{{"plan_period", 0.05}, {"ego_step", 0.06}});
  EXPECT_EQ(field, "loop.ego_step");
  EXPECT_NE(what.find("[0.001, 0.05] s (at most loop.plan_period)"), std::string::npos) << what;
  EXPECT_NO_THROW(loop_settings_from_json(J{{"plan_period", 0.05}, {"ego_step", 0.05}}, "f"));
  std::tie(field, what) = error_of(J{{"max_failed_cycles", 2.5}});
  EXPECT_EQ(field, "loop.max_failed_cycles");
  EXPECT_NE(what.find("expected an integer"), std::string::npos) << what;
  EXPECT_EQ(error_of(J{{"goal_tolerance", "far"}}).first, "loop.goal_tolerance");
  EXPECT_EQ(error_of(J{{"obstacle_margin", 2.5}}).first, "loop.obstacle_margin");
  EXPECT_EQ(error_of(J{{"stuck", 1.0}}).first, "loop.stuck");
  EXPECT_EQ(error_of(J::array()).first, "loop");
}

}  // namespace
}  // namespace sim
