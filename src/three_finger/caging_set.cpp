// SPDX-License-Identifier: GPL-3.0-or-later
// C(a, b) of thesis chapter 5 (Theorem 5.3.1): the exact arrangement of E_P(a, b) ∪ ∂P
// (arrangement_cgal.cpp), faces outside int P labelled by a sound oracle at one exact
// interior point each (design notes, "Exact, not sampled"). docs/three-finger.md.
#include "cagekit/three_finger/caging_set.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "three_finger/arrangement_cgal.hpp"

namespace cagekit::three_finger {
namespace {


// Bivariate rational polynomial, sum c x^i y^j.
struct RPoly {
  std::map<std::pair<int, int>, Exact> t;
  static RPoly constant(const Exact& c) {
    RPoly p;
    if (c != 0) p.t[{0, 0}] = c;
    return p;
  }
  static RPoly x() { RPoly p; p.t[{1, 0}] = 1; return p; }
  static RPoly y() { RPoly p; p.t[{0, 1}] = 1; return p; }
  friend RPoly operator+(RPoly p, const RPoly& q) {
    for (const auto& [k, v] : q.t) {
      Exact& s = p.t[k];
      s += v;
      if (s == 0) p.t.erase(k);
    }
    return p;
  }
  friend RPoly operator*(const Exact& c, RPoly p) {
    if (c == 0) return {};
    for (auto& [k, v] : p.t) v *= c;
    return p;
  }
  friend RPoly operator-(const RPoly& p, const RPoly& q) { return p + Exact(-1) * q; }
  friend RPoly operator*(const RPoly& p, const RPoly& q) {
    RPoly r;
    for (const auto& [k1, v1] : p.t)
      for (const auto& [k2, v2] : q.t) {
        Exact& s = r.t[{k1.first + k2.first, k1.second + k2.second}];
        s += v1 * v2;
      }
    for (auto it = r.t.begin(); it != r.t.end();) it = it->second == 0 ? r.t.erase(it) : ++it;
    return r;
  }
};

// Primitive integer polynomial with a positive leading term (highest degree, then highest
// power of x): the canonical form used to identify equal supports.
detail::IntPoly2 canonical(const RPoly& p) {
  mpz_class l = 1, g = 0;
  for (const auto& [k, v] : p.t) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  std::vector<std::tuple<int, int, mpz_class>> terms;
  for (const auto& [k, v] : p.t) {
    const Exact s = v * Exact(l);
    terms.emplace_back(k.first, k.second, s.get_num());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), s.get_num_mpz_t());
  }
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) {
    const int da = std::get<0>(a) + std::get<1>(a), db = std::get<0>(b) + std::get<1>(b);
    if (da != db) return da > db;
    return std::get<0>(a) > std::get<0>(b);
  });
  const int sg = terms.empty() ? 1 : sgn(std::get<2>(terms.front()));
  detail::IntPoly2 out;
  for (auto& [i, j, c] : terms) {
    mpz_class q = c / g;
    if (sg < 0) q = -q;
    out.terms.emplace_back(i, j, q);
  }
  return out;
}

std::string poly_string(const detail::IntPoly2& p) {
  std::ostringstream os;
  bool first = true;
  for (const auto& [i, j, c] : p.terms) {
    if (!first) os << (c < 0 ? " - " : " + ");
    else if (c < 0) os << "-";
    first = false;
    const mpz_class a = abs(c);
    const bool mono = i > 0 || j > 0;
    if (!mono || a != 1) os << a.get_str();
    if (i > 0) os << (a != 1 ? "*" : "") << "x" << (i > 1 ? "^" + std::to_string(i) : "");
    if (j > 0) os << ((a != 1 || i > 0) ? "*" : "") << "y" << (j > 1 ? "^" + std::to_string(j) : "");
  }
  if (first) os << "0";
  return os.str();
}

RPoly circle_poly(const CircleSupport& c) {
  const RPoly X = RPoly::x() - RPoly::constant(c.center.x), Y = RPoly::y() - RPoly::constant(c.center.y);
  return X * X + Y * Y - RPoly::constant(c.radius2);
}

// (|X|^2 - 2 (O - s).X)^2 - k^2 |X|^2, X = x - s (equilibrium_curves.hpp).
RPoly limacon_poly(const LimaconSupport& L) {
  const RPoly X = RPoly::x() - RPoly::constant(L.pole.x), Y = RPoly::y() - RPoly::constant(L.pole.y);
  const Exact ox = L.circle_center.x - L.pole.x, oy = L.circle_center.y - L.pole.y;
  const RPoly n2 = X * X + Y * Y;
  const RPoly inner = n2 - Exact(2) * ox * X - Exact(2) * oy * Y;
  return inner * inner - L.k2 * n2;
}

QuadNum conj(const QuadNum& v) {
  return v.is_rational() ? v : QuadNum(v.alpha(), -v.beta(), v.radicand());
}

// The line through p, q (coordinates in Q(sqrt D)) as a rational polynomial: the line itself
// when its coefficients are rational, else the product with its conjugate (a square-free
// rational quadratic). `crossing`: the rational common point of the two conjugate lines, if any.
RPoly line_poly(const QPoint& p, const QPoint& q, std::optional<QPoint>* crossing) {
  QuadNum A = q.y - p.y, B = p.x - q.x;
  QuadNum C = -(A * p.x + B * p.y);
  if (B.sign() != 0) A = A / B, C = C / B, B = QuadNum(1);
  else C = C / A, A = QuadNum(1);
  // A x + B y + C with one of A, B equal to 1.
  auto lin = [](const QuadNum& a, const QuadNum& b, const QuadNum& c) {
    return a.alpha() * RPoly::x() + b.alpha() * RPoly::y() + RPoly::constant(c.alpha());
  };
  if (A.is_rational() && B.is_rational() && C.is_rational()) return lin(A, B, C);
  const QuadNum Ab = conj(A), Bb = conj(B), Cb = conj(C);
  // (A x + B y + C)(Ab x + Bb y + Cb): coefficients are traces and norms (rational).
  const auto r = [](const QuadNum& v) { return v.alpha(); };
  RPoly out = r(A * Ab) * RPoly::x() * RPoly::x() + r(B * Bb) * RPoly::y() * RPoly::y() +
              r(A * Bb + Ab * B) * RPoly::x() * RPoly::y() + r(A * Cb + Ab * C) * RPoly::x() +
              r(B * Cb + Bb * C) * RPoly::y() + RPoly::constant(r(C * Cb));
  if (crossing) {
    crossing->reset();
    // Solve A x + B y = -C and Ab x + Bb y = -Cb.
    const QuadNum det = A * Bb - Ab * B;
    if (det.sign() != 0) {
      const QuadNum x = (-C * Bb + Cb * B) / det, y = (-A * Cb + Ab * C) / det;
      *crossing = QPoint(x, y);
    }
  }
  return out;
}

double seg_dist(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}
double polyline_dist(const Point2& p, const std::vector<Point2>& pl) {
  double best = INFINITY;
  if (pl.size() == 1) return std::hypot(p.x - pl[0].x, p.y - pl[0].y);
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) best = std::min(best, seg_dist(p, pl[i], pl[i + 1]));
  return best;
}

