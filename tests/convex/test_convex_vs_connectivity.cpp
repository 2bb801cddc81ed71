// SPDX-License-Identifier: GPL-3.0-or-later
// Two independent EXACT three-finger algorithms must agree on convex polygons:
//  - convex::CagingSolver (thesis chapters 6-7: canonical placement, vertical enclosure,
//    visibility of non-caging walls along the θ-line, Lemma 7.4.2 / Theorem 6.3.4), and
//  - three_finger::ConnectivityGraph (thesis section 5.2.2, Lemma 5.2.4: the connectivity graph
//    G_δ of the rigid hand, for any simple polygon).
// Scenes: random convex polygons, base fingers on a horizontal chord near the bottom (slightly
// outside the polygon, so the thesis frame is a pure translation), the third finger on a grid
// above the base line. Coordinates are dyadic (multiples of 2^-20), so every map between the two
// frames is exact in double. `boundary` verdicts of the solver (exact ties) are skipped; any other
// difference is a bug in one of them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/connectivity_graph.hpp"
#include "support/test_support.hpp"

namespace cagekit {
namespace {

double dyadic(double x) { return std::ldexp(std::floor(std::ldexp(x, 20)), -20); }

// The chord of convex P at height y (double; only used to place fingers, admissibility is
// checked exactly afterwards).
bool chord(const Polygon& p, double y, double& xl, double& xr) {
  xl = 1e300, xr = -1e300;
  const auto& v = p.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2 s = v[i], t = v[(i + 1) % v.size()];
    if ((s.y - y) * (t.y - y) > 0 || s.y == t.y) continue;
    const double x = s.x + (y - s.y) / (t.y - s.y) * (t.x - s.x);
    xl = std::min(xl, x), xr = std::max(xr, x);
  }
  return xl < xr;
}

TEST(ConvexVsConnectivityGraph, ExactVerdictsAgree) {
  std::mt19937_64 rng(test::test_seed(61));
  std::size_t compared = 0, caging = 0, skipped = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::size_t n = 5 + trial % 6;
    const Polygon poly = test::random_convex_polygon(rng, n);
    double ymin = 1e300, ymax = -1e300, xmin = 1e300, xmax = -1e300;
    for (const auto& q : poly.vertices())
      ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y), xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
    const double h = ymax - ymin, w = xmax - xmin;
    std::uniform_real_distribution<double> frac(0.03, 0.35), gap(0.0, 0.04);
    const double y0 = dyadic(ymin + frac(rng) * h);
    double xl, xr;
    if (!chord(poly, y0, xl, xr)) continue;
    const Point2 a{dyadic(xl - gap(rng) * w) - std::ldexp(1.0, -20), y0};
    const Point2 b{dyadic(xr + gap(rng) * w) + std::ldexp(1.0, -20), y0};
    if (poly.locate(a) < 0 || poly.locate(b) < 0) continue;  // inside P: not a scene
    const double d = b.x - a.x;                               // exact (dyadic)
    std::optional<convex::CagingSolver> solver;
    try {
      solver.emplace(poly, d);
    } catch (const InputError& e) {
      ++skipped;  // degenerate families the solver does not model (it says so)
      continue;
    }
    convex::ExactPlacement q;  // thesis frame: a -> (0, 0), b -> (d, 0), P translated by -a
    q.translation = ExactPoint2{Exact(-a.x), Exact(-a.y)};
    three_finger::ConnectivityGraph graph(poly);
    // A grid above the base line, then points just above the top of P (where C lies: Lemma 6.2.9).
    std::vector<Point2> thirds;
    const int grid = 14;
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < grid; ++j)
        thirds.push_back({dyadic(xmin - 0.1 * w + (1.2 * w) * (i + 0.5) / grid),
                          dyadic(y0 + std::ldexp(1.0, -19) + (ymax - y0 + 0.6 * h) * (j + 0.5) / grid)});
    std::uniform_real_distribution<double> ux(0.0, 1.0);
    for (int k = 0; k < 80; ++k) {
      const double x = xmin + w * ux(rng);
      double top = -1e300;
      const auto& v = poly.vertices();
      for (std::size_t e = 0; e < v.size(); ++e) {
        const Point2 s0 = v[e], t0 = v[(e + 1) % v.size()];
        if ((s0.x - x) * (t0.x - x) > 0 || s0.x == t0.x) continue;
        top = std::max(top, s0.y + (x - s0.x) / (t0.x - s0.x) * (t0.y - s0.y));
      }
      if (top < -1e299) continue;
      thirds.push_back({dyadic(x), dyadic(top + h * std::pow(10.0, -3.0 + 2.5 * ux(rng)))});
    }
    for (const Point2& c : thirds) {
        if (poly.locate(c) < 0) continue;
        convex::CanonicalDecision s;
        try {
          s = solver->decide(q, ExactPoint2{Exact(c.x - a.x), Exact(c.y - a.y)});
        } catch (const InputError&) {
          ++skipped;
          continue;
        }
        if (s.verdict == convex::CageVerdict::boundary) {
          ++skipped;
          continue;
        }
        const auto g = graph.decide(a, b, c);
        ++compared;
        caging += g.caging;
        EXPECT_EQ(g.caging, s.verdict == convex::CageVerdict::caging)
            << "trial " << trial << " n=" << n << " a=(" << a.x << "," << a.y << ") b=(" << b.x << ","
            << b.y << ") c=(" << c.x << "," << c.y << ") solver: " << s.reason << " | G_δ: " << g.reason;
      }
  }
  std::cout << "[convex vs G_δ] compared " << compared << " (caging " << caging << "), skipped " << skipped
            << "\n";
  EXPECT_GT(compared, 300u);
  EXPECT_GT(caging, 5u);
}

}  // namespace
}  // namespace cagekit
