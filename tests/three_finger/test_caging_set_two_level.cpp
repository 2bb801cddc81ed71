// SPDX-License-Identifier: GPL-3.0-or-later
// The two-level clip and the whole-support pre-filter (CagingSetOptions::clip_two_level,
// docs/three-finger.md, "Clipping", "Two levels" and "Whole supports") against the earlier
// single-level clip: both classify every point of every arc exactly, so the kept arcs — hence
// the arrangement, its faces, their exact interior points and labels — must be identical.
// Also the sliver sampling (every double abscissa in a halfedge's exact x-range) on the glyph C
// behind CAGEKIT_GLYPH_C=1 (about 30 s CPU).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "caging_set_test_util.hpp"
#include "support/test_support.hpp"

namespace cagekit::three_finger {
namespace {

using test_util::star;

std::pair<Point2, Point2> at_edges(const Polygon& P, std::size_t i, std::size_t j) {
  const double off = 0.005 * P.bbox().diagonal();
  auto out = [&](std::size_t e) {
    const Point2 s = P.vertex(e), t = P.vertex(e + 1);
    const double dx = t.x - s.x, dy = t.y - s.y, l = std::hypot(dx, dy);
    return Point2{(s.x + t.x) / 2 + off * dy / l, (s.y + t.y) / 2 - off * dx / l};
  };
  return {out(i), out(j)};
}

void same_as_single_level(const char* name, const Polygon& P, const Point2& a, const Point2& b) {
  SCOPED_TRACE(name);
  PlacementDecider decider(P);
  const PlacementOracle oracle = [&](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
  CagingSetOptions two, one;
  one.clip_two_level = false;
  const CagingSet A = caging_set(P, a, b, oracle, two);
  const CagingSet B = caging_set(P, a, b, oracle, one);
  EXPECT_GT(A.counts.clip_arcs, 0u);
  EXPECT_EQ(B.counts.clip_supports_dropped, 0u);
  EXPECT_EQ(A.counts.clip_kept, B.counts.clip_kept);
  EXPECT_EQ(A.counts.arrangement_vertices, B.counts.arrangement_vertices);
  EXPECT_EQ(A.counts.arrangement_edges, B.counts.arrangement_edges);
  ASSERT_EQ(A.faces.size(), B.faces.size());
  EXPECT_EQ(A.counts.caging_faces, B.counts.caging_faces);
  EXPECT_EQ(A.counts.undecided_faces, B.counts.undecided_faces);
  // A sum of polyline face areas: the same approximation bound as the per-face areas below.
  EXPECT_NEAR(A.caging_area, B.caging_area, 1e-6 * std::max(1.0, B.caging_area));
  // Same input arcs in the same order: the same arrangement, face for face.
  std::size_t same_point = 0;
  for (std::size_t i = 0; i < A.faces.size(); ++i) {
    const CagingFace &fa = A.faces[i], &fb = B.faces[i];
    EXPECT_EQ(fa.inside_polygon, fb.inside_polygon) << "face " << i;
    EXPECT_EQ(fa.label, fb.label) << "face " << i;
    // Areas come from the double polylines (drawing only), whose vertex approximations start
    // from isolating intervals refined to whatever state earlier exact comparisons left them in
    // (arrangement_cgal.cpp refines an edge's middle point only to a width of
    // 1e-9 * (1 + |lo| + |hi|), i.e. ~1e-7 at the glyphs' coordinates ~100): equal to that
    // approximation, not bit for bit. Runs differed by 2.2e-9 on a face of area 0.43 (glyph H,
    // 1 run in 6; the kernel's caches are keyed by addresses). The exact structure — vertices,
    // edges, kept arcs, interior points, labels — is compared exactly above and below.
    EXPECT_NEAR(fa.area, fb.area, 1e-6 * std::max(1.0, std::abs(fb.area))) << "face " << i;
    same_point += fa.has_interior_point == fb.has_interior_point && fa.interior_point == fb.interior_point;
  }
  EXPECT_EQ(same_point, A.faces.size());
  // The two-level clip takes fewer exact samples (an outside interval is not cut further).
  EXPECT_LE(A.counts.clip_dropped_outside, B.counts.clip_dropped_outside);
  std::printf("[two-level] %s: faces %zu, kept sub-arcs %zu, outside samples %zu -> %zu, inside %zu -> %zu, "
              "supports dropped whole %zu, caging area %.15g / %.15g, clip %.3f s -> %.3f s\n",
              name, A.faces.size(), A.counts.clip_kept, B.counts.clip_dropped_outside,
              A.counts.clip_dropped_outside, B.counts.clip_dropped_inside, A.counts.clip_dropped_inside,
              A.counts.clip_supports_dropped, B.caging_area, A.caging_area, B.timings.clip, A.timings.clip);
}

TEST(CagingSetTwoLevel, SameAsSingleLevelRightTriangle) {
  same_as_single_level("right triangle", Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}), {2, -0.05}, {-0.05, 1.5});
}

TEST(CagingSetTwoLevel, SameAsSingleLevelStar6BaseBelow) {
  same_as_single_level("star n=6, base below", Polygon::from_vertices(star(6, 10, 6)), {-3, -10.5}, {3, -10.5});
}

TEST(CagingSetTwoLevel, SameAsSingleLevelStar8AtPart) {
  const Polygon P = Polygon::from_vertices(star(8, 10, 6));
  const auto [a, b] = at_edges(P, 0, 3);
  same_as_single_level("star n=8, base at the part", P, a, b);
}

TEST(CagingSetTwoLevel, SameAsSingleLevelGlyphHUpperNotch) {
  same_as_single_level("glyph H, base in the upper notch", test::load_shape("glyphs", "dejavusans-bold_u0048_H_n12.json"),
                       {-5, 20}, {5, 20});
}

TEST(CagingSetTwoLevel, SameAsSingleLevelU) {
  const Polygon P = Polygon::from_vertices({{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}});
  same_as_single_level("U, base on the arms", P, {1, 5.05}, {5, 5.05});
}

TEST(CagingSetTwoLevel, SameAsSingleLevelRandomStar) {
  const std::uint64_t seed = test::test_seed(779);
  std::mt19937_64 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const Polygon P = test::random_star_polygon(rng, 8);
  const auto [a, b] = at_edges(P, 0, 3);
  same_as_single_level("random star 8", P, a, b);
}

// The glyph C with the base left of it (docs/performance.md): before, 5 sliver faces had no
// certified interior point. Two are now sampled at a double abscissa inside their exact
// x-range; the other three have an x-extent (4.2e-16, 7.2e-16) below the double spacing at
// x ≈ 34.4 (7.1e-15), so they contain no point with double coordinates and stay undecided
// (the oracles take double placements). Opt-in: about 30 s CPU.
TEST(CagingSetTwoLevel, GlyphCSliversSampled) {
  if (!std::getenv("CAGEKIT_GLYPH_C")) GTEST_SKIP() << "set CAGEKIT_GLYPH_C=1 (about 30 s CPU)";
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u0043_C_n26.json");
  const CagingSet A = caging_set(P, {-45, -5}, {-45, 10});
  EXPECT_GE(A.counts.faces_sampled_by_ulps, 2u);
  EXPECT_LE(A.counts.undecided_faces, 3u);
  for (const CagingFace& f : A.faces) {
    if (f.inside_polygon || !f.bounded || f.label != PlacementVerdict::undecided) continue;
    EXPECT_FALSE(f.has_interior_point);
    EXPECT_LT(std::abs(f.area), 1e-12);
  }
  std::printf("[glyph C] faces %zu, undecided %zu, sampled by ulps %zu, caging area %.15g\n", A.faces.size(),
              A.counts.undecided_faces, A.counts.faces_sampled_by_ulps, A.caging_area);
}

}  // namespace
}  // namespace cagekit::three_finger
