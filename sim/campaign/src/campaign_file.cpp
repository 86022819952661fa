#include "sim/campaign/campaign_file.hpp"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/io/errors.hpp"
#include "sim/io/yaml_reader.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;

// The shared reader (sim/io/yaml_reader.hpp) with the campaign file's numbers in a range, seeds
// and names.
struct Reader : YamlReader {
  using YamlReader::YamlReader;

  using YamlReader::number;
  using YamlReader::text;

  double number(const YAML::Node& n, const std::string& field, double lo, double hi) const {
    double v = 0;
    if (!n.IsScalar()) fail(field, "expected a number");
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << "expected a number in [" << lo << ", " << hi << "], got '" << n.Scalar() << "'";
      fail(field, os.str());
    }
    return v;
  }

  std::uint64_t seed(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field, 0, 4e15);
    if (v != std::floor(v)) fail(field, "expected a non-negative integer");
    return static_cast<std::uint64_t>(v);
  }

  /// `seeds: N` (1..N) or a non-empty list of distinct seeds.
  std::vector<std::uint64_t> seeds(const YAML::Node& n, const std::string& field) const {
    std::vector<std::uint64_t> out;
    if (n.IsScalar()) {
      const double k = number(n, field, 1, 100000);
      if (k != std::floor(k)) fail(field, "expected a count or a list of seeds");
      for (std::uint64_t s = 1; s <= static_cast<std::uint64_t>(k); ++s) out.push_back(s);
      return out;
    }
    if (!n.IsSequence() || n.size() == 0) fail(field, "expected a count or a non-empty list");
    std::set<std::uint64_t> seen;
    for (size_t i = 0; i < n.size(); ++i) {
      const auto s = seed(n[i], field + "[" + std::to_string(i) + "]");
      if (!seen.insert(s).second) fail(field, "seed " + std::to_string(s) + " twice");
      out.push_back(s);
    }
    return out;
  }

  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(field, "expected a non-empty string");
    return n.Scalar();
  }
};

bool valid_name(const std::string& s) {
  return !s.empty() && s.size() <= 64 &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") == std::string::npos;
}

std::vector<std::string> expand_glob(const std::string& pattern) {
  std::vector<std::string> out;
  glob_t g{};
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

// `{from, to, step}` as the list of values it stands for (at most 10000).
std::vector<YAML::Node> range_values(const Reader& r, const YAML::Node& n, const std::string& f) {
  r.keys(n, {"from", "to", "step"}, f);
  for (const char* k : {"from", "to", "step"})
    if (!n[k]) r.fail(f + "." + k, "missing");
  const double from = r.number(n["from"], f + ".from", -1e9, 1e9);
  const double to = r.number(n["to"], f + ".to", -1e9, 1e9);
  const double step = r.number(n["step"], f + ".step", 1e-9, 1e9);
  if (to < from) r.fail(f, "expected from <= to");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > 10000) r.fail(f, "more than 10000 values");
  std::vector<YAML::Node> out;
  for (int k = 0; k < static_cast<int>(count); ++k) {
    std::ostringstream os;
    os.precision(10);
    os << from + k * step;  // 10 digits: the accumulated rounding does not show in the id
    out.emplace_back(YAML::Load(os.str()));
  }
  return out;
}

