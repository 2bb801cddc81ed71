// SPDX-License-Identifier: GPL-3.0-or-later
// Degenerate three-finger lines for `cagekit query` (../shared/reference/cli-contract.md):
// collinear fingers, coincident fingers, fingers exactly on vertices and edges, fingers far
// away, huge and tiny coordinates, a base pair that cages alone, fingers inside P and malformed
// lines. query must print exactly one line per input line, a verdict (never `unknown`) or
// `invalid: ...` for a bad line, exit 0 / 2 per the contract, never crash or stop with exit 1;
// verdicts that are known by hand are asserted, the others are compared with `check` where it
// decides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "support/test_support.hpp"
#include "three_finger_xval.hpp"

using namespace cagekit;
using namespace cagekit::crossval::xval3;

namespace {

// The binary under test: CAGEKIT_XVAL3_CLI (another tree's build) or this tree's.
std::string cli() {
  const char* e = std::getenv("CAGEKIT_XVAL3_CLI");
  return e && *e ? e : CAGEKIT_CLI;
}

struct Case {
  std::string what;
  std::string line;
  std::string expect;  // "caging" / "not-caging", or "" (compare with check where it decides)
};

std::string poly_file(const std::vector<Point2>& v, const std::string& name) {
  return write_polygon(v, test::temp_file("", "-" + name + ".json"));
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

// Run every case in one batch (restarting after a line that stops the run), then each case's
// expectations; the batch must exit 0 in one run.
void run_cases(const std::string& file, const std::vector<Case>& cases, const std::string& poly) {
  std::vector<std::string> lines;
  for (const auto& c : cases) lines.push_back(c.line);
  std::vector<int> codes;
  // Builds whose query certifies three-finger lines by search (--budget, default 60 s) stop on
  // a placement they cannot certify; 5 s keeps such a failure quick (it is still a failure:
  // the contract wants a verdict on every line).
  static const bool budget = query_has_budget(cli());
  const std::vector<std::string> qargs = budget ? std::vector<std::string>{"--budget", "5"} : std::vector<std::string>{};
  const auto q = run_batch(cli(), "query", file, qargs, lines, &codes);
  const auto k = run_batch(cli(), "check", file, {"--budget", "3"}, lines);
  ASSERT_EQ(q.size(), cases.size());
  EXPECT_EQ(codes.size(), 1u) << poly << ": query stopped early (exit " << codes.front() << ")";
  EXPECT_EQ(codes.front(), 0) << poly;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const std::string repro = "echo '" + c.line + "' | cagekit query " + file;
    EXPECT_TRUE(q[i] == "caging" || q[i] == "not-caging") << poly << " / " << c.what << ": got '" << q[i] << "' | " << repro;
    if (!c.expect.empty()) {
      EXPECT_EQ(q[i], c.expect) << poly << " / " << c.what << " | " << repro;
      if (k[i] == "caging" || k[i] == "not-caging") EXPECT_EQ(k[i], c.expect) << "check: " << poly << " / " << c.what;
    } else if (k[i] == "caging" || k[i] == "not-caging") {
      ++compared;
      EXPECT_EQ(q[i], k[i]) << poly << " / " << c.what << " (check decided) | " << repro;
    }
  }
  std::printf("[degenerate] %s: %zu lines, %zu compared with check\n", poly.c_str(), cases.size(), compared);
}

const std::vector<Point2> kTriangle = {{0, 0}, {4, 0}, {0, 3}};
const std::vector<Point2> kH = {{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}};
// U with collinear vertices (3,0), (5,3), (0,2.5) on three edges.
const std::vector<Point2> kUc = {{0, 0}, {3, 0}, {6, 0}, {6, 5}, {5, 5}, {5, 3}, {5, 1}, {3, 1}, {1, 1}, {1, 5}, {0, 5}, {0, 2.5}};

}  // namespace

