// testbed: the closed-loop test bench. `testbed run SCENARIO --out DIR` runs one scenario.
// Exit codes: 0 the run ended with the scenario's expected outcome, 1 another outcome,
// 2 bad input or an internal error.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "sim/campaign/random_family.hpp"
#include "sim/io/errors.hpp"
#include "sim/loop/run_scenario.hpp"
#include "sim/render/render.hpp"
#include "sim/render/run_data.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/sumo/sumo_world.hpp"
#include "testbed_campaign.hpp"

namespace {

std::string joined(int argc, char** argv) {
  std::ostringstream os;
  for (int i = 0; i < argc; ++i) os << (i ? " " : "") << argv[i];
  return os.str();
}

// Why a folder is not a finished run ("" if it is one).
std::string not_a_finished_run(const std::string& d) {
  std::error_code ec;
  if (!std::filesystem::exists(d, ec)) return "no such folder";
  if (!std::filesystem::is_directory(d, ec)) return "not a folder";
  if (!std::filesystem::exists(d + "/run.json", ec)) return "not a run (no run.json)";
  if (!std::filesystem::exists(d + "/summary.json", ec))
    return "unfinished run (no summary.json: still running, killed, or stopped by a failed write)";
  return "";
}

// `v` with `prec` decimals, "-" if it is not a number.
std::string number_cell(const nlohmann::json& v, int prec) {
  if (!v.is_number()) return std::string("-");
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v.get<double>();
  return os.str();
}

// The report table's row of one run's summary.json `s` (from folder `d`).
std::string report_row(const nlohmann::json& s, const std::string& d, bool ok) {
  const auto& num = number_cell;
  const auto& ts = s["time_split_ms"];
  const double wall = ts.value("wall_total", 0.0);
  auto share = [&](const char* k) {
    return wall > 0 ? num(nlohmann::json(ts.value(k, 0.0) / wall), 2) : std::string("-");
  };
  std::ostringstream md;
  md << "| " << s.value("scenario", d) << " | " << s.value("outcome", "?")
     << (ok ? "" : " **(unexpected)**") << " | " << s.value("expected", "?") << " | "
     << num(s["sim_time_s"], 1) << " | " << s.value("cycles", 0) << " | "
     << s.value("planner_failed_cycles", 0) << " / "
     << s.value("time_cutoff_with_feasible_iterate", 0) << " + "
     << s.value("time_cutoff_without_feasible_iterate", 0) << " | "
     << num(s["latency_ms"]["p50"], 2) << " / " << num(s["latency_ms"]["p99"], 2) << " / "
     << num(s["latency_ms"]["max"], 1) << " | " << num(s["iterations"]["p50"], 0) << " / "
     << num(s["iterations"]["max"], 0) << " | " << num(s["realtime_factor"], 1) << " | "
     << share("planner") << " / " << share("corridor") << " / " << share("world") << " |\n";
  return md.str();
}

// The rows of the report table, one per finished run; every folder left out is named on stderr
// with the reason and counted. Throws sim::InputError for a malformed summary.json.
struct ReportRows {
  std::string md;
  std::vector<std::string> runs;  // the finished runs' folders
  int bad = 0, not_runs = 0, unfinished = 0;
};

ReportRows report_rows(const std::vector<std::string>& dirs) {
  ReportRows t;
  for (const auto& d : dirs) {
    const std::string why = not_a_finished_run(d);
    if (!why.empty()) {
      std::cerr << "skipped " << d << ": " << why << "\n";
      (why.rfind("unfinished", 0) == 0 ? t.unfinished : t.not_runs) += 1;
      continue;
    }
    t.runs.push_back(d);
    std::ifstream in(d + "/summary.json");
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw sim::InputError(d + "/summary.json", "", std::string("malformed JSON: ") + e.what());
    }
    const bool ok = s.value("outcome", "") == s.value("expected", "");
    t.bad += !ok;
    t.md += report_row(s, d, ok);
  }
  return t;
}

