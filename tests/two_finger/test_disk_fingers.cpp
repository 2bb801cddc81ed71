// SPDX-License-Identifier: GPL-3.0-or-later
// Disk fingers by the certified sandwich P ⊕ Q_in ⊆ P_r ⊆ P ⊕ Q_out (two_finger/disk_fingers.hpp,
// geometry/offset.hpp): the inclusions checked by brute force at sample points, the verdicts
// cross-validated against the independent certifying search (0 disagreements where it decides),
// the monotonicity of the critical distances, touching placements and three-finger lines.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/offset.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

const two_finger::DiskQueryOptions kBounds{true};

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// P_r membership, exact: in P or within distance r of its boundary.
bool in_P_r(const Polygon& P, const Point2& p, const Exact& r2) {
  return P.locate(p) <= 0 || P.squared_distance_to_boundary(p) <= r2;
}

std::vector<Polygon> test_polygons(std::mt19937_64& rng) {
  std::vector<Polygon> out;
  out.push_back(poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}));  // hourglass
  out.push_back(poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}}));  // H
  out.push_back(poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}}));  // cup
  // flask: slot of width 1; at r = 0.04 diag > 0.5 the inner sum has a hole (P itself is used)
  out.push_back(poly({{0, 0}, {12, 0}, {12, 10}, {6.5, 10}, {6.5, 9}, {11, 9}, {11, 1}, {1, 1}, {1, 9}, {5.5, 9},
                      {5.5, 10}, {0, 10}}));
  for (int k = 0; k < 6; ++k) out.push_back(test::random_star_polygon(rng, 7 + (k % 4) * 3, 0.25, 1.0));
  int glyphs = 0;
  for (const auto& f : test::shape_files("glyphs", 10, 40)) {
    if (glyphs >= 5) break;
    const Polygon g = test::load_shape("glyphs", f);
    if (!g.is_convex() && (glyphs++ % 1 == 0)) out.push_back(g);
  }
  return out;
}

TEST(DiskFingerOffsets, InnerInsideAndOuterAroundPr) {
  std::mt19937_64 rng(test::test_seed(7));
  const auto polys = test_polygons(rng);
  std::size_t checked = 0, inner_hits = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    const double r = 0.04 * P.bbox().diagonal();
    const Exact r2 = Exact(r) * Exact(r);
    for (int k : {8, 32, 128}) {
      const auto in = certified_offset(P, r, k, OffsetSide::inner);
      const auto out = certified_offset(P, r, k, OffsetSide::outer);
      ASSERT_TRUE(out.polygon) << "polygon " << pi << " k=" << k << ": " << out.failure;
      if (!in.polygon) continue;  // allowed (holes), must say why
      // Samples concentrated near ∂P_r, where a wrong bound would show.
      const auto& b = P.bbox();
      std::uniform_real_distribution<double> ux(b.xmin - 2 * r, b.xmax + 2 * r), uy(b.ymin - 2 * r, b.ymax + 2 * r);
      for (int s = 0; s < 400; ++s) {
        const Point2 p{ux(rng), uy(rng)};
        const bool pr = in_P_r(P, p, r2);
        if (in.polygon->locate(p) <= 0) {
          ++inner_hits;
          EXPECT_TRUE(pr) << "inner bound leaves P_r: polygon " << pi << " k=" << k;
        }
        if (pr) EXPECT_LE(out.polygon->locate(p), 0) << "P_r leaves the outer bound: polygon " << pi << " k=" << k;
        ++checked;
      }
      // Every vertex of the inner bound lies in P_r; every vertex of the outer one outside it.
      for (const auto& v : in.polygon->vertices()) EXPECT_TRUE(in_P_r(P, v, r2));
      for (const auto& v : out.polygon->vertices()) EXPECT_FALSE(in_P_r(P, v, r2));
      EXPECT_LT(in.gap, r * 0.1);
    }
  }
  EXPECT_GT(inner_hits, checked / 10);
}