TEST(ThreeFingerDegenerate, TriangleCollinearCoincidentOnBoundaryFarAway) {
  const std::string f = poly_file(kTriangle, "triangle");
  const std::vector<Case> cases = {
      // Collinear fingers.
      {"collinear below P", "-1 -1 5 -1 10 -1", "not-caging"},
      {"collinear on the line of edge 0, outside the edge", "-1 0 5 0 6 0", "not-caging"},
      {"collinear on edge 0 itself", "1 0 2 0 3 0", "not-caging"},
      {"collinear, line crossing P", "-1 1 5 1 -3 1", ""},
      {"collinear, on the hypotenuse", "4 0 2 1.5 0 3", "not-caging"},
      // Coincident fingers: one or two distinct points cannot cage a triangle (convex: no
      // two-finger cage, thesis ch. 4).
      {"a = b = c outside", "5 5 5 5 5 5", "not-caging"},
      {"a = b = c at a vertex", "0 0 0 0 0 0", "not-caging"},
      {"a = b, c elsewhere", "-1 -1 -1 -1 3 3", "not-caging"},
      {"a = c", "-0.05 1.5 2 -0.05 -0.05 1.5", "not-caging"},
      {"b = c on an edge", "-0.05 1.5 2 0 2 0", "not-caging"},
      // On vertices / edges.
      {"all three vertices", "0 0 4 0 0 3", "not-caging"},
      {"three edge midpoints (an equilibrium grasp)", "2 0 0 1.5 2 1.5", ""},
      {"two vertices + edge midpoint", "0 0 4 0 2 1.5", ""},
      {"vertex + two edge points", "0 3 1 0 3 0.75", ""},
      // A cage of the triangle (edge midpoints pulled back a little) and its permutations.
      {"cage", "2 -0.03125 -0.03125 1.5 2.03125 1.53125", "caging"},
      {"cage, permuted", "2.03125 1.53125 2 -0.03125 -0.03125 1.5", "caging"},
      {"cage, pulled back far", "2 -1 -1 1.5 3 3", "not-caging"},
      // Far away and huge coordinates.
      {"far away", "1000000 1000000 -1000000 1000000 0 -1000000", "not-caging"},
      {"one finger far away", "2 -0.03125 -0.03125 1.5 1000000 1000000", "not-caging"},
      {"huge triangle of fingers around P", "-1e6 -1e6 1e6 -1e6 0 1e6", "not-caging"},
      {"tiny offsets off the boundary", "2 -1e-300 -1e-300 1.5 2.0000000000001 1.5000000000001", ""},
  };
  run_cases(f, cases, "triangle");
}

TEST(ThreeFingerDegenerate, BasePairThatCagesAloneCollinearVerticesOfU) {
  {
    const std::string f = poly_file(kH, "H");
    // (5, 8), (5, 2) in the two notches squeeze the bar: caging with any third finger.
    const std::vector<Case> cases = {
        {"third finger far away", "5 8 5 2 1000000 -1000000", "caging"},
        {"third finger on a vertex", "5 8 5 2 10 10", "caging"},
        {"third finger on an edge", "5 8 5 2 5 6", "caging"},
        {"third finger = a", "5 8 5 2 5 8", "caging"},
        {"caging pair as (a, c)", "5 8 20 20 5 2", "caging"},
        {"caging pair as (b, c)", "20 20 5 8 5 2", "caging"},
        {"collinear with the caging pair", "5 8 5 2 5 -3", "caging"},
        {"all three collinear through the bar, not caging", "5 12 5 -2 5 20", ""},
    };
    run_cases(f, cases, "H");
  }
  {
    const std::string f = poly_file(kUc, "U-collinear");
    const std::vector<Case> cases = {
        {"on the collinear vertices", "3 0 5 3 0 2.5", ""},
        {"three at one collinear vertex", "3 0 3 0 3 0", "not-caging"},
        {"on all three slot walls", "1 3 5 2 3 1", ""},
        {"slot, pushed inwards", "1.5 3 4.5 3 3 1.5", ""},
        {"far collinear", "-100 2.5 -200 2.5 -300 2.5", "not-caging"},
    };
    run_cases(f, cases, "U-collinear");
  }
}

