// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the adaptive (hierarchical-grid) variant of the certifying search
// (docs/certifier.md, "Adaptive refinement"). certify_cage dispatches here when
// SearchOptions::adaptive is set; the uniform search stays in escape_search.cpp.
#pragma once

#include <chrono>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "pose_classifier.hpp"

namespace cagekit::certify::detail {

/// The search on a hierarchical grid in (x', y', theta): root cells are those of the uniform
/// search's level 0 (half-width h0, n_theta(0) angle cells), each refinement halves a cell in
/// x and y, and in theta when n_theta doubles at that depth. Only mixed cells reached by the
/// flood from the identity that lie on a cheapest leak or escape candidate are refined.
/// `n_theta[d]` is the number of angle cells at depth d (d < options.max_levels; ratio 1 or 2
/// between consecutive depths). Verdicts are sound: caging from a closed flood, not-caging only
/// with a path accepted by verify_escape.
SearchResult adaptive_search(const Polygon& polygon, const std::vector<Point2>& fingers,
                             const std::vector<double>& radii,
                             const Scene& scene, double h0, const std::vector<std::int64_t>& n_theta,
                             const SearchOptions& options, std::chrono::steady_clock::time_point t0);

}  // namespace cagekit::certify::detail
