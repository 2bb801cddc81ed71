// SPDX-License-Identifier: GPL-3.0-or-later
// Box classification in SE(2) and the exact translation test (docs/certifier.md).
#include "pose_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cagekit/geometry/predicates.hpp"

namespace cagekit::certify::detail {
namespace {

double seg_dist2(double px, double py, double ax, double ay, double bx, double by) {
  const double abx = bx - ax, aby = by - ay, apx = px - ax, apy = py - ay;
  const double len2 = abx * abx + aby * aby;
  const double t = abx * apx + aby * apy;
  if (len2 <= 0 || t <= 0) return apx * apx + apy * apy;
  if (t >= len2) {
    const double qx = px - bx, qy = py - by;
    return qx * qx + qy * qy;
  }
  const double c = abx * apy - aby * apx;
  return c * c / len2;
}

// Double squared distance between two segments (a filter only; exact tests decide).
double seg_seg_dist2(double ax, double ay, double bx, double by, double cx, double cy, double dx,
                     double dy) {
  // Proper crossing in double (a filter: returns 0, which sends the caller to the exact test).
  auto orient = [](double px, double py, double qx, double qy, double rx, double ry) {
    return (qx - px) * (ry - py) - (qy - py) * (rx - px);
  };
  const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
  const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 <= 0 && o2 >= 0) || (o1 >= 0 && o2 <= 0)) && ((o3 <= 0 && o4 >= 0) || (o3 >= 0 && o4 <= 0)))
    return 0;
  return std::min({seg_dist2(ax, ay, cx, cy, dx, dy), seg_dist2(bx, by, cx, cy, dx, dy),
                   seg_dist2(cx, cy, ax, ay, bx, by), seg_dist2(dx, dy, ax, ay, bx, by)});
}

