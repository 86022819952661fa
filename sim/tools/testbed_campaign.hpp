#pragma once
// The campaign side of the testbed executable: `testbed campaign`, `testbed merge`, the
// `--campaign FILE --id ID` form of `testbed run`, and the score every run writes.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace testbed {

struct CampaignArgs {
  std::string file, out, shard = "1/1";
  int jobs = 1;
  bool check_only = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* campaign = nullptr;
  CLI::App* merge = nullptr;
};

/// Registers `campaign` and `merge`.
void add_campaign_commands(CLI::App& app, CampaignArgs* args);

/// Runs the chosen campaign command; returns its exit code, or -1 if neither was chosen.
int run_campaign_command(const CampaignArgs& args);

/// The resolved scenario of run `id` of a campaign, written to a new temporary file whose path
/// is returned, and the campaign's iteration budget (0: wall clock). Throws sim::InputError.
std::string campaign_run_scenario(const std::string& campaign_file, const std::string& id,
                                  int* iteration_budget);

/// Measures a finished run's score (score.json in its folder). Returns false (and says why on
/// stderr) if it cannot.
bool write_score(const std::string& out_dir, const sim::Scenario& sc, const sim::RoadNetwork& net);

}  // namespace testbed
