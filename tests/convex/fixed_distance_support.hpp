// SPDX-License-Identifier: GPL-3.0-or-later
// Placement generators for the fixed-distance structure (tests/convex/test_fixed_distance.cpp
// and bench/bench_fixed_distance.cpp): base fingers in P's own frame at distance exactly d in
// axis and 3-4-5 directions (doubles chosen so that b = a + d u is exact), third fingers above
// P, and placements next to the caging curve found by exact bisection (CagingSolver::decide).
// Doubles are used only to GENERATE placements; every verdict is exact.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::fixed_test {

// 8 directions u = (p, q) / 5 (axis-parallel and 3-4-5): with d = 5 j / 16, d * p / 5 is exact
// in doubles, so b = a + d u is exact for a on a coarse dyadic grid.
struct Dir {
  int p, q;
};
inline const std::vector<Dir>& int_directions() {
  static const std::vector<Dir> u{{5, 0}, {0, 5}, {-5, 0}, {0, -5}, {3, 4}, {4, -3}, {-3, -4}, {-4, 3}};
  return u;
}
inline const std::vector<Point2>& directions() {
  static const std::vector<Point2> u = [] {
    std::vector<Point2> v;
    for (const auto& d : int_directions()) v.push_back({d.p / 5.0, d.q / 5.0});
    return v;
  }();
  return u;
}
// b = a + d (p, q) / 5, computed so that it is exact when d = 5 j / 16 and a is on the grid.
inline Point2 offset(const Point2& a, double d, std::size_t dir) {
  const Dir& u = int_directions()[dir];
  return {a.x + d * u.p / 5, a.y + d * u.q / 5};
}

inline double extent(const Polygon& P, const Point2& u) {
  double lo = 1e300, hi = -1e300;
  for (const auto& v : P.vertices()) lo = std::min(lo, v.x * u.x + v.y * u.y), hi = std::max(hi, v.x * u.x + v.y * u.y);
  return hi - lo;
}

// d = 5 j / 16 with d about `frac` of P's smallest extent over the 8 directions.
inline double pick_distance(const Polygon& P, double frac) {
  double m = 1e300;
  for (const auto& u : directions()) m = std::min(m, extent(P, u));
  const double j = std::max(1.0, std::floor(frac * m * 16 / 5));
  return 5 * j / 16;
}

// Chord of P on the line {p : p . n = s} (n the left normal of u): [lo, hi] in the u coordinate.
inline bool chord(const Polygon& P, const Point2& u, double s, double& lo, double& hi) {
  const Point2 n{-u.y, u.x};
  lo = 1e300, hi = -1e300;
  const auto& v = P.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2 a = v[i], b = v[(i + 1) % v.size()];
    const double sa = a.x * n.x + a.y * n.y - s, sb = b.x * n.x + b.y * n.y - s;
    if ((sa < 0) == (sb < 0) && sa != 0) continue;
    if (sa == sb) continue;
    const double t = sa / (sa - sb);
    const double px = a.x + t * (b.x - a.x), py = a.y + t * (b.y - a.y);
    const double w = px * u.x + py * u.y;
    lo = std::min(lo, w), hi = std::max(hi, w);
  }
  return lo < hi;
}

inline double grid(double v) { return std::round(v * 1048576.0) / 1048576.0; }

struct Base {
  Point2 a, b;
  Point2 u, up;  // base direction and the side of P where it widens past d (the "vertical")
  double s = 0;  // offset of the base line
};

// A base pair (a, b) in P's frame, |ab| = d exactly, outside P, whose segment crosses P, on a
// chord shorter than d with a chord longer than d on the `up` side.
// The base line's offset is drawn in [near0, near0 + span] of the way from P's end towards the
// widest chord (closer to it: more caging placements).
inline std::optional<Base> random_base(const Polygon& P, double d, std::mt19937_64& rng, double near0 = 0.1,
                                       double span = 0.8) {
  std::uniform_real_distribution<double> U(0, 1);
  const auto& dirs = directions();
  for (int tries = 0; tries < 50; ++tries) {
    const std::size_t di = rng() % dirs.size();
    const Point2 u = dirs[di];
    const Point2 n{-u.y, u.x};
    double smin = 1e300, smax = -1e300;
    for (const auto& v : P.vertices()) smin = std::min(smin, v.x * n.x + v.y * n.y), smax = std::max(smax, v.x * n.x + v.y * n.y);
    // the widest chord's offset
    double best = -1, sbest = 0;
    for (int k = 1; k < 64; ++k) {
      const double s = smin + (smax - smin) * k / 64.0;
      double lo, hi;
      if (chord(P, u, s, lo, hi) && hi - lo > best) best = hi - lo, sbest = s;
    }
    if (best <= d * 1.02) continue;
    const bool widen_up = U(rng) < 0.5;
    const double s_end = widen_up ? smin : smax;
    const double s = s_end + (sbest - s_end) * (near0 + span * U(rng));
    double lo, hi;
    if (!chord(P, u, s, lo, hi) || hi - lo >= d * 0.98) continue;
    const double slack = d - (hi - lo);
    const double start = lo - slack * (0.05 + 0.9 * U(rng));
    Point2 a{grid(start * u.x + s * n.x), grid(start * u.y + s * n.y)};
    Point2 b = offset(a, d, di);
    if (P.locate(a) != 1 || P.locate(b) != 1) continue;
    Base out;
    out.a = a, out.b = b, out.u = u, out.s = s;
    out.up = widen_up ? n : Point2{-n.x, -n.y};
    return out;
  }
  return std::nullopt;
}

