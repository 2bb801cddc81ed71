// SPDX-License-Identifier: GPL-3.0-or-later
// The adaptive certifying search (docs/certifier.md, "Adaptive refinement"): a hierarchical
// grid in the search coordinates (x', y', theta). Rounds of
//   1. a best-first search for an escape through surely-free leaves (face-connected),
//      re-verified by verify_escape before it is reported;
//   2. a flood over the leaves that are not surely blocked (corner-connected) from the leaves
//      containing the identity pose: if it closes inside the escape shell, the verdict is
//      caging (the proof needs only that the flood's adjacency contains every pair of leaves
//      whose closed boxes meet; docs/certifier.md);
//   3. otherwise the mixed leaves on the cheapest leak paths of the flood (fewest mixed
//      leaves from the identity to the shell, corner-connected) and on the cheapest escape
//      candidates (face-connected) are split, and the next round starts.
#include "adaptive_search.hpp"
#include "search_common.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <queue>
#include <string>
#include <vector>

namespace cagekit::certify::detail {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTwoPi = 6.283185307179586;
// Cell indices in x and y stay below 2^30 in magnitude (they are packed in 32 bits).
constexpr std::int64_t kIndexLimit = std::int64_t{1} << 30;
constexpr std::int32_t kInf = std::numeric_limits<std::int32_t>::max();
// Leaf visits of the sweeps allowed per cell of SearchOptions::max_cells (so that the cell
// budget also bounds the time of the rounds, whose sweeps revisit the flooded leaves).
constexpr std::uint64_t kWorkPerCell = 4;

struct Key {
  std::uint64_t a = ~std::uint64_t{0}, b = ~std::uint64_t{0};
  bool operator==(const Key& o) const { return a == o.a && b == o.b; }
};

Key make_key(int depth, std::int64_t i, std::int64_t j, std::int64_t k) {
  return {(static_cast<std::uint64_t>(depth) << 48) | static_cast<std::uint64_t>(k),
          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(i))) << 32) |
              static_cast<std::uint64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(j)))};
}

struct KeyHash {
  std::uint64_t operator()(const Key& k) const { return detail::mix64(k.a * 0x9e3779b97f4a7c15ULL ^ k.b); }
};
// Key -> node index. The empty key (all ones) never occurs: depth < 2^15.
using NodeMap = detail::FlatMap<Key, std::int32_t, KeyHash>;

// A cell of the hierarchy: at depth d it spans, in offsets from the reference point c,
//   x' - c_x in [-h0 + i w_d, -h0 + (i + 1) w_d]   (w_d = 2 h0 2^-d; the same for y with j),
//   theta    in [-D_0/2 + k D_d, -D_0/2 + (k + 1) D_d]   (D_d = 2 pi / n_theta[d]),
// so the root (0, 0, 0) is the uniform search's level-0 cell centred at the identity, and the
// children of (d, i, j, k) are (d + 1, 2i + {0,1}, 2j + {0,1}, 2k + {0,1} or k).
struct Node {
  std::int64_t i = 0, j = 0, k = 0;
  std::int32_t depth = 0;
  BoxClass cls = BoxClass::mixed;
  bool refined = false;
  std::uint32_t seen = 0;  // stamp of the last escape search that reached it
};


class Adaptive {
 public:
  Adaptive(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii,
           const Scene& scene,
           double h0, const std::vector<std::int64_t>& n_theta, const SearchOptions& opt, Clock::time_point t0)
      : polygon_(polygon), fingers_(fingers), radii_(radii), scene_(scene), h0_(h0), n_theta_(n_theta),
        opt_(opt), t0_(t0), max_depth_(static_cast<int>(n_theta.size()) - 1) {}

  SearchResult run();

 private:
  // ---- geometry of a cell ----
  double w(int d) const { return std::ldexp(2 * h0_, -d); }
  double dth(int d) const { return kTwoPi / static_cast<double>(n_theta_[static_cast<std::size_t>(d)]); }
  bool splits_theta(int d) const {
    return n_theta_[static_cast<std::size_t>(d) + 1] == 2 * n_theta_[static_cast<std::size_t>(d)];
  }
  // Offsets of the cell's bounds from c (x, y; exact dyadic numbers) and its angle bounds.
  double xlo(const Node& n) const { return -h0_ + static_cast<double>(n.i) * w(n.depth); }
  double ylo(const Node& n) const { return -h0_ + static_cast<double>(n.j) * w(n.depth); }
  double xmid(const Node& n) const { return -h0_ + (static_cast<double>(n.i) + 0.5) * w(n.depth); }
  double ymid(const Node& n) const { return -h0_ + (static_cast<double>(n.j) + 0.5) * w(n.depth); }
  double tlo(const Node& n) const { return -0.5 * dth(0) + static_cast<double>(n.k) * dth(n.depth); }
  double tmid(const Node& n) const { return -0.5 * dth(0) + (static_cast<double>(n.k) + 0.5) * dth(n.depth); }

