// SPDX-License-Identifier: GPL-3.0-or-later
// The three-finger caging set C(a, b) (thesis chapter 5, Theorem 5.3.1): the placements c of
// the third finger that cage P together with the base fingers a, b.
//
// Structure (Theorem 5.2.1: K(a, b) ⊂ E_P(a, b)): the faces of the arrangement of the
// equilibrium curves and ∂P outside int P are each entirely caging or entirely non-caging. A
// face is labelled by deciding ONE generic interior placement (a, b, c) with a
// `PlacementOracle`; interior points of faces are not critical, so a sound resolution-complete
// search terminates there. The same oracle interface is what a connectivity graph G_δ for a
// fixed hand shape δ answers in O(log n) (Lemma 5.2.4), so the labelling can switch to it
// without changing callers.
//
// Method (docs/three-finger.md, "Faces and labels"): the arrangement is computed EXACTLY with
// CGAL's algebraic-curve traits (one translation unit, src/three_finger/arrangement_cgal.cpp):
// the valid pieces of the supporting circles and limaçons (bounded algebraic curves with
// integer coefficients, cut at the exact end points c(lo), c(hi) of the curves on them; a
// support whose coverage is not certified goes in whole), the segment pieces of E_P(a, b)
// (supporting lines in Q(sqrt D) given as the product with their conjugate), and ∂P; the
// parts of the curve arcs strictly inside int P or strictly outside the translation-escape
// region K (where P can translate away from all three fingers) are clipped off exactly first,
// as they cannot lie on ∂C(a, b) (options.clip_pieces). Every bounded face outside int P gets a rational
// sample point verified exactly to be strictly inside it, which the oracle labels. Faces
// separated only by support arcs that carry no equilibrium piece are merged into regions first,
// so the oracle is asked once per region.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"
#include "cagekit/three_finger/equilibrium_curves.hpp"

