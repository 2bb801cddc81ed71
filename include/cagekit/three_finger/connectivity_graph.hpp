// SPDX-License-Identifier: GPL-3.0-or-later
// The exact δ-connectivity graph G_δ of a three-finger hand (thesis section 5.2.2, Lemma 5.2.4),
// searched implicitly from one placement to decide whether that placement cages P.
//
// The hand is the triangle of the three input fingers f1 = a, f2 = b, f3 = c (point fingers,
// input doubles taken as exact rationals). A rigid motion g = (w, p), w = (u, v) on the unit
// circle, maps x to R_w x + p; the input placement is w = (1, 0), p = 0. F_δ is the set of motions
// keeping every finger in F = R² \ int P. The placement cages P iff its component of F_δ is bounded.
//
// Method (docs/three-finger.md, "Deciding one placement", with the proofs):
//  1. A box Q around P with margin > D (D the largest finger distance): a motion with a finger on
//     ∂Q escapes by a translation, and an unbounded component reaches ∂Q; so the placement cages
//     iff its component of F_δ ∩ {all fingers in Q} holds no motion with a finger on ∂Q.
//  2. T = the vertical decomposition of Q \ int P (geometry/vertical_decomposition.hpp). For a
//     triple τ = (t1, t2, t3) of trapezoids, S_τ = {g : g(f_i) ∈ t_i}; every slice w = const is a
//     convex polygon of translations, so the components of S_τ are the arcs of
//     Θ_τ = {w : slice nonempty}, which is S¹ ∩ (a convex polygon in (u, v)) by Farkas' lemma.
//  3. Nodes (τ, arc of Θ_τ); edges through the facets e × t2 × t3 (e a wall between t1 and t1'),
//     whose arcs each lie in one arc of both sides (the fan argument of docs/two-finger.md).
//  4. Best-first search from the node of the input placement; reaching a node with a finger on
//     ∂Q: not caging; exhausting the component: caging.
// Exact model: arc end points are roots t = tan(θ/2) in Q(√D) of rational quadratics, ordered by a
// floating-point interval filter (outward-rounded, provably enclosing) with an exact fallback
// in Q(√D1, √D2) (convex/orientation.hpp). Every verdict is exact; the free space is closed, so a
// placement exactly on the caging curve K(a, b) gets the verdict of the closed-set definition.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::three_finger {

struct ConnectivityOptions {
  /// Bound on the hand size D (largest distance between two fingers) used to size the box Q the
  /// first time. A hand larger than the current bound rebuilds the decomposition with a larger
  /// box (the bound at least doubles). A box bigger than needed is always correct. 0: size it from
  /// the first hand.
  double hand_size_bound = 0;
  /// Best-first order (towards ∂Q) rather than breadth-first. Both are exact; best-first stops
  /// non-caging placements early.
  bool best_first = true;
  /// Decide signs and order end points by the interval filter when it is conclusive (exact
  /// fallback otherwise). false: every predicate exact (slow; for testing the filter).
  bool interval_filter = true;
};

struct ConnectivityStats {
  std::size_t nodes_visited = 0;      // nodes (τ, arc) taken from the queue
  std::size_t triples_evaluated = 0;  // Θ_τ computed (each cached for the rest of the search)
  std::size_t facets_tested = 0;      // Θ_φ computed for facets (walls and box sides)
  std::size_t facets_pruned = 0;      // facets rejected by the conservative distance test
  std::size_t facets_skipped = 0;     // facets not evaluated: every arc behind them already queued
  std::size_t constraints = 0;        // Farkas half-planes A u + B v <= C intersected with S¹
  std::size_t exact_fallbacks = 0;    // predicates the interval filter could not decide
  std::size_t cells = 0;              // trapezoids of the decomposition in use
  std::size_t box_builds = 0;         // decompositions built so far by this object
  double seconds = 0;                 // wall time of this decision
};

struct ConnectivityDecision {
  bool caging = false;
  /// Why: "component of G_δ exhausted (... nodes)", "a node reaches the box boundary", or
  /// "a finger is farther than the hand size from P".
  std::string reason;
  ConnectivityStats stats;
};

/// Decides placements of three point fingers around one polygon through G_δ. The vertical
/// decomposition is built once (and again only for a hand larger than the current box allows);
/// each decision searches only the component of its own placement.
/// Complexity per decision: O(K) Θ computations of constant size for the K nodes of the
/// component visited (K = O(n³) in the worst case, thesis Lemma 5.2.3), each O(1) with doubles
/// except for the rare exact fallbacks.
class ConnectivityGraph {
 public:
  explicit ConnectivityGraph(const Polygon& polygon, const ConnectivityOptions& options = {});
  ~ConnectivityGraph();
  ConnectivityGraph(ConnectivityGraph&&) noexcept;
  ConnectivityGraph& operator=(ConnectivityGraph&&) noexcept;

  /// Preconditions: a, b, c finite and not in int P (InputError bad_finger otherwise). Exact.
  /// Not thread-safe (the decomposition may be rebuilt for a larger hand).
  ConnectivityDecision decide(const Point2& a, const Point2& b, const Point2& c) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagekit::three_finger
