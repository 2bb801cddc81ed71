// SPDX-License-Identifier: GPL-3.0-or-later
// Escaping by pure translation (thesis 7.3); see include/cagekit/convex/translation.hpp.
#include "cagekit/convex/translation.hpp"

#include "cagekit/geometry/errors.hpp"

namespace cagekit::convex {
namespace {

using Pts = std::vector<ExactPoint2>;

Exact orient(const ExactPoint2& a, const ExactPoint2& b, const ExactPoint2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Clip a convex CCW polygon by the closed half-plane left of the directed line a -> b.
Pts clip(const Pts& poly, const ExactPoint2& a, const ExactPoint2& b) {
  Pts out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExactPoint2& p = poly[i];
    const ExactPoint2& q = poly[(i + 1) % n];
    const Exact sp = orient(a, b, p), sq = orient(a, b, q);
    if (sgn(sp) >= 0) out.push_back(p);
    if ((sgn(sp) > 0 && sgn(sq) < 0) || (sgn(sp) < 0 && sgn(sq) > 0)) {
      const Exact lam = sp / (sp - sq);
      out.push_back({Exact(p.x + lam * (q.x - p.x)), Exact(p.y + lam * (q.y - p.y))});
    }
  }
  return out;
}

// A point of int(A) ∩ int(B) for convex CCW polygons, if the intersection has interior.
bool interior_point(const Pts& A, const Pts& B, ExactPoint2& out) {
  Pts I = A;
  for (std::size_t j = 0; j < B.size() && !I.empty(); ++j) I = clip(I, B[j], B[(j + 1) % B.size()]);
  if (I.size() < 3) return false;
  Exact area2 = 0;
  for (std::size_t i = 0; i < I.size(); ++i) area2 += orient(I[0], I[i], I[(i + 1) % I.size()]);
  if (sgn(area2) <= 0) return false;
  // The vertex centroid of a convex polygon with interior is an interior point.
  Exact sx = 0, sy = 0;
  for (const auto& p : I) sx += p.x, sy += p.y;
  out = {Exact(sx / static_cast<long>(I.size())), Exact(sy / static_cast<long>(I.size()))};
  return true;
}

bool strictly_inside(const Pts& W, const ExactPoint2& p) {
  for (std::size_t j = 0; j < W.size(); ++j)
    if (sgn(orient(W[j], W[(j + 1) % W.size()], p)) <= 0) return false;
  return true;
}

}  // namespace

bool escapes_by_translation(const Polygon& polygon, const ExactPlacement& q,
                            const std::vector<ExactPoint2>& fingers) {
  if (!polygon.is_convex())
    throw InputError(InputErrorCode::bad_parameter, "escapes_by_translation: polygon not convex");
  Pts W;
  for (const auto& v : polygon.vertices()) W.push_back(q.apply(v));
  std::vector<Pts> obstacles;
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    if (strictly_inside(W, fingers[i]))
      throw InputError(InputErrorCode::bad_finger, "finger " + std::to_string(i) + " is inside the polygon",
                       static_cast<long>(i));
    Pts O;  // f - W: a point reflection, so still CCW
    for (const auto& w : W) O.push_back({Exact(fingers[i].x - w.x), Exact(fingers[i].y - w.y)});
    obstacles.push_back(std::move(O));
  }
  // With three convex obstacles the union has a hole iff they overlap pairwise and not all
  // three at once (nerve theorem), and 0 lies in that hole iff the triangle through one point
  // of each pairwise overlap (a loop inside the union) winds around it. More fingers would
  // need longer cycles of the nerve; they are refused with InputError(unsupported) below.
  const std::size_t k = obstacles.size();
  if (k < 3) return true;
  if (k > 3)
    throw InputError(InputErrorCode::unsupported,
                     "escapes_by_translation: more than three fingers (only the three-finger nerve test is implemented)");
  const ExactPoint2 zero{Exact(0), Exact(0)};
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b) {
      ExactPoint2 pab;
      if (!interior_point(obstacles[a], obstacles[b], pab)) continue;
      for (std::size_t c = b + 1; c < k; ++c) {
        ExactPoint2 pbc, pca;
        if (!interior_point(obstacles[b], obstacles[c], pbc)) continue;
        if (!interior_point(obstacles[c], obstacles[a], pca)) continue;
        const int s1 = sgn(orient(pab, pbc, zero)), s2 = sgn(orient(pbc, pca, zero)),
                  s3 = sgn(orient(pca, pab, zero));
        if (s1 != 0 && s1 == s2 && s2 == s3) return false;  // 0 enclosed: trapped
      }
    }
  return true;
}

bool blocks_translation(const Polygon& polygon, const ExactPlacement& q, const Exact& d,
                        const ExactPoint2& c) {
  Exact dd = d;
  dd.canonicalize();
  return !escapes_by_translation(polygon, q, {{Exact(0), Exact(0)}, {dd, Exact(0)}, c});
}

}  // namespace cagekit::convex
