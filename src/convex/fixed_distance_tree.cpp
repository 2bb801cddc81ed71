// SPDX-License-Identifier: GPL-3.0-or-later
// The certified adaptive subdivision of (θ, c_x) (fixed_distance_tree.hpp; docs/convex.md,
// "Fixed base distance (chapter 8)"). Doubles only choose cells, shears and candidate heights;
// every certificate is an interval θ-walk on the whole box (FloatWalker::decide), and Lemma
// 6.2.10 (caging columns are intervals above P[θ]) turns one certified height per box into an
// answer for every height below (caging) or above (not caging).
#include "convex/fixed_distance_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cagekit::convex::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline double dn(double x) { return std::nextafter(x, -kInf); }
inline double up(double x) { return std::nextafter(x, kInf); }
inline double mid(double a, double b) { return 0.5 * (a + b); }

// A = cy - s cx, rounded outwards (s, cx, cy enclosures; s exact)
Iv sheared(const Iv& cx, const Iv& cy, double s) {
  const double p1 = s * cx.lo, p2 = s * cx.hi;
  const double plo = dn(std::min(p1, p2)), phi = up(std::max(p1, p2));
  return {dn(cy.lo - phi), up(cy.hi - plo)};
}

}  // namespace

struct TreeBuilder {
  const FloatWalker& W;
  double size;
  TreeOptions opt;
  CertifiedTree& out;
  std::size_t k = 0;
  std::size_t node_limit = 0;  // this segment's share of max_nodes

  struct Cert {
    TreeNode n;
    bool ok = false;
    double gap = kInf;
    bool outside = false;  // no sample of the box lies over P[θ]: do not split
    bool status_failed = false;  // c was not certainly above the edge over the box: shorten t
  };

  int call(const Iv& T, const Iv& X, double A, double s, WalkDetail& det) {
    ++out.stats.walker_calls;
    det = {};
    return W.decide(T, X, Iv{A, A}, nullptr, false, s, &det);
  }

  // y of edge j's line at x, orientation t (doubles)
  bool edge_y(std::size_t j, double t, double x, double& y) const {
    double xr, yr, xl, yl;
    W.vertex_at(k, j, t, xr, yr);
    W.vertex_at(k, (j + 1) % W.vertex_count(), t, xl, yl);
    if (!(xr - xl > 0)) return false;
    y = yl + (x - xl) * (yr - yl) / (xr - xl);
    return std::isfinite(y);
  }

  Cert certify(const Iv& T, const Iv& X) {
    Cert c;
    const double tm = mid(T.lo, T.hi), xm = mid(X.lo, X.hi);
    std::size_t j = 0;
    {
      int over = 0;
      for (double t : {T.lo, tm, T.hi})
        for (double x : {X.lo, xm, X.hi}) {
          std::size_t jj;
          over += W.chain_edge_at(k, t, x, jj);
        }
      if (over == 0) {
        c.outside = true;
        return c;
      }
    }
    if (!W.chain_edge_at(k, tm, xm, j) || !W.certainly_spans(k, j, T, X)) {
      ++out.stats.no_span;
      return c;
    }
    c.n.edge = static_cast<std::int32_t>(j);
    if (!W.edge_triangular(k, j)) {
      c.n.kind = 2;
      c.ok = true;
      c.gap = 0;
      return c;
    }
    double xr, yr, xl, yl;
    W.vertex_at(k, j, tm, xr, yr);
    W.vertex_at(k, (j + 1) % W.vertex_count(), tm, xl, yl);
    const double s = (yr - yl) / (xr - xl);
    if (!std::isfinite(s)) return c;
    double amax = -kInf, amin = kInf;
    for (double t : {T.lo, tm, T.hi})
      for (double x : {X.lo, xm, X.hi}) {
        double y;
        if (!edge_y(j, t, x, y)) return c;
        amax = std::max(amax, y - s * x), amin = std::min(amin, y - s * x);
      }
    // the interval enclosures over a t-range overestimate the chain's motion a few times
    const double a0 = amax + 0.1 * opt.tolerance * size + 2 * (amax - amin);
    WalkDetail det;
    int r = call(T, X, a0, s, det);
    if (r == 0 || det.span != static_cast<long>(j) || det.inside) {
      ++out.stats.undecided;
      c.status_failed = det.span < 0;
      return c;
    }
    c.n.kind = 1;
    c.n.shear = s;
    c.ok = true;
    if (r < 0) {
      c.n.has_free = true, c.n.free_from = a0;
      c.gap = a0 - amin;
      return c;
    }
    // caging just above the edge: find a non-caging height above, then narrow the gap
    const double step = opt.tolerance * size;
    double lo = a0, hi = kInf;
    for (int i = 0; i < 12; ++i) {
      const double a = a0 + step * std::pow(4.0, i);
      r = call(T, X, a, s, det);
      if (r > 0) {
        lo = a;
      } else if (r < 0 && !det.inside && det.span == static_cast<long>(j)) {
        hi = a;
        break;
      } else {
        break;
      }
    }
    for (int i = 0; i < opt.bisection_steps && std::isfinite(hi) && hi - lo > step; ++i) {
      const double m = mid(lo, hi);
      r = call(T, X, m, s, det);
      if (r > 0) lo = m;
      else if (r < 0 && !det.inside && det.span == static_cast<long>(j)) hi = m;
      else break;
    }
    c.n.has_cage = true, c.n.cage_to = lo;
    if (std::isfinite(hi)) c.n.has_free = true, c.n.free_from = hi;
    c.gap = hi - lo;
    return c;
  }

