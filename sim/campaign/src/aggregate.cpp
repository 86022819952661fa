#include "sim/campaign/aggregate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/campaign/files.hpp"
#include "sim/campaign/stats.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// solve_ms and iterations of every cycle (cycles.csv's columns found by name).
void read_cycles(const std::string& file, RunRow* row) {
  std::ifstream in(file);
  if (!in) return;
  std::string line;
  if (!std::getline(in, line)) return;
  const auto header = split(line);
  int ms = -1, it = -1;
  for (size_t k = 0; k < header.size(); ++k) {
    if (header[k] == "solve_ms") ms = static_cast<int>(k);
    if (header[k] == "iterations") it = static_cast<int>(k);
  }
  if (ms < 0 || it < 0) throw std::runtime_error(file + ": no solve_ms or iterations column");
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    const auto c = split(line);
    // A run that crashed can leave its last line cut short: that cycle did not finish.
    if (c.size() < header.size() && in.peek() == std::char_traits<char>::eof()) break;
    if (c.size() < header.size())
      throw std::runtime_error(file + ": line " + std::to_string(n) + ": too few columns");
    try {
      row->latency_ms.push_back(std::stod(c[ms]));
      row->iterations.push_back(std::stod(c[it]));
    } catch (const std::exception&) {
      throw std::runtime_error(file + ": line " + std::to_string(n) + ": expected numbers");
    }
  }
}

double num(const nlohmann::json& j, const char* k, double fallback = 0.0) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : fallback;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

// The figures of one group of runs (a configuration, or a scenario within it).
struct Group {
  int runs = 0, finished = 0, ok = 0, cycles = 0, failed_cycles = 0, comfortable = 0;
  std::map<std::string, int> outcomes;
  double score_sum = 0;
  std::map<std::string, double> sub_sum;
  std::vector<double> latency, iterations;
  std::map<std::string, double> comfort_max;

  void add(const RunRow& r) {
    ++runs;
    if (!r.finished()) return;
    ++finished;
    const auto& rec = r.record;
    ok += r.as_expected();
    ++outcomes[rec.value("outcome", "error")];
    score_sum += num(rec, "score");
    if (rec.contains("sub_scores"))
      for (auto it = rec["sub_scores"].begin(); it != rec["sub_scores"].end(); ++it)
        sub_sum[it.key()] += it.value().is_number() ? it.value().get<double>() : 0.0;
    if (rec.contains("sub_scores") && num(rec["sub_scores"], "comfort") >= 1.0) ++comfortable;
    if (rec.contains("score_metrics"))
      for (const char* k :
           {"lat_acc_max", "jerk_max", "yaw_rate_max", "yaw_acc_max", "lon_acc_max"})
        comfort_max[k] = std::max(comfort_max[k], num(rec["score_metrics"], k));
    if (rec.contains("score_metrics"))
      comfort_max["lon_acc_min"] =
          std::min(comfort_max["lon_acc_min"], num(rec["score_metrics"], "lon_acc_min"));
    cycles += static_cast<int>(num(rec, "cycles"));
    failed_cycles += static_cast<int>(num(rec, "planner_failed_cycles"));
    latency.insert(latency.end(), r.latency_ms.begin(), r.latency_ms.end());
    iterations.insert(iterations.end(), r.iterations.begin(), r.iterations.end());
  }

  nlohmann::json brief() const {
    const auto w = wilson95(ok, finished);
    return {{"runs", runs},
            {"finished", finished},
            {"successes", ok},
            {"success_rate",
             finished ? nlohmann::json(double(ok) / finished) : nlohmann::json(nullptr)},
            {"success_wilson95", {w.first, w.second}},
            {"score", finished ? nlohmann::json(score_sum / finished) : nlohmann::json(nullptr)}};
  }

  nlohmann::json full() const {
    nlohmann::json j = brief();
    nlohmann::json fails = nlohmann::json::object(), outs = nlohmann::json::object();
    for (const auto& [k, v] : outcomes) outs[k] = v;
    j["outcomes"] = outs;
    j["failures"] = finished - ok;
    nlohmann::json subs = nlohmann::json::object();
    for (const auto& [k, v] : sub_sum) subs[k] = finished ? v / finished : 0.0;
    j["sub_scores"] = subs;
    j["cycles"] = cycles;
    j["planner_failed_cycles"] = failed_cycles;
    j["planner_failure_rate_per_cycle"] = cycles ? double(failed_cycles) / cycles : 0.0;
    j["latency_ms"] = {{"p50", finite_or_null(percentile(latency, 50))},
                       {"p90", finite_or_null(percentile(latency, 90))},
                       {"p99", finite_or_null(percentile(latency, 99))},
                       {"max", finite_or_null(percentile(latency, 100))}};
    int over50 = 0, over100 = 0, le3 = 0;
    for (double v : latency) over50 += v > 50.0, over100 += v > 100.0;
    for (double v : iterations) le3 += v <= 3.0;
    j["deadline_misses"] = {{"over_50ms", over50}, {"over_100ms", over100}};
    j["iterations"] = {{"p50", finite_or_null(percentile(iterations, 50))},
                       {"max", finite_or_null(percentile(iterations, 100))},
                       {"le3_share", iterations.empty() ? 0.0 : double(le3) / iterations.size()},
                       {"histogram_bins", "0,1,...,29,>=30"},
                       {"histogram", histogram(iterations, 0, 31, 31)}};
    nlohmann::json comfort = {
        {"runs_within_all_limits", comfortable},
        {"share_within_all_limits", finished ? double(comfortable) / finished : 0.0}};
    for (const auto& [k, v] : comfort_max) comfort["worst_" + k] = v;
    j["comfort"] = comfort;
    return j;
  }
};

