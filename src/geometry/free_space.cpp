// SPDX-License-Identifier: GPL-3.0-or-later
// F_r = R^2 \ int(P ⊕ D_r): components and the exact boundary of P_r, from the segment
// Voronoi diagram of P (free_space_voronoi.cpp). Method and numeric model:
// docs/numeric-model.md, section "Disk fingers: P ⊕ D_r and F_r".
//
// Notation: d(x) = dist(x, ∂P); a site is an open edge or a vertex of P; the Voronoi graph
// G is the union of the Voronoi edges (Delaunay edges of CGAL's segment Delaunay graph).
//  1. (Retraction.) Every free point x moves along the ray from its nearest boundary point
//     through x, d increasing, until it meets G; hence the components of F_r are those of
//     G ∩ {d >= r} outside P (medial-axis retraction).
//  2. (Unimodality.) On a Voronoi edge between sites A and B, d has no interior local
//     maximum: it is |x - p| along a point/point bisector or a parabola (minimum at the
//     midpoint / the parabola's vertex), linear or constant along an edge/edge bisector.
//     So an edge lies in F_r iff min_e d >= r, and its part with d >= r is attached to its
//     endpoints. The minimum is at an endpoint or at the rational point m(A, B) (midpoint of
//     the closest pair), which is inside the edge iff s(v1) s(v2) < 0 for a linear form s
//     that vanishes at m (exact signs at the algebraic endpoints v1, v2).
//  3. (Far frame.) Four segments far from P (farther than 2r + diam) are added so that all
//     Voronoi edges near P are bounded; the component touching the frame is the unbounded
//     component 0, and the frame's own boundary cycle is dropped.
//  4. (Boundary.) Inside the cell of site A, ∂P_r is the offset of A where the cell extends
//     at least r along the normal; walking A's cell counterclockwise, the level-r
//     crossings on its Voronoi edges alternate start/end of an offset piece. Each crossing
//     is the end of one site's piece and the start of the next site's piece, which chains
//     the pieces into the cycles of ∂P_r.
#include "cagekit/geometry/free_space.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "free_space_voronoi.hpp"

namespace cagekit {
namespace {

using detail::Voronoi;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

[[noreturn]] void internal(const std::string& what) {
  throw std::logic_error("free space: internal inconsistency: " + what);
}

Exact ex(double v) { return Exact(v); }

// The critical point of the bisector of two sites: where d is smallest on it (step 2).
struct Critical {
  bool exists = false;
  ExactPoint2 m;
  Exact tx, ty;      // s(x) = (x - m) . t separates the two sides of m on the bisector
  Exact delta2;      // d(m)^2
  bool branchy = false;  // two crossings at distance r on the bisector (PP, PS off-line)
};

}  // namespace

struct FreeSpace::Impl {
  Polygon polygon;
  double r = 0;
  Exact r2;
  std::size_t n = 0;
  std::unique_ptr<Voronoi> vor;
  Exact far2;  // points farther than this (squared) from ∂P are in component 0

  std::vector<signed char> zero, ds, free;  // per face
  std::vector<int> comp;                    // per face: component id of nodes, else -1

  struct EdgeInfo {
    Critical crit;
    bool interior = false;  // the minimum is at crit.m, inside the edge
    bool open = false;      // min d >= r
    int cross_f = -1, cross_g = -1;  // crossing attached to the edge's f / g side
  };
  std::vector<EdgeInfo> einfo;

  struct Crossing {
    int edge = -1, face = -1;
    int branch = 0;  // relative to the edge's (a, b) order, see Critical / crossing_box
  };
  std::vector<Crossing> crossings;

  std::vector<BoundaryCycle> cycles;
  std::size_t pockets = 0;
  FreeSpaceStats stats;

