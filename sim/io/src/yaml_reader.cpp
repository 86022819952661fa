#include "sim/io/yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace sim {

std::string YamlReader::field_path(const std::string& field) const {
  if (where.empty()) return field;
  return field.empty() ? where : where + "." + field;
}

void YamlReader::fail(const std::string& field, const std::string& what) const {
  throw InputError(file, field_path(field), what);
}

// Both checks in one pass, so that the first offending key is the one named.
void YamlReader::keys(const YAML::Node& n, const std::set<std::string>& allowed,
                      const std::string& field) const {
  check_keys(n, &allowed, field);
}

void YamlReader::unique_keys(const YAML::Node& n, const std::string& field) const {
  check_keys(n, nullptr, field);
}

void YamlReader::check_keys(const YAML::Node& n, const std::set<std::string>* allowed,
                            const std::string& field) const {
  if (!n.IsMap()) fail(field, "expected a mapping");
  std::set<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) fail(field, "expected a mapping with plain keys");
    const std::string k = it->first.Scalar();
    const std::string f = field.empty() ? k : field + "." + k;
    if (allowed != nullptr && !allowed->count(k)) fail(f, "unknown key");
    if (!seen.insert(k).second) fail(f, "duplicate key");
  }
}

void YamlReader::in_range(double v, double lo, double hi, const std::string& field,
                          const char* unit, bool lo_open) const {
  if ((lo_open ? v > lo : v >= lo) && v <= hi) return;
  std::ostringstream os;
  os << "expected a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "]" << unit
     << ", got " << v;
  fail(field, os.str());
}

void YamlReader::list_size(const YAML::Node& n, size_t most, const std::string& field) const {
  if (n.size() > most)
    fail(field, "has " + std::to_string(n.size()) + " entries, at most " + std::to_string(most) +
                    " allowed");
}

double YamlReader::number(const YAML::Node& n, const std::string& field) const {
  if (!n || !n.IsScalar()) fail(field, "expected a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(field, "expected a number, got '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(field, "expected a finite number, got '" + n.Scalar() + "'");
  return v;
}

double YamlReader::number(const YAML::Node& parent, const std::string& key,
                          const std::string& field, double fallback, bool required) const {
  const YAML::Node n = parent[key];
  if (!n) {
    if (required) fail(field, "missing (expected a number)");
    return fallback;
  }
  return number(n, field);
}

int YamlReader::integer(const YAML::Node& parent, const std::string& key, const std::string& field,
                        int fallback, bool required) const {
  const double v = number(parent, key, field, fallback, required);
  if (v != std::floor(v) || std::abs(v) > 1e9) fail(field, "expected an integer");
  return static_cast<int>(v);
}

std::string YamlReader::text(const YAML::Node& parent, const std::string& key,
                             const std::string& field, const std::string& fallback,
                             bool required) const {
  const YAML::Node n = parent[key];
  if (!n) {
    if (required) fail(field, "missing (expected a string)");
    return fallback;
  }
  if (!n.IsScalar()) fail(field, "expected a string");
  return n.Scalar();
}

void YamlReader::at_least(double v, double lo, const std::string& field, bool strict) const {
  if (strict ? !(v > lo) : !(v >= lo)) {
    std::ostringstream os;
    os << "expected a number " << (strict ? "> " : ">= ") << lo << ", got " << v;
    fail(field, os.str());
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, "", std::string("malformed YAML: ") + e.what());
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("cannot read: ") + e.what());
  }
}

}  // namespace sim
