// SPDX-License-Identifier: GPL-3.0-or-later
// Verdict equality of the fast query path of FixedDistanceStructure (the certified "c not
// vertically above P[alpha]" status of the interval walk, the short exact stage at an exact event
// orientation, the branch-free outward rounding of the walk's Horner loops; docs/convex.md,
// "Fixed base distance (chapter 8)", "Fast queries") against CagingSolver::decide, the direct
// exact decision, on more than 20 000 queries over random convex polygons n = 3..64 (seed
// logged, CAGEKIT_SEED): random placements (c just above P or anywhere in a box around it),
// placements next to the caging curve K (c at K ± 1e-9 of P's size, K found by exact bisection of
// decide along a column) and placements whose base direction is an axis (orientations where
// edge-vertical events of axis-parallel edges sit exactly). Every placement is asked with its
// base pair in both orders, (a, b, c) and (b, a, c), each compared with decide in that order.
// Zero disagreements: caging / not caging equal, and not_applicable exactly where decide says
// boundary or refuses (InputError unsupported).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/fixed_distance.hpp"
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

struct Tally {
  std::size_t queries = 0, caging = 0, not_applicable = 0, near = 0, disagreements = 0;
  std::size_t sideways = 0, at_event = 0;  // answered by the two new certified stages
};

// One query in one base order: the structure's verdict equals CagingSolver::decide's.
void compare(const FixedDistanceStructure& S, const CagingSolver& solver, const Exact& d, const Point2& a,
             const Point2& b, const Point2& c, Tally& t, const char* what) {
  const FixedDistanceAnswer ans = S.query(a, b, c);
  std::optional<CageVerdict> direct;
  try {
    direct = direct_decide(solver, a, b, c, d);
  } catch (const InputError& e) {
    ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
  }
  ++t.queries;
  const bool direct_na = !direct || *direct == CageVerdict::boundary;
  const bool ok = ans.verdict == FixedDistanceVerdict::not_applicable
                      ? direct_na
                      : !direct_na && (ans.verdict == FixedDistanceVerdict::caging) == (*direct == CageVerdict::caging);
  if (!ok) ++t.disagreements;
  EXPECT_TRUE(ok) << what << ": structure " << to_string(ans.verdict) << " (" << ans.method << ") vs decide "
                  << (direct ? static_cast<int>(*direct) : -1) << "; a = (" << a.x << ", " << a.y << "), b = (" << b.x
                  << ", " << b.y << "), c = (" << c.x << ", " << c.y << ")";
  t.caging += ans.verdict == FixedDistanceVerdict::caging;
  t.sideways += !ans.exact && ans.reason.rfind("c not vertically above P[alpha]", 0) == 0;
  t.at_event += ans.exact && ans.method.find("event orientation") != std::string::npos;
  t.not_applicable += ans.verdict == FixedDistanceVerdict::not_applicable;
}

void both_orders(const Polygon& P, const FixedDistanceStructure& S, const CagingSolver& solver, const Exact& d,
                 const Point2& a, const Point2& b, const Point2& c, Tally& t, const char* what) {
  if (P.locate(a) < 0 || P.locate(b) < 0 || P.locate(c) < 0) return;
  compare(S, solver, d, a, b, c, t, what);
  compare(S, solver, d, b, a, c, t, what);
}

}  // namespace

