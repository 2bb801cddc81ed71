// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: certified double enclosures of square roots of exact squares, used wherever a
// critical distance (stored exactly as its square, two_finger/caging.hpp) is reported or compared
// as a double bound. Rounding sqrt of a double square instead underflows at tiny magnitudes and
// can give an empty or wrong interval (review 7, tests/two_finger/test_review7_disks.cpp).
#pragma once

#include <utility>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/two_finger/caging.hpp"

namespace cagekit::two_finger::detail {

/// [lo, hi] with lo <= sqrt(q) <= hi, both doubles, checked exactly (lo² <= q <= hi²); a few
/// ulps wide. Falls back to [0, inf] when the double range cannot hold sqrt(q) tightly.
std::pair<double, double> sqrt_enclosure(const Exact& q);

/// Certified lower / upper end of a critical distance from the structure's exact square
/// (needs QueryOptions::exact_values); infinity for an infinite one.
double lower_of(const CriticalDistance& c);
double upper_of(const CriticalDistance& c);

}  // namespace cagekit::two_finger::detail
