// SPDX-License-Identifier: GPL-3.0-or-later
// Canonical arrangement space of a convex polygon (thesis sections 6.1, 6.3; docs/convex.md).
#include "cagekit/convex/canonical.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"

namespace cagekit::convex {
namespace {

using Pts = std::vector<ExactPoint2>;

Exact cross(const Exact& ax, const Exact& ay, const Exact& bx, const Exact& by) {
  return ax * by - ay * bx;
}

Pts transform(const Polygon& p, const ExactPlacement& q) {
  Pts w;
  w.reserve(p.size());
  for (const auto& v : p.vertices()) w.push_back(q.apply(v));
  return w;
}

// The horizontal chord of a convex polygon at height y: its ends and the features there.
struct Chord {
  bool hit = false;
  Exact xl, xr;
  Feature fl, fr;
};

Chord chord_at(const Pts& w, const Exact& y) {
  Chord c;
  const std::size_t n = w.size();
  auto take = [&](const Exact& x, Feature f) {
    if (!c.hit) {
      c.hit = true;
      c.xl = c.xr = x;
      c.fl = c.fr = f;
      return;
    }
    if (x < c.xl) c.xl = x, c.fl = f;
    if (x > c.xr) c.xr = x, c.fr = f;
  };
  for (std::size_t j = 0; j < n; ++j) {
    const ExactPoint2& a = w[j];
    const ExactPoint2& b = w[(j + 1) % n];
    if (a.y == b.y) {
      if (a.y == y) {
        take(a.x, {Feature::Kind::vertex, j});
        take(b.x, {Feature::Kind::vertex, (j + 1) % n});
      }
      continue;
    }
    const Exact& lo = a.y < b.y ? a.y : b.y;
    const Exact& hi = a.y < b.y ? b.y : a.y;
    if (y < lo || y > hi) continue;
    if (y == a.y) take(a.x, {Feature::Kind::vertex, j});
    else if (y == b.y) take(b.x, {Feature::Kind::vertex, (j + 1) % n});
    else take(Exact(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y)), {Feature::Kind::edge, j});
  }
  return c;
}

struct Profile {
  std::vector<Exact> h;  // unique vertex heights, increasing
  std::vector<Exact> L;  // chord length at each height
};

// x on a y-monotone chain (points with y non-decreasing along `chain`) at height y.
Exact chain_x(const Pts& chain, const Exact& y) {
  std::size_t lo = 0, hi = chain.size() - 1;  // chain[lo].y <= y <= chain[hi].y
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (chain[mid].y <= y) lo = mid;
    else hi = mid;
  }
  const ExactPoint2& a = chain[lo];
  const ExactPoint2& b = chain[hi];
  if (a.y == y) return a.x;
  if (b.y == y) return b.x;
  return Exact(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y));
}

// Chord lengths at all vertex heights in O(n log n): the right chain runs CCW from the
// rightmost lowest vertex to the rightmost highest, the left chain CCW from the leftmost
// highest to the leftmost lowest (only the bottom and top edges of a convex polygon can be
// horizontal).
Profile profile(const Pts& w) {
  Profile pr;
  const std::size_t n = w.size();
  std::size_t rb = 0, rt = 0, lb = 0, lt = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const int cb = cmp(w[i].y, w[rb].y), ct = cmp(w[i].y, w[rt].y);
    if (cb < 0 || (cb == 0 && w[i].x > w[rb].x)) rb = i;
    if (cb < 0 || (cb == 0 && w[i].x < w[lb].x)) lb = i;
    if (ct > 0 || (ct == 0 && w[i].x > w[rt].x)) rt = i;
    if (ct > 0 || (ct == 0 && w[i].x < w[lt].x)) lt = i;
  }
  Pts right, left;
  for (std::size_t i = rb;; i = (i + 1) % n) {
    right.push_back(w[i]);
    if (i == rt) break;
  }
  for (std::size_t i = lt;; i = (i + 1) % n) {
    left.push_back(w[i]);
    if (i == lb) break;
  }
  std::reverse(left.begin(), left.end());
  for (const auto& p : w) pr.h.push_back(p.y);
  std::sort(pr.h.begin(), pr.h.end());
  pr.h.erase(std::unique(pr.h.begin(), pr.h.end()), pr.h.end());
  if (right.size() < 2 || left.size() < 2) {  // cannot happen for a polygon with area
    for (const auto& y : pr.h) {
      const Chord c = chord_at(w, y);
      pr.L.push_back(c.xr - c.xl);
    }
    return pr;
  }
  for (const auto& y : pr.h) pr.L.push_back(chain_x(right, y) - chain_x(left, y));
  return pr;
}

