// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit query --radius R > 0` (disk fingers): exact theorems where they apply (two fingers never
// cage a convex polygon; a finger in a bounded pocket of F_R cages), the sound certifying search
// otherwise. Every expected verdict here follows from a theorem or from the geometry by hand.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/test_support.hpp"

namespace cagekit {
namespace {

std::string example(const char* name) { return std::string(CAGEKIT_SOURCE_DIR) + "/examples/" + name; }

TEST(QueryDisks, ConvexPolygonTwoDiskFingersNeverCage) {
  const std::string sq = test::temp_file(R"({"vertices":[[0,0],[4,0],[4,4],[0,4]]})");
  const auto r = test::run_cli({"query", sq, "--radius", "0.3", "--json"}, "-0.5 2 4.5 2\n2 -1 2 5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["verdict"], "not-caging");
    EXPECT_NE(j["method"].get<std::string>().find("convex"), std::string::npos);
    ++n;
  }
  EXPECT_EQ(n, 2);
}

TEST(QueryDisks, FingerInBoundedPocketCages) {
  // flask: a cavity behind a slot of width 1. R = 0.6 > 0.5: a finger inside can never leave.
  auto r = test::run_cli({"query", example("flask.json"), "--radius", "0.6"}, "6 5 6 11\n6 5 20 5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "caging\ncaging\n");
  // R = 0.4: the slot lets the finger out, and a far second finger does not hold the part.
  r = test::run_cli({"query", example("flask.json"), "--radius", "0.4"}, "6 5 20 5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "not-caging\n");
}

TEST(QueryDisks, HourglassWaistSqueezeAndBadLines) {
  // Disks of radius 0.2 centred 0.5 outside the waist vertices (2, 4.5) and (4, 4.5): the gap
  // between them (2.6) is narrower than the part above and below the waist (6): a cage. Far
  // apart they hold nothing. A finger overlapping the part is invalid (exit 2).
  const auto r = test::run_cli({"query", example("hourglass.json"), "--radius", "0.2"},
                               "1.5 4.5 4.5 4.5\n-1 4.5 7 4.5\n1.9 4.5 4.5 4.5\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "caging\nnot-caging\ninvalid: finger a penetrates the polygon\n");
}

}  // namespace
}  // namespace cagekit
