#include "sim/render/run_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/io/errors.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

// A CSV file with a header; every row must have the header's column count.
struct Csv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int col(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k) {
      if (header[k] == name) return static_cast<int>(k);
    }
    throw InputError(file, name, "column missing from the header");
  }
  double num(size_t row, int c) const {
    const std::string& s = rows[row][c];
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v)) {
      throw InputError(file, "line " + std::to_string(row + 2) + ", " + header[c],
                       "expected a number, got '" + s + "'");
    }
    return v;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

Csv read_csv(const std::string& file, bool required) {
  Csv c;
  c.file = file;
  std::ifstream in(file);
  if (!in) {
    if (required) throw InputError(file, "", "missing (is this a run folder?)");
    return c;
  }
  std::string line;
  if (!std::getline(in, line)) throw InputError(file, "", "empty file (no header)");
  c.header = split(line);
  size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    auto cells = split(line);
    // The last column (a message) may contain no commas; extra cells are an error.
    if (cells.size() < c.header.size()) cells.resize(c.header.size());
    if (cells.size() != c.header.size()) {
      throw InputError(file, "line " + std::to_string(n),
                       "expected " + std::to_string(c.header.size()) + " columns, got " +
                           std::to_string(cells.size()));
    }
    c.rows.push_back(std::move(cells));
  }
  return c;
}

nlohmann::json read_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "missing (is this a run folder?)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("malformed JSON: ") + e.what());
  }
}

double jnum(const nlohmann::json& j, const std::string& file, const std::string& a,
            const std::string& b) {
  if (!j.contains(a) || !j[a].contains(b) || !j[a][b].is_number()) {
    throw InputError(file, a + "." + b, "missing or not a number");
  }
  return j[a][b].get<double>();
}

// corridors.csv and corridors_used.csv: cycle,kind,x,y with kind reference, left or right.
void read_corridors(const Csv& co, std::map<int, CorridorRecord>* out) {
  if (co.header.empty()) return;
  const int c = co.col("cycle"), kind = co.col("kind"), x = co.col("x"), y = co.col("y");
  for (size_t r = 0; r < co.rows.size(); ++r) {
    CorridorRecord& cr = (*out)[static_cast<int>(co.num(r, c))];
    const planner::Point2 p{co.num(r, x), co.num(r, y)};
    const std::string& k = co.rows[r][kind];
    if (k == "reference")
      cr.reference.push_back(p);
    else if (k == "left")
      cr.left.push_back(p);
    else if (k == "right")
      cr.right.push_back(p);
    else
      throw InputError(co.file, "line " + std::to_string(r + 2) + ", kind",
                       "expected reference, left or right");
  }
}

// summary.json and run.json: the vehicle, its collision circles, the planner's settings and the
// loop's.
void read_run_json(const std::string& dir, RunData& d) {
  d.summary = read_json(dir + "/summary.json");
  const std::string run_file = dir + "/run.json";
  d.run = read_json(run_file);
  d.vehicle.length = jnum(d.run, run_file, "vehicle", "length");
  d.vehicle.width = jnum(d.run, run_file, "vehicle", "width");
  d.vehicle.wheelbase = jnum(d.run, run_file, "vehicle", "wheelbase");
  d.vehicle.rear_overhang = jnum(d.run, run_file, "vehicle", "rear_overhang");
  d.circles.radius = jnum(d.run, run_file, "circles", "radius");
  if (!d.run["circles"].contains("offsets") || !d.run["circles"]["offsets"].is_array()) {
    throw InputError(run_file, "circles.offsets", "missing or not a list");
  }
  for (const auto& o : d.run["circles"]["offsets"]) d.circles.offsets.push_back(o.get<double>());
  if (d.run.contains("planner")) {
    read_settings_json(d.run["planner"], {SettingGroup::kOption, SettingGroup::kProblem}, run_file,
                       "planner.", false, {"iteration_budget"}, &d.settings);
  }
  if (d.run.contains("limits")) {
    read_settings_json(d.run["limits"], {SettingGroup::kLimit}, run_file, "limits.", false,
                       {"kappa_max", "dkappa_max"}, &d.settings);
  }
  if (d.run.contains("weights")) {
    read_settings_json(d.run["weights"], {SettingGroup::kWeight}, run_file, "weights.", false, {},
                       &d.settings);
  }
  if (d.run.contains("loop")) d.loop = loop_settings_from_json(d.run["loop"], run_file);
}

// trajectory.csv: the ego's state over time.
void read_trajectory(const Csv& tr, RunData& d) {
  const int t = tr.col("t"), x = tr.col("x"), y = tr.col("y"), th = tr.col("theta"),
            k = tr.col("kappa"), v = tr.col("v"), a = tr.col("a");
  for (size_t r = 0; r < tr.rows.size(); ++r) {
    d.trajectory.push_back(
        {tr.num(r, t),
         {tr.num(r, x), tr.num(r, y), tr.num(r, th), tr.num(r, k), tr.num(r, v), tr.num(r, a)}});
  }
}

// actors.csv: the other road users, grouped by time.
void read_actors(const Csv& ac, RunData& d) {
  const int t = ac.col("t"), id = ac.col("id"), kind = ac.col("kind"), x = ac.col("x"),
            y = ac.col("y"), th = ac.col("theta"), L = ac.col("length"), W = ac.col("width"),
            sp = ac.col("speed");
  for (size_t r = 0; r < ac.rows.size(); ++r) {
    const double tt = ac.num(r, t);
    if (d.actor_times.empty() || std::abs(d.actor_times.back() - tt) > 1e-9) {
      d.actor_times.push_back(tt);
      d.actors.emplace_back();
    }
    d.actors.back().push_back(
        {ac.rows[r][id],
         ac.rows[r][kind],
         {ac.num(r, x), ac.num(r, y), ac.num(r, th), ac.num(r, L), ac.num(r, W)},
         ac.num(r, sp)});
  }
}

