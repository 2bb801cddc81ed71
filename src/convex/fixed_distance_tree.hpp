// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the certified adaptive subdivision of canonical space (θ, c_x) of the fixed-distance
// structure (docs/convex.md, "Fixed base distance (chapter 8)", "Certified subdivision").
//
// Per canonical interval (one tree per segment of t = tan(θ/2) between two events) a kd-tree
// over boxes T × X of (t, c_x). A node may carry a certificate that holds for EVERY (t, x) of
// its box, checked by the interval θ-walk (FloatWalker::decide on the whole box, which answers
// only when every sign it uses is certain on the box):
//   - kind `thresholds`: edge j of the upper chain of P[θ] is the edge over x for the whole box,
//     heights are measured as A = c_y - s c_x (a shear s = the slope of edge j at the box centre,
//     so that the box stays thin along the edge), and
//       (t, x, A = cage_to) cages for every (t, x) in the box  ->  by Lemma 6.2.10 (a caging
//       column of C(θ) is an interval above P[θ]) every c strictly above edge j with
//       A <= cage_to cages;
//       (t, x, A = free_from) does not cage and lies above P[θ]  ->  by the same lemma no c with
//       A > free_from cages;
//   - kind `free_above_edge`: edge j spans the whole box and is not triangular with (e1, e2) in
//     this interval: every c above it is "not enclosing" (Lemma 6.3.1, the θ-walk's first test).
// A query descends the tree (O(depth) comparisons, each certified: a coordinate whose enclosure
// straddles a split stops the descent), then compares its A (interval) with the certificates
// of the deepest certified node and its nearest certified ancestor; anything not certain: 0 and
// the caller runs the interval θ-walk / the exact walk as before.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fixed_distance_walk.hpp"

namespace cagekit::convex::detail {

struct TreeOptions {
  int max_depth = 20;                // per segment tree
  std::size_t max_nodes = 1u << 16;  // all trees together
  double tolerance = 1e-2;           // wanted certified gap, relative to P's size
  double t_clip = 32;                // unbounded segment ends are clipped at |t| = t_clip
  int bisection_steps = 6;           // walker calls to narrow cage_to / free_from in one box
};

struct TreeNode {
  std::int8_t axis = -1;  // -1 leaf, 0 split in t, 1 split in x
  std::int8_t kind = 0;   // 0 no certificate, 1 thresholds, 2 free above edge
  std::int32_t edge = -1;
  std::uint32_t left = 0, right = 0;
  double split = 0;
  double shear = 0;
  double cage_to = 0, free_from = 0;
  bool has_cage = false, has_free = false;
};

struct TreeRoot {
  std::size_t interval = 0;
  double t_lo = 0, t_hi = 0, x_lo = 0, x_hi = 0;
  std::uint32_t node = 0;
};

struct TreeStats {
  std::size_t nodes = 0, certified = 0, walker_calls = 0;
  // why boxes were split (build diagnostics)
  std::size_t no_span = 0, undecided = 0, wide = 0, outside = 0;
};

class CertifiedTree {
 public:
  CertifiedTree() = default;
  /// Builds the trees of every segment whose interval has P[θ] defined. `size`: P's extent
  /// (sets the tolerance scale).
  static CertifiedTree build(const FloatWalker& W, double size, const TreeOptions& options);

  /// +1 caging, -1 not caging (both certified for the point of the box), 0 not answered.
  /// `t`, `cx`, `cy`: enclosures of the canonical orientation and of c in the thesis frame;
  /// `interval`: the canonical interval of t (FloatWalker::locate).
  int query(const FloatWalker& W, std::size_t interval, const Iv& t, const Iv& cx, const Iv& cy) const;

  /// Re-checks every certificate and the tree's shape against W (a file is never trusted):
  /// false with `why` at the first failure.
  bool verify(const FloatWalker& W, std::string* why) const;
  /// Rebuilds the interval -> roots index (after filling roots/nodes from a file).
  void index(std::size_t interval_count);

  std::vector<TreeRoot> roots;
  std::vector<TreeNode> nodes;
  TreeOptions options;
  TreeStats stats;

 private:
  std::vector<std::vector<std::uint32_t>> by_interval_;
  friend struct TreeBuilder;
};

}  // namespace cagekit::convex::detail
