// SPDX-License-Identifier: GPL-3.0-or-later
// Disk-finger verdicts by a certified sandwich P_in ⊆ P_r ⊆ P_out (two_finger/disk_fingers.hpp;
// proofs in docs/two-finger.md, "Disk fingers").
#include "cagekit/two_finger/disk_fingers.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <utility>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/free_space.hpp"
#include "cagekit/geometry/offset.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "disk_rotation.hpp"
#include "certified_sqrt.hpp"
#include "disk_escape.hpp"
#include "disk_snap.hpp"

namespace cagekit::two_finger {
namespace {

using detail::lower_of;
using detail::upper_of;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool has_squeezing(CageKind k) { return k == CageKind::squeezing || k == CageKind::both; }
bool has_stretching(CageKind k) { return k == CageKind::stretching || k == CageKind::both; }

// One side (inner or outer) of one level: the certified polygon and its point-finger structures.
struct Side {
  std::optional<Polygon> polygon;
  std::optional<CagingQuery> two;                                // built on first two-finger use
  std::unique_ptr<three_finger::PlacementDecider> three;         // built on first three-finger use
  std::string failure;
  // Point fingers must not lie in int(polygon) for the point-finger structures (the inner
  // polygon lies in P ⊕ D_{r-m+e}, strictly closer to P than r, so admissible disk fingers
  // never are; the outer one may contain fingers close to ∂P_r).
  bool admits(const std::vector<Point2>& f) const {
    for (const auto& p : f)
      if (polygon->locate(p) < 0) return false;
    return true;
  }
};

struct Level {
  int sides = 0;
  Side inner, outer;
  bool inner_below_margin = false;  // certified_offset refused the inner side: r <= 4m
  DiskLevelStats stats;
};

// The hand translated rigidly by (vx, vy), when that is exact in doubles (every moved coordinate
// the exact sum) and every finger's swept segment keeps squared distance >= r² from every edge of
// P: then no finger disk meets int P along the way (the finger starts outside P and never gets
// closer than r), so the move is a collision-free motion and the moved hand lies in the start
// component. Nothing otherwise.
std::optional<std::vector<Point2>> translated_clear(const Polygon& P, const Exact& r2, const std::vector<Point2>& f,
                                                    double vx, double vy) {
  const Exact evx(vx), evy(vy);
  std::vector<Point2> moved;
  for (const Point2& q : f) {
    const Point2 m{q.x + vx, q.y + vy};
    if (Exact(m.x) != Exact(q.x) + evx || Exact(m.y) != Exact(q.y) + evy) return std::nullopt;
    if (vx != 0 || vy != 0)
      for (std::size_t i = 0; i < P.size(); ++i)
        if (squared_distance_segment_segment(q, m, P.edge_source(i), P.edge_target(i)) < r2) return std::nullopt;
    moved.push_back(m);
  }
  return moved;
}

// A hand close to ∂P_r lies inside the outer bound P_out, so P_out cannot speak for it
// directly. But a rigid translation v of the whole hand (the same vector for every finger: P
// translated by -v) along which every finger stays at distance >= r from P is a collision-free
// motion of P_r, so the placement and its translate lie in the same component of P_r's free
// poses; if the translate lies outside int P_out and does not cage P_out, it does not cage P_r
// (see the header), hence neither does the original. Only the exact checks below decide: the
// direction (away from the nearest boundary points of the close fingers) is a heuristic in
// doubles. v is a multiple of a power of two no smaller than every finger coordinate's ulp, and
// each moved coordinate is checked to be the exact sum, so the translation is exactly rigid.
// Returns the moved fingers, or nothing when no such translation was found.
template <class Accept>
std::optional<std::vector<Point2>> lift_off(const Polygon& P, double r, const Exact& r2,
                                            const std::vector<Point2>& f, double step, const Accept& accept) {
  // Contact directions: for every finger and every edge closer than r + 4 step, the unit vector
  // from the edge's nearest point to the finger. A translation v of the hand with v . u > 0 for
  // all of them moves every close finger away from every close edge to first order. A finger
  // can be close to two edges (touching at a vertex of P, or in a notch), so all are kept: the
  // sum of one nearest direction per finger (the old choice) fails when the contacts span more
  // than a half-plane between them, e.g. three disks touching P at three vertices with a free
  // direction in a narrow cone (session-6 hunt, docs/testing.md finding 5).
  double maxabs = 0;
  std::vector<std::pair<double, double>> u;
  double sx = 0, sy = 0;
  for (const Point2& q : f) {
    maxabs = std::max({maxabs, std::fabs(q.x), std::fabs(q.y)});
    double best = std::numeric_limits<double>::infinity(), bx = 0, by = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
      const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
      double t = l2 > 0 ? ((q.x - a.x) * ex + (q.y - a.y) * ey) / l2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const double px = a.x + t * ex, py = a.y + t * ey, dx = q.x - px, dy = q.y - py;
      const double dd = std::hypot(dx, dy);
      if (dd < r + 4 * step && dd > 0) u.emplace_back(dx / dd, dy / dd);
      if (dd < best) {
        best = dd;
        bx = dd > 0 ? dx / dd : 0;
        by = dd > 0 ? dy / dd : 0;
      }
    }
    if (best < r + 4 * step) {
      sx += bx;
      sy += by;
    }
  }
  if (u.empty()) return std::nullopt;
  // Candidate directions (a heuristic in doubles; only the exact checks below decide): the sum,
  // every contact direction, the tangents of every contact and 256 directions around the circle,
  // ordered by their worst first-order clearance min_j v . u_j; those with a clearance >= 0 (up
  // to rounding) are tried. A tangent direction (clearance 0) still lifts a finger off a vertex
  // contact at second order (|q - vertex| grows like sqrt(r^2 + s^2)) and slides a finger along
  // an edge contact at distance exactly r, which the exact check accepts, until it passes the
  // edge's end; so several lengths are tried.
  auto margin = [&](double vx, double vy) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& [ux, uy] : u) m = std::min(m, vx * ux + vy * uy);
    return m;
  };
  std::vector<std::pair<double, double>> dirs;
  if (std::hypot(sx, sy) > 0) dirs.emplace_back(sx / std::hypot(sx, sy), sy / std::hypot(sx, sy));
  for (const auto& d : u) {
    dirs.push_back(d);
    dirs.emplace_back(-d.second, d.first);
    dirs.emplace_back(d.second, -d.first);
  }
  for (int k = 0; k < 256; ++k) dirs.emplace_back(std::cos(k * M_PI / 128), std::sin(k * M_PI / 128));
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t k = 0; k < dirs.size(); ++k)
    if (const double m = margin(dirs[k].first, dirs[k].second); m > -1e-12) order.emplace_back(-m, k);
  std::stable_sort(order.begin(), order.end());
  const double unit = std::ldexp(1.0, std::ilogb(std::max(maxabs, std::numeric_limits<double>::min())) - 52);
  int tried = 0;
  for (const auto& [neg_m, k] : order) {
    if (tried++ == 6) break;
    for (double stretch : {1.0, 4.0, 16.0}) {
      // a small clearance gains distance slowly: lengthen the step (up to 20 times)
      const double len = stretch * step / std::max(-neg_m, 0.05);
      const double vx = std::round(len * dirs[k].first / unit) * unit, vy = std::round(len * dirs[k].second / unit) * unit;
      if (auto moved = translated_clear(P, r2, f, vx, vy); moved && accept(*moved)) return moved;
    }
  }
  return std::nullopt;
}


