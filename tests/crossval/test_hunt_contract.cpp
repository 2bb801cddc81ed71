// SPDX-License-Identifier: GPL-3.0-or-later
// Hunt for wrong verdicts, part 3: the batch contract of `cagekit query` / `check`
// (../shared/reference/cli-contract.md) in corners earlier tests did not pin down — CRLF line
// ends, tabs, signs and exponents, '-0', whitespace-only lines, a last line without a newline,
// the JSON "line" numbers counting skipped lines, a long mixed batch, invalid lines with --json,
// --radius and --structure —, the fixed-distance structure (`preprocess` + `query --structure`)
// against the direct exact decision at base distances that are exact in double, with the fingers
// in every order, and structure files that must be refused. DISABLED_ tests reproduce real
// contract deviations (comment above each: command, expected, actual).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "cagekit/geometry/kernel.hpp"
#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

const std::vector<Point2> kHourglass = hunt_shape("hourglass").v;

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST(HuntContract, LineEndsWhitespaceSignsAndExponents) {
  const std::string file = write_json(kHourglass, "hourglass");
  // Raw input lines (numbered from 1 for --json) and the verdicts of the non-skipped ones.
  const std::string in =
      "1.5 4.5 4.5 4.5\r\n"              // 1 caging (CRLF)
      "\r\n"                             // 2 blank (CR only)
      "# a comment\r\n"                  // 3 comment
      " \t \n"                           // 4 whitespace only
      "\t+1.5\t4.5  45e-1 4.5 \t\n"      // 5 caging (tabs, '+', exponent, trailing blanks)
      "-1 4.5 7 4.5\n"                   // 6 not-caging
      "-0 4.5 6 4.5\n"                   // 7 not-caging: '-0', and exactly the critical distance 6
      "1.5E0 4.50 4.5 0.45e1\n"          // 8 caging
      "\n"                               // 9 blank
      "1.5 4.5 4.5 4.5 3 20\r\n"         // 10 caging (three fingers, the pair cages alone)
      "-1 4.5 7 4.5 3 20";               // 11 not-caging, no final newline
  const std::vector<std::string> words = {"caging", "caging", "not-caging", "not-caging", "caging", "caging", "not-caging"};
  const std::vector<std::size_t> numbers = {1, 5, 6, 7, 8, 10, 11};
  const auto r = test::run_cli({"query", file}, in);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(split_lines(r.out), words) << r.out;
  const auto j = test::run_cli({"query", file, "--json"}, in);
  EXPECT_EQ(j.exit_code, 0) << j.err;
  const auto jl = split_lines(j.out);
  ASSERT_EQ(jl.size(), words.size()) << j.out;
  for (std::size_t i = 0; i < jl.size(); ++i) {
    const auto o = nlohmann::json::parse(jl[i]);
    EXPECT_EQ(o.at("verdict").get<std::string>(), words[i]) << jl[i];
    EXPECT_EQ(o.at("line").get<std::size_t>(), numbers[i]) << jl[i];
    if (i < 5) EXPECT_TRUE(o.contains("kind")) << "two-finger --json line without \"kind\": " << jl[i];
  }
  // check reads the same lines the same way (its verdicts may be unknown).
  const auto k = test::run_cli({"check", file, "--budget", "1"}, in);
  EXPECT_EQ(k.exit_code, 0) << k.err;
  const auto kl = split_lines(k.out);
  ASSERT_EQ(kl.size(), words.size()) << k.out;
  for (std::size_t i = 0; i < kl.size(); ++i)
    EXPECT_TRUE(kl[i] == words[i] || kl[i] == "unknown") << "check line " << numbers[i] << ": " << kl[i];
}

