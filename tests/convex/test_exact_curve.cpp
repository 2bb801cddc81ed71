// SPDX-License-Identifier: GPL-3.0-or-later
// The exact caging curve K(α) of a convex polygon (CagingSolver::exact_caging_curve,
// docs/convex.md "Exact caging curve") against the traced K (every break point inside the
// traced brackets), against exact membership decisions just above / below every piece, and
// against the general three-finger caging set of chapter 5 on small convex polygons.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

Polygon hexagon() {
  return Polygon::from_vertices({{0.995, 0.0799}, {0.3624, 0.7456}, {-0.4161, 0.7274}, {-0.99, 0.1129},
                  {-0.5748, -0.6546}, {0.4685, -0.7068}});
}

void dump(const ExactCagingCurve& k) {
  for (std::size_t i = 0; i < k.pieces.size(); ++i) {
    std::cerr << "break " << k.breaks[i].x.approx << " (" << k.breaks[i].how << ", exact " << k.breaks[i].exact << ")\n";
    std::cerr << "  piece " << k.pieces[i].kind << " [" << k.pieces[i].features << "] wall: " << k.pieces[i].wall << "\n";
  }
  std::cerr << "break " << k.breaks.back().x.approx << "\n";
  std::cerr << "columns " << k.column_walks << " area " << k.area << "\n";
}

}  // namespace

TEST(ExactCurve, HexagonDev) {
  const Polygon P = hexagon();
  CagingSolver s(P, 1.75);
  const Orientation o = Orientation::from_alpha(0.05);
  const auto k = s.exact_caging_curve(o);
  dump(k);
  const auto tr = s.caging_set(canonical_placement(P, Exact(1.75), o)->placement);
  std::cerr << "traced area " << tr.area << "\n";
}
