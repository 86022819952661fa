#include "sim/io/problem_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <utility>
#include <vector>

#include "planner/planner.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/planner_settings.hpp"

namespace sim {
namespace {

using nlohmann::json;

double number(const json& j, const std::string& key, const std::string& file,
              const std::string& prefix) {
  const std::string field = prefix + key;
  if (!j.contains(key)) throw InputError(file, field, "missing (expected a number)");
  const json& v = j.at(key);
  if (!v.is_number()) throw InputError(file, field, "expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(file, field, "expected a finite number");
  return d;
}

void optional_number(const json& j, const std::string& key, double* out, const std::string& file,
                     const std::string& prefix) {
  if (j.contains(key)) *out = number(j, key, file, prefix);
}

void check_keys(const json& j, const std::set<std::string>& allowed, const std::string& file,
                const std::string& prefix) {
  if (!j.is_object()) {
    throw InputError(file, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1),
                     "expected an object");
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!allowed.count(it.key())) throw InputError(file, prefix + it.key(), "unknown key");
  }
}

planner::Polyline2 polyline(const json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key)) throw InputError(file, key, "missing (expected a list of [x, y])");
  const json& v = j.at(key);
  if (!v.is_array()) throw InputError(file, key, "expected a list of [x, y]");
  planner::Polyline2 out;
  for (size_t i = 0; i < v.size(); ++i) {
    const json& p = v[i];
    const std::string f = key + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      throw InputError(file, f, "expected [x, y] with two numbers");
    }
    const double x = p[0].get<double>(), y = p[1].get<double>();
    if (!std::isfinite(x) || !std::isfinite(y))
      throw InputError(file, f, "expected finite numbers");
    out.push_back({x, y});
  }
  if (out.size() < 2) throw InputError(file, key, "expected at least two points");
  return out;
}

json polyline_json(const planner::Polyline2& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({p.x, p.y});
  return a;
}

const std::set<std::string> kDerived = {"n",
                                        "length",
                                        "width",
                                        "wheelbase",
                                        "circle_offsets",
                                        "circle_radius",
                                        "kappa_max",
                                        "dkappa_max",
                                        "a_min",
                                        "a_max",
                                        "j_min",
                                        "j_max",
                                        "centri_acc_max",
                                        "centri_jerk_max",
                                        "theta_diff_max"};

// "moving_obstacles": [{"id": ..., "boxes": [[x, y, heading, length, width], ...]}, ...]
std::vector<planner::MovingObstacle> moving_obstacles(const json& j, const std::string& file) {
  const json& v = j["moving_obstacles"];
  if (!v.is_array()) throw InputError(file, "moving_obstacles", "expected a list");
  std::vector<planner::MovingObstacle> out;
  for (size_t k = 0; k < v.size(); ++k) {
    const std::string f = "moving_obstacles[" + std::to_string(k) + "]";
    check_keys(v[k], {"id", "boxes"}, file, f + ".");
    planner::MovingObstacle o;
    if (!v[k].contains("id") || !v[k]["id"].is_string())
      throw InputError(file, f + ".id", "expected a string");
    o.id = v[k]["id"].get<std::string>();
    const json& b = v[k].contains("boxes") ? v[k]["boxes"] : json();
    if (!b.is_array()) throw InputError(file, f + ".boxes", "expected a list");
    for (size_t i = 0; i < b.size(); ++i) {
      const std::string bf = f + ".boxes[" + std::to_string(i) + "]";
      if (!b[i].is_array() || b[i].size() != 5)
        throw InputError(file, bf, "expected [x, y, heading, length, width]");
      double q[5];
      for (int c = 0; c < 5; ++c) {
        if (!b[i][c].is_number() || !std::isfinite(b[i][c].get<double>()))
          throw InputError(file, bf, "expected five finite numbers");
        q[c] = b[i][c].get<double>();
      }
      o.boxes.push_back({q[0], q[1], q[2], q[3], q[4]});
    }
    out.push_back(std::move(o));
  }
  return out;
}

// The problem's name: it names the output folder.
std::string problem_name(const json& j, const std::string& file) {
  if (!j.contains("name") || !j["name"].is_string())
    throw InputError(file, "name", "expected a string");
  std::string name = j["name"].get<std::string>();
  if (name.empty() || name.size() > 100 ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos) {
    throw InputError(file, "name",
                     "expected [a-z0-9_-]{1,100} (it names the output folder), got '" +
                         name.substr(0, 120) + "'");
  }
  return name;
}

planner::State start_state(const json& j, const std::string& file) {
  if (!j.contains("start")) throw InputError(file, "start", "missing (expected an object)");
  const json& s = j["start"];
  check_keys(s, {"x", "y", "theta", "kappa", "v", "a"}, file, "start.");
  planner::State st;
  st.x = number(s, "x", file, "start.");
  st.y = number(s, "y", file, "start.");
  st.theta = number(s, "theta", file, "start.");
  st.v = number(s, "v", file, "start.");
  optional_number(s, "kappa", &st.kappa, file, "start.");
  optional_number(s, "a", &st.a, file, "start.");
  return st;
}

