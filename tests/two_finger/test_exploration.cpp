// SPDX-License-Identifier: GPL-3.0-or-later
// The output-sensitive stretching sweep (local exploration of the components born without a
// target, docs/two-finger.md) against the sweep over all O(n^2) events: identical stretching
// reports and identical exact query answers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cagekit/two_finger/caging.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::two_finger;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

std::vector<std::pair<Point2, Point2>> placements(const Polygon& p, const CagingQuery& q, std::mt19937_64& rng) {
  const auto& bb = p.bbox();
  const double m = 0.2 * bb.diagonal();
  std::uniform_real_distribution<double> ux(bb.xmin - m, bb.xmax + m), uy(bb.ymin - m, bb.ymax + m);
  std::uniform_int_distribution<std::size_t> uv(0, p.size() - 1);
  std::vector<Point2> pts;
  while (pts.size() < 120) {
    const Point2 x{ux(rng), uy(rng)};
    if (p.locate(x) >= 0) pts.push_back(x);
  }
  std::vector<std::pair<Point2, Point2>> out;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) out.push_back({pts[k], pts[k + 1]});
  for (int k = 0; k < 60; ++k) out.push_back({p.vertex(uv(rng)), p.vertex(uv(rng))});
  // Fingers at reported stretching vertex pairs and stepped along their line (inside and
  // outside the caging range).
  const auto rep = q.stretching_report();
  for (std::size_t k = 0; k < rep.size(); k += 1 + rep.size() / 40) {
    const Point2 a = q.vertex_point(rep[k].first), b = q.vertex_point(rep[k].second);
    for (double t : {0.0, 0.01, 0.2}) {
      const Point2 a2{a.x + t * (a.x - b.x), a.y + t * (a.y - b.y)}, b2{b.x + t * (b.x - a.x), b.y + t * (b.y - a.y)};
      if (p.locate(a2) >= 0 && p.locate(b2) >= 0) out.push_back({a2, b2});
    }
  }
  return out;
}

}  // namespace

TEST(TwoFingerExploration, SameReportsAndAnswersAsTheFullStretchingSweep) {
  std::mt19937_64 rng(test::test_seed(43));
  std::vector<std::pair<std::string, Polygon>> polys;
  polys.push_back({"H", poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}})});
  polys.push_back({"flat cavity", poly({{0, 0}, {20, 0}, {20, 6}, {11, 6}, {11, 4}, {18, 4}, {18, 2}, {2, 2}, {2, 4}, {9, 4}, {9, 6}, {0, 6}})});
  for (int k = 0; k < 8; ++k) polys.push_back({"star " + std::to_string(k), test::random_star_polygon(rng, 10 + 4 * k, 0.2, 1.0)});
  for (const auto& f : test::shape_files("glyphs", 30, 160)) {
    if (polys.size() >= 24) break;
    polys.push_back({f, test::load_shape("glyphs", f)});
  }
  for (const char* f : {"italy_ITA_n200.json", "japan_JPN_n200.json", "norway_NOR_n197.json"})
    polys.push_back({f, test::load_shape("countries", f)});
  TwoFingerOptions full;
  full.stretching_exploration = false;
  QueryOptions ex;
  ex.exact_values = true;
  std::size_t reported = 0, caging = 0, explored = 0, nodes = 0;
  for (const auto& [name, p] : polys) {
    const auto a = CagingQuery::build(p), b = CagingQuery::build(p, full);
    const auto ra = a.stretching_report(), rb = b.stretching_report();
    ASSERT_EQ(ra.size(), rb.size()) << name;
    for (std::size_t k = 0; k < ra.size(); ++k) {
      ASSERT_EQ(ra[k].first, rb[k].first) << name;
      ASSERT_EQ(ra[k].second, rb[k].second) << name;
      EXPECT_NEAR(ra[k].critical, rb[k].critical, 1e-12 * (1 + rb[k].critical)) << name;
    }
    EXPECT_EQ(a.squeezing_report().size(), b.squeezing_report().size()) << name;
    for (const auto& [x, y] : placements(p, b, rng)) {
      const auto r1 = a.query(x, y, ex), r2 = b.query(x, y, ex);
      ASSERT_EQ(r1.kind, r2.kind) << name;
      ASSERT_EQ(r1.critical_min_distance.squared, r2.critical_min_distance.squared) << name;
      ASSERT_EQ(r1.critical_max_distance.squared, r2.critical_max_distance.squared) << name;
      caging += r1.kind == CageKind::stretching || r1.kind == CageKind::both;
    }
    reported += ra.size();
    explored += a.stats().stretching_explored;
    nodes += a.stats().stretching_nodes;
  }
  EXPECT_GT(reported, 100u);
  EXPECT_GT(caging, 50u);
  EXPECT_LT(explored, nodes / 4);  // the exploration touches a small part of the vertex pairs
}
