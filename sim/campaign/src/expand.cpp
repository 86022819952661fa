#include "sim/campaign/expand.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sim/campaign/files.hpp"
#include "sim/io/errors.hpp"
#include "sim/scenario/road_network.hpp"
#include "sim/scenario/scenario.hpp"

namespace sim::campaign {
namespace {

namespace fs = std::filesystem;

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

// Loads each map once, and hashes its bytes once (a changed map changes every run on it).
class Maps {
 public:
  const RoadNetwork& net(const std::string& path) {
    auto it = nets_.find(path);
    if (it == nets_.end()) it = nets_.emplace(path, RoadNetwork::load(path)).first;
    return it->second;
  }
  const std::string& hash(const std::string& path) {
    auto it = hashes_.find(path);
    if (it == hashes_.end()) it = hashes_.emplace(path, content_hash(read_text(path))).first;
    return it->second;
  }

 private:
  std::map<std::string, RoadNetwork> nets_;
  std::map<std::string, std::string> hashes_;
};

// The scenario's map and route file as absolute paths, so that the document stands anywhere.
void absolutize(YAML::Node doc, const std::string& file) {
  const fs::path base = fs::absolute(fs::path(file)).parent_path();
  if (doc["map"] && doc["map"].IsScalar())
    doc["map"] = (base / doc["map"].Scalar()).lexically_normal().string();
  if (doc["traffic"] && doc["traffic"].IsMap() && doc["traffic"]["route_file"] &&
      doc["traffic"]["route_file"].IsScalar())
    doc["traffic"]["route_file"] =
        (base / doc["traffic"]["route_file"].Scalar()).lexically_normal().string();
}

void merge_overrides(YAML::Node doc, const YAML::Node& overrides) {
  if (overrides.size() == 0) return;
  if (!doc["planner"] || !doc["planner"].IsMap()) doc["planner"] = YAML::Node(YAML::NodeType::Map);
  YAML::Node p = doc["planner"];
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    const std::string k = it->first.as<std::string>();
    if (it->second.IsMap() && p[k] && p[k].IsMap()) {
      for (auto jt = it->second.begin(); jt != it->second.end(); ++jt)
        p[k][jt->first.as<std::string>()] = YAML::Clone(jt->second);
    } else {
      p[k] = YAML::Clone(it->second);
    }
  }
}

// Loads a resolved document as testbed run would, against its map; throws what the loader says.
void validate(const std::string& text, Maps* maps) {
  char tmpl[] = "/tmp/testbed_campaign_XXXXXX";
  const int fd = ::mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file");
  ::close(fd);
  const std::string tmp = std::string(tmpl) + ".yaml";
  fs::rename(tmpl, tmp);
  struct Remove {
    std::string p;
    ~Remove() { std::remove(p.c_str()); }
  } guard{tmp};
  std::ofstream(tmp) << text;
  const Scenario sc = load_scenario(tmp);
  const RoadNetwork& net = maps->net(sc.map);
  validate_scenario(sc, net);
}

struct Case {
  std::string where, source, family, map_file;
  std::vector<std::pair<std::string, std::string>> params;
  std::uint64_t seed = 0;
  YAML::Node doc;
};

std::string scalar_text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : emit(n); }

// Every (file, swept values, seed) of a scenario entry.
std::vector<Case> entry_cases(const CampaignSpec& spec, const ScenarioEntry& e) {
  std::vector<std::vector<size_t>> picks;
  if (e.sweeps.empty()) {
    picks.push_back({});
  } else if (e.combine == Combine::kZip) {
    for (size_t k = 0; k < e.sweeps.front().values.size(); ++k)
      picks.emplace_back(e.sweeps.size(), k);
  } else {
    std::vector<size_t> idx(e.sweeps.size(), 0);
    while (true) {
      picks.push_back(idx);
      size_t d = idx.size();
      while (d > 0 && ++idx[d - 1] == e.sweeps[d - 1].values.size()) idx[--d] = 0;
      if (d == 0) break;
      if (picks.size() > 100000)
        throw InputError(spec.file, e.where + ".sweep", "more than 100000 combinations");
    }
  }
  std::vector<Case> out;
  const fs::path base = fs::path(spec.file).parent_path();
  for (const auto& file : e.files) {
    YAML::Node original;
    try {
      original = YAML::LoadFile(file);
    } catch (const YAML::Exception& ex) {
      throw InputError(spec.file, e.where + ".files",
                       "'" + file + "': malformed YAML: " + ex.what());
    }
    if (!original.IsMap())
      throw InputError(spec.file, e.where + ".files", "'" + file + "' is not a scenario");
    for (const auto& pick : picks) {
      Case c;
      c.where = e.where;
      c.source = fs::path(file).lexically_relative(base).string();
      c.doc = YAML::Clone(original);
      absolutize(c.doc, file);
      for (size_t s = 0; s < pick.size(); ++s) {
        const Sweep& sw = e.sweeps[s];
        try {
          set_path(c.doc, sw.path, sw.values[pick[s]]);
        } catch (const std::invalid_argument& ex) {
          throw InputError(
              spec.file, e.where + ".sweep." + sw.path,
              std::string("unknown parameter path for '") + c.source + "': " + ex.what());
        }
        c.params.emplace_back(sw.path, scalar_text(sw.values[pick[s]]));
      }
      const auto seeds = e.seeds.empty() ? std::vector<std::uint64_t>{0} : e.seeds;
      for (auto seed : seeds) {
        Case k = c;
        k.doc = YAML::Clone(c.doc);
        if (!e.seeds.empty()) k.doc["seed"] = seed;
        k.seed = k.doc["seed"] ? k.doc["seed"].as<std::uint64_t>(0) : 0;
        out.push_back(std::move(k));
      }
    }
  }
  return out;
}