BaseDiameter base_diameter_of(const Pts& w) {
  const Profile pr = profile(w);
  BaseDiameter b;
  b.length = *std::max_element(pr.L.begin(), pr.L.end());
  bool first = true;
  for (std::size_t k = 0; k < pr.h.size(); ++k) {
    if (pr.L[k] != b.length) continue;
    if (first) b.lower_y = pr.h[k], first = false;
    b.upper_y = pr.h[k];
  }
  return b;
}

void require_convex(const Polygon& p) {
  if (!p.is_convex())
    throw InputError(InputErrorCode::bad_parameter,
                     "the canonical arrangement space needs a convex polygon (thesis ch. 6)");
}

// Trig form A cos + B sin + C = 0 as a quadratic in t (times 1 + t^2).
std::vector<OrientationRoot> trig_roots(const Exact& A, const Exact& B, const Exact& C) {
  if (sgn(C - A) == 0 && sgn(B) == 0 && sgn(A + C) == 0) return {};
  return real_roots(C - A, 2 * B, A + C);
}

struct RawStructure {
  bool defined = false;
  std::size_t e1 = 0, e2 = 0;
  std::vector<std::size_t> upper;
  friend bool operator==(const RawStructure& a, const RawStructure& b) {
    if (a.defined != b.defined || a.upper != b.upper) return false;
    return !a.defined || (a.e1 == b.e1 && a.e2 == b.e2);
  }
};

}  // namespace

std::string to_string(const Feature& f) {
  return (f.kind == Feature::Kind::edge ? "edge " : "vertex ") + std::to_string(f.index);
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::critical: return "critical";
    case EventKind::b1_vertex: return "b1_vertex";
    case EventKind::b2_vertex: return "b2_vertex";
    case EventKind::edge_vertical: return "edge_vertical";
  }
  return "?";
}

ExactPoint2 ExactPlacement::apply(const Point2& p) const {
  const Exact x(p.x), y(p.y);
  return {Exact(cos * x - sin * y + translation.x), Exact(sin * x + cos * y + translation.y)};
}

ExactPlacement ExactPlacement::rotation(const Orientation& o) {
  ExactPlacement q;
  q.cos = o.cos();
  q.sin = o.sin();
  return q;
}

BaseDiameter base_diameter(const Polygon& polygon, const Orientation& o) {
  require_convex(polygon);
  return base_diameter_of(transform(polygon, ExactPlacement::rotation(o)));
}

