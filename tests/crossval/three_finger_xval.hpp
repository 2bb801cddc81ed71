// SPDX-License-Identifier: GPL-3.0-or-later
// Cross-validation harness for `cagekit query` with three (or two, disk) fingers against
// `cagekit check` (the certifying search), run through the command line of ANY cagekit binary
// (the one built here, or another tree's, e.g. the G_delta branch): scripts/three_finger_xval.sh
// and tests/crossval/test_three_finger_xval.cpp drive it. docs/testing.md describes it.
//
// For every scene (polygon + base fingers) the third finger runs over a grid of admissible
// placements around P plus every vertex and edge midpoint of P; query is compared with check
// wherever check decides; along grid rows where query's verdict changes the change is bisected
// to within `bisect_rel` x diagonal and both sides are compared with check; query verdicts must
// be invariant under exact similarities of the whole scene and under permuting the fingers.
// All coordinates are snapped to a dyadic grid (2^-26 of the scene size), so that the
// transforms marked exact (quarter turns, mirrors, power-of-two scalings, dyadic translations,
// scaling by 3) map the input to exactly representable doubles: any verdict change under them is
// a bug. The one inexact rotation is reported separately with the check verdicts of both scenes.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "cagekit/geometry/polygon.hpp"

namespace cagekit::crossval::xval3 {

struct Scene {
  std::string name;                 // polygon name + base-pair kind
  Polygon polygon;
  std::vector<Point2> base;         // 2 base fingers (three-finger scene) or 1 (two-finger scene)
  double radius = 0;                // finger radius of the run (0: point fingers)
  std::string base_kind;            // close | touching | vertices | caging-pair | mixed | ...
};

struct Options {
  std::string cli;                  // cagekit binary
  std::string out_dir;              // polygon files of repro lines are written here
  int grid = 50;                    // grid x grid third-finger placements (inside P skipped)
  double margin = 0.3;              // grid: bounding box grown by margin x max(width, height)
  double bisect_rel = 1e-3;         // bisection stops below bisect_rel x diagonal
  int check_stride = 1;             // check every grid point with i, j multiples of it (plus the interesting ones)
  double check_budget = 0.5;        // check --budget for grid placements, seconds
  double check_bisect_budget = 2;   // check --budget at the bisection end points
  double query_budget = 5;          // query --budget, when the binary has that option
  int invariance_samples = 120;     // grid placements per scene re-queried under each transform
  bool invariance = true;
  bool verbose = true;              // per-scene progress lines on the log
};

struct Report {
  std::size_t scenes = 0, scenes_skipped = 0;
  std::size_t placements = 0;                   // grid + boundary placements queried
  std::size_t query_decided = 0, query_caging = 0, query_errors = 0;
  std::size_t check_decided = 0, check_unknown = 0, compared = 0, disagreements = 0;
  std::size_t bisections_started = 0;              // verdict changes between grid neighbours
  std::size_t bisections = 0, bisection_sides_compared = 0, bisection_disagreements = 0;
  std::size_t invariance_compared = 0, invariance_mismatches = 0;   // exact transforms + permutations
  std::size_t inexact_compared = 0, inexact_mismatches = 0;         // rotation by 0.6 rad
  std::size_t exit_code_anomalies = 0;
  double seconds_query = 0, seconds_check = 0;
  std::vector<std::string> problems;            // one line each, with a repro command
  std::string summary() const;
  Report& operator+=(const Report& o);
};

/// Scenes for seed and scale (scale 1: 19 polygons x 2 base pairs = 38 point-finger scenes,
/// plus `disk_scenes` disk-finger scenes; scale multiplies the random polygons and glyphs).
std::vector<Scene> make_scenes(std::uint64_t seed, double scale, int disk_scenes);

/// A small fixed set for the fast GoogleTest.
std::vector<Scene> fast_scenes();

/// Snap a polygon / point to the dyadic grid unit(P) = 2^(ceil(log2 diag) - 26).
double snap_unit(const Polygon& p);
Point2 snap(const Point2& q, double unit);

/// Run the whole cross-validation of one scene.
Report run_scene(const Scene& s, const Options& o, std::ostream& log);

/// Whether the binary's `query` accepts --budget.
bool query_has_budget(const std::string& cli);

/// One batch run of `cli cmd file args` on the lines: one verdict per line. A run that stops
/// early (query: undecided placement, exit 1; or a crash) marks that line "error: <stderr>"
/// and is restarted after it. `exit_codes` receives the exit code of each run.
std::vector<std::string> run_batch(const std::string& cli, const std::string& cmd, const std::string& polygon_file,
                                   const std::vector<std::string>& args, const std::vector<std::string>& lines,
                                   std::vector<int>* exit_codes = nullptr, double* seconds = nullptr);

/// Run `cli args...` with stdin_text (like test::run_cli, for any binary).
struct CliRun {
  int exit_code = 0;
  std::string out, err;
};
CliRun run_cli(const std::string& cli, const std::vector<std::string>& args, const std::string& stdin_text);

/// Polygon as a JSON file (coordinates with 17 significant digits), path returned.
std::string write_polygon(const std::vector<Point2>& v, const std::string& path);

/// "x y" with 17 significant digits.
std::string coords(const std::vector<Point2>& fingers);

}  // namespace cagekit::crossval::xval3
