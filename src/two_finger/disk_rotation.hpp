// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: rotational lift-off of a disk-finger hand touching P (two_finger/disk_fingers.hpp;
// proof in docs/two-finger.md, "Lifting the hand off ∂P_r by a rotation"). When the contact
// normals of a touching hand positively span the plane no translation moves every finger away
// from P, but a rotation about a suitable centre c may: to first order finger i with contact
// normal n_i separates iff ω · cross(f_i − c, n_i) > 0 (n_i · J(f_i − c) ω with J the quarter
// turn), a strict linear inequality in c. The centre is a heuristic (doubles); the certificate is
// exact: every point of every finger's swept arc keeps distance >= r from P (arc_clear).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::two_finger::detail {

/// The rotation about c by the angle φ with tan(φ/2) = t (rational, so cos φ = (1 − t²)/(1 + t²)
/// and sin φ = 2t/(1 + t²) are rational): t > 0 counter-clockwise.
ExactPoint2 rotate_about(const ExactPoint2& c, const Point2& f, const Exact& t);

/// Exact: does the whole arc of f about c through the angle 2·atan(t) (|t| <= 1) keep distance
/// >= r (r² = r2) from every edge of P? f must be admissible (outside int P at distance >= r):
/// the arc then never enters P either. Sound, not complete: per edge the swept range is split
/// into halves (down to 2^-10 of it) until each piece satisfies one sufficient condition, so an
/// arc that grazes an edge's strip boundary may still be rejected (a smaller t then passes).
bool arc_clear(const Polygon& P, const Exact& r2, const ExactPoint2& c, const Point2& f, const Exact& t);

/// Candidate rotation centres (doubles, a heuristic only: arc_clear decides) with the sense
/// ω = ±1, best first: centres at which every contact (finger–edge distance below r + tol)
/// separates to first order, ranked by the worst normal speed over the largest finger speed.
/// Empty when no contact is found or no sampled centre separates every contact.
std::vector<std::pair<Point2, int>> rotation_centres(const Polygon& P, double r, const std::vector<Point2>& f, double tol,
                                                     std::size_t max_centres = 6);

}  // namespace cagekit::two_finger::detail