std::optional<CanonicalPlacement> canonical_placement(const Polygon& polygon, const Exact& d_in,
                                                      const Orientation& o) {
  require_convex(polygon);
  Exact d = d_in;
  d.canonicalize();
  if (sgn(d) <= 0) throw InputError(InputErrorCode::bad_parameter, "base distance d must be > 0");
  ExactPlacement q = ExactPlacement::rotation(o);
  Pts w = transform(polygon, q);
  const Profile pr = profile(w);
  const Exact wmax = *std::max_element(pr.L.begin(), pr.L.end());
  if (wmax < d) return std::nullopt;
  if (sgn(pr.L[0]) > 0 && pr.L[0] >= d)
    throw InputError(InputErrorCode::unsupported,
                     "orientation where a horizontal bottom edge of length >= d carries both base "
                     "fingers (a one-parameter family of canonical placements)");
  std::size_t k = 1;
  while (pr.L[k] < d) ++k;
  Exact y0 = pr.L[k] == d ? pr.h[k]
                          : Exact(pr.h[k - 1] + (d - pr.L[k - 1]) * (pr.h[k] - pr.h[k - 1]) /
                                                    (pr.L[k] - pr.L[k - 1]));
  const Chord ch = chord_at(w, y0);
  if (ch.xr - ch.xl != d) throw std::logic_error("canonical_placement: chord length mismatch");
  q.translation = {Exact(-ch.xl), Exact(-y0)};
  CanonicalPlacement cp;
  cp.orientation = o;
  cp.placement = q;
  for (auto& p : w) p.x -= ch.xl, p.y -= y0;
  cp.vertices = std::move(w);
  cp.touched1 = ch.fl;
  cp.touched2 = ch.fr;
  cp.base_diameter = wmax;
  bool first = true;
  for (std::size_t i = 0; i < pr.h.size(); ++i) {
    if (pr.L[i] != wmax) continue;
    if (first) cp.lower_base_y = pr.h[i] - y0, first = false;
    cp.upper_base_y = pr.h[i] - y0;
  }
  return cp;
}

bool is_triangular(const Polygon& polygon, std::size_t i, std::size_t j, std::size_t k) {
  auto dir = [&](std::size_t e) {
    const Point2& a = polygon.edge_source(e);
    const Point2& b = polygon.edge_target(e);
    return std::pair<Exact, Exact>{Exact(b.x) - Exact(a.x), Exact(b.y) - Exact(a.y)};
  };
  const auto [ix, iy] = dir(i);
  const auto [jx, jy] = dir(j);
  const auto [kx, ky] = dir(k);
  // The outward normals (directions turned by -90 degrees) positively span the plane iff the
  // three cross products in cyclic order share one strict sign.
  const int a = sgn(cross(ix, iy, jx, jy)), b = sgn(cross(jx, jy, kx, ky)),
            c = sgn(cross(kx, ky, ix, iy));
  return a != 0 && a == b && b == c;
}