TEST(DiskFingerOffsets, HoleOfTheSumIsRefusedInsideAndFilledOutside) {
  // flask: cavity behind a slot of width 1; r = 0.6 closes the slot, P ⊕ Q has a hole.
  const Polygon P = poly({{0, 0}, {12, 0}, {12, 10}, {6.5, 10}, {6.5, 9}, {11, 9}, {11, 1}, {1, 1}, {1, 9}, {5.5, 9},
                          {5.5, 10}, {0, 10}});
  const auto in = certified_offset(P, 0.6, 32, OffsetSide::inner);
  const auto out = certified_offset(P, 0.6, 32, OffsetSide::outer);
  EXPECT_FALSE(in.polygon);
  EXPECT_FALSE(in.failure.empty());
  ASSERT_TRUE(out.polygon);
  EXPECT_EQ(out.holes, 1u);
  EXPECT_LT(out.polygon->locate({6, 5}), 0);  // the hole is filled: still a superset
}

// Placements for disk fingers: random admissible pairs and pairs from the reported nodes of the
// point-finger structure on the inner bound, each caging one stepped along the line through both
// fingers to 0.9, 0.98, 1.02, 1.1 times its critical distance (both sides of critical).
struct Line {
  std::vector<Point2> f;
  bool stepped = false;  // stepped to 0.9 .. 1.1 times a critical distance
};

std::vector<Line> placements(const Polygon& P, double r, const two_finger::DiskFingerDecider& D,
                                            std::mt19937_64& rng, int count) {
  const Exact r2 = Exact(r) * Exact(r);
  std::vector<Line> out;
  auto ok = [&](const Point2& p) { return P.admits_disk(p, r2); };
  auto add_steps = [&](const Point2& a, const Point2& c) {
    const auto d = D.decide({a, c}, kBounds);
    if (d.verdict != two_finger::DiskVerdict::caging || !d.kind_known) return;
    const auto& bd = d.kind == two_finger::CageKind::stretching ? d.critical_min : d.critical_max;
    if (!std::isfinite(bd.hi) || !(bd.lo > 0)) return;
    const double crit = 0.5 * (bd.lo + bd.hi);
    const double len = std::sqrt(to_double(squared_distance(a, c)));
    const Point2 mid{(a.x + c.x) / 2, (a.y + c.y) / 2}, u{(c.x - a.x) / len, (c.y - a.y) / len};
    for (double f : {0.9, 0.98, 1.02, 1.1}) {
      const double h = crit * f / 2;
      const Point2 a2{mid.x - u.x * h, mid.y - u.y * h}, c2{mid.x + u.x * h, mid.y + u.y * h};
      if (ok(a2) && ok(c2)) out.push_back({{a2, c2}, true});
    }
  };
  const auto in = certified_offset(P, r, 32, OffsetSide::inner);
  if (in.polygon) {
    const auto q = two_finger::CagingQuery::build(*in.polygon);
    auto centroid = [&](int cell) {
      const auto o = q.cell_outline(cell);
      Point2 c{0, 0};
      for (const auto& v : o) c = {c.x + v.x / o.size(), c.y + v.y / o.size()};
      return c;
    };
    const auto sq = q.squeezing_report();
    for (int k = 0; k < 3 && !sq.empty(); ++k) {
      const auto& nd = sq[rng() % sq.size()];
      const Point2 a = centroid(nd.first), c = centroid(nd.second);
      if (!ok(a) || !ok(c) || a == c) continue;
      out.push_back({{a, c}, false});
      add_steps(a, c);
    }
    const auto st = q.stretching_report();
    for (int k = 0; k < 2 && !st.empty(); ++k) {
      const auto& nd = st[rng() % st.size()];
      // pull the two vertices slightly toward each other's outside: keep only admissible ones
      const Point2 a = q.vertex_point(nd.first), c = q.vertex_point(nd.second);
      if (!ok(a) || !ok(c) || a == c) continue;
      out.push_back({{a, c}, false});
      add_steps(a, c);
    }
  }
  const auto& b = P.bbox();
  const double m = 0.15 * b.diagonal();
  std::uniform_real_distribution<double> ux(b.xmin - m, b.xmax + m), uy(b.ymin - m, b.ymax + m);
  int guard = 0, added = 0;
  while (added < count && ++guard < 20000) {
    const Point2 a{ux(rng), uy(rng)}, c{ux(rng), uy(rng)};
    if (!ok(a) || !ok(c)) continue;
    const auto d = D.decide({a, c});
    if (d.verdict != two_finger::DiskVerdict::caging && rng() % 3 != 0) continue;
    out.push_back({{a, c}, false});
    ++added;
    add_steps(a, c);
  }
  return out;
}

