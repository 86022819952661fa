#include "sim/campaign/record.hpp"

#include <signal.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/campaign/files.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;

// The outcome and reason when the run's own summary does not say (or must not be believed).
void process_outcome(const ProcessEnd& end, const std::string& log, nlohmann::json* rec) {
  (*rec)["outcome"] = "error";
  if (end.timed_out) {
    std::ostringstream os;
    os << "timeout: over the campaign's run_timeout_s of " << end.limit_s << " s (killed after "
       << static_cast<int>(end.seconds) << " s)";
    (*rec)["reason"] = os.str();
  } else if (end.signal != 0) {
    (*rec)["reason"] =
        "crashed: signal " + std::to_string(end.signal) + " (" + ::strsignal(end.signal) + ")";
  } else {
    (*rec)["reason"] = "exit code " + std::to_string(end.exit_code) + ": " + last_line(log);
  }
}

void copy_summary(const nlohmann::json& s, nlohmann::json* rec) {
  (*rec)["outcome"] = s.value("outcome", "error");
  (*rec)["reason"] = s.value("reason", "");
  for (const char* k :
       {"sim_time_s", "cycles", "planner_failed_cycles", "time_cutoff_cycles", "realtime_factor",
        "latency_ms", "iterations", "min_clearance_m", "comfort", "reproducible", "time_split_ms"})
    if (s.contains(k)) (*rec)[k] = s[k];
}

}  // namespace

nlohmann::json spec_json(const RunSpec& r) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [k, v] : r.params) params[k] = v;
  return {{"id", r.id},         {"case_id", r.case_id}, {"scenario", r.scenario},
          {"source", r.source}, {"family", r.family},   {"map", r.map},
          {"params", params},   {"seed", r.seed},       {"config", r.config},
          {"expect", r.expect}};
}

nlohmann::json make_record(const RunSpec& r, const std::string& dir, const ProcessEnd& end,
                           double wall_s) {
  nlohmann::json rec = spec_json(r);
  rec["process"] = {{"exit_code", end.exit_code},
                    {"signal", end.signal},
                    {"timed_out", end.timed_out},
                    {"seconds", end.seconds}};
  rec["wall_s"] = wall_s;
  bool have_summary = false;
  if (!end.timed_out && end.signal == 0 && fs::exists(dir + "/summary.json")) {
    try {
      copy_summary(read_json(dir + "/summary.json"), &rec);
      have_summary = true;
    } catch (const std::exception&) {
    }
  }
  const std::string log =
      fs::exists(dir + "/run.log")
          ? dir + "/run.log"
          : fs::path(dir).parent_path().parent_path().string() + "/logs/" + r.id + ".log";
  if (!have_summary) process_outcome(end, log, &rec);
  if (fs::exists(dir + "/run.json")) {
    try {
      rec["git_revision"] = read_json(dir + "/run.json").value("git_revision", "");
    } catch (const std::exception&) {
    }
  }
  rec["score"] = 0.0;
  if (have_summary && fs::exists(dir + "/score.json")) {
    try {
      const auto sc = read_json(dir + "/score.json");
      rec["score"] = sc.value("score", 0.0);
      rec["sub_scores"] = sc["sub_scores"];
      rec["multipliers"] = sc["multipliers"];
      rec["score_metrics"] = sc["metrics"];
    } catch (const std::exception&) {
    }
  }
  return rec;
}

bool run_failed(const std::string& dir, const RunSpec& r, const ProcessEnd& end) {
  if (end.timed_out || end.signal != 0) return true;
  try {
    return read_json(dir + "/summary.json").value("outcome", "error") != r.expect;
  } catch (const std::exception&) {
    return true;
  }
}

long long folder_bytes(const std::string& dir) {
  long long n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += static_cast<long long>(e.file_size());
  return n;
}

}  // namespace sim::campaign
