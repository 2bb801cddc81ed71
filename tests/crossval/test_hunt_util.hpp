// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers (no tests) of the tests/crossval/test_hunt_*.cpp files (a hunt for wrong verdicts of `cagekit
// query` / `check` through the command line, ../shared/reference/cli-contract.md): hand-made
// shapes a test-suite author would use that tests/crossval/crossval_util.cpp does not have,
// dyadic placements (so rot90, mirrors, scaling by 2^k and integer translations are exact in
// double and any verdict change is a bug), polygon files in the three formats, and batch runs.
#pragma once

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cagekit/geometry/polygon.hpp"

namespace cagekit::hunt {

struct Shape {
  std::string name;
  std::vector<Point2> v;  // as written in the file (CCW unless the name says otherwise)
};

/// T, E, S, star, arrow, dumbbell, bowl, octagon, hexagon, plus, triangle, hourglass, C, flask.
std::vector<Shape> hunt_shapes();
Shape hunt_shape(const std::string& name);

/// JSON {"vertices": ...}, WKT (closed ring) or GeoJSON Feature; returns the path of a new file.
std::string write_json(const std::vector<Point2>& v, const std::string& tag = "p");
std::string write_wkt(const std::vector<Point2>& v);
std::string write_geojson_feature(const std::vector<Point2>& v);

/// Candidate finger positions: vertices, edge points at 1/4, 1/2, 3/4 (exactly on ∂P for
/// axis-parallel edges), those points pushed out by 1/64 and 1/8 of a unit along the outward
/// normal and snapped to the grid 2^-10, and grid points around P; only admissible ones
/// (exact Polygon::locate >= 0).
std::vector<Point2> candidates(const Polygon& p, std::mt19937_64& rng);

/// "ax ay bx by [cx cy]" with round-trip precision.
std::string line_of(const std::vector<Point2>& f);
std::vector<Point2> parse_line(const std::string& l);

std::vector<std::string> split_lines(const std::string& s);

/// Run `cagekit <cmd> file args...` on the lines; the output lines and the exit code.
struct Batch {
  int exit_code = 0;
  std::vector<std::string> out;
  std::string err;
};
Batch run_lines(const std::string& cmd, const std::string& file, const std::vector<std::string>& args,
                const std::vector<std::string>& lines);

inline std::string fmt(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

}  // namespace cagekit::hunt