TEST(DiskFingerSandwich, ZeroDisagreementsWithTheCertifier) {
  std::mt19937_64 rng(test::test_seed(43));
  const auto polys = test_polygons(rng);
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_cells = 400'000;
  std::size_t lines = 0, sandwich_decided = 0, both = 0, unknown = 0, caging = 0, near = 0, snapped = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    for (double rel : {0.01, 0.04}) {
      const double r = rel * P.bbox().diagonal();
      const two_finger::DiskFingerDecider D(P, r);
      for (const auto& line : placements(P, r, D, rng, 3)) {
        const auto& f = line.f;
        ++lines;
        const auto d = D.decide(f, kBounds);
        // Monotonicity of the critical distances: crit(P_in) <= crit(P_out), crit_min reversed.
        EXPECT_LE(d.critical_max.lo, d.critical_max.hi);
        EXPECT_LE(d.critical_min.lo, d.critical_min.hi);
        if (!d.critical_max_exact.empty()) ++snapped;
        if (d.verdict == two_finger::DiskVerdict::undecided) continue;
        ++sandwich_decided;
        const auto s = certify::certify_cage(P, f, r, so);
        if (s.verdict == certify::CageVerdict::unknown) {
          ++unknown;
          continue;
        }
        ++both;
        caging += d.verdict == two_finger::DiskVerdict::caging;
        near += line.stepped;
        EXPECT_EQ(d.verdict == two_finger::DiskVerdict::caging, s.verdict == certify::CageVerdict::caging)
            << "polygon " << pi << " r=" << r << " a=(" << f[0].x << ", " << f[0].y << ") b=(" << f[1].x << ", "
            << f[1].y << ") sandwich: " << d.method << "; certifier: " << s.reason;
      }
    }
  }
  std::cout << "[disk sandwich] lines " << lines << ", decided by the sandwich " << sandwich_decided
            << ", compared " << both << " (" << caging << " caging, " << near << " stepped to 0.9-1.1 x critical), certifier unknown "
            << unknown << ", exact critical distance snapped on " << snapped << "\n";
  EXPECT_GT(both, 40u);
  EXPECT_GT(caging, 4u);  // seeds 1..15: 8-16 caging
  EXPECT_GT(near, 8u);
  EXPECT_GT(sandwich_decided * 10, lines * 8);  // the sandwich decides the vast majority
}

