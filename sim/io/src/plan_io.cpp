#include "sim/io/plan_io.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "git_revision.inc"  // generated at build time: TESTBED_GIT_REVISION
#include "planner/planner.hpp"
#include "sim/io/errors.hpp"
#ifndef TESTBED_BUILD_TYPE
#define TESTBED_BUILD_TYPE "unknown"
#endif

namespace sim {

namespace {
std::ofstream open_out(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw OutputError(path, "cannot write");
  out << std::setprecision(10);
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto c = line.find(':');
      return c == std::string::npos ? line : line.substr(c + 2);
    }
  }
  return "unknown";
}
}  // namespace

void write_trajectory_csv(const std::string& path, const std::vector<double>& t,
                          const std::vector<planner::State>& states,
                          const std::vector<planner::Control>& controls) {
  auto out = open_out(path);
  out << "t,x,y,theta,kappa,v,a,j,dkappa\n";
  for (size_t k = 0; k < states.size(); ++k) {
    const auto& s = states[k];
    const planner::Control u = k < controls.size() ? controls[k] : planner::Control{};
    out << (k < t.size() ? t[k] : 0.0) << ',' << s.x << ',' << s.y << ',' << s.theta << ','
        << s.kappa << ',' << s.v << ',' << s.a << ',' << u.j << ',' << u.dkappa << '\n';
  }
  out.close();
  if (!out) throw OutputError(path, "write failed");
}

void write_corridor_csv(const std::string& path, const planner::Polyline2& reference,
                        const planner::Polyline2& left, const planner::Polyline2& right) {
  auto out = open_out(path);
  out << "kind,x,y\n";
  for (const auto& p : reference) out << "reference," << p.x << ',' << p.y << '\n';
  for (const auto& p : left) out << "left," << p.x << ',' << p.y << '\n';
  for (const auto& p : right) out << "right," << p.x << ',' << p.y << '\n';
  out.close();
  if (!out) throw OutputError(path, "write failed");
}

std::string cycle_name(int cycle) {
  std::ostringstream name;
  name << "cycle_" << std::setw(4) << std::setfill('0') << cycle;
  return name.str();
}

nlohmann::json corridor_options_json(const planner::CorridorOptions& c) {
  const planner::SmoothingOptions& s = c.smoothing;
  return {{"smooth", c.smooth},
          {"resample", c.resample},
          {"step", c.step},
          {"build_index", c.build_index},
          {"smoothing",
           {{"min_angle", s.min_angle},
            {"max_cut", s.max_cut},
            {"max_bulge", s.max_bulge},
            {"gentle_angle", s.gentle_angle},
            {"step", s.step},
            {"min_radius", s.min_radius},
            {"fill_depth", s.fill_depth},
            {"fill_span", s.fill_span}}}};
}

nlohmann::json provenance() {
  nlohmann::json j;
  j["git_revision"] = TESTBED_GIT_REVISION;
  j["build_type"] = TESTBED_BUILD_TYPE;
  j["ipopt_version"] = planner::ipopt_version();
  j["compiler"] = std::string("g++ ") + __VERSION__;
  j["cpu"] = cpu_model();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  return j;
}

void make_dirs(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw OutputError(path, "cannot create the folder: " + ec.message());
}

}  // namespace sim
