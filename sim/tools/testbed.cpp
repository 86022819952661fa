// testbed: the closed-loop test bench. `testbed run SCENARIO --out DIR` runs one scenario.
// Exit codes: 0 the run ended with the scenario's expected outcome, 1 another outcome,
// 2 bad input or an internal error.

#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>

#include "sim/closed_loop.hpp"
#include "sim/errors.hpp"
#include "sim/road_network.hpp"
#include "sim/scenario.hpp"
#include "sim/sumo_world.hpp"

namespace {

std::string joined(int argc, char** argv) {
  std::ostringstream os;
  for (int i = 0; i < argc; ++i) os << (i ? " " : "") << argv[i];
  return os.str();
}

int cmd_run(const std::string& scenario_file, const std::string& out, bool traci, bool gui,
            bool no_plans, const std::vector<int>& dump, const std::string& cmdline) {
  sim::Scenario sc;
  sim::RoadNetwork net;
  try {
    sc = sim::load_scenario(scenario_file);
    try {
      net = sim::RoadNetwork::load(sc.map);
    } catch (const sim::InputError& e) {
      throw sim::InputError(scenario_file, "map", e.what());
    }
    sim::validate_scenario(sc, net);
    sim::prepare_out_dir(out);
  } catch (const sim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  sim::SumoOptions so;
  so.traci = traci || gui;
  so.gui = gui;
  so.step = sc.loop.plan_period;
  auto world = sim::make_sumo_world(so);
  sim::RunOptions ro;
  ro.out_dir = out;
  ro.command_line = cmdline;
  ro.write_plans = !no_plans;
  ro.dump_cycles = dump;
  sim::RunResult r;
  try {
    r = sim::run_scenario(sc, net, *world, ro);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const auto& s = r.summary;
  std::cout << sc.name << ": " << r.outcome << " (expected " << sc.expect << ") - " << r.reason
            << "\n  " << s["cycles"] << " cycles, " << s["planner_failed_cycles"]
            << " failed; latency p50 " << s["latency_ms"]["p50"] << " ms, p99 "
            << s["latency_ms"]["p99"] << " ms; iterations p50 " << s["iterations"]["p50"]
            << "; " << s["realtime_factor"] << "x real time\n";
  return sim::exit_code(sc, r);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop testbed for the NLP trajectory planner (SUMO traffic)"};
  app.require_subcommand(1);
  std::string scenario, out;
  bool traci = false, gui = false, no_plans = false;
  CLI::App* run = app.add_subcommand("run", "run one scenario in closed loop");
  run->add_option("scenario", scenario, "scenario file (YAML)")->required();
  run->add_option("--out", out, "output folder (new or empty)")->required();
  run->add_flag("--traci", traci, "drive a separate sumo process over TraCI instead of in-process libsumo");
  run->add_flag("--gui", gui, "with --traci: watch the run live in sumo-gui");
  run->add_flag("--no-plans", no_plans, "do not write plans.csv and corridors.csv");
  std::vector<int> dump;
  run->add_option("--dump-cycle", dump, "write this cycle's planning problem to problems/ (repeatable)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // --help is not an error; every bad argument is
  }
  if (*run) return cmd_run(scenario, out, traci, gui, no_plans, dump, joined(argc, argv));
  return 2;
}