// ---------------------------------------------------------------------------------------------
// Valid pieces of circles and limaçons (CagingSetOptions::curve_pieces).
//
// Why the caging set does not change. By Theorem 5.2.1 the boundary of C(a, b) off ∂P consists
// of points c at which (a, b, c) is an equilibrium grasp that exists, i.e. of points of the
// images c(I) of the curves' valid parameter intervals I (E_P(a, b) is exactly that union). An
// arc of a whole circle / limaçon outside every c(I) is therefore never on ∂C(a, b): the two
// faces it separates in the finer arrangement lie in one face of the coarser one and have the
// same label. Dropping such arcs only merges faces of equal label; every face of the coarser
// arrangement is still labelled by the sound oracle (G_δ) at an exact interior point, so the
// labels stay exact. The only risk is dropping an arc that IS in some c(I): every such decision
// below is exact, and whatever cannot be decided exactly is kept (an extra arc only splits a
// face into faces of equal label).
//
// Polar parametrization. A circle (centre C, radius² R²) is z(e) = C + R e for unit e; a
// limaçon (pole s, circle (O, l²), k²) is z(e) = s + ρ(e) e with ρ(e) = 2 (O - s).e + k,
// ρ of either sign (the polar equation r = 2 l cos φ + k traces the whole curve once). For a
// rational unit e, z(e) is exact in Q(√R²)² or Q(√k²)². The polar direction of a point z of
// the curve is u(z) = z - C (circle), u(z) = sign(|X|² - 2 (O - s).X) X with X = z - s
// (limaçon: |X|² - 2 (O - s).X = ρ k, so the sign is that of ρ; undefined at the pole).
//
// The families move along their supports by a rigid rotation of constant rate κ: the circles
// of 1(a)-(c) and 2(c) rotate with the part (κ = ±1 about their centre), Γ carries the image t'
// of the apex at twice the rate (κ = ±2, inscribed angles), a limaçon point lies on the line
// s t', whose polar angle about s turns with the part (κ = ±1, inscribed angles). So c(I) is
// the polar arc from u(c(lo)) to u(c(hi)), counterclockwise when κ > 0, of angle |κ| |I|.
// The sign of κ and |κ| |I| are read from the double evaluation of the family at 65 points
// and accepted only if every step has the same rate ±1 or ±2 to 1e-6 and the double end points
// match the exact ones; |κ| |I| ≥ 2π - 1e-6 means the whole curve. Otherwise the support is
// inserted whole (conservative).
//
// With the exact end directions sorted counterclockwise (exact comparisons in
// Q(√D1, √D2)), the gaps between consecutive ones are each covered or not (combinatorics); a
// rational direction strictly inside each gap (verified exactly) gives an exact sample point
// z(e) with that verdict, and the arrangement layer drops a chain of the cut curve only when
// its samples say "not covered" (arrangement_cgal.cpp, covered_pieces).

Exact field_of(const QPoint& p) {
  if (!p.x.is_rational()) return p.x.radicand();
  return p.y.radicand();
}

// Exact sign of sum_i s_i a_i b_i with every a_i in Q(√D1), every b_i in Q(√D2): writing the
// sum as X + Y √D2 with X, Y in Q(√D1), the sign is decided by one squaring.
struct Term {
  int s;
  const QuadNum* a;
  const QuadNum* b;
};
int sign_products(std::initializer_list<Term> terms, const Exact& D1, const Exact& D2) {
  Exact x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (const Term& t : terms) {
    if (!t.a->is_rational() && t.a->radicand() != D1) throw std::logic_error("sign_products: field");
    if (!t.b->is_rational() && t.b->radicand() != D2) throw std::logic_error("sign_products: field");
    const Exact &al = t.a->alpha(), &be = t.a->beta(), &ga = t.b->alpha(), &de = t.b->beta();
    x0 += t.s * al * ga;
    x1 += t.s * be * ga;
    y0 += t.s * al * de;
    y1 += t.s * be * de;
  }
  const QuadNum X(x0, x1, D1), Y(y0, y1, D1);
  const int sx = X.sign(), sy = D2 == 0 ? 0 : Y.sign();
  if (sy == 0) return sx;
  if (sx == 0) return sy;
  if (sx == sy) return sx;
  return sx * (X * X - Y * Y * QuadNum(D2)).sign();
}
int cross_sign(const QPoint& u, const QPoint& w) {
  return sign_products({{1, &u.x, &w.y}, {-1, &u.y, &w.x}}, field_of(u), field_of(w));
}
int dot_sign(const QPoint& u, const QPoint& w) {
  return sign_products({{1, &u.x, &w.x}, {1, &u.y, &w.y}}, field_of(u), field_of(w));
}
int half_of(const QPoint& u) {  // 0: polar angle in [0, π), 1: in [π, 2π)
  const int sy = u.y.sign();
  return (sy > 0 || (sy == 0 && u.x.sign() > 0)) ? 0 : 1;
}
bool angle_less(const QPoint& u, const QPoint& w) {
  const int hu = half_of(u), hw = half_of(w);
  if (hu != hw) return hu < hw;
  return cross_sign(u, w) > 0;
}
bool same_direction(const QPoint& u, const QPoint& w) {
  return cross_sign(u, w) == 0 && dot_sign(u, w) > 0;
}
// e strictly inside the counterclockwise arc from u to w (u != w as directions).
bool strictly_between(const QPoint& u, const QPoint& e, const QPoint& w) {
  const int uw = cross_sign(u, w);
  if (uw > 0) return cross_sign(u, e) > 0 && cross_sign(e, w) > 0;
  if (uw < 0) return !(cross_sign(w, e) >= 0 && cross_sign(e, u) >= 0);
  return cross_sign(u, e) > 0;  // w = -u: the half-plane left of u
}
// A rational unit vector at about the angle phi.
QPoint rational_unit(double phi) {
  phi = std::remainder(phi, 2 * M_PI);
  bool neg = false;
  if (std::fabs(phi) > M_PI / 2) {
    phi = phi > 0 ? phi - M_PI : phi + M_PI;
    neg = true;
  }
  const Exact m(std::tan(phi / 2));
  const Exact den = 1 + m * m;
  Exact ex = (1 - m * m) / den, ey = 2 * m / den;
  if (neg) ex = -ex, ey = -ey;
  return QPoint(QuadNum(ex), QuadNum(ey));
}

struct PolarSupport {
  bool limacon = false;
  ExactPoint2 C;  // circle centre, or the limaçon's pole s
  Exact R2;       // circle: radius²
  ExactPoint2 O;  // limaçon: the circle's centre
  Exact k2;       // limaçon: k²

  static std::optional<PolarSupport> of(const EquilibriumCurve& c) {
    PolarSupport p;
    if (c.circle) {
      p.C = c.circle->center;
      p.R2 = c.circle->radius2;
      return p;
    }
    if (c.limacon) {
      p.limacon = true;
      p.C = c.limacon->pole;
      p.O = c.limacon->circle_center;
      p.k2 = c.limacon->k2;
      return p;
    }
    return std::nullopt;
  }
  bool operator==(const PolarSupport& q) const {
    if (limacon != q.limacon || C.x != q.C.x || C.y != q.C.y) return false;
    if (!limacon) return R2 == q.R2;
    return O.x == q.O.x && O.y == q.O.y && k2 == q.k2;
  }
  // Exact polar direction of a point of the curve; nullopt at the pole.
  std::optional<QPoint> direction(const QPoint& z) const {
    const QPoint X(z.x - QuadNum(C.x), z.y - QuadNum(C.y));
    if (!limacon) return X;
    const QPoint W(QuadNum(O.x - C.x), QuadNum(O.y - C.y));
    const int sg = (dot(X, X) - QuadNum(2) * dot(W, X)).sign();
    if (sg == 0) return std::nullopt;
    return sg > 0 ? X : QPoint(-X.x, -X.y);
  }
  double angle(const Point2& z) const {  // the same in double
    double x = z.x - C.x.get_d(), y = z.y - C.y.get_d();
    if (limacon) {
      const double wx = O.x.get_d() - C.x.get_d(), wy = O.y.get_d() - C.y.get_d();
      if (x * x + y * y - 2 * (wx * x + wy * y) < 0) x = -x, y = -y;
    }
    return std::atan2(y, x);
  }
  // The exact point at a rational unit direction e; nullopt at the pole.
  std::optional<QPoint> at(const QPoint& e) const {
    const Exact ex = e.x.alpha(), ey = e.y.alpha();
    if (!limacon) return QPoint(QuadNum(C.x, ex, R2), QuadNum(C.y, ey, R2));
    const Exact w = 2 * ((O.x - C.x) * ex + (O.y - C.y) * ey);
    const QuadNum rho = QuadNum(w, 1, k2);
    if (rho.sign() == 0) return std::nullopt;
    return QPoint(QuadNum(C.x) + rho * QuadNum(ex), QuadNum(C.y) + rho * QuadNum(ey));
  }
};

