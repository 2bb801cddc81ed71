// SPDX-License-Identifier: GPL-3.0-or-later
// Deciding ONE three-finger placement (a, b, c) of point fingers: the oracle that `cagekit
// query` uses for three-finger lines and that labels faces of C(a, b) (caging_set.hpp).
//
// Method (docs/three-finger.md, "Deciding one placement"):
//  1. If two of the three fingers already cage P, so do all three (more fingers only shrink the
//     free configuration space, so a bounded component stays bounded). Decided EXACTLY by the
//     two-finger query structure (thesis chapter 3, two_finger/caging.hpp).
//  2. Otherwise, by default, the thesis's connectivity graph G_δ (Lemma 5.2.4,
//     three_finger/connectivity_graph.hpp): an exact decision for every placement, including
//     placements on the caging curve K(a, b) (the free space is closed).
//     Selectable instead (PlacementMethod::certify, for cross-checks): the certifying search in
//     SE(2) (certify/escape_search.hpp); it is sound and terminates off K(a, b) (design notes,
//     "Exact, not sampled"), but a placement on or extremely close to K(a, b) may exhaust the
//     budget: the result is then `undecided`, never a guess.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/three_finger/caging_set.hpp"

namespace cagekit::three_finger {

enum class PlacementMethod {
  connectivity_graph,  // exact, never undecided (default)
  certify,             // the certifying search (cross-checks; may be undecided)
};

struct PlacementOptions {
  PlacementMethod method = PlacementMethod::connectivity_graph;  // step 2
  double time_limit_seconds = 60;     // certifying search budget per placement (<= 0: none)
  std::size_t max_cells = 40'000'000; // certifying search cell budget (~16 bytes a cell)
  int max_levels = 12;                // resolution levels of the search
};

struct PlacementDecision {
  PlacementVerdict verdict = PlacementVerdict::undecided;
  /// Search size when G_δ decided (nodes of the component visited; 0 otherwise).
  std::size_t graph_nodes = 0;
  /// "two-finger sub-cage (exact)", "connectivity graph G_δ (exact)" or "certifying search",
  /// with its reason.
  std::string method;
  /// Non-empty when G_δ could not be used for this placement (input outside its validated
  /// magnitude range): why. The certifying search decided instead, or left it undecided.
  std::string graph_not_applicable;
  double seconds = 0;
};

/// Decides placements of three point fingers around one polygon; builds the two-finger
/// structure once (O(n^2) space, thesis Theorem 3.3.4) and the vertical decomposition of G_δ
/// once per hand size class, and reuses them for every placement. Not thread-safe.
class PlacementDecider {
 public:
  explicit PlacementDecider(const Polygon& polygon, const PlacementOptions& options = {});
  ~PlacementDecider();
  PlacementDecider(PlacementDecider&&) noexcept;
  PlacementDecider& operator=(PlacementDecider&&) noexcept;

  /// Preconditions: a, b, c admissible point fingers (not in int P); else InputError.
  PlacementDecision decide(const Point2& a, const Point2& b, const Point2& c) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagekit::three_finger
