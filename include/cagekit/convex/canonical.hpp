// SPDX-License-Identifier: GPL-3.0-or-later
// The canonical arrangement space of a convex polygon with two base fingers
// (thesis chapter 6, sections 6.1 and 6.3; model and exactness in docs/convex.md).
//
// Setting: P convex, base fingers b1 = (0, 0) and b2 = (d, 0). For an orientation alpha,
// P rotated by alpha has a *base diameter* (longest horizontal chord) and base line(s). Where
// the base diameter exceeds d, the *canonical placement* P[alpha] is the translate of the
// rotated P whose horizontal chord [b1, b2] lies below the lower base line (so the lower base
// line is above the x-axis and the extensions of the touched edges meet below it). The
// touched edges e1 (at b1) and e2 (at b2) are piecewise constant in alpha; they change at
// exact events where a base finger reaches a vertex. Critical angles (base diameter = d)
// bound the orientations where P[alpha] exists.
//
// Orientations are t = tan(alpha/2) (orientation.hpp): rotations are rational in t and every
// event is a root of a quadratic in t with rational coefficients, isolated and compared
// exactly. Between consecutive events everything combinatorial (defined or not, e1, e2, the
// upper chain, triangular edges) is constant and is decided exactly at a rational sample t.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cagekit/convex/orientation.hpp"
#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::convex {

/// A feature of P: an edge (edge i runs from vertex i to vertex i+1) or a vertex.
struct Feature {
  enum class Kind { edge, vertex } kind = Kind::edge;
  std::size_t index = 0;
  friend bool operator==(const Feature& a, const Feature& b) {
    return a.kind == b.kind && a.index == b.index;
  }
};
std::string to_string(const Feature& f);  // "edge 3" / "vertex 4"

/// A rigid placement with exact rational rotation: world(p) = R p + translation, where
/// R = [[cos, -sin], [sin, cos]] and cos^2 + sin^2 = 1 (not checked by consumers).
struct ExactPlacement {
  Exact cos = 1, sin = 0;
  ExactPoint2 translation{Exact(0), Exact(0)};
  ExactPoint2 apply(const Point2& p) const;
  static ExactPlacement rotation(const Orientation& o);
};

/// The base diameter of P rotated by an orientation (section 6.1): the length of the longest
/// horizontal chord and the heights of the lower and upper base lines, measured in the frame
/// of R(alpha) P (not translated). Exact. O(n^2).
struct BaseDiameter {
  Exact length;
  Exact lower_y, upper_y;  // equal unless two parallel edges carry a family of base lines
};
BaseDiameter base_diameter(const Polygon& polygon, const Orientation& o);

/// The canonical placement P[alpha] (section 6.1, 6.3.1).
struct CanonicalPlacement {
  Orientation orientation;
  ExactPlacement placement;            // P[alpha] = placement(P)
  std::vector<ExactPoint2> vertices;   // world vertices of P[alpha], CCW
  Feature touched1, touched2;          // features of P touched by b1 = (0,0) and b2 = (d,0)
  Exact base_diameter;
  Exact lower_base_y, upper_base_y;    // world heights of the base lines (>= 0; > 0 unless critical)
};

/// P[alpha] for a rational orientation, or nullopt where the base diameter is < d. At a
/// critical orientation (base diameter exactly d) the single placement is returned.
/// Requires P convex (InputError bad_parameter otherwise) and d > 0. Throws
/// InputError(unsupported) at an orientation where a horizontal bottom edge of length >= d
/// carries both fingers (a one-parameter family of placements). O(n^2) exact operations.
std::optional<CanonicalPlacement> canonical_placement(const Polygon& polygon, const Exact& d,
                                                      const Orientation& o);

/// Is the triple of edges (i, j, k) triangular (section 6.1): do their supporting lines form
/// a triangle that encloses P? For convex P this holds iff the edge directions positively
/// span the plane. Exact.
bool is_triangular(const Polygon& polygon, std::size_t i, std::size_t j, std::size_t k);

/// What happens at an event orientation (several may coincide).
enum class EventKind {
  critical,         // base diameter = d: P[alpha] starts or stops being defined
  b1_vertex,        // b1 passes a vertex: e1 changes
  b2_vertex,        // b2 passes a vertex: e2 changes
  edge_vertical,    // an edge turns vertical: the upper chain (and the patches) change
};
const char* to_string(EventKind k);

struct CanonicalEvent {
  OrientationRoot angle;             // exact
  std::vector<EventKind> kinds;
  std::vector<std::string> causes;   // the generating conditions, e.g. "chord vertex 3 - edge 7 = d"
  long vertex_b1 = -1, vertex_b2 = -1;  // the vertex reached, for b1_vertex / b2_vertex
};

