// SPDX-License-Identifier: GPL-3.0-or-later
// Capture ranges of disk-finger immobilizing grasps (two_finger/disk_capture.hpp). Exact ray
// shooting of the pulled centres against P_r in CORE::Expr (sqrt of rationals; no CORE division
// by an expression: every divisor is a rational, applied as the exact product with its inverse,
// see disk_snap.cpp for why).
#include "cagekit/two_finger/disk_capture.hpp"

#include <CGAL/CORE_Expr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"

namespace cagekit::two_finger {
namespace {

using XT = CORE::Expr;

XT to_x(const Exact& q) { return XT(CORE::BigRat(q.get_mpq_t())); }
XT to_x(double d) { return to_x(Exact(d)); }

std::string rat_text(const Exact& q) {
  Exact c = q;
  c.canonicalize();
  return c.get_str();
}

// A value p + sign * q * sqrt(s) (p, q, s rational, q, s >= 0): the ends of the intervals of
// the ray parameter t. Kept as an expression (exact comparisons) and as text (reports).
struct Root {
  XT value;
  std::string text;
};

Root make_root(const Exact& p, int sign, const Exact& q, const Exact& s) {
  Root r;
  if (q == 0 || s == 0) {
    r.value = to_x(p);
    r.text = rat_text(p);
    return r;
  }
  r.value = to_x(p) + (sign < 0 ? -to_x(q) : to_x(q)) * CORE::sqrt(to_x(s));
  r.text = rat_text(p) + (sign < 0 ? " - " : " + ") + rat_text(q) + "*sqrt(" + rat_text(s) + ")";
  return r;
}
Root make_rational(const Exact& p) { return make_root(p, 1, Exact(0), Exact(0)); }

// Closed interval of t (an end may be missing: unbounded).
struct Interval {
  std::optional<Root> lo, hi;
};

// {t : |X + t D|^2 <= r^2}, D != 0: between the roots of |D|^2 t^2 + 2 X.D t + |X|^2 - r^2.
std::optional<Interval> disk_interval(const Exact& Xx, const Exact& Xy, const Exact& Dx, const Exact& Dy,
                                      const Exact& r2) {
  const Exact A = Dx * Dx + Dy * Dy;
  const Exact B = 2 * (Xx * Dx + Xy * Dy);
  const Exact C = Xx * Xx + Xy * Xy - r2;
  const Exact disc = B * B - 4 * A * C;
  if (disc < 0) return std::nullopt;
  const Exact inv = Exact(1) / (2 * A);
  const Exact p = -B * inv;
  return Interval{make_root(p, -1, inv, disc), make_root(p, 1, inv, disc)};
}

// {t : 0 <= X.g + t D.g <= |g|^2 and |cross(X, g) + t cross(D, g)| <= r |g|}: the part of the
// ray within r of the interior of the edge with vector g (X = A - p).
std::optional<Interval> edge_interval(const Exact& Xx, const Exact& Xy, const Exact& Dx, const Exact& Dy,
                                      const Exact& gx, const Exact& gy, const Exact& r2) {
  const Exact g2 = gx * gx + gy * gy;
  Interval out;
  // Projection parameter within [0, 1].
  const Exact xg = Xx * gx + Xy * gy, dg = Dx * gx + Dy * gy;
  if (dg == 0) {
    if (xg < 0 || xg > g2) return std::nullopt;
  } else {
    Exact t0 = -xg / dg, t1 = (g2 - xg) / dg;
    if (t0 > t1) std::swap(t0, t1);
    out.lo = make_rational(t0);
    out.hi = make_rational(t1);
  }
  // Distance to the supporting line.
  const Exact c0 = Xx * gy - Xy * gx, c1 = Dx * gy - Dy * gx;
  const Exact rho2 = r2 * g2;
  if (c1 == 0) {
    if (c0 * c0 > rho2) return std::nullopt;
    return out;
  }
  const Exact inv = Exact(1) / c1;
  const Exact p = -c0 * inv;
  const Exact q = inv < 0 ? Exact(-inv) : inv;
  Root k0 = make_root(p, -1, q, rho2), k1 = make_root(p, 1, q, rho2);
  if (!out.lo || k0.value > out.lo->value) out.lo = k0;
  if (!out.hi || k1.value < out.hi->value) out.hi = k1;
  if (out.lo->value > out.hi->value) return std::nullopt;
  return out;
}

// The first t > 0 at which A + t D comes within r of ∂P (exact), or nothing. An interval
// reaching t <= 0 from the right blocks at once (t = 0).
std::optional<Root> first_block(const Polygon& P, const Point2& A, const Exact& Dx, const Exact& Dy, double r) {
  const Exact r2 = to_exact(r) * to_exact(r);
  const Exact Ax(A.x), Ay(A.y);
  std::optional<Root> best;
  // Double filter: skip features clearly farther than r from the ray's supporting line, or
  // clearly behind its start. "Clearly": beyond 1e-7 of the scale plus r, far above the rounding
  // of the filter's products (relative 1e-15), so a skipped feature is one the exact test rejects.
  const double dx = Dx.get_d(), dy = Dy.get_d(), dn = std::hypot(dx, dy);
  const auto& bb = P.bbox();
  const double scale = std::max({std::fabs(bb.xmin), std::fabs(bb.xmax), std::fabs(bb.ymin), std::fabs(bb.ymax),
                                 std::fabs(A.x), std::fabs(A.y), bb.diagonal(), r});
  const double tol = r * (1 + 1e-7) + 1e-7 * scale;
  auto across = [&](const Point2& p) { return (dx * (p.y - A.y) - dy * (p.x - A.x)) / dn; };
  auto along = [&](const Point2& p) { return (dx * (p.x - A.x) + dy * (p.y - A.y)) / dn; };
  auto consider = [&](const std::optional<Interval>& iv) {
    if (!iv) return;
    const XT zero(0);
    if (iv->hi && iv->hi->value <= zero) return;
    Root cand = (!iv->lo || iv->lo->value <= zero) ? make_rational(Exact(0)) : *iv->lo;
    if (!best || cand.value < best->value) best = cand;
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2& p = P.vertex(i);
    const Point2& q = P.vertex(i + 1);
    const double sp = across(p), sq = across(q);
    const bool same_side_far = (sp > tol && sq > tol) || (sp < -tol && sq < -tol);
    const bool behind = along(p) < -tol && along(q) < -tol;
    if (same_side_far || behind) continue;
    const Exact Xx = Ax - Exact(p.x), Xy = Ay - Exact(p.y);
    consider(disk_interval(Xx, Xy, Dx, Dy, r2));  // vertex p (vertex q is the next edge's p)
    consider(edge_interval(Xx, Xy, Dx, Dy, Exact(q.x) - Exact(p.x), Exact(q.y) - Exact(p.y), r2));
  }
  return best;
}

std::pair<double, double> interval_of(const XT& x) { return CGAL::to_interval(x); }


// Does the finger centre moving straight from p to q keep distance >= r from P (exact; a double
// filter skips edges whose bounding boxes are clearly farther apart than r)?
bool segment_clear(const Polygon& P, const Point2& p, const Point2& q, double r, const Exact& r2) {
  const double xmin = std::min(p.x, q.x), xmax = std::max(p.x, q.x), ymin = std::min(p.y, q.y),
               ymax = std::max(p.y, q.y);
  const double tol = r * (1 + 1e-7) + 1e-7 * (std::fabs(xmin) + std::fabs(xmax) + std::fabs(ymin) + std::fabs(ymax) + r);
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2& a = P.vertex(i);
    const Point2& b = P.vertex(i + 1);
    if (std::min(a.x, b.x) > xmax + tol || std::max(a.x, b.x) < xmin - tol || std::min(a.y, b.y) > ymax + tol ||
        std::max(a.y, b.y) < ymin - tol)
      continue;
    if (squared_distance_segment_segment(p, q, a, b) < r2) return false;
  }
  return true;
}

// What the decider says about the critical distance of g0's component, from placements g' moved
// straight from g0 = (a0, b0) (both fingers on straight segments, checked exactly to keep their
// disks off P). Along such a path the finger distance is a convex function of the parameter,
// so for squeezing (|g'| >= |g0|) it never exceeds |g'|: g0 and g' lie in one component of
// F_{<=|g'|}. For stretching the minimum is |g'| when checked exactly ((f - e).f <= 0). Hence:
// g' not caging => crit(g0) <= |g'| (squeezing; >= for stretching); g' caging of the same kind
// with |g'| strictly inside its enclosure => the same critical distance (thesis section 3.2.1,
// the bottleneck definition of the critical distances).
struct CriticalEnclosure {
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  std::string exact;
  int samples = 0;
  bool certified = false;  // some sample was caging of the grasp's kind
};

void refine_by_samples(const Polygon& P, double r, const Exact& r2, const DiskFingerDecider& decider,
                       const DiskQueryOptions& qo, bool squeezing, const Point2& a0, const Point2& b0,
                       const std::optional<XT>& t_block, CriticalEnclosure& enc) {
  const int sigma = squeezing ? 1 : -1;
  const double ex = a0.x - b0.x, ey = a0.y - b0.y, e = std::hypot(ex, ey);
  if (!(e > 0)) return;
  const Exact Ex = Exact(a0.x) - Exact(b0.x), Ey = Exact(a0.y) - Exact(b0.y);
  for (double rel : {3e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 2.0, 8.0}) {
    const double t = rel * r / e;
    if (!squeezing && t >= 0.5) break;
    if (t_block && to_x(t) >= *t_block) break;
    const Point2 a{a0.x + sigma * t * ex, a0.y + sigma * t * ey};
    const Point2 b{b0.x - sigma * t * ex, b0.y - sigma * t * ey};
    if (a == b || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) break;
    if (!segment_clear(P, a0, a, r, r2) || !segment_clear(P, b0, b, r, r2)) break;
    const Exact Fx = Exact(a.x) - Exact(b.x), Fy = Exact(a.y) - Exact(b.y);
    const Exact F2 = Fx * Fx + Fy * Fy, E2 = Ex * Ex + Ey * Ey;
    if (squeezing ? F2 < E2 : (Fx - Ex) * Fx + (Fy - Ey) * Fy > 0) break;  // not monotone: stop
    const auto w = interval_of(CORE::sqrt(to_x(F2)));
    if (squeezing ? w.first >= enc.hi : w.second <= enc.lo) break;  // beyond the known end
    DiskQueryOptions q = qo;
    q.bounds = true;
    const DiskDecision d = decider.decide({a, b}, q);
    ++enc.samples;
    if (d.verdict == DiskVerdict::not_caging) {
      if (squeezing)
        enc.hi = std::min(enc.hi, w.second);
      else
        enc.lo = std::max(enc.lo, w.first);
      break;
    }
    if (d.verdict != DiskVerdict::caging) continue;
    const DistanceBounds& cb = squeezing ? d.critical_max : d.critical_min;
    const std::string& cx = squeezing ? d.critical_max_exact : d.critical_min_exact;
    const bool same_kind = squeezing ? cb.lo > w.second : (std::isfinite(cb.hi) && cb.hi < w.first);
    if (!same_kind) continue;
    enc.certified = true;
    // crit > |g'| >= w.first (squeezing); crit < |g'| <= w.second (stretching).
    if (squeezing) enc.lo = std::max(enc.lo, w.first);
    else enc.hi = std::min(enc.hi, w.second);
    enc.lo = std::max(enc.lo, cb.lo);
    enc.hi = std::min(enc.hi, cb.hi);
    if (!cx.empty()) enc.exact = cx;
    if (!enc.exact.empty()) break;
    if (squeezing ? std::isfinite(enc.hi) : enc.lo > 0) break;
  }
}

struct Start {
  Point2 a, b;
  bool ok = false;
};

// The grasp's centres (rounded) pulled back by `pull`·|g|: apart for squeezing, together for
// stretching; the first pull at which both are exactly admissible.
Start pulled_start(const Polygon& P, const Exact& r2, const grasps::TwoFingerGrasp& g, double pull) {
  const Point2 c0 = g.finger[0].centre, c1 = g.finger[1].centre;
  const double sgn = g.kind == grasps::GraspKind::squeezing ? 1.0 : -1.0;
  const double dx = c0.x - c1.x, dy = c0.y - c1.y;
  for (double f : {pull, pull * 100, pull * 1e4}) {
    Start s;
    s.a = {c0.x + sgn * f * dx, c0.y + sgn * f * dy};
    s.b = {c1.x - sgn * f * dx, c1.y - sgn * f * dy};
    if (!(std::isfinite(s.a.x) && std::isfinite(s.a.y) && std::isfinite(s.b.x) && std::isfinite(s.b.y))) continue;
    if (s.a == s.b) continue;
    if (P.admits_disk(s.a, r2) && P.admits_disk(s.b, r2)) {
      s.ok = true;
      return s;
    }
  }
  return {};
}

}  // namespace

