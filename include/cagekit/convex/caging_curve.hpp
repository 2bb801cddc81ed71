// SPDX-License-Identifier: GPL-3.0-or-later
// Caging sets of a convex polygon with three point fingers (thesis chapters 6-7, section 8.4):
// the exact membership c ∈ C(α) and c ∈ C(q), and the caging curve K(α) / caging set C(q)
// traced from that membership for drawing and reports (docs/convex.md).
//
// Method (docs/convex.md, "The caging set"): Corollary 7.4.3 / Lemma 7.4.2 say that an
// enclosing canonical arrangement (c, α) cages iff it sees no non-caging wall along the
// θ-axis of canonical arrangement space, the surface patches of 𝒫 (the upper part of
// P[θ]) being the obstacles. For a FIXED third finger c = (x, y) the visibility is a
// one-dimensional question on the θ-line through (c, α): walk from α in both directions
// while c stays outside int P[θ]; the walk is blocked (good) where c enters P[θ]; it meets a
// non-caging arrangement (bad) where
//   - c is outside P[θ] but not enclosing (the edge below c is not triangular with the
//     touched edges, or c is not vertically above P[θ]): the triangular-border walls of 7.4
//     and Lemma 6.3.1;
//   - P[θ] stops existing (a critical angle, section 6.3.3: the triangular borders close
//     there);
//   - c is vertically above the canonical arrangement (c_e, θ) of a two-finger equilibrium
//     grasp (Lemma 6.3.6 + Lemma 6.2.10: the two-finger equilibrium walls).
// c ∈ C(α) iff both directions are blocked before any wall (Lemma 7.4.2). Along one θ-line
// every condition is the sign of a polynomial in t = tan(θ/2) of degree ≤ 6 with rational
// coefficients (vertex x-coordinates: degree 4; c against an edge: degree 6; c on an
// equilibrium circle: degree 2), so the walk isolates their real roots exactly (Sturm
// sequences over GMP rationals), orders them exactly (refinement + gcd for equal roots) and
// decides every cell between roots at a rational sample. Floating-point interval filters answer
// only where their enclosure proves the sign (docs/numeric-model.md), otherwise the exact
// computation runs: no rounded number decides.
//
// This is an exact simpler algorithm than the thesis's divide-and-conquer envelope (7.5),
// justified by the same lemmas: it decides one placement of the third finger exactly; the
// walk follows the edge of P[θ] below c and isolates only the roots of its three polynomials
// (the edge and its two end vertices) at a time, plus the O(n) equilibrium circles at c's x. K(α) itself is
// then traced (drawing/reports only, doubles) by bisection in y of the exact membership at
// sampled x (Lemma 6.2.10 makes every column of C(α) an interval above P[α]).
//
// `exact_caging_curve` computes K(α) as exact pieces instead (docs/convex.md, "Exact caging
// curve"): the column formula K(x) = min over directions and walls i of max(h_i, M(θ_i)) (M the
// running maximum of the upper chain of P[θ] over x) evaluated exactly at rational x names the
// algebraic curve K lies on (vertex trajectory, three-finger equilibrium envelope, two-finger
// equilibrium circle, edge of P at an event / critical angle, or ∂P[α]: empty column); break
// points between differently named columns are isolated exactly (resultants for crossings,
// structural candidates for jumps). The piece sequence is certified (docs/convex.md, "Certified
// piece sequence"): between two exact columns, all candidate terms of their unpruned walks, the
// structural points where the walk can change and the crossings of the named arcs with every
// candidate curve prove K to be one arc or to have exactly one break; otherwise exact columns
// split the gap. `exact_caging_curve(q)` also returns C(q) for any placement q as exact x-cells
// (Theorem 6.3.4: the vertical-enclosure clip of C(q')).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "cagekit/convex/canonical.hpp"
#include "cagekit/convex/equilibrium.hpp"
#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::convex {

/// The exact verdict of one arrangement. `boundary`: the decisive events of the walk coincide
/// exactly (c on K(α), on ∂P, at an event orientation): a critical arrangement, not guessed.
enum class CageVerdict { caging, non_caging, boundary };
const char* to_string(CageVerdict v);

/// What ended the walk in one θ-direction.
struct WalkEnd {
  bool blocked = false;   // c entered int P[θ] before any non-caging wall: this side is closed
  std::string witness;    // e.g. "blocked by edge 3", "triangular border", "critical angle",
                          // "two-finger equilibrium wall b1: vertex 2 - edge 5"
  double alpha = 0;       // orientation where it ended (display only)
};