// cycles.csv: one row per planning cycle, numbered from 0, as many as summary.json says.
void read_cycles(const Csv& cy, RunData& d) {
  const int c = cy.col("cycle"), t = cy.col("t"), st = cy.col("status"), it = cy.col("iterations"),
            ms = cy.col("solve_ms"), w = cy.col("warm_start"), f = cy.col("fallback");
  for (size_t r = 0; r < cy.rows.size(); ++r) {
    d.cycles.push_back({static_cast<int>(cy.num(r, c)), cy.num(r, t), cy.rows[r][st],
                        static_cast<int>(cy.num(r, it)), cy.num(r, ms), cy.num(r, w) != 0,
                        cy.num(r, f) != 0});
    if (d.cycles.back().cycle != static_cast<int>(r)) {
      throw InputError(
          cy.file, "line " + std::to_string(r + 2) + ", cycle",
          "expected cycle " + std::to_string(r) + ", got " + std::to_string(d.cycles.back().cycle));
    }
  }
  // A file cut at a line boundary reads as a shorter run: the summary says how many there are.
  if (d.summary.contains("cycles") && d.summary["cycles"].is_number_integer() &&
      d.summary["cycles"].get<long long>() != static_cast<long long>(d.cycles.size())) {
    throw InputError(cy.file, "",
                     "has " + std::to_string(d.cycles.size()) + " cycles, summary.json says " +
                         std::to_string(d.summary["cycles"].get<long long>()) + " (truncated?)");
  }
}

// plans.csv: each cycle's plan (states and controls) and initial guess.
void read_plans(const Csv& pl, RunData& d) {
  if (pl.header.empty()) return;
  const int c = pl.col("cycle"), kind = pl.col("kind"), x = pl.col("x"), y = pl.col("y"),
            th = pl.col("theta"), k = pl.col("kappa"), v = pl.col("v"), a = pl.col("a"),
            j = pl.col("j"), dk = pl.col("dkappa");
  for (size_t r = 0; r < pl.rows.size(); ++r) {
    PlanRecord& p = d.plans[static_cast<int>(pl.num(r, c))];
    const planner::State s{pl.num(r, x), pl.num(r, y), pl.num(r, th),
                           pl.num(r, k), pl.num(r, v), pl.num(r, a)};
    if (pl.rows[r][kind] == "plan") {
      p.states.push_back(s);
      p.controls.push_back({pl.num(r, j), pl.num(r, dk)});
    } else if (pl.rows[r][kind] == "guess") {
      p.guess.push_back(s);
    } else {
      throw InputError(pl.file, "line " + std::to_string(r + 2) + ", kind",
                       "expected plan or guess");
    }
  }
}

// road.csv: the lanes' and junctions' outlines, point by point.
void read_road(const Csv& rd, RunData& d) {
  if (rd.header.empty()) return;
  const int kind = rd.col("kind"), id = rd.col("id"), w = rd.col("width"), x = rd.col("x"),
            y = rd.col("y");
  std::string last;
  for (size_t r = 0; r < rd.rows.size(); ++r) {
    const std::string& k = rd.rows[r][kind];
    const std::string key = k + "/" + rd.rows[r][id];
    const planner::Point2 p{rd.num(r, x), rd.num(r, y)};
    if (k == "junction") {
      if (key != last) d.road.junctions.emplace_back();
      d.road.junctions.back().push_back(p);
    } else {
      if (key != last) d.road.lanes.push_back({rd.rows[r][id], k == "lane", rd.num(r, w), {}});
      d.road.lanes.back().shape.push_back(p);
    }
    last = key;
  }
}

}  // namespace

const std::vector<ActorSample>& RunData::actors_at(double t) const {
  static const std::vector<ActorSample> none;
  if (actor_times.empty()) return none;
  const auto it = std::lower_bound(actor_times.begin(), actor_times.end(), t - 1e-9);
  size_t k = std::min<size_t>(it - actor_times.begin(), actor_times.size() - 1);
  if (k > 0 && std::abs(actor_times[k - 1] - t) < std::abs(actor_times[k] - t)) --k;
  return actors[k];
}

planner::State RunData::ego_at(double t) const {
  if (trajectory.empty()) return {};
  const auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t - 1e-9,
                                   [](const TimedState& a, double v) { return a.t < v; });
  size_t k = std::min<size_t>(it - trajectory.begin(), trajectory.size() - 1);
  return trajectory[k].s;
}

RunData load_run(const std::string& dir, bool with_plans) {
  if (!fs::is_directory(dir)) throw InputError(dir, "", "not a folder");
  RunData d;
  d.dir = dir;
  read_run_json(dir, d);
  read_trajectory(read_csv(dir + "/trajectory.csv", true), d);
  read_actors(read_csv(dir + "/actors.csv", true), d);
  read_cycles(read_csv(dir + "/cycles.csv", true), d);
  if (with_plans) {
    read_plans(read_csv(dir + "/plans.csv", false), d);
    read_corridors(read_csv(dir + "/corridors.csv", false), &d.corridors);
    read_corridors(read_csv(dir + "/corridors_used.csv", false), &d.used_corridors);
  }
  read_road(read_csv(dir + "/road.csv", true), d);
  return d;
}

}  // namespace sim
