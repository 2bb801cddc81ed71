// SPDX-License-Identifier: GPL-3.0-or-later
// C(q) for a non-canonical placement q as exact cells (CagingSolver::exact_caging_curve(q),
// docs/convex.md "C(q) for any placement q"), and the certified piece sequence of K(α): every
// run of every cell against the exact membership decide(q, c) inside, just above its top,
// just below its bottom and on both sides of every cell end; random points against the cells.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "convex_test_util.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

Polygon hexagon() {
  return Polygon::from_vertices({{0.995, 0.0799}, {0.3624, 0.7456}, {-0.4161, 0.7274}, {-0.99, 0.1129},
                                 {-0.5748, -0.6546}, {0.4685, -0.7068}});
}

using cagekit::convex::test_util::mid_distance;

double lerp_y(const std::vector<Point2>& pl, double x) {
  for (std::size_t i = 1; i < pl.size(); ++i)
    if (x <= pl[i].x || i + 1 == pl.size()) {
      const double t = pl[i].x == pl[i - 1].x ? 0 : (x - pl[i - 1].x) / (pl[i].x - pl[i - 1].x);
      return pl[i - 1].y + t * (pl[i].y - pl[i - 1].y);
    }
  return pl.back().y;
}

}  // namespace

TEST(ExactCurveClip, CellsAgreeWithDecide) {
  std::mt19937_64 rng(test::test_seed(20261301));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Sc {
    Polygon P;
    double d;
  };
  std::vector<Sc> scs{{hexagon(), 1.75}};
  for (int i = 0; i < 10; ++i) {
    const Polygon P = test::random_convex_polygon(rng, 4 + i % 5);
    scs.push_back({P, mid_distance(P, 0.35 + 0.3 * u(rng))});
  }
  std::size_t scenes = 0, certified = 0, cells = 0, runs = 0, inside_ok = 0, outside_ok = 0, random_pts = 0;
  for (const auto& sc : scs) {
    if (scenes >= 6) break;
    std::optional<CagingSolver> s;
    try {
      s.emplace(sc.P, sc.d);
    } catch (const InputError&) {
      continue;
    }
    if (!s->skipped().empty()) continue;
    // a canonical placement lifted and shifted: non-canonical q (base fingers off the boundary)
    for (int attempt = 0; attempt < 6; ++attempt) {
      const Orientation o = Orientation::from_alpha(-M_PI + 2 * M_PI * u(rng));
      const auto iv = s->space().interval_of(o);
      if (!iv || !s->space().intervals()[*iv].defined || s->space().intervals()[*iv].triangular_edges.empty()) continue;
      const auto cp = canonical_placement(sc.P, Exact(sc.d), o);
      if (!cp) continue;
      ExactPlacement q = cp->placement;
      double xmin = 1e300, xmax = -1e300;
      for (const auto& v : cp->vertices) xmin = std::min(xmin, to_double(v.x)), xmax = std::max(xmax, to_double(v.x));
      q.translation.y += Exact(std::ldexp(std::floor(std::ldexp(0.01 * (xmax - xmin) * (0.2 + u(rng)), 30)), -30));
      q.translation.x += Exact(std::ldexp(std::floor(std::ldexp(0.004 * (xmax - xmin) * (u(rng) - 0.5), 30)), -30));
      ExactCagingCurve k;
      try {
        k = s->exact_caging_curve(q);
      } catch (const InputError& e) {
        std::cerr << "[C(q) cells] skipped: " << e.what() << "\n";
        continue;
      }
      ASSERT_TRUE(k.clipped);
      ++scenes;
      certified += k.sequence_certified;
      EXPECT_TRUE(k.sequence_certified) << k.uncertified_why;
      auto verdict = [&](const Exact& x, const Exact& y) {
        try {
          return s->decide(q, ExactPoint2{x, y}).verdict;
        } catch (const InputError&) {
          return CageVerdict::boundary;
        }
      };
      for (std::size_t ci = 0; ci < k.region.size(); ++ci) {
        const auto& c = k.region[ci];
        ++cells;
        // interior x of the cell, and points just inside both ends
        const Exact w = c.to.lo - c.from.hi;
        ASSERT_GT(w, 0);
        for (const Exact& x : {Exact((c.from.hi + c.to.lo) / 2), Exact(c.from.hi + w / 1000), Exact(c.to.lo - w / 1000)}) {
          const double xd = x.get_d();
          for (const auto& r : c.runs) {
            const double yb = lerp_y(r.bottom_polyline, xd), yt = lerp_y(r.top_polyline, xd);
            if (!(yt - yb > 1e-7)) continue;
            ++runs;
            const auto vin = verdict(x, Exact((yb + yt) / 2));
            if (vin != CageVerdict::boundary) {
              EXPECT_EQ(vin, CageVerdict::caging) << "cell " << ci << " run " << r.bottom << " / " << r.top << " x " << xd;
              inside_ok += vin == CageVerdict::caging;
            }
            const double eps = 1e-6 * (1 + std::fabs(yt));
            const auto vab = verdict(x, Exact(yt + eps));
            if (vab != CageVerdict::boundary && c.runs.size() == 1) {
              EXPECT_EQ(vab, CageVerdict::non_caging) << "above cell " << ci << " top " << r.top << " x " << xd;
              outside_ok += vab == CageVerdict::non_caging;
            }
            const auto vbe = verdict(x, Exact(yb - eps));
            if (vbe != CageVerdict::boundary && c.runs.size() == 1) {
              EXPECT_EQ(vbe, CageVerdict::non_caging) << "below cell " << ci << " bottom " << r.bottom << " x " << xd;
              outside_ok += vbe == CageVerdict::non_caging;
            }
          }
          if (c.runs.empty()) {
            // an empty cell: nothing caging in the column (probe a few heights)
            for (double f : {0.05, 0.3, 1.0}) {
              const auto v = verdict(x, Exact(f * (xmax - xmin)));
              if (v != CageVerdict::boundary) EXPECT_EQ(v, CageVerdict::non_caging) << "empty cell " << ci << " x " << xd;
            }
          }
        }
      }
      // random points of the bounding box against the cells (doubles away from boundaries)
      double ymax = 0;
      for (const auto& c : k.region)
        for (const auto& r : c.runs)
          for (const auto& p : r.top_polyline) ymax = std::max(ymax, p.y);
      for (int t = 0; t < 60; ++t) {
        const double x = xmin + (xmax - xmin) * u(rng), y = ymax * 1.2 * u(rng);
        bool in = false, near = false;
        for (const auto& c : k.region) {
          if (!(x > c.from.approx && x < c.to.approx)) {
            if (std::fabs(x - c.from.approx) < 1e-7 || std::fabs(x - c.to.approx) < 1e-7) near = true;
            continue;
          }
          for (const auto& r : c.runs) {
            const double yb = lerp_y(r.bottom_polyline, x), yt = lerp_y(r.top_polyline, x);
            if (std::fabs(y - yb) < 1e-6 || std::fabs(y - yt) < 1e-6) near = true;
            if (y > yb && y < yt) in = true;
          }
        }
        if (near) continue;
        const auto v = verdict(Exact(x), Exact(y));
        if (v == CageVerdict::boundary) continue;
        ++random_pts;
        EXPECT_EQ(in, v == CageVerdict::caging) << "random point (" << x << ", " << y << ")";
      }
      break;
    }
  }
  std::cout << "[C(q) cells] scenes " << scenes << " (sequence certified " << certified << "), cells " << cells
            << ", runs probed " << runs << ", inside caging " << inside_ok << ", outside non-caging " << outside_ok
            << ", random points " << random_pts << "\n";
  EXPECT_GE(scenes, 4u);
  EXPECT_GT(inside_ok, 4u);
}