// The coverage of one circle / limaçon support by its curves: the cut points and one sample per
// gap. nullopt: not certified (insert the whole curve).
struct Coverage {
  std::vector<QPoint> cuts;
  std::vector<std::pair<QPoint, bool>> samples;
};
std::optional<Coverage> support_coverage(const std::vector<const EquilibriumCurve*>& curves,
                                         double diag) {
  if (curves.empty()) return std::nullopt;
  const auto polar = PolarSupport::of(*curves.front());
  if (!polar) return std::nullopt;
  struct Arc {
    QPoint from, to;  // counterclockwise polar arc
  };
  std::vector<Arc> arcs;
  Coverage cov;
  for (const EquilibriumCurve* c : curves) {
    const auto pc = PolarSupport::of(*c);
    if (!pc || !(*pc == *polar)) return std::nullopt;
    if (c->parameter.kind != ParameterKind::direction || c->parameter.full_circle ||
        !c->interval_exact)
      return std::nullopt;
    const auto z0 = c->end_point(false), z1 = c->end_point(true);
    if (!z0 || !z1) return std::nullopt;
    const double lo = c->parameter.lo, hi = c->parameter.hi;
    if (!(hi > lo) || !c->evaluate) return std::nullopt;
    // Rate and orientation from the double evaluation (see above).
    constexpr int kSteps = 64;
    double prev = 0, rate = 0;
    Point2 first{}, last{};
    for (int j = 0; j <= kSteps; ++j) {
      const double t = j == kSteps ? hi : lo + (hi - lo) * j / kSteps;
      const auto g = c->evaluate(t);
      if (!g) return std::nullopt;
      const double ang = polar->angle(g->c);
      if (j == 0) first = g->c;
      if (j == kSteps) last = g->c;
      if (j > 0) {
        const double dt = j == kSteps ? hi - (lo + (hi - lo) * (kSteps - 1) / kSteps) : (hi - lo) / kSteps;
        const double r = std::remainder(ang - prev, 2 * M_PI) / dt;
        if (j == 1) {
          rate = std::round(r);
          if (!(std::fabs(rate) == 1 || std::fabs(rate) == 2)) return std::nullopt;
        }
        if (std::fabs(r - rate) > 1e-6) return std::nullopt;
      }
      prev = ang;
    }
    const Point2 e0 = z0->to_double(), e1 = z1->to_double();
    if (std::hypot(e0.x - first.x, e0.y - first.y) > 1e-7 * diag ||
        std::hypot(e1.x - last.x, e1.y - last.y) > 1e-7 * diag)
      return std::nullopt;
    if (std::fabs(rate) * (hi - lo) >= 2 * M_PI - 1e-6) return std::nullopt;  // whole curve
    auto u0 = polar->direction(*z0), u1 = polar->direction(*z1);
    if (!u0 || !u1) return std::nullopt;  // an end point at the pole
    if (same_direction(*u0, *u1)) return std::nullopt;
    arcs.push_back(rate > 0 ? Arc{*u0, *u1} : Arc{*u1, *u0});
    cov.cuts.push_back(*z0);
    cov.cuts.push_back(*z1);
  }
  // Stops: the distinct end directions, counterclockwise from polar angle 0.
  std::vector<QPoint> stops;
  for (const Arc& a : arcs)
    for (const QPoint* u : {&a.from, &a.to}) {
      bool dup = false;
      for (const QPoint& s : stops)
        if (same_direction(s, *u)) {
          dup = true;
          break;
        }
      if (!dup) stops.push_back(*u);
    }
  std::sort(stops.begin(), stops.end(), angle_less);
  const std::size_t m = stops.size();
  auto index_of = [&](const QPoint& u) {
    for (std::size_t i = 0; i < m; ++i)
      if (same_direction(stops[i], u)) return i;
    throw std::logic_error("support_coverage: stop not found");
  };
  std::vector<char> covered(m, 0);  // gap i: from stops[i] to stops[i + 1] (cyclic)
  for (const Arc& a : arcs) {
    const std::size_t i0 = index_of(a.from), i1 = index_of(a.to);
    for (std::size_t i = i0; i != i1; i = (i + 1) % m) covered[i] = 1;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const QPoint &u = stops[i], &w = stops[(i + 1) % m];
    const Point2 ud = u.to_double(), wd = w.to_double();
    const double au = std::atan2(ud.y, ud.x);
    double aw = std::atan2(wd.y, wd.x);
    while (aw <= au) aw += 2 * M_PI;
    const QPoint e = rational_unit(0.5 * (au + aw));
    if (!strictly_between(u, e, w)) continue;  // gap too thin: its chain stays (unsampled)
    const auto z = polar->at(e);
    if (!z) continue;
    cov.samples.emplace_back(*z, covered[i] != 0);
  }
  return cov;
}

// ---------------------------------------------------------------------------------------------
// Clipping (CagingSetOptions::clip_pieces): which parts of the curves cannot lie on ∂C(a, b).
//
// Lemma (safe drops). Let U be an open set containing no point of ∂C(a, b). Removing from the
// arrangement's curve inputs any parts lying in U leaves the caging set's labels unchanged:
// by Theorem 5.2.1, ∂C(a, b) \ ∂P lies on the kept curves and ∂P, so every face of the coarser
// arrangement is a connected open set disjoint from ∂C(a, b), hence entirely caging or entirely
// non-caging, and it is still labelled by the exact oracle at an exact interior point (an
// extra kept part only splits a face into faces of equal label). Two such sets U:
//
// (1) int P. C(a, b) ⊂ F = R² \ int P and F is closed, so the closure of C(a, b), hence
//     ∂C(a, b), misses int P (the faces inside P are not labelled anyway; the inside/outside
//     walk only crosses ∂P, which is always inserted whole).
//
// (2) Translation escape. For a direction u let S_u = P ⊕ {t u : t ≥ 0} (the region P sweeps
//     when translated along u). A point f with f ∉ int S_u is outside int(P + t u) for every
//     t ≥ 0 (int(P + t u) ⊂ int S_u). So if neither base finger is in int S_u ("u admissible"),
//     every c ∉ int S_u is NOT caging: the translation of P by t u, t → ∞, keeps all three
//     fingers in the (closed) free space and leaves every bounded set — an unbounded path of
//     the placement's component. f ∉ int S_u iff the ray {f − t u : t ≥ 0} misses int P; this
//     is decided exactly (the ray's exact crossings with ∂P, one exact rational test between
//     consecutive ones). For the clip region S_u is replaced by its superset
//     T_u = conv(P) ⊕ {t u : t ≥ 0} = {x : n·x ≤ h_H(n) for every n with n·u ≤ 0}, H = conv(P)
//     (support functions: h_{T_u}(n) = h_H(n) if n·u ≤ 0, +∞ otherwise), i.e. the half-planes
//     of the edges of H whose outward normal n_e has n_e·u ≤ 0 and the two supporting lines of
//     H parallel to u (normals ±w, w ⊥ u). The open set R² \ T_u ⊂ R² \ S_u consists of
//     non-caging placements and misses the closure of C(a, b): it is a set U as above. (When
//     (a, b) alone cage P no u is admissible, since the same translation would let P escape
//     from a, b; then only (1) is used.)
//
// The clip set K = ∩ T_u over a finite set of admissible directions u (any subset is sound):
// 64 directions around the circle and, for each base finger f and vertex v of P, ±(f − v) (the
// directions in which f's ray crosses a vertex, where the admissible set can change). K is an
// intersection of rational half-planes; those redundant inside a large box around the scene
// are left out (dropping a half-plane only shrinks the dropped set: still sound).
// Exact: is x (rational) strictly inside P? Parity of the edges crossed by the ray to +x;
// false on ∂P.
bool strictly_inside(const Polygon& P, const Exact& x, const Exact& y) {
  const auto& V = P.vertices();
  bool in = false;
  for (std::size_t i = 0, j = V.size() - 1; i < V.size(); j = i++) {
    const Exact xi(V[i].x), yi(V[i].y), xj(V[j].x), yj(V[j].y);
    // on the edge?
    const Exact cr = (xj - xi) * (y - yi) - (yj - yi) * (x - xi);
    if (cr == 0 && std::min(xi, xj) <= x && x <= std::max(xi, xj) && std::min(yi, yj) <= y &&
        y <= std::max(yi, yj))
      return false;
    if ((yi > y) != (yj > y)) {
      const Exact xc = xi + (xj - xi) * (y - yi) / (yj - yi);
      if (x < xc) in = !in;
    }
  }
  return in;
}