const char* to_string(RangeEnd e) {
  switch (e) {
    case RangeEnd::exact: return "exact";
    case RangeEnd::bounds: return "bounds";
    case RangeEnd::unknown: return "unknown";
  }
  return "unknown";
}

const char* to_string(Cageability c) {
  switch (c) {
    case Cageability::yes: return "yes";
    case Cageability::no: return "no";
    case Cageability::unknown: return "unknown";
  }
  return "unknown";
}

std::vector<DiskCaptureRange> disk_capture_ranges(const Polygon& polygon, double r,
                                                  const DiskFingerDecider& decider,
                                                  const grasps::GraspSet& immobilizing,
                                                  const DiskCaptureOptions& options) {
  if (!(std::isfinite(r) && r > 0))
    throw InputError(InputErrorCode::bad_parameter, "disk capture ranges need a radius r > 0");
  const Exact r2 = to_exact(r) * to_exact(r);
  std::vector<DiskCaptureRange> out;
  for (const auto& g : immobilizing.grasps) {
    if (!g.immobilizing || g.family) continue;
    DiskCaptureRange c;
    c.grasp = g;
    c.squeezing = g.kind == grasps::GraspKind::squeezing;
    c.grasp_distance = g.distance.value;
    c.grasp_distance_exact = g.distance.exact_text;
    const Start s = pulled_start(polygon, r2, g, options.pull);
    if (!s.ok) {
      c.status = "the pulled-back start placement is not admissible (a finger disk would overlap P)";
      out.push_back(std::move(c));
      continue;
    }
    c.start_a = s.a;
    c.start_b = s.b;
    const Exact ex = Exact(s.a.x) - Exact(s.b.x), ey = Exact(s.a.y) - Exact(s.b.y);
    const Exact E2 = ex * ex + ey * ey;
    const XT E = CORE::sqrt(to_x(E2));
    c.start_width = std::sqrt(E2.get_d());
    DiskQueryOptions qo = options.query;
    qo.bounds = true;
    const DiskDecision d = decider.decide({s.a, s.b}, qo);
    c.start_verdict = d.verdict;
    c.decider_method = d.method;
    const bool pocket = d.verdict == DiskVerdict::caging && d.method.find("bounded pocket") != std::string::npos;
    c.critical_infinite = pocket;
    c.critical = c.squeezing ? d.critical_max : d.critical_min;
    c.critical_exact = c.squeezing ? d.critical_max_exact : d.critical_min_exact;

    // Collision: finger a moves along sigma*e, finger b along -sigma*e (sigma = +1 squeezing).
    const int sigma = c.squeezing ? 1 : -1;
    const Exact Dx = sigma * ex, Dy = sigma * ey;
    std::optional<Root> ta = first_block(polygon, s.a, Dx, Dy, r);
    std::optional<Root> tb = first_block(polygon, s.b, -Dx, -Dy, r);
    std::optional<Root> t = ta;
    if (tb && (!t || tb->value < t->value)) t = tb;
    bool meet = false;
    if (!c.squeezing) {
      // The centres meet at t = 1/2 (width 0): the end of any stretching range.
      const Root half = make_rational(Exact(1, 2));
      if (!t || half.value < t->value) {
        t = half;
        meet = true;
      }
    }
    std::optional<XT> W;
    if (t) {
      W = (XT(1) + XT(2 * sigma) * t->value) * E;
      c.collision = true;
      c.collision_exact = meet ? std::string("0")
                               : std::string("(1 ") + (c.squeezing ? "+" : "-") + " 2t)*sqrt(" + rat_text(E2) +
                                     "), t = " + t->text;
      const auto iv = interval_of(*W);
      c.collision_lo = iv.first;
      c.collision_hi = iv.second;
    }

    bool sample_certified = false;
    if (!pocket) {
      // The start's fingers touch P_r within rounding, so they lie inside the outer bounds of the
      // sandwich and its upper (squeezing) / lower (stretching) end is unknown there: ask the
      // decider at placements farther along the pull (same component, see refine_by_samples).
      CriticalEnclosure enc;
      enc.lo = c.critical.lo;
      enc.hi = c.critical.hi;
      enc.exact = c.critical_exact;
      std::optional<XT> t_lim;
      if (t) t_lim = t->value;
      if (enc.exact.empty()) refine_by_samples(polygon, r, r2, decider, qo, c.squeezing, s.a, s.b, t_lim, enc);
      c.critical.lo = enc.lo;
      c.critical.hi = enc.hi;
      c.critical_exact = enc.exact;
      c.samples = enc.samples;
      sample_certified = enc.certified;
    }
    // Is the start certified caging of the grasp's kind?
    bool certified = false;
    if (pocket) {
      certified = true;
    } else if (d.verdict == DiskVerdict::caging) {
      if (c.squeezing)
        certified = to_x(c.critical.lo) > E;  // crit_max >= lo > |e|: squeezing caging
      else
        certified = std::isfinite(c.critical.hi) && to_x(c.critical.hi) < E;  // crit_min <= hi < |e|
    }
    // A sample farther along the pull certified caging of the same kind: it lies in the start's
    // component with the same critical distance, beyond which the start lies (refine_by_samples).
    if (sample_certified) certified = true;
    if (!certified) {
      c.end = RangeEnd::unknown;
      c.status = d.verdict == DiskVerdict::not_caging
                     ? "the decider finds the pulled-back start NOT caging (" + d.method + ")"
                     : d.verdict == DiskVerdict::undecided
                           ? "the decider left the pulled-back start undecided (" + d.method + ")"
                           : "the start cages but its " + std::string(c.squeezing ? "squeezing" : "stretching") +
                                 " critical distance is not certified beyond the start (" + d.method + ")";
      out.push_back(std::move(c));
      continue;
    }
    const double inf = std::numeric_limits<double>::infinity();
    auto set_exact_collision = [&] {
      c.end = RangeEnd::exact;
      c.far_exact = c.collision_exact;
      c.far_lo = c.collision_lo;
      c.far_hi = c.collision_hi;
      c.limited_by = meet ? "centres meeting (width 0)" : "collision";
    };
    auto set_critical = [&] {
      c.limited_by = "critical distance";
      c.far_lo = c.critical.lo;
      c.far_hi = c.critical.hi;
      if (!c.critical_exact.empty()) {
        c.end = RangeEnd::exact;
        c.far_exact = c.critical_exact;
      } else {
        c.end = RangeEnd::bounds;
      }
    };
    if (pocket) {
      // Every admissible placement with a finger in the bounded pocket cages (the pulled finger
      // stays in its component of F_r while admissible).
      if (W) {
        set_exact_collision();
      } else {
        c.end = RangeEnd::exact;
        c.far_exact = "inf";
        c.far_lo = c.far_hi = inf;
        c.limited_by = "none (a finger in a bounded pocket of F_r; no collision)";
      }
    } else if (c.squeezing) {
      // far = min(crit_max, W), crit_max in [lo, hi].
      if (!W) {
        set_critical();
      } else if (*W <= to_x(c.critical.lo)) {
        set_exact_collision();
      } else if (std::isfinite(c.critical.hi) && *W >= to_x(c.critical.hi)) {
        set_critical();
      } else {
        c.end = RangeEnd::bounds;
        c.far_lo = c.critical.lo;
        c.far_hi = std::min(c.collision_hi, c.critical.hi);
        c.limited_by = "critical distance or collision";
      }
    } else {
      // far = max(crit_min, W), crit_min in [lo, hi]; W always exists (the centres meet).
      if (*W >= to_x(c.critical.hi)) {
        set_exact_collision();
      } else if (*W <= to_x(c.critical.lo)) {
        set_critical();
      } else {
        c.end = RangeEnd::bounds;
        c.far_lo = std::max(c.collision_lo, c.critical.lo);
        c.far_hi = c.critical.hi;
        c.limited_by = "critical distance or collision";
      }
    }
    // Display placement at the far end (inside the closure of the range).
    const double far = c.squeezing ? c.far_lo : c.far_hi;
    if (std::isfinite(far) && c.start_width > 0) {
      const double tt = sigma * (far / c.start_width - 1) / 2;
      const double ux = ex.get_d(), uy = ey.get_d();
      c.far_a = {s.a.x + sigma * tt * ux, s.a.y + sigma * tt * uy};
      c.far_b = {s.b.x - sigma * tt * ux, s.b.y - sigma * tt * uy};
    } else {
      c.far_a = c.start_a;
      c.far_b = c.start_b;
    }
    out.push_back(std::move(c));
  }
  return out;
}

