// SPDX-License-Identifier: GPL-3.0-or-later
// Three-finger caging queries of a convex polygon at a FIXED base distance d (thesis chapter 8,
// section 8.4.1), with a structure built once per (P, d) and a versioned file format
// (docs/convex.md, "Fixed base distance (chapter 8)"; docs/formats.md).
//
// Query (a, b, c) in P's own frame with |ab| = d exactly: the thesis frame puts a at (0, 0) and
// b at (d, 0) by the rotation with cos = (b - a)_x / d, sin = -(b - a)_y / d (rational, since d
// is), so the placement q of P has a rational rotation and the exact decision of Theorem 6.3.4
// applies: (q, c) must vertically enclose P[q] (Lemma 6.3.1), then c ∈ C(q) iff c ∈ C(q') for
// the canonical placement q' (Lemma 6.3.2, Theorem 6.3.3), decided by the exact θ-walk of
// Corollary 7.4.3 (caging_curve.hpp, CagingSolver::decide).
//
// What is preprocessed and what is filtered (docs/convex.md, "Fixed base distance"): the
// canonical space (events, intervals, triangular edges), the two-finger equilibrium curves and,
// per canonical interval, the exact polynomials of P[θ] in t = tan(θ/2) rounded outwards to
// intervals are built once. A query runs three stages, each certified:
//   1. floating-point filters with Shewchuk's static error bound for 2x2 determinants of double
//      inputs (a sign that is not certain counts as "not decided"), which prove NOT caging when a
//      necessary condition of Lemma 6.3.1 (vertical enclosure) certainly fails: a side of the
//      finger triangle misses int P, c is not vertically above P[q] in the normalized frame of
//      section 6.1, or the vertically adjacent half-planes bound no triangle;
//   2. when the same filters certify the enclosure: the θ-walk of Corollary 7.4.3 in interval
//      arithmetic over the precomputed interval data (src/convex/fixed_distance_walk.hpp), which
//      answers only when every sign and every order of events it uses is certain;
//   3. otherwise the exact decision (CagingSolver::decide, GMP); when the walk could not locate
//      the orientation among the events, first a short exact stage: an orientation exactly at an
//      event is answered not_applicable, as decide would refuse it (docs/convex.md, "Why queries
//      fell back to the exact walk").
// The verdict is therefore always exactly the one of CagingSolver::decide. The cost is O(n) for
// the filters, O(log n) to locate the orientation among the events, plus O(walk length) interval
// steps (the canonical intervals the θ-line of c crosses) — not the thesis's O(log n) point
// location in the caging regions of 𝒦, which is not built.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::convex {

struct FixedDistanceOptions {
  bool filters = true;  // the certified filters and the interval walk (off: every query runs the exact walk)
  /// The certified subdivision of canonical space (θ, c_x) (docs/convex.md, "Certified
  /// subdivision"): built at preprocessing (breadth first up to `tree_max_nodes`), answers a
  /// query after the filters in O(depth) when its cell is certified, otherwise the query runs
  /// the version-1 path (interval θ-walk, exact walk). Off by default: at the node budgets that
  /// build in seconds it answers only a few per cent of the queries (docs/performance.md).
  /// Needs `filters`. load(): a stored subdivision is verified and used when this is on.
  bool tree = false;
  /// The quiet-segment shortcut of the interval θ-walk (docs/convex.md, "Quiet segments"):
  /// segments where c certainly stays above the edge below it, between its end vertices, and
  /// away from every equilibrium wall are crossed in O(1) without root bracketing. Verdicts are
  /// the same either way (off: the plain walk, for comparisons).
  bool quiet_segments = true;
  double tree_tolerance = 1e-2;           // wanted certified gap around K per cell, relative to P's size
  int tree_max_depth = 20;                // per canonical segment
  std::size_t tree_max_nodes = 1u << 16;  // all segments together
};

enum class FixedDistanceVerdict {
  caging,
  not_caging,
  /// The structure does not answer: no pair of fingers is at distance exactly d, or the exact
  /// decision met a critical arrangement (CageVerdict::boundary: c on K, on ∂P, at an event) or
  /// an unsupported case (degenerate equilibrium families, ...). The caller uses the direct
  /// path (three_finger::PlacementDecider); `reason` says why.
  not_applicable,
};
const char* to_string(FixedDistanceVerdict v);

