#include "sim/loop/recorder.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <utility>

#include "sim/io/errors.hpp"
#include "sim/io/geometry.hpp"
#include "sim/io/plan_io.hpp"

namespace sim {
namespace {

std::ofstream open_csv(const std::string& path, const char* header) {
  std::ofstream out(path);
  if (!out) throw OutputError(path, std::string("cannot write (") + std::strerror(errno) + ")");
  out << std::setprecision(9) << header << '\n';
  return out;
}

}  // namespace

std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '"') c = ';';
  }
  return s;
}

Recorder::Recorder(const std::string& dir, bool plans_too) : dir_(dir), write_plans_(plans_too) {
  traj_ = open_csv(dir + "/trajectory.csv", "t,x,y,theta,kappa,v,a");
  actors_ = open_csv(dir + "/actors.csv", "t,id,kind,x,y,theta,length,width,speed");
  cycles_ = open_csv(dir + "/cycles.csv",
                     "cycle,t,status,iterations,solve_ms,warm_start,fallback,corridor_ms,"
                     "target_speed,max_travel,ego_s,lead,start_outside,retry_iterations,kept,"
                     "cut_off,message");
  if (write_plans_) {
    plans_ = open_csv(dir + "/plans.csv", "cycle,kind,k,t,x,y,theta,kappa,v,a,j,dkappa");
    corridors_ = open_csv(dir + "/corridors.csv", "cycle,kind,x,y");
    used_corridors_ = open_csv(dir + "/corridors_used.csv", "cycle,kind,x,y");
  }
}

void Recorder::state(double t, const planner::State& s) {
  traj_ << t << ',' << s.x << ',' << s.y << ',' << s.theta << ',' << s.kappa << ',' << s.v << ','
        << s.a << '\n';
}

void Recorder::actor_rows(double t, const std::vector<Actor>& actors) {
  for (const Actor& x : actors) {
    actors_ << t << ',' << x.id << ',' << to_string(x.kind) << ',' << x.box.x << ',' << x.box.y
            << ',' << x.box.heading << ',' << x.box.length << ',' << x.box.width << ',' << x.speed
            << '\n';
  }
}

void Recorder::cycle(const CycleRow& c) {
  const planner::PlanResult& r = *c.result;
  const CorridorBuild& cb = *c.corridor;
  cycles_ << c.cycle << ',' << c.t << ',' << planner::to_string(r.status) << ',' << r.iterations
          << ',' << r.timing.total_ms << ',' << (r.warm_started ? 1 : 0) << ','
          << (c.fallback ? 1 : 0) << ',' << c.corridor_ms << ',' << cb.target_speed << ','
          << cb.max_travel << ',' << cb.ego_s << ',' << cb.lead_id << ','
          << (r.start_outside_corridor ? 1 : 0) << ',' << c.retry_iterations << ',' << c.kept << ','
          << (r.cut_off_by_time ? 1 : 0) << ',' << csv_text(r.message) << '\n';
  ++cycle_rows_;
}

void Recorder::plan_rows(int cycle, const char* kind, const std::vector<planner::State>& st,
                         const std::vector<planner::Control>& u, double dt) {
  if (!write_plans_) return;
  for (size_t k = 0; k < st.size(); ++k) {
    const planner::Control c = k < u.size() ? u[k] : planner::Control{};
    const planner::State& s = st[k];
    plans_ << cycle << ',' << kind << ',' << k << ',' << k * dt << ',' << s.x << ',' << s.y << ','
           << s.theta << ',' << s.kappa << ',' << s.v << ',' << s.a << ',' << c.j << ',' << c.dkappa
           << '\n';
  }
}

void Recorder::corridor_rows(int cycle, const CorridorBuild& c) {
  if (!write_plans_) return;
  for (const auto& p : c.reference)
    corridors_ << cycle << ",reference," << p.x << ',' << p.y << '\n';
  for (const auto& p : c.left) corridors_ << cycle << ",left," << p.x << ',' << p.y << '\n';
  for (const auto& p : c.right) corridors_ << cycle << ",right," << p.x << ',' << p.y << '\n';
}

void Recorder::used_corridor_rows(int cycle, const planner::PlanResult& r) {
  if (!write_plans_) return;
  const std::pair<const char*, const Polyline2*> sides[] = {
      {"reference", &r.used_reference}, {"left", &r.used_left}, {"right", &r.used_right}};
  for (const auto& [kind, pts] : sides) {
    for (const Point2& p : simplify_polyline(*pts, kUsedCorridorTolerance))
      used_corridors_ << cycle << ',' << kind << ',' << p.x << ',' << p.y << '\n';
  }
}

void Recorder::check() const {
  const std::pair<const std::ofstream*, const char*> files[] = {
      {&traj_, "trajectory.csv"},     {&actors_, "actors.csv"},
      {&cycles_, "cycles.csv"},       {&plans_, "plans.csv"},
      {&corridors_, "corridors.csv"}, {&used_corridors_, "corridors_used.csv"}};
  for (const auto& [f, name] : files) {
    if (f->is_open() && !*f)
      throw OutputError(dir_ + "/" + name,
                        std::string("write failed (") + std::strerror(errno) + ")");
  }
}

void Recorder::flush() {
  for (std::ofstream* f : {&traj_, &actors_, &cycles_, &plans_, &corridors_, &used_corridors_}) {
    if (f->is_open()) f->flush();
  }
  check();
}

void Recorder::close() {
  flush();
  for (std::ofstream* f : {&traj_, &actors_, &cycles_, &plans_, &corridors_, &used_corridors_}) {
    if (f->is_open()) f->close();
  }
  check();
}

void write_road_csv(const std::string& file, const RoadNetwork& net, const RoutePath& path) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Point2& p : path.centerline()) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double m = 120.0;
  auto near = [&](const Polyline2& pts) {
    for (const Point2& p : pts) {
      if (p.x > x0 - m && p.x < x1 + m && p.y > y0 - m && p.y < y1 + m) return true;
    }
    return false;
  };
  std::ofstream out = open_csv(file, "kind,id,width,x,y");
  for (const Lane& l : net.lanes()) {
    if (!near(l.shape)) continue;
    const char* kind = l.passenger ? "lane" : "lane_other";
    for (const Point2& p : l.shape)
      out << kind << ',' << l.id << ',' << l.width << ',' << p.x << ',' << p.y << '\n';
  }
  for (const Junction& j : net.junctions()) {
    if (j.shape.size() < 3 || !near(j.shape)) continue;
    for (const Point2& p : j.shape)
      out << "junction," << j.id << ",0," << p.x << ',' << p.y << '\n';
  }
  out.close();
  if (!out) throw OutputError(file, std::string("write failed (") + std::strerror(errno) + ")");
}

}  // namespace sim
