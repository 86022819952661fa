// Campaign files: what they expand to, stable ids, and every kind of bad entry naming the file
// and the entry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "sim/campaign/campaign_file.hpp"
#include "sim/campaign/expand.hpp"
#include "sim/io/errors.hpp"

namespace fs = std::filesystem;
namespace sc = sim::campaign;

namespace {

const std::string kData = TESTBED_DATA "/campaign";

// A campaign file next to the test scenarios (so that their relative paths hold).
std::string write_campaign(const std::string& name, const std::string& text) {
  const std::string p = kData + "/.test_" + name + ".yaml";
  std::ofstream(p) << text;
  return p;
}

struct Removed {
  std::string p;
  ~Removed() { fs::remove(p); }
};

std::string error_of(const std::string& text) {
  const std::string f = write_campaign("bad", text);
  Removed r{f};
  try {
    sc::expand_campaign(sc::load_campaign(f));
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CampaignFile, ExpandsSweepsSeedsAndConfigurations) {
  const auto spec = sc::load_campaign(kData + "/tiny.yaml");
  const auto runs = sc::expand_campaign(spec);
  ASSERT_EQ(runs.size(), 6u);  // (2 swept values + 1) x 2 configurations
  std::set<std::string> ids, cases;
  for (const auto& r : runs) {
    ids.insert(r.id);
    cases.insert(r.case_id);
  }
  EXPECT_EQ(ids.size(), 6u);
  EXPECT_EQ(cases.size(), 3u);  // each case under both configurations
  EXPECT_EQ(runs[0].params.at(0).first, "ego.target_speed");
  EXPECT_EQ(runs[0].params.at(0).second, "8");
  EXPECT_EQ(runs[0].case_id, runs[1].case_id);
  EXPECT_EQ(runs[1].config, "no_warm_start");
  EXPECT_NE(runs[1].document.find("warm_start: false"), std::string::npos);
  EXPECT_NE(runs[0].document.find("target_speed: 8"), std::string::npos);
  EXPECT_EQ(runs[4].expect, "stuck");
}

TEST(CampaignFile, IdsAreStableAndFollowTheContent) {
  const auto a = sc::expand_campaign(sc::load_campaign(kData + "/tiny.yaml"));
  const auto b = sc::expand_campaign(sc::load_campaign(kData + "/tiny.yaml"));
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].id, b[i].id);
  // Changing one swept value changes exactly the ids of that value.
  const std::string f = write_campaign("changed", R"(name: tiny
scenarios:
  - files: short_pass.yaml
    sweep:
      ego.target_speed: [8, 11]
  - files: short_blocked.yaml
configurations:
  default: {}
  no_warm_start: {warm_start: false}
run_timeout_s: 120
)");
  Removed r{f};
  const auto c = sc::expand_campaign(sc::load_campaign(f));
  ASSERT_EQ(c.size(), a.size());
  int same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i].id == c[i].id;
  EXPECT_EQ(same, 4);
  EXPECT_NE(a[2].id, c[2].id);
  EXPECT_NE(a[3].id, c[3].id);
}

TEST(CampaignFile, RangesAndZip) {
  const std::string f = write_campaign("range", R"(scenarios:
  - files: short_pass.yaml
    sweep:
      parked[0].lat: {from: -1.0, to: 0.0, step: 0.25}
      ego.target_speed: [6, 7, 8, 9, 10]
    combine: zip
    seeds: [3, 4]
)");
  Removed r{f};
  const auto runs = sc::expand_campaign(sc::load_campaign(f));
  ASSERT_EQ(runs.size(), 10u);  // 5 zipped pairs x 2 seeds
  EXPECT_EQ(runs[0].params[0].second, "-1");
  EXPECT_EQ(runs[0].params[1].second, "6");
  EXPECT_EQ(runs[0].seed, 3u);
  EXPECT_EQ(runs[1].seed, 4u);
  EXPECT_EQ(runs[8].params[0].second, "0");
  EXPECT_EQ(runs[8].params[1].second, "10");
  EXPECT_NE(runs[2].document.find("lat: -0.75"), std::string::npos);
}

TEST(CampaignFile, ScenarioTextPointsAtTheMapFromWhereItIsWritten) {
  const auto runs = sc::expand_campaign(sc::load_campaign(kData + "/tiny.yaml"));
  const std::string file = kData + "/sub/dir/scenario.yaml";
  const std::string text = sc::scenario_text(runs[0], file);
  const std::string rel = "map: ../../../../../maps/straight_2lane.net.xml";
  EXPECT_NE(text.find(rel), std::string::npos) << text;
}

