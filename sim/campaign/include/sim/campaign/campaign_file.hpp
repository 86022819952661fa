#pragma once
/// @file campaign_file.hpp
/// Campaign files (YAML, scenarios/campaigns/*.yaml): scenarios by file or glob with sweeps over
/// their fields, random scenario families drawn from seeds, and named planner configurations run
/// side by side on the same cases. One loader maps the file onto these structs; unknown keys are
/// errors, and every error names the file and the entry.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/campaign/random_family.hpp"

namespace sim::campaign {

/// One swept field: its path in the scenario file (`ego.target_speed`, `parked[0].lat`) and the
/// values it takes, as YAML scalars.
struct Sweep {
  std::string path;
  std::vector<YAML::Node> values;
};

enum class Combine { kProduct, kZip };

/// Scenario files (expanded globs) with the sweeps over their fields and the seeds to run.
struct ScenarioEntry {
  std::string where;               ///< "scenarios[2]", for messages
  std::vector<std::string> files;  ///< resolved, sorted
  std::vector<Sweep> sweeps;
  Combine combine = Combine::kProduct;
  std::vector<std::uint64_t> seeds;  ///< empty: the scenario's own seed
};

/// A random family and the seeds of its draws.
struct FamilyEntry {
  std::string where;
  RandomFamily family;
  std::vector<std::uint64_t> seeds;
};

/// A named set of planner overrides (the scenario file's `planner:` keys).
struct Configuration {
  std::string name;
  YAML::Node overrides;  ///< a mapping, merged over each scenario's own `planner:`
};

enum class Timing { kIterationBudget, kWallClock };
enum class RenderPolicy { kFailed, kAll, kNone };

struct CampaignSpec {
  std::string file;  ///< the campaign file
  std::string name;
  Timing timing = Timing::kIterationBudget;
  int iteration_budget = 60;   ///< iterations per solve (timing: iteration_budget)
  double run_timeout_s = 600;  ///< a run past this wall time is killed [s]
  RenderPolicy render = RenderPolicy::kFailed;
  std::vector<ScenarioEntry> scenarios;
  std::vector<FamilyEntry> families;
  std::vector<Configuration> configurations;  ///< at least one ("default": no overrides)
};

/// Reads and checks a campaign file (syntax, types, ranges, that every scenario file exists).
/// Throws InputError naming the file and the entry.
CampaignSpec load_campaign(const std::string& path);

/// Sets the field at `path` (`a.b[0].c`) of a scenario document to `value`. The parent must
/// exist; throws std::invalid_argument saying which part of the path is missing.
void set_path(YAML::Node root, const std::string& path, const YAML::Node& value);

}  // namespace sim::campaign
