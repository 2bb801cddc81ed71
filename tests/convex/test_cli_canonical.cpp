// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit canonical`: JSON summary, SVG picture, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_support.hpp"

using cagekit::test::run_cli;
using cagekit::test::temp_file;

TEST(CliCanonical, JsonAndSvg) {
  const std::string poly = temp_file(R"({"vertices": [[0,0],[4,1],[3,3],[-2,2]]})");
  const std::string svg = temp_file("", ".svg");
  const auto r = run_cli({"canonical", poly, "--distance", "4.7", "--svg", svg, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_FALSE(j["critical_angles"].empty());
  for (const auto& c : j["critical_angles"]) {
    EXPECT_TRUE(c.contains("exact"));
    EXPECT_TRUE(c.contains("alpha"));
  }
  EXPECT_FALSE(j["touched_edges"].empty());
  EXPECT_GT(j["patches"]["total"].get<int>(), 0);
  std::ifstream in(svg);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("triangular borders"), std::string::npos);
}

TEST(CliCanonical, TextOutput) {
  const std::string poly = temp_file(R"({"vertices": [[0,0],[4,1],[3,3],[-2,2]]})");
  const auto r = run_cli({"canonical", poly, "-d", "4.7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("critical angles:"), std::string::npos);
  EXPECT_NE(r.out.find("surface patches:"), std::string::npos);
}

TEST(CliCanonical, BadInput) {
  const std::string nonconvex = temp_file(R"({"vertices": [[0,0],[4,0],[2,1],[2,4]]})");
  auto r = run_cli({"canonical", nonconvex, "--distance", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error:", 0), 0u) << r.err;
  const std::string degenerate = temp_file(R"({"vertices": [[0,0],[4,1],[3,4],[-1,3]]})");
  r = run_cli({"canonical", degenerate, "--distance", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("distance exactly d"), std::string::npos) << r.err;
  r = run_cli({"canonical", degenerate, "--distance", "-1"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliCanonical, PlacementAtOrientation) {
  // At alpha = 0 the chord through vertex 1 is an event: use a nearby generic orientation.
  const std::string poly = temp_file(R"({"vertices": [[0,0],[4,1],[3,3],[-2,2]]})");
  auto r = run_cli({"canonical", poly, "-d", "4.7", "--at", "0.05", "--third", "1", "3.2", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["placement"]["defined"].get<bool>());
  EXPECT_GT(j["placement"]["lower_base_y"].get<double>(), 0);
  EXPECT_TRUE(j["placement"]["third"].contains("encloses"));
  EXPECT_TRUE(j["placement"]["third"].contains("blocks_translation"));
  r = run_cli({"canonical", poly, "-d", "4.7", "--third", "1", "3"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"canonical", poly, "-d", "4.7", "--at", "0.05", "--third", "1", "0.5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inside"), std::string::npos) << r.err;
}

TEST(CliCanonical, ExactCurveJsonAndSvg) {
  const std::string poly = std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json";
  const std::string svg = temp_file("", ".svg");
  const auto r = run_cli({"canonical", poly, "--distance", "1.75", "--at", "0.05", "--exact-curve",
                          "--exact-svg", svg, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out)["exact_caging_curve"];
  EXPECT_TRUE(j["exact"].get<bool>());
  ASSERT_GE(j["pieces"].size(), 3u);
  EXPECT_EQ(j["breaks"].size(), j["pieces"].size() + 1);
  bool nonempty = false;
  for (const auto& p : j["pieces"]) {
    EXPECT_TRUE(p.contains("kind"));
    if (p["kind"] != "empty") {
      nonempty = true;
      EXPECT_TRUE(p.contains("curve"));
    }
  }
  EXPECT_TRUE(nonempty);
  for (std::size_t i = 1; i + 1 < j["breaks"].size(); ++i) {
    const auto& b = j["breaks"][i];
    EXPECT_TRUE(b["exact"].get<bool>());
    EXPECT_TRUE(b.contains("algebraic"));
    EXPECT_LE(j["breaks"][i - 1]["x"].get<double>(), b["x"].get<double>());
  }
  EXPECT_GT(j["area"].get<double>(), 0.0);
  std::ifstream in(svg);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  const auto bad = run_cli({"canonical", poly, "--distance", "1.75", "--exact-curve"});
  EXPECT_EQ(bad.exit_code, 2);
}
