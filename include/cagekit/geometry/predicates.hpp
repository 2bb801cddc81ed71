// SPDX-License-Identifier: GPL-3.0-or-later
// Exact geometric predicates on input points (docs/numeric-model.md).
//
// Each predicate returns a sign (-1, 0, +1) that is exact for the rational values of its
// double arguments. Cheap floating-point filters answer when their error bound proves the
// sign; otherwise GMP rationals decide. "Distances are compared, not computed."
#pragma once

#include <vector>

#include "cagekit/geometry/kernel.hpp"

namespace cagekit {

/// Sign of cross(b - a, c - a): +1 left turn, -1 right turn, 0 collinear. Exact.
int orientation(const Point2& a, const Point2& b, const Point2& c);

/// Exact squared Euclidean distance.
Exact squared_distance(const Point2& p, const Point2& q);

/// Exact squared distance from p to the closed segment [a, b] (a == b allowed).
Exact squared_distance_point_segment(const Point2& p, const Point2& a, const Point2& b);

/// sign(dist(p, [a,b])^2 - d2). Exact, filtered.
int compare_squared_distance_point_segment(const Point2& p, const Point2& a, const Point2& b,
                                           const Exact& d2);

/// Do the closed segments [a,b] and [c,d] share a point? Exact.
bool segments_intersect(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

/// Is p on the closed segment [a,b]? Exact.
bool on_segment(const Point2& p, const Point2& a, const Point2& b);

/// Exact squared distance between closed segments [a,b] and [c,d] (0 if they meet).
Exact squared_distance_segment_segment(const Point2& a, const Point2& b, const Point2& c,
                                       const Point2& d);

/// The convex hull of `points`, counterclockwise, by Andrew's monotone chain with the exact
/// orientation predicate: duplicates and collinear points on the hull's edges are dropped.
/// Fewer than 3 points in the result: the points are collinear (or fewer than 3 distinct).
std::vector<Point2> convex_hull(std::vector<Point2> points);

}  // namespace cagekit
