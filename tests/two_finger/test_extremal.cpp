// SPDX-License-Identifier: GPL-3.0-or-later
// Chapter 4 shortcuts and the fast near-tie ordering, each checked against the full
// structure: the minimum/maximum grasp scan (a sweep is skipped only when no cage of that kind
// can exist) and the error-free tie keys (same structure as rational tie breaking).
#include <gtest/gtest.h>

#include <random>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/extremal_grasps.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::two_finger;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

std::vector<Point2> free_points(const Polygon& p, std::mt19937_64& rng, int count) {
  const auto& b = p.bbox();
  const double m = 0.2 * b.diagonal();
  std::uniform_real_distribution<double> ux(b.xmin - m, b.xmax + m), uy(b.ymin - m, b.ymax + m);
  std::vector<Point2> out;
  while (static_cast<int>(out.size()) < count) {
    const Point2 q{ux(rng), uy(rng)};
    if (p.locate(q) >= 0) out.push_back(q);
  }
  for (std::size_t i = 0; i < p.size(); i += 3) out.push_back(p.vertex(i));  // fingers touching P
  return out;
}

TwoFingerOptions full_options() {
  TwoFingerOptions o;
  o.extremal_fast_path = false;
  o.convex_fast_path = false;
  return o;
}

// Same verdicts and exact critical distances on consecutive pairs of points (and the swap).
void expect_same_answers(const CagingQuery& a, const CagingQuery& b, const std::vector<Point2>& pts,
                         const std::string& what) {
  QueryOptions o;
  o.exact_values = true;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto ra = a.query(pts[i], pts[i + 1], o);
    const auto rb = b.query(pts[i], pts[i + 1], o);
    ASSERT_EQ(ra.kind, rb.kind) << what << " pair " << i;
    ASSERT_EQ(ra.critical_max_distance.squared, rb.critical_max_distance.squared) << what << " pair " << i;
    ASSERT_EQ(ra.critical_min_distance.squared, rb.critical_min_distance.squared) << what << " pair " << i;
  }
}

// A triangle with a shallow dent in its base (thesis Figure 4.1's kind: not convex, yet no
// two-finger cage): one reflex corner whose normal cone points at the apex, a convex corner.
std::vector<Point2> dented_triangle() { return {{0, 0}, {5, 0.25}, {10, 0}, {5, 9}}; }

// Parallel edges (bottom and top are antiparallel) whose projections do not overlap, plus a
// dent: Lemma 3.2.6 does not apply (parallel edges), the scan still proves "no cage".
std::vector<Point2> skewed_with_parallel_edges() {
  return {{0, 0}, {5, 0}, {12.5, 0.7}, {20, 1}, {10, 1}};
}

}  // namespace

TEST(TwoFingerExtremal, DentedTriangleHasNoCageAndNoStructure) {
  const Polygon p = poly(dented_triangle());
  ASSERT_FALSE(p.is_convex());
  const auto scan = scan_extremal_grasps(p);
  EXPECT_EQ(scan.reflex_corners, 1u);
  EXPECT_FALSE(scan.minimum_candidate);
  EXPECT_FALSE(scan.maximum_candidate);
  const auto fast = CagingQuery::build(p);
  EXPECT_EQ(fast.stats().path, BuildPath::no_extremal_grasp);
  EXPECT_TRUE(fast.stats().fast_path);
  const auto full = CagingQuery::build(p, full_options());
  EXPECT_EQ(full.stats().path, BuildPath::full);
  EXPECT_TRUE(full.squeezing_report().empty());
  EXPECT_TRUE(full.stretching_report().empty());
  std::mt19937_64 rng(test::test_seed(101));
  expect_same_answers(fast, full, free_points(p, rng, 120), "dented triangle");
  EXPECT_FALSE(caging_set(p).cageable);
}

TEST(TwoFingerExtremal, ParallelEdgesWithoutFacingOverlapStillProveNoCage) {
  const Polygon p = poly(skewed_with_parallel_edges());
  ASSERT_FALSE(p.is_convex());
  const auto scan = scan_extremal_grasps(p);
  EXPECT_FALSE(scan.minimum_candidate) << scan.minimum_witness;
  EXPECT_FALSE(scan.maximum_candidate) << scan.maximum_witness;
  const auto full = CagingQuery::build(p, full_options());
  EXPECT_TRUE(full.squeezing_report().empty());
  EXPECT_TRUE(full.stretching_report().empty());
  std::mt19937_64 rng(test::test_seed(102));
  expect_same_answers(CagingQuery::build(p), full, free_points(p, rng, 120), "skewed");
}