std::string params_text(const nlohmann::json& p) {
  std::string s;
  for (auto it = p.begin(); it != p.end(); ++it)
    s += (s.empty() ? "" : ";") + it.key() + "=" + it.value().get<std::string>();
  return s;
}

nlohmann::json config_summary(const std::string& cfg, const std::vector<RunRow>& rows) {
  Group all;
  std::map<std::string, Group> per_scenario, per_family;
  std::map<std::string, std::map<std::string, Group>> per_param;
  for (const auto& r : rows) {
    if (r.spec.value("config", "") != cfg) continue;
    all.add(r);
    // A family's draws are each their own scenario: they count in their family's row only.
    if (r.spec.value("family", "").empty())
      per_scenario[r.spec.value("scenario", "")].add(r);
    else
      per_family[r.spec.value("family", "")].add(r);
    for (auto it = r.spec["params"].begin(); it != r.spec["params"].end(); ++it)
      per_param[it.key()][it.value().get<std::string>()].add(r);
  }
  nlohmann::json j = all.full();
  j["per_scenario"] = nlohmann::json::object();
  for (const auto& [k, g] : per_scenario) j["per_scenario"][k] = g.brief();
  j["per_family"] = nlohmann::json::object();
  for (const auto& [k, g] : per_family) j["per_family"][k] = g.full();
  j["per_parameter"] = nlohmann::json::object();
  for (const auto& [p, vals] : per_param)
    for (const auto& [v, g] : vals) j["per_parameter"][p][v] = g.brief();
  return j;
}

// Paired comparison of two configurations on the cases both ran.
nlohmann::json compare(const std::string& a, const std::string& b,
                       const std::vector<RunRow>& rows) {
  std::map<std::string, const RunRow*> ra, rb;
  for (const auto& r : rows) {
    if (!r.finished()) continue;
    if (r.spec["config"] == a) ra[r.spec["case_id"]] = &r;
    if (r.spec["config"] == b) rb[r.spec["case_id"]] = &r;
  }
  int pairs = 0, only_a = 0, only_b = 0;
  std::vector<double> ratios;
  for (const auto& [id, x] : ra) {
    auto it = rb.find(id);
    if (it == rb.end()) continue;
    ++pairs;
    const bool sa = x->as_expected(), sb = it->second->as_expected();
    only_a += sa && !sb;
    only_b += sb && !sa;
    const double la = percentile(x->latency_ms, 50), lb = percentile(it->second->latency_ms, 50);
    if (sa && sb && la > 0 && std::isfinite(lb)) ratios.push_back(lb / la);
  }
  return {{"a", a},
          {"b", b},
          {"pairs", pairs},
          {"only_a_succeeded", only_a},
          {"only_b_succeeded", only_b},
          {"mcnemar_p", mcnemar_exact_p(only_a, only_b)},
          {"latency_ratio_b_over_a_p50", finite_or_null(percentile(ratios, 50))},
          {"latency_ratio_pairs", ratios.size()}};
}

}  // namespace

bool RunRow::as_expected() const {
  return finished() && record.value("outcome", "") == spec.value("expect", "success");
}