planner::VehicleParams vehicle_params(const json& j, const std::string& file) {
  if (!j.contains("vehicle")) throw InputError(file, "vehicle", "missing (expected an object)");
  const json& v = j["vehicle"];
  check_keys(v, {"length", "width", "wheelbase", "rear_overhang"}, file, "vehicle.");
  planner::VehicleParams vp;
  vp.length = number(v, "length", file, "vehicle.");
  vp.width = number(v, "width", file, "vehicle.");
  vp.wheelbase = number(v, "wheelbase", file, "vehicle.");
  vp.rear_overhang = planner::default_rear_overhang(vp.length, vp.wheelbase);
  optional_number(v, "rear_overhang", &vp.rear_overhang, file, "vehicle.");
  return vp;
}

// The settings a problem file holds: horizon and dt, limits, weights and the circle count.
void read_problem_settings(const json& j, const std::string& file, PlannerSettings* settings) {
  if (j.contains("limits"))
    read_settings_json(j["limits"], {SettingGroup::kLimit}, file, "limits.", false, {}, settings);
  if (j.contains("weights")) {
    read_settings_json(j["weights"], {SettingGroup::kWeight}, file, "weights.", false, {},
                       settings);
  }
  if (j.contains("num_circles")) {
    read_setting(*find_setting("num_circles"), j["num_circles"], file, "num_circles", settings);
    const std::string err = planner::validate_options(settings->options);
    if (!err.empty()) throw InputError(file, "num_circles", err.substr(err.find(':') + 2));
  }
}

// Whether a derived key's value in the file agrees with the one derived from the problem.
bool agrees(const json& a, const json& b) {
  bool same = a.type() == b.type() || (a.is_number() && b.is_number());
  if (same && a.is_number())
    same = std::abs(a.get<double>() - b.get<double>()) <= 1e-9 * (1.0 + std::abs(b.get<double>()));
  if (same && a.is_array()) {
    same = a.size() == b.size();
    for (size_t i = 0; same && i < a.size(); ++i) {
      same = a[i].is_number() && std::abs(a[i].get<double>() - b[i].get<double>()) <= 1e-9;
    }
  }
  return same;
}

// Derived keys must agree with what they are derived from: a reader may have edited one.
void check_derived(const json& j, const NamedProblem& out, const std::string& file) {
  const json derived = problem_to_json(out.name, out.problem, out.num_circles);
  for (const auto& key : kDerived) {
    if (!j.contains(key)) continue;
    const json& b = derived.at(key);
    if (!agrees(j.at(key), b)) {
      throw InputError(file, key,
                       "is derived (" + b.dump() +
                           ") and disagrees with the problem; "
                           "edit the source field instead");
    }
  }
}

}  // namespace

NamedProblem problem_from_json(const json& j, const std::string& file) {
  std::set<std::string> top = {"name",         "dt",
                               "horizon",      "start",
                               "target_speed", "vehicle",
                               "reference",    "left",
                               "right",        "reference_id",
                               "max_travel",   "limits",
                               "weights",      "moving_obstacles",
                               "num_circles"};
  top.insert(kDerived.begin(), kDerived.end());
  check_keys(j, top, file, "");
  NamedProblem out;
  planner::PlanningProblem& p = out.problem;
  out.name = problem_name(j, file);
  PlannerSettings settings;
  for (const SettingField& f : setting_fields()) {
    if (f.group != SettingGroup::kProblem) continue;
    if (!j.contains(f.key)) throw InputError(file, f.key, "missing (expected a number)");
    read_setting(f, j.at(f.key), file, f.key, &settings);
  }
  p.target_speed = number(j, "target_speed", file, "");
  p.start = start_state(j, file);
  p.vehicle = vehicle_params(j, file);
  p.reference = polyline(j, "reference", file);
  p.left = polyline(j, "left", file);
  p.right = polyline(j, "right", file);
  if (j.contains("reference_id")) {
    if (!j["reference_id"].is_string()) throw InputError(file, "reference_id", "expected a string");
    p.reference_id = j["reference_id"].get<std::string>();
  }
  optional_number(j, "max_travel", &p.max_travel, file, "");
  if (j.contains("moving_obstacles")) p.moving_obstacles = moving_obstacles(j, file);
  read_problem_settings(j, file, &settings);
  out.num_circles = settings.options.num_circles;
  p.horizon = settings.horizon;
  p.dt = settings.dt;
  p.limits = settings.limits;
  p.weights = settings.weights;
  if (std::string err = planner::validate_problem(p); !err.empty()) {
    const auto colon = err.find(':');
    throw InputError(file, err.substr(0, colon),
                     err.substr(colon == std::string::npos ? 0 : colon + 2));
  }
  check_derived(j, out, file);
  return out;
}

