// SPDX-License-Identifier: GPL-3.0-or-later
// Review tests for the exact connectivity graph G_δ (thesis section 5.2.2, Lemma 5.2.4;
// docs/three-finger.md, "Deciding one placement"): the adjacency it glues along (Lemma 4, the fan
// argument needs every decomposition edge with two incident cells), degenerate starts (fingers on
// walls, on ∂P, at vertices: several closed cells contain the finger), and exact scaling by large
// powers of two (the double-precision pruning and the interval filter at the ends of the exponent
// range).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/vertical_decomposition.hpp"
#include "cagekit/three_finger/connectivity_graph.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using three_finger::ConnectivityDecision;
using three_finger::ConnectivityGraph;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// Axis-parallel and other degenerate shapes: vertical edges, several vertices on one vertical
// line, collinear vertices, parallel edges, a two-finger cage (hourglass waist).
std::vector<Polygon> degenerate_polygons() {
  return {
      poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}),  // hourglass
      poly({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 2}, {1, 2}, {1, 3}, {0, 3}}),  // H
      poly({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}),  // U
      poly({{0, 0}, {4, 0}, {4, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}),  // comb
      poly({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 1}, {0, 2}}),  // collinear vertices, V notch
      poly({{0, 0}, {2, 0}, {1, 2}}),
  };
}

}  // namespace

// Lemma 4 of docs/three-finger.md walks a finger through the fan of cells around its position;
// consecutive cells of a fan share a decomposition edge. The graph's adjacency is built from
// VdEdge with two incident cells, so every pair of cells whose closed intersection has positive
// length must have such an edge (and every such edge must be vertical and lie in both cells).
TEST(ConnectivityReview, EveryCellPairSharingASegmentHasAWallEdge) {
  std::vector<Polygon> polys = degenerate_polygons();
  std::mt19937_64 rng(test::test_seed(5));
  for (int k = 0; k < 3; ++k) polys.push_back(test::random_star_polygon(rng, 9 + 4 * k));
  for (const Polygon& P : polys) {
    const BoundingBox& pb = P.bbox();
    const BoundingBox box{std::floor(pb.xmin) - 3, std::floor(pb.ymin) - 3, std::ceil(pb.xmax) + 3,
                          std::ceil(pb.ymax) + 3};
    const VerticalDecomposition vd = VerticalDecomposition::build(P, box);
    const auto& C = vd.cells();
    const auto& V = vd.vertices();
    std::vector<std::vector<char>> has_edge(C.size(), std::vector<char>(C.size(), 0));
    for (const VdEdge& e : vd.edges()) {
      if (e.cell_b < 0) continue;
      EXPECT_EQ(V[e.u].x, V[e.v].x) << "interior edge not vertical";
      has_edge[e.cell_a][e.cell_b] = has_edge[e.cell_b][e.cell_a] = 1;
      // The graph prunes wall facets with the box of this edge but evaluates the facet as the
      // whole intersection of the two cells: the edge must be that whole intersection.
      const Exact x0(V[e.u].x);
      const VdCell &ca = C[e.cell_a], &cb = C[e.cell_b];
      const Exact lo = std::max(vd.segment_y(ca.lower, x0), vd.segment_y(cb.lower, x0));
      const Exact hi = std::min(vd.segment_y(ca.upper, x0), vd.segment_y(cb.upper, x0));
      EXPECT_EQ(std::min(V[e.u].y, V[e.v].y), lo) << "edge shorter than the cells' intersection";
      EXPECT_EQ(std::max(V[e.u].y, V[e.v].y), hi) << "edge shorter than the cells' intersection";
    }
    int shared = 0;
    for (std::size_t i = 0; i < C.size(); ++i)
      for (std::size_t j = 0; j < C.size(); ++j) {
        if (i == j || C[i].x_right != C[j].x_left) continue;
        const Exact x0(C[i].x_right);
        const Exact lo = std::max(vd.segment_y(C[i].lower, x0), vd.segment_y(C[j].lower, x0));
        const Exact hi = std::min(vd.segment_y(C[i].upper, x0), vd.segment_y(C[j].upper, x0));
        if (hi > lo) {
          ++shared;
          EXPECT_TRUE(has_edge[i][j]) << "cells " << i << " and " << j << " share the wall x = " << C[i].x_right
                                      << " from " << lo.get_d() << " to " << hi.get_d() << " but no edge joins them";
        }
      }
    // Cells with overlapping open x ranges never share a non-vertical boundary piece: a lower or
    // upper segment of a cell is a polygon or box edge, with int P (or the outside of Q) beyond.
    for (std::size_t i = 0; i < C.size(); ++i)
      for (std::size_t j = 0; j < C.size(); ++j) {
        if (i == j) continue;
        if (!(C[i].x_left < C[j].x_right && C[j].x_left < C[i].x_right)) continue;
        EXPECT_NE(C[i].upper, C[j].lower) << "cells " << i << ", " << j << " on both sides of segment " << C[i].upper;
      }
    EXPECT_GT(shared, 0);
  }
}