// Exact: does the ray {f - t u : t >= 0} meet int P? The ray's parameters where it meets ∂P
// (crossings, vertices, ends of collinear overlaps) cut it into open pieces, each entirely in
// int P or entirely outside (it meets no edge inside); one exact rational point per piece
// decides. The last piece runs to infinity, outside the bounded P.
bool ray_meets_interior(const Polygon& P, const Point2& f, const Exact& ux, const Exact& uy) {
  const auto& V = P.vertices();
  const Exact fx(f.x), fy(f.y), dx = -ux, dy = -uy;  // ray f + t d
  std::vector<Exact> ts{Exact(0)};
  for (std::size_t i = 0; i < V.size(); ++i) {
    const Exact px(V[i].x), py(V[i].y);
    const Exact ex = Exact(V[(i + 1) % V.size()].x) - px, ey = Exact(V[(i + 1) % V.size()].y) - py;
    const Exact den = dx * ey - dy * ex;  // cross(d, e)
    const Exact wx = px - fx, wy = py - fy;
    if (den != 0) {
      const Exact t = (wx * ey - wy * ex) / den, sp = (wx * dy - wy * dx) / den;
      if (t > 0 && sp >= 0 && sp <= 1) ts.push_back(t);
    } else if (wx * dy - wy * dx == 0) {  // collinear: the ends' parameters
      const Exact dd = dx * dx + dy * dy;
      for (const Exact& t : {Exact((wx * dx + wy * dy) / dd), Exact(((wx + ex) * dx + (wy + ey) * dy) / dd)})
        if (t > 0) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const Exact t = (ts[k] + ts[k + 1]) / 2;
    if (strictly_inside(P, fx + t * dx, fy + t * dy)) return true;
  }
  return false;
}

std::vector<detail::ArrOptions::HalfPlane> escape_halfplanes(const Polygon& P, const Point2& a,
                                                             const Point2& b, double pad) {
  using HP = detail::ArrOptions::HalfPlane;
  const std::vector<Point2> H = convex_hull(P.vertices());  // conv(P), counterclockwise, exact
  if (H.size() < 3) return {};
  struct Line {
    Exact nx, ny, h;  // n·x <= h
  };
  std::vector<Line> hull_edges;
  for (std::size_t i = 0; i < H.size(); ++i) {
    const Point2 &p = H[i], &q = H[(i + 1) % H.size()];
    const Exact nx = Exact(q.y) - Exact(p.y), ny = Exact(p.x) - Exact(q.x);
    hull_edges.push_back({nx, ny, nx * Exact(p.x) + ny * Exact(p.y)});
  }
  auto support = [&](const Exact& nx, const Exact& ny) {
    Exact best = nx * Exact(H[0].x) + ny * Exact(H[0].y);
    for (const Point2& v : H) best = std::max(best, Exact(nx * Exact(v.x) + ny * Exact(v.y)));
    return best;
  };
  std::vector<std::pair<Exact, Exact>> dirs;
  for (int k = 0; k < 64; ++k) {
    const double t = 2 * M_PI * k / 64;
    dirs.emplace_back(Exact(std::cos(t)), Exact(std::sin(t)));
  }
  for (const Point2& f : {a, b})
    for (const Point2& v : P.vertices()) {
      const Exact dx = Exact(f.x) - Exact(v.x), dy = Exact(f.y) - Exact(v.y);
      if (dx == 0 && dy == 0) continue;
      dirs.emplace_back(dx, dy);
      dirs.emplace_back(-dx, -dy);
    }
  std::vector<Line> K;
  for (const auto& [ux, uy] : dirs) {
    std::vector<Line> T;
    for (const Line& e : hull_edges)
      if (sgn(e.nx * ux + e.ny * uy) <= 0) T.push_back(e);
    const Exact wx = -uy, wy = ux;
    T.push_back({wx, wy, support(wx, wy)});
    T.push_back({-wx, -wy, support(-wx, -wy)});
    if (ray_meets_interior(P, a, ux, uy) || ray_meets_interior(P, b, ux, uy)) continue;
    K.insert(K.end(), T.begin(), T.end());
  }
  if (K.empty()) return {};
  // Remove redundancy: clip a large box (containing every curve is NOT assumed: the box's own
  // sides are never clip lines) by each half-plane; keep those that leave an edge.
  auto bb = P.bbox();
  const Exact x0 = Exact(bb.xmin - pad), x1 = Exact(bb.xmax + pad), y0 = Exact(bb.ymin - pad),
              y1 = Exact(bb.ymax + pad);
  struct V {
    Exact x, y;
    long edge;  // the line of the edge from this vertex to the next (-1: box side)
  };
  std::vector<V> poly{{x0, y0, -1}, {x1, y0, -1}, {x1, y1, -1}, {x0, y1, -1}};
  for (std::size_t li = 0; li < K.size() && !poly.empty(); ++li) {
    const Line& l = K[li];
    auto val = [&](const V& v) -> Exact { return l.nx * v.x + l.ny * v.y - l.h; };
    std::vector<V> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const V &p = poly[i], &q = poly[(i + 1) % poly.size()];
      const Exact vp = val(p), vq = val(q);
      if (vp <= 0) next.push_back(p);
      if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
        const Exact t = vp / (vp - vq);
        V m{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), vp < 0 ? static_cast<long>(li) : p.edge};
        next.push_back(m);
      }
      if (vp <= 0 && vq > 0) next.back().edge = static_cast<long>(li);
    }
    poly.swap(next);
  }
  std::vector<char> used(K.size(), 0);
  for (const V& v : poly)
    if (v.edge >= 0) used[static_cast<std::size_t>(v.edge)] = 1;
  std::vector<HP> out;
  for (std::size_t i = 0; i < K.size(); ++i)
    if (used[i]) out.push_back({K[i].nx, K[i].ny, -K[i].h});
  return out;
}