struct CanonicalDecision {
  CageVerdict verdict = CageVerdict::non_caging;
  std::string reason;     // "not enclosing at alpha", or both walk ends
  WalkEnd increasing, decreasing;  // the two walks (when the arrangement is enclosing)
};

/// One sampled column of the caging set (drawing/reports only).
struct CagingColumn {
  double x = 0;
  double bottom = 0;      // ∂P[q] (the upper chain) at x
  double top = 0;         // K at x (bisection of the exact membership), == bottom if empty
  std::string witness;    // the wall seen just above `top` (the feature inducing K there)
};

/// A maximal run of non-empty columns with the same inducing witness (a "piece" of K as far as
/// the sampling can tell; its ends are only bracketed by the neighbouring samples).
struct CagingCurvePiece {
  std::size_t first_column = 0, column_count = 0;
  std::string witness;
};

/// K and C for one placement q: sampled, for drawing and reports. Exact: `decide`.
struct ConvexCagingSet {
  ExactPlacement placement;          // q, in the thesis frame (b1 = (0,0), b2 = (d,0))
  Exact d;
  bool swapped = false;              // caging_set(P, a, b): base fingers renamed (section 6.1)
  bool canonical = false;            // q is its own canonical placement
  std::vector<CagingColumn> columns; // increasing x (x-monotone, Theorem 6.2.11)
  std::vector<CagingCurvePiece> pieces;
  std::vector<std::vector<Point2>> regions;  // closed polylines of C(q) (thesis frame)
  std::vector<std::vector<Point2>> curve;    // polylines of K(q) (thesis frame)
  std::vector<Point2> polygon;               // P[q] vertices (thesis frame, doubles)
  double area = 0;                   // trapezoid rule over the columns (reports only)
  std::size_t decisions = 0;         // exact membership decisions used
  /// caging_set(P, a, b) only: caller frame = R(frame) thesis + frame_origin (before the
  /// renaming `swapped`, which maps thesis p to (d - p.x, -p.y)); `regions`, `curve`,
  /// `polygon` are then in the caller's frame, `columns` stay in the thesis frame.
  Exact frame_cos = 1, frame_sin = 0;
  Point2 frame_origin{0, 0};
};

struct CagingCurveOptions {
  std::size_t columns = 96;         // x samples over P[q]'s x-range
  int bisection_steps = 20;         // final width of K at a column: 4 * size(P) * 2^-steps
                                    // (each probe is one exact decision)
  EquilibriumOptions equilibria{true};  // skip antiparallel families (listed in `skipped`)
};

/// An exactly isolated real algebraic number x = xn(u) / xd(u), where u is the unique real root
/// of `poly` in the open interval (u_lo, u_hi) (or u = u_lo = u_hi exactly when `u_exact`).
/// [lo, hi] is an exact rational enclosure of x; `approx` is for display only.
struct AlgebraicX {
  std::vector<std::string> poly;   // integer coefficients of u^0, u^1, ... (decimal strings)
  Exact u_lo = 0, u_hi = 0;
  bool u_exact = false;
  std::vector<std::string> xn, xd; // integer coefficients, x = xn(u) / xd(u)
  Exact lo = 0, hi = 0;
  double approx = 0;
};

/// A break point of K(α) between two pieces (or an end of P[α]'s x-range).
struct ExactBreak {
  bool exact = false;      // false: `unsupported` — only bracketed by exact probes (bracket_*)
  std::string how;         // "x-range end", "crossing of the two pieces", "end of a parameter
                           // range", "vertical tangent", "vertex at an event angle", or why not
  AlgebraicX x;            // when exact
  Exact bracket_lo = 0, bracket_hi = 0;  // the two exactly identified probe abscissae around it
};

/// One piece of K(α): a sub-arc of one algebraic curve over [breaks[i], breaks[i+1]].
/// kind: "empty" (the column of C(α) is empty, K = ∂P[α]), "vertex_trajectory" (a vertex v(θ)
/// of P[θ], rational of degree 4 in t), "three_finger_equilibrium" (the envelope of the line of
/// an upper edge while P[θ] slides on b1, b2: the foot of the normal from the rotation centre),
/// "two_finger_equilibrium" (the circle c_e(θ) of an equilibrium grasp, Lemma 6.3.7),
/// "event_polygon_edge" (the line of an upper edge of P[θ_ev] at an event or critical angle).
/// Parametric kinds: x = px(t)/pw(t), y = py(t)/pw(t), t = tan(θ/2) (integer coefficients).
/// event_polygon_edge: the line a(τ) x + b(τ) y + c(τ) = 0 with τ = t at the event (its
/// defining quadratic in `event`), coefficients given in px, py, pw as a, b, c.
struct ExactPiece {
  std::string kind;
  std::string features;    // e.g. "vertex 3, interval 5 (e1 = 0, e2 = 2)"
  std::string wall;        // the non-caging wall whose visibility bounds C(α) here
  std::vector<std::string> px, py, pw;
  std::string event;       // event_polygon_edge: the event root (describe())
  std::vector<Point2> polyline;  // drawing only (doubles)
};

