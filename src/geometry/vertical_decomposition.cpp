// SPDX-License-Identifier: GPL-3.0-or-later
// Vertical decomposition of box \ int(P) by a slab sweep (thesis section 2.2.3; point
// location as in section 2.2.4 with a slab structure). All decisions are exact orientation
// tests on input doubles or comparisons of exact rationals.
#include "cagekit/geometry/vertical_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "expansion.hpp"

namespace cagekit {
namespace {

// Exact orientation of input doubles: the predicates.hpp one (Shewchuk's stage-A filter,
// GMP otherwise) with an expansion stage in between, so that points exactly on segments --
// fingers on edges and walls, the degenerate queries of the two-finger structure -- need no
// rational arithmetic. Same sign in every case.
int orientation_fast(const Point2& a, const Point2& b, const Point2& c) {
  const double detleft = (b.x - a.x) * (c.y - a.y), detright = (b.y - a.y) * (c.x - a.x);
  const double det = detleft - detright, detsum = std::fabs(detleft) + std::fabs(detright);
  constexpr double eps = 1.1102230246251565e-16;  // 2^-53
  const double bound = (3.0 + 16.0 * eps) * eps * detsum;  // Shewchuk's stage A, as in predicates.cpp
  if (detsum > 1e-250 && detsum < 1e250 && std::isfinite(det)) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  using expansion::exact_range;
  if (exact_range(a.x) && exact_range(a.y) && exact_range(b.x) && exact_range(b.y) && exact_range(c.x) &&
      exact_range(c.y))
    return expansion::orientation_sign(a.x, a.y, b.x, b.y, c.x, c.y);
  return orientation(a, b, c);
}

}  // namespace

Exact VerticalDecomposition::segment_y(int s, const Exact& x) const {
  const Seg& g = seg_[s];
  if (g.a.x == g.b.x) return to_exact(g.a.y);
  const Exact ax = to_exact(g.a.x), ay = to_exact(g.a.y);
  return ay + (to_exact(g.b.y) - ay) * (x - ax) / (to_exact(g.b.x) - ax);
}

std::size_t VerticalDecomposition::slab_incidences() const {
  std::size_t k = 0;
  for (const auto& s : slab_seg_) k += s.size();
  return k;
}

VerticalDecomposition VerticalDecomposition::build(const Polygon& polygon, const BoundingBox& box) {
  const BoundingBox& pb = polygon.bbox();
  if (!(box.xmin < pb.xmin && box.ymin < pb.ymin && box.xmax > pb.xmax && box.ymax > pb.ymax))
    throw InputError(InputErrorCode::bad_parameter,
                     "vertical decomposition: the box must contain the polygon in its interior");
  VerticalDecomposition vd;
  vd.box_ = box;
  const int n = static_cast<int>(polygon.size());
  vd.seg_.resize(n + 2);
  for (int i = 0; i < n; ++i) {
    Point2 a = polygon.vertex(i), b = polygon.vertex(i + 1);
    if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
    vd.seg_[i] = {a, b};
  }
  const int bottom = n, top = n + 1;
  vd.seg_[bottom] = {{box.xmin, box.ymin}, {box.xmax, box.ymin}};
  vd.seg_[top] = {{box.xmin, box.ymax}, {box.xmax, box.ymax}};

  // Distinct abscissae.
  auto& xs = vd.xs_;
  xs.push_back(box.xmin);
  xs.push_back(box.xmax);
  for (int i = 0; i < n; ++i) xs.push_back(polygon.vertex(i).x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  const std::size_t m = xs.size() - 1;  // number of slabs
  auto xindex = [&](Coord x) {
    return static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x) - xs.begin());
  };