// ---- exact rational helpers (points that are not doubles: f - t) ----
int orient_exact(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

bool on_segment_exact(const ExactPoint2& p, const ExactPoint2& a, const ExactPoint2& b) {
  if (orient_exact(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_intersect_exact(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c,
                              const ExactPoint2& d) {
  const int o1 = orient_exact(a, b, c), o2 = orient_exact(a, b, d);
  const int o3 = orient_exact(c, d, a), o4 = orient_exact(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment_exact(c, a, b)) || (o2 == 0 && on_segment_exact(d, a, b)) ||
         (o3 == 0 && on_segment_exact(a, c, d)) || (o4 == 0 && on_segment_exact(b, c, d));
}

Exact point_segment_dist2_exact(const ExactPoint2& p, const ExactPoint2& a, const ExactPoint2& b) {
  const Exact abx = b.x - a.x, aby = b.y - a.y, apx = p.x - a.x, apy = p.y - a.y;
  const Exact len2 = abx * abx + aby * aby;
  const Exact t = abx * apx + aby * apy;
  if (len2 == 0 || t <= 0) return apx * apx + apy * apy;
  if (t >= len2) {
    const Exact qx = p.x - b.x, qy = p.y - b.y;
    return qx * qx + qy * qy;
  }
  const Exact c = abx * apy - aby * apx;
  return c * c / len2;
}

Exact segment_segment_dist2_exact(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c,
                                  const ExactPoint2& d) {
  if (segments_intersect_exact(a, b, c, d)) return Exact(0);
  Exact best = point_segment_dist2_exact(a, c, d);
  for (Exact v : {point_segment_dist2_exact(b, c, d), point_segment_dist2_exact(c, a, b),
                  point_segment_dist2_exact(d, a, b)})
    if (v < best) best = v;
  return best;
}

// Exact point location of a rational point: -1 interior, 0 boundary, +1 exterior.
int locate_exact(const Polygon& poly, const ExactPoint2& q) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExactPoint2 a(poly.vertex(i)), b(poly.vertex(i + 1));
    if (on_segment_exact(q, a, b)) return 0;
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = orient_exact(a, b, q);
      if (b.y > a.y ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside ? -1 : 1;
}

}  // namespace

Scene::Scene(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii)
    : polygon_(polygon), fingers_(fingers), r_(radii) {
  r2_.reserve(r_.size());
  double radius = 0;  // the largest radius: scene scale
  for (double r : r_) {
    r2_.push_back(to_exact(r) * to_exact(r));
    radius = std::max(radius, r);
  }
  const std::size_t n = polygon.size();
  ax_.resize(n);
  ay_.resize(n);
  bx_.resize(n);
  by_.resize(n);
  bbox_ = polygon.bbox();
  // Reference point c of the search: the bounding-box centre, so that rotations in the search
  // turn P about a point inside it (short levers; invariant under translating the scene).
  cx_ = 0.5 * (bbox_.xmin + bbox_.xmax);
  cy_ = 0.5 * (bbox_.ymin + bbox_.ymax);
  double rp = 0, vmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ax_[i] = polygon.vertex(i).x;
    ay_[i] = polygon.vertex(i).y;
    bx_[i] = polygon.vertex(i + 1).x;
    by_[i] = polygon.vertex(i + 1).y;
    rp = std::max(rp, std::hypot(ax_[i] - cx_, ay_[i] - cy_));
    vmax = std::max(vmax, std::hypot(ax_[i], ay_[i]));
  }

  // Escape shell (docs/certifier.md): every point of the moved polygon lies within R_c of the
  // moved reference point t' = t + R(theta) c, every finger disk (its own radius) within rho_f of g;
  // |t' - g| > R_c + rho_f keeps every finger disk off P, and moving t' radially away from g
  // (a translation) keeps it so. Inflated far beyond rounding.
  double fxmin = fingers.empty() ? 0 : fingers[0].x, fxmax = fxmin;
  double fymin = fingers.empty() ? 0 : fingers[0].y, fymax = fymin;
  double fmax = 0;
  for (const Point2& f : fingers) {
    fxmin = std::min(fxmin, f.x);
    fxmax = std::max(fxmax, f.x);
    fymin = std::min(fymin, f.y);
    fymax = std::max(fymax, f.y);
    fmax = std::max(fmax, std::hypot(f.x, f.y));
  }
  gx_ = 0.5 * (fxmin + fxmax);
  gy_ = 0.5 * (fymin + fymax);
  // rho_f: every finger disk lies within rho_f of g (each finger with its own radius).
  double spread = 0;
  for (std::size_t k = 0; k < fingers.size(); ++k)
    spread = std::max(spread, std::hypot(fingers[k].x - gx_, fingers[k].y - gy_) + r_[k]);
  scale_ = vmax + fmax + radius + std::numeric_limits<double>::min();
  rho_f_ = spread * (1 + 1e-9);
  rp_ = rp * (1 + 1e-9);
  shell_radius_ = (rho_f_ + rp_) * (1 + 1e-9) + kMarginRel * scale_;

  // Bucket grid over the bounding box, about two buckets per edge.
  const double w = std::max(bbox_.xmax - bbox_.xmin, 1e-300);
  const double h = std::max(bbox_.ymax - bbox_.ymin, 1e-300);
  double cell = std::sqrt(w * h / (2.0 * static_cast<double>(n)));
  cell = std::max(cell, std::max(w, h) / 512.0);
  nx_ = std::clamp(static_cast<int>(std::ceil(w / cell)), 1, 512);
  ny_ = std::clamp(static_cast<int>(std::ceil(h / cell)), 1, 512);
  x0_ = bbox_.xmin;
  y0_ = bbox_.ymin;
  inv_cell_ = 1.0 / cell;
  std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0), rcount(ny_ + 1, 0);
  auto for_buckets = [&](std::size_t e, auto&& fn) {
    const int ix0 = bucket_x(std::min(ax_[e], bx_[e])), ix1 = bucket_x(std::max(ax_[e], bx_[e]));
    const int iy0 = bucket_y(std::min(ay_[e], by_[e])), iy1 = bucket_y(std::max(ay_[e], by_[e]));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) fn(static_cast<std::size_t>(iy) * nx_ + ix);
  };
  auto for_rows = [&](std::size_t e, auto&& fn) {
    const int iy0 = bucket_y(std::min(ay_[e], by_[e])), iy1 = bucket_y(std::max(ay_[e], by_[e]));
    for (int iy = iy0; iy <= iy1; ++iy) fn(static_cast<std::size_t>(iy));
  };
  for (std::size_t e = 0; e < n; ++e) {
    for_buckets(e, [&](std::size_t b) { ++count[b + 1]; });
    for_rows(e, [&](std::size_t r) { ++rcount[r + 1]; });
  }
  for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  for (std::size_t r = 1; r < rcount.size(); ++r) rcount[r] += rcount[r - 1];
  bucket_start_ = count;
  row_start_ = rcount;
  bucket_edges_.resize(count.back());
  row_edges_.resize(rcount.back());
  for (std::size_t e = 0; e < n; ++e) {
    for_buckets(e, [&](std::size_t b) { bucket_edges_[count[b]++] = static_cast<std::uint32_t>(e); });
    for_rows(e, [&](std::size_t r) { row_edges_[rcount[r]++] = static_cast<std::uint32_t>(e); });
  }
  stamp_.assign(n, 0);
}

