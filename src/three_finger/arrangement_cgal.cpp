// SPDX-License-Identifier: GPL-3.0-or-later
// The exact arrangement behind caging_set.cpp: CGAL::Arr_algebraic_segment_traits_2 over GMP
// integers (arrangement_cgal.hpp). This is the project's only translation unit with CGAL's
// algebraic kernel (compile cost: about a minute, ~2 GB of compiler memory).
#include "three_finger/arrangement_cgal.hpp"

// CORE's number types: the algebraic kernel needs a big-float interval type, which the GMP
// arithmetic kernel only has with MPFI (not installed); CORE (header-only in CGAL 5) has one.
#ifndef CGAL_USE_CORE
#define CGAL_USE_CORE 1
#endif
#include <CGAL/CORE_arithmetic_kernel.h>
#include <CGAL/Arr_algebraic_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <climits>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "cagekit/geometry/errors.hpp"


#if defined(__SANITIZE_ADDRESS__)
// Under LeakSanitizer (CAGEKIT_SANITIZE builds only): CGAL's algebraic kernel keeps process-wide
// curve and status-line caches (a singleton with reference-counted handles) that are never
// released. They are reported as leaks at exit by every program that builds an arrangement (the
// CLI, the tests); they are not ours to free, so they are suppressed here, next to their cause.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:Xy_coordinate_2\nleak:Curve_analysis_2\nleak:Algebraic_curve_kernel_2\n"
         "leak:Curved_kernel_via_analysis_2\nleak:Status_line_CA_1\nleak:Bitstream_descartes\n"
         "leak:CORE::\nleak:build_arrangement\n";
}
#endif

namespace cagekit::three_finger::detail {
namespace {

using Integer = CGAL::CORE_arithmetic_kernel::Integer;
using Traits = CGAL::Arr_algebraic_segment_traits_2<Integer>;
using Arr = CGAL::Arrangement_2<Traits>;
using Polynomial_2 = Traits::Polynomial_2;
using Polynomial_1 = Traits::Algebraic_kernel_d_1::Polynomial_1;
using Curve = Traits::Curve_2;
using XCurve = Traits::X_monotone_curve_2;
using Point = Traits::Point_2;
using Alg = Traits::Algebraic_real_1;
using Bound = Traits::Bound;


[[noreturn]] void unsupported(const std::string& what) {
  throw InputError(InputErrorCode::unsupported, "caging-set arrangement: " + what);
}

Integer gz(const mpz_class& z) { return Integer(z.get_mpz_t()); }
Bound gq(const mpq_class& q) { return Bound(q.get_mpq_t()); }
Bound gq(double d) { return gq(mpq_class(d)); }

// Integer coefficients of a rational polynomial c0 + c1 t + c2 t^2 (primitive not required).
Polynomial_1 int_poly1(const std::vector<mpq_class>& c) {
  mpz_class l = 1;
  for (const auto& v : c) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  std::vector<Integer> z;
  for (const auto& v : c) {
    mpq_class s = v * l;
    z.push_back(gz(s.get_num()));
  }
  return Polynomial_1(z.begin(), z.end());
}

Polynomial_2 to_cgal(const IntPoly2& p) {
  using PT = CGAL::Polynomial_traits_d<Polynomial_2>;
  std::vector<std::pair<CGAL::Exponent_vector, Integer>> mon;
  for (const auto& [i, j, c] : p.terms)
    if (c != 0) mon.emplace_back(CGAL::Exponent_vector(i, j), gz(c));
  return PT::Construct_polynomial()(mon.begin(), mon.end());
}

Alg to_alg(const QuadNum& v) {
  if (v.is_rational()) return Alg(gq(v.alpha()));
  // root of (t - alpha)^2 - beta^2 D: the larger one when beta > 0.
  const mpq_class a = v.alpha(), b = v.beta(), D = v.radicand();
  const Polynomial_1 p = int_poly1({a * a - b * b * D, -2 * a, mpq_class(1)});
  return Traits::Algebraic_kernel_d_1().construct_algebraic_real_1_object()(p, b > 0 ? 1 : 0);
}

const Traits& traits() {
  static const Traits t;
  return t;
}

Curve curve_of(const Polynomial_2& f) { return traits().construct_curve_2_object()(f); }

// The exact point (x, y) with coordinates in one field Q(sqrt D), as a point of an auxiliary
// rational curve through it: the line through (alpha_x, alpha_y) with direction (beta_x,
// beta_y) (conjugation moves the point along it), a pair of horizontal lines, or y = y0.
Point to_point(const QPoint& P) {
  const QuadNum &x = P.x, &y = P.y;
  if (x.is_rational() && y.is_rational()) return Point(gq(x.alpha()), gq(y.alpha()));
  if (!x.is_rational()) {
    if (!y.is_rational() && x.radicand() != y.radicand())
      unsupported("a point with coordinates in two different quadratic fields");
    const mpq_class bx = x.beta(), by = y.is_rational() ? mpq_class(0) : mpq_class(y.beta());
    const mpq_class ax = x.alpha(), ay = y.alpha();
    // by (X - ax) - bx (Y - ay) = 0
    mpq_class c0 = -by * ax + bx * ay, c1 = by, c2 = -bx;
    mpz_class l = 1;
    for (auto* v : {&c0, &c1, &c2}) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v->get_den_mpz_t());
    IntPoly2 line;
    for (auto [i, j, v] : {std::tuple<int, int, mpq_class*>{0, 0, &c0}, {1, 0, &c1}, {0, 1, &c2}}) {
      mpq_class s = *v * l;
      line.terms.emplace_back(i, j, s.get_num());
    }
    return Point(to_alg(x), curve_of(to_cgal(line)), 0);
  }
  // x rational, y = a + b sqrt D: the curve (Y - a)^2 - b^2 D = 0, arc 1 is the upper line.
  const mpq_class a = y.alpha(), b = y.beta(), D = y.radicand();
  mpq_class c[3] = {a * a - b * b * D, -2 * a, mpq_class(1)};
  mpz_class l = 1;
  for (auto& v : c) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  IntPoly2 hp;
  for (int j = 0; j <= 2; ++j) {
    mpq_class s = c[j] * l;
    hp.terms.emplace_back(0, j, s.get_num());
  }
  return Point(Alg(gq(x.alpha())), curve_of(to_cgal(hp)), b > 0 ? 1 : 0);
}

std::string point_string(const Point& p, const std::pair<double, double>& xd) {
  std::ostringstream os;
  CGAL::IO::set_pretty_mode(os);
  const Alg& x = p.x();
  os << "x = root of " << x.polynomial() << " in [" << x.low() << ", " << x.high() << "]"
     << ", y on arc " << p.arcno() << " of " << p.curve().polynomial_2() << " = 0  (approx "
     << xd.first << ", " << xd.second << ")";
  return os.str();
}

// The polynomial in double, scaled by a power of two so that the largest coefficient is about
// 1 (drawing only).
struct DPoly {
  std::vector<std::tuple<int, int, double>> t;
  DPoly() = default;
  explicit DPoly(const IntPoly2& p) {
    long emax = LONG_MIN;
    for (const auto& [i, j, c] : p.terms) {
      long e = 0;
      if (c != 0) mpz_get_d_2exp(&e, c.get_mpz_t()), emax = std::max(emax, e);
    }
    for (const auto& [i, j, c] : p.terms) {
      long e = 0;
      const double m = mpz_get_d_2exp(&e, c.get_mpz_t());
      t.emplace_back(i, j, std::ldexp(m, static_cast<int>(e - emax)));
    }
  }
  // g(y) = f(x, y) and g'(y).
  std::pair<double, double> at(double x, double y) const {
    double g = 0, dg = 0;
    for (const auto& [i, j, c] : t) {
      const double xi = std::pow(x, i);
      g += c * xi * std::pow(y, j);
      if (j > 0) dg += c * xi * j * std::pow(y, j - 1);
    }
    return {g, dg};
  }
};

// What bounds an x-monotone arc of the curve in y (for candidate filtering, made conservative
// by padding): lines and pairs of lines are monotone (end points bound the arc); a circle's
// arc also reaches cy +- r when cx is in its x-range; other curves use CGAL's Arc_2::bbox.
struct Shape {
  enum Kind { lines, circle, other } kind = other;
  double cx = 0, cy = 0, r = 0;
};
Shape shape_of(const IntPoly2& p) {
  int deg = 0;
  mpq_class xx, yy, xy, x, y, c;
  for (const auto& [i, j, v] : p.terms) {
    if (v == 0) continue;
    deg = std::max(deg, i + j);
    if (i == 2 && j == 0) xx = v;
    if (i == 0 && j == 2) yy = v;
    if (i == 1 && j == 1) xy = v;
    if (i == 1 && j == 0) x = v;
    if (i == 0 && j == 1) y = v;
    if (i == 0 && j == 0) c = v;
  }
  Shape s;
  if (deg <= 1) s.kind = Shape::lines;
  else if (deg == 2 && xy == 0 && xx == yy && xx != 0) {
    s.kind = Shape::circle;
    const mpq_class cx = -x / (2 * xx), cy = -y / (2 * xx);
    const mpq_class r2 = cx * cx + cy * cy - c / xx;
    s.cx = cx.get_d(), s.cy = cy.get_d(), s.r = std::sqrt(std::max(0.0, r2.get_d()));
  } else if (deg == 2) {
    s.kind = Shape::lines;  // our only other quadratics: conjugate pairs of lines
  }
  return s;
}

// Rational bounds lo <= y(p) <= hi from the point's isolating interval, as doubles rounded
// outwards (nextafter after round-to-nearest). Cheap: no refinement to double precision
// (Point_2::to_double refines the bitstream tree to 53 bits, which was 70 % of the sample
// phase). Used for pruning and for proposing y*; every decision is then made exactly.
std::pair<double, double> y_bounds(const Point& p) {
  const double lo = CGAL::to_double(p.xy().lower_bound_y());
  const double hi = CGAL::to_double(p.xy().upper_bound_y());
  return {std::nextafter(lo, -INFINITY), std::nextafter(hi, INFINITY)};
}

using AK1 = Traits::Algebraic_kernel_d_1;

// The fiber of a curve over a RATIONAL x0: the real roots of the univariate integer polynomial
// f(x0, y) (numerators of f(p/q, y) q^deg_x), isolated by the univariate Descartes method, in
// increasing order. Much cheaper than CGAL's status line at x0, which runs the bivariate
// bitstream machinery even when x0 is rational. ok = false when f(x0, .) drops degree or has
// a multiple root (x0 is an event of the curve: then its arc numbers are not simply the root
// indices, and the caller falls back). For x0 not an event, the arc with number k (counted
// from the bottom, CGAL's arcno) passes through the k-th root.
struct Fiber {
  bool ok = false;
  std::vector<Alg> roots;
};
Fiber fiber_at(const Curve& cv, const mpq_class& x0) {
  Fiber out;
  const Polynomial_2 f = cv.polynomial_2();
  const int dy = f.degree();
  if (dy < 1) return out;
  int dx = 0;
  for (int j = 0; j <= dy; ++j) dx = std::max(dx, f[j].degree());
  const Integer p = gz(x0.get_num()), q = gz(x0.get_den());
  std::vector<Integer> ppow(dx + 1, Integer(1)), qpow(dx + 1, Integer(1));
  for (int i = 1; i <= dx; ++i) ppow[i] = ppow[i - 1] * p, qpow[i] = qpow[i - 1] * q;
  std::vector<Integer> c(dy + 1, Integer(0));
  for (int j = 0; j <= dy; ++j) {
    const auto& a = f[j];
    if (CGAL::is_zero(a)) continue;
    for (int i = 0; i <= a.degree(); ++i) c[j] += a[i] * ppow[i] * qpow[dx - i];
  }
  if (CGAL::is_zero(c[dy])) return out;
  const Polynomial_1 g(c.begin(), c.end());
  std::vector<std::pair<Alg, AK1::Multiplicity_type>> r;
  AK1().solve_1_object()(g, std::back_inserter(r));
  for (const auto& [root, m] : r)
    if (m != 1) return out;
  for (auto& [root, m] : r) out.roots.push_back(root);
  out.ok = true;
  return out;
}

// Outward double bounds of an algebraic real, from its isolating interval.
std::pair<double, double> bounds_of(const Alg& a) {
  return {std::nextafter(CGAL::to_double(a.low()), -INFINITY),
          std::nextafter(CGAL::to_double(a.high()), INFINITY)};
}

// The covered part of a bounded curve (ArrInput::Kind::curve_pieces). Exact throughout: the
// x-monotone arcs of the whole real curve (CGAL's make_x_monotone: they end at the curve's
// x-extreme and singular points) are split at the cut points lying in their interior; arcs
// meeting at a point that is neither a cut point nor met by more than two arc ends are joined
// into chains (union-find), so a chain is a connected part of the curve with no cut point and no
// node inside. Whether a chain is covered can only change at a cut point, so one sample on it
// decides it; the caller's samples are located exactly (x-range, then compare_y_at_x = EQUAL).
// A chain is dropped only when some sample on it says "not covered" and none says "covered".
std::vector<XCurve> covered_pieces(const Curve& cv, const ArrInput& in, ArrResult& res) {
  std::vector<XCurve> arcs;
  {
    std::vector<boost::variant<Point, XCurve>> parts;
    traits().make_x_monotone_2_object()(cv, std::back_inserter(parts));
    for (auto& part : parts)
      if (const XCurve* xc = boost::get<XCurve>(&part)) arcs.push_back(*xc);
  }
  const auto equal = traits().equal_2_object();
  const auto cmp_y = traits().compare_y_at_x_2_object();
  const auto split = traits().split_2_object();
  auto on_arc = [&](const Point& p, const XCurve& xc) {
    return !xc.is_vertical() && xc.is_in_x_range(p.x()) && cmp_y(p, xc) == CGAL::EQUAL;
  };
  auto is_end = [&](const Point& p, const XCurve& xc) {
    return equal(p, xc.curve_end(CGAL::ARR_MIN_END)) || equal(p, xc.curve_end(CGAL::ARR_MAX_END));
  };
  std::vector<Point> cuts;
  for (const QPoint& c : in.cuts) cuts.push_back(to_point(c));
  for (const Point& c : cuts) {
    std::vector<XCurve> next;
    next.reserve(arcs.size() + 1);
    for (const XCurve& xc : arcs) {
      if (on_arc(c, xc) && !is_end(c, xc)) {
        XCurve l, r;
        split(xc, c, l, r);
        next.push_back(l);
        next.push_back(r);
      } else {
        next.push_back(xc);
      }
    }
    arcs.swap(next);
  }
  // Chains: join arcs at shared end points that are not cuts and have exactly two arc ends.
  const std::size_t m = arcs.size();
  std::vector<std::size_t> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  struct End {
    Point p;
    std::vector<std::size_t> arcs;
  };
  std::vector<End> ends;
  for (std::size_t i = 0; i < m; ++i)
    for (auto ce : {CGAL::ARR_MIN_END, CGAL::ARR_MAX_END}) {
      const Point p = arcs[i].curve_end(ce);
      bool found = false;
      for (End& e : ends)
        if (equal(e.p, p)) {
          e.arcs.push_back(i);
          found = true;
          break;
        }
      if (!found) ends.push_back({p, {i}});
    }
  for (const End& e : ends) {
    if (e.arcs.size() != 2) continue;
    bool cut = false;
    for (const Point& c : cuts)
      if (equal(c, e.p)) {
        cut = true;
        break;
      }
    if (!cut) parent[find(e.arcs[0])] = find(e.arcs[1]);
  }
  // 0: unsampled, 1: covered, 2: not covered, 3: conflicting.
  std::vector<int> state(m, 0);
  for (const auto& [z, covered] : in.samples) {
    const Point Z = to_point(z);
    for (std::size_t i = 0; i < m; ++i) {
      if (!on_arc(Z, arcs[i]) || is_end(Z, arcs[i])) continue;
      int& st = state[find(i)];
      const int v = covered ? 1 : 2;
      st = st == 0 ? v : (st == v ? v : 3);
      break;
    }
  }
  std::vector<XCurve> out;
  std::vector<char> counted(m, 0);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t r = find(i);
    const int st = state[r];
    if (!counted[r]) {
      counted[r] = 1;
      if (st == 0) ++res.piece_chains_unsampled;
      if (st == 3) ++res.piece_chains_conflicting;
    }
    if (st == 2) {
      ++res.piece_arcs_dropped;
      continue;
    }
    ++res.piece_arcs_kept;
    out.push_back(arcs[i]);
  }
  return out;
}