  BoxClass classify(const Node& n) const {
    const double h = 0.5 * w(n.depth);
    return scene_.classify(scene_.ref_x() + xmid(n), scene_.ref_y() + ymid(n), tmid(n), h, h, 0.5 * dth(n.depth),
                           2.0, true);
  }
  // Does the closed cell meet the closed region |t' - g| >= shell radius (flood target)?
  bool meets_shell(const Node& n) const {
    const double x0 = scene_.ref_x() + xlo(n), y0 = scene_.ref_y() + ylo(n), ww = w(n.depth);
    return scene_.max_dist_to_g(x0, x0 + ww, y0, y0 + ww) * (1 + 1e-9) >= scene_.shell_radius();
  }
  double to_shell(const Node& n) const {
    const double d = std::hypot(scene_.ref_x() + xmid(n) - scene_.gx(), scene_.ref_y() + ymid(n) - scene_.gy());
    return std::max(0.0, scene_.shell_radius() - d);
  }

  // ---- budget ----
  bool charge() {
    if (stop_ != Stop::none) return false;
    if (cells_ >= opt_.max_cells) {
      stop_ = Stop::budget;
      return false;
    }
    if ((cells_ & 0x3fff) == 0 && !poll()) return false;
    ++cells_;
    return true;
  }
  bool tick() {
    if (stop_ != Stop::none) return false;
    // The rounds' sweeps are work too: bounded by kWorkPerCell leaf visits per cell allowed.
    if (ticks_ >= kWorkPerCell * opt_.max_cells) {
      stop_ = Stop::budget;
      return false;
    }
    if ((++ticks_ & 0xffff) == 0) return poll();
    return true;
  }
  bool poll() {
    const Stop s = poll_limits(opt_, t0_, deepest_, cells_);
    if (s == Stop::none) return true;
    stop_ = s;
    return false;
  }