// Bucket indices are floor((v - origin) / cell), clamped; monotone in v (IEEE subtraction and
// multiplication by a positive constant are monotone), which is all the queries rely on.
int Scene::bucket_x(double x) const {
  const double v = std::floor((x - x0_) * inv_cell_);
  if (!(v > 0)) return 0;
  if (v >= nx_ - 1) return nx_ - 1;
  return static_cast<int>(v);
}
int Scene::bucket_y(double y) const {
  const double v = std::floor((y - y0_) * inv_cell_);
  if (!(v > 0)) return 0;
  if (v >= ny_ - 1) return ny_ - 1;
  return static_cast<int>(v);
}

double Scene::nearest_edge_distance(double px, double py, double reach) const {
  // Every edge with a point in the square [p +- reach] is registered in a bucket the square
  // overlaps (bucket indices are monotone), so edges not visited are farther than reach.
  if (px + reach < bbox_.xmin || px - reach > bbox_.xmax || py + reach < bbox_.ymin ||
      py - reach > bbox_.ymax)
    return INFINITY;
  const int ix0 = bucket_x(px - reach), ix1 = bucket_x(px + reach);
  const int iy0 = bucket_y(py - reach), iy1 = bucket_y(py + reach);
  const std::size_t n = ax_.size();
  double best = INFINITY;
  const double buckets = double(ix1 - ix0 + 1) * double(iy1 - iy0 + 1);
  if (buckets * 2.0 >= double(nx_) * double(ny_) * 0.5) {
    for (std::size_t e = 0; e < n; ++e) best = std::min(best, seg_dist2(px, py, ax_[e], ay_[e], bx_[e], by_[e]));
    return std::sqrt(best);
  }
  if (++stamp_now_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t b = static_cast<std::size_t>(iy) * nx_ + ix;
      for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
        const std::uint32_t e = bucket_edges_[k];
        if (stamp_[e] == stamp_now_) continue;
        stamp_[e] = stamp_now_;
        best = std::min(best, seg_dist2(px, py, ax_[e], ay_[e], bx_[e], by_[e]));
      }
    }
  }
  return std::sqrt(best);
}

int Scene::side(double px, double py) const {
  if (px < bbox_.xmin || px > bbox_.xmax || py < bbox_.ymin || py > bbox_.ymax) return 1;
  // Crossing number of the rightward ray with the half-open rule on y; every edge straddling
  // py is registered in py's row. The orientation predicate is exact for the double point.
  const Point2 q{px, py};
  const std::size_t row = static_cast<std::size_t>(bucket_y(py));
  bool inside = false;
  for (std::uint32_t k = row_start_[row]; k < row_start_[row + 1]; ++k) {
    const std::uint32_t e = row_edges_[k];
    const bool ua = ay_[e] > py, ub = by_[e] > py;
    if (ua == ub) continue;
    const int o = orientation(Point2{ax_[e], ay_[e]}, Point2{bx_[e], by_[e]}, q);
    if (o == 0) return 1;  // on ∂P: the signed distance is ~0 with either sign
    if (by_[e] > ay_[e] ? o > 0 : o < 0) inside = !inside;
  }
  return inside ? -1 : 1;
}

