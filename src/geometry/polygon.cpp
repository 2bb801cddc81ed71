// SPDX-License-Identifier: GPL-3.0-or-later
#include "cagekit/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"

namespace cagekit {

double BoundingBox::diagonal() const { return std::hypot(xmax - xmin, ymax - ymin); }

namespace {

std::string vtx(long i) { return "vertex " + std::to_string(i); }

// Do consecutive edges (a,b) and (b,c) overlap beyond their common vertex b? They do when
// a, b, c are collinear and the boundary turns back at b (a "spike").
bool adjacent_edges_overlap(const Point2& a, const Point2& b, const Point2& c) {
  if (orientation(a, b, c) != 0) return false;
  const Exact dot = (to_exact(a.x) - to_exact(b.x)) * (to_exact(c.x) - to_exact(b.x)) +
                    (to_exact(a.y) - to_exact(b.y)) * (to_exact(c.y) - to_exact(b.y));
  return dot > 0;
}

}  // namespace

Polygon Polygon::from_vertices(std::vector<Point2> in) {
  // 1. Non-finite values, reported with the input index.
  for (std::size_t i = 0; i < in.size(); ++i)
    if (!std::isfinite(in[i].x) || !std::isfinite(in[i].y))
      throw InputError(InputErrorCode::non_finite_coordinate,
                       "non-finite coordinate at " + vtx(static_cast<long>(i)), static_cast<long>(i));

  // 2. Drop exact duplicate consecutive vertices and a repeated closing vertex (the only
  //    repairs the contract allows).
  Polygon p;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!p.v_.empty() && p.v_.back() == in[i]) continue;
    p.v_.push_back(in[i]);
    p.orig_.push_back(static_cast<long>(i));
  }
  while (p.v_.size() > 1 && p.v_.front() == p.v_.back()) {
    p.v_.pop_back();
    p.orig_.pop_back();
  }
  if (p.v_.size() < 3)
    throw InputError(InputErrorCode::too_few_vertices,
                     "polygon has " + std::to_string(p.v_.size()) +
                         " distinct vertices; at least 3 are needed");
  const std::size_t n = p.v_.size();

  // 3. All vertices collinear: the region has zero area (reported as such, not as the
  //    overlapping edges it also has).
  {
    bool all_collinear = true;
    for (std::size_t i = 2; i < n && all_collinear; ++i)
      all_collinear = orientation(p.v_[0], p.v_[1], p.v_[i]) == 0;
    if (all_collinear) throw InputError(InputErrorCode::zero_area, "polygon has zero area (all vertices are collinear)");
  }

  // 4. Simplicity, exactly: consecutive edges may meet only at their common vertex,
  //    non-consecutive edges not at all. Sweep over x-extents so typical inputs cost
  //    O(n log n + k) exact tests.
  auto edge_name = [&](std::size_t e) {
    return "edge " + std::to_string(p.orig_[e]) + " (" + vtx(p.orig_[e]) + " to " +
           vtx(p.orig_[(e + 1) % n]) + ")";
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = p.v_[(i + n - 1) % n];
    const Point2& b = p.v_[i];
    const Point2& c = p.v_[(i + 1) % n];
    if (adjacent_edges_overlap(a, b, c))
      throw InputError(InputErrorCode::self_intersection,
                       "self-intersection: edges overlap (the boundary turns back) at " +
                           vtx(p.orig_[i]),
                       p.orig_[i]);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto xmin = [&](std::size_t e) { return std::min(p.v_[e].x, p.v_[(e + 1) % n].x); };
  auto xmax = [&](std::size_t e) { return std::max(p.v_[e].x, p.v_[(e + 1) % n].x); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xmin(a) < xmin(b); });
  for (std::size_t oi = 0; oi < n; ++oi) {
    const std::size_t e = order[oi];
    const double ex = xmax(e);
    for (std::size_t oj = oi + 1; oj < n && xmin(order[oj]) <= ex; ++oj) {
      const std::size_t f = order[oj];
      const bool consecutive = (e + 1) % n == f || (f + 1) % n == e;
      if (consecutive && n > 3) {
        // Sharing one vertex is fine; overlap was ruled out above. With n == 3 every pair
        // is consecutive and non-degenerate after the zero-area test.
        continue;
      }
      if (consecutive) continue;
      if (segments_intersect(p.v_[e], p.v_[(e + 1) % n], p.v_[f], p.v_[(f + 1) % n])) {
        const std::size_t lo = std::min(e, f), hi = std::max(e, f);
        throw InputError(InputErrorCode::self_intersection,
                         "self-intersection: " + edge_name(lo) + " meets " + edge_name(hi),
                         p.orig_[lo]);
      }
    }
  }

  // 5. Exact signed area (non-zero for a simple polygon; kept as a guard).
  Exact twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = p.v_[i];
    const Point2& b = p.v_[(i + 1) % n];
    twice_area += to_exact(a.x) * to_exact(b.y) - to_exact(b.x) * to_exact(a.y);
  }
  if (twice_area == 0)
    throw InputError(InputErrorCode::zero_area, "polygon has zero area");

  // 6. Normalize to counterclockwise orientation.
  if (twice_area < 0) {
    std::reverse(p.v_.begin(), p.v_.end());
    std::reverse(p.orig_.begin(), p.orig_.end());
  }
  p.bbox_ = {p.v_[0].x, p.v_[0].y, p.v_[0].x, p.v_[0].y};
  for (const Point2& q : p.v_) {
    p.bbox_.xmin = std::min(p.bbox_.xmin, q.x);
    p.bbox_.ymin = std::min(p.bbox_.ymin, q.y);
    p.bbox_.xmax = std::max(p.bbox_.xmax, q.x);
    p.bbox_.ymax = std::max(p.bbox_.ymax, q.y);
  }
  return p;
}

