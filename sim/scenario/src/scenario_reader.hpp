#pragma once
/// @file scenario_reader.hpp
/// The scenario reader's YAML helpers (private to sim_scenario): the shared YAML reader with the
/// scenario's limits and lists, and paths relative to the scenario file.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim/io/yaml_reader.hpp"

namespace sim::scenario_yaml {

inline constexpr size_t kMaxRouteEdges = 1000, kMaxParked = 1000, kMaxFlows = 100;
inline constexpr double kMaxPos = 1e5;        // along a lane [m]
inline constexpr double kMaxDuration = 3600;  // [s]
inline constexpr int kMaxLane = 15;

// The shared reader (sim/io/yaml_reader.hpp) with the scenario's lists of edge ids.
struct Reader : YamlReader {
  using YamlReader::YamlReader;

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
};

/// `rel` relative to the scenario file's folder (absolute paths stay as they are).
inline std::string resolve(const std::string& scenario_file, const std::string& rel) {
  namespace fs = std::filesystem;
  const fs::path p(rel);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

}  // namespace sim::scenario_yaml
