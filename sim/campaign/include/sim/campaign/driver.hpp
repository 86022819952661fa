#pragma once
/// @file driver.hpp
/// Runs a campaign's runs, N at a time, each as its own `testbed run` process (libsumo holds one
/// simulation per process, and a run that crashes or hangs must not take the campaign with it).
///
/// The campaign folder: `plan.json` (every run of the campaign, in order, with its metadata),
/// `inputs/<id>/scenario.yaml` (the resolved scenario), `runs/<id>/` (a finished run: the run's
/// own files, `run.log`, and `record.json`, written before the folder is renamed into place, so a
/// run folder either is complete or does not exist), `runs/<id>.tmp/` while it runs.
/// Running again skips finished runs; a killed campaign loses only the runs in flight.

#include <string>
#include <vector>

#include "sim/campaign/campaign_file.hpp"
#include "sim/campaign/expand.hpp"

namespace sim::campaign {

struct DriverOptions {
  std::string out_dir;
  int jobs = 1;
  int shard_index = 0;  ///< 0-based: this process runs runs i with i % shard_count == index
  int shard_count = 1;
  std::string testbed_exe;         ///< the `testbed` executable that runs one scenario
  bool progress_in_place = false;  ///< one line updated in place (a terminal)
  /// Test-only fault injection: runs whose id contains `fault_match` get `--fault fault_kind`.
  std::string fault_match, fault_kind;
};

/// What the driver measured about itself.
struct DriverStats {
  int started = 0, skipped = 0, finished = 0, killed = 0, crashed = 0;
  double wall_s = 0;       ///< the whole driver call
  double run_proc_s = 0;   ///< sum over runs of their processes' lifetimes (start to reap)
  double aggregate_s = 0;  ///< writing runs.csv, summary.json and the reports
  /// Why the driver stopped early: a run that could not write its folder or refused its input
  /// (exit 2 without a summary: a full disk, say). Empty when it ran everything.
  std::string fatal;
};

/// The runs of this shard (in campaign order).
std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& all, int index, int count);

/// Runs what is missing of `runs` into options.out_dir and returns the driver's statistics.
/// Throws std::runtime_error if the folder cannot be claimed or written. Stops early (after
/// signalling the runs in flight) when `*stop` becomes true.
DriverStats run_campaign(const CampaignSpec& spec, const std::vector<RunSpec>& all,
                         const DriverOptions& options, const volatile bool* stop);

/// Writes plan.json for a campaign (all runs) and the shard this folder holds.
void write_plan(const std::string& dir, const CampaignSpec& spec, const std::vector<RunSpec>& all,
                int shard_index, int shard_count);

}  // namespace sim::campaign