// Escape to infinity by one straight translation (the definition of caging, thesis section 1.1
// / 2.1: P is caged when the component of its free placements that holds the start is bounded).
// If for a direction d every finger's ray {q + s d : s >= 0} keeps distance >= r from P, then
// translating P by -s d, s from 0 to infinity, is a path of placements where no disk meets
// int P (equivalently no point finger meets int P_r): the start component is unbounded and the
// hand does not cage P. Fingers touching P (distance exactly r, e.g. a pinch: two disks on
// opposite parallel sides of P) are allowed: along a side's direction a touching finger slides
// at constant distance r, which the exact check below accepts (distance >= r, not > r). This
// is the translation parallel to the pinching contacts, carried on to infinity so that no
// decision of the reached placement is needed.
//
// Exact check, ray from q against a side [u, w] of P: with q outside P (admits_disk) and the
// ray at distance >= r > 0 from every side, the ray never crosses ∂P, so it stays outside P.
// Distance of a ray and a segment that do not meet: the distance of two disjoint convex sets
// s >= 0, t in [0, 1] -> |q + s d - u - t (w - u)| is convex; at a minimum with s > 0 and
// 0 < t < 1 the difference is orthogonal to d and to w - u, so it is 0 (they would meet) unless
// d ∥ w - u, and then the distance is constant along the overlap and also taken at an end;
// hence it is the least of |q - [u, w]|, |u - ray|, |w - ray| (the minimum exists: the
// distance grows without bound in s).
struct ExactVec {
  Exact x, y;
};

Exact sq_dist_point_ray(const ExactVec& p, const ExactVec& q, const ExactVec& d) {
  const Exact px = p.x - q.x, py = p.y - q.y;
  const Exact dot = px * d.x + py * d.y;
  if (dot <= 0) return px * px + py * py;
  const Exact c = px * d.y - py * d.x;
  return c * c / (d.x * d.x + d.y * d.y);
}

// Does the ray from q along d meet the closed segment [u, w]?
bool ray_meets_segment(const ExactVec& q, const ExactVec& d, const ExactVec& u, const ExactVec& w) {
  const Exact cu = d.x * (u.y - q.y) - d.y * (u.x - q.x);
  const Exact cw = d.x * (w.y - q.y) - d.y * (w.x - q.x);
  if ((cu > 0 && cw > 0) || (cu < 0 && cw < 0)) return false;
  if (cu == 0 && cw == 0) {  // collinear: meets unless both ends lie behind q
    return (u.x - q.x) * d.x + (u.y - q.y) * d.y >= 0 || (w.x - q.x) * d.x + (w.y - q.y) * d.y >= 0;
  }
  // The line crosses [u, w] at X = u + t (w - u), t = cu / (cu - cw) in [0, 1]; X is on the
  // ray when (X - q) . d >= 0, i.e. ((u - q) . d)(cu - cw) + cu ((w - u) . d) has the sign of
  // cu - cw or is 0.
  const Exact den = cu - cw;
  const Exact num = ((u.x - q.x) * d.x + (u.y - q.y) * d.y) * den + cu * ((w.x - u.x) * d.x + (w.y - u.y) * d.y);
  return den > 0 ? num >= 0 : num <= 0;
}

bool ray_clear(const Polygon& P, const Exact& r2, const Point2& q, const ExactVec& d) {
  const ExactVec eq{Exact(q.x), Exact(q.y)};
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
    if (squared_distance_point_segment(q, a, b) < r2) return false;
    const ExactVec u{Exact(a.x), Exact(a.y)}, w{Exact(b.x), Exact(b.y)};
    if (ray_meets_segment(eq, d, u, w)) return false;
    if (sq_dist_point_ray(u, eq, d) < r2 || sq_dist_point_ray(w, eq, d) < r2) return false;
  }
  return true;
}

