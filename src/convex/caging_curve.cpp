// SPDX-License-Identifier: GPL-3.0-or-later
// Exact membership in the caging set of a convex polygon (thesis Lemma 7.4.2 / Corollary
// 7.4.3, walked along one θ-line of canonical arrangement space) and the traced K / C for
// drawing. Model and proofs: include/cagekit/convex/caging_curve.hpp, docs/convex.md.
#include "cagekit/convex/caging_curve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"

namespace cagekit::convex {

const char* to_string(CageVerdict v) {
  switch (v) {
    case CageVerdict::caging: return "caging";
    case CageVerdict::non_caging: return "non_caging";
    case CageVerdict::boundary: return "boundary";
  }
  return "?";
}

namespace {

// ---------------------------------------------------------------------------------------
// Univariate polynomials over Q (coefficient i of t^i) and their real roots.

using Poly = std::vector<Exact>;

bool is_square(const Exact& v, Exact& root) {
  if (sgn(v) < 0) return false;
  mpz_class num = v.get_num(), den = v.get_den();
  if (!mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t())) return false;
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), num.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), den.get_mpz_t());
  root = Exact(rn, rd);
  root.canonicalize();
  return true;
}

void trim(Poly& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}
int degree(const Poly& p) { return static_cast<int>(p.size()) - 1; }

Poly padd(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  trim(r);
  return r;
}
Poly pscale(const Poly& a, const Exact& k) {
  Poly r(a);
  for (auto& c : r) c *= k;
  trim(r);
  return r;
}
Poly psub(const Poly& a, const Poly& b) { return padd(a, pscale(b, Exact(-1))); }
Poly pmul(const Poly& a, const Poly& b) {
  if (a.empty() || b.empty()) return {};
  Poly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  trim(r);
  return r;
}
Poly pdiv(Poly a, const Poly& b) {
  const int db = degree(b);
  if (degree(a) < db) return {};
  Poly q(degree(a) - db + 1);
  while (degree(a) >= db && !a.empty()) {
    const Exact k = a.back() / b.back();
    const int shift = degree(a) - db;
    q[shift] = k;
    for (int i = 0; i <= db; ++i) a[i + shift] -= k * b[i];
    a.pop_back();
    trim(a);
  }
  trim(q);
  return q;
}
// Integer polynomials (primitive, content removed) for the root machinery: signs at rational
// points are evaluated homogeneously in Z (no rational canonicalization, i.e. no gcds).
using ZPoly = std::vector<mpz_class>;