TEST(CampaignFile, SetPath) {
  YAML::Node doc = YAML::Load("a: {b: [ {c: 1}, {c: 2} ]}\nd: 3\n");
  sc::set_path(doc, "a.b[1].c", YAML::Node(5));
  EXPECT_EQ(doc["a"]["b"][1]["c"].as<int>(), 5);
  EXPECT_EQ(doc["a"]["b"][0]["c"].as<int>(), 1);
  EXPECT_EQ(doc["d"].as<int>(), 3);
  sc::set_path(doc, "d", YAML::Node(4));
  EXPECT_EQ(doc["d"].as<int>(), 4);
  EXPECT_EQ(doc["a"]["b"].size(), 2u);
  EXPECT_THROW(sc::set_path(doc, "a.b[2].c", YAML::Node(1)), std::invalid_argument);
  EXPECT_THROW(sc::set_path(doc, "x.y", YAML::Node(1)), std::invalid_argument);
  EXPECT_THROW(sc::set_path(doc, "d.e", YAML::Node(1)), std::invalid_argument);
}

TEST(CampaignFile, BadEntriesNameTheFileAndEntry) {
  const std::string head = "scenarios:\n  - files: short_pass.yaml\n";
  auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  std::string e = error_of(head + "colour: red\n");
  EXPECT_TRUE(has(e, ".test_bad.yaml: colour: unknown key")) << e;
  e = error_of(head + "    sweep: {ego.target_spede: [1, 2]}\n");
  EXPECT_TRUE(has(e, "scenarios[0]") && has(e, "target_spede")) << e;
  e = error_of(head + "    sweep:\n      parked[3].lat: [0]\n");
  EXPECT_TRUE(has(e, "scenarios[0].sweep.parked[3].lat: unknown parameter path")) << e;
  e = error_of(head + "    sweep: {ego.target_speed: []}\n");
  EXPECT_TRUE(has(e, "scenarios[0].sweep.ego.target_speed: expected a non-empty list")) << e;
  e = error_of("scenarios:\n  - files: nothing_here_*.yaml\n");
  EXPECT_TRUE(has(e, "scenarios[0].files: 'nothing_here_*.yaml' matches no file")) << e;
  e = error_of(head + "configurations: {fast: {warp_drive: true}}\n");
  EXPECT_TRUE(has(e, "configuration fast") && has(e, "warp_drive")) << e;
  e = error_of(head + "    sweep: {ego.target_speed: [fast]}\n");
  EXPECT_TRUE(has(e, "scenarios[0]") && has(e, "target_speed")) << e;
  e = error_of(head +
               "    sweep:\n      ego.target_speed: [8, 9]\n      parked[0].lat: [0]\n"
               "    combine: zip\n");
  EXPECT_TRUE(has(e, "zip needs lists of equal length")) << e;
  e = error_of(head + "    seeds: [1, 1]\n");
  EXPECT_TRUE(has(e, "scenarios[0].seeds: seed 1 twice")) << e;
  e = error_of(head + "iteration_budget: .nan\n");
  EXPECT_TRUE(has(e, "iteration_budget: expected a number in [1, 3000]")) << e;
  e = error_of("name: x\n");
  EXPECT_TRUE(has(e, "neither scenarios nor families")) << e;
  e = error_of(head + "    sweep: {ego.target_speed: {from: 1, to: 1e9, step: 1e-6}}\n");
  EXPECT_TRUE(has(e, "more than 10000 values")) << e;
  e = error_of("scenarios:\n  - files: short_pass.yaml\n  - files: short_pass.yaml\n");
  EXPECT_TRUE(has(e, "duplicate")) << e;
}

// The campaign file is read by the scenario files' reader (sim/io/yaml_reader.hpp): a key given
// twice is an error naming the file and the key, at the top level, inside an entry, among the
// sweep paths, the configurations and a family given inline.
TEST(CampaignFile, DuplicateKeysNameTheFileAndKey) {
  const std::string head = "scenarios:\n  - files: short_pass.yaml\n";
  auto rejected = [](const std::string& text, const std::string& field) {
    const std::string f = write_campaign("dup", text);
    Removed r{f};
    try {
      sc::load_campaign(f);
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.file(), f);
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(std::string(e.what()), f + ": " + field + ": duplicate key");
      return;
    }
    ADD_FAILURE() << "accepted a duplicate " << field << ":\n" << text;
  };
  rejected(head + "run_timeout_s: 60\nrun_timeout_s: 120\n", "run_timeout_s");
  rejected("scenarios:\n  - files: short_pass.yaml\n    seeds: 2\n    seeds: 3\n",
           "scenarios[0].seeds");
  rejected(head + "    sweep:\n      ego.target_speed: [8]\n      ego.target_speed: [9]\n",
           "scenarios[0].sweep.ego.target_speed");
  rejected(head + "configurations:\n  fast: {}\n  fast: {warm_start: false}\n",
           "configurations.fast");
  rejected(
      "families:\n  - seeds: 1\n    family:\n      map: ../../../maps/straight_2lane.net.xml\n"
      "      route_length: 100\n      route_length: 200\n",
      "families[0].family.route_length");
  // The same file without the second key is accepted.
  const std::string ok = write_campaign("dup_ok", head + "run_timeout_s: 60\n");
  Removed r{ok};
  EXPECT_EQ(sc::load_campaign(ok).run_timeout_s, 60);
}