// The same test in doubles with a relative slack, only to skip directions cheaply (a direction
// it keeps is then checked exactly; one it drops is merely not tried).
bool ray_clear_approx(const Polygon& P, double r, const Point2& q, double dx, double dy) {
  const double dn = std::hypot(dx, dy), ux = dx / dn, uy = dy / dn;
  // slack far above the rounding errors of these formulas (coordinates up to S)
  const double S = std::max({std::fabs(q.x), std::fabs(q.y), P.max_abs_coordinate()});
  const double lim = r - 1e-12 * S;
  auto point_ray = [&](double px, double py) {
    const double vx = px - q.x, vy = py - q.y, dot = vx * ux + vy * uy;
    return dot <= 0 ? std::hypot(vx, vy) : std::fabs(vx * uy - vy * ux);
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
    const double cu = ux * (a.y - q.y) - uy * (a.x - q.x), cw = ux * (b.y - q.y) - uy * (b.x - q.x);
    if (!((cu > 0 && cw > 0) || (cu < 0 && cw < 0))) {
      // the line crosses the side: only the crossing's position along the ray matters
      const double t = cu / (cu - cw);
      const double xx = a.x + t * (b.x - a.x) - q.x, xy = a.y + t * (b.y - a.y) - q.y;
      if (cu != cw && xx * ux + xy * uy >= 0) return false;
    }
    if (point_ray(a.x, a.y) < lim || point_ray(b.x, b.y) < lim) return false;
    const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
    const double t = l2 > 0 ? std::clamp(((q.x - a.x) * ex + (q.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
    if (std::hypot(q.x - a.x - t * ex, q.y - a.y - t * ey) < lim) return false;
  }
  return true;
}

std::optional<std::size_t> straight_escape(const Polygon& P, double r, const Exact& r2, const std::vector<Point2>& f,
                                           int* sense) {
  return detail::straight_escape(P, std::vector<double>(f.size(), r), std::vector<Exact>(f.size(), r2), f, sense);
}

// A rotated, rounded hand for the rotational lift-off (try_rotation in decide): centre c, sense
// w, angle 2 atan(w 2^-k), widened radius rw, the rounded fingers.
struct RotatedHand {
  Point2 c;
  int w = 1, k = 0;
  double rw = 0;
  std::vector<Point2> hand;
};

// Per candidate centre (detail::rotation_centres, best first): the largest angle t = ±2^-k,
// k = 1..30, whose arcs are all clear (detail::arc_clear, exact), the rotated hand h' rounded to
// doubles h'' with |h'_i − h''_i| <= rw − r and every disk of radius rw at h'' admissible
// (exact). A centre whose largest clear angle gives too little clearance is dropped (smaller
// angles give less).
std::vector<RotatedHand> rotated_hands(const Polygon& P, double r, const Exact& r2, const std::vector<Point2>& f) {
  std::vector<RotatedHand> out;
  double maxabs = std::max(r, P.max_abs_coordinate());
  for (const Point2& p : f) maxabs = std::max({maxabs, std::fabs(p.x), std::fabs(p.y)});
  for (const auto& [c, w] : detail::rotation_centres(P, r, f, 1e-7 * maxabs)) {
    const ExactPoint2 C(c);
    for (int k = 1; k <= 30; ++k) {
      const Exact t(mpz_class(w), mpz_class(1) << k);
      bool clear = true;
      for (const Point2& p : f) clear = clear && detail::arc_clear(P, r2, C, p, t);
      if (!clear) continue;  // a smaller angle may pass
      std::vector<ExactPoint2> h1;
      double big = maxabs;
      for (const Point2& p : f) {
        h1.push_back(detail::rotate_about(C, p, t));
        big = std::max({big, std::fabs(h1.back().x.get_d()), std::fabs(h1.back().y.get_d())});
      }
      // δ = rw − r: 2^6 ulps of the largest coordinate, far above the rounding of h' (an ulp)
      const double rw = r + std::ldexp(1.0, std::ilogb(big) - 46);
      const Exact delta = Exact(rw) - Exact(r);
      if (delta <= 0) break;
      const Exact rw2 = Exact(rw) * Exact(rw);
      RotatedHand g{c, w, k, rw, {}};
      bool ok = true;
      for (const auto& p : h1) {
        const Point2 q{p.x.get_d(), p.y.get_d()};
        const Exact ex = Exact(q.x) - p.x, ey = Exact(q.y) - p.y;
        ok = ok && ex * ex + ey * ey <= delta * delta && P.admits_disk(q, rw2);
        g.hand.push_back(q);
      }
      if (ok) out.push_back(std::move(g));
      break;
    }
  }
  return out;
}

// Composite escape for pinched channels (a slot exactly 2r wide: no outer bound and no
// certifier cell sees through it): [a translation of the hand] + [a quarter turn about a
// centre] + [the straight escape to infinity]. Each step is a collision-free motion of P_r,
// checked exactly: the translation's swept segments (squared distance >= r² from every edge),
// the quarter turn's swept arcs (detail::arc_clear with t = ±1, φ = ±90 degrees), and the
// straight escape's rays (ray_clear). A quarter turn about a double centre maps doubles to
// doubles (c + J(f − c)): each rotated coordinate is checked to be exact, so no rounding is
// involved. Translations: none, or λ·(side i of P) with λ|side| ≈ r·2^j, j = 0..4, both senses
// (λ dyadic, every moved coordinate checked to be the exact sum). Centres: each finger, the
// midpoints of the finger pairs, the centroid. Only for small polygons (n <= 64: the search is
// O(n) translations × O(1) centres × an O(n²) straight escape).
std::optional<std::string> quarter_turn_escape(const Polygon& P, double r, const Exact& r2, const std::vector<Point2>& f) {
  if (P.size() > 64) return std::nullopt;
  std::vector<std::pair<double, double>> moves = {{0.0, 0.0}};
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
    const double ex = b.x - a.x, ey = b.y - a.y, len = std::hypot(ex, ey);
    for (int j = 0; j <= 4; ++j) {
      int e = 0;
      std::frexp(r * std::ldexp(1.0, j) / len, &e);
      const double lambda = std::ldexp(1.0, e);  // a power of two near r 2^j / |side|
      for (int s : {1, -1}) moves.emplace_back(s * lambda * ex, s * lambda * ey);
    }
  }
  // Double filter of a quarter-turn arc (64 samples, slack far above rounding): only to skip
  // hopeless arcs cheaply; an arc it keeps is certified exactly by detail::arc_clear.
  const double slack = 1e-9 * std::max(r, P.max_abs_coordinate());
  auto arc_plausible = [&](const Point2& c, const Point2& q, int w) {
    const double ax = q.x - c.x, ay = q.y - c.y;
    for (int j = 1; j <= 64; ++j) {
      const double ph = w * (M_PI / 2) * j / 64, x = c.x + std::cos(ph) * ax - std::sin(ph) * ay,
                   y = c.y + std::sin(ph) * ax + std::cos(ph) * ay;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const Point2 &u = P.edge_source(i), &v = P.edge_target(i);
        const double ex = v.x - u.x, ey = v.y - u.y, l2 = ex * ex + ey * ey;
        const double t = l2 > 0 ? std::clamp(((x - u.x) * ex + (y - u.y) * ey) / l2, 0.0, 1.0) : 0.0;
        if (std::hypot(x - u.x - t * ex, y - u.y - t * ey) < r - slack) return false;
      }
    }
    return true;
  };
  for (const auto& [vx, vy] : moves) {
    const auto moved = translated_clear(P, r2, f, vx, vy);
    if (!moved) continue;
    const std::vector<Point2>& f1 = *moved;
    std::vector<Point2> centres = f1;
    double gx = 0, gy = 0;
    for (std::size_t i = 0; i < f1.size(); ++i) {
      gx += f1[i].x / f1.size(), gy += f1[i].y / f1.size();
      for (std::size_t j = i + 1; j < f1.size(); ++j) centres.push_back({(f1[i].x + f1[j].x) / 2, (f1[i].y + f1[j].y) / 2});
    }
    if (f1.size() > 2) centres.push_back({gx, gy});
    for (const Point2& c : centres)
      for (int w : {1, -1}) {
        std::vector<Point2> f2;
        bool good = true;
        for (const Point2& q : f1) {
          // c + w J(q − c), J(x, y) = (−y, x); exact in doubles or skipped
          const Exact X = Exact(c.x) - w * (Exact(q.y) - Exact(c.y)), Y = Exact(c.y) + w * (Exact(q.x) - Exact(c.x));
          const Point2 m{X.get_d(), Y.get_d()};
          good = good && Exact(m.x) == X && Exact(m.y) == Y && arc_plausible(c, q, w) &&
                 detail::arc_clear(P, r2, ExactPoint2(c), q, Exact(w));
          if (!good) break;
          f2.push_back(m);
        }
        if (!good) continue;
        int sense = 0;
        if (const auto side = straight_escape(P, r, r2, f2, &sense)) {
          char buf[512];
          std::snprintf(buf, sizeof buf,
                        "theorem: the hand translated by (%.17g, %.17g), turned by %s90 degrees about (%.17g, %.17g) "
                        "and then translated to infinity in the direction %s side %zu of P, every finger keeping "
                        "distance >= r from P (exact swept segments, arcs and rays): P escapes",
                        vx + 0.0, vy + 0.0, w > 0 ? "+" : "-", c.x, c.y, sense > 0 ? "of" : "against", *side);
          return std::string(buf);
        }
      }
  }
  return std::nullopt;
}

}  // namespace