void ztrim(ZPoly& p) {
  while (!p.empty() && sgn(p.back()) == 0) p.pop_back();
}
int zdeg(const ZPoly& p) { return static_cast<int>(p.size()) - 1; }
void zprimitive(ZPoly& p) {
  mpz_class g = 0;
  for (const auto& c : p) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), c.get_mpz_t());
  if (sgn(g) == 0 || g == 1) return;
  for (auto& c : p) mpz_divexact(c.get_mpz_t(), c.get_mpz_t(), g.get_mpz_t());
}
ZPoly to_z(const Poly& p) {
  mpz_class l = 1;
  for (const auto& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
  ZPoly z;
  for (const auto& c : p) {
    mpz_class v = c.get_num() * (l / c.get_den());
    z.push_back(v);
  }
  ztrim(z);
  zprimitive(z);
  return z;
}
// ---------------------------------------------------------------------------------------
// Floating-point interval filter (docs/numeric-model.md, "Convex caging curve filters"). Every
// operation rounds to nearest (-ffp-contract=off, default rounding mode), so its error is at
// most half an ulp of the result, also for subnormal results; widening each bound by one ulp
// outwards (nextafter) therefore keeps a true enclosure. mpz_get_d / mpq_get_d truncate towards
// zero (error below one ulp of the result), so a converted input is enclosed by widening it one
// ulp both ways. Any non-finite bound (overflow, inf * 0) makes the filter refuse: the caller
// then runs the exact computation. Only enclosures that exclude 0 (or are disjoint) decide.
struct DI {
  double lo = 0, hi = 0;
};
// Per thread: filters on (ExactCurveOptions::filters; the membership decisions always use
// them) and the tally of which stage answered (reports and tests: both paths must run).
struct FilterState {
  bool on = true;
  std::size_t decided = 0, fallback = 0;
};
thread_local FilterState g_filter;
inline void tally(bool decided) { ++(decided ? g_filter.decided : g_filter.fallback); }
inline double dn(double x) { return std::nextafter(x, -std::numeric_limits<double>::infinity()); }
inline double upw(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }
inline bool finite(const DI& a) { return std::isfinite(a.lo) && std::isfinite(a.hi); }
inline DI di_of(const mpz_class& z) {
  if (mpz_fits_slong_p(z.get_mpz_t())) {
    const long v = z.get_si();
    if (v >= -(1L << 53) && v <= (1L << 53)) return {static_cast<double>(v), static_cast<double>(v)};
  }
  const double v = mpz_get_d(z.get_mpz_t());
  if (!std::isfinite(v)) return {v, v};
  return {dn(v), upw(v)};
}
inline DI di_of(const Exact& q) {
  const double v = mpq_get_d(q.get_mpq_t());
  if (std::isfinite(v) && mpz_cmp_ui(q.get_den_mpz_t(), 1) == 0 && std::fabs(v) <= 9007199254740992.0 &&
      mpz_fits_slong_p(q.get_num_mpz_t()))
    return {v, v};
  if (!std::isfinite(v)) return {v, v};
  // below the normal range mpq_get_d may return 0 or a subnormal: enclose by +-2^-1018 there
  constexpr double tiny = 0x1p-1018;
  if (std::fabs(v) < 0x1p-1020) return {-tiny, tiny};
  return {dn(v), upw(v)};
}
inline DI di_add(const DI& a, const DI& b) { return {dn(a.lo + b.lo), upw(a.hi + b.hi)}; }
inline DI di_mul(const DI& a, const DI& b) {
  if (a.lo == a.hi && b.lo == b.hi) {
    const double p = a.lo * b.lo;
    if (a.lo == 0 || b.lo == 0) return {0, 0};
    return {dn(p), upw(p)};
  }
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {dn(std::min(std::min(p1, p2), std::min(p3, p4))), upw(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
// The common power of two that brings p's coefficients into the double range: coefficient
// c is taken as c 2^-scale (integer polynomials of the curve often exceed 2^1024).
long di_scale(const ZPoly& p) {
  std::size_t bits = 0;
  for (const auto& c : p) bits = std::max(bits, mpz_sizeinbase(c.get_mpz_t(), 2));
  return bits > 900 ? static_cast<long>(bits) - 900 : 0;
}
// An enclosure of c 2^-scale: mpz_get_d_2exp truncates the mantissa (error below one ulp), the
// power of two is exact in the normal range; below 2^-1000 the value is enclosed by +-2^-1000.
inline DI di_of_scaled(const mpz_class& c, long scale) {
  if (scale == 0) return di_of(c);
  if (sgn(c) == 0) return {0, 0};
  long e = 0;
  const double m = mpz_get_d_2exp(&e, c.get_mpz_t());
  if (e - scale < -1000) return {-0x1p-1000, 0x1p-1000};
  const double v = std::ldexp(m, static_cast<int>(e - scale));
  return {dn(v), upw(v)};
}
// An enclosure of p(t) 2^-scale over t (interval Horner); false when a bound is not finite.
bool di_eval(const ZPoly& p, const DI& t, DI& out, long& scale) {
  scale = 0;
  if (!finite(t)) return false;
  if (p.empty()) {
    out = {0, 0};
    return true;
  }
  scale = di_scale(p);
  DI v = di_of_scaled(p.back(), scale);
  if (!finite(v)) return false;
  for (std::size_t i = p.size() - 1; i-- > 0;) {
    const DI c = di_of_scaled(p[i], scale);
    v = di_add(di_mul(v, t), c);
    if (!finite(v)) return false;
  }
  out = v;
  return true;
}
// The same for signs only (the positive factor 2^-scale does not change them).
bool di_eval(const ZPoly& p, const DI& t, DI& out) {
  long scale = 0;
  return di_eval(p, t, out, scale);
}
// The filtered sign of p at t: +1/-1 when the enclosure excludes 0, 0 when undecided.
int di_sign(const ZPoly& p, const Exact& t) {
  if (!g_filter.on) return 0;
  DI v;
  const int s = !di_eval(p, di_of(t), v) ? 0 : (v.lo > 0 ? 1 : (v.hi < 0 ? -1 : 0));
  tally(s != 0);
  return s;
}

// sign of p(a/b), b > 0: sum p_i a^i b^(n-i)
int zsign(const ZPoly& p, const Exact& t) {
  if (p.empty()) return 0;
  if (const int f = di_sign(p, t); f != 0) return f;
  const mpz_class& a = t.get_num();
  const mpz_class& b = t.get_den();
  mpz_class v = p.back(), bp = 1;
  for (std::size_t i = p.size() - 1; i-- > 0;) {
    bp *= b;
    v = v * a + p[i] * bp;
  }
  return sgn(v);
}
ZPoly zderiv(const ZPoly& a) {
  ZPoly r;
  for (std::size_t i = 1; i < a.size(); ++i) r.push_back(a[i] * static_cast<long>(i));
  ztrim(r);
  return r;
}
// pseudo-remainder with a positive multiplier (signs of Sturm sequences are preserved)
ZPoly zprem(ZPoly a, const ZPoly& b) {
  const int db = zdeg(b);
  const mpz_class lb = b.back();
  const mpz_class alb = abs(lb);
  const int slb = sgn(lb);
  while (!a.empty() && zdeg(a) >= db) {
    const mpz_class la = a.back();
    const int shift = zdeg(a) - db;
    for (auto& c : a) c *= alb;
    for (int i = 0; i <= db; ++i) {
      if (slb > 0) a[i + shift] -= la * b[i];
      else a[i + shift] += la * b[i];
    }
    ztrim(a);
  }
  // the content is removed once at the end (a positive factor: signs are kept)
  zprimitive(a);
  return a;
}
ZPoly zgcd(ZPoly a, ZPoly b) {
  ztrim(a), ztrim(b);
  while (!b.empty()) {
    ZPoly r = zprem(a, b);
    a = std::move(b);
    b = std::move(r);
  }
  zprimitive(a);
  return a;
}
Poly to_q(const ZPoly& z) {
  Poly p;
  for (const auto& c : z) p.push_back(Exact(c));
  return p;
}

struct Sturm {
  std::vector<ZPoly> seq;
  explicit Sturm(const ZPoly& p) {
    seq.push_back(p);
    ZPoly d = zderiv(p);
    if (d.empty()) return;
    zprimitive(d);
    seq.push_back(d);
    for (;;) {
      ZPoly r = zprem(seq[seq.size() - 2], seq.back());
      if (r.empty()) break;
      for (auto& c : r) c = -c;
      seq.push_back(std::move(r));
    }
  }
  int changes(const Exact& t) const {
    int c = 0, last = 0;
    for (const auto& s : seq) {
      const int v = zsign(s, t);
      if (v == 0) continue;
      if (last != 0 && v != last) ++c;
      last = v;
    }
    return c;
  }
  // distinct roots in the open interval (lo, hi), lo < hi
  int count_open(const Exact& lo, const Exact& hi) const {
    int n = changes(lo) - changes(hi);  // roots in (lo, hi]
    if (zsign(seq[0], hi) == 0) --n;
    return n;
  }
};

Exact cauchy_bound(const ZPoly& p) {
  mpz_class m = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) m = std::max(m, mpz_class(abs(p[i])));
  return Exact(m, abs(p.back())) + 1;
}

// A real root of a squarefree polynomial: exact rational (lo == hi, exact) or the unique root
// in the open interval (lo, hi) whose ends are not roots.
struct Root {
  std::shared_ptr<const ZPoly> p;
  std::shared_ptr<const Sturm> st;
  Exact lo, hi;
  bool exact = false;
  int slo = 0;  // sign of p at lo (open roots)
  void refine() {
    if (exact) return;
    Exact m = (lo + hi) / 2;
    const int s = zsign(*p, m);
    if (s == 0) {
      lo = hi = m;
      exact = true;
    } else if (s == slo) {
      lo = m;
    } else {
      hi = m;
    }
  }
  const Exact& low() const { return lo; }
  const Exact& up() const { return hi; }
};

// The squarefree part with its Sturm sequence (the last Sturm element is gcd(p, p')).
std::pair<std::shared_ptr<const ZPoly>, std::shared_ptr<const Sturm>> prepare(const ZPoly& z) {
  auto st = std::make_shared<const Sturm>(z);
  if (zdeg(st->seq.back()) >= 1) {
    ZPoly q = to_z(pdiv(to_q(z), to_q(st->seq.back())));
    return {std::make_shared<const ZPoly>(q), std::make_shared<const Sturm>(q)};
  }
  return {std::make_shared<const ZPoly>(z), st};
}

bool isolate_filtered_run(const ZPoly& z, const Exact& lo, const Exact& hi, std::vector<Root>& out);
// Filtered isolation (docs/numeric-model.md, "Convex caging curve filters"): adaptive
// subdivision of (lo, hi) at doubles; a piece is settled when the interval enclosure of z over
// it excludes 0 (no root), or when the enclosure of z' excludes 0 (z monotone there) and the
// certified signs of z at the piece's ends decide: equal, no root; opposite, exactly one
// (simple) root, whose isolating interval is the piece. Every piece is settled or the filter
// refuses (a root at an end, a multiple or very close roots, overflow, the budget) and the
// exact Sturm isolation runs instead. The roots' polynomial is z itself (not its squarefree
// part): each returned root is simple in its interval, which is all that refinement needs.
bool isolate_filtered(const ZPoly& z, const Exact& lo, const Exact& hi, std::vector<Root>& out) {
  if (!g_filter.on) return false;
  const bool ok = isolate_filtered_run(z, lo, hi, out);
  tally(ok);
  return ok;
}
bool isolate_filtered_run(const ZPoly& z, const Exact& lo, const Exact& hi, std::vector<Root>& out) {
  const DI L = di_of(lo), H = di_of(hi);
  if (!finite(L) || !finite(H) || !(L.hi < H.lo)) return false;
  const ZPoly dz = zderiv(z);
  auto P = std::make_shared<const ZPoly>(z);
  struct Piece {
    double a, b;
    bool a_lo, b_hi;  // the end is the exact lo / hi (enclosed by L / H)
  };
  auto sign_at = [&](const DI& x) {
    DI v;
    if (!di_eval(z, x, v)) return 0;
    return v.lo > 0 ? 1 : (v.hi < 0 ? -1 : 0);
  };
  std::vector<Piece> stack{{L.lo, H.hi, true, true}};
  std::vector<Root> res;
  for (int budget = 0; !stack.empty(); ++budget) {
    if (budget > 400) return false;
    const Piece pc = stack.back();
    stack.pop_back();
    const DI A = pc.a_lo ? L : DI{pc.a, pc.a}, B = pc.b_hi ? H : DI{pc.b, pc.b};
    const DI X{A.lo, B.hi};
    DI v;
    // an enclosure that overflows (a wide piece far out) is split like an undecided one
    const bool fin = di_eval(z, X, v);
    if (fin && (v.lo > 0 || v.hi < 0)) continue;
    DI dv;
    if (fin && di_eval(dz, X, dv) && (dv.lo > 0 || dv.hi < 0)) {
      const int sa = sign_at(A), sb = sign_at(B);
      if (sa == 0 || sb == 0) return false;
      if (sa == sb) continue;
      Root r;
      r.p = P;
      r.lo = pc.a_lo ? lo : Exact(pc.a);
      r.hi = pc.b_hi ? hi : Exact(pc.b);
      r.slo = sa;
      res.push_back(std::move(r));
      continue;
    }
    // split strictly inside (A.hi, B.lo): at 0, geometrically for wide one-signed ranges, else
    // at the midpoint
    const double l = A.hi, h = B.lo;
    double m;
    if (l < 0 && h > 0) m = 0;
    else if (l > 0 && h > 8 * l) m = std::sqrt(l) * std::sqrt(h);
    else if (h < 0 && l < 8 * h) m = -std::sqrt(-l) * std::sqrt(-h);
    else m = l + (h - l) / 2;
    if (!(l < m && m < h) || !std::isfinite(m)) return false;
    stack.push_back({m, pc.b, false, pc.b_hi});
    stack.push_back({pc.a, m, pc.a_lo, false});
  }
  std::sort(res.begin(), res.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  out = std::move(res);
  return true;
}

// Roots of p in the open interval (lo, hi), increasing.
std::vector<Root> isolate_z(const ZPoly& z, const Exact& lo, const Exact& hi) {
  std::vector<Root> out;
  if (zdeg(z) <= 0) return out;
  if (isolate_filtered(z, lo, hi, out)) return out;
  out.clear();
  auto [p, st] = prepare(z);
  struct Job {
    Exact a, b;
    int n;
  };
  std::vector<Job> stack{{lo, hi, st->count_open(lo, hi)}};
  while (!stack.empty()) {
    Job j = stack.back();
    stack.pop_back();
    if (j.n == 0) continue;
    if (j.n == 1 && zsign(*p, j.a) != 0 && zsign(*p, j.b) != 0) {
      Root r;
      r.p = p, r.st = st, r.lo = j.a, r.hi = j.b, r.slo = zsign(*p, j.a);
      out.push_back(std::move(r));
      continue;
    }
    const Exact m = (j.a + j.b) / 2;
    const bool at_m = zsign(*p, m) == 0;
    if (at_m) {
      Root r;
      r.p = p, r.st = st, r.lo = m, r.hi = m, r.exact = true;
      out.push_back(std::move(r));
    }
    const int nl = st->count_open(j.a, m);
    stack.push_back({m, j.b, j.n - nl - (at_m ? 1 : 0)});
    stack.push_back({j.a, m, nl});
  }
  std::sort(out.begin(), out.end(), [](const Root& x, const Root& y) { return x.lo < y.lo; });
  return out;
}
Root exact_root(const Exact& v) {
  Root r;
  r.p = std::make_shared<const ZPoly>(to_z(Poly{Exact(-v), Exact(1)}));
  r.lo = r.hi = v;
  r.exact = true;
  return r;
}

// Exact comparison of two roots (refines both).
int compare_roots(Root& a, Root& b) {
  bool checked_equal = false;
  int wide = 0;
  const bool same_poly = g_filter.on && a.p && b.p && (a.p == b.p || *a.p == *b.p);
  for (;;) {
    if (a.exact && b.exact) return cmp(a.lo, b.lo);
    if (a.up() < b.low() || (a.up() == b.low() && !(a.exact && b.exact))) return -1;
    if (b.up() < a.low() || (b.up() == a.low() && !(a.exact && b.exact))) return 1;
    // Roots of one polynomial: each isolating interval holds exactly one root of it, so when
    // one interval lies inside the other the roots are equal (no gcd needed).
    if (same_poly && !a.exact && !b.exact &&
        ((b.lo <= a.lo && a.hi <= b.hi) || (a.lo <= b.lo && b.hi <= a.hi)))
      return 0;
    // the gcd test for equal roots is costly: refine (filtered signs) first while both
    // intervals are wide; an exact rational root is tested at once
    if (!checked_equal && g_filter.on && !a.exact && !b.exact && ++wide < 32) {
      a.refine();
      b.refine();
      continue;
    }
    if (!checked_equal) {
      checked_equal = true;
      if (a.exact) {
        if (zsign(*b.p, a.lo) == 0) return 0;  // a.lo is inside b's open interval here
      } else if (b.exact) {
        if (zsign(*a.p, b.lo) == 0) return 0;
      } else {
        const ZPoly g = zgcd(*a.p, *b.p);
        if (zdeg(g) >= 1) {
          const Exact l = std::max(a.lo, b.lo), h = std::min(a.hi, b.hi);
          if (l < h && Sturm(g).count_open(l, h) > 0) return 0;
        }
      }
    }
    a.refine();
    b.refine();
  }
}

// The root of a quadratic event (OrientationRoot, finite) as a Root.
Root to_root(const OrientationRoot& r) {
  if (sgn(r.q) == 0 || sgn(r.D) == 0) return exact_root(r.p);
  Exact rt;
  if (is_square(r.D, rt)) return exact_root(Exact(r.p + r.q * rt));
  // An isolating interval from the double value, verified exactly: it contains r and not the
  // conjugate root p - q sqrt(D).
  OrientationRoot conj = r;
  conj.q = -r.q;
  const double v = r.t_double();
  double w = std::max(1e-12, 1e-12 * std::fabs(v));
  Root out;
  out.p = std::make_shared<const ZPoly>(to_z(Poly{r.c, r.b, r.a}));
  for (int k = 0; k < 200; ++k, w *= 4) {
    const Exact lo(v - w), hi(v + w);
    if (!(compare(r, lo) > 0 && compare(r, hi) < 0)) continue;
    if (compare(conj, lo) >= 0 && compare(conj, hi) <= 0) {
      // too wide: fall back to bisection of a verified bracket
      Exact a = lo, b = hi;
      while (compare(conj, a) >= 0 && compare(conj, b) <= 0) {
        const Exact m = (a + b) / 2;
        if (compare(r, m) > 0) a = m;
        else b = m;
      }
      out.lo = a, out.hi = b;
    } else {
      out.lo = lo, out.hi = hi;
    }
    out.slo = zsign(*out.p, out.lo);
    return out;
  }
  throw std::logic_error("caging_curve: event root not bracketed");
}



// ---------------------------------------------------------------------------------------
// Q(sqrt D) (D may be 0: then plain rationals), for walls at quadratic orientations.

int sign_sqrt1(const Exact& x, const Exact& y, const Exact& A) {
  const int sx = sgn(x);
  const int sy = (sgn(A) == 0) ? 0 : sgn(y);
  if (sy == 0) return sx;
  if (sx == 0 || sx == sy) return sy;
  const int c = cmp(x * x, y * y * A);
  return c > 0 ? sx : (c < 0 ? sy : 0);
}

struct QD {
  Exact X = 0, Y = 0;
  Exact D = 0;
  QD() = default;
  QD(Exact x, Exact y, Exact d) : X(std::move(x)), Y(std::move(y)), D(std::move(d)) {}
  friend QD operator+(const QD& a, const QD& b) { return {a.X + b.X, a.Y + b.Y, a.D}; }
  friend QD operator-(const QD& a, const QD& b) { return {a.X - b.X, a.Y - b.Y, a.D}; }
  friend QD operator*(const QD& a, const QD& b) {
    return {a.X * b.X + a.Y * b.Y * a.D, a.X * b.Y + a.Y * b.X, a.D};
  }
  friend QD operator/(const QD& a, const QD& b) {
    // b != 0; X^2 - Y^2 D != 0 because sqrt(D) is irrational whenever Y != 0 is used.
    const Exact n = b.X * b.X - b.Y * b.Y * a.D;
    const QD num = a * QD(b.X, Exact(-b.Y), a.D);
    return {num.X / n, num.Y / n, a.D};
  }
  friend QD operator+(const QD& a, const Exact& k) { return {a.X + k, a.Y, a.D}; }
  friend QD operator-(const QD& a, const Exact& k) { return {a.X - k, a.Y, a.D}; }
  friend QD operator*(const QD& a, const Exact& k) { return {a.X * k, a.Y * k, a.D}; }
  friend QD operator/(const QD& a, const Exact& k) { return {a.X / k, a.Y / k, a.D}; }
  int sign() const { return sign_sqrt1(X, Y, D); }
};

// The interval filter as a number type (for world_vertices<FI> in the wall test): every
// result encloses the exact value for every choice of the operands in their enclosures; a
// division by an enclosure that contains 0 yields a non-finite result (the filter refuses).
struct FI {
  DI v;
  FI() = default;
  explicit FI(DI x) : v(x) {}
  bool ok() const { return finite(v); }
  friend FI operator+(const FI& a, const FI& b) { return FI(di_add(a.v, b.v)); }
  friend FI operator-(const FI& a, const FI& b) { return FI(di_add(a.v, DI{-b.v.hi, -b.v.lo})); }
  friend FI operator*(const FI& a, const FI& b) { return FI(di_mul(a.v, b.v)); }
  friend FI operator/(const FI& a, const FI& b) {
    if (!(b.v.lo > 0 || b.v.hi < 0) || !a.ok() || !b.ok()) {
      const double inf = std::numeric_limits<double>::infinity();
      return FI(DI{-inf, inf});
    }
    const double q1 = a.v.lo / b.v.lo, q2 = a.v.lo / b.v.hi, q3 = a.v.hi / b.v.lo, q4 = a.v.hi / b.v.hi;
    return FI(DI{dn(std::min(std::min(q1, q2), std::min(q3, q4))), upw(std::max(std::max(q1, q2), std::max(q3, q4)))});
  }
  friend FI operator+(const FI& a, const Exact& k) { return a + FI(di_of(k)); }
  friend FI operator-(const FI& a, const Exact& k) { return a - FI(di_of(k)); }
  friend FI operator*(const FI& a, const Exact& k) { return a * FI(di_of(k)); }
  friend FI operator/(const FI& a, const Exact& k) { return a / FI(di_of(k)); }
};

// ---------------------------------------------------------------------------------------
// The canonical placement of one interval: P rotated by (cos, sin), translated so that b1 lies
// on the line of e1 and b2 = (d, 0) on the line of e2 (section 6.1: inside an interval of the
// canonical space this is P[alpha]).

struct EdgeData {
  Exact ax, ay, ux, uy;  // source vertex and direction (frame of P)
};

template <class F>
struct WorldPts {
  std::vector<F> x, y;
};

template <class F>
WorldPts<F> world_vertices(const std::vector<EdgeData>& E, std::size_t e1, std::size_t e2,
                           const Exact& d, const F& c, const F& s,
                           const std::vector<std::size_t>* only = nullptr) {
  const EdgeData& A = E[e1];
  const EdgeData& B = E[e2];
  const F r1x = c * A.ux - s * A.uy, r1y = s * A.ux + c * A.uy;
  const F r2x = c * B.ux - s * B.uy, r2y = s * B.ux + c * B.uy;
  const Exact k1 = -(A.ux * A.ay - A.uy * A.ax);      // cross(R u1, T) = k1
  const Exact kap2 = B.ux * B.ay - B.uy * B.ax;       // cross(R u2, T) = -d (R u2)_y - kap2
  const Exact delta = A.ux * B.uy - A.uy * B.ux;      // cross(R u1, R u2), rotation invariant
  const F k2 = r2y * Exact(-d) - kap2;
  const F tx = (r2x * k1 - r1x * k2) / delta;
  const F ty = (r2y * k1 - r1y * k2) / delta;
  WorldPts<F> w;
  if (only) {  // only these vertices (the others stay default-constructed)
    w.x.resize(E.size());
    w.y.resize(E.size());
    for (std::size_t v : *only) {
      w.x[v] = c * E[v].ax - s * E[v].ay + tx;
      w.y[v] = s * E[v].ax + c * E[v].ay + ty;
    }
    return w;
  }
  for (const auto& e : E) {
    w.x.push_back(c * e.ax - s * e.ay + tx);
    w.y.push_back(s * e.ax + c * e.ay + ty);
  }
  return w;
}

// The same placement as polynomials in t: world = Vnum(t) / (1 + t^2)^2.
struct PolyWorld {
  std::vector<Poly> x, y;    // Vnum: world vertex = Vnum / (1 + t^2)^2
  std::vector<Poly> ux, uy;  // N(u): rotated edge direction = N(u) / (1 + t^2)
};
PolyWorld poly_world(const std::vector<EdgeData>& E, std::size_t e1, std::size_t e2, const Exact& d) {
  const Poly cN{Exact(1), Exact(0), Exact(-1)}, sN{Exact(0), Exact(2)}, w{Exact(1), Exact(0), Exact(1)};
  auto rot = [&](const Exact& ux, const Exact& uy, Poly& rx, Poly& ry) {
    rx = psub(pscale(cN, ux), pscale(sN, uy));
    ry = padd(pscale(sN, ux), pscale(cN, uy));
  };
  const EdgeData& A = E[e1];
  const EdgeData& B = E[e2];
  Poly n1x, n1y, n2x, n2y;
  rot(A.ux, A.uy, n1x, n1y);
  rot(B.ux, B.uy, n2x, n2y);
  const Exact k1 = -(A.ux * A.ay - A.uy * A.ax);
  const Exact kap2 = B.ux * B.ay - B.uy * B.ax;
  const Exact delta = A.ux * B.uy - A.uy * B.ux;
  // T w^2 = (k1 N2 w + N1 (d N2y + kap2 w)) / delta, componentwise
  const Poly m = padd(pscale(n2y, d), pscale(w, kap2));
  const Poly tx = pscale(padd(pscale(pmul(n2x, w), k1), pmul(n1x, m)), Exact(1 / delta));
  const Poly ty = pscale(padd(pscale(pmul(n2y, w), k1), pmul(n1y, m)), Exact(1 / delta));
  PolyWorld out;
  for (const auto& e : E) {
    Poly vx, vy;
    rot(e.ax, e.ay, vx, vy);
    out.x.push_back(padd(pmul(vx, w), tx));
    out.y.push_back(padd(pmul(vy, w), ty));
    Poly dx, dy;
    rot(e.ux, e.uy, dx, dy);
    out.ux.push_back(dx);
    out.uy.push_back(dy);
  }
  return out;
}


double alpha_of_t(double t) { return std::isfinite(t) ? 2.0 * std::atan(t) : M_PI; }

}  // namespace

// ---------------------------------------------------------------------------------------

namespace {

// ---------------------------------------------------------------------------------------
// Exact curve of K(α): interval enclosures, Z[s] polynomial arithmetic and resultants.

struct IV {
  Exact lo, hi;
};
IV imul(const IV& a, const IV& b) {
  const Exact p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {std::min({p1, p2, p3, p4}), std::max({p1, p2, p3, p4})};
}
// An exact enclosure of p over [a, b] (Horner in interval arithmetic), computed in integers:
// with a = A/D, b = B/D, D^n p(s/D) is an integer polynomial in s over [A, B] (no rational
// canonicalization, i.e. no gcds, until the final division by D^n).
IV ieval(const ZPoly& p, const Exact& a, const Exact& b) {
  if (p.empty()) return {Exact(0), Exact(0)};
  mpz_class D;
  mpz_lcm(D.get_mpz_t(), a.get_den_mpz_t(), b.get_den_mpz_t());
  const mpz_class A = a.get_num() * (D / a.get_den()), B = b.get_num() * (D / b.get_den());
  mpz_class lo = p.back(), hi = p.back(), Dk = 1;
  const bool point = A == B;
  for (std::size_t i = p.size() - 1; i-- > 0;) {
    Dk *= D;
    if (point) {
      lo = lo * A + p[i] * Dk;
      hi = lo;
      continue;
    }
    const mpz_class p1 = lo * A, p2 = lo * B, p3 = hi * A, p4 = hi * B;
    lo = std::min({p1, p2, p3, p4});
    hi = std::max({p1, p2, p3, p4});
    const mpz_class c = p[i] * Dk;
    lo += c;
    hi += c;
  }
  Exact l(lo, Dk), h(hi, Dk);
  l.canonicalize();
  h.canonicalize();
  return {l, h};
}

ZPoly zadd(const ZPoly& a, const ZPoly& b) {
  ZPoly r(std::max(a.size(), b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += b[i];
  ztrim(r);
  return r;
}
ZPoly zneg(ZPoly a) {
  for (auto& c : a) c = -c;
  return a;
}
ZPoly zsub(const ZPoly& a, const ZPoly& b) { return zadd(a, zneg(b)); }
ZPoly zmul(const ZPoly& a, const ZPoly& b) {
  if (a.empty() || b.empty()) return {};
  ZPoly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  ztrim(r);
  return r;
}
ZPoly zscale(ZPoly a, const mpz_class& k) {
  for (auto& c : a) c *= k;
  ztrim(a);
  return a;
}
// a / b, exact over Z (Bareiss guarantees divisibility).
ZPoly zdivexact(ZPoly a, const ZPoly& b) {
  const int db = zdeg(b);
  if (a.empty()) return {};
  ZPoly q(static_cast<std::size_t>(std::max(0, zdeg(a) - db + 1)));
  while (!a.empty() && zdeg(a) >= db) {
    const int shift = zdeg(a) - db;
    mpz_class k;
    mpz_divexact(k.get_mpz_t(), a.back().get_mpz_t(), b.back().get_mpz_t());
    q[shift] = k;
    for (int i = 0; i <= db; ++i) a[i + shift] -= k * b[i];
    ztrim(a);
  }
  if (!a.empty()) throw std::logic_error("caging curve: inexact polynomial division");
  ztrim(q);
  return q;
}
std::vector<std::string> zstrings(const ZPoly& p) {
  std::vector<std::string> s;
  for (const auto& c : p) s.push_back(c.get_str());
  return s;
}

// A polynomial in τ whose coefficients are polynomials in s: F = Σ F[i](s) τ^i.
using BPoly = std::vector<ZPoly>;
void btrim(BPoly& p) {
  while (!p.empty() && p.back().empty()) p.pop_back();
}

BPoly bmul(const BPoly& a, const BPoly& b) {
  if (a.empty() || b.empty()) return {};
  BPoly r(a.size() + b.size() - 1);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] = zadd(r[i + j], zmul(a[i], b[j]));
  btrim(r);
  return r;
}
BPoly bscale(BPoly a, const mpz_class& k) {
  for (auto& c : a) c = zscale(c, k);
  btrim(a);
  return a;
}
BPoly bsub(const BPoly& a, const BPoly& b) {
  BPoly r(std::max(a.size(), b.size()));
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] = zsub(r[i], b[i]);
  btrim(r);
  return r;
}

// Res_τ(F, G) ∈ Z[s]: the Sylvester determinant by fraction-free (Bareiss) elimination.
ZPoly resultant(BPoly F, BPoly G) {
  btrim(F), btrim(G);
  const int m = static_cast<int>(F.size()) - 1, k = static_cast<int>(G.size()) - 1;
  if (m < 0 || k < 0) return {};
  if (m == 0 && k == 0) return ZPoly{mpz_class(1)};
  const int N = m + k;
  std::vector<std::vector<ZPoly>> M(N, std::vector<ZPoly>(N));
  // rows 0..k-1: F shifted; rows k..N-1: G shifted (coefficients from the top degree)
  for (int r = 0; r < k; ++r)
    for (int i = 0; i <= m; ++i) M[r][r + i] = F[m - i];
  for (int r = 0; r < m; ++r)
    for (int i = 0; i <= k; ++i) M[k + r][r + i] = G[k - i];
  ZPoly prev{mpz_class(1)};
  int sign = 1;
  for (int c = 0; c < N - 1; ++c) {
    if (M[c][c].empty()) {
      int p = -1;
      for (int r = c + 1; r < N; ++r)
        if (!M[r][c].empty()) {
          p = r;
          break;
        }
      if (p < 0) return {};
      std::swap(M[c], M[p]);
      sign = -sign;
    }
    for (int r = c + 1; r < N; ++r) {
      for (int j = c + 1; j < N; ++j)
        M[r][j] = zdivexact(zsub(zmul(M[c][c], M[r][j]), zmul(M[r][c], M[c][j])), prev);
      M[r][c].clear();
    }
    prev = M[c][c];
  }
  ZPoly det = M[N - 1][N - 1];
  if (sign < 0) det = zneg(det);
  return det;
}

// A real root of a squarefree integer polynomial, all roots in (lo, hi).
std::vector<Root> all_roots(const ZPoly& p) {
  if (zdeg(p) < 1) return {};
  const Exact B = cauchy_bound(p) + 1;
  return isolate_z(p, -B, B);
}

}  // namespace

struct CagingSolver::Impl {
  CanonicalSpace space;
  CagingCurveOptions options;
  Exact d;
  std::size_t n = 0;
  std::vector<EdgeData> E;
  std::vector<EquilibriumCurve> curves;
  std::vector<std::string> skipped;
  std::vector<std::size_t> circle_first;  // exact caging curve: canonical circle per curve

  enum class Junction { event, infinity };
  struct Seg {
    std::size_t interval = 0;
    std::optional<Root> lo, hi;  // nullopt: -inf / +inf
    Junction next = Junction::event;
  };
  std::vector<Seg> segs;

  // Per interval (e1, e2 fixed): the canonical placement as integer polynomials in t, scaled
  // by positive constants (only signs are used).
  struct IntervalPolys {
    std::vector<ZPoly> VX;       // s * Vnum_x(v) (world x = Vnum_x / (1 + t^2)^2)
    ZPoly W2;                    // s * (1 + t^2)^2
    std::vector<ZPoly> A, B, C;  // edge j: g_j = c_y A_j - c_x B_j - C_j (common scale per j)
    std::vector<ZPoly> NX;       // edge j: x-component of the rotated direction (times w)
  };
  // Built on first use (a decision visits few intervals); guarded for concurrent decisions.
  mutable std::vector<std::unique_ptr<IntervalPolys>> ipolys;
  mutable std::mutex ipolys_mutex;

  // The polynomials of one θ-line (fixed c) in one interval, each built on first use: a
  // walk needs only the edge below c and its two end vertices.
  struct LinePolys {
    const IntervalPolys* ip = nullptr;
    mpz_class X, Dx, Y, Dy;
    mutable std::vector<std::optional<ZPoly>> fc, gc;
    static ZPoly comb(const mpz_class& a, const ZPoly& p, const mpz_class& b, const ZPoly& q) {
      ZPoly r(std::max(p.size(), q.size()));
      for (std::size_t i = 0; i < p.size(); ++i) r[i] += a * p[i];
      for (std::size_t i = 0; i < q.size(); ++i) r[i] += b * q[i];
      ztrim(r);
      return r;
    }
    // vertex v: sign(world x - c.x)
    const ZPoly& f(std::size_t v) const {
      if (!fc[v]) {
        ZPoly z = comb(Dx, ip->VX[v], mpz_class(-X), ip->W2);
        zprimitive(z);
        fc[v] = std::move(z);
      }
      return *fc[v];
    }
    // edge j: sign(c left of edge j) (> 0 for all j: c inside)
    const ZPoly& g(std::size_t j) const {
      if (!gc[j]) {
        ZPoly z = comb(mpz_class(Y * Dx), ip->A[j], mpz_class(-X * Dy), ip->B[j]);
        z = comb(mpz_class(1), z, mpz_class(-(Dx * Dy)), ip->C[j]);
        zprimitive(z);
        gc[j] = std::move(z);
      }
      return *gc[j];
    }
  };

  static std::vector<ZPoly> common_z(const std::vector<Poly>& ps) {
    mpz_class l = 1;
    for (const auto& p : ps)
      for (const auto& c : p) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), c.get_den_mpz_t());
    std::vector<ZPoly> out;
    for (const auto& p : ps) {
      ZPoly z;
      for (const auto& c : p) z.push_back(mpz_class(c.get_num() * (l / c.get_den())));
      ztrim(z);
      out.push_back(std::move(z));
    }
    return out;
  }

  const IntervalPolys& interval_polys(std::size_t interval) const {
    std::lock_guard<std::mutex> lock(ipolys_mutex);
    if (ipolys.empty()) ipolys.resize(space.intervals().size());
    if (!ipolys[interval]) {
      const CanonicalInterval& iv = space.intervals()[interval];
      auto ip = std::make_unique<IntervalPolys>();
      if (iv.defined) {
        const Poly w2{Exact(1), Exact(0), Exact(2), Exact(0), Exact(1)};
        const PolyWorld pw = poly_world(E, iv.e1, iv.e2, d);
        std::vector<Poly> vx = pw.x;
        vx.push_back(w2);
        auto z = common_z(vx);
        ip->W2 = z.back();
        z.pop_back();
        ip->VX = std::move(z);
        for (std::size_t j = 0; j < n; ++j) {
          auto abc = common_z({pmul(pw.ux[j], w2), pmul(pw.uy[j], w2),
                               psub(pmul(pw.ux[j], pw.y[j]), pmul(pw.uy[j], pw.x[j]))});
          ip->A.push_back(abc[0]);
          ip->B.push_back(abc[1]);
          ip->C.push_back(abc[2]);
          ip->NX.push_back(to_z(pw.ux[j]));
        }
      }
      ipolys[interval] = std::move(ip);
    }
    return *ipolys[interval];
  }

  LinePolys line_polys(std::size_t interval, const ExactPoint2& c) const {
    LinePolys lp;
    lp.ip = &interval_polys(interval);
    lp.X = c.x.get_num(), lp.Dx = c.x.get_den(), lp.Y = c.y.get_num(), lp.Dy = c.y.get_den();
    lp.fc.resize(n);
    lp.gc.resize(n);
    return lp;
  }

  Impl(const Polygon& P, double dd, const CagingCurveOptions& opt) : space(P, dd), options(opt) {
    d = space.distance();
    n = P.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 a = P.edge_source(i), b = P.edge_target(i);
      E.push_back({Exact(a.x), Exact(a.y), Exact(b.x) - Exact(a.x), Exact(b.y) - Exact(a.y)});
    }
    curves = two_finger_equilibrium_curves(space, options.equilibria, &skipped);
    // the first curve with the same circle (centre b_i, radius^2): one piece key per circle
    for (std::size_t ci = 0; ci < curves.size(); ++ci) {
      std::size_t first = ci;
      for (std::size_t k = 0; k < ci; ++k)
        if (curves[k].base_finger == curves[ci].base_finger && curves[k].radius_squared == curves[ci].radius_squared) {
          first = k;
          break;
        }
      circle_first.push_back(first);
    }
    build_segments();
  }

  void build_segments() {
    const auto& ev = space.events();
    const auto& ivs = space.intervals();
    const std::size_t m = ivs.size();
    if (m == 0) throw InputError(InputErrorCode::unsupported, "canonical space without events");
    auto root_of = [&](std::size_t e) -> std::optional<Root> {
      if (ev[e].angle.infinite) return std::nullopt;
      return to_root(ev[e].angle);
    };
    for (std::size_t i = 0; i < m; ++i) {
      const OrientationRoot& A = ev[ivs[i].from_event].angle;
      const OrientationRoot& B = ev[ivs[i].to_event].angle;
      const bool wraps = (m == 1) ? !A.infinite : (!A.infinite && !B.infinite && compare(A, B) >= 0);
      if (A.infinite) {
        segs.push_back({i, std::nullopt, root_of(ivs[i].to_event), Junction::event});
      } else if (B.infinite && m > 1) {
        segs.push_back({i, root_of(ivs[i].from_event), std::nullopt, Junction::event});
      } else if (wraps) {
        segs.push_back({i, root_of(ivs[i].from_event), std::nullopt, Junction::infinity});
        segs.push_back({i, std::nullopt, root_of(ivs[i].to_event), Junction::event});
      } else {
        segs.push_back({i, root_of(ivs[i].from_event), root_of(ivs[i].to_event), Junction::event});
      }
    }
  }

  // ---- status of c at one orientation of an interval (rational cos, sin) ----
  enum class Kind { inside, enclosing, outside };
  struct Status {
    Kind kind = Kind::outside;
    long span = -1;  // upper edge vertically below c (when c is vertically above P)
    bool on_boundary = false;
    std::string why;
  };

  // Status of c at a rational orientation (cos, sin) of an interval, from the exact world
  // vertices (used once per decision, at alpha itself; the walk uses the line polynomials).
  Status status_exact(std::size_t interval, const Exact& cs, const Exact& sn, const ExactPoint2& c) const {
    const CanonicalInterval& iv = space.intervals()[interval];
    const WorldPts<Exact> w = world_vertices<Exact>(E, iv.e1, iv.e2, d, cs, sn);
    Status st;
    std::vector<int> o(n), f(n);
    bool all_pos = true;
    for (std::size_t v = 0; v < n; ++v) f[v] = sgn(w.x[v] - c.x);
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + 1) % n;
      o[j] = sgn((w.x[k] - w.x[j]) * (c.y - w.y[j]) - (w.y[k] - w.y[j]) * (c.x - w.x[j]));
      if (o[j] <= 0) all_pos = false;
      if (o[j] == 0 && f[j] * f[k] <= 0) st.on_boundary = true;
    }
    if (all_pos) {
      st.kind = Kind::inside;
      return st;
    }
    bool above_some = false;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + 1) % n;
      if (!(w.x[k] < w.x[j])) continue;  // upper chain: edges running leftwards (CCW)
      if (f[k] > 0 || f[j] < 0) continue;
      if (o[j] > 0) continue;
      above_some = true;
      if (st.span < 0) st.span = static_cast<long>(j);
      if (triangular_in(interval, j)) {
        st.kind = Kind::enclosing;
        st.span = static_cast<long>(j);
        return st;
      }
    }
    st.kind = Kind::outside;
    st.why = above_some ? "triangular border: edge " + std::to_string(st.span) +
                              " below c is not triangular with (e1, e2) = (" +
                              std::to_string(iv.e1) + ", " + std::to_string(iv.e2) + ")"
                        : "c not vertically above P[theta]";
    return st;
  }

  // Floating-point filter for comparing quadratic roots: t = p + q sqrt(D) evaluated in
  // double has absolute error below 16 eps (|p| + |q| sqrt(D)) (each of the conversions, the
  // square root, the product and the sum adds at most about one eps relative to its operand);
  // the exact comparison runs only when the error intervals overlap.
  // The shared root filter (orientation.hpp): it refuses underflowing p, q, D, where a fixed
  // absolute slack is no bound (review of the fixed-distance structure, scale 2^-300).
  static bool approx(const OrientationRoot& r, double& v, double& e) { return approx_root(r, v, e); }
  static int fcompare(const OrientationRoot& x, const OrientationRoot& y) {
    double vx, ex, vy, ey;
    if (approx(x, vx, ex) && approx(y, vy, ey)) {
      if (vx + ex < vy - ey) return -1;
      if (vx - ex > vy + ey) return 1;
    }
    return compare(x, y);
  }
  static bool piece_contains(const EquilibriumCurve::Piece& p, const OrientationRoot& r) {
    const int cf = fcompare(r, p.from), ct = fcompare(r, p.to);
    if (fcompare(p.from, p.to) < 0) return cf > 0 && ct < 0;
    return cf > 0 || ct < 0;
  }

  // Two-finger equilibrium wall of curve `cv` at orientation r (c_x(r) = x already holds):
  // does it stop the walk at c? 1: wall seen, 0: no, -1: exact tie (c on the wall's top).
  int wall_at(const EquilibriumCurve& cv, const OrientationRoot& r, const CanonicalInterval& iv,
              long span, const ExactPoint2& c) const {
    bool in_piece = false;
    for (const auto& p : cv.pieces) in_piece = in_piece || piece_contains(p, r);
    if (!in_piece) return 0;
    const Exact wx = cv.third_point.x - cv.base_point.x, wy = cv.third_point.y - cv.base_point.y;
    // c_y = sin wx + cos wy; the negative branch lies below P (docs/convex.md).
    if (sign_trig_at(r, wy, wx, Exact(0)) <= 0) return 0;
    const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
    const Exact S = cv.radius_squared - (c.x - bx) * (c.x - bx);  // y_e^2
    if (sgn(c.y) < 0) return 0;
    const int cy = cmp(c.y * c.y, S);
    if (cy < 0) return 0;  // c below the equilibrium point
    if (span < 0) return 0;
    // y_e >= upper chain at x (the equilibrium arrangement lies above P[theta]).
    QD cs, sn;
    Exact rt;
    if (!r.infinite && sgn(r.q) != 0 && is_square(r.D, rt)) {
      OrientationRoot rr = r;  // rational root: keep Q(sqrt D) a field
      rr.p = r.p + r.q * rt, rr.q = 0, rr.D = 0;
      return wall_at(cv, rr, iv, span, c);
    }
    const std::size_t j = static_cast<std::size_t>(span), k = (j + 1) % n;
    const std::vector<std::size_t> only{j, k};
    if (!r.infinite) {
      // filter (docs/numeric-model.md): the same expressions in interval arithmetic around
      // t = p + q sqrt(D) (sqrt is correctly rounded: one ulp outwards encloses it)
      const DI Dd = di_of(r.D);
      if (g_filter.on && finite(Dd) && Dd.lo >= 0) {
        const FI sq(DI{dn(std::sqrt(Dd.lo)), upw(std::sqrt(Dd.hi))});
        const FI t = FI(di_of(r.p)) + FI(di_of(r.q)) * sq;
        const FI t2 = t * t;
        const FI den = t2 + Exact(1);
        const FI fcs = (FI(DI{1, 1}) - t2) / den, fsn = (t * Exact(2)) / den;
        const WorldPts<FI> w = world_vertices<FI>(E, iv.e1, iv.e2, d, fcs, fsn, &only);
        const FI U = w.y[j] + (FI(di_of(c.x)) - w.x[j]) * (w.y[k] - w.y[j]) / (w.x[k] - w.x[j]);
        int fv = -2;  // filter verdict: 1 above, 0 not above, -2 undecided
        if (U.ok()) {
          if (U.v.hi <= 0) fv = 1;
          else if (U.v.lo > 0) {
            const FI rest = FI(di_of(S)) - U * U;
            if (rest.ok() && rest.v.lo > 0) fv = 1;
            else if (rest.ok() && rest.v.hi < 0) fv = 0;
          }
        }
        tally(fv != -2);
        if (fv == 1) return cy == 0 ? -1 : 1;
        if (fv == 0) return 0;
      }
    }
    if (r.infinite) {
      cs = QD(Exact(-1), Exact(0), Exact(0));
      sn = QD(Exact(0), Exact(0), Exact(0));
    } else {
      const QD t(r.p, r.q, r.D);
      const QD t2 = t * t;
      const QD den = t2 + Exact(1);
      cs = (QD(Exact(1), Exact(0), r.D) - t2) / den;
      sn = (t * Exact(2)) / den;
    }
    const WorldPts<QD> w = world_vertices<QD>(E, iv.e1, iv.e2, d, cs, sn, &only);
    const QD U = w.y[j] + (QD(c.x, Exact(0), r.D) - w.x[j]) * (w.y[k] - w.y[j]) / (w.x[k] - w.x[j]);
    bool above;
    if (U.sign() <= 0) above = true;
    else above = (QD(S, Exact(0), r.D) - U * U).sign() >= 0;
    if (!above) return 0;
    return cy == 0 ? -1 : 1;
  }

  std::string wall_name(const EquilibriumCurve& cv) const {
    return "two-finger equilibrium wall b" + std::to_string(cv.base_finger) + ": " +
           to_string(cv.base_contact) + " - " + to_string(cv.third_contact);
  }

  // ---- the walk (lazy: only the edge below c and its two end vertices matter) ----
  struct WalkResult {
    bool blocked = false;
    bool tie = false;
    std::string witness;
    double alpha = 0;
  };
  struct EqRoot {
    std::size_t curve;
    OrientationRoot orr;
    Root r;
  };

  // c_x(t) = x for every two-finger equilibrium curve (finite roots; t = inf is checked at the
  // infinity junction).
  std::vector<EqRoot> equilibrium_roots(const ExactPoint2& c) const {
    std::vector<EqRoot> out;
    for (std::size_t ci = 0; ci < curves.size(); ++ci) {
      const auto& cv = curves[ci];
      const Exact wx = cv.third_point.x - cv.base_point.x, wy = cv.third_point.y - cv.base_point.y;
      const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
      const Exact A = wx, B = -wy, C = bx - c.x;  // c_x = x  <=>  A cos + B sin + C = 0
      // |c_x - bx| <= r: no root otherwise (cheap exact reject)
      if ((c.x - bx) * (c.x - bx) > cv.radius_squared) continue;
      if (sgn(C - A) == 0 && sgn(B) == 0 && sgn(A + C) == 0) continue;
      for (const auto& r : real_roots(C - A, 2 * B, A + C)) {
        if (r.infinite) continue;
        bool in_piece = false;
        for (const auto& p : cv.pieces) in_piece = in_piece || piece_contains(p, r);
        if (!in_piece) continue;
        out.push_back({ci, r, to_root(r)});
      }
    }
    return out;
  }

  static int mult_parity_sign_change(const ZPoly& p, Root& r) {
    // 1 if p changes sign at its root r (odd multiplicity), 0 otherwise.
    if (!r.exact) return zsign(p, r.lo) != zsign(p, r.hi) ? 1 : 0;
    Poly q = to_q(p);
    int k = 0;
    const Poly lin{Exact(-r.lo), Exact(1)};
    while (degree(q) >= 1 && sgn(peval_q(q, r.lo)) == 0) {
      q = pdiv(q, lin);
      ++k;
    }
    return k % 2;
  }
  static Exact peval_q(const Poly& p, const Exact& t) {
    Exact v = 0;
    for (std::size_t i = p.size(); i-- > 0;) v = v * t + p[i];
    return v;
  }

  bool triangular_in(std::size_t interval, std::size_t e) const {
    const auto& tri = space.intervals()[interval].triangular_edges;
    return std::find(tri.begin(), tri.end(), e) != tri.end();
  }
  bool leftward(std::size_t interval, std::size_t e) const {
    // NX is constant in sign inside an interval (edge_vertical is an event)
    return zsign(interval_polys(interval).NX[e], space.intervals()[interval].sample_t) < 0;
  }

  // Calls visit(root) for the roots of p strictly beyond cur (in walk direction) and strictly
  // before lim (nullopt: ±inf), in walk order, until visit returns false. The isolated roots are
  // sorted, so the first root at or beyond lim ends the walk.
  template <class Visit>
  void roots_beyond(const ZPoly& p, Root& cur, std::optional<Root>& lim, int dir, Visit&& visit) const {
    if (zdeg(p) < 1) return;
    Exact L, H;
    if (dir > 0) {
      L = cur.low();
      H = lim ? lim->up() : cauchy_bound(p) + 1;
      if (!(L < H)) H = L + 1;
    } else {
      H = cur.up();
      L = lim ? lim->low() : -(cauchy_bound(p) + 1);
      if (!(L < H)) L = H - 1;
    }
    auto rs = isolate_z(p, L, H);
    if (dir < 0) std::reverse(rs.begin(), rs.end());
    for (auto& r : rs) {
      const int a = compare_roots(r, cur);
      if ((dir > 0 && a <= 0) || (dir < 0 && a >= 0)) continue;
      if (lim) {
        const int b = compare_roots(r, *lim);
        if ((dir > 0 && b >= 0) || (dir < 0 && b <= 0)) return;
      }
      if (!visit(r)) return;
    }
  }

  // Nearest root of p strictly beyond cur (in walk direction), before `end` (nullopt: ±inf).
  std::optional<Root> nearest_root(const ZPoly& p, Root& cur, std::optional<Root>& end, int dir) const {
    std::optional<Root> out;
    roots_beyond(p, cur, end, dir, [&](Root& r) {
      out = r;
      return false;
    });
    return out;
  }

  // Equilibrium walls strictly between cur and lim (lim nullopt: up to `end`, or ±inf).
  bool walls_between(std::vector<EqRoot>& eq, Root& cur, std::optional<Root>& lim,
                     std::optional<Root>& end, int dir, std::size_t interval, long span,
                     const ExactPoint2& c, WalkResult& res) const {
    std::vector<EqRoot*> hit;
    for (auto& e : eq) {
      const int a = compare_roots(e.r, cur);
      if ((dir > 0 && a <= 0) || (dir < 0 && a >= 0)) continue;
      std::optional<Root>& b = lim ? lim : end;
      if (b) {
        const int k = compare_roots(e.r, *b);
        if ((dir > 0 && k > 0) || (dir < 0 && k < 0)) continue;
        if (k == 0 && !lim) continue;  // at the segment end (an event): measure zero
      }
      hit.push_back(&e);
    }
    for (std::size_t i = 1; i < hit.size(); ++i)
      for (std::size_t j = i; j > 0; --j) {
        const int k = compare_roots(hit[j]->r, hit[j - 1]->r);
        if ((dir > 0 && k < 0) || (dir < 0 && k > 0)) std::swap(hit[j], hit[j - 1]);
        else break;
      }
    const CanonicalInterval& iv = space.intervals()[interval];
    for (auto* e : hit) {
      const int wv = wall_at(curves[e->curve], e->orr, iv, span, c);
      if (wv != 0) {
        res = {false, wv < 0, wall_name(curves[e->curve]), e->orr.alpha()};
        return true;
      }
    }
    return false;
  }

  // The θ-range of segment s on one lap of a walk from t0 in direction dir: the segment's own
  // bounds, with t0 as the start on the first lap and as the end when the walk is back at s0
  // (Lemma 7.4.2: the walk goes round the canonical intervals at most once). nullopt: ±inf.
  struct LapRange {
    std::optional<Root> start, end;
    bool last = false;  // the walk ends with this segment
  };
  LapRange lap_range(std::size_t s, std::size_t s0, bool first, int dir, const std::optional<Root>& t0,
                     bool t0_is_inf_after) const {
    std::optional<Root> lo = segs[s].lo, hi = segs[s].hi;
    bool last = false;
    if (!t0_is_inf_after) {
      if (first) (dir > 0 ? lo : hi) = t0;
      else if (s == s0) (dir > 0 ? hi : lo) = t0, last = true;
    } else if (!first && ((dir > 0 && s == s0) || (dir < 0 && s == (s0 + 1) % segs.size()))) {
      last = true;
    }
    return {dir > 0 ? lo : hi, dir > 0 ? hi : lo, last};
  }

  WalkResult walk(int dir, std::size_t s0, const std::optional<Root>& t0, bool t0_is_inf_after,
                  const ExactPoint2& c, long span0, std::vector<EqRoot>& eq) const {
    const std::size_t m = segs.size();
    WalkResult res;
    std::size_t span = static_cast<std::size_t>(span0);
    std::size_t s = s0;
    if (t0_is_inf_after && dir > 0) s = (s0 + 1) % m;
    bool first = true;
    for (std::size_t laps = 0; laps <= 2 * m + 2; ++laps) {
      const Seg& sg = segs[s];
      const std::size_t iv = sg.interval;
      auto [start, end, last] = lap_range(s, s0, first, dir, t0, t0_is_inf_after);
      // start: the start of this segment as a cursor (nullopt ±inf: a rational beyond every root)
      const LinePolys lp = line_polys(iv, c);
      Root cur;
      if (start) cur = *start;
      else {
        Exact bnd = 1;
        for (const auto* p : {&lp.g(span), &lp.f(span), &lp.f((span + 1) % n)})
          if (zdeg(*p) >= 1) bnd = std::max(bnd, cauchy_bound(*p));
        for (auto& e : eq) bnd = std::max(bnd, Exact(abs(e.r.lo) + abs(e.r.hi) + 1));
        cur = exact_root(dir > 0 ? Exact(-bnd - 1) : Exact(bnd + 1));
      }
      for (;;) {
        const std::size_t jl = (span + 1) % n;  // left end vertex of the span edge
        std::optional<Root> rg = nearest_root(lp.g(span), cur, end, dir);
        std::optional<Root> rl = nearest_root(lp.f(jl), cur, end, dir);
        std::optional<Root> rr = nearest_root(lp.f(span), cur, end, dir);
        // the nearest event and its kind
        std::optional<Root> best;
        int kind = -1;  // 0: g, 1: left vertex, 2: right vertex
        bool tie = false;
        auto consider = [&](std::optional<Root>& r, int k) {
          if (!r) return;
          if (!best) {
            best = r, kind = k;
            return;
          }
          const int cmpv = compare_roots(*r, *best);
          if (cmpv == 0) tie = true;
          else if ((dir > 0 && cmpv < 0) || (dir < 0 && cmpv > 0)) best = r, kind = k, tie = false;
        };
        consider(rg, 0);
        consider(rl, 1);
        consider(rr, 2);
        if (walls_between(eq, cur, best, end, dir, iv, static_cast<long>(span), c, res)) return res;
        if (!best) break;  // to the segment end
        const double al = alpha_of_t(0.5 * (best->lo.get_d() + best->hi.get_d()));
        if (tie) return {false, true, "simultaneous events (c passes a vertex of P exactly)", al};
        if (kind == 0) {
          if (mult_parity_sign_change(lp.g(span), *best))
            return {true, false, "blocked: c enters P[theta] through edge " + std::to_string(span), al};
        } else {
          const ZPoly& fp = kind == 1 ? lp.f(jl) : lp.f(span);
          if (mult_parity_sign_change(fp, *best)) {
            const std::size_t nj = kind == 1 ? jl : (span + n - 1) % n;
            if (!leftward(iv, nj))
              return {false, false, "c not vertically above P[theta] (leaves its x-range)", al};
            if (!triangular_in(iv, nj))
              return {false, false,
                      "triangular border: vertex " + std::to_string(kind == 1 ? jl : span) +
                          " (edge " + std::to_string(nj) + " below c is not triangular)",
                      al};
            span = nj;
          }
        }
        cur = *best;
      }
      if (last) return {true, false, "full turn without walls", 0};
      first = false;
      // junction
      const std::size_t ns = dir > 0 ? (s + 1) % m : (s + m - 1) % m;
      const Seg& jseg = dir > 0 ? sg : segs[ns];  // the segment whose `next` is this junction
      if (jseg.next == Junction::infinity) {
        // t = inf inside the same interval: zero values there are ties
        for (const auto* p : {&lp.g(span), &lp.f(span), &lp.f((span + 1) % n)}) {
          const std::size_t nominal = p == &lp.g(span) ? 6 : 4;
          if (!(p->size() > nominal && sgn((*p)[nominal]) != 0))
            return {false, true, "event exactly at alpha = pi", M_PI};
        }
        OrientationRoot inf;
        inf.infinite = true;
        for (const auto& cv : curves) {
          const Exact wx = cv.third_point.x - cv.base_point.x;
          const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
          if (bx - wx != c.x) continue;
          const int wv = wall_at(cv, inf, space.intervals()[iv], static_cast<long>(span), c);
          if (wv != 0) return {false, wv < 0, wall_name(cv), M_PI};
        }
      } else {
        const std::size_t niv = segs[ns].interval;
        const auto& ev = space.events()[dir > 0 ? space.intervals()[iv].to_event
                                                : space.intervals()[iv].from_event];
        if (!space.intervals()[niv].defined)
          return {false, false, "critical angle (P[theta] stops existing)", ev.angle.alpha()};
        if (!leftward(niv, span))
          return {false, true, "event: the edge below c turns vertical", ev.angle.alpha()};
        if (!triangular_in(niv, span))
          return {false, false,
                  "triangular border at an event (edge " + std::to_string(span) +
                      " not triangular with the new touched edges)",
                  ev.angle.alpha()};
      }
      s = ns;
    }
    return {true, false, "full turn without walls", 0};
  }

  CanonicalDecision decide_canonical(const Orientation& o, const ExactPoint2& c) const {
    if (!skipped.empty())
      throw InputError(InputErrorCode::unsupported,
                       "caging set: the polygon has degenerate two-finger equilibrium families "
                       "(antiparallel edges or a perpendicular foot on a vertex) whose walls are "
                       "not modelled: " + skipped.front());
    const auto k = space.interval_of(o);
    if (!k)
      throw InputError(InputErrorCode::unsupported,
                       "caging set at an event orientation of the canonical space");
    const CanonicalInterval& iv = space.intervals()[*k];
    if (!iv.defined)
      throw InputError(InputErrorCode::bad_parameter,
                       "P[alpha] does not exist at this orientation (base diameter < d)");
    CanonicalDecision out;
    Exact cs = o.cos(), sn = o.sin();
    const Status st = status_exact(*k, cs, sn, c);
    if (st.kind == Kind::inside) {
      out.verdict = CageVerdict::non_caging;
      out.reason = "c inside P[alpha] (not a valid arrangement)";
      return out;
    }
    if (st.on_boundary) {
      out.verdict = CageVerdict::boundary;
      out.reason = "c on the boundary of P[alpha]";
      return out;
    }
    if (st.kind == Kind::outside) {
      out.verdict = CageVerdict::non_caging;
      out.reason = "not enclosing (Lemma 6.3.1): " + st.why;
      return out;
    }
    // segment containing t0
    std::size_t s0 = 0;
    bool inf_after = false;
    std::optional<Root> t0;
    bool found = false;
    if (!o.infinite) t0 = exact_root(o.t);
    for (std::size_t s = 0; s < segs.size() && !found; ++s) {
      if (segs[s].interval != *k) continue;
      if (o.infinite) {
        if (segs[s].next == Junction::infinity) s0 = s, inf_after = true, found = true;
        continue;
      }
      Root tr = *t0;
      std::optional<Root> lo = segs[s].lo, hi = segs[s].hi;
      if (lo && compare_roots(*lo, tr) >= 0) continue;
      if (hi && compare_roots(tr, *hi) >= 0) continue;
      s0 = s, found = true;
    }
    if (!found) throw std::logic_error("caging set: orientation not located in the segments");
    // equilibrium walls exactly at alpha
    {
      OrientationRoot r0;
      if (o.infinite) r0.infinite = true;
      else r0.p = o.t, r0.a = 0, r0.b = 1, r0.c = -o.t;
      for (const auto& cv : curves) {
        const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
        const Exact wx = cv.third_point.x - cv.base_point.x, wy = cv.third_point.y - cv.base_point.y;
        if (bx + cs * wx - sn * wy != c.x) continue;
        const int wv = wall_at(cv, r0, iv, st.span, c);
        if (wv != 0) {
          out.verdict = wv < 0 ? CageVerdict::boundary : CageVerdict::non_caging;
          out.reason = wall_name(cv) + " at alpha";
          return out;
        }
      }
    }
    std::vector<EqRoot> eq = equilibrium_roots(c);
    const WalkResult up = walk(+1, s0, t0, inf_after, c, st.span, eq);
    const WalkResult dn = walk(-1, s0, t0, inf_after, c, st.span, eq);
    out.increasing = {up.blocked, up.witness, up.alpha};
    out.decreasing = {dn.blocked, dn.witness, dn.alpha};
    if (up.tie || dn.tie) out.verdict = CageVerdict::boundary;
    else if (up.blocked && dn.blocked) out.verdict = CageVerdict::caging;
    else out.verdict = CageVerdict::non_caging;
    out.reason = "increasing: " + up.witness + "; decreasing: " + dn.witness;
    return out;
  }

  // =======================================================================================
  // Exact caging curve K(α) (docs/convex.md, "Exact caging curve").
  //
  // Column formula. Fix x. Along the θ-line of (x, y) only the sign of y - U(x, θ) matters for
  // blocking (U: the upper chain of P[θ] over x), while every wall except the two-finger
  // equilibrium walls depends on x alone (a vertex of P[θ] passing x, P[θ] ceasing to exist).
  // With M(θ) = max of U(x, ·) over [α, θ] (the walk is blocked before θ iff y < M(θ)) and the
  // walls met in one direction at θ_i with heights h_i (h_i = y_e of an equilibrium wall valid
  // at θ_i, -∞ for an x-only wall), (x, y) is blocked before every wall it sees iff
  // y < min_i max(h_i, M(θ_i)) (M is nondecreasing, so the first visible wall decides). Hence
  //   K(x) = min over both directions of min_i max(h_i, M(θ_i)),
  // and M(θ_i) is attained at α (∂P[α]: the column is empty), at an interior critical point of
  // U(x, ·) (the envelope of an upper edge's line: a three-finger equilibrium, Lemma 7.4.1), at
  // a vertex of P[θ] passing x, or at an event / critical angle (the upper chain of P[θ_ev]).
  // Every candidate is y = Y(t*) / W(t*) at an isolated root t* of a polynomial with rational
  // coefficients; they are compared by exact interval refinement.

  struct PCurve {
    ZPoly X, Y, W;  // x = X/W, y = Y/W in t (a parametric candidate curve)
  };
  struct LineT {
    ZPoly a, b, c;  // a(t) x + b(t) y + c(t) = 0: the line of an upper edge of P[t]
  };
  mutable std::mutex curve_mutex;
  mutable std::map<std::size_t, PolyWorld> pw_cache;
  mutable std::map<std::pair<std::size_t, std::size_t>, PCurve> v_cache, e_cache;
  mutable std::map<std::pair<std::size_t, std::size_t>, LineT> l_cache;

  const PolyWorld& world_of(std::size_t iv) const {
    auto it = pw_cache.find(iv);
    if (it != pw_cache.end()) return it->second;
    const auto& I = space.intervals()[iv];
    return pw_cache.emplace(iv, poly_world(E, I.e1, I.e2, d)).first->second;
  }
  static Poly w2_poly() { return Poly{Exact(1), Exact(0), Exact(2), Exact(0), Exact(1)}; }
  PCurve vertex_curve(std::size_t iv, std::size_t v) const {
    std::lock_guard<std::mutex> lock(curve_mutex);
    auto key = std::make_pair(iv, v);
    auto it = v_cache.find(key);
    if (it != v_cache.end()) return it->second;
    const PolyWorld& pw = world_of(iv);
    auto z = common_z({pw.x[v], pw.y[v], w2_poly()});
    return v_cache.emplace(key, PCurve{z[0], z[1], z[2]}).first->second;
  }
  LineT line_locked(std::size_t iv, std::size_t j) const {
    auto key = std::make_pair(iv, j);
    auto it = l_cache.find(key);
    if (it != l_cache.end()) return it->second;
    const PolyWorld& pw = world_of(iv);
    const Poly w2 = w2_poly();
    auto z = common_z({pscale(pmul(pw.uy[j], w2), Exact(-1)), pmul(pw.ux[j], w2),
                       psub(pmul(pw.uy[j], pw.x[j]), pmul(pw.ux[j], pw.y[j]))});
    return l_cache.emplace(key, LineT{z[0], z[1], z[2]}).first->second;
  }
  LineT edge_line(std::size_t iv, std::size_t j) const {
    std::lock_guard<std::mutex> lock(curve_mutex);
    return line_locked(iv, j);
  }
  // The envelope of the line of edge j while P[θ] slides on b1, b2 (interval iv): the points
  // where U(x, ·) is critical, i.e. three-finger equilibria with the third finger on edge j.
  PCurve envelope_curve(std::size_t iv, std::size_t j) const {
    std::lock_guard<std::mutex> lock(curve_mutex);
    auto key = std::make_pair(iv, j);
    auto it = e_cache.find(key);
    if (it != e_cache.end()) return it->second;
    const LineT L = line_locked(iv, j);
    const ZPoly da = zderiv(L.a), db = zderiv(L.b), dc = zderiv(L.c);
    PCurve pc;
    pc.X = zsub(zmul(L.b, dc), zmul(db, L.c));
    pc.Y = zsub(zmul(da, L.c), zmul(L.a, dc));
    pc.W = zsub(zmul(L.a, db), zmul(da, L.b));
    ZPoly g = zgcd(zgcd(pc.X, pc.Y), pc.W);
    if (zdeg(g) >= 1) {
      pc.X = zdivexact(zscale(pc.X, mpz_class(abs(g.back()))), g);
      pc.Y = zdivexact(zscale(pc.Y, mpz_class(abs(g.back()))), g);
      pc.W = zdivexact(zscale(pc.W, mpz_class(abs(g.back()))), g);
    }
    return e_cache.emplace(key, pc).first->second;
  }
  PCurve circle_curve(std::size_t ci) const {
    const auto& cv = curves[ci];
    const Exact wx = cv.third_point.x - cv.base_point.x, wy = cv.third_point.y - cv.base_point.y;
    const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
    auto z = common_z({Poly{Exact(bx + wx), Exact(-2 * wy), Exact(bx - wx)},
                       Poly{wy, Exact(2 * wx), Exact(-wy)}, Poly{Exact(1), Exact(0), Exact(1)}});
    return {z[0], z[1], z[2]};
  }

  // One candidate height at the current column: y = yn(t)/yd(t).
  struct Val {
    Root t;
    ZPoly yn, yd;
    std::string key, kind, features;
    int type = 0;              // 0: parametric (pc), 1: edge line at an event / at α (lt, tau_poly)
    PCurve pc;
    LineT lt;
    ZPoly tau_poly;            // type 1: the polynomial whose root is t (event quadratic or t - t0)
    std::size_t iv = 0;        // interval (V, E, C, F kinds)
    std::size_t ev = 0;        // event index (C kind)
    std::size_t idx = 0;       // vertex / edge / curve index
    bool has_iv = false;
    int circle_base = 0;       // two-finger equilibrium circles: centre b_i and radius^2 (all
    Exact circle_r2 = 0;       // curves of b_i with one radius are one circle, Lemma 6.3.7)
  };

  static bool enclose(Val& v, IV& out) {
    for (int it = 0; it < 2000; ++it) {
      const IV den = ieval(v.yd, v.t.lo, v.t.hi);
      if (sgn(den.lo) > 0 || sgn(den.hi) < 0) {
        const IV num = ieval(v.yn, v.t.lo, v.t.hi);
        out = imul(num, IV{Exact(1 / den.hi), Exact(1 / den.lo)});
        if (out.lo > out.hi) std::swap(out.lo, out.hi);
        return true;
      }
      if (v.t.exact) return false;
      v.t.refine();
    }
    return false;
  }
  // Floating-point enclosure of v's height over its parameter interval (the filter of
  // docs/numeric-model.md); false when it cannot exclude a zero denominator or overflows.
  static bool fenclose(const Val& v, DI& out) {
    if (!g_filter.on) return false;
    const bool ok = fenclose_run(v, out);
    tally(ok);
    return ok;
  }
  static bool fenclose_run(const Val& v, DI& out) {
    const DI t = v.t.exact ? di_of(v.t.lo) : DI{di_of(v.t.lo).lo, di_of(v.t.hi).hi};
    DI num, den;
    long sn = 0, sd = 0;
    if (!di_eval(v.yd, t, den, sd) || !di_eval(v.yn, t, num, sn)) return false;
    if (!(den.lo > 0 || den.hi < 0)) return false;
    const double q1 = num.lo / den.lo, q2 = num.lo / den.hi, q3 = num.hi / den.lo, q4 = num.hi / den.hi;
    out = {dn(std::min(std::min(q1, q2), std::min(q3, q4))), upw(std::max(std::max(q1, q2), std::max(q3, q4)))};
    if (sn != sd) {
      // undo the scales: exact multiplication by 2^(sn - sd) unless it leaves the normal range
      const long k = sn - sd;
      if (k > 2000 || k < -2000) return false;
      out = {std::ldexp(out.lo, static_cast<int>(k)), std::ldexp(out.hi, static_cast<int>(k))};
      for (double b : {out.lo, out.hi})
        if (b != 0 && std::fabs(b) < 0x1p-1000) return false;
    }
    return finite(out);
  }
  // The parameter interval is as narrow as doubles can usefully enclose (heuristic stop of the
  // filter stage only; decisions are made by the enclosures).
  static bool fnarrow(const Root& r) {
    if (r.exact) return true;
    const double l = mpq_get_d(r.lo.get_mpq_t()), h = mpq_get_d(r.hi.get_mpq_t());
    return !(h - l > 1e-13 * (1 + std::fabs(l) + std::fabs(h)));
  }
  static void refine_val(Val& v) { v.t.refine(); }
  // Exact comparison of two candidate heights (refines both). Equal values: 0 only when both
  // parameters are exact rationals; otherwise an unresolved tie is `unsupported`.
  static int cmp_vals(Val& a, Val& b) {
    // the same candidate (same curve, exactly the same parameter): equal, no tie to resolve
    // (also two candidates on one geometric curve: the same y polynomials at the same root)
    if ((a.key == b.key || (a.yn == b.yn && a.yd == b.yd)) && compare_roots(a.t, b.t) == 0) return 0;
    // two points of one circle about b_i on the same column: equal iff on the same branch
    if (a.circle_base != 0 && a.circle_base == b.circle_base && a.circle_r2 == b.circle_r2) {
      auto sign_of = [](Val& v) {
        for (int it = 0; it < 400; ++it) {
          DI f;
          if (fenclose(v, f) && (f.lo > 0 || f.hi < 0)) return f.lo > 0 ? 1 : -1;
          IV e;
          if (!enclose(v, e)) break;
          if (sgn(e.lo) > 0) return 1;
          if (sgn(e.hi) < 0) return -1;
          if (v.t.exact) return 0;
          v.t.refine();
        }
        throw InputError(InputErrorCode::unsupported, "exact caging curve: an equilibrium point on the base line");
      };
      const int sa = sign_of(a), sb = sign_of(b);
      if (sa == sb) return 0;
      return sa < sb ? -1 : 1;
    }
    // filter stage: double enclosures while the parameters are wide enough for doubles
    for (int it = 0; it < 200; ++it) {
      DI A, B;
      const bool fa = fenclose(a, A), fb = fenclose(b, B);
      if (fa && fb) {
        if (A.hi < B.lo) return -1;
        if (B.hi < A.lo) return 1;
      }
      const bool na = fnarrow(a.t), nb = fnarrow(b.t);
      if ((na && nb) || !g_filter.on) break;
      if (!na && (nb || !fa || a.t.hi - a.t.lo >= b.t.hi - b.t.lo)) a.t.refine();
      else b.t.refine();
    }
    for (int it = 0; it < 400; ++it) {
      IV A, B;
      if (!enclose(a, A) || !enclose(b, B))
        throw InputError(InputErrorCode::unsupported, "exact caging curve: a candidate's denominator vanishes");
      if (A.hi < B.lo) return -1;
      if (B.hi < A.lo) return 1;
      if (a.t.exact && b.t.exact) return 0;
      if (!a.t.exact && (b.t.exact || a.t.hi - a.t.lo >= b.t.hi - b.t.lo)) a.t.refine();
      else b.t.refine();
    }
    throw InputError(InputErrorCode::unsupported,
                     "exact caging curve: two candidate heights coincide at a column (" + a.key +
                         " vs " + b.key + "): a critical column, not resolved");
  }

  std::string iv_features(std::size_t iv) const {
    const auto& I = space.intervals()[iv];
    return "interval " + std::to_string(iv) + " (e1 = " + std::to_string(I.e1) +
           ", e2 = " + std::to_string(I.e2) + ")";
  }
  Val vertex_val(std::size_t iv, std::size_t v, const Root& t) const {
    Val r;
    r.t = t;
    r.pc = vertex_curve(iv, v);
    r.yn = r.pc.Y, r.yd = r.pc.W;
    r.type = 0, r.iv = iv, r.idx = v, r.has_iv = true;
    r.kind = "vertex_trajectory";
    r.key = "V " + std::to_string(iv) + " " + std::to_string(v);
    r.features = "vertex " + std::to_string(v) + ", " + iv_features(iv);
    return r;
  }
  Val envelope_val(std::size_t iv, std::size_t j, const Root& t) const {
    Val r;
    r.t = t;
    r.pc = envelope_curve(iv, j);
    r.yn = r.pc.Y, r.yd = r.pc.W;
    r.type = 0, r.iv = iv, r.idx = j, r.has_iv = true;
    r.kind = "three_finger_equilibrium";
    r.key = "E " + std::to_string(iv) + " " + std::to_string(j);
    r.features = "third finger on edge " + std::to_string(j) + ", " + iv_features(iv);
    return r;
  }
  Val circle_val(std::size_t ci, const Root& t) const {
    Val r;
    r.t = t;
    r.pc = circle_curve(ci);
    r.yn = r.pc.Y, r.yd = r.pc.W;
    r.type = 0, r.idx = ci;
    r.kind = "two_finger_equilibrium";
    r.circle_base = curves[ci].base_finger;
    r.circle_r2 = curves[ci].radius_squared;
    // one piece per geometric circle (the curves of b_i with one radius coincide as point sets)
    r.key = "W " + std::to_string(circle_first[ci]);
    r.features = wall_name(curves[ci]).substr(std::string("two-finger equilibrium wall ").size());
    return r;
  }
  // The height of the line of edge j of interval iv at column x = X/Dx, at parameter t.
  Val line_val(std::size_t iv, std::size_t j, const Root& t, const ZPoly& tau, const mpz_class& X,
               const mpz_class& Dx) const {
    Val r;
    r.t = t;
    r.lt = edge_line(iv, j);
    r.tau_poly = tau;
    r.yn = zneg(zadd(zscale(r.lt.c, Dx), zscale(r.lt.a, X)));
    r.yd = zscale(r.lt.b, Dx);
    r.type = 1, r.iv = iv, r.idx = j, r.has_iv = true;
    return r;
  }

  // M := max(M, v)
  static void raise(std::optional<Val>& M, Val v) {
    if (!M || cmp_vals(v, *M) > 0) M = std::move(v);
  }

  // Roots of p strictly between cur and lim (lim nullopt: ±∞), in walk order.
  std::vector<Root> roots_between(const ZPoly& p, Root& cur, std::optional<Root>& lim, int dir) const {
    std::vector<Root> out;
    roots_beyond(p, cur, lim, dir, [&](Root& r) {
      out.push_back(r);
      return true;
    });
    return out;
  }

  struct Term {
    Val v;
    std::string wall;
    long circle = -1;  // the term of a two-finger equilibrium wall: its curve (else -1)
  };

  // Everything the column formula of one column depends on (docs/convex.md, "Certified piece
  // sequence"): every candidate term of both walks (not only the winner), the (interval, span
  // edge) pairs and events the walks visited, and the equilibrium circles with a root at x.
  // Collected by unpruned walks (every term up to the first x-only wall).
  struct XCand;
  struct Structure {
    std::vector<Val> inst;
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    std::vector<std::size_t> ivs, evs, circles;
    // (interval, event, vertex / span edge): what can cross a segment end as x moves
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> ev_verts, ev_spans;
    // certification caches (independent of the gap): the structural candidates
    mutable bool built = false, buildable = true;
    mutable std::vector<XCand*> cands;  // into the solver's block cache (stable map nodes) and `own`
    mutable std::vector<XCand> own;
    // ExactCurveOptions::lean_empty (docs/convex.md, "Empty columns from one walk"): an empty
    // column (K = ∂P[α]) keeps only the walk of one direction that made it empty.
    bool lean_empty = false;
    // set by `column` when the lean structure was kept: the equilibrium curve of the wall whose
    // term is ∂P[α] (-1: an x-only wall); `circles` is then only that curve
    bool lean = false;
    long wall_circle = -1;
    int lean_dir = 0;  // the direction of the kept walk (+1 increasing θ, -1 decreasing)
  };

  // One direction of the column formula at x = X/Dx. M starts at the floor (∂P[α] over x).
  std::optional<Term> column_walk(int dir, std::size_t s0, const std::optional<Root>& t0, bool t0_is_inf_after,
                                  const Exact& x, std::size_t span0, std::vector<EqRoot>& eq,
                                  const Val& floor, std::vector<std::size_t>* vis_iv = nullptr,
                                  std::vector<std::size_t>* vis_ev = nullptr, Structure* stc = nullptr) const {
    const mpz_class X = x.get_num(), Dx = x.get_den();
    const std::size_t m = segs.size();
    std::size_t span = span0;
    std::size_t s = s0;
    if (t0_is_inf_after && dir > 0) s = (s0 + 1) % m;
    bool first = true;
    std::optional<Val> M = floor;
    std::optional<Term> K;
    const ExactPoint2 cbig{x, Exact(0)};
    const std::string side = dir > 0 ? "increasing theta: " : "decreasing theta: ";
    auto term = [&](const Val& v, const std::string& wall, long circle = -1) {
      Val w = v;
      if (!K || cmp_vals(w, K->v) < 0) K = Term{w, side + wall, circle};
    };
    // Pruning (every later term is >= M >= K) is off when collecting the structure.
    auto pruned = [&]() { return !stc && K && cmp_vals(*M, K->v) >= 0; };
    auto collect = [&](const Val& v) {
      if (stc) stc->inst.push_back(v);
    };
    collect(floor);
    for (std::size_t laps = 0; laps <= 2 * m + 2; ++laps) {
      const Seg& sg = segs[s];
      const std::size_t iv = sg.interval;
      if (vis_iv) vis_iv->push_back(iv);
      auto [start, end, last] = lap_range(s, s0, first, dir, t0, t0_is_inf_after);
      const LinePolys lp = line_polys(iv, cbig);
      Root cur;
      if (start) cur = *start;
      else {
        Exact bnd = 1;
        for (const auto* p : {&lp.f(span), &lp.f((span + 1) % n)})
          if (zdeg(*p) >= 1) bnd = std::max(bnd, cauchy_bound(*p));
        for (auto& e : eq) bnd = std::max(bnd, Exact(abs(e.r.lo) + abs(e.r.hi) + 1));
        const PCurve ec = envelope_curve(iv, span);
        bnd = std::max(bnd, cauchy_bound(zsub(zscale(ec.X, Dx), zscale(ec.W, X))));
        cur = exact_root(dir > 0 ? Exact(-bnd - 1) : Exact(bnd + 1));
      }
      for (;;) {
        if (stc) stc->spans.push_back({iv, span});
        const std::size_t jl = (span + 1) % n;
        std::optional<Root> rl = nearest_root(lp.f(jl), cur, end, dir);
        std::optional<Root> rr = nearest_root(lp.f(span), cur, end, dir);
        std::optional<Root> best;
        int kind = -1;
        if (rl && rr) {
          const int c = compare_roots(*rl, *rr);
          if (c == 0) throw InputError(InputErrorCode::unsupported, "exact caging curve: two vertices pass the column at once");
          const bool lfirst = (dir > 0) ? c < 0 : c > 0;
          best = lfirst ? rl : rr;
          kind = lfirst ? 1 : 2;
        } else if (rl) best = rl, kind = 1;
        else if (rr) best = rr, kind = 2;
        std::optional<Root> lim = best ? best : end;
        // interior critical points of U(x, ·) on this edge and equilibrium walls, in order
        struct Ev {
          Root r;
          int type;  // 0: critical point of U, 1: equilibrium wall
          std::size_t i;
        };
        std::vector<Ev> evs;
        {
          const PCurve ec = envelope_curve(iv, span);
          for (auto& r : roots_between(zsub(zscale(ec.X, Dx), zscale(ec.W, X)), cur, lim, dir))
            evs.push_back({r, 0, 0});
        }
        for (std::size_t i = 0; i < eq.size(); ++i) {
          auto& e = eq[i];
          const int a = compare_roots(e.r, cur);
          if ((dir > 0 && a <= 0) || (dir < 0 && a >= 0)) continue;
          if (lim) {
            const int k = compare_roots(e.r, *lim);
            if ((dir > 0 && k > 0) || (dir < 0 && k < 0)) continue;
            if (k == 0) {
              if (best) throw InputError(InputErrorCode::unsupported, "exact caging curve: an equilibrium wall at a vertex passing");
              continue;  // at an event: measure zero (as in the membership walk)
            }
          }
          evs.push_back({e.r, 1, i});
        }
        for (std::size_t i = 1; i < evs.size(); ++i)
          for (std::size_t j = i; j > 0; --j) {
            const int k = compare_roots(evs[j].r, evs[j - 1].r);
            // equal orientations: two walls of one equilibrium point (curves of one circle), or a
            // critical point of U at a wall — the order does not change the formula (a valid wall
            // has y_e >= U there), critical points first
            if (k == 0) {
              if (evs[j].type < evs[j - 1].type) std::swap(evs[j], evs[j - 1]);
              else break;
              continue;
            }
            if ((dir > 0 && k < 0) || (dir < 0 && k > 0)) std::swap(evs[j], evs[j - 1]);
            else break;
          }
        const CanonicalInterval& I = space.intervals()[iv];
        for (auto& ev : evs) {
          if (ev.type == 0) {
            collect(envelope_val(iv, span, ev.r));
            raise(M, envelope_val(iv, span, ev.r));
            if (pruned()) return K;
          } else {
            const auto& cv = curves[eq[ev.i].curve];
            const ExactPoint2 probe{x, Exact(cv.radius_squared + 1)};
            Val w = circle_val(eq[ev.i].curve, ev.r);
            // its term max(y_e, M) cannot lower K when y_e >= K already
            if (!stc && K && cmp_vals(w, K->v) >= 0) continue;
            if (wall_at(cv, eq[ev.i].orr, I, static_cast<long>(span), probe) == 1) {
              collect(w);
              if (cmp_vals(w, *M) < 0) w = *M;
              term(w, wall_name(cv), static_cast<long>(eq[ev.i].curve));
            }
          }
        }
        if (!best) break;
        const ZPoly& fp = kind == 1 ? lp.f(jl) : lp.f(span);
        const std::size_t vtx = kind == 1 ? jl : span;
        collect(vertex_val(iv, vtx, *best));
        raise(M, vertex_val(iv, vtx, *best));
        if (pruned()) return K;
        if (mult_parity_sign_change(fp, *best)) {
          const std::size_t nj = kind == 1 ? jl : (span + n - 1) % n;
          // the walk ends at this passing: it can reach an end of the segment (an event) as x
          // moves only as itself (docs/convex.md, structural points)
          if (stc && (!leftward(iv, nj) || !triangular_in(iv, nj)))
            for (std::size_t evi : {space.intervals()[iv].from_event, space.intervals()[iv].to_event})
              stc->ev_verts.push_back({iv, evi, vtx});
          if (!leftward(iv, nj)) {
            term(*M, "c leaves the x-range of P[theta] (vertex " + std::to_string(vtx) + ")");
            return K;
          }
          if (!triangular_in(iv, nj)) {
            term(*M, "triangular border: vertex " + std::to_string(vtx));
            return K;
          }
          span = nj;
        }
        cur = *best;
      }
      if (last) return K;
      first = false;
      const std::size_t ns = dir > 0 ? (s + 1) % m : (s + m - 1) % m;
      const Seg& jseg = dir > 0 ? sg : segs[ns];
      if (jseg.next == Junction::infinity) {
        for (const auto* p : {&lp.f(span), &lp.f((span + 1) % n)}) {
          if (!(p->size() > 4 && sgn((*p)[4]) != 0))
            throw InputError(InputErrorCode::unsupported, "exact caging curve: an event exactly at alpha = pi");
        }
        for (const auto& cv : curves) {
          const Exact wx = cv.third_point.x - cv.base_point.x;
          const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
          if (bx - wx == x) throw InputError(InputErrorCode::unsupported, "exact caging curve: an equilibrium wall exactly at alpha = pi");
        }
      } else {
        const std::size_t evi = dir > 0 ? space.intervals()[iv].to_event : space.intervals()[iv].from_event;
        if (vis_ev) vis_ev->push_back(evi);
        // the span at the junction: only its end vertices (and its envelope) can pass this event
        if (stc) stc->ev_verts.push_back({iv, evi, span}), stc->ev_verts.push_back({iv, evi, (span + 1) % n}),
                 stc->ev_spans.push_back({iv, evi, span});
        const auto& ev = space.events()[evi];
        if (ev.angle.infinite)
          throw InputError(InputErrorCode::unsupported, "exact caging curve: an event at alpha = pi");
        const std::size_t niv = segs[ns].interval;
        Val cval = line_val(iv, span, to_root(ev.angle), to_z(Poly{ev.angle.c, ev.angle.b, ev.angle.a}), X, Dx);
        cval.ev = evi;
        cval.kind = "event_polygon_edge";
        cval.key = "C " + std::to_string(evi) + " " + std::to_string(span);
        cval.features = "edge " + std::to_string(span) + " of P at event " + std::to_string(evi) +
                        " (alpha = " + std::to_string(ev.angle.alpha()) + ")";
        collect(cval);
        raise(M, cval);
        if (pruned()) return K;
        if (!space.intervals()[niv].defined) {
          term(*M, "critical angle (P[theta] stops existing)");
          return K;
        }
        if (!leftward(niv, span))
          throw InputError(InputErrorCode::unsupported, "exact caging curve: the edge below the column turns vertical at an event");
        if (!triangular_in(niv, span)) {
          term(*M, "triangular border at event " + std::to_string(evi));
          return K;
        }
      }
      s = ns;
    }
    return K;
  }

  struct ColumnEval {
    bool empty = false;
    Val v;
    std::string wall;
    std::vector<std::size_t> ivs, evs;  // intervals and events the two walks visited
  };
  struct Located {
    std::size_t k = 0, s0 = 0;
    std::optional<Root> t0;
    bool inf_after = false;
  };
  Located locate(const Orientation& o) const {
    if (!skipped.empty())
      throw InputError(InputErrorCode::unsupported,
                       "caging set: the polygon has degenerate two-finger equilibrium families "
                       "(antiparallel edges or a perpendicular foot on a vertex) whose walls are "
                       "not modelled: " + skipped.front());
    if (o.infinite)
      throw InputError(InputErrorCode::unsupported, "exact caging curve at alpha = pi");
    const auto k = space.interval_of(o);
    if (!k) throw InputError(InputErrorCode::unsupported, "caging set at an event orientation of the canonical space");
    if (!space.intervals()[*k].defined)
      throw InputError(InputErrorCode::bad_parameter, "P[alpha] does not exist at this orientation (base diameter < d)");
    Located L;
    L.k = *k;
    L.t0 = exact_root(o.t);
    bool found = false;
    for (std::size_t s = 0; s < segs.size() && !found; ++s) {
      if (segs[s].interval != *k) continue;
      Root tr = *L.t0;
      std::optional<Root> lo = segs[s].lo, hi = segs[s].hi;
      if (lo && compare_roots(*lo, tr) >= 0) continue;
      if (hi && compare_roots(tr, *hi) >= 0) continue;
      L.s0 = s, found = true;
    }
    if (!found) throw std::logic_error("caging set: orientation not located in the segments");
    return L;
  }

  // K at the column x (rational, strictly inside P[α]'s x-range).
  ColumnEval column(const Orientation& o, const Located& L, const Exact& x, Structure* stc = nullptr) const {
    const Exact cs = o.cos(), sn = o.sin();
    // a point far above P[α] over x: its status gives the upper edge over x
    Exact big = 1;
    for (const auto& e : E) big += abs(e.ax) + abs(e.ay);
    big = big * 4 + abs(d) + abs(x);
    const Status st = status_exact(L.k, cs, sn, ExactPoint2{x, big});
    ColumnEval out;
    if (st.span < 0) throw InputError(InputErrorCode::bad_parameter, "exact caging curve: column outside P[alpha]");
    const ZPoly tau = to_z(Poly{Exact(-o.t), Exact(1)});
    Val floor = line_val(L.k, static_cast<std::size_t>(st.span), *L.t0, tau, x.get_num(), x.get_den());
    floor.kind = "empty";
    floor.key = "F";
    floor.features = "boundary of P[alpha] (the column of C(alpha) is empty)";
    if (st.kind != Kind::enclosing) {
      out.empty = true, out.v = floor, out.wall = "not enclosing at alpha (Lemma 6.3.1)";
      if (stc) stc->inst.push_back(floor), stc->ivs.push_back(L.k);  // changes only at vertices of P[α]
      return out;
    }
    // equilibrium walls at this column: c_x(t) = x
    std::vector<EqRoot> eq = equilibrium_roots(ExactPoint2{x, Exact(0)});
    for (auto& e : eq) {
      Root t0 = *L.t0;
      if (compare_roots(e.r, t0) == 0)
        throw InputError(InputErrorCode::unsupported, "exact caging curve: an equilibrium wall exactly at alpha");
    }
    const std::size_t span = static_cast<std::size_t>(st.span);
    // certification: the two walks' structures apart (an empty column keeps one, see below)
    Structure su, sd;
    auto up = column_walk(+1, L.s0, L.t0, L.inf_after, x, span, eq, floor, &out.ivs, &out.evs, stc ? &su : nullptr);
    auto dn = column_walk(-1, L.s0, L.t0, L.inf_after, x, span, eq, floor, &out.ivs, &out.evs, stc ? &sd : nullptr);
    if (stc) {
      // Empty columns from one walk (ExactCurveOptions::lean_empty; proof at `Cert`, "Empty
      // columns"): K >= ∂P[α] always (every term is >= M >= the floor), so when the walk of
      // one direction alone reaches the value ∂P[α], the other walk cannot change K while that
      // walk's structure holds: only that walk is kept.
      const bool up_f = up && up->v.key == "F", dn_f = dn && dn->v.key == "F";
      const bool keep_up = !(stc->lean_empty && dn_f && !up_f), keep_dn = !(stc->lean_empty && up_f);
      stc->lean = !keep_up || !keep_dn;
      if (stc->lean) stc->wall_circle = keep_up ? up->circle : dn->circle, stc->lean_dir = keep_up ? 1 : -1;
      for (auto [keep, sx] : {std::pair{keep_up, &su}, std::pair{keep_dn, &sd}}) {
        if (!keep) continue;
        if (stc->lean) {
          // the walk's M-raising candidates, and the wall whose term is ∂P[α] (other walls'
          // terms max(y_e, M) >= ∂P[α] cannot change K = ∂P[α])
          for (const Val& v : sx->inst)
            if (v.kind != "two_finger_equilibrium" || static_cast<long>(v.idx) == stc->wall_circle) stc->inst.push_back(v);
        } else {
          stc->inst.insert(stc->inst.end(), sx->inst.begin(), sx->inst.end());
        }
        stc->spans.insert(stc->spans.end(), sx->spans.begin(), sx->spans.end());
        stc->ev_verts.insert(stc->ev_verts.end(), sx->ev_verts.begin(), sx->ev_verts.end());
        stc->ev_spans.insert(stc->ev_spans.end(), sx->ev_spans.begin(), sx->ev_spans.end());
      }
    }
    for (auto* v : {&out.ivs, &out.evs}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    if (stc) {
      stc->ivs = out.ivs, stc->evs = out.evs;
      if (!stc->lean) {
        for (const auto& e : eq) stc->circles.push_back(e.curve);
      } else if (stc->wall_circle >= 0) {
        stc->circles.push_back(static_cast<std::size_t>(stc->wall_circle));
      }

      auto& c = stc->circles;
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
      auto& sp = stc->spans;
      std::sort(sp.begin(), sp.end());
      sp.erase(std::unique(sp.begin(), sp.end()), sp.end());
      for (auto* t : {&stc->ev_verts, &stc->ev_spans}) {
        std::sort(t->begin(), t->end());
        t->erase(std::unique(t->begin(), t->end()), t->end());
      }
    }
    if (!up && !dn) throw InputError(InputErrorCode::unsupported, "exact caging curve: no wall in either direction");
    Term K = up ? *up : *dn;
    if (up && dn && cmp_vals(dn->v, K.v) < 0) K = *dn;
    out.v = K.v;
    out.wall = K.wall;
    out.empty = K.v.key == "F";
    return out;
  }
  // ---- break points ----
  // x-map of a candidate: x = xn(u)/xd(u) with u a root of `poly`.
  struct XCand {
    Root u;
    ZPoly xn, xd;
    std::string how, tag;
  };
  // Is the x of a candidate inside (xl, xr)? 1 inside, 0 outside, -1 undecided.
  static int x_inside(XCand& c, const Exact& xl, const Exact& xr) {
    Val v;
    v.t = c.u, v.yn = c.xn, v.yd = c.xd;
    // plain bisection first (one integer sign each), enclosures only on a narrow interval
    const Exact narrow = Exact(1, 1 << 24) * (1 + abs(v.t.lo) + abs(v.t.hi));
    for (int it = 0; it < 80 && !v.t.exact && v.t.hi - v.t.lo > narrow; ++it) v.t.refine();
    const DI L = di_of(xl), R = di_of(xr);
    for (int it = 0; it < 200; ++it) {  // filter stage (docs/numeric-model.md)
      DI e;
      if (fenclose(v, e) && finite(L) && finite(R)) {
        if (e.hi < L.lo || e.lo > R.hi) return 0;
        if (e.lo > L.hi && e.hi < R.lo) {
          c.u = v.t;
          return 1;
        }
      }
      if (fnarrow(v.t) || !g_filter.on) break;
      v.t.refine();
    }
    for (int it = 0; it < 300; ++it) {
      IV e;
      if (!enclose(v, e)) return -1;
      if (e.hi <= xl || e.lo >= xr) return 0;
      if (e.lo > xl && e.hi < xr) {
        c.u = v.t;
        return 1;
      }
      if (v.t.exact) return -1;
      v.t.refine();
    }
    return -1;
  }
  // The same for the certification, closed: 0 only when x lies strictly outside [xl, xr]; a
  // point exactly at a gap end is undecided (-1): the argument needs open cells.
  // x(u) == e exactly? (gcd of u's polynomial and xn - e xd has the root u)
  static bool x_equals(const XCand& c, const Exact& e) {
    ZPoly h = zsub(zscale(c.xn, e.get_den()), zscale(c.xd, e.get_num()));
    if (h.empty()) return true;
    if (c.u.exact) return zsign(h, c.u.lo) == 0;
    const ZPoly g = zgcd(*c.u.p, h);
    return zdeg(g) >= 1 && Sturm(g).count_open(c.u.lo, c.u.hi) > 0;
  }
  static int x_inside_strict(XCand& c, const Exact& xl, const Exact& xr, int open_ends = 0) {
    Val v;
    v.t = c.u, v.yn = c.xn, v.yd = c.xd;
    bool tested = false;
    const DI L = di_of(xl), R = di_of(xr);
    for (int it = 0; it < 200 && g_filter.on && finite(L) && finite(R); ++it) {  // filter stage
      DI e;
      if (fenclose(v, e)) {
        if (e.hi < L.lo || e.lo > R.hi) {
          c.u = v.t;
          return 0;
        }
        if (e.lo > L.hi && e.hi < R.lo) {
          c.u = v.t;
          return 1;
        }
      }
      if (fnarrow(v.t) || it >= 40) break;
      v.t.refine();
    }
    for (int it = 0; it < 300; ++it) {
      IV e;
      if (!enclose(v, e)) return -1;
      if (e.hi < xl || e.lo > xr) {
        c.u = v.t;
        return 0;
      }
      // still touching an end after some refinement: is x exactly that end?
      if (!tested && (it >= 40 || v.t.exact) && ((e.lo <= xl && xl <= e.hi) || (e.lo <= xr && xr <= e.hi))) {
        tested = true;
        if (x_equals(c, xl)) return (open_ends & 1) ? 0 : -1;
        if (x_equals(c, xr)) return (open_ends & 2) ? 0 : -1;
      }
      // an end of P[α]'s x-range is not a sample: points exactly there are outside
      if (((open_ends & 1) && e.hi <= xl) || ((open_ends & 2) && e.lo >= xr)) return 0;
      if (e.lo > xl && e.hi < xr) {
        c.u = v.t;
        return 1;
      }
      if (v.t.exact) return -1;
      v.t.refine();
    }
    return -1;
  }
  static BPoly as_b(const ZPoly& p) {
    BPoly b;
    for (const auto& c : p) b.push_back(c == 0 ? ZPoly{} : ZPoly{c});
    return b;
  }
  // Crossing of a parametric candidate A (parameter s) with B: the roots s of a resultant.
  std::vector<XCand> crossings(const Val& A, const Val& B) const {
    std::vector<XCand> out;
    ZPoly res;
    if (B.type == 0) {
      BPoly F, G;
      const std::size_t k = std::max(B.pc.X.size(), std::max(B.pc.Y.size(), B.pc.W.size()));
      for (std::size_t i = 0; i < k; ++i) {
        const ZPoly xb = i < B.pc.X.size() ? ZPoly{B.pc.X[i]} : ZPoly{};
        const ZPoly yb = i < B.pc.Y.size() ? ZPoly{B.pc.Y[i]} : ZPoly{};
        const ZPoly wb = i < B.pc.W.size() ? ZPoly{B.pc.W[i]} : ZPoly{};
        auto tz = [](ZPoly p) { ztrim(p); return p; };
        F.push_back(zsub(zmul(tz(xb), A.pc.W), zmul(tz(wb), A.pc.X)));
        G.push_back(zsub(zmul(tz(yb), A.pc.W), zmul(tz(wb), A.pc.Y)));
      }
      res = resultant(F, G);
    } else {
      BPoly G;
      const std::size_t k = std::max(B.lt.a.size(), std::max(B.lt.b.size(), B.lt.c.size()));
      for (std::size_t i = 0; i < k; ++i) {
        auto co = [&](const ZPoly& p) { return i < p.size() ? p[i] : mpz_class(0); };
        G.push_back(zadd(zadd(zscale(A.pc.X, co(B.lt.a)), zscale(A.pc.Y, co(B.lt.b))), zscale(A.pc.W, co(B.lt.c))));
      }
      res = resultant(as_b(B.tau_poly), G);
    }
    if (res.empty()) return out;  // a common component: not a transversal crossing
    zprimitive(res);
    for (auto& r : all_roots(res)) out.push_back({r, A.pc.X, A.pc.W, "crossing of the two pieces", ""});
    return out;
  }
  // Crossing of two edge lines at algebraic parameters τ1 (A), τ2 (B): x = N/D with
  // D = a1 b2 - a2 b1, N = b1 c2 - b2 c1; the polynomial of x is Res_τ1(Q1, Res_τ2(Q2, D x - N))
  // (the inner resultant by reduction modulo the linear or quadratic Q2).
  std::vector<XCand> line_crossings(const Val& A, const Val& B) const {
    std::vector<XCand> out;
    const ZPoly& Q2 = B.tau_poly;
    const int dq = zdeg(Q2);
    if (dq < 1 || dq > 2) return out;
    const std::size_t k2 = std::max(B.lt.a.size(), std::max(B.lt.b.size(), B.lt.c.size()));
    std::vector<BPoly> G(k2);
    for (std::size_t i = 0; i < k2; ++i) {
      auto co = [&](const ZPoly& p) { return i < p.size() ? p[i] : mpz_class(0); };
      const ZPoly Di = zsub(zscale(A.lt.a, co(B.lt.b)), zscale(A.lt.b, co(B.lt.a)));
      const ZPoly Ni = zsub(zscale(A.lt.b, co(B.lt.c)), zscale(A.lt.c, co(B.lt.b)));
      const std::size_t k1 = std::max(Di.size(), Ni.size());
      BPoly g(k1);
      for (std::size_t j = 0; j < k1; ++j) {
        ZPoly z{j < Ni.size() ? mpz_class(-Ni[j]) : mpz_class(0), j < Di.size() ? Di[j] : mpz_class(0)};
        ztrim(z);
        g[j] = z;
      }
      btrim(g);
      G[i] = g;
    }
    while (!G.empty() && G.back().empty()) G.pop_back();
    while (static_cast<int>(G.size()) - 1 >= dq) {
      const std::size_t k = G.size() - 1;
      const BPoly top = G.back();
      for (auto& g : G) g = bscale(g, Q2.back());
      for (int j = 0; j <= dq; ++j)
        G[k - dq + j] = bsub(G[k - dq + j], bscale(top, Q2[j]));
      while (!G.empty() && G.back().empty()) G.pop_back();
    }
    BPoly R;
    const BPoly a0 = G.size() > 0 ? G[0] : BPoly{}, b0 = G.size() > 1 ? G[1] : BPoly{};
    if (dq == 1) R = a0;
    else
      R = bsub(bsub(bscale(bmul(a0, a0), Q2[2]), bscale(bmul(a0, b0), Q2[1])), bscale(bmul(b0, b0), mpz_class(-Q2[0])));
    if (R.empty()) return out;
    ZPoly res = resultant(as_b(A.tau_poly), R);
    if (res.empty()) return out;
    zprimitive(res);
    for (auto& r : all_roots(res)) out.push_back({r, ZPoly{mpz_class(0), mpz_class(1)}, ZPoly{mpz_class(1)}, "crossing of the two pieces", ""});
    return out;
  }
  mutable std::map<std::pair<std::size_t, std::size_t>, std::vector<Root>> vt_cache;
  // The roots inside the t-range of interval iv (the curves of an interval exist only there).
  std::vector<Root> in_interval(std::size_t iv, std::vector<Root> rs) const {
    std::vector<Root> out;
    for (auto& r : rs) {
      bool in = false;
      for (const auto& sg : segs) {
        if (sg.interval != iv) continue;
        std::optional<Root> lo = sg.lo, hi = sg.hi;
        if (lo && compare_roots(*lo, r) >= 0) continue;
        if (hi && compare_roots(r, *hi) >= 0) continue;
        in = true;
        break;
      }
      if (in) out.push_back(r);
    }
    return out;
  }
  std::vector<Root> vertical_tangents(std::size_t iv, std::size_t v) const {
    {
      std::lock_guard<std::mutex> lock(curve_mutex);
      auto it = vt_cache.find({iv, v});
      if (it != vt_cache.end()) return it->second;
    }
    const PCurve pc = vertex_curve(iv, v);
    auto rs = in_interval(iv, all_roots(zsub(zmul(zderiv(pc.X), pc.W), zmul(pc.X, zderiv(pc.W)))));
    std::lock_guard<std::mutex> lock(curve_mutex);
    return vt_cache.emplace(std::make_pair(iv, v), rs).first->second;
  }
  // Structural causes of a jump of K on the columns' walks: a vertex of P[θ] passing the column
  // at an event angle or at a vertical tangent of its trajectory, a vertex of P[α], an
  // equilibrium circle's extreme x (docs/convex.md, "Exact caging curve").
  void walk_candidates(const std::vector<std::size_t>& ivs, const std::vector<std::size_t>& evs,
                       const std::vector<ExactPoint2>& poly_alpha, std::vector<XCand>& out) const {
    for (std::size_t iv : ivs)
      for (std::size_t v = 0; v < n; ++v) {
        const PCurve pc = vertex_curve(iv, v);
        for (const auto& r : vertical_tangents(iv, v))
          out.push_back({r, pc.X, pc.W, "vertical tangent of vertex " + std::to_string(v) + " (" + iv_features(iv) + ")", ""});
      }
    for (std::size_t evi : evs) {
      const auto& ev = space.events()[evi];
      if (ev.angle.infinite) continue;
      for (std::size_t iv = 0; iv < space.intervals().size(); ++iv) {
        const auto& I = space.intervals()[iv];
        if (!I.defined || (I.from_event != evi && I.to_event != evi)) continue;
        for (std::size_t v = 0; v < n; ++v) {
          const PCurve pc = vertex_curve(iv, v);
          out.push_back({to_root(ev.angle), pc.X, pc.W, "vertex " + std::to_string(v) + " at event " + std::to_string(evi),
                         "ev" + std::to_string(evi) + ":v" + std::to_string(v)});
        }
      }
    }
    for (std::size_t v = 0; v < poly_alpha.size(); ++v) {
      const Exact& x = poly_alpha[v].x;
      out.push_back({exact_root(x), ZPoly{mpz_class(0), mpz_class(1)}, ZPoly{mpz_class(1)},
                     "vertex " + std::to_string(v) + " of P[alpha]", "alpha:" + x.get_str()});
    }
    for (std::size_t ci = 0; ci < curves.size(); ++ci) {
      const auto& cv = curves[ci];
      const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
      // (u - bx)^2 - r^2
      const ZPoly q = to_z(Poly{Exact(bx * bx - cv.radius_squared), Exact(-2 * bx), Exact(1)});
      for (auto& r : all_roots(q))
        out.push_back({r, ZPoly{mpz_class(0), mpz_class(1)}, ZPoly{mpz_class(1)},
                       "extreme x of " + wall_name(cv), "circle" + std::to_string(ci) + ":" + r.lo.get_str()});
    }
  }
  // Structural x-candidates for a jump of K next to piece A (docs/convex.md).
  void jump_candidates(const Val& A, const std::vector<std::size_t>& ivs, std::vector<XCand>& out) const {
    if (A.type == 0) {
      // vertical tangents
      const ZPoly vt = zsub(zmul(zderiv(A.pc.X), A.pc.W), zmul(A.pc.X, zderiv(A.pc.W)));
      auto rs = all_roots(vt);
      if (A.has_iv) rs = in_interval(A.iv, std::move(rs));
      for (auto& r : rs) out.push_back({r, A.pc.X, A.pc.W, "vertical tangent of " + A.key, ""});
    }
    if (A.kind == "two_finger_equilibrium") {
      const auto& cv = curves[A.idx];
      for (std::size_t p = 0; p < cv.pieces.size(); ++p)
        for (const auto* r : {&cv.pieces[p].from, &cv.pieces[p].to})
          if (!r->infinite)
            out.push_back({to_root(*r), A.pc.X, A.pc.W, "end of a piece of " + A.key,
                           "W" + std::to_string(A.idx) + ":" + r->describe()});
      // the equilibrium point crossing the upper chain of P[θ] (the wall switches on/off)
      for (std::size_t iv : ivs) {
        const auto& I = space.intervals()[iv];
        if (!I.defined) continue;
        for (std::size_t j : I.upper_edges) {
          const LineT L = edge_line(iv, j);
          // a X/W + b Y/W + c = 0 with the circle (X, Y, W) (W = 1 + t^2 up to scale)
          const ZPoly g = zadd(zadd(zmul(L.a, A.pc.X), zmul(L.b, A.pc.Y)), zmul(L.c, A.pc.W));
          for (auto& r : in_interval(iv, all_roots(g)))
            out.push_back({r, A.pc.X, A.pc.W, "equilibrium point meets edge " + std::to_string(j) + " of P[theta]", ""});
        }
      }
    }
    if (A.has_iv) {
      const auto& I = space.intervals()[A.iv];
      for (std::size_t evi : {I.from_event, I.to_event}) {
        const auto& ev = space.events()[evi];
        if (ev.angle.infinite) continue;
        for (std::size_t v = 0; v < n; ++v) {
          const PCurve pc = vertex_curve(A.iv, v);
          out.push_back({to_root(ev.angle), pc.X, pc.W,
                         "vertex " + std::to_string(v) + " at event " + std::to_string(evi),
                         "ev" + std::to_string(evi) + ":v" + std::to_string(v)});
        }
        if (A.kind == "three_finger_equilibrium")
          out.push_back({to_root(ev.angle), A.pc.X, A.pc.W, "end of the parameter range of " + A.key + " (event " + std::to_string(evi) + ")", ""});
      }
    }
  }
  static AlgebraicX to_algebraic(XCand& c) {
    AlgebraicX a;
    a.poly = zstrings(*c.u.p);
    a.u_lo = c.u.lo, a.u_hi = c.u.hi, a.u_exact = c.u.exact;
    a.xn = zstrings(c.xn), a.xd = zstrings(c.xd);
    Val v;
    v.t = c.u, v.yn = c.xn, v.yd = c.xd;
    IV e;
    // filter stage: narrow the parameter with floating-point enclosures (no exact Horner)
    for (int it = 0; it < 60; ++it) {
      DI f;
      if (!fenclose(v, f) || v.t.exact || f.hi - f.lo < 1e-12 * (1 + std::fabs(f.lo))) break;
      v.t.refine();
    }
    for (int it = 0; it < 60 && enclose(v, e); ++it) {
      if (v.t.exact || e.hi - e.lo < Exact(1, 1000000) * Exact(1, 1000000) * (1 + abs(e.lo))) break;
      v.t.refine();
    }
    a.u_lo = v.t.lo, a.u_hi = v.t.hi;
    a.lo = e.lo, a.hi = e.hi;
    a.approx = Exact((e.lo + e.hi) / 2).get_d();
    return a;
  }
  static AlgebraicX rational_x(const Exact& x) {
    AlgebraicX a;
    a.poly = zstrings(to_z(Poly{Exact(-x), Exact(1)}));
    a.u_lo = a.u_hi = x, a.u_exact = true;
    a.xn = {"0", "1"}, a.xd = {"1"};
    a.lo = a.hi = x, a.approx = x.get_d();
    return a;
  }
  // The unique break in (xl, xr) between the identified pieces A (left) and B (right), if the
  // candidates decide it.
  std::optional<ExactBreak> try_break(const Val& A, const Val& B, const Exact& xl, const Exact& xr,
                                      const std::vector<std::size_t>& ivs, const std::vector<std::size_t>& evs,
                                      const std::vector<ExactPoint2>& poly_alpha) const {
    auto unique_in = [&](std::vector<XCand>& cs, ExactBreak& br) -> int {
      std::vector<XCand*> in;
      for (auto& c : cs) {
        const int k = x_inside(c, xl, xr);
        if (k < 0) return -1;
        if (k == 0) continue;
        bool dup = false;
        for (auto* o : in)
          if (!c.tag.empty() && o->tag == c.tag) dup = true;
        if (!dup) in.push_back(&c);
      }
      if (in.size() != 1) return static_cast<int>(in.size());
      br.exact = true;
      br.how = in[0]->how;
      br.x = to_algebraic(*in[0]);
      return 1;
    };
    ExactBreak br;
    br.bracket_lo = xl, br.bracket_hi = xr;
    // crossing (K continuous there)
    std::vector<XCand> cr;
    if (A.type == 0) cr = crossings(A, B);
    else if (B.type == 0) cr = crossings(B, A);
    else cr = line_crossings(A, B);
    if (!cr.empty()) {
      const int k = unique_in(cr, br);
      if (k == 1) return br;
      if (k != 0) return std::nullopt;
    }
    // a jump of K
    std::vector<XCand> jc;
    jump_candidates(A, ivs, jc);
    jump_candidates(B, ivs, jc);
    walk_candidates(ivs, evs, poly_alpha, jc);
    const int k = unique_in(jc, br);
    if (k == 1) return br;
    return std::nullopt;
  }
  // ---- certified piece sequence (docs/convex.md, "Certified piece sequence") ----
  //
  // Claim. Let l < r be two exact columns with structures S_l, S_r (every candidate term of the
  // unpruned walks, the visited (interval, span edge) pairs, events and equilibrium circles).
  // Let A be the arc (curve + monotone branch) naming K at l, B the one at r, and
  //   P  = the structural points of S_l and S_r in (x_l, x_r): every x where the walk of S can
  //        change combinatorially (a root of a vertex / envelope / circle polynomial appears,
  //        vanishes, or crosses another or a sub-range end; the enclosure at α changes; an
  //        equilibrium wall switches on or off) — `structural` lists them;
  //   X_A = the crossings of arc A with the candidate curves of S_l (other curves and other
  //        arcs of A's own curve), X_B likewise for B and S_r, X_AB the crossings of A and B.
  // On [x_l, y) with y the first point of P ∪ X_A ∪ X_AB the walk keeps the structure S_l, so
  // K(x) = min over walls of max(h_i, M(θ_i)) is a fixed min/max of the same candidate terms,
  // each continuous in x (simple roots staying in their sub-ranges), and K is continuous (M is
  // the running maximum of the continuous U(x, ·); the first x-only wall θ_w(x) and the valid
  // equilibrium walls move continuously). At x_l the exact column separated every candidate
  // from A (ties throw), so K = A near x_l; if K left A at some x' < y, candidates B' ≠ A equal
  // to K would accumulate at x', so the curve of some B' passes through (x', A(x')): a point of
  // X_A (or X_AB), contradiction. Hence K = A on [x_l, y), and symmetrically K = B on (y', x_r]
  // with y' the last point of P ∪ X_B ∪ X_AB. So if A = B and P ∪ X_A ∪ X_B has at most one
  // point, K = A on all of [x_l, x_r] (except possibly at that one point, where K may jump and
  // come back: a single column, irrelevant for the region); if A ≠ B and the union has exactly
  // one point b, the break is b, exactly. Otherwise an exact column between the first two points
  // splits the gap. All tests are exact (enclosures of algebraic x, refinement, identical
  // representations deduplicated); anything undecided falls back to bisection and, at the depth
  // limit, to the uncertified search (the curve then says `sequence_certified = false`).
  //
  // Empty columns (ExactCurveOptions::lean_empty). Every term of the column formula is
  // max(h_i, M(θ_i)) >= M >= ∂P[α](x), so K >= ∂P[α] everywhere. Let the column x_l be empty
  // through the walk of direction d (its K_d = ∂P[α]: the first wall w of that walk whose term
  // is ∂P[α]). The structure S_l then keeps only that walk: its M-raising candidates (floor,
  // vertex passings, envelope critical points, event edges), w itself when w is a two-finger
  // equilibrium wall (and only w's circle for the circle points: extremes, piece ends, at
  // α = π, meeting a visited span edge), and the walk's spans, events and vertices at events.
  // The claim above applied to the walk of d alone: on [x_l, y) the walk of d keeps its
  // structure, so its term at w is a fixed max of these candidates (and h_w) and stays equal to
  // ∂P[α] until one of them crosses ∂P[α] (a point of X_F) or w itself disappears (its
  // circle's points, kept). Other walls of d (terms >= M >= ∂P[α]) and the whole walk of the
  // other direction can only add terms >= ∂P[α]: min(K_d, ·) = ∂P[α] = K. So K = ∂P[α] on
  // [x_l, y) with y the first special point of the lean S_l — the same conclusion the claim
  // draws from the full structure, from fewer special points.
  struct Cert {
    enum Kind { same, brk, split, fail } kind = fail;
    ExactBreak b;
    Exact m;
    std::vector<Exact> ms;  // split: a rational between every two consecutive special points
    std::string why;
  };
  static std::string ckey(const Val& v) { return v.key + "#" + std::to_string(v.idx); }
  mutable std::mutex cert_mutex;  // the certification caches below: one exact curve at a time
  mutable std::map<std::pair<std::string, std::string>, std::vector<XCand>> cross_cache;
  mutable std::map<std::string, std::vector<Root>> vt_roots_cache;
  const std::vector<Root>& vt_roots(const Val& A) const {
    const std::string k = ckey(A);
    auto it = vt_roots_cache.find(k);
    if (it != vt_roots_cache.end()) return it->second;
    const ZPoly vt = zsub(zmul(zderiv(A.pc.X), A.pc.W), zmul(A.pc.X, zderiv(A.pc.W)));
    return vt_roots_cache.emplace(k, all_roots(vt)).first->second;
  }
  // The open parameter range of the x-monotone branch of A through A.t (vertical tangents and,
  // for curves of one interval, the segment ends bound it; nullopt: ±∞).
  std::pair<std::optional<Root>, std::optional<Root>> branch(const Val& A) const {
    std::optional<Root> lo, hi;
    Root t = A.t;
    if (A.has_iv)
      for (const auto& sg : segs) {
        if (sg.interval != A.iv) continue;
        std::optional<Root> a = sg.lo, b = sg.hi;
        if (a && compare_roots(*a, t) >= 0) continue;
        if (b && compare_roots(t, *b) >= 0) continue;
        lo = a, hi = b;
        break;
      }
    for (Root r : vt_roots(A)) {
      const int c = compare_roots(r, t);
      if (c == 0) return {t, t};  // A.t at a vertical tangent: an empty branch
      if (c < 0 && (!lo || compare_roots(*lo, r) < 0)) lo = r;
      if (c > 0 && (!hi || compare_roots(r, *hi) < 0)) hi = r;
    }
    return {lo, hi};
  }
  static bool in_range(Root r, std::optional<Root> lo, std::optional<Root> hi) {
    if (lo && compare_roots(*lo, r) >= 0) return false;
    if (hi && compare_roots(r, *hi) >= 0) return false;
    return true;
  }
  bool same_arc(const Val& A, const Val& B) const {
    if (A.key != B.key) return false;
    if (A.type == 1 || A.kind == "two_finger_equilibrium") return true;  // lines; upper semicircle
    if (!(A.pc.X == B.pc.X && A.pc.Y == B.pc.Y && A.pc.W == B.pc.W)) return false;
    auto [lo, hi] = branch(A);
    return in_range(B.t, lo, hi);
  }
  // Self-crossings of a parametric curve: Res_t(F/(t - s), G/(t - s)) with
  // F = X(t)W(s) - X(s)W(t), G = Y(t)W(s) - Y(s)W(t) (both vanish at t = s).
  std::vector<XCand> self_crossings(const Val& A) const {
    auto build = [&](const ZPoly& P) {
      const std::size_t k = std::max(P.size(), A.pc.W.size());
      BPoly F;
      for (std::size_t i = 0; i < k; ++i) {
        const ZPoly pi = i < P.size() ? ZPoly{P[i]} : ZPoly{};
        const ZPoly wi = i < A.pc.W.size() ? ZPoly{A.pc.W[i]} : ZPoly{};
        auto tz = [](ZPoly p) { ztrim(p); return p; };
        F.push_back(zsub(zmul(tz(pi), A.pc.W), zmul(tz(wi), P)));
      }
      btrim(F);
      // synthetic division by (t - s): q_{i-1} = f_i + s q_i
      if (F.size() < 2) return BPoly{};
      BPoly Q(F.size() - 1);
      ZPoly carry;
      for (std::size_t i = F.size() - 1; i >= 1; --i) {
        carry = zadd(F[i], zmul(ZPoly{mpz_class(0), mpz_class(1)}, carry));
        Q[i - 1] = carry;
      }
      btrim(Q);
      return Q;
    };
    std::vector<XCand> out;
    const BPoly F = build(A.pc.X), G = build(A.pc.Y);
    if (F.empty() || G.empty()) return out;
    ZPoly res = resultant(F, G);
    if (res.empty()) {
      XCand bad;
      bad.how = "!degenerate";
      out.push_back(bad);
      return out;
    }
    zprimitive(res);
    for (auto& r : all_roots(res)) out.push_back({r, A.pc.X, A.pc.W, "self-crossing of " + A.key, ""});
    return out;
  }
  // The crossing points of A's curve with B's curve (cached; x via A when A is parametric).
  std::vector<XCand>& cross_pair(const Val& A, const Val& B) const {
    auto k = std::make_pair(ckey(A), ckey(B));
    auto it = cross_cache.find(k);
    if (it != cross_cache.end()) return it->second;
    std::vector<XCand> cr;
    const bool identical = A.type == 0 && B.type == 0 && A.pc.X == B.pc.X && A.pc.Y == B.pc.Y && A.pc.W == B.pc.W;
    if (A.key == B.key) cr = A.type == 0 ? self_crossings(A) : std::vector<XCand>{};
    else if (identical) {
      // one curve under two names (the same vertex or edge in two intervals with the same
      // touched edges, split by an event that changes nothing for it): equal values, no
      // crossing to find; the columns never hold both at once (that would be a tie)
    } else {
      if (A.type == 0) cr = crossings(A, B);
      else if (B.type == 0) cr = crossings(B, A);
      else cr = line_crossings(A, B);
      // crossings() returns nothing for a common component: not certifiable
      bool common = false;
      if (cr.empty()) {
        if (A.type == 0 || B.type == 0) {
          // distinguish "no crossing" from "identically zero resultant"
          common = resultant_vanishes(A, B);
        }
      }
      if (common) {
        XCand bad;
        bad.how = "!degenerate";
        cr.push_back(bad);
      }
    }
    return cross_cache.emplace(k, std::move(cr)).first->second;
  }
  bool resultant_vanishes(const Val& A0, const Val& B0) const {
    const Val& A = A0.type == 0 ? A0 : B0;
    const Val& B = A0.type == 0 ? B0 : A0;
    if (B.type == 0) {
      BPoly F, G;
      const std::size_t k = std::max(B.pc.X.size(), std::max(B.pc.Y.size(), B.pc.W.size()));
      for (std::size_t i = 0; i < k; ++i) {
        auto tz = [](ZPoly p) { ztrim(p); return p; };
        const ZPoly xb = tz(i < B.pc.X.size() ? ZPoly{B.pc.X[i]} : ZPoly{});
        const ZPoly yb = tz(i < B.pc.Y.size() ? ZPoly{B.pc.Y[i]} : ZPoly{});
        const ZPoly wb = tz(i < B.pc.W.size() ? ZPoly{B.pc.W[i]} : ZPoly{});
        F.push_back(zsub(zmul(xb, A.pc.W), zmul(wb, A.pc.X)));
        G.push_back(zsub(zmul(yb, A.pc.W), zmul(wb, A.pc.Y)));
      }
      return resultant(F, G).empty();
    }
    BPoly G;
    const std::size_t k = std::max(B.lt.a.size(), std::max(B.lt.b.size(), B.lt.c.size()));
    for (std::size_t i = 0; i < k; ++i) {
      auto co = [&](const ZPoly& p) { return i < p.size() ? p[i] : mpz_class(0); };
      G.push_back(zadd(zadd(zscale(A.pc.X, co(B.lt.a)), zscale(A.pc.Y, co(B.lt.b))), zscale(A.pc.W, co(B.lt.c))));
    }
    return resultant(as_b(B.tau_poly), G).empty();
  }
  // Crossings of arc A (the branch through A.t) with the candidate curves of S, x in (xl, xr).
  // Returns false when undecidable.
  bool cross_set(const Val& A, const Structure& S, const std::string& exclude, const Exact& xl, const Exact& xr,
                 std::vector<XCand>& out, int open_ends = 0) const {
    std::optional<Root> blo, bhi;
    const bool param = A.type == 0;
    if (param) std::tie(blo, bhi) = branch(A);
    std::vector<std::string> seen;
    for (const Val& B : S.inst) {
      if (!exclude.empty() && B.key == exclude) continue;
      if (B.key == A.key && (A.type == 1 || A.kind == "two_finger_equilibrium")) continue;
      const std::string kb = ckey(B);
      if (std::find(seen.begin(), seen.end(), kb) != seen.end()) continue;
      seen.push_back(kb);
      if (B.key == A.key) {
        // another root of A's own curve in S? (a different branch can cross A's)
        bool other = false;
        for (const Val& C : S.inst)
          if (C.key == A.key && !same_arc(A, C)) other = true;
        if (!other) continue;
      }
      for (XCand& c : cross_pair(A, B)) {  // by reference: refinements persist
        if (c.how == "!degenerate") return false;
        if (param && c.xn == A.pc.X && c.xd == A.pc.W && !in_range(c.u, blo, bhi)) continue;
        const int k = x_inside_strict(c, xl, xr, open_ends);
        if (k < 0) return false;
        if (k == 1) out.push_back(c);
      }
    }
    return true;
  }
  bool in_interval_root(std::size_t iv, Root r) const {
    for (const auto& sg : segs) {
      if (sg.interval != iv) continue;
      if (in_range(r, sg.lo, sg.hi)) return true;
    }
    return false;
  }
  bool has_infinity(std::size_t iv) const {
    for (const auto& sg : segs)
      if (sg.interval == iv && sg.next == Junction::infinity) return true;
    return false;
  }
  static std::optional<Exact> x_at_infinity(const PCurve& pc) {
    if (pc.W.empty()) return std::nullopt;
    const int dw = zdeg(pc.W), dx = zdeg(pc.X);
    if (dx > dw) return std::nullopt;
    if (dx < dw) return Exact(0);
    Exact r(pc.X.back(), pc.W.back());
    r.canonicalize();
    return r;
  }
  // The structural points of S in (xl, xr) (see the claim above). false: undecidable.
  bool structural(const Structure& S, const std::vector<ExactPoint2>& poly_alpha, const Exact& xl, const Exact& xr,
                  std::vector<XCand>& out, int open_ends = 0) const {
    if (!S.built) {
      S.built = true;
      S.buildable = build_structural(S, poly_alpha, S.cands);
    }
    if (!S.buildable) return false;
    for (XCand* px : S.cands) {
      XCand& x = *px;
      if (x.how == "!degenerate") return false;
      const int k = x_inside_strict(x, xl, xr, open_ends);
      if (k < 0) return false;
      if (k == 1) out.push_back(x);
    }
    return true;
  }
  // The structural candidates, in blocks cached per (interval, vertex), (interval, span edge),
  // circle, (circle, event) and (circle, interval, span edge): neighbouring columns share most
  // blocks, and the refinements of their roots persist in the cache.
  mutable std::map<std::string, std::vector<XCand>> sblocks;
  bool build_structural(const Structure& S, const std::vector<ExactPoint2>& poly_alpha, std::vector<XCand*>& c) const {
    const ZPoly ident{mpz_class(0), mpz_class(1)}, one{mpz_class(1)};
    auto blk = [&](const std::string& key, auto&& make) {
      auto it = sblocks.find(key);
      if (it == sblocks.end()) {
        std::vector<XCand> v;
        make(v);
        it = sblocks.emplace(key, std::move(v)).first;
      }
      for (auto& x : it->second) c.push_back(&x);
    };
    auto rational = [&](std::vector<XCand>& v, const Exact& x, const std::string& how) {
      v.push_back({exact_root(x), ident, one, how, "q:" + x.get_str()});
    };
    auto bad = [](std::vector<XCand>& v) {
      XCand b;
      b.how = "!degenerate";
      v.push_back(b);
    };
    // vertices of P[α]: the edge below the column at α, the enclosure at α
    S.own.clear();
    S.own.reserve(poly_alpha.size());  // depends on α: kept with the structure (no reallocation after)
    for (std::size_t i = 0; i < poly_alpha.size(); ++i) rational(S.own, poly_alpha[i].x, "vertex " + std::to_string(i) + " of P[alpha]");
    for (auto& x : S.own) c.push_back(&x);
    // span-edge end vertices per visited interval
    std::map<std::size_t, std::vector<std::size_t>> verts;
    for (auto [iv, j] : S.spans) verts[iv].push_back(j), verts[iv].push_back((j + 1) % n);
    for (auto& [iv, vs] : verts) {
      std::sort(vs.begin(), vs.end());
      vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    }
    for (auto& [iv0, vs] : verts) {
      const std::size_t iv = iv0;
      for (std::size_t vx : vs) {
        blk("V " + std::to_string(iv) + " " + std::to_string(vx), [&](std::vector<XCand>& v) {
          const PCurve pc = vertex_curve(iv, vx);
          // a passing appears / vanishes (vertical tangent of the vertex trajectory)
          for (const auto& r : vertical_tangents(iv, vx))
            v.push_back({r, pc.X, pc.W, "vertical tangent of vertex " + std::to_string(vx) + " (" + iv_features(iv) + ")", ""});
          // a passing crosses alpha = pi (segment ends at events: below, from the walk)
          if (has_infinity(iv))
            if (auto x = x_at_infinity(pc)) rational(v, *x, "vertex " + std::to_string(vx) + " at alpha = pi");
        });
      }
    }
    for (auto [iv, j] : S.spans) {
      blk("E " + std::to_string(iv) + " " + std::to_string(j), [&](std::vector<XCand>& v) {
        const PCurve ec = envelope_curve(iv, j);
        if (ec.W.empty()) return;
        Val tmp;
        tmp.pc = ec, tmp.key = "E " + std::to_string(iv) + " " + std::to_string(j), tmp.idx = j;
        for (const auto& r : in_interval(iv, vt_roots(tmp)))
          v.push_back({r, ec.X, ec.W, "vertical tangent of the envelope of edge " + std::to_string(j), ""});
        // the critical point of U enters / leaves the edge at one of its end vertices
        for (std::size_t vx : {j, (j + 1) % n}) {
          const PCurve vc = vertex_curve(iv, vx);
          ZPoly g = zsub(zmul(ec.X, vc.W), zmul(vc.X, ec.W));
          if (g.empty()) {
            bad(v);
            return;
          }
          for (const auto& r : in_interval(iv, all_roots(g)))
            v.push_back({r, vc.X, vc.W, "three-finger equilibrium at vertex " + std::to_string(vx), ""});
        }
        if (has_infinity(iv))
          if (auto x = x_at_infinity(ec)) rational(v, *x, "envelope of edge " + std::to_string(j) + " at alpha = pi");
      });
    }
    // a vertex passing or an envelope root crossing a segment end (an event): a passing near the
    // event θ_e has the vertex at the column's x there, so the vertex is an end of the span edge
    // at θ_e — the span the walk held at that junction — or the walk ended at that passing
    // before the junction; an envelope root of another span would first meet a vertex of it
    // (listed above). So only these pairs are structural.
    for (auto [iv, evi, vx] : S.ev_verts)
      blk("VE " + std::to_string(iv) + " " + std::to_string(evi) + " " + std::to_string(vx), [&, iv = iv, evi = evi, vx = vx](std::vector<XCand>& v) {
        const auto& ev = space.events()[evi];
        if (ev.angle.infinite) return;
        const PCurve pc = vertex_curve(iv, vx);
        v.push_back({to_root(ev.angle), pc.X, pc.W, "vertex " + std::to_string(vx) + " at event " + std::to_string(evi),
                     "ev" + std::to_string(evi) + ":v" + std::to_string(vx)});
      });
    for (auto [iv, evi, j] : S.ev_spans)
      blk("EE " + std::to_string(iv) + " " + std::to_string(evi) + " " + std::to_string(j), [&, iv = iv, evi = evi, j = j](std::vector<XCand>& v) {
        const auto& ev = space.events()[evi];
        const PCurve ec = envelope_curve(iv, j);
        if (ev.angle.infinite || ec.W.empty()) return;
        v.push_back({to_root(ev.angle), ec.X, ec.W, "envelope of edge " + std::to_string(j) + " at event " + std::to_string(evi), ""});
      });
    // equilibrium circles: extreme x (a root appears), piece ends, at alpha = pi, at visited
    // events, and where the equilibrium point meets the span edge (the wall switches on / off)
    auto extremes = [&](std::vector<XCand>& v, std::size_t ci) {
      const auto& cv = curves[ci];
      const Exact bx = cv.base_finger == 1 ? Exact(0) : d;
      const ZPoly q = to_z(Poly{Exact(bx * bx - cv.radius_squared), Exact(-2 * bx), Exact(1)});
      for (auto& r : all_roots(q)) v.push_back({r, ident, one, "extreme x of " + wall_name(cv), ""});
    };
    if (!S.lean) {
      blk("extremes", [&](std::vector<XCand>& v) {
        for (std::size_t ci = 0; ci < curves.size(); ++ci) extremes(v, ci);
      });
    } else {
      // lean empty column: only the deciding wall's circle matters (a new root of another
      // circle is a wall with term >= ∂P[α], see "Empty columns" at `Cert`)
      for (std::size_t ci : S.circles) blk("X " + std::to_string(ci), [&](std::vector<XCand>& v) { extremes(v, ci); });
    }
    for (std::size_t ci : S.circles) {
      const auto& cv = curves[ci];
      const PCurve pc = circle_curve(ci);
      blk("W " + std::to_string(ci), [&](std::vector<XCand>& v) {
        for (const auto& p : cv.pieces)
          for (const auto* r : {&p.from, &p.to})
            if (!r->infinite) v.push_back({to_root(*r), pc.X, pc.W, "end of a piece of " + wall_name(cv), ""});
        if (auto x = x_at_infinity(pc)) rational(v, *x, wall_name(cv) + " at alpha = pi");
      });
      // (an equilibrium wall crossing an event is not structural: the walk keeps its span edge
      // across events, P[θ] is continuous there, and the pieces of the curve end at the events
      // where its validity changes — those piece ends are listed above)
      for (auto [iv, j] : S.spans)
        blk("WS " + std::to_string(ci) + " " + std::to_string(iv) + " " + std::to_string(j), [&](std::vector<XCand>& v) {
          const LineT Lj = edge_line(iv, j);
          const ZPoly g = zadd(zadd(zmul(Lj.a, pc.X), zmul(Lj.b, pc.Y)), zmul(Lj.c, pc.W));
          if (g.empty()) {
            bad(v);
            return;
          }
          for (auto& r : in_interval(iv, all_roots(g)))
            v.push_back({r, pc.X, pc.W, "equilibrium point meets edge " + std::to_string(j) + " of P[theta]", ""});
        });
    }
    return true;
  }
  static IV xenc(XCand& c) {
    Val v;
    v.t = c.u, v.yn = c.xn, v.yd = c.xd;
    IV e;
    if (!enclose(v, e)) return {Exact(0), Exact(-1)};
    c.u = v.t;
    return e;
  }
  static bool same_repr(const XCand& a, const XCand& b) {
    if (a.xn != b.xn || a.xd != b.xd) return false;
    if (!(a.u.p && b.u.p) || !(*a.u.p == *b.u.p)) return false;
    if (a.u.exact && b.u.exact) return a.u.lo == b.u.lo;
    return !(a.u.hi < b.u.lo || b.u.hi < a.u.lo) && !(a.u.exact != b.u.exact);
  }
  // The polynomial of x = xn(u)/xd(u): Res_u(p(u), xd(u) X - xn(u)).
  static ZPoly x_poly(const XCand& c) {
    BPoly G;
    const std::size_t k = std::max(c.xn.size(), c.xd.size());
    for (std::size_t i = 0; i < k; ++i) {
      ZPoly z{i < c.xn.size() ? mpz_class(-c.xn[i]) : mpz_class(0), i < c.xd.size() ? c.xd[i] : mpz_class(0)};
      ztrim(z);
      G.push_back(z);
    }
    ZPoly r = resultant(as_b(*c.u.p), G);
    if (!r.empty()) zprimitive(r);
    return r;
  }
  static int roots_closed(const ZPoly& p, const Exact& lo, const Exact& hi) {
    if (lo == hi) return zsign(p, lo) == 0 ? 1 : 0;
    return Sturm(p).count_open(lo, hi) + (zsign(p, lo) == 0) + (zsign(p, hi) == 0);
  }
  // Two special points at exactly the same x (different representations)? Exact: x_a is the
  // only root of its polynomial in its enclosure, likewise x_b; equal iff the gcd of the two
  // polynomials has a root in the intersection of the enclosures.
  static bool x_same(XCand a, XCand b) {
    auto rational_x = [](const XCand& c) {
      Exact num = 0, den = 0;
      for (std::size_t i = c.xn.size(); i-- > 0;) num = num * c.u.lo + Exact(c.xn[i]);
      for (std::size_t i = c.xd.size(); i-- > 0;) den = den * c.u.lo + Exact(c.xd[i]);
      return std::optional<Exact>(sgn(den) == 0 ? std::optional<Exact>() : std::optional<Exact>(num / den));
    };
    if (a.u.exact) {
      auto v = rational_x(a);
      return v && x_equals(b, *v);
    }
    if (b.u.exact) {
      auto v = rational_x(b);
      return v && x_equals(a, *v);
    }
    ZPoly pa = x_poly(a), pb = x_poly(b);
    if (zdeg(pa) < 1 || zdeg(pb) < 1) return false;
    const ZPoly g = zgcd(pa, pb);
    if (zdeg(g) < 1) return false;
    pa = *prepare(pa).first, pb = *prepare(pb).first;
    IV ea{}, eb{};
    for (int it = 0; it < 400; ++it) {
      ea = xenc(a), eb = xenc(b);
      if (ea.lo > ea.hi || eb.lo > eb.hi) return false;
      if (roots_closed(pa, ea.lo, ea.hi) == 1 && roots_closed(pb, eb.lo, eb.hi) == 1) break;
      if (it == 399) return false;
      a.u.refine(), b.u.refine();
    }
    const Exact lo = std::max(ea.lo, eb.lo), hi = std::min(ea.hi, eb.hi);
    if (lo > hi) return false;
    return roots_closed(*prepare(g).first, lo, hi) > 0;
  }
  // Sort and deduplicate special points; false when two cannot be separated or identified.
  static bool distinct_sorted(std::vector<XCand>& q, std::vector<IV>& enc) {
    // identical representations first
    std::vector<XCand> u;
    for (auto& c : q) {
      bool dup = false;
      for (auto& o : u) {
        if (!c.tag.empty() && c.tag == o.tag) dup = true;
        else if (same_repr(c, o)) {
          Root a = c.u, b = o.u;
          if (compare_roots(a, b) == 0) dup = true;
        }
        if (dup) break;
      }
      if (!dup) u.push_back(c);
    }
    q = u;
    // filter stage: refine until the floating-point enclosures separate (an exact enclosure is
    // contained in the floating-point one of the same parameter interval, so one exact round
    // then confirms the order); overlaps that doubles cannot resolve go to the exact rounds
    for (int round = 0; g_filter.on && round < 60; ++round) {
      std::vector<std::pair<DI, std::size_t>> fe;
      bool all = true;
      for (std::size_t i = 0; i < q.size() && all; ++i) {
        Val v;
        v.t = q[i].u, v.yn = q[i].xn, v.yd = q[i].xd;
        DI e;
        all = fenclose(v, e);
        fe.push_back({e, i});
      }
      if (!all) break;
      std::sort(fe.begin(), fe.end(), [](const auto& a, const auto& b) { return a.first.lo < b.first.lo; });
      bool ok = true, progress = false;
      for (std::size_t i = 0; i + 1 < fe.size(); ++i)
        if (!(fe[i].first.hi < fe[i + 1].first.lo)) {
          ok = false;
          for (std::size_t k : {fe[i].second, fe[i + 1].second})
            if (!fnarrow(q[k].u)) q[k].u.refine(), progress = true;
        }
      if (ok || !progress) break;
    }
    for (int round = 0; round < 200; ++round) {
      enc.clear();
      for (auto& c : q) {
        IV e = xenc(c);
        if (e.lo > e.hi) return false;
        enc.push_back(e);
      }
      std::vector<std::size_t> idx(q.size());
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
      std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return enc[a].lo < enc[b].lo; });
      std::vector<XCand> q2;
      std::vector<IV> e2;
      for (auto i : idx) q2.push_back(q[i]), e2.push_back(enc[i]);
      q = q2, enc = e2;
      bool ok = true;
      for (std::size_t i = 0; i + 1 < q.size(); ++i)
        if (!(enc[i].hi < enc[i + 1].lo)) {
          ok = false;
          // after some refinement, test exact equality (then one of the two is dropped)
          if ((round >= 24 || (q[i].u.exact && q[i + 1].u.exact)) && x_same(q[i], q[i + 1])) {
            q.erase(q.begin() + static_cast<long>(i) + 1);
            break;
          }
          if (q[i].u.exact && q[i + 1].u.exact) return false;
          q[i].u.refine();
          q[i + 1].u.refine();
        }
      if (ok) return true;
    }
    return false;
  }
  // An end gap (xmin, x0] (left, open_ends = 1) or [x0, xmax) (right, 2) of P[α]'s x-range: K = A
  // on it when no special point of S lies inside (the claim above, from one side only);
  // otherwise `split` at an exact column beyond the special points towards the range end.
  Cert analyze_end(const Val& A, const Structure& S, const Exact& xl, const Exact& xr, int open_ends,
                   const std::vector<ExactPoint2>& poly_alpha) const {
    Cert out;
    std::vector<XCand> q;
    if (!structural(S, poly_alpha, xl, xr, q, open_ends) || !cross_set(A, S, "", xl, xr, q, open_ends)) {
      out.why = "a special point at an end of the x-range not decided";
      return out;
    }
    std::vector<IV> enc;
    if (!distinct_sorted(q, enc)) {
      out.why = "two special points not separated";
      return out;
    }
    if (q.empty()) {
      out.kind = Cert::same;
      return out;
    }
    out.kind = Cert::split;
    out.m = open_ends == 1 ? (xl + std::max(xl, enc.front().lo)) / 2 : (std::min(xr, enc.back().hi) + xr) / 2;
    return out;
  }
  Cert analyze(const Val& A, const Structure& Sl, const Exact& xl, const Val& B, const Structure& Sr,
               const Exact& xr, const std::vector<ExactPoint2>& poly_alpha) const {
    Cert out;
    std::vector<XCand> q;
    if (!structural(Sl, poly_alpha, xl, xr, q) || !structural(Sr, poly_alpha, xl, xr, q)) {
      out.why = "a structural point not separated from the gap ends";
      return out;
    }
    const bool same = same_arc(A, B);
    if (same) {
      if (!cross_set(A, Sl, "", xl, xr, q) || !cross_set(B, Sr, "", xl, xr, q)) {
        out.why = "a crossing not decided";
        return out;
      }
    } else {
      // A and B both exclude the other's key; their own crossing is added once
      if (!cross_set(A, Sl, B.key, xl, xr, q) || !cross_set(B, Sr, A.key, xl, xr, q)) {
        out.why = "a crossing not decided";
        return out;
      }
      if (A.key != B.key) {
        std::optional<Root> blo, bhi;
        if (A.type == 0) std::tie(blo, bhi) = branch(A);
        for (XCand& c : cross_pair(A, B)) {
          if (c.how == "!degenerate") {
            out.why = "the two pieces share a component";
            return out;
          }
          if (A.type == 0 && c.xn == A.pc.X && c.xd == A.pc.W && !in_range(c.u, blo, bhi)) continue;
          const int k = x_inside_strict(c, xl, xr);
          if (k < 0) {
            out.why = "a crossing not decided";
            return out;
          }
          if (k == 1) q.push_back(c);
        }
      }
    }
    std::vector<IV> enc;
    if (!distinct_sorted(q, enc)) {
      out.why = "two special points not separated";
      return out;
    }
    if (same && q.size() <= 1) {
      out.kind = Cert::same;
      return out;
    }
    if (!same && q.size() == 1) {
      out.kind = Cert::brk;
      out.b.exact = true;
      out.b.how = q[0].how;
      out.b.x = to_algebraic(q[0]);
      out.b.bracket_lo = xl, out.b.bracket_hi = xr;
      return out;
    }
    if (q.size() >= 2) {
      out.kind = Cert::split;
      out.m = (enc[0].hi + enc[1].lo) / 2;
      for (std::size_t i = 0; i + 1 < q.size(); ++i) out.ms.push_back((enc[i].hi + enc[i + 1].lo) / 2);
      return out;
    }
    out.why = "different pieces without a special point between them";
    return out;
  }

  // ---- C(q) for a non-canonical placement q (Theorem 6.3.4, Lemmas 6.3.1, 6.3.2) ----
  //
  // C(q) = { c ∈ C(q') : (q, c) vertically encloses P[q] } (q' the canonical placement of q).
  // For fixed q the enclosure of `vertical_enclosure` changes only across: the upper chain of
  // P[q] (c vertically above P[q]), the verticals at the vertices of P[q] (the edge below c, its
  // triangularity with the base fingers' edges, the x-range), and the boundaries of the open
  // cones {c : [b_i, c] meets int P[q]} — lines through b_i and a tangent vertex of P[q]
  // (a convex P: the segment meets the interior iff c is strictly inside the cone of P seen
  // from b_i, c being above P). C(q') changes across K(q') and ∂P[q']. So over an x-cell
  // between consecutive points of B = {breaks of K, vertices of P[q] and P[q'], crossings of
  // any two of these curves (K pieces × lines and edges: resultants; lines × lines: rational)}
  // no two curves cross, their vertical order is constant, and membership is constant in each
  // slot between consecutive curves: one exact test per slot at a rational sample decides
  // the whole slot. Cells with equal descriptions are merged. Vertical boundary segments of
  // C(q) are the cell ends where the description changes.
  struct ClipCurve {
    int type = 0;              // 0: K piece, 1: rational line a x + b y + c = 0 (b != 0)
    std::size_t piece = 0;     // type 0
    Exact a, b, c;             // type 1
    std::string kind, features;
  };
  static Exact line_y(const ClipCurve& L, const Exact& x) { return -(L.a * x + L.c) / L.b; }
  static Val line_as_val(const ClipCurve& L) {
    Val v;
    v.type = 1;
    auto zc = [](const Exact& e, const mpz_class& s) { ZPoly z{mpz_class(e.get_num() * (s / e.get_den()))}; ztrim(z); return z; };
    mpz_class s = 1;
    for (const Exact* e : {&L.a, &L.b, &L.c}) mpz_lcm(s.get_mpz_t(), s.get_mpz_t(), e->get_den_mpz_t());
    v.lt = {zc(L.a, s), zc(L.b, s), zc(L.c, s)};
    v.tau_poly = ZPoly{mpz_class(0), mpz_class(1)};
    v.key = "L " + L.a.get_str() + " " + L.b.get_str() + " " + L.c.get_str();
    return v;
  }
  static XCand xcand_of(const AlgebraicX& a) {
    XCand c;
    auto z = [](const std::vector<std::string>& s) {
      ZPoly p;
      for (const auto& t : s) p.push_back(mpz_class(t));
      ztrim(p);
      return p;
    };
    const ZPoly p = z(a.poly);
    if (a.u_exact) c.u = exact_root(a.u_lo);
    else {
      auto [pp, st] = prepare(p);
      c.u.p = pp, c.u.st = st, c.u.lo = a.u_lo, c.u.hi = a.u_hi, c.u.slo = zsign(*pp, a.u_lo);
    }
    c.xn = z(a.xn), c.xd = z(a.xd);
    c.how = "break of K(q')";
    return c;
  }
  template <class PR>
  void clip(ExactCagingCurve& out, const std::vector<PR>& pcs, const Orientation& o, const Located& L,
            const ExactPlacement& q, const std::vector<ExactPoint2>& cpv) const {
    const Polygon& P = space.polygon();
    std::vector<ExactPoint2> w;
    for (const auto& v : P.vertices()) w.push_back(q.apply(v));
    const std::size_t m = w.size();
    std::vector<ClipCurve> curves_c;
    // upper-chain edges of P[q] and P[q'] (CCW: running leftwards)
    auto add_edges = [&](const std::vector<ExactPoint2>& poly, const std::string& what) {
      for (std::size_t j = 0; j < poly.size(); ++j) {
        const auto& A = poly[j];
        const auto& B = poly[(j + 1) % poly.size()];
        if (!(B.x < A.x)) continue;
        ClipCurve cc;
        cc.type = 1, cc.a = B.y - A.y, cc.b = A.x - B.x, cc.c = -(cc.a * A.x + cc.b * A.y);
        cc.kind = what, cc.features = "edge " + std::to_string(j);
        curves_c.push_back(cc);
      }
    };
    add_edges(w, "boundary_of_P_q");
    add_edges(cpv, "boundary_of_P_canonical");
    // cone boundaries from b1, b2: lines through b_i and a tangent vertex of P[q]
    for (int bi = 1; bi <= 2; ++bi) {
      const ExactPoint2 b{bi == 1 ? Exact(0) : d, Exact(0)};
      for (std::size_t v = 0; v < m; ++v) {
        const auto& V = w[v];
        if (V == b) continue;
        const int s1 = orient_sign(b, V, w[(v + m - 1) % m]), s2 = orient_sign(b, V, w[(v + 1) % m]);
        if (s1 * s2 < 0) continue;  // not a tangent vertex
        ClipCurve cc;
        cc.type = 1, cc.a = V.y - b.y, cc.b = b.x - V.x, cc.c = -(cc.a * b.x + cc.b * b.y);
        if (sgn(cc.b) == 0) continue;  // a vertical cone boundary: at a vertex x (a break already)
        cc.kind = "enclosure_line";
        cc.features = "b" + std::to_string(bi) + " - vertex " + std::to_string(v) + " of P[q] (Lemma 6.3.1)";
        bool dup = false;
        for (const auto& o2 : curves_c)
          if (o2.type == 1 && o2.a * cc.b == cc.a * o2.b && o2.c * cc.b == cc.c * o2.b) dup = true;
        if (!dup) curves_c.push_back(cc);
      }
    }
    // the x-range: the canonical placement's (C(q') lies over it)
    Exact xmin = cpv[0].x, xmax = xmin;
    for (const auto& v : cpv) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
    std::vector<XCand> pts;
    const ZPoly ident{mpz_class(0), mpz_class(1)}, one{mpz_class(1)};
    auto rational = [&](const Exact& x, const std::string& how) {
      if (x > xmin && x < xmax) pts.push_back({exact_root(x), ident, one, how, "q:" + x.get_str()});
    };
    for (std::size_t i = 1; i + 1 < out.breaks.size(); ++i) {
      if (!out.breaks[i].exact) throw InputError(InputErrorCode::unsupported, "C(q): a break of K(q') is not exact");
      pts.push_back(xcand_of(out.breaks[i].x));
    }
    for (const auto& v : w) rational(v.x, "vertex of P[q]");
    for (const auto& v : cpv) rational(v.x, "vertex of P[q']");
    for (std::size_t i = 0; i < curves_c.size(); ++i)
      for (std::size_t j = i + 1; j < curves_c.size(); ++j) {
        const auto& A = curves_c[i];
        const auto& B = curves_c[j];
        const Exact den = A.a * B.b - B.a * A.b;
        if (sgn(den) == 0) continue;
        rational((A.b * B.c - B.b * A.c) / den, "crossing of " + A.kind + " and " + B.kind);
      }
    for (std::size_t pi = 0; pi < pcs.size(); ++pi) {
      const Val& K = pcs[pi].rep.c.v;
      if (K.key == "F") continue;  // ∂P[q'] itself: its crossings are those of the edges
      const Exact plo = out.breaks[pi].x.lo, phi = out.breaks[pi + 1].x.hi;
      for (const auto& cc : curves_c) {
        if (cc.kind == "boundary_of_P_canonical") continue;  // K >= ∂P[q']: meets it only at breaks
        const Val Lv = line_as_val(cc);
        std::vector<XCand> cr = K.type == 0 ? crossings(K, Lv) : line_crossings(K, Lv);
        for (auto& c : cr) {
          const int k = x_inside(c, plo, phi);
          if (k < 0) throw InputError(InputErrorCode::unsupported, "C(q): a crossing of K(q') with an enclosure line not decided");
          if (k == 1) c.how = "crossing of K(q') with " + cc.kind, pts.push_back(c);
        }
      }
    }
    std::vector<IV> enc;
    if (!distinct_sorted(pts, enc)) throw InputError(InputErrorCode::unsupported, "C(q): two break points not separated");
    // cells
    struct Run {
      std::string bottom, top;
      int bot_i = -1, top_i = -1;  // index into the curve list at the sample (-1: K)
    };
    std::vector<Exact> cuts_lo{xmin}, cuts_hi{xmin};
    for (auto& e : enc) cuts_lo.push_back(e.lo), cuts_hi.push_back(e.hi);
    cuts_lo.push_back(xmax), cuts_hi.push_back(xmax);
    std::vector<AlgebraicX> bx{rational_x(xmin)};
    for (auto& c : pts) bx.push_back(to_algebraic(c));
    bx.push_back(rational_x(xmax));
    const Exact cs = o.cos(), sn = o.sin();
    (void)cs, (void)sn;
    for (std::size_t k = 0; k + 1 < cuts_lo.size(); ++k) {
      const Exact xs = (cuts_hi[k] + cuts_lo[k + 1]) / 2;
      ExactRegionCell cell;
      cell.from = bx[k], cell.to = bx[k + 1];
      // the K piece over xs
      std::size_t pi = 0;
      while (pi + 1 < pcs.size() && !(xs < out.breaks[pi + 1].x.lo)) ++pi;
      ColumnEval ce = column(o, L, xs);
      if (ce.v.key != pcs[pi].rep.c.v.key)
        throw InputError(InputErrorCode::unsupported, "C(q): the column at a cell sample does not name the piece of K(q') (sequence not certified?)");
      // vertical order at xs: K (enclosure) and the rational curves defined over xs
      struct V {
        Exact lo, hi;
        std::string name;
        int id;  // -1: K (or ∂P[q'] on an empty column), else the curve index
      };
      std::vector<V> vals;
      {
        Val kv = ce.v;
        IV e;
        for (int it = 0; it < 4000; ++it) {
          if (!enclose(kv, e)) throw std::logic_error("C(q): enclosure failed");
          bool sep = true;
          for (const auto& cc : curves_c) {
            const Exact y = line_y(cc, xs);
            if (!(y < e.lo || y > e.hi)) sep = false;
          }
          if (sep || kv.t.exact) break;
          kv.t.refine();
        }
        vals.push_back({e.lo, e.hi, ce.empty ? std::string("boundary_of_P_canonical") : "caging_curve piece " + std::to_string(pi) + " (" + pcs[pi].rep.c.v.kind + ")", -1});
      }
      auto over = [&](const std::vector<ExactPoint2>& poly, const ClipCurve& cc) {
        // the edge's own x-range contains xs?
        for (std::size_t j = 0; j < poly.size(); ++j) {
          const auto& A = poly[j];
          const auto& B = poly[(j + 1) % poly.size()];
          if (!(B.x < A.x)) continue;
          if (cc.features == "edge " + std::to_string(j)) return B.x < xs && xs < A.x;
        }
        return false;
      };
      for (std::size_t ci = 0; ci < curves_c.size(); ++ci) {
        const auto& cc = curves_c[ci];
        if (cc.kind == "boundary_of_P_q" && !over(w, cc)) continue;
        if (cc.kind == "boundary_of_P_canonical" && !over(cpv, cc)) continue;
        const Exact y = line_y(cc, xs);
        vals.push_back({y, y, cc.kind + ": " + cc.features, static_cast<int>(ci)});
      }
      std::sort(vals.begin(), vals.end(), [](const V& a, const V& b) { return a.lo < b.lo; });
      // slots: below the lowest, between consecutive, above the highest (membership bounded by K)
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      bool in = false;
      std::size_t run_bottom = 0;
      for (std::size_t s = 0; s + 1 < vals.size(); ++s) {
        if (!(vals[s].hi < vals[s + 1].lo)) continue;  // equal rational values: no slot
        const Exact ys = (vals[s].hi + vals[s + 1].lo) / 2;
        const ExactPoint2 c{xs, ys};
        bool member = false;
        // below K (K enclosure above ys), above ∂P[q'], enclosing at q, outside P[q]
        member = !ce.empty && kbelow(ce, ys) && upper_of(cpv, xs) < ys && !inside_poly(w, c) &&
                 vertical_enclosure(P, q, d, c).encloses;
        if (member && !in) in = true, run_bottom = s;
        if (!member && in) in = false, runs.push_back({run_bottom, s});
      }
      if (in) runs.push_back({run_bottom, vals.size() - 1});
      // drawing (doubles): the bounding curves at evenly spaced x over the cell
      const double xa = cell.from.approx, xb = cell.to.approx;
      auto yd = [&](int id, double x) {
        if (id < 0) return ce.empty ? upper_double(out.polygon, x) : draw_y(pcs[pi], x, out.polygon);
        const auto& cc = curves_c[static_cast<std::size_t>(id)];
        return -(cc.a.get_d() * x + cc.c.get_d()) / cc.b.get_d();
      };
      for (auto& r : runs) {
        ExactRegionRun rr;
        rr.bottom = vals[r.first].name, rr.top = vals[r.second].name;
        for (int k2 = 0; k2 <= 8; ++k2) {
          const double x = xa + (xb - xa) * k2 / 8.0;
          rr.bottom_polyline.push_back({x, yd(vals[r.first].id, x)});
          rr.top_polyline.push_back({x, yd(vals[r.second].id, x)});
        }
        cell.runs.push_back(std::move(rr));
      }
      out.region.push_back(std::move(cell));
    }
    // merge neighbouring cells with the same description; the area (doubles, reports only)
    std::vector<ExactRegionCell> merged;
    auto same_desc = [](const ExactRegionCell& a, const ExactRegionCell& b) {
      if (a.runs.size() != b.runs.size()) return false;
      for (std::size_t i = 0; i < a.runs.size(); ++i)
        if (a.runs[i].bottom != b.runs[i].bottom || a.runs[i].top != b.runs[i].top) return false;
      return true;
    };
    out.region_area = 0;
    for (auto& c : out.region) {
      for (const auto& r : c.runs)
        for (std::size_t i = 1; i < r.top_polyline.size(); ++i) {
          const double h0 = r.top_polyline[i - 1].y - r.bottom_polyline[i - 1].y;
          const double h1 = r.top_polyline[i].y - r.bottom_polyline[i].y;
          out.region_area += 0.5 * (std::max(h0, 0.0) + std::max(h1, 0.0)) * (r.top_polyline[i].x - r.top_polyline[i - 1].x);
        }
      if (!merged.empty() && same_desc(merged.back(), c)) {
        merged.back().to = c.to;
        for (std::size_t i = 0; i < c.runs.size(); ++i) {
          auto& mr = merged.back().runs[i];
          mr.bottom_polyline.insert(mr.bottom_polyline.end(), c.runs[i].bottom_polyline.begin() + 1, c.runs[i].bottom_polyline.end());
          mr.top_polyline.insert(mr.top_polyline.end(), c.runs[i].top_polyline.begin() + 1, c.runs[i].top_polyline.end());
        }
      } else {
        merged.push_back(c);
      }
    }
    out.region = std::move(merged);
    out.clipped = true;
    for (const auto& v : w) out.polygon_q.push_back({to_double(v.x), to_double(v.y)});
  }
  // K above ys at the column? (ys strictly between the rational curves; K separated from them)
  static bool kbelow(const ColumnEval& ce, const Exact& ys) {
    Val kv = ce.v;
    for (int it = 0; it < 4000; ++it) {
      IV e;
      if (!enclose(kv, e)) break;
      if (ys < e.lo) return true;
      if (ys > e.hi) return false;
      if (kv.t.exact) return false;
      kv.t.refine();
    }
    throw InputError(InputErrorCode::unsupported, "C(q): K at a sample not separated");
  }
  static Exact upper_of(const std::vector<ExactPoint2>& poly, const Exact& x) {
    std::optional<Exact> best;
    for (std::size_t j = 0; j < poly.size(); ++j) {
      const auto& a = poly[j];
      const auto& b = poly[(j + 1) % poly.size()];
      if (a.x == b.x || x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
      const Exact y = a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
      if (!best || y > *best) best = y;
    }
    return best ? *best : Exact(0);
  }
  static bool inside_poly(const std::vector<ExactPoint2>& w, const ExactPoint2& c) {
    for (std::size_t j = 0; j < w.size(); ++j)
      if (orient_sign(w[j], w[(j + 1) % w.size()], c) <= 0) return false;
    return true;
  }
  static int orient_sign(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c) {
    return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }

  // ---- Interval certificate of an empty gap (ExactCurveOptions::interval_empty) ----
  //
  // Claim. Let x_a < x_b be exact columns that are both empty (K = ∂P[α]) over the same edge e
  // of P[α] (so [x_a, x_b] lies inside e's x-range: the upper chain is concave and e is one
  // of its edges), and L(x) the line of e at α. Suppose for one direction dir: the walk's
  // segments from α up to the first event junction into an interval where P[θ] does not exist
  // (the critical-angle wall, section 6.3.3) avoid θ = π, and for every θ in that range except
  // α itself, every point of P[θ] with x ∈ [x_a, x_b] lies strictly below L. Then K = ∂P[α]
  // on all of [x_a, x_b].
  // Proof. Fix x in the gap. Along dir, U(x, θ) < L(x) = U(x, α) wherever the column meets
  // P[θ], so M(θ) = U(x, α) on the whole range. The walk meets its first x-only wall (a vertex
  // passing with the column leaving the x-range or a non-triangular edge, a triangular border
  // at an event) or at the latest the critical angle inside the range, and that wall's term is
  // M = ∂P[α](x) (docs/convex.md, the column formula). Every term is >= M >= ∂P[α](x), so
  // K(x) = ∂P[α](x). No structure of the walk is used: only the polygon P[θ] itself.
  // The test, on boxes T of t = tan(θ/2) (each segment's t-range widened to its roots'
  // isolating intervals; the interval's polynomials there include the true ones): the maximum
  // of g = y − L(x) over P[θ] ∩ strip is attained at a vertex of that clipped convex polygon —
  // a vertex of P[θ] inside the strip or a crossing of an edge with x = x_a or x = x_b. So it
  // suffices that for every edge that may meet the strip, each end vertex that may lie in the
  // strip has g < 0 and each possible crossing with x = x_a, x_b has height below L there
  // (the edge's line a(t) x + b(t) y + c(t) = 0 evaluated in intervals). Near α (the box
  // starting at t0) e itself has g = 0 at t0: there e's end vertices must stay strictly
  // outside the strip on both sides (then e spans it and is the upper chain over it, being
  // an upper edge of a convex polygon that cannot turn vertical), and its heights at x_a, x_b
  // are h(t) = (t − t0) Q(t) / b(t) with Q = N / (t − t0) exactly (N(t0) = 0): the sign of
  // Q / b over the box decides. Boxes that fail are bisected (budget `boxes`). All
  // enclosures are the rounded-outward doubles of docs/numeric-model.md; exact rationals
  // enter widened by one ulp; an enclosure that cannot be formed refuses (then the exact
  // columns of `analyze` certify the gap as before).
  static DI di_div(const DI& a, const DI& b) {
    const double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
    return {dn(std::min(std::min(q1, q2), std::min(q3, q4))), upw(std::max(std::max(q1, q2), std::max(q3, q4)))};
  }
  static DI di_neg(const DI& a) { return {-a.hi, -a.lo}; }
  static DI di_wide(const Exact& q) {
    const DI v = di_of(q);
    return {dn(v.lo), upw(v.hi)};
  }
  static bool di_eval0(const ZPoly& p, const DI& t, DI& out) {
    long sc = 0;
    return di_eval(p, t, out, sc) && sc == 0 && finite(out);
  }
  // The polynomials of one interval with their coefficients converted once (enclosures).
  using DPoly = std::vector<DI>;
  struct IvDI {
    bool ok = true;
    std::vector<DPoly> X, Y, W, A, B, C;  // vertex curves, edge lines
  };
  mutable std::map<std::size_t, IvDI> ivdi_cache;
  static DPoly dpoly(const ZPoly& p, bool& ok) {
    DPoly d;
    if (di_scale(p) != 0) ok = false;
    for (const auto& c : p) {
      d.push_back(di_of(c));
      if (!finite(d.back())) ok = false;
    }
    return d;
  }
  static bool deval(const DPoly& p, const DI& t, DI& out) {
    if (p.empty()) {
      out = {0, 0};
      return true;
    }
    DI v = p.back();
    for (std::size_t i = p.size() - 1; i-- > 0;) v = di_add(di_mul(v, t), p[i]);
    out = v;
    return finite(v);
  }
  const IvDI& ivdi(std::size_t iv) const {
    auto it = ivdi_cache.find(iv);
    if (it != ivdi_cache.end()) return it->second;
    IvDI r;
    for (std::size_t v = 0; v < n; ++v) {
      const PCurve pc = vertex_curve(iv, v);
      r.X.push_back(dpoly(pc.X, r.ok)), r.Y.push_back(dpoly(pc.Y, r.ok)), r.W.push_back(dpoly(pc.W, r.ok));
      const LineT lj = edge_line(iv, v);
      r.A.push_back(dpoly(lj.a, r.ok)), r.B.push_back(dpoly(lj.b, r.ok)), r.C.push_back(dpoly(lj.c, r.ok));
    }
    return ivdi_cache.emplace(iv, std::move(r)).first->second;
  }
  static Exact qeval(const ZPoly& p, const Exact& t) {
    Exact v = 0;
    for (std::size_t i = p.size(); i-- > 0;) v = v * t + Exact(p[i]);
    return v;
  }
  bool empty_gap(const Located& Lc, const Exact& t0, const Exact& xa, const Exact& xb, std::size_t e,
                 std::size_t budget, int first_dir) const {
    if (Lc.inf_after || !(xa < xb)) return false;
    const LineT le = edge_line(Lc.k, e);
    const Exact A0 = qeval(le.a, t0), B0 = qeval(le.b, t0), C0 = qeval(le.c, t0);
    if (sgn(B0) == 0) return false;
    const Exact slope = -A0 / B0, icpt = -C0 / B0;
    const Exact La = slope * xa + icpt, Lb = slope * xb + icpt;
    // Q = N / (t − t0), N(t) = −(a(t) x + c(t)) − L(x) b(t), for x = x_a, x_b
    auto near_poly = [&](const Exact& x, const Exact& Lx, ZPoly& Q) {
      const std::size_t k = std::max(le.a.size(), std::max(le.b.size(), le.c.size()));
      auto co = [](const ZPoly& p, std::size_t i) { return i < p.size() ? Exact(p[i]) : Exact(0); };
      Poly N(k);
      for (std::size_t i = 0; i < k; ++i) N[i] = -(co(le.a, i) * x + co(le.c, i)) - Lx * co(le.b, i);
      if (N.size() < 2) return false;
      Poly q(N.size() - 1);
      Exact carry = 0;
      for (std::size_t i = N.size(); i-- > 1;) carry = N[i] + carry * t0, q[i - 1] = carry;
      if (sgn(N[0] + carry * t0) != 0) return false;  // N(t0) = 0 by construction
      Q = to_z(q);
      return !Q.empty();
    };
    ZPoly Qa, Qb;
    if (!near_poly(xa, La, Qa) || !near_poly(xb, Lb, Qb)) return false;
    const DI da = di_wide(xa), db = di_wide(xb), dLa = di_wide(La), dLb = di_wide(Lb);
    const DI ds = di_wide(slope), dc = di_wide(icpt);
    std::size_t used = 0;
    bool violated = false;  // a box proved a point of P[θ] above L over the strip
    // one box [tl, th] of interval iv; near: the box starts at t0 (α) in direction dir
    // signs of Q_a, Q_b and b over a box (scaled Horner: a positive scale keeps the sign)
    auto sign_over = [](const ZPoly& p, const DI& t) {
      DI v;
      long sc = 0;
      if (!di_eval(p, t, v, sc) || !finite(v)) return 0;
      return v.lo > 0 ? 1 : (v.hi < 0 ? -1 : 0);
    };
    // edges of interval iv that may meet the strip over the whole segment box (a sub-box can
    // only meet fewer: its enclosures are contained in the segment's)
    std::vector<char> emask(n, 1), vmask(n, 1);
    auto box_ok = [&](std::size_t iv, const Exact& tl, const Exact& th, bool near, int dir) {
      const DI t{di_of(tl).lo, di_of(th).hi};
      if (!finite(t)) return false;
      const IvDI& P = ivdi(iv);
      if (!P.ok) return false;
      std::vector<DI> xv(n), gv(n);
      for (std::size_t v = 0; v < n; ++v) {
        if (!vmask[v]) continue;
        DI X, Y, W;
        if (!deval(P.X[v], t, X) || !deval(P.Y[v], t, Y) || !deval(P.W[v], t, W)) return false;
        if (!(W.lo > 0 || W.hi < 0)) return false;
        xv[v] = di_div(X, W);
        const DI y = di_div(Y, W);
        gv[v] = di_add(y, di_neg(di_add(di_mul(ds, xv[v]), dc)));
        if (!finite(xv[v]) || !finite(gv[v])) return false;
      }
      auto in_strip = [&](std::size_t v) { return xv[v].hi >= da.lo && xv[v].lo <= db.hi; };
      // edge e of the interval at α: its heights at x_a, x_b are (t − t0) Q(t) / b(t) (exact
      // factorization), decided by signs when the box lies on one side of t0
      const int side_t0 = !(tl < t0) ? 1 : (!(th > t0) ? -1 : 0);
      for (std::size_t j = 0; j < n; ++j) {
        if (!emask[j]) continue;
        const std::size_t j2 = (j + 1) % n;
        const double lo = std::min(xv[j].lo, xv[j2].lo), hi = std::max(xv[j].hi, xv[j2].hi);
        if (hi < da.lo || lo > db.hi) continue;  // the edge does not meet the strip
        const bool floor_edge = iv == Lc.k && j == e && side_t0 != 0;
        if (near && j == e) {
          // at t0 itself e's end vertices lie on L: they must stay outside the strip, on both
          // sides (e then spans the strip)
          if (in_strip(j) || in_strip(j2)) return false;
          if (!((xv[j].hi < da.lo && xv[j2].lo > db.hi) || (xv[j2].hi < da.lo && xv[j].lo > db.hi))) return false;
        } else {
          for (std::size_t v : {j, j2})
            if (in_strip(v) && !(gv[v].hi < 0)) {
              // a vertex surely inside the strip and surely above L: the test cannot succeed
              if (xv[v].lo > da.hi && xv[v].hi < db.lo && gv[v].lo > 0) violated = true;
              return false;
            }
        }
        if (floor_edge) {
          const int sb = sign_over(le.b, t);
          for (int side = 0; side < 2; ++side) {
            const DI& xs = side == 0 ? da : db;
            if (hi < xs.lo || lo > xs.hi) continue;
            const int sq = sign_over(side == 0 ? Qa : Qb, t);
            if (sb == 0 || sq == 0) return false;
            if (side_t0 * sq * sb > 0) {
              // the height is surely above L there (when the edge surely crosses)
              const bool crosses = (xv[j].hi < xs.lo && xv[j2].lo > xs.hi) || (xv[j2].hi < xs.lo && xv[j].lo > xs.hi);
              if (crosses) violated = true;
              return false;
            }
          }
          continue;
        }
        if (near && j == e) return false;  // (not reached: the near box lies in the interval at α)
        for (int side = 0; side < 2; ++side) {
          const DI& xs = side == 0 ? da : db;
          if (hi < xs.lo || lo > xs.hi) continue;  // no crossing with this vertical
          DI A, B, C;
          if (!deval(P.A[j], t, A) || !deval(P.B[j], t, B) || !deval(P.C[j], t, C)) return false;
          if (!(B.lo > 0 || B.hi < 0)) return false;
          const DI y = di_neg(di_div(di_add(di_mul(A, xs), C), B));
          if (!finite(y) || !(y.hi < (side == 0 ? dLa : dLb).lo)) {
            const bool crosses = (xv[j].hi < xs.lo && xv[j2].lo > xs.hi) || (xv[j2].hi < xs.lo && xv[j].lo > xs.hi);
            if (finite(y) && crosses && y.lo > (side == 0 ? dLa : dLb).hi) violated = true;
            return false;
          }
        }
      }
      return true;
    };
    auto range_ok = [&](std::size_t iv, const Exact& lo, const Exact& hi, bool near_lo, bool near_hi, int dir) {
      struct Box {
        Exact lo, hi;
        bool nl, nh;
        int depth;
      };
      std::vector<Box> st{{lo, hi, near_lo, near_hi, 0}};
      used = 0;  // the budget is per segment
      // the masks from the segment box: every vertex, then only the edges that may meet the
      // strip there and their end vertices (a refused enclosure keeps everything)
      std::fill(emask.begin(), emask.end(), 1), std::fill(vmask.begin(), vmask.end(), 1);
      {
        const DI t{di_of(lo).lo, di_of(hi).hi};
        const IvDI& P = ivdi(iv);
        std::vector<DI> xv(n);
        bool all = finite(t) && P.ok;
        for (std::size_t v = 0; v < n && all; ++v) {
          DI X, W;
          all = deval(P.X[v], t, X) && deval(P.W[v], t, W) && (W.lo > 0 || W.hi < 0);
          if (all) xv[v] = di_div(X, W), all = finite(xv[v]);
        }
        if (all) {
          std::fill(vmask.begin(), vmask.end(), 0);
          for (std::size_t j = 0; j < n; ++j) {
            const std::size_t j2 = (j + 1) % n;
            const double elo = std::min(xv[j].lo, xv[j2].lo), ehi = std::max(xv[j].hi, xv[j2].hi);
            emask[j] = !(ehi < da.lo || elo > db.hi);
            if (emask[j]) vmask[j] = vmask[j2] = 1;
          }
        }
      }
      while (!st.empty()) {
        Box b = st.back();
        st.pop_back();
        if (++used > budget) return false;
        if (box_ok(iv, b.lo, b.hi, b.nl || b.nh, dir)) continue;
        if (violated || b.depth >= 30) return false;
        const Exact mid = (b.lo + b.hi) / 2;
        st.push_back({b.lo, mid, b.nl, false, b.depth + 1});
        st.push_back({mid, b.hi, false, b.nh, b.depth + 1});
      }
      return true;
    };
    const std::size_t m = segs.size();
    const Root t0r = exact_root(t0);
    for (int dir : {first_dir, -first_dir}) {
      violated = false;
      std::size_t s = Lc.s0;
      bool first = true, ok = true, done = false;
      for (std::size_t laps = 0; laps <= m && ok && !done; ++laps) {
        auto [start, end, last] = lap_range(s, Lc.s0, first, dir, t0r, false);
        if (!start || !end || last) {
          ok = false;
          break;
        }
        const Exact lo = std::min(start->lo, end->lo), hi = std::max(start->hi, end->hi);
        const bool nl = first && dir > 0, nh = first && dir < 0;
        if (!range_ok(segs[s].interval, lo, hi, nl, nh, dir)) {
          ok = false;
          break;
        }
        const std::size_t ns = dir > 0 ? (s + 1) % m : (s + m - 1) % m;
        const Seg& jseg = dir > 0 ? segs[s] : segs[ns];
        if (jseg.next == Junction::infinity) {
          ok = false;
          break;
        }
        if (!space.intervals()[segs[ns].interval].defined) done = true;
        s = ns, first = false;
      }
      if (ok && done) return true;
    }
    return false;
  }

  // ---- assembly: samples, bisection, breaks, pieces ----
  struct Sample {
    Exact x;
    ColumnEval c;
    std::shared_ptr<Structure> st;  // certification only
  };
  ExactCagingCurve exact_curve(const Orientation& o, const ExactCurveOptions& opt,
                               const ExactPlacement* clip_q = nullptr) const {
    std::lock_guard<std::mutex> cert_lock(cert_mutex);
    // the filters of docs/numeric-model.md on or off for this computation (restored on exit)
    struct FilterGuard {
      FilterState saved = g_filter;
      explicit FilterGuard(bool on) { g_filter = FilterState{on, 0, 0}; }
      ~FilterGuard() { g_filter = saved; }
    } filter_guard(opt.filters);
    ExactCagingCurve result = exact_curve_run(o, opt, clip_q);
    result.filter_decided = g_filter.decided;
    result.filter_fallbacks = g_filter.fallback;
    return result;
  }
  ExactCagingCurve exact_curve_run(const Orientation& o, const ExactCurveOptions& opt,
                                   const ExactPlacement* clip_q) const {
    const auto cp = canonical_placement(space.polygon(), d, o);
    if (!cp) throw InputError(InputErrorCode::bad_parameter, "P[alpha] does not exist at this orientation (base diameter < d)");
    const Located L = locate(o);
    ExactCagingCurve out;
    for (const auto& v : cp->vertices) out.polygon.push_back({to_double(v.x), to_double(v.y)});
    Exact xmin = cp->vertices[0].x, xmax = xmin;
    for (const auto& v : cp->vertices) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
    const std::size_t N = std::max<std::size_t>(opt.samples, 2);
    std::vector<Sample> smp;
    auto eval = [&](const Exact& x) {
      ++out.column_walks;
      const auto t0 = std::chrono::steady_clock::now();
      auto c = column(o, L, x);
      out.seconds_columns += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return c;
    };
    // an exact column with its structure (unpruned walks) for the certification
    auto evals = [&](const Exact& x) {
      ++out.column_walks;
      const auto t0 = std::chrono::steady_clock::now();
      Sample sm;
      sm.x = x;
      sm.st = std::make_shared<Structure>();
      sm.st->lean_empty = opt.lean_empty;
      sm.c = column(o, L, x, opt.certify ? sm.st.get() : nullptr);
      out.seconds_columns += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return sm;
    };
    // samples slightly off the regular grid (a symmetric polygon puts special points at
    // simple fractions of its x-range; a sample exactly at one cannot be certified)
    for (std::size_t i = 0; i < N; ++i) {
      const Exact x = xmin + (xmax - xmin) * (Exact(2 * static_cast<long>(i) + 1, 2 * static_cast<long>(N)) +
                                              Exact(1, 7919 * static_cast<long>(N)));
      smp.push_back(evals(x));
    }
    // pieces: (representative sample, x-range by breaks)
    struct PieceRec {
      Sample rep;
      std::vector<Sample> pts;
    };
    std::vector<PieceRec> pcs;
    std::vector<ExactBreak> brk;
    ExactBreak first;
    first.exact = true, first.how = "x-range end", first.x = rational_x(xmin);
    first.bracket_lo = first.bracket_hi = xmin;
    brk.push_back(first);
    // the left end (xmin, smp[0]]: prepend exact columns until the end gap is certified
    if (opt.certify) {
      std::vector<Sample> chain{smp[0]};
      for (int depth = 0;; ++depth) {
        const Sample& c0 = chain.front();
        const auto tb = std::chrono::steady_clock::now();
        Cert a = analyze_end(c0.c.v, *c0.st, xmin, c0.x, 1, cp->vertices);
        out.seconds_certify += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
        if (a.kind == Cert::same) {
          ++out.certified_gaps;
          break;
        }
        const Exact xm = a.kind == Cert::split ? a.m : (xmin + c0.x) / 2;
        if (depth >= opt.certify_depth || !(xm > xmin && xm < c0.x)) {
          if (a.why.empty()) a.why = "still special points after " + std::to_string(depth) + " exact columns at the end";
          ++out.uncertified_gaps;
          if (out.uncertified_why.empty()) out.uncertified_why = a.why;
          break;
        }
        chain.insert(chain.begin(), evals(xm));
      }
      smp.insert(smp.begin(), chain.begin(), chain.end() - 1);
    }
    pcs.push_back({smp[0], {smp[0]}});
    // resolve the piece sequence between two differently identified samples
    std::function<void(const Sample&, const Sample&, int)> resolve;
    // The certified search (see `analyze`): between l and r either K is one arc, or one exact
    // break, or an exact column between the first two special points splits the gap.
    std::function<void(const Sample&, const Sample&, int)> certify = [&](const Sample& l, const Sample& r, int depth) {
      const bool same_key = l.c.v.key == r.c.v.key;
      if (!opt.certify) {
        if (same_key) pcs.back().pts.push_back(r);
        else resolve(l, r, 0);
        return;
      }
      const auto tb = std::chrono::steady_clock::now();
      // both columns empty over one edge of P[α]: the interval certificate (`empty_gap`) needs
      // no exact column inside the gap
      if (opt.interval_empty && l.c.v.key == "F" && r.c.v.key == "F" && l.c.v.idx == r.c.v.idx &&
          empty_gap(L, o.t, l.x, r.x, l.c.v.idx, opt.interval_boxes, l.st && l.st->lean_dir != 0 ? l.st->lean_dir : 1)) {
        out.seconds_certify += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
        ++out.certified_gaps, ++out.interval_gaps;
        pcs.back().pts.push_back(r);
        return;
      }
      Cert a = analyze(l.c.v, *l.st, l.x, r.c.v, *r.st, r.x, cp->vertices);
      out.seconds_certify += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
      if (a.kind == Cert::same) {
        ++out.certified_gaps;
        pcs.back().pts.push_back(r);
        return;
      }
      if (a.kind == Cert::brk) {
        ++out.certified_gaps;
        brk.push_back(a.b);
        pcs.push_back({r, {r}});
        return;
      }
      Exact xm = a.kind == Cert::split ? a.m : (l.x + r.x) / 2 + (r.x - l.x) / 997;
      if (depth >= opt.certify_depth || !(xm > l.x && xm < r.x)) {
        // not certified: the sampled search decides this gap (sequence_certified = false)
        ++out.uncertified_gaps;
        if (a.why.empty()) a.why = "still special points after " + std::to_string(depth) + " exact columns in the gap";
        if (out.uncertified_why.empty()) out.uncertified_why = a.why;
        if (same_key) pcs.back().pts.push_back(r);
        else resolve(l, r, 0);
        return;
      }
      if (a.kind == Cert::split && out.column_walks < opt.certify_columns) {
        // exact columns between all consecutive special points: each new gap holds one point
        // of the current lists (the new columns' structures may add more)
        Sample prev = l;
        for (const Exact& x : a.ms) {
          if (!(x > prev.x && x < r.x)) continue;
          Sample m = evals(x);
          certify(prev, m, depth + 1);
          prev = m;
        }
        certify(prev, r, depth + 1);
        return;
      }
      Sample m = evals(xm);
      certify(l, m, depth + 1);
      certify(m, r, depth + 1);
    };
    resolve = [&](const Sample& l, const Sample& r, int depth) {
      if (l.c.v.key == r.c.v.key) {
        pcs.back().pts.push_back(r);
        return;
      }
      std::vector<std::size_t> ivs = l.c.ivs, evs = l.c.evs;
      ivs.insert(ivs.end(), r.c.ivs.begin(), r.c.ivs.end());
      evs.insert(evs.end(), r.c.evs.begin(), r.c.evs.end());
      for (auto* v : {&ivs, &evs}) {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
      }
      const auto tb = std::chrono::steady_clock::now();
      auto b = try_break(l.c.v, r.c.v, l.x, r.x, ivs, evs, cp->vertices);
      out.seconds_breaks += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
      if (b) {
        // Check: exactly identified columns just left and right of the break must be l's and r's
        // pieces (otherwise another piece lies in between: split there and continue).
        const Exact pl = b->x.lo - (b->x.lo - l.x) / 1048576, pr = b->x.hi + (r.x - b->x.hi) / 1048576;
        Sample sl{pl, eval(pl), nullptr}, sr{pr, eval(pr), nullptr};
        if (sl.c.v.key == l.c.v.key && sr.c.v.key == r.c.v.key) {
          pcs.back().pts.push_back(sl);
          brk.push_back(*b);
          pcs.push_back({r, {sr, r}});
          return;
        }
        if (depth < opt.max_depth) {
          const Sample& m = sl.c.v.key != l.c.v.key ? sl : sr;
          resolve(l, m, depth + 1);
          resolve(m, r, depth + 1);
          return;
        }
      }
      if (depth >= opt.max_depth) {
        ExactBreak b;
        b.exact = false;
        b.how = "unsupported: the break between " + l.c.v.key + " and " + r.c.v.key +
                " is only bracketed (no unique crossing or structural candidate found)";
        b.bracket_lo = l.x, b.bracket_hi = r.x;
        b.x.lo = l.x, b.x.hi = r.x, b.x.approx = Exact((l.x + r.x) / 2).get_d();
        brk.push_back(b);
        out.exact = false;
        pcs.push_back({r, {r}});
        return;
      }
      const Exact xm = (l.x + r.x) / 2;
      Sample m{xm, eval(xm), nullptr};
      if (m.c.v.key == l.c.v.key) {
        pcs.back().pts.push_back(m);
        resolve(m, r, depth + 1);
      } else if (m.c.v.key == r.c.v.key) {
        resolve(l, m, depth + 1);
        pcs.back().pts.push_back(m);
      } else {
        resolve(l, m, depth + 1);
        resolve(m, r, depth + 1);
      }
    };
    // the ends of P[α]'s x-range: K = ∂P[α] there (empty columns next to the vertices); the
    // first and last gaps are certified like the others from exact columns at the ends' sides
    for (std::size_t i = 1; i < smp.size(); ++i) {
      certify(smp[i - 1], smp[i], 0);
      if (pcs.back().pts.back().x != smp[i].x) pcs.back().pts.push_back(smp[i]);
    }
    // the right end [smp.back(), xmax)
    if (opt.certify) {
      Sample c0 = smp.back();
      for (int depth = 0;; ++depth) {
        const auto tb = std::chrono::steady_clock::now();
        Cert a = analyze_end(c0.c.v, *c0.st, c0.x, xmax, 2, cp->vertices);
        out.seconds_certify += std::chrono::duration<double>(std::chrono::steady_clock::now() - tb).count();
        if (a.kind == Cert::same) {
          ++out.certified_gaps;
          break;
        }
        const Exact xm = a.kind == Cert::split ? a.m : (c0.x + xmax) / 2;
        if (depth >= opt.certify_depth || !(xm > c0.x && xm < xmax)) {
          if (a.why.empty()) a.why = "still special points after " + std::to_string(depth) + " exact columns at the end";
          ++out.uncertified_gaps;
          if (out.uncertified_why.empty()) out.uncertified_why = a.why;
          break;
        }
        Sample m = evals(xm);
        certify(c0, m, 0);
        if (pcs.back().pts.back().x != m.x) pcs.back().pts.push_back(m);
        c0 = m;
      }
    }
    out.sequence_certified = opt.certify && out.uncertified_gaps == 0;
    if (!out.sequence_certified) out.exact = false;
    ExactBreak last;
    last.exact = true, last.how = "x-range end", last.x = rational_x(xmax);
    last.bracket_lo = last.bracket_hi = xmax;
    brk.push_back(last);
    out.breaks = brk;
    // pieces with drawing polylines (doubles)
    for (std::size_t i = 0; i < pcs.size(); ++i) {
      auto& pr = pcs[i];
      std::sort(pr.pts.begin(), pr.pts.end(), [](const Sample& a, const Sample& b) { return a.x < b.x; });
      ExactPiece p;
      Val& v = pr.rep.c.v;
      p.kind = v.kind;
      p.features = v.features;
      p.wall = pr.rep.c.wall;
      if (v.type == 0) p.px = zstrings(v.pc.X), p.py = zstrings(v.pc.Y), p.pw = zstrings(v.pc.W);
      else if (v.key != "F") {
        p.px = zstrings(v.lt.a), p.py = zstrings(v.lt.b), p.pw = zstrings(v.lt.c);
        p.event = space.events()[v.ev].angle.describe();
      }
      const double xa = brk[i].x.approx, xb = brk[i + 1].x.approx;
      // drawing: the curve at evenly spaced x, Newton from the nearest identified sample
      const std::size_t K = std::max<std::size_t>(opt.polyline_points, 2);
      for (std::size_t q = 0; q <= K; ++q) {
        const double x = xa + (xb - xa) * static_cast<double>(q) / static_cast<double>(K);
        p.polyline.push_back({x, draw_y(pr, x, out.polygon)});
      }
      out.pieces.push_back(std::move(p));
    }
    // area of C(α) (reports only): trapezoids between ∂P[α] and K
    for (std::size_t i = 0; i < out.pieces.size(); ++i) {
      const auto& pl = out.pieces[i].polyline;
      if (out.pieces[i].kind == "empty") continue;
      for (std::size_t q = 1; q < pl.size(); ++q) {
        const double h0 = pl[q - 1].y - upper_double(out.polygon, pl[q - 1].x);
        const double h1 = pl[q].y - upper_double(out.polygon, pl[q].x);
        out.area += 0.5 * (std::max(h0, 0.0) + std::max(h1, 0.0)) * (pl[q].x - pl[q - 1].x);
      }
    }
    if (clip_q) clip(out, pcs, o, L, *clip_q, cp->vertices);
    return out;
  }
  static double upper_double(const std::vector<Point2>& w, double x) {
    double best = -1e300;
    for (std::size_t j = 0; j < w.size(); ++j) {
      const auto& a = w[j];
      const auto& b = w[(j + 1) % w.size()];
      if (a.x == b.x) continue;
      if (x < std::min(a.x, b.x) - 1e-12 || x > std::max(a.x, b.x) + 1e-12) continue;
      best = std::max(best, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
    }
    return best;
  }
  static double zeval_d(const ZPoly& p, double t) {
    double v = 0;
    for (std::size_t i = p.size(); i-- > 0;) v = v * t + p[i].get_d();
    return v;
  }
  template <class PR>
  double draw_y(PR& pr, double x, const std::vector<Point2>& poly) const {
    const Val& v = pr.rep.c.v;
    if (v.key == "F") return upper_double(poly, x);
    if (v.type == 1) {
      const double t = to_double((v.t.lo + v.t.hi) / 2);
      return -(zeval_d(v.lt.c, t) + zeval_d(v.lt.a, t) * x) / zeval_d(v.lt.b, t);
    }
    // nearest sample's parameter as the Newton seed
    const Sample* best = &pr.pts[0];
    for (const auto& s : pr.pts)
      if (std::fabs(to_double(s.x) - x) < std::fabs(to_double(best->x) - x)) best = &s;
    double t = to_double((best->c.v.t.lo + best->c.v.t.hi) / 2);
    const ZPoly dX = zderiv(v.pc.X), dW = zderiv(v.pc.W);
    for (int it = 0; it < 60; ++it) {
      const double f = zeval_d(v.pc.X, t) - x * zeval_d(v.pc.W, t);
      const double fp = zeval_d(dX, t) - x * zeval_d(dW, t);
      if (fp == 0 || !std::isfinite(fp)) break;
      const double step = f / fp;
      t -= step;
      if (std::fabs(step) < 1e-15 * (1 + std::fabs(t))) break;
    }
    return zeval_d(v.pc.Y, t) / zeval_d(v.pc.W, t);
  }
};

namespace {

std::vector<ExactPoint2> placed(const Polygon& P, const ExactPlacement& q) {
  std::vector<ExactPoint2> w;
  for (const auto& v : P.vertices()) w.push_back(q.apply(v));
  return w;
}

bool strictly_inside(const std::vector<ExactPoint2>& w, const ExactPoint2& c) {
  const std::size_t n = w.size();
  for (std::size_t j = 0; j < n; ++j) {
    const auto& a = w[j];
    const auto& b = w[(j + 1) % n];
    if (sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) <= 0) return false;
  }
  return true;
}

// Upper boundary of the convex polygon w at x (x strictly inside its x-range).
Exact upper_at(const std::vector<ExactPoint2>& w, const Exact& x) {
  std::optional<Exact> best;
  const std::size_t n = w.size();
  for (std::size_t j = 0; j < n; ++j) {
    const auto& a = w[j];
    const auto& b = w[(j + 1) % n];
    if (a.x == b.x) continue;
    if (x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
    const Exact y = a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    if (!best || y > *best) best = y;
  }
  return best ? *best : Exact(0);
}

}  // namespace

CagingSolver::CagingSolver(const Polygon& polygon, double d, const CagingCurveOptions& options)
    : impl_(std::make_unique<Impl>(polygon, d, options)) {}
CagingSolver::~CagingSolver() = default;
CagingSolver::CagingSolver(CagingSolver&&) noexcept = default;
CagingSolver& CagingSolver::operator=(CagingSolver&&) noexcept = default;

const CanonicalSpace& CagingSolver::space() const { return impl_->space; }
const std::vector<std::string>& CagingSolver::skipped() const { return impl_->skipped; }

CanonicalDecision CagingSolver::decide_canonical(const Orientation& o, const ExactPoint2& c) const {
  return impl_->decide_canonical(o, c);
}

ExactCagingCurve CagingSolver::exact_caging_curve(const Orientation& o, const ExactCurveOptions& options) const {
  ExactCagingCurve k = impl_->exact_curve(o, options);
  k.model = "K(alpha) of the canonical placement P[alpha] (thesis frame); C(alpha) lies between "
            "the boundary of P[alpha] and K (Lemma 6.2.10)";
  return k;
}

CagingSolver::ColumnTop CagingSolver::column_top(const Orientation& o, const Exact& x, const Exact& width) const {
  const auto L = impl_->locate(o);
  auto c = impl_->column(o, L, x);
  ColumnTop t;
  t.empty = c.empty;
  t.kind = c.v.kind, t.key = c.v.key, t.features = c.v.features, t.wall = c.wall;
  IV e;
  for (int it = 0; it < 4000; ++it) {
    if (!Impl::enclose(c.v, e)) throw std::logic_error("caging curve: column enclosure failed");
    if (c.v.t.exact || e.hi - e.lo < width) break;
    c.v.t.refine();
  }
  t.y_lo = e.lo, t.y_hi = e.hi;
  return t;
}

namespace {

Orientation orientation_of(const ExactPlacement& q) {
  if (q.cos == Exact(-1)) return Orientation::pi();
  return Orientation::from_t(Exact(q.sin / (1 + q.cos)));
}

// Section 6.1: the thesis frame has the lower base line of P[q] above the x-axis; otherwise the
// base fingers are renamed, i.e. the scene is turned by pi about (d/2, 0). Returns false when
// the base line family meets the x-axis (then C(q) is empty or the fingers are inside).
bool normalize(const Polygon& P, const Exact& d, ExactPlacement& q, bool& flipped) {
  flipped = false;
  const BaseDiameter bd = base_diameter(P, orientation_of(q));
  const Exact lo = bd.lower_y + q.translation.y, up = bd.upper_y + q.translation.y;
  if (sgn(lo) > 0) return true;
  if (sgn(up) < 0) {
    flipped = true;
    ExactPlacement r;
    r.cos = -q.cos;
    r.sin = -q.sin;
    r.translation = {Exact(d - q.translation.x), Exact(-q.translation.y)};
    q = r;
    return true;
  }
  return false;
}

}  // namespace

CanonicalDecision CagingSolver::decide(const ExactPlacement& q_in, const ExactPoint2& c_in) const {
  const Polygon& P = impl_->space.polygon();
  const Exact& d = impl_->d;
  const auto w0 = placed(P, q_in);
  if (strictly_inside(w0, ExactPoint2{Exact(0), Exact(0)}) || strictly_inside(w0, ExactPoint2{d, Exact(0)}))
    throw InputError(InputErrorCode::bad_finger, "a base finger lies inside P[q]");
  CanonicalDecision out;
  if (strictly_inside(w0, c_in)) {
    out.reason = "c inside P[q] (not a valid arrangement)";
    return out;
  }
  ExactPlacement q = q_in;
  bool flipped = false;
  if (!normalize(P, d, q, flipped)) {
    out.reason = "the base line of P[q] meets the line of the base fingers: C(q) is empty "
                 "(Lemmas 6.2.6, 6.2.7)";
    return out;
  }
  const ExactPoint2 c = flipped ? ExactPoint2{Exact(d - c_in.x), Exact(-c_in.y)} : c_in;
  const EnclosureReport enc = vertical_enclosure(P, q, d, c);
  // Lemma 6.2.7 (P[q] meets all three sides of the finger triangle) needs no general position; the
  // rest of the enclosure test does: a finger on an edge perpendicular to the base line has no
  // vertically adjacent feature.
  if (enc.meets_b1b2 && enc.meets_b2c && enc.meets_cb1)
    for (const ExactPoint2& f : {ExactPoint2{Exact(0), Exact(0)}, ExactPoint2{d, Exact(0)}, c})
      if (on_vertical_edge(P, q, f))
        throw InputError(InputErrorCode::unsupported,
                         "a finger lies on an edge of P[q] perpendicular to the base line (outside the general "
                         "position of section 6.1: its vertically adjacent feature is not defined)");
  if (!enc.encloses) {
    out.reason = "(q, c) does not vertically enclose P[q] (Lemma 6.3.1)";
    return out;
  }
  // Lemma 6.3.2 / Theorem 6.3.3: (q, c) and (q', c) are reachable from each other.
  CanonicalDecision r = impl_->decide_canonical(orientation_of(q), c);
  return r;
}

ConvexCagingSet CagingSolver::caging_set(const ExactPlacement& q_in) const {
  return caging_set(q_in, impl_->options);
}

ExactCagingCurve CagingSolver::exact_caging_curve(const ExactPlacement& q_in, const ExactCurveOptions& options) const {
  ExactPlacement q = q_in;
  bool flipped = false;
  if (!normalize(impl_->space.polygon(), impl_->d, q, flipped))
    throw InputError(InputErrorCode::unsupported,
                     "exact caging curve: the base line of P[q] meets the line of the base fingers (C(q) is empty)");
  for (const ExactPoint2& f : {ExactPoint2{Exact(0), Exact(0)}, ExactPoint2{impl_->d, Exact(0)}})
    if (on_vertical_edge(impl_->space.polygon(), q, f))
      throw InputError(InputErrorCode::unsupported,
                       "exact caging curve: a base finger lies on an edge of P[q] perpendicular to the base line "
                       "(outside the general position of section 6.1)");
  // Theorem 6.3.4: C(q) = { c in C(q') : (q, c) vertically encloses P[q] }; K(q') is returned.
  ExactCagingCurve k = impl_->exact_curve(orientation_of(q), options, &q);
  k.swapped = flipped;
  k.model = "K(q') of the canonical placement q' of q (thesis frame" +
            std::string(flipped ? ", base fingers renamed" : "") +
            "); C(q) = { c below K(q') : (q, c) vertically encloses P[q] } (Lemma 6.3.1, Theorem 6.3.4)";
  return k;
}

ConvexCagingSet CagingSolver::caging_set(const ExactPlacement& q_in, const CagingCurveOptions& opt) const {
  const Polygon& P = impl_->space.polygon();
  const Exact& d = impl_->d;
  ConvexCagingSet out;
  out.d = d;
  ExactPlacement q = q_in;
  bool flipped = false;
  const bool ok = normalize(P, d, q, flipped);
  out.placement = q;
  out.swapped = flipped;
  const auto w = placed(P, q);
  for (const auto& v : w) out.polygon.push_back({to_double(v.x), to_double(v.y)});
  if (!ok) return out;
  {
    const auto cp = canonical_placement(P, d, orientation_of(q));
    out.canonical = cp && cp->placement.translation.x == q.translation.x &&
                    cp->placement.translation.y == q.translation.y;
  }
  Exact xmin = w[0].x, xmax = w[0].x, ymin = w[0].y, ymax = w[0].y;
  for (const auto& v : w) {
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
    ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  }
  const double span = std::max(to_double(xmax - xmin), to_double(ymax - ymin));
  const std::size_t N = std::max<std::size_t>(opt.columns, 2);
  auto witness_of = [](const CanonicalDecision& r) {
    if (!r.increasing.blocked && !r.increasing.witness.empty()) return r.increasing.witness;
    if (!r.decreasing.blocked && !r.decreasing.witness.empty()) return r.decreasing.witness;
    return r.reason;
  };
  std::optional<Exact> prev_top;
  for (std::size_t k = 0; k < N; ++k) {
    const double xd = to_double(xmin) + (static_cast<double>(k) + 0.5) / static_cast<double>(N) *
                                            to_double(xmax - xmin);
    const Exact x(xd);
    if (!(xmin < x && x < xmax)) continue;
    CagingColumn col;
    col.x = xd;
    const Exact bottom = upper_at(w, x);
    col.bottom = col.top = to_double(bottom);
    // Bracket K at x, starting from the previous column's top when there is one (K is
    // continuous between its break points, so this usually saves most bisection steps), then
    // bisect to the same final width as a plain bisection of [P, P + 4 span] in
    // `bisection_steps` steps. Every probe is an exact decision.
    const Exact floor_y = bottom + Exact(1e-7 * span);
    const Exact tol = Exact(std::ldexp(4 * span, -opt.bisection_steps));
    auto probe = [&](const Exact& y, std::string* wit) {
      const CanonicalDecision r = decide(q, ExactPoint2{x, y});
      ++out.decisions;
      if (r.verdict == CageVerdict::caging) return true;
      if (wit) *wit = witness_of(r);
      return false;
    };
    std::string wit;
    Exact lo, hi;
    bool have = false;
    if (prev_top && *prev_top > floor_y) {
      Exact step = Exact(1e-3 * span);
      if (probe(*prev_top, &wit)) {
        lo = *prev_top;
        for (hi = lo + step; probe(hi, &wit); hi = lo + step) {
          lo = hi;
          step *= 4;
          if (step > Exact(8 * span))
            throw std::logic_error("caging set: a caging point far above P (C(q) is bounded by X[alpha])");
        }
        have = true;
      } else {
        hi = *prev_top;
        for (lo = hi - step; lo > floor_y && !probe(lo, &wit); lo = hi - step) {
          hi = lo;
          step *= 4;
        }
        if (lo > floor_y) have = true;
      }
    }
    if (!have) {
      lo = floor_y;
      std::string w0;
      if (!probe(lo, &w0)) {
        col.witness = w0;
        out.columns.push_back(col);
        prev_top.reset();
        continue;
      }
      hi = bottom + Exact(4 * span);
      if (probe(hi, &wit))
        throw std::logic_error("caging set: a caging point far above P (C(q) is bounded by X[alpha])");
    }
    while (hi - lo > tol) {
      Exact mid(0.5 * (lo.get_d() + hi.get_d()));
      if (!(lo < mid && mid < hi)) mid = (lo + hi) / 2;
      if (probe(mid, &wit)) lo = mid;
      else hi = mid;
    }
    prev_top = lo;
    col.top = to_double(lo);
    col.witness = wit;
    out.columns.push_back(col);
  }
  // pieces, polylines, area
  std::vector<Point2> run_bottom, run_top;
  auto flush = [&]() {
    if (!run_top.empty()) {
      out.curve.push_back(run_top);
      std::vector<Point2> reg = run_bottom;
      for (std::size_t i = run_top.size(); i-- > 0;) reg.push_back(run_top[i]);
      out.regions.push_back(reg);
    }
    run_bottom.clear();
    run_top.clear();
  };
  for (std::size_t i = 0; i < out.columns.size(); ++i) {
    const auto& col = out.columns[i];
    const bool nonempty = col.top > col.bottom;
    if (!nonempty) {
      flush();
      continue;
    }
    run_bottom.push_back({col.x, col.bottom});
    run_top.push_back({col.x, col.top});
    if (!out.pieces.empty() && out.pieces.back().first_column + out.pieces.back().column_count == i &&
        out.pieces.back().witness == col.witness)
      ++out.pieces.back().column_count;
    else
      out.pieces.push_back({i, 1, col.witness});
  }
  flush();
  const double dx = to_double(xmax - xmin) / static_cast<double>(N);
  for (const auto& col : out.columns) out.area += (col.top - col.bottom) * dx;
  return out;
}

ConvexCagingSet caging_curve(const Polygon& polygon, double d, const Orientation& o,
                             const CagingCurveOptions& options) {
  CagingSolver solver(polygon, d, options);
  const auto cp = canonical_placement(polygon, Exact(d), o);
  if (!cp)
    throw InputError(InputErrorCode::bad_parameter,
                     "P[alpha] does not exist at this orientation (base diameter < d)");
  return solver.caging_set(cp->placement);
}

ConvexCagingSet caging_set(const Polygon& polygon, const Point2& a, const Point2& b,
                           const CagingCurveOptions& options) {
  const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y);
  Exact r;
  if (!is_square(Exact(ux * ux + uy * uy), r) || sgn(r) == 0)
    throw InputError(InputErrorCode::unsupported,
                     "convex caging set: |b - a| must be rational (the thesis frame needs a "
                     "rotation with rational cosine and sine)");
  if (Exact(r.get_d()) != r)
    throw InputError(InputErrorCode::unsupported,
                     "convex caging set: |b - a| is not representable as a double");
  // thesis = R(-phi) (p - a), cos phi = ux / r, sin phi = uy / r
  const Exact cph = ux / r, sph = uy / r;
  ExactPlacement q;
  q.cos = cph;
  q.sin = -sph;
  const Exact ax(a.x), ay(a.y);
  q.translation = {Exact(-(cph * ax + sph * ay)), Exact(-(-sph * ax + cph * ay))};
  CagingSolver solver(polygon, r.get_d(), options);
  ConvexCagingSet out = solver.caging_set(q);
  // back to the caller's frame: p = R(phi) thesis + a (after undoing the renaming)
  const double c = cph.get_d(), s = sph.get_d(), dd = r.get_d();
  auto back = [&](Point2 p) {
    if (out.swapped) p = {dd - p.x, -p.y};
    return Point2{c * p.x - s * p.y + a.x, s * p.x + c * p.y + a.y};
  };
  for (auto& reg : out.regions)
    for (auto& p : reg) p = back(p);
  for (auto& cu : out.curve)
    for (auto& p : cu) p = back(p);
  for (auto& p : out.polygon) p = back(p);
  out.frame_cos = cph;
  out.frame_sin = sph;
  out.frame_origin = a;
  return out;
}

}  // namespace cagekit::convex
