// SPDX-License-Identifier: GPL-3.0-or-later
// Review 7 (session 7): attacks on the disk-finger proofs that decide `cagekit query --radius R
// [--radius2 S]` lines — the unequal-radii decider (two_finger/unequal_disks.hpp: convex theorem,
// pocket theorem per finger and radius, the monotonicity sandwich between min(r, s) and
// max(r, s)) and the equal-radius DiskFingerDecider with its lift-off / straight / rotation /
// quarter-turn escapes (docs/two-finger.md, "Disk fingers", "Unequal radii").
//
// Every expected verdict here is established by hand, not by the code under test, on the flask
// (examples/flask.json: a hollow box whose cavity [1, 11] x [1, 9] opens through a mouth of width
// exactly 1, x in [5.5, 6.5], y in [9, 10]):
//  - a disk of radius > 1/2 in the cavity can never reach the mouth: a bounded pocket of its own
//    free space, so the hand cages whatever the other finger does;
//  - a disk of radius exactly 1/2 (or smaller) in the cavity walks inside the convex free region
//    of the cavity to (6, 9 - r) and slides out through the mouth touching both walls (the free
//    space is closed); with the other finger far above, or touching the outer right wall and the
//    walk going right and up, the other finger only moves away from P: not caging;
//  - two fingers in the cavity's top-left / top-right corners (radii 1/2 and 1/4, 9.25 apart):
//    whichever finger first reaches its mouth entrance (6, 9 - r) has the other inside the cavity
//    region at distance <= 8.67 < 9.25 (the farthest cavity corner), which the rigid motion
//    forbids: caging, though neither finger alone is in a pocket;
//  - a point finger on a vertex of P is admissible: on the mouth's top corner it rises off P as P
//    moves down, on the mouth's inner corner it slides along the wall x = 6.5 (touching) while the
//    exact-width disk leaves; two fingers in the mouth's column (x = 6) both slide out as P
//    translates straight down.
// Each case is run under exact maps of the plane (quarter turns, a mirror, dyadic scalings) and
// with the fingers swapped together with their radii, with and without the pocket theorem (so
// that the sandwich and the escapes are attacked on their own); a definite verdict must be the
// expected one. The certifier with one radius per finger is checked against the same truths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "cagekit/two_finger/unequal_disks.hpp"
#include "support/test_support.hpp"