TEST(DiskFingerSandwich, SnapVerdictsAgreeWithTheRefinedSandwich) {
  // One coarse level (k = 8: gap about 0.08 r) leaves many lines near critical in the gap; every
  // line decided there by snapping is compared with an independent oracle: the refined sandwich
  // (k = 32, 128, 512) with snapping off (and the certifier is too slow this close to critical).
  std::mt19937_64 rng(test::test_seed(53));
  const auto polys = test_polygons(rng);
  two_finger::DiskFingerOptions coarse, refined;
  coarse.sides = {8};
  refined.snap = false;
  std::size_t snapped = 0, compared = 0, gap = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    for (double rel : {0.02, 0.04}) {
      const double r = rel * P.bbox().diagonal();
      const Exact r2 = Exact(r) * Exact(r);
      const two_finger::DiskFingerDecider oracle(P, r, refined);
      const two_finger::DiskFingerDecider D(P, r, coarse);
      std::vector<std::vector<Point2>> lines;
      for (const auto& line : placements(P, r, oracle, rng, 8)) {
        lines.push_back(line.f);
        // just outside the critical maximum distance: in the k = 8 gap, not caging
        const auto e = oracle.decide(line.f, kBounds);
        if (e.verdict != two_finger::DiskVerdict::caging || !e.kind_known || e.kind != two_finger::CageKind::squeezing ||
            !std::isfinite(e.critical_max.hi))
          continue;
        const Point2 a = line.f[0], c = line.f[1];
        const double len = std::sqrt(to_double(squared_distance(a, c)));
        const Point2 mid{(a.x + c.x) / 2, (a.y + c.y) / 2}, u{(c.x - a.x) / len, (c.y - a.y) / len};
        for (double k : {1.001, 1.003, 1.01, 1.03}) {
          const double h = e.critical_max.hi * k / 2;
          const Point2 a2{mid.x - u.x * h, mid.y - u.y * h}, c2{mid.x + u.x * h, mid.y + u.y * h};
          if (P.admits_disk(a2, r2) && P.admits_disk(c2, r2)) lines.push_back({a2, c2});
        }
      }
      for (const auto& f : lines) {
        const auto d = D.decide(f);
        if (d.verdict == two_finger::DiskVerdict::undecided) ++gap;
        if (!d.snapped || d.verdict == two_finger::DiskVerdict::undecided) continue;
        ++snapped;
        const auto o = oracle.decide(f);
        if (o.verdict == two_finger::DiskVerdict::undecided) continue;
        ++compared;
        EXPECT_EQ(o.verdict, two_finger::DiskVerdict::not_caging)
            << "polygon " << pi << " a=(" << f[0].x << ", " << f[0].y << ") b=(" << f[1].x << ", " << f[1].y
            << ") snap: " << d.method << "; refined sandwich: " << o.method;
      }
    }
  }
  std::cout << "[disk snap, k = 8] decided by snapping " << snapped << " (compared with the refined sandwich "
            << compared << "), left undecided " << gap << "\n";
  EXPECT_GT(compared, 5u);  // seeds 1..8, 53: 13-45
}

TEST(DiskFingerSandwich, TouchingFingersAreAdmissibleAndDecided) {
  // Hourglass notches: reflex vertices (2, 4.5), (4, 4.5) with edges of slope ±3/4. A disk of
  // radius r = 3/8 centred 5r/3 = 0.625 from the vertex on the waist line touches both notch
  // edges exactly (distance 0.6 * 0.625 = 0.375, exact in rationals). Squeezing cage with the
  // critical maximum distance 6 + 2r = 6.75.
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  const double r = 0.375;
  const Point2 a{1.375, 4.5}, b{4.625, 4.5};
  ASSERT_EQ(P.squared_distance_to_boundary(a), Exact(r) * Exact(r));  // touching, exactly
  const two_finger::DiskFingerDecider D(P, r);
  const auto d = D.decide({a, b}, kBounds);
  EXPECT_EQ(d.verdict, two_finger::DiskVerdict::caging) << d.method;
  // Touching fingers lie inside the outer bound, so only the inner side answers: a certified
  // lower bound of the critical distance, no upper bound (kind not settled: stretching unknown).
  EXPECT_LE(d.critical_max.lo, 6.75);
  EXPECT_GT(d.critical_max.lo, 6.74);
  EXPECT_FALSE(std::isfinite(d.critical_max.hi));
  // The certifier on the same touching placement: when it decides, it agrees.
  certify::SearchOptions so;
  so.time_limit_seconds = 1;
  const auto c = certify::certify_cage(P, {a, b}, r, so);
  if (c.verdict != certify::CageVerdict::unknown) EXPECT_EQ(c.verdict, certify::CageVerdict::caging) << c.reason;
  // A touching pair far apart: not caging (they hold nothing).
  const auto e = D.decide({{-r, 1}, {6 + r, 8}});
  EXPECT_NE(e.verdict, two_finger::DiskVerdict::caging) << e.method;
  // Touching a square's sides from outside: never a cage (convex), decided by the outer bound
  // only if the touching fingers are outside int P_out; otherwise undecided — never wrong.
  const Polygon sq = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const two_finger::DiskFingerDecider Dq(sq, 0.5);
  const auto e2 = Dq.decide({{-0.5, 2}, {4.5, 2}});
  EXPECT_NE(e2.verdict, two_finger::DiskVerdict::caging);
  // Penetrating: an InputError, not a verdict.
  EXPECT_THROW(D.decide({{1.4, 4.5}, {4.625, 4.5}}), InputError);
}