  // "s below t" for two segments spanning a common open slab (they do not cross there, since
  // P is simple and the box edges are outside P). Exact.
  const auto& seg = vd.seg_;
  auto below = [&seg](int s, int t) {
    if (s == t) return false;
    const Seg& S = seg[s];
    const Seg& T = seg[t];
    if (S.a.x >= T.a.x) {
      const int o = orientation_fast(T.a, T.b, S.a);
      if (o != 0) return o < 0;
      return orientation_fast(T.a, T.b, S.b) < 0;  // shared left endpoint
    }
    const int o = orientation_fast(S.a, S.b, T.a);
    if (o != 0) return o > 0;
    return orientation_fast(S.a, S.b, T.b) > 0;
  };

  // Sweep over slabs with an ordered active set.
  std::vector<std::vector<int>> starts(xs.size()), ends(xs.size());
  for (int s = 0; s < n + 2; ++s) {
    if (seg[s].a.x == seg[s].b.x) continue;  // vertical: never crosses an open slab
    starts[xindex(seg[s].a.x)].push_back(s);
    ends[xindex(seg[s].b.x)].push_back(s);
  }
  // Polygon vertices per abscissa, sorted by y (for the "vertex on the wall" test).
  std::vector<std::vector<Point2>> verts_at(xs.size());
  for (int i = 0; i < n; ++i) verts_at[xindex(polygon.vertex(i).x)].push_back(polygon.vertex(i));
  for (auto& v : verts_at)
    std::sort(v.begin(), v.end(), [](const Point2& p, const Point2& q) { return p.y < q.y; });

  std::set<int, decltype(below)> active(below);
  vd.slab_seg_.resize(m);
  vd.slab_cell_.resize(m);
  std::map<std::pair<int, int>, int> open_prev, open_cur;
  for (std::size_t i = 0; i < m; ++i) {
    for (int s : ends[i]) active.erase(s);
    for (int s : starts[i]) active.insert(s);
    auto& L = vd.slab_seg_[i];
    L.assign(active.begin(), active.end());
    if (L.size() < 2 || L.front() != bottom || L.back() != top || L.size() % 2 != 0)
      throw std::logic_error("vertical decomposition: inconsistent slab");
    auto& C = vd.slab_cell_[i];
    C.assign(L.size() - 1, -1);
    open_cur.clear();
    const auto& vat = verts_at[i];
    for (std::size_t j = 0; j + 1 < L.size(); j += 2) {
      const int lo = L[j], hi = L[j + 1];
      int cell = -1;
      auto it = open_prev.find({lo, hi});
      if (it != open_prev.end()) {
        // Continue the trapezoid unless a polygon vertex at xs[i] lies on the vertical segment
        // between lo and hi (a wall starts there). lo and hi both cross xs[i], so such a vertex
        // is strictly between them.
        auto first_above = std::partition_point(vat.begin(), vat.end(), [&](const Point2& v) {
          return orientation_fast(seg[lo].a, seg[lo].b, v) <= 0;
        });
        const bool blocked =
            first_above != vat.end() && orientation_fast(seg[hi].a, seg[hi].b, *first_above) < 0;
        if (!blocked) cell = it->second;
      }
      if (cell < 0) {
        cell = static_cast<int>(vd.cells_.size());
        VdCell c;
        c.x_left = xs[i];
        c.lower = lo;
        c.upper = hi;
        vd.cells_.push_back(std::move(c));
      }
      vd.cells_[cell].x_right = xs[i + 1];
      C[j] = cell;
      open_cur[{lo, hi}] = cell;
    }
    std::swap(open_prev, open_cur);
  }

