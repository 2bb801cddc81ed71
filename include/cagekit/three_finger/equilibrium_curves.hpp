// SPDX-License-Identifier: GPL-3.0-or-later
// Equilibrium curves E_P(a, b) of thesis section 5.2.1 (Theorem 5.2.2): the locus of the third
// finger c over all two- and three-finger equilibrium grasps of P in which the two base fingers
// are at distance d = |ab|, with the grasp triangle placed rigidly onto (a, b).
//
// Model (docs/three-finger.md):
// - Point fingers, frictionless. A finger in the interior of edge i pushes along the inward
//   normal of edge i; a finger at a vertex may push along any direction of the cone spanned by
//   the inward normals of its two incident edges (thesis Fig. 2.2/2.3, both for convex and for
//   reflex vertices). Equilibrium: forces k_i n_i, k_i >= 0 not all 0, with zero net force and
//   torque (Thm 2.1.3: concurrent lines of action + angle condition; parallel lines of action
//   are the limit case "meeting at infinity").
// - Both sides of the line ab. The thesis orders (a, b, c) counterclockwise; a caller may give
//   any third point, so every ordered assignment of features to (a, b, c) is enumerated. A
//   point c to the right of ab is a counterclockwise arrangement (b, a, c), i.e. the thesis's
//   set for the swapped base — equivalently the mirror image of the scene.
// - Isolated points (thesis case 2(d): a base finger and the third finger both at vertices)
//   are not curves; the thesis discards them from the arrangement, and so do we.
// - Two-finger equilibria of the base fingers alone do not depend on c and induce no curve.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/three_finger/quadratic_number.hpp"

namespace cagekit::three_finger {

/// Which finger: the base fingers a, b (placed at the given points) and the third finger c.
enum class Finger { a, b, c };

/// The feature of P a finger touches in the inducing grasp. `none`: the finger is free (the
/// uninvolved base finger of a two-finger equilibrium, case 1 of section 5.2.1).
struct Feature {
  enum class Kind { none, vertex, edge };
  Kind kind = Kind::none;
  long index = -1;  // vertex i, or edge i = (vertex i, vertex i+1); indices of the normalized P
  static Feature free() { return {}; }
  static Feature vertex(std::size_t i) { return {Kind::vertex, static_cast<long>(i)}; }
  static Feature edge(std::size_t i) { return {Kind::edge, static_cast<long>(i)}; }
  friend bool operator==(const Feature& x, const Feature& y) {
    return x.kind == y.kind && x.index == y.index;
  }
};

/// The grasp families of section 5.2.1, named after the thesis's case list.
enum class GraspType {
  two_finger_edge_vertex,     // 1(a): circular arc centred at the involved base finger
  two_finger_vertex_vertex,   // 1(b): circular arc
  two_finger_parallel_edges,  // 1(c): circular arc
  base_at_vertex,             // 2(a): line segment
  third_at_vertex,            // 2(b): limacon of Pascal; segment if the base edges are parallel
  three_edges,                // 2(c): circular arc; segment if the edges are parallel
};
const char* to_string(GraspType t);

enum class CurveType { circular_arc, segment, limacon };
const char* to_string(CurveType t);

/// A circle with rational centre and squared radius.
struct CircleSupport {
  ExactPoint2 center;
  Exact radius2;
};

/// Limacon of Pascal: the conchoid, with constant k, of the circle (O, l) with respect to the
/// pole s on that circle. With X = x - s its implicit equation is
///   (|X|^2 - 2 (O - s).X)^2 = k^2 |X|^2,
/// the thesis's (x^2 + y^2 - 2 l x)^2 = k^2 (x^2 + y^2) in the frame with the pole at the
/// origin and O on the positive x-axis. All data are rational (section 5.2.1, Fig. 5.6).
struct LimaconSupport {
  ExactPoint2 pole;           // s
  ExactPoint2 circle_center;  // O; the circle passes through a, b and the pole
  Exact circle_radius2;       // l^2
  Exact k2;                   // k^2 = squared distance from the vertex to the base edges' apex
};

/// A segment with end points in one field Q(sqrt D).
struct SegmentSupport {
  QPoint source, target;
};

/// How a family of grasps is traced. `direction`: the parameter is the polar angle of
/// v = q - p (base finger b minus base finger a, in the frame of P) on the circle |v| = d.
/// `slide`: the parameter is an affine position lambda along an edge (see `slide_meaning`).
enum class ParameterKind { direction, slide };

/// An end point of a direction interval, exactly: the root of f(v) = c0 + c.v on the circle
/// |v|^2 = d^2, namely v = (-c0 c +- sqrt(d^2 |c|^2 - c0^2) Jc) / |c|^2 (J: quarter turn).
struct DirectionRoot {
  Exact c0, cx, cy;
  int branch = 0;  // +1 / -1: the sign in front of the square root
  double angle = 0;  // polar angle of v in [0, 2 pi) (drawing only)
};

struct ParameterInterval {
  ParameterKind kind = ParameterKind::direction;
  // direction: [angle_lo, angle_hi] with angle_hi > angle_lo (may exceed 2 pi when wrapping).
  double lo = 0, hi = 0;
  bool full_circle = false;              // direction only: the whole circle, no end points
  std::optional<DirectionRoot> lo_root;  // direction end points, exact
  std::optional<DirectionRoot> hi_root;
  std::optional<QuadNum> lo_exact;  // slide end points, exact
  std::optional<QuadNum> hi_exact;
  std::string slide_meaning;        // slide only: what lambda measures
};

/// One grasp of the family, in the frame of P (double, for drawing and tests).
struct GraspSample {
  Point2 p, q, r;  // contacts of fingers a, b, c (a free finger is somewhere valid in F)
  Point2 c;        // image of r when (p, q) is placed onto (a, b)
};

/// One equilibrium curve of E_P(a, b): a connected piece of one grasp family.
struct EquilibriumCurve {
  CurveType type = CurveType::circular_arc;
  GraspType grasp = GraspType::two_finger_edge_vertex;
  Feature feature_a, feature_b, feature_c;  // inducing features (thesis: "a single set of two
                                            // or three features")
  std::optional<CircleSupport> circle;      // circular arcs
  std::optional<LimaconSupport> limacon;    // limacons
  std::optional<SegmentSupport> segment;    // segments (exact end points)
  ParameterInterval parameter;
  /// Exactness of the parameter interval. true: end points are exact roots and the interval is
  /// exactly the set of parameters giving an equilibrium grasp in F.
  bool interval_exact = true;