TEST(HuntContract, LongMixedBatchKeepsOrderAndCount) {
  // 12,000 two-finger and 1,000 three-finger lines, with comments and blank lines between:
  // exactly one output line per arrangement, in input order, equal to the verdicts of the same
  // lines answered one small batch per kind.
  const Shape s = hunt_shape("dumbbell");
  const std::string file = write_json(s.v, s.name);
  std::mt19937_64 rng(test::test_seed(99));
  const auto c = candidates(Polygon::from_vertices(s.v), rng);
  std::uniform_int_distribution<std::size_t> u(0, c.size() - 1);
  std::vector<std::string> two, three;
  for (int k = 0; k < 200; ++k) two.push_back(line_of({c[u(rng)], c[u(rng)]}));
  for (int k = 0; k < 100; ++k) three.push_back(line_of({c[u(rng)], c[u(rng)], c[u(rng)]}));
  const auto r2 = run_lines("query", file, {}, two);
  const auto r3 = run_lines("query", file, {}, three);
  ASSERT_EQ(r2.out.size(), two.size()) << r2.err;
  ASSERT_EQ(r3.out.size(), three.size()) << r3.err;
  std::size_t caging = std::count(r2.out.begin(), r2.out.end(), "caging") + std::count(r3.out.begin(), r3.out.end(), "caging");
  EXPECT_GT(caging, 20u);
  std::string in;
  std::vector<std::string> expect;
  for (int k = 0; k < 13000; ++k) {
    if (k % 13 == 5) {
      const std::size_t i = u(rng) % three.size();
      in += three[i] + "\n";
      expect.push_back(r3.out[i]);
    } else {
      const std::size_t i = u(rng) % two.size();
      in += two[i] + (k % 3 ? "\n" : "\r\n");
      expect.push_back(r2.out[i]);
    }
    if (k % 97 == 0) in += "# progress " + std::to_string(k) + "\n\n";
  }
  const auto r = test::run_cli({"query", file}, in);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto got = split_lines(r.out);
  ASSERT_EQ(got.size(), expect.size());
  std::size_t diff = 0;
  for (std::size_t i = 0; i < got.size(); ++i) diff += got[i] != expect[i];
  EXPECT_EQ(diff, 0u) << "verdicts differ from the small batches on " << diff << " of " << got.size() << " lines";
}

TEST(HuntContract, InvalidLinesWithJsonRadiusAndStructure) {
  const std::string hg = write_json(kHourglass, "hourglass");
  // Disk fingers: a centre outside P whose disk meets int P is invalid, touching is not.
  {
    const std::vector<std::string> lines = {"1.5 4.5 4.5 4.5", "1.75 4.5 4.25 4.5", "1 2 3 4 # trailing comment",
                                            "-0.25 4.5 6.25 4.5"};
    const auto r = run_lines("query", hg, {"--radius", "0.25", "--json"}, lines);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    ASSERT_EQ(r.out.size(), lines.size()) << r.err;
    const std::vector<std::string> want = {"caging", "invalid", "invalid", "not-caging"};
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto o = nlohmann::json::parse(r.out[i]);
      EXPECT_EQ(o.at("verdict").get<std::string>(), want[i]) << lines[i] << " -> " << r.out[i];
      if (want[i] == "invalid") EXPECT_FALSE(o.value("reason", std::string()).empty()) << r.out[i];
    }
    const auto k = run_lines("check", hg, {"--radius", "0.25", "--budget", "1"}, lines);
    EXPECT_EQ(k.exit_code, 2);
    ASSERT_EQ(k.out.size(), lines.size());
    EXPECT_EQ(k.out[1].rfind("invalid: ", 0), 0u) << k.out[1];
    EXPECT_EQ(k.out[2].rfind("invalid: ", 0), 0u) << k.out[2];
  }
  // With a structure: invalid lines stay per-line, the others are answered.
  {
    const std::vector<Point2> hex = hunt_shape("hexagon").v;
    const std::string file = write_json(hex, "hexagon");
    const std::string st = test::temp_file("", ".cks.json");
    const auto p = test::run_cli({"preprocess", file, "--distance", "5", "-o", st});
    ASSERT_EQ(p.exit_code, 0) << p.err;
    const std::vector<std::string> lines = {"-0.5 -0.5 4.5 -0.5 2 4.5", "2 2 7 2 2 5", "-0.5 -0.5 4.5 -0.5 2", "x 0 1 1 2 2",
                                            "-0.5 -0.5 4.5 -0.5 2 4.5"};
    const auto r = run_lines("query", file, {"--structure", st}, lines);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    ASSERT_EQ(r.out.size(), lines.size()) << r.err;
    EXPECT_TRUE(r.out[0] == "caging" || r.out[0] == "not-caging") << r.out[0];
    EXPECT_EQ(r.out[1], "invalid: finger a penetrates the polygon");
    EXPECT_EQ(r.out[2].rfind("invalid: wrong number of values", 0), 0u) << r.out[2];
    EXPECT_EQ(r.out[3].rfind("invalid: not a number", 0), 0u) << r.out[3];
    EXPECT_EQ(r.out[4], r.out[0]);
  }
}