  // ---- the hierarchy ----
  std::int32_t find(int d, std::int64_t i, std::int64_t j, std::int64_t k) const {
    const std::int32_t* idx = map_.find(make_key(d, i, j, k));
    return idx ? *idx : -1;
  }
  std::int32_t add(const Node& n) {
    const auto idx = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(n);
    map_.emplace(make_key(n.depth, n.i, n.j, n.k), idx) = idx;
    return idx;
  }
  // Root cell (0, i, j, k), classified on first use. -1 when the budget stops the search.
  std::int32_t root(std::int64_t i, std::int64_t j, std::int64_t k) {
    const std::int32_t f = find(0, i, j, k);
    if (f >= 0) return f;
    if (std::llabs(i) >= kIndexLimit || std::llabs(j) >= kIndexLimit) {
      stop_ = Stop::resolution;
      return -1;
    }
    if (!charge()) return -1;
    Node n;
    n.i = i;
    n.j = j;
    n.k = k;
    n.cls = classify(n);
    return add(n);
  }
  // The existing node that is the cell (d, i, j, k) or its deepest existing ancestor. Every
  // refined node has all its children, so that ancestor (if shallower) is a leaf.
  std::int32_t locate(int d, std::int64_t i, std::int64_t j, std::int64_t k) {
    for (int e = d;; --e) {
      const std::int32_t f = find(e, i, j, k);
      if (f >= 0) return f;
      if (e == 0) return root(i, j, k);
      i >>= 1;  // floor division (arithmetic shift, C++20)
      j >>= 1;
      if (splits_theta(e - 1)) k >>= 1;
    }
  }
  // The leaves under node `idx` (a same-size neighbour of some cell X in direction (a, b, e))
  // whose closed boxes meet X: in each axis the children on X's side (a = +1: the neighbour is
  // on the high side of X, so its low-side children), both when the direction is 0.
  void collect(std::int32_t idx, int a, int b, int e, std::vector<std::int32_t>& out) const {
    const Node& n = nodes_[static_cast<std::size_t>(idx)];
    if (!n.refined) {
      out.push_back(idx);
      return;
    }
    const bool st = splits_theta(n.depth);
    const int i0 = a == -1 ? 1 : 0, i1 = a == 1 ? 0 : 1;
    const int j0 = b == -1 ? 1 : 0, j1 = b == 1 ? 0 : 1;
    const int k0 = !st ? 0 : (e == -1 ? 1 : 0), k1 = !st ? 0 : (e == 1 ? 0 : 1);
    for (int ci = i0; ci <= i1; ++ci)
      for (int cj = j0; cj <= j1; ++cj)
        for (int ck = k0; ck <= k1; ++ck) {
          const std::int32_t c = find(n.depth + 1, 2 * n.i + ci, 2 * n.j + cj, st ? 2 * n.k + ck : n.k);
          collect(c, a, b, e, out);
        }
  }
  // All leaves whose closed boxes meet the closed box of leaf `idx` (face = false; the 26
  // directions) or share a 2-dimensional piece of one of its faces (face = true; 6 directions).
  // Duplicates possible. False when the budget stops the search.
  bool neighbours(std::int32_t idx, bool face, std::vector<std::int32_t>& out) {
    out.clear();
    const Node n = nodes_[static_cast<std::size_t>(idx)];
    const std::int64_t nt = n_theta_[static_cast<std::size_t>(n.depth)];
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int e = -1; e <= 1; ++e) {
          const int nz = (a != 0) + (b != 0) + (e != 0);
          if (nz == 0 || (face && nz != 1)) continue;
          const std::int32_t m = locate(n.depth, n.i + a, n.j + b, (n.k + e + nt) % nt);
          if (m < 0) return false;
          if (nodes_[static_cast<std::size_t>(m)].depth == n.depth)
            collect(m, a, b, e, out);
          else
            out.push_back(m);
        }
    return true;
  }
  // The leaves touching leaf `idx` (corner adjacency, no duplicates), or with face = true only
  // those sharing a 2-dimensional face piece, copied to `out`. Lists are cached (with a face
  // bit per entry) and dropped when a member is split: splitting a leaf that does not touch
  // `idx` cannot create children touching it, and root cells touching `idx` were created when
  // the list was computed, so a list is exact until one of its members is split.
  static constexpr std::uint32_t kFaceBit = 0x80000000u;
  bool adjacent(std::int32_t idx, bool face, std::vector<std::int32_t>& out) {
    if (adj_.size() < nodes_.size()) adj_.resize(nodes_.size());
    if (!adj_[static_cast<std::size_t>(idx)].computed) {
      if (!neighbours(idx, false, out)) return false;
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
      if (arena_.size() > 4 * live_ + (std::size_t{1} << 20)) compact();
      if (adj_.size() < nodes_.size()) adj_.resize(nodes_.size());  // roots made on the way
      AdjRef& r = adj_[static_cast<std::size_t>(idx)];
      r.off = arena_.size();
      r.cnt = static_cast<std::uint32_t>(out.size());
      r.computed = true;
      live_ += r.cnt;
      const Node a = nodes_[static_cast<std::size_t>(idx)];
      for (std::int32_t v : out)
        arena_.push_back(static_cast<std::uint32_t>(v) |
                         (shares_face(a, nodes_[static_cast<std::size_t>(v)]) ? kFaceBit : 0u));
    }
    const AdjRef& ref = adj_[static_cast<std::size_t>(idx)];
    out.clear();
    for (std::uint32_t q = 0; q < ref.cnt; ++q) {
      const std::uint32_t e = arena_[ref.off + q];
      if (!face || (e & kFaceBit)) out.push_back(static_cast<std::int32_t>(e & ~kFaceBit));
    }
    return true;
  }
  // Drop the cached lists that contain leaf `idx` (its own list names exactly them).
  void invalidate_around(std::int32_t idx) {
    AdjRef& r = adj_[static_cast<std::size_t>(idx)];
    for (std::uint32_t q = 0; q < r.cnt; ++q) {
      AdjRef& o = adj_[arena_[r.off + q] & ~kFaceBit];
      if (o.computed) live_ -= o.cnt;
      o.computed = false;
    }
    if (r.computed) live_ -= r.cnt;
    r.computed = false;
  }
  void compact() {
    std::vector<std::uint32_t> fresh;
    fresh.reserve(2 * live_);
    for (AdjRef& r : adj_) {
      if (!r.computed) continue;
      const std::size_t off = fresh.size();
      fresh.insert(fresh.end(), arena_.begin() + static_cast<std::ptrdiff_t>(r.off),
                   arena_.begin() + static_cast<std::ptrdiff_t>(r.off + r.cnt));
      r.off = off;
    }
    arena_ = std::move(fresh);
  }
  // Two touching leaves share a face piece of positive area iff in exactly one axis their
  // closed intervals only touch (in the other two they overlap with positive length). Compared
  // exactly in integer units of the deeper cell (theta on the circle of n_theta cells).
  bool shares_face(const Node& a, const Node& b) const {
    const int d = std::max(a.depth, b.depth);
    const std::int64_t sa = std::int64_t{1} << (d - a.depth), sb = std::int64_t{1} << (d - b.depth);
    const std::int64_t nd = n_theta_[static_cast<std::size_t>(d)];
    const std::int64_t ta = nd / n_theta_[static_cast<std::size_t>(a.depth)], tb = nd / n_theta_[static_cast<std::size_t>(b.depth)];
    auto overlaps = [](std::int64_t a0, std::int64_t a1, std::int64_t b0, std::int64_t b1) {
      return std::max(a0, b0) < std::min(a1, b1);
    };
    int touching = 0;
    if (!overlaps(a.i * sa, (a.i + 1) * sa, b.i * sb, (b.i + 1) * sb)) ++touching;
    if (!overlaps(a.j * sa, (a.j + 1) * sa, b.j * sb, (b.j + 1) * sb)) ++touching;
    bool t_overlap = false;
    for (std::int64_t s : {-nd, std::int64_t{0}, nd})
      t_overlap = t_overlap || overlaps(a.k * ta, (a.k + 1) * ta, b.k * tb + s, (b.k + 1) * tb + s);
    if (!t_overlap) ++touching;
    return touching == 1;
  }

  // Split leaf `idx` into its 4 or 8 children (all classified before any is inserted, so the
  // hierarchy stays complete when the budget runs out).
  bool refine(std::int32_t idx) {
    const Node p = nodes_[static_cast<std::size_t>(idx)];
    if (p.refined || p.depth >= max_depth_) return true;
    if (std::llabs(2 * p.i + 1) >= kIndexLimit || std::llabs(2 * p.j + 1) >= kIndexLimit) {
      stop_ = Stop::resolution;
      return false;
    }
    const bool st = splits_theta(p.depth);
    Node kids[8];
    int nk = 0;
    for (int ci = 0; ci < 2; ++ci)
      for (int cj = 0; cj < 2; ++cj)
        for (int ck = 0; ck < (st ? 2 : 1); ++ck) {
          if (!charge()) return false;
          Node c;
          c.depth = p.depth + 1;
          c.i = 2 * p.i + ci;
          c.j = 2 * p.j + cj;
          c.k = st ? 2 * p.k + ck : p.k;
          c.cls = classify(c);
          kids[nk++] = c;
        }
    // The lists naming this leaf become wrong once it is split.
    if (!adjacent(idx, false, scratch2_)) return false;
    invalidate_around(idx);
    for (int q = 0; q < nk; ++q) add(kids[q]);
    nodes_[static_cast<std::size_t>(idx)].refined = true;
    deepest_ = std::max(deepest_, p.depth + 1);
    return true;
  }

  // Does cell (d, i, j, k) contain the identity (offset h0 from the lattice origin in x and y,
  // D_0 / 2 in theta)? At depth d >= 1, h0 = 2^(d-1) w_d and D_0 / 2 = (n_d / (2 n_0)) D_d.
  bool holds_identity_x(int d, std::int64_t i) const {
    if (d == 0) return i == 0;
    const double m = std::ldexp(1.0, d - 1);
    return static_cast<double>(i) <= m && m <= static_cast<double>(i + 1);
  }
  bool holds_identity_t(int d, std::int64_t k) const {
    const double n0 = static_cast<double>(n_theta_[0]), nd = static_cast<double>(n_theta_[static_cast<std::size_t>(d)]);
    return static_cast<double>(k) * 2 * n0 <= nd && nd <= static_cast<double>(k + 1) * 2 * n0;
  }
  // Leaves containing the pose at theta = 0 whose reference point is c + (ox, oy) (the identity:
  // ox = oy = 0); all of them, or only the first found when `all` is false.
  void leaves_at(double ox, double oy, bool all, std::vector<std::int32_t>& out) {
    out.clear();
    const double ux = ox + h0_, uy = oy + h0_;
    const std::int32_t r = root(static_cast<std::int64_t>(std::floor(ux / w(0))),
                                static_cast<std::int64_t>(std::floor(uy / w(0))), 0);
    if (r < 0) return;
    std::vector<std::int32_t> stack{r};
    while (!stack.empty()) {
      const std::int32_t idx = stack.back();
      stack.pop_back();
      const Node& n = nodes_[static_cast<std::size_t>(idx)];
      if (!n.refined) {
        out.push_back(idx);
        if (!all) return;
        continue;
      }
      const bool st = splits_theta(n.depth);
      const int d = n.depth + 1;
      const double wd = w(d);
      for (int ci = 0; ci < 2; ++ci)
        for (int cj = 0; cj < 2; ++cj)
          for (int ck = 0; ck < (st ? 2 : 1); ++ck) {
            const std::int64_t i = 2 * n.i + ci, j = 2 * n.j + cj, k = st ? 2 * n.k + ck : n.k;
            const bool inx = static_cast<double>(i) * wd <= ux && ux <= static_cast<double>(i + 1) * wd;
            const bool iny = static_cast<double>(j) * wd <= uy && uy <= static_cast<double>(j + 1) * wd;
            if (inx && iny && holds_identity_t(d, k)) stack.push_back(find(d, i, j, k));
          }
    }
  }

  bool escape(std::vector<Pose>& path);
  void reconstruct(const std::vector<std::int32_t>& leaves, const std::vector<Pose>& prefix,
                   std::vector<Pose>& path) const;
  void add_starts();
  // 0-1 BFS over leaves that are not surely blocked (cost 1 per mixed leaf entered) from
  // `sources`, restricted to nodes with allowed[v] < kInf when `allowed` is given. Targets
  // (leaves meeting the shell region) are reached but not expanded.
  bool sweep(const std::vector<std::int32_t>& sources, bool face, const std::vector<std::int32_t>* allowed,
             std::vector<std::int32_t>& dist, std::vector<std::int32_t>* targets);

  Pose user_pose(double ox, double oy, double theta) const {
    // t = t' - R(theta) c with t' = c + (ox, oy): t = (ox, oy) + (I - R(theta)) c, exactly
    // (ox, oy) at theta = 0.
    const double c = std::cos(theta), s = std::sin(theta);
    const double rx = scene_.ref_x(), ry = scene_.ref_y();
    return {ox + (rx - (c * rx - s * ry)), oy + (ry - (s * rx + c * ry)), theta};
  }

  const Polygon& polygon_;
  const std::vector<Point2>& fingers_;
  const std::vector<double>& radii_;
  const Scene& scene_;
  double h0_;
  const std::vector<std::int64_t>& n_theta_;
  const SearchOptions& opt_;
  Clock::time_point t0_;
  int max_depth_;
  int deepest_ = 0;
  std::size_t cells_ = 0;
  std::uint64_t ticks_ = 0;
  Stop stop_ = Stop::none;
  std::vector<Node> nodes_;
  NodeMap map_{Key{}};
  std::uint32_t stamp_ = 0;
  // Escape starts that leave the identity by an exactly verified translation (offsets of q1,
  // and the free leaf it lands in; free leaves are never split, so the entry stays valid).
  struct Start {
    std::int32_t leaf;
    Pose q1;
  };
  std::vector<Start> translated_starts_;
  int start_depth_tried_ = -1;
  std::vector<std::int32_t> scratch_, scratch2_;
  struct AdjRef {
    std::size_t off = 0;
    std::uint32_t cnt = 0;
    bool computed = false;
  };
  std::vector<AdjRef> adj_;
  std::vector<std::uint32_t> arena_;
  std::size_t live_ = 0;
};

