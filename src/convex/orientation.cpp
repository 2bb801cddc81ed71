// SPDX-License-Identifier: GPL-3.0-or-later
// Exact arithmetic in Q(sqrt D) for the event orientations of the canonical space
// (include/cagekit/convex/orientation.hpp; docs/convex.md "Exact model").
#include "cagekit/convex/orientation.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cagekit::convex {
namespace {

int sgn_q(const Exact& v) { return sgn(v); }

// sign(x + y sqrt(A)), A >= 0.
int sign_sqrt1(const Exact& x, const Exact& y, const Exact& A) {
  const int sx = sgn_q(x);
  const int sy = (sgn_q(A) == 0) ? 0 : sgn_q(y);
  if (sy == 0) return sx;
  if (sx == 0 || sx == sy) return sy;
  const int c = cmp(x * x, y * y * A);
  return c > 0 ? sx : (c < 0 ? sy : 0);
}

// sign(x + y sqrt(A) + z sqrt(B)), A, B >= 0.
int sign_sqrt2(const Exact& x, const Exact& y, const Exact& A, const Exact& z, const Exact& B) {
  // g = sign(y sqrt A + z sqrt B)
  const int sa = sgn_q(A) == 0 ? 0 : sgn_q(y);
  const int sb = sgn_q(B) == 0 ? 0 : sgn_q(z);
  int g;
  if (sa == 0) g = sb;
  else if (sb == 0 || sa == sb) g = sa;
  else {
    const int c = cmp(y * y * A, z * z * B);
    g = c > 0 ? sa : (c < 0 ? sb : 0);
  }
  const int sx = sgn_q(x);
  if (g == 0) return sx;
  if (sx == 0 || sx == g) return g;
  // |x| vs |y sqrt A + z sqrt B|: x^2 - (y^2 A + z^2 B) - 2 y z sqrt(AB)
  const int s = sign_sqrt1(x * x - y * y * A - z * z * B, Exact(-2) * y * z, A * B);
  return s > 0 ? sx : (s < 0 ? g : 0);
}

// An element X + Y sqrt(D) of Q(sqrt D).
struct QD {
  Exact X, Y;
};
QD mul(const QD& u, const QD& v, const Exact& D) {
  return {u.X * v.X + u.Y * v.Y * D, u.X * v.Y + u.Y * v.X};
}

}  // namespace

Exact Orientation::cos() const {
  if (infinite) return Exact(-1);
  const Exact t2 = t * t;
  return Exact((1 - t2) / (1 + t2));
}
Exact Orientation::sin() const {
  if (infinite) return Exact(0);
  return Exact(2 * t / (1 + t * t));
}
double Orientation::alpha() const { return infinite ? M_PI : 2.0 * std::atan(t.get_d()); }

