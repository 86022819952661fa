#pragma once
/// @file loop_settings.hpp
/// The settings of the closed loop itself (a scenario's `loop:` section) as one plain struct, and
/// the one table of its fields: name, kind, default (the struct's) and range. The scenario reader
/// and run.json (all fields under "loop") go through this table.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/io/planner_settings.hpp"

namespace sim {

struct LoopSettings {
  double plan_period = 0.1;      ///< [s] between planner calls (and SUMO steps)
  double ego_step = 0.01;        ///< [s] integration step of the ego
  double obstacle_margin = 0.3;  ///< parked cars' footprints are inflated by this [m]
  /// Where the margin closes the corridor beside parked cars, they are passed with this one,
  /// at most at squeeze_speed (CorridorRequest::squeeze_margin) [m]; at least obstacle_margin:
  /// never.
  double squeeze_margin = 0.1;
  double squeeze_speed = 5.0;  ///< [m/s]
  /// Parked cars beside an open gap that leaves less than this beyond the narrowest corridor the
  /// circles pass, where the reference runs into them, are squeezed too
  /// (CorridorRequest::squeeze_slack) [m]; 0: only where the corridor is blocked.
  double squeeze_slack = 0.5;
  double stuck_time = 10.0;     ///< no progress for this long ends the run as stuck [s]
  int max_failed_cycles = 10;   ///< this many planner failures in a row: planner_failure
  double goal_tolerance = 1.0;  ///< the goal counts as reached this close before it [m]
  /// Oncoming traffic's last predicted box reaches this long further along its path, so that no
  /// plan ends where it arrives just after the horizon (PredictionMargins::terminal) [s]. Off by
  /// default: with 3 s, plans waited at junctions for oncoming cars they had room to turn before
  /// (README, issue 8 tenth round).
  double oncoming_terminal = 0.0;
};

struct LoopField {
  const char* key;   ///< "plan_period": `loop.plan_period` in scenarios and messages
  SettingKind kind;  ///< kNumber or kInteger
  /// The value's range [lo, hi] ((lo, hi] if lo_open); for ego_step hi is at most plan_period.
  double lo, hi;
  bool lo_open;
  const char* unit;              ///< appended to the range in messages (" s", " m", "")
  double LoopSettings::*number;  ///< kNumber: the member
  int LoopSettings::*integer;    ///< kInteger: the member
  /// A field whose value bounds this one from above (ego_step: plan_period), or null.
  double LoopSettings::*at_most;

  /// "loop.plan_period".
  std::string name() const;
  /// The value as a double (an integer field's converted).
  double get(const LoopSettings& s) const;
  void set(LoopSettings& s, double v) const;
  /// The upper end of the range given the other fields of `s`.
  double upper(const LoopSettings& s) const;
  /// "" if v is in range (and an integer where it must be), else why not ("expected a number in
  /// [0.02, 1] s, got 3").
  std::string check(const LoopSettings& s, double v) const;
};

/// The fields in the order they are read (plan_period before ego_step, which it bounds).
const std::vector<LoopField>& loop_fields();

/// Every field, by key.
nlohmann::json loop_settings_json(const LoopSettings& s);
/// The fields of `j` (an object; absent ones keep their defaults); errors name `file` and
/// `loop.<field>`.
LoopSettings loop_settings_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace sim