  /// The grasp at parameter t in [parameter.lo, parameter.hi] (double).
  GraspSample at(double t) const;
  /// A polyline through the curve with chordal error about `tolerance` (drawing only).
  std::vector<Point2> polyline(double tolerance) const;

  // Evaluation of the family (set by the enumeration).
  std::function<std::optional<GraspSample>(double)> evaluate;

  /// Direction families: the EXACT position of the third finger c = a + M(r - p) for a
  /// direction v = q - p with |v|^2 = d^2 and coordinates in one field Q(sqrt D) (then c is in
  /// Q(sqrt D)^2 too: M is affine in v and r - p is affine in v). Set by the enumeration; empty
  /// for slide families (their end points are `segment`).
  std::function<QPoint(const QPoint& v)> place_exact;
  /// d^2 = |ab|^2 (exact), the radius^2 of the direction circle.
  Exact base_distance2{0};
  /// The exact image c(lo) (hi = false) or c(hi) of an end point of a direction interval, in
  /// Q(sqrt disc)^2 (disc of that DirectionRoot). nullopt for full circles, slide families and
  /// curves without place_exact.
  std::optional<QPoint> end_point(bool hi) const;
};

/// The exact direction v = (-c0 c +- sqrt(d^2 |c|^2 - c0^2) Jc) / |c|^2 of a DirectionRoot on
/// the circle |v|^2 = d2, in Q(sqrt(d2 |c|^2 - c0^2))^2.
QPoint direction_vector(const DirectionRoot& root, const Exact& d2);

struct EquilibriumCurveOptions {
  /// Two end points of one curve closer than this (radians of the direction parameter) but
  /// not exactly equal make the computation throw InputError(unsupported): their order is
  /// decided in double precision (docs/three-finger.md).
  double min_root_separation = 1e-9;
};

/// Counts of what the enumeration found besides curves.
struct EquilibriumCurveStats {
  std::size_t families_examined = 0;
  std::size_t isolated_point_families_skipped = 0;  // loci that degenerate to one point
  /// The base fingers alone can form a two-finger equilibrium at distance d (d equals a
  /// vertex-vertex distance, an altitude or the width of two parallel edges whose force cones
  /// allow it). Then every c is part of an equilibrium grasp, a degenerate shape for the
  /// arrangement of section 5.3: d is a critical distance of two-finger caging (chapter 3).
  bool base_pair_equilibrium = false;
};

/// All equilibrium curves E_P(a, b) (thesis section 5.2.1, Theorem 5.2.2).
///
/// Preconditions: a, b in F (not in int P), a != b. Throws InputError(bad_finger) otherwise.
/// Degeneracies the thesis assumes away are handled: two vertices at distance exactly d give
/// base_at_vertex families with both base fingers at vertices (exact, rational). Distinct curve
/// end points closer than options.min_root_separation throw InputError(unsupported) naming the
/// family (their order is decided in double precision). Complexity: O(n^3) families (each of the
/// O(n^2) two-finger pairs scans all n edges for the free finger's interval).
std::vector<EquilibriumCurve> equilibrium_curves(const Polygon& P, const Point2& a,
                                                 const Point2& b,
                                                 const EquilibriumCurveOptions& options = {},
                                                 EquilibriumCurveStats* stats = nullptr);

}  // namespace cagekit::three_finger
