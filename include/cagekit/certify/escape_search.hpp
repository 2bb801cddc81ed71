// SPDX-License-Identifier: GPL-3.0-or-later
// The certifying search (`cagekit check`): a sound, resolution-complete, three-valued decision
// of whether disk fingers cage a simple polygon, by a search in the configuration space SE(2)
// of the polygon (design notes, "The certifier"; the caging definition is the thesis's,
// section 2.2: the part is caged when the component of its free configurations that contains
// the start is bounded). The soundness argument is in docs/certifier.md.
//
// Conventions (shared with the other modules):
// - A pose q = (x, y, theta) places the polygon at world(p) = R(theta) p + (x, y); the identity
//   pose (0, 0, 0) is the input placement. Fingers are fixed points of the world; seen from the
//   polygon frame a finger f is at f'(q) = R(-theta) (f - t).
// - A pose is free when every finger disk (radius r >= 0; r = 0 are point fingers; the fingers
//   may have different radii) is disjoint from int(P). Touching is allowed: the free space is closed.
// - The placement is caging when the component of the free poses that contains the identity is
//   bounded.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::certify {

/// A pose of the polygon: world(p) = R(theta) p + (x, y). Theta in radians, not reduced.
struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;
  friend bool operator==(const Pose& a, const Pose& b) {
    return a.x == b.x && a.y == b.y && a.theta == b.theta;
  }
};

enum class CageVerdict { caging, not_caging, unknown };

/// "caging", "not-caging", "unknown" (the CLI words).
const char* to_string(CageVerdict v);

/// Progress report passed to SearchOptions::progress.
struct SearchProgress {
  int level = 0;                    // resolution level being searched (0 = coarsest)
  std::size_t cells_explored = 0;   // cells classified so far, all levels
  double seconds = 0;               // wall time so far
};

/// Budget and hooks of the search. The defaults decide typical placements of the shared shapes
/// (fingers a fraction of a percent of the diameter from critical) in well under a second; a
/// placement closer to critical runs until the budget is spent and returns unknown.
struct SearchOptions {
  /// Resolution levels, coarse to fine; each halves the cell size in x, y and theta. Uniform
  /// search: the levels tried; adaptive search: cells are split down to depth max_levels - 1.
  int max_levels = 9;
  /// Total number of cell classifications over all levels (each costs one distance query per
  /// finger, about a microsecond for n = 100). Also bounds the memory (at most ~50 bytes a
  /// cell of the current level: hash map slots and the search queue). The adaptive search
  /// also charges its rounds' sweeps (at most 4 * max_cells leaf visits) and keeps all its
  /// cells (~250 bytes each), so its phase is capped at 4e6 cells.
  std::size_t max_cells = 6'000'000;
  /// Wall-clock limit in seconds for one placement (<= 0: none).
  double time_limit_seconds = 10.0;
  /// Called about every 16k cells and at each level; returning false cancels the search
  /// (the result is then unknown with reason "cancelled"). The library never prints.
  std::function<bool(const SearchProgress&)> progress;
  /// For r > 0: answer "caging" at once when a finger lies in a bounded pocket of F_r, decided
  /// exactly by geometry/free_space.hpp (sound: that finger can never leave its pocket). Off:
  /// the search alone decides (useful to cross-check the two).
  bool use_free_space_pockets = true;
  /// Adaptive refinement (docs/certifier.md, "Adaptive refinement"): cells form a hierarchy in
  /// (x, y, theta) and only the mixed cells on the cheapest leak paths of the flood and on the
  /// cheapest escape candidates are split, down to depth max_levels - 1. Off: every level
  /// refines the whole grid uniformly (the original search, kept to cross-check the two).
  bool adaptive = true;
};

struct SearchResult {
  CageVerdict verdict = CageVerdict::unknown;
  /// For not_caging: the verified escape motion, starting at the identity pose, ending in the
  /// escape shell; consecutive poses are joined by straight segments in (x, y, theta).
  std::vector<Pose> escape_path;
  /// The level that decided (or the last level tried for unknown), and its cell size:
  /// full widths of a cell in x and y (equal) and in theta (radians).
  int level = -1;
  double cell_size_xy = 0;
  double cell_size_theta = 0;
  std::size_t cells_explored = 0;
  double seconds = 0;
  /// Human-readable reason (why it decided, or which budget ended the search).
  std::string reason;
};

/// Decide whether disk fingers of radius `radius` at `fingers` cage `polygon`.
///
/// Never returns a wrong definite verdict: "caging" means a flood over all cells that are not
/// surely blocked (corner-connected) closed around the identity pose without meeting the escape
/// shell; "not_caging" comes with an escape path re-verified by `verify_escape`.
/// Preconditions (InputError bad_finger / bad_parameter otherwise): at least one finger, finite
/// coordinates, every finger admissible (Polygon::admits_disk), radius finite and >= 0.
/// Complexity: per cell O(k (1 + e)) for k fingers and e edges near the finger (bucket grid);
/// the number of cells grows by about 8 per level near critical placements.
SearchResult certify_cage(const Polygon& polygon, const std::vector<Point2>& fingers, double radius,
                          const SearchOptions& options = {});

/// The same with one radius per finger: finger k is a disk of radius radii[k] (thesis chapter 3,
/// r != s: finger a sees the obstacle P ⊕ D_r, finger b sees P ⊕ D_s; the configuration space
/// of the part is still SE(2) and a pose is free when every finger clears int P by its own
/// radius). Preconditions as above plus radii.size() == fingers.size() (InputError
/// bad_parameter otherwise) and finger k admissible for radii[k]. The single-radius overload is
/// this one with all radii equal, and gives the same results.
SearchResult certify_cage(const Polygon& polygon, const std::vector<Point2>& fingers,
                          const std::vector<double>& radii, const SearchOptions& options = {});

/// Independently re-verify an escape motion: path[0] is exactly the identity pose, every
/// straight segment between consecutive poses lies in free space, and the last pose lies in the
/// escape shell of these fingers (|t' - g| > rho_f + R_c, docs/certifier.md; from there a radial
/// translation reaches infinity). Segments are covered by
/// boxes of poses that are surely free (subdivided as needed); a pure translation at theta = 0
/// is also accepted when an exact rational test proves it (needed when a finger touches P).
/// Returns false (never throws) on anything it cannot prove, including invalid input.
bool verify_escape(const Polygon& polygon, const std::vector<Point2>& fingers, double radius,
                   const std::vector<Pose>& path);
/// The same with one radius per finger (radii.size() == fingers.size(), else false).
bool verify_escape(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii,
                   const std::vector<Pose>& path);

}  // namespace cagekit::certify
