// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the θ-walk of Corollary 7.4.3 (CagingSolver::decide_canonical) in interval
// arithmetic over precomputed per-interval polynomial data (docs/convex.md, "Fixed base distance
// (chapter 8)"). It answers only when every sign it uses is certified; otherwise it says
// "undecided" and the caller runs the exact walk.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cagekit/convex/canonical.hpp"
#include "cagekit/convex/equilibrium.hpp"

namespace cagekit::convex::detail {

/// A closed interval [lo, hi] of reals; operations round outwards (one ulp after each
/// round-to-nearest operation, which bounds its error), so the exact value is always inside.
struct Iv {
  double lo = 0, hi = 0;
};

/// What decide() saw at the start orientation (filled when it got that far).
struct WalkDetail {
  long span = -1;       // the upper-chain edge of P[α] below c (the same for every point of the box)
  bool inside = false;  // the -1 verdict is "c inside P[α]" (not a walk verdict: Lemma 6.2.10 does not apply)
  long interval = -1;   // the canonical interval located for t
  std::size_t walked = 0, skipped = 0;  // segments walked by root bracketing / skipped as quiet
};

class FloatWalker {
 public:
  FloatWalker(const CanonicalSpace& space, const std::vector<EquilibriumCurve>& curves);

  /// c ∈ C(α)? `t` encloses tan(α/2) of the (normalized) canonical orientation, (cx, cy) the
  /// third finger in the thesis frame. +1 caging, -1 not caging (both certified to equal
  /// CagingSolver::decide_canonical), 0 undecided (the caller runs the exact walk).
  /// at_pi: α = π exactly (t = ∞; `t` is then ignored).
  /// The arguments are enclosures: a certain verdict holds for EVERY point of the box
  /// t × cx × cy (every step only uses signs that are certain on the enclosures), which is what
  /// the certified subdivision (fixed_distance_tree.hpp) relies on. `shear` s: the third finger's
  /// height is cy + s * cx (a sheared box: c's height measured from a line of slope s, so that a
  /// box along an edge of slope ~s stays thin; s = 0 is the plain box).
  int decide(const Iv& t, const Iv& cx, const Iv& cy, std::string* why = nullptr, bool at_pi = false,
             double shear = 0, WalkDetail* detail = nullptr) const;

  // ---- helpers for the certified subdivision (doubles: they only choose cells, never decide) ----
  struct SegmentInfo {
    std::size_t interval = 0;
    bool lo_infinite = false, hi_infinite = false;
    Iv lo, hi;  // enclosures of the finite end events
  };
  std::size_t segment_count() const { return segs_.size(); }
  SegmentInfo segment(std::size_t s) const;
  bool interval_defined(std::size_t k) const { return ivs_[k].defined; }
  std::size_t vertex_count() const { return n_; }
  /// Vertex v of P[θ] (canonical placement, thesis frame) at t in interval k (doubles, approximate).
  void vertex_at(std::size_t k, std::size_t v, double t, double& x, double& y) const;
  /// The upper-chain edge j of P[θ] over x at t (approximate): false when x is outside P[θ]'s x-range.
  bool chain_edge_at(std::size_t k, double t, double x, std::size_t& j) const;
  /// Is c certainly strictly above the line of edge j of P[θ] for every point of the box (t in
  /// interval k)? The height is cy + shear * cx as in decide().
  /// Is edge j of P[θ] (interval k) certainly THE upper-chain edge over every x in `x` for every
  /// t in `t` (leftward, right end certainly right of x, left end certainly left of x)?
  bool certainly_spans(std::size_t k, std::size_t j, const Iv& t, const Iv& x) const;
  bool edge_triangular(std::size_t k, std::size_t j) const { return ivs_[k].triangular[j] != 0; }
  bool edge_upper(std::size_t k, std::size_t j) const { return ivs_[k].leftward[j] != 0; }
  bool certainly_above_edge(std::size_t k, std::size_t j, const Iv& t, const Iv& cx, const Iv& cy, double shear) const;

  std::size_t interval_count() const { return ivs_.size(); }

  /// The quiet-segment shortcut of the walk (on by default; docs/convex.md, "Fixed base
  /// distance", quiet segments). Off: every segment is walked by root bracketing (the plain
  /// walk; tests compare the two).
  void set_quiet_skip(bool on) { quiet_skip_ = on; }
  bool quiet_skip() const { return quiet_skip_; }

  /// Locates t among the events by binary search: the interval index, or nullopt when t is not
  /// certainly inside one interval (near an event).
  std::optional<std::size_t> locate(const Iv& t) const;

 private:
  struct Poly {
    std::vector<Iv> a;  // coefficients of t^0, t^1, ...
  };
  struct IntervalData {
    bool defined = false;
    std::vector<Poly> vx, vy;    // world vertex numerators (x, y) = (vx, vy) / (1 + t^2)^2
    std::vector<Poly> nx, ny;    // rotated edge directions times (1 + t^2)
    // g_j = A g1 + c_x g2 + g3 for a point query (no shear): g1 = nx w2, g2 = -ny w2,
    // g3 = ny vx - nx vy (w2 = (1 + t^2)^2), multiplied out once at build in interval
    // arithmetic, so that a query only combines them (WalkCtx::line)
    std::vector<Poly> g1, g2, g3;
    std::vector<char> leftward;  // upper-chain direction of each edge (constant in the interval)
    std::vector<char> triangular;
    // the upper chain = edges chain_first, chain_first + 1, ... (mod n), chain_len of them (0:
    // not one run, the start status scans linearly)
    std::size_t chain_first = 0, chain_len = 0;
  };
  struct Bound {
    bool infinite = false;  // ±∞ (by position)
    Iv t;
  };
  struct Seg {
    std::size_t interval = 0;
    Bound lo, hi;
    bool next_infinity = false;  // the junction after hi is t = ∞ inside the same interval
  };
  struct Curve {
    int base_finger = 1;
    Iv bx, wx, wy, r2;
    struct Piece {
      bool from_inf = false, to_inf = false;
      Iv from, to;
      int order = 0;  // sign(from - to) certified, 0 if unknown
    };
    std::vector<Piece> pieces;
  };

  std::size_t n_ = 0;
  std::vector<IntervalData> ivs_;
  std::vector<Seg> segs_;
  std::vector<Iv> events_;       // finite event enclosures, sorted
  std::vector<char> event_inf_;  // event is t = ∞
  std::vector<std::size_t> from_event_, to_event_;
  std::vector<Curve> curves_;
  Iv d_;
  // Per finite segment s and vertex v (index s * n_ + v): certified bounds over the closed
  // t-range [lo.t.lo, hi.t.hi] of the segment of the vertex's x (xmin, xmax) and of its height
  // (ymax) in P[θ] (thesis frame). quiet_ok_[s]: the bounds exist (finite segment, defined
  // interval, finite enclosures).
  std::vector<double> q_xmin_, q_xmax_, q_ymax_;
  std::vector<char> quiet_ok_;
  bool quiet_skip_ = true;
  void build_quiet_bounds();

  friend struct WalkCtx;
};

}  // namespace cagekit::convex::detail
