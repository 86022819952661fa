#include <iomanip>
#include <sstream>

#include "sim/campaign/aggregate.hpp"

namespace sim::campaign {
namespace {

std::string fmt(const nlohmann::json& v, int prec) {
  if (!v.is_number()) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v.get<double>();
  return os.str();
}

std::string pct(const nlohmann::json& v) {
  return v.is_number() ? fmt(nlohmann::json(100.0 * v.get<double>()), 1) + " %" : "-";
}

std::string failures_text(const nlohmann::json& c) {
  std::string s;
  for (auto it = c["outcomes"].begin(); it != c["outcomes"].end(); ++it)
    s += (s.empty() ? "" : ", ") + it.key() + " " + std::to_string(it.value().get<int>());
  return s.empty() ? "-" : s;
}

}  // namespace

std::string report_markdown(const nlohmann::json& s, const std::vector<RunRow>& rows,
                            bool first_only) {
  std::ostringstream md;
  md << "| configuration | runs | success rate [95 % Wilson] | outcomes | score | latency p50 / "
        "p90 / p99 / max ms | > 50 / > 100 ms | iterations p50 / max | <= 3 it | failed cycles |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it) {
    const auto& c = it.value();
    md << "| " << it.key() << " | " << c["finished"] << " / " << c["runs"] << " | "
       << pct(c["success_rate"]) << " [" << pct(c["success_wilson95"][0]) << ", "
       << pct(c["success_wilson95"][1]) << "] | " << failures_text(c) << " | " << fmt(c["score"], 3)
       << " | " << fmt(c["latency_ms"]["p50"], 2) << " / " << fmt(c["latency_ms"]["p90"], 2)
       << " / " << fmt(c["latency_ms"]["p99"], 2) << " / " << fmt(c["latency_ms"]["max"], 1)
       << " | " << c["deadline_misses"]["over_50ms"] << " / " << c["deadline_misses"]["over_100ms"]
       << " | " << fmt(c["iterations"]["p50"], 0) << " / " << fmt(c["iterations"]["max"], 0)
       << " | " << pct(c["iterations"]["le3_share"]) << " | "
       << pct(c["planner_failure_rate_per_cycle"]) << " |\n";
  }
  md << "\n" << s["runs_finished"] << " of " << s["runs_total"] << " runs finished";
  if (s["time_cutoff_cycles"].get<int>() > 0)
    md << "; " << s["time_cutoff_cycles"] << " cycles cut off by the wall clock";
  md << ".\n";
  if (first_only) return md.str();
  md << "\n## Per scenario\n\n| configuration | scenario | runs | success rate | score |\n"
     << "|---|---|---|---|---|\n";
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it)
    for (auto sc = it.value()["per_scenario"].begin(); sc != it.value()["per_scenario"].end(); ++sc)
      md << "| " << it.key() << " | " << sc.key() << " | " << sc.value()["finished"] << " | "
         << pct(sc.value()["success_rate"]) << " | " << fmt(sc.value()["score"], 3) << " |\n";
  md << "\n## Per swept value and family\n\n| configuration | parameter | value | runs | "
        "success rate | score |\n|---|---|---|---|---|---|\n";
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it) {
    for (auto p = it.value()["per_parameter"].begin(); p != it.value()["per_parameter"].end(); ++p)
      for (auto v = p.value().begin(); v != p.value().end(); ++v)
        md << "| " << it.key() << " | " << p.key() << " | " << v.key() << " | "
           << v.value()["finished"] << " | " << pct(v.value()["success_rate"]) << " | "
           << fmt(v.value()["score"], 3) << " |\n";
    for (auto f = it.value()["per_family"].begin(); f != it.value()["per_family"].end(); ++f)
      md << "| " << it.key() << " | family | " << f.key() << " | " << f.value()["finished"] << " | "
         << pct(f.value()["success_rate"]) << " | " << fmt(f.value()["score"], 3) << " |\n";
  }
  md << "\n## Paired comparison\n\n| a | b | pairs | only a succeeded | only b succeeded | "
        "McNemar p | latency b / a (p50) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : s["comparisons"])
    md << "| " << c["a"].get<std::string>() << " | " << c["b"].get<std::string>() << " | "
       << c["pairs"] << " | " << c["only_a_succeeded"] << " | " << c["only_b_succeeded"] << " | "
       << fmt(c["mcnemar_p"], 4) << " | " << fmt(c["latency_ratio_b_over_a_p50"], 2) << " |\n";
  md << "\n## Runs without their expected outcome\n\n| run | configuration | expected | outcome "
        "| reason |\n|---|---|---|---|---|\n";
  for (const auto& r : rows)
    if (r.finished() && !r.as_expected())
      md << "| [" << r.spec["id"].get<std::string>() << "](" << r.folder << ") | "
         << r.spec["config"].get<std::string>() << " | " << r.spec["expect"].get<std::string>()
         << " | " << r.record.value("outcome", "") << " | " << r.record.value("reason", "")
         << " |\n";
  return md.str();
}

}  // namespace sim::campaign
