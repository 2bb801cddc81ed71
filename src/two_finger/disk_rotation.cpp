// SPDX-License-Identifier: GPL-3.0-or-later
// Rotational lift-off of a touching disk-finger hand (disk_rotation.hpp; proof in
// docs/two-finger.md, "Lifting the hand off ∂P_r by a rotation").
//
// Exact arc certificate. Let a = f − c, J a = (−a_y, a_x) and τ = tan(φ'/2) for the swept angle
// φ' between 0 and φ = 2·atan(t) (τ runs monotonically over [min(0,t), max(0,t)]). The finger is at
//   x(τ) = c + ((1 − τ²) a + 2τ J a) / (1 + τ²).
// Every quantity below, multiplied by 1 + τ² > 0, is a quadratic in τ with exact coefficients:
//  - vertex u, b = c − u:  (1 + τ²)(|x − u|² − r²) = A τ² + B τ + C with
//      A = |b|² + |a|² − r² − 2 b·a,  B = 4 b·Ja,  C = |b|² + |a|² − r² + 2 b·a = |f − u|² − r²;
//  - edge [u, w], e = w − u, b = c − u, side s = ±1, κ = r|e| (κ² = r²|e|² rational, κ itself in
//    Q(√)): (1 + τ²)(s·cross(e, x − u) − κ) = A τ² + B τ + C with
//      A = s(cross(e, b) − cross(e, a)) − κ,  B = 2 s e·a,  C = s(cross(e, b) + cross(e, a)) − κ;
//  - the same edge's end slabs: (1 + τ²)(u − x)·e and (1 + τ²)(x − w)·e (rational quadratics).
// dist(x, [u, w]) >= r holds when |x − u| >= r, |x − w| >= r and either s·cross(e, x − u) >= r|e|
// (the finger is at distance >= r from the edge's line on side s) or (x − u)·e <= 0 or
// (x − w)·e >= 0 (the nearest point of the edge is an end, already at distance >= r); the three
// are tried on the whole swept range, else on its halves (recursively, depth 10), each piece
// certified by one of them (the side s taken at the piece's start). A
// quadratic g is >= 0 on [lo, hi] iff g(lo) >= 0, g(hi) >= 0 and, when A > 0 and the vertex
// −B/(2A) lies in (lo, hi), 4AC − B² >= 0. Signs of α + βκ are exact (compare α² with β²κ²).
// A finger at distance >= r from every edge throughout, starting outside P, never crosses ∂P,
// so the arc stays outside P and the disk never meets int P.
#include "disk_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagekit::two_finger::detail {
namespace {

int sign_of(const Exact& v) { return sgn(v); }

// α + β κ with κ = sqrt(K) > 0 (K fixed per use).
struct QK {
  Exact a, b;
};

int sign_qk(const QK& v, const Exact& K) {
  const int sa = sign_of(v.a), sb = sign_of(v.b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  const Exact a2 = v.a * v.a, b2K = v.b * v.b * K;
  if (a2 > b2K) return sa;
  if (a2 < b2K) return sb;
  return 0;
}

QK mul(const QK& x, const QK& y, const Exact& K) { return {x.a * y.a + x.b * y.b * K, x.a * y.b + x.b * y.a}; }
QK add(const QK& x, const QK& y) { return {x.a + y.a, x.b + y.b}; }
QK scale(const QK& x, const Exact& s) { return {x.a * s, x.b * s}; }

// A τ² + B τ + C >= 0 for every τ in [lo, hi] (exact).
bool nonneg_on(const QK& A, const QK& B, const QK& C, const Exact& lo, const Exact& hi, const Exact& K) {
  auto at = [&](const Exact& t) { return add(add(scale(A, t * t), scale(B, t)), C); };
  if (sign_qk(at(lo), K) < 0 || sign_qk(at(hi), K) < 0) return false;
  if (sign_qk(A, K) <= 0) return true;  // concave or linear: the minimum is at an end
  // g'(τ) = 2Aτ + B: the vertex lies inside (lo, hi) iff g'(lo) < 0 < g'(hi)
  const QK dlo = add(scale(A, 2 * lo), B), dhi = add(scale(A, 2 * hi), B);
  if (!(sign_qk(dlo, K) < 0 && sign_qk(dhi, K) > 0)) return true;
  const QK disc = add(scale(mul(A, C, K), Exact(4)), scale(mul(B, B, K), Exact(-1)));
  return sign_qk(disc, K) >= 0;
}

Exact cross(const ExactPoint2& p, const ExactPoint2& q) { return p.x * q.y - p.y * q.x; }
Exact dot(const ExactPoint2& p, const ExactPoint2& q) { return p.x * q.x + p.y * q.y; }
ExactPoint2 sub(const ExactPoint2& p, const ExactPoint2& q) { return {p.x - q.x, p.y - q.y}; }

}  // namespace

ExactPoint2 rotate_about(const ExactPoint2& c, const Point2& f, const Exact& t) {
  const Exact ax = Exact(f.x) - c.x, ay = Exact(f.y) - c.y;
  const Exact d = 1 + t * t, co = (1 - t * t) / d, si = 2 * t / d;
  return {c.x + co * ax - si * ay, c.y + si * ax + co * ay};
}

bool arc_clear(const Polygon& P, const Exact& r2, const ExactPoint2& c, const Point2& f, const Exact& t) {
  const Exact lo = t < 0 ? t : Exact(0), hi = t < 0 ? Exact(0) : t;
  const ExactPoint2 F(f);
  const ExactPoint2 a = sub(F, c), Ja{-a.y, a.x};
  const Exact rho2 = dot(a, a);
  const Exact zero(0);
  // every vertex of P (each is the end of two edges; checked once)
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ExactPoint2 u(P.edge_source(i));
    const ExactPoint2 b = sub(c, u);
    const Exact base = dot(b, b) + rho2 - r2, ba = dot(b, a);
    if (!nonneg_on({base - 2 * ba, zero}, {4 * dot(b, Ja), zero}, {base + 2 * ba, zero}, lo, hi, zero)) return false;
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ExactPoint2 u(P.edge_source(i)), w(P.edge_target(i));
    const ExactPoint2 e = sub(w, u), b = sub(c, u), bw = sub(c, w);
    const Exact K = r2 * dot(e, e);
    const Exact ceb = cross(e, b), cea = cross(e, a), ea = dot(e, a), be = dot(b, e), bwe = dot(bw, e), cae = cross(a, e);
    // One of the three sufficient conditions on [l, h] (side s from the sign of the line
    // distance at l); otherwise split in halves, down to 2^-10 of the swept parameter range
    // (each piece certified by one condition; this completes the test for arcs that enter an
    // edge's strip from beyond its end, e.g. a quarter turn around a corner of P).
    auto piece = [&](auto&& self, const Exact& l, const Exact& h, int depth) -> bool {
      const Exact hl = (ceb - cea) * l * l + 2 * ea * l + (ceb + cea);  // (1 + l²) cross(e, x(l) − u)
      if (const int s0 = sign_of(hl); s0 != 0) {
        const Exact s(s0);
        if (nonneg_on({s * (ceb - cea), Exact(-1)}, {2 * s * ea, zero}, {s * (ceb + cea), Exact(-1)}, l, h, K)) return true;
      }
      // (u − x)·e >= 0 throughout: (1 + τ²)(u − x)·e = −(b·e − a·e) τ² − 2 cross(a, e) τ − (b·e + a·e)
      if (nonneg_on({-(be - ea), zero}, {-2 * cae, zero}, {-(be + ea), zero}, l, h, zero)) return true;
      if (nonneg_on({bwe - ea, zero}, {2 * cae, zero}, {bwe + ea, zero}, l, h, zero)) return true;
      if (depth == 0) return false;
      const Exact m = (l + h) / 2;
      return self(self, l, m, depth - 1) && self(self, m, h, depth - 1);
    };
    if (!piece(piece, lo, hi, 10)) return false;
  }
  return true;
}

