// SPDX-License-Identifier: GPL-3.0-or-later
// C(a, b) of thesis chapter 5 (Theorem 5.3.1): the exact arrangement of E_P(a, b) ∪ ∂P
// (arrangement_cgal.cpp), faces outside int P labelled by a sound oracle at one exact
// interior point each (design notes, "Exact, not sampled"). docs/three-finger.md.
#include "cagekit/three_finger/caging_set.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "three_finger/arrangement_cgal.hpp"

namespace cagekit::three_finger {
namespace {


// Bivariate rational polynomial, sum c x^i y^j.
struct RPoly {
  std::map<std::pair<int, int>, Exact> t;
  static RPoly constant(const Exact& c) {
    RPoly p;
    if (c != 0) p.t[{0, 0}] = c;
    return p;
  }
  static RPoly x() { RPoly p; p.t[{1, 0}] = 1; return p; }
  static RPoly y() { RPoly p; p.t[{0, 1}] = 1; return p; }
  friend RPoly operator+(RPoly p, const RPoly& q) {
    for (const auto& [k, v] : q.t) {
      Exact& s = p.t[k];
      s += v;
      if (s == 0) p.t.erase(k);
    }
    return p;
  }
  friend RPoly operator*(const Exact& c, RPoly p) {
    if (c == 0) return {};
    for (auto& [k, v] : p.t) v *= c;
    return p;
  }
  friend RPoly operator-(const RPoly& p, const RPoly& q) { return p + Exact(-1) * q; }
  friend RPoly operator*(const RPoly& p, const RPoly& q) {
    RPoly r;
    for (const auto& [k1, v1] : p.t)
      for (const auto& [k2, v2] : q.t) {
        Exact& s = r.t[{k1.first + k2.first, k1.second + k2.second}];
        s += v1 * v2;
      }
    for (auto it = r.t.begin(); it != r.t.end();) it = it->second == 0 ? r.t.erase(it) : ++it;
    return r;
  }
};

// Primitive integer polynomial with a positive leading term (highest degree, then highest
// power of x): the canonical form used to identify equal supports.
detail::IntPoly2 canonical(const RPoly& p) {
  mpz_class l = 1, g = 0;
  for (const auto& [k, v] : p.t) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), v.get_den_mpz_t());
  std::vector<std::tuple<int, int, mpz_class>> terms;
  for (const auto& [k, v] : p.t) {
    const Exact s = v * Exact(l);
    terms.emplace_back(k.first, k.second, s.get_num());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), s.get_num_mpz_t());
  }
  std::sort(terms.begin(), terms.end(), [](const auto& a, const auto& b) {
    const int da = std::get<0>(a) + std::get<1>(a), db = std::get<0>(b) + std::get<1>(b);
    if (da != db) return da > db;
    return std::get<0>(a) > std::get<0>(b);
  });
  const int sg = terms.empty() ? 1 : sgn(std::get<2>(terms.front()));
  detail::IntPoly2 out;
  for (auto& [i, j, c] : terms) {
    mpz_class q = c / g;
    if (sg < 0) q = -q;
    out.terms.emplace_back(i, j, q);
  }
  return out;
}

std::string poly_string(const detail::IntPoly2& p) {
  std::ostringstream os;
  bool first = true;
  for (const auto& [i, j, c] : p.terms) {
    if (!first) os << (c < 0 ? " - " : " + ");
    else if (c < 0) os << "-";
    first = false;
    const mpz_class a = abs(c);
    const bool mono = i > 0 || j > 0;
    if (!mono || a != 1) os << a.get_str();
    if (i > 0) os << (a != 1 ? "*" : "") << "x" << (i > 1 ? "^" + std::to_string(i) : "");
    if (j > 0) os << ((a != 1 || i > 0) ? "*" : "") << "y" << (j > 1 ? "^" + std::to_string(j) : "");
  }
  if (first) os << "0";
  return os.str();
}

RPoly circle_poly(const CircleSupport& c) {
  const RPoly X = RPoly::x() - RPoly::constant(c.center.x), Y = RPoly::y() - RPoly::constant(c.center.y);
  return X * X + Y * Y - RPoly::constant(c.radius2);
}

