// SPDX-License-Identifier: GPL-3.0-or-later
// C(a, b): the exact arrangement of E_P(a, b) ∪ ∂P and its labels (thesis 5.2-5.3).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "support/test_support.hpp"

// (LeakSanitizer suppressions for CGAL's process-wide caches: src/three_finger/arrangement_cgal.cpp.)

namespace cagekit::three_finger {
namespace {

Polygon triangle() { return Polygon::from_vertices({{0, 0}, {4, 0}, {0, 3}}); }

PlacementOptions quick() {
  PlacementOptions o;
  o.time_limit_seconds = 3;  // faces thinner than the search resolution stay undecided
  return o;
}

struct Fixture {
  Polygon P = triangle();
  Point2 a{2, -0.05}, b{-0.05, 1.5};
  PlacementDecider decider{P, quick()};
  PlacementOracle oracle = [this](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
};

double dist_to_polyline(const Point2& p, const std::vector<Point2>& pl) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
    const Point2 &u = pl[i], &v = pl[i + 1];
    const double dx = v.x - u.x, dy = v.y - u.y, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p.x - u.x) * dx + (p.y - u.y) * dy) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - u.x - t * dx, p.y - u.y - t * dy));
  }
  return best;
}

TEST(CagingSet, TriangleLabelsAgreeAtSecondPointAndKLiesOnCurves) {
  Fixture fx;
  // Default (clipped arcs: fewer faces) and without clipping (the earlier arrangement).
  for (const bool clip : {true, false}) {
  SCOPED_TRACE(clip ? "clipped" : "not clipped");
  CagingSetOptions with_second;
  with_second.second_interior_points = true;
  with_second.clip_pieces = clip;
  const CagingSet cs = caging_set(fx.P, fx.a, fx.b, fx.oracle, with_second);
  ASSERT_FALSE(cs.base_pair_cages);
  EXPECT_GT(cs.counts.caging_faces, 0u);
  EXPECT_GT(cs.caging_curve.size(), 0u);
  EXPECT_GT(cs.caging_area, 0.1);
  EXPECT_LT(cs.caging_area, 6.0);  // far less than everything around a 6-area triangle
  std::size_t checked = 0;
  for (const CagingFace& f : cs.faces) {
    if (f.inside_polygon || !f.bounded) continue;
    // Every bounded face outside P has an exact interior point; its label is the oracle's.
    ASSERT_TRUE(f.has_interior_point);
    EXPECT_GE(fx.P.locate(f.interior_point), 1);
    if (f.label == PlacementVerdict::undecided || !f.has_second_point) continue;
    const PlacementVerdict v = fx.oracle(fx.a, fx.b, f.second_point);
    if (v == PlacementVerdict::undecided) continue;
    EXPECT_EQ(v, f.label) << "face with samples (" << f.interior_point.x << ", "
                          << f.interior_point.y << ") and (" << f.second_point.x << ", "
                          << f.second_point.y << ")";
    ++checked;
  }
  EXPECT_GT(checked, clip ? 20u : 50u);
  // No isolated caging points: every caging region has positive area.
  for (const CagingRegion& r : cs.regions)
    if (r.label == PlacementVerdict::caging) EXPECT_GT(r.area, 0);
  // K(a, b) lies on the equilibrium curves (Thm 5.2.1): every K piece is attributed to a
  // curve, and its polyline stays on that curve's polyline.
  const double diag = 5;
  for (std::size_t k : cs.caging_curve) {
    const ArrangementPiece& pc = cs.pieces[k];
    ASSERT_FALSE(pc.curves.empty()) << pc.source << " -> " << pc.target;
    EXPECT_LT(pc.polygon_edge, 0);
    const auto cpl = cs.curves[pc.curves.front()].polyline(1e-6 * diag);
    for (const Point2& q : pc.polyline) EXPECT_LT(dist_to_polyline(q, cpl), 1e-4 * diag);
    const auto& l = cs.faces[pc.face_left];
    const auto& r = cs.faces[pc.face_right];
    EXPECT_NE(l.label, r.label);
  }
  }
}

TEST(CagingSet, AreaInvariantUnderSimilarity) {
  Fixture fx;
  const CagingSet cs = caging_set(fx.P, fx.a, fx.b, fx.oracle);
  // (x, y) -> (1 - 2y, 3 + 2x): rotation by 90 degrees, scale 2, translation (exact in doubles).
  auto T = [](const Point2& p) { return Point2{1 - 2 * p.y, 3 + 2 * p.x}; };
  std::vector<Point2> vs;
  for (const Point2& v : fx.P.vertices()) vs.push_back(T(v));
  const Polygon Q = Polygon::from_vertices(vs);
  PlacementDecider dq(Q, quick());
  const CagingSet ct = caging_set(Q, T(fx.a), T(fx.b), [&](const Point2& x, const Point2& y,
                                                           const Point2& z) {
    return dq.decide(x, y, z).verdict;
  });
  EXPECT_EQ(cs.counts.supports, ct.counts.supports);
  // Faces are invariant; vertex and edge counts are not (x-monotone splitting depends on the
  // direction of the x-axis).
  EXPECT_EQ(cs.counts.faces, ct.counts.faces);
  EXPECT_EQ(cs.counts.faces_outside, ct.counts.faces_outside);
  // Areas scale by 4, up to the polylines' error and faces left undecided by the budgeted
  // search in either run: [caging, caging + undecided] intervals must overlap.
  auto undecided_area = [](const CagingSet& c) {
    double u = 0;
    for (const auto& f : c.faces)
      if (!f.inside_polygon && f.bounded && f.label == PlacementVerdict::undecided) u += f.area;
    return u;
  };
  const double lo1 = 4 * cs.caging_area, hi1 = 4 * (cs.caging_area + undecided_area(cs));
  const double lo2 = ct.caging_area, hi2 = ct.caging_area + undecided_area(ct);
  const double slack = 0.01 * lo1;
  EXPECT_LE(lo1, hi2 + slack);
  EXPECT_LE(lo2, hi1 + slack);
  EXPECT_GT(lo2, 0);
}