  // The sampled variation of the chain height (sheared by the slope at the centre) over the
  // box: what a certificate's gap cannot be smaller than.
  double variation(const Iv& T, const Iv& X) const {
    const double tm = mid(T.lo, T.hi), xm = mid(X.lo, X.hi);
    std::size_t j;
    if (!W.chain_edge_at(k, tm, xm, j)) return 0;
    double xr, yr, xl, yl;
    W.vertex_at(k, j, tm, xr, yr);
    W.vertex_at(k, (j + 1) % W.vertex_count(), tm, xl, yl);
    const double s = (yr - yl) / (xr - xl);
    double amax = -kInf, amin = kInf;
    for (double t : {T.lo, tm, T.hi}) {
      double y;
      if (!edge_y(j, t, xm, y)) return 0;
      amax = std::max(amax, y - s * xm), amin = std::min(amin, y - s * xm);
    }
    return std::isfinite(amax - amin) ? amax - amin : 0;
  }

  // where to split a box: (axis, value)
  std::pair<int, double> choose_split(const Iv& T, const Iv& X, bool status_failed) const {
    // first make the chain's motion over the t-range small against the tolerance
    if (variation(T, X) > 0.15 * opt.tolerance * size) return {0, mid(T.lo, T.hi)};
    const std::size_t n = W.vertex_count();
    const double tm = mid(T.lo, T.hi);
    const double tiny = 1e-9 * (X.hi - X.lo);
    double best_lo = kInf, best_hi = -kInf;
    bool covering = false;
    for (std::size_t v = 0; v < n; ++v) {
      if (!W.edge_upper(k, v) && !W.edge_upper(k, (v + n - 1) % n)) continue;  // not on the upper chain
      double lo = kInf, hi = -kInf;
      for (double t : {T.lo, tm, T.hi}) {
        double x, y;
        W.vertex_at(k, v, t, x, y);
        lo = std::min(lo, x), hi = std::max(hi, x);
      }
      const double pad = 1e-7 * size + 0.1 * (hi - lo);
      lo -= pad, hi += pad;
      if (hi <= X.lo || lo >= X.hi) continue;
      if (lo > X.lo + tiny) best_lo = std::min(best_lo, lo);
      else if (hi < X.hi - tiny) best_hi = std::max(best_hi, hi);
      else covering = true;
    }
    if (best_lo < X.hi) return {1, best_lo};
    if (best_hi > X.lo) return {1, best_hi};
    if (covering || status_failed) return {0, tm};
    const double wt = (T.hi - T.lo) * size * 2 / (1 + tm * tm);
    return wt > X.hi - X.lo ? std::pair<int, double>{0, tm} : std::pair<int, double>{1, mid(X.lo, X.hi)};
  }