  // --- sites -----------------------------------------------------------------------
  int np() const { return static_cast<int>(n) + 4; }
  bool is_frame(int site) const {
    return site < np() ? site >= static_cast<int>(n) : site - np() >= static_cast<int>(n);
  }
  FreeSpaceSite public_site(int site) const {
    if (site < np()) return {FreeSpaceSite::Kind::vertex, static_cast<std::size_t>(site)};
    return {FreeSpaceSite::Kind::edge, static_cast<std::size_t>(site - np())};
  }
  // Free side of a segment site: P's edges have P on the left (counterclockwise), the
  // frame has the region of interest on its left.
  int free_side(int seg) const { return is_frame(seg) ? 1 : -1; }
  detail::OffsetSite offset_site(int site) const {
    detail::OffsetSite o;
    if (vor->is_point(site)) {
      o.is_point = true;
      o.p = vor->point(site);
    } else {
      o.is_point = false;
      o.s = vor->seg_source(site);
      o.t = vor->seg_target(site);
      o.side = -free_side(site);  // the right normal for P's edges
    }
    return o;
  }
  bool site_contains(int site, int pidx) const {
    if (vor->is_point(site)) return site == pidx;
    return vor->seg_source_index(site) == pidx || vor->seg_target_index(site) == pidx;
  }

