// SPDX-License-Identifier: GPL-3.0-or-later
// Capture ranges of immobilizing grasps (two_finger/capture_range.hpp), checked against the
// query structure and the certifying search.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/two_finger/capture_range.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

// Finger positions at total width w along the grasp line (symmetric pull).
std::pair<Point2, Point2> pulled(const two_finger::CaptureRange& c, double w) {
  const Point2 u = c.grasp.finger[0].contacts.at(0), v = c.grasp.finger[1].contacts.at(0);
  const double d0 = c.grasp_distance;
  const bool squeezing = c.grasp.kind == grasps::GraspKind::squeezing;
  const double dx = squeezing ? u.x - v.x : v.x - u.x, dy = squeezing ? u.y - v.y : v.y - u.y;
  const double t = (squeezing ? w - d0 : d0 - w) / (2 * d0);
  return {{u.x + t * dx, u.y + t * dy}, {v.x - t * dx, v.y - t * dy}};
}

void check_ranges(const Polygon& p, const std::string& name) {
  const auto q = two_finger::CagingQuery::build(p);
  const auto ranges = two_finger::capture_ranges(p, q, grasps::immobilizing_grasps(p, 0, 0));
  certify::SearchOptions so;
  so.time_limit_seconds = 0.3;
  int checked = 0;
  int used = 0;
  for (const auto& c : ranges) {
    if (++used > 6) break;
    if (!(c.hi > c.lo) || !std::isfinite(c.hi)) continue;
    // Inside the range (a quarter and three quarters of the way): caging by the exact query,
    // and never not-caging by the search.
    for (double f : {0.25, 0.75}) {
      const double w = c.lo + f * (c.hi - c.lo);
      const auto [a, b] = pulled(c, w);
      if (!p.admits_disk(a, 0) || !p.admits_disk(b, 0)) continue;
      EXPECT_TRUE(q.query(a, b).caging) << name << " w=" << w;
      const auto r = certify::certify_cage(p, {a, b}, 0, so);
      EXPECT_NE(r.verdict, certify::CageVerdict::not_caging) << name << " w=" << w;
      ++checked;
    }
  }
  std::cerr << name << ": " << ranges.size() << " ranges, " << checked << " placements checked\n";
}

}  // namespace

TEST(CaptureRanges, HourglassWaist) {
  const Polygon p = read_polygon(std::string(CAGEKIT_SOURCE_DIR) + "/examples/hourglass.json");
  const auto q = two_finger::CagingQuery::build(p);
  const auto ranges = two_finger::capture_ranges(p, q, grasps::immobilizing_grasps(p, 0, 0));
  ASSERT_EQ(ranges.size(), 1u);
  EXPECT_EQ(ranges[0].grasp.kind, grasps::GraspKind::squeezing);
  EXPECT_DOUBLE_EQ(ranges[0].lo, 2.0);
  EXPECT_DOUBLE_EQ(ranges[0].hi, 6.0);
  EXPECT_EQ(ranges[0].critical_squared, "36");
  // Just beyond the range the closing gripper is no longer a squeezing cage.
  const auto [a, b] = pulled(ranges[0], 6.2);
  EXPECT_FALSE(q.query(a, b).caging);
  check_ranges(p, "hourglass");
}

TEST(CaptureRanges, GlyphsAgreeWithQueryAndSearch) {
  for (const char* f : {"dejavusans_u0055_U_n30.json", "dejavusans-bold_u0033_three_n30.json",
                        "dejavusans_u0053_S_n30.json"}) {
    const Polygon p = test::load_shape("glyphs", f);
    check_ranges(p, f);
  }
}

// ---- Disk fingers: `two-finger --radius R` ------------------------------------------------

namespace {
std::string hourglass_path() { return std::string(CAGEKIT_SOURCE_DIR) + "/examples/hourglass.json"; }
}  // namespace

