#include "planner/sparse_ldl.hpp"

#include <HSLLoader.h>
#include <suitesparse/amd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "ma27_shim.hpp"

namespace planner {

namespace {

// The pattern of A + A^T without the diagonal, by column, each column sorted and without
// duplicates (what AMD needs), from the triplets of one triangle (or both).
void amd_input_pattern(int n, const std::vector<int>& trow, const std::vector<int>& tcol,
                       std::vector<int>& bp, std::vector<int>& bi) {
  const size_t nz = trow.size();
  std::vector<int> cnt(n + 1, 0);
  for (size_t q = 0; q < nz; ++q) {
    if (trow[q] != tcol[q]) {
      ++cnt[trow[q]];
      ++cnt[tcol[q]];
    }
  }
  std::vector<int> ap(n + 1, 0);
  for (int i = 0; i < n; ++i) ap[i + 1] = ap[i] + cnt[i];
  std::vector<int> ai(ap[n]);
  std::vector<int> fill(ap.begin(), ap.end() - 1);
  for (size_t q = 0; q < nz; ++q) {
    const int i = trow[q], j = tcol[q];
    if (i == j) continue;
    ai[fill[i]++] = j;
    ai[fill[j]++] = i;
  }
  // Sort and deduplicate each column for AMD.
  bp.assign(n + 1, 0);
  bi.reserve(ai.size());
  for (int i = 0; i < n; ++i) {
    std::sort(ai.begin() + ap[i], ai.begin() + ap[i + 1]);
    const auto end = std::unique(ai.begin() + ap[i], ai.begin() + ap[i + 1]);
    bi.insert(bi.end(), ai.begin() + ap[i], end);
    bp[i + 1] = static_cast<int>(bi.size());
  }
}

// AMD's fill-reducing ordering of the pattern (bp, bi): new index k <- old perm[k]; the
// identity if AMD fails.
void amd_ordering(int n, const std::vector<int>& bp, const std::vector<int>& bi,
                  std::vector<int>& perm) {
  perm.assign(n, 0);
  double control[AMD_CONTROL], info[AMD_INFO];
  amd_defaults(control);
  if (n > 0 && amd_order(n, bp.data(), bi.empty() ? nullptr : bi.data(), perm.data(), control,
                         info) < AMD_OK) {
    for (int i = 0; i < n; ++i) perm[i] = i;
  }
}

// Upper triangle of the permuted matrix by column (cp, ci), one slot per distinct entry,
// diagonal always present; tmap: the slot of each triplet, diag_slot: of each diagonal.
void permuted_upper_pattern(int n, const std::vector<int>& trow, const std::vector<int>& tcol,
                            const std::vector<int>& pinv, std::vector<int>& cp,
                            std::vector<int>& ci, std::vector<int>& tmap,
                            std::vector<int>& diag_slot) {
  const size_t nz = trow.size();
  std::vector<std::pair<int, int>> entries;  // (column, row) in permuted indices
  entries.reserve(nz + n);
  for (size_t q = 0; q < nz; ++q) {
    const int a = pinv[trow[q]], b = pinv[tcol[q]];
    entries.push_back({std::max(a, b), std::min(a, b)});
  }
  for (int k = 0; k < n; ++k) entries.push_back({k, k});
  std::vector<int> order(entries.size());
  for (size_t q = 0; q < order.size(); ++q) order[q] = static_cast<int>(q);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return entries[x] < entries[y]; });
  cp.assign(n + 1, 0);
  ci.clear();
  std::vector<int> slot_of(entries.size());
  for (size_t q = 0; q < order.size(); ++q) {
    const auto& e = entries[order[q]];
    if (q == 0 || e != entries[order[q - 1]]) {
      ci.push_back(e.second);
      ++cp[e.first + 1];
    }
    slot_of[order[q]] = static_cast<int>(ci.size()) - 1;
  }
  for (int k = 0; k < n; ++k) cp[k + 1] += cp[k];
  tmap.assign(slot_of.begin(), slot_of.begin() + nz);
  diag_slot.assign(n, 0);
  for (int k = 0; k < n; ++k) diag_slot[k] = slot_of[nz + k];
}