BoxClass Scene::classify(double cx, double cy, double ct, double hx, double hy, double ht,
                         double free_margins, bool about_ref) const {
  // Margin m dominates the rounding of everything below (docs/certifier.md, "Floating point").
  const double m = kMarginRel * (scale_ + std::fabs(cx) + std::fabs(cy));
  const double ox = about_ref ? cx_ : 0.0, oy = about_ref ? cy_ : 0.0;
  // Boxes are inflated by a tiny delta so that the union of computed boxes covers the pose
  // space even where cell bounds are rounded (θ centres k·2π/N are not exact).
  const double delta = 1e-3 * m;
  const double ht_e = ht + 1e-12 * (1.0 + std::fabs(ct));
  const double tr = std::hypot(hx + delta, hy + delta);
  const double c = std::cos(ct), s = std::sin(ct);
  bool all_free = true;
  for (std::size_t fk = 0; fk < fingers_.size(); ++fk) {
    const Point2& f = fingers_[fk];
    const double r = r_[fk];
    const double dx = f.x - cx, dy = f.y - cy;
    // f' = R(-θ)(f - t) = R(-θ)(f - t') + c with t' = t + R(θ) c.
    const double px = c * dx + s * dy + ox, py = -s * dx + c * dy + oy;
    // |f'(q) - f'(q_c)| <= |t - t_c| + |θ - θ_c| |f - t_c|  (|R(a) - R(b)| <= |a - b|), the
    // same with t' for t (then |f - t'_c| = |f'(q_c) - c|).
    const double L = tr + ht_e * std::hypot(dx, dy);
    const double free_at = r + L + free_margins * m;
    const double reach = free_at + m;
    double D = nearest_edge_distance(px, py, reach);
    if (D > reach) D = reach;  // only "farther than reach" is known, and reach > every threshold
    if (D < r - L - m) return BoxClass::blocked;  // penetrates whichever side p is on
    const double blocked_inside_at = L + m - r;
    if (D > free_at || D > blocked_inside_at) {
      const int sd = side(px, py);
      if (sd < 0 && D > blocked_inside_at) return BoxClass::blocked;
      if (sd > 0 && D > free_at) continue;
    }
    all_free = false;
  }
  return all_free ? BoxClass::free : BoxClass::mixed;
}

void Scene::to_ref(const Pose& q, double& x, double& y) const {
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  x = q.x + (c * cx_ - s * cy_);
  y = q.y + (s * cx_ + c * cy_);
}

bool Scene::in_shell(double x, double y) const {
  return std::hypot(x - gx_, y - gy_) > shell_radius_ * (1 + 1e-9);
}

double Scene::min_dist_to_g(double x0, double x1, double y0, double y1) const {
  const double dx = std::max({x0 - gx_, 0.0, gx_ - x1});
  const double dy = std::max({y0 - gy_, 0.0, gy_ - y1});
  return std::hypot(dx, dy);
}

double Scene::max_dist_to_g(double x0, double x1, double y0, double y1) const {
  const double dx = std::max(std::fabs(x0 - gx_), std::fabs(x1 - gx_));
  const double dy = std::max(std::fabs(y0 - gy_), std::fabs(y1 - gy_));
  return std::hypot(dx, dy);
}

