// SPDX-License-Identifier: GPL-3.0-or-later
// Exact orientations for the canonical arrangement space of convex polygons (thesis ch. 6).
//
// An orientation alpha in (-pi, pi] is parametrized by t = tan(alpha / 2) in R ∪ {∞}
// (alpha = pi is t = ∞). The rotation by alpha is rational in t:
//     cos alpha = (1 - t^2) / (1 + t^2),   sin alpha = 2t / (1 + t^2),
// so for a rational t every rotated vertex of P is an exact rational point. Every event angle
// of the canonical space (a base finger reaching a vertex, a critical angle, an edge turning
// horizontal, ...) is a root of a polynomial of degree <= 2 in t with rational coefficients:
// it is held exactly as p + q*sqrt(D) (p, q, D rational) or as t = ∞, and compared exactly
// (docs/convex.md, "Exact model").
#pragma once

#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"

namespace cagekit::convex {

/// A rational orientation: t = tan(alpha/2) rational, or t = ∞ (alpha = pi).
struct Orientation {
  bool infinite = false;  // alpha = pi
  Exact t = 0;            // used when !infinite
  /// Exact cosine and sine of alpha.
  Exact cos() const;
  Exact sin() const;
  /// alpha in (-pi, pi] (double, for reports and drawing).
  double alpha() const;
  /// The rational orientation nearest to a double angle alpha: t = tan(alpha/2) rounded to a
  /// double, taken exactly; alpha is first reduced to (-pi, pi]. The orientation used is then
  /// exactly this t (its angle differs from the given alpha by rounding only).
  static Orientation from_alpha(double alpha);
  /// (t is canonicalized: mpq_class(num, den) constructors do not do it.)
  static Orientation from_t(const Exact& t) {
    Orientation o{false, t};
    o.t.canonicalize();
    return o;
  }
  static Orientation pi() { return Orientation{true, 0}; }
};

/// An exact event orientation: a real root t of a t^2 + b t + c (rational a, b, c, not all
/// zero), held as p + q*sqrt(D) with D >= 0, or the point t = ∞ (a root "at infinity" of a
/// polynomial whose degree dropped, i.e. alpha = pi).
struct OrientationRoot {
  bool infinite = false;
  Exact a = 0, b = 0, c = 0;  // defining polynomial (for reports)
  Exact p = 0, q = 0, D = 0;  // t = p + q sqrt(D)
  /// t and alpha as doubles (display only).
  double t_double() const;
  double alpha() const;
  /// "t = p + q*sqrt(D), root of a t^2 + b t + c" or "t = inf (alpha = pi)".
  std::string describe() const;
};

/// Floating-point filter for a finite root t = p + q sqrt(D): v with |v - t| <= e. False (no
/// filter; use the exact comparison) when p, q or D is not exactly representable with a relative
/// error bound (an underflowing or overflowing double), or the root is infinite.
bool approx_root(const OrientationRoot& r, double& v, double& e);

/// Exact three-way comparison of two roots on the t line; ∞ is larger than every finite t.
int compare(const OrientationRoot& x, const OrientationRoot& y);
/// Exact sign of (root - r) for a rational r (∞ - r > 0).
int compare(const OrientationRoot& x, const Exact& r);

/// The real roots of a t^2 + b t + c in R ∪ {∞} (∞ when a == 0 and the polynomial is not
/// identically zero; a double root is reported once). Throws std::invalid_argument when the
/// polynomial is identically zero.
std::vector<OrientationRoot> real_roots(const Exact& a, const Exact& b, const Exact& c);

/// Exact sign of the trigonometric form A cos(alpha) + B sin(alpha) + C at a root
/// (evaluated as (A (1 - t^2) + 2 B t + C (1 + t^2)) / (1 + t^2) in Q(sqrt D); at ∞ it is
/// sign(C - A)).
int sign_trig_at(const OrientationRoot& r, const Exact& A, const Exact& B, const Exact& C);

/// A rational t strictly between two roots x < y (x finite; y may be ∞). Exact.
Exact rational_between(const OrientationRoot& x, const OrientationRoot& y);
Exact rational_above(const OrientationRoot& x);   // a rational > x (x finite)
Exact rational_below(const OrientationRoot& x);   // a rational < x (x finite)

}  // namespace cagekit::convex
