// SPDX-License-Identifier: GPL-3.0-or-later
// Convex polygons, three point fingers, ANY base distance (thesis chapter 9): the lower rigid
// translate of a base pair (section 9.3.3, Lemma 9.3.4) and the three-finger caging query of
// section 9.5.1 through the escaping distance of the canonical arrangement (docs/convex.md,
// "Any base distance (chapter 9)").
//
// Frames. Queries are given in P's own frame, as in chapter 9 (the polygon is fixed, the hand
// moves). For a base pair (a, b) let w = b - a, s(x) = w·x (along the base line) and
// y(x) = ν·x with ν = (-w_y, w_x) (the "vertical" direction of section 9.3, scaled by |w|).
// Both are rational in the input, so the rigid translate (a + t, b + t) on ∂P is RATIONAL:
// p = a + t on the supporting line of one edge and p + w on that of another are two linear
// equations in t. No square root is needed for it; only the thesis frame of CagingSolver needs
// d = |w| itself (rational: the rotation taking w to (d, 0) has rational cos / sin).
//
// The query pipeline (9.5.1): (i) vertical enclosure (Lemma 6.3.1), (ii) the canonical
// arrangement from the lower rigid translate (Lemma 6.3.2), (iii) the escaping distance of the
// canonical arrangement = K(x), the top of the column of C(q') at the third finger's abscissa
// (the column formula of Corollary 7.4.3 / Lemma 7.5.1, evaluated by CagingSolver::column_top
// with its inducing curve and features; Lemma 6.2.10 makes the column an interval), and the
// verdict caging iff the query's height is below it. The comparison is exact: the enclosure of
// K(x) is refined until it separates the height; an exact tie is decided by the exact θ-walk
// (CagingSolver::decide), which names it `boundary`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/canonical.hpp"
#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::convex {

/// The lower rigid translate (p, q) = (a + t, b + t) of a base pair (a, b) on ∂P (9.3.3): of the
/// two translates of the pair with both points on ∂P, the one lower in the vertical direction ν
/// (the chord of direction w and length |w| between the lowest tangent line and the base line).
struct RigidTranslate {
  ExactPoint2 p, q;               // on ∂P, q - p = b - a
  ExactPoint2 translation;        // t
  std::size_t edge_p = 0, edge_q = 0;  // edges whose closures hold p (left chain) and q (right chain)
  Feature feature_p, feature_q;   // the vertex when p / q is a vertex, else the edge
};

/// The direct O(n) reference: exact heights of all vertices, the two chains from the lowest
/// vertex merged upwards until the chord width reaches |w|. nullopt when every chord of
/// direction w is shorter than |w| (base diameter < d: no canonical arrangement). Requires P
/// convex, a != b. Throws InputError(unsupported) when a bottom edge parallel to w is longer than
/// |w| (a one-parameter family of lowest translates, outside section 6.1's general position).
std::optional<RigidTranslate> lower_rigid_translate_reference(const Polygon& polygon, const ExactPoint2& a,
                                                              const ExactPoint2& b);

/// The orientation-interval structure of Lemma 9.3.4. The heights ν·v of the vertices change
/// order only where w is parallel to a vertex difference v_j - v_i: those n(n-1) directions,
/// sorted exactly by angle, cut the circle of directions into O(n^2) open intervals; for each
/// interval the vertices sorted by height and, for each, the edge of the opposite chain at its
/// height (its "associated edge") are stored: O(n^3) storage and building time (insertion sort
/// from the neighbouring interval; exact comparisons behind a floating-point filter). A query
/// finds the interval by binary search among the directions and then the chord of width |w| by
/// two binary searches on the sorted list (the chord width is concave in the height): O(log n)
/// exact operations.
class LowerRigidTranslateStructure {
 public:
  /// Requires P convex (InputError bad_parameter otherwise) and n <= 4096 (bad_parameter: the
  /// O(n^3) tables).
  explicit LowerRigidTranslateStructure(const Polygon& polygon);

  /// As lower_rigid_translate_reference, in O(log n).
  std::optional<RigidTranslate> query(const ExactPoint2& a, const ExactPoint2& b) const;

  /// The base lines of direction w (section 6.1): the heights ν·x (ν = (-w_y, w_x)) of the
  /// lowest and highest longest chords of direction w, and the squared length of the longest
  /// chord times |w|^2 (i.e. its width measured in s = w·x). O(log n).
  struct BaseLines {
    Exact lower, upper;
    Exact width;  // s-width of the longest chord: base diameter * |w|
  };
  BaseLines base_lines(const ExactPoint2& w) const;

  std::size_t interval_count() const { return dirs_.size(); }
  const Polygon& polygon() const { return polygon_; }

 private:
  struct Dir {
    std::size_t i = 0, j = 0;  // direction v_j - v_i
  };
  // The interval of directions holding w: index k means (dirs_[k], dirs_[k+1]) (cyclic); an exact
  // critical direction maps to the interval following it (its combinatorics is valid there too).
  std::size_t interval_of(const ExactPoint2& w) const;
  Exact width_at(std::size_t k, std::size_t pos, const ExactPoint2& w, std::vector<Exact>* cache) const;
  // The chord width at position pos in double with a proven error bound (false: the bound is
  // too weak, use width_at). wd: w rounded to doubles, M = (|w_x| + |w_y|) max(|x| + |y|).
  bool approx_width(std::size_t k, std::size_t pos, const double* wd, double M, double& v, double& err) const;
  struct Searcher;