CanonicalSpace::CanonicalSpace(const Polygon& polygon, double d, const CanonicalOptions& options)
    : polygon_(polygon), d_double_(d) {
  require_convex(polygon);
  if (!std::isfinite(d) || d <= 0)
    throw InputError(InputErrorCode::bad_parameter, "base distance d must be finite and > 0");
  // The double filters of the canonical space (root brackets, orientation filters) are validated
  // in this range, the same as G_δ's (docs/numeric-model.md, "Magnitude ranges"); beyond it the
  // review found a crash (t_double() infinite at 2^300) and wrong filtered signs (2^-300).
  polygon.require_magnitudes(1e60, 1e-30, "the canonical arrangement space");
  if (d > 1e60 || d < 1e-30)
    throw InputError(InputErrorCode::unsupported,
                     "base distance d outside 1e-30..1e60 is not supported by the canonical arrangement space");
  d_ = Exact(d);
  const std::size_t n = polygon.size();
  const auto& v = polygon.vertices();
  const Exact d2 = d_ * d_;
  if (options.check_general_position) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        if (squared_distance(v[i], v[j]) == d2)
          throw InputError(InputErrorCode::unsupported,
                           "degenerate input: vertices " + std::to_string(i) + " and " +
                               std::to_string(j) + " are at distance exactly d (thesis 6.1 assumes "
                               "general position)",
                           static_cast<long>(i));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || (j + 1) % n == i) continue;
        if (squared_distance_point_segment(v[i], polygon.edge_source(j), polygon.edge_target(j)) == d2)
          throw InputError(InputErrorCode::unsupported,
                           "degenerate input: vertex " + std::to_string(i) + " is at distance "
                               "exactly d from edge " + std::to_string(j) +
                               " (thesis 6.1 assumes general position)",
                           static_cast<long>(i));
      }
  }

  // 1. Candidate events, each a root of a quadratic in t.
  struct Cand {
    OrientationRoot r;
    std::string cause;
    bool vertical = false;
  };
  std::vector<Cand> cands;
  for (std::size_t j = 0; j < n; ++j) {
    const Exact ux = Exact(polygon.edge_target(j).x) - Exact(polygon.edge_source(j).x);
    const Exact uy = Exact(polygon.edge_target(j).y) - Exact(polygon.edge_source(j).y);
    // Edge j vertical: (R u)_x = cos ux - sin uy = 0 (it moves between the lower and the
    // upper chain, so the patches change).
    for (auto& r : trig_roots(ux, Exact(-uy), 0))
      cands.push_back({r, "edge " + std::to_string(j) + " vertical", true});
    // Edge j horizontal: (R u)_y = sin ux + cos uy = 0 (a horizontal bottom edge can carry
    // both fingers at once; kept only where the touched edges change).
    for (auto& r : trig_roots(uy, ux, 0))
      cands.push_back({r, "edge " + std::to_string(j) + " horizontal", false});
    const Exact ax(polygon.edge_source(j).x), ay(polygon.edge_source(j).y);
    const Exact bx(polygon.edge_target(j).x), by(polygon.edge_target(j).y);
    for (std::size_t i = 0; i < n; ++i) {
      if (i == j || i == (j + 1) % n) continue;
      const Exact vx(v[i].x), vy(v[i].y);
      const Exact K = cross(ux, uy, vx - ax, vy - ay);
      if (sgn(K) == 0) continue;  // v on the line of e: the horizontal chord has length 0
      // Horizontal distance from v to the line of e is |K| / |(R u)_y|; it equals d when
      // (R u)_y = ±K/d.
      for (int sign : {1, -1}) {
        for (auto& r : trig_roots(uy, ux, Exact(-sign * K / d_))) {
          // A real chord: the horizontal line through v meets e strictly inside.
          const int sa = sign_trig_at(r, vy - ay, vx - ax, 0);
          const int sb = sign_trig_at(r, vy - by, vx - bx, 0);
          if (sa * sb < 0)
            cands.push_back({r, "horizontal chord vertex " + std::to_string(i) + " - edge " +
                                    std::to_string(j) + " of length d", false});
        }
      }
    }
  }
  std::sort(cands.begin(), cands.end(),
            [](const Cand& a, const Cand& b) { return compare(a.r, b.r) < 0; });
  struct Raw {
    OrientationRoot r;
    std::vector<std::string> causes;
    bool vertical = false;
  };
  std::vector<Raw> raw;
  for (auto& c : cands) {
    if (!raw.empty() && compare(raw.back().r, c.r) == 0) {
      raw.back().causes.push_back(c.cause);
      raw.back().vertical |= c.vertical;
    } else {
      raw.push_back({c.r, {c.cause}, c.vertical});
    }
  }
  const std::size_t m = raw.size();  // >= 2 (every edge turns vertical twice)

  // 2. Structure on each raw gap, decided at a rational sample.
  auto structure_at = [&](const Exact& t, RawStructure& s) {
    const Orientation o = Orientation::from_t(t);
    const auto cp = canonical_placement(polygon, d_, o);
    s.defined = cp.has_value();
    if (s.defined) {
      if (cp->touched1.kind != Feature::Kind::edge || cp->touched2.kind != Feature::Kind::edge)
        throw std::logic_error("canonical space: sample orientation at an event");
      s.e1 = cp->touched1.index;
      s.e2 = cp->touched2.index;
    }
    const Exact c = o.cos(), sn = o.sin();
    for (std::size_t j = 0; j < n; ++j) {
      const Exact ux = Exact(polygon.edge_target(j).x) - Exact(polygon.edge_source(j).x);
      const Exact uy = Exact(polygon.edge_target(j).y) - Exact(polygon.edge_source(j).y);
      if (sgn(c * ux - sn * uy) < 0) s.upper.push_back(j);  // CCW upper chain runs leftwards
    }
  };
  std::vector<Exact> samples(m);
  std::vector<RawStructure> gaps(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (k + 1 < m) samples[k] = rational_between(raw[k].r, raw[k + 1].r);
    else if (raw[k].r.infinite) samples[k] = rational_below(raw[0].r) - 1;
    else samples[k] = rational_above(raw[k].r) + 1;
    structure_at(samples[k], gaps[k]);
  }

  // 3. Keep the events where something changes; merge the gaps between them.
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < m; ++k) {
    const RawStructure& before = gaps[(k + m - 1) % m];
    const RawStructure& after = gaps[k];
    CanonicalEvent ev;
    ev.angle = raw[k].r;
    ev.causes = raw[k].causes;
    if (before.defined != after.defined) ev.kinds.push_back(EventKind::critical);
    if (before.defined && after.defined) {
      auto reached = [&](std::size_t a, std::size_t b) -> long {
        if ((a + 1) % n == b) return static_cast<long>(b);
        if ((b + 1) % n == a) return static_cast<long>(a);
        return -1;
      };
      if (before.e1 != after.e1) {
        ev.kinds.push_back(EventKind::b1_vertex);
        ev.vertex_b1 = reached(before.e1, after.e1);
      }
      if (before.e2 != after.e2) {
        ev.kinds.push_back(EventKind::b2_vertex);
        ev.vertex_b2 = reached(before.e2, after.e2);
      }
    }
    if (before.upper != after.upper) ev.kinds.push_back(EventKind::edge_vertical);
    if (ev.kinds.empty()) continue;
    kept.push_back(k);
    events_.push_back(std::move(ev));
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const std::size_t k = kept[i];
    CanonicalInterval iv;
    iv.from_event = i;
    iv.to_event = (i + 1) % kept.size();
    iv.sample_t = samples[k];
    iv.defined = gaps[k].defined;
    iv.e1 = gaps[k].e1;
    iv.e2 = gaps[k].e2;
    iv.upper_edges = gaps[k].upper;
    if (iv.defined)
      for (std::size_t e : iv.upper_edges)
        if (e != iv.e1 && e != iv.e2 && is_triangular(polygon, iv.e1, iv.e2, e))
          iv.triangular_edges.push_back(e);
    intervals_.push_back(std::move(iv));
  }
}