  Critical critical(int a, int b) const;
  bool germ_exterior(std::size_t j, const ExactPoint2& v) const;
  void build();
  int component_of(const Point2& x) const;
};

// Step 2: the minimum of d along the bisector of sites a and b.
Critical FreeSpace::Impl::critical(int a, int b) const {
  Critical c;
  const Voronoi& V = *vor;
  if (V.is_point(a) && V.is_point(b)) {
    const Point2 &p = V.point(a), &q = V.point(b);
    c.exists = true;
    c.m = ExactPoint2((ex(p.x) + ex(q.x)) / 2, (ex(p.y) + ex(q.y)) / 2);
    c.tx = -(ex(q.y) - ex(p.y));
    c.ty = ex(q.x) - ex(p.x);
    c.delta2 = (c.ty * c.ty + c.tx * c.tx) / 4;
    c.branchy = true;
    return c;
  }
  if (V.is_point(a) != V.is_point(b)) {
    const int pt = V.is_point(a) ? a : b, sg = V.is_point(a) ? b : a;
    const Point2 &p = V.point(pt), &s = V.seg_source(sg), &t = V.seg_target(sg);
    const Exact ux = ex(t.x) - ex(s.x), uy = ex(t.y) - ex(s.y);
    c.exists = true;
    if (orientation(s, t, p) == 0) {
      // p on the supporting line (an endpoint in a simple polygon): the bisector is the
      // normal line at p and d = |x - p| along it.
      c.m = ExactPoint2(p);
      c.tx = -uy;
      c.ty = ux;
      c.delta2 = 0;
      return c;
    }
    const Exact lam = ((ex(p.x) - ex(s.x)) * ux + (ex(p.y) - ex(s.y)) * uy) / (ux * ux + uy * uy);
    const Exact fx = ex(s.x) + lam * ux, fy = ex(s.y) + lam * uy;
    c.m = ExactPoint2((ex(p.x) + fx) / 2, (ex(p.y) + fy) / 2);
    c.tx = ux;
    c.ty = uy;
    const Exact dx = ex(p.x) - fx, dy = ex(p.y) - fy;
    c.delta2 = (dx * dx + dy * dy) / 4;
    c.branchy = true;
    return c;
  }
  // Two segments: a minimum inside a bisector only at a shared endpoint (d = 0 there).
  int shared = -1;
  for (int pa : {V.seg_source_index(a), V.seg_target_index(a)})
    if (site_contains(b, pa)) shared = pa;
  if (shared < 0) return c;  // d is linear (or constant, for parallel edges) along the edge
  const Point2& p = V.point(shared);
  const Point2 &s = V.seg_source(a), &t = V.seg_target(a);
  const int other = V.seg_source_index(b) == shared ? V.seg_target_index(b) : V.seg_source_index(b);
  const Exact ux = ex(t.x) - ex(s.x), uy = ex(t.y) - ex(s.y);
  c.exists = true;
  c.m = ExactPoint2(p);
  c.delta2 = 0;
  if (orientation(s, t, V.point(other)) == 0) {
    c.tx = -uy;  // collinear: the bisector is the normal line at p
    c.ty = ux;
  } else {
    c.tx = ux;  // an angle bisector through p is never perpendicular to either edge
    c.ty = uy;
  }
  return c;
}

// Is the point p_j + (v - p_j) outside P near vertex j, given that p_j is its nearest
// boundary point? (The open segment from p_j to v misses ∂P, so its direction decides.)
bool FreeSpace::Impl::germ_exterior(std::size_t j, const ExactPoint2& v) const {
  const Point2 &p = polygon.vertex(j), &prev = polygon.vertex(j + n - 1), &next = polygon.vertex(j + 1);
  const Exact ux = v.x - ex(p.x), uy = v.y - ex(p.y);
  const Exact ox = ex(next.x) - ex(p.x), oy = ex(next.y) - ex(p.y);
  const Exact ix = ex(prev.x) - ex(p.x), iy = ex(prev.y) - ex(p.y);
  auto cross = [](const Exact& ax, const Exact& ay, const Exact& bx, const Exact& by) {
    return sgn(ax * by - ay * bx);
  };
  const int turn = orientation(prev, p, next);
  bool inside;
  if (turn > 0) inside = cross(ox, oy, ux, uy) > 0 && cross(ux, uy, ix, iy) > 0;
  else if (turn < 0) inside = !(cross(ix, iy, ux, uy) >= 0 && cross(ux, uy, ox, oy) >= 0);
  else inside = cross(ox, oy, ux, uy) > 0;
  return !inside;
}

void FreeSpace::Impl::build() {
  using clock = std::chrono::steady_clock;
  n = polygon.size();
  r2 = ex(r) * ex(r);
  if (r == 0) {
    // F_0 = closure of the exterior: connected, ∂P_0 = ∂P, one piece per edge.
    BoundaryCycle cyc;
    cyc.component = 0;
    for (std::size_t i = 0; i < n; ++i) {
      BoundaryPiece pc;
      pc.site = {FreeSpaceSite::Kind::edge, i};
      const Point2 &a = polygon.vertex(i), &b = polygon.vertex(i + 1);
      pc.start.other = {FreeSpaceSite::Kind::edge, (i + n - 1) % n};
      pc.start.x = {a.x, a.x};
      pc.start.y = {a.y, a.y};
      pc.end.other = {FreeSpaceSite::Kind::edge, (i + 1) % n};
      pc.end.x = {b.x, b.x};
      pc.end.y = {b.y, b.y};
      pc.param_start = {0, 0};
      pc.param_end = {1, 1};
      cyc.pieces.push_back(pc);
    }
    cycles.push_back(std::move(cyc));
    return;
  }

  // Step 3: the far frame.
  const BoundingBox& bb = polygon.bbox();
  const double diag = bb.diagonal();
  const double R0 = 2 * diag + 2 * r + 1;
  const double M = 2 * R0 + 1;
  const double fx0 = bb.xmin - M, fy0 = bb.ymin - M, fx1 = bb.xmax + M, fy1 = bb.ymax + M;
  // Checked before any conversion to a rational: GMP traps (SIGFPE) on an infinite double.
  if (!std::isfinite(R0) || !std::isfinite(M) || !std::isfinite(fx0) || !std::isfinite(fy0) ||
      !std::isfinite(fx1) || !std::isfinite(fy1) || std::fabs(M) > 1e150)
    throw InputError(InputErrorCode::unsupported, "free space: radius too large to represent the far frame");
  far2 = ex(R0) * ex(R0);

  std::vector<Point2> pts(polygon.vertices());
  pts.push_back({fx0, fy0});
  pts.push_back({fx1, fy0});
  pts.push_back({fx1, fy1});
  pts.push_back({fx0, fy1});
  std::vector<std::pair<int, int>> segs;
  for (std::size_t i = 0; i < n; ++i) segs.emplace_back(static_cast<int>(i), static_cast<int>((i + 1) % n));
  for (int k = 0; k < 4; ++k) segs.emplace_back(static_cast<int>(n) + k, static_cast<int>(n) + (k + 1) % 4);

  auto t0 = clock::now();
  vor = std::make_unique<Voronoi>(std::move(pts), std::move(segs));
  auto t1 = clock::now();
  const Voronoi& V = *vor;
  V.prepare_all();
  const int nf = static_cast<int>(V.num_faces());

  // Faces: zero clearance, sign(d - r), free (outside P, inside the frame).
  zero.assign(nf, 0);
  ds.assign(nf, -1);
  free.assign(nf, 0);
  for (int f = 0; f < nf; ++f) {
    const auto& fs = V.face_sites(f);
    std::vector<int> cand;
    if (V.is_point(fs[0])) cand = {fs[0]};
    else cand = {V.seg_source_index(fs[0]), V.seg_target_index(fs[0])};
    for (int pidx : cand)
      if (site_contains(fs[1], pidx) && site_contains(fs[2], pidx)) zero[f] = 1;
    if (zero[f]) continue;  // the vertex is a polygon (or frame) vertex: d = 0
    int pt = -1, sg = -1;
    for (int s : fs) {
      if (V.is_point(s) && pt < 0) pt = s;
      if (!V.is_point(s) && sg < 0) sg = s;
    }
    ds[f] = static_cast<signed char>(pt >= 0 ? V.sign_sqdist_point(f, V.point(pt), r2)
                                             : V.sign_sqdist_line(f, V.seg_source(sg), V.seg_target(sg), r2));
    if (sg >= 0) {
      // The tangency point on an open edge: the vertex lies on the edge's free side
      // (exactly; never on the line since d > 0).
      const Point2 &s = V.seg_source(sg), &t = V.seg_target(sg);
      const Exact ux = ex(t.x) - ex(s.x), uy = ex(t.y) - ex(s.y);
      const int side = V.sign_affine(f, -uy, ux, uy * ex(s.x) - ux * ex(s.y));
      if (side == 0) internal("Voronoi vertex on its own site's line");
      free[f] = side == free_side(sg);
    } else {
      const ExactPoint2* v = V.rational_vertex(f);
      if (!v) internal("point face without rational vertex");
      int ppt = -1;
      for (int s : fs)
        if (s < static_cast<int>(n)) ppt = s;
      if (ppt >= 0) {
        free[f] = germ_exterior(static_cast<std::size_t>(ppt), *v);
      } else {
        // Faces of frame corners only: inside the frame iff strictly inside the box.
        const Point2 &lo = V.point(static_cast<int>(n)), &hi = V.point(static_cast<int>(n) + 2);
        free[f] = v->x > ex(lo.x) && v->x < ex(hi.x) && v->y > ex(lo.y) && v->y < ex(hi.y);
      }
    }
  }

  // Edges: minimum clearance, open/closed, level-r crossings.
  const auto& edges = V.edges();
  einfo.assign(edges.size(), EdgeInfo{});
  UnionFind uf(static_cast<std::size_t>(nf));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Voronoi::Edge& ed = edges[e];
    EdgeInfo& info = einfo[e];
    if (ed.f < 0 || ed.g < 0) {
      // Unbounded edges lie outside the frame.
      if ((ed.f >= 0 && free[ed.f]) || (ed.g >= 0 && free[ed.g])) internal("unbounded edge at a free vertex");
      continue;
    }
    info.crit = critical(ed.a, ed.b);
    int sf = 0, sg = 0;
    if (info.crit.exists) {
      const Critical& c = info.crit;
      const Exact c0 = -(c.m.x * c.tx + c.m.y * c.ty);
      sf = V.sign_affine(ed.f, c.tx, c.ty, c0);
      sg = V.sign_affine(ed.g, c.tx, c.ty, c0);
      info.interior = sf * sg < 0;
    }
    const int mu = info.interior ? sgn(info.crit.delta2 - r2) : std::min(ds[ed.f], ds[ed.g]);
    info.open = mu >= 0;
    if (info.open) {
      if (free[ed.f] != free[ed.g]) internal("open Voronoi edge leaves the free region");
      if (free[ed.f]) uf.unite(ed.f, ed.g);
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const int face = side == 0 ? ed.f : ed.g;
      if (ds[face] < 0 || !free[face]) continue;
      Crossing cr;
      cr.edge = static_cast<int>(e);
      cr.face = face;
      cr.branch = info.crit.branchy ? (side == 0 ? sf : sg) : 0;
      (side == 0 ? info.cross_f : info.cross_g) = static_cast<int>(crossings.size());
      crossings.push_back(cr);
    }
  }

