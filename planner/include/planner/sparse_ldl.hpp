#pragma once
/// @file sparse_ldl.hpp
/// A sparse LDL^T factorization for the interior-point KKT systems of the planner, offered to
/// Ipopt through its MA27 interface (linear_solver "ldl").
///
/// Why: Debian's MUMPS spends about 1 ms per factorization of the planner's ~1800-row KKT
/// matrix although it needs only ~0.1 Mflop; the call overhead dominates every iteration.
///
/// How: a fill-reducing ordering from SuiteSparse AMD, an up-looking LDL^T with 1x1 pivots in
/// that fixed order, made safe for indefinite KKT matrices by static regularization (+eps on the
/// primal diagonal, -eps on the dual diagonal: a quasi-definite matrix has an LDL^T for every
/// symmetric ordering) and dynamic regularization of tiny pivots, followed by iterative
/// refinement against the unregularized matrix. The number of negative pivots is the inertia
/// Ipopt needs to detect non-convexity. The primal/dual split comes from ldl_set_kkt_layout()
/// (ma27_shim.hpp); without it no static regularization is applied.

#include <string>
#include <vector>

namespace planner {

/// Sparse symmetric matrix given as triplets (either triangle, duplicates summed), 0-based.
struct SymmetricTriplets {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
};

struct LdlOptions {
  double static_reg = 1e-9;   ///< eps added with the expected sign of each pivot
  double tiny_pivot = 1e-13;  ///< pivots below this are replaced ...
  double dynamic_reg = 1e-7;  ///< ... by this with their expected sign
  int refinement_steps = 2;   ///< at most this many refinement steps (unregularized matrix) ...
  /// ... while ||r|| > refinement_tol (||K|| ||x|| + ||b||), infinity norms (0: always all)
  double refinement_tol = 1e-14;
};

/// Symbolic analysis and numeric factorization of one sparsity structure.
class SparseLdl {
 public:
  /// Analyses the structure (rows/cols of t; values ignored). `sign[i]` is the expected sign of
  /// pivot i (+1 primal, -1 dual, 0 unknown); may be empty.
  void analyse(const SymmetricTriplets& t, const std::vector<int>& sign);
  /// Factorizes with the values of t (same structure as analysed). Returns false if a pivot is
  /// exactly zero with no expected sign (singular).
  bool factorize(const std::vector<double>& values, const LdlOptions& opt = {});
  /// Solves K x = b in place (K the unregularized matrix), with iterative refinement.
  void solve(double* b) const;

  int negative_pivots() const { return neg_; }
  int n() const { return n_; }
  long nnz_factor() const { return static_cast<long>(li_.size()); }

 private:
  void solve_factor(double* x) const;
  int n_ = 0;
  // structure
  std::vector<int> trow_, tcol_;  // triplets, 0-based
  std::vector<int> perm_, pinv_;  // new index k <- old perm_[k]
  std::vector<int> cp_, ci_;      // permuted upper pattern by column (rows < col) + diag
  std::vector<int> tmap_;         // triplet -> slot in cx_
  std::vector<int> diag_slot_;    // slot of the diagonal of each permuted column
  std::vector<int> sign_;         // expected sign per permuted index
  std::vector<int> parent_, lp_, lnz_;
  std::vector<int> li_;
  std::vector<int> row_p_, row_i_;  // pattern of each row of L in elimination order
  // numeric
  std::vector<double> tval_;  // unregularized values (triplet order)
  std::vector<double> cx_;
  std::vector<double> lx_, d_;
  mutable std::vector<double> y_, r_, dx_, rhs_;
  mutable std::vector<int> flag_, pattern_;
  int neg_ = 0;
  int refinement_ = 2;
  double refinement_tol_ = 0.0;
  double k_max_ = 0.0;  // largest |entry| of the unregularized matrix
};

}  // namespace planner
