// SPDX-License-Identifier: GPL-3.0-or-later
#include "cagekit/two_finger/capture_range.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cagekit::two_finger {
namespace {

Exact cross(const Exact& ax, const Exact& ay, const Exact& bx, const Exact& by) { return ax * by - ay * bx; }

// Smallest t > 0 with u + t d on ∂P (exact; a ray running along an edge does not stop).
std::optional<Exact> first_hit(const Polygon& P, const ExactPoint2& u, const Exact& dx, const Exact& dy) {
  std::optional<Exact> best;
  // Double filter: an edge whose endpoints lie clearly on one side of the ray's supporting
  // line cannot meet the ray. "Clearly": beyond 1e-9 of the scale, far above the rounding of
  // u and d to doubles and of the cross products (relative 1e-15), so a skipped edge is one
  // the exact test would also reject. Only the few edges near the line are tested exactly.
  const double ux = u.x.get_d(), uy = u.y.get_d(), ddx = dx.get_d(), ddy = dy.get_d();
  const auto& bb = P.bbox();
  const double scale = std::max({std::fabs(bb.xmin), std::fabs(bb.xmax), std::fabs(bb.ymin), std::fabs(bb.ymax),
                                 std::fabs(ux), std::fabs(uy), bb.diagonal()});
  const double tol = 1e-9 * scale * (std::fabs(ddx) + std::fabs(ddy));
  auto side = [&](const Point2& p) {
    const double c = ddx * (p.y - uy) - ddy * (p.x - ux);
    return c > tol ? 1 : c < -tol ? -1 : 0;
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    const int s0 = side(P.vertex(i)), s1 = side(P.vertex(i + 1));
    if (s0 != 0 && s0 == s1) continue;
    const ExactPoint2 p(P.vertex(i)), q(P.vertex(i + 1));
    const Exact ex = q.x - p.x, ey = q.y - p.y;
    const Exact den = cross(dx, dy, ex, ey);
    if (den == 0) continue;
    const Exact wx = p.x - u.x, wy = p.y - u.y;
    const Exact t = cross(wx, wy, ex, ey) / den;
    const Exact s = cross(wx, wy, dx, dy) / den;
    if (t <= 0 || s < 0 || s > 1) continue;
    if (!best || t < *best) best = t;
  }
  return best;
}

}  // namespace

std::vector<CaptureRange> capture_ranges(const Polygon& polygon, const CagingQuery& query,
                                         const grasps::GraspSet& immobilizing) {
  std::vector<CaptureRange> out;
  for (const auto& g : immobilizing.grasps) {
    if (!g.immobilizing || g.family) continue;
    const auto& cu = g.finger[0].contact_exact;
    const auto& cv = g.finger[1].contact_exact;
    if (!cu || !cv || g.finger[0].radius != 0 || g.finger[1].radius != 0) continue;
    CaptureRange c;
    c.grasp = g;
    const Point2 u = g.finger[0].contacts.at(0), v = g.finger[1].contacts.at(0);
    const double d0 = std::hypot(u.x - v.x, u.y - v.y);
    c.grasp_distance = d0;
    const bool squeezing = g.kind == grasps::GraspKind::squeezing;
    // Pull direction of finger 0 (finger 1 moves opposite): away from v when squeezing
    // (opening the gripper), toward v when stretching (closing it).
    const Exact dx = squeezing ? cu->x - cv->x : cv->x - cu->x;
    const Exact dy = squeezing ? cu->y - cv->y : cv->y - cu->y;
    // The contacts are rational but need not be doubles; the query is asked at the grasp
    // pulled back by 1e-9 of its length (far above the rounding to doubles, so the fingers
    // are admissible). That arrangement lies in the grasp's component, whose critical distance
    // is what the range needs (see the header).
    constexpr double kPull = 1e-9;
    const Point2 qa{u.x + kPull * dx.get_d(), u.y + kPull * dy.get_d()};
    const Point2 qb{v.x - kPull * dx.get_d(), v.y - kPull * dy.get_d()};
    QueryOptions qo;
    qo.exact_values = true;
    if (!polygon.admits_disk(qa, 0) || !polygon.admits_disk(qb, 0)) continue;
    const QueryResult r = query.query(qa, qb, qo);
    // A finger pulled by t * |d| changes the width by 2 t |uv| (|d| = |uv|).
    std::optional<Exact> ta = first_hit(polygon, *cu, dx, dy), tb = first_hit(polygon, *cv, -dx, -dy);
    std::optional<double> t_block;
    if (ta) t_block = ta->get_d();
    if (tb) t_block = t_block ? std::min(*t_block, tb->get_d()) : tb->get_d();
    if (!squeezing) t_block = t_block ? std::min(*t_block, 0.5) : 0.5;  // the fingers meet
    if (squeezing) {
      c.critical_squared = r.critical_max_distance.squared;
      c.infinite = r.critical_max_distance.infinite;
      c.lo = d0;
      c.hi = r.critical_max_distance.infinite ? INFINITY : r.critical_max_distance.value;
      if (t_block && d0 * (1 + 2 * *t_block) < c.hi) {
        c.hi = d0 * (1 + 2 * *t_block);
        c.limited_by_collision = true;
      }
    } else {
      c.critical_squared = r.critical_min_distance.squared;
      c.hi = d0;
      c.lo = r.critical_min_distance.value;
      if (t_block && d0 * (1 - 2 * *t_block) > c.lo) {
        c.lo = d0 * (1 - 2 * *t_block);
        c.limited_by_collision = true;
      }
    }
    const double far = squeezing ? c.hi : c.lo;
    if (std::isfinite(far)) {
      const double t = (squeezing ? far - d0 : d0 - far) / (2 * d0);
      const double ux = dx.get_d(), uy = dy.get_d();
      c.far_a = {u.x + t * ux, u.y + t * uy};
      c.far_b = {v.x - t * ux, v.y - t * uy};
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace cagekit::two_finger
