// The campaign's statistics from hand-made run rows (no runs executed).
#include <gtest/gtest.h>

#include "sim/campaign/aggregate.hpp"

namespace {

using nlohmann::json;
namespace sc = sim::campaign;

sc::RunRow family_run(int seed, const std::string& outcome) {
  sc::RunRow r;
  r.spec = {{"id", "fam-" + std::to_string(seed) + ".default.0"},
            {"case_id", "fam-" + std::to_string(seed)},
            {"scenario", "fam-" + std::to_string(seed)},
            {"family", "fam"},
            {"seed", seed},
            {"config", "default"},
            {"expect", "success"},
            {"params", json::object()}};
  r.record = {{"outcome", outcome}, {"expect", "success"}, {"cycles", 10}};
  r.latency_ms = {1.0, 2.0, 3.0};
  r.iterations = {2.0, 3.0, 4.0};
  r.folder = "runs/" + r.spec["id"].get<std::string>();
  return r;
}

// A campaign of family draws only (no scenario files): the summary has an empty per-scenario
// table and the family's row, and the reports are written (this used to throw).
TEST(Aggregate, FamilyOnlyCampaignHasAFamilyRowAndNoScenarioRows) {
  const json plan = {{"name", "fam_only"}, {"timing", "iteration_budget"}};
  const std::vector<sc::RunRow> rows = {family_run(1, "success"), family_run(2, "stuck"),
                                        family_run(3, "success")};
  const json s = sc::summarize(plan, rows);
  const json& c = s["configurations"]["default"];
  ASSERT_TRUE(c["per_scenario"].is_object());
  EXPECT_TRUE(c["per_scenario"].empty());
  ASSERT_TRUE(c["per_family"].contains("fam"));
  EXPECT_EQ(c["per_family"]["fam"]["finished"].get<int>(), 3);
  EXPECT_NEAR(c["per_family"]["fam"]["success_rate"].get<double>(), 2.0 / 3.0, 1e-12);
  std::string md;
  ASSERT_NO_THROW(md = sc::report_markdown(s, rows));
  EXPECT_NE(md.find("| default | family | fam | 3 | 66.7 %"), std::string::npos) << md;
}

}  // namespace