// ---------------------------------------------------------------------------------------------
// Clipping (ArrOptions::clip_outside, clip_polygon_interior). Exact: the x-range of an arc is
// cut at every abscissa where its curve meets a clip line or the line of a polygon edge that can
// meet the arc (real roots of a univariate integer polynomial); between two consecutive cuts the
// arc meets none of them, so (being connected) it lies entirely on one side of every clip line
// and entirely inside or outside the polygon, and one exact point classifies it. The arc is split
// (CGAL, exact) only where the verdict changes. Doubles only choose which lines / edges can meet
// an arc (rigorous, outward-padded boxes) and propose rational sample abscissae, verified exactly.

// A rigorous box around an x-monotone arc: x from the isolating intervals of its end points,
// y from the end points' intervals and, inside, a bound of the whole curve (circle: cy +- r
// when cx is in range; limaçon: the caller's disk, at the x-range's nearest point to its
// centre; lines: none). Everything padded by 1e-9 relative. nullopt: no bound known (other
// curves of degree > 2 without a disk).
struct Disk {
  double cx = 0, cy = 0, r = -1;
};
std::optional<CGAL::Bbox_2> arc_box(const XCurve& xc, const Shape& sh, const Disk& disk) {
  const Point p = xc.curve_end(CGAL::ARR_MIN_END), q = xc.curve_end(CGAL::ARR_MAX_END);
  const auto [px0, px1] = bounds_of(p.x());
  const auto [qx0, qx1] = bounds_of(q.x());
  const auto [py0, py1] = y_bounds(p);
  const auto [qy0, qy1] = y_bounds(q);
  double x0 = std::min(px0, qx0), x1 = std::max(px1, qx1);
  double y0 = std::min(py0, qy0), y1 = std::max(py1, qy1);
  if (sh.kind == Shape::circle) {
    const double pr = 1e-9 * (1 + std::abs(sh.cx) + std::abs(sh.cy) + sh.r);
    // An x-monotone arc of a circle lies on one half (arc 0: the lower, 1: the upper; CGAL
    // numbers the arcs over an x by increasing y). The lower half y = cy - sqrt(r² - (x - cx)²)
    // is convex, so over the arc's x-range its maximum is at an end point and its minimum is
    // cy - r when cx is in the range (at an end point otherwise); the upper half likewise.
    if (sh.cx >= x0 - pr && sh.cx <= x1 + pr) {
      if (xc.arcno() != 1) y0 = std::min(y0, sh.cy - sh.r - pr);
      if (xc.arcno() != 0) y1 = std::max(y1, sh.cy + sh.r + pr);
    }
  } else if (sh.kind == Shape::other) {
    if (!(disk.r >= 0)) return std::nullopt;
    // the disk's half-height over [x0, x1]: at the abscissa nearest its centre
    const double dx = disk.cx < x0 ? x0 - disk.cx : (disk.cx > x1 ? disk.cx - x1 : 0.0);
    const double hh = dx >= disk.r ? 0.0 : std::sqrt(disk.r * disk.r - dx * dx);
    const double pr = 1e-9 * (1 + std::abs(disk.cy) + disk.r);
    y0 = std::min(y0, disk.cy - hh - pr), y1 = std::max(y1, disk.cy + hh + pr);
  }
  if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) || !std::isfinite(y1))
    return std::nullopt;
  const double px = 1e-9 * (1 + std::abs(x0) + std::abs(x1)), py = 1e-9 * (1 + std::abs(y0) + std::abs(y1));
  return CGAL::Bbox_2(x0 - px, y0 - py, x1 + px, y1 + py);
}

