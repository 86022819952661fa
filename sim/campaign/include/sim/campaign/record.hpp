#pragma once
/// @file record.hpp
/// A finished campaign run's record (`runs/<id>/record.json`): what the campaign asked for (the
/// run's spec) and what happened (outcome, reason, the process's end, the run's summary figures
/// and score). The aggregate statistics are computed from records alone, plus cycles.csv.

#include <nlohmann/json.hpp>
#include <string>

#include "sim/campaign/expand.hpp"

namespace sim::campaign {

/// How a run's process ended.
struct ProcessEnd {
  bool exited = false;
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;  ///< killed by the driver at the run's wall-clock limit
  double seconds = 0;
  double limit_s = 0;  ///< the wall-clock limit it had
};

/// The spec's fields as JSON (what plan.json lists for each run).
nlohmann::json spec_json(const RunSpec& r);

/// The record of a run whose files are in `dir` (summary.json and score.json if it got there).
nlohmann::json make_record(const RunSpec& r, const std::string& dir, const ProcessEnd& end,
                           double wall_s);

/// True if the run in `dir` did not end with its expected outcome (or did not end at all).
bool run_failed(const std::string& dir, const RunSpec& r, const ProcessEnd& end);

/// Bytes of the files in a folder (recursively).
long long folder_bytes(const std::string& dir);

}  // namespace sim::campaign