// Elimination tree (parent) and column counts of L (lnz) of the upper pattern (cp, ci); flag is
// workspace of size n.
void elimination_tree(int n, const std::vector<int>& cp, const std::vector<int>& ci,
                      std::vector<int>& parent, std::vector<int>& lnz, std::vector<int>& flag) {
  parent.assign(n, -1);
  lnz.assign(n, 0);
  flag.assign(n, -1);
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    for (int p = cp[k]; p < cp[k + 1]; ++p) {
      for (int i = ci[p]; flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        ++lnz[i];
        flag[i] = k;
      }
    }
  }
}

// The nonzero pattern of each row of L (row_p, row_i), in the order the numeric factorization
// eliminates it (the reach of the row's entries along the elimination tree): it depends on the
// structure only, so it is found once in the analysis instead of in every factorization. flag
// and pattern are workspace of size n; nnz_l (the entries of L) sizes row_i.
void row_patterns(int n, const std::vector<int>& cp, const std::vector<int>& ci,
                  const std::vector<int>& parent, int nnz_l, std::vector<int>& flag,
                  std::vector<int>& pattern, std::vector<int>& row_p, std::vector<int>& row_i) {
  pattern.assign(n, 0);
  row_p.assign(n + 1, 0);
  row_i.clear();
  row_i.reserve(nnz_l);
  std::fill(flag.begin(), flag.end(), -1);
  for (int k = 0; k < n; ++k) {
    int top = n;
    flag[k] = k;
    for (int p = cp[k]; p < cp[k + 1]; ++p) {
      int i = ci[p];
      int len = 0;
      for (; flag[i] != k; i = parent[i]) {
        pattern[len++] = i;
        flag[i] = k;
      }
      while (len > 0) pattern[--top] = pattern[--len];
    }
    row_i.insert(row_i.end(), pattern.begin() + top, pattern.end());
    row_p[k + 1] = static_cast<int>(row_i.size());
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Factorization.

void SparseLdl::analyse(const SymmetricTriplets& t, const std::vector<int>& sign) {
  n_ = t.n;
  const int n = n_;
  trow_ = t.rows;
  tcol_ = t.cols;

  // AMD on the pattern of A + A^T without the diagonal.
  std::vector<int> bp, bi;
  amd_input_pattern(n, trow_, tcol_, bp, bi);
  amd_ordering(n, bp, bi, perm_);
  pinv_.assign(n, 0);
  for (int k = 0; k < n; ++k) pinv_[perm_[k]] = k;
  sign_.assign(n, 0);
  if (static_cast<int>(sign.size()) == n) {
    for (int k = 0; k < n; ++k) sign_[k] = sign[perm_[k]];
  }

  permuted_upper_pattern(n, trow_, tcol_, pinv_, cp_, ci_, tmap_, diag_slot_);
  elimination_tree(n, cp_, ci_, parent_, lnz_, flag_);
  lp_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) lp_[k + 1] = lp_[k] + lnz_[k];
  row_patterns(n, cp_, ci_, parent_, lp_[n], flag_, pattern_, row_p_, row_i_);

  // Numeric storage and workspace, sized once.
  li_.assign(lp_[n], 0);
  lx_.assign(lp_[n], 0.0);
  d_.assign(n, 0.0);
  y_.assign(n, 0.0);
  r_.assign(n, 0.0);
  rhs_.assign(n, 0.0);
  dx_.assign(n, 0.0);
  pattern_.assign(n, 0);
  cx_.assign(ci_.size(), 0.0);
}

bool SparseLdl::factorize(const std::vector<double>& values, const LdlOptions& opt) {
  const int n = n_;
  tval_ = values;
  std::fill(cx_.begin(), cx_.end(), 0.0);
  for (size_t q = 0; q < tmap_.size(); ++q) cx_[tmap_[q]] += values[q];
  bool regularized = false;
  if (opt.static_reg > 0.0) {
    for (int k = 0; k < n; ++k) {
      if (sign_[k] != 0) {
        cx_[diag_slot_[k]] += sign_[k] * opt.static_reg;
        regularized = true;
      }
    }
  }
  neg_ = 0;
  std::fill(lnz_.begin(), lnz_.end(), 0);
  for (int k = 0; k < n; ++k) {
    // Row k of L by a sparse triangular solve along the elimination tree (up-looking LDL^T).
    y_[k] = 0.0;
    for (int p = cp_[k]; p < cp_[k + 1]; ++p) y_[ci_[p]] += cx_[p];
    double d = y_[k];
    y_[k] = 0.0;
    for (int q = row_p_[k]; q < row_p_[k + 1]; ++q) {
      const int i = row_i_[q];
      const double yi = y_[i];
      y_[i] = 0.0;
      const int p2 = lp_[i] + lnz_[i];
      for (int p = lp_[i]; p < p2; ++p) y_[li_[p]] -= lx_[p] * yi;
      const double lki = yi / d_[i];
      d -= lki * yi;
      li_[p2] = k;
      lx_[p2] = lki;
      ++lnz_[i];
    }
    if (!(std::abs(d) >= opt.tiny_pivot)) {
      if (sign_[k] == 0 || !std::isfinite(d)) return false;
      d = sign_[k] * opt.dynamic_reg;
      regularized = true;
    }
    d_[k] = d;
    if (d < 0.0) ++neg_;
  }
  refinement_ = regularized ? opt.refinement_steps : 0;
  refinement_tol_ = opt.refinement_tol;
  k_max_ = 0.0;
  for (double v : tval_) k_max_ = std::max(k_max_, std::abs(v));
  return true;
}

void SparseLdl::solve_factor(double* x) const {
  const int n = n_;
  double* y = const_cast<double*>(y_.data());
  for (int k = 0; k < n; ++k) y[k] = x[perm_[k]];
  for (int j = 0; j < n; ++j) {
    const double yj = y[j];
    for (int p = lp_[j]; p < lp_[j + 1]; ++p) y[li_[p]] -= lx_[p] * yj;
  }
  for (int j = 0; j < n; ++j) y[j] /= d_[j];
  for (int j = n - 1; j >= 0; --j) {
    double yj = y[j];
    for (int p = lp_[j]; p < lp_[j + 1]; ++p) yj -= lx_[p] * y[li_[p]];
    y[j] = yj;
  }
  for (int k = 0; k < n; ++k) x[perm_[k]] = y[k];
  std::fill(y, y + n, 0.0);
}

void SparseLdl::solve(double* b) const {
  const int n = n_;
  if (refinement_ == 0) {
    solve_factor(b);
    return;
  }
  double* rhs = rhs_.data();
  double* r = r_.data();
  double* dx = dx_.data();
  std::copy(b, b + n, rhs);
  double rhs_max = 0.0;
  for (int i = 0; i < n; ++i) rhs_max = std::max(rhs_max, std::abs(rhs[i]));
  solve_factor(b);
  for (int step = 0; step < refinement_; ++step) {
    std::copy(rhs, rhs + n, r);
    for (size_t q = 0; q < tval_.size(); ++q) {
      const int i = trow_[q], j = tcol_[q];
      r[i] -= tval_[q] * b[j];
      if (i != j) r[j] -= tval_[q] * b[i];
    }
    // Ipopt's own test of a solve, ||r|| / (||K|| ||x|| + ||b||) (infinity norms): once it is
    // far below Ipopt's threshold (residual_ratio_max, 1e-10), another step changes nothing.
    double r_max = 0.0, x_max = 0.0;
    for (int i = 0; i < n; ++i) {
      r_max = std::max(r_max, std::abs(r[i]));
      x_max = std::max(x_max, std::abs(b[i]));
    }
    if (!(r_max > refinement_tol_ * (k_max_ * x_max + rhs_max))) break;
    std::copy(r, r + n, dx);
    solve_factor(dx);
    for (int i = 0; i < n; ++i) b[i] += dx[i];
  }
}

// ---------------------------------------------------------------------------------------------
// MA27 interface for Ipopt.

namespace {

struct KktLayout {
  int n_x = 0, m_eq = 0, m_ineq = 0;
};
thread_local KktLayout g_layout;

struct CacheEntry {
  int id = 0;
  std::uint64_t hash = 0;
  int n = 0, nz = 0;
  long last_use = 0;
  SparseLdl ldl;
};
thread_local std::vector<CacheEntry> g_cache;
thread_local int g_next_id = 1;
thread_local long g_clock = 0;
constexpr size_t kCacheSize = 4;
constexpr int kMagic = 0x4c444c31;  // "LDL1"

std::uint64_t structure_hash(int n, int nz, const ipfint* irn, const ipfint* icn) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(n));
  mix(static_cast<std::uint64_t>(nz));
  for (int q = 0; q < nz; ++q) {
    mix(static_cast<std::uint64_t>(irn[q]) << 32 | static_cast<std::uint32_t>(icn[q]));
  }
  return h;
}

