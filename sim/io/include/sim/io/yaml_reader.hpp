#pragma once
/// @file yaml_reader.hpp
/// The one reader of the YAML input files (scenarios, campaign files, random families): typed
/// values with their ranges, mappings with known and unique keys, and errors (InputError) that
/// name the file and the field.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <utility>

#include "sim/io/errors.hpp"

namespace sim {

/// Reads the nodes of one YAML file. Every failure throws InputError(file, field, what), the
/// field prefixed by `where` (a document inside another file: "families[0].family").
struct YamlReader {
  explicit YamlReader(std::string file_, std::string where_ = "")
      : file(std::move(file_)), where(std::move(where_)) {}

  std::string file;
  std::string where;  ///< prefix of every field ("" at the top level of `file`)

  /// `field` with the `where` prefix.
  std::string field_path(const std::string& field) const;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;

  /// `n` must be a mapping with plain keys, each in `allowed` and each once (YAML keeps the first
  /// of two equal keys silently; a second one is almost always a typo).
  void keys(const YAML::Node& n, const std::set<std::string>& allowed,
            const std::string& field) const;

  /// `n` must be a mapping with plain keys, none twice (any key allowed: names chosen by the
  /// file, as sweep paths or configuration names).
  void unique_keys(const YAML::Node& n, const std::string& field) const;

  /// A number in [lo, hi] (or (lo, hi] if `lo_open`), with the range in the message.
  void in_range(double v, double lo, double hi, const std::string& field, const char* unit = "",
                bool lo_open = false) const;

  /// A list of at most `most` entries.
  void list_size(const YAML::Node& n, size_t most, const std::string& field) const;

  /// A finite number.
  double number(const YAML::Node& n, const std::string& field) const;

  /// `parent[key]` as a finite number, `fallback` if absent and not `required`.
  double number(const YAML::Node& parent, const std::string& key, const std::string& field,
                double fallback, bool required) const;

  /// `parent[key]` as an integer (|v| <= 1e9), `fallback` if absent and not `required`.
  int integer(const YAML::Node& parent, const std::string& key, const std::string& field,
              int fallback, bool required) const;

  /// `parent[key]` as a string, `fallback` if absent and not `required`.
  std::string text(const YAML::Node& parent, const std::string& key, const std::string& field,
                   const std::string& fallback, bool required) const;

  /// v >= lo (v > lo if `strict`).
  void at_least(double v, double lo, const std::string& field, bool strict = false) const;

 private:
  // keys() and unique_keys(): `allowed` null allows any key.
  void check_keys(const YAML::Node& n, const std::set<std::string>* allowed,
                  const std::string& field) const;
};

/// The YAML document of `path`; throws InputError(path, "", ...) if it cannot be read or parsed
/// ("malformed YAML: ...").
YAML::Node load_yaml_file(const std::string& path);

}  // namespace sim
