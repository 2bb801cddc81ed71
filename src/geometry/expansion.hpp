// SPDX-License-Identifier: GPL-3.0-or-later
// Exact signs of small polynomials in double coordinates without GMP: floating-point
// expansions (sums of non-overlapping doubles), after J. R. Shewchuk, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates" (1997): TwoSum, TwoDiff and
// Dekker's TwoProduct are error-free, Grow-Expansion with zero elimination keeps a
// non-overlapping expansion in increasing magnitude, whose sign is the sign of its last
// (largest) component. Internal header (src/), used by the point location of the vertical
// decomposition and by the two-finger query on degenerate placements (docs/two-finger.md,
// "Exact model").
//
// Validity: error-freeness needs no overflow and no underflow. exact_range() accepts
// coordinates that are 0 or of magnitude in [2^-300, 2^300]; then every difference, its
// rounding error (0 or >= 2^-353 in magnitude: a multiple of the smaller input's ulp), every
// product of two such terms and its error stay normal and finite. Callers fall back to GMP
// outside that range. Requires -ffp-contract=off (set in CMakeLists.txt): a fused multiply-add
// would change the error terms.
#pragma once

#include <cmath>

namespace cagekit::expansion {

inline bool exact_range(double v) {
  const double a = std::fabs(v);
  return a == 0 || (a >= 0x1p-300 && a <= 0x1p300);
}

/// x + y = a + b exactly, x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}
/// x + y = a - b exactly, x = fl(a - b).
inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x, av = x + bv;
  y = (a - av) + (bv - b);
}
inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}
/// x + y = a * b exactly, x = fl(a * b) (Dekker).
inline void two_prod(double a, double b, double& x, double& y) {
  x = a * b;
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  const double e1 = x - ah * bh, e2 = e1 - al * bh, e3 = e2 - ah * bl;
  y = al * bl - e3;
}

/// A sum of up to 64 non-overlapping doubles, increasing magnitude, no zeros.
struct Sum {
  double c[64];
  int n = 0;
  void add(double b) {
    if (b == 0) return;
    int k = 0;
    double q = b;
    for (int i = 0; i < n; ++i) {
      double h;
      two_sum(q, c[i], q, h);
      if (h != 0) c[k++] = h;
    }
    if (q != 0) c[k++] = q;
    n = k;
  }
  void add_product(double a, double b) {
    if (a == 0 || b == 0) return;
    double x, y;
    two_prod(a, b, x, y);
    add(y);
    add(x);
  }
  /// += (a1 - a2) * (b1 - b2), exactly (each difference as an exact pair first).
  void add_diff_product(double a1, double a2, double b1, double b2) {
    double as, ae, bs, be;
    two_diff(a1, a2, as, ae);
    two_diff(b1, b2, bs, be);
    add_product(ae, be);
    add_product(ae, bs);
    add_product(as, be);
    add_product(as, bs);
  }
  int sign() const { return n == 0 ? 0 : c[n - 1] > 0 ? 1 : -1; }
};

/// sign((b - a) x (c - a)) exactly; every coordinate must pass exact_range().
inline int orientation_sign(double ax, double ay, double bx, double by, double cx, double cy) {
  Sum s;
  s.add_diff_product(bx, ax, cy, ay);
  s.add_diff_product(ay, by, cx, ax);
  return s.sign();
}

}  // namespace cagekit::expansion