namespace cagekit::two_finger {
namespace {

const std::vector<Point2> kFlask = {{0, 0}, {12, 0}, {12, 10}, {6.5, 10}, {6.5, 9}, {11, 9},
                                    {11, 1}, {1, 1},  {1, 9},   {5.5, 9},  {5.5, 10}, {0, 10}};

// Exact maps of the plane (negations, swaps and power-of-two scalings of doubles are exact).
struct Map {
  std::string name;
  std::function<Point2(const Point2&)> f;
  double scale;  // radii scale by this
  bool flips;    // orientation reversing: the vertex order is reversed to stay counter-clockwise
};

std::vector<Map> maps() {
  return {
      {"identity", [](const Point2& p) { return p; }, 1.0, false},
      {"rot90", [](const Point2& p) { return Point2{-p.y, p.x}; }, 1.0, false},
      {"rot180", [](const Point2& p) { return Point2{-p.x, -p.y}; }, 1.0, false},
      {"mirror", [](const Point2& p) { return Point2{-p.x, p.y}; }, 1.0, true},
      {"scale 2^-3", [](const Point2& p) { return Point2{std::ldexp(p.x, -3), std::ldexp(p.y, -3)}; }, 0.125, false},
      {"rot270 scale 2^20",
       [](const Point2& p) { return Point2{std::ldexp(p.y, 20), std::ldexp(-p.x, 20)}; }, std::ldexp(1.0, 20), false},
  };
}

Polygon mapped(const std::vector<Point2>& v, const Map& m) {
  std::vector<Point2> w;
  for (const Point2& p : v) w.push_back(m.f(p));
  if (m.flips) std::reverse(w.begin(), w.end());
  return Polygon::from_vertices(w);
}

enum class Truth { caging, not_caging };

struct Case {
  const char* why;
  Point2 a;
  double r;
  Point2 b;
  double s;
  Truth truth;
  bool under_maps = false;  // also run under the exact maps
};

const double kE = std::ldexp(1.0, -40);           // 2^-40: exact offsets at the flask's magnitudes
const double kJustAbove = std::nextafter(0.5, 1.0);  // 1/2 + 2^-53: mouth narrower than 2r

std::vector<Case> flask_cases() {
  using T = Truth;
  return {
      {"exact-width mouth: a slides out touching both walls", {6, 5}, 0.5, {6, 20}, 0.1, T::not_caging, true},
      {"mouth narrower than 2r by 2^-52: a in a pocket", {6, 5}, kJustAbove, {6, 20}, 0.1, T::caging, true},
      {"the same with the fingers swapped", {6, 20}, 0.1, {6, 5}, kJustAbove, T::caging},
      {"pocket finger with a point finger (s = 0)", {6, 5}, 0.6, {6, 20}, 0.0, T::caging},
      {"point finger a (r = 0), pocket finger b", {6, 20}, 0.0, {6, 5}, 0.6, T::caging, true},
      {"only the smaller finger is in the cavity (width 1 > 2r)", {6, 5}, 0.3, {6, 20}, 0.6, T::not_caging},
      {"the same swapped", {6, 20}, 0.6, {6, 5}, 0.3, T::not_caging},
      {"exact-width mouth with a point finger far away", {6, 5}, 0.5, {6, 20}, 0.0, T::not_caging},
      {"mouth width r + s: the big finger is trapped", {3, 3}, 0.3, {8, 6}, 0.7, T::caging},
      {"mouth width r + s: the small finger leaves", {3, 3}, 0.3, {6, 20}, 0.7, T::not_caging, true},
      {"touching the mouth vertex from below, r = 1/2 + 2^-40", {5.5, 8.5 - kE}, 0.5 + kE, {12.125, 5}, 0.125,
       T::caging, true},
      {"touching the mouth vertex from below, r = 1/2 (walk right, then up)", {5.5, 8.5}, 0.5, {12.125, 5}, 0.125,
       T::not_caging, true},
      {"cavity corner touching two walls, r = 1/2", {1.5, 1.5}, 0.5, {6, 20}, 0.25, T::not_caging},
      {"cavity corner touching two walls, r = 1/2, point finger b", {1.5, 1.5}, 0.5, {6, 20}, 0.0, T::not_caging},
      {"cavity corner, r = 1/2 + 2^-40", {1.5 + kE, 1.5 + kE}, 0.5 + kE, {6, 20}, 0.25, T::caging},
      {"both fingers in the top corners, 9.25 apart (no pocket)", {1.5, 8.5}, 0.5, {10.75, 8.75}, 0.25, T::caging, true},
      {"point finger a on the mouth's top corner vertex (it rises off P)", {5.5, 10}, 0.0, {6, 5}, 0.5, T::not_caging},
      {"point finger b on the mouth's inner corner vertex, slid along the wall", {6, 5}, 0.5, {6.5, 9}, 0.0,
       T::not_caging, true},
      {"both in the mouth's column: P slides down (not a sandwich case)", {6, 8.5}, 0.5, {6, 1.25}, 0.25,
       T::not_caging},
      {"coincident fingers of radii 1/2 and 1/4", {6, 5}, 0.5, {6, 5}, 0.25, T::not_caging},
      {"under the mouth touching the ceiling, r = 1/2 + 2^-40", {6, 8.5 - kE}, 0.5 + kE, {12.5 + kE, 5}, 0.5 + kE,
       T::caging},
  };
}

const char* name(DiskVerdict v) {
  return v == DiskVerdict::caging ? "caging" : v == DiskVerdict::not_caging ? "not-caging" : "undecided";
}

// A definite verdict must be the truth.
::testing::AssertionResult agrees(DiskVerdict v, Truth t) {
  if (v == DiskVerdict::undecided) return ::testing::AssertionSuccess();
  if ((v == DiskVerdict::caging) == (t == Truth::caging)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "wrong verdict " << name(v);
}

TEST(Review7Disks, UnequalDeciderNeverContradictsHandProvenFlaskVerdictsUnderExactMaps) {
  std::size_t decided = 0, total = 0;
  for (const Map& m : maps()) {
    const Polygon p = mapped(kFlask, m);
    for (const Case& c : flask_cases()) {
      for (bool swap : {false, true}) {
        Point2 a = m.f(c.a), b = m.f(c.b);
        double r = c.r * m.scale, s = c.s * m.scale;
        if (swap) std::swap(a, b), std::swap(r, s);
        for (bool pockets : {true, false}) {
          // Up to a second per line (the lines inside the gap refine to the finest level): the
          // swaps and the pocket-free attack run on the identity, the other maps take the cases
          // about exactness only (pinched mouths, touching vertices), to keep the test short.
          if (m.name != "identity" && (swap || !pockets || !c.under_maps)) continue;
          UnequalDiskOptions o;
          o.use_free_space_pockets = pockets;
          o.disk.use_free_space_pockets = pockets;
          SCOPED_TRACE(std::string(c.why) + " | " + m.name + (swap ? " | swapped" : "") +
                       (pockets ? "" : " | pockets off"));
          const UnequalDiskDecider dec(p, r, s, o);
          UnequalDiskDecision d;
          try {
            DiskQueryOptions q;
            q.bounds = true;
            d = dec.decide(a, b, q);
          } catch (const InputError& e) {
            // Only "unsupported" refusals are acceptable (never a bad finger: all are admissible).
            EXPECT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
            continue;
          }
          ++total;
          if (d.verdict != DiskVerdict::undecided) ++decided;
          EXPECT_TRUE(agrees(d.verdict, c.truth)) << d.method;
          // The bounds must contain |ab| when the hand does not cage (both critical distances
          // are then |ab|); for a cage, crit_max >= |ab| >= crit_min.
          const double ab = std::hypot(a.x - b.x, a.y - b.y);
          EXPECT_LE(d.critical_max.lo, d.critical_max.hi);
          EXPECT_LE(d.critical_min.lo, d.critical_min.hi);
          if (c.truth == Truth::not_caging) {
            EXPECT_LE(d.critical_max.lo, ab * (1 + 1e-15));
            EXPECT_GE(d.critical_min.hi, ab * (1 - 1e-15));
          }
          if (d.kind_known && c.truth == Truth::not_caging) EXPECT_EQ(d.kind, CageKind::none);
        }
      }
    }
  }
  std::printf("[review7] unequal disks: %zu of %zu lines decided\n", decided, total);
  // The pocket cases and the plain escapes are expected to be decided (not a soundness claim).
  EXPECT_GE(decided, total / 3) << decided << " of " << total;
}

// The equal-radius decider with the pocket theorem off: its sandwich, lift-off, straight escape
// and (branch diskrot) rotation / quarter-turn escapes must never let a disk of radius
// 1/2 + 2^-40 out of the flask's cavity, and never call an exact-width escape a cage.
TEST(Review7Disks, EqualDiskEscapesNeverLeaveAPocketAndNeverCageAnExactWidthMouth) {
  struct Placement {
    Point2 a, b;
  };
  // Touching placements inside the cavity (offsets of r from the walls, the mouth corners, the
  // ceiling under the mouth), each with a second finger far above or touching the outer wall.
  std::size_t total = 0;
  auto placements = [](double r) {
    const double d = r - 0.5;  // 0 or 2^-40
    std::vector<Placement> v;
    for (const Point2& a : std::vector<Point2>{{6, 8.5 - d}, {5.5, 8.5 - d}, {6.5, 8.5 - d}, {1.5 + d, 1.5 + d},
                                               {1.5 + d, 8.5 - d}, {6, 1.5 + d}, {3, 5}})
      for (const Point2& b : std::vector<Point2>{{6, 20}, {12.5 + d, 5}, {6, 10.5 + d}}) v.push_back({a, b});
    return v;
  };
  std::size_t decided = 0;
  for (const Map& m : maps()) {
    if (m.name != "identity" && m.name != "rot270 scale 2^20") continue;  // time (rotations cost ~1 s a line)
    const Polygon p = mapped(kFlask, m);
    for (const double r0 : {0.5 + kE, 0.5}) {
      DiskFingerOptions o;
      o.use_free_space_pockets = false;
      const double r = r0 * m.scale;
      DiskFingerDecider dec(p, r, o);
      for (const Placement& pl : placements(r0)) {
        const Point2 a = m.f(pl.a), b = m.f(pl.b);
        // r = 1/2: the cavity disk walks right/left to x = 6 and up; b only moves away from P
        // when it is above the mouth, far, or beside the right wall and a.x <= 6.
        Truth t = Truth::caging;
        if (r0 == 0.5) {
          if (pl.b.y == 5 && pl.a.x > 6) continue;  // b would walk into P's right wall
          if (pl.b.y == 10.5) continue;               // b sits on the mouth: not hand-proven
          t = Truth::not_caging;
        }
        SCOPED_TRACE(m.name + " r=" + std::to_string(r0) + " a=(" + std::to_string(pl.a.x) + ", " +
                     std::to_string(pl.a.y) + ") b=(" + std::to_string(pl.b.x) + ", " + std::to_string(pl.b.y) + ")");
        DiskDecision d;
        try {
          d = dec.decide({a, b});
        } catch (const InputError& e) {
          EXPECT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
          continue;
        }
        ++total;
        if (d.verdict != DiskVerdict::undecided) ++decided;
        EXPECT_TRUE(agrees(d.verdict, t)) << d.method;
      }
    }
  }
  std::printf("[review7] equal disks, pockets off: %zu of %zu lines decided\n", decided, total);
  EXPECT_GT(decided, 0u);
}

// The certifier with one radius per finger (what `cagekit check --radius R --radius2 S` runs)
// against the same hand-proven truths, pocket shortcut on and off.
TEST(Review7Disks, CertifierWithTwoRadiiAgreesWithHandProvenFlaskVerdicts) {
  const Polygon p = Polygon::from_vertices(kFlask);
  certify::SearchOptions so;
  so.max_cells = 60'000;
  so.time_limit_seconds = 0;  // deterministic
  for (const Case& c : flask_cases()) {
    for (bool pockets : {true, false}) {
      so.use_free_space_pockets = pockets;
      SCOPED_TRACE(std::string(c.why) + (pockets ? "" : " | pockets off"));
      const auto res = certify::certify_cage(p, {c.a, c.b}, std::vector<double>{c.r, c.s}, so);
      if (res.verdict == certify::CageVerdict::unknown) continue;
      EXPECT_EQ(res.verdict == certify::CageVerdict::caging, c.truth == Truth::caging) << res.reason;
    }
  }
}

// Found by review 7 (fixed): with one radius 0 the lower side of the sandwich is the point-finger
// CagingQuery, whose critical distances are display doubles (sqrt of a double |ab|² or of a
// double level): at tiny magnitudes they underflow, and widen_up(0) = 0 is reported as the upper
// end of crit_min, below |ab|. Reproducer (flask scaled by 2^-600; not caging, so crit_min = |ab|):
//   echo '1.4459519190617305e-180 4.819839730205768e-180 1.4459519190617305e-180 -4.819839730205768e-180' |
//     cagekit query FLASK_2^-600.json --radius 0 --radius2 2.4099198651028843e-182 --json
//   -> "critical_min_distance_bounds":[9.639679460411536e-180,0.0]   (an empty interval; |ab| = 9.64e-180)
// The verdict (not caging) was right; the certified enclosure was wrong. Fixed: the bounds come from
// the exact squares (QueryOptions::exact_values), rounded outward and checked exactly
// (src/two_finger/certified_sqrt.cpp), as DiskFingerDecider does.
TEST(Review7Disks, PointFingerSideBoundsAtTinyMagnitudesContainTheDistance) {
  const Map tiny{"scale 2^-600", [](const Point2& q) { return Point2{std::ldexp(q.x, -600), std::ldexp(q.y, -600)}; },
                 std::ldexp(1.0, -600), false};
  const Polygon p = mapped(kFlask, tiny);
  const Point2 a = tiny.f({6, 20}), b = tiny.f({6, -20});
  const UnequalDiskDecider dec(p, 0.0, 0.1 * tiny.scale);
  DiskQueryOptions q;
  q.bounds = true;
  const UnequalDiskDecision d = dec.decide(a, b, q);
  ASSERT_EQ(d.verdict, DiskVerdict::not_caging) << d.method;
  const double ab = std::ldexp(40.0, -600);
  EXPECT_LE(d.critical_min.lo, ab);
  EXPECT_GE(d.critical_min.hi, ab);
  EXPECT_LE(d.critical_max.lo, ab);
  EXPECT_GE(d.critical_max.hi, ab);
}

// CLI end to end: query with two radii against check with two radii on the hand-proven lines.
TEST(Review7Disks, QueryAndCheckWithTwoRadiiPrintTheHandProvenVerdicts) {
  const std::string file = test::temp_file(
      R"({"vertices": [[0, 0], [12, 0], [12, 10], [6.5, 10], [6.5, 9], [11, 9], [11, 1], [1, 1], [1, 9], [5.5, 9], [5.5, 10], [0, 10]]})");
  struct Line {
    std::string r, s, line, expected;
  };
  for (const Line& l : std::vector<Line>{{"0.5", "0.1", "6 5 6 20", "not-caging"},
                                         {"0.50000000000000011", "0.1", "6 5 6 20", "caging"},
                                         {"0", "0.6", "6 20 6 5", "caging"},
                                         {"0.3", "0.6", "6 5 6 20", "not-caging"},
                                         {"0.5", "0.25", "1.5 8.5 10.75 8.75", "caging"},
                                         {"0", "0.5", "5.5 10 6 5", "not-caging"},
                                         {"0.5", "0", "6 5 6.5 9", "not-caging"},
                                         // both fingers in the mouth's column: P slides down past
                                         // both (straight escape, one radius per finger; review 7
                                         // found it stopping with exit 1)
                                         {"0.5", "0.25", "6 8.5 6 1.25", "not-caging"},
                                         {"0.25", "0.5", "6 1.25 6 8.5", "not-caging"}}) {
    SCOPED_TRACE(l.r + " " + l.s + " [" + l.line + "]");
    const auto q = test::run_cli({"query", file, "--radius", l.r, "--radius2", l.s, "--budget", "60"}, l.line + "\n");
    EXPECT_EQ(q.exit_code, 0) << q.err;
    EXPECT_EQ(q.out.substr(0, q.out.find('\n')), l.expected);
  }
}

}  // namespace
}  // namespace cagekit::two_finger