  // Components: the one touching the frame is 0, the others are the pockets.
  comp.assign(nf, -1);
  int root0 = -1;
  for (int f = 0; f < nf; ++f) {
    if (!free[f] || ds[f] < 0) continue;
    const auto& fs = V.face_sites(f);
    if (!(is_frame(fs[0]) || is_frame(fs[1]) || is_frame(fs[2]))) continue;
    const int rt = uf.find(f);
    if (root0 >= 0 && rt != root0) internal("the region near the far frame is not connected");
    root0 = rt;
  }
  if (root0 < 0) internal("no free Voronoi vertex near the far frame");
  std::vector<int> id_of_root(nf, -1);
  id_of_root[root0] = 0;
  int next_id = 1;
  for (int f = 0; f < nf; ++f) {
    if (!free[f] || ds[f] < 0) continue;
    const int rt = uf.find(f);
    if (id_of_root[rt] < 0) id_of_root[rt] = next_id++;
    comp[f] = id_of_root[rt];
  }
  pockets = static_cast<std::size_t>(next_id - 1);

  // Step 4: pieces per site, then cycles.
  struct RawPiece {
    int site, start, end;
  };
  std::vector<RawPiece> pieces;
  std::vector<int> start_of(crossings.size(), -1), end_of(crossings.size(), -1);
  for (int site = 0; site < V.num_sites(); ++site) {
    const Voronoi::Around& ar = V.around(site);
    const std::size_t deg = ar.face.size();
    std::vector<std::pair<int, bool>> seq;  // (crossing, is_start)
    for (std::size_t k = 0; k < deg; ++k) {
      const int e = ar.edge[k];
      if (e < 0) continue;
      const int fk = ar.face[k], fk1 = ar.face[(k + 1) % deg];
      const Voronoi::Edge& ed = edges[e];
      const EdgeInfo& info = einfo[e];
      const int at_fk = ed.f == fk ? info.cross_f : info.cross_g;
      const int at_fk1 = ed.f == fk1 ? info.cross_f : info.cross_g;
      if (ed.f == ed.g || (ed.f != fk && ed.g != fk) || (ed.f != fk1 && ed.g != fk1))
        internal("face circulator and edge disagree");
      if (at_fk >= 0) seq.emplace_back(at_fk, false);
      if (at_fk1 >= 0) seq.emplace_back(at_fk1, true);
    }
    if (seq.empty()) continue;
    if (seq.size() % 2) internal("odd number of level crossings around a site");
    std::size_t i0 = 0;
    while (i0 < seq.size() && !seq[i0].second) ++i0;
    if (i0 == seq.size()) internal("no piece start around a site");
    for (std::size_t k = 0; k < seq.size(); k += 2) {
      const auto& s = seq[(i0 + k) % seq.size()];
      const auto& t = seq[(i0 + k + 1) % seq.size()];
      if (!s.second || t.second) internal("level crossings do not alternate around a site");
      if (start_of[s.first] >= 0 || end_of[t.first] >= 0) internal("crossing used twice");
      start_of[s.first] = static_cast<int>(pieces.size());
      end_of[t.first] = static_cast<int>(pieces.size());
      pieces.push_back({site, s.first, t.first});
    }
  }
  for (std::size_t c = 0; c < crossings.size(); ++c)
    if (start_of[c] < 0 || end_of[c] < 0) internal("crossing not shared by two pieces");

