// SPDX-License-Identifier: GPL-3.0-or-later
// Hunt for wrong verdicts, part 2: disk fingers (`cagekit query --radius R`, two and three
// fingers) through the command line. Passing tests pin down verdicts known by hand on the
// hourglass (fingers exactly touching, exactly at the critical distance 6 + 2R of the 6-wide
// ends, a hair inside it) under exact scalings of polygon, fingers and radius together, and
// compare query with `check` on hand shapes. DISABLED_ tests reproduce real failures (valid
// lines for which query prints no verdict and stops with exit 1): each names the command, the
// expected and the actual output.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

const std::vector<Point2> kHourglass = hunt_shape("hourglass").v;

struct Known {
  const char* line;
  const char* verdict;
  const char* why;
  bool slow = false;  // 5-7 s (decided by the certifying search): run at one scale only
};

// Radius 1/4; the hourglass is 6 wide at both ends and pinched to 2 at y = 4.5 (vertices (2, 4.5)
// and (4, 4.5)), so squeezing disk pairs across the waist cage below centre distance 6 + 2R = 6.5.
const std::vector<Known> kHourglassQuarter = {
    {"-0.25 4.5 6.25 4.5", "not-caging", "exactly 6 + 2R apart: the pair slips around the ends (caging set open)"},
    {"-0.2499990463256836 4.5 6.25 4.5", "caging", "2^-20 closer than 6 + 2R"},
    {"1 4.5 7.49999904632568359375 4.5", "caging", "just under 6.5, off-centre"},
    {"-2 4.5 4.5 4.5", "not-caging", "exactly 6.5, one finger far out"},
    {"1.5 4.5 4.5 4.5", "caging", "both disks in the waist notches"},
    {"3 -0.25 3 9.25 -0.25 4.5", "not-caging", "a, b touch bottom and top (9 + 2R apart): P slides sideways", true},
    {"-0.25 4.5 6.25 4.5 3 9.25", "not-caging", "a, b exactly 6.5 apart, c touching the top: P slides down", true},
    {"1.5 4.5 4.5 4.5 3 20", "caging", "a, b cage alone"},
};

std::string scaled_line(const std::string& l, int e) {
  auto f = parse_line(l);
  for (auto& p : f) p = {std::ldexp(p.x, e), std::ldexp(p.y, e)};
  return line_of(f);
}

}  // namespace

TEST(HuntDisks, HourglassTouchingAndCriticalDiskPairsUnderExactScalings) {
  for (int e : {0, -12, 20}) {
    std::vector<Point2> v;
    for (const auto& p : kHourglass) v.push_back({std::ldexp(p.x, e), std::ldexp(p.y, e)});
    const std::string file = write_json(v, "hourglass");
    std::vector<std::string> lines;
    std::vector<const Known*> known;
    for (const auto& k : kHourglassQuarter)
      if (!k.slow || e == 20) {
        lines.push_back(scaled_line(k.line, e));
        known.push_back(&k);
      }
    const auto r = run_lines("query", file, {"--radius", fmt(std::ldexp(0.25, e)), "--budget", "10"}, lines);
    EXPECT_EQ(r.exit_code, 0) << "scale 2^" << e << ": " << r.err;
    ASSERT_EQ(r.out.size(), lines.size()) << "scale 2^" << e << ": " << r.err;
    for (std::size_t i = 0; i < lines.size(); ++i)
      EXPECT_EQ(r.out[i], known[i]->verdict)
          << "scale 2^" << e << ": echo '" << lines[i] << "' | cagekit query " << file << " --radius "
          << fmt(std::ldexp(0.25, e)) << "   (" << known[i]->why << ")";
  }
}