  // Vertices of the complex: polygon vertices, box corners, cell corners.
  std::map<std::pair<Coord, Exact>, int> vid;
  std::vector<std::vector<int>> on_seg(n + 2);
  std::vector<std::vector<int>> at_x(xs.size());
  auto vertex_id = [&](Coord x, const Exact& y) {
    auto [it, inserted] = vid.try_emplace({x, y}, static_cast<int>(vd.vertices_.size()));
    if (inserted) {
      VdVertex v;
      v.x = x;
      v.y = y;
      v.approx = {x, y.get_d()};
      v.on_box = x == box.xmin || x == box.xmax || y == to_exact(box.ymin) || y == to_exact(box.ymax);
      vd.vertices_.push_back(std::move(v));
      at_x[xindex(x)].push_back(it->second);
    }
    return it->second;
  };
  auto add_on_seg = [&](int s, int v) { on_seg[s].push_back(v); };
  for (int i = 0; i < n; ++i) {
    const Point2& p = polygon.vertex(i);
    const int v = vertex_id(p.x, to_exact(p.y));
    add_on_seg(i, v);
    add_on_seg((i + n - 1) % n, v);
  }
  {
    const int c0 = vertex_id(box.xmin, to_exact(box.ymin)), c1 = vertex_id(box.xmax, to_exact(box.ymin));
    const int c2 = vertex_id(box.xmax, to_exact(box.ymax)), c3 = vertex_id(box.xmin, to_exact(box.ymax));
    add_on_seg(bottom, c0);
    add_on_seg(bottom, c1);
    add_on_seg(top, c2);
    add_on_seg(top, c3);
  }
  struct Corners {
    int bl, br, tr, tl;
    Exact ylo_l, ylo_r, yhi_l, yhi_r;
  };
  std::vector<Corners> corners(vd.cells_.size());
  for (std::size_t c = 0; c < vd.cells_.size(); ++c) {
    VdCell& cell = vd.cells_[c];
    Corners& k = corners[c];
    const Exact xl = to_exact(cell.x_left), xr = to_exact(cell.x_right);
    k.ylo_l = vd.segment_y(cell.lower, xl);
    k.ylo_r = vd.segment_y(cell.lower, xr);
    k.yhi_l = vd.segment_y(cell.upper, xl);
    k.yhi_r = vd.segment_y(cell.upper, xr);
    k.bl = vertex_id(cell.x_left, k.ylo_l);
    k.br = vertex_id(cell.x_right, k.ylo_r);
    k.tr = vertex_id(cell.x_right, k.yhi_r);
    k.tl = vertex_id(cell.x_left, k.yhi_l);
    vd.cells_[c].corner[0] = k.bl;
    vd.cells_[c].corner[1] = k.br;
    vd.cells_[c].corner[2] = k.tr;
    vd.cells_[c].corner[3] = k.tl;
    add_on_seg(cell.lower, k.bl);
    add_on_seg(cell.lower, k.br);
    add_on_seg(cell.upper, k.tr);
    add_on_seg(cell.upper, k.tl);
  }
  const auto& V = vd.vertices_;
  for (auto& l : on_seg) {
    std::sort(l.begin(), l.end(), [&](int a, int b) { return V[a].x < V[b].x || (V[a].x == V[b].x && V[a].y < V[b].y); });
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  for (auto& l : at_x) std::sort(l.begin(), l.end(), [&](int a, int b) { return V[a].y < V[b].y; });

  // Refined cell boundaries (counterclockwise).
  for (std::size_t c = 0; c < vd.cells_.size(); ++c) {
    VdCell& cell = vd.cells_[c];
    const Corners& k = corners[c];
    std::vector<int> b;
    auto seg_range = [&](int s, Coord x0, Coord x1, bool ascending) {
      const auto& l = on_seg[s];
      auto lo = std::upper_bound(l.begin(), l.end(), x0, [&](Coord x, int v) { return x < V[v].x; });
      auto hi = std::lower_bound(l.begin(), l.end(), x1, [&](int v, Coord x) { return V[v].x < x; });
      if (lo >= hi) return;
      if (ascending) {
        for (auto it = lo; it != hi; ++it) b.push_back(*it);
      } else {
        for (auto it = hi; it != lo;) b.push_back(*--it);
      }
    };
    auto wall_range = [&](Coord x, const Exact& y0, const Exact& y1, bool ascending) {
      const auto& l = at_x[xindex(x)];
      auto lo = std::upper_bound(l.begin(), l.end(), y0, [&](const Exact& y, int v) { return y < V[v].y; });
      auto hi = std::lower_bound(l.begin(), l.end(), y1, [&](int v, const Exact& y) { return V[v].y < y; });
      if (lo >= hi) return;
      if (ascending) {
        for (auto it = lo; it != hi; ++it) b.push_back(*it);
      } else {
        for (auto it = hi; it != lo;) b.push_back(*--it);
      }
    };
    b.push_back(k.bl);
    seg_range(cell.lower, cell.x_left, cell.x_right, true);
    b.push_back(k.br);
    wall_range(cell.x_right, k.ylo_r, k.yhi_r, true);
    b.push_back(k.tr);
    seg_range(cell.upper, cell.x_left, cell.x_right, false);
    b.push_back(k.tl);
    wall_range(cell.x_left, k.ylo_l, k.yhi_l, false);
    std::vector<int> out;
    for (int v : b)
      if (out.empty() || out.back() != v) out.push_back(v);
    while (out.size() > 1 && out.back() == out.front()) out.pop_back();
    if (out.size() < 3) throw std::logic_error("vertical decomposition: degenerate cell");
    cell.boundary = std::move(out);
  }

  // Edges of the complex.
  std::map<std::pair<int, int>, int> eid;
  vd.vertex_cells_.assign(V.size(), {});
  for (std::size_t c = 0; c < vd.cells_.size(); ++c) {
    const auto& b = vd.cells_[c].boundary;
    for (std::size_t i = 0; i < b.size(); ++i) {
      vd.vertex_cells_[b[i]].push_back(static_cast<int>(c));
      const int u = b[i], w = b[(i + 1) % b.size()];
      auto [it, inserted] = eid.try_emplace({std::min(u, w), std::max(u, w)}, static_cast<int>(vd.edges_.size()));
      if (inserted) {
        vd.edges_.push_back({std::min(u, w), std::max(u, w), static_cast<int>(c), -1});
      } else {
        VdEdge& e = vd.edges_[it->second];
        if (e.cell_b != -1) throw std::logic_error("vertical decomposition: edge in three cells");
        e.cell_b = static_cast<int>(c);
      }
    }
  }
  vd.vertex_edges_.assign(V.size(), {});
  for (std::size_t e = 0; e < vd.edges_.size(); ++e) {
    vd.vertex_edges_[vd.edges_[e].u].push_back(static_cast<int>(e));
    vd.vertex_edges_[vd.edges_[e].v].push_back(static_cast<int>(e));
  }
  return vd;
}

int VerticalDecomposition::locate_in_slab(std::size_t slab, const Point2& p) const {
  const auto& L = slab_seg_[slab];
  auto above_or_on = [&](int s) { return orientation_fast(seg_[s].a, seg_[s].b, p) >= 0; };
  const auto it = std::partition_point(L.begin(), L.end(), above_or_on);
  const long J = static_cast<long>(it - L.begin()) - 1;
  if (J < 0) return -1;
  const long k = static_cast<long>(L.size());
  if (J == k - 1) return orientation_fast(seg_[L[J]].a, seg_[L[J]].b, p) == 0 ? slab_cell_[slab][J - 1] : -1;
  if (J % 2 == 0) return slab_cell_[slab][J];
  if (orientation_fast(seg_[L[J]].a, seg_[L[J]].b, p) == 0) return slab_cell_[slab][J - 1];
  return -1;
}

int VerticalDecomposition::locate(const Point2& p) const {
  if (p.x < xs_.front() || p.x > xs_.back() || p.y < box_.ymin || p.y > box_.ymax) return -1;
  std::size_t i = static_cast<std::size_t>(std::upper_bound(xs_.begin(), xs_.end(), p.x) - xs_.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= slab_seg_.size()) i = slab_seg_.size() - 1;
  const int c = locate_in_slab(i, p);
  if (c >= 0) return c;
  if (p.x == xs_[i] && i > 0) return locate_in_slab(i - 1, p);
  return -1;
}

}  // namespace cagekit
