// SPDX-License-Identifier: GPL-3.0-or-later
// The quiet-segment shortcut of the interval θ-walk (src/convex/fixed_distance_walk.cpp,
// WalkCtx::quiet; docs/convex.md, "Fixed base distance (chapter 8)", "Quiet segments"): on
// random convex polygons n = 3..64 (seed logged, CAGEKIT_SEED) and random canonical placements
// (c just above P[θ], anywhere above it, and next to the caging curve K found by exact bisection
// of decide_canonical along a column), the walk with the shortcut and the plain walk never
// disagree, the shortcut decides whatever the plain walk decides, and every decided answer
// equals CagingSolver::decide_canonical.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "../../src/convex/fixed_distance_walk.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "convex/fixed_distance_support.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;
using namespace cagekit::fixed_test;

namespace {
double polygon_size(const Polygon& P) {
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : P.vertices())
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  return std::max(xmax - xmin, ymax - ymin);
}
}  // namespace

TEST(FixedDistanceQuiet, ShortcutWalkEqualsPlainWalkAndExact) {
  const std::uint64_t seed = test::test_seed(20261215);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::size_t polygons = 0, placements = 0, decided_q = 0, decided_p = 0, exact_compared = 0, near = 0, caging = 0;
  std::size_t seg_walked_q = 0, seg_skipped_q = 0, seg_walked_p = 0;
  for (std::size_t n : {3, 4, 5, 6, 8, 12, 16, 24, 32, 48, 64}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.55 + 0.25 * U(rng));
    SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) + " d " + std::to_string(d));
    std::optional<CagingSolver> solver;
    try {
      solver.emplace(P, d);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
      continue;
    }
    if (!solver->skipped().empty()) continue;
    const auto curves = two_finger_equilibrium_curves(solver->space(), EquilibriumOptions{true});
    const detail::FloatWalker Wq(solver->space(), curves);
    detail::FloatWalker Wp(solver->space(), curves);
    Wp.set_quiet_skip(false);
    ASSERT_TRUE(Wq.quiet_skip());
    ++polygons;
    const double size = polygon_size(P);
    const int want = n <= 16 ? 60 : 30;
    int got = 0, columns_near = 0;
    for (int attempt = 0; attempt < 4000 && got < want; ++attempt) {
      const double t = std::tan((U(rng) - 0.5) * 3.14159265358979);
      const auto k = Wq.locate({t, t});
      if (!k || !Wq.interval_defined(*k)) continue;
      double lo = 1e300, hi = -1e300;
      for (std::size_t v = 0; v < Wq.vertex_count(); ++v) {
        double x, y;
        Wq.vertex_at(*k, v, t, x, y);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      const double x = lo + (hi - lo) * U(rng);
      std::size_t j;
      if (!Wq.chain_edge_at(*k, t, x, j)) continue;
      double xr, yr, xl, yl;
      Wq.vertex_at(*k, j, t, xr, yr);
      Wq.vertex_at(*k, (j + 1) % Wq.vertex_count(), t, xl, yl);
      const double chain = yl + (x - xl) * (yr - yl) / (xr - xl);
      const Orientation o = Orientation::from_t(Exact(t));
      auto exact_at = [&](double y) { return solver->decide_canonical(o, ExactPoint2{Exact(x), Exact(y)}); };
      std::vector<double> ys;
      const int kind = got % 3;
      if (kind == 0) ys.push_back(chain + size * (1e-4 + 0.05 * U(rng) * U(rng)));  // just above P[θ]
      if (kind == 1) ys.push_back(chain + size * 0.6 * U(rng));                      // anywhere above
      if (kind == 2 && n <= 32 && columns_near < 4) {
        // next to K: exact bisection of the caging interval's top along the column (Lemma 6.2.10:
        // a caging column is an interval above P[θ]); c stepped to K ± 1e-9 and ± 1e-7 of size
        double a = chain + size * 1e-6, b = chain + size * 0.6;
        if (exact_at(a).verdict == CageVerdict::caging && exact_at(b).verdict == CageVerdict::non_caging) {
          for (int it = 0; it < 34; ++it) {
            const double m = 0.5 * (a + b);
            (exact_at(m).verdict == CageVerdict::caging ? a : b) = m;
          }
          for (double off : {-1e-7, -1e-9, 1e-9, 1e-7}) ys.push_back(0.5 * (a + b) + off * size);
          ++columns_near;
          near += 4;
        }
      }
      if (ys.empty()) ys.push_back(chain + size * 0.01 * U(rng));
      ++got;
      for (double y : ys) {
        ++placements;
        detail::WalkDetail dq, dp;
        const int aq = Wq.decide({t, t}, {x, x}, {y, y}, nullptr, false, 0, &dq);
        const int ap = Wp.decide({t, t}, {x, x}, {y, y}, nullptr, false, 0, &dp);
        seg_walked_q += dq.walked, seg_skipped_q += dq.skipped, seg_walked_p += dp.walked;
        EXPECT_EQ(dp.skipped, 0u);
        decided_q += aq != 0, decided_p += ap != 0;
        // the shortcut only replaces segments the plain walk crosses without a certain event
        if (ap != 0) EXPECT_EQ(aq, ap) << "t " << t << " c (" << x << ", " << y << ")";
        if (aq == 0) continue;
        const CanonicalDecision r = exact_at(y);
        if (r.verdict == CageVerdict::boundary) {
          ADD_FAILURE() << "a certified walk answer at a boundary: t " << t << " c (" << x << ", " << y << ")";
          continue;
        }
        ++exact_compared;
        caging += aq > 0;
        EXPECT_EQ(aq > 0 ? CageVerdict::caging : CageVerdict::non_caging, r.verdict)
            << "quiet walk vs decide_canonical at t = " << t << ", c = (" << x << ", " << y << "): " << r.reason;
      }
    }
  }
  std::cout << "[fixed distance quiet] seed " << seed << ": " << polygons << " polygons, " << placements
            << " placements (" << near << " next to K), decided with shortcut " << decided_q << ", plain "
            << decided_p << "; " << exact_compared << " compared with decide_canonical (" << caging
            << " caging); segments walked/skipped with shortcut " << seg_walked_q << "/" << seg_skipped_q
            << ", plain walked " << seg_walked_p << "\n";
  EXPECT_GT(polygons, 8u);
  EXPECT_GT(seg_skipped_q, 0u);
  EXPECT_GE(decided_q, decided_p);
}