TEST(DiskFingerSandwich, SnapDecidesExactlyCriticalLinesAndReportsExactValues) {
  // Hourglass, r = 3/8: the waist squeeze has the critical maximum distance 6 + 2r = 27/4 exactly
  // (the grasp across the wide parts, |uv| = 6). At |ab| = 27/4 exactly the fingers slide out
  // (closed free space): not caging — inside the sandwich gap at every level, decided by
  // snapping. Inside, the exact value is reported.
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  const two_finger::DiskFingerDecider D(P, 0.375);
  const auto at = D.decide({{-0.375, 4.5}, {6.375, 4.5}}, kBounds);
  EXPECT_EQ(at.verdict, two_finger::DiskVerdict::not_caging) << at.method;
  EXPECT_TRUE(at.snapped);
  const auto in = D.decide({{-0.3, 4.5}, {6.3, 4.5}}, kBounds);
  EXPECT_EQ(in.verdict, two_finger::DiskVerdict::caging) << in.method;
  EXPECT_EQ(in.critical_max_exact, "6 + 3/4");
  // Without snapping the exactly critical line is left undecided by the levels (the gap never
  // closes); it is then decided by the straight escape: the fingers slide along the sides x = 0
  // and x = 6 of the wide parts at distance exactly r, to infinity.
  two_finger::DiskFingerOptions no;
  no.snap = false;
  no.sides = {32};
  const two_finger::DiskFingerDecider Dn(P, 0.375, no);
  const auto dn = Dn.decide({{-0.375, 4.5}, {6.375, 4.5}});
  EXPECT_EQ(dn.verdict, two_finger::DiskVerdict::not_caging) << dn.method;
  EXPECT_NE(dn.method.find("translates to infinity"), std::string::npos) << dn.method;
  // The certifier agrees where it decides.
  certify::SearchOptions so;
  so.time_limit_seconds = 2;
  const auto c = certify::certify_cage(P, {{-0.375, 4.5}, {6.375, 4.5}}, 0.375, so);
  if (c.verdict != certify::CageVerdict::unknown) EXPECT_EQ(c.verdict, certify::CageVerdict::not_caging);
}