// (|X|^2 - 2 (O - s).X)^2 - k^2 |X|^2, X = x - s (equilibrium_curves.hpp).
RPoly limacon_poly(const LimaconSupport& L) {
  const RPoly X = RPoly::x() - RPoly::constant(L.pole.x), Y = RPoly::y() - RPoly::constant(L.pole.y);
  const Exact ox = L.circle_center.x - L.pole.x, oy = L.circle_center.y - L.pole.y;
  const RPoly n2 = X * X + Y * Y;
  const RPoly inner = n2 - Exact(2) * ox * X - Exact(2) * oy * Y;
  return inner * inner - L.k2 * n2;
}

QuadNum conj(const QuadNum& v) {
  return v.is_rational() ? v : QuadNum(v.alpha(), -v.beta(), v.radicand());
}

// The line through p, q (coordinates in Q(sqrt D)) as a rational polynomial: the line itself
// when its coefficients are rational, else the product with its conjugate (a square-free
// rational quadratic). `crossing`: the rational common point of the two conjugate lines, if any.
RPoly line_poly(const QPoint& p, const QPoint& q, std::optional<QPoint>* crossing) {
  QuadNum A = q.y - p.y, B = p.x - q.x;
  QuadNum C = -(A * p.x + B * p.y);
  if (B.sign() != 0) A = A / B, C = C / B, B = QuadNum(1);
  else C = C / A, A = QuadNum(1);
  // A x + B y + C with one of A, B equal to 1.
  auto lin = [](const QuadNum& a, const QuadNum& b, const QuadNum& c) {
    return a.alpha() * RPoly::x() + b.alpha() * RPoly::y() + RPoly::constant(c.alpha());
  };
  if (A.is_rational() && B.is_rational() && C.is_rational()) return lin(A, B, C);
  const QuadNum Ab = conj(A), Bb = conj(B), Cb = conj(C);
  // (A x + B y + C)(Ab x + Bb y + Cb): coefficients are traces and norms (rational).
  const auto r = [](const QuadNum& v) { return v.alpha(); };
  RPoly out = r(A * Ab) * RPoly::x() * RPoly::x() + r(B * Bb) * RPoly::y() * RPoly::y() +
              r(A * Bb + Ab * B) * RPoly::x() * RPoly::y() + r(A * Cb + Ab * C) * RPoly::x() +
              r(B * Cb + Bb * C) * RPoly::y() + RPoly::constant(r(C * Cb));
  if (crossing) {
    crossing->reset();
    // Solve A x + B y = -C and Ab x + Bb y = -Cb.
    const QuadNum det = A * Bb - Ab * B;
    if (det.sign() != 0) {
      const QuadNum x = (-C * Bb + Cb * B) / det, y = (-A * Cb + Ab * C) / det;
      *crossing = QPoint(x, y);
    }
  }
  return out;
}

double seg_dist(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}
double polyline_dist(const Point2& p, const std::vector<Point2>& pl) {
  double best = INFINITY;
  if (pl.size() == 1) return std::hypot(p.x - pl[0].x, p.y - pl[0].y);
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) best = std::min(best, seg_dist(p, pl[i], pl[i + 1]));
  return best;
}

struct UnionFind {
  std::vector<std::size_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  std::size_t find(std::size_t x) { return p[x] == x ? x : p[x] = find(p[x]); }
  void unite(std::size_t a, std::size_t b) { p[find(a)] = find(b); }
};

}  // namespace