namespace {

// c = a: the three-finger hand is the two-finger hand (a, b). Compare with the exact chapter-3
// structure on degenerate scenes with fingers on a quarter-integer grid: many fingers lie exactly
// on walls (vertex abscissae), on ∂P, at vertices, so the start cell is one of several.
struct GridTally {
  int compared = 0, caging = 0, on_boundary = 0, disagree = 0;
};

void grid_against_two_finger(const Polygon& P, std::mt19937_64& rng, int placements, GridTally& t) {
  const auto q = two_finger::CagingQuery::build(P);
  ConnectivityGraph g(P);
  three_finger::ConnectivityOptions bfs;
  bfs.best_first = false;
  ConnectivityGraph gb(P, bfs);
  const BoundingBox& bb = P.bbox();
  std::uniform_int_distribution<int> gx(static_cast<int>(4 * bb.xmin) - 4, static_cast<int>(4 * bb.xmax) + 4);
  std::uniform_int_distribution<int> gy(static_cast<int>(4 * bb.ymin) - 4, static_cast<int>(4 * bb.ymax) + 4);
  for (int k = 0; k < placements; ++k) {
    const Point2 a{gx(rng) / 4.0, gy(rng) / 4.0}, b{gx(rng) / 4.0, gy(rng) / 4.0};
    if (P.locate(a) < 0 || P.locate(b) < 0 || a == b) continue;
    const bool two = q.query(a, b).caging;
    t.on_boundary += (P.locate(a) == 0) + (P.locate(b) == 0);
    for (const auto& f : std::vector<std::array<Point2, 3>>{{a, b, a}, {a, a, b}, {b, a, b}}) {
      const auto d = g.decide(f[0], f[1], f[2]);
      const auto e = gb.decide(f[0], f[1], f[2]);
      EXPECT_EQ(d.caging, e.caging) << "best-first vs breadth-first";
      if (d.caging != two) {
        ++t.disagree;
        ADD_FAILURE() << "G_δ " << d.caging << " (" << d.reason << ") vs two-finger " << two << ": a " << a.x << " "
                      << a.y << " b " << b.x << " " << b.y << " (locate " << P.locate(a) << ", " << P.locate(b) << ")";
      }
    }
    ++t.compared;
    t.caging += two;
  }
}

}  // namespace

TEST(ConnectivityReview, CoincidentFingersOnDegenerateGridMatchTwoFinger) {
  std::mt19937_64 rng(test::test_seed(41));
  GridTally t;
  for (const Polygon& P : degenerate_polygons()) grid_against_two_finger(P, rng, 60, t);
  // Squeezing hands across the hourglass waist (two-finger cages and their flips), fingers on a
  // half-integer grid in the two notches: on the notch edges, at the waist vertices, on walls.
  const Polygon P = degenerate_polygons()[0];
  const auto q = two_finger::CagingQuery::build(P);
  ConnectivityGraph g(P);
  for (int ax = 0; ax <= 4; ++ax)
    for (int ay = 6; ay <= 12; ++ay)
      for (int bx = 8; bx <= 12; ++bx)
        for (int by = 6; by <= 12; ++by) {
          const Point2 a{ax / 2.0, ay / 2.0}, b{bx / 2.0, by / 2.0};
          if (P.locate(a) < 0 || P.locate(b) < 0) continue;
          const bool two = q.query(a, b).caging;
          for (const auto& f : std::vector<std::array<Point2, 3>>{{a, b, a}, {b, b, a}}) {
            const auto d = g.decide(f[0], f[1], f[2]);
            if (d.caging != two) {
              ++t.disagree;
              ADD_FAILURE() << "G_δ " << d.caging << " (" << d.reason << ") vs two-finger " << two << ": a " << a.x
                            << " " << a.y << " b " << b.x << " " << b.y;
            }
          }
          ++t.compared;
          t.caging += two;
          t.on_boundary += (P.locate(a) == 0) + (P.locate(b) == 0);
        }
  std::cerr << t.compared << " hands (" << t.caging << " two-finger caging), " << t.on_boundary
            << " fingers on ∂P, disagreements " << t.disagree << "\n";
  EXPECT_GT(t.compared, 150);
  EXPECT_GT(t.caging, 0);
  EXPECT_GT(t.on_boundary, 0);
}

