// SPDX-License-Identifier: GPL-3.0-or-later
// Two point-finger caging (thesis chapter 3): hand-made cages with known critical distances,
// exact ties, convex polygons, degenerate input, symmetries, the CLI.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::two_finger;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// An "H" lying on its side: two heads joined by a waist of thickness 2 (vertical edges, equal x).
std::vector<Point2> h_vertices() {
  return {{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}};
}
// A flat cavity [2,18]x[2,4] with a neck [9,11]x[4,6] in a 20x6 block.
std::vector<Point2> flat_vertices() {
  return {{0, 0}, {20, 0}, {20, 6}, {11, 6}, {11, 4}, {18, 4}, {18, 2}, {2, 2}, {2, 4}, {9, 4}, {9, 6}, {0, 6}};
}

QueryResult ask(const CagingQuery& q, Point2 a, Point2 b) {
  QueryOptions o;
  o.exact_values = true;
  return q.query(a, b, o);
}

Exact ex(const std::string& s) { return Exact(s); }

std::vector<Point2> random_free_points(const Polygon& p, std::mt19937_64& rng, int count) {
  const auto& b = p.bbox();
  const double m = 0.3 * b.diagonal();
  std::uniform_real_distribution<double> ux(b.xmin - m, b.xmax + m), uy(b.ymin - m, b.ymax + m);
  std::vector<Point2> out;
  while (static_cast<int>(out.size()) < count) {
    Point2 q{ux(rng), uy(rng)};
    if (p.locate(q) >= 0) out.push_back(q);
  }
  // Add boundary points (vertices and edge midpoints): fingers touching the part.
  for (std::size_t i = 0; i < p.size() && static_cast<int>(out.size()) < 2 * count; ++i) {
    out.push_back(p.vertex(i));
    const Point2 mid{(p.vertex(i).x + p.vertex(i + 1).x) / 2, (p.vertex(i).y + p.vertex(i + 1).y) / 2};
    if (p.locate(mid) >= 0) out.push_back(mid);
  }
  return out;
}

}  // namespace

TEST(TwoFinger, SqueezingCageAtAWaist) {
  const auto q = CagingQuery::build(poly(h_vertices()));
  auto r = ask(q, {5, 4}, {5, 6});
  EXPECT_TRUE(r.caging);
  EXPECT_EQ(r.kind, CageKind::squeezing);
  EXPECT_EQ(ex(r.critical_max_distance.squared), Exact(45));  // around a head: (3,0)-(6,6)
  r = ask(q, {5, 3}, {5, 7});
  EXPECT_EQ(r.kind, CageKind::squeezing);
  // Fingers on both ends: not caging.
  EXPECT_FALSE(ask(q, {5, -1}, {5, 11}).caging);
  EXPECT_FALSE(ask(q, {-1, 5}, {11, 5}).caging);
}

TEST(TwoFinger, StretchingCageInACavity) {
  const auto q = CagingQuery::build(poly(flat_vertices()));
  auto r = ask(q, {2, 3}, {18, 3});
  EXPECT_TRUE(r.caging);
  EXPECT_EQ(r.kind, CageKind::stretching);
  // The bottleneck: one finger at the neck corner (9,4), the other at the far corner (18,2).
  EXPECT_EQ(ex(r.critical_min_distance.squared), Exact(85));
  EXPECT_TRUE(ask(q, {5, 3}, {15, 3}).caging);
  EXPECT_FALSE(ask(q, {6, 3}, {14, 3}).caging);  // 8 < sqrt(85)
}

TEST(TwoFinger, ExactTiesAreNotCaging) {
  // Stretching: at exactly the critical minimum distance the component reaches far apart.
  const auto f = CagingQuery::build(poly(flat_vertices()));
  EXPECT_FALSE(ask(f, {9, 4}, {18, 2}).caging);
  EXPECT_TRUE(ask(f, {8.9, 4}, {18, 2}).caging);
  EXPECT_TRUE(ask(f, {9, 4}, {18, 2.5}).caging == false);  // closer than sqrt(85)
  // Squeezing: at exactly the critical maximum distance the component reaches coincidence.
  const auto h = CagingQuery::build(poly(h_vertices()));
  EXPECT_FALSE(ask(h, {3, 0}, {6, 6}).caging);
  EXPECT_TRUE(ask(h, {3, 0.015625}, {6, 6}).caging);
  EXPECT_EQ(ask(h, {3, 0.015625}, {6, 6}).kind, CageKind::squeezing);
}