bool Scene::push_direction(double near, double& dx, double& dy) const {
  dx = dy = 0;
  bool any = false;
  for (std::size_t fk = 0; fk < fingers_.size(); ++fk) {
    const Point2& f = fingers_[fk];
    double best = INFINITY, nx = 0, ny = 0;
    for (std::size_t e = 0; e < ax_.size(); ++e) {
      const double abx = bx_[e] - ax_[e], aby = by_[e] - ay_[e];
      const double len2 = abx * abx + aby * aby;
      double t = len2 > 0 ? ((f.x - ax_[e]) * abx + (f.y - ay_[e]) * aby) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const double qx = ax_[e] + t * abx, qy = ay_[e] + t * aby;
      const double d = std::hypot(f.x - qx, f.y - qy);
      if (d < best) {
        best = d;
        // Away from P: from the nearest point towards the finger, or the edge's outward
        // normal when the finger is on the edge.
        if (d > 0) {
          nx = (f.x - qx) / d;
          ny = (f.y - qy) / d;
        } else {
          const double l = std::sqrt(len2);
          nx = aby / l;
          ny = -abx / l;
        }
      }
    }
    if (best <= near + r_[fk]) {
      dx -= nx;
      dy -= ny;
      any = true;
    }
  }
  const double l = std::hypot(dx, dy);
  if (!any || !(l > 1e-6)) return false;
  dx /= l;
  dy /= l;
  return true;
}

bool Scene::translation_is_free_exact(double ax, double ay, double bx, double by) const {
  const std::size_t n = ax_.size();
  const Exact tax = to_exact(ax), tay = to_exact(ay), tbx = to_exact(bx), tby = to_exact(by);
  const double sc = scale_ + std::fabs(ax) + std::fabs(ay) + std::fabs(bx) + std::fabs(by);
  // The double squared distance errs by far less than 1e-8 sc^2 (coordinates below sc), so
  // an edge clearing the target by that much needs no exact test.
  const double slack = 1e-8 * sc * sc;
  for (std::size_t fk = 0; fk < fingers_.size(); ++fk) {
    const Point2& f = fingers_[fk];
    const double r = r_[fk];
    const double r2d = r * r;
    const ExactPoint2 S(to_exact(f.x) - tax, to_exact(f.y) - tay);
    const ExactPoint2 E(to_exact(f.x) - tbx, to_exact(f.y) - tby);
    const double sx = f.x - ax, sy = f.y - ay, ex = f.x - bx, ey = f.y - by;
    std::vector<Exact> cuts;
    for (std::size_t e = 0; e < n; ++e) {
      const double approx = seg_seg_dist2(sx, sy, ex, ey, ax_[e], ay_[e], bx_[e], by_[e]);
      if (approx > r2d + slack) continue;
      const ExactPoint2 A(polygon_.vertex(e)), B(polygon_.vertex(e + 1));
      if (r > 0) {
        if (segment_segment_dist2_exact(S, E, A, B) < r2_[fk]) return false;
        continue;
      }
      // Point finger: collect the parameters u in [0, 1] where the sweep S + u (E - S) meets
      // this edge (a crossing point, or the ends of a collinear overlap).
      if (!segments_intersect_exact(S, E, A, B)) continue;
      const Exact dx = E.x - S.x, dy = E.y - S.y;
      if (orient_exact(A, B, S) == 0 && orient_exact(A, B, E) == 0) {
        const Exact len2 = dx * dx + dy * dy;
        if (len2 == 0) continue;
        for (const ExactPoint2* v : {&A, &B}) {
          Exact u = ((v->x - S.x) * dx + (v->y - S.y) * dy) / len2;
          if (u < 0) u = 0;
          if (u > 1) u = 1;
          cuts.push_back(u);
        }
      } else {
        const Exact ex = B.x - A.x, ey = B.y - A.y;
        const Exact den = dx * ey - dy * ex;
        cuts.push_back(((A.x - S.x) * ey - (A.y - S.y) * ex) / den);
      }
    }
    if (r > 0 || cuts.empty()) continue;
    // With r > 0 the sweep keeps distance >= r > 0 from ∂P, so it never leaves the closed
    // exterior it starts in. A point finger: between consecutive cuts the open sub-segment
    // misses ∂P (or lies on it), so its midpoint tells on which side the whole piece lies.
    cuts.push_back(Exact(0));
    cuts.push_back(Exact(1));
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k] == cuts[k + 1]) continue;
      const Exact u = (cuts[k] + cuts[k + 1]) / 2;
      const ExactPoint2 M(S.x + u * (E.x - S.x), S.y + u * (E.y - S.y));
      if (locate_exact(polygon_, M) < 0) return false;
    }
  }
  return true;
}

}  // namespace cagekit::certify::detail