  // Breadth first, so that a node budget cuts the whole segment at one resolution rather than
  // leaving its later part unrefined.
  std::uint32_t build(const Iv& T0, const Iv& X0) {
    struct Item {
      std::uint32_t id;
      Iv T, X;
      int depth;
    };
    const std::uint32_t root = static_cast<std::uint32_t>(out.nodes.size());
    out.nodes.emplace_back();
    std::vector<Item> queue{{root, T0, X0, 0}};
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Item it = queue[q];
      const Iv T = it.T, X = it.X;
      const Cert c = certify(T, X);
      if (c.ok) {
        out.nodes[it.id] = c.n;
        ++out.stats.certified;
      }
      const bool good = c.ok && c.gap <= opt.tolerance * size;
      if (c.ok && !good) ++out.stats.wide;
      if (c.outside) ++out.stats.outside;
      if (good || c.outside || it.depth >= opt.max_depth || out.nodes.size() + 2 > node_limit) continue;
      const auto [axis, v] = choose_split(T, X, c.status_failed);
      const Iv& B = axis == 0 ? T : X;
      if (!(v > B.lo && v < B.hi)) continue;
      // boxes far below the tolerance are not worth splitting (a vertex column, a tangency)
      const double tm = mid(T.lo, T.hi);
      const double width = axis == 0 ? (T.hi - T.lo) * size * 2 / (1 + tm * tm) : X.hi - X.lo;
      if (width < 0.02 * opt.tolerance * size) continue;
      const std::uint32_t l = static_cast<std::uint32_t>(out.nodes.size());
      out.nodes.emplace_back();
      out.nodes.emplace_back();
      out.nodes[it.id].axis = static_cast<std::int8_t>(axis);
      out.nodes[it.id].split = v;
      out.nodes[it.id].left = l;
      out.nodes[it.id].right = l + 1;
      if (axis == 0) {
        queue.push_back({l, {T.lo, v}, X, it.depth + 1});
        queue.push_back({l + 1, {v, T.hi}, X, it.depth + 1});
      } else {
        queue.push_back({l, T, {X.lo, v}, it.depth + 1});
        queue.push_back({l + 1, T, {v, X.hi}, it.depth + 1});
      }
    }
    return root;
  }
};

CertifiedTree CertifiedTree::build(const FloatWalker& W, double size, const TreeOptions& options) {
  CertifiedTree tree;
  tree.options = options;
  TreeBuilder b{W, size, options, tree};
  std::size_t intervals = 0;
  for (std::size_t s = 0; s < W.segment_count(); ++s) {
    const auto seg = W.segment(s);
    intervals = std::max(intervals, seg.interval + 1);
    if (!W.interval_defined(seg.interval)) continue;
    const double lo = seg.lo_infinite ? -options.t_clip : up(seg.lo.hi);
    const double hi = seg.hi_infinite ? options.t_clip : dn(seg.hi.lo);
    if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) continue;
    b.k = seg.interval;
    double xlo = kInf, xhi = -kInf;
    for (int i = 0; i <= 8; ++i) {
      const double t = lo + (hi - lo) * i / 8.0;
      for (std::size_t v = 0; v < W.vertex_count(); ++v) {
        double x, y;
        W.vertex_at(seg.interval, v, t, x, y);
        xlo = std::min(xlo, x), xhi = std::max(xhi, x);
      }
    }
    if (!(xlo < xhi) || !std::isfinite(xlo) || !std::isfinite(xhi)) continue;
    TreeRoot root;
    root.interval = seg.interval;
    root.t_lo = lo, root.t_hi = hi;
    root.x_lo = xlo - 1e-6 * size, root.x_hi = xhi + 1e-6 * size;
    b.node_limit = tree.nodes.size() + std::max<std::size_t>(options.max_nodes / std::max<std::size_t>(W.segment_count(), 1), 64);
    root.node = b.build({root.t_lo, root.t_hi}, {root.x_lo, root.x_hi});
    tree.roots.push_back(root);
  }
  tree.stats.nodes = tree.nodes.size();
  tree.index(std::max(intervals, W.interval_count()));
  return tree;
}

void CertifiedTree::index(std::size_t interval_count) {
  by_interval_.assign(interval_count, {});
  for (std::size_t r = 0; r < roots.size(); ++r)
    if (roots[r].interval < interval_count) by_interval_[roots[r].interval].push_back(static_cast<std::uint32_t>(r));
}

namespace {
// the verdict of one certificate for the query point (0: not decided by it)
int answer(const FloatWalker& W, std::size_t k, const TreeNode& n, const Iv& t, const Iv& cx, const Iv& cy) {
  if (n.kind == 2) return W.certainly_above_edge(k, static_cast<std::size_t>(n.edge), t, cx, cy, 0) ? -1 : 0;
  if (n.kind != 1) return 0;
  const Iv A = sheared(cx, cy, n.shear);
  if (n.has_free && A.lo > n.free_from) return -1;
  if (n.has_cage && A.hi <= n.cage_to && W.certainly_above_edge(k, static_cast<std::size_t>(n.edge), t, cx, A, n.shear))
    return 1;
  return 0;
}
}  // namespace