  auto make_vertex = [&](int site, int c) {
    const Crossing& cr = crossings[c];
    const Voronoi::Edge& ed = edges[cr.edge];
    const int other = ed.a == site ? ed.b : ed.a;
    BoundaryVertex bv;
    bv.other = public_site(other);
    // The public branch of a vertex/vertex crossing is relative to the piece's own vertex.
    bv.branch = cr.branch;
    if (V.is_point(ed.a) && V.is_point(ed.b) && site != ed.a) bv.branch = -bv.branch;
    const auto box = detail::crossing_box(offset_site(ed.a), offset_site(ed.b), cr.branch, r);
    bv.x = {box[0].lo, box[0].hi};
    bv.y = {box[1].lo, box[1].hi};
    return bv;
  };
  auto param = [&](int site, const BoundaryVertex& bv) -> CertifiedInterval {
    if (V.is_point(site)) {
      const auto rg = detail::angle_range({detail::Range{bv.x.lo, bv.x.hi}, detail::Range{bv.y.lo, bv.y.hi}},
                                          V.point(site));
      return {rg.lo, rg.hi};
    }
    const Point2 &s = V.seg_source(site), &t = V.seg_target(site);
    const double ux = t.x - s.x, uy = t.y - s.y, l2 = ux * ux + uy * uy;
    double lo = INFINITY, hi = -INFINITY;
    for (double x : {bv.x.lo, bv.x.hi})
      for (double y : {bv.y.lo, bv.y.hi}) {
        const double v = ((x - s.x) * ux + (y - s.y) * uy) / l2;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    const double slack = 16 * std::numeric_limits<double>::epsilon() * (std::fabs(lo) + std::fabs(hi) + 1);
    return {lo - slack, hi + slack};
  };

  std::vector<char> seen(pieces.size(), 0);
  std::vector<BoundaryCycle> found;
  for (std::size_t p0 = 0; p0 < pieces.size(); ++p0) {
    if (seen[p0]) continue;
    BoundaryCycle cyc;
    cyc.component = comp[crossings[pieces[p0].start].face];
    bool frame = false;
    for (int p = static_cast<int>(p0); !seen[p]; p = start_of[pieces[p].end]) {
      seen[p] = 1;
      const RawPiece& rp = pieces[p];
      if (is_frame(rp.site)) {
        frame = true;
        continue;
      }
      if (comp[crossings[rp.start].face] != cyc.component) internal("cycle spans two components");
      // A collinear vertex has a cell of zero width: its pieces have length 0; the
      // neighbouring offset segments meet there directly.
      if (V.is_point(rp.site) && orientation(polygon.vertex(rp.site + n - 1), polygon.vertex(rp.site),
                                             polygon.vertex(rp.site + 1)) == 0)
        continue;
      BoundaryPiece pc;
      pc.site = public_site(rp.site);
      pc.start = make_vertex(rp.site, rp.start);
      pc.end = make_vertex(rp.site, rp.end);
      pc.param_start = param(rp.site, pc.start);
      pc.param_end = param(rp.site, pc.end);
      if (V.is_point(rp.site) && pc.param_end.mid() < pc.param_start.mid() - 1e-12) {
        pc.param_end.lo += 2 * M_PI;
        pc.param_end.hi += 2 * M_PI;
      }
      cyc.pieces.push_back(pc);
    }
    if (frame) {
      if (!cyc.pieces.empty()) internal("frame cycle mixed with polygon pieces");
      continue;
    }
    found.push_back(std::move(cyc));
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const BoundaryCycle& a, const BoundaryCycle& b) { return a.component < b.component; });
  cycles = std::move(found);
  std::vector<int> count(pockets + 1, 0);
  for (const auto& c : cycles) ++count[c.component];
  for (std::size_t k = 0; k <= pockets; ++k)
    if (count[k] == 0) internal("component without boundary cycle");

