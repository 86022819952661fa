#include "sim/io/problem_log.hpp"

#include <cstring>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "planner/planner.hpp"
#include "sim/io/errors.hpp"
#include "sim/io/planner_settings.hpp"

namespace sim {
namespace {

using nlohmann::json;
using planner::SolverOptions;

// Version 2: the moving obstacles and their ids in the warm start.
constexpr char kMagic[8] = {'T', 'B', 'P', 'L', 'O', 'G', '2', '\n'};
constexpr uint32_t kRecordTag = 0x4c435943;  // "CYCL"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "problems.bin is little-endian"
#endif
// The value types are written as their bytes: they must stay plain doubles.
static_assert(std::is_trivially_copyable_v<planner::State> &&
              sizeof(planner::State) == 6 * sizeof(double));
static_assert(sizeof(planner::Control) == 2 * sizeof(double));
static_assert(sizeof(planner::Point2) == 2 * sizeof(double));
static_assert(std::is_trivially_copyable_v<planner::PredictedBox> &&
              sizeof(planner::PredictedBox) == 5 * sizeof(double));
static_assert(std::is_trivially_copyable_v<planner::VehicleParams> &&
              sizeof(planner::VehicleParams) == 4 * sizeof(double));
static_assert(std::is_trivially_copyable_v<planner::Limits> &&
              sizeof(planner::Limits) == 9 * sizeof(double));
static_assert(std::is_trivially_copyable_v<planner::Weights> &&
              sizeof(planner::Weights) == 9 * sizeof(double));

// A growing byte buffer, written with one fwrite per record.
struct Out {
  std::vector<char> b;
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    raw(static_cast<uint32_t>(v.size()));
    const char* p = reinterpret_cast<const char*>(v.data());
    b.insert(b.end(), p, p + v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    raw(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
};

struct In {
  const std::string& file;
  const std::vector<char>& b;
  size_t pos = 0;
  std::string where;
  void need(size_t n) {
    if (pos + n > b.size()) throw InputError(file, where, "truncated record");
  }
  template <class T>
  T raw() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const uint32_t n = raw<uint32_t>();
    need(static_cast<size_t>(n) * sizeof(T));
    std::vector<T> v(n);
    std::memcpy(v.data(), b.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
    return v;
  }
  std::string str() {
    const uint32_t n = raw<uint32_t>();
    need(n);
    std::string s(b.data() + pos, n);
    pos += n;
    return s;
  }
};

void put_problem(Out& o, const planner::PlanningProblem& p) {
  o.raw(p.start);
  o.raw(p.vehicle);
  o.raw(p.limits);
  o.raw(p.weights);
  o.vec(p.reference);
  o.vec(p.left);
  o.vec(p.right);
  o.str(p.reference_id);
  o.raw(p.target_speed);
  o.raw(p.horizon);
  o.raw(p.dt);
  o.raw(p.max_travel);
  o.raw(static_cast<uint32_t>(p.moving_obstacles.size()));
  for (const planner::MovingObstacle& m : p.moving_obstacles) {
    o.str(m.id);
    o.vec(m.boxes);
  }
}

planner::PlanningProblem get_problem(In& in) {
  planner::PlanningProblem p;
  p.start = in.raw<planner::State>();
  p.vehicle = in.raw<planner::VehicleParams>();
  p.limits = in.raw<planner::Limits>();
  p.weights = in.raw<planner::Weights>();
  p.reference = in.vec<planner::Point2>();
  p.left = in.vec<planner::Point2>();
  p.right = in.vec<planner::Point2>();
  p.reference_id = in.str();
  p.target_speed = in.raw<double>();
  p.horizon = in.raw<double>();
  p.dt = in.raw<double>();
  p.max_travel = in.raw<double>();
  const uint32_t obstacles = in.raw<uint32_t>();
  if (obstacles > planner::kMaxMovingObstacles)
    throw InputError(in.file, in.where, "more moving obstacles than the planner takes");
  for (uint32_t k = 0; k < obstacles; ++k) {
    planner::MovingObstacle m;
    m.id = in.str();
    m.boxes = in.vec<planner::PredictedBox>();
    p.moving_obstacles.push_back(std::move(m));
  }
  return p;
}

void put_warm(Out& o, const planner::WarmStart& w) {
  o.raw(static_cast<uint8_t>(w.valid));
  o.str(w.reference_id);
  o.raw(static_cast<int32_t>(w.n));
  o.raw(w.dt);
  o.vec(w.states);
  o.vec(w.controls);
  o.vec(w.z_lower);
  o.vec(w.z_upper);
  o.vec(w.lambda);
  o.raw(static_cast<uint32_t>(w.obstacle_ids.size()));
  for (const std::string& id : w.obstacle_ids) o.str(id);
}

planner::WarmStart get_warm(In& in) {
  planner::WarmStart w;
  w.valid = in.raw<uint8_t>() != 0;
  w.reference_id = in.str();
  w.n = in.raw<int32_t>();
  w.dt = in.raw<double>();
  w.states = in.vec<planner::State>();
  w.controls = in.vec<planner::Control>();
  w.z_lower = in.vec<double>();
  w.z_upper = in.vec<double>();
  w.lambda = in.vec<double>();
  const uint32_t ids = in.raw<uint32_t>();
  if (ids > planner::kMaxMovingObstacles)
    throw InputError(in.file, in.where, "more obstacle ids than the planner takes");
  for (uint32_t k = 0; k < ids; ++k) w.obstacle_ids.push_back(in.str());
  return w;
}

}  // namespace

json options_to_json(const SolverOptions& o) {
  PlannerSettings s;
  s.options = o;
  json j = settings_json(s, {SettingGroup::kOption});
  json ipopt = json::array();
  for (const auto& [k, v] : o.ipopt_options) ipopt.push_back({k, v});
  j["ipopt_options"] = ipopt;
  return j;
}

SolverOptions options_from_json(const json& recorded, const std::string& file) {
  // Recordings made before an option existed ran with the behaviour its value here restores.
  json j = recorded;
  if (j.is_object() && !j.contains("warm_tail_steps")) j["warm_tail_steps"] = 0;
  PlannerSettings s;
  read_settings_json(j, {SettingGroup::kOption}, file, "options.", true, {"ipopt_options"}, &s);
  SolverOptions& o = s.options;
  if (!j.contains("ipopt_options") || !j["ipopt_options"].is_array())
    throw InputError(file, "options.ipopt_options", "expected a list of [name, value]");
  for (const json& kv : j["ipopt_options"]) {
    if (!kv.is_array() || kv.size() != 2 || !kv[0].is_string() || !kv[1].is_string())
      throw InputError(file, "options.ipopt_options", "expected [name, value] strings");
    o.ipopt_options.emplace_back(kv[0].get<std::string>(), kv[1].get<std::string>());
  }
  return o;
}

ProblemLogWriter::ProblemLogWriter(const std::string& path, const json& header) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot write");
  Out o;
  o.b.insert(o.b.end(), kMagic, kMagic + sizeof(kMagic));
  o.str(header.dump());
  if (std::fwrite(o.b.data(), 1, o.b.size(), f_) != o.b.size())
    throw std::runtime_error(path + ": cannot write");
}

ProblemLogWriter::~ProblemLogWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void ProblemLogWriter::write(int cycle, double t, double elapsed_s, bool retried,
                             const planner::PlanningProblem& p, const planner::WarmStart* warm) {
  Out o;
  o.b.reserve(1 << 15);
  o.raw(kRecordTag);
  o.raw(static_cast<int32_t>(cycle));
  o.raw(t);
  o.raw(elapsed_s);
  o.raw(static_cast<uint8_t>(warm != nullptr));
  o.raw(static_cast<uint8_t>(retried));
  put_problem(o, p);
  if (warm != nullptr) put_warm(o, *warm);
  if (std::fwrite(o.b.data(), 1, o.b.size(), f_) != o.b.size())
    throw std::runtime_error(path_ + ": cannot write");
}

void ProblemLogWriter::flush() { std::fflush(f_); }

ProblemLog read_problem_log(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path, "", "cannot open");
  std::vector<char> bytes;
  char buf[1 << 16];
  for (size_t got; (got = std::fread(buf, 1, sizeof(buf), f)) > 0;)
    bytes.insert(bytes.end(), buf, buf + got);
  std::fclose(f);
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(path, "", "not a problem log (magic TBPLOG1 missing)");
  In in{path, bytes, sizeof(kMagic), "header"};
  ProblemLog log;
  try {
    log.header = json::parse(in.str());
  } catch (const json::parse_error& e) {
    throw InputError(path, "header", std::string("malformed JSON: ") + e.what());
  }
  while (in.pos < bytes.size()) {
    in.where = "record " + std::to_string(log.cycles.size());
    if (in.raw<uint32_t>() != kRecordTag) throw InputError(path, in.where, "bad record tag");
    LoggedCycle c;
    c.cycle = in.raw<int32_t>();
    c.t = in.raw<double>();
    c.elapsed_s = in.raw<double>();
    c.has_warm = in.raw<uint8_t>() != 0;
    c.retried = in.raw<uint8_t>() != 0;
    c.problem = get_problem(in);
    if (c.has_warm) c.warm = get_warm(in);
    log.cycles.push_back(std::move(c));
  }
  return log;
}

}  // namespace sim