std::vector<Case> family_cases(const CampaignSpec& spec, const FamilyEntry& e, Maps* maps) {
  std::vector<Case> out;
  for (auto seed : e.seeds) {
    Case c;
    c.where = e.where + " (seed " + std::to_string(seed) + ")";
    c.family = e.family.name;
    c.source = "family:" + e.family.name;
    c.seed = seed;
    const std::string name = e.family.name + "-" + std::to_string(seed);
    DrawnScenario d;
    try {
      d = draw_scenario(e.family, maps->net(e.family.map), seed, e.family.map, name);
    } catch (const std::exception& ex) {
      throw InputError(spec.file, e.where, "seed " + std::to_string(seed) + ": " + ex.what());
    }
    c.doc = YAML::Load(d.yaml);
    c.doc["map"] = fs::absolute(e.family.map).lexically_normal().string();
    out.push_back(std::move(c));
  }
  return out;
}

// The document as hashed: paths relative to the campaign file, so that an id is the same in
// every checkout.
std::string canonical_text(const YAML::Node& doc, const CampaignSpec& spec) {
  YAML::Node d = YAML::Clone(doc);
  const fs::path base = fs::absolute(fs::path(spec.file)).parent_path();
  auto rel = [&](const std::string& p) { return fs::path(p).lexically_relative(base).string(); };
  if (d["map"]) d["map"] = rel(d["map"].Scalar());
  if (d["traffic"] && d["traffic"]["route_file"])
    d["traffic"]["route_file"] = rel(d["traffic"]["route_file"].Scalar());
  return emit(d);
}

std::string timing_text(const CampaignSpec& spec) {
  return spec.timing == Timing::kWallClock
             ? std::string("timing: wall_clock\n")
             : "timing: iteration_budget " + std::to_string(spec.iteration_budget) + "\n";
}

}  // namespace

std::string content_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<RunSpec> expand_campaign(const CampaignSpec& spec) {
  Maps maps;
  std::vector<Case> cases;
  for (const auto& e : spec.scenarios) {
    auto c = entry_cases(spec, e);
    cases.insert(cases.end(), c.begin(), c.end());
  }
  for (const auto& e : spec.families) {
    auto c = family_cases(spec, e, &maps);
    cases.insert(cases.end(), c.begin(), c.end());
  }
  std::vector<RunSpec> runs;
  std::map<std::string, std::string> seen;
  for (const auto& c : cases) {
    const std::string map = c.doc["map"] ? c.doc["map"].Scalar() : "";
    const std::string map_hash = fs::is_regular_file(map) ? maps.hash(map) : "";
    const std::string tail = timing_text(spec) + "map_bytes: " + map_hash;
    const std::string case_text = canonical_text(c.doc, spec) + tail;
    for (const auto& cfg : spec.configurations) {
      RunSpec r;
      YAML::Node doc = YAML::Clone(c.doc);
      merge_overrides(doc, cfg.overrides);
      r.document = emit(doc);
      try {
        validate(r.document, &maps);
      } catch (const InputError& ex) {
        throw InputError(spec.file, c.where,
                         "'" + c.source + "' (configuration " + cfg.name + "): " + ex.what());
      }
      r.scenario = doc["name"] ? doc["name"].Scalar() : "unnamed";
      r.case_id = r.scenario + "." + content_hash(case_text).substr(0, 12);
      r.id = r.scenario + "." + cfg.name + "." +
             content_hash(canonical_text(doc, spec) + tail).substr(0, 12);
      if (!seen.emplace(r.id, c.where).second)
        throw InputError(spec.file, c.where,
                         "run " + r.id + " is the same as one of " + seen[r.id] + " (a duplicate)");
      r.source = c.source;
      r.family = c.family;
      r.map = fs::path(map).filename().string();
      r.params = c.params;
      r.seed = c.seed;
      r.config = cfg.name;
      r.expect = doc["expect"] ? doc["expect"].Scalar() : "success";
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

std::string scenario_text(const RunSpec& run, const std::string& file) {
  YAML::Node doc = YAML::Load(run.document);
  const fs::path dir = fs::absolute(fs::path(file)).parent_path();
  auto rel = [&](const std::string& p) { return fs::path(p).lexically_relative(dir).string(); };
  if (doc["map"]) doc["map"] = rel(doc["map"].Scalar());
  if (doc["traffic"] && doc["traffic"]["route_file"])
    doc["traffic"]["route_file"] = rel(doc["traffic"]["route_file"].Scalar());
  return "# Run " + run.id + " of a campaign (" + run.source + ", configuration " + run.config +
         ")\n" + emit(doc);
}

}  // namespace sim::campaign