std::vector<Sweep> read_sweeps(const Reader& r, const YAML::Node& n, const std::string& f) {
  if (!n.IsMap() || n.size() == 0) r.fail(f, "expected a mapping of field paths to values");
  r.unique_keys(n, f);
  std::vector<Sweep> out;
  for (auto it = n.begin(); it != n.end(); ++it) {
    Sweep s;
    s.path = it->first.as<std::string>();
    const std::string g = f + "." + s.path;
    if (s.path.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_.[]") != std::string::npos)
      r.fail(g, "not a field path (e.g. ego.target_speed, parked[0].lat)");
    if (it->second.IsMap()) {
      s.values = range_values(r, it->second, g);
    } else if (it->second.IsSequence() && it->second.size() > 0) {
      for (size_t i = 0; i < it->second.size(); ++i) {
        if (!it->second[i].IsScalar())
          r.fail(g + "[" + std::to_string(i) + "]", "expected a scalar");
        s.values.push_back(it->second[i]);
      }
    } else {
      r.fail(g, "expected a non-empty list of values or {from, to, step}");
    }
    out.push_back(std::move(s));
  }
  return out;
}

ScenarioEntry read_scenario_entry(const Reader& r, const YAML::Node& n, const std::string& f,
                                  const fs::path& base) {
  ScenarioEntry e;
  e.where = f;
  if (n.IsScalar()) {
    YAML::Node m;
    m["files"] = n;
    return read_scenario_entry(r, m, f, base);
  }
  r.keys(n, {"files", "sweep", "combine", "seeds"}, f);
  if (!n["files"]) r.fail(f + ".files", "missing");
  std::vector<std::string> patterns;
  if (n["files"].IsScalar()) {
    patterns.push_back(r.text(n["files"], f + ".files"));
  } else if (n["files"].IsSequence() && n["files"].size() > 0) {
    for (size_t i = 0; i < n["files"].size(); ++i)
      patterns.push_back(r.text(n["files"][i], f + ".files[" + std::to_string(i) + "]"));
  } else {
    r.fail(f + ".files", "expected a file, a glob or a non-empty list of them");
  }
  for (const auto& p : patterns) {
    const auto found = expand_glob((base / p).lexically_normal().string());
    if (found.empty()) r.fail(f + ".files", "'" + p + "' matches no file");
    for (const auto& x : found) {
      if (!fs::is_regular_file(x)) r.fail(f + ".files", "'" + x + "' is not a file");
      if (std::find(e.files.begin(), e.files.end(), x) == e.files.end()) e.files.push_back(x);
    }
  }
  if (n["sweep"]) e.sweeps = read_sweeps(r, n["sweep"], f + ".sweep");
  if (n["combine"]) {
    const std::string c = r.text(n["combine"], f + ".combine");
    if (c == "product")
      e.combine = Combine::kProduct;
    else if (c == "zip")
      e.combine = Combine::kZip;
    else
      r.fail(f + ".combine", "expected product or zip, got '" + c + "'");
    if (e.combine == Combine::kZip)
      for (const auto& s : e.sweeps)
        if (s.values.size() != e.sweeps.front().values.size())
          r.fail(f + ".sweep." + s.path, "zip needs lists of equal length");
  }
  if (n["seeds"]) e.seeds = r.seeds(n["seeds"], f + ".seeds");
  return e;
}

FamilyEntry read_family_entry(const Reader& r, const YAML::Node& n, const std::string& f,
                              const fs::path& base) {
  FamilyEntry e;
  e.where = f;
  r.keys(n, {"file", "family", "seeds"}, f);
  if (!!n["file"] == !!n["family"]) r.fail(f, "expected exactly one of file and family");
  if (!n["seeds"]) r.fail(f + ".seeds", "missing (a count of draws or a list of seeds)");
  e.seeds = r.seeds(n["seeds"], f + ".seeds");
  if (n["family"]) {
    e.family = parse_random_family(n["family"], r.file, f + ".family", base.string());
    return e;
  }
  const fs::path ff = (base / r.text(n["file"], f + ".file")).lexically_normal();
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(ff.string());
  } catch (const YAML::Exception& ex) {
    r.fail(f + ".file", "cannot read '" + ff.string() + "': " + ex.what());
  }
  e.family = parse_random_family(doc, ff.string(), "", ff.parent_path().string());
  return e;
}

void read_settings(const Reader& r, const YAML::Node& root, CampaignSpec* s) {
  if (root["name"]) {
    s->name = r.text(root["name"], "name");
    if (!valid_name(s->name)) r.fail("name", "expected [a-z0-9_-], at most 64 characters");
  }
  if (root["timing"]) {
    const std::string t = r.text(root["timing"], "timing");
    if (t == "iteration_budget")
      s->timing = Timing::kIterationBudget;
    else if (t == "wall_clock")
      s->timing = Timing::kWallClock;
    else
      r.fail("timing", "expected iteration_budget or wall_clock, got '" + t + "'");
  }
  if (root["iteration_budget"])
    s->iteration_budget =
        static_cast<int>(r.number(root["iteration_budget"], "iteration_budget", 1, 3000));
  if (root["run_timeout_s"])
    s->run_timeout_s = r.number(root["run_timeout_s"], "run_timeout_s", 1, 86400);
  if (root["render"]) {
    const std::string t = r.text(root["render"], "render");
    if (t == "failed")
      s->render = RenderPolicy::kFailed;
    else if (t == "all")
      s->render = RenderPolicy::kAll;
    else if (t == "none")
      s->render = RenderPolicy::kNone;
    else
      r.fail("render", "expected failed, all or none, got '" + t + "'");
  }
}

}  // namespace