// Pockets (CagingSetOptions::clip_pockets). conv(P) \ P is the disjoint union of the pockets
// Q_k: simple polygons bounded by a chain of P between two consecutive vertices h_i, h_j of P
// on ∂conv(P) and the lid h_j h_i (a part of a hull edge). For c strictly inside Q_k and a
// direction u, the ray {c - t u : t > 0} either crosses a chain edge — then it meets int P — or
// leaves Q_k through the lid and then never meets P again (it has left the convex conv(P)); a
// ray through no vertex of Q_k meets ∂P only transversally. So in the second case c ∉ int S_u
// (S_u = P swept along u, as in (2) above), and when u is admissible (neither base finger's
// ray meets int P) P translates away along u: c is not caging. The set of such c, minus the
// lines through the pocket's vertices parallel to u, the lid and the chain edges, is open and
// consists of non-caging placements: a set U of the safe-drops lemma. The arrangement cuts each
// arc at those lines and tests one exact point per sub-arc (arrangement_cgal.cpp).
// Directions per pocket (any choice is sound): u = -n (n the lid's outward normal) and, for the
// two chain vertices farthest from the lid, -u = (h_i - v) + λ (h_j - h_i), λ ∈ {1/4, 1/2, 3/4}
// (rays from near v toward points of the lid): those with -u·n > 0 that are admissible.
std::vector<detail::ArrOptions::Pocket> escape_pockets(const Polygon& P, const Point2& a, const Point2& b) {
  using Pocket = detail::ArrOptions::Pocket;
  const auto& V = P.vertices();
  const std::size_t n = V.size();
  // Hull (exact, counterclockwise; collinear points dropped), then every vertex of P on ∂conv(P).
  const std::vector<Point2> H = convex_hull(V);
  if (H.size() < 3) return {};
  std::vector<char> on_hull(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t h = 0; h < H.size() && !on_hull[i]; ++h) {
      const Point2 &p = H[h], &q = H[(h + 1) % H.size()];
      if (orientation(p, q, V[i]) == 0 && std::min(p.x, q.x) <= V[i].x && V[i].x <= std::max(p.x, q.x) &&
          std::min(p.y, q.y) <= V[i].y && V[i].y <= std::max(p.y, q.y))
        on_hull[i] = 1;
    }
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i)
    if (on_hull[i]) { start = i; break; }
  if (start == n) return {};
  std::vector<Pocket> out;
  for (std::size_t i = start, steps = 0; steps < n;) {
    std::size_t j = (i + 1) % n, len = 1;
    while (!on_hull[j]) j = (j + 1) % n, ++len;
    if (len >= 2) {  // a pocket: chain V[i], ..., V[j] (P is counterclockwise, so is its hull)
      Pocket K;
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      std::vector<Point2> chain;
      for (std::size_t k = i;; k = (k + 1) % n) {
        chain.push_back(V[k]);
        K.vertices.emplace_back(mpq_class(V[k].x), mpq_class(V[k].y));
        x0 = std::min(x0, V[k].x), x1 = std::max(x1, V[k].x), y0 = std::min(y0, V[k].y), y1 = std::max(y1, V[k].y);
        if (k == j) break;
      }
      K.x0 = x0, K.y0 = y0, K.x1 = x1, K.y1 = y1;
      const Exact hix(V[i].x), hiy(V[i].y), wx = Exact(V[j].x) - hix, wy = Exact(V[j].y) - hiy;
      const Exact nx = wy, ny = -wx;  // outward normal of the hull edge h_i -> h_j
      std::vector<std::pair<Exact, Exact>> cand{{-nx, -ny}};
      // the two chain vertices farthest from the lid (largest -n·(v - h_i))
      std::vector<std::pair<Exact, std::size_t>> depth;
      for (std::size_t k = 1; k + 1 < chain.size(); ++k)
        depth.emplace_back(-(nx * (Exact(chain[k].x) - hix) + ny * (Exact(chain[k].y) - hiy)), k);
      std::sort(depth.begin(), depth.end(), [](const auto& l, const auto& r) { return l.first > r.first; });
      for (std::size_t q = 0; q < std::min<std::size_t>(2, depth.size()); ++q) {
        const Point2& v = chain[depth[q].second];
        for (const Exact& lam : {Exact(1, 4), Exact(1, 2), Exact(3, 4)}) {
          const Exact ex = hix + lam * wx - Exact(v.x), ey = hiy + lam * wy - Exact(v.y);  // -u
          cand.emplace_back(-ex, -ey);
        }
      }
      for (const auto& [ux, uy] : cand) {
        if (sgn(-(ux * nx + uy * ny)) <= 0) continue;  // -u must leave through the lid
        if (ray_meets_interior(P, a, ux, uy) || ray_meets_interior(P, b, ux, uy)) continue;
        K.directions.emplace_back(ux, uy);
      }
      if (!K.directions.empty()) out.push_back(std::move(K));
    }
    steps += len;
    i = j;
  }
  return out;
}

// Pre-filter for clipping (exact): a whole curve strictly inside one open clip half-plane
// a x + b y + c > 0 is not given to the arrangement at all (no curve analysis). Circles: the
// disk's centre at signed distance > radius; limaçons: the disk around the pole of radius
// 2|O - s| + |k| (rational upper bounds of the square roots); segments: both end points.
Exact sqrt_upper(const Exact& q) {
  Exact r(std::nextafter(std::sqrt(std::max(0.0, q.get_d())), INFINITY) * (1 + 1e-9));
  while (r * r < q) r = 2 * r + 1;
  return r;
}
// A rational radius of a disk around the limaçon's pole that contains the whole curve:
// 2|O - s| + |k|, from rational upper bounds of the square roots.
Exact limacon_bounding_radius(const EquilibriumCurve& c) {
  return 2 * sqrt_upper(c.limacon->circle_radius2) + sqrt_upper(c.limacon->k2);
}
bool disk_outside(const detail::ArrOptions::HalfPlane& H, const ExactPoint2& C, const Exact& R2) {
  const Exact v = H.a * C.x + H.b * C.y + H.c;
  return v > 0 && v * v > R2 * (H.a * H.a + H.b * H.b);
}
bool curve_outside(const std::vector<detail::ArrOptions::HalfPlane>& hps, const EquilibriumCurve& c) {
  for (const auto& H : hps) {
    if (c.circle && disk_outside(H, c.circle->center, c.circle->radius2)) return true;
    if (c.limacon) {
      const Exact R = limacon_bounding_radius(c);
      if (disk_outside(H, c.limacon->pole, R * R)) return true;
    }
    if (c.segment) {
      auto val = [&](const QPoint& p) { return QuadNum(H.a) * p.x + QuadNum(H.b) * p.y + QuadNum(H.c); };
      if (val(c.segment->source).sign() > 0 && val(c.segment->target).sign() > 0) return true;
    }
  }
  return false;
}