struct FixedDistanceAnswer {
  FixedDistanceVerdict verdict = FixedDistanceVerdict::not_applicable;
  /// "filter (certified, Lemma 6.3.1): ...", "interval theta-walk (certified, Cor. 7.4.3)",
  /// "exact: theta-walk (Thm 6.3.4, Cor. 7.4.3)", or the reason for not_applicable.
  std::string method;
  std::string reason;       // the exact decision's reason (walk ends), when it ran
  bool exact = false;       // the exact decision ran
  /// The base pair used: 0 = (a, b), 1 = (b, c) with a as third finger, 2 = (c, a) with b as
  /// third (the verdict of three fingers does not depend on their names); -1: none at distance d.
  int base_pair = -1;
};

/// Counters of one structure (reports; not thread-safe to read while querying concurrently).
struct FixedDistanceStats {
  std::size_t queries = 0, filtered = 0, walked = 0, exact = 0, not_applicable = 0;  // walked: interval θ-walk
  std::size_t tree = 0;  // answered by the certified subdivision
  /// Of `exact`: answered by the short exact stage (the orientation is exactly an event of the
  /// canonical space: not_applicable, as the full exact path would answer).
  std::size_t exact_event = 0;
  /// Canonical segments the interval θ-walks crossed: walked by root bracketing, or skipped as
  /// quiet (certified: nothing can happen there for this c; docs/convex.md, quiet segments).
  std::size_t segments_walked = 0, segments_skipped = 0;
};

/// Size of the certified subdivision (0 nodes: none).
struct FixedDistanceTreeInfo {
  std::size_t nodes = 0, certified = 0, roots = 0, walker_calls = 0;
  double build_seconds = 0;  // build or, after load, re-verification
};

/// The preprocessed structure for (P, d). P convex (InputError bad_parameter otherwise), d > 0
/// finite; the general-position checks of CanonicalSpace apply (InputError unsupported).
/// Build: O(n^2) event candidates sorted exactly, the equilibrium curves, O(n) exact polynomials
/// per canonical interval, quiet-segment bounds (0.19 s at n = 32, 0.86 s at n = 64;
/// docs/performance.md). Query: O(n) certified filter operations, then the interval θ-walk
/// (O(log n) location + O(walk length), quiet segments in O(1) each), the exact θ-walk only
/// when a sign is uncertain. Not thread-safe (counters).
class FixedDistanceStructure {
 public:
  FixedDistanceStructure(const Polygon& polygon, double d, const FixedDistanceOptions& options = {});
  ~FixedDistanceStructure();
  FixedDistanceStructure(FixedDistanceStructure&&) noexcept;
  FixedDistanceStructure& operator=(FixedDistanceStructure&&) noexcept;

  const Polygon& polygon() const;
  double distance() const;
  std::size_t event_count() const;
  std::size_t interval_count() const;
  std::size_t equilibrium_curve_count() const;
  /// Degenerate two-finger equilibrium families left out (non-empty: every query that reaches
  /// the exact path is not_applicable, see CagingSolver::skipped).
  const std::vector<std::string>& skipped() const;

  /// Is |q - p|^2 == d^2 exactly (in rationals)?
  bool at_distance(const Point2& p, const Point2& q) const;

  /// Does (a, b, c) cage P? Fingers in P's frame, admissible (not in int P: InputError
  /// bad_finger otherwise). Tries the base pairs (a, b), (b, c), (c, a) in this order and uses
  /// the first at distance exactly d; none: not_applicable.
  FixedDistanceAnswer query(const Point2& a, const Point2& b, const Point2& c) const;

  const FixedDistanceStats& stats() const;
  FixedDistanceTreeInfo tree_info() const;
  void reset_stats() const;

  /// Writes the structure as JSON (format "cagekit-fixed-distance", version 2 with the
  /// certified subdivision; docs/formats.md).
  void save(std::ostream& out) const;
  /// Reads a structure written by save() for `polygon`: the format name and version, the
  /// polygon (must equal `polygon` exactly, vertex by vertex), d, and the sizes and sortedness of
  /// the tables are validated; the exact data are rebuilt from (polygon, d) and the stored
  /// tables must equal the rebuilt ones. The stored subdivision (version 2) is not trusted:
  /// its shape and EVERY certificate are re-checked by the interval θ-walk on the cell, so a
  /// hostile file can make loading fail but never a verdict wrong. A version-1 file (no
  /// subdivision) is accepted; loading never builds a subdivision. Any mismatch or
  /// malformed input: InputError (parse_error or bad_parameter) with a message naming it.
  static FixedDistanceStructure load(std::istream& in, const Polygon& polygon,
                                     const FixedDistanceOptions& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  explicit FixedDistanceStructure(std::unique_ptr<Impl> impl);
};

}  // namespace cagekit::convex