CagingSet caging_set(const Polygon& P, const Point2& a, const Point2& b,
                     const PlacementOracle& oracle_in, const CagingSetOptions& options) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    throw InputError(InputErrorCode::bad_finger, "base finger coordinates must be finite");
  if (a == b) throw InputError(InputErrorCode::bad_finger, "the base fingers coincide");
  if (P.locate(a) < 0) throw InputError(InputErrorCode::bad_finger, "base finger a is inside the polygon");
  if (P.locate(b) < 0) throw InputError(InputErrorCode::bad_finger, "base finger b is inside the polygon");
  const auto t_start = detail::ThreadCpuClock::now();
  CagingSet out;
  EquilibriumCurveStats stats;
  out.curves = equilibrium_curves(P, a, b, options.curves, &stats);
  out.timings.curves = detail::cpu_seconds_since(t_start);

  // Scene size: P and the base fingers (the curves stay within a few diameters of it).
  auto bb = P.bbox();
  double xmin = std::min({bb.xmin, a.x, b.x}), xmax = std::max({bb.xmax, a.x, b.x});
  double ymin = std::min({bb.ymin, a.y, b.y}), ymax = std::max({bb.ymax, a.y, b.y});
  const double diag = std::hypot(xmax - xmin, ymax - ymin);
  const double tol = options.polyline_tolerance * diag;

  // Supports, identified by their canonical integer polynomial.
  std::map<std::string, std::size_t> support_of_key;
  std::vector<std::size_t> support_of_curve(out.curves.size());
  std::vector<detail::ArrInput> inputs;
  std::vector<std::vector<Point2>> curve_poly(out.curves.size());
  std::map<std::string, bool> piece_seen;
  for (std::size_t i = 0; i < out.curves.size(); ++i) {
    const EquilibriumCurve& c = out.curves[i];
    curve_poly[i] = c.polyline(tol);
    RPoly f;
    std::optional<QPoint> crossing;
    if (c.circle) f = circle_poly(*c.circle);
    else if (c.limacon) f = limacon_poly(*c.limacon);
    else f = line_poly(c.segment->source, c.segment->target, &crossing);
    const detail::IntPoly2 g = canonical(f);
    const std::string key = poly_string(g);
    auto [it, fresh] = support_of_key.try_emplace(key, out.supports.size());
    if (fresh) {
      CurveSupport s;
      s.type = c.type;
      s.whole_curve = !c.segment.has_value();
      s.equation = key + " = 0";
      out.supports.push_back(s);
      if (s.whole_curve) {
        detail::ArrInput in;
        in.kind = detail::ArrInput::Kind::whole_curve;
        in.poly = g;
        in.tag = static_cast<long>(it->second);
        inputs.push_back(std::move(in));
      }
    }
    support_of_curve[i] = it->second;
    out.supports[it->second].curves.push_back(i);
    if (c.segment) {
      const QPoint &p = c.segment->source, &q = c.segment->target;
      if (p == q) continue;
      std::vector<QPoint> cuts{p};
      // Split at the conjugate lines' crossing (a singular point of the product curve).
      if (crossing) {
        const QPoint& x = *crossing;
        const bool inside = cross(q - p, x - p).sign() == 0 && dot(x - p, q - p).sign() > 0 &&
                            dot(x - q, p - q).sign() > 0;
        if (inside) cuts.push_back(x);
      }
      cuts.push_back(q);
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const std::string pk = key + "|" + cuts[k].x.str() + "," + cuts[k].y.str() + "|" +
                               cuts[k + 1].x.str() + "," + cuts[k + 1].y.str();
        if (!piece_seen.emplace(pk, true).second) continue;
        detail::ArrInput in;
        in.kind = detail::ArrInput::Kind::line_piece;
        in.poly = g;
        in.p = cuts[k];
        in.q = cuts[k + 1];
        in.tag = static_cast<long>(it->second);
        inputs.push_back(std::move(in));
      }
    }
  }
  // ∂P: tags -1 - edge index.
  const std::size_t n = P.size();
  const auto& V = P.vertices();
  for (std::size_t e = 0; e < n; ++e) {
    const QPoint p(V[e]), q(V[(e + 1) % n]);
    detail::ArrInput in;
    in.kind = detail::ArrInput::Kind::polygon_edge;
    in.poly = canonical(line_poly(p, q, nullptr));
    in.p = p;
    in.q = q;
    in.tag = -1 - static_cast<long>(e);
    inputs.push_back(std::move(in));
  }
  out.counts.supports = out.supports.size();

  const auto t_arr = detail::ThreadCpuClock::now();
  detail::ArrOptions aopt;
  aopt.polyline_points = options.arrangement_polyline_points;
  aopt.polyline_step = diag / 400;
  aopt.shared_lines = options.shared_sample_lines;
  aopt.second_samples = options.second_interior_points;
  detail::ArrResult arr = detail::build_arrangement(inputs, aopt);
  out.timings.arrangement = arr.seconds_build;
  out.timings.samples = arr.seconds_samples;
  out.timings.polylines = arr.seconds_polylines;
  out.counts.arrangement_vertices = arr.vertices;
  out.counts.arrangement_edges = arr.edges.size();
  out.counts.faces = arr.faces.size();
  out.counts.sample_lines = arr.slab_lines;
  out.counts.sample_lines_skipped = arr.slab_lines_skipped;
  out.counts.faces_searched = arr.faces_searched;
  (void)t_arr;

  // Edges: which polygon edge / support / curves; mergeable or not.
  const double margin = options.merge_margin * diag;
  std::vector<char> mergeable(arr.edges.size(), 0);
  for (std::size_t i = 0; i < arr.edges.size(); ++i) {
    detail::ArrEdge& E = arr.edges[i];
    ArrangementPiece pc;
    pc.source = E.source;
    pc.target = E.target;
    pc.polyline = E.polyline;
    pc.face_left = E.face_left;
    pc.face_right = E.face_right;
    bool unknown_support = E.tags.empty();
    bool covered_maybe = false;
    for (long tag : E.tags) {
      if (tag < 0) {
        const std::size_t e = static_cast<std::size_t>(-1 - tag);
        if (seg_dist(E.midpoint, V[e], V[(e + 1) % n]) <= 1e-9 * diag + tol) pc.polygon_edge = static_cast<long>(e);
        continue;
      }
      pc.support = tag;
      const CurveSupport& s = out.supports[static_cast<std::size_t>(tag)];
      if (!s.whole_curve) covered_maybe = true;  // segment pieces are inserted exactly
      for (std::size_t ci : s.curves) {
        const double dd = polyline_dist(E.midpoint, curve_poly[ci]);
        if (dd <= 10 * tol) pc.curves.push_back(ci);
        if (dd <= margin || out.curves[ci].parameter.full_circle) covered_maybe = true;
      }
    }
    if (pc.support < 0 && pc.polygon_edge < 0) unknown_support = true;
    mergeable[i] = options.merge_faces && pc.polygon_edge < 0 && !unknown_support && !covered_maybe;
    // Only an arc of a whole circle / limaçon far from all its pieces is known to carry none.
    pc.may_carry_equilibrium = !(pc.support >= 0 && !covered_maybe && !unknown_support);
    out.pieces.push_back(std::move(pc));
  }

  // Faces: inside / outside int P by crossing ∂P edges (exact combinatorics, BFS from the
  // unbounded face).
  const std::size_t F = arr.faces.size();
  out.faces.resize(F);
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(F);  // (face, edge)
  for (std::size_t i = 0; i < arr.edges.size(); ++i) {
    adj[arr.edges[i].face_left].push_back({arr.edges[i].face_right, i});
    adj[arr.edges[i].face_right].push_back({arr.edges[i].face_left, i});
  }
  std::vector<int> inside(F, -1);
  std::vector<std::size_t> stack;
  for (std::size_t f = 0; f < F; ++f)
    if (arr.faces[f].unbounded) inside[f] = 0, stack.push_back(f);
  while (!stack.empty()) {
    const std::size_t f = stack.back();
    stack.pop_back();
    for (auto [g, e] : adj[f]) {
      if (inside[g] >= 0) continue;
      inside[g] = out.pieces[e].polygon_edge >= 0 ? 1 - inside[f] : inside[f];
      stack.push_back(g);
    }
  }
  for (std::size_t f = 0; f < F; ++f) {
    CagingFace& cf = out.faces[f];
    const detail::ArrFace& af = arr.faces[f];
    cf.bounded = !af.unbounded;
    cf.inside_polygon = inside[f] == 1;
    cf.has_interior_point = af.has_sample;
    cf.interior_point = af.sample;
    cf.has_second_point = af.has_second_sample;
    cf.second_point = af.second_sample;
    cf.area = af.area;
    if (!af.unbounded && !af.boundary.empty())
      for (auto [e, fwd] : af.boundary.front()) {
        const auto& pl = arr.edges[e].polyline;
        if (fwd) cf.outline.insert(cf.outline.end(), pl.begin(), pl.end() - 1);
        else cf.outline.insert(cf.outline.end(), pl.rbegin(), pl.rend() - 1);
      }
    for (const auto& cyc : af.boundary)
      for (auto [e, fwd] : cyc) {
        cf.boundary_pieces.push_back(e);
        for (std::size_t ci : out.pieces[e].curves) cf.boundary_curves.push_back(ci);
      }
    std::sort(cf.boundary_curves.begin(), cf.boundary_curves.end());
    cf.boundary_curves.erase(std::unique(cf.boundary_curves.begin(), cf.boundary_curves.end()),
                             cf.boundary_curves.end());
    if (cf.has_interior_point && cf.inside_polygon != (P.locate(cf.interior_point) < 0))
      throw std::logic_error("caging_set: face sample disagrees with the inside/outside structure");
  }

  // Regions: outside faces merged across mergeable edges.
  UnionFind uf(F);
  for (std::size_t i = 0; i < arr.edges.size(); ++i)
    if (mergeable[i] && !out.faces[arr.edges[i].face_left].inside_polygon &&
        !out.faces[arr.edges[i].face_right].inside_polygon)
      uf.unite(arr.edges[i].face_left, arr.edges[i].face_right);
  std::map<std::size_t, std::size_t> region_of_root;
  for (std::size_t f = 0; f < F; ++f) {
    if (out.faces[f].inside_polygon) continue;
    ++out.counts.faces_outside;
    auto [it, fresh] = region_of_root.try_emplace(uf.find(f), out.regions.size());
    if (fresh) out.regions.emplace_back();
    CagingRegion& r = out.regions[it->second];
    r.faces.push_back(f);
    if (!out.faces[f].bounded) r.bounded = false;
    r.area += out.faces[f].area;
    out.faces[f].region = it->second;
  }
  out.counts.regions = out.regions.size();

  // Labels.
  const auto t_lab = detail::ThreadCpuClock::now();
  std::unique_ptr<PlacementDecider> decider;
  PlacementOracle oracle = oracle_in;
  if (!oracle) {
    decider = std::make_unique<PlacementDecider>(P);
    oracle = [&decider](const Point2& x, const Point2& y, const Point2& z) {
      return decider->decide(x, y, z).verdict;
    };
  }
  // The third finger far away: only (a, b) can cage (thesis 5.3).
  const Point2 far{xmax + 10 * diag + 1, ymax + 10 * diag + 1};
  const PlacementVerdict far_verdict = oracle(a, b, far);
  ++out.counts.oracle_calls;
  out.base_pair_cages = far_verdict == PlacementVerdict::caging;
  for (CagingRegion& r : out.regions) {
    if (out.base_pair_cages) {
      r.label = PlacementVerdict::caging;
      r.method = "base pair cages: all of F";
      continue;
    }
    if (!r.bounded) {
      r.label = far_verdict;
      r.method = "unbounded: the third finger far away";
      continue;
    }
    const CagingFace* with_sample = nullptr;
    for (std::size_t f : r.faces)
      if (out.faces[f].has_interior_point) {
        with_sample = &out.faces[f];
        break;
      }
    if (!with_sample) {
      r.label = PlacementVerdict::undecided;
      r.method = "no certified interior point";
      continue;
    }
    r.interior_point = with_sample->interior_point;
    r.label = oracle(a, b, r.interior_point);
    ++out.counts.oracle_calls;
    r.method = "oracle";
  }
  for (std::size_t f = 0; f < F; ++f) {
    CagingFace& cf = out.faces[f];
    if (cf.inside_polygon) continue;
    cf.label = out.regions[cf.region].label;
    if (cf.label == PlacementVerdict::caging) {
      ++out.counts.caging_faces;
      out.caging_area += cf.area;
    }
    if (cf.label == PlacementVerdict::undecided) ++out.counts.undecided_faces;
  }
  out.timings.labels = detail::cpu_seconds_since(t_lab);

  // K(a, b): pieces between a caging and a non-caging face (∂P excluded).
  for (std::size_t i = 0; i < out.pieces.size(); ++i) {
    ArrangementPiece& pc = out.pieces[i];
    if (pc.polygon_edge >= 0) continue;
    const CagingFace &l = out.faces[pc.face_left], &r = out.faces[pc.face_right];
    if (l.inside_polygon || r.inside_polygon) continue;
    const bool k = (l.label == PlacementVerdict::caging && r.label == PlacementVerdict::non_caging) ||
                   (r.label == PlacementVerdict::caging && l.label == PlacementVerdict::non_caging);
    if (k) {
      pc.on_caging_curve = true;
      out.caging_curve.push_back(i);
    }
  }
  out.counts.caging_curve_pieces = out.caging_curve.size();
  out.timings.total = detail::cpu_seconds_since(t_start);
  return out;
}

}  // namespace cagekit::three_finger