// Pre-filter of whole circle / limaçon supports (exact; `CagingSetOptions::clip_two_level`):
// a support is not given to the arrangement when every point of it lies in the clipped open
// set U (docs/three-finger.md, "Clipping", "Whole supports"). Two sufficient conditions:
//  (1) outside K: the curve misses K' ∩ B, where K' ⊇ K is the intersection of the kept clip
//      half-planes and B the closed box around P they were made irredundant in, and the curve
//      lies in B (a disk D containing it lies in B). Then the curve misses K', so each of its
//      points is strictly outside one clip half-plane, i.e. in R² \ T_u for an admissible u.
//      For a circle: the circle misses the convex polygon Q = K' ∩ B iff D ∩ Q = ∅ or Q lies
//      in the open disk (Q is connected); for a limaçon: its bounding disk D misses Q.
//  (2) inside int P: a circle that meets no edge of P lies in int P or in its exterior, and
//      one of its points decides which (the topmost point (cx, cy + r), by the parity of the
//      edges above it, each compared exactly: y_e(cx) − cy > r iff both sides positive and
//      (y_e(cx) − cy)² > r²; not decided when cx is a vertex abscissa). A limaçon: its
//      bounding disk lies in int P (centre strictly inside, every edge farther than R).
struct SupportFilter {
  std::vector<std::pair<Exact, Exact>> Q;  // K' ∩ B, counterclockwise (empty: no half-planes)
  Exact bx0, by0, bx1, by1;                // B
  bool have_q = false;
};
// Squared distance from c to the closed segment p q (exact).
Exact dist2_segment(const Exact& cx, const Exact& cy, const Exact& px, const Exact& py, const Exact& qx,
                    const Exact& qy) {
  const Exact dx = qx - px, dy = qy - py, wx = cx - px, wy = cy - py;
  const Exact dd = dx * dx + dy * dy;
  Exact t = dd == 0 ? Exact(0) : Exact((wx * dx + wy * dy) / dd);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Exact ex = wx - t * dx, ey = wy - t * dy;
  return ex * ex + ey * ey;
}
SupportFilter support_filter(const Polygon& P, const std::vector<detail::ArrOptions::HalfPlane>& hps, double pad) {
  SupportFilter F;
  const auto bb = P.bbox();
  F.bx0 = Exact(bb.xmin - pad), F.bx1 = Exact(bb.xmax + pad), F.by0 = Exact(bb.ymin - pad), F.by1 = Exact(bb.ymax + pad);
  if (hps.empty()) return F;
  std::vector<std::pair<Exact, Exact>> poly{{F.bx0, F.by0}, {F.bx1, F.by0}, {F.bx1, F.by1}, {F.bx0, F.by1}};
  for (const auto& H : hps) {  // keep a x + b y + c <= 0
    std::vector<std::pair<Exact, Exact>> next;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto &p = poly[i], &q = poly[(i + 1) % poly.size()];
      const Exact vp = H.a * p.first + H.b * p.second + H.c, vq = H.a * q.first + H.b * q.second + H.c;
      if (vp <= 0) next.push_back(p);
      if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
        const Exact t = vp / (vp - vq);
        next.emplace_back(p.first + t * (q.first - p.first), p.second + t * (q.second - p.second));
      }
    }
    poly.swap(next);
    if (poly.empty()) break;
  }
  F.Q = std::move(poly);
  F.have_q = true;
  return F;
}
bool disk_in_box(const SupportFilter& F, const Exact& cx, const Exact& cy, const Exact& R2) {
  auto far = [&](const Exact& d) { return d >= 0 && d * d >= R2; };
  return far(cx - F.bx0) && far(F.bx1 - cx) && far(cy - F.by0) && far(F.by1 - cy);
}
// The closed disk (c, R2) misses the closed convex polygon Q (vertices counterclockwise).
bool disk_misses_convex(const std::vector<std::pair<Exact, Exact>>& Q, const Exact& cx, const Exact& cy, const Exact& R2) {
  if (Q.empty()) return true;
  bool inside = Q.size() >= 3;
  for (std::size_t i = 0; i < Q.size(); ++i) {
    const auto &p = Q[i], &q = Q[(i + 1) % Q.size()];
    if ((q.first - p.first) * (cy - p.second) - (q.second - p.second) * (cx - p.first) < 0) inside = false;
    if (dist2_segment(cx, cy, p.first, p.second, q.first, q.second) <= R2) return false;
  }
  return !inside;
}
bool support_droppable(const SupportFilter& F, const Polygon& P, const EquilibriumCurve& c) {
  const auto& V = P.vertices();
  const std::size_t n = V.size();
  if (c.circle) {
    const Exact &cx = c.circle->center.x, &cy = c.circle->center.y, &r2 = c.circle->radius2;
    if (F.have_q && disk_in_box(F, cx, cy, r2)) {
      bool all_in = !F.Q.empty();
      for (const auto& [x, y] : F.Q) {
        const Exact dx = x - cx, dy = y - cy;
        if (!(dx * dx + dy * dy < r2)) { all_in = false; break; }
      }
      if (all_in || disk_misses_convex(F.Q, cx, cy, r2)) return true;
    }
    // (2): no edge meets the circle, then the topmost point's parity.
    for (std::size_t i = 0; i < n; ++i) {
      const Exact px(V[i].x), py(V[i].y), qx(V[(i + 1) % n].x), qy(V[(i + 1) % n].y);
      const Exact dp = (px - cx) * (px - cx) + (py - cy) * (py - cy), dq = (qx - cx) * (qx - cx) + (qy - cy) * (qy - cy);
      const bool both_in = dp < r2 && dq < r2;
      if (!both_in && !(dist2_segment(cx, cy, px, py, qx, qy) > r2)) return false;
    }
    int above = 0;
    for (std::size_t i = 0; i < n; ++i) {
      Exact px(V[i].x), py(V[i].y), qx(V[(i + 1) % n].x), qy(V[(i + 1) % n].y);
      if (px == cx || qx == cx) return false;  // not decided here
      if ((px < cx) == (qx < cx)) continue;
      const Exact d = py + (qy - py) * (cx - px) / (qx - px) - cy;  // y_e(cx) - cy
      if (d > 0 && d * d > r2) ++above;
    }
    return above % 2 == 1;
  }
  if (c.limacon) {
    const Exact R = limacon_bounding_radius(c);
    const Exact R2 = R * R, &sx = c.limacon->pole.x, &sy = c.limacon->pole.y;
    if (F.have_q && disk_in_box(F, sx, sy, R2) && disk_misses_convex(F.Q, sx, sy, R2)) return true;
    if (!strictly_inside(P, sx, sy)) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (!(dist2_segment(sx, sy, Exact(V[i].x), Exact(V[i].y), Exact(V[(i + 1) % n].x), Exact(V[(i + 1) % n].y)) > R2))
        return false;
    return true;
  }
  return false;
}

struct UnionFind {
  std::vector<std::size_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  std::size_t find(std::size_t x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(std::size_t a, std::size_t b) { p[find(a)] = find(b); }
};

}  // namespace

