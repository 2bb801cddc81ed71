// SPDX-License-Identifier: GPL-3.0-or-later
// The θ-walk of Corollary 7.4.3 in interval arithmetic (fixed_distance_walk.hpp). It mirrors
// CagingSolver::Impl::walk step by step (caging_curve.cpp; docs/convex.md, "The caging set"):
// along the θ-line of c only the edge j of P[θ] below c and its two end vertices matter, through
// g_j(t) (c against the line of edge j: a sign change blocks) and f_v(t) (a vertex passes
// x = c_x: the edge below c changes); two-finger equilibrium walls are the roots of c_x(t) = x
// on the equilibrium circles. Here every polynomial has interval coefficients enclosing the
// exact rational ones (world vertices of P[θ] per canonical interval, built once exactly and
// rounded outwards), roots are bracketed by bisection with interval Horner evaluation and
// accepted only where the function is certified monotone with certified opposite end signs,
// and two brackets must be certified disjoint to be ordered. Anything not certain (two events
// too close to separate, a tangency, a root near an event, t = ∞ near the walk): undecided.
#include "convex/fixed_distance_walk.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

namespace cagekit::convex::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Outward rounding of a round-to-nearest result x (the exact value is within half a spacing of
// it). Branch-free: |x| 2^-52 (exact scaling, or rounded to nearest when subnormal, which keeps
// it >= ulp(x), a power of two) is at least the spacing of the doubles next to x, so by the
// monotonicity of round-to-nearest x - max(|x| 2^-52, 2^-1074) is at most the double below x
// (and x + ... at least the one above). This replaced a bit-increment (std::nextafter without
// the library call), whose branches took a large part of the walk's Horner loops; the bounds
// are 1-2 ulps instead of 1. ±∞ stays ±∞ on its own side, +∞ as a lower bound becomes the
// largest double (an overflowed lower bound: the exact value is above it), NaN stays NaN.
inline double dn(double x) {
  if (x == kInf) return std::numeric_limits<double>::max();
  return x - std::max(std::fabs(x) * 0x1p-52, 0x1p-1074);
}
inline double upr(double x) {
  if (x == -kInf) return -std::numeric_limits<double>::max();
  return x + std::max(std::fabs(x) * 0x1p-52, 0x1p-1074);
}
inline Iv whole() { return {-kInf, kInf}; }
inline Iv pt(double x) { return {x, x}; }
inline Iv fix(double lo, double hi) {
  if (std::isnan(lo) || std::isnan(hi)) return whole();
  return {lo, hi};
}
// An exact zero operand needs no rounding: x + 0 = x and x * 0 = 0 exactly (every interval
// encloses a real number). Besides the tighter result this keeps the many zero coefficients of
// the walk's polynomials (w2 = 1 + 2t^2 + t^4, ...) from turning into [-denorm_min, denorm_min],
// whose subnormal arithmetic took most of a query's time (microcode assists).
inline bool is_zero(const Iv& a) { return a.lo == 0 && a.hi == 0; }
inline Iv neg(const Iv& a) { return {-a.hi, -a.lo}; }
inline Iv add(const Iv& a, const Iv& b) {
  if (is_zero(b)) return a;
  if (is_zero(a)) return b;
  return fix(dn(a.lo + b.lo), upr(a.hi + b.hi));
}
inline Iv sub(const Iv& a, const Iv& b) {
  if (is_zero(b)) return a;
  if (is_zero(a)) return neg(b);
  return fix(dn(a.lo - b.hi), upr(a.hi - b.lo));
}
inline Iv mul(const Iv& a, const Iv& b) {
  if (is_zero(a) || is_zero(b)) return {0, 0};
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return whole();
  return {dn(std::min(std::min(p1, p2), std::min(p3, p4))), upr(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
inline Iv sqr(const Iv& a) {
  if (a.lo >= 0) return fix(dn(a.lo * a.lo), upr(a.hi * a.hi));
  if (a.hi <= 0) return fix(dn(a.hi * a.hi), upr(a.lo * a.lo));
  return fix(0.0, upr(std::max(a.lo * a.lo, a.hi * a.hi)));
}
inline Iv div(const Iv& a, const Iv& b) {
  if (b.lo <= 0 && b.hi >= 0) return whole();
  const double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return whole();
  return {dn(std::min(std::min(p1, p2), std::min(p3, p4))), upr(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
inline Iv sqrt_iv(const Iv& a) {
  if (a.hi < 0) return whole();
  return {a.lo <= 0 ? 0.0 : dn(std::sqrt(a.lo)), upr(std::sqrt(a.hi))};
}
inline Iv hull(const Iv& a, const Iv& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
inline int sgn(const Iv& a) { return a.lo > 0 ? 1 : (a.hi < 0 ? -1 : 0); }
// mpq_get_d truncates towards zero: the exact value lies within one ulp of it.
inline Iv ex(const Exact& q) {
  const double v = q.get_d();
  if (!std::isfinite(v)) return whole();
  // an integer below 2^53 (zero included) converts exactly
  if (q.get_den() == 1 && std::fabs(v) < 9007199254740992.0) return {v, v};
  return {dn(v), upr(v)};
}
Iv root_iv(const OrientationRoot& r) {
  if (sgn(r.q) == 0) return ex(r.p);
  return add(ex(r.p), mul(ex(r.q), sqrt_iv(ex(r.D))));
}

// exact polynomials (coefficients of t^0, t^1, ...)
using QP = std::vector<Exact>;
QP qadd(const QP& a, const QP& b) {
  QP r(std::max(a.size(), b.size()), Exact(0));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  return r;
}
QP qscale(const QP& a, const Exact& k) {
  QP r = a;
  for (auto& c : r) c *= k;
  return r;
}
QP qmul(const QP& a, const QP& b) {
  QP r(a.size() + b.size() - 1, Exact(0));
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

}  // namespace

// ---- polynomials with interval coefficients ----
namespace {
// at most degree 7 here (g_j: degree 6)
struct IP {
  struct Coeffs {
    Iv c[8];
    int n = 0;
    std::size_t size() const { return static_cast<std::size_t>(n); }
    bool empty() const { return n == 0; }
    Iv& operator[](std::size_t i) { return c[i]; }
    const Iv& operator[](std::size_t i) const { return c[i]; }
    const Iv& back() const { return c[n - 1]; }
    void push_back(const Iv& v) { c[n++] = v; }
    void assign(std::size_t k, const Iv& v) {
      n = static_cast<int>(k);
      for (int i = 0; i < n; ++i) c[i] = v;
    }
  } a;
};
IP ip_add(const IP& x, const IP& y) {
  IP r;
  r.a.assign(std::max(x.a.size(), y.a.size()), pt(0));
  for (std::size_t i = 0; i < x.a.size(); ++i) r.a[i] = add(r.a[i], x.a[i]);
  for (std::size_t i = 0; i < y.a.size(); ++i) r.a[i] = add(r.a[i], y.a[i]);
  return r;
}
IP ip_scale(const IP& x, const Iv& k) {
  IP r = x;
  for (int i = 0; i < r.a.n; ++i) r.a.c[i] = mul(r.a.c[i], k);
  return r;
}
IP ip_mul(const IP& x, const IP& y) {
  IP r;
  r.a.assign(x.a.size() + y.a.size() - 1, pt(0));
  for (std::size_t i = 0; i < x.a.size(); ++i)
    for (std::size_t j = 0; j < y.a.size(); ++j) r.a[i + j] = add(r.a[i + j], mul(x.a[i], y.a[j]));
  return r;
}
IP ip_deriv(const IP& x) {
  IP r;
  for (std::size_t i = 1; i < x.a.size(); ++i) r.a.push_back(mul(x.a[i], pt(static_cast<double>(i))));
  if (r.a.empty()) r.a.push_back(pt(0));
  return r;
}
// Interval Horner evaluation, the hot loop of every walk (about 60 % of a query's time at
// n = 64 under perf). The products take the end points that the signs of t select (one or two
// multiplications per bound instead of four and a min/max), each bound rounded outwards by one
// ulp as in mul/add; an exact zero coefficient adds nothing (no rounding, see is_zero). A NaN
// (0 * ∞ of an overflowed bound) propagates to the end, where the result becomes the whole
// line — a weaker but still valid enclosure (the walk then says "undecided" where it must).
Iv ip_eval(const IP& p, const Iv& t) {
  Iv r = p.a.back();
  const std::size_t n = p.a.size();
  if (n == 1) return r;
  const double tl = t.lo, th = t.hi;
  if (tl >= 0) {
    for (std::size_t i = n - 1; i-- > 0;) {
      // r * [tl, th] with 0 <= tl <= th: lo = r.lo * (r.lo >= 0 ? tl : th), hi likewise
      const double lo = r.lo * (r.lo >= 0 ? tl : th), hi = r.hi * (r.hi >= 0 ? th : tl);
      const Iv& c = p.a[i];
      if (is_zero(r)) {  // 0 * t = 0 exactly
        r = c;
        continue;
      }
      r = is_zero(c) ? Iv{dn(lo), upr(hi)} : Iv{dn(dn(lo) + c.lo), upr(upr(hi) + c.hi)};
    }
  } else if (th <= 0) {
    for (std::size_t i = n - 1; i-- > 0;) {
      // r * [tl, th] with tl <= th <= 0: lo = r.hi * (r.hi >= 0 ? tl : th), hi = r.lo * (r.lo >= 0 ? th : tl)
      const double lo = r.hi * (r.hi >= 0 ? tl : th), hi = r.lo * (r.lo >= 0 ? th : tl);
      const Iv& c = p.a[i];
      if (is_zero(r)) {  // 0 * t = 0 exactly
        r = c;
        continue;
      }
      r = is_zero(c) ? Iv{dn(lo), upr(hi)} : Iv{dn(dn(lo) + c.lo), upr(upr(hi) + c.hi)};
    }
  } else {
    for (std::size_t i = n - 1; i-- > 0;) r = add(mul(r, t), p.a[i]);
    return r;
  }
  if (std::isnan(r.lo) || std::isnan(r.hi)) return whole();
  return r;
}
// Cauchy bound on the roots (leading coefficient certified nonzero), or -1.
double cauchy(const IP& p) {
  const Iv& L = p.a.back();
  if (sgn(L) == 0) return -1;
  const double lm = std::min(std::fabs(L.lo), std::fabs(L.hi));
  double m = 0;
  for (std::size_t i = 0; i + 1 < p.a.size(); ++i) m = std::max(m, upr(std::max(std::fabs(p.a[i].lo), std::fabs(p.a[i].hi)) / lm));
  const double r = upr(1 + m);
  return std::isfinite(r) ? r : -1;
}
const IP& w2_ip() {
  static const IP w = [] {
    IP x;
    for (double v : {1.0, 0.0, 2.0, 0.0, 1.0}) x.a.push_back(pt(v));
    return x;
  }();
  return w;
}
}  // namespace

// One walk function: its polynomial and derivative.
struct Fn {
  IP p, dp;  // the polynomial in t (coefficients with c_x's enclosure folded in) and its derivative
  // p = p0 + x q: kept apart so that an interval x (a box of third fingers) multiplies the VALUE
  // of q at t, not each coefficient (the dependency problem: q(t) is small where it matters)
  IP p0, dp0, q, dq;
  Iv x{0, 0};
  bool wide = false;  // x is a box, not a rounding enclosure: use the split form (slower)
};
// value and derivative of a walk function over t
inline Iv fv(const Fn& f, const Iv& t) {
  if (!f.wide) return ip_eval(f.p, t);
  const Iv a = ip_eval(f.p0, t), b = add(a, mul(f.x, ip_eval(f.q, t)));
  const Iv c = ip_eval(f.p, t);
  return {std::max(b.lo, c.lo), std::min(b.hi, c.hi)};  // both enclose the exact range
}
inline Iv fd(const Fn& f, const Iv& t) {
  if (!f.wide) return ip_eval(f.dp, t);
  const Iv a = ip_eval(f.dp0, t), b = add(a, mul(f.x, ip_eval(f.dq, t)));
  const Iv c = ip_eval(f.dp, t);
  return {std::max(b.lo, c.lo), std::min(b.hi, c.hi)};
}

struct WalkCtx {
  const FloatWalker& W;
  Iv cx, cy;
  struct EqR {
    std::size_t curve;
    Iv t;
    int in_piece;  // 1, 0 (not), -1 (unknown)
  };
  std::vector<EqR> eq;
  std::vector<Iv> rel;  // the roots of eq that may be walls (in_piece != 0)
  std::size_t walked = 0, skipped = 0;
  std::string why;
  // the height of c is A + s * cx (decide()'s shear; cy above is the box A + s * cx)
  Iv A{0, 0};
  double s = 0;

  // g_j, f_right = f_j, f_left = f_{j+1} for interval iv
  void line(std::size_t iv, std::size_t j, Fn f[3]) const {
    const auto& D = W.ivs_[iv];
    const std::size_t k = (j + 1) % W.n_;
    auto P = [](const FloatWalker::Poly& q) {
      IP r;
      for (const auto& c : q.a) r.a.push_back(c);
      return r;
    };
    const IP& w2 = w2_ip();
    const IP cxw = ip_scale(w2, cx);
    const bool wide = cx.hi - cx.lo > 1e-9 * (1 + std::fabs(cx.lo));
    if (!wide && s == 0) {
      // point query: g_j = A g1 + c_x g2 + g3 from the precomputed exact products (every
      // coefficient an enclosure of the exact one, combined with outward rounding)
      const auto &G1 = D.g1[j].a, &G2 = D.g2[j].a, &G3 = D.g3[j].a;
      IP g;
      const std::size_t deg = std::max(G1.size(), std::max(G2.size(), G3.size()));
      g.a.assign(deg, pt(0));
      for (std::size_t i = 0; i < G1.size(); ++i) g.a[i] = mul(A, G1[i]);
      for (std::size_t i = 0; i < G2.size(); ++i) g.a[i] = add(g.a[i], mul(cx, G2[i]));
      for (std::size_t i = 0; i < G3.size(); ++i) g.a[i] = add(g.a[i], G3[i]);
      f[0].p = g;
      f[1].p = ip_add(P(D.vx[k]), ip_scale(cxw, pt(-1)));  // left end vertex
      f[2].p = ip_add(P(D.vx[j]), ip_scale(cxw, pt(-1)));  // right end vertex
      for (int i = 0; i < 3; ++i) {
        f[i].dp = ip_deriv(f[i].p);
        f[i].wide = false;
      }
      return;
    }
    // g_j = nx (cy w2 - vy) - ny (cx w2 - vx) with cy = A + s cx, grouped as
    // nx (A w2 - vy) + (s nx - ny) cx w2 + ny vx so that a sheared box along edge j stays thin
    const IP nx = P(D.nx[j]), ny = P(D.ny[j]);
    const IP a1 = ip_add(ip_scale(w2, A), ip_scale(P(D.vy[j]), pt(-1)));
    const IP sn = ip_add(ip_scale(nx, pt(s)), ip_scale(ny, pt(-1)));
    f[0].p = ip_add(ip_add(ip_mul(nx, a1), ip_mul(sn, cxw)), ip_mul(ny, P(D.vx[j])));
    f[1].p = ip_add(P(D.vx[k]), ip_scale(cxw, pt(-1)));  // left end vertex
    f[2].p = ip_add(P(D.vx[j]), ip_scale(cxw, pt(-1)));  // right end vertex
    if (wide) {
      f[0].p0 = ip_add(ip_mul(nx, a1), ip_mul(ny, P(D.vx[j])));
      f[0].q = ip_mul(sn, w2);
      f[1].p0 = P(D.vx[k]);
      f[2].p0 = P(D.vx[j]);
      f[1].q = f[2].q = ip_scale(w2, pt(-1));
    }
    for (int i = 0; i < 3; ++i) {
      f[i].dp = ip_deriv(f[i].p);
      f[i].wide = wide;
      if (!wide) continue;
      f[i].dp0 = ip_deriv(f[i].p0);
      f[i].dq = ip_deriv(f[i].q);
      f[i].x = cx;
    }
  }

  // First certified sign change in [a, b] (walk direction dir): 0 none, 1 found (k, [lo, hi]),
  // -1 undecided.
  // Range of f over T: where f' has a certified sign f is monotone and its range is the hull of
  // the end values; otherwise the naive interval Horner value intersected with the mean value
  // form f(m) + f'(T) (T - m).
  // ends (when the derivative's sign is certain): the end values fv(T.lo), fv(T.hi), which
  // search() needs next (computed once).
  static Iv range(const Fn& f, const Iv& T, int* dsign = nullptr, Iv* ends = nullptr) {
    const Iv d = fd(f, T);
    const int sd = sgn(d);
    if (dsign) *dsign = sd;
    if (sd != 0) {
      const Iv va = fv(f, pt(T.lo)), vb = fv(f, pt(T.hi));
      if (ends) ends[0] = va, ends[1] = vb;
      return hull(va, vb);
    }
    const double m = 0.5 * (T.lo + T.hi);
    const Iv mv = add(fv(f, pt(m)), mul(d, sub(T, pt(m))));
    const Iv nv = fv(f, T);
    return {std::max(mv.lo, nv.lo), std::min(mv.hi, nv.hi)};
  }

  int search(const Fn f[3], double a, double b, int dir, int depth, int& k, double& lo, double& hi) const {
    const Iv T{a, b};
    int zero = -1, nz = 0, zd = 0;
    Iv ends[3][2];
    for (int i = 0; i < 3; ++i) {
      int sd = 0;
      if (sgn(range(f[i], T, &sd, ends[i])) == 0) zero = i, ++nz, zd = sd;
    }
    if (nz == 0) return 0;
    if (nz == 1 && zd != 0) {
      // zd != 0: range() evaluated f[zero] at a and b already (the same values as fv here)
      const int sa = sgn(ends[zero][0]), sb = sgn(ends[zero][1]);
      if (sa != 0 && sb != 0) {
        if (sa == sb) return 0;  // monotone without a sign change
        k = zero, lo = a, hi = b;
        return 1;
      }
    }
    if (depth > 200 || !(b - a > 1e-15 * std::max(1.0, std::fabs(a) + std::fabs(b)))) return -1;
    // Split where every function has a certain sign when possible: with interval coefficients
    // (a box of third fingers) a root is only known to lie in a zone of some width, and a split
    // point inside that zone would leave both halves without certain end signs.
    double m = 0.5 * (a + b);
    if (f[0].wide)
    for (double frac : {0.5, 0.375, 0.625, 0.25, 0.75, 0.125, 0.875}) {
      const double x = a + frac * (b - a);
      bool certain = true;
      for (int i = 0; i < 3 && certain; ++i) certain = sgn(fv(f[i], pt(x))) != 0;
      if (certain) {
        m = x;
        break;
      }
    }
    if (!(m > a && m < b)) return -1;
    if (dir > 0) {
      const int r = search(f, a, m, dir, depth + 1, k, lo, hi);
      if (r != 0) return r;
      return search(f, m, b, dir, depth + 1, k, lo, hi);
    }
    const int r = search(f, m, b, dir, depth + 1, k, lo, hi);
    if (r != 0) return r;
    return search(f, a, m, dir, depth + 1, k, lo, hi);
  }

  bool nonzero_on(const Fn f[3], const Iv& T) const {
    for (int i = 0; i < 3; ++i)
      if (sgn(range(f[i], T)) == 0) return false;
    return true;
  }

  // piece membership of a root (1 in, 0 out, -1 unknown)
  int in_piece(const FloatWalker::Curve& cv, const Iv& r) const {
    auto cmpv = [&](bool inf, const Iv& b) {
      if (inf) return -1;  // r finite < ∞
      if (r.lo > b.hi) return 1;
      if (r.hi < b.lo) return -1;
      return 0;
    };
    bool unknown = false;
    for (const auto& p : cv.pieces) {
      const int cf = cmpv(p.from_inf, p.from), ct = cmpv(p.to_inf, p.to);
      if (cf == 0 || ct == 0 || p.order == 0) {
        unknown = true;
        continue;
      }
      const bool in = p.order < 0 ? (cf > 0 && ct < 0) : (cf > 0 || ct < 0);
      if (in) return 1;
    }
    return unknown ? -1 : 0;
  }

  // the two-finger equilibrium wall of curve ci at root r (span j of interval iv):
  // 1 seen, 0 not, -1 undecided (CagingSolver::Impl::wall_at).
  int wall(std::size_t ci, const Iv& r, std::size_t iv, std::size_t j) const {
    const auto& cv = W.curves_[ci];
    const Iv r2 = sqr(r), w = add(pt(1), r2);
    const Iv cs = div(sub(pt(1), r2), w), sn = div(mul(pt(2), r), w);
    const int ce = sgn(add(mul(sn, cv.wx), mul(cs, cv.wy)));
    if (ce == 0) return -1;
    if (ce < 0) return 0;
    const int scy = sgn(cy);
    if (scy == 0) return -1;
    if (scy < 0) return 0;
    const Iv S = sub(cv.r2, sqr(sub(cx, cv.bx)));
    const int c2 = sgn(sub(sqr(cy), S));
    if (c2 == 0) return -1;
    if (c2 < 0) return 0;
    const auto& D = W.ivs_[iv];
    const std::size_t k = (j + 1) % W.n_;
    auto P = [](const FloatWalker::Poly& q) {
      IP x;
      for (const auto& c : q.a) x.a.push_back(c);
      return x;
    };
    const Iv W2 = ip_eval(w2_ip(), r);
    const Iv xj = div(ip_eval(P(D.vx[j]), r), W2), yj = div(ip_eval(P(D.vy[j]), r), W2);
    const Iv xk = div(ip_eval(P(D.vx[k]), r), W2), yk = div(ip_eval(P(D.vy[k]), r), W2);
    const Iv U = add(yj, div(mul(sub(cx, xj), sub(yk, yj)), sub(xk, xj)));
    const int su = sgn(U);
    if (su < 0) return 1;
    const int sa = sgn(sub(S, sqr(U)));
    if (sa > 0) return 1;
    if (sa < 0 && su > 0) return 0;
    return -1;
  }

  // Quiet segment (docs/convex.md, "Fixed base distance", quiet segments): over the whole closed
  // t-range of segment s (its end-event enclosures included) c_x lies strictly between the
  // certified x-bounds of the two end vertices of edge j, and c_y is strictly above the
  // certified height bound of both end vertices. Then for every θ there, c is strictly right of
  // the left end, strictly left of the right end and strictly above the edge (its height over
  // c_x is a convex combination of the two end heights), so g_j, f_j and f_{j+1} have no root in
  // the segment: the exact walk (CagingSolver::Impl::walk) meets no event of edge j there. With
  // no possible wall root (in_piece != 0) in the same range it meets no equilibrium wall
  // either, so it reaches the segment's end with the same span: exactly what the plain walk
  // certifies when it walks the segment without finding anything. The bounds hold for every
  // point of the box cx × cy, so the shortcut is valid for boxes (the subdivision) too.
  bool quiet(std::size_t s, std::size_t j) const {
    if (!W.quiet_skip_ || !W.quiet_ok_[s]) return false;
    const std::size_t n = W.n_, k = (j + 1) % n, b = s * n;
    if (!(cx.lo > W.q_xmax_[b + k] && cx.hi < W.q_xmin_[b + j])) return false;
    if (!(cy.lo > std::max(W.q_ymax_[b + j], W.q_ymax_[b + k]))) return false;
    const auto& sg = W.segs_[s];
    const double lo = sg.lo.t.lo, hi = sg.hi.t.hi;
    for (const Iv& r : rel)
      if (!(r.hi < lo || r.lo > hi)) return false;
    return true;
  }

  // 1 blocked, 0 wall (not caging), -1 undecided
  // inf_after: t0 = ∞ (α = π) at the junction after segment s0 (CagingSolver's lap_range).
  int walk(int dir, std::size_t s0, const Iv& t0, bool inf_after, std::size_t span0) {
    const auto& segs = W.segs_;
    const std::size_t m = segs.size();
    std::size_t span = span0, s = s0;
    if (inf_after && dir > 0) s = (s0 + 1) % m;
    bool first = true;
    Fn f[3];
    for (std::size_t laps = 0; laps <= 2 * m + 2; ++laps) {
      const auto& sg = segs[s];
      const std::size_t iv = sg.interval;
      // lap range
      FloatWalker::Bound lo = sg.lo, hi = sg.hi;
      bool lo_t0 = false, hi_t0 = false, last = false;
      if (!inf_after) {
        if (first) (dir > 0 ? lo_t0 : hi_t0) = true;
        else if (s == s0) (dir > 0 ? hi_t0 : lo_t0) = true, last = true;
      } else if (!first && ((dir > 0 && s == s0) || (dir < 0 && s == (s0 + 1) % m))) {
        last = true;
      }
      if (lo_t0) lo = {false, t0};
      if (hi_t0) hi = {false, t0};
      const FloatWalker::Bound& start = dir > 0 ? lo : hi;
      const FloatWalker::Bound& end = dir > 0 ? hi : lo;
      // the first segment starts at t0 with the start status: always walked
      const bool skip = !first && quiet(s, span);
      if (skip) {
        ++skipped;
      } else {
      ++walked;
      line(iv, span, f);
      auto bound_R = [&]() -> double {
        double R = 1;
        for (int i = 0; i < 3; ++i) {
          const double c = cauchy(f[i].p);
          if (c < 0) return -1;
          R = std::max(R, c);
        }
        for (const auto& e : eq) R = std::max(R, std::max(std::fabs(e.t.lo), std::fabs(e.t.hi)));
        R = upr(R * 2 + 1);
        return std::isfinite(R) && R < 1e150 ? R : -1;
      };
      double cur;
      if (start.infinite) {
        const double R = bound_R();
        if (R < 0) return -1;
        // beyond R nothing happens: start beyond R and beyond the segment's finite end
        const double far = end.infinite ? R : std::max(R, upr(2 * std::max(std::fabs(end.t.lo), std::fabs(end.t.hi)) + 1));
        cur = dir > 0 ? -far : far;
      } else {
        if (!nonzero_on(f, start.t)) return -1;
        cur = dir > 0 ? start.t.hi : start.t.lo;
      }
      for (;;) {
        double end_near;
        if (end.infinite) {
          const double R = bound_R();
          if (R < 0) return -1;
          // nothing happens beyond the root bound R: a cursor already past it walks on to ±∞
          end_near = dir > 0 ? std::max(R, upr(2 * std::fabs(cur) + 1)) : std::min(-R, dn(-2 * std::fabs(cur) - 1));
        } else {
          end_near = dir > 0 ? end.t.lo : end.t.hi;
        }
        if (dir > 0 ? !(cur < end_near) : !(cur > end_near)) return -1;
        int k = -1;
        double elo = 0, ehi = 0;
        const int r = dir > 0 ? search(f, cur, end_near, dir, 0, k, elo, ehi) : search(f, end_near, cur, dir, 0, k, elo, ehi);
        if (r < 0) return -1;
        if (r > 0) {
          // narrow the bracket of the (certified monotone) crossing function by bisection
          const int sl = sgn(fv(f[k], pt(elo)));
          for (int it = 0; it < 80 && ehi - elo > 1e-13 * std::max(1.0, std::fabs(elo)); ++it) {
            const double mid = 0.5 * (elo + ehi);
            const int sm = sgn(fv(f[k], pt(mid)));
            if (sm == 0) break;
            (sm == sl ? elo : ehi) = mid;
          }
        }
        // the near edge of what ends this step: the event bracket or the segment end
        const Iv stop = r > 0 ? Iv{elo, ehi} : (end.infinite ? pt(end_near) : end.t);
        // equilibrium walls strictly between cur and stop, in walk order
        std::vector<std::pair<double, std::size_t>> hits;
        for (std::size_t q = 0; q < eq.size(); ++q) {
          const auto& e = eq[q];
          if (e.in_piece == 0) continue;
          const bool beyond_cur = dir > 0 ? e.t.lo > cur : e.t.hi < cur;
          const bool before_cur = dir > 0 ? e.t.hi < cur : e.t.lo > cur;
          if (before_cur) continue;
          if (!beyond_cur) return -1;  // overlaps the cursor
          const bool before_stop = dir > 0 ? e.t.hi < stop.lo : e.t.lo > stop.hi;
          const bool after_stop = dir > 0 ? e.t.lo > stop.hi : e.t.hi < stop.lo;
          if (after_stop) continue;
          if (!before_stop) return -1;  // overlaps the event or the segment end
          if (e.in_piece < 0) return -1;
          hits.push_back({dir > 0 ? e.t.lo : -e.t.hi, q});
        }
        // Their order does not matter: the exact walk ends at the first wall seen among them,
        // and every one lies before the next event, so the direction ends with a wall iff one
        // of them is a wall (an exact tie among them is uncertain here: undecided).
        for (const auto& h : hits) {
          const int wv = wall(eq[h.second].curve, eq[h.second].t, iv, span);
          if (wv < 0) return -1;
          if (wv > 0) {
            why = "two-finger equilibrium wall";
            return 0;
          }
        }
        if (r == 0) {
          if (!end.infinite && !nonzero_on(f, end.t)) return -1;
          break;
        }
        if (k == 0) return 1;  // c enters P[θ]
        const std::size_t nj = k == 1 ? (span + 1) % W.n_ : (span + W.n_ - 1) % W.n_;
        if (!W.ivs_[iv].leftward[nj]) {
          why = "c leaves the x-range of P[theta]";
          return 0;
        }
        if (!W.ivs_[iv].triangular[nj]) {
          why = "triangular border";
          return 0;
        }
        span = nj;
        line(iv, span, f);
        // the new edge's g and its far vertex must not vanish in the bracket
        const Iv B{elo, ehi};
        if (sgn(fv(f[0], B)) == 0) return -1;
        if (sgn(fv(f[k == 1 ? 1 : 2], B)) == 0) return -1;
        if (sgn(fv(f[k == 1 ? 2 : 1], pt(dir > 0 ? ehi : elo))) == 0) return -1;
        cur = dir > 0 ? ehi : elo;
      }
      }  // walked
      if (last) return 1;  // full turn without walls
      first = false;
      const std::size_t ns = dir > 0 ? (s + 1) % m : (s + m - 1) % m;
      const auto& jseg = dir > 0 ? sg : segs[ns];
      if (jseg.next_infinity) {
        if (skip) line(iv, span, f);  // (a segment at t = ∞ is infinite, never quiet: defensive)
        for (int i = 0; i < 3; ++i)
          if (sgn(f[i].p.a.back()) == 0) return -1;  // a relevant polynomial may vanish at α = π
        for (const auto& cv : W.curves_)
          if (sgn(sub(sub(cv.bx, cv.wx), cx)) == 0) return -1;  // an equilibrium wall at α = π
      } else {
        const std::size_t niv = segs[ns].interval;
        if (!W.ivs_[niv].defined) {
          why = "critical angle";
          return 0;
        }
        if (!W.ivs_[niv].leftward[span]) return -1;  // exact: a tie (boundary)
        if (!W.ivs_[niv].triangular[span]) {
          why = "triangular border at an event";
          return 0;
        }
      }
      s = ns;
    }
    return 1;
  }
};

FloatWalker::FloatWalker(const CanonicalSpace& space, const std::vector<EquilibriumCurve>& curves) {
  const Polygon& P = space.polygon();
  n_ = P.size();
  const Exact& d = space.distance();
  d_ = ex(d);
  struct E {
    Exact ax, ay, ux, uy;
  };
  std::vector<E> edges;
  for (std::size_t i = 0; i < n_; ++i) {
    const Point2 a = P.edge_source(i), b = P.edge_target(i);
    edges.push_back({Exact(a.x), Exact(a.y), Exact(b.x) - Exact(a.x), Exact(b.y) - Exact(a.y)});
  }
  const QP cN{Exact(1), Exact(0), Exact(-1)}, sN{Exact(0), Exact(2)}, w{Exact(1), Exact(0), Exact(1)};
  auto rot = [&](const Exact& ux, const Exact& uy, QP& rx, QP& ry) {
    rx = qadd(qscale(cN, ux), qscale(sN, Exact(-uy)));
    ry = qadd(qscale(sN, ux), qscale(cN, uy));
  };
  auto to_poly = [](const QP& q) {
    Poly p;
    for (const auto& c : q) p.a.push_back(ex(c));
    return p;
  };
  for (const auto& iv : space.intervals()) {
    IntervalData D;
    D.defined = iv.defined;
    D.triangular.assign(n_, 0);
    for (auto e : iv.triangular_edges) D.triangular[e] = 1;
    D.leftward.assign(n_, 0);
    if (iv.defined) {
      // the canonical placement as polynomials in t (CagingSolver's poly_world): b1 on the line
      // of e1, b2 on the line of e2; world = V / (1 + t^2)^2
      const E& A = edges[iv.e1];
      const E& B = edges[iv.e2];
      QP n1x, n1y, n2x, n2y;
      rot(A.ux, A.uy, n1x, n1y);
      rot(B.ux, B.uy, n2x, n2y);
      const Exact k1 = -(A.ux * A.ay - A.uy * A.ax);
      const Exact kap2 = B.ux * B.ay - B.uy * B.ax;
      const Exact delta = A.ux * B.uy - A.uy * B.ux;
      const QP mm = qadd(qscale(n2y, d), qscale(w, kap2));
      const Exact inv = 1 / delta;
      const QP tx = qscale(qadd(qscale(qmul(n2x, w), k1), qmul(n1x, mm)), inv);
      const QP ty = qscale(qadd(qscale(qmul(n2y, w), k1), qmul(n1y, mm)), inv);
      for (std::size_t v = 0; v < n_; ++v) {
        QP vx, vy, dx, dy;
        rot(edges[v].ax, edges[v].ay, vx, vy);
        D.vx.push_back(to_poly(qadd(qmul(vx, w), tx)));
        D.vy.push_back(to_poly(qadd(qmul(vy, w), ty)));
        rot(edges[v].ux, edges[v].uy, dx, dy);
        D.nx.push_back(to_poly(dx));
        D.ny.push_back(to_poly(dy));
        // leftward: sign of the rotated x-direction at the interval's sample (constant inside)
        Exact val = 0;
        for (std::size_t i = dx.size(); i-- > 0;) val = val * iv.sample_t + dx[i];
        D.leftward[v] = sgn(val) < 0;
      }
      // in interval arithmetic on the rounded polynomials (the products the query formed
      // before; exact GMP products here tripled the build time at n = 64)
      auto ip_of = [](const Poly& q) {
        IP x;
        for (const auto& c : q.a) x.a.push_back(c);
        return x;
      };
      auto poly_of = [](const IP& x) {
        Poly q;
        for (std::size_t i = 0; i < x.a.size(); ++i) q.a.push_back(x.a[i]);
        return q;
      };
      // the upper chain: the cyclic run of leftward edges (convex P: one run)
      std::size_t runs = 0, L = 0;
      for (std::size_t j = 0; j < n_; ++j) {
        L += D.leftward[j] != 0;
        if (D.leftward[j] && !D.leftward[(j + n_ - 1) % n_]) ++runs, D.chain_first = j;
      }
      D.chain_len = runs == 1 ? L : 0;
      const IP& W2 = w2_ip();
      for (std::size_t j = 0; j < n_; ++j) {
        const IP nx = ip_of(D.nx[j]), ny = ip_of(D.ny[j]);
        D.g1.push_back(poly_of(ip_mul(nx, W2)));
        D.g2.push_back(poly_of(ip_scale(ip_mul(ny, W2), pt(-1))));
        D.g3.push_back(poly_of(ip_add(ip_mul(ny, ip_of(D.vx[j])), ip_scale(ip_mul(nx, ip_of(D.vy[j])), pt(-1)))));
      }
    }
    ivs_.push_back(std::move(D));
  }
  // events and segments (CagingSolver::Impl::build_segments)
  const auto& ev = space.events();
  for (const auto& e : ev) {
    event_inf_.push_back(e.angle.infinite);
    events_.push_back(e.angle.infinite ? Iv{kInf, kInf} : root_iv(e.angle));
  }
  const auto& ivs = space.intervals();
  const std::size_t m = ivs.size();
  auto bound_of = [&](std::size_t e) {
    Bound b;
    b.infinite = ev[e].angle.infinite;
    if (!b.infinite) b.t = events_[e];
    return b;
  };
  const Bound minf{true, {}}, pinf{true, {}};
  for (std::size_t i = 0; i < m; ++i) {
    from_event_.push_back(ivs[i].from_event);
    to_event_.push_back(ivs[i].to_event);
    const OrientationRoot& A = ev[ivs[i].from_event].angle;
    const OrientationRoot& B = ev[ivs[i].to_event].angle;
    const bool wraps = (m == 1) ? !A.infinite : (!A.infinite && !B.infinite && compare(A, B) >= 0);
    if (A.infinite) {
      segs_.push_back({i, minf, bound_of(ivs[i].to_event), false});
    } else if (B.infinite && m > 1) {
      segs_.push_back({i, bound_of(ivs[i].from_event), pinf, false});
    } else if (wraps) {
      segs_.push_back({i, bound_of(ivs[i].from_event), pinf, true});
      segs_.push_back({i, minf, bound_of(ivs[i].to_event), false});
    } else {
      segs_.push_back({i, bound_of(ivs[i].from_event), bound_of(ivs[i].to_event), false});
    }
  }
  build_quiet_bounds();
  for (const auto& cv : curves) {
    Curve c;
    c.base_finger = cv.base_finger;
    c.bx = cv.base_finger == 1 ? pt(0) : d_;
    c.wx = ex(Exact(cv.third_point.x - cv.base_point.x));
    c.wy = ex(Exact(cv.third_point.y - cv.base_point.y));
    c.r2 = ex(cv.radius_squared);
    for (const auto& p : cv.pieces) {
      Curve::Piece q;
      q.from_inf = p.from.infinite;
      q.to_inf = p.to.infinite;
      if (!q.from_inf) q.from = root_iv(p.from);
      if (!q.to_inf) q.to = root_iv(p.to);
      q.order = compare(p.from, p.to);
      c.pieces.push_back(q);
    }
    curves_.push_back(std::move(c));
  }
}

std::optional<std::size_t> FloatWalker::locate(const Iv& t) const {
  // the finite events are sorted; count those certainly below t
  std::size_t nf = 0;
  while (nf < events_.size() && !event_inf_[nf]) ++nf;
  std::size_t lo = 0, hi = nf;  // first finite event with lo > t.hi ... binary search
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (events_[mid].hi < t.lo) lo = mid + 1;
    else hi = mid;
  }
  const std::size_t below = lo;  // events [0, below) are certainly below t
  if (below < nf && !(t.hi < events_[below].lo)) return std::nullopt;
  // the interval whose from_event is below - 1 (or whose to_event is 0 when below == 0)
  for (std::size_t i = 0; i < from_event_.size(); ++i) {
    if (below == 0 ? (to_event_[i] == 0) : (from_event_[i] == below - 1)) return i;
  }
  return std::nullopt;
}

int FloatWalker::decide(const Iv& t, const Iv& cx, const Iv& A, std::string* why, bool at_pi, double shear,
                        WalkDetail* detail) const {
  // the box of heights: cy = A + shear cx (used where the correlation does not matter)
  const Iv cy = shear == 0 ? A : add(A, mul(pt(shear), cx));
  if (!at_pi && !(std::fabs(t.lo) < 1e8 && std::fabs(t.hi) < 1e8)) return 0;
  std::optional<std::size_t> k;
  if (at_pi) {
    // α = π lies inside the interval that wraps from the last finite event (unless ∞ is an event)
    if (!events_.empty() && event_inf_.back()) return 0;
    for (std::size_t i = 0; i < segs_.size(); ++i)
      if (segs_[i].next_infinity) k = segs_[i].interval;
  } else {
    k = locate(t);
  }
  if (!k) return 0;
  if (detail) detail->interval = static_cast<long>(*k);
  const IntervalData& D = ivs_[*k];
  if (!D.defined) return 0;  // the exact path reports this (bad_parameter)
  // status of c at t (CagingSolver::Impl::status_exact)
  auto P = [](const Poly& q) {
    IP x;
    for (const auto& c : q.a) x.a.push_back(c);
    return x;
  };
  // at α = π every polynomial is read off its nominal leading coefficient (t -> ∞, W2 ~ t^4)
  // For a box of orientations (t.lo < t.hi) the naive Horner enclosure is intersected with the
  // centred form p(m) + p'(t) (t - m), which is much tighter on a short t-range.
  const bool box_t = !at_pi && t.lo < t.hi;
  const double tmid = 0.5 * (t.lo + t.hi);
  auto ev = [&](const IP& p) {
    Iv r = ip_eval(p, t);
    if (box_t) {
      const Iv c = add(ip_eval(p, pt(tmid)), mul(ip_eval(ip_deriv(p), t), sub(t, pt(tmid))));
      r = {std::max(r.lo, c.lo), std::min(r.hi, c.hi)};
    }
    return r;
  };
  auto at = [&](const Poly& q) { return at_pi ? q.a.back() : ev(P(q)); };
  const Iv W2 = at_pi ? pt(1) : ev(w2_ip());
  // The upper chain is x-monotone: when the leftward edge j certainly has its right end right
  // of c and its left end left of c, it is THE edge of the upper chain over c_x, and c is above
  // P[α] iff it is on the outer side of j's line; other vertices' columns and other edges' lines
  // do not matter then (c is certainly outside P). Only when no such edge exists is "c inside
  // P[α]" (every g certainly > 0) the other certain status.
  // The x-signs of all vertices first; g only for the (at most one) leftward edge whose ends
  // certainly straddle c_x, and for every edge only when that one does not give the span (the
  // "inside" test needs them all): the same result as evaluating every g, with n + 4 instead
  // of 5 n polynomial evaluations in the common case.
  long span = -1;
  auto g_sign = [&](std::size_t j) {
    const Iv nx = at(D.nx[j]), ny = at(D.ny[j]);
    const Iv g = add(add(mul(nx, sub(mul(A, W2), at(D.vy[j]))), mul(sub(mul(pt(shear), nx), ny), mul(cx, W2))),
                     mul(ny, at(D.vx[j])));
    return sgn(g);
  };
  auto x_sign = [&](std::size_t v) { return sgn(sub(at(D.vx[v]), mul(cx, W2))); };
  // Binary search along the upper chain first (its vertices have strictly decreasing x, the
  // chain being the run of leftward edges): with certain signs it ends at the edge whose right
  // end is certainly right of c_x and whose left end is certainly left of it, which is the
  // unique edge the linear scan below would accept; any uncertain sign falls back to the scan.
  if (D.chain_len > 0) {
    auto vert = [&](std::size_t i) { return (D.chain_first + i) % n_; };
    std::size_t lo = 0, hi = D.chain_len;
    bool ok = x_sign(vert(lo)) > 0 && x_sign(vert(hi)) < 0;
    while (ok && hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      const int sm = x_sign(vert(mid));
      if (sm > 0) lo = mid;
      else if (sm < 0) hi = mid;
      else ok = false;
    }
    if (ok && g_sign(vert(lo)) < 0) span = static_cast<long>(vert(lo));
  }
  int f_small[64];
  std::vector<int> f_big;
  int* f = f_small;
  if (n_ > 64) {
    f_big.resize(n_);
    f = f_big.data();
  }
  if (span < 0) {
    for (std::size_t v = 0; v < n_; ++v) f[v] = x_sign(v);
    for (std::size_t j = 0; j < n_ && span < 0; ++j) {
      const std::size_t kk = (j + 1) % n_;
      if (D.leftward[j] && f[kk] < 0 && f[j] > 0 && g_sign(j) < 0) span = static_cast<long>(j);
    }
  }
  bool all_in = span < 0;
  for (std::size_t j = 0; j < n_ && all_in; ++j)
    if (g_sign(j) <= 0) all_in = false;
  if (span < 0 && all_in) {
    if (why) *why = "c inside P[alpha]";
    if (detail) detail->inside = true;
    return -1;
  }
  if (span < 0) {
    // No upper-chain edge is certainly below c. The exact status (CagingSolver::Impl::
    // status_exact) is still certain when every vertex is certainly left or right of c_x and c
    // is certainly off the line of every edge whose ends straddle c_x: then c is on no edge
    // (every edge that could hold c straddles c_x), and "enclosing" would need a leftward
    // straddling edge with c on or above its line, i.e. g_j <= 0 — but the scan above found
    // none with g_j certainly < 0, and g_j is certainly nonzero on every straddling edge. So
    // the status is "inside" or "outside" (c right or left of P[alpha], or below it), both
    // non-caging (Lemma 6.3.1: c must be vertically above P[alpha]). This is the common case
    // of a placement whose P[q] encloses c vertically while the canonical translate P[alpha]
    // (Lemma 6.3.2) has moved sideways away from c's column (found by profiling the exact
    // fallbacks of the benchmark's random set: all were "c not vertically above P[theta]").
    bool certain = true, any_straddle = false;
    for (std::size_t v = 0; v < n_ && certain; ++v)
      if (f[v] == 0) certain = false;
    for (std::size_t j = 0; j < n_ && certain; ++j) {
      const std::size_t kk = (j + 1) % n_;
      if (f[j] == f[kk]) continue;  // both certain and equal: not straddling
      any_straddle = true;
      const int gs = g_sign(j);
      if (gs == 0 || (D.leftward[j] && gs < 0)) certain = false;  // the second: cannot happen (scan)
    }
    if (!certain) return 0;  // not certain: the exact path names it
    if (why) *why = any_straddle ? "c not vertically above P[alpha] (below it or inside)"
                                 : "c not vertically above P[alpha] (outside its x-range)";
    return -1;
  }
  if (detail) detail->span = span;
  if (!D.triangular[span]) {
    if (why) *why = "not enclosing (triangular border)";
    return -1;
  }
  WalkCtx ctx{*this, cx, cy, {}, {}, 0, 0, {}};
  ctx.A = A;
  ctx.s = shear;
  // roots of c_x(t) = x on every equilibrium circle: A cos + B sin + C = 0, A = wx, B = -wy,
  // C = bx - x; (C - A) t^2 + 2 B t + (A + C) = 0, discriminant/4 = r^2 - (x - bx)^2.
  std::vector<char> relevant(curves_.size(), 0);
  for (std::size_t ci = 0; ci < curves_.size(); ++ci) {
    const auto& cv = curves_[ci];
    const Iv C = sub(cv.bx, cx);
    const Iv disc = sub(cv.r2, sqr(C));
    const int sd = sgn(disc);
    if (sd < 0) continue;
    if (sd == 0) return 0;
    const Iv a = sub(C, cv.wx), B = neg(cv.wy);
    if (sgn(a) == 0) return 0;  // a root near t = ∞
    const Iv sq = sqrt_iv(disc);
    for (const Iv& root : {div(sub(neg(B), sq), a), div(add(neg(B), sq), a)}) {
      if (!std::isfinite(root.lo) || !std::isfinite(root.hi)) return 0;
      const int ip = ctx.in_piece(cv, root);
      ctx.eq.push_back({ci, root, ip});
      if (ip != 0) relevant[ci] = 1;
    }
  }
  // equilibrium walls exactly at alpha: only when c_x(alpha) = x is certainly false (a curve
  // whose roots are certainly outside all its pieces has no wall anywhere: not needed there;
  // for a box of orientations this is what lets a root curve t_e(x) of an irrelevant circle
  // cross the box)
  {
    const Iv r2 = sqr(t), w = add(pt(1), r2);
    const Iv cs = at_pi ? pt(-1) : div(sub(pt(1), r2), w), sn = at_pi ? pt(0) : div(mul(pt(2), t), w);
    for (std::size_t ci = 0; ci < curves_.size(); ++ci) {
      if (!relevant[ci]) continue;
      const auto& cv = curves_[ci];
      if (sgn(sub(add(cv.bx, sub(mul(cs, cv.wx), mul(sn, cv.wy))), cx)) == 0) return 0;
    }
  }
  for (const auto& e : ctx.eq)
    if (e.in_piece != 0) ctx.rel.push_back(e.t);
  // the segment of t
  std::size_t s0 = segs_.size();
  for (std::size_t s = 0; s < segs_.size(); ++s) {
    if (segs_[s].interval != *k) continue;
    if (at_pi) {
      if (segs_[s].next_infinity) s0 = s;
      continue;
    }
    const bool above_lo = segs_[s].lo.infinite || segs_[s].lo.t.hi < t.lo;
    const bool below_hi = segs_[s].hi.infinite || t.hi < segs_[s].hi.t.lo;
    if (above_lo && below_hi) s0 = s;
  }
  if (s0 == segs_.size()) return 0;
  // c ∈ C(α) iff both directions are blocked (Lemma 7.4.2): one certain wall already decides
  // "not caging", whatever the other direction would do.
  struct Count {  // segment counts for the caller, whatever the return path
    WalkDetail* d;
    const WalkCtx& c;
    ~Count() {
      if (d) d->walked = c.walked, d->skipped = c.skipped;
    }
  } count{detail, ctx};
  const int up = ctx.walk(+1, s0, t, at_pi, static_cast<std::size_t>(span));
  const std::string wu = up < 0 ? std::string("undecided") : ctx.why;
  if (up == 0) {
    if (why) *why = "increasing: " + wu;
    return -1;
  }
  ctx.why.clear();
  const int dn2 = ctx.walk(-1, s0, t, at_pi, static_cast<std::size_t>(span));
  if (dn2 == 0) {
    if (why) *why = "decreasing: " + ctx.why;
    return -1;
  }
  if (up < 0 || dn2 < 0) return 0;
  if (why) *why = "increasing: " + (up ? std::string("blocked") : wu) + "; decreasing: " + (dn2 ? std::string("blocked") : ctx.why);
  return (up > 0 && dn2 > 0) ? 1 : -1;
}

// Certified bounds of every vertex of P[θ] over every finite segment (the quiet-segment
// shortcut of WalkCtx::quiet). The closed t-range [lo.t.lo, hi.t.hi] is cut into kPieces pieces
// whose ends are shared doubles (so they cover it exactly); on each piece the numerators vx, vy
// and W2 = (1 + t^2)^2 are enclosed by the naive interval Horner value intersected with the
// centred form p(m) + p'(T)(T - m) (both contain the range), and x = vx / W2, y = vy / W2 by
// interval division (W2 >= 1). The hull over the pieces encloses the vertex's path.
void FloatWalker::build_quiet_bounds() {
  constexpr int kPieces = 16;
  const std::size_t m = segs_.size();
  q_xmin_.assign(m * n_, kInf);
  q_xmax_.assign(m * n_, -kInf);
  q_ymax_.assign(m * n_, -kInf);
  quiet_ok_.assign(m, 0);
  auto P = [](const Poly& q) {
    IP x;
    for (const auto& c : q.a) x.a.push_back(c);
    return x;
  };
  auto range = [](const IP& p, const Iv& T) {
    const double mid = 0.5 * (T.lo + T.hi);
    const Iv naive = ip_eval(p, T);
    const Iv c = add(ip_eval(p, pt(mid)), mul(ip_eval(ip_deriv(p), T), sub(T, pt(mid))));
    return Iv{std::max(naive.lo, c.lo), std::min(naive.hi, c.hi)};
  };
  for (std::size_t s = 0; s < m; ++s) {
    const Seg& sg = segs_[s];
    if (sg.lo.infinite || sg.hi.infinite || !ivs_[sg.interval].defined) continue;
    const double lo = sg.lo.t.lo, hi = sg.hi.t.hi;
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) continue;
    const IntervalData& D = ivs_[sg.interval];
    bool ok = true;
    for (int i = 0; i < kPieces && ok; ++i) {
      const double a = i == 0 ? lo : lo + (hi - lo) * i / kPieces;
      const double b = i + 1 == kPieces ? hi : lo + (hi - lo) * (i + 1) / kPieces;
      const Iv T{std::min(a, b), std::max(a, b)};
      const Iv W2 = range(w2_ip(), T);
      if (!(W2.lo > 0)) {
        ok = false;
        break;
      }
      for (std::size_t v = 0; v < n_; ++v) {
        const Iv x = div(range(P(D.vx[v]), T), W2), y = div(range(P(D.vy[v]), T), W2);
        if (!(std::isfinite(x.lo) && std::isfinite(x.hi) && std::isfinite(y.hi))) {
          ok = false;
          break;
        }
        double& xmin = q_xmin_[s * n_ + v];
        double& xmax = q_xmax_[s * n_ + v];
        double& ymax = q_ymax_[s * n_ + v];
        xmin = std::min(xmin, x.lo), xmax = std::max(xmax, x.hi), ymax = std::max(ymax, y.hi);
      }
    }
    quiet_ok_[s] = ok;
  }
}

FloatWalker::SegmentInfo FloatWalker::segment(std::size_t s) const {
  SegmentInfo out;
  out.interval = segs_[s].interval;
  out.lo_infinite = segs_[s].lo.infinite;
  out.hi_infinite = segs_[s].hi.infinite;
  out.lo = segs_[s].lo.t;
  out.hi = segs_[s].hi.t;
  return out;
}

namespace {
double mid_eval(const std::vector<Iv>& a, double t) {
  double r = 0;
  for (std::size_t i = a.size(); i-- > 0;) r = r * t + 0.5 * (a[i].lo + a[i].hi);
  return r;
}
}  // namespace

void FloatWalker::vertex_at(std::size_t k, std::size_t v, double t, double& x, double& y) const {
  const auto& D = ivs_[k];
  const double w = (1 + t * t) * (1 + t * t);
  x = mid_eval(D.vx[v].a, t) / w;
  y = mid_eval(D.vy[v].a, t) / w;
}

bool FloatWalker::chain_edge_at(std::size_t k, double t, double x, std::size_t& j) const {
  const auto& D = ivs_[k];
  if (!D.defined) return false;
  for (std::size_t e = 0; e < n_; ++e) {
    if (!D.leftward[e]) continue;
    double xr, yr, xl, yl;
    vertex_at(k, e, t, xr, yr);
    vertex_at(k, (e + 1) % n_, t, xl, yl);
    if (xl <= x && x <= xr) {
      j = e;
      return true;
    }
  }
  return false;
}

bool FloatWalker::certainly_spans(std::size_t k, std::size_t j, const Iv& t, const Iv& x) const {
  const auto& D = ivs_[k];
  if (!D.defined || j >= n_ || !D.leftward[j]) return false;
  auto P = [](const Poly& q) {
    IP r;
    for (const auto& c : q.a) r.a.push_back(c);
    return r;
  };
  const Iv W2 = ip_eval(w2_ip(), t);
  const Iv fr = sub(ip_eval(P(D.vx[j]), t), mul(x, W2));
  const Iv fl = sub(ip_eval(P(D.vx[(j + 1) % n_]), t), mul(x, W2));
  return sgn(fr) > 0 && sgn(fl) < 0;
}

bool FloatWalker::certainly_above_edge(std::size_t k, std::size_t j, const Iv& t, const Iv& cx, const Iv& A,
                                       double shear) const {
  const auto& D = ivs_[k];
  if (!D.defined || j >= n_) return false;
  auto P = [](const Poly& q) {
    IP x;
    for (const auto& c : q.a) x.a.push_back(c);
    return x;
  };
  auto at = [&](const Poly& q) { return ip_eval(P(q), t); };
  const Iv W2 = ip_eval(w2_ip(), t);
  const Iv nx = at(D.nx[j]), ny = at(D.ny[j]);
  // decide()'s g_j: < 0 is the outer side of edge j (c above an upper-chain edge)
  const Iv g = add(add(mul(nx, sub(mul(A, W2), at(D.vy[j]))), mul(sub(mul(pt(shear), nx), ny), mul(cx, W2))),
                   mul(ny, at(D.vx[j])));
  return sgn(g) < 0;
}

}  // namespace cagekit::convex::detail
