// SPDX-License-Identifier: GPL-3.0-or-later
// Existence of two-point-finger minimum and maximum grasps (thesis chapter 4, section 4.3;
// the "no cage" test of Lemma 4.4.1's proof, made independent of Lemma 3.2.6's "no parallel
// edges" assumption). Used by CagingQuery::build to skip the squeezing and/or stretching sweep
// when a lemma proves that sweep can report nothing. The proof is in docs/two-finger.md,
// "Chapter 4: minimum and maximum grasps".
//
// In short, for point fingers around a simple polygon P (F = R^2 \ int P, connected):
//  * a lower-bounded component of F_{<=d} is compact, so the finger distance attains its
//    minimum on it, at a LOCAL MINIMUM of |ab| over F x F with a != b; first-order optimality
//    puts both fingers on dP, never at a convex corner, with b - a in the normal cone at a and
//    a - b in the one at b: a squeezing equilibrium grasp whose contacts are reflex corners or
//    side interiors (two side interiors: two antiparallel sides facing each other, a family);
//  * an upper-bounded component of F_{>=d} is compact too; at its maximum both fingers are at
//    reflex corners (a side interior or a convex corner always lets the distance grow), with
//    a - b in the normal cone at a and b - a in the one at b.
// With Theorem 3.2.2 (every cage is squeezing or stretching): no such squeezing grasp means no
// squeezing cage at all, no such stretching grasp means no stretching cage. Non-strict minima
// (parallel edges) are included, so nothing is assumed about parallel edges.
#pragma once

#include <cstddef>
#include <string>

#include "cagekit/geometry/polygon.hpp"

namespace cagekit::two_finger {

struct ExtremalGraspScan {
  /// Some squeezing equilibrium grasp with no finger at a convex corner exists (a necessary
  /// condition for any squeezing cage). False proves that no arrangement is squeezing caging.
  bool minimum_candidate = false;
  /// Some stretching equilibrium grasp with both fingers at reflex corners exists (necessary
  /// for any stretching cage). False proves that no arrangement is stretching caging.
  bool maximum_candidate = false;
  /// The first candidate found of each kind, in words (empty when none), e.g.
  /// "reflex corner 4 - side 9..11".
  std::string minimum_witness, maximum_witness;
  std::size_t reflex_corners = 0, sides = 0;
  std::size_t pairs_tested = 0;  // feature pairs examined before the scan could stop
};

/// Scan P's reflex corners and sides (maximal chains of collinear edges) for the candidates
/// above; stops as soon as both kinds are found. Every test is an exact sign (double filter,
/// GMP fallback). Point fingers only. Complexity O(R^2 + R*S + S^2) with R reflex corners and S
/// sides in the worst case (no candidate), typically far less when P can be caged.
ExtremalGraspScan scan_extremal_grasps(const Polygon& polygon);

}  // namespace cagekit::two_finger
