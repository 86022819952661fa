#pragma once
/// @file expand.hpp
/// A campaign expanded into its runs: every (scenario, swept values, seed) case under every
/// configuration, each with a stable id derived from its resolved content.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sim/campaign/campaign_file.hpp"

namespace sim::campaign {

struct RunSpec {
  std::string id;        ///< `<scenario>.<config>.<hash>`; the hash covers the resolved content
  std::string case_id;   ///< the same without the configuration: pairs runs across configurations
  std::string scenario;  ///< the scenario's name
  std::string source;    ///< scenario file (relative to the campaign file) or `family:<name>`
  std::string family;    ///< family name, empty for scenario files
  std::string map;       ///< the map's file name
  std::vector<std::pair<std::string, std::string>> params;  ///< swept path, value
  std::uint64_t seed = 0;
  std::string config;
  std::string expect;
  std::string document;  ///< the resolved scenario (YAML) with absolute map and route paths
};

/// Expands and validates every run (each resolved scenario is loaded and checked against its
/// map, its planner overrides applied). Throws InputError naming the campaign file and entry.
std::vector<RunSpec> expand_campaign(const CampaignSpec& spec);

/// The resolved scenario as a file to be written at `file`: map and route file relative to it.
std::string scenario_text(const RunSpec& run, const std::string& file);

/// 64-bit FNV-1a of a text, as 16 hex digits.
std::string content_hash(const std::string& text);

}  // namespace sim::campaign