// When no leaf containing the identity is surely free (a finger touches P, or the clearance is
// below the resolution reached there), try pure translations q1 at theta = 0 into surely-free
// leaves, proven free exactly (as the uniform search does per level): the push direction, then
// the 16 ring directions, at lengths w, 2w, 4w for the width w of the finest leaf holding the
// identity. Tried once per depth of that leaf.
void Adaptive::add_starts() {
  std::vector<std::int32_t> id;
  leaves_at(0, 0, true, id);
  int d = 0;
  for (std::int32_t x : id) {
    if (nodes_[static_cast<std::size_t>(x)].cls == BoxClass::free) return;
    d = std::max(d, nodes_[static_cast<std::size_t>(x)].depth);
  }
  if (id.empty() || d <= start_depth_tried_) return;
  start_depth_tried_ = d;
  static const int ring[16][2] = {{2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {-1, 2}, {-2, 2}, {-2, 1},
                                  {-2, 0}, {-2, -1}, {-2, -2}, {-1, -2}, {0, -2}, {1, -2}, {2, -2}, {2, -1}};
  const double wd = w(d);
  int exact_tests = 0, found = 0;
  std::vector<std::int32_t> at;
  auto attempt = [&](double qx, double qy) {
    leaves_at(qx, qy, false, at);
    if (at.empty() || nodes_[static_cast<std::size_t>(at[0])].cls != BoxClass::free) return;
    ++exact_tests;
    if (scene_.translation_is_free_exact(0, 0, qx, qy)) {
      translated_starts_.push_back({at[0], Pose{qx, qy, 0.0}});
      ++found;
    }
  };
  double px, py;
  if (scene_.push_direction(wd, px, py))
    for (double len : {wd, 2 * wd, 4 * wd})
      if (found < 2 && stop_ == Stop::none) attempt(len * px, len * py);
  for (double len : {wd, 2 * wd, 4 * wd})
    for (int q = 0; q < 16 && found < 2 && exact_tests < 12 && stop_ == Stop::none; ++q)
      attempt(0.5 * len * ring[q][0], 0.5 * len * ring[q][1]);
}

bool Adaptive::escape(std::vector<Pose>& path) {
  ++stamp_;
  struct Rec {
    std::int32_t node, parent, start;
  };
  std::vector<Rec> recs;
  std::vector<std::vector<Pose>> prefixes;
  using Item = std::pair<double, std::int32_t>;  // (distance to go, record)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  auto seed = [&](std::int32_t leaf, std::vector<Pose> prefix) {
    Node& n = nodes_[static_cast<std::size_t>(leaf)];
    if (n.cls != BoxClass::free || n.refined || n.seen == stamp_) return;
    n.seen = stamp_;
    prefixes.push_back(std::move(prefix));
    recs.push_back({leaf, -1, static_cast<std::int32_t>(prefixes.size() - 1)});
    open.push({to_shell(n), static_cast<std::int32_t>(recs.size() - 1)});
  };
  std::vector<std::int32_t> id;
  leaves_at(0, 0, true, id);
  for (std::int32_t x : id) seed(x, {Pose{0, 0, 0}});
  if (open.empty()) {
    add_starts();
    for (const Start& s : translated_starts_) seed(s.leaf, {Pose{0, 0, 0}, s.q1});
  }
  std::vector<std::int32_t> nb;
  while (!open.empty()) {
    const std::int32_t r = open.top().second;
    open.pop();
    const Rec rec = recs[static_cast<std::size_t>(r)];
    const Node n = nodes_[static_cast<std::size_t>(rec.node)];
    if (scene_.in_shell(scene_.ref_x() + xmid(n), scene_.ref_y() + ymid(n))) {
      std::vector<std::int32_t> chain;
      std::int32_t q = r;
      for (; recs[static_cast<std::size_t>(q)].parent >= 0; q = recs[static_cast<std::size_t>(q)].parent)
        chain.push_back(recs[static_cast<std::size_t>(q)].node);
      chain.push_back(recs[static_cast<std::size_t>(q)].node);
      std::reverse(chain.begin(), chain.end());
      reconstruct(chain, prefixes[static_cast<std::size_t>(recs[static_cast<std::size_t>(q)].start)], path);
      return true;
    }
    if (!tick() || !adjacent(rec.node, true, nb)) return false;
    for (std::int32_t v : nb) {
      Node& m = nodes_[static_cast<std::size_t>(v)];
      if (m.cls != BoxClass::free || m.seen == stamp_) continue;
      m.seen = stamp_;
      recs.push_back({v, r, rec.start});
      open.push({to_shell(m), static_cast<std::int32_t>(recs.size() - 1)});
    }
  }
  return false;
}

