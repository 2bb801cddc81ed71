// SPDX-License-Identifier: GPL-3.0-or-later
// Disk fingers touching ∂P_r (a finger at distance exactly r from P) lie inside every outer
// bound P ⊕ Q_out, so the sandwich decides "not caging" for them only through a rigid
// translation of the hand out of the outer bound along a free path (disk_fingers.cpp,
// lift_off). These lines are checked against the certifying search: 0 disagreements where it
// decides, and the translation must actually be used.
#include <gtest/gtest.h>

#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// A point at distance exactly r outside an axis-parallel edge (r dyadic: the sum is exact),
// or nothing when that point is not admissible (another feature closer than r).
std::optional<Point2> touching_point(const Polygon& P, std::size_t e, double t, double r, const Exact& r2) {
  const Point2 a = P.edge_source(e), b = P.edge_target(e);
  if (a.x != b.x && a.y != b.y) return std::nullopt;
  // Counterclockwise polygon: the outward normal of edge (dx, dy) is (dy, -dx).
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double nx = dy > 0 ? 1 : dy < 0 ? -1 : 0, ny = dx > 0 ? -1 : dx < 0 ? 1 : 0;
  const double px = a.x + std::round(t * dx * 8) / 8, py = a.y + std::round(t * dy * 8) / 8;
  const Point2 q{px + nx * r, py + ny * r};
  if (!P.admits_disk(q, r2)) return std::nullopt;
  return q;
}

}  // namespace

TEST(DiskLiftOff, TouchingLinesAgreeWithTheCertifier) {
  std::mt19937_64 rng(test::test_seed(5150));
  const std::vector<Polygon> polys = {
      poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}}),  // H
      poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}}),                                     // cup
      poly({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}),                                                       // L
  };
  const double r = 0.125;
  const Exact r2 = Exact(r) * Exact(r);
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  std::size_t compared = 0, decided_by_search = 0, lifted = 0, caging = 0;
  for (const Polygon& P : polys) {
    const two_finger::DiskFingerDecider dec(P, r);
    std::uniform_real_distribution<double> ux(P.bbox().xmin - 2, P.bbox().xmax + 2), uy(P.bbox().ymin - 2, P.bbox().ymax + 2);
    std::uniform_real_distribution<double> ut(0.05, 0.95);
    for (int k = 0; k < 24; ++k) {
      const auto a = touching_point(P, rng() % P.size(), ut(rng), r, r2);
      if (!a) continue;
      Point2 b{ux(rng), uy(rng)};
      if (!P.admits_disk(b, r2)) continue;
      const auto d = dec.decide({*a, b});
      if (d.verdict == two_finger::DiskVerdict::undecided) continue;
      ++compared;
      caging += d.verdict == two_finger::DiskVerdict::caging;
      if (d.method.find("translated") != std::string::npos) ++lifted;
      const auto s = certify::certify_cage(P, {*a, b}, r, so);
      if (s.verdict == certify::CageVerdict::unknown) continue;
      ++decided_by_search;
      EXPECT_EQ(d.verdict == two_finger::DiskVerdict::caging, s.verdict == certify::CageVerdict::caging)
          << "a=(" << a->x << ", " << a->y << ") b=(" << b.x << ", " << b.y << ") sandwich: " << d.method
          << " search: " << s.reason;
    }
  }
  std::printf("touching lines: %zu decided by the sandwich (%zu caging, %zu by a translation), %zu also by the search\n",
              compared, caging, lifted, decided_by_search);
  EXPECT_GE(compared, 20u);
  EXPECT_GE(lifted, 10u);  // without the translation every non-caging touching line is undecided
}
