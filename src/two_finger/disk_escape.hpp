// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the straight escape of a hand of disk fingers (docs/two-finger.md, "Straight escape
// to infinity"), with one radius per finger so that the equal-radius decider (disk_fingers.cpp)
// and the unequal-radius one (unequal_disks.cpp) share it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::two_finger::detail {

/// A side of P (its index; *sense = ±1 the direction along or against it) along which every
/// finger f[i], keeping distance >= radius[i] from P (radius2[i] = radius[i]², exact), slides to
/// infinity: an exact proof that P escapes. Nothing when no side works.
std::optional<std::size_t> straight_escape(const Polygon& P, const std::vector<double>& radius,
                                           const std::vector<Exact>& radius2, const std::vector<Point2>& f,
                                           int* sense);

}  // namespace cagekit::two_finger::detail
