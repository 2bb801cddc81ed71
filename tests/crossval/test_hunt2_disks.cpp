// SPDX-License-Identifier: GPL-3.0-or-later
// Session-6 hunt (docs/testing.md, finding 5), disk fingers: three disks touching P exactly
// (centre = vertex + R u with a rational unit vector u, or edge point + R n), on hand shapes
// scaled by 8 and R = 1105/2048 or 1105/256 (then R u is a double for every u with denominator
// 1, 5, 13 or 17), and two disks at the radius where the flask's mouth closes (a pocket of
// P ⊕ D_R appears). scripts/hunt2_disks.py is the random sweep these lines come from.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

std::vector<Point2> times8(const std::string& name) {
  auto v = hunt_shape(name).v;
  for (auto& p : v) p = {8 * p.x, 8 * p.y};
  return v;
}

const std::vector<Point2> kSquare8 = {{0, 0}, {32, 0}, {32, 32}, {0, 32}};
const std::vector<Point2> kRhomb8 = {{0, 0}, {32, 24}, {64, 0}, {32, -24}};

struct Line {
  std::vector<Point2> shape;
  const char* name;
  double r;
  const char* line;
};

}  // namespace

// FIXED (valid lines without a verdict): three disks touching P (at vertices or edges) whose
// only free first-order translations lie in a narrow cone, or are tangent to some contacts,
// stopped `query --radius` with exit 1 ("could not be decided by the certifying search ...
// a finger lies inside the outer bound"), e.g. the U scaled by 8 (slot 32 wide):
//   echo '-0.25390625 40.47607421875 48.32373046875 -0.431640625 8.0 40.53955078125' |
//     cagekit query U8.json --radius 0.53955078125
// (a touches the vertex (0, 40) from the upper left, b the vertex (48, 0) from the lower right,
// c the vertex (8, 40) from above). Expected not-caging: the hand translated by (1, 0.6)·s moves
// away from all three contacts. Cause: the lift-off translation (src/two_finger/disk_fingers.cpp)
// used the sum of one nearest-point direction per finger, (0.12, 0.99) here, which moves b into
// P. Now every contact direction, their tangents and 256 directions are ordered by the worst
// first-order clearance and the best ones tried at several lengths (exact checks decide).
// Every map of a line (quarter turn, mirror) must give the same verdict, and check must never
// certify caging.
TEST(Hunt2Disks, TouchingThreeDiskHandsAreLiftedOffThroughANarrowCone) {
  const double r1 = 1105.0 / 2048, r2 = 1105.0 / 256;
  const std::vector<Line> lines = {
      {times8("U"), "U", r1, "-0.25390625 40.47607421875 48.32373046875 -0.431640625 8.0 40.53955078125"},
      {times8("U"), "U", r2, "-2.03125 -3.80859375 50.58984375 43.453125 37.9248046875 44.98046875"},
      {times8("triangle"), "triangle", r1, "-0.53955078125 18.0 32.431640625 0.32373046875 -0.47607421875 -0.25390625"},
      {times8("plus"), "plus", r1, "16.47607421875 24.25390625 7.568359375 -0.32373046875 0.0 7.46044921875"},
      // tangent directions (a finger on a vertex lifts off at second order, one on an edge slides)
      {kSquare8, "square", r2, "33.66015625 -3.984375 -1.66015625 35.984375 -4.31640625 8.0"},
      {kRhomb8, "rhomb", r2, "36.7607421875 26.5390625 -3.453125 -2.58984375 67.453125 2.58984375"},
      {times8("octagon"), "octagon", r1, "16.32373046875 24.431640625 7.67626953125 -0.431640625 -7.0 -6.0"},
      {times8("octagon"), "octagon", r2, "27.453125 5.41015625 28.7607421875 13.4609375 -3.453125 18.58984375"},
      {times8("hourglass"), "hourglass", r1, "-0.47607421875 72.25390625 48.431640625 72.32373046875 48.47607421875 47.74609375"},
      {times8("hourglass"), "hourglass", r2, "52.31640625 18.0 51.984375 25.66015625 -4.31640625 6.0"},
      {times8("hourglass"), "hourglass", r2, "52.31640625 72.0 51.984375 73.66015625 -3.984375 46.33984375"},
  };
  std::size_t answered = 0;
  for (const auto& l : lines) {
    const auto f = parse_line(l.line);
    struct Scene {
      const char* map;
      std::vector<Point2> v;
      std::vector<Point2> f;
    };
    std::vector<Scene> scenes = {{"identity", l.shape, f}, {"rot90", l.shape, f}, {"mirror", l.shape, f}};
    for (auto& p : scenes[1].v) p = {-p.y, p.x};
    for (auto& p : scenes[1].f) p = {-p.y, p.x};
    for (auto& p : scenes[2].v) p = {-p.x, p.y};
    for (auto& p : scenes[2].f) p = {-p.x, p.y};
    for (const auto& s : scenes) {
      const std::string file = write_json(s.v, l.name);
      const std::string text = line_of(s.f);
      const auto q = run_lines("query", file, {"--radius", fmt(l.r), "--budget", "2"}, {text});
      ASSERT_EQ(q.out.size(), 1u) << s.map << ": echo '" << text << "' | cagekit query " << file << " --radius " << fmt(l.r)
                                  << "  -> exit " << q.exit_code << ": " << q.err;
      EXPECT_EQ(q.out[0], "not-caging") << s.map << ": echo '" << text << "' | cagekit query " << file << " --radius " << fmt(l.r);
      EXPECT_EQ(q.exit_code, 0) << q.err;
      answered += q.out[0] == "not-caging";
      if (s.map == std::string("identity")) {
        const auto k = run_lines("check", file, {"--radius", fmt(l.r), "--budget", "0.5"}, {text});
        ASSERT_EQ(k.out.size(), 1u) << k.err;
        EXPECT_NE(k.out[0], "caging") << "echo '" << text << "' | cagekit check " << file << " --radius " << fmt(l.r);
      }
    }
  }
  std::printf("[hunt2-disks] %zu of %zu touching three-disk lines (and maps) answered not-caging\n", answered,
              3 * lines.size());
}