struct DiskFingerDecider::Impl {
  Impl(const Polygon& p, double r, const DiskFingerOptions& o) : polygon(p), radius(r), options(o) {}
  Polygon polygon;
  double radius;
  Exact r2;
  DiskFingerOptions options;
  std::vector<std::unique_ptr<Level>> levels;  // built lazily, in options.sides order
  std::optional<FreeSpace> free_space;          // pockets of F_r, built on first use
  bool free_space_refused = false;
  // P itself is an inner bound too (P ⊆ P_r, exact, no rounding): the fallback of a level whose
  // certified inner polygon is unavailable (e.g. P ⊕ Q_in has holes). Shared by all levels.
  Side p_itself;
  std::optional<detail::GraspDistances> grasp_distances;  // snapping candidates, built on first use
  // Rotational lift-off (try_rotation in decide): the decider at the widened radius r' > r that
  // decides the rotated, rounded hand; it never rotates again (one rotation per line).
  // widened[0] has the first level only (cheap, tried for every candidate rotation), widened[1]
  // all levels (tried for the first candidate only when no coarse decision was found).
  bool rotation_allowed = true;
  std::unique_ptr<DiskFingerDecider> widened[2];

  const detail::GraspDistances& candidates() {
    if (!grasp_distances) grasp_distances = detail::GraspDistances::build(polygon, radius);
    return *grasp_distances;
  }

  Side& inner_of(Level& L) {
    if (L.inner.polygon) return L.inner;
    if (!p_itself.polygon) p_itself.polygon = polygon;
    return p_itself;
  }