// Filtered comparisons of algebraic reals (same answers as CGAL::compare, cheaper): the
// outward-rounded double bounds of the isolating intervals first, the exact comparison only
// when they overlap.
CGAL::Comparison_result alg_compare(const Alg& u, const Alg& v) {
  const auto [u0, u1] = bounds_of(u);
  const auto [v0, v1] = bounds_of(v);
  if (u1 < v0) return CGAL::SMALLER;
  if (v1 < u0) return CGAL::LARGER;
  return CGAL::compare(u, v);
}
bool alg_less(const Alg& u, const Alg& v) { return alg_compare(u, v) == CGAL::SMALLER; }
// y against a rational q; `yb` holds y's outward double bounds and is refreshed after an exact
// comparison (which refines y's isolating interval). mpq_get_d truncates, so q lies within
// one ulp of q.get_d(): the nextafter neighbours bound it.
CGAL::Comparison_result compare_alg_q(const Alg& y, std::pair<double, double>& yb, const mpq_class& q) {
  const double d = q.get_d();
  if (std::isfinite(d)) {
    const double qlo = std::nextafter(d, -INFINITY), qhi = std::nextafter(d, INFINITY);
    if (yb.second < qlo) return CGAL::SMALLER;
    if (yb.first > qhi) return CGAL::LARGER;
  }
  const CGAL::Comparison_result r = CGAL::compare(y, Alg(gq(q)));
  yb = bounds_of(y);
  return r;
}

// A clip line a x + b y + c = 0 (a clip half-plane's boundary or a polygon edge's line).
struct ClipLine {
  mpq_class a, b, c;  // outside: a x + b y + c > 0
  bool vertical = false;
};
struct ClipEdge {
  ClipLine line;
  mpq_class px, py, qx, qy;  // exact end points, px <= qx
  double x0, x1, y0, y1;     // exact doubles (the polygon's vertices)
  bool vertical;
};

// Sign of a x + b y + c over the corners of a box: +1 all > 0, -1 all < 0, 0 mixed.
int box_side(const ClipLine& L, const CGAL::Bbox_2& b) {
  int pos = 0, neg = 0;
  for (double x : {b.xmin(), b.xmax()})
    for (double y : {b.ymin(), b.ymax()}) {
      const int s = sgn(L.a * mpq_class(x) + L.b * mpq_class(y) + L.c);
      pos += s > 0, neg += s < 0;
    }
  return pos == 4 ? 1 : (neg == 4 ? -1 : 0);
}

// The abscissae where the curve f meets the line (real roots of f(x, -(a x + c)/b), or x =
// -c/a for a vertical line). Empty with `contains` = true when the line lies on the curve.
std::vector<Alg> line_crossings(const IntPoly2& f, const ClipLine& L, bool& contains) {
  contains = false;
  if (L.vertical) return {Alg(gq(mpq_class(-L.c / L.a)))};
  const mpq_class m = -L.a / L.b, q = -L.c / L.b;  // y = m x + q
  int deg = 0;
  for (const auto& [i, j, c] : f.terms) deg = std::max(deg, i + j);
  // (m x + q)^j as coefficient vectors
  std::vector<std::vector<mpq_class>> pw{{mpq_class(1)}};
  for (int j = 1; j <= deg; ++j) {
    std::vector<mpq_class> nx(pw.back().size() + 1, mpq_class(0));
    for (std::size_t k = 0; k < pw.back().size(); ++k) nx[k] += q * pw.back()[k], nx[k + 1] += m * pw.back()[k];
    pw.push_back(std::move(nx));
  }
  std::vector<mpq_class> h(deg + 1, mpq_class(0));
  for (const auto& [i, j, c] : f.terms)
    for (std::size_t k = 0; k < pw[j].size(); ++k) h[i + k] += mpq_class(c) * pw[j][k];
  while (!h.empty() && h.back() == 0) h.pop_back();
  if (h.empty()) {
    contains = true;
    return {};
  }
  if (h.size() == 1) return {};
  std::vector<std::pair<Alg, AK1::Multiplicity_type>> r;
  AK1().solve_1_object()(int_poly1(h), std::back_inserter(r));
  std::vector<Alg> out;
  for (auto& [root, mult] : r) out.push_back(root);
  return out;
}

// Sign of A + B y for an algebraic y (exact).
int affine_sign(const mpq_class& A, const mpq_class& B, const Alg& y) {
  if (B == 0) return sgn(A);
  return sgn(B) * static_cast<int>(CGAL::compare(y, Alg(gq(mpq_class(-A / B)))));
}

// Pockets (ArrOptions::clip_pockets). Exact, at c = (X, y), X rational, y algebraic, c off
// every line through a pocket vertex parallel to u and off the chain edges' lines (the caller
// cut the arc there): c strictly inside the pocket polygon (parity of its edges above c), and
// the ray c - t u (t > 0) crossing chain edge p -> p + w: with d = -u, D = cross(d, w) != 0,
// t = cross(p - c, w) / D > 0 and s = cross(p - c, d) / D in (0, 1). Both numerators are affine
// in y, so every sign is one comparison of y with a rational.
bool inside_pocket(const ArrOptions::Pocket& K, const mpq_class& X, const Alg& y) {
  int above = 0;
  const std::size_t m = K.vertices.size();
  for (std::size_t i = 0; i < m; ++i) {
    const auto& [px, py] = K.vertices[i];
    const auto& [qx, qy] = K.vertices[(i + 1) % m];
    if (px == qx || (X < px) == (X < qx) || X == px || X == qx) continue;  // X off every vertex abscissa
    const mpq_class ye = py + (qy - py) * (X - px) / (qx - px);
    if (CGAL::compare(y, Alg(gq(ye))) == CGAL::SMALLER) ++above;
  }
  return above % 2 == 1;
}
bool ray_leaves_pocket(const ArrOptions::Pocket& K, const std::pair<mpq_class, mpq_class>& u,
                       const mpq_class& X, const Alg& y) {
  const mpq_class dx = -u.first, dy = -u.second;
  // chain edges: vertices[i] -> vertices[i + 1], i + 1 < size (the lid closes the cycle)
  for (std::size_t i = 0; i + 1 < K.vertices.size(); ++i) {
    const auto& [px, py] = K.vertices[i];
    const mpq_class wx = K.vertices[i + 1].first - px, wy = K.vertices[i + 1].second - py;
    const mpq_class D = dx * wy - dy * wx;
    if (D == 0) continue;  // parallel: c is off the edge's line, so the ray misses its interior
    const int sD = sgn(D);
    // cross(p - c, w) = (px - X) wy - (py - y) wx = [(px - X) wy - py wx] + wx y
    const int st = affine_sign(mpq_class((px - X) * wy - py * wx), wx, y) * sD;
    if (st <= 0) continue;
    // cross(p - c, d) = [(px - X) dy - py dx] + dx y; s in (0, 1): S D > 0 and (D - S) D > 0
    const mpq_class S0 = (px - X) * dy - py * dx;
    if (affine_sign(S0, dx, y) * sD <= 0) continue;
    if (affine_sign(mpq_class(D - S0), mpq_class(-dx), y) * sD <= 0) continue;
    return false;  // crosses a chain edge: the ray enters int P
  }
  return true;
}

// A rational strictly between two algebraic reals lo < hi (nullopt: not separated in 200
// refinements), avoiding the doubles in `avoid` (sorted).
std::optional<double> rational_between(const Alg& lo, const Alg& hi, const std::vector<double>& avoid) {
  for (int it = 0; it < 200; ++it) {
    if (it > 0) lo.refine(), hi.refine();
    const double a = bounds_of(lo).second, b = bounds_of(hi).first;
    if (!(a < b)) continue;
    for (double f : {0.5, 0.37, 0.63, 0.21, 0.79}) {
      const double x = a + f * (b - a);
      if (!(x > a && x < b) || std::binary_search(avoid.begin(), avoid.end(), x)) continue;
      const Alg X(gq(x));
      if (CGAL::compare(lo, X) == CGAL::SMALLER && CGAL::compare(X, hi) == CGAL::SMALLER) return x;
    }
  }
  return std::nullopt;
}