TEST(FixedDistanceFast, TwentyThousandQueriesEqualDecide) {
  const std::uint64_t seed = test::test_seed(20261216);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Tally t;
  std::size_t polygons = 0;
  FixedDistanceStats stages;
  // more placements where decide is cheap (small n); every n of 3..64 in the list is covered
  const std::vector<std::pair<std::size_t, int>> plan = {{3, 1400}, {4, 1400}, {5, 1200}, {6, 1200}, {7, 1000},
                                                         {8, 1000}, {10, 900},  {12, 800},  {16, 700}, {20, 500},
                                                         {24, 450}, {32, 400},  {48, 300},  {64, 300}};
  for (const auto& [n, want] : plan) {
    int got = 0, near_columns = 0;
    for (int poly = 0; poly < 4 && got < want; ++poly) {
      const Polygon P = test::random_convex_polygon(rng, n);
      const double d = pick_distance(P, 0.5 + 0.3 * U(rng));
      SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) + " d " + std::to_string(d));
      std::optional<FixedDistanceStructure> S;
      std::optional<CagingSolver> solver;
      try {
        S.emplace(P, d);
        solver.emplace(P, d);
      } catch (const InputError& e) {
        ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
        continue;  // general-position violation: documented refusal
      }
      if (!solver->skipped().empty()) continue;
      ++polygons;
      const Exact de(d);
      const double size = polygon_size(P);
      double xmin = 1e300, ymin = 1e300;
      for (const auto& v : P.vertices()) xmin = std::min(xmin, v.x), ymin = std::min(ymin, v.y);
      for (int attempt = 0; attempt < 20 * want && got < want; ++attempt) {
        const auto B = random_base(P, d, rng);
        if (!B) continue;
        // random: just above P (where the cages are), anywhere in a box 1.6x P's size
        for (int j = 0; j < 4 && got < want; ++j) {
          std::optional<Point2> c;
          if (j < 2) c = third_above(P, *B, 0.05 + 0.9 * U(rng), size * 0.05 * U(rng) * U(rng));
          else c = Point2{xmin - 0.3 * size + 1.6 * size * U(rng), ymin - 0.3 * size + 1.6 * size * U(rng)};
          if (!c) continue;
          both_orders(P, *S, *solver, de, B->a, B->b, *c, t, "random");
          ++got;
        }
        // next to K: a few columns per n (each costs about 40 exact decisions)
        if (near_columns < (n <= 16 ? 6 : 3) && attempt % 5 == 0) {
          const double frac = 0.2 + 0.6 * U(rng);
          const auto hb = boundary_heights(P, *solver, *B, frac, de, 1e-10 * size);
          if (hb) {
            ++near_columns;
            for (double off : {-1e-9, 1e-9}) {
              const auto c = third_above(P, *B, frac, 0.5 * (hb->first + hb->second) + off * size);
              if (!c) continue;
              both_orders(P, *S, *solver, de, B->a, B->b, *c, t, "near K");
              t.near += 2;
            }
          }
        }
      }
      const auto& k = S->stats();
      stages.queries += k.queries, stages.filtered += k.filtered, stages.walked += k.walked;
      stages.exact += k.exact, stages.exact_event += k.exact_event;
    }
  }
  // The polygon of the benchmark's n = 64 scene (bench_fixed_distance.cpp, seed 8100 + 64): it
  // has an edge perpendicular to one of the base directions, so some placements sit exactly at
  // an edge-vertical event (the short exact stage must answer them as decide does).
  {
    std::mt19937_64 brng(8100 + 64);
    const Polygon P = test::random_convex_polygon(brng, 64);
    const double d = pick_distance(P, 0.65);
    std::optional<FixedDistanceStructure> S;
    std::optional<CagingSolver> solver;
    try {
      S.emplace(P, d);
      solver.emplace(P, d);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
    }
    if (S && solver->skipped().empty()) {
      const Exact de(d);
      const double size = polygon_size(P);
      int got = 0;
      for (int attempt = 0; attempt < 2000 && got < 300; ++attempt) {
        const auto B = random_base(P, d, rng);
        if (!B) continue;
        const auto c = third_above(P, *B, 0.05 + 0.9 * U(rng), size * 0.05 * U(rng));
        if (!c) continue;
        both_orders(P, *S, *solver, de, B->a, B->b, *c, t, "benchmark polygon n = 64");
        ++got;
      }
      const auto& k = S->stats();
      stages.queries += k.queries, stages.filtered += k.filtered, stages.walked += k.walked;
      stages.exact += k.exact, stages.exact_event += k.exact_event;
    }
  }
  std::cout << "[fixed-distance fast] seed " << seed << ": " << polygons << " polygons, " << t.queries
            << " queries (" << t.near << " next to K), caging " << t.caging << ", not applicable "
            << t.not_applicable << "; stages: filter " << stages.filtered << ", interval walk " << stages.walked
            << ", exact " << stages.exact << " (short exact stage " << stages.exact_event << "); disagreements "
            << t.disagreements << "; new stages: sideways status " << t.sideways << ", at an event " << t.at_event << "\n";
  EXPECT_GE(t.queries, 20000u);
  EXPECT_GT(t.near, 100u);
  EXPECT_GT(t.caging, 200u);
  EXPECT_EQ(t.disagreements, 0u);
}