double Polygon::max_abs_coordinate() const {
  double m = 0;
  for (const Point2& q : v_) m = std::max({m, std::fabs(q.x), std::fabs(q.y)});
  return m;
}

void Polygon::require_magnitudes(double max_abs, double min_diagonal, const char* what) const {
  const double m = max_abs_coordinate(), d = bbox_.diagonal();
  if (!(m <= max_abs) || !(d >= min_diagonal)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s supports coordinates up to %g in magnitude and polygons at least %g across; this one has %.3g and %.3g",
                  what, max_abs, min_diagonal, m, d);
    throw InputError(InputErrorCode::unsupported, buf);
  }
}

bool Polygon::is_reflex(std::size_t i) const {
  return orientation(vertex(i + size() - 1), vertex(i), vertex(i + 1)) < 0;
}

bool Polygon::is_convex() const {
  for (std::size_t i = 0; i < size(); ++i)
    if (is_reflex(i)) return false;
  return true;
}

double Polygon::area() const {
  double s = 0;
  for (std::size_t i = 0; i < size(); ++i)
    s += vertex(i).x * vertex(i + 1).y - vertex(i + 1).x * vertex(i).y;
  return 0.5 * s;
}

int Polygon::locate(const Point2& q) const {
  // Crossing number with exact orientation tests; the half-open rule on y makes every
  // vertex count once.
  bool inside = false;
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = v_[i];
    const Point2& b = v_[(i + 1) % n];
    if (on_segment(q, a, b)) return 0;
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = orientation(a, b, q);
      // Upward edge (a below): q strictly left means the rightward ray crosses it.
      if (b.y > a.y ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside ? -1 : 1;
}

Exact Polygon::squared_distance_to_boundary(const Point2& q) const {
  // Filter in double, then compute exactly only for edges that may be the nearest.
  const std::size_t n = size();
  std::vector<double> approx(n);
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = v_[i];
    const Point2& b = v_[(i + 1) % n];
    const double abx = b.x - a.x, aby = b.y - a.y, apx = q.x - a.x, apy = q.y - a.y;
    const double len2 = abx * abx + aby * aby, t = abx * apx + aby * apy;
    double d2;
    if (t <= 0) d2 = apx * apx + apy * apy;
    else if (t >= len2) d2 = (q.x - b.x) * (q.x - b.x) + (q.y - b.y) * (q.y - b.y);
    else { const double c = abx * apy - aby * apx; d2 = c * c / len2; }
    approx[i] = d2;
    best = std::min(best, d2);
  }
  const double slack = 1e-9 * (best + bbox_.diagonal() * bbox_.diagonal() * 1e-6) + 1e-300;
  Exact exact_best;
  bool have = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (approx[i] > best + slack) continue;
    Exact d = squared_distance_point_segment(q, v_[i], v_[(i + 1) % n]);
    if (!have || d < exact_best) { exact_best = d; have = true; }
  }
  return exact_best;
}

bool Polygon::admits_disk(const Point2& q, const Exact& r_squared) const {
  if (locate(q) < 0) return false;
  if (r_squared == 0) return true;
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i)
    if (compare_squared_distance_point_segment(q, v_[i], v_[(i + 1) % n], r_squared) < 0)
      return false;
  return true;
}

}  // namespace cagekit