void clip_arcs(std::vector<XCurve>& xcurves, const std::vector<char>& clippable,
               const std::vector<std::pair<QPoint, QPoint>>& polygon_edges,
               const std::unordered_map<std::size_t, Shape>& shape_of_curve,
               const std::unordered_map<std::size_t, IntPoly2>& poly_of_curve,
               const std::unordered_map<std::size_t, Disk>& disk_of_curve, const ArrOptions& opt,
               ArrResult& res) {
  const auto t0 = ThreadCpuClock::now();
  const Shape other;
  std::vector<ClipLine> lines;
  for (const auto& h : opt.clip_outside) {
    if (h.a == 0 && h.b == 0) continue;
    lines.push_back({h.a, h.b, h.c, h.b == 0});
  }
  std::vector<ClipEdge> edges;
  std::vector<double> vx;
  CGAL::Bbox_2 pbox;
  bool have_pbox = false;
  if (opt.clip_polygon_interior)
    for (const auto& [P0, Q0] : polygon_edges) {
      mpq_class px = P0.x.alpha(), py = P0.y.alpha(), qx = Q0.x.alpha(), qy = Q0.y.alpha();
      if (qx < px) std::swap(px, qx), std::swap(py, qy);
      ClipEdge E;
      E.line = {qy - py, px - qx, -(qy - py) * px - (px - qx) * py, px == qx};
      E.px = px, E.py = py, E.qx = qx, E.qy = qy;
      E.x0 = px.get_d(), E.x1 = qx.get_d();  // exact: the vertices are doubles
      E.y0 = std::min(py, qy).get_d(), E.y1 = std::max(py, qy).get_d();
      E.vertical = px == qx;
      vx.push_back(E.x0), vx.push_back(E.x1);
      const CGAL::Bbox_2 eb(E.x0, E.y0, E.x1, E.y1);
      pbox = have_pbox ? pbox + eb : eb, have_pbox = true;
      edges.push_back(std::move(E));
    }
  // Pocket cut lines: per pocket its lid and, per direction u, the line through each of its
  // vertices parallel to u (u_y x - u_x y + c = 0). Ids after the clip lines and the edges.
  std::vector<ClipLine> plines;
  std::vector<std::size_t> pocket_first(opt.clip_pockets.size() + 1, 0);
  for (std::size_t k = 0; k < opt.clip_pockets.size(); ++k) {
    const auto& K = opt.clip_pockets[k];
    pocket_first[k] = plines.size();
    const auto& [hx, hy] = K.vertices.front();
    const auto& [jx, jy] = K.vertices.back();
    plines.push_back({mpq_class(hy - jy), mpq_class(jx - hx), mpq_class(-(hy - jy) * jx - (jx - hx) * jy), jx == hx});
    // An interior chain vertex whose two chain edges lie on opposite sides of its line only
    // switches the ray from one of them to the other there ("meets a chain edge" does not
    // change): no cut needed. The lid's end points have one chain edge: always cut.
    const std::size_t m = K.vertices.size();
    for (const auto& [ux, uy] : K.directions)
      for (std::size_t i = 0; i < m; ++i) {
        const auto& [vx0, vy0] = K.vertices[i];
        if (i > 0 && i + 1 < m) {
          const auto& [ax0, ay0] = K.vertices[i - 1];
          const auto& [bx0, by0] = K.vertices[i + 1];
          const int sa = sgn(ux * (ay0 - vy0) - uy * (ax0 - vx0)), sb = sgn(ux * (by0 - vy0) - uy * (bx0 - vx0));
          if (sa * sb < 0) continue;
        }
        plines.push_back({uy, mpq_class(-ux), mpq_class(-(uy * vx0 - ux * vy0)), ux == 0});
      }
  }
  pocket_first[opt.clip_pockets.size()] = plines.size();
  std::sort(vx.begin(), vx.end());
  vx.erase(std::unique(vx.begin(), vx.end()), vx.end());
  auto overlaps = [](const CGAL::Bbox_2& a, const CGAL::Bbox_2& b) {
    return a.xmin() <= b.xmax() && b.xmin() <= a.xmax() && a.ymin() <= b.ymax() && b.ymin() <= a.ymax();
  };
  // Crossing abscissae per (curve, line): lines 0..L-1, then edges.
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::vector<Alg>, bool>> crossings;
  auto crossings_of = [&](std::size_t curve, const IntPoly2& f, std::size_t li,
                          const ClipLine& L) -> const std::pair<std::vector<Alg>, bool>& {
    auto [it, fresh] = crossings.try_emplace({curve, li});
    if (fresh) {
      ++res.clip_intersections;
      it->second.first = line_crossings(f, L, it->second.second);
    }
    return it->second;
  };
  const auto split = traits().split_2_object();
  std::vector<XCurve> out;
  out.reserve(xcurves.size());
  for (std::size_t i = 0; i < xcurves.size(); ++i) {
    const XCurve& xc = xcurves[i];
    const std::size_t cid = xc.curve().id();
    const auto sh_it = shape_of_curve.find(cid);
    const auto pf_it = poly_of_curve.find(cid);
    const auto dk_it = disk_of_curve.find(cid);
    const std::optional<CGAL::Bbox_2> box =
        clippable[i] && !xc.is_vertical() && pf_it != poly_of_curve.end()
            ? arc_box(xc, sh_it == shape_of_curve.end() ? other : sh_it->second,
                      dk_it == disk_of_curve.end() ? Disk{} : dk_it->second)
            : std::nullopt;
    if (!box) {
      out.push_back(xc);
      continue;
    }
    ++res.clip_arcs;
    const IntPoly2& f = pf_it->second;
    std::vector<std::size_t> rel_lines;
    bool dropped = false;
    for (std::size_t li = 0; li < lines.size(); ++li) {
      const int s = box_side(lines[li], *box);
      if (s > 0) { dropped = true; break; }
      if (s == 0) rel_lines.push_back(li);
    }
    if (dropped) {
      ++res.clip_dropped_by_box;
      continue;
    }
    const bool near_polygon = have_pbox && overlaps(*box, pbox);
    if (rel_lines.empty() && !near_polygon) {
      ++res.clip_subarcs_kept;
      out.push_back(xc);
      continue;
    }
    // Candidate split abscissae: every crossing of the curve with a relevant line or edge line
    // strictly inside the arc's x-range (crossings of other branches of the curve are extra
    // splits, harmless: each piece still has no crossing inside).
    const Alg xa = xc.curve_end(CGAL::ARR_MIN_END).x(), xb = xc.curve_end(CGAL::ARR_MAX_END).x();
    auto add_to = [&](std::vector<Alg>& cuts, const std::pair<std::vector<Alg>, bool>& cr, const Alg& lo,
                      const Alg& hi) {
      for (const Alg& r : cr.first)
        if (alg_less(lo, r) && alg_less(r, hi)) cuts.push_back(r);
    };
    auto sort_unique = [&](std::vector<Alg>& cuts) {
      std::sort(cuts.begin(), cuts.end(), alg_less);
      cuts.erase(std::unique(cuts.begin(), cuts.end(), [](const Alg& u, const Alg& v) { return alg_compare(u, v) == CGAL::EQUAL; }),
                 cuts.end());
    };
    std::vector<std::size_t> near_edges;
    if (near_polygon)
      for (std::size_t e = 0; e < edges.size(); ++e)
        if (overlaps(*box, CGAL::Bbox_2(edges[e].x0, edges[e].y0, edges[e].x1, edges[e].y1))) near_edges.push_back(e);
    std::vector<std::size_t> near_pockets, near_plines;
    if (near_polygon)
      for (std::size_t k = 0; k < opt.clip_pockets.size(); ++k) {
        const auto& K = opt.clip_pockets[k];
        if (!overlaps(*box, CGAL::Bbox_2(K.x0, K.y0, K.x1, K.y1))) continue;
        near_pockets.push_back(k);
        // The pocket test is false outside the closed pocket, so only crossings inside the
        // pocket's box can change it: test the lines against box ∩ pocket box.
        const CGAL::Bbox_2 inner(std::max(box->xmin(), K.x0), std::max(box->ymin(), K.y0),
                                 std::min(box->xmax(), K.x1), std::min(box->ymax(), K.y1));
        for (std::size_t li = pocket_first[k]; li < pocket_first[k + 1]; ++li)
          if (box_side(plines[li], inner) == 0) near_plines.push_back(li);
      }
    // The second-level cuts (polygon edges, pocket lines) inside (lo, hi).
    auto polygon_cuts = [&](const Alg& lo, const Alg& hi) {
      std::vector<Alg> cuts;
      for (std::size_t e : near_edges) add_to(cuts, crossings_of(cid, f, lines.size() + e, edges[e].line), lo, hi);
      for (std::size_t li : near_plines)
        add_to(cuts, crossings_of(cid, f, lines.size() + edges.size() + li, plines[li]), lo, hi);
      return cuts;
    };
    // One exact sample of the open x-interval (lo, hi) of the arc: X rational strictly inside,
    // y the arcno-th root of f(X, .) (nullopt: not certified; the interval is kept).
    struct Sample {
      mpq_class X;
      Alg y;
      std::pair<double, double> yb;  // outward double bounds of y (filter)
    };
    auto sample_at = [&](const Alg& lo, const Alg& hi) -> std::optional<Sample> {
      const auto X = rational_between(lo, hi, vx);
      if (!X) return std::nullopt;
      const mpq_class Xq(*X);
      Fiber fb = fiber_at(xc.curve(), Xq);
      if (!fb.ok || xc.arcno() < 0 || static_cast<std::size_t>(xc.arcno()) >= fb.roots.size()) return std::nullopt;
      Sample s{Xq, fb.roots[static_cast<std::size_t>(xc.arcno())], {}};
      s.yb = bounds_of(s.y);
      return s;
    };
    auto outside_at = [&](Sample& s) {
      for (std::size_t li : rel_lines) {  // the other lines have the whole box strictly inside
        const ClipLine& L = lines[li];
        int side;
        if (L.vertical) side = sgn(L.a * s.X + L.c);
        else side = sgn(L.b) * static_cast<int>(compare_alg_q(s.y, s.yb, mpq_class(-(L.a * s.X + L.c) / L.b)));
        if (side > 0) return true;
      }
      return false;
    };
    // 1: keep, 0: drop inside P, 2: drop in a pocket (the sample is not outside K).
    auto polygon_keep = [&](Sample& s) -> int {
      if (!near_polygon) return 1;
      // strictly inside P: parity of the edges above (x strictly inside their x-range; X is
      // off every vertex abscissa); on an edge: not inside.
      const double Xd = s.X.get_d();  // exact: X is a double
      int above = 0;
      for (const ClipEdge& E : edges) {
        if (E.vertical || !(E.x0 < Xd && Xd < E.x1)) continue;
        const mpq_class ye = E.py + (E.qy - E.py) * (s.X - E.px) / (E.qx - E.px);
        const CGAL::Comparison_result r = compare_alg_q(s.y, s.yb, ye);
        if (r == CGAL::EQUAL) return 1;
        if (r == CGAL::SMALLER) ++above;
      }
      if (above % 2 == 1) return 0;
      for (std::size_t pk : near_pockets) {
        const auto& K = opt.clip_pockets[pk];
        if (!inside_pocket(K, s.X, s.y)) continue;
        for (const auto& u : K.directions)
          if (ray_leaves_pocket(K, u, s.X, s.y)) return 2;
        break;  // the pockets are disjoint
      }
      return 1;
    };
    // Classify the open x-intervals of the arc: `ends` (xa, cuts..., xb) and keep per interval.
    std::vector<Alg> ends;
    std::vector<char> keep;
    int outside_count = 0, inside_count = 0, pocket_count = 0;
    auto classify_fine = [&](const std::vector<Alg>& fends, bool test_outside) {
      for (std::size_t k = 0; k + 1 < fends.size(); ++k) {
        if (k > 0) ends.push_back(fends[k]);
        char kk = 1;
        if (auto s = sample_at(fends[k], fends[k + 1])) {
          if (test_outside && outside_at(*s)) kk = 0, ++outside_count;
          else if (const int pkeep = polygon_keep(*s); pkeep != 1) kk = 0, ++(pkeep == 0 ? inside_count : pocket_count);
        }
        keep.push_back(kk);
      }
    };
    ends.push_back(xa);
    if (!opt.clip_two_level) {
      // The earlier single-level clip: every cut at once, every test at every sample.
      std::vector<Alg> cuts;
      for (std::size_t li : rel_lines) add_to(cuts, crossings_of(cid, f, li, lines[li]), xa, xb);
      const std::vector<Alg> pc = polygon_cuts(xa, xb);
      cuts.insert(cuts.end(), pc.begin(), pc.end());
      sort_unique(cuts);
      std::vector<Alg> fends{xa};
      fends.insert(fends.end(), cuts.begin(), cuts.end());
      fends.push_back(xb);
      classify_fine(fends, true);
    } else {
      // Two levels (same verdict at every point, fewer samples): the side of every relevant
      // half-plane line is constant between consecutive crossings of the curve with those
      // lines, so a coarse interval whose sample is outside one half-plane is dropped whole
      // without cutting it at the polygon's edges and pocket lines; only the coarse intervals
      // inside K (or not certified) are cut at those and classified again.
      std::vector<Alg> cuts;
      for (std::size_t li : rel_lines) add_to(cuts, crossings_of(cid, f, li, lines[li]), xa, xb);
      sort_unique(cuts);
      std::vector<Alg> cends{xa};
      cends.insert(cends.end(), cuts.begin(), cuts.end());
      cends.push_back(xb);
      for (std::size_t k = 0; k + 1 < cends.size(); ++k) {
        auto s = rel_lines.empty() ? std::nullopt : sample_at(cends[k], cends[k + 1]);
        if (s && outside_at(*s)) {
          if (k > 0) ends.push_back(cends[k]);
          keep.push_back(0), ++outside_count;
          continue;
        }
        if (!near_polygon && s) {  // inside K and no polygon test: keep
          if (k > 0) ends.push_back(cends[k]);
          keep.push_back(1);
          continue;
        }
        std::vector<Alg> pc = near_polygon ? polygon_cuts(cends[k], cends[k + 1]) : std::vector<Alg>{};
        sort_unique(pc);
        std::vector<Alg> fends{cends[k]};
        fends.insert(fends.end(), pc.begin(), pc.end());
        fends.push_back(cends[k + 1]);
        if (k > 0) ends.push_back(cends[k]);
        // fends[0] is already in `ends` (xa or the coarse cut just pushed): classify_fine
        // pushes fends[1..] only.
        classify_fine(fends, !s.has_value());
      }
    }
    ends.push_back(xb);
    // Split only where keep changes; emit the kept pieces.
    XCurve cur = xc;
    bool cur_keep = keep[0] != 0;
    bool any_dropped = !cur_keep;
    for (std::size_t k = 1; k < keep.size(); ++k) {
      const bool kk = keep[k] != 0;
      if (kk == cur_keep) continue;
      any_dropped = true;
      const Point c = traits().construct_point_2_object()(ends[k], cur);
      XCurve l, r;
      split(cur, c, l, r);
      if (cur_keep) out.push_back(l), ++res.clip_subarcs_kept;
      cur = r, cur_keep = kk;
    }
    if (cur_keep) out.push_back(cur), ++res.clip_subarcs_kept;
    res.clip_subarcs_outside += static_cast<std::size_t>(outside_count);
    res.clip_subarcs_inside += static_cast<std::size_t>(inside_count);
    res.clip_subarcs_pocket += static_cast<std::size_t>(pocket_count);
    (void)any_dropped;
    (void)near_edges;
  }
  xcurves.swap(out);
  res.seconds_clip = cpu_seconds_since(t0);
}

}  // namespace