TEST(TwoFinger, StepAlongTheFingerLineSwitchesAtTheCriticalDistance) {
  const auto h = CagingQuery::build(poly(h_vertices()));
  // a fixed at (3, 2) on the notch wall, b on the waist top at (x, 6): caging iff |ab| < sqrt(45)
  // as long as the pair stays in the caged component.
  for (double x = 3; x <= 7; x += 0.25) {
    const Point2 a{3, 2}, b{x, 6};
    const Exact d2 = squared_distance(a, b);
    EXPECT_EQ(ask(h, a, b).caging, d2 < 45) << x;
  }
}

TEST(TwoFinger, ConvexPolygonsHaveNoCages) {
  std::mt19937_64 rng(test::test_seed(3));
  for (int k = 0; k < 8; ++k) {
    const Polygon p = test::random_convex_polygon(rng, 3 + 2 * k);
    TwoFingerOptions full;
    full.convex_fast_path = false;
    full.extremal_fast_path = false;
    const auto s = caging_set(p, full);
    EXPECT_FALSE(s.cageable);
    const auto q = CagingQuery::build(p, full);
    const auto fast = CagingQuery::build(p);
    EXPECT_TRUE(fast.stats().fast_path);
    const auto pts = random_free_points(p, rng, 20);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const auto r = ask(q, pts[i], pts[i + 1]);
      const auto rf = ask(fast, pts[i], pts[i + 1]);
      EXPECT_FALSE(r.caging);
      // Not caging: both bottleneck values equal |ab| (in both structures).
      EXPECT_EQ(ex(r.critical_max_distance.squared), squared_distance(pts[i], pts[i + 1]));
      EXPECT_EQ(ex(r.critical_min_distance.squared), squared_distance(pts[i], pts[i + 1]));
      EXPECT_EQ(rf.critical_max_distance.squared, r.critical_max_distance.squared);
    }
  }
}

TEST(TwoFinger, CollinearVerticesDoNotChangeAnswers) {
  auto v = h_vertices();
  std::vector<Point2> w;
  for (std::size_t i = 0; i < v.size(); ++i) {
    w.push_back(v[i]);
    const Point2& n = v[(i + 1) % v.size()];
    w.push_back({(v[i].x + n.x) / 2, (v[i].y + n.y) / 2});
  }
  const auto q1 = CagingQuery::build(poly(v));
  const auto q2 = CagingQuery::build(poly(w));
  std::mt19937_64 rng(5);
  const auto pts = random_free_points(poly(v), rng, 60);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto r1 = ask(q1, pts[i], pts[i + 1]);
    const auto r2 = ask(q2, pts[i], pts[i + 1]);
    EXPECT_EQ(r1.kind, r2.kind);
    EXPECT_EQ(r1.critical_max_distance.squared, r2.critical_max_distance.squared);
    EXPECT_EQ(r1.critical_min_distance.squared, r2.critical_min_distance.squared);
  }
}

TEST(TwoFinger, SymmetriesAndFingerSwap) {
  std::mt19937_64 rng(test::test_seed(17));
  using Map = Point2 (*)(Point2);
  const std::vector<std::pair<Map, int>> maps = {
      {[](Point2 p) { return Point2{-p.y, p.x}; }, 1},          // rotate 90 degrees
      {[](Point2 p) { return Point2{-p.x, p.y}; }, 1},          // mirror
      {[](Point2 p) { return Point2{p.x + 17, p.y - 5}; }, 1},  // translate (exact on these inputs)
      {[](Point2 p) { return Point2{2 * p.x, 2 * p.y}; }, 4},   // scale by 2
  };
  std::vector<Polygon> polys = {poly(h_vertices()), poly(flat_vertices())};
  for (int k = 0; k < 3; ++k) {
    // Star polygon with coordinates on a 1/64 grid so that translation is exact.
    Polygon s = test::random_star_polygon(rng, 9 + 4 * k);
    std::vector<Point2> g;
    for (const auto& p : s.vertices()) g.push_back({std::round(p.x * 64) / 64, std::round(p.y * 64) / 64});
    try {
      polys.push_back(poly(g));
    } catch (const InputError&) {
    }
  }
  for (const Polygon& p : polys) {
    const auto q = CagingQuery::build(p);
    auto pts = random_free_points(p, rng, 30);
    for (auto& x : pts) x = {std::round(x.x * 64) / 64, std::round(x.y * 64) / 64};
    std::vector<Point2> free_pts;
    for (const auto& x : pts)
      if (p.locate(x) >= 0) free_pts.push_back(x);
    for (const auto& [f, factor] : maps) {
      std::vector<Point2> tv;
      for (const auto& v : p.vertices()) tv.push_back(f(v));
      const auto tq = CagingQuery::build(poly(tv));
      for (std::size_t i = 0; i + 1 < free_pts.size(); ++i) {
        const auto r = ask(q, free_pts[i], free_pts[i + 1]);
        const auto t = ask(tq, f(free_pts[i]), f(free_pts[i + 1]));
        ASSERT_EQ(r.kind, t.kind) << i;
        EXPECT_EQ(ex(r.critical_max_distance.squared) * factor, ex(t.critical_max_distance.squared));
        EXPECT_EQ(ex(r.critical_min_distance.squared) * factor, ex(t.critical_min_distance.squared));
        const auto sw = ask(q, free_pts[i + 1], free_pts[i]);
        EXPECT_EQ(sw.kind, r.kind);
        EXPECT_EQ(sw.critical_max_distance.squared, r.critical_max_distance.squared);
      }
    }
  }
}