// Expected pivot signs from the layout, checked against the slack block's structure.
std::vector<int> expected_signs(int n, const SymmetricTriplets& t) {
  const KktLayout L = g_layout;
  if (L.n_x <= 0 || n != L.n_x + L.m_eq + 2 * L.m_ineq) return {};
  const int s0 = L.n_x, d0 = L.n_x + L.m_ineq + L.m_eq;
  // Each slack couples only to its own inequality row.
  std::vector<int> links(L.m_ineq, 0);
  for (size_t q = 0; q < t.rows.size(); ++q) {
    int i = t.rows[q], j = t.cols[q];
    if (i == j) continue;
    for (int pass = 0; pass < 2; ++pass, std::swap(i, j)) {
      if (i >= s0 && i < s0 + L.m_ineq) {
        if (j != d0 + (i - s0)) return {};
        ++links[i - s0];
      }
    }
  }
  for (int c : links) {
    if (c != 1) return {};
  }
  std::vector<int> sign(n, -1);
  std::fill(sign.begin(), sign.begin() + L.n_x + L.m_ineq, 1);
  return sign;
}

CacheEntry* find_entry(std::uint64_t hash, int n, int nz) {
  for (auto& e : g_cache) {
    if (e.hash == hash && e.n == n && e.nz == nz) {
      e.last_use = ++g_clock;
      return &e;
    }
  }
  return nullptr;
}