CagingSet caging_set(const Polygon& P, const Point2& a, const Point2& b,
                     const PlacementOracle& oracle_in, const CagingSetOptions& options) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    throw InputError(InputErrorCode::bad_finger, "base finger coordinates must be finite");
  if (a == b) throw InputError(InputErrorCode::bad_finger, "the base fingers coincide");
  if (P.locate(a) < 0) throw InputError(InputErrorCode::bad_finger, "base finger a is inside the polygon");
  if (P.locate(b) < 0) throw InputError(InputErrorCode::bad_finger, "base finger b is inside the polygon");
  const auto t_start = detail::ThreadCpuClock::now();
  CagingSet out;
  EquilibriumCurveStats stats;
  out.curves = equilibrium_curves(P, a, b, options.curves, &stats);
  out.timings.curves = detail::cpu_seconds_since(t_start);

  // Scene size: P and the base fingers (the curves stay within a few diameters of it).
  auto bb = P.bbox();
  double xmin = std::min({bb.xmin, a.x, b.x}), xmax = std::max({bb.xmax, a.x, b.x});
  double ymin = std::min({bb.ymin, a.y, b.y}), ymax = std::max({bb.ymax, a.y, b.y});
  const double diag = std::hypot(xmax - xmin, ymax - ymin);
  const double tol = options.polyline_tolerance * diag;

  // The clip half-planes (translation escape), computed once: the pre-filter below and the
  // arrangement's exact clipping use them.
  const std::vector<detail::ArrOptions::HalfPlane> clip_hps =
      options.clip_pieces ? escape_halfplanes(P, a, b, 4 * diag + 1) : std::vector<detail::ArrOptions::HalfPlane>{};
  const SupportFilter sfilter = support_filter(P, clip_hps, 4 * diag + 1);

  // Supports, identified by their canonical integer polynomial.
  std::map<std::string, std::size_t> support_of_key;
  std::vector<std::size_t> support_of_curve(out.curves.size());
  std::vector<detail::ArrInput> inputs;
  std::vector<std::vector<Point2>> curve_poly(out.curves.size());
  std::map<std::string, bool> piece_seen;
  std::vector<detail::IntPoly2> support_poly;
  for (std::size_t i = 0; i < out.curves.size(); ++i) {
    const EquilibriumCurve& c = out.curves[i];
    curve_poly[i] = c.polyline(tol);
    RPoly f;
    std::optional<QPoint> crossing;
    if (c.circle) f = circle_poly(*c.circle);
    else if (c.limacon) f = limacon_poly(*c.limacon);
    else f = line_poly(c.segment->source, c.segment->target, &crossing);
    const detail::IntPoly2 g = canonical(f);
    const std::string key = poly_string(g);
    auto [it, fresh] = support_of_key.try_emplace(key, out.supports.size());
    if (fresh) {
      CurveSupport s;
      s.type = c.type;
      s.whole_curve = !c.segment.has_value();
      s.equation = key + " = 0";
      out.supports.push_back(s);
      support_poly.push_back(g);
    }
    support_of_curve[i] = it->second;
    out.supports[it->second].curves.push_back(i);
    if (c.segment) {
      const QPoint &p = c.segment->source, &q = c.segment->target;
      if (p == q) continue;
      if (curve_outside(clip_hps, c)) {
        ++out.counts.clip_curves_skipped;
        continue;
      }
      std::vector<QPoint> cuts{p};
      // Split at the conjugate lines' crossing (a singular point of the product curve).
      if (crossing) {
        const QPoint& x = *crossing;
        const bool inside = cross(q - p, x - p).sign() == 0 && dot(x - p, q - p).sign() > 0 &&
                            dot(x - q, p - q).sign() > 0;
        if (inside) cuts.push_back(x);
      }
      cuts.push_back(q);
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const std::string pk = key + "|" + cuts[k].x.str() + "," + cuts[k].y.str() + "|" +
                               cuts[k + 1].x.str() + "," + cuts[k + 1].y.str();
        if (!piece_seen.emplace(pk, true).second) continue;
        detail::ArrInput in;
        in.kind = detail::ArrInput::Kind::line_piece;
        in.poly = g;
        in.p = cuts[k];
        in.q = cuts[k + 1];
        in.tag = static_cast<long>(it->second);
        inputs.push_back(std::move(in));
      }
    }
  }
  // Circles and limaçons: the covered pieces (certified), else the whole curve.
  for (std::size_t si = 0; si < out.supports.size(); ++si) {
    CurveSupport& s = out.supports[si];
    if (!s.whole_curve) continue;  // segments: inserted above
    {
      bool all_outside = !clip_hps.empty();
      for (std::size_t ci : s.curves)
        if (!curve_outside(clip_hps, out.curves[ci])) {
          all_outside = false;
          break;
        }
      // The whole support (one circle / limaçon: its curves' polynomial) in U: the first
      // curve's geometry describes it.
      if (!all_outside && options.clip_pieces && options.clip_two_level &&
          support_droppable(sfilter, P, out.curves[s.curves.front()])) {
        all_outside = true;
        ++out.counts.clip_supports_dropped;
      }
      if (all_outside) {
        out.counts.clip_curves_skipped += s.curves.size();
        s.whole_curve = false;  // nothing of it is inserted
        continue;
      }
    }
    detail::ArrInput in;
    in.kind = detail::ArrInput::Kind::whole_curve;
    in.poly = support_poly[si];
    in.tag = static_cast<long>(si);
    if (const auto& L = out.curves[s.curves.front()].limacon) {
      // z = s + ρ e with |ρ| = |2 (O - s).e + k| <= 2 |O - s| + |k|: a disk around the pole
      // (clipping's bounding boxes only; padded outwards)
      const double l = std::hypot(Exact(L->circle_center.x - L->pole.x).get_d(), Exact(L->circle_center.y - L->pole.y).get_d());
      const double r = 2 * l + std::sqrt(L->k2.get_d());
      in.bound_cx = L->pole.x.get_d(), in.bound_cy = L->pole.y.get_d();
      in.bound_r = r * (1 + 1e-9) + 1e-9 * (1 + std::abs(in.bound_cx) + std::abs(in.bound_cy));
    }
    if (options.curve_pieces) {
      std::vector<const EquilibriumCurve*> cs;
      for (std::size_t ci : s.curves) cs.push_back(&out.curves[ci]);
      if (auto cov = support_coverage(cs, diag)) {
        in.kind = detail::ArrInput::Kind::curve_pieces;
        in.cuts = std::move(cov->cuts);
        in.samples = std::move(cov->samples);
        s.whole_curve = false;
      }
    }
    ++(s.whole_curve ? out.counts.supports_whole : out.counts.supports_in_pieces);
    inputs.push_back(std::move(in));
  }
  // ∂P: tags -1 - edge index.
  const std::size_t n = P.size();
  const auto& V = P.vertices();
  for (std::size_t e = 0; e < n; ++e) {
    const QPoint p(V[e]), q(V[(e + 1) % n]);
    detail::ArrInput in;
    in.kind = detail::ArrInput::Kind::polygon_edge;
    in.poly = canonical(line_poly(p, q, nullptr));
    in.p = p;
    in.q = q;
    in.tag = -1 - static_cast<long>(e);
    inputs.push_back(std::move(in));
  }
  out.counts.supports = out.supports.size();

  const auto t_arr = detail::ThreadCpuClock::now();
  detail::ArrOptions aopt;
  aopt.polyline_points = options.arrangement_polyline_points;
  aopt.polyline_step = diag / 400;
  aopt.shared_lines = options.shared_sample_lines;
  aopt.second_samples = options.second_interior_points;
  if (options.clip_pieces) {
    aopt.clip_outside = clip_hps;
    aopt.clip_polygon_interior = true;
    if (options.clip_pockets) aopt.clip_pockets = escape_pockets(P, a, b);
    aopt.clip_two_level = options.clip_two_level;
  }
  detail::ArrResult arr = detail::build_arrangement(inputs, aopt);
  out.timings.arrangement = arr.seconds_build;
  out.timings.samples = arr.seconds_samples;
  out.timings.polylines = arr.seconds_polylines;
  out.counts.arrangement_vertices = arr.vertices;
  out.counts.arrangement_edges = arr.edges.size();
  out.counts.faces = arr.faces.size();
  out.counts.sample_lines = arr.slab_lines;
  out.counts.sample_lines_skipped = arr.slab_lines_skipped;
  out.counts.faces_searched = arr.faces_searched;
  out.counts.faces_sampled_by_ulps = arr.faces_sampled_by_ulps;
  out.counts.piece_arcs_kept = arr.piece_arcs_kept;
  out.counts.piece_arcs_dropped = arr.piece_arcs_dropped;
  out.counts.clip_halfplanes = aopt.clip_outside.size();
  out.counts.clip_arcs = arr.clip_arcs;
  out.counts.clip_dropped_outside = arr.clip_dropped_by_box + arr.clip_subarcs_outside;
  out.counts.clip_dropped_inside = arr.clip_subarcs_inside;
  out.counts.clip_kept = arr.clip_subarcs_kept;
  out.counts.clip_pockets = aopt.clip_pockets.size();
  for (const auto& K : aopt.clip_pockets) out.counts.clip_pocket_directions += K.directions.size();
  out.counts.clip_dropped_pocket = arr.clip_subarcs_pocket;
  out.timings.clip = arr.seconds_clip;
  (void)t_arr;

  // Edges: which polygon edge / support / curves; mergeable or not.
  const double margin = options.merge_margin * diag;
  std::vector<char> mergeable(arr.edges.size(), 0);
  for (std::size_t i = 0; i < arr.edges.size(); ++i) {
    detail::ArrEdge& E = arr.edges[i];
    ArrangementPiece pc;
    pc.source = E.source;
    pc.target = E.target;
    pc.polyline = E.polyline;
    pc.face_left = E.face_left;
    pc.face_right = E.face_right;
    bool unknown_support = E.tags.empty();
    bool covered_maybe = false;
    for (long tag : E.tags) {
      if (tag < 0) {
        const std::size_t e = static_cast<std::size_t>(-1 - tag);
        if (seg_dist(E.midpoint, V[e], V[(e + 1) % n]) <= 1e-9 * diag + tol) pc.polygon_edge = static_cast<long>(e);
        continue;
      }
      pc.support = tag;
      const CurveSupport& s = out.supports[static_cast<std::size_t>(tag)];
      // Segment pieces and covered arcs are inserted exactly: never merged across.
      if (!s.whole_curve) covered_maybe = true;
      for (std::size_t ci : s.curves) {
        const double dd = polyline_dist(E.midpoint, curve_poly[ci]);
        if (dd <= 10 * tol) pc.curves.push_back(ci);
        if (dd <= margin || out.curves[ci].parameter.full_circle) covered_maybe = true;
      }
    }
    if (pc.support < 0 && pc.polygon_edge < 0) unknown_support = true;
    mergeable[i] = options.merge_faces && pc.polygon_edge < 0 && !unknown_support && !covered_maybe;
    // Only an arc of a whole circle / limaçon far from all its pieces is known to carry none.
    pc.may_carry_equilibrium = !(pc.support >= 0 && !covered_maybe && !unknown_support);
    out.pieces.push_back(std::move(pc));
  }

  // Faces: inside / outside int P by crossing ∂P edges (exact combinatorics, BFS from the
  // unbounded face).
  const std::size_t F = arr.faces.size();
  out.faces.resize(F);
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(F);  // (face, edge)
  for (std::size_t i = 0; i < arr.edges.size(); ++i) {
    adj[arr.edges[i].face_left].push_back({arr.edges[i].face_right, i});
    adj[arr.edges[i].face_right].push_back({arr.edges[i].face_left, i});
  }
  std::vector<int> inside(F, -1);
  std::vector<std::size_t> stack;
  for (std::size_t f = 0; f < F; ++f)
    if (arr.faces[f].unbounded) inside[f] = 0, stack.push_back(f);
  while (!stack.empty()) {
    const std::size_t f = stack.back();
    stack.pop_back();
    for (auto [g, e] : adj[f]) {
      if (inside[g] >= 0) continue;
      inside[g] = out.pieces[e].polygon_edge >= 0 ? 1 - inside[f] : inside[f];
      stack.push_back(g);
    }
  }
  for (std::size_t f = 0; f < F; ++f) {
    CagingFace& cf = out.faces[f];
    const detail::ArrFace& af = arr.faces[f];
    cf.bounded = !af.unbounded;
    cf.inside_polygon = inside[f] == 1;
    cf.has_interior_point = af.has_sample;
    cf.interior_point = af.sample;
    cf.has_second_point = af.has_second_sample;
    cf.second_point = af.second_sample;
    cf.area = af.area;
    if (!af.unbounded && !af.boundary.empty())
      for (auto [e, fwd] : af.boundary.front()) {
        const auto& pl = arr.edges[e].polyline;
        if (fwd) cf.outline.insert(cf.outline.end(), pl.begin(), pl.end() - 1);
        else cf.outline.insert(cf.outline.end(), pl.rbegin(), pl.rend() - 1);
      }
    for (const auto& cyc : af.boundary)
      for (auto [e, fwd] : cyc) {
        cf.boundary_pieces.push_back(e);
        for (std::size_t ci : out.pieces[e].curves) cf.boundary_curves.push_back(ci);
      }
    std::sort(cf.boundary_curves.begin(), cf.boundary_curves.end());
    cf.boundary_curves.erase(std::unique(cf.boundary_curves.begin(), cf.boundary_curves.end()),
                             cf.boundary_curves.end());
    if (cf.has_interior_point && cf.inside_polygon != (P.locate(cf.interior_point) < 0))
      throw std::logic_error("caging_set: face sample disagrees with the inside/outside structure");
  }

  // Regions: outside faces merged across mergeable edges.
  UnionFind uf(F);
  for (std::size_t i = 0; i < arr.edges.size(); ++i)
    if (mergeable[i] && !out.faces[arr.edges[i].face_left].inside_polygon &&
        !out.faces[arr.edges[i].face_right].inside_polygon)
      uf.unite(arr.edges[i].face_left, arr.edges[i].face_right);
  std::map<std::size_t, std::size_t> region_of_root;
  for (std::size_t f = 0; f < F; ++f) {
    if (out.faces[f].inside_polygon) continue;
    ++out.counts.faces_outside;
    auto [it, fresh] = region_of_root.try_emplace(uf.find(f), out.regions.size());
    if (fresh) out.regions.emplace_back();
    CagingRegion& r = out.regions[it->second];
    r.faces.push_back(f);
    if (!out.faces[f].bounded) r.bounded = false;
    r.area += out.faces[f].area;
    out.faces[f].region = it->second;
  }
  out.counts.regions = out.regions.size();

  // Labels.
  const auto t_lab = detail::ThreadCpuClock::now();
  std::unique_ptr<PlacementDecider> decider;
  PlacementOracle oracle = oracle_in;
  if (!oracle) {
    decider = std::make_unique<PlacementDecider>(P);
    oracle = [&decider](const Point2& x, const Point2& y, const Point2& z) {
      return decider->decide(x, y, z).verdict;
    };
  }
  // The third finger far away: only (a, b) can cage (thesis 5.3).
  const Point2 far{xmax + 10 * diag + 1, ymax + 10 * diag + 1};
  const PlacementVerdict far_verdict = oracle(a, b, far);
  ++out.counts.oracle_calls;
  out.base_pair_cages = far_verdict == PlacementVerdict::caging;
  for (CagingRegion& r : out.regions) {
    if (out.base_pair_cages) {
      r.label = PlacementVerdict::caging;
      r.method = "base pair cages: all of F";
      continue;
    }
    if (!r.bounded) {
      r.label = far_verdict;
      r.method = "unbounded: the third finger far away";
      continue;
    }
    const CagingFace* with_sample = nullptr;
    for (std::size_t f : r.faces)
      if (out.faces[f].has_interior_point) {
        with_sample = &out.faces[f];
        break;
      }
    if (!with_sample) {
      r.label = PlacementVerdict::undecided;
      r.method = "no certified interior point";
      continue;
    }
    r.interior_point = with_sample->interior_point;
    r.label = oracle(a, b, r.interior_point);
    ++out.counts.oracle_calls;
    r.method = "oracle";
  }
  for (std::size_t f = 0; f < F; ++f) {
    CagingFace& cf = out.faces[f];
    if (cf.inside_polygon) continue;
    cf.label = out.regions[cf.region].label;
    if (cf.label == PlacementVerdict::caging) {
      ++out.counts.caging_faces;
      out.caging_area += cf.area;
    }
    if (cf.label == PlacementVerdict::undecided) ++out.counts.undecided_faces;
  }
  out.timings.labels = detail::cpu_seconds_since(t_lab);

  // K(a, b): pieces between a caging and a non-caging face (∂P excluded).
  for (std::size_t i = 0; i < out.pieces.size(); ++i) {
    ArrangementPiece& pc = out.pieces[i];
    if (pc.polygon_edge >= 0) continue;
    const CagingFace &l = out.faces[pc.face_left], &r = out.faces[pc.face_right];
    if (l.inside_polygon || r.inside_polygon) continue;
    const bool k = (l.label == PlacementVerdict::caging && r.label == PlacementVerdict::non_caging) ||
                   (r.label == PlacementVerdict::caging && l.label == PlacementVerdict::non_caging);
    if (k) {
      pc.on_caging_curve = true;
      out.caging_curve.push_back(i);
    }
  }
  out.counts.caging_curve_pieces = out.caging_curve.size();
  out.timings.total = detail::cpu_seconds_since(t_start);
  return out;
}

}  // namespace cagekit::three_finger