// The boundary point of P on the ray from p in direction w (largest t with p + t w in P), or
// nullopt if the line misses P.
inline std::optional<double> far_boundary(const Polygon& P, const Point2& p, const Point2& w) {
  double tlo = -1e300, thi = 1e300;
  const auto& v = P.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2 a = v[i], b = v[(i + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double f0 = ex * (p.y - a.y) - ey * (p.x - a.x), f1 = ex * w.y - ey * w.x;  // f0 + t f1 >= 0
    if (f1 == 0) {
      if (f0 < 0) return std::nullopt;
      continue;
    }
    const double r = -f0 / f1;
    if (f1 > 0) tlo = std::max(tlo, r);
    else thi = std::min(thi, r);
  }
  if (!(tlo < thi)) return std::nullopt;
  return thi;
}

// A third finger above P (on the `up` side) at a fraction of the base's column range, at
// height h over ∂P.
inline std::optional<Point2> third_above(const Polygon& P, const Base& B, double frac, double h) {
  double lo, hi;
  if (!chord(P, B.u, B.s, lo, hi)) return std::nullopt;
  // column between the base fingers' projections
  const double wa = B.a.x * B.u.x + B.a.y * B.u.y;
  const double d = (B.b.x - B.a.x) * B.u.x + (B.b.y - B.a.y) * B.u.y;
  const double w = wa + d * frac;
  const Point2 n{-B.u.y, B.u.x};
  const Point2 p{w * B.u.x + B.s * n.x, w * B.u.y + B.s * n.y};
  const auto t = far_boundary(P, p, B.up);
  if (!t) return std::nullopt;
  return Point2{p.x + (*t + h) * B.up.x, p.y + (*t + h) * B.up.y};
}

// The exact decision of CagingSolver::decide for fingers in P's frame (the thesis frame by the
// rational rotation (b - a) / d). Independent of FixedDistanceStructure's own mapping.
inline convex::CageVerdict direct_decide(const convex::CagingSolver& s, const Point2& a, const Point2& b, const Point2& c,
                                 const Exact& d) {
  const Exact cph = (Exact(b.x) - Exact(a.x)) / d, sph = (Exact(b.y) - Exact(a.y)) / d;
  convex::ExactPlacement q;
  q.cos = cph;
  q.sin = -sph;
  // thesis(p) = R(-phi) (p - a): translation = R(-phi)(-a)
  q.translation = {Exact(-(cph * Exact(a.x) + sph * Exact(a.y))), Exact(sph * Exact(a.x) - cph * Exact(a.y))};
  const Exact dx = Exact(c.x) - Exact(a.x), dy = Exact(c.y) - Exact(a.y);
  return s.decide(q, {Exact(cph * dx + sph * dy), Exact(-sph * dx + cph * dy)}).verdict;
}

// Bisection of the exact decision along the `up` ray of a column: returns the heights
// (h_in, h_out) with caging at h_in and not caging at h_out, |h_out - h_in| < tol, or nullopt
// when the column has no caging point at the sampled heights.
inline std::optional<std::pair<double, double>> boundary_heights(const Polygon& P, const convex::CagingSolver& s,
                                                                 const Base& B, double frac, const Exact& d,
                                                                 double tol) {
  auto verdict = [&](double h) -> std::optional<convex::CageVerdict> {
    const auto c = third_above(P, B, frac, h);
    if (!c || P.locate(*c) < 0) return std::nullopt;
    try {
      return direct_decide(s, B.a, B.b, *c, d);
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
  double hin = -1;
  for (double h : {1e-6, 1e-3, 0.01, 0.03, 0.1}) {
    const auto v = verdict(h);
    if (v && *v == convex::CageVerdict::caging) {
      hin = h;
      break;
    }
  }
  if (hin < 0) return std::nullopt;
  double hout = hin * 2 + 0.05;
  for (int k = 0; k < 12; ++k) {
    const auto v = verdict(hout);
    if (v && *v == convex::CageVerdict::non_caging) break;
    hout *= 2;
    if (k == 11) return std::nullopt;
  }
  while (hout - hin > tol) {
    const double m = 0.5 * (hin + hout);
    const auto v = verdict(m);
    if (!v || *v == convex::CageVerdict::boundary) return std::nullopt;
    if (*v == convex::CageVerdict::caging) hin = m;
    else hout = m;
  }
  return std::make_pair(hin, hout);
}

}  // namespace cagekit::fixed_test