namespace {

Point2 scaled(Point2 p, int e) { return {std::ldexp(p.x, e), std::ldexp(p.y, e)}; }

// The boundary point of a polygon star-shaped around the origin in direction phi, pushed out
// along the ray by `out` (same construction as test_connectivity_graph.cpp), snapped to 2^-20.
Point2 ray_point(const Polygon& P, double phi, double out) {
  const Point2 p = test::star_ray_point(P, phi, out);
  const double k = 1 << 20;
  return {std::round(p.x * k) / k, std::round(p.y * k) / k};
}

// Verdicts of a scene and of the scene scaled exactly by 2^e.
void scaling_check(int e, int& compared, int& caging, int& mismatches) {
  std::mt19937_64 rng(test::test_seed(77));
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), jit(-0.4, 0.4), out(0.0, 0.03);
  for (int k = 0; k < 3; ++k) {
    std::vector<Point2> v;
    {
      const Polygon R = test::random_star_polygon(rng, 7 + 2 * k, 0.3, 1.0);
      for (std::size_t i = 0; i < R.size(); ++i) {
        const double s = 1 << 16;
        v.push_back({std::round(R.vertex(i).x * s) / s, std::round(R.vertex(i).y * s) / s});
      }
    }
    const Polygon P = poly(v);
    std::vector<Point2> vs;
    for (const Point2& p : v) vs.push_back(scaled(p, e));
    const Polygon Ps = poly(vs);
    ConnectivityGraph g(P), gs(Ps);
    for (int j = 0; j < 8; ++j) {
      const double phi = ang(rng);
      std::array<Point2, 3> f;
      for (int i = 0; i < 3; ++i) f[i] = ray_point(P, phi + 2 * M_PI * i / 3 + jit(rng), out(rng));
      if (P.locate(f[0]) < 0 || P.locate(f[1]) < 0 || P.locate(f[2]) < 0) continue;
      const auto d = g.decide(f[0], f[1], f[2]);
      const auto ds = gs.decide(scaled(f[0], e), scaled(f[1], e), scaled(f[2], e));
      ++compared;
      caging += d.caging;
      if (d.caging != ds.caging) {
        ++mismatches;
        ADD_FAILURE() << "scale 2^" << e << ": " << d.caging << " (" << d.reason << ") vs " << ds.caging << " ("
                      << ds.reason << "), pruned " << d.stats.facets_pruned << " / " << ds.stats.facets_pruned;
      }
    }
  }
}

}  // namespace

// Moderate exponents: the interval filter overflows / underflows (C² ~ |x|⁸) and the exact path
// decides; the verdict must not change.
TEST(ConnectivityReview, ExactScalingByModeratePowersOfTwoKeepsVerdicts) {
  for (int e : {100, -100}) {
    int compared = 0, caging = 0, mismatches = 0;
    scaling_check(e, compared, caging, mismatches);
    std::cerr << "2^" << e << ": " << compared << " placements (" << caging << " caging), mismatches " << mismatches
              << "\n";
    EXPECT_GT(compared, 10);
    EXPECT_GT(caging, 0);
  }
}

// Was a real bug (fixed: hypot, and a 1e60 magnitude limit): the conservative pruning in connectivity_graph.cpp
// (box_min_dist / box_max_dist) squares double differences. From coordinates of about 2^512
// (1.3e154) on the square overflows to +inf, box_min_dist becomes +inf > |f_i f_j| and feasible
// facets are pruned; the cut edges of G_δ make non-caging placements "caging" (measured: no
// mismatch up to 2^511, 11 of 24 at 2^513, 13 of 24 at 2^520). The tiny end (2^-545) agrees:
// the box margin is at least 2, so the cells reaching the box are large and no square underflows
// to a wrong prune there. `cagekit query` is not affected: PlacementDecider first builds the
// two-finger structure, which rejects coordinates above 1e60; ConnectivityGraph used on its own
// (the public class) is.
TEST(ConnectivityReview, ExactScalingByExtremePowersOfTwoKeepsVerdicts) {
  // Beyond 1e60 (and below a diagonal of 1e-30: at 2^-150 the start arc was lost) the graph refuses with a clear error (the fix for the overflow found here).
  {
    int compared = 0, caging = 0, mismatches = 0;
    EXPECT_THROW(scaling_check(520, compared, caging, mismatches), cagekit::InputError);
    EXPECT_THROW(scaling_check(-545, compared, caging, mismatches), cagekit::InputError);
    EXPECT_THROW(scaling_check(-150, compared, caging, mismatches), cagekit::InputError);
  }
  for (int e : {150}) {
    int compared = 0, caging = 0, mismatches = 0;
    scaling_check(e, compared, caging, mismatches);
    std::cerr << "2^" << e << ": " << compared << " placements (" << caging << " caging), mismatches " << mismatches
              << "\n";
    EXPECT_EQ(mismatches, 0);
  }
}

