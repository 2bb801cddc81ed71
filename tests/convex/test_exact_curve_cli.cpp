// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit caging-set` dispatch (docs/three-finger.md, docs/convex.md): the convex path by
// default for convex polygons when it applies, the general algorithm otherwise (with the reason),
// --convex forcing the convex path, --general the general one.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

using namespace cagekit;

TEST(CagingSetDispatch, ConvexPathAndFallback) {
  const std::string hex = std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json";
  auto r = test::run_cli({"caging-set", hex, "--base", "-0.875", "-0.125", "0.875", "-0.125", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["algorithm"], "convex");
  EXPECT_GT(j["caging_area"].get<double>(), 0.01);
  EXPECT_GT(j["regions"].size(), 0u);
  EXPECT_TRUE(j["regions"][0].contains("outline"));
  EXPECT_TRUE(j["regions"][0].contains("top"));
  EXPECT_TRUE(j["timings_ms"].contains("total"));
  EXPECT_TRUE(j["caging_curve"]["sequence_certified"].get<bool>());
  EXPECT_TRUE(j["caging_curve"]["exact"].get<bool>());
  EXPECT_GT(j["caging_curve"]["region"].size(), 0u);
  // text output
  r = test::run_cli({"caging-set", hex, "--base", "-0.875", "-0.125", "0.875", "-0.125"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("algorithm: convex"), std::string::npos);
  EXPECT_NE(r.out.find("caging area"), std::string::npos);
  // |b - a| irrational: --convex refuses with the reason, the default falls back and says why
  const std::string tri = test::temp_file(R"({"vertices": [[0,0],[4,0],[0,3]]})");
  r = test::run_cli({"caging-set", tri, "--base", "2", "-0.05", "-0.05", "1.5", "--convex"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("irrational"), std::string::npos) << r.err;
  r = test::run_cli({"caging-set", tri, "--base", "2", "-0.05", "-0.05", "1.5", "--budget", "2", "--json", "--no-polyline"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["algorithm"], "general");
  EXPECT_NE(j["convex_path"].get<std::string>().find("irrational"), std::string::npos);
  // --convex and --general exclude each other; a finger inside is the usual error
  r = test::run_cli({"caging-set", hex, "--base", "-0.875", "-0.125", "0.875", "-0.125", "--convex", "--general"});
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_cli({"caging-set", hex, "--base", "0", "0", "0.6", "0.8", "--convex"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inside"), std::string::npos) << r.err;
}
