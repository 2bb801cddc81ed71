// SPDX-License-Identifier: GPL-3.0-or-later
// Capture ranges of the immobilizing grasps of two equal disk fingers of radius r > 0 (two-finger
// issue, item 3; the point-finger version is capture_range.hpp). Disk fingers against P are point
// fingers against P_r = P ⊕ D_r (thesis section 2.1), so the definition is that of
// capture_range.hpp with P_r in place of P: for an immobilizing grasp g of P_r the finger
// CENTRES are pulled back symmetrically along the grasp line (apart for squeezing, together for
// stretching), and the capture range is the set of centre distances w from which a gripper
// closing (opening) along that line onto g keeps the part caged.
//
// Why it is right (docs/two-finger.md, "Capture ranges of disk fingers"):
//  * g is immobilizing, so it is a strict local minimum (squeezing) / maximum (stretching) of the
//    finger distance on ∂P_r × ∂P_r (thesis Lemmas 3.2.3, 3.2.4; grasps/immobilization.hpp) and
//    lies in a lower- (upper-) bounded component of F_{<=|g|} (F_{>=|g|}); pulled back by a tiny
//    clearance it cages (design notes; thesis section 3.2.2).
//  * The implementation starts at a pulled-back placement g0 = (a0, b0) with double coordinates
//    (the grasp's centres rounded, then pulled by `pull`·|g|), checked exactly to be admissible,
//    and moves a0 + t e, b0 - t e with e = a0 - b0 (squeezing; -e for stretching), t >= 0. The
//    width is then exactly (1 ± 2t)|e|, monotone in t, so every admissible placement on the way
//    lies in g0's component of F_{<=w} (F_{>=w}) and is caging iff w < crit_max(g0)
//    (w > crit_min(g0)) (thesis section 3.2.1, Theorem 3.2.2: the same bottleneck argument as for
//    point fingers).
//  * crit_max(g0) / crit_min(g0) come from DiskFingerDecider: exact when it snapped to one
//    equilibrium-grasp distance of P_r, otherwise a certified enclosure [lo, hi].
//  * Collisions: the first t > 0 at which a pulled centre comes within r of ∂P (the disk touches
//    P; admissibility is dist(centre, P) >= r) is computed EXACTLY: per edge the set of t with
//    dist² <= r² is a union of intervals whose ends are roots of rational quadratics or of linear
//    functions with a sqrt(r²|edge|²) term, compared exactly (CORE::Expr). A touching contact
//    ends the range (conservatively: the disk might slide on).
// Grasps whose start placement is not admissible after the pull, or whose component the decider
// cannot decide, are reported with `status` saying so (never a guessed range).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/grasps/equilibrium.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"

