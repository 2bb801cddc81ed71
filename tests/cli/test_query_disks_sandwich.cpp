// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit query --radius R`: disk lines answered by the certified sandwich (docs/two-finger.md,
// "Disk fingers"), its JSON (method, certified critical-distance enclosures, kind), and the same
// verdicts from `--disk-method certify` (the certifying search alone).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace cagekit {
namespace {

std::string example(const char* name) { return std::string(CAGEKIT_SOURCE_DIR) + "/examples/" + name; }

std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) v.push_back(nlohmann::json::parse(line));
  return v;
}

TEST(QueryDisksSandwich, HourglassJsonAndAgreementWithCertify) {
  // r = 0.2: the waist squeeze has critical maximum distance 6 + 2r = 6.4 (the wide parts).
  const std::string lines = "1.5 4.5 4.5 4.5\n0.5 4.5 5.5 4.5\n-0.3 4.5 6.3 4.5\n-0.15 4.5 6.15 4.5\n-1 5 11 5\n";
  const auto r = test::run_cli({"query", example("hourglass.json"), "--radius", "0.2", "--json"}, lines);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 5u);
  const std::vector<std::string> want = {"caging", "caging", "not-caging", "caging", "not-caging"};
  for (std::size_t i = 0; i < j.size(); ++i) {
    EXPECT_EQ(j[i]["verdict"], want[i]) << i;
    // "sandwich", or "sandwich+snap" when an exact critical distance was identified too
    EXPECT_EQ(j[i]["method"].get<std::string>().rfind("sandwich", 0), 0u) << i;
    EXPECT_GT(j[i]["sides"].get<int>(), 0);
  }
  const auto& b = j[0]["critical_max_distance_bounds"];
  ASSERT_TRUE(b.is_array());
  EXPECT_LE(b[0].get<double>(), 6.4);
  EXPECT_GE(b[1].get<double>(), 6.4);
  EXPECT_EQ(j[0]["kind"], "squeezing");
  // 6 + 2r exactly, with r the double nearest 0.2 (taken as the exact rational it denotes)
  EXPECT_EQ(j[0]["critical_max_distance_exact"], "6 + 3602879701896397/9007199254740992");
  // The certifier alone gives the same verdicts (these lines are 0.1 from critical or more).
  const auto c = test::run_cli({"query", example("hourglass.json"), "--radius", "0.2", "--disk-method", "certify",
                                "--budget", "20"},
                               lines);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out, "caging\ncaging\nnot-caging\ncaging\nnot-caging\n");
}

TEST(QueryDisksSandwich, NearCriticalLinesDecidedWithoutTheSearch) {
  // 6e-4 inside and outside the critical distance 6.4: far too close for the search's budget,
  // decided by a refined level of the sandwich.
  const auto r = test::run_cli({"query", example("hourglass.json"), "--radius", "0.2", "--json", "--budget", "0.5"},
                               "-0.1997 4.5 6.1997 4.5\n-0.2003 4.5 6.2003 4.5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["verdict"], "caging");
  EXPECT_EQ(j[1]["verdict"], "not-caging");
  EXPECT_EQ(j[0]["method"].get<std::string>().rfind("sandwich", 0), 0u);
  EXPECT_EQ(j[1]["method"].get<std::string>().rfind("sandwich", 0), 0u);
}

TEST(QueryDisksSandwich, SnapExactlyCriticalAndExactValue) {
  // r = 3/8: the waist squeeze's critical maximum distance is 6 + 2r = 27/4 exactly. At exactly
  // 27/4 the part slides out (not caging, by snapping); inside, the exact value is reported.
  const auto r = test::run_cli({"query", example("hourglass.json"), "--radius", "0.375", "--json", "--budget", "0.5"},
                               "-0.375 4.5 6.375 4.5\n-0.3 4.5 6.3 4.5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json_lines(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["verdict"], "not-caging");
  EXPECT_EQ(j[0]["method"], "sandwich+snap");
  EXPECT_EQ(j[1]["verdict"], "caging");
  EXPECT_EQ(j[1]["critical_max_distance_exact"], "6 + 3/4");
}

}  // namespace
}  // namespace cagekit
