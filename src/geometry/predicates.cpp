// SPDX-License-Identifier: GPL-3.0-or-later
#include "cagekit/geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagekit {
namespace {

// Shewchuk's orient2d stage-A bound: with eps = 2^-53, if |det| >= (3 + 16 eps) eps * detsum
// the floating-point sign of det is the exact sign (J. R. Shewchuk, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates", 1997). The bound covers
// the rounding of the coordinate differences. We fall back to exact arithmetic whenever the
// magnitudes are outside the range where no overflow or underflow can occur.
constexpr double kEps = 1.1102230246251565e-16;
constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEps) * kEps;

int sign_of(const Exact& v) { return sgn(v); }

int orientation_exact(const Point2& a, const Point2& b, const Point2& c) {
  const Exact abx = to_exact(b.x) - to_exact(a.x), aby = to_exact(b.y) - to_exact(a.y);
  const Exact acx = to_exact(c.x) - to_exact(a.x), acy = to_exact(c.y) - to_exact(a.y);
  return sign_of(abx * acy - aby * acx);
}

}  // namespace

int orientation(const Point2& a, const Point2& b, const Point2& c) {
  const double detleft = (b.x - a.x) * (c.y - a.y);
  const double detright = (b.y - a.y) * (c.x - a.x);
  const double det = detleft - detright;
  const double detsum = std::fabs(detleft) + std::fabs(detright);
  if (detsum > 1e-250 && detsum < 1e250 && std::isfinite(det)) {
    const double bound = kCcwErrBoundA * detsum;
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return orientation_exact(a, b, c);
}

Exact squared_distance(const Point2& p, const Point2& q) {
  const Exact dx = to_exact(p.x) - to_exact(q.x), dy = to_exact(p.y) - to_exact(q.y);
  return dx * dx + dy * dy;
}

Exact squared_distance_point_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Exact ax = to_exact(a.x), ay = to_exact(a.y);
  const Exact abx = to_exact(b.x) - ax, aby = to_exact(b.y) - ay;
  const Exact apx = to_exact(p.x) - ax, apy = to_exact(p.y) - ay;
  const Exact len2 = abx * abx + aby * aby;
  const Exact t = abx * apx + aby * apy;  // projection parameter times len2
  if (len2 == 0 || t <= 0) return apx * apx + apy * apy;
  if (t >= len2) return squared_distance(p, b);
  const Exact cr = abx * apy - aby * apx;
  return cr * cr / len2;
}

int compare_squared_distance_point_segment(const Point2& p, const Point2& a, const Point2& b,
                                           const Exact& d2) {
  // Floating-point filter: the double evaluation of the squared distance has relative error
  // below 16 eps for the operations used (a handful of products and sums of terms of one
  // sign, plus the differences); we accept its verdict only with a margin of 1e-12 relative.
  const double abx = b.x - a.x, aby = b.y - a.y, apx = p.x - a.x, apy = p.y - a.y;
  const double len2 = abx * abx + aby * aby;
  const double t = abx * apx + aby * apy;
  double approx;
  if (len2 == 0 || t <= 0) {
    approx = apx * apx + apy * apy;
  } else if (t >= len2) {
    const double bpx = p.x - b.x, bpy = p.y - b.y;
    approx = bpx * bpx + bpy * bpy;
  } else {
    const double cr = abx * apy - aby * apx;
    approx = cr * cr / len2;
  }
  const double target = d2.get_d();
  const double scale = std::max({std::fabs(apx), std::fabs(apy), std::fabs(abx), std::fabs(aby)});
  const double margin = 1e-12 * (scale * scale) + 1e-12 * std::fabs(target);
  if (std::isfinite(approx) && std::isfinite(target) && scale < 1e60 && scale > 1e-60 &&
      std::fabs(t) > margin * 4 && std::fabs(t - len2) > margin * 4) {
    // The branch (which region of the segment) is only trusted away from its boundaries.
    if (approx > target + margin) return 1;
    if (approx < target - margin) return -1;
  }
  return sign_of(squared_distance_point_segment(p, a, b) - d2);
}

bool on_segment(const Point2& p, const Point2& a, const Point2& b) {
  if (orientation(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (std::max(a.x, b.x) < std::min(c.x, d.x) || std::max(c.x, d.x) < std::min(a.x, b.x) ||
      std::max(a.y, b.y) < std::min(c.y, d.y) || std::max(c.y, d.y) < std::min(a.y, b.y))
    return false;
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  if (o1 == 0 && on_segment(c, a, b)) return true;
  if (o2 == 0 && on_segment(d, a, b)) return true;
  if (o3 == 0 && on_segment(a, c, d)) return true;
  if (o4 == 0 && on_segment(b, c, d)) return true;
  return false;
}

Exact squared_distance_segment_segment(const Point2& a, const Point2& b, const Point2& c,
                                       const Point2& d) {
  if (segments_intersect(a, b, c, d)) return Exact(0);
  Exact best = squared_distance_point_segment(a, c, d);
  for (const Exact& v : {squared_distance_point_segment(b, c, d),
                         squared_distance_point_segment(c, a, b),
                         squared_distance_point_segment(d, a, b)})
    if (v < best) best = v;
  return best;
}

std::vector<Point2> convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Point2> h;
  for (int pass = 0; pass < 2; ++pass) {  // lower chain, then upper chain
    const std::size_t start = h.size();
    for (const Point2& p : pts) {
      while (h.size() >= start + 2 && orientation(h[h.size() - 2], h.back(), p) <= 0) h.pop_back();
      h.push_back(p);
    }
    h.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  return h;
}

}  // namespace cagekit