std::vector<std::pair<Point2, int>> rotation_centres(const Polygon& P, double r, const std::vector<Point2>& f, double tol,
                                                     std::size_t max_centres) {
  struct Contact {
    double fx, fy, nx, ny;
  };
  std::vector<Contact> con;
  double scale = r;
  for (const Point2& q : f) {
    scale = std::max({scale, std::fabs(q.x), std::fabs(q.y)});
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Point2 &a = P.edge_source(i), &b = P.edge_target(i);
      const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
      const double t = l2 > 0 ? std::clamp(((q.x - a.x) * ex + (q.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
      const double dx = q.x - a.x - t * ex, dy = q.y - a.y - t * ey, dd = std::hypot(dx, dy);
      if (dd > 0 && dd < r + tol) con.push_back({q.x, q.y, dx / dd, dy / dd});
    }
  }
  if (con.empty()) return {};
  // Boundary lines of the constraints: c on the normal line of a contact (zero normal speed).
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < con.size(); ++i)
    for (std::size_t j = i + 1; j < con.size(); ++j) {
      const Contact &p = con[i], &q = con[j];
      const double den = p.nx * q.ny - p.ny * q.nx;
      if (std::fabs(den) < 1e-12) continue;
      const double s = ((q.fx - p.fx) * q.ny - (q.fy - p.fy) * q.nx) / den;
      pts.emplace_back(p.fx + s * p.nx, p.fy + s * p.ny);
    }
  std::vector<std::pair<double, double>> cand = pts;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      cand.emplace_back((pts[i].first + pts[j].first) / 2, (pts[i].second + pts[j].second) / 2);
      if (pts.size() <= 24)
        for (std::size_t k = j + 1; k < pts.size(); ++k)
          cand.emplace_back((pts[i].first + pts[j].first + pts[k].first) / 3,
                            (pts[i].second + pts[j].second + pts[k].second) / 3);
    }
  double x0 = f[0].x, x1 = f[0].x, y0 = f[0].y, y1 = f[0].y;
  for (const Point2& q : f) {
    x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  }
  const double D = std::max(x1 - x0, y1 - y0) + 4 * r;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) cand.emplace_back(x0 - D + i * (x1 - x0 + 2 * D) / 40, y0 - D + j * (y1 - y0 + 2 * D) / 40);
  struct Scored {
    double score;
    double x, y;
    int w;
  };
  std::vector<Scored> best;
  for (const auto& [cx, cy] : cand) {
    if (!std::isfinite(cx) || !std::isfinite(cy)) continue;
    double speed = 0;
    for (const Point2& q : f) speed = std::max(speed, std::hypot(q.x - cx, q.y - cy));
    if (!(speed > 0)) continue;
    for (int w : {1, -1}) {
      double m = std::numeric_limits<double>::infinity();
      for (const Contact& k : con) m = std::min(m, w * ((k.fx - cx) * k.ny - (k.fy - cy) * k.nx));
      if (m / speed > 1e-9) best.push_back({m / speed, cx, cy, w});
    }
  }
  std::sort(best.begin(), best.end(), [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<std::pair<Point2, int>> out;
  for (const Scored& s : best) {
    bool dup = false;
    for (const auto& [p, w] : out) dup = dup || (w == s.w && std::hypot(p.x - s.x, p.y - s.y) < 1e-3 * D);
    if (dup) continue;
    out.push_back({Point2{s.x, s.y}, s.w});
    if (out.size() == max_centres) break;
  }
  return out;
}

}  // namespace cagekit::two_finger::detail