// FIXED (valid lines without a verdict; session-7, docs/testing.md finding 5): three disks
// touching P whose contact normals positively span the plane, so that no translation lifts the
// hand off: `scripts/hunt2_disks.py 3 10 5 1 3` left 21 of 180 lines with exit 1, e.g.
//   echo '-3.453125 42.58984375 -3.453125 -2.58984375 52.31640625 30.0' | cagekit query U8.json --radius 4.31640625
// Now decided not-caging through a rotation about a centre where every contact separates
// (src/two_finger/disk_rotation.cpp: exact swept arcs, the rotated hand rounded and decided at a
// slightly larger radius). Every map of a line must give the same verdict, check never caging.
TEST(Hunt2Disks, TouchingHandsWhoseContactNormalsSpanThePlaneAreRotatedOff) {
  const double r1 = 1105.0 / 2048, r2 = 1105.0 / 256;
  const std::vector<Line> lines = {
      {times8("U"), "U", r2, "-3.453125 42.58984375 -3.453125 -2.58984375 52.31640625 30.0"},
      {times8("hourglass"), "hourglass", r1, "-0.53955078125 12.0 48.431640625 24.32373046875 48.498046875 -0.20751953125"},
      {times8("plus"), "plus", r1, "16.498046875 -0.20751953125 7.67626953125 24.431640625 -0.53955078125 16.0"},
      {kRhomb8, "rhomb", r2, "-3.453125 -2.58984375 68.31640625 0.0 34.03125 27.80859375"},
  };
  for (const auto& l : lines) {
    const auto f = parse_line(l.line);
    std::vector<std::pair<std::vector<Point2>, std::vector<Point2>>> scenes = {{l.shape, f}, {l.shape, f}, {l.shape, f}};
    for (auto& p : scenes[1].first) p = {-p.y, p.x};
    for (auto& p : scenes[1].second) p = {-p.y, p.x};
    for (auto& p : scenes[2].first) p = {-p.x, p.y};
    for (auto& p : scenes[2].second) p = {-p.x, p.y};
    for (std::size_t k = 0; k < scenes.size(); ++k) {
      const std::string file = write_json(scenes[k].first, l.name);
      const std::string text = line_of(scenes[k].second);
      const auto q = run_lines("query", file, {"--radius", fmt(l.r), "--budget", "2"}, {text});
      ASSERT_EQ(q.out.size(), 1u) << "echo '" << text << "' | cagekit query " << file << " --radius " << fmt(l.r) << ": " << q.err;
      EXPECT_EQ(q.out[0], "not-caging") << "echo '" << text << "' | cagekit query " << file << " --radius " << fmt(l.r);
      if (k == 0) {
        const auto c = run_lines("check", file, {"--radius", fmt(l.r), "--budget", "0.5"}, {text});
        ASSERT_EQ(c.out.size(), 1u) << c.err;
        EXPECT_NE(c.out[0], "caging") << "echo '" << text << "' | cagekit check " << file << " --radius " << fmt(l.r);
      }
    }
  }
}