std::vector<OrientationRoot> CanonicalSpace::critical_angles() const {
  std::vector<OrientationRoot> out;
  for (const auto& e : events_)
    if (std::find(e.kinds.begin(), e.kinds.end(), EventKind::critical) != e.kinds.end())
      out.push_back(e.angle);
  return out;
}

std::optional<std::size_t> CanonicalSpace::interval_of(const Orientation& o) const {
  const std::size_t m = events_.size();
  if (o.infinite) {
    if (events_.back().angle.infinite) return std::nullopt;
    return m - 1;
  }
  // First event with angle >= t.
  std::size_t lo = 0, hi = m;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (compare(events_[mid].angle, o.t) < 0) lo = mid + 1;
    else hi = mid;
  }
  if (lo < m && compare(events_[lo].angle, o.t) == 0) return std::nullopt;
  if (lo == 0 || lo == m) return m - 1;
  return lo - 1;
}

std::vector<SurfacePatch> CanonicalSpace::patches() const {
  std::vector<SurfacePatch> out;
  const std::size_t m = intervals_.size();
  auto has = [](const std::vector<std::size_t>& v, std::size_t e) {
    return std::find(v.begin(), v.end(), e) != v.end();
  };
  auto continues = [&](std::size_t i, std::size_t j, std::size_t e) {
    const auto& a = intervals_[i];
    const auto& b = intervals_[j];
    return a.defined && b.defined && a.e1 == b.e1 && a.e2 == b.e2 && has(a.upper_edges, e) &&
           has(b.upper_edges, e);
  };
  for (std::size_t i = 0; i < m; ++i) {
    const auto& iv = intervals_[i];
    if (!iv.defined) continue;
    for (std::size_t e : iv.upper_edges) {
      if (m > 1 && continues((i + m - 1) % m, i, e)) continue;  // not the start of its run
      SurfacePatch p;
      p.e1 = iv.e1, p.e2 = iv.e2, p.e = e;
      p.first_interval = i;
      p.interval_count = 1;
      while (p.interval_count < m && continues((i + p.interval_count - 1) % m, (i + p.interval_count) % m, e))
        ++p.interval_count;
      p.triangular = e != iv.e1 && e != iv.e2 && is_triangular(polygon_, iv.e1, iv.e2, e);
      out.push_back(p);
    }
  }
  return out;
}

