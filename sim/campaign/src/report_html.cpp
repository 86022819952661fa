#include <filesystem>
#include <fstream>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "sim/campaign/aggregate.hpp"
#include "sim/render/render.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// A number as shown and as sorted: the cell carries the exact value for the sort and for tests.
std::string cell(const nlohmann::json& v, int prec, const std::string& key = "", double scale = 1.0,
                 const std::string& unit = "") {
  std::ostringstream os;
  os << "<td";
  if (!key.empty()) os << " data-key=\"" << key << "\"";
  if (v.is_number()) {
    os << " data-value=\"" << std::setprecision(12) << v.get<double>() << "\">" << std::fixed
       << std::setprecision(prec) << v.get<double>() * scale << unit;
  } else {
    os << " data-value=\"\">-";
  }
  os << "</td>";
  return os.str();
}

std::string text_cell(const std::string& s) { return "<td>" + esc(s) + "</td>"; }

const char* kHead = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Campaign report</title>
<style>
body{font-family:sans-serif;margin:1.5em;color:#222} table{border-collapse:collapse;margin:.5em 0 1.5em}
th,td{border:1px solid #bbb;padding:3px 7px;text-align:right} th{background:#eee;cursor:pointer}
td:first-child,th:first-child{text-align:left} .bad{color:#b00} img{max-width:100%}
.bar{fill:#3a7bd5} .ci{stroke:#222;stroke-width:1.5} figure{display:inline-block;margin:0 1em 1em 0}
</style>
<script>
window.__errors=[];window.onerror=function(m){window.__errors.push(String(m));};
function sortTable(th){const t=th.closest('table'),i=[...th.parentNode.children].indexOf(th);
 const rows=[...t.tBodies[0].rows],asc=th.dataset.asc!=='1';th.dataset.asc=asc?'1':'0';
 rows.sort((a,b)=>{const x=a.cells[i].dataset.value??a.cells[i].textContent,
  y=b.cells[i].dataset.value??b.cells[i].textContent,nx=parseFloat(x),ny=parseFloat(y);
  const c=(!isNaN(nx)&&!isNaN(ny))?nx-ny:String(x).localeCompare(String(y));return asc?c:-c;});
 rows.forEach(r=>t.tBodies[0].appendChild(r));}
window.addEventListener('load',function(){
 document.querySelectorAll('th').forEach(th=>th.addEventListener('click',()=>sortTable(th)));
 const imgs=[...document.images],ok=imgs.filter(i=>i.complete&&i.naturalWidth>0).length;
 const s=document.getElementById('status');s.dataset.images=imgs.length;s.dataset.loaded=ok;
 s.dataset.errors=window.__errors.length;s.textContent=ok+' of '+imgs.length+' images loaded'+
 (window.__errors.length?'; script errors: '+window.__errors.join('; '):'');});
</script></head><body>
)";

std::string summary_table(const nlohmann::json& s) {
  std::ostringstream h;
  h << "<table id=\"summary\"><thead><tr><th>configuration</th><th>runs</th><th>success "
       "rate</th><th>Wilson 95 % low</th><th>high</th><th>failures</th><th>score</th><th>latency "
       "p50 ms</th><th>p90</th><th>p99</th><th>max</th><th>&gt; 50 ms</th><th>&gt; 100 "
       "ms</th><th>iterations p50</th><th>&le; 3 it</th><th>failed cycles</th><th>comfortable "
       "runs</th></tr></thead><tbody>\n";
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it) {
    const auto& c = it.value();
    h << "<tr data-config=\"" << esc(it.key()) << "\">" << text_cell(it.key())
      << cell(c["finished"], 0, "finished") << cell(c["success_rate"], 1, "success_rate", 100, " %")
      << cell(c["success_wilson95"][0], 1, "wilson_low", 100, " %")
      << cell(c["success_wilson95"][1], 1, "wilson_high", 100, " %")
      << cell(c["failures"], 0, "failures") << cell(c["score"], 3, "score")
      << cell(c["latency_ms"]["p50"], 2, "latency_p50") << cell(c["latency_ms"]["p90"], 2)
      << cell(c["latency_ms"]["p99"], 2, "latency_p99") << cell(c["latency_ms"]["max"], 1)
      << cell(c["deadline_misses"]["over_50ms"], 0) << cell(c["deadline_misses"]["over_100ms"], 0)
      << cell(c["iterations"]["p50"], 0)
      << cell(c["iterations"]["le3_share"], 1, "le3_share", 100, " %")
      << cell(c["planner_failure_rate_per_cycle"], 2, "failure_rate", 100, " %")
      << cell(c["comfort"]["share_within_all_limits"], 1, "comfort", 100, " %") << "</tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

// Horizontal bars of success rate with their Wilson intervals, one per (label).
std::string bars_svg(const std::vector<std::pair<std::string, nlohmann::json>>& items) {
  const int row = 18, label_w = 300, plot_w = 400;
  std::ostringstream h;
  h << "<svg width=\"" << label_w + plot_w + 110 << "\" height=\"" << row * items.size() + 24
    << "\" role=\"img\">";
  for (int k = 0; k <= 4; ++k)
    h << "<text x=\"" << label_w + k * plot_w / 4 << "\" y=\"" << row * items.size() + 18
      << "\" font-size=\"11\" text-anchor=\"middle\">" << 25 * k << " %</text>";
  for (size_t i = 0; i < items.size(); ++i) {
    const auto& g = items[i].second;
    const double rate = g["success_rate"].is_number() ? g["success_rate"].get<double>() : 0.0;
    const double lo = g["success_wilson95"][0], hi = g["success_wilson95"][1];
    const double y = i * row;
    h << "<text x=\"" << label_w - 6 << "\" y=\"" << y + 13 << "\" font-size=\"12\" "
      << "text-anchor=\"end\">" << esc(items[i].first) << "</text><rect class=\"bar\" x=\""
      << label_w << "\" y=\"" << y + 3 << "\" width=\"" << rate * plot_w << "\" height=\""
      << row - 6 << "\"/><line class=\"ci\" x1=\"" << label_w + lo * plot_w << "\" x2=\""
      << label_w + hi * plot_w << "\" y1=\"" << y + row / 2 << "\" y2=\"" << y + row / 2
      << "\"/><text x=\"" << label_w + plot_w + 4 << "\" y=\"" << y + 13 << "\" font-size=\"11\">"
      << std::fixed << std::setprecision(0) << 100 * rate << " % of " << g["finished"] << "</text>";
  }
  h << "</svg>\n";
  return h.str();
}

// The wall-clock cutoff the runs of a configuration solved under (run.json's planner
// time_budget_ms), if all of them had the same one; none under an iteration budget.
std::optional<double> cutoff_ms(const std::string& dir, const std::vector<RunRow>& rows,
                                const std::string& config) {
  std::optional<double> cutoff;
  bool first = true;
  for (const auto& r : rows) {
    if (r.spec["config"] != config || !r.finished()) continue;
    std::ifstream in(dir + "/" + r.folder + "/run.json");
    const nlohmann::json run = nlohmann::json::parse(in, nullptr, false);
    if (run.is_discarded() || !run.contains("planner")) return std::nullopt;
    const nlohmann::json& b = run["planner"].value("time_budget_ms", nlohmann::json());
    const std::optional<double> c =
        b.is_number() ? std::optional<double>(b.get<double>()) : std::nullopt;
    if (!first && c != cutoff) return std::nullopt;
    cutoff = c;
    first = false;
  }
  return cutoff;
}

std::string histograms(const std::string& dir, const nlohmann::json& s,
                       const std::vector<RunRow>& rows) {
  std::ostringstream h;
  fs::create_directories(dir + "/report");
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it) {
    std::vector<double> ms, iters;
    for (const auto& r : rows)
      if (r.spec["config"] == it.key()) {
        ms.insert(ms.end(), r.latency_ms.begin(), r.latency_ms.end());
        iters.insert(iters.end(), r.iterations.begin(), r.iterations.end());
      }
    const std::string file = "report/hist_" + it.key() + ".png";
    const cv::Mat img = render_histograms(ms, iters, cutoff_ms(dir, rows, it.key()),
                                          it.key() + ": planner per cycle", 900, 420);
    if (!cv::imwrite(dir + "/" + file, img))
      throw std::runtime_error(dir + "/" + file + ": cannot write");
    h << "<figure><img src=\"" << file << "\" alt=\"histograms " << esc(it.key())
      << "\"></figure>\n";
  }
  return h.str();
}

std::string comparisons(const nlohmann::json& s) {
  std::ostringstream h;
  h << "<table id=\"comparisons\"><thead><tr><th>a</th><th>b</th><th>pairs</th><th>only a "
       "succeeded</th><th>only b succeeded</th><th>McNemar p</th><th>latency b / a "
       "(p50)</th></tr></thead><tbody>\n";
  for (const auto& c : s["comparisons"])
    h << "<tr>" << text_cell(c["a"]) << text_cell(c["b"]) << cell(c["pairs"], 0)
      << cell(c["only_a_succeeded"], 0) << cell(c["only_b_succeeded"], 0)
      << cell(c["mcnemar_p"], 4, "mcnemar_p") << cell(c["latency_ratio_b_over_a_p50"], 2)
      << "</tr>\n";
  h << "</tbody></table>\n";
  return h.str();
}

std::string failed_runs(const std::string& dir, const std::vector<RunRow>& rows) {
  std::ostringstream h;
  h << "<table id=\"failed\"><thead><tr><th>run</th><th>configuration</th><th>expected</th>"
       "<th>outcome</th><th>reason</th><th>overview</th></tr></thead><tbody>\n";
  for (const auto& r : rows) {
    if (!r.finished() || r.as_expected()) continue;
    const std::string id = r.spec["id"], img = r.folder + "/images/overview.png";
    h << "<tr><td><a href=\"" << esc(r.folder) << "/\">" << esc(id) << "</a>";
    if (fs::exists(dir + "/" + r.folder + "/video.avi"))
      h << " (<a href=\"" << esc(r.folder) << "/video.avi\">video</a>)";
    h << "</td>" << text_cell(r.spec["config"]) << text_cell(r.spec["expect"])
      << text_cell(r.record.value("outcome", "")) << text_cell(r.record.value("reason", ""))
      << "<td>";
    if (fs::exists(dir + "/" + img)) h << "<img src=\"" << esc(img) << "\" width=\"320\">";
    h << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

}  // namespace

std::string report_html(const std::string& dir, const nlohmann::json& s,
                        const std::vector<RunRow>& rows) {
  std::ostringstream h;
  h << kHead << "<h1>Campaign " << esc(s.value("campaign", "")) << "</h1>\n<p>"
    << s["runs_finished"] << " of " << s["runs_total"] << " runs finished; timing "
    << esc(s.value("timing", "")) << ". Success: the run ended with the outcome its scenario "
    << "expects. <span id=\"status\"></span></p>\n<h2>Configurations</h2>\n"
    << summary_table(s) << "<h2>Latency and iterations per cycle</h2>\n"
    << histograms(dir, s, rows) << "<h2>Success rate per scenario</h2>\n";
  for (auto it = s["configurations"].begin(); it != s["configurations"].end(); ++it) {
    std::vector<std::pair<std::string, nlohmann::json>> items;
    for (auto sc = it.value()["per_scenario"].begin(); sc != it.value()["per_scenario"].end(); ++sc)
      items.emplace_back(sc.key(), sc.value());
    for (auto f = it.value()["per_family"].begin(); f != it.value()["per_family"].end(); ++f)
      items.emplace_back("family " + f.key(), f.value());
    h << "<h3>" << esc(it.key()) << "</h3>\n" << bars_svg(items);
    for (auto p = it.value()["per_parameter"].begin(); p != it.value()["per_parameter"].end();
         ++p) {
      std::vector<std::pair<std::string, nlohmann::json>> vals;
      for (auto v = p.value().begin(); v != p.value().end(); ++v)
        vals.emplace_back(p.key() + " = " + v.key(), v.value());
      h << "<h4>" << esc(p.key()) << "</h4>\n" << bars_svg(vals);
    }
  }
  h << "<h2>Paired comparison</h2>\n<p>Runs of the same case (scenario, swept values, seed) "
       "under two configurations; McNemar's exact test on the discordant pairs.</p>\n"
    << comparisons(s) << "<h2>Runs without their expected outcome</h2>\n"
    << failed_runs(dir, rows) << "</body></html>\n";
  return h.str();
}

}  // namespace sim::campaign