ArrResult build_arrangement(const std::vector<ArrInput>& inputs, const ArrOptions& options) {
  ArrResult res;
  const auto t0 = ThreadCpuClock::now();
  std::vector<XCurve> xcurves;
  std::vector<char> clippable;  // parallel to xcurves: not a polygon edge
  std::vector<std::pair<QPoint, QPoint>> polygon_edges;
  std::unordered_map<std::size_t, IntPoly2> poly_of_curve;  // Curve id -> polynomial
  std::unordered_map<std::size_t, Disk> disk_of_curve;      // Curve id -> bounding disk
  std::unordered_map<std::size_t, std::vector<long>> tags_of_curve;  // Curve id -> tags
  std::unordered_map<std::size_t, DPoly> dpoly_of_curve;              // Curve id -> doubles
  std::unordered_map<std::size_t, Shape> shape_of_curve;              // Curve id -> shape
  auto note = [&](const Curve& c, long tag, const IntPoly2& poly) {
    if (!dpoly_of_curve.count(c.id()))
      dpoly_of_curve[c.id()] = DPoly(poly), shape_of_curve[c.id()] = shape_of(poly),
      poly_of_curve[c.id()] = poly;
    auto& v = tags_of_curve[c.id()];
    if (std::find(v.begin(), v.end(), tag) == v.end()) v.push_back(tag);
  };
  for (const ArrInput& in : inputs) {
    const Curve cv = curve_of(to_cgal(in.poly));
    if (in.bound_r >= 0) disk_of_curve[cv.id()] = {in.bound_cx, in.bound_cy, in.bound_r};
    if (in.kind == ArrInput::Kind::curve_pieces) {
      std::vector<XCurve> arcs = covered_pieces(cv, in, res);
      for (auto& xc : arcs) {
        xcurves.push_back(xc);
        clippable.push_back(1);
        note(xc.curve(), in.tag, in.poly);
      }
      continue;
    }
    if (in.kind == ArrInput::Kind::whole_curve) {
      std::vector<boost::variant<Point, XCurve>> parts;
      traits().make_x_monotone_2_object()(cv, std::back_inserter(parts));
      for (auto& part : parts)
        if (const XCurve* xc = boost::get<XCurve>(&part)) {
          xcurves.push_back(*xc);
          clippable.push_back(1);
          note(xc->curve(), in.tag, in.poly);
        }
      // Isolated points of the real curve (a limaçon's acnode) are not on the family's
      // locus and are not inserted.
      continue;
    }
    Point P = to_point(in.p), Q = to_point(in.q);
    const int cx = compare(in.p.x, in.q.x);
    std::vector<XCurve> parts;
    if (cx == 0) {
      if (compare(in.p.y, in.q.y) > 0) std::swap(P, Q);
      if (compare(in.p.y, in.q.y) == 0) continue;
      auto ctor = traits().construct_x_monotone_segment_2_object();
      ctor(P, Q, std::back_inserter(parts));
    } else {
      if (cx > 0) std::swap(P, Q);
      auto ctor = traits().construct_x_monotone_segment_2_object();
      ctor(cv, P, Q, std::back_inserter(parts));
    }
    if (parts.empty()) unsupported("could not construct a line piece");
    const bool edge = in.kind == ArrInput::Kind::polygon_edge;
    if (edge) polygon_edges.push_back({in.p, in.q});
    for (auto& xc : parts) {
      xcurves.push_back(xc);
      clippable.push_back(edge ? 0 : 1);
      note(xc.curve(), in.tag, in.poly);
    }
  }
  if (!options.clip_outside.empty() || options.clip_polygon_interior)
    clip_arcs(xcurves, clippable, polygon_edges, shape_of_curve, poly_of_curve, disk_of_curve, options, res);
  Arr arr;
  CGAL::insert(arr, xcurves.begin(), xcurves.end());
  res.seconds_build = cpu_seconds_since(t0);
  res.vertices = arr.number_of_vertices();
  const auto tp = ThreadCpuClock::now();  // "polylines": vertex approximations, strings, polylines

  // Faces and edges, indexed.
  std::unordered_map<const void*, std::size_t> face_index;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    face_index[&*f] = res.faces.size();
    ArrFace F;
    F.unbounded = f->is_unbounded();
    res.faces.push_back(F);
  }
  // A double approximation of an exact point for drawing (x: the algebraic x to double; y: the
  // isolating interval refined to ~1e-4 relative width, then Newton on f(x, .) of a curve
  // through the point, kept when it stays in the interval and converged; otherwise the
  // interval refined to ~1e-9). `ylo`, `yhi`: the rigorous (outward-rounded) y bounds, which
  // the pruning of the per-face search uses. Point_2::to_double refines to full double
  // precision at an algebraic x, which dominated the run time (~2 ms per vertex at n = 16).
  auto approx = [&](const Point& p, const DPoly* dp, double* ylo = nullptr, double* yhi = nullptr) -> Point2 {
    const double x = CGAL::to_double(p.x());
    auto [lo, hi] = y_bounds(p);
    auto narrow = [&](double rel) { return hi - lo <= rel * (1 + std::abs(lo) + std::abs(hi)); };
    // The point's own curve: its isolating interval holds exactly one root of that curve's
    // polynomial, so Newton converging inside the interval found the point's y; no refinement.
    const DPoly* own = nullptr;
    if (auto it = dpoly_of_curve.find(p.curve().id()); it != dpoly_of_curve.end()) own = &it->second;
    if (own) dp = own;
    for (int it = 0; it < 200 && !own && !narrow(1e-4); ++it) {
      p.xy().refine_y();
      std::tie(lo, hi) = y_bounds(p);
    }
    double y = 0.5 * (lo + hi);
    bool newton = false;
    if (dp && (own || narrow(1e-4))) {
      double t = y;
      for (int it = 0; it < 12; ++it) {
        auto [g, dg] = dp->at(x, t);
        if (!(std::abs(dg) > 0) || !std::isfinite(g)) break;
        const double step = g / dg;
        t -= step;
        if (std::abs(step) <= 1e-14 * (1 + std::abs(t))) { newton = true; break; }
      }
      if (newton && std::isfinite(t) && t >= lo && t <= hi) y = t;
      else newton = false;
    }
    if (!newton) {
      for (int it = 0; it < 200 && !narrow(1e-9); ++it) {
        p.xy().refine_y();
        std::tie(lo, hi) = y_bounds(p);
      }
      y = 0.5 * (lo + hi);
    }
    if (ylo) *ylo = lo;
    if (yhi) *yhi = hi;
    return {x, y};
  };
  // Vertices: the double approximation and the printed form once per vertex (not per edge
  // end: to_double on an algebraic point is the expensive part).
  struct VertexInfo {
    Point2 d;
    double ylo = 0, yhi = 0;
    std::string str;
  };
  std::unordered_map<const void*, VertexInfo> vertex_info;
  vertex_info.reserve(arr.number_of_vertices());
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    const DPoly* dp = nullptr;
    if (!v->is_isolated()) {
      auto it = dpoly_of_curve.find(v->incident_halfedges()->curve().curve().id());
      if (it != dpoly_of_curve.end()) dp = &it->second;
    }
    double ylo = 0, yhi = 0;
    const Point2 d = approx(v->point(), dp, &ylo, &yhi);
    vertex_info[&*v] = {d, ylo, yhi, point_string(v->point(), {d.x, d.y})};
  }
  std::unordered_map<const void*, std::pair<std::size_t, bool>> edge_of_halfedge;
  std::vector<Arr::Halfedge_handle> edge_he;
  std::vector<std::pair<double, double>> edge_ybounds;  // rigorous y bounds of the end points
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    Arr::Halfedge_handle h = e;
    ArrEdge E;
    E.face_left = face_index.at(&*h->face());
    E.face_right = face_index.at(&*h->twin()->face());
    const VertexInfo& s = vertex_info.at(&*h->source());
    const VertexInfo& t = vertex_info.at(&*h->target());
    E.source = s.str;
    E.target = t.str;
    E.source_d = s.d;
    E.target_d = t.d;
    edge_ybounds.emplace_back(std::min(s.ylo, t.ylo), std::max(s.yhi, t.yhi));
    auto it = tags_of_curve.find(h->curve().curve().id());
    if (it != tags_of_curve.end()) E.tags = it->second;
    edge_of_halfedge[&*h] = {res.edges.size(), true};
    edge_of_halfedge[&*h->twin()] = {res.edges.size(), false};
    edge_he.push_back(h);
    res.edges.push_back(std::move(E));
  }

  // Polylines (double; drawing and areas): one exact point in the middle of the edge, then
  // Newton steps on f(x, .) = 0 in double, continuing from the previous point outwards (so the
  // branch is followed), ending at the exact end points.
  for (std::size_t i = 0; i < res.edges.size(); ++i) {
    ArrEdge& E = res.edges[i];
    const XCurve& xc = edge_he[i]->curve();
    std::vector<Point2> pl{E.source_d};
    auto dp = dpoly_of_curve.find(xc.curve().id());
    const double xm = 0.5 * (E.source_d.x + E.target_d.x);
    const Alg Xm(gq(xm));
    if (!xc.is_vertical() && xc.is_in_x_range_interior(Xm)) {
      const DPoly* dpp = dp != dpoly_of_curve.end() ? &dp->second : nullptr;
      Point2 mid;
      const Fiber fb = fiber_at(xc.curve(), mpq_class(xm));
      if (fb.ok && static_cast<std::size_t>(xc.arcno()) < fb.roots.size()) {
        // y from the univariate root (cheap at a rational x), refined to ~1e-9, then Newton.
        const Alg& r = fb.roots[static_cast<std::size_t>(xc.arcno())];
        auto [lo, hi] = bounds_of(r);
        for (int it = 0; it < 200 && !(hi - lo <= 1e-9 * (1 + std::abs(lo) + std::abs(hi))); ++it) {
          r.refine();
          std::tie(lo, hi) = bounds_of(r);
        }
        mid = {xm, 0.5 * (lo + hi)};
        if (dpp) {
          double t = mid.y;
          for (int it = 0; it < 8; ++it) {
            auto [g, dg] = dpp->at(xm, t);
            if (!(std::abs(dg) > 0) || !std::isfinite(g)) break;
            t -= g / dg;
          }
          if (std::isfinite(t) && t >= lo && t <= hi) mid.y = t;
        }
      } else {
        mid = approx(traits().construct_point_2_object()(Xm, xc), dpp);
      }
      int k = std::max(1, options.polyline_points / 2);
      if (options.polyline_step > 0)
        k = std::max(k, std::min(200, static_cast<int>(std::abs(E.target_d.x - E.source_d.x) /
                                                        (2 * options.polyline_step))));
      auto track = [&](const Point2& from, const Point2& to) {  // from mid towards an end
        std::vector<Point2> out;
        double y = from.y;
        for (int j = 1; j <= k; ++j) {
          const double x = from.x + (to.x - from.x) * j / (k + 1);
          bool ok = dp != dpoly_of_curve.end();
          for (int it = 0; ok && it < 30; ++it) {
            auto [g, dg] = dp->second.at(x, y);
            if (!(std::abs(dg) > 0) || !std::isfinite(g)) { ok = false; break; }
            const double step = g / dg;
            y -= step;
            if (std::abs(step) <= 1e-13 * (1 + std::abs(y))) break;
          }
          const double lo = std::min(from.y, to.y), hi = std::max(from.y, to.y);
          const double span = hi - lo + std::abs(to.x - from.x);
          if (!ok || !std::isfinite(y) || y < lo - 2 * span || y > hi + 2 * span) break;
          out.push_back({x, y});
        }
        return out;
      };
      auto left = track(mid, E.source_d);
      pl.insert(pl.end(), left.rbegin(), left.rend());
      pl.push_back(mid);
      auto right = track(mid, E.target_d);
      pl.insert(pl.end(), right.begin(), right.end());
    }
    pl.push_back(E.target_d);
    E.polyline = std::move(pl);
    E.midpoint = E.polyline.size() > 2 ? E.polyline[E.polyline.size() / 2]
                                        : Point2{(E.source_d.x + E.target_d.x) / 2,
                                                 (E.source_d.y + E.target_d.y) / 2};
  }
  res.seconds_polylines = cpu_seconds_since(tp);

  // Face boundaries and areas.
  auto cycle = [&](Arr::Ccb_halfedge_const_circulator c) {
    std::vector<std::pair<std::size_t, bool>> out;
    auto cur = c;
    do {
      out.push_back(edge_of_halfedge.at(&*cur));
    } while (++cur != c);
    return out;
  };
  auto cycle_area = [&](const std::vector<std::pair<std::size_t, bool>>& cyc) {
    double a = 0;
    for (auto [e, fwd] : cyc) {
      const auto& pl = res.edges[e].polyline;
      for (std::size_t j = 0; j + 1 < pl.size(); ++j) {
        const Point2 &p = fwd ? pl[j] : pl[pl.size() - 1 - j],
                     &q = fwd ? pl[j + 1] : pl[pl.size() - 2 - j];
        a += p.x * q.y - p.y * q.x;
      }
    }
    return a / 2;
  };
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    ArrFace& F = res.faces[face_index.at(&*f)];
    if (!F.unbounded && f->has_outer_ccb()) {  // the unbounded face's outer CCB is fictitious
      F.boundary.push_back(cycle(f->outer_ccb()));
      F.area = cycle_area(F.boundary.back());
    }
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) {
      F.boundary.push_back(cycle(*h));
      if (!F.unbounded) F.area += cycle_area(F.boundary.back());  // holes run clockwise
    }
    if (F.unbounded) F.area = 0;
  }

  // Exact interior samples. For a halfedge h on the outer boundary of f and a double x0
  // strictly inside h's x-range (and different from every vertex's x), the face lies directly
  // above h at x0 when h runs left to right (below otherwise); between h's point at x0 and the
  // nearest edge point above (below) at x0 a double y* is proposed and then VERIFIED exactly to
  // lie strictly between the two.
  const auto ts = ThreadCpuClock::now();
  struct Span {
    double lo, hi;
  };
  std::vector<Span> span(res.edges.size());
  for (std::size_t i = 0; i < res.edges.size(); ++i) {
    const auto& E = res.edges[i];
    double lo = std::min(E.source_d.x, E.target_d.x), hi = std::max(E.source_d.x, E.target_d.x);
    const double pad = 1e-9 * (1 + std::abs(lo) + std::abs(hi));
    span[i] = {lo - pad, hi + pad};
  }
  auto cmp_xy = traits().compare_xy_2_object();
  std::vector<std::optional<CGAL::Bbox_2>> bbox(res.edges.size());
  auto sample_at = [&](std::size_t edge, bool face_above, double x0, Point2& out) -> bool {
    const Alg X(gq(x0));
    const XCurve& xh = edge_he[edge]->curve();
    if (xh.is_vertical() || !xh.is_in_x_range_interior(X)) return false;
    const Point ph = traits().construct_point_2_object()(X, xh);
    // Pass 1 (exact, cheap): the edges crossing x = x0; reject x0 at any vertex's x.
    std::vector<std::size_t> crossing;
    for (std::size_t i = 0; i < res.edges.size(); ++i) {
      if (i == edge || x0 < span[i].lo || x0 > span[i].hi) continue;
      const XCurve& xc = edge_he[i]->curve();
      if (xc.is_vertical()) {
        if (CGAL::compare(edge_he[i]->source()->point().x(), X) == CGAL::EQUAL) return false;
        continue;
      }
      bool eq_min = false, eq_max = false;
      if (!xc.is_in_x_range(X, &eq_min, &eq_max)) continue;
      if (eq_min || eq_max) return false;  // x0 is a vertex's x: try another
      crossing.push_back(i);
    }
    // Pass 2: nearest crossing point above (below) h's, in the order of the edges' conservative
    // bounding boxes (CGAL's Arc_2::bbox: interval bounds and the y-extremal points), so that
    // exact points are constructed only for edges that can be nearer than the best so far.
    const auto [yh_lo, yh_hi] = y_bounds(ph);
    const double pad = 1e-9 * (1 + std::abs(yh_lo) + std::abs(yh_hi));
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i : crossing) {
      if (!bbox[i]) {
        const auto& E = res.edges[i];
        const double x0e = std::min(E.source_d.x, E.target_d.x), x1e = std::max(E.source_d.x, E.target_d.x);
        double y0e = edge_ybounds[i].first, y1e = edge_ybounds[i].second;
        const Shape& sh = shape_of_curve[edge_he[i]->curve().curve().id()];
        if (sh.kind == Shape::circle) {
          const double pr = 1e-9 * (1 + std::abs(sh.cx) + sh.r);
          if (sh.cx >= x0e - pr && sh.cx <= x1e + pr)
            y0e = std::min(y0e, sh.cy - sh.r), y1e = std::max(y1e, sh.cy + sh.r);
        }
        if (sh.kind == Shape::other) {
          try {
            bbox[i] = edge_he[i]->curve().bbox();
          } catch (const CGAL::internal::Zero_resultant_exception<Polynomial_2>&) {
            bbox[i] = CGAL::Bbox_2(x0e, -INFINITY, x1e, INFINITY);  // no bound: always a candidate
          }
        } else {
          const double py = 1e-9 * (1 + std::abs(y0e) + std::abs(y1e));
          bbox[i] = CGAL::Bbox_2(x0e, y0e - py, x1e, y1e + py);
        }
      }
      const CGAL::Bbox_2& bx = *bbox[i];
      // Sound pruning: an edge whose box lies entirely below (above) the lower (upper) bound of
      // h's y at x0 cannot be above (below) h there.
      if (face_above ? bx.ymax() < yh_lo - pad : bx.ymin() > yh_hi + pad) continue;
      order.emplace_back(face_above ? bx.ymin() : -bx.ymax(), i);
    }
    std::sort(order.begin(), order.end());
    std::optional<Point> best;
    double best_key = INFINITY;
    for (auto [key, i] : order) {
      if (best && key > best_key + pad) break;
      const Point pc = traits().construct_point_2_object()(X, edge_he[i]->curve());
      const CGAL::Comparison_result r = cmp_xy(pc, ph);
      if (r == CGAL::EQUAL) return false;  // cannot happen off vertices
      if ((r == CGAL::LARGER) != face_above) continue;
      if (!best || (face_above ? cmp_xy(pc, *best) == CGAL::SMALLER
                               : cmp_xy(pc, *best) == CGAL::LARGER)) {
        best = pc;
        // best_key bounds the best y from the far side, so the break above never skips an
        // edge that could be nearer.
        const auto [yb_lo, yb_hi] = y_bounds(pc);
        best_key = face_above ? yb_hi : -yb_lo;
      }
    }
    // y* strictly between, certified by the exact isolating intervals of the two y-values
    // (rational bounds, refined until they separate), without constructing a point at y*.
    // Propose y* from the current isolating intervals (midway between the near bounds), refine
    // them until a proposal is certified.
    double ystar = 0;
    Bound Y;
    auto propose = [&]() {
      const auto [hl, hh] = y_bounds(ph);
      if (!best) {
        const double off = 1 + std::abs(hl) + std::abs(hh);
        ystar = face_above ? hh + off : hl - off;
      } else {
        const auto [bl, bh] = y_bounds(*best);
        ystar = face_above ? 0.5 * (hh + bl) : 0.5 * (bh + hl);
      }
      Y = gq(ystar);
    };
    auto strictly_between = [&]() {
      if (face_above) {
        if (!(ph.xy().upper_bound_y() < Y)) return false;
        return !best || Y < best->xy().lower_bound_y();
      }
      if (!(Y < ph.xy().lower_bound_y())) return false;
      return !best || best->xy().upper_bound_y() < Y;
    };
    propose();
    bool ok = strictly_between();
    for (int it = 0; !ok && it < 60; ++it) {
      ph.xy().refine_y();
      if (best) best->xy().refine_y();
      propose();
      ok = strictly_between();
    }
    if (!ok) return false;
    out = {x0, ystar};
    return true;
  };
  // Slab pass (shared vertical lines). Between two consecutive vertex x-values the edges
  // crossing a vertical line x = x0 are totally ordered by y and consecutive ones bound one
  // face; so ONE exact point per crossing edge at x0 yields a certified sample for every face
  // that line meets (instead of one nearest-edge search per face, each with its own x0 and so
  // its own status line of every nearby curve). Every step is exact: the crossing set
  // (is_in_x_range, a vertex at x0 rejects the line), the order (compare_xy), the face between
  // two consecutive edges (checked to be the same from both sides) and y* (certified strictly
  // between by the isolating intervals). Doubles only choose which lines to use: per face, the
  // slab at the middle (first sample) and at 0.3 (second sample) of its vertex x-range; a line
  // is cut only while some face on it still lacks that sample. Faces the pass misses (x0
  // rejected, no certificate) fall through to the per-face search below.
  std::vector<double> vx;
  vx.reserve(vertex_info.size());
  for (const auto& [k, vi] : vertex_info) vx.push_back(vi.d.x);
  std::sort(vx.begin(), vx.end());
  vx.erase(std::unique(vx.begin(), vx.end()), vx.end());
  std::vector<std::size_t> face_above(res.edges.size()), face_below(res.edges.size());
  for (std::size_t i = 0; i < res.edges.size(); ++i) {
    const bool l2r = edge_he[i]->direction() == CGAL::ARR_LEFT_TO_RIGHT;
    face_above[i] = l2r ? res.edges[i].face_left : res.edges[i].face_right;
    face_below[i] = l2r ? res.edges[i].face_right : res.edges[i].face_left;
  }
  std::vector<std::pair<double, double>> face_x(res.faces.size(), {INFINITY, -INFINITY});
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    ArrFace& F = res.faces[face_index.at(&*f)];
    if (F.unbounded || F.boundary.empty()) continue;
    auto& r = face_x[face_index.at(&*f)];
    for (auto [e, fwd] : F.boundary.front())
      for (const Point2& q : {res.edges[e].source_d, res.edges[e].target_d})
        r.first = std::min(r.first, q.x), r.second = std::max(r.second, q.x);
  }
  std::size_t slab_lines = 0, slab_lines_skipped = 0;
  auto slab_pass = [&](bool second) {
    // The lines: a minimum set of slabs stabbing the faces still lacking the sample. Face f
    // spans the slabs between its extreme vertex x-values x0f = vx[L], x1f = vx[R], i.e. slab
    // indices L..R-1 (a slab lies strictly inside f's x-range, so a vertical line through it
    // meets f: faces are connected); greedy by right end (optimal for intervals), the line at
    // a fixed fraction of the slab (the second samples' fraction differs from the first's).
    std::vector<std::pair<std::size_t, std::size_t>> want;  // (last slab, first slab)
    for (std::size_t fi = 0; fi < res.faces.size(); ++fi) {
      const ArrFace& F = res.faces[fi];
      if (F.unbounded || (second ? (!F.has_sample || F.has_second_sample) : F.has_sample)) continue;
      const auto [x0f, x1f] = face_x[fi];
      if (!(x1f > x0f)) continue;
      const auto L = static_cast<std::size_t>(std::lower_bound(vx.begin(), vx.end(), x0f) - vx.begin());
      const auto R = static_cast<std::size_t>(std::lower_bound(vx.begin(), vx.end(), x1f) - vx.begin());
      if (R <= L || R >= vx.size()) continue;
      // second samples: prefer a slab other than the first sample's when the face has several
      std::size_t last = R - 1;
      if (second && R - 1 > L && F.sample.x > vx[R - 1]) last = R - 2;
      want.emplace_back(last, L);
    }
    std::sort(want.begin(), want.end());
    std::map<std::size_t, double> lines;  // slab index k: (vx[k], vx[k+1]) -> x0
    std::size_t last_line = 0;
    bool have_line = false;
    for (const auto& [r, l] : want) {
      if (have_line && l <= last_line) continue;  // stabbed already
      const double xl = vx[r], xr = vx[r + 1];
      if (!(xr - xl > 1e-12 * (1 + std::abs(xl) + std::abs(xr)))) continue;
      last_line = r, have_line = true;
      lines.emplace(r, xl + (second ? 0.37 : 0.5) * (xr - xl));
    }
    // Sweep the lines left to right with the edges whose padded x-span contains x0.
    std::vector<std::size_t> by_lo(res.edges.size());
    std::iota(by_lo.begin(), by_lo.end(), 0);
    std::sort(by_lo.begin(), by_lo.end(), [&](std::size_t i, std::size_t j) { return span[i].lo < span[j].lo; });
    std::size_t next = 0;
    std::vector<std::size_t> active;
    for (const auto& [slab, x0] : lines) {
      while (next < by_lo.size() && span[by_lo[next]].lo <= x0) active.push_back(by_lo[next++]);
      active.erase(std::remove_if(active.begin(), active.end(), [&](std::size_t i) { return span[i].hi < x0; }),
                   active.end());
      auto needs = [&](std::size_t fi) {
        const ArrFace& F = res.faces[fi];
        if (F.unbounded) return false;
        if (!F.has_sample) return true;
        return second && !F.has_second_sample && F.sample.x != x0;
      };
      bool any = false;
      for (std::size_t i : active)
        if (needs(face_above[i])) { any = true; break; }
      if (!any) { ++slab_lines_skipped; continue; }
      ++slab_lines;
      const Alg X(gq(x0));
      std::vector<std::size_t> crossing;
      bool rejected = false;
      for (std::size_t i : active) {
        const XCurve& xc = edge_he[i]->curve();
        if (xc.is_vertical()) {
          if (CGAL::compare(edge_he[i]->source()->point().x(), X) == CGAL::EQUAL) { rejected = true; break; }
          continue;
        }
        bool eq_min = false, eq_max = false;
        if (!xc.is_in_x_range(X, &eq_min, &eq_max)) continue;
        if (eq_min || eq_max) { rejected = true; break; }  // a vertex at x0
        crossing.push_back(i);
      }
      if (rejected || crossing.size() < 2) continue;
      // The y of every crossing edge at x0: the root with the edge's arc number in the fiber
      // of its curve (one univariate root isolation per curve and line).
      const mpq_class x0q(x0);
      std::unordered_map<std::size_t, Fiber> fibers;
      std::vector<Alg> ys;
      ys.reserve(crossing.size());
      for (std::size_t i : crossing) {
        const XCurve& xc = edge_he[i]->curve();
        auto it = fibers.find(xc.curve().id());
        if (it == fibers.end()) it = fibers.emplace(xc.curve().id(), fiber_at(xc.curve(), x0q)).first;
        const Fiber& fb = it->second;
        const int k = xc.arcno();
        if (!fb.ok || k < 0 || static_cast<std::size_t>(k) >= fb.roots.size()) { rejected = true; break; }
        ys.push_back(fb.roots[static_cast<std::size_t>(k)]);
      }
      if (rejected) continue;
      std::vector<std::size_t> ord(crossing.size());
      std::iota(ord.begin(), ord.end(), 0);
      bool tie = false;
      std::sort(ord.begin(), ord.end(), [&](std::size_t u, std::size_t v) {
        const CGAL::Comparison_result r = CGAL::compare(ys[u], ys[v]);
        if (r == CGAL::EQUAL && u != v) tie = true;
        return r == CGAL::SMALLER;
      });
      if (tie) continue;  // two edges meet at x0: cannot happen off vertices; skip the line
      for (std::size_t k = 0; k + 1 < ord.size(); ++k) {
        const std::size_t lo = crossing[ord[k]], hi = crossing[ord[k + 1]];
        const std::size_t fi = face_above[lo];
        if (fi != face_below[hi]) throw std::logic_error("caging-set arrangement: inconsistent slab order");
        if (!needs(fi)) continue;
        const Alg &yl = ys[ord[k]], &yh = ys[ord[k + 1]];
        double ystar = 0;
        bool ok = false;
        for (int it = 0; it < 200 && !ok; ++it) {
          if (it > 0) yl.refine(), yh.refine();
          const double a = bounds_of(yl).second, b = bounds_of(yh).first;
          if (!(a < b)) continue;
          ystar = 0.5 * (a + b);
          const Alg Y(gq(ystar));
          ok = CGAL::compare(yl, Y) == CGAL::SMALLER && CGAL::compare(Y, yh) == CGAL::SMALLER;
        }
        if (!ok) continue;
        ArrFace& F = res.faces[fi];
        if (!F.has_sample) F.sample = {x0, ystar}, F.has_sample = true;
        else F.second_sample = {x0, ystar}, F.has_second_sample = true;
      }
    }
  };
  if (options.shared_lines) {
    slab_pass(false);
    if (options.second_samples) slab_pass(true);
  }
  res.slab_lines = slab_lines;
  res.slab_lines_skipped = slab_lines_skipped;

  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    ArrFace& F = res.faces[face_index.at(&*f)];
    if (F.unbounded || (F.has_sample && (F.has_second_sample || !options.second_samples))) continue;
    ++res.faces_searched;
    // Candidate halfedges, widest x-range first.
    std::vector<std::pair<double, Arr::Halfedge_const_handle>> cand;
    auto c = f->outer_ccb(), cur = c;
    do {
      if (!cur->curve().is_vertical()) {
        const auto& E = res.edges[edge_of_halfedge.at(&*cur).first];
        cand.emplace_back(std::abs(E.target_d.x - E.source_d.x), Arr::Halfedge_const_handle(cur));
      }
    } while (++cur != c);
    std::stable_sort(cand.begin(), cand.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    int found = F.has_sample ? 1 : 0;
    const int wanted = options.second_samples ? 2 : 1;
    for (const auto& [w, h] : cand) {
      if (found == wanted) break;
      const std::size_t e = edge_of_halfedge.at(&*h).first;
      const bool above = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
      const auto& E = res.edges[e];
      const double xl = std::min(E.source_d.x, E.target_d.x), xr = std::max(E.source_d.x, E.target_d.x);
      // first sample near the middle, second one elsewhere on another edge (or the same)
      for (double frac : {0.5, 0.3, 0.7, 0.41, 0.59, 0.2, 0.8}) {
        Point2 s;
        if (!sample_at(e, above, xl + frac * (xr - xl), s)) continue;
        if (found == 0) {
          F.sample = s, F.has_sample = true, found = 1;
          if (wanted == 1) break;
          continue;  // look for the second sample on the next edge
        }
        if (s.x != F.sample.x || s.y != F.sample.y) {
          F.second_sample = s, F.has_second_sample = true, found = 2;
          break;
        }
      }
    }
    // Slivers (faces thinner than a few ulps in x, e.g. between nearly tangent curves): the
    // fractions above all round to the same double x0, often outside the face's exact x-range.
    // Last resort: every double x0 in the EXACT x-range of each boundary halfedge (the end
    // points' isolating intervals), up to kMaxUlps of them per halfedge; sample_at verifies
    // each one exactly (x0 strictly inside the range, off every vertex, y* strictly inside).
    // A face whose x-range holds no double at all has no point with double coordinates: it is
    // left without a sample (reported "no certified interior point").
    constexpr int kMaxUlps = 64;
    for (const auto& [w, h] : cand) {
      if (found >= 1) break;
      const std::size_t e = edge_of_halfedge.at(&*h).first;
      const bool above = h->direction() == CGAL::ARR_LEFT_TO_RIGHT;
      const XCurve& xh = h->curve();
      const Alg xlo = xh.curve_end(CGAL::ARR_MIN_END).x(), xhi = xh.curve_end(CGAL::ARR_MAX_END).x();
      for (const Alg* x : {&xlo, &xhi})  // narrow the isolating intervals to a few ulps
        for (int it = 0; it < 200; ++it) {
          const auto [l, u] = bounds_of(*x);
          if (!(std::nextafter(std::nextafter(l, INFINITY), INFINITY) < u)) break;
          x->refine();
        }
      const double d0 = bounds_of(xlo).first, d1 = bounds_of(xhi).second;
      int steps = 0;
      for (double x0 = d0; x0 <= d1 && steps < kMaxUlps; x0 = std::nextafter(x0, INFINITY), ++steps) {
        Point2 s;
        if (!sample_at(e, above, x0, s)) continue;
        F.sample = s, F.has_sample = true, found = 1;
        ++res.faces_sampled_by_ulps;
        break;
      }
    }
  }
  res.seconds_samples = cpu_seconds_since(ts);
  return res;
}

}  // namespace cagekit::three_finger::detail