std::vector<BorderPiece> CanonicalSpace::triangular_borders() const {
  std::vector<BorderPiece> out;
  const std::size_t n = polygon_.size();
  for (std::size_t i = 0; i < intervals_.size(); ++i) {
    const auto& tri = intervals_[i].triangular_edges;
    if (tri.empty()) continue;
    const std::set<std::size_t> s(tri.begin(), tri.end());
    std::size_t start = n, runs = 0;
    for (std::size_t e : tri)
      if (!s.count((e + n - 1) % n)) start = e, ++runs;
    if (runs != 1) throw std::logic_error("triangular edges are not one run of the upper chain");
    std::size_t end = start;
    while (s.count((end + 1) % n)) end = (end + 1) % n;
    // The upper chain runs right to left (CCW): the run starts at its right end.
    out.push_back({i, false, start});
    out.push_back({i, true, (end + 1) % n});
  }
  return out;
}

// ---- vertical enclosure (section 6.3.1) ----
namespace {

struct VerticalHit {
  bool hit = false;
  Exact ylow, yup;
  std::vector<std::size_t> low_edges, up_edges;  // features attaining ylow / yup
};

VerticalHit vertical_at(const Pts& w, const Exact& X) {
  VerticalHit h;
  const std::size_t n = w.size();
  auto take = [&](const Exact& y, std::size_t e) {
    if (!h.hit) {
      h.hit = true;
      h.ylow = h.yup = y;
      h.low_edges = h.up_edges = {e};
      return;
    }
    if (y < h.ylow) h.ylow = y, h.low_edges = {e};
    else if (y == h.ylow) h.low_edges.push_back(e);
    if (y > h.yup) h.yup = y, h.up_edges = {e};
    else if (y == h.yup) h.up_edges.push_back(e);
  };
  for (std::size_t j = 0; j < n; ++j) {
    const ExactPoint2& a = w[j];
    const ExactPoint2& b = w[(j + 1) % n];
    if (a.x == b.x) {
      if (a.x == X) take(a.y, j), take(b.y, j);
      continue;
    }
    const Exact& lo = a.x < b.x ? a.x : b.x;
    const Exact& hi = a.x < b.x ? b.x : a.x;
    if (X < lo || X > hi) continue;
    take(Exact(a.y + (b.y - a.y) * (X - a.x) / (b.x - a.x)), j);
  }
  return h;
}

struct Normal {
  Exact x, y;
};

std::vector<Normal> normals_of(const Pts& w, const std::vector<std::size_t>& edges) {
  std::vector<Normal> out;
  const std::size_t n = w.size();
  for (std::size_t e : edges) {
    const ExactPoint2& a = w[e];
    const ExactPoint2& b = w[(e + 1) % n];
    out.push_back({Exact(b.y - a.y), Exact(a.x - b.x)});  // outward normal of a CCW edge
  }
  return out;
}

bool spans(const Normal& a, const Normal& b, const Normal& c) {
  const int s1 = sgn(cross(a.x, a.y, b.x, b.y)), s2 = sgn(cross(b.x, b.y, c.x, c.y)),
            s3 = sgn(cross(c.x, c.y, a.x, a.y));
  return s1 != 0 && s1 == s2 && s2 == s3;
}

bool meets_interior(const Pts& w, const ExactPoint2& a, const ExactPoint2& b) {
  // Parametric clipping of a + lambda (b - a), lambda in [0, 1], by the open half-planes.
  Exact lo(0), hi(1);
  bool lo_strict = false, hi_strict = false;
  const std::size_t n = w.size();
  const Exact dx = b.x - a.x, dy = b.y - a.y;
  for (std::size_t j = 0; j < n; ++j) {
    const ExactPoint2& p = w[j];
    const ExactPoint2& q = w[(j + 1) % n];
    const Exact ux = q.x - p.x, uy = q.y - p.y;
    const Exact f0 = cross(ux, uy, Exact(a.x - p.x), Exact(a.y - p.y));
    const Exact f1 = cross(ux, uy, dx, dy);
    // f0 + lambda f1 > 0
    if (sgn(f1) == 0) {
      if (sgn(f0) <= 0) return false;
      continue;
    }
    const Exact r = -f0 / f1;
    if (sgn(f1) > 0) {
      if (r > lo || (r == lo && !lo_strict)) lo = r, lo_strict = true;
    } else {
      if (r < hi || (r == hi && !hi_strict)) hi = r, hi_strict = true;
    }
  }
  return lo < hi || (lo == hi && !lo_strict && !hi_strict);
}

}  // namespace