CampaignSpec load_campaign(const std::string& path) {
  Reader r{path};
  if (!fs::is_regular_file(path)) r.fail("", "cannot open the campaign file");
  const YAML::Node root = load_yaml_file(path);
  r.keys(root,
         {"name", "timing", "iteration_budget", "run_timeout_s", "render", "scenarios", "families",
          "configurations"},
         "");
  CampaignSpec s;
  s.file = path;
  s.name = fs::path(path).stem().string();
  read_settings(r, root, &s);
  const fs::path base = fs::path(path).parent_path();
  if (root["scenarios"]) {
    if (!root["scenarios"].IsSequence()) r.fail("scenarios", "expected a list");
    for (size_t i = 0; i < root["scenarios"].size(); ++i)
      s.scenarios.push_back(read_scenario_entry(r, root["scenarios"][i],
                                                "scenarios[" + std::to_string(i) + "]", base));
  }
  if (root["families"]) {
    if (!root["families"].IsSequence()) r.fail("families", "expected a list");
    for (size_t i = 0; i < root["families"].size(); ++i)
      s.families.push_back(
          read_family_entry(r, root["families"][i], "families[" + std::to_string(i) + "]", base));
  }
  if (s.scenarios.empty() && s.families.empty())
    r.fail("scenarios", "the campaign has neither scenarios nor families");
  if (root["configurations"]) {
    const YAML::Node c = root["configurations"];
    if (!c.IsMap() || c.size() == 0) r.fail("configurations", "expected a non-empty mapping");
    r.unique_keys(c, "configurations");
    for (auto it = c.begin(); it != c.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      if (!valid_name(name)) r.fail("configurations." + name, "expected a name of [a-z0-9_-]");
      const YAML::Node o = it->second.IsNull() ? YAML::Node(YAML::NodeType::Map) : it->second;
      if (!o.IsMap()) r.fail("configurations." + name, "expected a mapping of planner overrides");
      s.configurations.push_back({name, o});
    }
  } else {
    s.configurations.push_back({"default", YAML::Node(YAML::NodeType::Map)});
  }
  return s;
}

void set_path(YAML::Node root, const std::string& path, const YAML::Node& value) {
  YAML::Node cur = root;
  size_t i = 0;
  std::string done;
  while (i < path.size()) {
    size_t j = path.find_first_of(".[", i);
    std::string key = path.substr(i, j == std::string::npos ? std::string::npos : j - i);
    const bool last_key = j == std::string::npos;
    if (key.empty()) throw std::invalid_argument("empty part in '" + path + "'");
    if (!cur.IsMap()) throw std::invalid_argument("'" + done + "' is not a mapping");
    done += (done.empty() ? "" : ".") + key;
    if (last_key) {
      cur[key] = value;
      return;
    }
    if (!cur[key]) throw std::invalid_argument("'" + done + "' is not in the scenario");
    YAML::Node next = cur[key];
    i = j;
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) throw std::invalid_argument("unclosed [ in '" + path + "'");
      const std::string idx = path.substr(i + 1, close - i - 1);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument("bad index [" + idx + "] in '" + path + "'");
      const size_t k = std::stoul(idx);
      if (!next.IsSequence() || k >= next.size())
        throw std::invalid_argument("'" + done + "' has no element [" + idx + "]");
      done += "[" + idx + "]";
      if (close + 1 == path.size()) {
        next[k] = value;
        return;
      }
      next.reset(next[k]);
      i = close + 1;
    }
    if (i < path.size() && path[i] == '.') ++i;
    cur.reset(next);
  }
}

}  // namespace sim::campaign