// Two disks at the radius where the flask's mouth (width 1) closes: at R = 1/2 exactly a disk in
// the cavity still slides out touching both walls (the free space is closed), at R = 1/2 + 2^-20
// it is in a bounded pocket of F_R and cages alone, at R = 1/2 - 2^-20 it leaves with room.
TEST(Hunt2Disks, FlaskMouthAtTheCriticalRadius) {
  const std::string file = write_json(hunt_shape("flask").v, "flask");
  struct Case {
    const char* r;
    std::vector<std::string> lines;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"0.5", {"6 5 6 20", "6 9.5 6 20", "6 5 6 10.5", "6 5 6 5"}, {"not-caging", "not-caging", "not-caging", "not-caging"}},
      {"0.50000095367431640625", {"6 5 6 20", "6 5 6 10.5", "3 5 9 5", "6 5 6 5", "6 5 6 20 6 -5"},
       {"caging", "caging", "caging", "caging", "caging"}},
      {"0.49999904632568359375", {"6 5 6 20", "6 9.5 6 20", "6 5 6 10.5"}, {"not-caging", "not-caging", "not-caging"}},
  };
  for (const auto& c : cases) {
    const auto q = run_lines("query", file, {"--radius", c.r, "--budget", "5"}, c.lines);
    EXPECT_EQ(q.exit_code, 0) << "R = " << c.r << ": " << q.err;
    ASSERT_EQ(q.out.size(), c.lines.size()) << "R = " << c.r << ": " << q.err;
    for (std::size_t i = 0; i < c.lines.size(); ++i)
      EXPECT_EQ(q.out[i], c.expect[i]) << "echo '" << c.lines[i] << "' | cagekit query " << file << " --radius " << c.r;
  }
}

// FIXED (valid lines without a verdict): a disk exactly in the flask's mouth (touching both
// walls, R = 1/2) and a second disk touching the bottom from below:
//   echo '6 9.5 6 -0.5' | cagekit query examples/flask.json --radius 0.5
// expected not-caging: P moves up (a enters the cavity, b drops away), rotates about a's centre
// until b is beside P, and a leaves through the mouth touching both walls. It was "error:
// internal: disk-finger arrangement #1 could not be decided by the certifying search (time limit;
// sandwich: sandwich k=512: a finger lies inside the outer bound ...)", exit 1, at every --budget:
// the passage has zero width (no certifier cell is surely free there), no translation lifts the
// hand off, and every outer bound P ⊕ Q_out closes the mouth. The same at R = 1/2 - 2^-20, and
//   echo '3 5 9 5' | ... --radius 0.5          (both disks in the cavity)
//   echo '6 5 6 20 6 -5' | ... --radius 0.5    (a in the cavity, b above, c below).
// Now decided by the exact quarter-turn escape (src/two_finger/disk_fingers.cpp,
// quarter_turn_escape: a translation, a quarter turn about a finger or a midpoint, then the
// straight escape; swept segments, arcs and rays checked exactly), e.g. for the first line
// translate by (0, -2.5), turn by +90 degrees about (6, 7), then up through the mouth.
TEST(Hunt2Disks, DisksThatLeaveTheFlaskThroughItsMouthAfterARotationAreAnswered) {
  const std::string file = write_json(hunt_shape("flask").v, "flask");
  for (const char* r : {"0.5", "0.49999904632568359375"}) {
    const auto q = run_lines("query", file, {"--radius", r, "--budget", "10"}, {"6 9.5 6 -0.5", "3 5 9 5", "6 5 6 20 6 -5"});
    EXPECT_EQ(q.exit_code, 0) << q.err;
    ASSERT_EQ(q.out.size(), 3u) << q.err;
    for (const auto& o : q.out) EXPECT_EQ(o, "not-caging");
  }
}