namespace cagekit::two_finger {

struct DiskCaptureOptions {
  /// Pull-back of the start placement, relative to the grasp's centre distance |g| (far above the
  /// rounding of the exact centres to doubles). Larger pulls are tried (x100, x10^4) when the
  /// rounded start is not admissible.
  double pull = 1e-9;
  /// Query options of the decider (bounds are always requested).
  DiskQueryOptions query = {};
};

/// How the far end of a capture range is known.
enum class RangeEnd {
  exact,    // an exact number: `far_exact` (a collision root, or a snapped critical distance)
  bounds,   // a certified enclosure [far_lo, far_hi]
  unknown,  // the decider did not decide the start placement: no range is claimed
};
const char* to_string(RangeEnd e);

struct DiskCaptureRange {
  grasps::TwoFingerGrasp grasp;  // the immobilizing grasp of P_r (finger centres on ∂P_r)
  bool squeezing = true;
  double grasp_distance = 0;      // |g|, centre distance of the grasp (display)
  std::string grasp_distance_exact;  // the grasp library's exact text ("sqrt(q) + 2r" form)
  /// Start placement (pulled back, double coordinates, exactly admissible) and its width |e|.
  Point2 start_a, start_b;
  double start_width = 0;
  /// The decider at the start placement.
  DiskVerdict start_verdict = DiskVerdict::undecided;
  std::string decider_method;
  /// The critical distance of the start's component (squeezing: crit_max, stretching: crit_min):
  /// certified enclosure; `critical_exact` when snapped; `critical_infinite` when a finger is in a
  /// bounded pocket of F_r (every admissible pulled placement cages).
  DistanceBounds critical;
  std::string critical_exact;
  bool critical_infinite = false;
  /// Decider queries at placements farther along the pull that tightened the enclosure (the
  /// start's fingers touch P_r, so the sandwich's outer side cannot bound it there).
  int samples = 0;
  /// First collision of a pulled centre with P_r (exact): width at the touching placement.
  bool collision = false;
  std::string collision_exact;  // e.g. "(1 + 2*t)*sqrt(E)" with t the exact root, see .cpp
  double collision_lo = 0, collision_hi = 0;  // certified enclosure of that width
  /// The capture range: the open interval (grasp_distance, far) for squeezing, (far,
  /// grasp_distance) for stretching, far = min / max of the critical distance and the collision
  /// width. `far_lo` <= far <= `far_hi` (certified; equal ends only when both are the same
  /// double). With `end == exact`, `far_exact` is its exact text.
  RangeEnd end = RangeEnd::unknown;
  double far_lo = 0, far_hi = 0;
  std::string far_exact;
  /// What ends the range: "critical distance", "collision", "critical distance or collision"
  /// (their enclosures overlap), "" when unknown.
  std::string limited_by;
  /// Finger centres at the far end (display, far_lo for squeezing / far_hi for stretching: a
  /// placement inside the range's closure).
  Point2 far_a, far_b;
  /// Why the range is unknown or what was conservative.
  std::string status;
};

/// Capture ranges of every non-family immobilizing grasp in `immobilizing` (from
/// grasps::immobilizing_grasps(P, r, r)), in the same order. The decider must be built for
/// (P, r). Complexity: O(n) exact edge tests per grasp (double-filtered) plus one decider query.
std::vector<DiskCaptureRange> disk_capture_ranges(const Polygon& polygon, double r,
                                                  const DiskFingerDecider& decider,
                                                  const grasps::GraspSet& immobilizing,
                                                  const DiskCaptureOptions& options = {});

/// Is P two-finger cageable with equal disks of radius r? What the thesis allows concluding from
/// the immobilizing grasps of P_r (thesis section 3.2.2).
enum class Cageability { yes, no, unknown };
const char* to_string(Cageability c);
struct CageabilityReport {
  Cageability answer = Cageability::unknown;
  std::string reason;
  bool parallel_edges = false;     // P has two parallel edges (exact test)
  std::size_t immobilizing = 0;    // immobilizing grasps of P_r (families are never immobilizing)
  std::size_t families = 0;        // equilibrium families on antiparallel sides
  std::size_t family_cages = 0;    // families whose pulled-back middle member the decider finds caging
};

/// Rules, in order:
///  1. some immobilizing grasp: yes (pulled back by a tiny clearance it cages; design notes, thesis
///     3.2.2 — also confirmed by the decider at the range starts);
///  2. P convex: no (P_r is convex; two fingers never cage a convex set);
///  3. the grasp enumeration skipped degenerate configurations: unknown;
///  4. a squeezing / stretching family whose middle member, pulled back, the decider finds caging:
///     yes (certified at that placement);
///  5. no parallel edges: no (Lemma 3.2.6 with P_r: cageable iff immobilizable);
///  6. otherwise unknown: with parallel edges a minimal grasp can be a family member, which is not
///     immobilizing (it slides), so Lemma 3.2.6 does not apply.
/// `equilibrium` is grasps::equilibrium_grasps(P, r, r).
CageabilityReport disk_cageability(const Polygon& polygon, double r, const DiskFingerDecider& decider,
                                   const grasps::GraspSet& equilibrium,
                                   const std::vector<DiskCaptureRange>& ranges);

/// True when two edges of P are parallel (exact: cross product of edge vectors is 0).
bool has_parallel_edges(const Polygon& polygon);

}  // namespace cagekit::two_finger