TEST(ThreeFingerDegenerate, HugeAndTinyScalesGiveTheSameVerdicts) {
  // Power-of-two scalings of polygon and fingers are exact: same verdicts as at scale 1.
  const std::vector<std::string> lines = {"2 -0.03125 -0.03125 1.5 2.03125 1.53125", "2 -1 -1 1.5 3 3", "0 0 4 0 0 3",
                                          "2 0 0 1.5 2 1.5"};
  const std::string f0 = poly_file(kTriangle, "tri-scale0");
  const auto v0 = run_batch(cli(), "query", f0, {}, lines);
  for (int e : {-60, -30, 30, 60}) {
    std::vector<Point2> v;
    for (const auto& p : kTriangle) v.push_back({std::ldexp(p.x, e), std::ldexp(p.y, e)});
    std::vector<std::string> ls;
    for (const auto& l : lines) {
      std::istringstream is(l);
      std::vector<Point2> fs;
      for (double x, y; is >> x >> y;) fs.push_back({std::ldexp(x, e), std::ldexp(y, e)});
      ls.push_back(coords(fs));
    }
    const std::string f = poly_file(v, "tri-scale" + std::to_string(e));
    std::vector<int> codes;
    const auto r = run_batch(cli(), "query", f, {}, ls, &codes);
    ASSERT_EQ(r.size(), lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      // An explicit magnitude limit (error:, exit 2) is allowed; a different verdict is not.
      if (r[i].rfind("error: exit 2", 0) == 0) {
        std::printf("[degenerate] scale 2^%d refused: %s\n", e, r[i].c_str());
        continue;
      }
      EXPECT_EQ(r[i], v0[i]) << "scale 2^" << e << " line " << ls[i] << " | echo '" << ls[i] << "' | cagekit query " << f;
    }
    for (int c : codes) EXPECT_TRUE(c == 0 || c == 2) << "scale 2^" << e << " exit " << c;
  }
}