/// An open interval of orientations between two consecutive events (cyclically; the last
/// interval wraps through alpha = pi unless that is an event).
struct CanonicalInterval {
  std::size_t from_event = 0, to_event = 0;
  Exact sample_t;                    // a rational orientation inside (decides everything)
  bool defined = false;              // base diameter > d
  std::size_t e1 = 0, e2 = 0;        // touched edges (when defined)
  std::vector<std::size_t> upper_edges;       // edges on the upper chain of R(alpha) P, CCW
  std::vector<std::size_t> triangular_edges;  // upper edges e with (e1, e2, e) triangular, CCW
};

/// A surface patch s̄(e1, e2, e) of 𝒫 (section 6.3.2): the trace of the upper edge e of
/// P[alpha] while the base fingers touch e1, e2; over a maximal run of intervals.
struct SurfacePatch {
  std::size_t e1 = 0, e2 = 0, e = 0;
  std::size_t first_interval = 0, interval_count = 0;  // cyclic run of intervals
  bool triangular = false;
};

/// A piece of a triangular border (section 6.3.3) over one interval: the locus x(alpha) of a
/// vertex of P[alpha] that bounds the triangular part of the upper chain on the left or right.
struct BorderPiece {
  std::size_t interval = 0;
  bool left = false;
  std::size_t vertex = 0;
};

struct CanonicalOptions {
  /// Check the general-position assumptions of section 6.1 that the algorithms rely on and
  /// throw InputError(unsupported) naming the degeneracy (two vertices at distance exactly d,
  /// a vertex at distance exactly d from an edge). Turning this off is for experiments only.
  bool check_general_position = true;
};

/// The canonical arrangement space of (P, d): events, intervals, patches, borders.
/// Construction: O(n^2) candidate event quadratics, sorted exactly; O(n^2) per interval.
class CanonicalSpace {
 public:
  /// Throws InputError: bad_parameter (P not convex, d not finite and > 0), unsupported
  /// (general-position violations, see CanonicalOptions).
  CanonicalSpace(const Polygon& polygon, double d, const CanonicalOptions& options = {});

  const Polygon& polygon() const { return polygon_; }
  const Exact& distance() const { return d_; }
  double distance_double() const { return d_double_; }

  const std::vector<CanonicalEvent>& events() const { return events_; }
  const std::vector<CanonicalInterval>& intervals() const { return intervals_; }
  /// The events with kind `critical`, in increasing t.
  std::vector<OrientationRoot> critical_angles() const;

  /// The interval containing a rational orientation, or nullopt if it is exactly an event.
  std::optional<std::size_t> interval_of(const Orientation& o) const;

  std::vector<SurfacePatch> patches() const;
  std::vector<BorderPiece> triangular_borders() const;

 private:
  Polygon polygon_;
  Exact d_;
  double d_double_;
  std::vector<CanonicalEvent> events_;
  std::vector<CanonicalInterval> intervals_;
};

/// Vertical enclosure (section 6.3.1) of an arrangement: P at `q`, base fingers b1 = (0,0),
/// b2 = (d,0), third finger c. Holds when the vertically adjacent half-planes h_b1, h_b2,
/// h_c bound a triangle (which then contains P[q]), c is vertically above P[q], and P[q]
/// (open) meets all three edges of the triangle b1 b2 c. Lemma 6.3.1: every caging
/// arrangement vertically encloses P[q]. Where a vertical line meets P[q] at a vertex, either
/// adjacent edge may serve as the vertically adjacent feature (the thesis allows any); the
/// test succeeds if some choice bounds a triangle. Exact.
struct EnclosureReport {
  bool encloses = false;
  bool triangle = false;           // some choice of h_b1, h_b2, h_c bounds a triangle
  bool c_vertically_above = false; // the vertical line at c meets P[q] and c is on or above it
  bool meets_b1b2 = false, meets_b2c = false, meets_cb1 = false;
};
EnclosureReport vertical_enclosure(const Polygon& polygon, const ExactPlacement& q, const Exact& d,
                                   const ExactPoint2& c);

/// Does p lie on a vertical edge of P[q] (end points included)? Such an edge is perpendicular to
/// the base line, outside the general position of section 6.1: the vertically adjacent feature
/// of a finger on it is not defined, and Lemma 6.3.1's test would wrongly call a cage with a
/// base finger there non-enclosing (e.g. the triangle (0,0), (20,0), (0,15) with fingers
/// (0, 7.5), (10, 7.5), (3.75, 0)). Callers refuse such placements (`unsupported`). Exact.
bool on_vertical_edge(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& p);

/// Exact upper base line height (world y) of P[q] (Lemma 6.2.8: C(q) lies above it).
Exact upper_base_line(const Polygon& polygon, const ExactPlacement& q);
/// Is c vertically above P[q] (Lemma 6.2.9): the vertical line through c meets the closure
/// of P[q] and c lies on or above its upper boundary there. Exact.
bool vertically_above(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& c);
/// Does the closed segment [a, b] meet the interior of P[q]? Exact.
bool segment_meets_interior(const Polygon& polygon, const ExactPlacement& q, const ExactPoint2& a,
                            const ExactPoint2& b);

}  // namespace cagekit::convex
