#include "sim/io/loop_settings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/io/errors.hpp"

namespace sim {
namespace {

constexpr double kMaxDuration = 3600;  // [s], as a scenario's duration

LoopField number(const char* key, double lo, double hi, bool lo_open, const char* unit,
                 double LoopSettings::*m, double LoopSettings::*at_most = nullptr) {
  return {key, SettingKind::kNumber, lo, hi, lo_open, unit, m, nullptr, at_most};
}

LoopField integer(const char* key, double lo, double hi, int LoopSettings::*m) {
  return {key, SettingKind::kInteger, lo, hi, false, "", nullptr, m, nullptr};
}

}  // namespace

std::string LoopField::name() const { return std::string("loop.") + key; }

double LoopField::get(const LoopSettings& s) const {
  return kind == SettingKind::kInteger ? s.*integer : s.*number;
}

void LoopField::set(LoopSettings& s, double v) const {
  if (kind == SettingKind::kInteger) {
    s.*integer = static_cast<int>(v);
  } else {
    s.*number = v;
  }
}

double LoopField::upper(const LoopSettings& s) const {
  return at_most != nullptr ? std::min(hi, s.*at_most) : hi;
}

std::string LoopField::check(const LoopSettings& s, double v) const {
  if (kind == SettingKind::kInteger && (v != std::floor(v) || std::abs(v) > 1e9))
    return "expected an integer";
  const double top = upper(s);
  if ((lo_open ? v > lo : v >= lo) && v <= top) return "";
  std::ostringstream os;
  os << "expected a number in " << (lo_open ? "(" : "[") << lo << ", " << top << "]" << unit
     << ", got " << v;
  return os.str();
}

const std::vector<LoopField>& loop_fields() {
  static const std::vector<LoopField> fields = {
      number("plan_period", 0.02, 1.0, false, " s", &LoopSettings::plan_period),
      number("ego_step", 0.001, 0.1, false, " s (at most loop.plan_period)",
             &LoopSettings::ego_step, &LoopSettings::plan_period),
      number("obstacle_margin", 0.0, 2.0, false, " m", &LoopSettings::obstacle_margin),
      number("squeeze_margin", 0.0, 2.0, false, " m", &LoopSettings::squeeze_margin),
      number("squeeze_speed", 0.0, 50.0, true, " m/s", &LoopSettings::squeeze_speed),
      number("squeeze_slack", 0.0, 5.0, false, " m", &LoopSettings::squeeze_slack),
      number("stuck_time", 0.0, kMaxDuration, true, " s", &LoopSettings::stuck_time),
      integer("max_failed_cycles", 1, 100000, &LoopSettings::max_failed_cycles),
      number("goal_tolerance", 0.0, 50.0, false, " m", &LoopSettings::goal_tolerance),
      number("oncoming_terminal", 0.0, 20.0, false, " s", &LoopSettings::oncoming_terminal),
  };
  return fields;
}

nlohmann::json loop_settings_json(const LoopSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const LoopField& f : loop_fields()) {
    if (f.kind == SettingKind::kInteger) {
      j[f.key] = s.*f.integer;
    } else {
      j[f.key] = s.*f.number;
    }
  }
  return j;
}

LoopSettings loop_settings_from_json(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(file, "loop", "expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const auto& fs = loop_fields();
    if (std::none_of(fs.begin(), fs.end(), [&](const LoopField& f) { return it.key() == f.key; }))
      throw InputError(file, "loop." + it.key(), "unknown key");
  }
  LoopSettings s;
  for (const LoopField& f : loop_fields()) {
    if (!j.contains(f.key)) continue;
    const nlohmann::json& v = j.at(f.key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw InputError(file, f.name(), "expected a number");
    if (std::string why = f.check(s, v.get<double>()); !why.empty())
      throw InputError(file, f.name(), why);
    f.set(s, v.get<double>());
  }
  return s;
}

}  // namespace sim
