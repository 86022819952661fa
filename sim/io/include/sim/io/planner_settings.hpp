#pragma once
/// @file planner_settings.hpp
/// Everything a run configures for the planner (options, limits, weights, horizon, dt) as one
/// plain struct, and the one table of its fields by name. The scenario reader (a scenario's
/// `planner:` overrides), the problem files (limits, weights, horizon, dt), the problem log's
/// options, run.json and its readers all go through this table, so a field has one name, one
/// type and one default (the struct's).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/types.hpp"

namespace sim {

struct PlannerSettings {
  planner::SolverOptions options;
  planner::Limits limits;
  planner::Weights weights;
  double horizon = planner::kDefaultHorizon;  ///< [s]
  double dt = planner::kDefaultDt;            ///< [s]
};

/// The closed loop covers the car with six circles instead of the paper's two: the smallest gap
/// they pass is narrower (scripts/circles_gap.py), which decides one-lane streets, junctions
/// whose lanes jog sideways and kinks in narrow lanes; on the narrow families six succeed in 31
/// of 41 draws where four succeed in 15 (campaign circles6); see the README, "Collision circles".
inline constexpr int kClosedLoopCircles = 6;

/// The planner settings of the closed loop before a scenario's overrides: the planner's defaults,
/// except that the cold guess tracks the reference clamped into the corridor (it moves over
/// before a parked car instead of driving into it, as the paper's guess does), and the car is
/// covered by kClosedLoopCircles circles.
PlannerSettings closed_loop_defaults();

/// Which part of PlannerSettings a field belongs to. Limits and weights are nested in files
/// ({"limits": {"a_max": 2.5}}, a scenario's `limits.a_max`); the others stand at the top level.
enum class SettingGroup { kOption, kLimit, kWeight, kProblem /* horizon, dt */ };

enum class SettingKind {
  kNumber,  ///< a finite double
  /// a finite double, or none: null in JSON, null or ~ in YAML (a time budget: no cutoff)
  kOptionalNumber,
  kCount,    ///< a positive integer
  kInteger,  ///< any integer
  kFlag,     ///< true or false
  kChoice,   ///< one of `choices`
  kText,     ///< any string
};

struct SettingField {
  SettingGroup group;
  const char* key;  ///< within its group ("a_max", "tol")
  SettingKind kind;
  /// May a scenario's `planner:` override it? (Not the Ipopt internals that only the problem
  /// log records.)
  bool in_scenarios;
  std::vector<std::string> choices;  ///< kChoice
  /// The value as JSON (number, integer, boolean or string by kind; null for an absent optional
  /// number).
  nlohmann::json (*get)(const PlannerSettings&);
  /// Sets the value from JSON of the field's kind (checked by the caller: see read_setting).
  void (*set)(PlannerSettings&, const nlohmann::json&);

  /// "limits.a_max", "weights.lat", "tol": the name in scenarios and messages.
  std::string name() const;
};

/// Every field, in a fixed order.
const std::vector<SettingField>& setting_fields();
/// The field named `name` ("limits.a_max", "horizon"), or null.
const SettingField* find_setting(const std::string& name);

using SettingGroups = std::vector<SettingGroup>;

/// The fields of `groups` as one JSON object by key.
nlohmann::json settings_json(const PlannerSettings& s, const SettingGroups& groups);
/// Sets `field` from `value`; throws InputError naming `file` and `where` if the value is not
/// of the field's kind ("expected a number", "expected true or false", "expected ldl, mumps,
/// ..., got 'x'").
void read_setting(const SettingField& field, const nlohmann::json& value, const std::string& file,
                  const std::string& where, PlannerSettings* s);
/// Reads the fields of `groups` from the object `j` (keys as in settings_json). A key that is
/// not a field is an error unless it is in `extra`; a missing key keeps the value in `s` unless
/// `all_required`. `prefix` is put before keys in messages ("limits.", "options.").
void read_settings_json(const nlohmann::json& j, const SettingGroups& groups,
                        const std::string& file, const std::string& prefix, bool all_required,
                        const std::vector<std::string>& extra, PlannerSettings* s);

}  // namespace sim
