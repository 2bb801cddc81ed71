// SPDX-License-Identifier: GPL-3.0-or-later
// Exact membership in the caging set of a convex polygon (thesis Lemma 7.4.2 / Corollary
// 7.4.3, walked along one θ-line of canonical arrangement space) and the traced K / C for
// drawing. Model and proofs: include/cagekit/convex/caging_curve.hpp, docs/convex.md.
#include "cagekit/convex/caging_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
// sign of p(a/b), b > 0: sum p_i a^i b^(n-i)
int zsign(const ZPoly& p, const Exact& t) {
  if (p.empty()) return 0;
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
    zprimitive(a);
  }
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

// Roots of p in the open interval (lo, hi), increasing.
std::vector<Root> isolate_z(const ZPoly& z, const Exact& lo, const Exact& hi) {
  std::vector<Root> out;
  if (zdeg(z) <= 0) return out;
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
  for (;;) {
    if (a.exact && b.exact) return cmp(a.lo, b.lo);
    if (a.up() < b.low() || (a.up() == b.low() && !(a.exact && b.exact))) return -1;
    if (b.up() < a.low() || (b.up() == a.low() && !(a.exact && b.exact))) return 1;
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
                           const Exact& d, const F& c, const F& s) {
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

struct CagingSolver::Impl {
  CanonicalSpace space;
  CagingCurveOptions options;
  Exact d;
  std::size_t n = 0;
  std::vector<EdgeData> E;
  std::vector<EquilibriumCurve> curves;
  std::vector<std::string> skipped;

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
  static bool approx(const OrientationRoot& r, double& v, double& e) {
    if (r.infinite) return false;
    const double p = r.p.get_d(), q = r.q.get_d(), D = r.D.get_d();
    if (!std::isfinite(p) || !std::isfinite(q) || !std::isfinite(D)) return false;
    const double sq = std::sqrt(D);
    v = p + q * sq;
    e = 16 * std::numeric_limits<double>::epsilon() * (std::fabs(p) + std::fabs(q) * sq) +
        4 * std::numeric_limits<double>::denorm_min();
    return std::isfinite(v) && std::isfinite(e);
  }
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
    const WorldPts<QD> w = world_vertices<QD>(E, iv.e1, iv.e2, d, cs, sn);
    const std::size_t j = static_cast<std::size_t>(span), k = (j + 1) % n;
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

  // Nearest root of p strictly beyond cur (in walk direction), before `end` (nullopt: ±inf).
  std::optional<Root> nearest_root(const ZPoly& p, Root& cur, std::optional<Root>& end, int dir) const {
    if (zdeg(p) < 1) return std::nullopt;
    Exact L, H;
    if (dir > 0) {
      L = cur.low();
      H = end ? end->up() : cauchy_bound(p) + 1;
      if (!(L < H)) H = L + 1;
    } else {
      H = cur.up();
      L = end ? end->low() : -(cauchy_bound(p) + 1);
      if (!(L < H)) L = H - 1;
    }
    auto rs = isolate_z(p, L, H);
    if (dir < 0) std::reverse(rs.begin(), rs.end());
    for (auto& r : rs) {
      const int a = compare_roots(r, cur);
      if ((dir > 0 && a <= 0) || (dir < 0 && a >= 0)) continue;
      if (end) {
        const int b = compare_roots(r, *end);
        if ((dir > 0 && b >= 0) || (dir < 0 && b <= 0)) return std::nullopt;
      }
      return r;
    }
    return std::nullopt;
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
      std::optional<Root> lo = sg.lo, hi = sg.hi;
      bool last = false;
      if (!t0_is_inf_after) {
        if (first) (dir > 0 ? lo : hi) = t0;
        else if (s == s0) (dir > 0 ? hi : lo) = t0, last = true;
      } else if (!first && ((dir > 0 && s == s0) || (dir < 0 && s == (s0 + 1) % m))) {
        last = true;
      }
      std::optional<Root> end = dir > 0 ? hi : lo;
      // the start of this segment as a cursor (±inf: a rational beyond every root)
      std::optional<Root> start = dir > 0 ? lo : hi;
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