  Polygon polygon_;
  std::size_t n_ = 0;
  std::vector<ExactPoint2> v_;          // exact vertices
  std::vector<Dir> dirs_;               // distinct critical directions, increasing angle in [0, 2 pi)
  std::vector<double> dirs_d_;          // their double approximations (x, y), a filter only
  std::vector<double> vd_;              // vertex coordinates (x, y) as doubles (exact)
  double rmax_ = 0;                     // max |x| + |y| over the vertices
  std::vector<std::uint32_t> order_;    // interval k: order_[k n + i], vertices by increasing height
  std::vector<std::int32_t> assoc_;     // interval k: associated edge of order_[k n + i] (-1: none);
                                        // bit 30 set: the vertex is on the left chain
};

/// What the query decided and why (section 9.5.1).
struct EscapingDistanceResult {
  CageVerdict verdict = CageVerdict::non_caging;
  std::string reason;            // the step that decided (enclosure, canonical, escaping distance)
  std::string method;            // "column formula" or "column formula + exact θ-walk (tie)"
  Exact d;                       // base distance |b - a|
  bool swapped = false;          // the base fingers were renamed (P below their line, section 6.1)
  ExactPlacement placement;      // the query's placement q of P in the thesis frame (b1 = (0,0), b2 = (d,0))
  ExactPoint2 c_thesis;          // the third finger in the thesis frame; its height is c_thesis.y
  bool encloses = false;         // (i) Lemma 6.3.1
  std::optional<RigidTranslate> translate;  // (ii) the lower rigid translate of the base pair (P's frame)
  bool canonical = false;        // the canonical arrangement exists (translate exists, c outside P[q'])
  ExactPlacement canonical_placement;       // q' (thesis frame)
  ExactPoint2 canonical_c;       // the third finger of the canonical arrangement in P's frame (c + t)
  /// (iii) the escaping distance K(x) of the canonical arrangement (thesis height), as an exact
  /// rational enclosure [escape_lo, escape_hi] (equal when K(x) is rational and found so) of the
  /// algebraic number named by escape_kind / escape_key: the piece of the caging curve K(q') at x.
  bool has_escaping_distance = false;
  Exact escape_lo, escape_hi;
  std::string escape_kind, escape_key, escape_features, escape_wall;
  /// The boundary grasp of Figure 9.3: the third finger squeezed down onto ∂P[q'] (thesis height
  /// squeezed_height, on squeezed_feature of P). The further sliding to a vertex grasp or an
  /// immobilizing grasp (9.5.1 step 3) is not computed.
  bool has_squeezed = false;
  Exact squeezed_height;
  Feature squeezed_feature;
};

struct VariableDistanceOptions {
  std::size_t cache_capacity = 32;   // per-d CagingSolvers kept (least recently used evicted)
  CagingCurveOptions solver;          // options of the per-d solvers
  int first_width_log2 = -24;         // first enclosure width of K(x): 2^this * size(P)
  int last_width_log2 = -160;         // refined down to this before the exact θ-walk decides a tie
};

/// Built once per convex polygon; answers three-finger queries of any base distance.
/// Precomputed (d-independent): the lower-rigid-translate structure. Per query: O(log n) for
/// the enclosure-free parts (rigid translate, base lines), O(n) for the enclosure test, and the
/// column formula of the per-d CagingSolver, built lazily for each new d and cached (bounded,
/// LRU). Not thread-safe (the cache is mutable).
class VariableDistanceStructure {
 public:
  explicit VariableDistanceStructure(const Polygon& polygon, const VariableDistanceOptions& options = {});
  ~VariableDistanceStructure();

  /// Three fingers in P's frame: base fingers a, b and third finger c. Requires |b - a| rational
  /// and exactly a double (InputError unsupported otherwise: the thesis frame of CagingSolver),
  /// base fingers not inside P (bad_finger). Exact.
  EscapingDistanceResult query(const Point2& a, const Point2& b, const Point2& c) const;

  const LowerRigidTranslateStructure& translates() const { return lrt_; }
  /// The per-d solver (built and cached on first use).
  const CagingSolver& solver(const Exact& d) const;
  std::size_t solvers_built() const { return built_; }
  std::size_t cache_hits() const { return hits_; }

 private:
  Polygon polygon_;
  VariableDistanceOptions options_;
  LowerRigidTranslateStructure lrt_;
  Exact size_;  // a length scale of P (enclosure widths)
  mutable std::list<std::pair<Exact, std::unique_ptr<CagingSolver>>> cache_;
  mutable std::size_t built_ = 0, hits_ = 0;
};

/// The exact square root of a non-negative rational when it is rational (nullopt otherwise).
std::optional<Exact> rational_sqrt(const Exact& x);

}  // namespace cagekit::convex
