#include "sim/loop/bend_easing.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

namespace {

double menger_curvature(Point2 a, Point2 b, Point2 c) {
  const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double la = std::hypot(b.x - a.x, b.y - a.y), lb = std::hypot(c.x - b.x, c.y - b.y),
               lc = std::hypot(c.x - a.x, c.y - a.y);
  const double den = la * lb * lc;
  return den > 1e-12 ? std::abs(2.0 * cross) / den : 0.0;
}

// Unit tangents of the original samples (central differences; one-sided at the ends).
std::vector<Point2> tangents(const std::vector<Point2>& p) {
  const size_t n = p.size();
  std::vector<Point2> t(n);
  for (size_t i = 0; i < n; ++i) {
    const Point2 a = p[i == 0 ? 0 : i - 1], b = p[i + 1 < n ? i + 1 : n - 1];
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    t[i] = l > 1e-12 ? Point2{(b.x - a.x) / l, (b.y - a.y) / l} : Point2{1.0, 0.0};
  }
  return t;
}

// Samples within `reach` of a sample sharper than kappa_max (three-point curvature over
// neighbours two apart), never the first or last two.
std::vector<char> near_sharp(const std::vector<Point2>& p, double kappa_max, int reach) {
  const int n = static_cast<int>(p.size());
  std::vector<char> free(n, 0);
  for (int i = 2; i + 2 < n; ++i) {
    if (menger_curvature(p[i - 2], p[i], p[i + 2]) <= kappa_max) continue;
    for (int j = std::max(2, i - reach); j <= std::min(n - 3, i + reach); ++j) free[j] = 1;
  }
  return free;
}

// Solves H x = r for a symmetric positive definite H (m x m, row-major) in place of r.
void cholesky_solve(std::vector<double> H, std::vector<double>& r, int m) {
  for (int j = 0; j < m; ++j) {
    double d = H[j * m + j];
    for (int k = 0; k < j; ++k) d -= H[j * m + k] * H[j * m + k];
    d = std::sqrt(std::max(d, 1e-300));
    H[j * m + j] = d;
    for (int i = j + 1; i < m; ++i) {
      double v = H[i * m + j];
      for (int k = 0; k < j; ++k) v -= H[i * m + k] * H[j * m + k];
      H[i * m + j] = v / d;
    }
  }
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < i; ++k) r[i] -= H[i * m + k] * r[k];
    r[i] /= H[i * m + i];
  }
  for (int i = m - 1; i >= 0; --i) {
    for (int k = i + 1; k < m; ++k) r[i] -= H[k * m + i] * r[k];
    r[i] /= H[i * m + i];
  }
}

// The bending of the line x + l n over the stretch [a, b] (l = 0 outside it) as a quadratic in
// l: the sum over the second differences j that see the stretch of |q_j + sum_k alpha_(k-j) n_k
// l_k|^2, plus weight (base_i + l_i)^2 (base: the current offset from the original line), as its
// Hessian H and the negated gradient at l = 0.
struct StretchQp {
  int m = 0;
  std::vector<double> H, rhs;
};

StretchQp stretch_qp(const std::vector<Point2>& x, const std::vector<Point2>& nrm, int a, int b,
                     double weight, const std::vector<double>& base) {
  StretchQp qp;
  qp.m = b - a + 1;
  const int m = qp.m, n = static_cast<int>(x.size());
  qp.H.assign(m * m, 0.0);
  qp.rhs.assign(m, 0.0);
  for (int i = 0; i < m; ++i) {
    qp.H[i * m + i] = weight;
    qp.rhs[i] = -weight * base[i];
  }
  constexpr double kAlpha[3] = {1.0, -2.0, 1.0};
  for (int j = std::max(1, a - 1); j <= std::min(n - 2, b + 1); ++j) {
    const Point2 q{x[j - 1].x - 2.0 * x[j].x + x[j + 1].x, x[j - 1].y - 2.0 * x[j].y + x[j + 1].y};
    for (int u = 0; u < 3; ++u) {
      const int ku = j - 1 + u;
      if (ku < a || ku > b) continue;
      const Point2 cu{kAlpha[u] * nrm[ku].x, kAlpha[u] * nrm[ku].y};
      qp.rhs[ku - a] -= cu.x * q.x + cu.y * q.y;
      for (int v = 0; v < 3; ++v) {
        const int kv = j - 1 + v;
        if (kv < a || kv > b) continue;
        qp.H[(ku - a) * m + (kv - a)] += kAlpha[v] * (cu.x * nrm[kv].x + cu.y * nrm[kv].y);
      }
    }
  }
  return qp;
}