  auto t2 = clock::now();
  stats.voronoi_vertices = V.num_faces();
  stats.voronoi_edges = edges.size();
  stats.exact_evaluations = V.exact_evaluations();
  stats.seconds_voronoi = std::chrono::duration<double>(t1 - t0).count();
  stats.seconds_classify = std::chrono::duration<double>(t2 - t1).count();
}

int FreeSpace::Impl::component_of(const Point2& x) const {
  if (r == 0 || pockets == 0) return polygon.admits_disk(x, r2) ? 0 : -1;
  const int loc = polygon.locate(x);
  if (loc < 0) return -1;

  // Nearest site (exact): double distances select the candidates, GMP decides among them.
  std::vector<double> approx(n);
  double best = INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = polygon.vertex(i), &b = polygon.vertex(i + 1);
    const double abx = b.x - a.x, aby = b.y - a.y, apx = x.x - a.x, apy = x.y - a.y;
    double t = (abx * apx + aby * apy) / (abx * abx + aby * aby);
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    const double dx = apx - t * abx, dy = apy - t * aby;
    approx[i] = dx * dx + dy * dy;
    best = std::min(best, approx[i]);
  }
  const double diag = polygon.bbox().diagonal();
  const double slack = 1e-9 * best + 1e-12 * (diag * diag + x.x * x.x + x.y * x.y) + 1e-300;
  Exact d2;
  std::size_t edge = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (approx[i] > best + slack) continue;
    Exact d = squared_distance_point_segment(x, polygon.vertex(i), polygon.vertex(i + 1));
    if (edge == n || d < d2) {
      d2 = std::move(d);
      edge = i;
    }
  }
  if (edge == n) internal("no nearest edge");
  if (d2 < r2) return -1;
  if (d2 > far2) return 0;
  const Voronoi& V = *vor;

  const Point2 &a = polygon.vertex(edge), &b = polygon.vertex(edge + 1);
  const Exact ux = ex(b.x) - ex(a.x), uy = ex(b.y) - ex(a.y);
  const Exact lam = (ex(x.x) - ex(a.x)) * ux + (ex(x.y) - ex(a.y)) * uy;
  int site;
  bool segment_site;
  Exact tau;  // foot parameter times |b - a|^2 (segment sites)
  Point2 apex;
  if (lam > 0 && lam < ux * ux + uy * uy) {
    site = np() + static_cast<int>(edge);
    segment_site = true;
    tau = lam;
  } else {
    const std::size_t j = lam <= 0 ? edge : (edge + 1) % n;
    const int turn = orientation(polygon.vertex(j + n - 1), polygon.vertex(j), polygon.vertex(j + 1));
    if (turn < 0) internal("nearest boundary point at a reflex vertex");
    if (turn > 0) {
      site = static_cast<int>(j);
      segment_site = false;
      apex = polygon.vertex(j);
    } else {
      site = np() + static_cast<int>(j);  // the outgoing edge, foot at its source
      segment_site = true;
      tau = 0;
    }
  }
  const Exact wx = ex(x.x) - (segment_site ? Exact(0) : ex(apex.x));
  const Exact wy = ex(x.y) - (segment_site ? Exact(0) : ex(apex.y));
  const Point2 s = segment_site ? V.seg_source(site) : Point2{};
  const Point2 t = segment_site ? V.seg_target(site) : Point2{};
  const Exact sux = segment_site ? ex(t.x) - ex(s.x) : Exact(0), suy = segment_site ? ex(t.y) - ex(s.y) : Exact(0);
  // sign(param(vertex) - param(x)) along the site: the foot for an edge, the polar angle
  // inside the (< pi) exterior wedge of a convex vertex.
  auto cmp_face = [&](int f) {
    if (segment_site) return V.sign_affine(f, sux, suy, -(ex(s.x) * sux + ex(s.y) * suy) - tau);
    return V.sign_affine(f, -wy, wx, wy * ex(apex.x) - wx * ex(apex.y));
  };
  auto cmp_point = [&](const ExactPoint2& m) {
    if (segment_site) return sgn((m.x - ex(s.x)) * sux + (m.y - ex(s.y)) * suy - tau);
    return sgn(wx * (m.y - ex(apex.y)) - wy * (m.x - ex(apex.x)));
  };
  auto is_node = [&](int f) { return f >= 0 && free[f] && ds[f] >= 0; };

  const Voronoi::Around& ar = V.around(site);
  const int deg = static_cast<int>(ar.face.size());
  auto face_at = [&](int k) { return ar.face[((k % deg) + deg) % deg]; };
  auto edge_at = [&](int k) { return ar.edge[((k % deg) + deg) % deg]; };
  auto is_free = [&](int f) { return f >= 0 && free[f]; };
  int s0 = -1;
  for (int k = 0; k < deg; ++k)
    if (is_free(face_at(k)) && !is_free(face_at(k - 1))) {
      if (s0 >= 0) internal("cell meets the free region twice");
      s0 = k;
    }
  if (s0 < 0) internal("cell without free part");
  int m = 0;
  while (m < deg && is_free(face_at(s0 + m))) ++m;
  std::vector<int> c(m);
  for (int j = 0; j < m; ++j) {
    c[j] = cmp_face(face_at(s0 + j));
    if (c[j] == 0 && is_node(face_at(s0 + j))) return comp[face_at(s0 + j)];
  }
  for (int j = 0; j <= m; ++j) {
    if (!(j == 0 || c[j - 1] < 0) || !(j == m || c[j] > 0)) continue;
    const int prev = face_at(s0 + j - 1), next = face_at(s0 + j);
    const int e = edge_at(s0 + j - 1);
    if (e < 0) internal("ray meets no Voronoi edge");
    const EdgeInfo& info = einfo[e];
    if (info.open) {
      if (is_node(next)) return comp[next];
      if (is_node(prev)) return comp[prev];
      internal("open edge without free endpoint");
    }
    int pick;
    if (info.interior) {
      const int pm = cmp_point(info.crit.m);
      if (pm == 0) internal("free point projects to a gate minimum");
      pick = pm > 0 ? prev : next;
    } else {
      if (is_node(prev) == is_node(next)) internal("closed edge without a unique free end");
      pick = is_node(prev) ? prev : next;
    }
    if (!is_node(pick)) internal("free point retracts to a blocked vertex");
    return comp[pick];
  }
  internal("no Voronoi edge brackets the query point");
}

