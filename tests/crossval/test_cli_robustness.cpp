// SPDX-License-Identifier: GPL-3.0-or-later
// Adversarial robustness of the command line (../shared/reference/cli-contract.md): every
// subcommand, given a malformed polygon file, must exit with code 2 and one "error:" line on
// stderr — never crash, hang or exit 1 ("internal"). Malformed batch lines of query/check give
// "invalid: ..." for that line, exit code 2, and exactly one output line per input line.
#include <gtest/gtest.h>

#include <sstream>

#include "support/test_support.hpp"

namespace cagekit::test {
namespace {

struct BadFile {
  const char* name;
  std::string text;
  const char* suffix;
};

std::vector<BadFile> bad_files() {
  std::string deep(20000, '[');
  deep += std::string(20000, ']');
  std::string junk;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 3000; ++i) junk.push_back(static_cast<char>(rng() & 0xff));
  return {
      {"NaN literal", R"({"vertices":[[0,0],[1,0],[NaN,1]]})", ".json"},
      {"string coordinate", R"({"vertices":[[0,0],[1,0],["nan",1]]})", ".json"},
      {"overflowing number", R"({"vertices":[[0,0],[1,0],[1e400,1]]})", ".json"},
      {"bowtie", R"({"vertices":[[0,0],[1,1],[1,0],[0,1]]})", ".json"},
      {"self-touching vertex", R"({"vertices":[[0,0],[4,0],[4,4],[2,0],[0,4]]})", ".json"},
      {"spike (edge back on itself)", R"({"vertices":[[0,0],[2,0],[2,1],[3,1],[2,1],[2,2],[0,2]]})", ".json"},
      {"repeated non-consecutive vertex", R"({"vertices":[[0,0],[2,0],[1,1],[2,2],[0,2],[1,1]]})", ".json"},
      {"all collinear", R"({"vertices":[[0,0],[1,0],[2,0]]})", ".json"},
      {"two vertices", R"({"vertices":[[0,0],[1,0]]})", ".json"},
      {"empty vertex list", R"({"vertices":[]})", ".json"},
      {"no vertices key", "{}", ".json"},
      {"empty file", "", ".json"},
      {"truncated JSON", "{vertices: [[0,0]", ".json"},
      {"vertices not an array", R"({"vertices":"abc"})", ".json"},
      {"nested coordinate", R"({"vertices":[[[0,0]],[1,0],[0,1]]})", ".json"},
      {"one coordinate", R"({"vertices":[[0],[1],[0]]})", ".json"},
      {"deeply nested", deep, ".json"},
      {"binary junk", junk, ".json"},
      {"WKT with a hole", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), (2 2, 3 2, 3 3, 2 3, 2 2))", ".wkt"},
      {"truncated WKT", "POLYGON ((0 0, 10 0, 10", ".wkt"},
      {"WKT nan", "POLYGON ((0 0, 10 0, nan 10, 0 0))", ".wkt"},
      {"WKT inf", "POLYGON ((0 0, 10 0, inf 10, 0 0))", ".wkt"},
      {"WKT empty", "POLYGON EMPTY", ".wkt"},
      {"GeoJSON hole",
       R"({"type":"Polygon","coordinates":[[[0,0],[10,0],[10,10],[0,10],[0,0]],[[2,2],[3,2],[3,3],[2,2]]]})",
       ".geojson"},
      {"GeoJSON null geometry", R"({"type":"Feature","geometry":null})", ".geojson"},
      {"GeoJSON empty", R"({"type":"Polygon","coordinates":[]})", ".geojson"},
  };
}

std::vector<std::vector<std::string>> commands(const std::string& path) {
  return {{"info", path},
          {"info", path, "--json"},
          {"query", path},
          {"check", path, "--budget", "1"},
          {"render", path, "-o", temp_file("", ".svg")},
          {"grasps", path},
          {"free-space", path, "--radius", "0.1"},
          {"two-finger", path}};
}