CacheEntry* find_id(int id) {
  for (auto& e : g_cache) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

CacheEntry* analyse_entry(int n, int nz, const ipfint* irn, const ipfint* icn) {
  const std::uint64_t hash = structure_hash(n, nz, irn, icn);
  if (CacheEntry* e = find_entry(hash, n, nz)) return e;
  if (g_cache.size() >= kCacheSize) {
    auto oldest = std::min_element(
        g_cache.begin(), g_cache.end(),
        [](const CacheEntry& a, const CacheEntry& b) { return a.last_use < b.last_use; });
    g_cache.erase(oldest);
  }
  SymmetricTriplets t;
  t.n = n;
  t.rows.reserve(nz);
  t.cols.reserve(nz);
  for (int q = 0; q < nz; ++q) {
    // MA27 ignores out-of-range entries; keep them as explicit zeros on the first diagonal so
    // that the value array stays aligned.
    const bool ok = irn[q] >= 1 && irn[q] <= n && icn[q] >= 1 && icn[q] <= n;
    t.rows.push_back(ok ? irn[q] - 1 : 0);
    t.cols.push_back(ok ? icn[q] - 1 : 0);
  }
  g_cache.emplace_back();
  CacheEntry& e = g_cache.back();
  e.id = g_next_id++;
  e.hash = hash;
  e.n = n;
  e.nz = nz;
  e.last_use = ++g_clock;
  e.ldl.analyse(t, expected_signs(n, t));
  return &e;
}

extern "C" {

void ldl_ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  cntl[0] = 0.1;
  cntl[1] = 1.0;
  cntl[2] = 0.0;
}

void ldl_ma27ad(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, ipfint*, ipfint*,
                ipfint* IKEEP, ipfint*, ipfint* NSTEPS, ipfint*, ipfint*, double*, ipfint* INFO,
                double* OPS) {
  std::fill(INFO, INFO + 20, 0);
  CacheEntry* e = analyse_entry(*N, *NZ, IRN, ICN);
  IKEEP[0] = e->id;
  *NSTEPS = 1;
  *OPS = static_cast<double>(e->ldl.nnz_factor());
  INFO[4] = 1;  // real workspace: only the values (Ipopt allocates max(NZ, 5 * this))
  INFO[5] = 2;  // integer workspace: the handle
}

void ldl_ma27bd(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, double* A, ipfint*,
                ipfint* IW, ipfint* LIW, ipfint* IKEEP, ipfint*, ipfint* MAXFRT, ipfint*, ipfint*,
                double* CNTL, ipfint* INFO) {
  std::fill(INFO, INFO + 20, 0);
  if (*LIW < 2) {
    INFO[0] = -3;
    INFO[1] = 2;
    return;
  }
  // The analysis' handle (ma27ad wrote it into IKEEP); hashing the structure again on every
  // factorization cost 1.5 % of a solve. A handle that is gone or does not fit: analyse.
  CacheEntry* e = find_id(IKEEP[0]);
  if (e == nullptr || e->n != *N || e->nz != *NZ) {
    e = analyse_entry(*N, *NZ, IRN, ICN);
  } else {
    e->last_use = ++g_clock;
  }
  thread_local std::vector<double> values;
  values.assign(A, A + *NZ);
  LdlOptions opt;
  // Ipopt raises the pivot tolerance when it wants a more accurate factorization.
  opt.tiny_pivot = std::max(opt.tiny_pivot, 1e-13 * CNTL[0] / 1e-8);
  const bool ok = e->ldl.factorize(values, opt);
  IW[0] = kMagic;
  IW[1] = e->id;
  *MAXFRT = 1;
  INFO[0] = ok ? 0 : 3;
  INFO[14] = e->ldl.negative_pivots();
}

void ldl_ma27cd(ipfint* N, double*, ipfint*, ipfint* IW, ipfint*, double*, ipfint*, double* RHS,
                ipfint*, ipfint*, ipfint*, double*) {
  CacheEntry* e = IW[0] == kMagic ? find_id(IW[1]) : nullptr;
  if (e == nullptr || e->n != *N) {
    std::fill(RHS, RHS + *N, NAN);  // Ipopt sees a failed solve
    return;
  }
  e->ldl.solve(RHS);
}

}  // extern "C"

bool g_installed = false;

}  // namespace

void ldl_set_kkt_layout(int n_x, int m_eq, int m_ineq) { g_layout = {n_x, m_eq, m_ineq}; }

bool ldl_install_as_ma27(std::string* error) {
  if (g_installed) return true;
  // Ipopt only uses MA27 once some "HSL library" is loaded; Ipopt's own library serves as the
  // handle, and the function pointers are then replaced by ours.
  char buf[256] = {0};
  if (!LSL_isHSLLoaded() && LSL_loadHSL("libipopt.so.1", buf, 255) != 0) {
    if (error) *error = std::string("cannot register the LDL solver with Ipopt: ") + buf;
    return false;
  }
  LSL_setMA27(reinterpret_cast<ma27ad_t>(&ldl_ma27ad), reinterpret_cast<ma27bd_t>(&ldl_ma27bd),
              reinterpret_cast<ma27cd_t>(&ldl_ma27cd), reinterpret_cast<ma27id_t>(&ldl_ma27id));
  g_installed = true;
  return true;
}

void ldl_uninstall_ma27() {
  if (!g_installed) return;
  LSL_unloadHSL();
  g_installed = false;
}

}  // namespace planner