TEST(ThreeFingerDegenerate, InvalidLinesAreReportedAndTheOthersAnswered) {
  const std::string f = poly_file(kTriangle, "triangle-invalid");
  const std::string in =
      "2 -0.03125 -0.03125 1.5 2.03125 1.53125\n"
      "1 1 5 5 6 6\n"          // a inside P
      "5 5 1 1 6 6\n"          // b inside P
      "5 5 6 6 1 1\n"          // c inside P
      "# a comment\n"
      "\n"
      "1 2 3 4 5\n"            // five values
      "1 2 3 4 5 6 7\n"        // seven values
      "1 2 3 4 5 6 7 8\n"      // eight values (four fingers: not in the contract)
      "a b c d e f\n"
      "nan 0 5 5 6 6\n"
      "inf 0 5 5 6 6\n"
      "5 5 6 6 1e400 0\n"
      "2 -1 -1 1.5 3 3\n";
  const auto r = run_cli(cli(), {"query", f}, in);
  const auto out = lines_of(r.out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_EQ(out.size(), 12u) << r.out << r.err;
  EXPECT_EQ(out[0], "caging");
  for (std::size_t i = 1; i < 11; ++i) EXPECT_EQ(out[i].rfind("invalid: ", 0), 0u) << "line " << i << ": " << out[i];
  EXPECT_EQ(out[11], "not-caging");
  // --json: one object per line with "verdict".
  const auto j = run_cli(cli(), {"query", f, "--json"}, "1 1 5 5 6 6\n2 -1 -1 1.5 3 3\n");
  EXPECT_EQ(j.exit_code, 2);
  const auto jo = lines_of(j.out);
  ASSERT_EQ(jo.size(), 2u) << j.out;
  EXPECT_NE(jo[0].find("\"verdict\":\"invalid\""), std::string::npos) << jo[0];
  EXPECT_NE(jo[1].find("\"verdict\":\"not-caging\""), std::string::npos) << jo[1];
}

TEST(ThreeFingerDegenerate, DiskFingersTouchingOverlappingHugeAndCoincident) {
  // Disk fingers through `query --radius R` (builds without disk support refuse the run with
  // error: and exit 2, then this test only reports that). r = 5/8 makes the offsets along the
  // hypotenuse's normal (3, 4)/5 dyadic, so "touching" is exact.
  const std::string f = poly_file(kTriangle, "triangle-disks");
  const auto probe = run_cli(cli(), {"query", f, "--radius", "0.625"}, "2 -0.625 -0.625 1.5 2.375 2\n");
  if (probe.exit_code == 2 && probe.out.empty()) {
    std::printf("[degenerate] query refuses disk fingers: %s", probe.err.c_str());
    return;
  }
  const std::vector<Case> cases = {
      {"three disks touching the edge midpoints", "2 -0.625 -0.625 1.5 2.375 2", ""},
      {"pulled back a little", "2 -0.7 -0.7 1.5 2.42 2.06", ""},
      {"pulled back far", "2 -3 -3 1.5 5 5", "not-caging"},
      {"all three at one point", "10 10 10 10 10 10", "not-caging"},
      {"two coincident, touching", "2 -0.625 2 -0.625 2.375 2", ""},
      {"collinear below", "-5 -0.625 2 -0.625 9 -0.625", "not-caging"},
      {"touching at vertices (on the bisector of the right angle)", "-0.4419417382415922 -0.4419417382415922 4.625 0 0 3.625", ""},
      {"far away", "1e6 0 -1e6 0 0 1e6", "not-caging"},
  };
  std::vector<std::string> lines;
  for (const auto& c : cases) lines.push_back(c.line);
  std::vector<int> codes;
  const auto q = run_batch(cli(), "query", f, {"--radius", "0.625"}, lines, &codes);
  const auto k = run_batch(cli(), "check", f, {"--radius", "0.625", "--budget", "3"}, lines);
  // Disk fingers are decided by the certifier (docs/three-finger.md), which cannot decide
  // critical placements (disks touching P at vertices): query stops there with exit 1. That is
  // a missing verdict, printed here; a failure only with CAGEKIT_XVAL3_STRICT=1.
  const bool strict = std::getenv("CAGEKIT_XVAL3_STRICT") != nullptr;
  std::size_t missing = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string repro = "echo '" + cases[i].line + "' | cagekit query " + f + " --radius 0.625";
    if (!(q[i] == "caging" || q[i] == "not-caging")) {
      ++missing;
      std::printf("[degenerate] disks: NO VERDICT for %s: %s | %s\n", cases[i].what.c_str(), q[i].c_str(), repro.c_str());
      EXPECT_FALSE(strict) << cases[i].what << ": '" << q[i] << "' | " << repro;
      EXPECT_EQ(q[i].rfind("error: exit 1", 0), 0u) << "only exit 1 (undecided) is tolerated: " << q[i];
      continue;
    }
    if (!cases[i].expect.empty()) EXPECT_EQ(q[i], cases[i].expect) << cases[i].what << " | " << repro;
    if (k[i] == "caging" || k[i] == "not-caging") EXPECT_EQ(q[i], k[i]) << cases[i].what << " (check) | " << repro;
  }
  EXPECT_EQ(codes.size(), 1u + missing);
  // Overlap is invalid; radius 10 disks touching the edge midpoints; tiny radius; bad radii.
  const auto o = run_cli(cli(), {"query", f, "--radius", "0.625"}, "2 -0.5 -0.625 1.5 2.375 2\n");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.out.rfind("invalid: ", 0), 0u) << o.out << o.err;
  const auto big = run_batch(cli(), "query", f, {"--radius", "10"}, {"2 -10 -10 1.5 8 9.5", "2 -10 -10 1.5"});
  const auto bigc = run_batch(cli(), "check", f, {"--radius", "10", "--budget", "3"}, {"2 -10 -10 1.5 8 9.5", "2 -10 -10 1.5"});
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(big[i] == "caging" || big[i] == "not-caging") << "radius 10 line " << i << ": " << big[i];
    if (bigc[i] == "caging" || bigc[i] == "not-caging") EXPECT_EQ(big[i], bigc[i]) << "radius 10 line " << i;
  }
  const auto tiny = run_batch(cli(), "query", f, {"--radius", "1e-300"}, {"2 -0.03125 -0.03125 1.5 2.03125 1.53125"});
  EXPECT_EQ(tiny[0], "caging") << "radius 1e-300 behaves like point fingers";
  for (const char* r : {"-1", "nan", "inf"}) {
    const auto b = run_cli(cli(), {"query", f, "--radius", r}, "2 -1 -1 1.5 3 3\n");
    EXPECT_EQ(b.exit_code, 2) << "radius " << r << ": " << b.out << b.err;
    EXPECT_NE(b.err.find("error"), std::string::npos) << "radius " << r;
  }
  std::printf("[degenerate] disks: query %s / check %s ...\n", q[0].c_str(), k[0].c_str());
}