// Minimises 1/2 l'Hl - rhs'l over lo <= l <= hi by a primal active set: solve with the bound
// variables held, hold every variable that leaves its box, release the one whose multiplier
// has the wrong sign; at most max_rounds solves.
std::vector<double> box_qp(const StretchQp& qp, const std::vector<double>& lo,
                           const std::vector<double>& hi, int max_rounds) {
  const int m = qp.m;
  std::vector<double> l(m, 0.0);
  std::vector<int> held(m, 0);  // 0 free, -1 at lo, +1 at hi
  for (int round = 0; round < max_rounds; ++round) {
    std::vector<int> idx;
    for (int i = 0; i < m; ++i) {
      if (held[i] == 0)
        idx.push_back(i);
      else
        l[i] = held[i] < 0 ? lo[i] : hi[i];
    }
    const int f = static_cast<int>(idx.size());
    std::vector<double> Hf(f * f), r(f);
    for (int u = 0; u < f; ++u) {
      r[u] = qp.rhs[idx[u]];
      for (int i = 0; i < m; ++i)
        if (held[i] != 0) r[u] -= qp.H[idx[u] * m + i] * l[i];
      for (int v = 0; v < f; ++v) Hf[u * f + v] = qp.H[idx[u] * m + idx[v]];
    }
    if (f > 0) cholesky_solve(Hf, r, f);
    bool left_box = false;
    for (int u = 0; u < f; ++u) {
      const int i = idx[u];
      l[i] = r[u];
      if (l[i] < lo[i] - 1e-9 || l[i] > hi[i] + 1e-9) {
        held[i] = l[i] < lo[i] ? -1 : 1;
        left_box = true;
      }
    }
    if (left_box) continue;
    // Multipliers of the held bounds: the gradient must push into the bound.
    int worst = -1;
    double worst_g = 1e-9;
    for (int i = 0; i < m; ++i) {
      if (held[i] == 0) continue;
      double g = -qp.rhs[i];
      for (int k = 0; k < m; ++k) g += qp.H[i * m + k] * l[k];
      const double wrong = held[i] > 0 ? g : -g;  // > 0: the objective wants it back inside
      if (wrong > worst_g) {
        worst_g = wrong;
        worst = i;
      }
    }
    if (worst < 0) break;
    held[worst] = 0;
  }
  for (int i = 0; i < m; ++i) l[i] = std::clamp(l[i], lo[i], hi[i]);
  return l;
}

// Where q lies beside the original line p near segment `hint` (updated): its signed offset
// (left positive) and the room there.
struct BandPlace {
  double offset = 0.0, room_left = 0.0, room_right = 0.0, s = 0.0;
};

BandPlace band_place(const std::vector<Point2>& p, const std::vector<double>& arc,
                     const std::vector<double>& room_left, const std::vector<double>& room_right,
                     Point2 q, int& hint) {
  const int n = static_cast<int>(p.size());
  double best = INFINITY, best_u = 0.0;
  int seg = hint;
  for (int k = std::max(0, hint - 8); k <= std::min(n - 2, hint + 8); ++k) {
    const double ex = p[k + 1].x - p[k].x, ey = p[k + 1].y - p[k].y, l2 = ex * ex + ey * ey;
    const double u =
        l2 > 0.0 ? std::clamp(((q.x - p[k].x) * ex + (q.y - p[k].y) * ey) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(q.x - p[k].x - u * ex, q.y - p[k].y - u * ey);
    if (d < best - 1e-12) {
      best = d;
      best_u = u;
      seg = k;
    }
  }
  hint = seg;
  const Point2 a = p[seg], b = p[seg + 1];
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double side = ex * (q.y - a.y - best_u * ey) - ey * (q.x - a.x - best_u * ex);
  BandPlace bp;
  bp.offset = side >= 0.0 ? best : -best;
  bp.room_left = (1.0 - best_u) * room_left[seg] + best_u * room_left[seg + 1];
  bp.room_right = (1.0 - best_u) * room_right[seg] + best_u * room_right[seg + 1];
  bp.s = arc[seg] + best_u * (arc[seg + 1] - arc[seg]);
  return bp;
}

std::vector<double> arc_lengths(const std::vector<Point2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t k = 1; k < p.size(); ++k)
    s[k] = s[k - 1] + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
  return s;
}

