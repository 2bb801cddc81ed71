// SPDX-License-Identifier: GPL-3.0-or-later
// The filtered exact caging curve (ExactCurveOptions::filters, the floating-point interval
// filters of docs/numeric-model.md "Convex caging curve filters") against the unfiltered
// reference path (every sign, comparison and root isolation exact) on random convex polygons:
// the same pieces (kind, features), the same break points (exact enclosures that overlap and
// the same defining data), the same certification; and both stages of the filters must run.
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

TEST(ExactCurveFilters, FilteredEqualsExactReference) {
  std::mt19937_64 rng(test::test_seed(20261401));
  std::size_t scenes = 0, pieces = 0, breaks = 0, decided = 0, fallbacks = 0, unsupported = 0;
  for (std::size_t i = 0; scenes < 5 && i < 30; ++i) {
    const Polygon P = test::random_convex_polygon(rng, 4 + i % 4);
    const double d = mid_distance(P, 0.3 + 0.2 * static_cast<double>(i % 3));
    Orientation o;
    ExactCagingCurve fast, ref;
    try {
      // separate solvers: the curve caches of one solver would be shared by the two runs
      const CagingSolver s1(P, d), s2(P, d);
      if (!pick_orientation(s1, rng, o)) continue;
      ExactCurveOptions on, off;
      on.samples = off.samples = 16;  // keeps the unfiltered reference affordable
      off.filters = false;
      fast = s1.exact_caging_curve(o, on);
      ref = s2.exact_caging_curve(o, off);
    } catch (const InputError& e) {
      ++unsupported;  // the same InputError would have to come from both: checked below
      const CagingSolver s2(P, d);
      ExactCurveOptions off;
      off.samples = 16;
      off.filters = false;
      EXPECT_THROW(s2.exact_caging_curve(o, off), InputError) << e.what();
      continue;
    }
    ++scenes;
    SCOPED_TRACE("scene " + std::to_string(i) + ", n = " + std::to_string(P.size()));
    EXPECT_EQ(ref.filter_decided, 0u);
    EXPECT_EQ(fast.exact, ref.exact);
    EXPECT_EQ(fast.sequence_certified, ref.sequence_certified);
    ASSERT_EQ(fast.pieces.size(), ref.pieces.size());
    ASSERT_EQ(fast.breaks.size(), ref.breaks.size());
    for (std::size_t k = 0; k < fast.pieces.size(); ++k) {
      EXPECT_EQ(fast.pieces[k].kind, ref.pieces[k].kind) << k;
      EXPECT_EQ(fast.pieces[k].features, ref.pieces[k].features) << k;
      EXPECT_EQ(fast.pieces[k].px, ref.pieces[k].px) << k;
      EXPECT_EQ(fast.pieces[k].py, ref.pieces[k].py) << k;
      EXPECT_EQ(fast.pieces[k].pw, ref.pieces[k].pw) << k;
    }
    for (std::size_t k = 0; k < fast.breaks.size(); ++k) {
      const auto& a = fast.breaks[k];
      const auto& b = ref.breaks[k];
      EXPECT_EQ(a.exact, b.exact) << k;
      if (a.exact && b.exact) {
        // the same real number: the exact enclosures overlap
        EXPECT_TRUE(a.x.lo <= b.x.hi && b.x.lo <= a.x.hi) << k << ": " << a.x.approx << " vs " << b.x.approx;
        EXPECT_NEAR(a.x.approx, b.x.approx, 1e-9 * (1 + std::fabs(b.x.approx))) << k;
      }
    }
    pieces += fast.pieces.size(), breaks += fast.breaks.size();
    decided += fast.filter_decided, fallbacks += fast.filter_fallbacks;
  }
  std::cerr << "filters vs exact reference: " << scenes << " scenes, " << pieces << " pieces, " << breaks
            << " breaks equal; filter decided " << decided << ", fell back " << fallbacks << ", unsupported scenes "
            << unsupported << "\n";
  EXPECT_GE(scenes, 4u);
  EXPECT_GT(decided, 0u);   // the filters ran ...
  EXPECT_GT(fallbacks, 0u); // ... and so did the exact fallbacks
}
