// SPDX-License-Identifier: GPL-3.0-or-later
// Enumeration of the equilibrium curves E_P(a, b), thesis section 5.2.1 (Theorem 5.2.2).
//
// Every grasp family is a one-parameter family of grasps (p, q, r) in the frame of P, p and q
// the contacts of the base fingers a and b (|p - q| = d), r the contact of the third finger.
// Its curve is c = a + M(r - p), M the rotation taking q - p onto b - a. A family is described
// by (i) its parameter domain (the circle of directions v = q - p, |v| = d, or an interval of
// positions lambda along an edge), (ii) a list of critical functions, affine in the parameter,
// whose sign changes are the only places where the family can start or stop being a valid
// equilibrium grasp in F, and (iii) an exact validity predicate. The domain is cut at the roots
// of the critical functions and every piece is classified by the predicate at one interior
// sample, evaluated exactly in Q(sqrt D) (quadratic_number.hpp).
#include "cagekit/three_finger/equilibrium_curves.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"

namespace cagekit::three_finger {

const char* to_string(GraspType t) {
  switch (t) {
    case GraspType::two_finger_edge_vertex: return "two_finger_edge_vertex";
    case GraspType::two_finger_vertex_vertex: return "two_finger_vertex_vertex";
    case GraspType::two_finger_parallel_edges: return "two_finger_parallel_edges";
    case GraspType::base_at_vertex: return "base_at_vertex";
    case GraspType::third_at_vertex: return "third_at_vertex";
    case GraspType::three_edges: return "three_edges";
  }
  return "?";
}

const char* to_string(CurveType t) {
  switch (t) {
    case CurveType::circular_arc: return "circular_arc";
    case CurveType::segment: return "segment";
    case CurveType::limacon: return "limacon";
  }
  return "?";
}

GraspSample EquilibriumCurve::at(double t) const {
  auto g = evaluate ? evaluate(t) : std::nullopt;
  if (!g) throw std::logic_error("EquilibriumCurve::at: parameter outside the family");
  return *g;
}

std::vector<Point2> EquilibriumCurve::polyline(double tolerance) const {
  std::vector<Point2> out;
  const double lo = parameter.lo, hi = parameter.hi;
  const int base = 32;
  auto point = [&](double t) { return at(t).c; };
  auto dist_to_chord = [](const Point2& m, const Point2& x, const Point2& y) {
    const double dx = y.x - x.x, dy = y.y - x.y, len = std::hypot(dx, dy);
    if (len == 0) return std::hypot(m.x - x.x, m.y - x.y);
    return std::fabs((m.x - x.x) * dy - (m.y - x.y) * dx) / len;
  };
  std::function<void(double, const Point2&, double, const Point2&, int)> refine =
      [&](double t0, const Point2& p0, double t1, const Point2& p1, int depth) {
        const double tm = 0.5 * (t0 + t1);
        const Point2 pm = point(tm);
        if (depth < 14 && dist_to_chord(pm, p0, p1) > tolerance) {
          refine(t0, p0, tm, pm, depth + 1);
          refine(tm, pm, t1, p1, depth + 1);
        } else {
          out.push_back(p1);
        }
      };
  Point2 prev = point(lo);
  out.push_back(prev);
  for (int i = 1; i <= base; ++i) {
    const double t0 = lo + (hi - lo) * (i - 1) / base, t1 = lo + (hi - lo) * i / base;
    const Point2 p1 = point(t1);
    refine(t0, prev, t1, p1, 0);
    prev = p1;
  }
  return out;
}

QPoint direction_vector(const DirectionRoot& r, const Exact& d2) {
  const Exact c2 = r.cx * r.cx + r.cy * r.cy;
  const Exact disc = d2 * c2 - r.c0 * r.c0;
  const Exact br(r.branch);
  return QPoint(QuadNum(-r.c0 * r.cx / c2, -br * r.cy / c2, disc),
                QuadNum(-r.c0 * r.cy / c2, br * r.cx / c2, disc));
}

std::optional<QPoint> EquilibriumCurve::end_point(bool hi) const {
  if (parameter.kind != ParameterKind::direction || parameter.full_circle || !place_exact)
    return std::nullopt;
  const auto& root = hi ? parameter.hi_root : parameter.lo_root;
  if (!root) return std::nullopt;
  return place_exact(direction_vector(*root, base_distance2));
}

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

using Q = QuadNum;
using QP = QPoint;

QP rat(const Exact& x, const Exact& y) { return QP(Q(x), Q(y)); }

[[noreturn]] void unsupported(const std::string& msg) {
  throw InputError(InputErrorCode::unsupported, msg);
}

// ---------------------------------------------------------------------------------------------
// Affine functions of the direction v = q - p (coefficients rational).
struct AffV {
  Exact c0{0}, cx{0}, cy{0};
  Q at(const QP& v) const { return Q(c0) + Q(cx) * v.x + Q(cy) * v.y; }
  friend AffV operator+(const AffV& f, const AffV& g) { return {f.c0 + g.c0, f.cx + g.cx, f.cy + g.cy}; }
  friend AffV operator-(const AffV& f, const AffV& g) { return {f.c0 - g.c0, f.cx - g.cx, f.cy - g.cy}; }
  friend AffV operator*(const Exact& s, const AffV& f) { return {s * f.c0, s * f.cx, s * f.cy}; }
  static AffV constant(const Exact& c) { return {c, 0, 0}; }
};
struct AffVP {
  AffV x, y;
  QP at(const QP& v) const { return {x.at(v), y.at(v)}; }
  static AffVP constant(const ExactPoint2& p) { return {AffV::constant(p.x), AffV::constant(p.y)}; }
  friend AffVP operator+(const AffVP& f, const AffVP& g) { return {f.x + g.x, f.y + g.y}; }
  friend AffVP operator-(const AffVP& f, const AffVP& g) { return {f.x - g.x, f.y - g.y}; }
};
AffVP scale(const AffV& s, const ExactPoint2& u) {  // s(v) * u
  return {u.x * s, u.y * s};
}
AffV dotv(const AffVP& f, const ExactPoint2& u) { return u.x * f.x + u.y * f.y; }
AffV crossv(const ExactPoint2& u, const AffVP& f) { return u.x * f.y - u.y * f.x; }  // u x f
AffV crossv(const AffVP& f, const ExactPoint2& u) { return u.y * f.x - u.x * f.y; }  // f x u

// Affine functions of a slide parameter lambda (coefficients in one Q(sqrt D)).
struct AffL {
  Q c0{0}, c1{0};
  Q at(const Q& l) const { return c0 + c1 * l; }
  friend AffL operator+(const AffL& f, const AffL& g) { return {f.c0 + g.c0, f.c1 + g.c1}; }
  friend AffL operator-(const AffL& f, const AffL& g) { return {f.c0 - g.c0, f.c1 - g.c1}; }
  friend AffL operator*(const Q& s, const AffL& f) { return {s * f.c0, s * f.c1}; }
};
struct AffLP {
  AffL x, y;
  QP at(const Q& l) const { return {x.at(l), y.at(l)}; }
};
AffLP line_through(const QP& p0, const QP& dir) { return {{p0.x, dir.x}, {p0.y, dir.y}}; }
AffLP operator-(const AffLP& f, const QP& p) { return {f.x - AffL{p.x, 0}, f.y - AffL{p.y, 0}}; }
AffL dotl(const AffLP& f, const QP& u) { return u.x * f.x + u.y * f.y; }
AffL crossl(const QP& u, const AffLP& f) { return u.x * f.y - u.y * f.x; }
AffL crossl(const AffLP& f, const QP& u) { return u.y * f.x - u.x * f.y; }

// ---------------------------------------------------------------------------------------------
// Exact tests on points with coordinates in one Q(sqrt D).
int orient(const QP& a, const QP& b, const QP& c) { return cross(b - a, c - a).sign(); }
bool on_closed_segment(const QP& p, const QP& a, const QP& b) {
  if (orient(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool segments_meet(const QP& p1, const QP& p2, const QP& q1, const QP& q2) {
  const int o1 = orient(p1, p2, q1), o2 = orient(p1, p2, q2);
  const int o3 = orient(q1, q2, p1), o4 = orient(q1, q2, p2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_closed_segment(q1, p1, p2) || on_closed_segment(q2, p1, p2) ||
         on_closed_segment(p1, q1, q2) || on_closed_segment(p2, q1, q2);
}

// A rational unit vector at angle about phi (Pythagorean parametrization).
QP rational_unit(double phi) {
  phi = std::remainder(phi, kTwoPi);  // (-pi, pi]
  bool neg = false;
  if (std::fabs(phi) > std::numbers::pi / 2) {
    phi = phi > 0 ? phi - std::numbers::pi : phi + std::numbers::pi;
    neg = true;
  }
  const Exact m(std::tan(phi / 2));
  const Exact den = 1 + m * m;
  Exact ex = (1 - m * m) / den, ey = 2 * m / den;
  if (neg) ex = -ex, ey = -ey;
  return rat(ex, ey);
}

double angle_of(double x, double y) {
  double a = std::atan2(y, x);
  if (a < 0) a += kTwoPi;
  return a;
}

// ---------------------------------------------------------------------------------------------
// The polygon with exact edge data.
struct PolyData {
  Polygon P;  // a copy: curve evaluators outlive the caller's polygon
  std::size_t n;
  std::vector<ExactPoint2> V, U, N;  // vertices, edge vectors, inward edge normals (J U)
  std::vector<int> cone_sign;        // sign(N[i-1] x N[i]); 0 for collinear vertices
  double magnitude = 0;              // sum of |coordinates| bounds (filter scale)

  explicit PolyData(const Polygon& poly) : P(poly), n(poly.size()) {
    for (std::size_t i = 0; i < n; ++i) V.emplace_back(poly.vertex(i));
    for (std::size_t i = 0; i < n; ++i) {
      const ExactPoint2& s = V[i];
      const ExactPoint2& t = V[(i + 1) % n];
      U.emplace_back(t.x - s.x, t.y - s.y);
      N.emplace_back(-(t.y - s.y), t.x - s.x);  // CCW polygon: interior on the left
    }
    for (std::size_t i = 0; i < n; ++i) {
      const ExactPoint2& a = N[(i + n - 1) % n];
      const ExactPoint2& b = N[i];
      cone_sign.push_back(sgn(a.x * b.y - a.y * b.x));
    }
    const BoundingBox& bb = poly.bbox();
    magnitude = std::fabs(bb.xmin) + std::fabs(bb.xmax) + std::fabs(bb.ymin) + std::fabs(bb.ymax);
  }
  const ExactPoint2& prev_normal(std::size_t i) const { return N[(i + n - 1) % n]; }

  // Is direction g (non-zero) in the force cone of vertex i (thesis Fig. 2.2, 2.3)?
  bool cone_contains(std::size_t i, const QP& g) const {
    const int s = cone_sign[i];
    if (s == 0) return false;
    return s * cross(rat(prev_normal(i).x, prev_normal(i).y), g).sign() >= 0 &&
           s * cross(g, rat(N[i].x, N[i].y)).sign() >= 0 && !(g.x.sign() == 0 && g.y.sign() == 0);
  }
  bool cone_contains(std::size_t i, const ExactPoint2& g) const { return cone_contains(i, rat(g.x, g.y)); }

  // Exact location of a point: -1 interior, 0 boundary, +1 exterior (crossing number).
  int locate(const QP& z) const {
    bool inside = false;
    for (std::size_t j = 0; j < n; ++j) {
      const QP a = rat(V[j].x, V[j].y), b = rat(V[(j + 1) % n].x, V[(j + 1) % n].y);
      const int o = orient(a, b, z);
      if (o == 0 && on_closed_segment(z, a, b)) return 0;
      const bool ua = a.y > z.y, ub = b.y > z.y;
      if (ua != ub) {
        // The edge crosses the horizontal line through z; count it when it does so to the
        // right of z, i.e. z lies left of an upward edge or right of a downward one.
        if ((ub && o > 0) || (!ub && o < 0)) inside = !inside;
      }
    }
    return inside ? -1 : 1;
  }
  // Floating-point filter for locate(): the double image of z is within ~1e-15 relative of z;
  // if it is farther than 1e-9 (relative to the coordinates' magnitude) from every edge, the
  // exact location of the double point is the location of z. Otherwise: exact.
  int locate_filtered(const QP& z) const {
    const Point2 zd = z.to_double();
    double mag = std::fabs(zd.x) + std::fabs(zd.y);
    for (const QuadNum* c : {&z.x, &z.y})
      mag += std::fabs(c->alpha().get_d()) + std::fabs(c->beta().get_d()) * std::sqrt(c->radicand().get_d());
    mag += magnitude;
    if (!std::isfinite(mag)) return locate(z);
    double dmin = 1e300;
    for (std::size_t j = 0; j < n; ++j) {
      const Point2 a = P.vertex(j), b = P.vertex(j + 1);
      const double ux = b.x - a.x, uy = b.y - a.y, wx = zd.x - a.x, wy = zd.y - a.y;
      double t = (ux * wx + uy * wy) / (ux * ux + uy * uy);
      t = std::clamp(t, 0.0, 1.0);
      dmin = std::min(dmin, std::hypot(wx - t * ux, wy - t * uy));
    }
    if (dmin > 1e-9 * mag) return P.locate(zd);
    return locate(z);
  }
  bool segment_touches_boundary(const QP& s0, const QP& s1) const {
    for (std::size_t j = 0; j < n; ++j)
      if (segments_meet(s0, s1, rat(V[j].x, V[j].y), rat(V[(j + 1) % n].x, V[(j + 1) % n].y)))
        return true;
    return false;
  }
};

// Is every force pattern given by (direction, force sign sigma, position tau along the common
// direction) of three parallel lines of action an equilibrium? Sum sigma_i k_i = 0 and
// sum sigma_i k_i tau_i = 0 with k >= 0 not all 0: the finger whose sign is alone lies between
// the other two (closed).
bool parallel_equilibrium(const int sigma[3], const Q tau[3]) {
  if (sigma[0] == sigma[1] && sigma[1] == sigma[2]) return false;
  int lone = 0;
  if (sigma[0] == sigma[1]) lone = 2;
  else if (sigma[0] == sigma[2]) lone = 1;
  const int o1 = (lone + 1) % 3, o2 = (lone + 2) % 3;
  return ((tau[lone] - tau[o1]) * (tau[lone] - tau[o2])).sign() <= 0;
}

// Do three directions positively span the plane (closed: coefficients >= 0, not all 0)?
// The coefficients of k1 f1 + k2 f2 + k3 f3 = 0 are proportional to (f2 x f3, f3 x f1, f1 x f2).
bool positively_span(const QP& f1, const QP& f2, const QP& f3) {
  const int s1 = cross(f2, f3).sign(), s2 = cross(f3, f1).sign(), s3 = cross(f1, f2).sign();
  const bool nonneg = s1 >= 0 && s2 >= 0 && s3 >= 0, nonpos = s1 <= 0 && s2 <= 0 && s3 <= 0;
  return (nonneg || nonpos) && (s1 != 0 || s2 != 0 || s3 != 0);
}

// ---------------------------------------------------------------------------------------------
// Direction domains: arcs of the circle |v|^2 = d2.
struct DirRootFull {
  DirectionRoot root;
  QP point;  // exact, in Q(sqrt(disc))
};

struct DirArc {
  double lo = 0, hi = 0;
  bool full = false;
  std::optional<DirectionRoot> lo_root, hi_root;
};

std::vector<DirArc> direction_domain(const Exact& d2, const std::vector<AffV>& fns,
                                     const std::function<bool(const QP&)>& valid, double sep,
                                     const std::string& what) {
  std::vector<DirRootFull> roots;
  for (const AffV& f : fns) {
    const Exact c2 = f.cx * f.cx + f.cy * f.cy;
    if (c2 == 0) continue;
    const Exact disc = d2 * c2 - f.c0 * f.c0;
    if (disc <= 0) continue;  // no crossing, or a tangency (no sign change)
    for (int branch : {1, -1}) {
      DirRootFull r;
      r.root = {f.c0, f.cx, f.cy, branch, 0};
      r.point = QP(Q(-f.c0 * f.cx / c2, Exact(-branch) * f.cy / c2, disc),
                   Q(-f.c0 * f.cy / c2, Exact(branch) * f.cx / c2, disc));
      const Point2 pd = r.point.to_double();
      r.root.angle = angle_of(pd.x, pd.y);
      roots.push_back(std::move(r));
    }
  }
  std::sort(roots.begin(), roots.end(),
            [](const DirRootFull& x, const DirRootFull& y) { return x.root.angle < y.root.angle; });
  // Merge exactly coincident roots; refuse near-coincident distinct ones.
  std::vector<DirRootFull> uniq;
  auto same_point = [](const DirRootFull& x, const DirRootFull& y) {
    // Exact comparison across the fields Q(sqrt disc_x) and Q(sqrt disc_y).
    return compare(x.point.x, y.point.x) == 0 && compare(x.point.y, y.point.y) == 0;
  };
  for (auto& r : roots) {
    if (!uniq.empty() && r.root.angle - uniq.back().root.angle < sep) {
      if (same_point(uniq.back(), r)) continue;
      unsupported("near-coincident end points of an equilibrium family (" + what +
                  "); their order is not certified");
    }
    uniq.push_back(std::move(r));
  }
  if (uniq.size() >= 2 && uniq.front().root.angle + kTwoPi - uniq.back().root.angle < sep) {
    if (same_point(uniq.back(), uniq.front())) uniq.pop_back();
    else unsupported("near-coincident end points of an equilibrium family (" + what + ")");
  }
  const Q sd = Q::sqrt_of(d2);
  auto sample_valid = [&](double phi) {
    const QP e = rational_unit(phi);
    return valid(QP(sd * e.x, sd * e.y));
  };
  std::vector<DirArc> out;
  const std::size_t m = uniq.size();
  if (m == 0) {
    if (sample_valid(0.0)) out.push_back({0, kTwoPi, true, std::nullopt, std::nullopt});
    return out;
  }
  std::vector<char> ok(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double lo = uniq[k].root.angle;
    const double hi = k + 1 < m ? uniq[k + 1].root.angle : uniq[0].root.angle + kTwoPi;
    ok[k] = sample_valid(0.5 * (lo + hi));
  }
  if (std::all_of(ok.begin(), ok.end(), [](char c) { return c; })) {
    out.push_back({0, kTwoPi, true, std::nullopt, std::nullopt});
    return out;
  }
  // Start after an invalid arc and collect runs of valid arcs.
  std::size_t start = 0;
  while (ok[start]) ++start;
  for (std::size_t step = 1; step <= m; ++step) {
    const std::size_t k = (start + step) % m;
    if (!ok[k]) continue;
    std::size_t e = k;
    std::size_t len = 1;
    while (ok[(e + 1) % m] && len < m) e = (e + 1) % m, ++len;
    DirArc arc;
    arc.lo = uniq[k].root.angle;
    arc.lo_root = uniq[k].root;
    arc.hi_root = uniq[(e + 1) % m].root;
    arc.hi = uniq[(e + 1) % m].root.angle;
    if (arc.hi <= arc.lo) arc.hi += kTwoPi;
    out.push_back(arc);
    step += len - 1;
  }
  return out;
}

// Slide domains: sub-intervals of [lo, hi].
std::vector<std::pair<Q, Q>> slide_domain(const Q& lo, const Q& hi, const std::vector<AffL>& fns,
                                          const std::function<bool(const Q&)>& valid) {
  std::vector<std::pair<Q, Q>> out;
  if (!(lo < hi)) return out;
  std::vector<Q> bp{lo};
  for (const AffL& f : fns) {
    if (f.c1.sign() == 0) continue;
    Q r = -f.c0 / f.c1;
    if (lo < r && r < hi) bp.push_back(r);
  }
  bp.push_back(hi);
  std::sort(bp.begin() + 1, bp.end() - 1);
  bp.erase(std::unique(bp.begin(), bp.end()), bp.end());
  std::optional<Q> run_lo;
  for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
    const bool ok = valid((bp[k] + bp[k + 1]) * Q(Exact(1, 2)));
    if (ok && !run_lo) run_lo = bp[k];
    if (!ok && run_lo) out.emplace_back(*run_lo, bp[k]), run_lo.reset();
  }
  if (run_lo) out.emplace_back(*run_lo, bp.back());
  return out;
}

// ---------------------------------------------------------------------------------------------
struct Scene {
  PolyData poly;
  Point2 a, b;
  ExactPoint2 ea, eb, w;  // w = b - a
  Exact d2;
  double d;
  EquilibriumCurveOptions opt;
  EquilibriumCurveStats stats;
  std::vector<EquilibriumCurve> curves;

  Scene(const Polygon& P, const Point2& a_, const Point2& b_, const EquilibriumCurveOptions& o)
      : poly(P), a(a_), b(b_), ea(a_), eb(b_), w(eb.x - ea.x, eb.y - ea.y), opt(o) {
    d2 = w.x * w.x + w.y * w.y;
    d = std::sqrt(d2.get_d());
  }

  // c = a + M (r - p) with M the rotation taking v = q - p onto b - a (double).
  Point2 place(const Point2& p, const Point2& q, const Point2& r) const {
    const double vx = q.x - p.x, vy = q.y - p.y, wx = b.x - a.x, wy = b.y - a.y;
    const double dd = vx * vx + vy * vy;
    const double cs = (vx * wx + vy * wy) / dd, sn = (vx * wy - vy * wx) / dd;
    const double x = r.x - p.x, y = r.y - p.y;
    return {a.x + cs * x - sn * y, a.y + sn * x + cs * y};
  }
  // Exact version with v in some Q(sqrt D).
  QP place_exact(const QP& v, const QP& rp) const {
    const QP W = rat(w.x, w.y);
    const Q inv = Q(1 / d2);
    const Q cs = dot(v, W) * inv, sn = cross(v, W) * inv;
    return QP(Q(ea.x) + cs * rp.x - sn * rp.y, Q(ea.y) + sn * rp.x + cs * rp.y);
  }
  Point2 dir(double theta) const { return {d * std::cos(theta), d * std::sin(theta)}; }

  static Point2 todbl(const ExactPoint2& p) { return {p.x.get_d(), p.y.get_d()}; }
  std::string edge_name(std::size_t k) const { return "edge " + std::to_string(k); }
  std::string vertex_name(std::size_t k) const { return "vertex " + std::to_string(k); }

  void add_direction_curves(EquilibriumCurve proto, const std::vector<DirArc>& arcs) {
    for (const DirArc& arc : arcs) {
      EquilibriumCurve c = proto;
      c.parameter.kind = ParameterKind::direction;
      c.parameter.lo = arc.lo;
      c.parameter.hi = arc.hi;
      c.parameter.full_circle = arc.full;
      c.parameter.lo_root = arc.lo_root;
      c.parameter.hi_root = arc.hi_root;
      c.base_distance2 = d2;
      curves.push_back(std::move(c));
    }
  }
  void add_slide_curves(EquilibriumCurve proto, const std::vector<std::pair<Q, Q>>& pieces,
                        const std::string& meaning,
                        const std::function<QP(const Q&)>& exact_point) {
    for (const auto& [lo, hi] : pieces) {
      EquilibriumCurve c = proto;
      c.parameter.kind = ParameterKind::slide;
      c.parameter.lo = lo.to_double();
      c.parameter.hi = hi.to_double();
      c.parameter.lo_exact = lo;
      c.parameter.hi_exact = hi;
      c.parameter.slide_meaning = meaning;
      c.segment = SegmentSupport{exact_point(lo), exact_point(hi)};
      curves.push_back(std::move(c));
    }
  }

  // ----- Case 1: two-finger equilibria involving the third finger. ---------------------------
  // `x` is the contact of the involved base finger, `r` the third finger's, both fixed.
  void two_finger_fixed(GraspType type, const ExactPoint2& x, Feature fx, const ExactPoint2& r,
                        Feature fr) {
    const std::size_t n = poly.n;
    for (int involved = 0; involved < 2; ++involved) {  // 0: finger a involved, 1: finger b
      ++stats.families_examined;
      const Exact s = involved == 0 ? 1 : -1;  // free finger = x + s v
      std::vector<AffV> fns;
      for (std::size_t j = 0; j < n; ++j) {
        const ExactPoint2& Uj = poly.U[j];
        const Exact dx = x.x - poly.V[j].x, dy = x.y - poly.V[j].y;
        fns.push_back({Uj.x * dy - Uj.y * dx, -s * Uj.y, s * Uj.x});
      }
      const QP X = rat(x.x, x.y);
      auto valid = [&](const QP& v) { return poly.locate_filtered(X + Q(s) * v) >= 0; };
      auto arcs = direction_domain(d2, fns, valid, opt.min_root_separation,
                                   std::string(to_string(type)));
      EquilibriumCurve proto;
      proto.type = CurveType::circular_arc;
      proto.grasp = type;
      proto.feature_c = fr;
      (involved == 0 ? proto.feature_a : proto.feature_b) = fx;
      proto.circle = CircleSupport{involved == 0 ? ea : eb,
                                   (r.x - x.x) * (r.x - x.x) + (r.y - x.y) * (r.y - x.y)};
      const Point2 xd = todbl(x), rd = todbl(r);
      const double sd = s.get_d();
      {
        // r - p: p = x (finger a involved) or p = x - v (finger b involved, q = x).
        const QP rx = rat(r.x - x.x, r.y - x.y);
        const bool a_involved = involved == 0;
        proto.place_exact = [this, rx, a_involved](const QP& v) {
          return place_exact(v, a_involved ? rx : rx + v);
        };
      }
      proto.evaluate = [this, xd, rd, sd](double th) -> std::optional<GraspSample> {
        const Point2 v = dir(th);
        GraspSample g;
        g.r = rd;
        if (sd > 0) g.p = xd, g.q = {xd.x + v.x, xd.y + v.y};
        else g.q = xd, g.p = {xd.x - v.x, xd.y - v.y};
        g.c = place(g.p, g.q, g.r);
        return g;
      };
      add_direction_curves(proto, arcs);
    }
  }

  // Parallel edges: the involved finger slides on [x0, x1], the third finger at x + off.
  void two_finger_parallel(const ExactPoint2& x0, const ExactPoint2& x1, Feature fx,
                           const ExactPoint2& off, Feature fr) {
    const std::size_t n = poly.n;
    const ExactPoint2 ux(x1.x - x0.x, x1.y - x0.y);
    for (int involved = 0; involved < 2; ++involved) {
      ++stats.families_examined;
      const Exact s = involved == 0 ? 1 : -1;
      std::vector<AffV> fns;
      for (std::size_t j = 0; j < n; ++j) {
        const ExactPoint2& Uj = poly.U[j];
        for (const ExactPoint2* e : {&x0, &x1}) {
          const Exact dx = e->x - poly.V[j].x, dy = e->y - poly.V[j].y;
          fns.push_back({Uj.x * dy - Uj.y * dx, -s * Uj.y, s * Uj.x});
        }
        // vertex j on the moving segment's line: ux x (V_j - x0 - s v)
        const Exact dx = poly.V[j].x - x0.x, dy = poly.V[j].y - x0.y;
        fns.push_back({ux.x * dy - ux.y * dx, s * ux.y, -s * ux.x});
      }
      const QP X0 = rat(x0.x, x0.y), X1 = rat(x1.x, x1.y);
      auto valid = [&](const QP& v) {
        const QP z0 = X0 + Q(s) * v, z1 = X1 + Q(s) * v;
        return poly.locate_filtered(z0) >= 0 || poly.segment_touches_boundary(z0, z1);
      };
      auto arcs = direction_domain(d2, fns, valid, opt.min_root_separation,
                                   "two_finger_parallel_edges");
      EquilibriumCurve proto;
      proto.type = CurveType::circular_arc;
      proto.grasp = GraspType::two_finger_parallel_edges;
      proto.feature_c = fr;
      (involved == 0 ? proto.feature_a : proto.feature_b) = fx;
      proto.circle = CircleSupport{involved == 0 ? ea : eb, off.x * off.x + off.y * off.y};
      const Point2 x0d = todbl(x0), x1d = todbl(x1), offd = todbl(off);
      const double sd = s.get_d();
      {
        // r - p = off (finger a on the sliding edge) or off + v (finger b there, p = x - v).
        const QP offq = rat(off.x, off.y);
        const bool a_involved = involved == 0;
        proto.place_exact = [this, offq, a_involved](const QP& v) {
          return place_exact(v, a_involved ? offq : offq + v);
        };
      }
      proto.evaluate = [this, x0d, x1d, offd, sd](double th) -> std::optional<GraspSample> {
        const Point2 v = dir(th);
        // Any position of the sliding pair whose free finger is in F (drawing and tests).
        std::optional<GraspSample> best;
        for (int i = 0; i <= 256; ++i) {
          const double t = i / 256.0;
          const Point2 x{x0d.x + t * (x1d.x - x0d.x), x0d.y + t * (x1d.y - x0d.y)};
          const Point2 z{x.x + sd * v.x, x.y + sd * v.y};
          GraspSample g;
          g.r = {x.x + offd.x, x.y + offd.y};
          if (sd > 0) g.p = x, g.q = z;
          else g.q = x, g.p = z;
          g.c = place(g.p, g.q, g.r);
          if (!best) best = g;
          if (poly.P.locate(z) >= 0) return g;
        }
        return best;
      };
      add_direction_curves(proto, arcs);
    }
  }

  void case_two_finger() {
    const std::size_t n = poly.n;
    auto neg = [](const ExactPoint2& p) { return ExactPoint2(-p.x, -p.y); };
    // 1(b) vertex-vertex.
    for (std::size_t i = 0; i < n; ++i) {
      if (poly.cone_sign[i] == 0) continue;
      for (std::size_t j = i + 1; j < n; ++j) {
        if (poly.cone_sign[j] == 0) continue;
        const ExactPoint2 u(poly.V[j].x - poly.V[i].x, poly.V[j].y - poly.V[i].y);
        const bool eq = (poly.cone_contains(i, u) && poly.cone_contains(j, neg(u))) ||
                        (poly.cone_contains(i, neg(u)) && poly.cone_contains(j, u));
        if (!eq) continue;
        if (u.x * u.x + u.y * u.y == d2) stats.base_pair_equilibrium = true;
        two_finger_fixed(GraspType::two_finger_vertex_vertex, poly.V[i], Feature::vertex(i),
                         poly.V[j], Feature::vertex(j));
        two_finger_fixed(GraspType::two_finger_vertex_vertex, poly.V[j], Feature::vertex(j),
                         poly.V[i], Feature::vertex(i));
      }
    }
    // 1(a) edge-vertex: the foot of the altitude from vertex j on edge k. A foot at a
    // collinear vertex counts as the edge interior (its force cone is the edge normal); it is
    // attributed to the edge that starts there.
    for (std::size_t k = 0; k < n; ++k) {
      const ExactPoint2& Uk = poly.U[k];
      const Exact len2 = Uk.x * Uk.x + Uk.y * Uk.y;
      for (std::size_t j = 0; j < n; ++j) {
        if (poly.cone_sign[j] == 0 || j == k || j == (k + 1) % n) continue;
        const Exact dx = poly.V[j].x - poly.V[k].x, dy = poly.V[j].y - poly.V[k].y;
        const Exact lam = (dx * Uk.x + dy * Uk.y) / len2;
        if (lam < 0 || lam >= 1) continue;
        if (lam == 0 && poly.cone_sign[k] != 0) continue;
        if (Uk.x * dy - Uk.y * dx == 0) continue;  // vertex on the edge's line
        if (!poly.cone_contains(j, neg(poly.N[k]))) continue;
        const ExactPoint2 foot(poly.V[k].x + lam * Uk.x, poly.V[k].y + lam * Uk.y);
        {
          const Exact fx = poly.V[j].x - foot.x, fy = poly.V[j].y - foot.y;
          if (fx * fx + fy * fy == d2) stats.base_pair_equilibrium = true;
        }
        two_finger_fixed(GraspType::two_finger_edge_vertex, foot, Feature::edge(k), poly.V[j],
                         Feature::vertex(j));
        two_finger_fixed(GraspType::two_finger_edge_vertex, poly.V[j], Feature::vertex(j), foot,
                         Feature::edge(k));
      }
    }
    // 1(c) parallel edges with opposite inward normals.
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t l = k + 1; l < n; ++l) {
        const ExactPoint2 &Nk = poly.N[k], &Nl = poly.N[l];
        if (Nk.x * Nl.y - Nk.y * Nl.x != 0 || Nk.x * Nl.x + Nk.y * Nl.y >= 0) continue;
        const Exact nk2 = Nk.x * Nk.x + Nk.y * Nk.y;
        const Exact h = ((poly.V[l].x - poly.V[k].x) * Nk.x + (poly.V[l].y - poly.V[k].y) * Nk.y) / nk2;
        if (h == 0) continue;
        const ExactPoint2 off(h * Nk.x, h * Nk.y);  // from edge k's line to edge l's line
        if (off.x * off.x + off.y * off.y == d2) stats.base_pair_equilibrium = true;
        const ExactPoint2& Uk = poly.U[k];
        const Exact uk2 = Uk.x * Uk.x + Uk.y * Uk.y;
        auto param = [&](const ExactPoint2& p) -> Exact {  // position of p - off along edge k
          return ((p.x - off.x - poly.V[k].x) * Uk.x + (p.y - off.y - poly.V[k].y) * Uk.y) / uk2;
        };
        Exact l1 = param(poly.V[l]), l2 = param(poly.V[(l + 1) % n]);
        if (l1 > l2) std::swap(l1, l2);
        const Exact lo = std::max(Exact(0), l1), hi = std::min(Exact(1), l2);
        if (!(lo < hi)) continue;
        const ExactPoint2 x0(poly.V[k].x + lo * Uk.x, poly.V[k].y + lo * Uk.y);
        const ExactPoint2 x1(poly.V[k].x + hi * Uk.x, poly.V[k].y + hi * Uk.y);
        const ExactPoint2 y0(x0.x + off.x, x0.y + off.y), y1(x1.x + off.x, x1.y + off.y);
        two_finger_parallel(x0, x1, Feature::edge(k), off, Feature::edge(l));
        two_finger_parallel(y0, y1, Feature::edge(l), neg(off), Feature::edge(k));
      }
    }
  }

  // ----- Case 2(a): a base finger at a vertex. -------------------------------------------------
  void case_base_at_vertex() {
    const std::size_t n = poly.n;
    for (std::size_t i = 0; i < n; ++i) {
      if (poly.cone_sign[i] == 0) continue;
      const ExactPoint2& Vi = poly.V[i];
      for (std::size_t l = 0; l < n; ++l) {
        const ExactPoint2 &Vl = poly.V[l], &Ul = poly.U[l];
        const Exact A = Ul.x * Ul.x + Ul.y * Ul.y;
        const Exact ex = Vl.x - Vi.x, ey = Vl.y - Vi.y;
        const Exact B = 2 * (Ul.x * ex + Ul.y * ey);
        const Exact C = ex * ex + ey * ey - d2;
        const Exact disc = B * B - 4 * A * C;
        if (disc < 0) continue;
        std::vector<Q> mus;
        if (disc == 0) mus.push_back(Q(-B / (2 * A)));
        else {
          mus.push_back(Q(-B / (2 * A), 1 / (2 * A), disc));
          mus.push_back(Q(-B / (2 * A), -1 / (2 * A), disc));
        }
        for (const Q& mu : mus) {
          if (mu < Q(0) || mu > Q(1)) continue;
          if (mu == Q(1)) continue;  // the target of edge l is the source of edge l + 1
          const QP q = rat(Vl.x, Vl.y) + mu * rat(Ul.x, Ul.y);
          if (mu == Q(0) && poly.cone_sign[l] != 0) {
            // Both base fingers at vertices (i, l) at distance exactly d: the other finger's
            // force ranges over a cone too (outside the thesis's general position).
            for (std::size_t m = 0; m < n; ++m) vertex_pair_family(i, l, m);
            continue;
          }
          for (std::size_t m = 0; m < n; ++m) base_at_vertex_family(i, l, q, m);
        }
      }
    }
  }

  // Base fingers a at vertex i and b at vertex j, |v_i v_j| = d, the third finger sliding on
  // edge m: r(lambda) = V_m + lambda U_m. A finite common point of the lines of action is
  // X = r + mu N_m; every condition of Thm 2.1.3 (both cones, positive spanning) is affine in
  // (lambda, mu), so for each sign pattern the valid (lambda, mu) form a convex polygon and the
  // valid lambda an interval whose ends are lambda-coordinates of intersections of two
  // boundary lines (all rational). Parallel lines of action are added separately.
  void vertex_pair_family(std::size_t i, std::size_t j, std::size_t m) {
    ++stats.families_examined;
    struct Lin {  // c0 + cl lambda + cm mu
      Exact c0{0}, cl{0}, cm{0};
    };
    const ExactPoint2 &Vm = poly.V[m], &Um = poly.U[m], &Nm = poly.N[m];
    const ExactPoint2 &vi = poly.V[i], &vj = poly.V[j];
    auto g = [&](const ExactPoint2& v) {  // X - v
      return std::pair<Lin, Lin>{Lin{Vm.x - v.x, Um.x, Nm.x}, Lin{Vm.y - v.y, Um.y, Nm.y}};
    };
    auto cross_cg = [](const ExactPoint2& A, const std::pair<Lin, Lin>& G) {  // A x G
      return Lin{A.x * G.second.c0 - A.y * G.first.c0, A.x * G.second.cl - A.y * G.first.cl,
                 A.x * G.second.cm - A.y * G.first.cm};
    };
    auto neg = [](const Lin& f) { return Lin{-f.c0, -f.cl, -f.cm}; };
    const auto gi = g(vi), gj = g(vj);
    const ExactPoint2 Dij(vi.x - vj.x, vi.y - vj.y);
    // cross(g_i, g_j) = cross(X, v_i - v_j) + cross(v_i, v_j) = -cross(D, X) + cross(v_i, v_j)
    const auto X = g(ExactPoint2(Exact(0), Exact(0)));
    Lin gij = neg(cross_cg(Dij, X));
    gij.c0 += vi.x * vj.y - vi.y * vj.x;
    const Lin L[7] = {cross_cg(poly.prev_normal(i), gi), neg(cross_cg(poly.N[i], gi)),
                      cross_cg(poly.prev_normal(j), gj), neg(cross_cg(poly.N[j], gj)),
                      neg(cross_cg(Nm, gj)),           cross_cg(Nm, gi),
                      gij};
    const int si = poly.cone_sign[i], sj = poly.cone_sign[j];
    std::vector<AffL> fns;
    auto add_break = [&](const Exact& lam) { fns.push_back(AffL{Q(-lam), Q(1)}); };
    for (int x = 0; x < 7; ++x) {
      if (L[x].cm == 0 && L[x].cl != 0) add_break(-L[x].c0 / L[x].cl);
      for (int y = x + 1; y < 7; ++y) {
        const Exact det = L[x].cl * L[y].cm - L[x].cm * L[y].cl;
        if (det != 0) add_break((L[x].cm * L[y].c0 - L[x].c0 * L[y].cm) / det);
      }
    }
    // Parallel lines of action (the common point at infinity).
    int psig[3] = {0, 0, 1};
    const bool ci = poly.cone_contains(i, Nm), cj = poly.cone_contains(j, Nm);
    const bool ni = poly.cone_contains(i, ExactPoint2(-Nm.x, -Nm.y));
    const bool nj = poly.cone_contains(j, ExactPoint2(-Nm.x, -Nm.y));
    const bool parallel_possible = (ci || ni) && (cj || nj);
    psig[0] = ci ? 1 : -1;
    psig[1] = cj ? 1 : -1;
    const Q ti = Q(vi.x * Um.x + vi.y * Um.y), tj = Q(vj.x * Um.x + vj.y * Um.y);
    const AffL tr{Q(Vm.x * Um.x + Vm.y * Um.y), Q(Um.x * Um.x + Um.y * Um.y)};
    if (parallel_possible) {
      fns.push_back(tr - AffL{ti, 0});
      fns.push_back(tr - AffL{tj, 0});
    }
    auto valid = [&](const Q& lamq) {
      const Exact lam = lamq.alpha();  // rational: all data of this family are rational
      if (parallel_possible) {
        const Q tau[3] = {ti, tj, tr.at(lamq)};
        if (parallel_equilibrium(psig, tau)) return true;
      }
      for (int sgi : {1, -1})
        for (int sgj : {1, -1})
          for (int tau : {1, -1}) {
            const int sign[7] = {si * sgi, si * sgi, sj * sgj, sj * sgj, tau * sgj, tau * sgi, tau * sgi * sgj};
            bool has_lo = false, has_hi = false, ok = true;
            Exact lo, hi;
            for (int x = 0; x < 7 && ok; ++x) {
              const Exact a0 = sign[x] * (L[x].c0 + L[x].cl * lam), b0 = sign[x] * L[x].cm;
              if (b0 == 0) {
                ok = a0 >= 0;
              } else if (b0 > 0) {
                const Exact bound = -a0 / b0;
                if (!has_lo || bound > lo) lo = bound, has_lo = true;
              } else {
                const Exact bound = -a0 / b0;
                if (!has_hi || bound < hi) hi = bound, has_hi = true;
              }
            }
            if (ok && (!has_lo || !has_hi || lo <= hi)) {
              // exclude X at a finger (every force direction then passes through X): the
              // feasible set must contain a mu with g_i, g_j != 0; it is an interval, so unless
              // it is a single point this holds.
              if (has_lo && has_hi && lo == hi) {
                const Exact mu = lo;
                const Exact gx = Vm.x + lam * Um.x + mu * Nm.x, gy = Vm.y + lam * Um.y + mu * Nm.y;
                if ((gx == vi.x && gy == vi.y) || (gx == vj.x && gy == vj.y)) continue;
              }
              return true;
            }
          }
      return false;
    };
    auto pieces = slide_domain(Q(0), Q(1), fns, valid);
    if (pieces.empty()) return;
    const QP pa = rat(vi.x, vi.y), pb = rat(vj.x, vj.y), v = pb - pa;
    EquilibriumCurve proto;
    proto.type = CurveType::segment;
    proto.grasp = GraspType::base_at_vertex;
    proto.feature_a = Feature::vertex(i);
    proto.feature_b = Feature::vertex(j);
    proto.feature_c = Feature::edge(m);
    const Point2 pad = pa.to_double(), pbd = pb.to_double(), vmd = todbl(Vm), umd = todbl(Um);
    proto.evaluate = [this, pad, pbd, vmd, umd](double lam) -> std::optional<GraspSample> {
      GraspSample gs{pad, pbd, {vmd.x + lam * umd.x, vmd.y + lam * umd.y}, {}};
      gs.c = place(gs.p, gs.q, gs.r);
      return gs;
    };
    const AffLP r = line_through(rat(Vm.x, Vm.y), rat(Um.x, Um.y));
    add_slide_curves(proto, pieces, "position of the third finger along edge " +
                                        std::to_string(m) + " (0 at its source vertex)",
                     [&](const Q& lam) { return place_exact(v, r.at(lam) - pa); });
  }

  void base_at_vertex_family(std::size_t i, std::size_t l, const QP& q, std::size_t m) {
    const QP Vi = rat(poly.V[i].x, poly.V[i].y);
    const QP Nl = rat(poly.N[l].x, poly.N[l].y), Nm = rat(poly.N[m].x, poly.N[m].y);
    const QP Um = rat(poly.U[m].x, poly.U[m].y), Ul = rat(poly.U[l].x, poly.U[l].y);
    const QP Np = rat(poly.prev_normal(i).x, poly.prev_normal(i).y), Ni = rat(poly.N[i].x, poly.N[i].y);
    const AffLP r = line_through(rat(poly.V[m].x, poly.V[m].y), Um);
    std::vector<AffL> fns;
    std::function<bool(const Q&)> valid;
    const bool parallel = cross(Nl, Nm).sign() == 0;
    int sig[3] = {0, 1, 1};  // forces at (vertex, q, r) for the parallel case
    if (!parallel) {
      // Lines of action at q and r meet at X(lambda) = q + mu'(lambda) N_l; the force at the
      // vertex must lie on the line through X (Thm 2.1.3).
      const Q nlum = dot(Nl, Um);
      const AffL mup = (Q(1) / nlum) * dotl(r - q, Um);
      const AffLP X = {AffL{q.x, 0} + Nl.x * mup, AffL{q.y, 0} + Nl.y * mup};
      const AffLP g = X - Vi;
      fns = {crossl(Np, g), crossl(g, Ni), crossl(Nm, g), crossl(g, Nl)};
      valid = [this, i, g, Nl, Nm](const Q& lam) {
        const QP gv = g.at(lam);
        for (int s : {1, -1}) {
          const QP gs = Q(s) * gv;
          if (poly.cone_contains(i, gs) && positively_span(gs, Nl, Nm)) return true;
        }
        return false;
      };
    } else {
      if (poly.cone_contains(i, Nl)) sig[0] = 1;
      else if (poly.cone_contains(i, Q(-1) * Nl)) sig[0] = -1;
      else return;
      sig[2] = dot(Nm, Nl).sign();
      if (sig[0] == sig[1] && sig[1] == sig[2]) return;
      const Q tp = dot(Vi, Ul), tq = dot(q, Ul);
      const AffL tr = dotl(r, Ul);
      fns = {tr - AffL{tp, 0}, tr - AffL{tq, 0}};
      valid = [sig, tp, tq, tr](const Q& lam) {
        const Q tau[3] = {tp, tq, tr.at(lam)};
        return parallel_equilibrium(sig, tau);
      };
    }
    for (int role = 0; role < 2; ++role) {  // 0: finger a at the vertex, 1: finger b
      ++stats.families_examined;
      auto pieces = slide_domain(Q(0), Q(1), fns, valid);
      if (pieces.empty()) continue;
      const QP pa = role == 0 ? Vi : q, pb = role == 0 ? q : Vi;
      const QP v = pb - pa;
      EquilibriumCurve proto;
      proto.type = CurveType::segment;
      proto.grasp = GraspType::base_at_vertex;
      proto.feature_a = role == 0 ? Feature::vertex(i) : Feature::edge(l);
      proto.feature_b = role == 0 ? Feature::edge(l) : Feature::vertex(i);
      proto.feature_c = Feature::edge(m);
      const Point2 pad = pa.to_double(), pbd = pb.to_double();
      const Point2 vm = todbl(poly.V[m]), um = todbl(poly.U[m]);
      proto.evaluate = [this, pad, pbd, vm, um](double lam) -> std::optional<GraspSample> {
        GraspSample g{pad, pbd, {vm.x + lam * um.x, vm.y + lam * um.y}, {}};
        g.c = place(g.p, g.q, g.r);
        return g;
      };
      add_slide_curves(proto, pieces, "position of the third finger along edge " +
                                          std::to_string(m) + " (0 at its source vertex)",
                       [&](const Q& lam) { return place_exact(v, r.at(lam) - pa); });
    }
  }

  // ----- Cases 2(b), 2(c): base fingers on edges k, l. ---------------------------------------
  bool pair_reaches_d(std::size_t k, std::size_t l) const {
    const Point2 a0 = poly.P.edge_source(k), a1 = poly.P.edge_target(k);
    const Point2 b0 = poly.P.edge_source(l), b1 = poly.P.edge_target(l);
    if (squared_distance_segment_segment(a0, a1, b0, b1) > d2) return false;
    Exact mx = 0;
    for (const Point2* x : {&a0, &a1})
      for (const Point2* y : {&b0, &b1}) mx = std::max(mx, squared_distance(*x, *y));
    return mx >= d2;
  }

  void case_base_on_edges() {
    const std::size_t n = poly.n;
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t l = 0; l < n; ++l) {
        if (!pair_reaches_d(k, l)) continue;
        const ExactPoint2 &Uk = poly.U[k], &Ul = poly.U[l];
        if (Uk.x * Ul.y - Uk.y * Ul.x != 0) nonparallel_pair(k, l);
        else parallel_pair(k, l);
      }
  }

  void nonparallel_pair(std::size_t k, std::size_t l) {
    const std::size_t n = poly.n;
    const ExactPoint2 &Uk = poly.U[k], &Ul = poly.U[l], &Vk = poly.V[k], &Vl = poly.V[l];
    const ExactPoint2 &Nk = poly.N[k], &Nl = poly.N[l];
    const Exact ckl = Uk.x * Ul.y - Uk.y * Ul.x;  // U_k x U_l != 0
    // Apex t of the two supporting lines.
    const Exact st = ((Vl.x - Vk.x) * Ul.y - (Vl.y - Vk.y) * Ul.x) / ckl;
    const ExactPoint2 t(Vk.x + st * Uk.x, Vk.y + st * Uk.y);
    // q - p = v with p = t + s U_k, q = t + s' U_l: s = (v x U_l)/(U_l x U_k), s' = (v x U_k)/(U_l x U_k).
    const Exact clk = -ckl;
    const AffV s{0, Ul.y / clk, -Ul.x / clk}, sp{0, Uk.y / clk, -Uk.x / clk};
    const AffVP p = AffVP::constant(t) + scale(s, Uk), q = AffVP::constant(t) + scale(sp, Ul);
    const Exact uk2 = Uk.x * Uk.x + Uk.y * Uk.y, ul2 = Ul.x * Ul.x + Ul.y * Ul.y;
    const AffV lk = (1 / uk2) * dotv(p - AffVP::constant(Vk), Uk);
    const AffV ll = (1 / ul2) * dotv(q - AffVP::constant(Vl), Ul);
    const AffV one = AffV::constant(1);
    // X: intersection of the normal lines at p and q: X.U_k = p.U_k, X.U_l = q.U_l.
    const AffV ak = dotv(p, Uk), al = dotv(q, Ul);
    const AffVP X{(1 / ckl) * (Ul.y * ak - Uk.y * al), (1 / ckl) * (Uk.x * al - Ul.x * ak)};
    // Circle Gamma through a, b and the image t' of the apex: centre m + (cot/2) J(b - a).
    const Exact cot = (Uk.x * Ul.x + Uk.y * Ul.y) / ckl;
    const ExactPoint2 O((ea.x + eb.x) / 2 - cot / 2 * w.y, (ea.y + eb.y) / 2 + cot / 2 * w.x);
    const Exact R2 = (ea.x - O.x) * (ea.x - O.x) + (ea.y - O.y) * (ea.y - O.y);
    // Point of Gamma at oriented central angle 2*angle(U_k, W) from a (inscribed angles).
    auto on_gamma = [&](const ExactPoint2& W) {
      const Exact A = Uk.x * W.x + Uk.y * W.y, B = Uk.x * W.y - Uk.y * W.x;
      const Exact nn = A * A + B * B;
      const Exact cs = (A * A - B * B) / nn, sn = 2 * A * B / nn;
      const Exact rx = ea.x - O.x, ry = ea.y - O.y;
      return ExactPoint2(O.x + cs * rx - sn * ry, O.y + sn * rx + cs * ry);
    };
    const std::vector<AffV> range_fns = {lk, one - lk, ll, one - ll};
    auto in_ranges = [lk, ll](const QP& v) {
      for (const AffV& f : {lk, ll}) {
        const Q x = f.at(v);
        if (x.sign() < 0 || (Q(1) - x).sign() < 0) return false;
      }
      return true;
    };
    const Point2 td = todbl(t), ukd = todbl(Uk), uld = todbl(Ul);
    const double clkd = clk.get_d();
    auto frame = [this, td, ukd, uld, clkd](double th, Point2& pp, Point2& qq) {
      const Point2 v = dir(th);
      const double sv = (v.x * uld.y - v.y * uld.x) / clkd, spv = (v.x * ukd.y - v.y * ukd.x) / clkd;
      pp = {td.x + sv * ukd.x, td.y + sv * ukd.y};
      qq = {td.x + spv * uld.x, td.y + spv * uld.y};
    };

    // 2(b): third finger at vertex j.
    for (std::size_t j = 0; j < n; ++j) {
      if (poly.cone_sign[j] == 0) continue;
      ++stats.families_examined;
      const AffVP g = X - AffVP::constant(poly.V[j]);
      std::vector<AffV> fns = range_fns;
      const ExactPoint2& Np = poly.prev_normal(j);
      for (const AffV& f : {crossv(Np, g), crossv(g, poly.N[j]), crossv(Nl, g), crossv(g, Nk)})
        fns.push_back(f);
      const QP NkQ = rat(Nk.x, Nk.y), NlQ = rat(Nl.x, Nl.y);
      auto valid = [&](const QP& v) {
        if (!in_ranges(v)) return false;
        const QP gv = g.at(v);
        for (int sg : {1, -1}) {
          const QP gs = Q(sg) * gv;
          if (poly.cone_contains(j, gs) && positively_span(gs, NkQ, NlQ)) return true;
        }
        return false;
      };
      auto arcs = direction_domain(d2, fns, valid, opt.min_root_separation,
                                   "third_at_vertex, edges " + std::to_string(k) + "," +
                                       std::to_string(l) + ", vertex " + std::to_string(j));
      if (arcs.empty()) continue;
      EquilibriumCurve proto;
      proto.grasp = GraspType::third_at_vertex;
      proto.feature_a = Feature::edge(k);
      proto.feature_b = Feature::edge(l);
      proto.feature_c = Feature::vertex(j);
      const ExactPoint2 W(poly.V[j].x - t.x, poly.V[j].y - t.y);
      if (W.x == 0 && W.y == 0) {
        // The vertex is the apex itself: its image runs on Gamma.
        proto.type = CurveType::circular_arc;
        proto.circle = CircleSupport{O, R2};
      } else {
        proto.type = CurveType::limacon;
        proto.limacon = LimaconSupport{on_gamma(W), O, R2, W.x * W.x + W.y * W.y};
      }
      const Point2 wd = todbl(poly.V[j]);
      {
        const QP Vj = rat(poly.V[j].x, poly.V[j].y);
        proto.place_exact = [this, p, Vj](const QP& v) { return place_exact(v, Vj - p.at(v)); };
      }
      proto.evaluate = [this, frame, wd](double th) -> std::optional<GraspSample> {
        GraspSample gs;
        frame(th, gs.p, gs.q);
        gs.r = wd;
        gs.c = place(gs.p, gs.q, gs.r);
        return gs;
      };
      add_direction_curves(proto, arcs);
    }

    // 2(c): third finger on edge m; the normals of k, l, m must positively span the plane
    // (strictly: otherwise the grasp is a two-finger one or parallel, handled elsewhere).
    const QP NkQ = rat(Nk.x, Nk.y), NlQ = rat(Nl.x, Nl.y);
    for (std::size_t m = 0; m < n; ++m) {
      const ExactPoint2& Nm = poly.N[m];
      const QP NmQ = rat(Nm.x, Nm.y);
      if (cross(NlQ, NmQ).sign() == 0 || cross(NmQ, NkQ).sign() == 0) continue;
      if (!positively_span(NkQ, NlQ, NmQ)) continue;
      ++stats.families_examined;
      const Exact nm2 = Nm.x * Nm.x + Nm.y * Nm.y;
      const ExactPoint2& Vm = poly.V[m];
      const Exact h = ((t.x - Vm.x) * Nm.x + (t.y - Vm.y) * Nm.y);
      if (h == 0) {
        ++stats.isolated_point_families_skipped;  // the locus degenerates to one point
        continue;
      }
      // r = X - ((X - V_m).N_m / |N_m|^2) N_m
      const AffV proj = (1 / nm2) * dotv(X - AffVP::constant(Vm), Nm);
      const AffVP r = X - scale(proj, Nm);
      const ExactPoint2& Um = poly.U[m];
      const AffV lm = (1 / (Um.x * Um.x + Um.y * Um.y)) * dotv(r - AffVP::constant(Vm), Um);
      std::vector<AffV> fns = range_fns;
      fns.push_back(lm);
      fns.push_back(one - lm);
      auto valid = [&](const QP& v) {
        if (!in_ranges(v)) return false;
        const Q x = lm.at(v);
        return x.sign() >= 0 && (Q(1) - x).sign() >= 0;
      };
      auto arcs = direction_domain(d2, fns, valid, opt.min_root_separation,
                                   "three_edges " + std::to_string(k) + "," + std::to_string(l) +
                                       "," + std::to_string(m));
      if (arcs.empty()) continue;
      EquilibriumCurve proto;
      proto.type = CurveType::circular_arc;
      proto.grasp = GraspType::three_edges;
      proto.feature_a = Feature::edge(k);
      proto.feature_b = Feature::edge(l);
      proto.feature_c = Feature::edge(m);
      // Centre: O - e^{2 i gamma}(a - O), gamma = angle(U_k, N_m); radius = dist(t, line m).
      const ExactPoint2 G = on_gamma(Nm);
      proto.circle = CircleSupport{ExactPoint2(2 * O.x - G.x, 2 * O.y - G.y), h * h / nm2};
      proto.place_exact = [this, p, r](const QP& v) { return place_exact(v, r.at(v) - p.at(v)); };
      const Point2 vmd = todbl(Vm), nmd = todbl(Nm), ukd2 = ukd, uld2 = uld;
      proto.evaluate = [this, frame, vmd, nmd, ukd2, uld2](double th) -> std::optional<GraspSample> {
        GraspSample gs;
        frame(th, gs.p, gs.q);
        const double ak = gs.p.x * ukd2.x + gs.p.y * ukd2.y, al = gs.q.x * uld2.x + gs.q.y * uld2.y;
        const double det = ukd2.x * uld2.y - ukd2.y * uld2.x;
        const Point2 Xd{(uld2.y * ak - ukd2.y * al) / det, (ukd2.x * al - uld2.x * ak) / det};
        const double pr = ((Xd.x - vmd.x) * nmd.x + (Xd.y - vmd.y) * nmd.y) / (nmd.x * nmd.x + nmd.y * nmd.y);
        gs.r = {Xd.x - pr * nmd.x, Xd.y - pr * nmd.y};
        gs.c = place(gs.p, gs.q, gs.r);
        return gs;
      };
      add_direction_curves(proto, arcs);
    }
  }

  // Base edges parallel (or equal): q - p = v takes at most two values; the polygon slides
  // along the common direction. Third finger at a vertex (2(b)) or on a parallel edge (2(c)).
  void parallel_pair(std::size_t k, std::size_t l) {
    const std::size_t n = poly.n;
    const ExactPoint2 &Uk = poly.U[k], &Ul = poly.U[l], &Vk = poly.V[k], &Vl = poly.V[l];
    const Exact uk2 = Uk.x * Uk.x + Uk.y * Uk.y;
    const Exact rho = (Ul.x * Uk.x + Ul.y * Uk.y) / uk2;  // U_l = rho U_k
    const Exact h0 = (Vl.x - Vk.x) * Uk.y - (Vl.y - Vk.y) * Uk.x;
    const Exact beta = -h0 / uk2;
    const Exact A2 = d2 / uk2 - beta * beta;
    if (A2 < 0) return;
    std::vector<Q> alphas;
    if (A2 == 0) alphas.push_back(Q(0));
    else alphas = {Q::sqrt_of(A2), -Q::sqrt_of(A2)};
    const QP UkQ = rat(Uk.x, Uk.y), VkQ = rat(Vk.x, Vk.y), VlQ = rat(Vl.x, Vl.y);
    const QP JUk = perp(UkQ);
    const int sig_q = sgn(rho);
    for (const Q& alpha : alphas) {
      const QP v = alpha * UkQ + Q(beta) * JUk;
      // mu(lambda) = ((V_k + lambda U_k + v - V_l).U_l)/|U_l|^2 = mu0 + lambda / rho
      const Q mu0 = dot(VkQ + v - VlQ, rat(Ul.x, Ul.y)) * Q(1 / (rho * rho * uk2));
      const AffL mu{mu0, Q(1 / rho)};
      const Q tq_minus_tp = dot(v, UkQ);
      // 2(b): third finger at vertex j.
      for (std::size_t j = 0; j < n; ++j) {
        if (poly.cone_sign[j] == 0) continue;
        int sig[3] = {1, sig_q, 0};
        if (poly.cone_contains(j, poly.N[k])) sig[2] = 1;
        else if (poly.cone_contains(j, ExactPoint2(-poly.N[k].x, -poly.N[k].y))) sig[2] = -1;
        else continue;
        if (sig[0] == sig[1] && sig[1] == sig[2]) continue;
        ++stats.families_examined;
        const QP Vj = rat(poly.V[j].x, poly.V[j].y);
        const AffL tp = dotl(line_through(VkQ, UkQ), UkQ);
        const AffL tq = tp + AffL{tq_minus_tp, 0};
        const Q tr = dot(Vj, UkQ);
        std::vector<AffL> fns = {mu, AffL{Q(1), Q(0)} - mu, AffL{tr, 0} - tp, AffL{tr, 0} - tq};
        auto valid = [&](const Q& lam) {
          const Q m = mu.at(lam);
          if (m.sign() < 0 || (Q(1) - m).sign() < 0) return false;
          const Q tau[3] = {tp.at(lam), tq.at(lam), tr};
          return parallel_equilibrium(sig, tau);
        };
        auto pieces = slide_domain(Q(0), Q(1), fns, valid);
        if (pieces.empty()) continue;
        EquilibriumCurve proto;
        proto.type = CurveType::segment;
        proto.grasp = GraspType::third_at_vertex;
        proto.feature_a = Feature::edge(k);
        proto.feature_b = Feature::edge(l);
        proto.feature_c = Feature::vertex(j);
        const Point2 vkd = todbl(Vk), ukd = todbl(Uk), vd = v.to_double(), vjd = todbl(poly.V[j]);
        proto.evaluate = [this, vkd, ukd, vd, vjd](double lam) -> std::optional<GraspSample> {
          GraspSample gs;
          gs.p = {vkd.x + lam * ukd.x, vkd.y + lam * ukd.y};
          gs.q = {gs.p.x + vd.x, gs.p.y + vd.y};
          gs.r = vjd;
          gs.c = place(gs.p, gs.q, gs.r);
          return gs;
        };
        add_slide_curves(proto, pieces,
                         "position of base finger a along edge " + std::to_string(k) +
                             " (0 at its source vertex)",
                         [&](const Q& lam) { return place_exact(v, Vj - (VkQ + lam * UkQ)); });
      }
      // 2(c): third finger on an edge m parallel to both: the position of the third finger
      // relative to finger a along U_k, xi, parametrizes the curve.
      for (std::size_t m = 0; m < n; ++m) {
        const ExactPoint2& Um = poly.U[m];
        if (Um.x * Uk.y - Um.y * Uk.x != 0) continue;
        const Exact rho_m = (Um.x * Uk.x + Um.y * Uk.y) / uk2;
        int sig[3] = {1, sig_q, sgn(rho_m)};
        if (sig[0] == sig[1] && sig[1] == sig[2]) continue;
        ++stats.families_examined;
        // Feasible lambda of finger a: [0,1] intersected with mu(lambda) in [0,1].
        Q m0 = Q(rho) * (Q(0) - mu0), m1 = Q(rho) * (Q(1) - mu0);
        if (m1 < m0) std::swap(m0, m1);
        const Q Llo = std::max(Q(0), m0), Lhi = std::min(Q(1), m1);
        if (!(Llo < Lhi)) continue;
        const Q xlo = Q(std::min(Exact(0), rho_m)) - Lhi, xhi = Q(std::max(Exact(0), rho_m)) - Llo;
        const QP VmQ = rat(poly.V[m].x, poly.V[m].y);
        const Q base = dot(VmQ - VkQ, UkQ);
        const AffL tr{base, Q(uk2)};  // tau_r - tau_p as a function of xi
        std::vector<AffL> fns = {tr, tr - AffL{tq_minus_tp, 0}};
        auto valid = [&](const Q& xi) {
          const Q tau[3] = {Q(0), tq_minus_tp, tr.at(xi)};
          return parallel_equilibrium(sig, tau);
        };
        auto pieces = slide_domain(xlo, xhi, fns, valid);
        if (pieces.empty()) continue;
        EquilibriumCurve proto;
        proto.type = CurveType::segment;
        proto.grasp = GraspType::three_edges;
        proto.feature_a = Feature::edge(k);
        proto.feature_b = Feature::edge(l);
        proto.feature_c = Feature::edge(m);
        const Point2 vkd = todbl(Vk), ukd = todbl(Uk), vd = v.to_double(), vmd = todbl(poly.V[m]);
        const double llo = Llo.to_double(), lhi = Lhi.to_double(), rm = rho_m.get_d();
        proto.evaluate = [this, vkd, ukd, vd, vmd, llo, lhi, rm](double xi) -> std::optional<GraspSample> {
          // lambda with xi + lambda in rho_m [0, 1]
          double lo = std::max(llo, std::min(0.0, rm) - xi), hi = std::min(lhi, std::max(0.0, rm) - xi);
          const double lam = 0.5 * (lo + hi);
          GraspSample gs;
          gs.p = {vkd.x + lam * ukd.x, vkd.y + lam * ukd.y};
          gs.q = {gs.p.x + vd.x, gs.p.y + vd.y};
          gs.r = {gs.p.x + (vmd.x - vkd.x) + xi * ukd.x, gs.p.y + (vmd.y - vkd.y) + xi * ukd.y};
          gs.c = place(gs.p, gs.q, gs.r);
          return gs;
        };
        add_slide_curves(proto, pieces,
                         "offset of the third finger from base finger a along edge " +
                             std::to_string(k) + ", in units of its length",
                         [&](const Q& xi) { return place_exact(v, VmQ - VkQ + xi * UkQ); });
      }
    }
  }
};

}  // namespace

