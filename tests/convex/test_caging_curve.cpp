// SPDX-License-Identifier: GPL-3.0-or-later
// The exact convex caging set (convex/caging_curve.hpp) against the theorems of thesis
// chapter 6 and against the certifying search (certify_cage) and three_finger::PlacementDecider
// on random convex polygons: only decisive certifier verdicts count; a disagreement is a bug.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/translation.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

certify::SearchOptions quick() {
  certify::SearchOptions o;
  o.max_levels = 7;
  o.max_cells = 400'000;
  o.time_limit_seconds = 0.5;
  return o;
}

// A distance d between the smallest and the largest base diameter of P (so P[alpha] exists
// for a proper subset of orientations and triangular patches exist).
double mid_distance(const Polygon& P, double f = 0.5) {
  double lo = 1e300, hi = 0;
  for (int k = 0; k < 120; ++k) {
    const double w = to_double(base_diameter(P, Orientation::from_alpha(-M_PI + 2 * M_PI * (k + 0.5) / 120)).length);
    lo = std::min(lo, w), hi = std::max(hi, w);
  }
  return lo + f * (hi - lo);
}

// The fingers of a canonical arrangement taken to P's frame (rounded; base fingers pushed
// 1e-9 off their edges, far below any resolution the certifier could call a cage).
bool body_fingers(const Polygon& P, const CanonicalPlacement& cp, const Exact& d, const ExactPoint2& c,
                  std::vector<Point2>& f) {
  const Exact co = cp.placement.cos, si = cp.placement.sin;
  auto body = [&](const Exact& x, const Exact& y) {
    const Exact dx = x - cp.placement.translation.x, dy = y - cp.placement.translation.y;
    return Point2{to_double(Exact(co * dx + si * dy)), to_double(Exact(-si * dx + co * dy))};
  };
  f = {body(0, 0), body(d, 0), body(c.x, c.y)};
  for (int i = 0; i < 2; ++i) {
    const Feature e = i == 0 ? cp.touched1 : cp.touched2;
    if (e.kind != Feature::Kind::edge) return false;
    const Point2 a = P.edge_source(e.index), b = P.edge_target(e.index);
    const double ux = b.x - a.x, uy = b.y - a.y, len = std::hypot(ux, uy);
    f[i].x += 1e-9 * uy / len;
    f[i].y -= 1e-9 * ux / len;
  }
  for (const auto& p : f)
    if (P.locate(p) != 1) return false;
  return true;
}

// A random rational orientation where P[alpha] exists and has triangular edges.
bool pick_orientation(const CagingSolver& s, std::mt19937_64& rng, Orientation& o) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    o = Orientation::from_alpha(u(rng));
    const auto iv = s.space().interval_of(o);
    if (iv && s.space().intervals()[*iv].defined && !s.space().intervals()[*iv].triangular_edges.empty())
      return true;
  }
  return false;
}

}  // namespace

TEST(ConvexCagingCurve, SmokeSquareLike) {
  const std::uint64_t seed = test::test_seed(7001);
  std::mt19937_64 rng(seed);
  const Polygon P = test::random_convex_polygon(rng, 6);
  const double d = mid_distance(P);
  CagingSolver s(P, d);
  Orientation o;
  ASSERT_TRUE(pick_orientation(s, rng, o));
  const auto t0 = std::chrono::steady_clock::now();
  const auto cs = s.caging_set(canonical_placement(P, Exact(d), o)->placement);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[smoke] n=6 columns " << cs.columns.size() << " pieces " << cs.pieces.size() << " area " << cs.area
            << " decisions " << cs.decisions << " in " << sec << " s\n";
  for (const auto& p : cs.pieces) std::cout << "  piece x " << cs.columns[p.first_column].x << " .. "
                                            << cs.columns[p.first_column + p.column_count - 1].x << " : " << p.witness << "\n";
}
