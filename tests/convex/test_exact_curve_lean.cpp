// SPDX-License-Identifier: GPL-3.0-or-later
// The certified exact caging curve with lean empty-column structures and the interval
// certificate of empty gaps (ExactCurveOptions::lean_empty, interval_empty; docs/convex.md
// "Empty columns from one walk", "Interval certificate of empty gaps") against the previous
// certification (both walks' full structures, exact columns in every gap) on random convex
// polygons: the same pieces (kind, features, curve polynomials), the same break points (exact
// enclosures that overlap), the same certification, and no more exact columns.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "convex_test_util.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

using cagekit::convex::test_util::mid_distance;
using cagekit::convex::test_util::pick_orientation;

}  // namespace

TEST(ExactCurveLean, NewEqualsPreviousCertification) {
  std::mt19937_64 rng(test::test_seed(20261402));
  std::size_t scenes = 0, pieces = 0, breaks = 0, cols_lean = 0, cols_old = 0, igaps = 0, unsupported = 0;
  for (std::size_t i = 0; scenes < 6 && i < 40; ++i) {
    const Polygon P = test::random_convex_polygon(rng, 4 + i % 6);
    const double d = mid_distance(P, 0.3 + 0.2 * static_cast<double>(i % 3));
    Orientation o;
    ExactCagingCurve lean, old;
    ExactCurveOptions on, off;
    on.samples = off.samples = 16;
    off.lean_empty = false;
    off.interval_empty = false;
    try {
      // separate solvers: the certification caches of one solver would be shared
      const CagingSolver s1(P, d), s2(P, d);
      if (!pick_orientation(s1, rng, o)) continue;
      lean = s1.exact_caging_curve(o, on);
      old = s2.exact_caging_curve(o, off);
    } catch (const InputError& e) {
      ++unsupported;  // then the previous path must refuse as well
      const CagingSolver s2(P, d);
      EXPECT_THROW(s2.exact_caging_curve(o, off), InputError) << e.what();
      continue;
    }
    ++scenes;
    SCOPED_TRACE("scene " + std::to_string(i) + ", n = " + std::to_string(P.size()));
    EXPECT_EQ(lean.exact, old.exact);
    EXPECT_EQ(lean.sequence_certified, old.sequence_certified);
    EXPECT_EQ(lean.uncertified_gaps, 0u);
    EXPECT_LE(lean.column_walks, old.column_walks);
    ASSERT_EQ(lean.pieces.size(), old.pieces.size());
    ASSERT_EQ(lean.breaks.size(), old.breaks.size());
    for (std::size_t k = 0; k < lean.pieces.size(); ++k) {
      EXPECT_EQ(lean.pieces[k].kind, old.pieces[k].kind) << k;
      EXPECT_EQ(lean.pieces[k].features, old.pieces[k].features) << k;
      EXPECT_EQ(lean.pieces[k].px, old.pieces[k].px) << k;
      EXPECT_EQ(lean.pieces[k].py, old.pieces[k].py) << k;
      EXPECT_EQ(lean.pieces[k].pw, old.pieces[k].pw) << k;
    }
    for (std::size_t k = 0; k < lean.breaks.size(); ++k) {
      const auto& a = lean.breaks[k];
      const auto& b = old.breaks[k];
      EXPECT_EQ(a.exact, b.exact) << k;
      if (a.exact && b.exact) {
        EXPECT_TRUE(a.x.lo <= b.x.hi && b.x.lo <= a.x.hi) << k << ": " << a.x.approx << " vs " << b.x.approx;
      }
    }
    pieces += lean.pieces.size(), breaks += lean.breaks.size();
    cols_lean += lean.column_walks, cols_old += old.column_walks, igaps += lean.interval_gaps;
  }
  std::cerr << "new vs previous certification: " << scenes << " scenes, " << pieces << " pieces, " << breaks
            << " breaks equal; exact columns " << cols_lean << " (new) vs " << cols_old << " (previous), "
            << igaps << " gaps by the interval certificate, unsupported scenes "
            << unsupported << "\n";
  EXPECT_GE(scenes, 4u);
}
