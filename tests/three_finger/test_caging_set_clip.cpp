// SPDX-License-Identifier: GPL-3.0-or-later
// Clipping the curve arcs before the sweep (CagingSetOptions::clip_pieces, docs/three-finger.md,
// "Faces and labels", step 2, "Clipping") against the arrangement without clipping: parts
// strictly inside int P and parts strictly outside the translation-escape region K are
// provably off ∂C(a, b) (caging_set.cpp, escape_halfplanes), so the caging set must be the same:
// the same caging area (the caging faces are the same point sets, bounded by the same arcs),
// the same label at every old face's exact interior point, and agreement with the certifying
// search (`check`) wherever it is decisive.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <nlohmann/json.hpp>

#include "cagekit/certify/escape_search.hpp"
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


// Base fingers 0.05 (relative to the diagonal: 0.005) outside the midpoints of edges i and j.
std::pair<Point2, Point2> at_edges(const Polygon& P, std::size_t i, std::size_t j) {
  const double off = 0.005 * P.bbox().diagonal();
  auto out = [&](std::size_t e) {
    const Point2 s = P.vertex(e), t = P.vertex(e + 1);
    const double dx = t.x - s.x, dy = t.y - s.y, l = std::hypot(dx, dy);
    return Point2{(s.x + t.x) / 2 + off * dy / l, (s.y + t.y) / 2 - off * dx / l};
  };
  return {out(i), out(j)};
}

// Against: the arrangement without clipping, or (pockets_only) the one clipped by the
// half-planes and int P but not in the pockets of conv(P) \ P.
void compare(const Case& c, bool expect_halfplanes = true, bool pockets_only = false) {
  SCOPED_TRACE(c.name);
  PlacementDecider decider(c.P);  // G_δ: exact, never undecided
  const PlacementOracle oracle = [&](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
  CagingSetOptions clip, old;
  if (pockets_only) old.clip_pockets = false;
  else old.clip_pieces = false;
  const CagingSet A = caging_set(c.P, c.a, c.b, oracle, clip);
  const CagingSet B = caging_set(c.P, c.a, c.b, oracle, old);
  EXPECT_EQ(B.counts.clip_dropped_pocket, 0u);
  if (pockets_only) {
    EXPECT_GT(A.counts.clip_pockets, 0u);
    EXPECT_GT(A.counts.clip_dropped_pocket, 0u);
  } else {
    EXPECT_EQ(B.counts.clip_arcs, 0u);
  }
  EXPECT_GT(A.counts.clip_arcs, 0u);
  if (expect_halfplanes) EXPECT_GT(A.counts.clip_halfplanes, 0u);
  EXPECT_GT(A.counts.clip_dropped_outside + A.counts.clip_dropped_inside, 0u);
  EXPECT_LE(A.counts.faces, B.counts.faces);
  EXPECT_EQ(A.counts.undecided_faces, 0u);
  EXPECT_EQ(B.counts.undecided_faces, 0u);
  EXPECT_EQ(A.base_pair_cages, B.base_pair_cages);
  // The caging faces are the same point sets bounded by the same arcs; only where other
  // (dropped) arcs met their boundary are the polylines sampled differently.
  EXPECT_NEAR(A.caging_area, B.caging_area, 1e-12 * std::max(1.0, B.caging_area))
      << "faces " << A.counts.faces << " vs " << B.counts.faces;
  // Every old face's exact interior point: the new face there (least-area bounded outline
  // containing it) has the old label; outside every bounded outline: unbounded, non-caging.
  const double diag = c.P.bbox().diagonal();
  const auto [checked, skipped] = test_util::expect_same_labels(B, A, 1e-6 * diag);
  EXPECT_GT(checked, 3 * skipped) << "too many points too near a polyline to locate";
  // Against the certifying search at the new faces' exact interior points (decisive answers).
  std::size_t decisive = 0, agree = 0, caging = 0;
  certify::SearchOptions so;
  so.time_limit_seconds = 0.3;
  std::size_t asked = 0;
  for (const CagingFace& f : A.faces) {
    if (f.inside_polygon || !f.has_interior_point || asked >= 40) continue;
    ++asked;
    const auto r = certify::certify_cage(c.P, {c.a, c.b, f.interior_point}, 0.0, so);
    if (r.verdict == certify::CageVerdict::unknown) continue;
    ++decisive;
    const bool cage = r.verdict == certify::CageVerdict::caging;
    caging += cage;
    agree += cage == (f.label == PlacementVerdict::caging);
    EXPECT_EQ(cage, f.label == PlacementVerdict::caging)
        << "face point (" << f.interior_point.x << ", " << f.interior_point.y << ")";
  }
  std::printf("[clip%s] %s: half-planes %zu, pockets %zu (%zu directions, %zu sub-arcs dropped), faces %zu -> %zu, caging faces %zu -> %zu, caging area "
              "%.15g / %.15g, %zu old points checked, %zu skipped; check: %zu/%zu decisive agree "
              "(%zu caging)\n",
              pockets_only ? " pockets" : "", c.name, A.counts.clip_halfplanes, A.counts.clip_pockets,
              A.counts.clip_pocket_directions, A.counts.clip_dropped_pocket, B.counts.faces, A.counts.faces,
              B.counts.caging_faces, A.counts.caging_faces, B.caging_area, A.caging_area, checked,
              skipped, agree, decisive, caging);
}

TEST(CagingSetClip, SameCagingSetRightTriangle) {
  compare({"right triangle", Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}), {2, -0.05}, {-0.05, 1.5}});
}

