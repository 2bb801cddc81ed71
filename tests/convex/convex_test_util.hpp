// SPDX-License-Identifier: GPL-3.0-or-later
// Scene choices shared by the convex caging-curve tests: a base distance between the least and
// the greatest base diameter, and a random orientation where P[alpha] has triangular edges.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/canonical.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::convex::test_util {

/// lo + f (hi - lo) for the least / greatest base diameter of P over 120 orientations.
inline double mid_distance(const Polygon& P, double f = 0.5) {
  double lo = 1e300, hi = 0;
  for (int k = 0; k < 120; ++k) {
    const double w = to_double(base_diameter(P, Orientation::from_alpha(-M_PI + 2 * M_PI * (k + 0.5) / 120)).length);
    lo = std::min(lo, w), hi = std::max(hi, w);
  }
  return lo + f * (hi - lo);
}

/// A random rational orientation where P[alpha] exists and has triangular edges.
inline bool pick_orientation(const CagingSolver& s, std::mt19937_64& rng, Orientation& o) {
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int k = 0; k < 200; ++k) {
    o = Orientation::from_alpha(u(rng));
    const auto iv = s.space().interval_of(o);
    if (iv && s.space().intervals()[*iv].defined && !s.space().intervals()[*iv].triangular_edges.empty())
      return true;
  }
  return false;
}

}  // namespace cagekit::convex::test_util