TEST(HuntDisks, QueryAgreesWithCheckOnHandShapes) {
  // Lines chosen by hand around each shape (touching, near-touching and free disks, two and
  // three fingers), radius 1/8; compared wherever check decides within 1 s.
  struct Scene {
    const char* shape;
    std::vector<std::string> lines;
  };
  const std::vector<Scene> scenes = {
      {"U", {"4.75 3 6.25 3 3 3", "4.75 3 6.25 3 3 -0.25", "4.75 3 6.25 3 3 -0.125", "1.125 3 4.875 3", "-0.5 3 6.5 3 3 -0.125",
             "1.25 1.25 4.75 1.25 3 5.5"}},
      {"dumbbell", {"4 0.875 4 2.125", "4 0.8 4 2.2", "4 0.5 4 2.5", "-0.25 1.5 8.25 1.5 4 3.5", "4 0.875 4 2.125 -1 1.5"}},
      {"E", {"2 1.5 2 3.5 5 2.5", "2 1.5 2 3.5", "0.5 -0.125 0.5 5.125 -0.125 2.5", "2 1.25 2 3.75 -0.25 2.5"}},
      {"star5", {"0 -1.25 0 3.25 3 -3", "1.5 1.25 -1.5 1.25 0 -1.5", "2.5 1.125 -2.5 1.125 0 -3"}},
      {"plus", {"1.5 -0.125 1.5 3.125 -0.125 1.5", "0.75 0.75 2.25 2.25", "0.75 0.75 2.25 2.25 0.75 2.25"}},
  };
  std::size_t compared = 0, caging = 0;
  for (const auto& sc : scenes) {
    const std::string file = write_json(hunt_shape(sc.shape).v, sc.shape);
    const auto q = run_lines("query", file, {"--radius", "0.125", "--budget", "10"}, sc.lines);
    EXPECT_EQ(q.exit_code, 0) << sc.shape << ": " << q.err;
    ASSERT_EQ(q.out.size(), sc.lines.size()) << sc.shape << ": " << q.err;
    const auto k = run_lines("check", file, {"--radius", "0.125", "--budget", "1"}, sc.lines);
    ASSERT_EQ(k.out.size(), sc.lines.size()) << sc.shape << ": " << k.err;
    for (std::size_t i = 0; i < sc.lines.size(); ++i) {
      EXPECT_TRUE(q.out[i] == "caging" || q.out[i] == "not-caging") << sc.shape << " '" << sc.lines[i] << "': " << q.out[i];
      if (k.out[i] == "unknown") continue;
      ++compared;
      caging += q.out[i] == "caging";
      EXPECT_EQ(q.out[i], k.out[i]) << sc.shape << ": echo '" << sc.lines[i] << "' | cagekit query " << file
                                    << " --radius 0.125   (check says " << k.out[i] << ")";
    }
  }
  std::printf("[hunt-disks] %zu lines compared with check, %zu caging\n", compared, caging);
  EXPECT_GE(compared, 12u);
  EXPECT_GE(caging, 3u);
}

// Was a BUG (query, disk fingers, two fingers): a radius below about 1e-11 of the polygon's
// size left a pair at the point-finger critical distance undecided (exit 1 after the whole
// --budget):
//   echo '0 4.5 6 4.5' | cagekit query examples/hourglass.json --radius 1e-12
// expected: caging (|ab| = 6 < 6 + 2R, the critical distance of the disks: the 6-wide ends
// need 6 + 2R). Cause: the certified offset's rounding margin m = M 2^-44 (M = max|P| + 2r) was
// as large as r, so no inner bound P ⊕ Q_in was built. Fixed for r down to about M 2^-48
// (m = M 2^-50 when r <= 4 M 2^-44, src/geometry/offset_cgal.cpp).
TEST(HuntDisks, TinyRadiusAtThePointFingerCriticalDistanceIsDecided) {
  const std::string file = write_json(kHourglass, "hourglass");
  for (const char* r : {"1e-12", "1e-13"}) {
    const auto q = run_lines("query", file, {"--radius", r, "--budget", "5"}, {"0 4.5 6 4.5", "-1 4.5 7 4.5"});
    EXPECT_EQ(q.exit_code, 0) << "--radius " << r << ": " << q.err;
    EXPECT_EQ(q.out, (std::vector<std::string>{"caging", "not-caging"})) << "--radius " << r;
  }
}