TEST(HuntContract, BadStructureFilesAreRefusedWithExitTwo) {
  const std::vector<Point2> hex = hunt_shape("hexagon").v;
  const std::string file = write_json(hex, "hexagon");
  const std::string st = test::temp_file("", ".cks.json");
  ASSERT_EQ(test::run_cli({"preprocess", file, "--distance", "5", "-o", st}).exit_code, 0);
  const std::string text = slurp(st);
  const auto j = nlohmann::json::parse(text);
  auto with = [&](const std::function<void(nlohmann::json&)>& f) {
    nlohmann::json k = j;
    f(k);
    return test::temp_file(k.dump(), ".cks.json");
  };
  struct Bad {
    const char* what;
    std::string path;
    std::vector<std::string> extra;
    std::string polygon;
  };
  const std::vector<Point2> rotated = {hex[1], hex[2], hex[3], hex[4], hex[5], hex[0]};
  const std::vector<Bad> bad = {
      {"truncated", test::temp_file(text.substr(0, text.size() / 2), ".cks.json"), {}, file},
      {"empty", test::temp_file("", ".cks.json"), {}, file},
      {"a JSON array", test::temp_file("[1, 2]", ".cks.json"), {}, file},
      {"version 3", with([](nlohmann::json& k) { k["version"] = 3; }), {}, file},
      {"format", with([](nlohmann::json& k) { k["format"] = "other"; }), {}, file},
      {"d changed", with([](nlohmann::json& k) { k["d"] = 4; }), {}, file},
      {"d negative", with([](nlohmann::json& k) { k["d"] = -5; k["d_exact"] = "-5"; }), {}, file},
      {"d_exact garbage", with([](nlohmann::json& k) { k["d_exact"] = "abc"; }), {}, file},
      {"no events", with([](nlohmann::json& k) { k.erase("events"); }), {}, file},
      {"event index out of range", with([](nlohmann::json& k) { k["intervals"][0]["from_event"] = 1000000; }), {}, file},
      {"sample_t zero denominator", with([](nlohmann::json& k) { k["intervals"][0]["sample_t"] = "1/0"; }), {}, file},
      {"sample_t null", with([](nlohmann::json& k) { k["intervals"][0]["sample_t"] = nullptr; }), {}, file},
      {"missing file", "/nonexistent/hunt.cks.json", {}, file},
      {"a directory", "/tmp", {}, file},
      {"another start vertex", st, {}, write_json(rotated, "hex-rotated")},
      {"with --radius", st, {"--radius", "0.5"}, file},
      {"non-convex polygon", st, {}, write_json(hunt_shape("U").v, "U")},
  };
  for (const auto& b : bad) {
    std::vector<std::string> args = {"query", b.polygon, "--structure", b.path};
    args.insert(args.end(), b.extra.begin(), b.extra.end());
    const auto r = test::run_cli(args, "-0.5 -0.5 4.5 -0.5 2 4.5\n");
    EXPECT_EQ(r.exit_code, 2) << b.what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error:", 0), 0u) << b.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.what << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << b.what << ": " << r.out;
  }
}