  Level& level(std::size_t i) {
    while (levels.size() <= i) {
      auto L = std::make_unique<Level>();
      L->sides = options.sides[levels.size()];
      L->stats.sides = L->sides;
      const auto t0 = std::chrono::steady_clock::now();
      for (OffsetSide s : {OffsetSide::inner, OffsetSide::outer}) {
        OffsetBound b = certified_offset(polygon, radius, L->sides, s);
        Side& side = s == OffsetSide::inner ? L->inner : L->outer;
        side.polygon = std::move(b.polygon);
        side.failure = b.failure;
        if (s == OffsetSide::inner) {
          L->inner_below_margin = b.radius_below_margin;
          L->stats.inner_vertices = side.polygon ? side.polygon->size() : 0;
          L->stats.inner_failure = b.failure;
          L->stats.inner_gap = b.gap;
        } else {
          L->stats.outer_vertices = side.polygon ? side.polygon->size() : 0;
          L->stats.outer_failure = b.failure;
          L->stats.outer_holes = b.holes;
          L->stats.outer_gap = b.gap;
        }
      }
      L->stats.seconds_offsets = seconds_since(t0);
      levels.push_back(std::move(L));
    }
    return *levels[i];
  }

  // The two-finger structure of a side, built on first use; nullptr when unavailable (no
  // certified polygon, or the structure refused it: e.g. magnitudes out of its range).
  const CagingQuery* two(Level& L, Side& s) {
    if (!s.polygon) return nullptr;
    if (!s.two && s.failure.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        s.two = CagingQuery::build(*s.polygon);
      } catch (const InputError& e) {
        s.failure = std::string("two-finger structure refused the bound: ") + e.what();
      }
      L.stats.seconds_two_finger += seconds_since(t0);
    }
    return s.two ? &*s.two : nullptr;
  }

  const three_finger::PlacementDecider* three(Level& L, Side& s) {
    if (!s.polygon) return nullptr;
    if (!s.three && s.failure.empty()) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        three_finger::PlacementOptions po;
        po.time_limit_seconds = options.three_finger_time_limit_seconds;
        s.three = std::make_unique<three_finger::PlacementDecider>(*s.polygon, po);
      } catch (const InputError& e) {
        s.failure = std::string("three-finger structure refused the bound: ") + e.what();
      }
      L.stats.seconds_three_finger += seconds_since(t0);
    }
    return s.three.get();
  }
};

DiskFingerDecider::DiskFingerDecider(const Polygon& polygon, double radius, const DiskFingerOptions& options)
    : impl_(std::make_unique<Impl>(polygon, radius, options)) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw InputError(InputErrorCode::bad_parameter, "disk-finger radius must be finite and > 0");
  if (options.sides.empty()) throw InputError(InputErrorCode::bad_parameter, "no sandwich level given");
  impl_->r2 = Exact(radius) * Exact(radius);
}
DiskFingerDecider::~DiskFingerDecider() = default;
DiskFingerDecider::DiskFingerDecider(DiskFingerDecider&&) noexcept = default;
DiskFingerDecider& DiskFingerDecider::operator=(DiskFingerDecider&&) noexcept = default;

std::vector<DiskLevelStats> DiskFingerDecider::levels() const {
  std::vector<DiskLevelStats> out;
  for (const auto& L : impl_->levels) out.push_back(L->stats);
  return out;
}