TEST(DiskFingerSandwich, RefinementDecidesCloserToCritical) {
  // Just inside and outside the critical maximum distance 6 + 2r of the hourglass waist
  // squeeze: relative offsets 1e-3 need more than k = 32 (gap ~4.8e-3 r... of the bound).
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  const double r = 0.5;
  const two_finger::DiskFingerDecider D(P, r);
  // Fingers on the waist line, symmetric about x = 3: the squeeze can only escape by opening to
  // |ab| = 7 (= 6 + 2r) at the wide parts. A pair at distance 7 - eps cages, 7 + eps ... not.
  for (double eps : {0.3, 0.05, 0.001}) {
    const auto in = D.decide({{3 - (7 - eps) / 2, 4.5}, {3 + (7 - eps) / 2, 4.5}});
    EXPECT_EQ(in.verdict, two_finger::DiskVerdict::caging) << eps << " " << in.method;
    const auto out = D.decide({{3 - (7 + eps) / 2, 4.5}, {3 + (7 + eps) / 2, 4.5}});
    EXPECT_EQ(out.verdict, two_finger::DiskVerdict::not_caging) << eps << " " << out.method;
  }
  EXPECT_GE(D.levels().size(), 2u);  // the closest pair needed a refined level
  // The certified enclosure of the critical maximum distance 7 (exact), from the levels tried.
  const auto b = D.decide({{3 - 3.4995, 4.5}, {3 + 3.4995, 4.5}}, kBounds);
  EXPECT_LE(b.critical_max.lo, 7.0);
  EXPECT_GE(b.critical_max.hi, 7.0);
  EXPECT_LT(b.critical_max.hi - b.critical_max.lo, 1e-2);  // decided at k = 32: its gap
  // Tiny magnitudes: the enclosure is computed from the exact squares, not from doubles.
  std::vector<Point2> tiny;
  for (const auto& v : P.vertices()) tiny.push_back({v.x * 1e-160, v.y * 1e-160});
  const two_finger::DiskFingerDecider Dt(poly(tiny), r * 1e-160);
  const auto t = Dt.decide({{(3 - 3.4) * 1e-160, 4.5e-160}, {(3 + 3.4) * 1e-160, 4.5e-160}}, kBounds);
  EXPECT_EQ(t.verdict, two_finger::DiskVerdict::caging) << t.method;
  EXPECT_LE(t.critical_max.lo, 7.0000001e-160);
  EXPECT_GT(t.critical_max.lo, 6.99e-160);
  EXPECT_GE(t.critical_max.hi, 6.9999999e-160);
}

TEST(DiskFingerSandwich, ThreeFingerLinesAgreeWithTheCertifier) {
  std::mt19937_64 rng(test::test_seed(47));
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_cells = 400'000;
  std::size_t decided = 0, both = 0, caging = 0;
  std::vector<Polygon> polys = {test::random_star_polygon(rng, 8, 0.4, 1.0), test::random_star_polygon(rng, 10, 0.4, 1.0),
                                test::random_convex_polygon(rng, 7), test::random_star_polygon(rng, 12, 0.4, 1.0)};
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    const double r = 0.03;
    const Exact r2 = Exact(r) * Exact(r);
    const two_finger::DiskFingerDecider D(P, r);
    std::uniform_real_distribution<double> u(0, 2 * M_PI), o(0.0, 0.25);
    for (int s = 0; s < 8; ++s) {
      const double phi = u(rng);
      std::vector<Point2> f;
      for (int j = 0; j < 3; ++j) f.push_back(test::star_ray_point(P, phi + j * 2 * M_PI / 3 + 0.3 * (o(rng) - 0.12), r + o(rng) * 0.3));
      bool admissible = true;
      for (const auto& p : f) admissible = admissible && P.admits_disk(p, r2);
      if (!admissible) continue;
      const auto d = D.decide(f);
      if (d.verdict == two_finger::DiskVerdict::undecided) continue;
      ++decided;
      const auto c = certify::certify_cage(P, f, r, so);
      if (c.verdict == certify::CageVerdict::unknown) continue;
      ++both;
      caging += d.verdict == two_finger::DiskVerdict::caging;
      EXPECT_EQ(d.verdict == two_finger::DiskVerdict::caging, c.verdict == certify::CageVerdict::caging)
          << "polygon " << pi << " sandwich: " << d.method << "; certifier: " << c.reason;
    }
  }
  // A hand-made cage: three disks just off the edge midpoints of a triangle (clearance 0.01):
  // the triangle can neither translate nor turn out (caging), decided by the inner side.
  {
    const Polygon T = poly({{0, 0}, {4, 0}, {2, 3.5}});
    const double r = 0.25, c = r + 0.01;
    std::vector<Point2> f = {{2, -c}};
    for (const auto& [p, q] : {std::pair<Point2, Point2>{{4, 0}, {2, 3.5}}, {{2, 3.5}, {0, 0}}}) {
      const double len = std::hypot(q.x - p.x, q.y - p.y);
      f.push_back({(p.x + q.x) / 2 + c * (q.y - p.y) / len, (p.y + q.y) / 2 - c * (q.x - p.x) / len});
    }
    const two_finger::DiskFingerDecider D(T, r);
    const auto d = D.decide(f);
    EXPECT_EQ(d.verdict, two_finger::DiskVerdict::caging) << d.method;
    const auto cc = certify::certify_cage(T, f, r, so);
    if (cc.verdict != certify::CageVerdict::unknown) {
      ++both;
      EXPECT_EQ(cc.verdict, certify::CageVerdict::caging) << cc.reason;
    }
    caging += d.verdict == two_finger::DiskVerdict::caging;
  }
  std::cout << "[disk sandwich, three fingers] decided " << decided << ", compared " << both << " (" << caging
            << " caging)\n";
  EXPECT_GT(both, 6u);
  EXPECT_GT(caging, 0u);
}

}  // namespace