TEST(CaptureRangesDisks, HourglassJsonAndCheckAgree) {
  const auto res = test::run_cli({"two-finger", hourglass_path(), "--radius", "0.375", "--json"});
  ASSERT_EQ(res.exit_code, 0) << res.err;
  const auto j = nlohmann::json::parse(res.out);
  EXPECT_EQ(j["fingers"], "disk");
  EXPECT_EQ(j["cageable"], true);
  EXPECT_EQ(j["cageable_status"], "yes");
  EXPECT_EQ(j["immobilizing_grasps"], 1);
  EXPECT_EQ(j["caging_set"]["available"], false);
  ASSERT_EQ(j["capture_ranges"].size(), 1u);
  const auto& c = j["capture_ranges"][0];
  EXPECT_EQ(c["kind"], "squeezing");
  EXPECT_EQ(c["end"], "exact");
  EXPECT_EQ(c["far_exact"], "6 + 3/4");
  EXPECT_EQ(c["limited_by"], "critical distance");
  EXPECT_DOUBLE_EQ(c["range"][0].get<double>(), 3.25);
  // `check --radius` on the grasp line: inside the range never not-caging, beyond 6.75 never
  // caging (the waist line y = 4.5, centres symmetric about x = 3).
  std::ostringstream in, out;
  for (double w : {4.0, 6.0, 6.6}) in << 3 - w / 2 << " 4.5 " << 3 + w / 2 << " 4.5\n";
  for (double w : {6.9, 7.5}) out << 3 - w / 2 << " 4.5 " << 3 + w / 2 << " 4.5\n";
  const auto ci = test::run_cli({"check", hourglass_path(), "--radius", "0.375", "--budget", "2"}, in.str());
  const auto co = test::run_cli({"check", hourglass_path(), "--radius", "0.375", "--budget", "2"}, out.str());
  std::istringstream li(ci.out), lo(co.out);
  std::string line;
  int n = 0;
  while (std::getline(li, line)) {
    EXPECT_NE(line, "not-caging") << ci.err;
    ++n;
  }
  while (std::getline(lo, line)) {
    EXPECT_NE(line, "caging") << co.err;
    ++n;
  }
  EXPECT_EQ(n, 5) << ci.err << co.err;
  // And `query --radius` says caging inside, not caging outside.
  const auto qi = test::run_cli({"query", hourglass_path(), "--radius", "0.375"}, in.str());
  const auto qo = test::run_cli({"query", hourglass_path(), "--radius", "0.375"}, out.str());
  EXPECT_EQ(qi.out, "caging\ncaging\ncaging\n") << qi.err;
  EXPECT_EQ(qo.out, "not-caging\nnot-caging\n") << qo.err;
}

TEST(CaptureRangesDisks, TextSvgAndSlice) {
  const std::string svg = test::temp_file("", ".svg");
  const auto res = test::run_cli({"two-finger", hourglass_path(), "--radius", "0.375", "--svg", svg, "--slice", "-0.5",
                                  "4.5", "--slice-resolution", "24"});
  ASSERT_EQ(res.exit_code, 0) << res.err;
  EXPECT_NE(res.out.find("cageable by two disk fingers: yes"), std::string::npos) << res.out;
  EXPECT_NE(res.out.find("caging sets: not available"), std::string::npos);
  EXPECT_NE(res.out.find("6 + 3/4"), std::string::npos) << res.out;
  EXPECT_NE(res.out.find("not an exact region"), std::string::npos) << res.out;
  std::ifstream f(svg);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("decider verdicts"), std::string::npos);
  // JSON slice tally.
  const auto rj = test::run_cli({"two-finger", hourglass_path(), "--radius", "0.375", "--json", "--svg", svg, "--slice",
                                 "-0.5", "4.5", "--slice-resolution", "20"});
  ASSERT_EQ(rj.exit_code, 0) << rj.err;
  const auto j = nlohmann::json::parse(rj.out);
  EXPECT_GT(j["slice"]["caging"].get<int>() + j["slice"]["not_caging"].get<int>(), 0);
  // A slice finger whose disk overlaps P is refused.
  EXPECT_EQ(test::run_cli({"two-finger", hourglass_path(), "--radius", "0.375", "--svg", svg, "--slice", "3", "1"})
                .exit_code,
            2);
}

TEST(CaptureRangesDisks, BadRadiiExitTwo) {
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--radius", "-1"}, {"--radius", "nan"}, {"--radius", "1e200"},
        {"--radius", "inf"}, {"--radius", "0.3", "--radius2", "-0.2"}}) {
    std::vector<std::string> args = {"two-finger", hourglass_path()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto res = test::run_cli(args);
    EXPECT_EQ(res.exit_code, 2) << extra[1] << ": " << res.out << res.err;
    EXPECT_EQ(res.err.rfind("error:", 0), 0u) << res.err;
  }
  // Unequal radii are answered (grasps, cageability; capture ranges unknown: test_unequal_radii.cpp).
  EXPECT_EQ(test::run_cli({"two-finger", hourglass_path(), "--radius", "0.3", "--radius2", "0.2"}).exit_code, 0);
  // Equal radii given twice are accepted.
  EXPECT_EQ(test::run_cli({"two-finger", hourglass_path(), "--radius", "0.3", "--radius2", "0.3"}).exit_code, 0);
}
