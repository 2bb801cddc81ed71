// SPDX-License-Identifier: GPL-3.0-or-later
// Shapes and double-precision outline helpers shared by the caging-set tests (display-level
// geometry for comparing face outlines; verdicts are never taken from these).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/three_finger/caging_set.hpp"

namespace cagekit::three_finger::test_util {

/// A star with n vertices alternating between radii r1 and r2, snapped to multiples of 1/64.
inline std::vector<Point2> star(int n, double r1, double r2) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n, r = i % 2 ? r2 : r1;
    v.push_back({std::round(r * std::cos(t) * 64) / 64, std::round(r * std::sin(t) * 64) / 64});
  }
  return v;
}

/// Winding-free crossing test against a closed polyline.
inline bool in_outline(const std::vector<Point2>& o, const Point2& p) {
  bool in = false;
  for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++)
    if ((o[i].y > p.y) != (o[j].y > p.y) &&
        p.x < (o[j].x - o[i].x) * (p.y - o[i].y) / (o[j].y - o[i].y) + o[i].x)
      in = !in;
  return in;
}

/// Distance from p to a closed polyline.
inline double outline_dist(const std::vector<Point2>& o, const Point2& p) {
  double best = INFINITY;
  for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) {
    const double dx = o[i].x - o[j].x, dy = o[i].y - o[j].y, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p.x - o[j].x) * dx + (p.y - o[j].y) * dy) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - o[j].x - t * dx, p.y - o[j].y - t * dy));
  }
  return best;
}

/// Area enclosed by a closed polyline.
inline double outline_area(const std::vector<Point2>& o) {
  double a = 0;
  for (std::size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) a += o[j].x * o[i].y - o[i].x * o[j].y;
  return std::fabs(a) / 2;
}

/// The face of `s` at a point z of another arrangement: the bounded face of least outline area
/// whose outer outline contains z (faces in holes have smaller outlines than the faces around
/// them), or null outside every bounded outline; `near` when z is within `tol` of an outline
/// (the polylines cannot place it then).
struct FaceAt {
  const CagingFace* face = nullptr;
  bool near = false;
};
inline FaceAt face_at(const CagingSet& s, const Point2& z, double tol) {
  FaceAt out;
  double best_area = INFINITY;
  for (const CagingFace& f : s.faces) {
    if (!f.bounded || f.outline.size() < 3) continue;
    if (outline_dist(f.outline, z) < tol) out.near = true;
    if (!in_outline(f.outline, z)) continue;
    const double ar = outline_area(f.outline);
    if (ar < best_area) best_area = ar, out.face = &f;
  }
  return out;
}

/// The labels of `fine` (an arrangement with more arcs) carried over to `coarse`: at every exact
/// interior point of a face of `fine` outside P, the face of `coarse` there (face_at) must have
/// the same label; a point outside every bounded outline of `coarse` lies in its unbounded face
/// (caging exactly when the base pair cages alone). Points within `tol` of an outline are
/// skipped (the polylines cannot place them). Returns {checked, skipped}.
struct LabelTransfer {
  std::size_t checked = 0, skipped = 0;
};
inline LabelTransfer expect_same_labels(const CagingSet& fine, const CagingSet& coarse, double tol) {
  LabelTransfer out;
  for (const CagingFace& f0 : fine.faces) {
    if (f0.inside_polygon || !f0.has_interior_point) continue;
    const Point2 z = f0.interior_point;
    const FaceAt at = face_at(coarse, z, tol);
    if (at.near) {
      ++out.skipped;
      continue;
    }
    ++out.checked;
    const CagingFace* f = at.face;
    if (f) EXPECT_FALSE(f->inside_polygon) << "face point (" << z.x << ", " << z.y << ") is inside P";
    const PlacementVerdict got = f ? (f->inside_polygon ? PlacementVerdict::undecided : f->label)
                                   : (coarse.base_pair_cages ? PlacementVerdict::caging : PlacementVerdict::non_caging);
    EXPECT_EQ(got, f0.label) << "face point (" << z.x << ", " << z.y << ")";
  }
  return out;
}

}  // namespace cagekit::three_finger::test_util