bool has_parallel_edges(const Polygon& P) {
  // Antiparallel edges (opposite directions on parallel lines) are what Lemma 3.2.6 excludes:
  // equally directed parallel sides never form an equilibrium grasp (their outward normals
  // agree; docs/grasps.md), and collinear consecutive edges are one side.
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = P.vertex(i), b = P.vertex(i + 1);
    const double ux = b.x - a.x, uy = b.y - a.y;
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2 c = P.vertex(j), d = P.vertex(j + 1);
      const double vx = d.x - c.x, vy = d.y - c.y;
      const double cr = ux * vy - uy * vx;
      const double mag = (std::fabs(ux) + std::fabs(uy)) * (std::fabs(vx) + std::fabs(vy));
      if (std::fabs(cr) > 1e-9 * mag) continue;  // clearly not parallel (filter far above rounding)
      const Exact eux = Exact(b.x) - Exact(a.x), euy = Exact(b.y) - Exact(a.y);
      const Exact evx = Exact(d.x) - Exact(c.x), evy = Exact(d.y) - Exact(c.y);
      if (eux * evy - euy * evx == 0 && eux * evx + euy * evy < 0) return true;
    }
  }
  return false;
}

CageabilityReport disk_cageability(const Polygon& polygon, double r, const DiskFingerDecider& decider,
                                   const grasps::GraspSet& equilibrium,
                                   const std::vector<DiskCaptureRange>& ranges) {
  CageabilityReport rep;
  for (const auto& g : equilibrium.grasps) {
    if (g.immobilizing && !g.family) ++rep.immobilizing;
    if (g.family) ++rep.families;
  }
  rep.parallel_edges = has_parallel_edges(polygon);
  if (rep.immobilizing > 0) {
    std::size_t confirmed = 0;
    for (const auto& c : ranges)
      if (c.end != RangeEnd::unknown) ++confirmed;
    rep.answer = Cageability::yes;
    rep.reason = "P_r has " + std::to_string(rep.immobilizing) +
                 " immobilizing grasp(s); an immobilizing grasp pulled back by a tiny clearance cages (thesis "
                 "section 3.2.2, Rimon-Blake 1996); the decider confirms caging at " +
                 std::to_string(confirmed) + " pulled-back start placement(s)";
    return rep;
  }
  if (polygon.is_convex()) {
    rep.answer = Cageability::no;
    rep.reason = "P is convex, so P_r is convex, and two fingers never cage a convex set";
    return rep;
  }
  if (!equilibrium.skipped.empty()) {
    rep.answer = Cageability::unknown;
    rep.reason = "no immobilizing grasp found, but the grasp enumeration skipped " +
                 std::to_string(equilibrium.skipped.size()) + " degenerate configuration(s)";
    return rep;
  }
  // Families: a certified cage at a pulled-back middle member answers yes.
  const Exact r2 = to_exact(r) * to_exact(r);
  for (const auto& g : equilibrium.grasps) {
    if (!g.family) continue;
    const Start s = pulled_start(polygon, r2, g, 1e-6);
    if (!s.ok) continue;
    const DiskDecision d = decider.decide({s.a, s.b});
    if (d.verdict == DiskVerdict::caging) ++rep.family_cages;
  }
  if (rep.family_cages > 0) {
    rep.answer = Cageability::yes;
    rep.reason = "no immobilizing grasp, but " + std::to_string(rep.family_cages) +
                 " equilibrium family(ies) on parallel sides, pulled back, are certified caging by the decider";
    return rep;
  }
  if (!rep.parallel_edges) {
    rep.answer = Cageability::no;
    rep.reason =
        "no immobilizing grasp of P_r and P has no parallel edges: not cageable (thesis Lemma 3.2.6, cageable iff "
        "immobilizable, with disk fingers as points against P_r)";
    return rep;
  }
  rep.answer = Cageability::unknown;
  rep.reason =
      "no immobilizing grasp, but P has antiparallel edges: Lemma 3.2.6 needs a polygon without parallel edges (a "
      "minimal grasp may be a sliding family member, which is not immobilizing), and no family member was "
      "certified caging";
  return rep;
}

}  // namespace cagekit::two_finger
