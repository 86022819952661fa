#pragma once
/// @file problem_log.hpp
/// Every cycle's planning problem and the warm-start data it was planned with, recorded by
/// `testbed run --record-problems` into `problems.bin` and replayed by `planner_bench --replay`.
///
/// Binary and exact (doubles as their bytes), so that a replay gets bit-identical inputs and the
/// recording costs a few microseconds per cycle. Layout: the magic "TBPLOG1\n", a length-prefixed
/// JSON header (the solver options of the run, the scenario's name), then one record per cycle:
/// cycle number, time, the elapsed time passed to plan(), whether warm-start data was offered,
/// whether the cycle retried cold, the problem, and the warm-start data if offered. Little-endian
/// machines only (checked).

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/types.hpp"

namespace sim {

struct LoggedCycle {
  int cycle = 0;
  double t = 0.0;          ///< simulation time of the cycle [s]
  double elapsed_s = 0.0;  ///< passed to plan(): time since the warm start's plan [s]
  bool has_warm = false;   ///< warm-start data was offered to the first solve
  bool retried = false;    ///< the closed loop also solved the cycle cold (stall retry)
  planner::PlanningProblem problem;
  planner::WarmStart warm;  ///< meaningful when has_warm
};

/// The solver options as JSON (every field) and back; unknown or missing keys are errors naming
/// `file`.
nlohmann::json options_to_json(const planner::SolverOptions& o);
planner::SolverOptions options_from_json(const nlohmann::json& j, const std::string& file);

/// Appends records to a new problems.bin; throws std::runtime_error if it cannot be written.
class ProblemLogWriter {
 public:
  ProblemLogWriter(const std::string& path, const nlohmann::json& header);
  ~ProblemLogWriter();
  ProblemLogWriter(const ProblemLogWriter&) = delete;
  ProblemLogWriter& operator=(const ProblemLogWriter&) = delete;
  /// `warm` may be null (a cold cycle).
  void write(int cycle, double t, double elapsed_s, bool retried, const planner::PlanningProblem& p,
             const planner::WarmStart* warm);
  void flush();

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

struct ProblemLog {
  nlohmann::json header;
  std::vector<LoggedCycle> cycles;
};

/// Reads a whole problems.bin; throws InputError naming the file and the record on a truncated
/// or malformed file.
ProblemLog read_problem_log(const std::string& path);

}  // namespace sim
