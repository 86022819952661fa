#include "testbed_campaign.hpp"

#include <signal.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sim/campaign/aggregate.hpp"
#include "sim/campaign/campaign_file.hpp"
#include "sim/campaign/driver.hpp"
#include "sim/campaign/expand.hpp"
#include "sim/campaign/files.hpp"
#include "sim/campaign/score.hpp"
#include "sim/io/errors.hpp"
#include "sim/render/run_data.hpp"

namespace testbed {
namespace {

namespace fs = std::filesystem;
namespace sc = sim::campaign;

volatile bool g_stop = false;
volatile int g_signal = 0;

void on_signal(int sig) {
  g_stop = true;
  g_signal = sig;
}

std::string self_exe() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find the testbed executable (/proc/self/exe)");
  buf[n] = '\0';
  return buf;
}

bool parse_shard(const std::string& s, int* k, int* n) {
  const auto slash = s.find('/');
  if (slash == std::string::npos) return false;
  try {
    size_t a = 0, b = 0;
    *k = std::stoi(s.substr(0, slash), &a);
    *n = std::stoi(s.substr(slash + 1), &b);
    if (a != slash || b != s.size() - slash - 1) return false;
  } catch (const std::exception&) {
    return false;
  }
  return *n >= 1 && *n <= 100000 && *k >= 1 && *k <= *n;
}

int outcome_code(const nlohmann::json& summary, int shard_runs) {
  int ok = 0, finished = 0;
  for (const auto& [name, c] : summary["configurations"].items()) {
    ok += c["successes"].get<int>();
    finished += c["finished"].get<int>();
  }
  (void)shard_runs;
  return ok == finished ? 0 : 1;
}

// The driver's options for shard k of n of `testbed campaign`.
sc::DriverOptions driver_options(const CampaignArgs& a, int k, int n) {
  sc::DriverOptions o;
  o.out_dir = a.out;
  o.jobs = a.jobs;
  o.shard_index = k - 1;
  o.shard_count = n;
  o.progress_in_place = ::isatty(1);
  if (const char* f = std::getenv("TESTBED_CAMPAIGN_FAULT")) {  // tests only: "ID_PART:KIND"
    const std::string s = f;
    o.fault_match = s.substr(0, s.rfind(':'));
    o.fault_kind = s.substr(s.rfind(':') + 1);
  }
  return o;
}

// The campaign's report on stdout, with the driver's numbers, which also go to driver.json.
// Throws if the runs cannot be read or driver.json cannot be written.
void report_campaign(const nlohmann::json& summary, const sc::DriverStats& st, int jobs,
                     const std::string& out) {
  nlohmann::json plan;
  std::cout << sc::report_markdown(summary, sc::collect_runs(out, &plan), true);
  std::cout << st.started << " runs started, " << st.skipped << " already done, " << st.killed
            << " killed at their time limit, " << st.crashed << " crashed; " << st.wall_s
            << " s of wall time for " << st.run_proc_s << " s of run processes\n";
  sc::write_atomic(out + "/driver.json", nlohmann::json{{"started", st.started},
                                                        {"skipped", st.skipped},
                                                        {"finished", st.finished},
                                                        {"killed", st.killed},
                                                        {"crashed", st.crashed},
                                                        {"jobs", jobs},
                                                        {"wall_s", st.wall_s},
                                                        {"run_process_s", st.run_proc_s},
                                                        {"aggregate_s", st.aggregate_s}}
                                                 .dump(2) +
                                             "\n");
}

int cmd_campaign(const CampaignArgs& a) {
  int k = 1, n = 1;
  if (!parse_shard(a.shard, &k, &n)) {
    std::cerr << "error: --shard: expected K/N with 1 <= K <= N, got '" << a.shard << "'\n";
    return 2;
  }
  sc::CampaignSpec spec;
  std::vector<sc::RunSpec> runs;
  try {
    spec = sc::load_campaign(a.file);
    runs = sc::expand_campaign(spec);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (a.check_only) {
    for (const auto& r : sc::shard_runs(runs, k - 1, n)) std::cout << r.id << "\n";
    std::cerr << spec.file << ": " << runs.size() << " runs, valid\n";
    return 0;
  }
  sc::DriverOptions o = driver_options(a, k, n);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  nlohmann::json summary;
  sc::DriverStats st;
  try {
    o.testbed_exe = self_exe();
    std::cout << spec.name << ": " << runs.size() << " runs";
    if (n > 1) std::cout << ", shard " << k << "/" << n;
    std::cout << ", " << o.jobs << " at a time -> " << a.out << "\n";
    st = sc::run_campaign(spec, runs, o, &g_stop);
    const auto t0 = std::chrono::steady_clock::now();
    summary = sc::write_campaign_outputs(a.out);
    st.aggregate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    if (!st.fatal.empty()) std::cerr << "error: " << st.fatal << "\n";
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    report_campaign(summary, st, o.jobs, a.out);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  std::cout << "report: " << fs::absolute(a.out + "/report.html").lexically_normal().string()
            << "\n";
  if (!st.fatal.empty()) {
    std::cerr << "error: " << st.fatal << "\nThe runs finished so far are kept; run the same "
              << "command again to resume.\n";
    return 2;
  }
  if (g_stop) return 128 + g_signal;
  return outcome_code(summary, static_cast<int>(runs.size()));
}

// Copies a finished run folder into the merged campaign (through a temporary name).
void copy_run(const fs::path& from, const fs::path& to) {
  const fs::path tmp = to.string() + ".tmp";
  fs::remove_all(tmp);
  fs::copy(from, tmp, fs::copy_options::recursive);
  fs::remove_all(to);
  fs::rename(tmp, to);
}

int cmd_merge(const CampaignArgs& a) {
  try {
    nlohmann::json plan;
    std::string hash;
    for (const auto& d : a.merge_dirs) {
      if (!fs::is_regular_file(d + "/plan.json"))
        throw std::runtime_error(d + ": not a campaign folder (no plan.json)");
      const nlohmann::json p = sc::read_json(d + "/plan.json");
      if (hash.empty()) {
        hash = p.value("campaign_hash", "");
        plan = p;
      } else if (p.value("campaign_hash", "") != hash) {
        throw std::runtime_error(d + "/plan.json: campaign_hash: another campaign than " +
                                 a.merge_dirs.front());
      }
    }
    fs::create_directories(a.out + "/runs");
    if (fs::exists(a.out + "/plan.json") &&
        sc::read_json(a.out + "/plan.json").value("campaign_hash", "") != hash)
      throw std::runtime_error(a.out + ": holds another campaign");
    plan["shard"] = {{"index", 0}, {"count", 1}};
    sc::write_atomic(a.out + "/plan.json", plan.dump(1) + "\n");
    int copied = 0;
    for (const auto& r : plan["runs"]) {
      const std::string id = r["id"];
      const fs::path dst = fs::path(a.out) / "runs" / id;
      if (fs::exists(dst / "record.json")) continue;
      for (const auto& d : a.merge_dirs) {
        const fs::path src = fs::path(d) / "runs" / id;
        if (fs::exists(src / "record.json") && fs::absolute(src) != fs::absolute(dst)) {
          copy_run(src, dst);
          ++copied;
          break;
        }
      }
    }
    const nlohmann::json summary = sc::write_campaign_outputs(a.out);
    nlohmann::json p2;
    std::cout << "merged " << copied << " runs from " << a.merge_dirs.size() << " folders\n"
              << sc::report_markdown(summary, sc::collect_runs(a.out, &p2), true)
              << "report: " << fs::absolute(a.out + "/report.html").lexically_normal().string()
              << "\n";
    return outcome_code(summary, 0);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void add_campaign_commands(CLI::App& app, CampaignArgs* a) {
  a->campaign = app.add_subcommand("campaign", "run a campaign of scenario runs in parallel");
  a->campaign->add_option("campaign_file", a->file, "campaign file (YAML)")->required();
  a->campaign->add_option("--out", a->out, "campaign folder (created; an existing one resumes)")
      ->required();
  a->campaign->add_option("--jobs", a->jobs, "runs at a time (each its own process)")
      ->check(CLI::Range(1, 256));
  a->campaign->add_option("--shard", a->shard, "run only shard K of N (K/N), e.g. on a cluster");
  a->campaign->add_flag("--check-only", a->check_only,
                        "check the campaign file and list its run ids (of the shard); run nothing");
  a->merge = app.add_subcommand("merge", "merge campaign shard folders into one");
  a->merge->add_option("dirs", a->merge_dirs, "shard folders")->required();
  a->merge->add_option("--out", a->merge_out, "merged campaign folder")->required();
}

int run_campaign_command(const CampaignArgs& a) {
  if (*a.campaign) return cmd_campaign(a);
  if (*a.merge) {
    CampaignArgs m = a;
    m.out = a.merge_out;
    return cmd_merge(m);
  }
  return -1;
}

std::string campaign_run_scenario(const std::string& file, const std::string& id,
                                  int* iteration_budget) {
  const sc::CampaignSpec spec = sc::load_campaign(file);
  for (const auto& r : sc::expand_campaign(spec)) {
    if (r.id != id) continue;
    *iteration_budget = spec.timing == sc::Timing::kIterationBudget ? spec.iteration_budget : 0;
    // Under $TMPDIR (default /tmp); the caller removes it after the run.
    const char* base = std::getenv("TMPDIR");
    std::string tmpl =
        std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/testbed_run_XXXXXX";
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("cannot create a temporary folder in " + tmpl);
    const std::string path = tmpl + "/scenario.yaml";
    sc::write_atomic(path, r.document);  // absolute map paths: it stands anywhere
    return path;
  }
  throw sim::InputError(file, "--id", "no run '" + id + "' in this campaign");
}

bool write_score(const std::string& out, const sim::Scenario& scen, const sim::RoadNetwork& net) {
  try {
    const sim::RunData run = sim::load_run(out, false);
    const sc::RunMetrics m = sc::measure_run(run, scen, net);
    sc::write_atomic(out + "/score.json", sc::to_json(m, sc::score(m)).dump(2) + "\n");
    return true;
  } catch (const std::exception& e) {
    std::cerr << "warning: " << out << ": no score: " << e.what() << "\n";
    return false;
  }
}

}  // namespace testbed