FreeSpace FreeSpace::build(const Polygon& polygon, double r) {
  // CGAL's filtered Voronoi constructions and the far frame need magnitudes well inside the
  // double range (tiny ones underflow in its exact division, huge ones overflow the frame).
  polygon.require_magnitudes(1e150, 1e-150, "the free-space module");
  if (!std::isfinite(r) || r < 0)
    throw InputError(InputErrorCode::bad_parameter, "radius must be finite and non-negative");
  auto impl = std::make_shared<Impl>();
  impl->polygon = polygon;
  impl->r = r;
  impl->build();
  FreeSpace fs;
  fs.impl_ = std::move(impl);
  return fs;
}

double FreeSpace::radius() const { return impl_->r; }
const Polygon& FreeSpace::polygon() const { return impl_->polygon; }
bool FreeSpace::admissible(const Point2& p) const { return impl_->polygon.admits_disk(p, impl_->r2); }
int FreeSpace::component_of(const Point2& p) const { return impl_->component_of(p); }
std::size_t FreeSpace::pocket_count() const { return impl_->pockets; }
const std::vector<BoundaryCycle>& FreeSpace::cycles() const { return impl_->cycles; }
const FreeSpaceStats& FreeSpace::stats() const { return impl_->stats; }

std::size_t FreeSpace::segment_piece_count() const {
  std::size_t k = 0;
  for (const auto& c : impl_->cycles)
    for (const auto& p : c.pieces) k += p.site.kind == FreeSpaceSite::Kind::edge;
  return k;
}
std::size_t FreeSpace::arc_piece_count() const {
  std::size_t k = 0;
  for (const auto& c : impl_->cycles)
    for (const auto& p : c.pieces) k += p.site.kind == FreeSpaceSite::Kind::vertex;
  return k;
}

std::vector<std::vector<Point2>> FreeSpace::boundary_polylines(double tolerance) const {
  const double r = impl_->r;
  double step = M_PI / 8;
  if (r > 0 && tolerance > 0 && tolerance < r) step = std::min(step, 2 * std::acos(1 - tolerance / r));
  std::vector<std::vector<Point2>> out;
  for (const auto& cyc : impl_->cycles) {
    std::vector<Point2> line;
    for (const auto& pc : cyc.pieces) {
      line.push_back(pc.start.approx());
      if (pc.site.kind == FreeSpaceSite::Kind::vertex) {
        const Point2& c = impl_->polygon.vertex(pc.site.index);
        const double a0 = pc.param_start.mid(), a1 = pc.param_end.mid();
        const int k = static_cast<int>(std::ceil((a1 - a0) / step));
        for (int i = 1; i < k; ++i) {
          const double a = a0 + (a1 - a0) * i / k;
          line.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
        }
      }
    }
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace cagekit