std::vector<RunRow> collect_runs(const std::string& dir, nlohmann::json* plan) {
  *plan = read_json(dir + "/plan.json");
  if (!plan->contains("runs") || !(*plan)["runs"].is_array())
    throw std::runtime_error(dir + "/plan.json: runs: expected a list");
  std::vector<RunRow> rows;
  for (const auto& spec : (*plan)["runs"]) {
    RunRow row;
    row.spec = spec;
    row.folder = "runs/" + spec.value("id", "");
    const std::string f = dir + "/" + row.folder;
    if (fs::exists(f + "/record.json")) {
      row.record = read_json(f + "/record.json");
      if (row.record.value("id", "") != spec.value("id", ""))
        throw std::runtime_error(f + "/record.json: id: not the run of this folder");
      read_cycles(f + "/cycles.csv", &row);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json summarize(const nlohmann::json& plan, const std::vector<RunRow>& rows) {
  nlohmann::json s;
  s["campaign"] = plan.value("campaign", "");
  s["campaign_hash"] = plan.value("campaign_hash", "");
  s["timing"] = plan.value("timing", "");
  s["iteration_budget"] = plan.value("iteration_budget", 0);
  std::vector<std::string> configs;
  std::set<std::string> revisions;
  int finished = 0;
  long long bytes = 0;
  int cutoff = 0;
  for (const auto& r : rows) {
    const std::string c = r.spec.value("config", "");
    if (std::find(configs.begin(), configs.end(), c) == configs.end()) configs.push_back(c);
    if (!r.finished()) continue;
    ++finished;
    bytes += static_cast<long long>(num(r.record, "disk_bytes"));
    cutoff += static_cast<int>(num(r.record, "time_cutoff_cycles"));
    if (r.record.contains("git_revision"))
      revisions.insert(r.record["git_revision"].get<std::string>());
  }
  s["runs_total"] = rows.size();
  s["runs_finished"] = finished;
  s["runs_missing"] = static_cast<int>(rows.size()) - finished;
  s["time_cutoff_cycles"] = cutoff;
  s["disk_bytes_per_run_mean"] = finished ? double(bytes) / finished : 0.0;
  s["git_revisions"] = revisions;
  for (const auto& c : configs) s["configurations"][c] = config_summary(c, rows);
  s["comparisons"] = nlohmann::json::array();
  for (size_t i = 0; i < configs.size(); ++i)
    for (size_t k = i + 1; k < configs.size(); ++k)
      s["comparisons"].push_back(compare(configs[i], configs[k], rows));
  return s;
}

std::string runs_csv(const std::vector<RunRow>& rows) {
  std::ostringstream os;
  os << std::setprecision(10);
  os << "id,case_id,scenario,map,family,params,seed,config,expect,outcome,reason,sim_time_s,"
        "cycles,failed_cycles,cutoff_cycles,latency_p50_ms,latency_p99_ms,latency_max_ms,"
        "iterations_p50,iterations_max,min_clearance_parked_m,min_clearance_traffic_m,"
        "max_abs_a,max_abs_j,max_lat_acc,score,progress,ttc_within_bound,speed_limit,comfort,"
        "folder\n";
  auto clean = [](std::string s) {
    for (char& c : s)
      if (c == ',' || c == '\n' || c == '"') c = ';';
    return s;
  };
  auto val = [](const nlohmann::json& j) -> std::string {
    if (j.is_null()) return "";
    if (j.is_number()) {
      std::ostringstream v;
      v << std::setprecision(10) << j.get<double>();
      return v.str();
    }
    return j.is_string() ? j.get<std::string>() : j.dump();
  };
  for (const auto& r : rows) {
    const auto& s = r.spec;
    const auto& rec = r.record.is_null() ? nlohmann::json::object() : r.record;
    auto at = [&](const char* a, const char* b = nullptr) -> nlohmann::json {
      if (!rec.contains(a)) return nullptr;
      if (!b) return rec[a];
      return rec[a].contains(b) ? rec[a][b] : nlohmann::json(nullptr);
    };
    os << s.value("id", "") << ',' << s.value("case_id", "") << ',' << s.value("scenario", "")
       << ',' << s.value("map", "") << ',' << s.value("family", "") << ','
       << clean(params_text(s["params"])) << ',' << s.value("seed", 0) << ','
       << s.value("config", "") << ',' << s.value("expect", "") << ',' << val(at("outcome")) << ','
       << clean(val(at("reason"))) << ',' << val(at("sim_time_s")) << ',' << val(at("cycles"))
       << ',' << val(at("planner_failed_cycles")) << ',' << val(at("time_cutoff_cycles")) << ','
       << val(at("latency_ms", "p50")) << ',' << val(at("latency_ms", "p99")) << ','
       << val(at("latency_ms", "max")) << ',' << val(at("iterations", "p50")) << ','
       << val(at("iterations", "max")) << ',' << val(at("min_clearance_m", "parked")) << ','
       << val(at("min_clearance_m", "traffic")) << ',' << val(at("comfort", "max_abs_a")) << ','
       << val(at("comfort", "max_abs_j")) << ',' << val(at("comfort", "max_lat_acc")) << ','
       << val(at("score")) << ',' << val(at("sub_scores", "progress")) << ','
       << val(at("sub_scores", "ttc_within_bound")) << ',' << val(at("sub_scores", "speed_limit"))
       << ',' << val(at("sub_scores", "comfort")) << ',' << r.folder << '\n';
  }
  return os.str();
}

nlohmann::json write_campaign_outputs(const std::string& dir) {
  nlohmann::json plan;
  const std::vector<RunRow> rows = collect_runs(dir, &plan);
  const nlohmann::json summary = summarize(plan, rows);
  write_atomic(dir + "/runs.csv", runs_csv(rows));
  write_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  write_atomic(dir + "/report.md", report_markdown(summary, rows));
  write_atomic(dir + "/report.html", report_html(dir, summary, rows));
  return summary;
}

}  // namespace sim::campaign
