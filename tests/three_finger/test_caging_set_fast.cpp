// SPDX-License-Identifier: GPL-3.0-or-later
// The shared-vertical-line interior points of caging_set (docs/three-finger.md, "Faces and
// labels", step 4) against the per-face nearest-edge search (the earlier method): the
// arrangement is the same, so every face must get the same label, the caging area and K(a, b)
// must be identical, and every interior point must lie in its own face (checked exactly inside
// the arrangement code; here: inside / outside P agrees and the labels agree).
#include <gtest/gtest.h>

#include <cmath>

#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "caging_set_test_util.hpp"

namespace cagekit::three_finger {
namespace {

struct Case {
  const char* name;
  std::vector<Point2> vertices;
  Point2 a, b;
};

using test_util::star;

void compare(const Case& c) {
  SCOPED_TRACE(c.name);
  const Polygon P = Polygon::from_vertices(c.vertices);
  PlacementDecider decider(P);  // G_δ: exact, never undecided
  const PlacementOracle oracle = [&](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
  CagingSetOptions fast, reference;
  reference.shared_sample_lines = false;
  fast.second_interior_points = reference.second_interior_points = true;
  const CagingSet A = caging_set(P, c.a, c.b, oracle, fast);
  const CagingSet B = caging_set(P, c.a, c.b, oracle, reference);
  ASSERT_EQ(A.faces.size(), B.faces.size());
  ASSERT_EQ(A.pieces.size(), B.pieces.size());
  EXPECT_EQ(B.counts.sample_lines, 0u);
  EXPECT_GT(A.counts.sample_lines, 0u);
  std::size_t caging = 0;
  for (std::size_t f = 0; f < A.faces.size(); ++f) {
    const CagingFace &x = A.faces[f], &y = B.faces[f];
    ASSERT_EQ(x.inside_polygon, y.inside_polygon) << "face " << f;
    ASSERT_EQ(x.bounded, y.bounded) << "face " << f;
    if (x.inside_polygon) continue;
    EXPECT_EQ(x.has_interior_point, y.has_interior_point) << "face " << f;
    EXPECT_EQ(x.label, y.label) << "face " << f << " at (" << x.interior_point.x << ", "
                                << x.interior_point.y << ") vs (" << y.interior_point.x << ", "
                                << y.interior_point.y << ")";
    if (x.bounded && x.has_second_point)  // the label holds at the second point too
      EXPECT_EQ(oracle(c.a, c.b, x.second_point), x.label) << "face " << f;
    if (x.label == PlacementVerdict::caging) ++caging;
  }
  EXPECT_EQ(A.counts.caging_faces, B.counts.caging_faces);
  EXPECT_EQ(A.counts.undecided_faces, 0u);
  EXPECT_EQ(A.caging_area, B.caging_area);
  EXPECT_EQ(A.caging_curve, B.caging_curve);
  EXPECT_EQ(caging, A.counts.caging_faces);
}

TEST(CagingSetFast, SharedLinesAgreeWithPerFaceSearchTriangle) {
  compare({"right triangle", {{0, 0}, {4, 0}, {0, 3}}, {2, -0.05}, {-0.05, 1.5}});
}

TEST(CagingSetFast, SharedLinesAgreeWithPerFaceSearchDownwardTriangle) {
  compare({"downward triangle", {{0, 0}, {2, -3}, {4, 0}}, {0.97, -1.52}, {3.03, -1.52}});
}

TEST(CagingSetFast, SharedLinesAgreeWithPerFaceSearchStar6) {
  compare({"star n=6", star(6, 10, 6), {-3, -10.5}, {3, -10.5}});
}

}  // namespace
}  // namespace cagekit::three_finger
