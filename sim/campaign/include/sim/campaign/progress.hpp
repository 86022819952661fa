#pragma once
/// @file progress.hpp
/// The campaign's progress line: runs done of total, successes, failures by outcome, elapsed
/// time and an estimate of what is left. On a terminal one line is rewritten in place; otherwise
/// (a log, Slurm) one plain line per finished run.

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "sim/campaign/expand.hpp"

namespace sim::campaign {

class Progress {
 public:
  Progress(int total, bool in_place, std::ostream& out);
  /// Counts the runs of `runs` already finished in `dir` (a resumed campaign).
  void count_existing(const std::string& dir, const std::vector<RunSpec>& runs);
  /// A run has finished: count it and show the line.
  void add(const nlohmann::json& record);
  void finish();
  /// The line as shown (for tests).
  std::string line() const;

 private:
  int total_, done_ = 0, resumed_ = 0, success_ = 0;
  std::map<std::string, int> failures_;
  bool in_place_;
  std::ostream& out_;
  std::chrono::steady_clock::time_point t0_;
  std::string last_id_, last_outcome_;
};

}  // namespace sim::campaign