TEST(CagingSetClip, SameCagingSetStar6BaseBelow) {
  compare({"star n=6, base below", Polygon::from_vertices(star(6, 10, 6)), {-3, -10.5}, {3, -10.5}});
}

TEST(CagingSetClip, SameCagingSetStar8AtPart) {
  const Polygon P = Polygon::from_vertices(star(8, 10, 6));
  const auto [a, b] = at_edges(P, 0, 3);
  compare({"star n=8, base at the part", P, a, b});
}

TEST(CagingSetClip, SameCagingSetGlyphHUpperNotch) {
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u0048_H_n12.json");
  compare({"glyph H, base in the upper notch", P, {-5, 20}, {5, 20}});
}

TEST(CagingSetClip, SameCagingSetRandomStar) {
  const std::uint64_t seed = test::test_seed(777);
  std::mt19937_64 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const Polygon P = test::random_star_polygon(rng, 7);
  const auto [a, b] = at_edges(P, 0, 3);
  compare({"random star 7", P, a, b}, /*expect_halfplanes=*/false);  // fingers deep in notches
}

// Pockets of conv(P) \ P (CagingSetOptions::clip_pockets) against the half-plane clipping alone:
// the same caging set (area, labels at every face point of the finer arrangement, `check`).
TEST(CagingSetClipPockets, SameCagingSetStar8AtPart) {
  const Polygon P = Polygon::from_vertices(star(8, 10, 6));
  const auto [a, b] = at_edges(P, 0, 3);
  compare({"star n=8, base at the part", P, a, b}, true, true);
}

TEST(CagingSetClipPockets, SameCagingSetGlyphHUpperNotch) {
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u0048_H_n12.json");
  compare({"glyph H, base in the upper notch", P, {-5, 20}, {5, 20}}, true, true);
}

// A U with its base fingers on top of its arms: P may move down (u = -y), and a third finger
// in the slot then leaves through the top (its ray along -u = +y meets no part of P).
TEST(CagingSetClipPockets, SameCagingSetU) {
  const Polygon P = Polygon::from_vertices({{0, 0}, {6, 0}, {6, 5}, {4, 5}, {4, 2}, {2, 2}, {2, 5}, {0, 5}});
  compare({"U, base on the arms", P, {1, 5.05}, {5, 5.05}}, true, true);
}

TEST(CagingSetClipPockets, SameCagingSetRandomStar) {
  const std::uint64_t seed = test::test_seed(778);
  std::mt19937_64 rng(seed);
  SCOPED_TRACE("seed " + std::to_string(seed));
  const Polygon P = test::random_star_polygon(rng, 6);
  const auto [a, b] = at_edges(P, 0, 3);
  compare({"random star 6", P, a, b}, false, true);
}

// The base pair alone cages (an hourglass waist): no direction is admissible, so only int P is
// clipped, and every face outside P is caging.
TEST(CagingSetClip, BasePairCagesOnlyInteriorClipped) {
  const Polygon P = Polygon::from_vertices({{0, 0}, {4, 0}, {4, 3}, {2.25, 1.5}, {4, 6}, {0, 6}, {0, 3}, {1.75, 1.5}});
  const CagingSet A = caging_set(P, {1.75, 1.5}, {2.25, 1.5});
  if (!A.base_pair_cages) GTEST_SKIP() << "the base pair does not cage this hourglass";
  EXPECT_EQ(A.counts.clip_halfplanes, 0u);
}

// The CLI: the default (clipped) and --no-clip give the same caging area; the JSON reports the
// clip counts.
TEST(CagingSetClipCli, NoClipFlag) {
  const std::string f = test::temp_file(R"({"vertices": [[0,0],[4,0],[0,3]]})");
  auto run = [&](bool no_clip) {
    std::vector<std::string> args{"caging-set", f, "--base", "2", "-0.05", "-0.05", "1.5", "--general",
                                  "--json", "--no-polyline"};
    if (no_clip) args.push_back("--no-clip");
    auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto c = run(false), o = run(true);
  EXPECT_GT(c["counts"]["clip_halfplanes"].get<int>(), 0);
  EXPECT_GT(c["counts"]["clip_dropped_outside"].get<int>(), 0);
  EXPECT_EQ(o["counts"]["clip_halfplanes"].get<int>(), 0);
  EXPECT_LT(c["counts"]["faces"].get<int>(), o["counts"]["faces"].get<int>());
  EXPECT_NEAR(c["caging_area"].get<double>(), o["caging_area"].get<double>(), 1e-12);
  EXPECT_GT(c["caging_area"].get<double>(), 0.1);
}

}  // namespace
}  // namespace cagekit::three_finger