// Computation time and iterations of every cycle of every run, in one figure (Fig. 6). Throws
// if a run cannot be read or the image cannot be written.
void write_report_histograms(const std::vector<std::string>& runs, const std::string& hist) {
  std::vector<double> ms, it;
  std::optional<double> cutoff = planner::SolverOptions{}.time_budget_ms;
  for (const auto& d : runs) {
    const sim::RunData r = sim::load_run(d);
    cutoff = r.settings.options.time_budget_ms;
    for (const auto& c : r.cycles) {
      ms.push_back(c.solve_ms);
      it.push_back(c.iterations);
    }
  }
  const cv::Mat img = sim::render_histograms(
      ms, it, cutoff, std::to_string(runs.size()) + " runs: planner per cycle", 1000, 500);
  if (!cv::imwrite(hist, img)) throw std::runtime_error(hist + ": cannot write the image");
}

// Writes `text` to `out` whole (a failed write removes the file); false (said on stderr) if not.
bool write_text_file(const std::string& out, const std::string& text) {
  std::ofstream f(out);
  if (!f) {
    std::cerr << "error: " << out << ": cannot write\n";
    return false;
  }
  f << text;
  f.close();
  if (!f) {
    std::cerr << "error: " << out << ": write failed\n";
    std::remove(out.c_str());
    return false;
  }
  return true;
}