TEST(TwoFinger, CagingSetReportsAndSummaries) {
  const auto h = caging_set(poly(h_vertices()));
  EXPECT_TRUE(h.cageable);
  EXPECT_GT(h.squeezing_nodes, 0u);
  const auto f = caging_set(poly(flat_vertices()));
  EXPECT_GT(f.stretching_nodes, 0u);
  for (const auto& r : f.stretching) EXPECT_LT(r.critical, r.own);
  for (const auto& r : h.squeezing) EXPECT_GT(r.critical, r.own);
}

TEST(TwoFinger, RejectsBadFingersAndDiskFingers) {
  const Polygon p = poly(h_vertices());
  const auto q = CagingQuery::build(p);
  EXPECT_THROW(q.query({1, 1}, {20, 20}), InputError);
  TwoFingerOptions o;
  o.radius_a = o.radius_b = 0.5;
  try {
    CagingQuery::build(p, o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), InputErrorCode::unsupported);
  }
}

TEST(TwoFingerCli, QueryLinesAndJson) {
  const std::string file = test::temp_file(polygon_to_json(poly(flat_vertices())));
  auto r = test::run_cli({"query", file}, "2 3 18 3\n# comment\n\n6 3 14 3\n1 1 3 3\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "caging\nnot-caging\ninvalid: finger a penetrates the polygon\n");
  r = test::run_cli({"query", file, "--json"}, "2 3 18 3\n");
  EXPECT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["verdict"], "caging");
  EXPECT_EQ(j["kind"], "stretching");
  EXPECT_NEAR(j["critical_min_distance"].get<double>(), std::sqrt(85.0), 1e-12);
  // Three-finger lines: a caging pair makes the triple caging (decided exactly).
  r = test::run_cli({"query", file}, "2 3 18 3\n2 3 18 3 10 -1\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "caging\ncaging\n");
  r = test::run_cli({"two-finger", file, "--json"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(nlohmann::json::parse(r.out)["cageable"].get<bool>());
}

TEST(TwoFinger, FilteredQueryAgreesWithExactQuery) {
  std::mt19937_64 rng(test::test_seed(23));
  std::vector<Polygon> polys = {poly(h_vertices()), poly(flat_vertices())};
  for (int k = 0; k < 4; ++k) polys.push_back(test::random_star_polygon(rng, 12 + 6 * k));
  for (const auto& f : test::shape_files("glyphs", 20, 60)) {
    if (polys.size() > 10) break;
    polys.push_back(test::load_shape("glyphs", f));
  }
  for (const Polygon& p : polys) {
    const auto q = CagingQuery::build(p);
    const auto pts = random_free_points(p, rng, 80);
    QueryOptions exact;
    exact.exact_only = true;
    exact.exact_values = true;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const auto r = ask(q, pts[i], pts[i + 1]);
      const auto e = q.query(pts[i], pts[i + 1], exact);
      ASSERT_EQ(r.kind, e.kind);
      EXPECT_EQ(r.critical_max_distance.squared, e.critical_max_distance.squared);
      EXPECT_EQ(r.critical_min_distance.squared, e.critical_min_distance.squared);
    }
  }
}
