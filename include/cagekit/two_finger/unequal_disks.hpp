// SPDX-License-Identifier: GPL-3.0-or-later
// Two disk fingers of different radii r != s (thesis chapter 3: finger a moves in F_r, the free
// space of P ⊕ D_r, finger b in F_s; the configuration space is F_r × F_s, without the a <-> b
// symmetry of the equal case). Method and proofs: docs/two-finger.md, "Unequal radii".
//
// What is exact here, without a point-finger structure over two different obstacle polygons
// (which is not implemented; see the docs):
//  - P convex: two disks of any radii never cage it (each finger is a convex obstacle in the
//    plane of translations; the complement of two convex sets is connected and unbounded).
//  - A finger in a bounded pocket of its own free space (a in F_r, b in F_s) cages.
//  - Monotonicity in the radii: with the fingers fixed, larger disks leave the part fewer free
//    poses. With m = min(r, s) and M = max(r, s), the free poses of (r, s) contain those of
//    (M, M) and are contained in those of (m, m), so
//      (m, m) caging  =>  (r, s) caging,
//      (M, M) not caging (both fingers admissible for M)  =>  (r, s) not caging,
//    and likewise per kind (squeezing / stretching) and for the critical distances:
//      crit_max(m, m) <= crit_max(r, s) <= crit_max(M, M),
//      crit_min(M, M) <= crit_min(r, s) <= crit_min(m, m).
//    The equal-radius verdicts come from the exact structures: CagingQuery (m = 0) and the
//    certified sandwich DiskFingerDecider (radius > 0).
// Everything else is left undecided (the caller falls back to the certifying search with two
// radii, certify::certify_cage(polygon, fingers, {r, s})).
#pragma once

#include <memory>
#include <string>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"

namespace cagekit::two_finger {

struct UnequalDiskOptions {
  DiskFingerOptions disk;           // options of the equal-radius deciders at min(r, s) and max(r, s)
  bool use_free_space_pockets = true;  // the exact pocket theorem per finger and radius
  bool monotonicity = true;         // the (m, m) / (M, M) sandwich (off: only theorems; for tests)
};

struct UnequalDiskDecision {
  DiskVerdict verdict = DiskVerdict::undecided;
  std::string method;               // what decided, or why nothing did
  /// Cage kind, when both kinds are settled by the monotonicity sandwich.
  bool kind_known = false;
  CageKind kind = CageKind::none;
  /// With DiskQueryOptions::bounds: certified enclosures of the critical distances of (r, s)
  /// from those of (m, m) and (M, M) (outward rounded); [0, inf] where a side is missing.
  DistanceBounds critical_max, critical_min;
  double seconds = 0;
};

/// Decides placements (a, b) with finger a of radius r and finger b of radius s. The
/// equal-radius structures are built on first use and kept. Not thread-safe.
class UnequalDiskDecider {
 public:
  /// Preconditions: P valid; r, s finite and >= 0 (InputError bad_parameter otherwise). r == s
  /// is allowed (then both sides of the sandwich are the same decider).
  UnequalDiskDecider(const Polygon& polygon, double r, double s, const UnequalDiskOptions& options = {});
  ~UnequalDiskDecider();
  UnequalDiskDecider(UnequalDiskDecider&&) noexcept;
  UnequalDiskDecider& operator=(UnequalDiskDecider&&) noexcept;

  /// Finger a admissible for r and b for s (InputError bad_finger otherwise). Never a wrong
  /// definite verdict; `undecided` when no theorem and neither side of the sandwich decides.
  /// Cost: that of the equal-radius deciders (O(log n) per built level), plus one exact pocket
  /// location per finger.
  UnequalDiskDecision decide(const Point2& a, const Point2& b, const DiskQueryOptions& q = {}) const;

  double radius_a() const;
  double radius_b() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagekit::two_finger