std::vector<EquilibriumCurve> equilibrium_curves(const Polygon& P, const Point2& a,
                                                 const Point2& b,
                                                 const EquilibriumCurveOptions& options,
                                                 EquilibriumCurveStats* stats) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    throw InputError(InputErrorCode::bad_finger, "base finger coordinates must be finite");
  if (a == b) throw InputError(InputErrorCode::bad_finger, "the base fingers coincide");
  if (P.locate(a) < 0) throw InputError(InputErrorCode::bad_finger, "base finger a is inside the polygon");
  if (P.locate(b) < 0) throw InputError(InputErrorCode::bad_finger, "base finger b is inside the polygon");
  // The closures of the curves refer to the scene; keep it alive with them.
  auto scene = std::make_shared<Scene>(P, a, b, options);
  scene->case_two_finger();
  scene->case_base_at_vertex();
  scene->case_base_on_edges();
  if (stats) *stats = scene->stats;
  std::vector<EquilibriumCurve> out = std::move(scene->curves);
  for (EquilibriumCurve& c : out) {
    auto f = std::move(c.evaluate);
    c.evaluate = [scene, f](double t) { return f(t); };
    if (c.place_exact) {
      auto g = std::move(c.place_exact);
      c.place_exact = [scene, g](const QPoint& v) { return g(v); };
    }
  }
  return out;
}

}  // namespace cagekit::three_finger