// Spreads the samples a..b evenly over the arc length of x between samples a - 1 and b + 1.
void resample_stretch(std::vector<Point2>& x, int a, int b) {
  const std::vector<Point2> piece(x.begin() + (a - 1), x.begin() + (b + 2));
  const std::vector<double> s = arc_lengths(piece);
  const int m = b - a + 2;  // intervals
  size_t k = 1;
  for (int i = 1; i < m; ++i) {
    const double want = s.back() * i / m;
    while (k + 1 < s.size() && s[k] < want) ++k;
    const double f = s[k] > s[k - 1] ? (want - s[k - 1]) / (s[k] - s[k - 1]) : 0.0;
    x[a - 1 + i] = {piece[k - 1].x + f * (piece[k].x - piece[k - 1].x),
                    piece[k - 1].y + f * (piece[k].y - piece[k - 1].y)};
  }
}

// One stretch: steps of at most o.trust_m sideways, each the box QP about the current line and
// its normals within the band about the original one, then even spacing again.
void ease_stretch(const std::vector<Point2>& p, const std::vector<double>& arc,
                  const std::vector<double>& room_left, const std::vector<double>& room_right,
                  int a, int b, const EaseOptions& o, std::vector<Point2>& x) {
  const int m = b - a + 1;
  std::vector<int> hint(m);
  for (int i = 0; i < m; ++i) hint[i] = std::min(a + i, static_cast<int>(p.size()) - 2);
  std::vector<double> base(m), lo(m), hi(m);
  for (int step = 0; step < o.max_steps; ++step) {
    std::vector<Point2> nrm = tangents(x);
    for (Point2& v : nrm) v = {-v.y, v.x};
    for (int i = 0; i < m; ++i) {
      const BandPlace bp = band_place(p, arc, room_left, room_right, x[a + i], hint[i]);
      base[i] = bp.offset;
      lo[i] = std::max(-bp.room_right - bp.offset, -o.trust_m);
      hi[i] = std::min(bp.room_left - bp.offset, o.trust_m);
      if (lo[i] > hi[i]) lo[i] = hi[i] = 0.5 * (lo[i] + hi[i]);
    }
    const std::vector<double> l =
        box_qp(stretch_qp(x, nrm, a, b, o.weight, base), lo, hi, o.max_rounds);
    double moved = 0.0;
    for (int i = 0; i < m; ++i) {
      x[a + i] = {x[a + i].x + l[i] * nrm[a + i].x, x[a + i].y + l[i] * nrm[a + i].y};
      moved = std::max(moved, std::abs(l[i]));
    }
    resample_stretch(x, a, b);
    if (moved < 1e-3) break;
  }
}

}  // namespace

double max_curvature(const std::vector<Point2>& points, int span) {
  double k = 0.0;
  for (size_t i = span; i + span < points.size(); ++i)
    k = std::max(k, menger_curvature(points[i - span], points[i], points[i + span]));
  return k;
}

std::vector<Point2> ease_sharp_bends(const std::vector<Point2>& points,
                                     const std::vector<double>& room_left,
                                     const std::vector<double>& room_right, const EaseOptions& o) {
  const int n = static_cast<int>(points.size());
  if (n < 5) return points;
  const std::vector<char> free = near_sharp(points, o.kappa_max, o.reach);
  const std::vector<double> arc = arc_lengths(points);
  std::vector<Point2> x = points;
  // Each stretch of free samples is eased on its own (the samples around it stay).
  for (int a = 0; a < n; ++a) {
    if (!free[a]) continue;
    int b = a;
    while (b + 1 < n && free[b + 1]) ++b;
    ease_stretch(points, arc, room_left, room_right, a, b, o, x);
    a = b;
  }
  return x;
}

std::vector<double> arc_along(const std::vector<Point2>& original,
                              const std::vector<Point2>& eased) {
  const std::vector<double> arc = arc_lengths(original);
  const std::vector<double> zero(original.size(), 0.0);
  std::vector<double> s(eased.size(), 0.0);
  int hint = 0;
  for (size_t i = 0; i < eased.size(); ++i) {
    // Samples keep their place on the original line's arc length unless they moved.
    if (eased[i].x == original[i].x && eased[i].y == original[i].y) {
      s[i] = arc[i];
      hint = std::min<int>(i, static_cast<int>(original.size()) - 2);
    } else {
      s[i] = band_place(original, arc, zero, zero, eased[i], hint).s;
    }
    if (i > 0) s[i] = std::max(s[i], s[i - 1]);
  }
  return s;
}

}  // namespace sim
