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

class FloatWalker {
 public:
  FloatWalker(const CanonicalSpace& space, const std::vector<EquilibriumCurve>& curves);

  /// c ∈ C(α)? `t` encloses tan(α/2) of the (normalized) canonical orientation, (cx, cy) the
  /// third finger in the thesis frame. +1 caging, -1 not caging (both certified to equal
  /// CagingSolver::decide_canonical), 0 undecided (the caller runs the exact walk).
  /// at_pi: α = π exactly (t = ∞; `t` is then ignored).
  int decide(const Iv& t, const Iv& cx, const Iv& cy, std::string* why = nullptr, bool at_pi = false) const;

  std::size_t interval_count() const { return ivs_.size(); }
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
    std::vector<char> leftward;  // upper-chain direction of each edge (constant in the interval)
    std::vector<char> triangular;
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

  friend struct WalkCtx;
};

}  // namespace cagekit::convex::detail