DiskDecision DiskFingerDecider::decide(const std::vector<Point2>& f, const DiskQueryOptions& q) const {
  Impl& I = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  if (f.size() != 2 && f.size() != 3)
    throw InputError(InputErrorCode::bad_finger, "disk-finger sandwich: two or three fingers expected");
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!I.polygon.admits_disk(f[i], I.r2))
      throw InputError(InputErrorCode::bad_finger, "finger " + std::to_string(i) + " penetrates the polygon",
                       static_cast<long>(i));
  DiskDecision d;
  auto done = [&]() {
    d.seconds = seconds_since(t0);
    return d;
  };
  if (I.options.use_free_space_pockets && !I.free_space_refused) {
    // Only a shortcut: a module refusal (magnitude range) just skips it (the sandwich is sound
    // without it; the outer bound fills a pocket, so such a finger is then left undecided).
    if (!I.free_space) {
      try {
        I.free_space = FreeSpace::build(I.polygon, I.radius);
      } catch (const InputError&) {
        I.free_space_refused = true;
      }
    }
  }
  if (I.free_space) {
    for (const auto& p : f)
      if (I.free_space->component_of(p) > 0) {
        d.verdict = DiskVerdict::caging;
        d.method = "theorem: a finger in a bounded pocket of F_r cages (exact)";
        return done();
      }
  }
  // Two fingers: settled kinds (by monotonicity of the critical distances, see header).
  std::optional<bool> squeezing, stretching;
  std::string why = "no level decided";
  // Exact squares of the tightest sandwich of the critical distances seen so far:
  // in_max2 <= crit_max(P_r)^2 <= out_max2, out_min2 <= crit_min(P_r)^2 <= in_min2.
  std::optional<Exact> in_max2, out_max2, in_min2, out_min2;
  auto collect = [&](const std::optional<QueryResult>& ri, const std::optional<QueryResult>& ro) {
    auto upd = [](std::optional<Exact>& slot, const CriticalDistance& c, bool take_max) {
      if (c.infinite || c.squared.empty()) return;
      const Exact v(c.squared);
      if (!slot || (take_max ? v > *slot : v < *slot)) slot = v;
    };
    if (ri) {
      upd(in_max2, ri->critical_max_distance, true);
      upd(in_min2, ri->critical_min_distance, false);
    }
    if (ro) {
      upd(out_max2, ro->critical_max_distance, false);
      upd(out_min2, ro->critical_min_distance, true);
    }
  };
  // With bounds: the exact critical distance when exactly one candidate lies in its enclosure
  // (the true value is a candidate when the kind holds: Rimon-Blake, disk_snap.hpp).
  auto snap_values = [&]() {
    if (!q.bounds || !I.options.snap || f.size() != 2) return;
    // Only a settled kind with both enclosure ends needs the candidates (built once, on first need).
    if (!(squeezing == true && in_max2 && out_max2) && !(stretching == true && in_min2 && out_min2)) return;
    const auto& G = I.candidates();
    if (!G.complete()) return;
    if (squeezing == true && in_max2 && out_max2) {
      const auto h = G.in_interval(*in_max2, false, *out_max2, false);
      if (h.count == 1) {
        d.critical_max_exact = h.text;
        d.snapped = true;
      }
    }
    if (stretching == true && in_min2 && out_min2) {
      const auto h = G.in_interval(*out_min2, false, *in_min2, false);
      if (h.count == 1) {
        d.critical_min_exact = h.text;
        d.snapped = true;
      }
    }
  };
  // Two fingers left in the gap: crit_max(P_r) lies in [|ab|, crit_max(P_out)] and equals |ab|
  // unless it is the distance of an equilibrium grasp of P_r (Rimon-Blake; disk_snap.hpp). No
  // candidate in (|ab|, crit_max(P_out)] therefore proves "not squeezing"; likewise no candidate
  // in [crit_min(P_out), |ab|) proves "not stretching"; both: not caging (Theorem 3.2.2).
  // Tried after each level that leaves the line undecided (cheaper than a finer level).
  std::string snap_note;
  // Translates of the hand out of the outer bound of level L (steps of a few gaps).
  auto lift_off_outer = [&](const Level& L, const std::vector<Point2>& fingers) -> std::optional<std::vector<Point2>> {
    for (double factor : {3.0, 30.0}) {
      const double step = factor * std::max(L.stats.outer_gap, 1e-300);
      if (auto g = lift_off(I.polygon, I.radius, I.r2, fingers, step, [&](const std::vector<Point2>& m) { return L.outer.admits(m); }))
        return g;
    }
    return std::nullopt;
  };
  // Tried once, when no level decided (O(n^2) double filter per finger, exact checks only for
  // the surviving directions).
  bool straight_tried = false;
  auto try_straight = [&]() {
    if (straight_tried) return false;
    straight_tried = true;
    int sense = 0;
    const auto side = straight_escape(I.polygon, I.radius, I.r2, f, &sense);
    if (!side) return false;
    d.verdict = DiskVerdict::not_caging;
    d.sides = 0;
    d.method = "theorem: the hand translates to infinity along side " + std::to_string(*side) + " of P (" +
               (sense > 0 ? "its" : "against its") +
               " direction), every finger keeping distance >= r from P (exact): P escapes";
    return true;
  };
  // Rotational lift-off (docs/two-finger.md, "Lifting the hand off ∂P_r by a rotation"). A
  // rotation of the hand about c by φ = 2 atan(t) whose every swept arc keeps distance >= r from P
  // (detail::arc_clear, exact) is a collision-free motion of P_r: the rotated hand h' (exact
  // rationals) lies in the start component. h' is rounded to doubles h'' with |h'_i − h''_i| <= ε
  // (exact), and h'' is decided for the widened radius r' = r + δ >= r + ε (the disks of radius
  // r' at h'' must be admissible, exact): an escape path g of P for disks r' at h'' keeps
  // dist(h'_i, gP) >= dist(h''_i, gP) − ε >= r' − ε >= r, so it is an escape for disks r at h'
  // too. Hence "not caging" at (h'', r') proves "not caging" for the original hand (only that
  // side transfers). The centre is chosen in doubles (first-order separation of every contact,
  // detail::rotation_centres) and t = ±2^-k, largest first; the widened decider translates and
  // lifts as usual but never rotates again.
  // pass 0: the coarse widened decider (first level only) on up to 4 rotations, cheap, tried
  // before refining; pass 1: the full widened decider on the best rotation, after every level.
  std::optional<std::vector<RotatedHand>> rotations;
  bool pass_tried[2] = {false, false};
  auto try_rotation = [&](int pass) {
    if (pass_tried[pass] || !I.rotation_allowed) return false;
    pass_tried[pass] = true;
    if (!rotations) rotations = rotated_hands(I.polygon, I.radius, I.r2, f);
    for (std::size_t i = 0; i < rotations->size() && i < (pass == 0 ? 4u : 1u); ++i) {
      const RotatedHand& g = (*rotations)[i];
      auto& W = I.widened[pass];
      if (!W || Exact(W->impl_->radius) != Exact(g.rw)) {
        DiskFingerOptions o = I.options;
        o.use_free_space_pockets = false;
        if (pass == 0) o.sides.resize(1);
        W = std::make_unique<DiskFingerDecider>(I.polygon, g.rw, o);
        W->impl_->rotation_allowed = false;
      }
      DiskDecision m;
      try {
        m = W->decide(g.hand);
      } catch (const InputError&) {
        continue;
      }
      if (m.verdict != DiskVerdict::not_caging) continue;
      d.verdict = DiskVerdict::not_caging;
      d.sides = m.sides;
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "rotation about (%.17g, %.17g) by 2 atan(%s2^-%d) with every swept arc at distance >= r from P "
                    "(exact), hand rounded to doubles and decided at r' = %.17g > r + rounding: ",
                    g.c.x, g.c.y, g.w > 0 ? "" : "-", g.k, g.rw);
      d.method = std::string("theorem: ") + buf + m.method;
      return true;
    }
    return false;
  };
  auto try_snap = [&](Level& L, const std::optional<QueryResult>& ri_plain, const std::optional<QueryResult>& ro_plain) {
    if (!I.options.snap || !ro_plain) return false;
    QueryOptions qx;
    qx.exact_values = true;
    std::optional<QueryResult> ri, ro;
    if (ri_plain) ri = I.inner_of(L).two->query(f[0], f[1], qx);
    ro = L.outer.two->query(f[0], f[1], qx);
    collect(ri, ro);
    if (!out_max2 || !out_min2) return false;
    const auto& G = I.candidates();
    if (!G.complete()) {
      snap_note = "; snap unavailable (grasp enumeration incomplete or refused)";
      return false;
    }
    const Exact L2 = squared_distance(f[0], f[1]);
    const bool not_sq = squeezing == false || G.in_interval(L2, true, *out_max2, false).count == 0;
    const bool not_st = stretching == false || G.in_interval(*out_min2, false, L2, true).count == 0;
    if (!(not_sq && not_st)) {
      snap_note = "; snap: a candidate critical distance lies between |ab| and the outer bound";
      return false;
    }
    d.verdict = DiskVerdict::not_caging;
    d.snapped = true;
    d.sides = L.sides;
    d.kind_known = true;
    d.kind = CageKind::none;
    d.method = "sandwich+snap k=" + std::to_string(L.sides) +
               ": no equilibrium-grasp distance of P_r between |ab| and the outer bounds of its critical distances (" +
               std::to_string(G.size()) + " exact candidates), so neither squeezing nor stretching caging";
    return true;
  };
  // A point-finger structure may refuse a bound or a finger (e.g. coordinates beyond its
  // magnitude range): the line is then left to the caller's fallback, never reported invalid.
  try {
    for (std::size_t li = 0; li < I.options.sides.size(); ++li) {
      // r <= 4m (no inner bound but P itself): the outer gap r (1/cos(pi/k) - 1) + 2m is then
      // at least 2m > r/2 at every k, so a finer level cannot close what the first left open
      // (and its point-finger structures on thousands of clustered vertices are slow).
      if (li > 0 && I.levels[0]->inner_below_margin) break;
      Level& L = I.level(li);
      const std::string tag = "sandwich k=" + std::to_string(L.sides);
      if (f.size() == 2) {
        Side& inner = I.inner_of(L);
        const CagingQuery* qi = I.two(L, inner);
        const CagingQuery* qo = L.outer.polygon && L.outer.admits(f) ? I.two(L, L.outer) : nullptr;
        std::optional<QueryResult> ri, ro;
        QueryOptions qopt;
        qopt.exact_values = q.bounds;  // exact squares for the certified enclosures
        if (qi) ri = qi->query(f[0], f[1], qopt);
        if (qo) ro = qo->query(f[0], f[1], qopt);
        if (q.bounds) collect(ri, ro);
        if (ri && q.bounds) {
          d.critical_max.lo = std::max(d.critical_max.lo, lower_of(ri->critical_max_distance));
          d.critical_min.hi = std::min(d.critical_min.hi, upper_of(ri->critical_min_distance));
        }
        if (ro && q.bounds) {
          d.critical_max.hi = std::min(d.critical_max.hi, upper_of(ro->critical_max_distance));
          if (!ro->critical_min_distance.infinite)
            d.critical_min.lo = std::max(d.critical_min.lo, lower_of(ro->critical_min_distance));
        }
        if (ri) {
          if (has_squeezing(ri->kind)) squeezing = true;
          if (has_stretching(ri->kind)) stretching = true;
        }
        if (ro) {
          if (!has_squeezing(ro->kind)) squeezing = false;
          if (!has_stretching(ro->kind)) stretching = false;
        }
        if (ri && ri->caging && ro && !ro->caging)
          throw std::logic_error("disk-finger sandwich: P_in caged but P_out not (P_in ⊆ P_out violated)");
        if (squeezing && stretching) {
          d.kind_known = true;
          d.kind = *squeezing ? (*stretching ? CageKind::both : CageKind::squeezing)
                              : (*stretching ? CageKind::stretching : CageKind::none);
        }
        if (ri && ri->caging) {
          d.verdict = DiskVerdict::caging;
          d.sides = L.sides;
          d.method = tag + (L.inner.polygon ? ": point fingers cage P ⊕ Q_in ⊆ P_r" : ": point fingers cage P ⊆ P_r (" + L.inner.failure + ")") +
                     " (exact two-finger structure)";
          snap_values();
          return done();
        }
        if (ro && !ro->caging) {
          d.verdict = DiskVerdict::not_caging;
          d.sides = L.sides;
          d.method = tag + ": point fingers do not cage P ⊕ Q_out ⊇ P_r (exact two-finger structure)";
          snap_values();
          return done();
        }
        why = tag + ": " + (!qi ? "inner bound unavailable (" + inner.failure + ")"
                            : !L.outer.polygon ? "outer bound unavailable (" + L.outer.failure + ")"
                            : !L.outer.admits(f) ? "a finger lies inside the outer bound"
                            : !qo ? "outer bound unavailable (" + L.outer.failure + ")"
                                  : "inside the sandwich gap (near a critical placement)");
        if (L.outer.polygon && !L.outer.admits(f)) {
          if (const auto g = lift_off_outer(L, f)) {
            if (const CagingQuery* qm = I.two(L, L.outer); qm && !qm->query((*g)[0], (*g)[1]).caging) {
              d.verdict = DiskVerdict::not_caging;
              d.sides = L.sides;
              d.method = tag + ": the hand translated along a free path of P_r to a placement outside P ⊕ Q_out ⊇ P_r that does not cage it (exact two-finger structure)";
              return done();
            }
          }
        }
        if (try_snap(L, ri, ro)) return done();
      } else {
        using three_finger::PlacementVerdict;
        Side& inner = I.inner_of(L);
        const auto* di = I.three(L, inner);
        const auto* dout = L.outer.polygon && L.outer.admits(f) ? I.three(L, L.outer) : nullptr;
        std::optional<three_finger::PlacementDecision> ri, ro;
        if (di) ri = di->decide(f[0], f[1], f[2]);
        if (ri && ri->verdict == PlacementVerdict::caging) {
          d.verdict = DiskVerdict::caging;
          d.sides = L.sides;
          d.method = tag + (L.inner.polygon ? ": point fingers cage P ⊕ Q_in ⊆ P_r (" : ": point fingers cage P ⊆ P_r (") +
                     ri->method + ")";
          return done();
        }
        if (dout) ro = dout->decide(f[0], f[1], f[2]);
        if (ro && ro->verdict == PlacementVerdict::non_caging) {
          d.verdict = DiskVerdict::not_caging;
          d.sides = L.sides;
          d.method = tag + ": point fingers do not cage P ⊕ Q_out ⊇ P_r (" + ro->method + ")";
          return done();
        }
        if (!dout && L.outer.polygon && !L.outer.admits(f)) {
          if (const auto g = lift_off_outer(L, f)) {
            if (const auto* dm = I.three(L, L.outer)) {
              const auto rm = dm->decide((*g)[0], (*g)[1], (*g)[2]);
              if (rm.verdict == PlacementVerdict::non_caging) {
                d.verdict = DiskVerdict::not_caging;
                d.sides = L.sides;
                d.method = tag + ": the hand translated along a free path of P_r to a placement outside P ⊕ Q_out ⊇ P_r that does not cage it (" + rm.method + ")";
                return done();
              }
            }
          }
        }
        // Three fingers: a finger touching P_r lies inside P_out at every level, and each finer
        // level costs point-finger structures: try the straight escape before refining (the
        // order only affects cost and the method reported, every verdict being proven).
        if (!dout && L.outer.polygon && !L.outer.admits(f) && try_straight()) return done();
        if (!dout && L.outer.polygon && !L.outer.admits(f) && try_rotation(0)) return done();
        why = tag + ": " + (!di ? "inner bound unavailable (" + inner.failure + ")"
                            : !L.outer.polygon ? "outer bound unavailable (" + L.outer.failure + ")"
                            : !L.outer.admits(f) ? "a finger lies inside the outer bound"
                            : !dout ? "outer bound unavailable (" + L.outer.failure + ")"
                                    : "inside the sandwich gap (near a critical placement) or a point-finger decision undecided");
      }
    }
  } catch (const InputError& e) {
    if (e.code() != InputErrorCode::unsupported) throw;
    d.verdict = DiskVerdict::undecided;
    d.method = std::string("sandwich refused: ") + e.what();
    return done();
  }
  // Left undecided by every level: a straight escape of the whole hand (also at zero clearance,
  // where no level can decide: fingers sliding along sides of P at distance exactly r).
  if (try_straight()) return done();
  // Then a rotation that lifts every contact off P (contact normals spanning the plane).
  if (try_rotation(0) || try_rotation(1)) return done();
  // Then a quarter turn in a pinched channel (exact, no rounding).
  if (I.rotation_allowed) {
    if (auto how = quarter_turn_escape(I.polygon, I.radius, I.r2, f)) {
      d.verdict = DiskVerdict::not_caging;
      d.sides = 0;
      d.method = *how;
      return done();
    }
  }
  // No inner bound at any level because r is below the offset's rounding margin (r <= 4m with
  // m ~ max|P| 2^-50: the double vertices of P ⊕ Q_in cannot resolve D_r): only P itself is an
  // inner bound, and a line whose verdict depends on the disks' size (e.g. exactly at the
  // point-finger critical distance, where r > 0 decides caging) can then never be decided by
  // the sandwich; the certifier works at the same resolution and only runs out of its budget.
  // Say so at once instead of leaving it to the caller's fallback.
  bool inner_resolved = false;
  for (const auto& L : I.levels) inner_resolved = inner_resolved || !L->inner_below_margin;
  if (!I.levels.empty() && !inner_resolved)
    throw InputError(InputErrorCode::unsupported,
                     "radius too small relative to the polygon for the certified offset (r <= 4 x the rounding margin "
                     "of P ⊕ D_r's double vertices): this disk-finger line needs the disks' size and cannot be decided");
  d.method = why + snap_note;
  return done();
}