TEST(TwoFingerExtremal, FacingAntiparallelSidesAreMinimumCandidates) {
  // A rectangle (convex fast path off): only the side-side family is a local minimum. The scan
  // must see it (so nothing is skipped); the full structure then reports no cage anyway.
  const Polygon r = poly({{0, 0}, {8, 0}, {8, 2}, {0, 2}});
  const auto scan = scan_extremal_grasps(r);
  EXPECT_TRUE(scan.minimum_candidate);
  EXPECT_EQ(scan.minimum_witness.rfind("side", 0), 0u) << scan.minimum_witness;
  EXPECT_FALSE(scan.maximum_candidate);
  TwoFingerOptions o;
  o.convex_fast_path = false;
  const auto q = CagingQuery::build(r, o);
  EXPECT_EQ(q.stats().path, BuildPath::squeezing_only);
  EXPECT_TRUE(q.squeezing_report().empty());
  // An H: squeezing cages at the waist; its stretching candidates decide the rest.
  const Polygon h = poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}});
  EXPECT_TRUE(scan_extremal_grasps(h).minimum_candidate);
}

// Every shortcut against the full structure on shared shapes and random polygons: the same
// answers everywhere, and a skipped sweep's kind is absent from the full structure's report.
TEST(TwoFingerExtremal, ShortcutsAgreeWithTheFullStructure) {
  std::mt19937_64 rng(test::test_seed(103));
  std::vector<std::pair<std::string, Polygon>> polys = {{"dented", poly(dented_triangle())},
                                                        {"skewed", poly(skewed_with_parallel_edges())}};
  for (int k = 0; k < 10; ++k) polys.push_back({"star" + std::to_string(k), test::random_star_polygon(rng, 6 + 3 * k, 0.2, 1.0)});
  int taken = 0;
  for (const auto& f : test::shape_files("glyphs", 6, 90)) {
    if (taken >= 36) break;
    ++taken;
    polys.push_back({f, test::load_shape("glyphs", f)});
  }
  int skipped_sq = 0, skipped_st = 0, nothing = 0;
  for (const auto& [name, p] : polys) {
    const auto fast = CagingQuery::build(p);
    const auto full = CagingQuery::build(p, full_options());
    const auto scan = scan_extremal_grasps(p);
    if (!scan.minimum_candidate) {
      ++skipped_sq;
      EXPECT_TRUE(full.squeezing_report().empty()) << name;
    }
    if (!scan.maximum_candidate) {
      ++skipped_st;
      EXPECT_TRUE(full.stretching_report().empty()) << name;
    }
    if (!scan.minimum_candidate && !scan.maximum_candidate) ++nothing;
    expect_same_answers(fast, full, free_points(p, rng, 60), name);
  }
  // The suite exercises the shortcuts (logged so a change in the shape set is visible).
  std::printf("[ polygons %zu: no minimum candidate %d, no maximum candidate %d, neither %d ]\n", polys.size(),
              skipped_sq, skipped_st, nothing);
  EXPECT_GT(skipped_st, 5);
  EXPECT_GE(nothing, 2);
}

// The error-free tie keys (ordinate ranks, TwoSum keys) give the same structure as rational
// tie breaking: countries have decimal coordinates on a grid, hence many exact ties.
TEST(TwoFingerExtremal, ErrorFreeTieKeysMatchRationalTieBreaking) {
  std::mt19937_64 rng(test::test_seed(104));
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const char* f : {"italy_ITA_n200.json", "norway_NOR_n197.json", "croatia_HRV_n201.json"})
    polys.push_back({f, test::load_shape("countries", f)});
  for (const auto& f : test::shape_files("glyphs", 40, 80)) {
    if (polys.size() >= 6) break;
    polys.push_back({f, test::load_shape("glyphs", f)});
  }
  for (const auto& [name, p] : polys) {
    TwoFingerOptions slow;
    slow.filtered_ties = false;
    const auto a = CagingQuery::build(p);
    const auto b = CagingQuery::build(p, slow);
    EXPECT_GT(a.stats().keyed_resolutions + a.stats().exact_resolutions, 0u) << name;
    expect_same_answers(a, b, free_points(p, rng, 150), name);
    const auto ra = a.squeezing_report(), rb = b.squeezing_report();
    ASSERT_EQ(ra.size(), rb.size()) << name;
    for (std::size_t k = 0; k < ra.size(); ++k) {
      EXPECT_EQ(ra[k].first, rb[k].first);
      EXPECT_EQ(ra[k].second, rb[k].second);
      EXPECT_EQ(ra[k].critical, rb[k].critical);
    }
    EXPECT_EQ(a.stretching_report().size(), b.stretching_report().size()) << name;
  }
}