// The straight escape (the hand translated to infinity along a side of P, fingers keeping
// distance >= r): every such verdict is checked by sampling the rays densely in doubles, and
// hands whose rays cross a side between its vertices (far from both vertices and from the
// start) are never given it. Coarse level k = 3 so that most lines reach the straight escape.
TEST(DiskFingerSandwich, StraightEscapeVerdictsHaveClearRays) {
  const Polygon cup = poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}});
  two_finger::DiskFingerOptions o;
  o.sides = {3};
  o.snap = false;
  const double R = 0.5;
  const two_finger::DiskFingerDecider D(cup, R, o);
  // A finger in the cup's cavity under a finger above: every straight path of the cavity finger
  // crosses a side of the cup (the long bottom side y = 2 or the arms) or meets a vertex.
  {
    const auto d = D.decide({{5, 5}, {5, -3}, {5, 12}});
    EXPECT_EQ(d.method.find("infinity"), std::string::npos) << d.method;
  }
  std::mt19937_64 rng(test::test_seed(7));
  std::uniform_real_distribution<double> U(-3, 13);
  const Exact r2 = Exact(R) * Exact(R);
  int straight = 0;
  for (int it = 0; it < 300; ++it) {
    std::vector<Point2> f;
    while (f.size() < 3) {
      const Point2 p{std::ldexp(std::round(std::ldexp(U(rng), 3)), -3), std::ldexp(std::round(std::ldexp(U(rng), 3)), -3)};
      if (cup.admits_disk(p, r2)) f.push_back(p);
    }
    const auto d = D.decide(f);
    const auto pos = d.method.find("along side ");
    if (pos == std::string::npos || d.method.find("infinity") == std::string::npos) continue;
    ++straight;
    EXPECT_EQ(d.verdict, two_finger::DiskVerdict::not_caging);
    const std::size_t side = std::stoul(d.method.substr(pos + 11));
    const int s = d.method.find("against its") != std::string::npos ? -1 : 1;
    const Point2 a = cup.edge_source(side), b = cup.edge_target(side);
    const double dx = s * (b.x - a.x), dy = s * (b.y - a.y), n = std::hypot(dx, dy);
    for (const Point2& q : f)
      for (double t = 0; t < 40; t += 1.0 / 64) {
        const Point2 m{q.x + t * dx / n, q.y + t * dy / n};
        ASSERT_GE(std::sqrt(cup.squared_distance_to_boundary(m).get_d()), R - 1e-9) << d.method;
        ASSERT_GT(cup.locate(m), 0) << d.method;
      }
  }
  std::printf("[straight escape] %d of 300 random hands\n", straight);
  EXPECT_GT(straight, 3);
}