// Below r ~ M 2^-48 (1e-15, 1e-300 with coordinates ~9) the double vertices of P ⊕ Q_in
// cannot resolve D_r at all: a line whose verdict needs the disks' size (exactly at the
// point-finger critical distance) is refused at once ("invalid: radius too small relative to the
// polygon for the certified offset ...", exit 2) instead of exit 1 after the whole budget;
// lines the outer bound or P itself decide are still answered. Still missing: a verdict for
// them (an exact rational offset polygon, or an argument from the point-finger answer and the
// structure of critical distances).
TEST(HuntDisks, TinyRadiusBelowTheOffsetResolutionFailsFastWithAReason) {
  const std::string file = write_json(kHourglass, "hourglass");
  for (const char* r : {"1e-15", "1e-300"}) {
    const auto q = run_lines("query", file, {"--radius", r, "--budget", "60"}, {"0 4.5 6 4.5", "-1 4.5 7 4.5", "1 4.5 5 4.5"});
    EXPECT_EQ(q.exit_code, 2) << "--radius " << r << ": " << q.err;
    ASSERT_EQ(q.out.size(), 3u) << "--radius " << r << ": " << q.err;
    EXPECT_EQ(q.out[0].rfind("invalid: radius too small relative to the polygon", 0), 0u) << q.out[0];
    EXPECT_EQ(q.out[1], "not-caging");
    EXPECT_EQ(q.out[2], "caging");
  }
}
// The exact answer for such radii stays open:
TEST(HuntDisks, DISABLED_TinyRadiusBelowTheOffsetResolutionIsDecided) {
  const std::string file = write_json(kHourglass, "hourglass");
  for (const char* r : {"1e-15", "1e-300"}) {
    const auto q = run_lines("query", file, {"--radius", r, "--budget", "5"}, {"0 4.5 6 4.5", "-1 4.5 7 4.5"});
    EXPECT_EQ(q.exit_code, 0) << "--radius " << r << ": " << q.err;
    EXPECT_EQ(q.out, (std::vector<std::string>{"caging", "not-caging"})) << "--radius " << r;
  }
}