bool segment_meets_interior(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& a,
                            const ExactPoint2& b) {
  return meets_interior(transform(polygon, q), a, b);
}

Exact upper_base_line(const Polygon& polygon, const ExactPlacement& q) {
  require_convex(polygon);
  return base_diameter_of(transform(polygon, q)).upper_y;
}

bool vertically_above(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& c) {
  const VerticalHit h = vertical_at(transform(polygon, q), c.x);
  return h.hit && c.y >= h.yup;
}

bool on_vertical_edge(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& p) {
  const Pts w = transform(polygon, q);
  for (std::size_t j = 0; j < w.size(); ++j) {
    const ExactPoint2& a = w[j];
    const ExactPoint2& b = w[(j + 1) % w.size()];
    if (a.x != b.x || a.x != p.x) continue;
    if ((a.y <= p.y && p.y <= b.y) || (b.y <= p.y && p.y <= a.y)) return true;
  }
  return false;
}

EnclosureReport vertical_enclosure(const Polygon& polygon, const ExactPlacement& q, const Exact& d_in,
                                   const ExactPoint2& c) {
  require_convex(polygon);
  Exact d = d_in;
  d.canonicalize();
  const Pts w = transform(polygon, q);
  EnclosureReport r;
  const ExactPoint2 b1{Exact(0), Exact(0)}, b2{d, Exact(0)};
  r.meets_b1b2 = meets_interior(w, b1, b2);
  r.meets_b2c = meets_interior(w, b2, c);
  r.meets_cb1 = meets_interior(w, c, b1);
  const VerticalHit hc = vertical_at(w, c.x);
  r.c_vertically_above = hc.hit && c.y >= hc.yup;
  // Candidate vertically adjacent half-planes (outward normals) of a base finger.
  Exact xmin = w[0].x, xmax = w[0].x;
  for (const auto& p : w) xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
  auto base_normals = [&](const ExactPoint2& b) -> std::vector<Normal> {
    const VerticalHit h = vertical_at(w, b.x);
    if (!h.hit) return {b.x < xmin ? Normal{Exact(-1), Exact(0)} : Normal{Exact(1), Exact(0)}};
    if (b.y <= h.ylow) return normals_of(w, h.low_edges);
    if (b.y >= h.yup) return normals_of(w, h.up_edges);
    return {};  // b inside P[q]: not a valid arrangement
  };
  const auto n1 = base_normals(b1), n2 = base_normals(b2);
  const auto nc = r.c_vertically_above ? normals_of(w, hc.up_edges) : std::vector<Normal>{};
  for (const auto& a : n1)
    for (const auto& b : n2)
      for (const auto& cc : nc)
        if (spans(a, b, cc)) r.triangle = true;
  r.encloses = r.triangle && r.c_vertically_above && r.meets_b1b2 && r.meets_b2c && r.meets_cb1;
  return r;
}

}  // namespace cagekit::convex
