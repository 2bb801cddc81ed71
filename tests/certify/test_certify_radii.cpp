// SPDX-License-Identifier: GPL-3.0-or-later
// The certifying search with one radius per finger (thesis chapter 3, r != s): equal radii give
// exactly the single-radius results; hand-made slots where the small disk passes and the big one
// does not are decided correctly, with the free-space pocket shortcut and without it.
#include <gtest/gtest.h>

#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "support/test_support.hpp"

namespace cagekit::certify {
namespace {

// A 20 x 6 bar with a 16 x 2 slot inside, open to the top through a mouth of width 1 (the same
// shape as test_certify.cpp's slot_bar): a disk of radius > 1/2 in the slot never leaves it, a
// disk of radius < 1/2 passes the mouth.
Polygon slot_bar() {
  return Polygon::from_vertices({{-10, -3}, {10, -3}, {10, 3}, {0.5, 3}, {0.5, 1}, {8, 1}, {8, -1},
                                 {-8, -1}, {-8, 1}, {-0.5, 1}, {-0.5, 3}, {-10, 3}});
}

// A 10 x 10 block with a 4 x 5 pocket reached through a channel of width 1.
Polygon pocket_block() {
  return Polygon::from_vertices({{0, 0}, {10, 0}, {10, 10}, {5.5, 10}, {5.5, 8}, {7, 8}, {7, 3},
                                 {3, 3}, {3, 8}, {4.5, 8}, {4.5, 10}, {0, 10}});
}

SearchOptions budget(std::size_t cells, bool pockets = true) {
  SearchOptions o;
  o.max_cells = cells;
  o.time_limit_seconds = 0;  // deterministic
  o.use_free_space_pockets = pockets;
  return o;
}

SearchResult run(const Polygon& p, const std::vector<Point2>& f, const std::vector<double>& r,
                 const SearchOptions& o) {
  SearchResult res = certify_cage(p, f, r, o);
  if (res.verdict == CageVerdict::not_caging) EXPECT_TRUE(verify_escape(p, f, r, res.escape_path));
  return res;
}

TEST(CertifyRadii, EqualRadiiMatchTheSingleRadiusOverload) {
  std::mt19937_64 rng(test::test_seed(4242));
  const Polygon u = test::load_shape("glyphs", "dejavusans_u0055_U_n30.json");
  const Polygon s = test::load_shape("glyphs", "dejavusans_u0053_S_n30.json");
  struct Case {
    const Polygon* p;
    std::vector<Point2> f;
    double r;
  };
  std::vector<Case> cases{{&u, {{0, -27}, {0, -38.5}}, 1.0},
                          {&u, {{-40, 0}, {40, 0}}, 0.5},
                          {&u, {{-18, 20}, {18, 20}, {0, 45}}, 0.5}};
  const BoundingBox b = s.bbox();
  std::uniform_real_distribution<double> ux(b.xmin - 5, b.xmax + 5), uy(b.ymin - 5, b.ymax + 5);
  while (cases.size() < 8) {
    const Point2 a{ux(rng), uy(rng)}, c{ux(rng), uy(rng)};
    const Exact r2 = to_exact(0.5) * to_exact(0.5);
    if (s.admits_disk(a, r2) && s.admits_disk(c, r2)) cases.push_back({&s, {a, c}, 0.5});
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    const auto one = certify_cage(*c.p, c.f, c.r, budget(300'000));
    const auto many = certify_cage(*c.p, c.f, std::vector<double>(c.f.size(), c.r), budget(300'000));
    EXPECT_EQ(one.verdict, many.verdict) << "case " << k;
    EXPECT_EQ(one.cells_explored, many.cells_explored) << "case " << k;  // the same search
    EXPECT_EQ(one.escape_path.size(), many.escape_path.size()) << "case " << k;
  }
}

TEST(CertifyRadii, SmallDiskPassesTheMouthBigDoesNot) {
  const Polygon p = slot_bar();
  // Close together in the slot: both thin disks leave through the mouth (width 1 > 2 * 0.3).
  EXPECT_EQ(run(p, {{-0.2, 0}, {0.2, 0}}, {0.3, 0.3}, budget(2'000'000)).verdict, CageVerdict::not_caging);
  // One of them thick (2 s > 1): it never leaves the slot, in either order, by the exact pocket
  // theorem (s = 0.6) and by the search alone (s = 0.75: at s = 0.6 the search alone needs
  // more than this budget, the clearance in the mouth being 0.2).
  for (bool pockets : {true, false}) {
    const double s = pockets ? 0.6 : 0.75;
    EXPECT_EQ(run(p, {{-0.2, 0}, {0.2, 0}}, {0.3, s}, budget(2'000'000, pockets)).verdict, CageVerdict::caging)
        << "pockets " << pockets;
    EXPECT_EQ(run(p, {{-0.2, 0}, {0.2, 0}}, {s, 0.3}, budget(2'000'000, pockets)).verdict, CageVerdict::caging)
        << "pockets " << pockets;
  }
  // Stretching cage at the slot's ends with two different thin radii (the pair cannot pass
  // the mouth one after the other: every slot point is within 8.2 of the mouth, d = 14.8).
  EXPECT_EQ(run(p, {{-7.4, 0}, {7.4, 0}}, {0.3, 0.45}, budget(2'000'000)).verdict, CageVerdict::caging);
}

TEST(CertifyRadii, PocketHoldsOnlyTheBigFinger) {
  const Polygon p = pocket_block();
  // The finger in the pocket is thick (1.0 > 1/2): caging whatever the other finger is.
  EXPECT_EQ(run(p, {{5, 5.5}, {20, 20}}, {1.0, 0.3}, budget(400'000)).verdict, CageVerdict::caging);
  EXPECT_EQ(run(p, {{5, 5.5}, {20, 20}}, {1.0, 0.3}, budget(2'000'000, false)).verdict, CageVerdict::caging);
  // The finger in the pocket is thin: it leaves through the channel, even though the far
  // finger is thick.
  EXPECT_EQ(run(p, {{5, 5.5}, {20, 20}}, {0.3, 1.0}, budget(3'000'000)).verdict, CageVerdict::not_caging);
}

TEST(CertifyRadii, BadRadii) {
  const Polygon p = pocket_block();
  EXPECT_THROW(certify_cage(p, {{20, 20}, {-5, -5}}, std::vector<double>{1.0}), InputError);
  EXPECT_THROW(certify_cage(p, {{20, 20}, {-5, -5}}, std::vector<double>{1.0, -1.0}), InputError);
  // Admissibility per finger with its own radius: (5, 3.5) is 0.5 above the pocket's floor, so
  // it admits a disk of radius 0.5 (touching) but not 1.0.
  EXPECT_NO_THROW(certify_cage(p, {{5, 3.5}, {20, 20}}, std::vector<double>{0.5, 1.0}, budget(1000)));
  EXPECT_THROW(certify_cage(p, {{5, 3.5}, {20, 20}}, std::vector<double>{1.0, 0.5}, budget(1000)), InputError);
  EXPECT_FALSE(verify_escape(p, {{20, 20}}, std::vector<double>{1.0, 1.0}, {Pose{}}));
}

}  // namespace
}  // namespace cagekit::certify