// The motion through face-adjacent free leaves L0, L1, ...: the prefix (identity, maybe q1),
// then centre(L0), and for each step the centre of the common face piece (in both closed
// leaves) and the next centre. Each straight piece lies in one free leaf (convex). Angles are
// unwrapped along the way; pieces are cut into steps of at most a quarter of the leaf's angle
// width, since a straight segment in (t', theta) is an arc in the user's coordinates.
void Adaptive::reconstruct(const std::vector<std::int32_t>& leaves, const std::vector<Pose>& prefix,
                           std::vector<Pose>& path) const {
  path = prefix;
  struct P3 {
    double x, y, t;
  };
  // The last prefix pose as offsets from c at theta = 0 (identity: 0; q1: its translation).
  P3 cur{prefix.back().x, prefix.back().y, 0.0};
  auto go = [&](const P3& to, double dtheta) {
    const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(to.t - cur.t) / (0.25 * dtheta))));
    for (int s = 1; s <= steps; ++s) {
      const double f = static_cast<double>(s) / steps;
      const P3 p = s == steps ? to : P3{cur.x + f * (to.x - cur.x), cur.y + f * (to.y - cur.y), cur.t + f * (to.t - cur.t)};
      path.push_back(user_pose(p.x, p.y, p.t));
    }
    cur = to;
  };
  double shift = 0;  // unwrapping of theta for the current leaf
  for (std::size_t q = 0; q < leaves.size(); ++q) {
    const Node& b = nodes_[static_cast<std::size_t>(leaves[q])];
    if (q > 0) {
      const Node& a = nodes_[static_cast<std::size_t>(leaves[q - 1])];
      double best = INFINITY, sb = shift;
      for (double s : {-kTwoPi, 0.0, kTwoPi}) {
        const double d = std::fabs(tmid(b) + shift + s - (tmid(a) + shift));
        if (d < best) {
          best = d;
          sb = shift + s;
        }
      }
      const double ax0 = xlo(a), ax1 = ax0 + w(a.depth), bx0 = xlo(b), bx1 = bx0 + w(b.depth);
      const double ay0 = ylo(a), ay1 = ay0 + w(a.depth), by0 = ylo(b), by1 = by0 + w(b.depth);
      const double at0 = tlo(a) + shift, at1 = at0 + dth(a.depth), bt0 = tlo(b) + sb, bt1 = bt0 + dth(b.depth);
      const P3 face{0.5 * (std::max(ax0, bx0) + std::min(ax1, bx1)), 0.5 * (std::max(ay0, by0) + std::min(ay1, by1)),
                    0.5 * (std::max(at0, bt0) + std::min(at1, bt1))};
      go(face, dth(a.depth));
      shift = sb;
    }
    go(P3{xmid(b), ymid(b), tmid(b) + shift}, dth(b.depth));
  }
}

