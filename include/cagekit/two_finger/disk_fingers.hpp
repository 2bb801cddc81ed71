// SPDX-License-Identifier: GPL-3.0-or-later
// Caging verdicts for disk fingers of radius r > 0 (two or three fingers) from the exact
// point-finger structures, by a certified sandwich of P_r = P ⊕ D_r (thesis section 2.1: disk
// fingers against P are point fingers against P_r). Method and proofs: docs/two-finger.md,
// "Disk fingers".
//
// With the fingers fixed, a larger part has fewer free poses (a pose is free when no finger
// meets the part's interior). For polygons P_in ⊆ P_r ⊆ P_out (geometry/offset.hpp):
//  - point fingers that cage P_in cage P_r: the start component of P_r's free poses lies in
//    the start component of P_in's, which is bounded;
//  - point fingers outside int P_out that do not cage P_out do not cage P_r: P_out's unbounded
//    start component lies in P_r's start component.
// For two fingers also the critical distances are sandwiched (more free space, more paths):
// crit_max(P_in) <= crit_max(P_r) <= crit_max(P_out) and
// crit_min(P_out) <= crit_min(P_r) <= crit_min(P_in) (two_finger/caging.hpp).
// Snapping (two fingers): a critical distance other than |ab| is the distance of an equilibrium
// grasp of P_r (thesis 2.1.2, Rimon-Blake; section 4.4), so a line in the gap with no exact
// candidate between |ab| and the outer bounds is not caging, and a single candidate inside an
// enclosure is the exact critical distance (src/two_finger/disk_snap.cpp, CORE::Expr).
// Levels with growing k (sides of the k-gons) are built lazily and cached. A hand touching ∂P_r
// is first lifted off it by an exact translation or, when the contact normals positively span
// the plane, by an exact rational rotation whose swept arcs are certified to keep distance >= r
// (src/two_finger/disk_rotation.cpp); the lifted hand is decided instead (same component of the
// closed free space). A placement left undecided by every level (and by snapping) is tried for
// a straight escape of the whole hand to infinity (fingers sliding along sides of P at distance
// >= r: not caging by definition), then, on small polygons, for a quarter turn followed by that
// escape (pinched channels exactly 2r wide), and otherwise reported undecided (the caller falls
// back to the certifier). Proofs: docs/two-finger.md, "Lifting the hand off ∂P_r by a rotation"
// and "Quarter-turn escape through pinched channels".
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/two_finger/caging.hpp"

namespace cagekit::two_finger {

struct DiskFingerOptions {
  /// Sides k of Q_in / Q_out per refinement level, tried in order (the gap to ∂P_r is about
  /// r pi^2 / (2 k^2): 4.8e-3 r, 3.0e-4 r, 1.9e-5 r).
  std::vector<int> sides = {32, 128, 512};
  /// Three-finger structures (three_finger::PlacementDecider on P_in, P_out): budget of its
  /// certificate fallback in seconds (the default method, G_δ, is exact and needs none).
  double three_finger_time_limit_seconds = 10;
  /// Answer "caging" when a finger lies in a bounded pocket of F_r (exact, free_space.hpp).
  bool use_free_space_pockets = true;
  /// Two fingers: snap to the exact equilibrium-grasp distances of P_r (docs/two-finger.md,
  /// "Snapping"): decide a line left in the gap as not caging when no candidate critical
  /// distance lies between |ab| and the outer bounds, and (with bounds) report a critical
  /// distance exactly when one candidate lies in its enclosure. Enumerates the grasps once.
  bool snap = true;
};

enum class DiskVerdict { caging, not_caging, undecided };

/// A certified interval [lo, hi] (hi may be +infinity: unknown upper bound; lo may be 0).
struct DistanceBounds {
  double lo = 0;
  double hi = std::numeric_limits<double>::infinity();
  bool known() const { return lo > 0 || hi < std::numeric_limits<double>::infinity(); }
};

struct DiskDecision {
  DiskVerdict verdict = DiskVerdict::undecided;
  int sides = 0;            // k of the level that decided (0: pocket theorem or undecided)
  std::string method;       // what decided, or why nothing did
  /// Two fingers, with DiskQueryOptions::bounds: certified enclosures of P_r's critical
  /// distances (the tightest over the levels tried; square roots of the structures' exact
  /// squares rounded outward, checked exactly); otherwise [0, inf]. Always: the cage kind
  /// when both kinds are settled.
  DistanceBounds critical_max, critical_min;
  bool kind_known = false;
  CageKind kind = CageKind::none;
  /// Snapping: the verdict came from it, and / or the exact critical distances it identified
  /// (the grasp's exact text, e.g. "sqrt(36) + 2/5"; empty when not identified).
  bool snapped = false;
  std::string critical_max_exact, critical_min_exact;
  double seconds = 0;
};

struct DiskLevelStats {
  int sides = 0;
  std::size_t inner_vertices = 0, outer_vertices = 0;  // 0: that side not available
  std::string inner_failure, outer_failure;
  std::size_t outer_holes = 0;
  double inner_gap = 0, outer_gap = 0;
  double seconds_offsets = 0, seconds_two_finger = 0, seconds_three_finger = 0;
};

/// Decides disk-finger placements of one polygon and radius; builds each level on first use
/// and keeps it (two CagingQuery structures, and two PlacementDeciders for three fingers).
/// Not thread-safe (lazy construction inside decide).
struct DiskQueryOptions {
  bool bounds = false;  // fill DiskDecision::critical_max / critical_min (exact squares, slower)
};

class DiskFingerDecider {
 public:
  /// Preconditions: P valid, r > 0 finite (InputError bad_parameter otherwise).
  DiskFingerDecider(const Polygon& polygon, double radius, const DiskFingerOptions& options = {});
  ~DiskFingerDecider();
  DiskFingerDecider(DiskFingerDecider&&) noexcept;
  DiskFingerDecider& operator=(DiskFingerDecider&&) noexcept;

  /// Two or three fingers, each admissible for radius r (Polygon::admits_disk; InputError
  /// bad_finger otherwise). Never a wrong definite verdict; `undecided` when no level decides
  /// and no straight translation of the hand to infinity keeps every finger at distance >= r
  /// from P (docs/two-finger.md, "Straight escape to infinity"). InputError(unsupported) instead
  /// of `undecided` when r is too small for any certified inner bound (r <= 4m, about
  /// max|P| 2^-48): such a line needs the disks' size and nothing here can resolve it.
  /// Cost: O(log n) per level already built (two fingers), one G_δ search (three fingers);
  /// the straight escape O(n^2) per finger (double filter, exact checks for survivors).
  DiskDecision decide(const std::vector<Point2>& fingers, const DiskQueryOptions& q = {}) const;

  /// Levels built so far.
  std::vector<DiskLevelStats> levels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagekit::two_finger