int CertifiedTree::query(const FloatWalker& W, std::size_t interval, const Iv& t, const Iv& cx, const Iv& cy) const {
  if (interval >= by_interval_.size()) return 0;
  for (const std::uint32_t r : by_interval_[interval]) {
    const TreeRoot& R = roots[r];
    if (!(t.lo >= R.t_lo && t.hi <= R.t_hi && cx.lo >= R.x_lo && cx.hi <= R.x_hi)) continue;
    std::uint32_t id = R.node, ancestor = 0;
    bool has_ancestor = false;
    for (;;) {
      const TreeNode& n = nodes[id];
      if (n.axis < 0) break;
      const Iv& c = n.axis == 0 ? t : cx;
      std::uint32_t next;
      if (c.hi <= n.split) next = n.left;
      else if (c.lo >= n.split) next = n.right;
      else break;
      if (n.kind != 0) ancestor = id, has_ancestor = true;
      id = next;
    }
    const int a = answer(W, interval, nodes[id], t, cx, cy);
    if (a != 0) return a;
    if (has_ancestor) return answer(W, interval, nodes[ancestor], t, cx, cy);
    return 0;
  }
  return 0;
}

bool CertifiedTree::verify(const FloatWalker& W, std::string* why) const {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  std::vector<char> seen(nodes.size(), 0);
  struct Item {
    std::uint32_t id;
    Iv T, X;
  };
  for (std::size_t r = 0; r < roots.size(); ++r) {
    const TreeRoot& R = roots[r];
    const std::string rn = "tree root " + std::to_string(r);
    if (R.interval >= W.interval_count() || !W.interval_defined(R.interval)) return fail(rn + ": bad interval");
    if (!(std::isfinite(R.t_lo) && std::isfinite(R.t_hi) && R.t_lo < R.t_hi && std::isfinite(R.x_lo) &&
          std::isfinite(R.x_hi) && R.x_lo < R.x_hi))
      return fail(rn + ": bad box");
    // the whole root box lies strictly inside the root's canonical interval
    const auto loc = W.locate(Iv{R.t_lo, R.t_hi});
    if (!loc || *loc != R.interval) return fail(rn + ": its t-range is not inside its canonical interval");
    if (R.node >= nodes.size()) return fail(rn + ": node index out of range");
    std::vector<Item> stack{{R.node, {R.t_lo, R.t_hi}, {R.x_lo, R.x_hi}}};
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      if (seen[it.id]) return fail("tree node " + std::to_string(it.id) + " is reached twice");
      seen[it.id] = 1;
      const TreeNode& n = nodes[it.id];
      const std::string nn = "tree node " + std::to_string(it.id);
      if (n.kind == 1 || n.kind == 2) {
        if (n.edge < 0 || static_cast<std::size_t>(n.edge) >= W.vertex_count()) return fail(nn + ": edge out of range");
        const std::size_t j = static_cast<std::size_t>(n.edge);
        if (!W.certainly_spans(R.interval, j, it.T, it.X)) return fail(nn + ": the edge does not span the box");
        if (n.kind == 2) {
          if (W.edge_triangular(R.interval, j)) return fail(nn + ": the edge is triangular");
        } else {
          if (!std::isfinite(n.shear) || (!n.has_cage && !n.has_free)) return fail(nn + ": bad certificate");
          if (n.has_cage) {
            WalkDetail det;
            if (!std::isfinite(n.cage_to) ||
                W.decide(it.T, it.X, Iv{n.cage_to, n.cage_to}, nullptr, false, n.shear, &det) != 1 ||
                det.span != n.edge || det.interval != static_cast<long>(R.interval))
              return fail(nn + ": the caging certificate does not hold");
          }
          if (n.has_free) {
            WalkDetail det;
            if (!std::isfinite(n.free_from) ||
                W.decide(it.T, it.X, Iv{n.free_from, n.free_from}, nullptr, false, n.shear, &det) != -1 ||
                det.inside || det.span != n.edge || det.interval != static_cast<long>(R.interval))
              return fail(nn + ": the non-caging certificate does not hold");
          }
        }
      } else if (n.kind != 0) {
        return fail(nn + ": unknown kind");
      }
      if (n.axis < 0) continue;
      if (n.axis > 1) return fail(nn + ": bad axis");
      const Iv& B = n.axis == 0 ? it.T : it.X;
      if (!(n.split > B.lo && n.split < B.hi)) return fail(nn + ": split outside its box");
      if (n.left >= nodes.size() || n.right >= nodes.size() || n.left <= it.id || n.right <= it.id)
        return fail(nn + ": child index out of range");
      if (n.axis == 0) {
        stack.push_back({n.left, {it.T.lo, n.split}, it.X});
        stack.push_back({n.right, {n.split, it.T.hi}, it.X});
      } else {
        stack.push_back({n.left, it.T, {it.X.lo, n.split}});
        stack.push_back({n.right, it.T, {n.split, it.X.hi}});
      }
    }
  }
  return true;
}

}  // namespace cagekit::convex::detail
