#pragma once
/// @file scenario_reader.hpp
/// The scenario reader's YAML helpers (private to sim_scenario): typed values with their ranges,
/// and errors that name the file and the field.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/errors.hpp"

namespace sim::scenario_yaml {

inline constexpr size_t kMaxRouteEdges = 1000, kMaxParked = 1000, kMaxFlows = 100;
inline constexpr double kMaxPos = 1e5;        // along a lane [m]
inline constexpr double kMaxDuration = 3600;  // [s]
inline constexpr int kMaxLane = 15;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(file, field, what);
  }

  void keys(const YAML::Node& n, const std::set<std::string>& allowed,
            const std::string& field) const {
    if (!n.IsMap()) fail(field, "expected a mapping");
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!it->first.IsScalar()) fail(field, "expected a mapping with plain keys");
      const std::string k = it->first.as<std::string>();
      const std::string f = field.empty() ? k : field + "." + k;
      if (!allowed.count(k)) fail(f, "unknown key");
      // YAML keeps the first of two equal keys silently; a second one is almost always a typo.
      if (!seen.insert(k).second) fail(f, "duplicate key");
    }
  }

  // A number in [lo, hi] (the range keeps the work of a run bounded), with the range in the
  // message.
  void in_range(double v, double lo, double hi, const std::string& field, const char* unit = "",
                bool lo_open = false) const {
    if ((lo_open ? v > lo : v >= lo) && v <= hi) return;
    std::ostringstream os;
    os << "expected a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << unit
       << ", got " << v;
    fail(field, os.str());
  }

  void list_size(const YAML::Node& n, size_t most, const std::string& field) const {
    if (n.size() > most)
      fail(field, "has " + std::to_string(n.size()) + " entries, at most " + std::to_string(most) +
                      " allowed");
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n || !n.IsScalar()) fail(field, "expected a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "expected a finite number, got '" + n.Scalar() + "'");
    return v;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& field,
                double fallback, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a number)");
      return fallback;
    }
    return number(n, field);
  }

  int integer(const YAML::Node& parent, const std::string& key, const std::string& field,
              int fallback, bool required) const {
    const double v = number(parent, key, field, fallback, required);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(field, "expected an integer");
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& parent, const std::string& key, const std::string& field,
                   const std::string& fallback, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a string)");
      return fallback;
    }
    if (!n.IsScalar()) fail(field, "expected a string");
    return n.Scalar();
  }

  std::vector<std::string> strings(const YAML::Node& parent, const std::string& key,
                                   const std::string& field, bool required) const {
    const YAML::Node n = parent[key];
    if (!n) {
      if (required) fail(field, "missing (expected a list of edge ids)");
      return {};
    }
    if (!n.IsSequence() || n.size() == 0) fail(field, "expected a non-empty list of edge ids");
    list_size(n, kMaxRouteEdges, field);
    std::vector<std::string> out;
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) fail(field + "[" + std::to_string(i) + "]", "expected an edge id");
      out.push_back(n[i].Scalar());
    }
    return out;
  }

  void at_least(double v, double lo, const std::string& field, bool strict = false) const {
    if (strict ? !(v > lo) : !(v >= lo)) {
      std::ostringstream os;
      os << "expected a number " << (strict ? "> " : ">= ") << lo << ", got " << v;
      fail(field, os.str());
    }
  }
};

/// `rel` relative to the scenario file's folder (absolute paths stay as they are).
inline std::string resolve(const std::string& scenario_file, const std::string& rel) {
  namespace fs = std::filesystem;
  const fs::path p(rel);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

}  // namespace sim::scenario_yaml