bool has_line_starting(const std::string& s, const std::string& prefix) {
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l))
    if (l.rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace

TEST(CrossvalCli, MalformedPolygonFilesGiveExitTwoAndAnErrorLineForEverySubcommand) {
  for (const auto& f : bad_files()) {
    const std::string path = temp_file(f.text, f.suffix);
    for (const auto& args : commands(path)) {
      const CliResult r = run_cli(args, "0.5 -1 5.5 -1\n");
      EXPECT_EQ(r.exit_code, 2) << f.name << " / " << args[0] << ": " << r.err;
      EXPECT_TRUE(has_line_starting(r.err, "error:")) << f.name << " / " << args[0] << ": " << r.err;
    }
  }
}

TEST(CrossvalCli, MissingFileAndDirectoryGiveExitTwo) {
  for (const std::string path : {std::string("/nonexistent/cagekit/x.json"), std::string("/tmp")})
    for (const auto& args : commands(path)) {
      const CliResult r = run_cli(args, "");
      EXPECT_EQ(r.exit_code, 2) << path << " / " << args[0] << ": " << r.err;
      EXPECT_TRUE(has_line_starting(r.err, "error:")) << path << " / " << args[0];
    }
}

TEST(CrossvalCli, MalformedBatchLinesAreInvalidOneLineEach) {
  const std::string u = temp_file(R"({"vertices":[[0,0],[6,0],[6,5],[5,5],[5,1],[1,1],[1,5],[0,5]]})");
  const std::vector<std::string> bad = {"nan 0 1 1",         "inf 0 1 1",          "1e400 0 1 1",
                                        "0 0 1",             "0 0 1 1 2 2 3 3",    "a b c d",
                                        "3 0.5 3 0.6",       "0.5 -1 5.5 -1 extra", "0,0,1,1",
                                        "0.5 -1 5.5 -1 3 0.5", std::string(1, '\0') + " 0 0 1 1"};
  for (const std::string cmd : {"query", "check"})
    for (const auto& line : bad) {
      std::vector<std::string> args = {cmd, u};
      if (cmd == "check") args.insert(args.end(), {"--budget", "1"});
      const CliResult r = run_cli(args, line + "\n0.5 -1 5.5 -1\n");
      EXPECT_EQ(r.exit_code, 2) << cmd << " '" << line << "': " << r.err;
      std::istringstream in(r.out);
      std::string l1, l2, l3;
      std::getline(in, l1);
      std::getline(in, l2);
      EXPECT_EQ(l1.rfind("invalid:", 0), 0u) << cmd << " '" << line << "': " << r.out;
      EXPECT_EQ(l2, "not-caging") << cmd << " '" << line << "'";
      EXPECT_FALSE(std::getline(in, l3)) << cmd << " '" << line << "': extra output " << r.out;
    }
}

}  // namespace cagekit::test

// ---- Reproductions of bugs found by the adversarial runs (fixed: now clear errors, exit 2) ----

namespace cagekit::test {
namespace {
// The U of degenerate_polygons() scaled by s (every coordinate a double).
std::string scaled_u(double s) {
  std::ostringstream os;
  os.precision(17);
  os << "{\"vertices\":[";
  const double v[8][2] = {{0, 0}, {6, 0}, {6, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {0, 5}};
  for (int i = 0; i < 8; ++i) os << (i ? "," : "") << "[" << v[i][0] * s << "," << v[i][1] * s << "]";
  os << "]}";
  return temp_file(os.str());
}
std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}
}  // namespace

// BUG: `free-space` aborts (SIGABRT inside CORE::operator/ called from CGAL's segment Voronoi
// vertex computation, Voronoi::Impl::exact_vertex) on a valid polygon with tiny coordinates
// (U scaled by 1e-170, r = 3e-171). Exit code 134, no "error:" line. Scale 1e-160 works.
TEST(CrossvalCliBugs, FreeSpaceTinyCoordinatesAbort) {
  const CliResult r = run_cli({"free-space", scaled_u(1e-170), "--radius", num(3e-171)});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "exit " << r.exit_code << ": " << r.err;
  if (r.exit_code == 2) {
    EXPECT_TRUE(has_line_starting(r.err, "error:"));
  }
}

// BUG: `free-space` dies with SIGFPE (mpq_set_d of an infinite double in FreeSpace::Impl::build)
// on a valid polygon with coordinates near 1e308 and any r > 0; with coordinates 5e307 the
// command gives the proper "error: free space: radius too large to represent the far frame".
TEST(CrossvalCliBugs, FreeSpaceHugeCoordinatesSigfpe) {
  const std::string path = temp_file(R"({"vertices":[[0,0],[1e308,0],[1e308,1e308],[5e307,2.5e307],[0,1e308]]})");
  const CliResult r = run_cli({"free-space", path, "--radius", "1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has_line_starting(r.err, "error:")) << r.err;
}

// BUG: `grasps --radius R` with disk fingers exits 1 ("CORE ERROR ... BigFloat error: possible
// zero divisor.", not an "error:" line) on the valid U scaled by 1e50 (even R = 1); scale 1e45
// works, point fingers (R = 0) work at every scale.
TEST(CrossvalCliBugs, GraspsDiskFingersLargeCoordinatesCoreError) {
  const CliResult r = run_cli({"grasps", scaled_u(1e50), "--radius", "1"});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "exit " << r.exit_code << ": " << r.err;
  if (r.exit_code == 2) {
    EXPECT_TRUE(has_line_starting(r.err, "error:"));
  }
}

}  // namespace cagekit::test