/// One vertical run of C(q) over an x-cell: between two bounding curves, named
/// "caging_curve piece i (kind)" (K(q') of the canonical placement), "boundary_of_P_q: edge j",
/// "boundary_of_P_canonical: edge j" (∂P[q']) or "enclosure_line: b_i - vertex v of P[q]" (the
/// boundary of {c : [b_i, c] meets int P[q]}, Lemma 6.3.1). Polylines for drawing only.
struct ExactRegionRun {
  std::string bottom, top;
  std::vector<Point2> bottom_polyline, top_polyline;
};
/// C(q) over the open x-interval (from, to): its runs (usually one; none: the column is empty).
/// Vertical boundary segments of C(q) lie at the cell ends where the runs change.
struct ExactRegionCell {
  AlgebraicX from, to;
  std::vector<ExactRegionRun> runs;
};

/// K(α) as an x-monotone sequence of exact pieces (docs/convex.md, "Exact caging curve").
struct ExactCagingCurve {
  bool exact = true;                // every break exact AND the piece sequence certified
  /// The piece sequence is proven complete (docs/convex.md, "Certified piece sequence"):
  /// between every two neighbouring exact columns K is shown to be one arc, or to have exactly
  /// one break, from all candidate terms of the columns' walks and their crossings / structural
  /// points. false: some gap was only sampled (`uncertified_gaps`, `uncertified_why`).
  bool sequence_certified = false;
  std::size_t certified_gaps = 0, uncertified_gaps = 0;
  std::size_t interval_gaps = 0;    // of certified_gaps: by the interval certificate of empty gaps
  std::string uncertified_why;      // the first reason a gap was not certified
  double seconds_certify = 0;       // reports only
  std::vector<ExactBreak> breaks;   // increasing; front/back: the ends of P[α]'s x-range
  std::vector<ExactPiece> pieces;   // pieces[i] lies over [breaks[i], breaks[i+1]]
  std::vector<Point2> polygon;      // P[α] (doubles, drawing)
  std::size_t column_walks = 0;     // exact column evaluations used
  double seconds_columns = 0, seconds_breaks = 0;  // where the time went (reports only)
  bool swapped = false;             // placement q given with P below the base fingers: the
                                    // fingers were renamed (thesis frame p -> (d - p.x, -p.y))
  std::string model;                // what the curve is (K of the canonical placement, ...)
  double area = 0;                  // area of C(α) from the polylines (reports only)
  /// exact_caging_curve(q) only: C(q) itself (Theorem 6.3.4) as exact x-cells whose runs are
  /// bounded by pieces of K(q'), ∂P[q], ∂P[q'] or the enclosure lines of Lemma 6.3.1.
  bool clipped = false;
  std::vector<ExactRegionCell> region;
  double region_area = 0;           // area of C(q) (doubles, reports only)
  std::vector<Point2> polygon_q;    // P[q] (doubles, drawing; `polygon` is P[q'])
  /// Floating-point interval filters (docs/numeric-model.md): decisions they settled, and
  /// the times they refused and the exact computation ran (reports and tests only).
  std::size_t filter_decided = 0, filter_fallbacks = 0;
};

struct ExactCurveOptions {
  std::size_t samples = 32;         // initial exactly identified columns over P[α]'s x-range
  int max_depth = 48;               // bisection depth in x when locating one break point
  std::size_t polyline_points = 16; // drawing points per piece (doubles)
  bool certify = true;              // certify the piece sequence (docs/convex.md); false: the
                                    // sampled search only (sequence_certified = false)
  int certify_depth = 24;           // nested subdivisions of one gap before giving up certifying
  std::size_t certify_columns = 20000;  // total exact columns before giving up certifying
  bool filters = true;              // floating-point interval filters in front of the exact
                                    // signs, comparisons and root isolation (each decision it
                                    // settles is proven, docs/numeric-model.md); false: every
                                    // step exact, the slow reference path (tests)
  bool interval_empty = true;       // certification: a gap between two empty columns over one
                                    // edge of P[α] is certified by interval bounds on P[θ] along
                                    // one walk (docs/convex.md, "Interval certificate of empty
                                    // gaps"), without exact columns inside; false: exact columns
  std::size_t interval_boxes = 200;  // t-boxes per walk segment before that test gives up
  bool lean_empty = true;           // certification: an empty column (K = ∂P[α]) keeps the
                                    // structure of only the one walk that reaches ∂P[α]
                                    // (docs/convex.md, "Empty columns from one walk"); false:
                                    // both walks (the previous path, tests)
};