TEST(CagingSet, ConvexCagingSetAboveUpperBaseLineAndAboveP) {
  // Lemmas 6.2.8 / 6.2.9: with the base fingers on a horizontal line below a convex P whose
  // lower base line is above them, and the extensions of their vertically adjacent edges
  // meeting below that line, C(a, b) lies above the upper base line and vertically above P.
  // Triangle pointing down: base line y = 0 (its top edge, the longest horizontal chord); the
  // fingers' adjacent edges meet at (2, -3), below the fingers' line y = -1.52.
  const Polygon P = Polygon::from_vertices({{0, 0}, {2, -3}, {4, 0}});
  PlacementDecider d(P, quick());
  const CagingSet cs = caging_set(P, {0.97, -1.52}, {3.03, -1.52},
                                  [&](const Point2& x, const Point2& y, const Point2& z) {
                                    return d.decide(x, y, z).verdict;
                                  });
  std::size_t caging = 0;
  for (const auto& f : cs.faces) {
    if (f.inside_polygon || f.label != PlacementVerdict::caging) continue;
    ++caging;
    EXPECT_GT(f.interior_point.y, 0);
    for (const Point2& q : f.outline) {
      EXPECT_GT(q.y, -1e-9);
      EXPECT_GT(q.x, -1e-9);
      EXPECT_LT(q.x, 4 + 1e-9);
    }
  }
  // (2, 0.5) cages (a vertex-free immobilizing grasp pulled back), so C(a, b) is not empty
  // unless the budgeted search left its face undecided.
  std::size_t undecided = 0;
  for (const auto& f : cs.faces)
    if (!f.inside_polygon && f.label == PlacementVerdict::undecided) ++undecided;
  EXPECT_GT(caging + undecided, 0u);
}

TEST(CagingSet, BasePairAloneCagesGivesAllOfF) {
  // A U-shaped polygon caged by two fingers alone is not needed: an oracle that says
  // "caging" for the far third finger models it (thesis 5.3: C(a, b) = F).
  const Polygon P = triangle();
  std::size_t calls = 0;
  const CagingSet cs = caging_set(P, {10, 0}, {11, 0},
                                  [&](const Point2&, const Point2&, const Point2&) {
                                    ++calls;
                                    return PlacementVerdict::caging;
                                  });
  EXPECT_TRUE(cs.base_pair_cages);
  EXPECT_EQ(calls, 1u);
  for (const auto& f : cs.faces)
    if (!f.inside_polygon) EXPECT_EQ(f.label, PlacementVerdict::caging);
}

TEST(CagingSet, UndecidedIsNeverGuessed) {
  const Polygon P = triangle();
  const CagingSet cs = caging_set(P, {2, -0.05}, {-0.05, 1.5},
                                  [](const Point2&, const Point2&, const Point2&) {
                                    return PlacementVerdict::undecided;
                                  });
  for (const auto& f : cs.faces)
    if (!f.inside_polygon) EXPECT_EQ(f.label, PlacementVerdict::undecided);
  EXPECT_TRUE(cs.caging_curve.empty());
  EXPECT_EQ(cs.caging_area, 0);
}

TEST(CagingSet, BadFingers) {
  const Polygon P = triangle();
  EXPECT_THROW(caging_set(P, {1, 1}, {5, 5}), InputError);
  EXPECT_THROW(caging_set(P, {5, 5}, {5, 5}), InputError);
}

TEST(CagingSetCli, JsonAndSvg) {
  const std::string f = test::temp_file(R"({"vertices": [[0,0],[4,0],[0,3]]})");
  const std::string svg = test::temp_file("", ".svg");
  auto r = test::run_cli({"caging-set", f, "--base", "2", "-0.05", "-0.05", "1.5", "--budget",
                          "2", "--json", "--no-polyline", "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["caging_area"].get<double>(), 0.1);
  EXPECT_GT(j["regions"].size(), 1u);
  EXPECT_TRUE(j["timings_ms"].contains("arrangement"));
  EXPECT_GT(j["caging_curve"].size(), 0u);
  EXPECT_GT(j["counts"]["oracle_calls"].get<int>(), 1);
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("caging curve K(a,b)"), std::string::npos);
  r = test::run_cli({"caging-set", f, "--base", "1", "1", "11", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inside"), std::string::npos);
}

}  // namespace
}  // namespace cagekit::three_finger
