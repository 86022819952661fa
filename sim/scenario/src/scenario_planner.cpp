// The planner section of a scenario file: overrides of the planner's settings (the field table
// of planner_settings.hpp says which there are), and the planner's own checks on the result.

#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "planner/planner.hpp"
#include "scenario_parts.hpp"

namespace sim {
namespace scenario_yaml {
namespace {

// One `planner:` override, from the text of its YAML scalar (none for a YAML null) to the typed
// field (the table in planner_settings.hpp says which fields there are and of which kind).
void apply_planner_override(const Reader& r, const std::string& key,
                            const std::optional<std::string>& text, PlannerSettings* s) {
  const std::string field = "planner." + key;
  const SettingField* f = find_setting(key);
  if (f == nullptr || !f->in_scenarios) r.fail(field, "unknown planner parameter");
  if (!text) {
    if (f->kind != SettingKind::kOptionalNumber) r.fail(field, "expected a value");
    read_setting(*f, nullptr, r.file, field, s);
    return;
  }
  const std::string& value = *text;
  nlohmann::json v;
  switch (f->kind) {
    case SettingKind::kNumber:
    case SettingKind::kOptionalNumber:
      v = r.number(YAML::Node(value), field);
      break;
    case SettingKind::kCount:
    case SettingKind::kInteger: {
      const double d = r.number(YAML::Node(value), field);
      if (d != std::floor(d) || std::abs(d) > 1e9 || (f->kind == SettingKind::kCount && d < 1))
        r.fail(field, f->kind == SettingKind::kCount ? "expected a positive integer"
                                                     : "expected an integer");
      v = static_cast<long long>(d);
      break;
    }
    case SettingKind::kFlag:
      if (value == "true" || value == "yes" || value == "1") {
        v = true;
      } else if (value == "false" || value == "no" || value == "0") {
        v = false;
      } else {
        r.fail(field, "expected true or false, got '" + value + "'");
      }
      break;
    case SettingKind::kChoice:
    case SettingKind::kText:
      v = value;
      break;
  }
  read_setting(*f, v, r.file, field, s);
}

// The overrides in file order, flattened one level (limits.a_max); no text for a YAML null (an
// optional number's "none").
std::vector<std::pair<std::string, std::optional<std::string>>> flat_overrides(
    const Reader& r, const YAML::Node& p) {
  std::set<std::string> seen;
  std::vector<std::pair<std::string, std::optional<std::string>>> overrides;
  std::function<void(const YAML::Node&, const std::string&)> flatten =
      [&](const YAML::Node& n, const std::string& prefix) {
        for (auto it = n.begin(); it != n.end(); ++it) {
          if (!it->first.IsScalar()) r.fail("planner." + prefix, "expected plain keys");
          const std::string k = prefix + it->first.as<std::string>();
          if (!seen.insert(k).second) r.fail("planner." + k, "duplicate key");
          // Overrides nest one level (limits.a_max); deeper maps, or YAML aliases that
          // multiply entries, would only make work.
          if (seen.size() > 200) r.fail("planner", "more than 200 overrides");
          if (it->second.IsMap() && !prefix.empty())
            r.fail("planner." + k, "expected a value (overrides nest one level, as limits.a_max)");
          if (it->second.IsMap()) {
            flatten(it->second, k + ".");
          } else if (it->second.IsScalar()) {
            overrides.emplace_back(k, it->second.Scalar());
          } else if (it->second.IsNull()) {
            overrides.emplace_back(k, std::nullopt);
          } else {
            r.fail("planner." + k, "expected a value");
          }
        }
      };
  flatten(p, "");
  return overrides;
}

}  // namespace

void read_planner_overrides(const Reader& r, const YAML::Node& p, PlannerSettings* s) {
  if (!p.IsMap()) r.fail("planner", "expected a mapping of parameter overrides");
  // The structure first (a nesting error wins over an unknown name), then the values.
  for (const auto& [key, value] : flat_overrides(r, p)) apply_planner_override(r, key, value, s);
}

}  // namespace scenario_yaml

void check_planner_settings(const Scenario& s) {
  const scenario_yaml::Reader r{s.file};
  planner::PlanningProblem p;
  const planner::SolverOptions& o = s.planner.options;
  p.limits = s.planner.limits;
  p.weights = s.planner.weights;
  p.horizon = s.planner.horizon;
  p.dt = s.planner.dt;
  if (std::string e = planner::validate_options(o); !e.empty()) {
    const auto colon = e.find(':');
    r.fail("planner." + e.substr(0, colon), e.substr(colon + 2));
  }
  if (std::string e = planner::linear_solver_unavailable(o.linear_solver); !e.empty())
    r.fail("planner.linear_solver", e.substr(e.find(':') + 2));
  // A straight corridor stands in for the ones the loop will build.
  p.vehicle = s.ego.vehicle;
  p.target_speed = s.ego.target_speed;
  p.start.v = s.ego.start_speed;
  p.reference = {{0.0, 0.0}, {10.0, 0.0}};
  p.left = {{0.0, 2.0}, {10.0, 2.0}};
  p.right = {{0.0, -2.0}, {10.0, -2.0}};
  if (std::string e = planner::validate_problem(p); !e.empty()) {
    const auto colon = e.find(':');
    const std::string field = e.substr(0, colon);
    const std::string where = field.rfind("vehicle.", 0) == 0 ? "ego." + field
                              : field == "target_speed"       ? "ego.target_speed"
                              : field == "start.v"            ? "ego.start.speed"
                                                              : "planner." + field;
    r.fail(where, e.substr(colon + 2));
  }
}

}  // namespace sim