Orientation Orientation::from_alpha(double alpha) {
  if (!std::isfinite(alpha)) throw std::invalid_argument("non-finite orientation");
  double a = std::remainder(alpha, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  if (a >= M_PI) return pi();
  const double t = std::tan(a / 2.0);
  if (!std::isfinite(t)) return pi();
  return from_t(Exact(t));
}

double OrientationRoot::t_double() const {
  if (infinite) return INFINITY;
  return p.get_d() + q.get_d() * std::sqrt(D.get_d());
}
double OrientationRoot::alpha() const { return infinite ? M_PI : 2.0 * std::atan(t_double()); }

std::string OrientationRoot::describe() const {
  std::ostringstream o;
  if (infinite) {
    o << "t = inf (alpha = pi), root at infinity of " << a << " t^2 + " << b << " t + " << c;
    return o.str();
  }
  o << "t = " << p;
  if (sgn(q) != 0 && sgn(D) != 0) o << " + (" << q << ")*sqrt(" << D << ")";
  o << ", root of " << a << " t^2 + " << b << " t + " << c;
  return o.str();
}

namespace {
// Floating-point filter (docs/convex.md, "Cost"): t = p + q sqrt(D) evaluated in double has
// absolute error below 16 eps (|p| + |q| sqrt(D)) plus underflow slack (the conversions to
// double, the square root, the product and the sum each add at most one rounding relative to
// their operands, and no cancellation bound is needed because the bound is on |p| + |q|√D).
// The exact comparison runs only when the two error intervals overlap.
// A rational as a double with relative error below eps: exactly zero, or a finite normal double.
// A value that underflows (|x| < DBL_MIN) has no relative bound — its square root or a product
// with a huge factor would make the absolute slack below meaningless (found by the review of the
// fixed-distance structure at scale 2^-300) — so the filters refuse it and the exact path runs.
bool relative_double(const Exact& x, double& out) {
  out = x.get_d();
  if (sgn(x) == 0) return true;
  return std::isfinite(out) && std::fabs(out) >= std::numeric_limits<double>::min();
}

}  // namespace

bool approx_root(const OrientationRoot& r, double& v, double& e) {
  if (r.infinite) return false;
  double p, q, D;
  if (!relative_double(r.p, p) || !relative_double(r.q, q) || !relative_double(r.D, D) || D < 0) return false;
  const double sq = std::sqrt(D);
  v = p + q * sq;
  e = 16 * std::numeric_limits<double>::epsilon() * (std::fabs(p) + std::fabs(q) * sq) +
      8 * std::numeric_limits<double>::min();
  return std::isfinite(v) && std::isfinite(e);
}

int compare(const OrientationRoot& x, const OrientationRoot& y) {
  if (x.infinite || y.infinite) return (x.infinite ? 1 : 0) - (y.infinite ? 1 : 0);
  {
    double vx, ex, vy, ey;
    if (approx_root(x, vx, ex) && approx_root(y, vy, ey)) {
      if (vx + ex < vy - ey) return -1;
      if (vx - ex > vy + ey) return 1;
    }
  }
  // sign((px - py) + qx sqrt(Dx) - qy sqrt(Dy))
  if (x.D == y.D) return sign_sqrt1(x.p - y.p, x.q - y.q, x.D);
  return sign_sqrt2(x.p - y.p, x.q, x.D, Exact(-y.q), y.D);
}

int compare(const OrientationRoot& x, const Exact& r) {
  if (x.infinite) return 1;
  {
    double vx, ex;
    double vr;
    if (relative_double(r, vr) && approx_root(x, vx, ex)) {
      const double er = std::numeric_limits<double>::epsilon() * std::fabs(vr) + 8 * std::numeric_limits<double>::min();
      if (vx + ex < vr - er) return -1;
      if (vx - ex > vr + er) return 1;
    }
  }
  return sign_sqrt1(x.p - r, x.q, x.D);
}

std::vector<OrientationRoot> real_roots(const Exact& a, const Exact& b, const Exact& c) {
  std::vector<OrientationRoot> out;
  auto make = [&](bool inf, Exact p, Exact q, Exact D) {
    OrientationRoot r;
    r.infinite = inf;
    r.a = a, r.b = b, r.c = c;
    r.p = std::move(p), r.q = std::move(q), r.D = std::move(D);
    out.push_back(std::move(r));
  };
  if (sgn(a) == 0) {
    if (sgn(b) == 0 && sgn(c) == 0) throw std::invalid_argument("identically zero polynomial");
    make(true, 0, 0, 0);
    if (sgn(b) != 0) make(false, Exact(-c / b), 0, 0);
    return out;
  }
  const Exact disc = b * b - 4 * a * c;
  if (sgn(disc) < 0) return out;
  const Exact p = -b / (2 * a);
  if (sgn(disc) == 0) {
    make(false, p, 0, 0);
    return out;
  }
  const Exact q = 1 / (2 * abs(a));
  make(false, p, Exact(-q), disc);  // smaller root first
  make(false, p, q, disc);
  return out;
}

int sign_trig_at(const OrientationRoot& r, const Exact& A, const Exact& B, const Exact& C) {
  if (r.infinite) return sgn(C - A);
  {
    // Filter: f(t) = k2 t^2 + k1 t + k0 at the double t~ with |t~ - t| <= et; the error is at
    // most |f'(t~)| et + 3 |k2| et^2 (Taylor, exact for a quadratic; doubled for the rounding of k_i) plus the rounding of the
    // coefficients (one truncation each) and of Horner's scheme (a few eps of the absolute
    // terms): bounded by 16 eps sum |k_i| |t~|^i; the exact evaluation runs otherwise.
    double t, et;
    double a, b, c;
    if (relative_double(A, a) && relative_double(B, b) && relative_double(C, c) && approx_root(r, t, et)) {
      const double k2 = c - a, k1 = 2 * b, k0 = a + c;
      const double v = (k2 * t + k1) * t + k0;
      const double at = std::fabs(t);
      const double eps = std::numeric_limits<double>::epsilon();
      const double abs_terms = (std::fabs(a) + std::fabs(c)) * at * at + 2 * std::fabs(b) * at +
                               std::fabs(a) + std::fabs(c);
      const double err = 2 * ((2 * std::fabs(k2) * at + std::fabs(k1)) * et + 3 * std::fabs(k2) * et * et) +
                         16 * eps * abs_terms + 8 * std::numeric_limits<double>::min();
      if (std::isfinite(v) && std::isfinite(err)) {
        if (v > err) return 1;
        if (v < -err) return -1;
      }
    }
  }
  // (1 + t^2) > 0, so the sign is that of (C - A) t^2 + 2 B t + (A + C) at t = p + q sqrt D.
  const QD t{r.p, r.q};
  const QD t2 = mul(t, t, r.D);
  const Exact k2 = C - A, k1 = 2 * B, k0 = A + C;
  const Exact X = k2 * t2.X + k1 * t.X + k0;
  const Exact Y = k2 * t2.Y + k1 * t.Y;
  return sign_sqrt1(X, Y, r.D);
}

namespace {
// A rational bracket [lo, hi] of a finite root with hi - lo <= width.
void bracket(const OrientationRoot& x, const Exact& width, Exact& lo, Exact& hi) {
  const double v = x.t_double();
  double w = std::max(1e-9, 1e-9 * std::fabs(v));
  lo = Exact(v - w);
  hi = Exact(v + w);
  while (compare(x, lo) <= 0) lo -= Exact(w *= 2);
  while (compare(x, hi) >= 0) hi += Exact(w *= 2);
  while (hi - lo > width) {
    Exact m = (lo + hi) / 2;
    const int s = compare(x, m);
    if (s == 0) {  // rational root: tight bracket around it
      lo = m - width / 4;
      hi = m + width / 4;
      return;
    }
    (s > 0 ? lo : hi) = m;
  }
}
}  // namespace

namespace {
Exact floor_q(const Exact& v) {
  mpz_class f;
  mpz_fdiv_q(f.get_mpz_t(), v.get_num_mpz_t(), v.get_den_mpz_t());
  return Exact(f);
}
// The simplest rational (smallest denominator, then numerator) strictly inside (lo, hi),
// lo < hi, by the continued-fraction walk of the Stern-Brocot tree. Short samples keep the
// rotated coordinates of every later exact evaluation small (docs/convex.md, "Cost").
Exact simplest_between(const Exact& lo, const Exact& hi) {
  const Exact fl = floor_q(lo);
  if (fl + 1 < hi) return fl + 1;
  // lo, hi in [fl, fl + 1]: fl + 1 / (simplest in (1 / (hi - fl), 1 / (lo - fl)))
  const Exact a = 1 / (hi - fl);
  if (lo == fl) return Exact(fl + 1 / (floor_q(a) + 1));
  const Exact b = 1 / (lo - fl);
  return Exact(fl + 1 / simplest_between(a, b));
}
}  // namespace

Exact rational_above(const OrientationRoot& x) {
  Exact lo, hi;
  bracket(x, Exact(1), lo, hi);
  return floor_q(hi) + 1;
}
Exact rational_below(const OrientationRoot& x) {
  Exact lo, hi;
  bracket(x, Exact(1), lo, hi);
  return floor_q(lo);
}

Exact rational_between(const OrientationRoot& x, const OrientationRoot& y) {
  if (y.infinite) return rational_above(x) + 1;
  if (compare(x, y) >= 0) throw std::invalid_argument("rational_between: x >= y");
  Exact w(1);
  for (;;) {
    Exact xl, xh, yl, yh;
    bracket(x, w, xl, xh);
    bracket(y, w, yl, yh);
    if (xh < yl) return simplest_between(xh, yl);  // x < xh < result < yl < y
    w /= 1024;
  }
}

}  // namespace cagekit::convex