namespace cagekit::three_finger {

/// Verdict of one three-finger placement. `undecided`: the oracle could not decide within its
/// budget; a face with that verdict is reported as undecided, never guessed.
enum class PlacementVerdict { caging, non_caging, undecided };

/// Decides whether the point fingers (a, b, c) cage P. Must be sound: a definite answer is
/// always correct. Examples: the certifying search in SE(2); a G_δ query (Lemma 5.2.4).
using PlacementOracle =
    std::function<PlacementVerdict(const Point2& a, const Point2& b, const Point2& c)>;

/// One edge of the arrangement of E_P(a, b) ∪ ∂P (its vertices are algebraic points).
struct ArrangementPiece {
  long support = -1;       // index into CagingSet::supports; -1 for a piece of ∂P
  long polygon_edge = -1;  // the edge of P it lies on (-1: none)
  /// The curves (indices into CagingSet::curves) whose equilibrium piece contains this edge,
  /// decided at the edge's midpoint against the curves' polylines (reports and merging only,
  /// see `may_carry_equilibrium`).
  std::vector<std::size_t> curves;
  /// false: the edge lies on a whole circle / limaçon support and no curve on that support
  /// passes within the merge margin of its midpoint, so (part of) it carries no equilibrium
  /// piece and its two faces belong to one face of A(E_P(a, b) ∪ ∂P) (they were merged).
  bool may_carry_equilibrium = true;
  std::string source, target;  // exact end points (algebraic numbers, CGAL notation)
  std::vector<Point2> polyline;  // drawing
  std::size_t face_left = 0, face_right = 0;  // indices into CagingSet::faces
  bool on_caging_curve = false;  // part of K(a, b): between a caging and a non-caging face
};

/// The distinct supporting curves of E_P(a, b) given to the arrangement.
struct CurveSupport {
  CurveType type = CurveType::circular_arc;
  bool whole_curve = true;       // inserted as the whole curve (circles, limaçons without
                                 // curve_pieces); false: pieces (segments; covered arcs)
  std::string equation;          // integer polynomial, "sum c x^i y^j = 0"
  std::vector<std::size_t> curves;  // the equilibrium curves on it
};

/// One face of the arrangement of E_P(a, b) ∪ ∂P.
struct CagingFace {
  std::vector<std::size_t> boundary_curves;  // indices into CagingSet::curves
  std::vector<std::size_t> boundary_pieces;  // indices into CagingSet::pieces
  Point2 interior_point;                     // the generic placement that was decided
  bool has_interior_point = false;
  Point2 second_point;  // another exact interior point (options.second_interior_points)
  bool has_second_point = false;
  PlacementVerdict label = PlacementVerdict::undecided;
  bool bounded = true;
  bool inside_polygon = false;  // faces of int P carry no label
  std::size_t region = 0;       // index into CagingSet::regions (outside faces)
  double area = 0;  // for reports only
  std::vector<Point2> outline;  // outer boundary polyline of a bounded face (drawing)
};

/// Faces merged across edges that carry no equilibrium piece; one oracle call each.
struct CagingRegion {
  std::vector<std::size_t> faces;
  PlacementVerdict label = PlacementVerdict::undecided;
  bool bounded = true;
  Point2 interior_point;  // where the oracle was asked (bounded regions)
  std::string method;     // "oracle", "unbounded: non-caging", "base pair cages: all of F", ...
  double area = 0;
};

struct CagingSetCounts {
  std::size_t supports = 0, arrangement_vertices = 0, arrangement_edges = 0, faces = 0,
              faces_outside = 0, regions = 0, oracle_calls = 0, caging_faces = 0,
              undecided_faces = 0, caging_curve_pieces = 0;
  /// Interior points (docs/three-finger.md, step 4): vertical lines cut, lines skipped (all
  /// their faces already had points), faces left to the per-face nearest-edge search.
  std::size_t sample_lines = 0, sample_lines_skipped = 0, faces_searched = 0;
  /// Of the searched faces: sampled only by trying every double abscissa in a boundary
  /// halfedge's exact x-range (slivers a few ulps wide; docs/three-finger.md, step 4).
  std::size_t faces_sampled_by_ulps = 0;
  /// curve_pieces: circle / limaçon supports inserted as pieces, or whole (option off, or the
  /// coverage was not certified: see docs), and the x-monotone arcs kept / dropped.
  std::size_t supports_in_pieces = 0, supports_whole = 0, piece_arcs_kept = 0,
              piece_arcs_dropped = 0;
  /// clip_pieces: half-planes of the translation-escape set K (0: none admissible), curve
  /// arcs examined, arcs / sub-arcs dropped outside K, dropped inside int P, sub-arcs kept.
  std::size_t clip_halfplanes = 0, clip_arcs = 0, clip_dropped_outside = 0,
              clip_dropped_inside = 0, clip_kept = 0;
  /// clip_pockets: pockets of conv(P) \ P with at least one admissible direction, their
  /// directions in all, and sub-arcs dropped inside a pocket (a straight escape along u).
  std::size_t clip_pockets = 0, clip_pocket_directions = 0, clip_dropped_pocket = 0;
  /// Equilibrium curves not given to the arrangement at all: the whole curve lies strictly
  /// outside one clip half-plane (exact disk / end-point test).
  std::size_t clip_curves_skipped = 0;
  /// Of those: whole circle / limaçon supports dropped because all of the curve lies outside
  /// K or inside int P (clip_two_level; docs/three-finger.md, "Whole supports").
  std::size_t clip_supports_dropped = 0;
};

/// Thread CPU seconds per phase ("polylines" includes the vertex approximations and strings).
struct CagingSetTimings {
  double curves = 0, arrangement = 0, samples = 0, polylines = 0, labels = 0, total = 0;  // s
  double clip = 0;  // the clipping part of `arrangement` (s)
};

struct CagingSet {
  std::vector<EquilibriumCurve> curves;
  std::vector<CurveSupport> supports;
  std::vector<ArrangementPiece> pieces;
  std::vector<CagingFace> faces;
  std::vector<CagingRegion> regions;
  std::vector<std::size_t> caging_curve;  // K(a, b): indices into pieces
  bool base_pair_cages = false;           // (a, b) alone cage P: C(a, b) = F (thesis 5.3)
  double caging_area = 0;  // sum over caging bounded faces (reports only)
  CagingSetCounts counts;
  CagingSetTimings timings;
};

struct CagingSetOptions {
  EquilibriumCurveOptions curves;
  /// Merge faces across support arcs carrying no equilibrium piece (one oracle call per
  /// region; the "no piece on this arc" test uses double polylines with a margin, so it is not
  /// exact). Default false: every face outside int P gets its own exact label (with the G_δ
  /// oracle this costs milliseconds per face).
  bool merge_faces = false;
  /// An edge is "off every piece" when its midpoint is farther than this from the polylines of
  /// all curves on its support, relative to the scene diagonal (the polylines' chordal error is
  /// polyline_tolerance, 100 times smaller).
  double merge_margin = 1e-3;
  double polyline_tolerance = 1e-5;  // relative to the scene diagonal (drawing, merging)
  int arrangement_polyline_points = 12;  // samples per arrangement edge (drawing, areas)
  /// Interior points from shared vertical lines (docs/three-finger.md, step 4); false: one
  /// nearest-edge search per face (slower; the reference the tests compare against). Both
  /// are exact, so the labels agree; only where in a face the point lies differs.
  bool shared_sample_lines = true;
  /// Insert only the valid pieces of the circles and limaçons (the images of the curves'
  /// direction intervals, cut at their exact end points; docs/three-finger.md, step 2). false:
  /// the whole real curves (the earlier method: more faces, same caging set; kept for the tests
  /// and the benchmark ratio). A support whose coverage cannot be certified is inserted whole.
  bool curve_pieces = true;
  /// Clip the curve inputs before the sweep (docs/three-finger.md, step 2, "Clipping"): parts
  /// strictly inside int P, and parts strictly outside K = the intersection of the
  /// translation-escape regions T_u of conv(P) over admissible directions u (every third
  /// finger outside some T_u lets P translate away), are provably off ∂C(a, b) and are not
  /// inserted. Exact (split at exact intersections, one exact sample per sub-arc). false: the
  /// earlier arrangement (same caging set; the tests compare the two).
  bool clip_pieces = true;
  /// With clip_pieces: also clip inside the pockets of conv(P) \ P (deep notches, where T_u is
  /// no help): a part strictly inside a pocket from which the ray {c - t u} leaves through the
  /// pocket's lid without meeting P, for an admissible u, lets P translate away along u
  /// (docs/three-finger.md, "Clipping"). false: half-planes and int P only (tests compare).
  bool clip_pockets = true;
  /// With clip_pieces: classify each arc in two levels (docs/three-finger.md, "Clipping",
  /// "Two levels"): the intervals between its crossings with the half-plane lines first, and
  /// only those inside K again between the polygon's edge and pocket lines. Same kept arcs as
  /// false (every cut at once: the earlier clip, kept for the tests), fewer exact samples.
  bool clip_two_level = true;
  /// Also find a second exact interior point per face (CagingFace::second_point; tests check
  /// the label there). Off by default: it doubles the interior-point phase.
  bool second_interior_points = false;
};

/// C(a, b) for base fingers a, b in F (thesis Theorem 5.3.1), labelled by `oracle`.
/// `oracle` defaults to a three_finger::PlacementDecider (placement.hpp) built for P.
/// Faces whose oracle answer is `undecided` stay undecided (never guessed). Unbounded faces are
/// non-caging without asking unless (a, b) alone cage P, in which case every face is caging
/// (one oracle call with the third finger far away decides that, thesis section 5.3).
/// Throws InputError(bad_finger) for base fingers in int P or coinciding. A face for which no
/// double sample point can be certified strictly inside (thinner than double resolution) gets
/// no interior point; a region without any is reported undecided (method "no certified
/// interior point").
/// Complexity: dominated by the arrangement of the O(n^3) supports (docs/three-finger.md has
/// measurements) and one oracle call per region.
CagingSet caging_set(const Polygon& P, const Point2& a, const Point2& b,
                     const PlacementOracle& oracle = nullptr, const CagingSetOptions& options = {});

}  // namespace cagekit::three_finger
