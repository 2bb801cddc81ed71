// SPDX-License-Identifier: GPL-3.0-or-later
// Certified polygonal bounds of the generalized polygon P_r = P ⊕ D_r (thesis section 2.1: a
// disk finger of radius r against P is a point finger against P_r), with double vertices so
// that the point-finger algorithms (which take double vertices as exact rationals) apply.
//
//   inner: a simple polygon R with R ⊆ P_r       (from P ⊕ Q_in,  Q_in ⊂ D_{r-m} a k-gon)
//   outer: a simple polygon R with R ⊇ P_r       (from P ⊕ Q_out, Q_out ⊃ D_{r+m} a k-gon)
//
// Both inclusions are proven, not assumed (docs/two-finger.md, "Disk fingers"): Q_in's vertices
// satisfy |q|^2 <= (r-m)^2 exactly, Q_out is checked exactly to be convex with every edge line
// at distance >= r+m from the origin, the Minkowski sum is computed exactly (CGAL, rational
// kernel), and its vertices are rounded to doubles with every rounding displacement checked
// exactly to be < m. A rounded closed curve within e < m of the exact boundary has the same
// winding number as the exact one around every point farther than e from that boundary, which
// gives both inclusions. Holes of the exact sum: filled for the outer bound (still a superset);
// the inner bound is refused (its filled outline need not lie in P_r).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "cagekit/geometry/polygon.hpp"

namespace cagekit {

enum class OffsetSide { inner, outer };

struct OffsetBound {
  /// The certified polygon; empty when it could not be certified (then `failure` says why:
  /// holes in an inner sum, a rounded outline that is not simple, radius below the margin).
  std::optional<Polygon> polygon;
  std::string failure;
  int sides = 0;              // k, the number of vertices of Q
  double margin = 0;          // m (rounding margin, larger than every rounding displacement)
  std::size_t holes = 0;      // holes of the exact sum P ⊕ Q (filled on the outer side)
  /// Inner side refused because r <= 4m (the double vertices cannot resolve D_r).
  bool radius_below_margin = false;
  /// Upper bound of the Hausdorff distance between ∂R and ∂P_r, for reports:
  /// inner r(1 - cos(pi/k)) + 2m, outer r(1/cos(pi/k) - 1) + 2m (plus the 2^-30 relative slack
  /// of the k-gon's radius).
  double gap = 0;
  double seconds = 0;
};

/// Preconditions: r > 0 finite, 3 <= k <= 2^16. Complexity: the exact Minkowski sum by reduced
/// convolution (CGAL), O(n k) convolution segments in the worst case, typically O(n + k) on
/// the outline. Throws InputError(bad_parameter) for a bad r or k; never a wrong bound.
OffsetBound certified_offset(const Polygon& polygon, double r, int k, OffsetSide side);

}  // namespace cagekit