namespace {
using Map = Point2 (*)(Point2);
Point2 quarter(Point2 p) { return {-p.y, p.x}; }
Point2 half(Point2 p) { return {-p.x, -p.y}; }
Point2 mirror(Point2 p) { return {-p.x, p.y}; }
Point2 quarter_mirror(Point2 p) { return {p.y, p.x}; }
}  // namespace

// A quarter turn makes every vertical wall horizontal: the decomposition, its walls, the cells a
// finger on a wall is located in and the facets glued are all different, the verdict must not be.
// Degenerate scenes (axis-parallel parts, fingers on a quarter-integer grid: on walls, on ∂P, at
// vertices, hands exactly as wide as a slot), three distinct fingers, all six orders.
TEST(ConnectivityReview, DegenerateScenesInvariantUnderQuarterTurnsMirrorsAndPermutations) {
  std::mt19937_64 rng(test::test_seed(53));
  const std::vector<Map> maps = {quarter, half, mirror, quarter_mirror};
  int total = 0, caging = 0;
  three_finger::ConnectivityOptions exact_only;
  exact_only.interval_filter = false;
  std::size_t fallbacks = 0;
  for (const Polygon& P : degenerate_polygons()) {
    ConnectivityGraph g(P), ge(P, exact_only);
    std::vector<Polygon> mp;
    for (Map m : maps) {
      std::vector<Point2> v;
      for (std::size_t i = 0; i < P.size(); ++i) v.push_back(m(P.vertex(i)));
      if (m == mirror || m == quarter_mirror) std::reverse(v.begin(), v.end());
      mp.push_back(poly(v));
    }
    std::vector<ConnectivityGraph> gm;
    for (const Polygon& Q : mp) gm.emplace_back(Q);
    const BoundingBox& bb = P.bbox();
    std::uniform_int_distribution<int> gx(static_cast<int>(4 * bb.xmin) - 2, static_cast<int>(4 * bb.xmax) + 2);
    std::uniform_int_distribution<int> gy(static_cast<int>(4 * bb.ymin) - 2, static_cast<int>(4 * bb.ymax) + 2);
    // Random grid hands, plus the hands of fingers at three distinct vertices of P.
    std::vector<std::array<Point2, 3>> hands;
    for (int k = 0; k < 40; ++k) {
      std::array<Point2, 3> f;
      for (auto& p : f) p = {gx(rng) / 4.0, gy(rng) / 4.0};
      hands.push_back(f);
    }
    // Hands of three grid points on ∂P (touching hands cage much more often).
    std::vector<Point2> on_boundary;
    for (int x = gx.min(); x <= gx.max(); ++x)
      for (int y = gy.min(); y <= gy.max(); ++y)
        if (P.locate({x / 4.0, y / 4.0}) == 0) on_boundary.push_back({x / 4.0, y / 4.0});
    std::uniform_int_distribution<std::size_t> bi(0, on_boundary.size() - 1);
    for (int k = 0; k < 60; ++k) hands.push_back({on_boundary[bi(rng)], on_boundary[bi(rng)], on_boundary[bi(rng)]});
    std::uniform_int_distribution<std::size_t> vi(0, P.size() - 1);
    for (int k = 0; k < 10; ++k) hands.push_back({P.vertex(vi(rng)), P.vertex(vi(rng)), P.vertex(vi(rng))});
    for (const auto& f : hands) {
      if (P.locate(f[0]) < 0 || P.locate(f[1]) < 0 || P.locate(f[2]) < 0) continue;
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
      const auto d0 = g.decide(f[0], f[1], f[2]);
      const bool v0 = d0.caging;
      // The all-exact search takes the same decisions, so it visits the same nodes.
      const auto de = ge.decide(f[0], f[1], f[2]);
      EXPECT_EQ(de.caging, v0) << "exact-only search";
      EXPECT_EQ(de.stats.nodes_visited, d0.stats.nodes_visited) << "exact-only search";
      fallbacks += d0.stats.exact_fallbacks;
      ++total;
      caging += v0;
      const int perm[5][3] = {{0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      for (const auto& q : perm)
        EXPECT_EQ(g.decide(f[q[0]], f[q[1]], f[q[2]]).caging, v0)
            << "permutation; fingers " << f[0].x << " " << f[0].y << " " << f[1].x << " " << f[1].y << " " << f[2].x
            << " " << f[2].y;
      for (std::size_t m = 0; m < maps.size(); ++m)
        EXPECT_EQ(gm[m].decide(maps[m](f[0]), maps[m](f[1]), maps[m](f[2])).caging, v0)
            << "map " << m << "; fingers " << f[0].x << " " << f[0].y << " " << f[1].x << " " << f[1].y << " "
            << f[2].x << " " << f[2].y;
    }
  }
  std::cerr << total << " hands (" << caging << " caging), filtered search exact fallbacks " << fallbacks << "\n";
  EXPECT_GT(total, 150);
  EXPECT_GT(caging, 5);
}

// Lemma 1 (the box): the margin exceeds the hand size D, so a finger on ∂Q puts the whole hand
// beyond bbox(P). A two-finger cage plus a third finger far away stays caging whatever the
// distance, right below and above powers of two (the box is sized by D rounded up to 2^k), in
// every direction, with one graph reused (box rebuilt for larger hands, kept for smaller ones)
// and with fresh graphs; the same hands made wider than the part never cage.
TEST(ConnectivityReview, FarThirdFingerAroundPowerOfTwoHandSizes) {
  const Polygon P = degenerate_polygons()[0];  // hourglass, waist at y = 4.5 between x = 2 and 4
  ConnectivityGraph shared(P);
  three_finger::ConnectivityOptions preset;
  preset.hand_size_bound = 4;
  ConnectivityGraph small_box(P, preset);
  const Point2 a{1, 4.5}, b{5, 4.5};
  int checked = 0;
  for (int k : {3, 4, 6, 10, 5, 20}) {
    const double p2 = std::ldexp(1.0, k);
    for (double dist : {p2 * (1 - 1e-12), p2, p2 * (1 + 1e-12), p2 - 1, p2 + 1}) {
      for (int dir = 0; dir < 8; ++dir) {
        const double ang = dir * M_PI / 4;
        const Point2 c{a.x + dist * std::cos(ang), a.y + dist * std::sin(ang)};
        if (P.locate(c) < 0) continue;
        ConnectivityGraph fresh(P);
        for (const ConnectivityGraph* g : {&shared, &small_box, &fresh}) {
          const auto d = g->decide(a, b, c);
          EXPECT_TRUE(d.caging) << "k " << k << " dist " << dist << " dir " << dir << ": " << d.reason;
          const auto w = g->decide({-1, 4.5}, {7, 4.5}, c);
          EXPECT_FALSE(w.caging) << "wide hand, k " << k << " dist " << dist << " dir " << dir << ": " << w.reason;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 150);
}

// Fingers exactly on walls of generic polygons: on the vertical line through a vertex, just above
// or below it (the wall x = v.x), or at the vertex itself. Several closed cells contain such a
// finger and the start cell is any one of them. With c = a the exact two-finger structure decides.
TEST(ConnectivityReview, FingersOnWallsOfRandomPolygonsMatchTwoFinger) {
  std::mt19937_64 rng(test::test_seed(61));
  int compared = 0, caging = 0;
  for (int k = 0; k < 5; ++k) {
    const Polygon P = k == 0 ? degenerate_polygons()[0] : test::random_star_polygon(rng, 8 + 3 * k, 0.3, 1.0);
    const auto q = two_finger::CagingQuery::build(P);
    ConnectivityGraph g(P);
    const double scale = P.bbox().diagonal();
    std::uniform_int_distribution<std::size_t> vi(0, P.size() - 1);
    std::uniform_real_distribution<double> gap(0.0, 0.3);
    std::uniform_int_distribution<int> mode(0, 2);
    auto wall_point = [&] {
      const Point2 v = P.vertex(vi(rng));
      const int m = mode(rng);
      if (m == 0) return v;
      return Point2{v.x, v.y + (m == 1 ? 1 : -1) * gap(rng) * scale};
    };
    for (int j = 0; j < 40; ++j) {
      const Point2 a = wall_point(), b = wall_point();
      if (P.locate(a) < 0 || P.locate(b) < 0 || a == b) continue;
      const bool two = q.query(a, b).caging;
      for (const auto& f : std::vector<std::array<Point2, 3>>{{a, b, a}, {b, a, b}, {a, a, b}}) {
        const auto d = g.decide(f[0], f[1], f[2]);
        EXPECT_EQ(d.caging, two) << "a " << a.x << " " << a.y << " b " << b.x << " " << b.y << ": " << d.reason;
      }
      ++compared;
      caging += two;
    }
  }
  std::cerr << compared << " hands on walls (" << caging << " two-finger caging)\n";
  EXPECT_GT(compared, 60);
}

// Was a robustness bug (fixed: exact outward box sides): the box sides are fl(pb.xmax + margin) rounded
// to nearest (then ceil), not upwards. At |x| >= 2^53 the sum can round back onto bbox(P) when
// the margin is below half an ulp: the box touches P and VerticalDecomposition::build throws
// "the box must contain the polygon in its interior" (the CLI prints "invalid: vertical
// decomposition: ..." and exits 2 on a valid query line). A wrong verdict does not follow: where
// the sum does not collapse, it rounds to at least pb.xmax + b > D (see the report).
TEST(ConnectivityReview, BoxMarginSurvivesCoordinatesBeyondTwoToThe53) {
  const double X = std::ldexp(1.0, 60);  // ulp 256
  const Polygon P = poly({{X, 0}, {X + 256, 0}, {X + 256, 10}, {X, 10}});
  ConnectivityGraph g(P);
  // Three fingers on the right edge: P slides away to the left, not caging.
  ConnectivityDecision d;
  EXPECT_NO_THROW(d = g.decide({X + 256, 5}, {X + 256, 6}, {X + 256, 7}));
  EXPECT_FALSE(d.caging);
}

// Three distinct fingers on walls (the vertical line through a vertex, just outside P) of random
// star polygons, about 120 degrees apart so that some cage: the certifier (sound, three-valued)
// must not contradict G_δ where it is decisive.
TEST(ConnectivityReview, FingersOnWallsAgreeWithCertifier) {
  std::mt19937_64 rng(test::test_seed(67));
  certify::SearchOptions so;
  so.time_limit_seconds = 0.3;
  so.max_levels = 8;
  int decisive = 0, caging = 0, unknown = 0;
  for (int k = 0; k < 4; ++k) {
    const Polygon P = test::random_star_polygon(rng, 7 + 3 * k, 0.5, 1.0);
    ConnectivityGraph g(P);
    std::uniform_real_distribution<double> gap(0.0, 0.04), ang(0, 2 * M_PI);
    // The vertex nearest to direction phi, and a wall point just above or below it outside P.
    auto wall_point = [&](double phi) {
      std::size_t best = 0;
      double bd = -2;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const Point2 v = P.vertex(i);
        const double c = (v.x * std::cos(phi) + v.y * std::sin(phi)) / std::hypot(v.x, v.y);
        if (c > bd) bd = c, best = i;
      }
      const Point2 v = P.vertex(best);
      const double gp = gap(rng);
      for (double s : {1.0, -1.0})
        if (P.locate({v.x, v.y + s * gp}) >= 0) return Point2{v.x, v.y + s * gp};
      return v;
    };
    for (int j = 0; j < 8; ++j) {
      const double phi = ang(rng);
      const std::array<Point2, 3> f{wall_point(phi), wall_point(phi + 2.1), wall_point(phi + 4.2)};
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
      const auto d = g.decide(f[0], f[1], f[2]);
      const auto r = certify::certify_cage(P, {f[0], f[1], f[2]}, 0.0, so);
      if (r.verdict == certify::CageVerdict::unknown) {
        ++unknown;
        continue;
      }
      ++decisive;
      const bool c = r.verdict == certify::CageVerdict::caging;
      caging += c;
      EXPECT_EQ(d.caging, c) << "graph: " << d.reason << "; certifier: " << r.reason << "; fingers " << f[0].x << " "
                             << f[0].y << " " << f[1].x << " " << f[1].y << " " << f[2].x << " " << f[2].y;
    }
  }
  std::cerr << decisive << " decisive (" << caging << " caging), " << unknown << " unknown\n";
  EXPECT_GT(decisive, 5);
}
