#pragma once
// The solve of one plan() call (private to the planner): the NLP, the Ipopt application and its
// adapter, kept between cycles, with the starting point and the shifted multipliers.

#include <IpIpoptApplication.hpp>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "ipopt_adapter.hpp"
#include "planner/initial_guess.hpp"
#include "planner/nlp.hpp"
#include "planner/types.hpp"

namespace planner {

/// What one Ipopt run returned.
struct SolveRun {
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string error;  ///< non-empty: Ipopt threw (or could not be set up); no status
  double solve_ms = 0.0;
};

class SolverSession {
 public:
  using Clock = std::chrono::steady_clock;

  /// The NLP for d with `guess` as its starting point: the kept one with d's data while its
  /// structure (states, circles, obstacles) is the same, else a new one (and a new Ipopt
  /// application).
  TrajectoryNlp& bind(NlpData d, const Trajectory& guess);
  /// The bound and constraint multipliers of `warm` shifted by `elapsed_s` onto the bound NLP
  /// (shift_multipliers); false if warm's layout does not fit it.
  bool shift_duals(const WarmStart& warm, double elapsed_s, int tail_steps);
  /// Ipopt on the bound NLP from its starting point (and the shifted multipliers if
  /// `dual_warm`) with opt's options, cut off at `deadline` (max: never). Makes the Ipopt
  /// application first if there is none (or !opt.reuse_solver).
  SolveRun solve(const SolverOptions& opt, bool dual_warm, Clock::time_point deadline);

  TrajectoryNlp& nlp() { return *nlp_; }
  const IpoptAdapter& adapter() const { return *adapter_; }
  /// Whether the last solve kept Ipopt's vector spaces and scaling (SolverOptions::
  /// reuse_structure).
  bool kept_structure() const { return kept_structure_; }

 private:
  std::string make_app(const SolverOptions& opt);
  void set_start_options(const SolverOptions& opt, bool dual_warm);
  void prepare_adapter(const SolverOptions& opt, bool dual_warm, Clock::time_point deadline);
  Ipopt::ApplicationReturnStatus run_ipopt(bool keep_structure);
  bool can_keep_structure(const SolverOptions& opt);
  void note_structure(bool kept, Ipopt::ApplicationReturnStatus status);

  std::unique_ptr<TrajectoryNlp> nlp_;
  Ipopt::SmartPtr<IpoptAdapter> adapter_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  bool app_solved_once_ = false;
  // The bound pattern (bound_pattern) Ipopt's vector spaces were last built for, whether its
  // scaling then came out as the identity, and this solve's pattern.
  std::vector<unsigned char> built_pattern_, pattern_;
  bool built_scaling_identity_ = false;
  std::vector<double> x0_, zl0_, zu0_, lam0_;
  bool kept_structure_ = false;
};

}  // namespace planner