/// The reusable structure for (P, d): canonical space + two-finger equilibrium curves.
class CagingSolver {
 public:
  /// Throws as CanonicalSpace (convexity, d > 0, general position).
  CagingSolver(const Polygon& polygon, double d, const CagingCurveOptions& options = {});
  ~CagingSolver();
  CagingSolver(CagingSolver&&) noexcept;
  CagingSolver& operator=(CagingSolver&&) noexcept;

  const CanonicalSpace& space() const;
  /// Degenerate equilibrium families left out (see EquilibriumOptions::skip_degenerate). Their
  /// walls are then missing: a verdict `caging` may be wrong for such polygons, so `decide`
  /// throws InputError(unsupported) when this is non-empty.
  const std::vector<std::string>& skipped() const;

  /// c ∈ C(α)? α a rational orientation where P[α] exists and that is not an event
  /// (InputError(unsupported) otherwise). Exact. c in int P[α]: non_caging (invalid).
  CanonicalDecision decide_canonical(const Orientation& o, const ExactPoint2& c) const;

  /// c ∈ C(q) for any placement q with rational rotation (thesis frame): (q, c) must vertically
  /// enclose P[q] (Lemma 6.3.1), then (q, c) cages iff (q', c) does for the canonical q'
  /// (Lemma 6.3.2, Theorems 6.3.3, 6.3.4). Exact. Base fingers inside int P[q]: bad_finger.
  CanonicalDecision decide(const ExactPlacement& q, const ExactPoint2& c) const;

  /// K(α) exactly (docs/convex.md, "Exact caging curve"): pieces = (kind, inducing features,
  /// algebraic curve), break points exactly isolated. α rational, not an event, P[α] defined.
  /// C(α) is the region between ∂P[α] and K(α) (columns are intervals, Lemma 6.2.10).
  /// Throws InputError(unsupported) where a column is at an exact tie (measure zero) or the
  /// polygon has degenerate equilibrium families; a break point that cannot be isolated is
  /// returned with exact = false (bracketed).
  ExactCagingCurve exact_caging_curve(const Orientation& o, const ExactCurveOptions& options = {}) const;
  /// C(q) for any placement q (section 8.4.2, Theorem 6.3.4, Lemma 6.3.1): the pieces and breaks
  /// are K(q') of the canonical placement q' of q, and `region` (clipped = true) is
  /// C(q) = { c ∈ C(q') : (q, c) vertically encloses P[q] } as exact x-cells whose runs are
  /// bounded by pieces of K(q'), ∂P[q], ∂P[q'] and the enclosure lines of Lemma 6.3.1.
  ExactCagingCurve exact_caging_curve(const ExactPlacement& q, const ExactCurveOptions& options = {}) const;
  /// The exact column top K(x) at rational x (testing): kind and features of the inducing
  /// piece, y enclosure [y_lo, y_hi] of width below `width`; empty = true when C(α) has no
  /// point at x.
  struct ColumnTop {
    bool empty = false;
    std::string kind, key, features, wall;
    Exact y_lo = 0, y_hi = 0;
  };
  ColumnTop column_top(const Orientation& o, const Exact& x, const Exact& width) const;

  /// K(q) and C(q), traced by bisection of `decide` (drawing/reports; see file comment).
  ConvexCagingSet caging_set(const ExactPlacement& q) const;
  /// The same with other sampling options (`columns`, `bisection_steps`; `equilibria` is fixed
  /// at construction).
  ConvexCagingSet caging_set(const ExactPlacement& q, const CagingCurveOptions& options) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot K(α): the caging set at the canonical placement P[α] (thesis frame).
ConvexCagingSet caging_curve(const Polygon& polygon, double d, const Orientation& o,
                             const CagingCurveOptions& options = {});

/// C(a, b) for base fingers a, b given in P's own frame (section 8.4.2). The thesis frame maps
/// a to (0,0) and b to (d,0) by a rotation with rational cosine and sine, which exists iff
/// |b - a| is rational; otherwise InputError(unsupported). The fingers are renamed (b first)
/// when P lies below the line ab (section 6.1). `regions`/`curve` are returned in P's frame.
ConvexCagingSet caging_set(const Polygon& polygon, const Point2& a, const Point2& b,
                           const CagingCurveOptions& options = {});

}  // namespace cagekit::convex