TEST(HuntContract, StructureAgreesWithTheDirectDecisionInEveryFingerOrder) {
  // Convex polygons and base distances at which preprocess accepts them (no two vertices at
  // distance exactly d); base pairs at exactly d along (1,0), (0,1), (3/5, 4/5)-type directions
  // (exact in double for these d), starting near ∂P (base fingers not exactly on ∂P); the third
  // finger near or on ∂P. The six finger
  // orders of every line must give the direct verdict.
  struct Case {
    const char* name;
    std::vector<Point2> v;
    double d;
  };
  const std::vector<Case> cases = {
      {"triangle-20-15", {{0, 0}, {20, 0}, {0, 15}}, 10},
      {"hexagon", hunt_shape("hexagon").v, 5},
      {"hexagon", hunt_shape("hexagon").v, 2.5},
      {"octagon", hunt_shape("octagon").v, 2.5},
      {"kite", {{0, 0}, {3, -1}, {5, 0}, {3, 2}}, 4},
  };
  const std::vector<Point2> dirs = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {0.6, 0.8}, {0.8, -0.6}, {-0.6, 0.8}, {-0.8, -0.6}};
  std::mt19937_64 rng(test::test_seed(8));
  std::size_t compared = 0, via_structure = 0, caging = 0;
  for (const auto& cs : cases) {
    const Polygon p = Polygon::from_vertices(cs.v);
    const std::string file = write_json(cs.v, cs.name);
    const std::string st = test::temp_file("", ".cks.json");
    const auto pre = test::run_cli({"preprocess", file, "--distance", fmt(cs.d), "-o", st});
    ASSERT_EQ(pre.exit_code, 0) << cs.name << " d=" << cs.d << ": " << pre.err;
    // Boundary points pushed out by 0, 1/256 and 1/32 along the outward normal.
    std::vector<Point2> near;
    const auto& v = p.vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      const double ex = b.x - a.x, ey = b.y - a.y, l = std::hypot(ex, ey);
      for (int t = 0; t <= 16; ++t)
        for (double e : {0.0, 1.0 / 256, 1.0 / 32}) {
          const Point2 q{a.x + t / 16.0 * ex + e * ey / l, a.y + t / 16.0 * ey - e * ex / l};
          if (p.locate(q) >= 0) near.push_back(q);
        }
    }
    std::uniform_int_distribution<std::size_t> un(0, near.size() - 1), ud(0, dirs.size() - 1);
    std::vector<std::string> all;
    std::vector<std::array<Point2, 3>> triples;
    for (int k = 0; k < 2500; ++k) {
      const Point2 a = near[un(rng)], w = dirs[ud(rng)];
      const Point2 b{a.x + cs.d * w.x, a.y + cs.d * w.y};
      const Exact dx = to_exact(b.x) - to_exact(a.x), dy = to_exact(b.y) - to_exact(a.y);
      if (dx * dx + dy * dy != to_exact(cs.d) * to_exact(cs.d) || p.locate(b) < 0) continue;
      triples.push_back({a, b, near[un(rng)]});
      all.push_back(line_of({a, b, triples.back()[2]}));
    }
    const auto direct_all = run_lines("query", file, {}, all);
    ASSERT_EQ(direct_all.out.size(), all.size()) << cs.name << ": " << direct_all.err;
    // All caging lines and as many others (at most 150 each), in all six orders.
    std::vector<std::string> lines;
    std::vector<std::string> expect;
    std::size_t cg = 0, nc = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      const bool c = direct_all.out[i] == "caging";
      if (c ? cg++ >= 150 : nc++ >= 150) continue;
      std::array<int, 3> idx = {0, 1, 2};
      do {
        lines.push_back(line_of({triples[i][idx[0]], triples[i][idx[1]], triples[i][idx[2]]}));
        expect.push_back(direct_all.out[i]);
      } while (std::next_permutation(idx.begin(), idx.end()));
    }
    caging += std::min<std::size_t>(cg, 150);
    const auto s = run_lines("query", file, {"--structure", st, "--json"}, lines);
    EXPECT_EQ(s.exit_code, 0) << cs.name << ": " << s.err;
    ASSERT_EQ(s.out.size(), lines.size()) << cs.name << ": " << s.err;
    for (std::size_t i = 0; i < lines.size(); ++i, ++compared) {
      const auto o = nlohmann::json::parse(s.out[i]);
      via_structure += o.value("method", std::string()) == "structure";
      EXPECT_EQ(o.at("verdict").get<std::string>(), expect[i])
          << cs.name << " d=" << cs.d << ": echo '" << lines[i] << "' | cagekit query " << file << " --structure " << st
          << " --json  -> " << s.out[i];
    }
  }
  std::printf("[hunt-structure] %zu lines compared (%zu answered by the structure), %zu caging placements x 6 orders\n",
              compared, via_structure, caging);
  EXPECT_GT(via_structure, compared / 2);
  EXPECT_GT(caging, 15u);
}

