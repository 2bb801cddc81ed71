// SPDX-License-Identifier: GPL-3.0-or-later
// Inserting only the valid pieces of circles and limaçons (CagingSetOptions::curve_pieces,
// docs/three-finger.md, "Faces and labels", step 2) against the whole-curve arrangement (the
// earlier method): the piece arrangement is coarser (its edges are parts of the old ones), so
// every old face lies in one new face, and by Theorem 5.2.1 both must give the same caging
// set: the same caging area, and at every old face's exact interior point the new face there
// has the old face's label.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "caging_set_test_util.hpp"
#include "support/test_support.hpp"

namespace cagekit::three_finger {
namespace {

struct Case {
  const char* name;
  Polygon P;
  Point2 a, b;
};

using test_util::star;


void compare(const Case& c) {
  SCOPED_TRACE(c.name);
  PlacementDecider decider(c.P);  // G_δ: exact, never undecided
  const PlacementOracle oracle = [&](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
  CagingSetOptions pieces, whole;
  whole.curve_pieces = false;
  // Pieces against whole curves, both unclipped (clipping is compared in test_caging_set_clip).
  pieces.clip_pieces = whole.clip_pieces = false;
  const CagingSet A = caging_set(c.P, c.a, c.b, oracle, pieces);
  const CagingSet B = caging_set(c.P, c.a, c.b, oracle, whole);
  EXPECT_EQ(B.counts.supports_in_pieces, 0u);
  EXPECT_GT(A.counts.supports_in_pieces, 0u);
  EXPECT_LE(A.counts.faces, B.counts.faces);
  EXPECT_EQ(A.counts.undecided_faces, 0u);
  EXPECT_EQ(B.counts.undecided_faces, 0u);
  EXPECT_EQ(A.base_pair_cages, B.base_pair_cages);
  // Areas come from polylines of different subdivisions of the same boundary: equal up to the
  // polylines' chordal error.
  EXPECT_NEAR(A.caging_area, B.caging_area, 1e-6 * std::max(1.0, B.caging_area))
      << "faces " << A.counts.faces << " vs " << B.counts.faces;
  // The new face at every old interior point (the bounded face of least outline area whose
  // outer outline contains it: faces in holes have smaller outlines than the faces around them).
  const double diag = c.P.bbox().diagonal();
  const auto [checked, skipped] = test_util::expect_same_labels(B, A, 1e-6 * diag);
  EXPECT_GT(checked, 10 * skipped) << "too many points too near a polyline to locate";
  std::printf("[pieces] %s: faces %zu -> %zu, caging faces %zu -> %zu, caging area %.12g / %.12g, "
              "%zu old points checked, %zu skipped\n",
              c.name, B.counts.faces, A.counts.faces, B.counts.caging_faces, A.counts.caging_faces,
              B.caging_area, A.caging_area, checked, skipped);
}

TEST(CagingSetPieces, SameCagingSetRightTriangle) {
  compare({"right triangle", Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}), {2, -0.05}, {-0.05, 1.5}});
}

TEST(CagingSetPieces, SameCagingSetDownwardTriangle) {
  compare({"downward triangle", Polygon::from_vertices({{0, 0}, {2, -3}, {4, 0}}), {0.97, -1.52},
           {3.03, -1.52}});
}

TEST(CagingSetPieces, SameCagingSetStar6) {
  compare({"star n=6", Polygon::from_vertices(star(6, 10, 6)), {-3, -10.5}, {3, -10.5}});
}

TEST(CagingSetPieces, SameCagingSetGlyphHUpperNotch) {
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u0048_H_n12.json");
  compare({"glyph H, base in the upper notch", P, {-5, 20}, {5, 20}});
}

TEST(CagingSetPieces, SameCagingSetRandomConvex) {
  const std::uint64_t seed = test::test_seed(4242);
  std::mt19937_64 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  {
    const Polygon P = test::random_convex_polygon(rng, 5);
    // Base fingers just outside two edges' midpoints (caging sets are often non-empty there).
    auto out = [&](std::size_t e) {
      const Point2 s = P.vertex(e), t = P.vertex(e + 1);
      const double dx = t.x - s.x, dy = t.y - s.y, l = std::hypot(dx, dy);
      return Point2{(s.x + t.x) / 2 + 0.02 * dy / l, (s.y + t.y) / 2 - 0.02 * dx / l};
    };
    compare({"random convex 5", P, out(0), out(2)});
  }
}

// The exact end points c(lo), c(hi) of every direction curve against the double evaluation.
TEST(CagingSetPieces, ExactEndPointsMatchEvaluation) {
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u0048_H_n12.json");
  const auto curves = equilibrium_curves(P, {-45, -5}, {-45, 10});
  std::size_t n = 0;
  for (const EquilibriumCurve& c : curves) {
    if (c.parameter.kind != ParameterKind::direction || c.parameter.full_circle) continue;
    ASSERT_TRUE(c.place_exact);
    for (bool hi : {false, true}) {
      const auto e = c.end_point(hi);
      ASSERT_TRUE(e.has_value());
      const Point2 x = e->to_double(), y = c.at(hi ? c.parameter.hi : c.parameter.lo).c;
      EXPECT_NEAR(x.x, y.x, 1e-9 * 100);
      EXPECT_NEAR(x.y, y.y, 1e-9 * 100);
      ++n;
    }
  }
  EXPECT_GT(n, 100u);
}

// The CLI: the default (pieces) and --whole-curves give the same caging area; the JSON reports
// the supports inserted in pieces and the arcs dropped.
TEST(CagingSetPiecesCli, WholeCurvesFlag) {
  const std::string f = test::temp_file(R"({"vertices": [[0,0],[4,0],[0,3]]})");
  auto run = [&](bool whole) {
    std::vector<std::string> args{"caging-set", f, "--base", "2", "-0.05", "-0.05", "1.5", "--json",
                                  "--no-polyline"};
    if (whole) args.push_back("--whole-curves");
    auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto p = run(false), w = run(true);
  EXPECT_GT(p["counts"]["supports_in_pieces"].get<int>(), 0);
  EXPECT_GT(p["counts"]["piece_arcs_dropped"].get<int>(), 0);
  EXPECT_EQ(w["counts"]["supports_in_pieces"].get<int>(), 0);
  EXPECT_LT(p["counts"]["faces"].get<int>(), w["counts"]["faces"].get<int>());
  EXPECT_NEAR(p["caging_area"].get<double>(), w["caging_area"].get<double>(), 1e-9);
  EXPECT_GT(p["caging_area"].get<double>(), 0.1);
}

}  // namespace
}  // namespace cagekit::three_finger
