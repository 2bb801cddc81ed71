// SPDX-License-Identifier: GPL-3.0-or-later
// The adaptive certifying search (docs/certifier.md, "Adaptive refinement"): placements 1 %
// and 0.5 % on both sides of known critical distances are decided, and the adaptive and the
// uniform search never disagree where both decide.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "support/test_support.hpp"

namespace cagekit::certify {
namespace {

// examples/hourglass.json: 6 wide, a waist of width 2 at y = 4.5 (notches of depth 2).
Polygon hourglass() {
  return Polygon::from_vertices({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
}

// Two fingers squeezing the waist at centre distance d (symmetric about x = 3).
std::vector<Point2> waist_fingers(double d) { return {{3 - 0.5 * d, 4.5}, {3 + 0.5 * d, 4.5}}; }

SearchOptions deep(bool adaptive = true) {
  SearchOptions o;
  o.max_levels = 12;
  o.max_cells = 40'000'000;
  o.time_limit_seconds = 0;  // deterministic: only the cell budget and max_levels end a search
  o.adaptive = adaptive;
  return o;
}

SearchResult run(const Polygon& p, const std::vector<Point2>& f, double r, const SearchOptions& o) {
  SearchResult res = certify_cage(p, f, r, o);
  if (res.verdict == CageVerdict::not_caging) EXPECT_TRUE(verify_escape(p, f, r, res.escape_path));
  EXPECT_LE(res.level, o.max_levels - 1);
  EXPECT_LE(res.cells_explored, o.max_cells);
  return res;
}

// Point fingers: the hourglass is caged while the fingers are closer than its width 6 (the
// critical maximum distance): at d >= 6 it slides through them along its sides (at d = 6
// exactly, touching, which the closed free space allows).
TEST(Adaptive, HourglassPointFingersNearCriticalDistanceSix) {
  const Polygon p = hourglass();
  for (double rel : {0.01, 0.005}) {
    const auto in = run(p, waist_fingers(6 * (1 - rel)), 0, deep());
    EXPECT_EQ(in.verdict, CageVerdict::caging) << "d = 6(1 - " << rel << "): " << in.reason;
    const auto out = run(p, waist_fingers(6 * (1 + rel)), 0, deep());
    EXPECT_EQ(out.verdict, CageVerdict::not_caging) << "d = 6(1 + " << rel << "): " << out.reason;
  }
}

// Disk fingers of radius 0.2: the critical centre distance is 6 + 2r = 6.4.
TEST(Adaptive, HourglassDiskFingersNearCriticalDistance) {
  const Polygon p = hourglass();
  for (double rel : {0.01, 0.005}) {
    const auto in = run(p, waist_fingers(6.4 * (1 - rel)), 0.2, deep());
    EXPECT_EQ(in.verdict, CageVerdict::caging) << "d = 6.4(1 - " << rel << "): " << in.reason;
    const auto out = run(p, waist_fingers(6.4 * (1 + rel)), 0.2, deep());
    EXPECT_EQ(out.verdict, CageVerdict::not_caging) << "d = 6.4(1 + " << rel << "): " << out.reason;
  }
}

// Four point fingers at (+-c, 0), (0, +-c) around the square [-1, 1]^2: the square cannot turn
// while c < sqrt(2) (its circumradius: a corner would hit a finger), and unturned it cannot
// pass between two neighbouring fingers (gap c sqrt(2) < 2 sqrt(2), its diagonal extent); for
// c > sqrt(2) it turns by 45 degrees and leaves through a gap c sqrt(2) > 2, its width.
// The caging side is decided at 1 % and 0.5 % from critical; the escape side needs a turn of
// 45 degrees through a passage of clearance ~ (c - sqrt 2), which the adaptive search
// certifies in 55 s (1 %) and 136 s (0.5 %) of CPU (docs/certifier.md): too slow for this
// suite, so it is tested at 3 %.
TEST(Adaptive, SquareFourFingersNearCriticalSqrtTwo) {
  const Polygon p = Polygon::from_vertices({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  auto fingers = [](double c) { return std::vector<Point2>{{c, 0}, {-c, 0}, {0, c}, {0, -c}}; };
  const double crit = std::sqrt(2.0);
  for (double rel : {0.01, 0.005}) {
    const auto in = run(p, fingers(crit * (1 - rel)), 0, deep());
    EXPECT_EQ(in.verdict, CageVerdict::caging) << "c = sqrt2(1 - " << rel << "): " << in.reason;
  }
  const auto out = run(p, fingers(crit * 1.03), 0, deep());
  EXPECT_EQ(out.verdict, CageVerdict::not_caging) << "c = sqrt2 1.03: " << out.reason;
}

// Wherever both searches decide, they agree (both are sound, so a disagreement is a bug).
TEST(Adaptive, AgreesWithUniformSearch) {
  struct Case {
    Polygon p;
    std::vector<Point2> f;
    double r;
  };
  std::vector<Case> cases;
  const Polygon u = test::load_shape("glyphs", "dejavusans_u0055_U_n30.json");
  cases.push_back({u, {{0, -28}, {0, -37.5}}, 0});
  cases.push_back({u, {{0, -26}, {0, -39}}, 0});
  cases.push_back({u, {{-18, 20}, {18, 20}}, 0});
  cases.push_back({hourglass(), waist_fingers(6.3), 0.0});
  cases.push_back({hourglass(), waist_fingers(6.3), 0.2});
  cases.push_back({hourglass(), waist_fingers(6.5), 0.2});
  std::mt19937_64 rng(test::test_seed(31337));
  for (int t = 0; t < 10; ++t) {
    const Polygon p = test::random_star_polygon(rng, 8 + t);
    const BoundingBox& b = p.bbox();
    std::uniform_real_distribution<double> ux(b.xmin - 1, b.xmax + 1), uy(b.ymin - 1, b.ymax + 1);
    std::vector<Point2> f;
    while (f.size() < 2 + static_cast<std::size_t>(t % 2)) {
      const Point2 q{ux(rng), uy(rng)};
      if (p.admits_disk(q, 0)) f.push_back(q);
    }
    cases.push_back({p, f, 0.0});
  }
  int both = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SearchOptions o;
    o.max_cells = 1'000'000;
    o.time_limit_seconds = 0;
    o.use_free_space_pockets = false;
    const auto a = run(cases[i].p, cases[i].f, cases[i].r, o);
    o.adaptive = false;
    const auto b = run(cases[i].p, cases[i].f, cases[i].r, o);
    if (a.verdict != CageVerdict::unknown && b.verdict != CageVerdict::unknown) {
      ++both;
      EXPECT_EQ(a.verdict, b.verdict) << "case " << i;
    }
  }
  EXPECT_GE(both, 8);
}

TEST(Adaptive, OptionsKeepTheirMeaning) {
  const Polygon p = hourglass();
  // Too few levels for a placement this close to critical: undecided, never a guess.
  SearchOptions o = deep();
  o.max_levels = 4;
  o.max_cells = 2'000'000;
  auto res = run(p, waist_fingers(6.4 * 0.995), 0.2, o);
  EXPECT_EQ(res.verdict, CageVerdict::unknown);
  EXPECT_LE(res.level, 3);
  // The cell budget ends the search.
  o = deep();
  o.max_cells = 20'000;
  res = run(p, waist_fingers(6.4 * 0.995), 0.2, o);
  EXPECT_EQ(res.verdict, CageVerdict::unknown);
  EXPECT_EQ(res.reason, "cell budget exhausted");
  // Cancelling from the progress callback.
  o = deep();
  int calls = 0;
  o.progress = [&](const SearchProgress&) { return ++calls < 12; };
  res = run(p, waist_fingers(6.4 * 0.995), 0.2, o);
  EXPECT_EQ(res.verdict, CageVerdict::unknown);
  EXPECT_EQ(res.reason, "cancelled");
  // The pocket shortcut still answers first.
  const Polygon pocket = Polygon::from_vertices(
      {{0, 0}, {10, 0}, {10, 10}, {5.5, 10}, {5.5, 8}, {7, 8}, {7, 3}, {3, 3}, {3, 8}, {4.5, 8}, {4.5, 10}, {0, 10}});
  res = run(pocket, {{5, 5.5}}, 1.0, deep());
  EXPECT_EQ(res.verdict, CageVerdict::caging);
  EXPECT_NE(res.reason.find("pocket"), std::string::npos);
}

}  // namespace
}  // namespace cagekit::certify