// FIXED (was a wrong verdict of query --structure): with a base finger exactly on ∂P and the base line
// crossing int P, the fixed-distance structure answers not-caging where the placement cages.
//   tri = {"vertices": [[0,0],[20,0],[0,15]]}
//   cagekit preprocess tri.json --distance 10 -o tri10.cks.json
//   echo '0 7.5 10 7.5 3.75 0' | cagekit query tri.json --structure tri10.cks.json --json
// expected: caging — `cagekit query tri.json` (G_δ) says caging, and `cagekit check tri.json`
// certifies caging (also for the fingers pulled off ∂P by 0.001 ... 1 along the normals; all three
// fingers lie on ∂P: a at the middle of the left leg, b at the middle of the hypotenuse, c on the
// bottom; the gaps 10, 9.8, 8.4 are all narrower than the triangle's least width 12).
// actual: {"method":"structure","structure_method":"exact: theta-walk (Thm 6.3.4, Cor. 7.4.3)",
// "verdict":"not-caging"}, in all six finger orders. The other lines below: the same (a sweep of
// 12,140 lines with a base finger on ∂P over six convex shapes found 14 such lines, all on the
// triangle and the pentagon, all certified caging by check; none with the base fingers off ∂P;
// a second sweep of 10,883 such lines on five more convex shapes found 4 more, all on the pentagon
//   pent = {"vertices": [[0,0],[4,0],[5,3],[2,5],[-1,3]]}, d = 4.5:
//   echo '2.75 0 2.75 4.5 -0.6875 2.0625' | cagekit query pent.json --structure pent45.cks.json
// (a on the bottom edge, b on the edge (5,3)-(2,5), c on the edge (-1,3)-(0,0)).
// Cause: in every case a base finger lies on an edge of P perpendicular to the base line, outside
// the general position of section 6.1; Lemma 6.3.1's test then found no vertically adjacent feature
// below that finger and called the cage non-enclosing. Now `CagingSolver::decide` refuses such
// placements (`convex::on_vertical_edge`) and the structure falls back to G_δ.
TEST(HuntContract, StructureWithABaseFingerOnTheBoundary) {
  struct Case {
    std::vector<Point2> v;
    double d;
    std::vector<std::string> lines;
  };
  const std::vector<Case> cases = {
      {{{0, 0}, {20, 0}, {0, 15}},
       10,
       {"0 7.5 10 7.5 3.75 0", "3.75 0 10 7.5 0 7.5", "0 7.5 10 7.5 6.25 -0.03125", "10 0 10 10 -0.00390625 7.5",
        "10 7.5 4 -0.5 0 3.75", "0 10.3125 10 10.3125 8.75 0"}},
      {{{0, 0}, {20, 0}, {0, 15}}, 12.5, {"0 7.5 12.5 7.5 12.5 -0.03125", "0 5.625 12.5 5.625 8.75 -0.00390625"}},
      {{{0, 0}, {4, 0}, {5, 3}, {2, 5}, {-1, 3}},
       4.5,
       {"2.75 0 2.75 4.5 -0.6875 2.0625", "3.25 0 3.25 4.5 -0.7796463530640786 2.240117882311974"}},
  };
  for (const auto& c : cases) {
    const std::string file = write_json(c.v, "convex");
    const std::string st = test::temp_file("", ".cks.json");
    ASSERT_EQ(test::run_cli({"preprocess", file, "--distance", fmt(c.d), "-o", st}).exit_code, 0);
    const auto direct = run_lines("query", file, {}, c.lines);
    const auto with = run_lines("query", file, {"--structure", st}, c.lines);
    const auto k = run_lines("check", file, {"--budget", "5"}, c.lines);
    ASSERT_EQ(with.out.size(), c.lines.size()) << with.err;
    for (std::size_t i = 0; i < c.lines.size(); ++i) {
      EXPECT_EQ(direct.out[i], "caging") << c.lines[i];
      EXPECT_EQ(k.out[i], "caging") << c.lines[i];
      EXPECT_EQ(with.out[i], "caging") << "echo '" << c.lines[i] << "' | cagekit query " << file << " --structure " << st;
    }
  }
}

