#pragma once
/// @file aggregate.hpp
/// The statistics of a campaign folder, from its plan.json, its runs' record.json and
/// cycles.csv alone: `runs.csv` (a row per run), `summary.json` (per configuration: success rate
/// with its Wilson interval, failures by outcome, latency percentiles and deadline misses, the
/// iteration histogram, the planner failure rate per cycle, comfort, score, per scenario,
/// family and swept value; paired comparisons between configurations), and the reports.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sim::campaign {

/// One run of the plan, with what it produced (if it finished).
struct RunRow {
  nlohmann::json spec;                         ///< the plan's entry
  nlohmann::json record;                       ///< record.json, null while the run is missing
  std::vector<double> latency_ms, iterations;  ///< per cycle
  int failed_cycles = 0;                       ///< cycles whose status is not a plan
  std::string folder;                          ///< relative to the campaign folder
  bool finished() const { return !record.is_null(); }
  bool as_expected() const;
};

/// Reads plan.json and every finished run of a campaign folder. Throws std::runtime_error naming
/// the file when plan.json or a record is malformed.
std::vector<RunRow> collect_runs(const std::string& dir, nlohmann::json* plan);

/// The campaign's statistics (what summary.json holds).
nlohmann::json summarize(const nlohmann::json& plan, const std::vector<RunRow>& rows);

/// runs.csv: one row per run of the plan (missing runs have an empty outcome).
std::string runs_csv(const std::vector<RunRow>& rows);

/// The tables of the summary as Markdown (report.md; the terminal shows the first table).
std::string report_markdown(const nlohmann::json& summary, const std::vector<RunRow>& rows,
                            bool first_table_only = false);

/// report.html: one static page (no server, no network) with sortable tables, histograms and
/// plots, the paired comparison and the failed runs with their images. Writes its images into
/// `dir/report/`.
std::string report_html(const std::string& dir, const nlohmann::json& summary,
                        const std::vector<RunRow>& rows);

/// Collects, summarizes and writes runs.csv, summary.json, report.md and report.html into `dir`;
/// returns the summary.
nlohmann::json write_campaign_outputs(const std::string& dir);

}  // namespace sim::campaign
