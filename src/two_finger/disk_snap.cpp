// SPDX-License-Identifier: GPL-3.0-or-later
// Exact candidate critical distances for disk fingers (disk_snap.hpp). CORE::Expr: signs of
// +, -, *, /, sqrt expressions of rationals are exact.
#include "disk_snap.hpp"

#include <CGAL/CORE_Expr.h>

#include <array>
#include <exception>
#include <optional>
#include <vector>

#include "cagekit/grasps/equilibrium.hpp"

namespace cagekit::two_finger::detail {
namespace {

using XT = CORE::Expr;

XT to_x(const Exact& q) { return XT(CORE::BigRat(q.get_mpq_t())); }
XT to_x(double d) { return to_x(Exact(d)); }

struct XPoint {
  XT x, y;
};

// A feature of P as seen by a finger: a vertex, or the supporting line of a side.
struct Feature {
  bool vertex = true;
  Point2 p, q;  // vertex: p; side: the edge from p to q (P counterclockwise)
};

// x / q for a non-zero rational q as a product with the exact rational 1/q: a CORE division
// whose divisor's floating-point filter value is 0.0 (cancellation, while the exact value is
// not 0) makes CORE append a warning to a file "Core_Diagnostics" in the working directory, and
// exit(1) when it cannot: the library must do neither, so no CORE division by such values.
XT times_inverse(const XT& x, const Exact& q) { return x * to_x(Exact(1) / q); }
Exact normal_x(const Feature& f) { return Exact(f.q.y) - Exact(f.p.y); }
Exact normal_y(const Feature& f) { return Exact(f.p.x) - Exact(f.q.x); }

Feature feature_of(const Polygon& P, const grasps::ContactFeature& f) {
  Feature out;
  if (f.kind == grasps::FeatureKind::vertex) {
    out.vertex = true;
    out.p = P.vertex(f.index);
  } else {
    out.vertex = false;
    out.p = P.vertex(f.index);
    out.q = P.vertex(f.index + 1);
  }
  return out;
}

// Offset line of side (p, q) at signed distance s*r on the side of its normal n = (dy, -dx):
// n . x = n . p + s r |n|. Returns (n, c).
struct XLine {
  XT nx, ny, c;
};
XLine offset_line(const Feature& f, int s, const XT& r) {
  const XT nx = to_x(f.q.y) - to_x(f.p.y), ny = to_x(f.p.x) - to_x(f.q.x);
  const XT len = sqrt(nx * nx + ny * ny);
  return {nx, ny, nx * to_x(f.p.x) + ny * to_x(f.p.y) + XT(s) * r * len};
}

// Every point at distance exactly r from both features (both offset sides of each line, both
// branches): a superset of the possible centres of a finger at a concave vertex of P_r.
// nullopt: a case without isolated solutions (parallel sides).
std::optional<std::vector<XPoint>> centres(const Feature& a, const Feature& b, const XT& r) {
  std::vector<XPoint> out;
  if (!a.vertex && !b.vertex) {
    for (int s1 : {1, -1})
      for (int s2 : {1, -1}) {
        const XLine l1 = offset_line(a, s1, r), l2 = offset_line(b, s2, r);
        const Exact det = normal_x(a) * normal_y(b) - normal_y(a) * normal_x(b);
        if (det == 0) return std::nullopt;
        out.push_back({times_inverse(l1.c * l2.ny - l2.c * l1.ny, det), times_inverse(l1.nx * l2.c - l2.nx * l1.c, det)});
      }
    return out;
  }
  if (a.vertex && b.vertex) {
    const XT px = to_x(a.p.x), py = to_x(a.p.y), qx = to_x(b.p.x), qy = to_x(b.p.y);
    const XT dx = qx - px, dy = qy - py;
    const Exact ex = Exact(b.p.x) - Exact(a.p.x), ey = Exact(b.p.y) - Exact(a.p.y), d2 = ex * ex + ey * ey;
    if (d2 == 0) return std::nullopt;
    const XT h2 = r * r - to_x(d2 / 4);
    if (h2 < 0) return out;
    const XT k = sqrt(times_inverse(h2, d2));
    const XT mx = (px + qx) / 2, my = (py + qy) / 2;
    out.push_back({mx - k * dy, my + k * dx});
    out.push_back({mx + k * dy, my - k * dx});
    return out;
  }
  const Feature& side = a.vertex ? b : a;
  const Feature& vert = a.vertex ? a : b;
  const XT qx = to_x(vert.p.x), qy = to_x(vert.p.y);
  for (int s : {1, -1}) {
    const XLine l = offset_line(side, s, r);
    const Exact en2 = normal_x(side) * normal_x(side) + normal_y(side) * normal_y(side);
    const XT t = times_inverse(l.c - (l.nx * qx + l.ny * qy), en2);
    const XT fx = qx + t * l.nx, fy = qy + t * l.ny;  // foot of q on the offset line
    const XT h2 = r * r - ((fx - qx) * (fx - qx) + (fy - qy) * (fy - qy));
    if (h2 < 0) continue;
    const XT k = sqrt(times_inverse(h2, en2));  // direction along the line: (-ny, nx) / |n|
    out.push_back({fx - k * l.ny, fy + k * l.nx});
    out.push_back({fx + k * l.ny, fy - k * l.nx});
  }
  return out;
}

XT dist(const XPoint& a, const XPoint& b) { return sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

struct Candidate {
  XT value;
  std::string text;
  double approx = 0;
};

}  // namespace

struct GraspDistances::Impl {
  bool complete = true;
  std::vector<Candidate> candidates;
};

GraspDistances::GraspDistances() : impl_(std::make_unique<Impl>()) {}
GraspDistances::~GraspDistances() = default;
GraspDistances::GraspDistances(GraspDistances&&) noexcept = default;
GraspDistances& GraspDistances::operator=(GraspDistances&&) noexcept = default;
bool GraspDistances::complete() const { return impl_->complete; }
std::size_t GraspDistances::size() const { return impl_->candidates.size(); }

GraspDistances GraspDistances::build(const Polygon& P, double r) {
  GraspDistances out;
  Impl& I = *out.impl_;
  grasps::GraspSet set;
  try {
    set = grasps::equilibrium_grasps(P, r, r);
  } catch (const std::exception&) {  // e.g. the grasps module's magnitude range: no snapping
    I.complete = false;
    return out;
  }
  if (!set.skipped.empty()) {
    I.complete = false;
    return out;
  }
  const XT R = to_x(r);
  for (const auto& g : set.grasps) {
    if (g.distance.closed_form) {
      const XT v = sqrt(to_x(g.distance.contact_squared)) + XT(g.distance.radius_sign) * (R + R);
      I.candidates.push_back({v, g.distance.exact_text, g.distance.value});
      continue;
    }
    // A finger at a concave vertex of P_r (two features): all its possible centres.
    std::array<std::optional<std::vector<XPoint>>, 2> cs;
    std::array<std::optional<Feature>, 2> single;
    for (int i = 0; i < 2; ++i) {
      const auto& f = g.finger[i].features;
      if (f.size() == 2) {
        cs[i] = centres(feature_of(P, f[0]), feature_of(P, f[1]), R);
        if (!cs[i] || cs[i]->empty()) I.complete = false;
      } else if (f.size() == 1) {
        single[i] = feature_of(P, f[0]);
      } else {
        I.complete = false;
      }
    }
    if (!I.complete) return out;
    auto add = [&](const XT& v) { I.candidates.push_back({v, "algebraic", v.doubleValue()}); };
    if (cs[0] && cs[1]) {
      for (const auto& a : *cs[0])
        for (const auto& b : *cs[1]) add(dist(a, b));
    } else if (cs[0] || cs[1]) {
      const auto& c = cs[0] ? *cs[0] : *cs[1];
      const Feature& f = cs[0] ? *single[1] : *single[0];
      for (const auto& a : c) {
        XT base;
        if (f.vertex) {
          base = dist(a, {to_x(f.p.x), to_x(f.p.y)});
        } else {
          const XLine l = offset_line(f, 1, XT(0));  // the side's own line n . x = n . p
          const XT s = l.nx * a.x + l.ny * a.y - l.c;
          const Exact en2 = normal_x(f) * normal_x(f) + normal_y(f) * normal_y(f);
          base = (s < 0 ? -s : s) * sqrt(to_x(Exact(1) / en2));
        }
        add(base + R);
        add(base - R);
      }
    } else {
      I.complete = false;  // two single contacts are always closed form
      return out;
    }
  }
  return out;
}

GraspDistances::Hits GraspDistances::in_interval(const Exact& lo2, bool lo_open, const Exact& hi2,
                                                 bool hi_open) const {
  Hits h;
  const XT lo = sqrt(to_x(lo2)), hi = sqrt(to_x(hi2));
  const Candidate* first = nullptr;
  for (const auto& c : impl_->candidates) {
    const int a = CORE::cmp(c.value, lo), b = CORE::cmp(c.value, hi);
    if (lo_open ? a <= 0 : a < 0) continue;
    if (hi_open ? b >= 0 : b > 0) continue;
    if (!first) {
      first = &c;
      h.count = 1;
      h.text = c.text;
      h.value = c.approx;
    } else if (CORE::cmp(c.value, first->value) != 0) {
      h.count = 2;
      break;
    }
  }
  return h;
}

}  // namespace cagekit::two_finger::detail
