// SPDX-License-Identifier: GPL-3.0-or-later
// Existence of minimum / maximum two-point-finger grasps (thesis section 4.3), exactly.
// The necessary conditions tested here and why they suffice to rule out cages are in
// include/cagekit/two_finger/extremal_grasps.hpp and docs/two-finger.md.
#include "cagekit/two_finger/extremal_grasps.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cagekit/geometry/predicates.hpp"

namespace cagekit::two_finger {
namespace {

// sign((p1 - p0) . (q1 - q0)) or sign((p1 - p0) x (q1 - q0)), exact. The double filter uses
// the orient2d bound (3 + 16 eps) eps (|t1| + |t2|) of Shewchuk's stage A, which holds for any
// sum or difference of two products of rounded coordinate differences; tiny magnitudes (where
// underflow could void the bound) go to GMP.
int sign_form(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1, bool cross) {
  const double ax = p1.x - p0.x, ay = p1.y - p0.y, bx = q1.x - q0.x, by = q1.y - q0.y;
  const double t1 = cross ? ax * by : ax * bx;
  const double t2 = cross ? ay * bx : ay * by;
  const double det = cross ? t1 - t2 : t1 + t2;
  const double bound = 3.3306690738754716e-16 * (std::fabs(t1) + std::fabs(t2));
  if (bound > 1e-250 && std::fabs(det) > bound) return det > 0 ? 1 : -1;
  const Exact eax = Exact(p1.x) - Exact(p0.x), eay = Exact(p1.y) - Exact(p0.y);
  const Exact ebx = Exact(q1.x) - Exact(q0.x), eby = Exact(q1.y) - Exact(q0.y);
  const Exact e = cross ? Exact(eax * eby - eay * ebx) : Exact(eax * ebx + eay * eby);
  return sgn(e);
}
int sign_dot(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  return sign_form(p0, p1, q0, q1, false);
}
int sign_cross(const Point2& p0, const Point2& p1, const Point2& q0, const Point2& q1) {
  return sign_form(p0, p1, q0, q1, true);
}

struct Corner {
  std::size_t index;      // vertex index
  Point2 prev, at, next;  // the corner and its neighbouring vertices (incident edge directions)
};

}  // namespace

ExtremalGraspScan scan_extremal_grasps(const Polygon& polygon) {
  ExtremalGraspScan out;
  const std::size_t n = polygon.size();
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(polygon.vertex(i + n - 1), polygon.vertex(i), polygon.vertex(i + 1)) != 0) corners.push_back(i);
  // Reflex corners: right turns of the counterclockwise boundary. The normal cone there is
  // spanned by the inward normals of the two incident edges; with d_in = at - prev and
  // d_out = next - at, w lies in it iff d_in . w >= 0 and d_out . w <= 0 (the cone is pointed).
  std::vector<Corner> reflex;
  for (std::size_t i : corners) {
    const Point2& a = polygon.vertex(i + n - 1);
    const Point2& b = polygon.vertex(i);
    const Point2& c = polygon.vertex(i + 1);
    if (orientation(a, b, c) < 0) reflex.push_back({i, a, b, c});
  }
  // Sides: maximal collinear chains between consecutive corners, as (c0, c1) with P on the left.
  struct Side {
    std::size_t first, last;  // corner indices at both ends
    Point2 c0, c1;
  };
  std::vector<Side> sides;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::size_t i = corners[k], j = corners[(k + 1) % corners.size()];
    sides.push_back({i, j, polygon.vertex(i), polygon.vertex(j)});
  }
  out.reflex_corners = reflex.size();
  out.sides = sides.size();
  // w = q - p in the cone at corner c (w given by two points).
  auto in_cone = [](const Corner& c, const Point2& p, const Point2& q) {
    return sign_dot(c.prev, c.at, p, q) >= 0 && sign_dot(c.at, c.next, p, q) <= 0;
  };
  auto done = [&] { return out.minimum_candidate && out.maximum_candidate; };
  auto name_corner = [](const Corner& c) { return "reflex corner " + std::to_string(c.index); };
  auto name_side = [](const Side& s) {
    return "side " + std::to_string(s.first) + ".." + std::to_string(s.last);
  };

  // Reflex corner - reflex corner. Squeezing: the finger at u pushes P towards v (v - u in the
  // cone at u) and the one at v towards u. Stretching: each pushes away from the other.
  for (std::size_t x = 0; x < reflex.size() && !done(); ++x)
    for (std::size_t y = x + 1; y < reflex.size() && !done(); ++y) {
      const Corner& u = reflex[x];
      const Corner& v = reflex[y];
      ++out.pairs_tested;
      if (!out.minimum_candidate && in_cone(u, u.at, v.at) && in_cone(v, v.at, u.at)) {
        out.minimum_candidate = true;
        out.minimum_witness = name_corner(u) + " - " + name_corner(v);
      }
      if (!out.maximum_candidate && in_cone(u, v.at, u.at) && in_cone(v, u.at, v.at)) {
        out.maximum_candidate = true;
        out.maximum_witness = name_corner(u) + " - " + name_corner(v);
      }
    }
  // Stretching needs two reflex corners; squeezing may also use side interiors.
  // Reflex corner u - interior point of side s: the foot of the perpendicular from u lies
  // strictly inside s, u lies strictly on P's side of s's line (the finger on s pushes P
  // towards u along s's inward normal n), and -n lies in the cone at u.
  for (std::size_t x = 0; x < reflex.size() && !out.minimum_candidate; ++x)
    for (std::size_t y = 0; y < sides.size() && !out.minimum_candidate; ++y) {
      const Corner& u = reflex[x];
      const Side& s = sides[y];
      ++out.pairs_tested;
      if (orientation(s.c0, s.c1, u.at) <= 0) continue;
      if (sign_dot(s.c0, u.at, s.c0, s.c1) <= 0 || sign_dot(s.c1, u.at, s.c1, s.c0) <= 0) continue;
      // -n = (d.y, -d.x) for d = c1 - c0: d_in . (-n) = cross(d_in, d), d_out . (-n) = cross(d_out, d).
      if (sign_cross(u.prev, u.at, s.c0, s.c1) >= 0 && sign_cross(u.at, u.next, s.c0, s.c1) <= 0) {
        out.minimum_candidate = true;
        out.minimum_witness = name_corner(u) + " - " + name_side(s);
      }
    }
  // Side interior - side interior: antiparallel sides facing each other whose projections on
  // their common direction overlap in an open interval (a one-parameter family of squeezing
  // grasps: non-strict local minima, the parallel-edge case Lemma 3.2.6 excludes).
  for (std::size_t x = 0; x < sides.size() && !out.minimum_candidate; ++x)
    for (std::size_t y = x + 1; y < sides.size() && !out.minimum_candidate; ++y) {
      const Side& s = sides[x];
      const Side& t = sides[y];
      ++out.pairs_tested;
      if (sign_cross(s.c0, s.c1, t.c0, t.c1) != 0 || sign_dot(s.c0, s.c1, t.c0, t.c1) >= 0) continue;
      if (orientation(s.c0, s.c1, t.c0) <= 0) continue;  // t must lie strictly on P's side of s
      const Exact dx = Exact(s.c1.x) - Exact(s.c0.x), dy = Exact(s.c1.y) - Exact(s.c0.y);
      auto proj = [&](const Point2& p) -> Exact {
        return dx * (Exact(p.x) - Exact(s.c0.x)) + dy * (Exact(p.y) - Exact(s.c0.y));
      };
      const Exact len2 = dx * dx + dy * dy, t0 = proj(t.c0), t1 = proj(t.c1);
      const Exact lo = std::max(Exact(0), std::min(t0, t1)), hi = std::min(len2, std::max(t0, t1));
      if (lo < hi) {
        out.minimum_candidate = true;
        out.minimum_witness = name_side(s) + " - " + name_side(t);
      }
    }
  return out;
}

}  // namespace cagekit::two_finger
