// SPDX-License-Identifier: GPL-3.0-or-later
// Shared test helpers: the shared shape suite, random polygons with logged seeds, running
// the CLI.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cagekit/geometry/polygon.hpp"

namespace cagekit::test {

/// Directory of ../shared/data/shapes (glyphs/, countries/). Skips nothing: tests fail if absent.
std::string shapes_dir();

/// Paths of shape files in `sub` ("glyphs" or "countries") whose vertex count is in [nmin, nmax].
std::vector<std::string> shape_files(const std::string& sub, std::size_t nmin, std::size_t nmax);

/// Load one shared shape by file name (e.g. "dejavusans_u0043_C_n30.json").
Polygon load_shape(const std::string& sub, const std::string& file);

/// A random simple polygon ("star-shaped" around the origin with random radii), seeded.
Polygon random_star_polygon(std::mt19937_64& rng, std::size_t n, double rmin = 0.3, double rmax = 1.0);

/// A random convex polygon with n vertices (points on an ellipse at random angles).
Polygon random_convex_polygon(std::mt19937_64& rng, std::size_t n);

/// The farthest boundary point of P (star-shaped around the origin) on the ray from the origin in
/// direction phi, pushed out along the ray by `out` (double; finger placement in tests/benches).
Point2 star_ray_point(const Polygon& P, double phi, double out);

/// Seed for a property test: CAGEKIT_SEED from the environment or a fixed default. Logged.
std::uint64_t test_seed(std::uint64_t fallback);

struct CliResult {
  int exit_code = 0;
  std::string out;
  std::string err;
};
/// Run the built `cagekit` binary with arguments and standard input.
CliResult run_cli(const std::vector<std::string>& args, const std::string& stdin_text = "");

/// Write text to a fresh temporary file and return its path.
std::string temp_file(const std::string& contents, const std::string& suffix = ".json");

}  // namespace cagekit::test
