// SPDX-License-Identifier: GPL-3.0-or-later
// Certified inner / outer polygonal bounds of P_r = P ⊕ D_r (geometry/offset.hpp). The only
// translation unit that includes CGAL's Minkowski sums. The soundness argument is in the header
// and in docs/two-finger.md, "Disk fingers".
#include "cagekit/geometry/offset.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/mpq_class.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "cagekit/geometry/errors.hpp"

namespace cagekit {
namespace {

// Exact rational kernel: the sum's vertices (sums of input vertices, and intersection points of
// convolution segments on the outline) are exact rationals before we round them.
using K = CGAL::Simple_cartesian<mpq_class>;
using CPoint = K::Point_2;
using CPolygon = CGAL::Polygon_2<K>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

Exact cross(const Point2& u, const Point2& v) { return Exact(u.x) * Exact(v.y) - Exact(u.y) * Exact(v.x); }

// Q_in: k-gon with every vertex in the closed disk of squared radius `bound2` (exact check), so
// its convex hull, which contains Q_in, lies in that disk.
std::optional<std::vector<Point2>> inner_kgon(double rho_nominal, const Exact& bound2, int k) {
  const double rho = rho_nominal * (1.0 - 0x1p-30);
  std::vector<Point2> q(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j) {
    const double t = 2.0 * M_PI * j / k;
    q[j] = {rho * std::cos(t), rho * std::sin(t)};
    if (Exact(q[j].x) * Exact(q[j].x) + Exact(q[j].y) * Exact(q[j].y) > bound2) return std::nullopt;
  }
  return q;
}

// Q_out: k-gon containing the closed disk of squared radius `bound2`, checked exactly: it winds
// once around the origin with strict left turns (so it is convex), and every edge line is at
// distance >= sqrt(bound2) from the origin (so each edge's inner half-plane, and hence their
// intersection Q_out, contains the disk).
std::optional<std::vector<Point2>> outer_kgon(double rho_nominal, const Exact& bound2, int k) {
  const double rho = rho_nominal / std::cos(M_PI / k) * (1.0 + 0x1p-30);
  std::vector<Point2> q(static_cast<std::size_t>(k));
  for (int j = 0; j < k; ++j) {
    const double t = 2.0 * M_PI * j / k;
    q[j] = {rho * std::cos(t), rho * std::sin(t)};
  }
  int winding = 0;  // upward crossings of the ray {x > 0, y = 0}
  for (int j = 0; j < k; ++j) {
    const Point2& u = q[j];
    const Point2& v = q[(j + 1) % k];
    const Point2& w = q[(j + 2) % k];
    const Exact c = cross(u, v);
    if (c <= 0) return std::nullopt;  // every edge passes the origin on its left
    const Exact dx = Exact(v.x) - Exact(u.x), dy = Exact(v.y) - Exact(u.y);
    const Exact turn = dx * (Exact(w.y) - Exact(v.y)) - dy * (Exact(w.x) - Exact(v.x));
    if (turn <= 0) return std::nullopt;
    // distance of the edge line from 0 is cross(u, v) / |v - u|
    if (c * c < bound2 * (dx * dx + dy * dy)) return std::nullopt;
    // With cross(u, v) > 0 an edge crossing y = 0 upward crosses at x > 0 and one crossing
    // downward at x < 0, so the winding number around 0 is the count of upward crossings
    // (half-open rule on y).
    if (u.y < 0 && v.y >= 0) ++winding;
  }
  if (winding != 1) return std::nullopt;
  return q;
}

CPolygon to_cgal(const std::vector<Point2>& v) {
  CPolygon out;
  for (const auto& p : v) out.push_back(CPoint(mpq_class(p.x), mpq_class(p.y)));
  if (out.orientation() != CGAL::COUNTERCLOCKWISE) out.reverse_orientation();
  return out;
}

}  // namespace

OffsetBound certified_offset(const Polygon& polygon, double r, int k, OffsetSide side) {
  if (!(r > 0) || !std::isfinite(r)) throw InputError(InputErrorCode::bad_parameter, "offset radius must be finite and > 0");
  if (k < 3 || k > 65536) throw InputError(InputErrorCode::bad_parameter, "offset polygon needs 3..65536 sides");
  const auto t0 = std::chrono::steady_clock::now();
  OffsetBound out;
  out.sides = k;
  // Rounding margin m: a rounded coordinate of magnitude <= M moves by < M 2^-52 (one ulp, as
  // mpq -> double truncates), a vertex by < sqrt(2) M 2^-52; the sum's coordinates are at most
  // max|P| + r / cos(pi / k) (1 + 2^-30) <= max|P| + 2r. m is 2^8 times that, and every
  // displacement is checked exactly against m anyway.
  // For a radius r <= 4 M 2^-44 (tiny against the polygon) the margin 2^8 above the bound
  // would swallow r and leave no inner bound; it is then M 2^-50 (still above sqrt(2) M 2^-52
  // with room for the rounding of M itself; soundness never rests on the constant, the exact
  // check below does), so that r > 4m holds down to r ~ M 2^-48.
  const double M = polygon.max_abs_coordinate() + 2.0 * r;
  const double m = r > 4 * (M * 0x1p-44) ? M * 0x1p-44 : M * 0x1p-50;
  out.margin = m;
  // Checked before any conversion to a rational (GMP traps on an infinite double): the sum's
  // coordinates must stay far inside the double range.
  if (!std::isfinite(M) || M > 1e150) {
    out.failure = "radius or coordinates too large for a certified offset";
    return out;
  }
  const double c = std::cos(M_PI / k);
  out.gap = (side == OffsetSide::inner ? r * (1 - c) : r * (1 / c - 1)) + 2 * m + r * 0x1p-29;
  auto finish = [&]() {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  std::optional<std::vector<Point2>> q;
  if (side == OffsetSide::inner) {
    if (!(r > 4 * m)) {
      out.failure = "radius below the rounding margin";
      out.radius_below_margin = true;
      return finish();
    }
    const Exact rm = Exact(r) - Exact(m);  // exact r - m
    q = inner_kgon(r - m, rm * rm, k);
  } else {
    const Exact rm = Exact(r) + Exact(m);  // exact r + m
    q = outer_kgon(r + m, rm * rm, k);
  }
  if (!q) {
    out.failure = "the k-gon could not be certified against the disk (exact check failed)";
    return finish();
  }
  const CPolygon P = to_cgal(polygon.vertices());
  const CPolygon Q = to_cgal(*q);
  const CPolygonWithHoles S = CGAL::minkowski_sum_2(P, Q);
  out.holes = S.number_of_holes();
  if (side == OffsetSide::inner && out.holes > 0) {
    out.failure = "P ⊕ Q_in has holes (its outline would not lie in P_r)";
    return finish();
  }
  const Exact m2 = Exact(m) * Exact(m);
  std::vector<Point2> rounded;
  rounded.reserve(S.outer_boundary().size());
  for (auto it = S.outer_boundary().vertices_begin(); it != S.outer_boundary().vertices_end(); ++it) {
    const mpq_class& x = it->x();
    const mpq_class& y = it->y();
    const Point2 d{x.get_d(), y.get_d()};
    const Exact ex = x - Exact(d.x), ey = y - Exact(d.y);
    if (!(ex * ex + ey * ey < m2)) {  // strict: the winding argument needs e < m
      out.failure = "a rounding displacement is not below the margin";
      return finish();
    }
    rounded.push_back(d);
  }
  try {
    out.polygon = Polygon::from_vertices(std::move(rounded));
  } catch (const InputError& e) {
    out.failure = std::string("the rounded outline is not a simple polygon (") + e.what() + ")";
  }
  return finish();
}

}  // namespace cagekit