bool Adaptive::sweep(const std::vector<std::int32_t>& sources, bool face, const std::vector<std::int32_t>* allowed,
                     std::vector<std::int32_t>& dist, std::vector<std::int32_t>* targets) {
  dist.assign(nodes_.size(), kInf);
  std::deque<std::pair<std::int32_t, std::int32_t>> dq;
  auto cost = [&](std::int32_t v) { return nodes_[static_cast<std::size_t>(v)].cls == BoxClass::mixed ? 1 : 0; };
  for (std::int32_t s : sources) {
    if (nodes_[static_cast<std::size_t>(s)].cls == BoxClass::blocked) continue;
    const std::int32_t c = cost(s);
    if (c < dist[static_cast<std::size_t>(s)]) {
      dist[static_cast<std::size_t>(s)] = c;
      dq.push_back({s, c});
    }
  }
  std::vector<std::int32_t>& nb = scratch_;
  while (!dq.empty()) {
    const auto [u, du] = dq.front();
    dq.pop_front();
    if (du > dist[static_cast<std::size_t>(u)]) continue;
    if (meets_shell(nodes_[static_cast<std::size_t>(u)])) {
      if (targets) targets->push_back(u);
      if (!allowed) continue;  // forward sweeps stop at the shell
    }
    if (!tick() || !adjacent(u, face, nb)) return false;
    if (dist.size() < nodes_.size()) dist.resize(nodes_.size(), kInf);  // roots made on the way
    for (std::int32_t v : nb) {
      const Node& m = nodes_[static_cast<std::size_t>(v)];
      if (m.cls == BoxClass::blocked) continue;
      if (allowed && (static_cast<std::size_t>(v) >= allowed->size() || (*allowed)[static_cast<std::size_t>(v)] == kInf))
        continue;
      const std::int32_t c = cost(v), nd = du + c;
      if (nd < dist[static_cast<std::size_t>(v)]) {
        dist[static_cast<std::size_t>(v)] = nd;
        if (c == 0)
          dq.push_front({v, nd});
        else
          dq.push_back({v, nd});
      }
    }
  }
  return true;
}