// FIXED (was a deviation of query): a finger beyond 1e60 in magnitude made a valid line "invalid" (exit 2),
// although the placement is fine and `check` answers it.
//   echo '1e61 0 -1e61 0' | cagekit query examples/hourglass.json
//   echo '-1 4.5 7 4.5 0 1e61' | cagekit query examples/hourglass.json
// expected: not-caging, not-caging, exit 0 (a finger farther from P than diam(P) plus the
// other fingers' reach cannot take part in a two-finger cage; for three fingers the line
// reduces to the pair a, b, which does not cage; `check` prints not-caging for both)
// actual: "invalid: the two-finger structure supports finger coordinates up to 1e60 in
// magnitude" on both lines (the three-finger one from the two-finger sub-cage test), exit 2.
// Cause: src/two_finger/caging.cpp:1201 throws InputError for far fingers, which run_batch
// (apps/cagekit/cli_common.cpp:93) turns into an invalid line.
TEST(HuntContract, FarFingersGetAVerdict) {
  const std::string hg = write_json(kHourglass, "hourglass");
  const auto r = run_lines("query", hg, {}, {"1e61 0 -1e61 0", "-1 4.5 7 4.5 0 1e61", "1.5 4.5 4.5 4.5 0 1e61"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (std::vector<std::string>{"not-caging", "not-caging", "caging"}));
}

// FIXED (was: query, three point fingers, at denormal scale the run stopped with exit 1, internal)
// instead of a verdict or a clear refusal of the polygon.
//   the hourglass scaled by 5e-320 (vertices (0, 0), (3e-319, 0), ...), line '-1 4.5 7 4.5 3 20' x 5e-320:
//   python3 -c "import json; s=5e-320; V=[[0,0],[6,0],[6,3],[4,4.5],[6,6],[6,9],[0,9],[0,6],[2,4.5],[0,3]]; \
//     json.dump({'vertices': [[x*s, y*s] for x, y in V]}, open('/tmp/hg.json', 'w')); \
//     print(' '.join(repr(c*s) for c in [-1, 4.5, 7, 4.5, 3, 20]))" | cagekit query /tmp/hg.json
// expected: not-caging (as at every other scale down to 1e-315), or an "error: ..." refusing the
// polygon's magnitude with exit 2 (as the two-finger structure does above 1e60)
// actual: after the budget, "error: internal: three-finger arrangement #1 could not be certified
// within --budget 60 s ... (certifying search: cell budget exhausted (connectivity graph not
// applicable: the connectivity graph G_δ supports ... polygons at least 1e-30 across ...))", exit 1.
// (Two-finger lines and the sub-cage line '1.5 4.5 4.5 4.5 3 20' x s are answered.)
// Cause: G_δ refuses polygons under 1e-30 across and the fallback certifier runs out of
// resolution in denormals; the refusal should reach the user as an unsupported-input error.
TEST(HuntContract, DenormalScaleThreeFingerLineIsAnsweredOrRefused) {
  const double s = 5e-320;
  std::vector<Point2> v;
  for (const auto& p : kHourglass) v.push_back({p.x * s, p.y * s});
  const std::string file = write_json(v, "hourglass-denormal");
  const std::string l = line_of({{-1 * s, 4.5 * s}, {7 * s, 4.5 * s}, {3 * s, 20 * s}});
  const auto r = run_lines("query", file, {"--budget", "5"}, {l});
  EXPECT_NE(r.exit_code, 1) << r.err;
  if (r.exit_code == 0) EXPECT_EQ(r.out, std::vector<std::string>{"not-caging"});
  if (r.exit_code == 2) EXPECT_EQ(r.err.rfind("error:", 0), 0u) << r.err;
}

// Was accepted (the unsigned option wrapped "-5" around to a huge budget).
TEST(HuntContract, CheckRefusesNonPositiveBudgets) {
  const std::string hg = write_json(kHourglass, "hourglass");
  for (const char* opt : {"--max-cells", "--max-levels"})
    for (const char* v : {"-5", "0", "x"}) {
      const auto r = test::run_cli({"check", hg, opt, v}, "-1 4.5 7 4.5\n");
      EXPECT_EQ(r.exit_code, 2) << opt << " " << v;
      EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
    }
  EXPECT_EQ(test::run_cli({"check", hg, "--max-levels", "3"}, "-1 4.5 7 4.5\n").exit_code, 0);
}