namespace detail {

// A direction (a side of P, either sense: the directions along which touching fingers can
// slide) along which the whole hand escapes, checked exactly; nothing when none is found.
// Finger i keeps distance >= radius[i] (radius2[i] its exact square) from P along its ray: the
// distance between a ray and a segment that do not meet is attained at the ray's origin or at an
// end of the segment, which is what ray_clear checks, so P translated along -d never meets a
// finger disk and leaves every bounded set: not caging (the caging definition, thesis 2.1).
std::optional<std::size_t> straight_escape(const Polygon& P, const std::vector<double>& radius,
                                           const std::vector<Exact>& radius2, const std::vector<Point2>& f,
                                           int* sense) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
    for (int s : {1, -1}) {
      const double dx = s * (b.x - a.x), dy = s * (b.y - a.y);
      bool ok = true;
      for (std::size_t j = 0; ok && j < f.size(); ++j) ok = ray_clear_approx(P, radius[j], f[j], dx, dy);
      if (!ok) continue;
      const ExactVec d{Exact(s) * (Exact(b.x) - Exact(a.x)), Exact(s) * (Exact(b.y) - Exact(a.y))};
      for (std::size_t j = 0; ok && j < f.size(); ++j) ok = ray_clear(P, radius2[j], f[j], d);
      if (ok) {
        *sense = s;
        return i;
      }
    }
  }
  return std::nullopt;
}

}  // namespace detail

}  // namespace cagekit::two_finger