NamedProblem load_problem_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file");
  json j;
  // Two equal keys in one object: nlohmann keeps the last silently; a second one is almost
  // always a mistake, so it is an error naming the key.
  std::vector<std::pair<std::set<std::string>, std::string>> objects;
  std::string pending;
  auto path_of = [&](const std::string& key) {
    std::string f;
    for (size_t k = 1; k < objects.size(); ++k) f += objects[k - 1].second + ".";
    return f + key;
  };
  const json::parser_callback_t check = [&](int, json::parse_event_t ev, json& parsed) {
    if (ev == json::parse_event_t::object_start) {
      if (!objects.empty()) objects.back().second = pending;
      objects.push_back({{}, ""});
    } else if (ev == json::parse_event_t::object_end) {
      if (!objects.empty()) objects.pop_back();
    } else if (ev == json::parse_event_t::key && !objects.empty()) {
      pending = parsed.get<std::string>();
      if (!objects.back().first.insert(pending).second)
        throw InputError(path, path_of(pending), "duplicate key");
    }
    return true;
  };
  try {
    j = json::parse(in, check);
  } catch (const json::parse_error& e) {
    throw InputError(path, "", std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {
    // e.g. a number out of the range of a double (1e999)
    throw InputError(path, "", std::string("malformed JSON: ") + e.what());
  }
  return problem_from_json(j, path);
}

json problem_to_json(const std::string& name, const planner::PlanningProblem& p, int num_circles) {
  const planner::CollisionCircles c = planner::collision_circles(p.vehicle, num_circles);
  const planner::Limits& l = p.limits;
  json j;
  j["name"] = name;
  PlannerSettings settings;
  settings.horizon = p.horizon;
  settings.dt = p.dt;
  settings.limits = p.limits;
  settings.weights = p.weights;
  j.update(settings_json(settings, {SettingGroup::kProblem}));
  j["start"] = {{"x", p.start.x},         {"y", p.start.y}, {"theta", p.start.theta},
                {"kappa", p.start.kappa}, {"v", p.start.v}, {"a", p.start.a}};
  j["target_speed"] = p.target_speed;
  j["vehicle"] = {{"length", p.vehicle.length},
                  {"width", p.vehicle.width},
                  {"wheelbase", p.vehicle.wheelbase},
                  {"rear_overhang", p.vehicle.rear_overhang}};
  j["reference"] = polyline_json(p.reference);
  j["left"] = polyline_json(p.left);
  j["right"] = polyline_json(p.right);
  j["reference_id"] = p.reference_id;
  j["max_travel"] = p.max_travel;
  j["num_circles"] = num_circles;
  j["limits"] = settings_json(settings, {SettingGroup::kLimit});
  j["weights"] = settings_json(settings, {SettingGroup::kWeight});
  if (!p.moving_obstacles.empty()) {
    json& mo = j["moving_obstacles"] = json::array();
    for (const planner::MovingObstacle& o : p.moving_obstacles) {
      json boxes = json::array();
      for (const planner::PredictedBox& b : o.boxes)
        boxes.push_back({b.x, b.y, b.heading, b.length, b.width});
      mo.push_back({{"id", o.id}, {"boxes", boxes}});
    }
  }
  // Derived, for readers (renderers, scripts).
  j["n"] = planner::num_states(p);
  j["length"] = p.vehicle.length;
  j["width"] = p.vehicle.width;
  j["wheelbase"] = p.vehicle.wheelbase;
  j["circle_offsets"] = c.offsets;
  j["circle_radius"] = c.radius;
  j["kappa_max"] = l.kappa_max(p.vehicle);
  j["dkappa_max"] = l.dkappa_max(p.vehicle);
  j["a_min"] = l.a_min;
  j["a_max"] = l.a_max;
  j["j_min"] = l.j_min;
  j["j_max"] = l.j_max;
  j["centri_acc_max"] = l.centri_acc_max;
  j["centri_jerk_max"] = l.centri_jerk_max;
  j["theta_diff_max"] = l.theta_diff_max;
  return j;
}

void write_json_file(const std::string& path, const json& j) {
  // Written whole to a temporary file and renamed into place: a reader never sees half a file,
  // and a failed write leaves nothing behind.
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& what) {
    const std::string why = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
    std::remove(tmp.c_str());
    throw OutputError(path, what + why);
  };
  errno = 0;
  {
    std::ofstream out(tmp);
    if (!out) fail("cannot write");
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) fail("write failed");
    out.close();
    if (!out) fail("write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename failed");
}

}  // namespace sim
