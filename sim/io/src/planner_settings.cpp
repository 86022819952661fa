#include "sim/io/planner_settings.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/io/enum_names.hpp"
#include "sim/io/errors.hpp"

namespace sim {
namespace {

using nlohmann::json;
using planner::ProjectionMethod;
using K = SettingKind;

constexpr EnumName<ProjectionMethod> kProjectionNames[] = {{ProjectionMethod::kIndex, "index"},
                                                           {ProjectionMethod::kLinear, "linear"}};

// One row per field: its group, key, kind, whether scenarios may set it, and its accessors (the
// member it reads and writes). A macro per group keeps each row to one line.
#define TB_OPTION(key, kind, scen)                                         \
  SettingField {                                                           \
    SettingGroup::kOption, #key, kind, scen, {},                           \
        [](const PlannerSettings& s) -> json { return s.options.key; },    \
        [](PlannerSettings& s, const json& v) { v.get_to(s.options.key); } \
  }
#define TB_PART(group, part, key)                                       \
  SettingField {                                                        \
    group, #key, K::kNumber, true, {},                                  \
        [](const PlannerSettings& s) -> json { return s.part.key; },    \
        [](PlannerSettings& s, const json& v) { v.get_to(s.part.key); } \
  }
#define TB_LIMIT(key) TB_PART(SettingGroup::kLimit, limits, key)
#define TB_WEIGHT(key) TB_PART(SettingGroup::kWeight, weights, key)
#define TB_PROBLEM(key)                                            \
  SettingField {                                                   \
    SettingGroup::kProblem, #key, K::kNumber, true, {},            \
        [](const PlannerSettings& s) -> json { return s.key; },    \
        [](PlannerSettings& s, const json& v) { v.get_to(s.key); } \
  }

// An optional number: null when absent.
json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
std::optional<double> optional_from(const json& v) {
  return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
}

std::vector<SettingField> make_fields() {
  SettingField linear_solver = TB_OPTION(linear_solver, K::kChoice, true);
  linear_solver.choices = {"ldl", "mumps", "ma27", "ma57", "ma97"};
  SettingField time_budget{
      SettingGroup::kOption,
      "time_budget_ms",
      K::kOptionalNumber,
      true,
      {},
      [](const PlannerSettings& s) -> json { return optional_json(s.options.time_budget_ms); },
      [](PlannerSettings& s, const json& v) { s.options.time_budget_ms = optional_from(v); }};
  SettingField projection{SettingGroup::kOption,
                          "projection",
                          K::kChoice,
                          true,
                          {"index", "linear"},
                          [](const PlannerSettings& s) -> json {
                            return enum_name(kProjectionNames, s.options.projection);
                          },
                          [](PlannerSettings& s, const json& v) {
                            s.options.projection =
                                *enum_value(kProjectionNames, v.get<std::string>());
                          }};
  return {
      TB_PROBLEM(horizon),
      TB_PROBLEM(dt),
      TB_OPTION(quadrature_order, K::kCount, true),
      linear_solver,
      TB_OPTION(exact_hessian, K::kFlag, true),
      projection,
      TB_OPTION(smooth_corridor, K::kFlag, true),
      TB_OPTION(resample_corridor, K::kFlag, false),
      TB_OPTION(resample_step, K::kNumber, true),
      TB_OPTION(smoothing_max_cut, K::kNumber, true),
      TB_OPTION(smoothing_max_bulge, K::kNumber, false),
      TB_OPTION(smoothing_min_radius, K::kNumber, true),
      TB_OPTION(num_circles, K::kCount, true),
      TB_OPTION(smooth_huber, K::kFlag, true),
      time_budget,
      TB_OPTION(max_iterations, K::kCount, true),
      TB_OPTION(tol, K::kNumber, true),
      TB_OPTION(constr_viol_tol, K::kNumber, false),
      TB_OPTION(warm_start, K::kFlag, true),
      TB_OPTION(reuse_solver, K::kFlag, true),
      TB_OPTION(reuse_structure, K::kFlag, true),
      TB_OPTION(fast_ipopt_clock, K::kFlag, false),
      TB_OPTION(mu_strategy, K::kText, false),
      TB_OPTION(nlp_scaling, K::kText, true),
      TB_OPTION(warm_mu_init, K::kNumber, true),
      TB_OPTION(cold_bound_push, K::kNumber, false),
      TB_OPTION(warm_bound_push, K::kNumber, false),
      TB_OPTION(warm_slack_push, K::kNumber, false),
      TB_OPTION(warm_mult_push, K::kNumber, false),
      TB_OPTION(warm_tail_steps, K::kInteger, false),
      TB_OPTION(mumps_mem_percent, K::kInteger, false),
      TB_OPTION(guess_follows_corridor, K::kFlag, false),
      TB_OPTION(p_gain_speed, K::kNumber, false),
      TB_OPTION(p_preview_min, K::kNumber, false),
      TB_OPTION(p_preview_time, K::kNumber, false),
      TB_OPTION(recovery_rate, K::kNumber, false),
      TB_OPTION(print_level, K::kInteger, false),
      TB_LIMIT(steer_max),
      TB_LIMIT(steer_rate_max),
      TB_LIMIT(a_min),
      TB_LIMIT(a_max),
      TB_LIMIT(j_min),
      TB_LIMIT(j_max),
      TB_LIMIT(centri_acc_max),
      TB_LIMIT(centri_jerk_max),
      TB_LIMIT(theta_diff_max),
      TB_WEIGHT(centri_acc),
      TB_WEIGHT(centri_jerk),
      TB_WEIGHT(dkappa),
      TB_WEIGHT(jerk),
      TB_WEIGHT(lat),
      TB_WEIGHT(speed),
      TB_WEIGHT(huber_lat),
      TB_WEIGHT(huber_speed),
      TB_WEIGHT(terminal),
  };
}

#undef TB_OPTION
#undef TB_PART
#undef TB_LIMIT
#undef TB_WEIGHT
#undef TB_PROBLEM

std::string choices_text(const std::vector<std::string>& c) {
  std::string out;
  for (size_t i = 0; i < c.size(); ++i)
    out += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + c[i];
  return out;
}

bool in(const SettingGroups& groups, SettingGroup g) {
  return std::find(groups.begin(), groups.end(), g) != groups.end();
}

}  // namespace

PlannerSettings closed_loop_defaults() {
  PlannerSettings s;
  s.options.guess_follows_corridor = true;
  s.options.num_circles = kClosedLoopCircles;
  return s;
}

std::string SettingField::name() const {
  switch (group) {
    case SettingGroup::kLimit:
      return std::string("limits.") + key;
    case SettingGroup::kWeight:
      return std::string("weights.") + key;
    default:
      return key;
  }
}

const std::vector<SettingField>& setting_fields() {
  static const std::vector<SettingField> fields = make_fields();
  return fields;
}

const SettingField* find_setting(const std::string& name) {
  for (const SettingField& f : setting_fields()) {
    if (f.name() == name) return &f;
  }
  return nullptr;
}

json settings_json(const PlannerSettings& s, const SettingGroups& groups) {
  json j = json::object();
  for (const SettingField& f : setting_fields()) {
    if (in(groups, f.group)) j[f.key] = f.get(s);
  }
  return j;
}

void read_setting(const SettingField& f, const json& v, const std::string& file,
                  const std::string& where, PlannerSettings* s) {
  auto fail = [&](const std::string& what) { throw InputError(file, where, what); };
  switch (f.kind) {
    case K::kNumber:
      if (!v.is_number()) fail("expected a number, got " + v.dump());
      if (!std::isfinite(v.get<double>())) fail("expected a finite number");
      break;
    case K::kOptionalNumber:
      if (!v.is_null() && !v.is_number()) fail("expected a number or null, got " + v.dump());
      if (v.is_number() && !std::isfinite(v.get<double>())) fail("expected a finite number");
      break;
    case K::kCount:
      if (!v.is_number_integer() || v.get<long long>() < 1) fail("expected a positive integer");
      if (v.get<long long>() > 1000000000) fail("expected an integer of at most 1e9");
      break;
    case K::kInteger:
      if (!v.is_number_integer()) fail("expected an integer, got " + v.dump());
      break;
    case K::kFlag:
      if (!v.is_boolean()) fail("expected true or false, got " + v.dump());
      break;
    case K::kChoice:
      if (!v.is_string() ||
          std::find(f.choices.begin(), f.choices.end(), v.get<std::string>()) == f.choices.end()) {
        fail("expected " + choices_text(f.choices) + ", got " +
             (v.is_string() ? "'" + v.get<std::string>() + "'" : v.dump()));
      }
      break;
    case K::kText:
      if (!v.is_string()) fail("expected a string, got " + v.dump());
      break;
  }
  f.set(*s, v);
}

void read_settings_json(const json& j, const SettingGroups& groups, const std::string& file,
                        const std::string& prefix, bool all_required,
                        const std::vector<std::string>& extra, PlannerSettings* s) {
  if (!j.is_object()) {
    throw InputError(file, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1),
                     "expected an object");
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    const bool known = std::any_of(
        setting_fields().begin(), setting_fields().end(),
        [&](const SettingField& f) { return in(groups, f.group) && it.key() == f.key; });
    if (!known && std::find(extra.begin(), extra.end(), it.key()) == extra.end())
      throw InputError(file, prefix + it.key(), "unknown key");
  }
  for (const SettingField& f : setting_fields()) {
    if (!in(groups, f.group)) continue;
    if (!j.contains(f.key)) {
      if (all_required) throw InputError(file, prefix + f.key, "missing");
      continue;
    }
    read_setting(f, j.at(f.key), file, prefix + f.key, s);
  }
}

}  // namespace sim