SearchResult Adaptive::run() {
  SearchResult res;
  bool verify_failed = false;
  std::string reason;
  std::vector<std::int32_t> din, dout, fin, fout, targets, ftargets, id, pick;
  for (;;) {
    if (opt_.progress &&
        !opt_.progress(SearchProgress{deepest_, cells_, std::chrono::duration<double>(Clock::now() - t0_).count()})) {
      stop_ = Stop::cancelled;
      break;
    }
    // 1. An escape through surely-free leaves, re-verified independently.
    std::vector<Pose> path;
    if (escape(path)) {
      if (verify_escape(polygon_, fingers_, radii_, path)) {
        res.verdict = CageVerdict::not_caging;
        res.escape_path = std::move(path);
        res.reason = "escape path through surely-free cells, re-verified";
        break;
      }
      verify_failed = true;  // would be a bug; never reported as a verdict
    }
    if (stop_ != Stop::none) break;
    // 2. The flood (corner-connected) with, per leaf, the fewest mixed leaves on a path from
    // the identity's leaves.
    leaves_at(0, 0, true, id);
    if (stop_ != Stop::none) break;
    // The identity is free, so no leaf holding it is surely blocked; without a flooded start
    // leaf there would be no proof, so never conclude anything then.
    if (std::none_of(id.begin(), id.end(),
                     [&](std::int32_t x) { return nodes_[static_cast<std::size_t>(x)].cls != BoxClass::blocked; }))
      break;
    targets.clear();
    if (!sweep(id, false, nullptr, din, &targets)) break;
    if (targets.empty()) {
      res.verdict = CageVerdict::caging;
      res.reason = "flood over not-surely-blocked cells closed inside the escape shell (adaptive grid)";
      break;
    }
    // 3. Leaves on the cheapest leak paths (fewest mixed leaves, corner-connected) and on the
    // cheapest escape candidates (face-connected) among those that can still be split.
    if (!sweep(targets, false, &din, dout, nullptr)) break;
    ftargets.clear();
    if (!sweep(id, true, nullptr, fin, &ftargets)) break;
    const bool have_face = !ftargets.empty();
    if (have_face && !sweep(ftargets, true, &fin, fout, nullptr)) break;
    const std::size_t n = din.size();
    std::int64_t best_c = kInf, best_f = kInf;
    auto splittable = [&](std::size_t v) {
      const Node& m = nodes_[v];
      return m.cls == BoxClass::mixed && !m.refined && m.depth < max_depth_;
    };
    auto path_cost = [&](const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b, std::size_t v) {
      if (v >= a.size() || v >= b.size() || a[v] == kInf || b[v] == kInf) return std::int64_t{kInf};
      return std::int64_t{a[v]} + b[v] - 1;
    };
    for (std::size_t v = 0; v < n; ++v) {
      if (!splittable(v)) continue;
      best_c = std::min(best_c, path_cost(din, dout, v));
      if (have_face) best_f = std::min(best_f, path_cost(fin, fout, v));
    }
    // Only the cells on a cheapest path: a wider band (cost + 1) picks most of the flood's
    // mixed cells, since path costs are small integers (measured: 10-100 times more cells).
    pick.clear();
    for (std::size_t v = 0; v < n; ++v) {
      if (!splittable(v)) continue;
      if ((best_c < kInf && path_cost(din, dout, v) == best_c) ||
          (have_face && best_f < kInf && path_cost(fin, fout, v) == best_f))
        pick.push_back(static_cast<std::int32_t>(v));
    }
    if (pick.empty()) break;  // every leaf that matters is at the finest depth: undecided
    for (std::int32_t v : pick)
      if (!refine(v)) break;
    if (stop_ != Stop::none) break;
  }
  if (res.verdict == CageVerdict::unknown)
    res.reason = std::string(stop_reason(stop_)) + (verify_failed ? " (an escape path failed re-verification)" : "");
  res.level = deepest_;
  res.cell_size_xy = w(deepest_);
  res.cell_size_theta = dth(deepest_);
  res.cells_explored = cells_;
  return res;
}

}  // namespace

SearchResult adaptive_search(const Polygon& polygon, const std::vector<Point2>& fingers,
                             const std::vector<double>& radii, const Scene& scene, double h0,
                             const std::vector<std::int64_t>& n_theta, const SearchOptions& options,
                             std::chrono::steady_clock::time_point t0) {
  Adaptive a(polygon, fingers, radii, scene, h0, n_theta, options, t0);
  return a.run();
}

}  // namespace cagekit::certify::detail