// Was a BUG (query, disk fingers, three fingers): two disks exactly touching opposite sides of a
// part or of an arm (a pinch) plus a third disk: P escapes by sliding along the pinch (zero clearance),
// the certifier cannot find that, the lift-off of the sandwich cannot move an opposed pair, and
// query stops with exit 1 instead of printing a verdict (the contract has no `unknown` for query).
//   square = {"vertices": [[0,0],[4,0],[4,4],[0,4]]}
//   echo '-0.5 3 4.5 3 2 -2' | cagekit query square.json --radius 0.5      (18 s, "cell budget exhausted")
//   echo '-0.125 1 4.125 3 2 -2' | cagekit query square.json --radius 0.125 --budget 3
//   T = {"vertices": [[0,0],[6,0],[6,1],[3.5,1],[3.5,5],[2.5,5],[2.5,1],[0,1]]}
//   echo '5 1.125 5 -0.125 1 -0.5' | cagekit query T.json --radius 0.125 --budget 3
//   C = {"vertices": [[0,0],[6,0],[6,6],[4,6],[4,5],[5,5],[5,1],[1,1],[1,5],[2,5],[2,6],[0,6]]}
//   echo '1.5 6.125 1.5 -0.125 3 -0.5' | cagekit query C.json --radius 0.125 --budget 3
//   echo '1.5 6.125 3.0 -0.1875 1.5 -0.125' | cagekit query C.json --radius 0.125 --budget 3
//   U = {"vertices": [[0,0],[6,0],[6,5],[5,5],[5,1],[1,1],[1,5],[0,5]]}
//   echo '4.75 3.0 6.25 0.0 3.28125 3.671875' | cagekit query U.json --radius 0.25   (40 s)
//   echo '-0.125 3 6.125 3 3 -0.125' | cagekit query U.json --radius 0.125 --budget 3
//   E = {"vertices": [[0,0],[4,0],[4,1],[1,1],[1,2],[3,2],[3,3],[1,3],[1,4],[4,4],[4,5],[0,5]]}
//   echo '4.125 0.5 4.125 4.5 -0.125 2.5' | cagekit query E.json --radius 0.125 --budget 3
//   dumbbell = {"vertices": [[0,0],[3,0],[3,1],[5,1],[5,0],[8,0],[8,3],[5,3],[5,2],[3,2],[3,3],[0,3]]}
//   echo '4 -0.25 4 3.25 -0.25 1.5' | cagekit query dumbbell.json --radius 0.25 --budget 5
//     (a, b exactly at the critical distance 3 + 2R across the bar, c touching the left end)
// expected: not-caging on every line (the square slides up between a and b, whatever c does
// below it — with c at (10, 10) query does say not-caging; T slides left under/over the pinching pair until it
// leaves the bar's end; C slides right until the pair leaves the left lip at x = 0; U slides
// down, the pair pinching its right arm of width 1 = 1.5 - 2R, until it leaves the arm's top,
// or up between the outer walls; E slides down along its spine and the arms' ends; the dumbbell
// slides right, a and b sliding along the faces of the left bell, which is exactly 3 = 3.5 - 2R high),
// as the same pairs alone already give (`echo '1.5 6.125 1.5 -0.125' | ... C.json` prints
// not-caging); `check` says unknown on each.
// actual: "error: internal: disk-finger arrangement #1 could not be decided by the certifying
// search (time limit; sandwich: sandwich k=512: a finger lies inside the outer bound; ...)", exit 1.
// Cause: the lift-off gives up when the contact normals are opposed and no translation along
// the pinch was tried. Fixed (src/two_finger/disk_fingers.cpp, straight_escape): for a line no
// level decides, the hand is translated to infinity along a side of P (either sense), every
// finger keeping distance >= R from P, checked exactly (touching fingers slide at distance R).
TEST(HuntDisks, ThreeDiskFingersPinchingAnArmAreAnswered) {
  struct Case {
    const char* shape;
    const char* line;
    const char* radius;
  };
  const Shape square{"square", {{0, 0}, {4, 0}, {4, 4}, {0, 4}}};
  for (const Case& c : {Case{"square", "-0.5 3 4.5 3 2 -2", "0.5"}, Case{"square", "-0.125 1 4.125 3 2 -2", "0.125"},
                        Case{"U", "-0.125 3 6.125 3 3 -0.125", "0.125"}, Case{"E", "4.125 0.5 4.125 4.5 -0.125 2.5", "0.125"},
                        Case{"T", "5 1.125 5 -0.125 1 -0.5", "0.125"}, Case{"dumbbell", "4 -0.25 4 3.25 -0.25 1.5", "0.25"},
                        Case{"C", "1.5 6.125 1.5 -0.125 3 -0.5", "0.125"},
                        Case{"C", "1.5 6.125 3.0 -0.1875 1.5 -0.125", "0.125"},
                        Case{"U", "4.75 3.0 6.25 0.0 3.28125 3.671875", "0.25"}}) {
    const std::string file =
        write_json(std::string(c.shape) == "square" ? square.v : hunt_shape(c.shape).v, c.shape);
    const auto q = run_lines("query", file, {"--radius", c.radius, "--budget", "3"}, {c.line});
    EXPECT_EQ(q.exit_code, 0) << c.shape << " '" << c.line << "' --radius " << c.radius << ": " << q.err;
    EXPECT_EQ(q.out, std::vector<std::string>{"not-caging"}) << c.shape << " '" << c.line << "' --radius " << c.radius;
  }
}