// A table of finished runs: outcome, latency, iterations, speed of the loop, where the time went.
int cmd_report(const std::vector<std::string>& dirs, const std::string& out,
               const std::string& hist) {
  ReportRows t;
  try {
    t = report_rows(dirs);
  } catch (const sim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const int n = static_cast<int>(t.runs.size());
  std::ostringstream md;
  md << "| scenario | outcome | expected | sim s | cycles | failed / cut off with + without plan | "
        "latency p50 / p99 / max "
        "ms | iterations p50 / max | x real time | planner / corridor / SUMO share |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n"
     << t.md;
  md << "\n" << n << " runs, " << (n - t.bad) << " with their expected outcome.";
  if (t.not_runs + t.unfinished > 0)
    md << " Skipped: " << t.unfinished << " unfinished, " << t.not_runs << " not runs.";
  md << "\n";
  if (!hist.empty()) {
    try {
      write_report_histograms(t.runs, hist);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  std::cout << md.str();
  if (!out.empty() && !write_text_file(out, md.str())) return 2;
  if (t.not_runs > 0) return 2;
  return t.bad == 0 && t.unfinished == 0 ? 0 : 1;
}

// The view options, each within its range (the whole text of a number, no trailing junk).
std::string check_view(const std::string& size, sim::RenderOptions* o) {
  const auto x = size.find('x');
  const bool digits = x != std::string::npos && x > 0 && x + 1 < size.size() &&
                      size.find_first_not_of("0123456789x") == std::string::npos &&
                      size.find('x', x + 1) == std::string::npos && x <= 5 && size.size() - x <= 6;
  if (digits) {
    o->width = std::stoi(size.substr(0, x));
    o->height = std::stoi(size.substr(x + 1));
  }
  if (!digits || o->width < 100 || o->height < 100 || o->width > 8000 || o->height > 8000)
    return "--size: expected WxH with W and H in [100, 8000], got '" + size + "'";
  if (!std::isfinite(o->window_m) || o->window_m < 0.0 || o->window_m > 1e5) {
    std::ostringstream os;
    os << "--window: expected metres in [0, 100000] (0: the whole route), got " << o->window_m;
    return os.str();
  }
  if (o->px_per_m != -1.0 && !(o->px_per_m > 0.0 && o->px_per_m <= 1000.0)) {
    std::ostringstream os;
    os << "--ppm: expected pixels per metre in (0, 1000], got " << o->px_per_m;
    return os.str();
  }
  if (o->px_per_m == -1.0) o->px_per_m = 0.0;
  return "";
}

int cmd_render(const std::string& dir, const sim::RenderOptions& o) {
  try {
    const sim::RunData run = sim::load_run(dir);
    for (const auto& f : sim::render_run(run, o)) std::cout << f << "\n";
  } catch (const sim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

// Loads the scenario and its map, checks them and claims the output folder; an exit status if
// the run cannot start (nothing written), else nothing.
std::optional<int> prepare_run(const std::string& scenario_file, const std::string& out,
                               sim::Scenario& sc, sim::RoadNetwork& net) {
  try {
    sc = sim::load_scenario(scenario_file);
    try {
      net = sim::RoadNetwork::load(sc.map);
    } catch (const sim::InputError& e) {
      throw sim::InputError(scenario_file, "map", e.what());
    }
    sim::validate_scenario(sc, net);
    if (sim::stop_signal() != 0) return 128 + sim::stop_signal();  // nothing written yet
    sim::prepare_out_dir(out);
  } catch (const sim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

// Runs the scenario against SUMO into `out`; an exit status if the run failed, else nothing.
std::optional<int> run_in_sumo(const sim::Scenario& sc, const sim::RoadNetwork& net,
                               const sim::SumoOptions& so, const sim::RunOptions& ro,
                               sim::RunResult& r) {
  auto world = sim::make_sumo_world(so);
  try {
    r = sim::run_scenario(sc, net, *world, ro);
  } catch (const sim::OutputError& e) {
    std::cerr << "error: " << e.what() << "; the run stopped there (no summary.json)\n";
    return 2;
  } catch (const sim::InputError& e) {
    // Found once SUMO had started (traffic from a routes file): the folder was new or empty and
    // claimed by this run, so nothing of it is left.
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(ro.out_dir, ec))
      std::filesystem::remove_all(e.path(), ec);
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return std::nullopt;
}

// The run's outcome, reason and numbers on stdout (an error's reason on stderr too).
void print_result(const sim::Scenario& sc, const sim::RunResult& r) {
  if (r.outcome == sim::Outcome::kError)
    std::cerr << "error: " << sc.name << ": " << r.reason << "\n";
  const auto& s = r.summary;
  std::cout << sc.name << ": " << sim::to_string(r.outcome) << " (expected " << sc.expect << ") - "
            << r.reason << "\n  " << s["cycles"] << " cycles, " << s["planner_failed_cycles"]
            << " failed; latency p50 " << s["latency_ms"]["p50"] << " ms, p99 "
            << s["latency_ms"]["p99"] << " ms; iterations p50 " << s["iterations"]["p50"] << "; "
            << s["realtime_factor"] << "x real time\n";
}

// The options of `testbed run`.
struct RunArgs {
  std::string scenario, out, campaign_file, id, fault;
  bool traci = false, gui = false, no_plans = false, record_problems = false, render = false;
  std::vector<int> dump;
  int iteration_budget = 0;
};

// The loop's options of a run (into `out`, as the command line `cmdline` asked).
sim::RunOptions run_options(const RunArgs& a, const std::string& cmdline) {
  sim::RunOptions ro;
  ro.out_dir = a.out;
  ro.command_line = cmdline;
  ro.write_plans = !a.no_plans;
  ro.dump_cycles = a.dump;
  ro.iteration_budget = a.iteration_budget;
  ro.record_problems = a.record_problems;
  return ro;
}

int cmd_run(const RunArgs& a, const std::string& cmdline, const sim::RenderOptions* render) {
  sim::install_stop_signals();
  sim::Scenario sc;
  sim::RoadNetwork net;
  if (const std::optional<int> rc = prepare_run(a.scenario, a.out, sc, net)) return *rc;
  if (a.fault == "crash") std::raise(SIGSEGV);  // tests of the campaign driver only
  if (a.fault == "hang")
    for (;;) ::pause();
  sim::SumoOptions so;
  so.traci = a.traci || a.gui;
  so.gui = a.gui;
  so.step = sc.loop.plan_period;
  sim::RunResult r;
  if (const std::optional<int> rc = run_in_sumo(sc, net, so, run_options(a, cmdline), r))
    return *rc;
  if (sim::stop_signal() != 0) {
    std::cerr << sc.name << ": interrupted by "
              << (sim::stop_signal() == SIGINT ? "SIGINT" : "SIGTERM") << " after "
              << r.summary["cycles"] << " cycles; summary.json says outcome error, reason "
              << "interrupted\n";
    return 128 + sim::stop_signal();
  }
  testbed::write_score(a.out, sc, net);
  if (render != nullptr) {
    // Drawn from the run's files after the run, so that nothing timed includes drawing.
    const int rc = cmd_render(a.out, *render);
    if (rc != 0) return rc;
  }
  print_result(sc, r);
  return sim::exit_code(sc, r);
}

// `testbed run` as given: a scenario file, or one run of a campaign file.
int dispatch_run(RunArgs a, const std::string& cmdline, const sim::RenderOptions& view) {
  if (a.campaign_file.empty() == a.scenario.empty() || a.campaign_file.empty() != a.id.empty()) {
    std::cerr << "error: run: expected a scenario file, or --campaign FILE with --id ID\n";
    return 2;
  }
  if (a.campaign_file.empty()) return cmd_run(a, cmdline, a.render ? &view : nullptr);
  try {
    a.scenario = testbed::campaign_run_scenario(a.campaign_file, a.id, &a.iteration_budget);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  // The run's scenario.yaml keeps the document; its temporary folder goes.
  struct RemoveAfter {
    std::filesystem::path dir;
    ~RemoveAfter() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } temporary{std::filesystem::path(a.scenario).parent_path()};
  return cmd_run(a, cmdline, a.render ? &view : nullptr);
}

// Draws one scenario of a random family into a scenario file (written whole or not at all).
int cmd_draw(const std::string& family_file, std::uint64_t seed, const std::string& out) {
  namespace fs = std::filesystem;
  try {
    const sim::RandomFamily f = sim::load_random_family(family_file);
    const sim::RoadNetwork net = sim::RoadNetwork::load(f.map);
    const fs::path out_dir = fs::absolute(out).parent_path();
    const std::string map_ref = fs::relative(fs::absolute(f.map), out_dir).generic_string();
    const std::string name = f.name + "_" + std::to_string(seed);
    const sim::DrawnScenario d = sim::draw_scenario(f, net, seed, map_ref, name);
    const std::string tmp = out + ".tmp";
    {
      std::ofstream o(tmp);
      if (!(o << d.yaml) || !o.flush()) throw std::runtime_error(out + ": cannot write");
    }
    fs::rename(tmp, out);
    std::cout << out << ": " << d.note << " (attempt " << d.attempts << ", expect " << d.expect
              << ")\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

// The view options of `run --render` and `render` (one set: only one command runs).
struct ViewArgs {
  sim::RenderOptions o;
  std::string size = "1000x700";
  ViewArgs() { o.px_per_m = -1.0; }  // not given
};

void add_view_options(CLI::App* a, ViewArgs* v) {
  a->add_option("--window", v->o.window_m,
                "view across in metres, following the ego (0: whole route)");
  a->add_option("--size", v->size, "image size WxH in pixels");
  a->add_option("--ppm", v->o.px_per_m,
                "pixels per metre (overrides --window, same for every image)");
  a->add_flag("--video", v->o.video, "also write video.avi (10 frames per second, MJPG)");
}

CLI::App* add_run_command(CLI::App& app, RunArgs* a, ViewArgs* v) {
  CLI::App* run = app.add_subcommand("run", "run one scenario in closed loop");
  run->add_option("scenario", a->scenario, "scenario file (YAML)");
  run->add_option("--campaign", a->campaign_file, "with --id: run one run of a campaign file");
  run->add_option("--id", a->id, "with --campaign: the run's id (as in the campaign's runs.csv)");
  run->add_option("--fault", a->fault, "tests only: crash or hang before the run")
      ->check(CLI::IsMember({"crash", "hang"}))
      ->group("");
  run->add_option("--out", a->out, "output folder (new or empty)")->required();
  run->add_flag("--traci", a->traci,
                "drive a separate sumo process over TraCI instead of in-process libsumo");
  run->add_flag("--gui", a->gui, "with --traci: watch the run live in sumo-gui");
  run->add_flag("--no-plans", a->no_plans, "do not write plans.csv and corridors.csv");
  run->add_option("--dump-cycle", a->dump,
                  "write this cycle's planning problem to problems/ (repeatable)");
  run->add_option("--iteration-budget", a->iteration_budget,
                  "stop each solve after N iterations instead of at the 50 ms wall clock, so "
                  "that the run is the same on any machine")
      ->check(CLI::Range(1, 100000));
  run->add_flag("--record-problems", a->record_problems,
                "write every cycle's planning problem and warm-start data to problems.bin (for "
                "planner_bench --replay)");
  run->add_flag("--render", a->render, "draw images/ (and with --video video.avi) after the run");
  add_view_options(run, v);
  return run;
}

CLI::App* add_render_command(CLI::App& app, std::string* run_dir, ViewArgs* v) {
  CLI::App* render = app.add_subcommand("render", "draw a finished run from its files");
  render->add_option("run_dir", *run_dir, "the run's folder")->required();
  render->add_option("--cycle", v->o.cycles,
                     "scene images of these cycles (default: first, hardest, last)");
  add_view_options(render, v);
  return render;
}

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out, hist;
};

CLI::App* add_report_command(CLI::App& app, ReportArgs* a) {
  CLI::App* report = app.add_subcommand(
      "report", "a table of finished runs (outcome, latency, iterations, speed)");
  report->add_option("run_dirs", a->dirs, "run folders")->required();
  report->add_option("--out", a->out, "also write the table (Markdown) to this file");
  report->add_option("--hist", a->hist, "also draw the histograms of all runs' cycles (PNG)");
  return report;
}

struct DrawArgs {
  std::string family_file, out;
  std::uint64_t seed = 0;
};

CLI::App* add_draw_command(CLI::App& app, DrawArgs* a) {
  CLI::App* draw = app.add_subcommand("draw", "draw one scenario of a random family");
  draw->add_option("family", a->family_file, "family file (YAML, one family entry)")->required();
  draw->add_option("--seed", a->seed, "seed of the draw")->required();
  draw->add_option("--out", a->out, "scenario file to write")->required();
  return draw;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop testbed for the NLP trajectory planner (SUMO traffic)"};
  app.require_subcommand(1);
  RunArgs run_args;
  ViewArgs view;
  std::string run_dir;
  ReportArgs report_args;
  testbed::CampaignArgs campaign_args;
  DrawArgs draw_args;
  CLI::App* run = add_run_command(app, &run_args, &view);
  CLI::App* render = add_render_command(app, &run_dir, &view);
  CLI::App* report = add_report_command(app, &report_args);
  testbed::add_campaign_commands(app, &campaign_args);
  CLI::App* draw = add_draw_command(app, &draw_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // --help is not an error; every bad argument is
  }
  if (std::string e = check_view(view.size, &view.o); !e.empty()) {
    std::cerr << "error: " << e << "\n";
    return 2;
  }
  if (*run) return dispatch_run(run_args, joined(argc, argv), view.o);
  if (*render) return cmd_render(run_dir, view.o);
  if (*report) return cmd_report(report_args.dirs, report_args.out, report_args.hist);
  if (*draw) return cmd_draw(draw_args.family_file, draw_args.seed, draw_args.out);
  const int rc = testbed::run_campaign_command(campaign_args);
  return rc >= 0 ? rc : 2;
}
