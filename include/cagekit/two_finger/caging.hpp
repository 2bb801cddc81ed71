// SPDX-License-Identifier: GPL-3.0-or-later
// All two-finger caging arrangements of a simple polygon and O(log n) caging queries
// (thesis chapter 3: Theorems 3.2.2, 3.3.1-3.3.4; from chapter 4 the minimum/maximum grasp
// scan of extremal_grasps.hpp, which skips a sweep only where a lemma proves it would report
// nothing). Method and correctness argument: docs/two-finger.md.
//
// Point fingers (radius 0) are supported exactly. Disk fingers (r > 0 or s > 0) are not yet:
// the builders throw InputError(unsupported, ...).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::two_finger {

struct TwoFingerOptions {
  double radius_a = 0;      // radius r of finger a (only 0 is supported)
  double radius_b = 0;      // radius s of finger b (only 0 is supported)
  double box_margin_rel = 0.1;  // box Q = bbox(P) grown by margin_rel * diagonal + margin_abs
  double box_margin_abs = 1.0;
  bool convex_fast_path = true; // convex P: no two-finger cage (thesis ch. 1/4), skip the O(n^2) build
  /// Chapter 4: skip the squeezing (stretching) sweep when P has no minimum (maximum) grasp
  /// candidate, which proves that no arrangement is squeezing (stretching) caging
  /// (extremal_grasps.hpp); both absent: no structure at all.
  bool extremal_fast_path = true;
  /// Near ties of sort keys ordered by exact ordinate ranks and error-free double keys where
  /// they apply (false: rational arithmetic for every near tie; for testing the shortcut).
  bool filtered_ties = true;
  /// Stretching levels by local exploration of the components born without a target
  /// (output-sensitive; false: the sweep over all O(n^2) events). Same answers and reports.
  bool stretching_exploration = true;
};

/// Which structure CagingQuery::build made (BuildStats::path).
enum class BuildPath {
  full,              // both sweeps (thesis chapter 3)
  squeezing_only,    // no maximum-grasp candidate: no stretching cage exists (chapter 4)
  stretching_only,   // no minimum-grasp candidate: no squeezing cage exists (chapter 4)
  no_extremal_grasp, // neither: P cannot be caged by two point fingers (chapter 4)
  convex             // P convex: no two-finger cage (chapters 1, 4)
};
const char* to_string(BuildPath p);

enum class CageKind { none, squeezing, stretching, both };
const char* to_string(CageKind k);

/// A critical distance: `value` is the distance (double, for display); `squared` its exact
/// square as a rational string "p/q" when requested; `infinite` flags the value infinity
/// (a finger in a bounded component of its free space; never for point fingers).
struct CriticalDistance {
  double value = 0;
  bool infinite = false;
  std::string squared;  // exact, filled only when QueryOptions::exact_values
};

struct QueryResult {
  bool caging = false;
  CageKind kind = CageKind::none;
  /// Bottleneck value of the arrangement g = (a, b): the least delta at which g's component of
  /// F_{<=delta} contains coincident fingers (>= |ab|; g is squeezing caging iff > |ab|).
  CriticalDistance critical_max_distance;
  /// The largest delta at which g's component of F_{>=delta} contains fingers far apart
  /// (<= |ab|; g is stretching caging iff < |ab|).
  CriticalDistance critical_min_distance;
};

struct QueryOptions {
  bool exact_values = false;  // also fill CriticalDistance::squared (slower)
  bool exact_only = false;    // skip the floating-point filters of the query (for testing them)
};

/// One reported squeezing cell pair (t1, t2) of T x T or stretching vertex pair (p, q), with its
/// critical distance (the thesis's "maximal report").
struct ReportedNode {
  int first = -1, second = -1;   // cell ids (squeezing) or vertex ids (stretching), first <= second
  double critical = 0;           // critical max (squeezing) / min (stretching) distance
  double own = 0;                // dist(t1, t2) (squeezing) / |pq| (stretching)
};

struct BuildStats {
  std::size_t vertices = 0, cells = 0, edges = 0;      // of the decomposition complex
  std::size_t squeezing_nodes = 0, squeezing_events = 0;
  std::size_t stretching_nodes = 0, stretching_events = 0;  // events: processed (exploration) or all
  std::size_t exact_resolutions = 0;   // sort keys decided exactly in rationals (near ties)
  std::size_t keyed_resolutions = 0;   // near ties ordered exactly by error-free double keys
  double seconds_decomposition = 0, seconds_squeezing = 0, seconds_stretching = 0;
  std::size_t bytes = 0;               // approximate size of the query structure
  bool fast_path = false;              // no structure built (convex, or no extremal grasp)
  BuildPath path = BuildPath::full;
  double seconds_extremal_scan = 0;    // the chapter 4 minimum/maximum grasp scan
  std::string minimum_witness, maximum_witness;  // first candidates found by the scan
  std::size_t stretching_explored = 0;  // vertex pairs reached by the stretching exploration
};

/// The preprocessed query structure (Theorem 3.3.4): O(n^2) space, O(log n) query.
class CagingQuery {
 public:
  /// Preconditions: P valid. Throws InputError(unsupported) for disk fingers.
  /// Complexity: O(N log N) with N = O(n^2) nodes and events (expected; exact tie breaking
  /// only for near-equal keys); O(n^2) exact signs at most, usually far less, when the
  /// chapter 4 scan proves that no cage exists (stats().path says what was built).
  static CagingQuery build(const Polygon& polygon, const TwoFingerOptions& options = {});

  /// Query an arrangement of two point fingers; both must lie in F_0 (not in int P), else
  /// InputError(bad_finger). Exact verdict. O(log n).
  QueryResult query(const Point2& a, const Point2& b, const QueryOptions& q = {}) const;

  const BuildStats& stats() const;

  /// Nodes with caging arrangements (squeezing: cell pairs with critical > dist; stretching:
  /// vertex pairs with critical < |pq|).
  std::vector<ReportedNode> squeezing_report() const;
  std::vector<ReportedNode> stretching_report() const;

  /// Number of cells of the decomposition (for reports).
  std::size_t cell_count() const;
  /// Outline of a cell and position of a vertex of the decomposition, as nearest doubles
  /// (for drawing reported nodes and choosing sample placements; not for decisions).
  std::vector<Point2> cell_outline(int cell) const;
  Point2 vertex_point(int vertex) const;

  CagingQuery(CagingQuery&&) noexcept;
  CagingQuery& operator=(CagingQuery&&) noexcept;
  ~CagingQuery();

 private:
  struct Impl;
  explicit CagingQuery(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct CagingSetSummary {
  bool cageable = false;                 // some two-finger arrangement cages P
  std::size_t squeezing_nodes = 0;       // reported squeezing cell pairs
  std::size_t stretching_nodes = 0;      // reported stretching vertex pairs
  double max_squeezing_critical = 0;     // largest critical max distance among reports
  std::vector<ReportedNode> squeezing;
  std::vector<ReportedNode> stretching;
  BuildStats stats;
};

/// One-shot: all squeezing and stretching caging cells with their critical distances
/// (Theorem 3.3.3). Same preconditions and complexity as CagingQuery::build.
CagingSetSummary caging_set(const Polygon& polygon, const TwoFingerOptions& options = {});
/// The same summary from an already built structure (no second build).
CagingSetSummary caging_set(const CagingQuery& query);

}  // namespace cagekit::two_finger
