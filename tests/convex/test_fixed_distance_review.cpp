// SPDX-License-Identifier: GPL-3.0-or-later
// Review / attack of FixedDistanceStructure (thesis chapter 8; docs/convex.md, "Fixed base
// distance (chapter 8)"): its verdicts (certified filters, interval θ-walk, exact fallback) must
// EQUAL the direct exact decision CagingSolver::decide (same base pair, independent frame map) and
// G_δ (three_finger::PlacementDecider). Awkward inputs: tiny / huge scales, thin polygons (near-
// parallel and antiparallel edges), nearly collinear vertices, many vertices on a circle, lattice
// polygons with axis-parallel and 3-4-5 edges (event orientations), base fingers on vertices and on
// lines through vertices, c on ∂P and next to it, c next to K (exact bisection), α = π, the
// renamed / swapped base pairs, |ab| = d in axis, 3-4-5 and 5-12-13 directions and |ab| = d ± 1 ulp
// (must not answer), the file loader on hostile files, and the CLI.
// CAGEKIT_REVIEW_SCALE=k multiplies the sweep sizes (bigger runs outside the suite).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "convex/fixed_distance_support.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

int review_scale() {
  if (const char* e = std::getenv("CAGEKIT_REVIEW_SCALE")) return std::max(1, std::atoi(e));
  return 1;
}

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string pt_str(const Point2& p) { return "(" + g17(p.x) + ", " + g17(p.y) + ")"; }
std::string poly_str(const Polygon& P) {
  std::string s = "[";
  for (const auto& v : P.vertices()) s += "[" + g17(v.x) + ", " + g17(v.y) + "], ";
  return s + "]";
}

// Base directions (p, q) / den: axis, 3-4-5, 5-12-13 (each with all signs / swaps).
struct Dir {
  int p, q, den;
};
const std::vector<Dir>& dirs() {
  static const std::vector<Dir> v = [] {
    std::vector<Dir> r{{1, 0, 1}, {0, 1, 1}, {-1, 0, 1}, {0, -1, 1}};
    for (int sx : {1, -1})
      for (int sy : {1, -1}) {
        r.push_back({3 * sx, 4 * sy, 5});
        r.push_back({4 * sx, 3 * sy, 5});
        r.push_back({5 * sx, 12 * sy, 13});
        r.push_back({12 * sx, 5 * sy, 13});
      }
    return r;
  }();
  return v;
}

Polygon scaled(const Polygon& P, double s, double ox = 0, double oy = 0) {
  std::vector<Point2> v;
  for (const auto& p : P.vertices()) v.push_back({p.x * s + ox, p.y * s + oy});
  return Polygon::from_vertices(v);
}

std::optional<Polygon> try_convex(const std::vector<Point2>& v) {
  try {
    Polygon p = Polygon::from_vertices(v);
    if (p.is_convex() && p.size() == v.size()) return p;
  } catch (const InputError&) {
  }
  return std::nullopt;
}

// Polygon families (kind 0..5).
std::optional<Polygon> make_polygon(std::mt19937_64& rng, int kind, std::size_t n) {
  std::uniform_real_distribution<double> U(0, 1);
  switch (kind) {
    case 0: return test::random_convex_polygon(rng, n);
    case 1: {  // many vertices on a circle (doubles of cos/sin: nearly collinear neighbours at big n)
      std::vector<Point2> v;
      const double r0 = U(rng) * 6.283;
      for (std::size_t k = 0; k < n; ++k)
        v.push_back({std::cos(r0 + 6.283185307179586 * k / n), std::sin(r0 + 6.283185307179586 * k / n)});
      return try_convex(v);
    }
    case 2: {  // thin ellipse: near-parallel / near-antiparallel edges
      std::vector<double> ang(n);
      for (auto& a : ang) a = U(rng) * 6.283185307179586;
      std::sort(ang.begin(), ang.end());
      const double th = U(rng) < 0.5 ? 1e-3 : 0.05, rot = U(rng) * 6.283;
      std::vector<Point2> v;
      for (double a : ang) {
        const double x = std::cos(a), y = th * std::sin(a);
        v.push_back({x * std::cos(rot) - y * std::sin(rot), x * std::sin(rot) + y * std::cos(rot)});
      }
      return try_convex(v);
    }
    case 3: {  // nearly collinear: a vertex pushed out of an edge midpoint by a relative 1e-9
      const Polygon P = test::random_convex_polygon(rng, std::max<std::size_t>(3, n - 1));
      std::vector<Point2> v = P.vertices();
      const std::size_t i = rng() % v.size();
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      const double ex = b.x - a.x, ey = b.y - a.y;
      const double eps = U(rng) < 0.5 ? 1e-9 : 1e-13;
      const Point2 m{0.5 * (a.x + b.x) + eps * ey, 0.5 * (a.y + b.y) - eps * ex};  // outward (CCW: right)
      v.insert(v.begin() + static_cast<long>(i) + 1, m);
      return try_convex(v);
    }
    case 4: {  // lattice polygon (axis-parallel, 3-4-5 and antiparallel edges): hull of lattice points
      std::vector<Point2> base{{0, 0}, {4, 0}, {7, 4}, {7, 8}, {3, 11}, {-1, 8}, {-3, 4}};
      std::vector<Point2> v;
      for (const auto& p : base)
        if (U(rng) < 0.8) v.push_back(p);
      if (U(rng) < 0.5) v = {{0, 0}, {6, 0}, {9, 4}, {5, 7}, {0, 7}};  // one pair of parallel edges
      if (U(rng) < 0.3) v = {{0, 0}, {5, 0}, {8, 4}, {3, 4}};           // parallelogram (antiparallel)
      return try_convex(v);
    }
    default: {  // random convex with a 3-4-5 edge and an axis-parallel edge (events at rational t)
      std::vector<Point2> v{{0, 0}, {3, 0}};
      v.push_back({3 + 3 * 0.5, 4 * 0.5});
      v.push_back({2.0 - U(rng) * 0.5, 3.0 + U(rng)});
      v.push_back({-1.0 - U(rng), 1.5 + U(rng)});
      return try_convex(v);
    }
  }
}

struct Stats {
  long placements = 0, answered = 0, caging = 0, filtered = 0, walked = 0, exact = 0, na = 0, gdelta = 0,
       mismatches = 0, ulp_checked = 0, perms = 0, polygons = 0, refused = 0;
};

struct Checker {
  const Polygon& P;
  double d;
  Exact de;
  const FixedDistanceStructure& S;
  const CagingSolver& solver;
  const three_finger::PlacementDecider* gd;
  Stats& st;
  std::vector<std::string>& fails;

  void fail(const std::string& what) {
    ++st.mismatches;
    if (fails.size() < 20) fails.push_back(what + "\n  P = " + poly_str(P) + ", d = " + g17(d));
  }

  bool at_d(const Point2& p, const Point2& q) const {
    const Exact ex = Exact(q.x) - Exact(p.x), ey = Exact(q.y) - Exact(p.y);
    return ex * ex + ey * ey == de * de;
  }

  // structure == direct decide (same base pair); G_δ when `with_gd`. Returns the answer.
  std::optional<FixedDistanceAnswer> check(const Point2& a, const Point2& b, const Point2& c, const std::string& tag,
                                           bool with_gd) {
    if (P.locate(a) < 0 || P.locate(b) < 0 || P.locate(c) < 0) return std::nullopt;
    ++st.placements;
    const std::string where = tag + ": a = " + pt_str(a) + ", b = " + pt_str(b) + ", c = " + pt_str(c);
    FixedDistanceAnswer ans;
    try {
      ans = S.query(a, b, c);
    } catch (const std::exception& e) {
      fail(where + ": query threw " + e.what());
      return std::nullopt;
    }
    const Point2 f[3] = {a, b, c};
    if (ans.base_pair < 0) {
      if (at_d(a, b) || at_d(b, c) || at_d(c, a)) fail(where + ": a pair is at distance d but no base pair used");
      if (ans.verdict != FixedDistanceVerdict::not_applicable) fail(where + ": answered without a base pair");
      ++st.na;
      return ans;
    }
    const Point2 &p = f[ans.base_pair], &q = f[(ans.base_pair + 1) % 3], &r = f[(ans.base_pair + 2) % 3];
    if (!at_d(p, q)) fail(where + ": base pair not at distance d");
    std::optional<CageVerdict> direct;
    std::string dwhy;
    try {
      direct = fixed_test::direct_decide(solver, p, q, r, de);
    } catch (const InputError& e) {
      dwhy = e.what();
      if (e.code() == InputErrorCode::bad_finger) fail(where + ": direct says bad finger: " + dwhy);
    } catch (const std::exception& e) {
      fail(where + ": direct threw " + e.what());
    }
    if (ans.verdict == FixedDistanceVerdict::not_applicable) {
      ++st.na;
      if (direct && *direct != CageVerdict::boundary)
        fail(where + ": structure not applicable (" + ans.method + ") but direct decides " +
             (*direct == CageVerdict::caging ? "caging" : "not caging"));
      return ans;
    }
    ++st.answered;
    if (ans.verdict == FixedDistanceVerdict::caging) ++st.caging;
    if (ans.exact) ++st.exact;
    else if (ans.method.rfind("filter", 0) == 0) ++st.filtered;
    else ++st.walked;
    if (!direct) {
      fail(where + ": structure answers (" + ans.method + ") but direct refuses: " + dwhy);
    } else if (*direct == CageVerdict::boundary) {
      fail(where + ": structure answers " + to_string(ans.verdict) + " (" + ans.method + ") but direct says boundary");
    } else if ((*direct == CageVerdict::caging) != (ans.verdict == FixedDistanceVerdict::caging)) {
      fail(where + ": structure " + to_string(ans.verdict) + " (" + ans.method + "; " + ans.reason +
           ") vs direct " + (*direct == CageVerdict::caging ? "caging" : "not caging"));
    }
    if (with_gd && gd) {
      try {
        const auto g = gd->decide(a, b, c);
        if (g.verdict != three_finger::PlacementVerdict::undecided) {
          ++st.gdelta;
          if ((g.verdict == three_finger::PlacementVerdict::caging) != (ans.verdict == FixedDistanceVerdict::caging))
            fail(where + ": structure " + to_string(ans.verdict) + " (" + ans.method + ") vs G_delta (" + g.method + ")");
        }
      } catch (const std::exception& e) {
        // G_δ refusing (e.g. a finger on ∂P it does not model) is not a structure bug
      }
    }
    return ans;
  }
};

// far boundary of P along w from p (double; generation only)
std::optional<Point2> push_out(const Polygon& P, const Point2& p, const Point2& w, double h) {
  const auto t = fixed_test::far_boundary(P, p, w);
  if (!t) return std::nullopt;
  return Point2{p.x + (*t + h) * w.x, p.y + (*t + h) * w.y};
}

// One polygon: random bases in all directions, awkward third fingers.
void sweep_polygon(const Polygon& P, std::mt19937_64& rng, int bases, bool with_gd, bool near_k, Stats& st,
                   std::vector<std::string>& fails) {
  std::uniform_real_distribution<double> U(0, 1);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : P.vertices())
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  const double size = std::max(xmax - xmin, ymax - ymin);
  // minimum width over the directions
  double wmin = 1e300;
  for (const auto& dr : dirs()) {
    const double nx = -double(dr.q) / dr.den, ny = double(dr.p) / dr.den;
    double lo = 1e300, hi = -1e300;
    for (const auto& v : P.vertices()) lo = std::min(lo, v.x * nx + v.y * ny), hi = std::max(hi, v.x * nx + v.y * ny);
    wmin = std::min(wmin, hi - lo);
  }
  // d = 65 j 2^k (so d p / den is exact for den = 1, 5, 13), j in [8, 16)
  const double target = (0.35 + 0.5 * U(rng)) * std::max(wmin, size * 0.02);
  const int k = static_cast<int>(std::floor(std::log2(target / (65.0 * 8))));
  const double unit = std::ldexp(65.0, k);
  const double d = unit * std::max(1.0, std::round(target / unit));
  std::optional<FixedDistanceStructure> S;
  std::optional<CagingSolver> solver;
  try {
    S.emplace(P, d);
    solver.emplace(P, d);
  } catch (const InputError& e) {
    if (e.code() != InputErrorCode::unsupported) fails.push_back(std::string("build refused: ") + e.what() + " P = " + poly_str(P));
    ++st.refused;
    return;
  }
  ++st.polygons;
  std::unique_ptr<three_finger::PlacementDecider> gd;
  if (with_gd) {
    three_finger::PlacementOptions po;
    po.method = three_finger::PlacementMethod::connectivity_graph;
    gd = std::make_unique<three_finger::PlacementDecider>(P, po);
  }
  Checker ck{P, d, Exact(d), *S, *solver, gd.get(), st, fails};
  const double grid = std::ldexp(1.0, k - 12);
  auto snap = [&](double v) { return std::round(v / grid) * grid; };
  int gd_count = 0;
  for (int bi = 0; bi < bases; ++bi) {
    const Dir dr = dirs()[rng() % dirs().size()];
    const Point2 u{double(dr.p) / dr.den, double(dr.q) / dr.den};
    const Point2 nrm{-u.y, u.x};
    const double step = d / dr.den;  // exact
    auto other = [&](const Point2& a) { return Point2{a.x + step * dr.p, a.y + step * dr.q}; };
    double smin = 1e300, smax = -1e300;
    for (const auto& v : P.vertices()) smin = std::min(smin, v.x * nrm.x + v.y * nrm.y), smax = std::max(smax, v.x * nrm.x + v.y * nrm.y);
    Point2 a;
    const int mode = static_cast<int>(rng() % 4);
    if (mode == 0) {  // a on a vertex
      a = P.vertices()[rng() % P.size()];
      if (U(rng) < 0.5) {  // b on the far side along -u instead: use a as the second finger
        a = Point2{a.x - step * dr.p, a.y - step * dr.q};
      }
    } else {
      // the base line through a vertex (mode 1) or random
      double s = smin + (smax - smin) * (0.02 + 0.96 * U(rng));
      const Point2 v = P.vertices()[rng() % P.size()];
      if (mode == 1) s = v.x * nrm.x + v.y * nrm.y;
      double lo, hi;
      if (!fixed_test::chord(P, u, s, lo, hi)) continue;
      const double slack = d - (hi - lo);
      const double start = slack > 0 ? lo - slack * U(rng) : lo - d * 0.1 * U(rng);
      a = Point2{snap(start * u.x + s * nrm.x), snap(start * u.y + s * nrm.y)};
      if (mode == 1 && U(rng) < 0.5) {  // put the base line exactly through the vertex when u is axis-parallel
        if (dr.q == 0) a.y = v.y;
        if (dr.p == 0) a.x = v.x;
      }
    }
    const Point2 b = other(a);
    if (!ck.at_d(a, b)) continue;  // generation lost exactness (huge offsets)
    if (P.locate(a) < 0 || P.locate(b) < 0) continue;
    // third fingers
    std::vector<std::pair<Point2, std::string>> cs;
    for (int sidei = 0; sidei < 2; ++sidei) {
      const Point2 w = sidei == 0 ? nrm : Point2{-nrm.x, -nrm.y};
      for (int j = 0; j < 3; ++j) {
        const double fr = j == 0 ? 0.5 : U(rng);
        const Point2 col{a.x + (b.x - a.x) * fr, a.y + (b.y - a.y) * fr};
        for (double h : {0.0, 1e-12, 1e-7, 1e-3, 0.05 * U(rng), 0.5 * U(rng)})
          if (auto c = push_out(P, col, w, h * size)) cs.push_back({*c, "above h=" + g17(h)});
      }
    }
    for (int j = 0; j < 4; ++j)
      cs.push_back({{xmin - 0.3 * size + 1.6 * size * U(rng), ymin - 0.3 * size + 1.6 * size * U(rng)}, "box"});
    for (int j = 0; j < 3; ++j) {  // c on a vertex, next to it, on a column through it
      const Point2 v = P.vertices()[rng() % P.size()];
      cs.push_back({v, "c on vertex"});
      cs.push_back({{v.x + 1e-9 * size * nrm.x, v.y + 1e-9 * size * nrm.y}, "c next to vertex"});
      cs.push_back({{v.x + 0.2 * size * nrm.x, v.y + 0.2 * size * nrm.y}, "c on vertex column"});
      cs.push_back({{v.x - 0.2 * size * nrm.x, v.y - 0.2 * size * nrm.y}, "c on vertex column (below)"});
    }
    {  // c exactly on the column (in the thesis frame) through a vertex: v + m 2^j (-q, p)
      const double unit_n = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(size / (4.0 * dr.den)))));
      for (int j = 0; j < 3; ++j) {
        const Point2 v = P.vertices()[rng() % P.size()];
        for (int m : {1, -1, 3, -3}) {
          const Point2 c{v.x + m * unit_n * -dr.q, v.y + m * unit_n * dr.p};
          cs.push_back({c, "c on the exact column of a vertex"});
        }
      }
    }
    for (const auto& [c, tag] : cs) {
      const bool g = with_gd && (gd_count++ % 4 == 0);
      const auto r = ck.check(a, b, c, tag, g);
      if (!r) continue;
      // renamed fingers, and the base pair swapped (b, a): the frame turned by π
      if (rng() % 3 == 0) {
        ++st.perms;
        for (int perm = 0; perm < 3; ++perm) {
          std::optional<FixedDistanceAnswer> r2;
          if (perm == 0) r2 = ck.check(b, a, c, tag + " [swapped b,a]", false);
          if (perm == 1) r2 = ck.check(c, a, b, tag + " [renamed c,a,b]", false);
          if (perm == 2) r2 = ck.check(b, c, a, tag + " [renamed b,c,a]", false);
          if (r2 && r->verdict != FixedDistanceVerdict::not_applicable && r2->verdict != FixedDistanceVerdict::not_applicable &&
              r2->verdict != r->verdict)
            ck.fail(tag + ": renaming changed the verdict: " + to_string(r->verdict) + " (" + r->method + ") vs " +
                    to_string(r2->verdict) + " (" + r2->method + ") a = " + pt_str(a) + " b = " + pt_str(b) +
                    " c = " + pt_str(c) + " perm " + std::to_string(perm));
        }
      }
    }
    // |ab| = d ± 1 ulp: must not be answered through (a, b)
    for (int s = 0; s < 4; ++s) {
      Point2 b2 = b;
      if (s < 2) b2.x = std::nextafter(b.x, s == 0 ? INFINITY : -INFINITY);
      else b2.y = std::nextafter(b.y, s == 2 ? INFINITY : -INFINITY);
      if (P.locate(b2) < 0 || cs.empty()) continue;
      const Point2 c = cs.front().first;
      if (P.locate(c) < 0) continue;
      const auto r = S->query(a, b2, c);
      ++st.ulp_checked;
      if (r.base_pair == 0) ck.fail("ulp: |ab| != d answered through (a, b): a = " + pt_str(a) + " b = " + pt_str(b2));
      if (r.base_pair < 0 && r.verdict != FixedDistanceVerdict::not_applicable) ck.fail("ulp: answered without base pair");
    }
    // next to K: exact bisection along the column at the middle, then c stepped across
    if (near_k) {
      fixed_test::Base B;
      B.a = a, B.b = b, B.u = u;
      B.s = a.x * nrm.x + a.y * nrm.y;
      for (int sidei = 0; sidei < 2; ++sidei) {
        B.up = sidei == 0 ? nrm : Point2{-nrm.x, -nrm.y};
        const auto hb = fixed_test::boundary_heights(P, *solver, B, 0.5, ck.de, 1e-11 * size);
        if (!hb) continue;
        for (double h : {hb->first, hb->second, hb->first - 1e-9 * size, hb->second + 1e-9 * size})
          if (auto c = fixed_test::third_above(P, B, 0.5, h)) ck.check(a, b, *c, "near K h=" + g17(h), gd_count++ % 3 == 0);
      }
    }
  }
}

void report(const char* name, const Stats& st, const std::vector<std::string>& fails) {
  std::cout << "[review " << name << "] polygons " << st.polygons << " (refused " << st.refused << "), placements "
            << st.placements << ", answered " << st.answered << " (caging " << st.caging << "; filter " << st.filtered
            << ", interval walk " << st.walked << ", exact " << st.exact << "), not applicable " << st.na
            << ", G_delta compared " << st.gdelta << ", renamings " << st.perms << ", ulp probes " << st.ulp_checked
            << ", MISMATCHES " << st.mismatches << "\n";
  for (const auto& f : fails) std::cout << "  FAIL " << f << "\n";
}

}  // namespace

// Random convex polygons of every family, n = 3..64, at scales 1e-6 .. 1e6 and offset far from
// the origin; structure vs direct decide vs G_δ.
TEST(FixedDistanceReview, AwkwardPolygonsAndPlacements) {
  const std::uint64_t seed = test::test_seed(777001);
  std::mt19937_64 rng(seed);
  const int scale = review_scale();
  Stats st;
  std::vector<std::string> fails;
  const std::vector<std::size_t> ns{3, 4, 5, 6, 8, 12, 16, 24, 32, 48, 64};
  const double scales[] = {1e-6, 1.0 / 3, 1.0, 1e3, 1e6};
  for (int rep = 0; rep < scale; ++rep)
    for (int kind = 0; kind < 6; ++kind)
      for (std::size_t ni = 0; ni < ns.size(); ++ni) {
        const std::size_t n = ns[ni];
        if (kind >= 4 && ni > 0) continue;  // fixed vertex counts
        if ((kind == 1 || kind == 2 || kind == 3) && (ni % 2 == 1)) continue;
        auto P0 = make_polygon(rng, kind, n);
        if (!P0) continue;
        const double s = scales[rng() % 5];
        const double off = (rng() % 3 == 0) ? 1e3 * s : 0.0;
        std::optional<Polygon> P;
        try {
          P = scaled(*P0, s, off, -off);
          if (!P->is_convex()) continue;
        } catch (const InputError&) {
          continue;
        }
        SCOPED_TRACE("seed " + std::to_string(seed) + " kind " + std::to_string(kind) + " n " + std::to_string(n));
        sweep_polygon(*P, rng, n <= 16 ? 6 : 3, /*with_gd=*/n <= 16, /*near_k=*/n <= 24 && rep == 0, st, fails);
      }
  report("awkward", st, fails);
  EXPECT_EQ(st.mismatches, 0);
  EXPECT_GT(st.answered, 200);
  EXPECT_GT(st.caging, 10);
  EXPECT_GT(st.walked, 10);
}

// Exact scale / translation invariance: placements found at unit scale (base fingers below a
// chord shorter than d, c above P and next to K by exact bisection) are replayed with P, d and
// the fingers scaled by 2^k (exact in doubles) for k from -520 (products underflow: the filters
// must give up, never misjudge) to +500 (squares overflow), and translated by a dyadic offset. The
// verdict must equal the unit-scale direct decision.
TEST(FixedDistanceReview, DyadicScalesUnderflowOverflowTranslation) {
  const std::uint64_t seed = test::test_seed(777002);
  std::mt19937_64 rng(seed);
  const int scale = review_scale();
  std::uniform_real_distribution<double> U(0, 1);
  struct Case {
    Point2 a, b, c;
    CageVerdict v;
  };
  Stats st;
  std::vector<std::string> fails;
  long replays = 0, replay_answered = 0;
  const int ks[] = {-90, -40, 0, 37, 90};  // the canonical space accepts 1e-30..1e60 (docs/numeric-model.md)
  for (int rep = 0; rep < scale; ++rep)
    for (std::size_t n : {3, 4, 5, 6, 8, 12, 16}) {
      for (int kind : {0, 3, 5}) {
        auto P0 = make_polygon(rng, kind, n);
        if (!P0) continue;
        const double d = fixed_test::pick_distance(*P0, 0.55 + 0.25 * U(rng));
        std::optional<CagingSolver> solver;
        try {
          solver.emplace(*P0, d);
        } catch (const InputError&) {
          continue;
        }
        const Exact de(d);
        std::vector<Case> cases;
        for (int bi = 0; bi < 5; ++bi) {
          const auto B = fixed_test::random_base(*P0, d, rng);
          if (!B) continue;
          auto add = [&](const Point2& c) {
            if (P0->locate(c) < 0) return;
            try {
              cases.push_back({B->a, B->b, c, fixed_test::direct_decide(*solver, B->a, B->b, c, de)});
            } catch (const InputError&) {
            }
          };
          for (double h : {1e-9, 1e-4, 0.01, 0.05, 0.2})
            if (auto c = fixed_test::third_above(*P0, *B, 0.1 + 0.8 * U(rng), h)) add(*c);
          for (double frac : {0.35, 0.6}) {
            const auto hb = fixed_test::boundary_heights(*P0, *solver, *B, frac, de, 1e-12);
            if (!hb) continue;
            for (double h : {hb->first, hb->second})
              if (auto c = fixed_test::third_above(*P0, *B, frac, h)) add(*c);
          }
        }
        for (int k : ks) {
          const double s = std::ldexp(1.0, k);
          const bool shift = rng() % 2 == 0;
          const double T = shift ? std::ldexp(3.0, k + 3) : 0.0;  // a dyadic offset
          auto map = [&](const Point2& p) { return Point2{p.x * s + T, p.y * s - T}; };
          // the replay needs an exact map (2^k scaling is exact; the translation may round)
          auto exact_map = [&](const Point2& p) {
            const Point2 q = map(p);
            return Exact(q.x) == Exact(p.x) * Exact(s) + Exact(T) && Exact(q.y) == Exact(p.y) * Exact(s) - Exact(T);
          };
          bool all_exact = true;
          for (const auto& v : P0->vertices()) all_exact = all_exact && exact_map(v);
          if (!all_exact) continue;
          std::optional<Polygon> P;
          std::optional<FixedDistanceStructure> S;
          try {
            P = scaled(*P0, s, T, -T);
            if (!P->is_convex()) continue;  // the translation rounded a nearly collinear vertex
            S.emplace(*P, d * s);
          } catch (const InputError& e) {
            fails.push_back(std::string("scaled build refused (k = ") + std::to_string(k) + "): " + e.what());
            ++st.mismatches;
            continue;
          }
          for (const auto& cs : cases) {
            if (!exact_map(cs.a) || !exact_map(cs.b) || !exact_map(cs.c)) continue;  // the translation rounded
            const Point2 a = map(cs.a), b = map(cs.b), c = map(cs.c);
            if (!S->at_distance(a, b)) continue;
            ++replays;
            FixedDistanceAnswer r;
            try {
              r = S->query(a, b, c);
            } catch (const std::exception& e) {
              ++st.mismatches;
              fails.push_back(std::string("query threw at k = ") + std::to_string(k) + ": " + e.what());
              continue;
            }
            const std::string where = "k = " + std::to_string(k) + " T = " + g17(T) + " unit a = " + pt_str(cs.a) +
                                      " b = " + pt_str(cs.b) + " c = " + pt_str(cs.c) + " P = " + poly_str(*P0) +
                                      " d = " + g17(d) + ": " + to_string(r.verdict) + " (" + r.method + ")";
            if (r.verdict == FixedDistanceVerdict::not_applicable) {
              if (cs.v != CageVerdict::boundary && r.base_pair == 0 && S->skipped().empty() &&
                  r.method.find("unsupported") == std::string::npos) {
                ++st.mismatches;
                if (fails.size() < 20) fails.push_back(where + " but unit direct decides");
              }
              continue;
            }
            ++replay_answered;
            r.exact ? ++st.exact : (r.method.rfind("filter", 0) == 0 ? ++st.filtered : ++st.walked);
            if (cs.v == CageVerdict::caging) ++st.caging;
            if (cs.v == CageVerdict::boundary || (cs.v == CageVerdict::caging) != (r.verdict == FixedDistanceVerdict::caging)) {
              ++st.mismatches;
              std::string extra;
              if (fails.size() < 20) {  // who is right: the scaled direct decision and G_δ at both scales
                try {
                  const CagingSolver s2(*P, d * s);
                  const auto v2 = fixed_test::direct_decide(s2, a, b, c, Exact(d * s));
                  extra += "; scaled direct " + std::string(v2 == CageVerdict::caging ? "caging" : v2 == CageVerdict::boundary ? "boundary" : "not caging");
                } catch (const std::exception& e) {
                  extra += std::string("; scaled direct threw ") + e.what();
                }
                for (int g = 0; g < 2; ++g) {
                  try {
                    three_finger::PlacementOptions po;
                    po.method = three_finger::PlacementMethod::connectivity_graph;
                    const three_finger::PlacementDecider gdd(g == 0 ? *P0 : *P, po);
                    const auto gv = g == 0 ? gdd.decide(cs.a, cs.b, cs.c) : gdd.decide(a, b, c);
                    extra += std::string(g == 0 ? "; unit G_delta " : "; scaled G_delta ") +
                             (gv.verdict == three_finger::PlacementVerdict::caging ? "caging" : gv.verdict == three_finger::PlacementVerdict::undecided ? "undecided" : "not caging");
                  } catch (const std::exception& e) {
                    extra += std::string(g == 0 ? "; unit G_delta threw " : "; scaled G_delta threw ") + e.what();
                  }
                }
              }
              if (fails.size() < 20) fails.push_back(where + " vs unit direct " + (cs.v == CageVerdict::caging ? "caging" : cs.v == CageVerdict::boundary ? "boundary" : "not caging") + extra);
            }
          }
        }
      }
    }
  st.placements = replays;
  st.answered = replay_answered;
  report("dyadic scales", st, fails);
  EXPECT_EQ(st.mismatches, 0);
  EXPECT_GT(replay_answered, 200);
  EXPECT_GT(st.walked, 10);
}

// BUG (fixed-distance structure, found by review): building the structure for a polygon with
// huge or tiny coordinates (here a quadrilateral scaled by 2^300 ~ 2e90, or by 2^-520 ~ 3e-157)
// kills the process with SIGFPE instead of an InputError: FixedDistanceStructure -> CagingSolver
// -> two_finger_equilibrium_curves -> rational_between -> bracket (src/convex/orientation.cpp)
// converts OrientationRoot::t_double() = inf/NaN to mpq (mpq_set_d -> __gmp_invalid_operation).
// `cagekit preprocess` crashes (exit 136); `cagekit query` on the same polygon gives a clear
// "error: ... coordinates up to 1e+60" (2^300) or answers (2^-520). Repro:
//   {"vertices": [[0,0],[4,0],[5,3],[1,4]]} * 2^300, cagekit preprocess P.json --distance 1.5*2^300 -o S.json
// Run through the CLI (a crash would kill the test binary). Expected: exit 2 with "error:".
// FIXED: CanonicalSpace refuses polygons outside 1e-30..1e60 (and d outside it) with an InputError.
TEST(FixedDistanceReviewKnownBugs, HugeOrTinyPolygonCrashesPreprocess) {
  for (int k : {300, -520}) {
    const double s = std::ldexp(1.0, k);
    std::string json = "{\"vertices\": [";
    const double v[4][2] = {{0, 0}, {4, 0}, {5, 3}, {1, 4}};
    for (int i = 0; i < 4; ++i) json += std::string(i ? ", " : "") + "[" + g17(v[i][0] * s) + ", " + g17(v[i][1] * s) + "]";
    json += "]}";
    const std::string poly = test::temp_file(json);
    const auto r = test::run_cli({"preprocess", poly, "--distance", g17(1.5 * s), "-o", test::temp_file("", ".cks.json")});
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << "k = " << k << ": exit " << r.exit_code << " " << r.err;
    if (r.exit_code == 2) EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
  }
}

// BUG (exact layer under the structure, found by review): verdicts are not scale invariant at tiny
// scales. The triangle below with d = 0.3125 and the placement (a, b, c) is NOT caging at unit
// scale (CagingSolver::decide and G_δ agree); scaled by 2^-300 (P, d, fingers: exact in doubles)
// FixedDistanceStructure says caging (interval θ-walk; with filters off the exact walk too) and
// so does CagingSolver::decide on the scaled polygon, while G_δ on the scaled input says not
// caging / undecided. So the structure's verdict differs from G_δ and from the truth (k = -250
// is still right). Root cause (exact layer, shared with CagingSolver): the double filter
// approx_root of compare(OrientationRoot, OrientationRoot) in src/convex/orientation.cpp (and its
// copy `approx` in caging_curve.cpp for piece_contains) bounds the error of p + q sqrt(D) by
// 16 eps (|p| + |q| sqrt(D)) + 8 DBL_MIN, which is false when D underflows: here the roots of the
// equilibrium pieces have D ~ s^4 ~ 1e-180..0 (D.get_d() = 0 at k = -300) and q ~ 1e90..1e180,
// so t_double() = -1.916 for the root t = -4.077 and compare() returns wrong signs (piece
// membership of the equilibrium walls, event order). The FloatWalker's own root_iv is sound
// here (ex(0) = [-denorm_min, denorm_min]) but it walks the wrong exact data.
// FIXED as described in the test body.
TEST(FixedDistanceReviewKnownBugs, TinyScaleChangesVerdict) {
  const Polygon P0 = Polygon::from_vertices({{-1.1202179999999999, 0.50564799999999999},
                                             {1.009436, -0.60579700000000003},
                                             {1.2506699999999999, -0.33129799999999998}});
  const double d = 0.3125;
  const Point2 a{0.80412960052490234, -0.50295448303222656}, b{1.1166296005249023, -0.50295448303222656},
      c{1.0407825514564792, -0.2571057356211236};
  const FixedDistanceStructure S0(P0, d);
  const auto r0 = S0.query(a, b, c);
  EXPECT_EQ(r0.verdict, FixedDistanceVerdict::not_caging) << r0.method;
  for (int k : {-40, -100, -200, -250, -300}) {
    const double s = std::ldexp(1.0, k);
    const Polygon P = scaled(P0, s);
    // FIXED: the canonical space refuses diagonals below 1e-30 (k <= -100 here), and the root
    // filter refuses underflowing p, q, D; inside the range the verdict must not change.
    std::optional<FixedDistanceStructure> built;
    try {
      built.emplace(P, d * s);
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), InputErrorCode::unsupported) << "k = " << k << ": " << e.what();
      EXPECT_LE(k, -100) << e.what();
      continue;
    }
    const FixedDistanceStructure& S = *built;
    const Point2 as{a.x * s, a.y * s}, bs{b.x * s, b.y * s}, cs{c.x * s, c.y * s};
    const auto r = S.query(as, bs, cs);
    std::cout << "k = " << k << ": " << to_string(r.verdict) << " (" << r.method << "; " << r.reason << "), events "
              << S.event_count() << " (unit " << S0.event_count() << "), intervals " << S.interval_count() << " (unit "
              << S0.interval_count() << "), equilibrium curves " << S.equilibrium_curve_count() << " (unit "
              << S0.equilibrium_curve_count() << ")\n";
    EXPECT_EQ(r.verdict, r0.verdict) << "k = " << k << ": " << r.method;
  }
}

// The file loader on hostile files: every mutation of a valid file is refused with an InputError
// (never another exception, never a crash), and the untouched file loads to the same answers.
TEST(FixedDistanceReview, LoaderRefusesHostileFiles) {
  std::mt19937_64 rng(777003);
  const Polygon P = test::random_convex_polygon(rng, 7);
  const double d = fixed_test::pick_distance(P, 0.6);
  const FixedDistanceStructure S(P, d);
  std::ostringstream os;
  S.save(os);
  const std::string good = os.str();
  const nlohmann::json J = nlohmann::json::parse(good);
  {
    std::istringstream in(good);
    const auto L = FixedDistanceStructure::load(in, P);
    EXPECT_EQ(L.event_count(), S.event_count());
  }
  std::vector<std::pair<std::string, std::string>> bad;  // (what, text)
  bad.push_back({"empty", ""});
  bad.push_back({"null", "null"});
  bad.push_back({"array", "[]"});
  bad.push_back({"object", "{}"});
  bad.push_back({"garbage", "\x01\x02\xff"});
  for (double f : {0.1, 0.5, 0.9, 0.999}) bad.push_back({"truncated " + g17(f), good.substr(0, static_cast<std::size_t>(f * good.size()))});
  auto mut = [&](const std::string& what, auto fn) {
    nlohmann::json j = J;
    fn(j);
    bad.push_back({what, j.dump()});
  };
  mut("version 3", [](auto& j) { j["version"] = 3; });
  mut("version string", [](auto& j) { j["version"] = "1"; });
  mut("version float", [](auto& j) { j["version"] = 1.5; });
  mut("version huge", [](auto& j) { j["version"] = 18446744073709551615ull; });
  mut("version -1", [](auto& j) { j["version"] = -1; });
  mut("no version", [](auto& j) { j.erase("version"); });
  mut("format", [](auto& j) { j["format"] = "cagekit-fixed-distanc"; });
  mut("vertex ulp", [](auto& j) { j["polygon"][2][0] = std::nextafter(j["polygon"][2][0].template get<double>(), 1e300); });
  mut("vertex string", [](auto& j) { j["polygon"][1][1] = "0.5"; });
  mut("vertex 3 coords", [](auto& j) { j["polygon"][1].push_back(0.0); });
  mut("extra vertex", [](auto& j) { j["polygon"].push_back(j["polygon"][0]); });
  mut("rotated vertices", [](auto& j) {
    auto v = j["polygon"];
    nlohmann::json w = nlohmann::json::array();
    for (std::size_t i = 1; i <= v.size(); ++i) w.push_back(v[i % v.size()]);
    j["polygon"] = w;
  });
  mut("d null (NaN)", [](auto& j) { j["d"] = nullptr; });
  mut("d negative", [](auto& j) { j["d"] = -j["d"].template get<double>(); });
  mut("d zero", [](auto& j) { j["d"] = 0.0; });
  mut("d ulp", [](auto& j) { j["d"] = std::nextafter(j["d"].template get<double>(), 1e300); });
  mut("d and d_exact changed", [&](auto& j) {
    const double d2 = d * 1.25;
    j["d"] = d2;
    Exact e(d2);
    e.canonicalize();
    j["d_exact"] = e.get_str();
  });
  mut("d_exact number", [](auto& j) { j["d_exact"] = 1; });
  mut("events removed", [](auto& j) { j["events"].erase(j["events"].size() - 1); });
  mut("events empty", [](auto& j) {
    j["events"] = nlohmann::json::array();
    j["intervals"] = nlohmann::json::array();
  });
  mut("event t changed", [](auto& j) {
    for (auto& e : j["events"])
      if (!e["infinite"].template get<bool>()) {
        e["t"] = std::nextafter(e["t"].template get<double>(), 1e300);
        break;
      }
  });
  mut("event t string", [](auto& j) { j["events"][0]["t"] = "0"; });
  mut("event infinite string", [](auto& j) { j["events"][0]["infinite"] = "no"; });
  mut("event exact changed", [](auto& j) { j["events"][0]["exact"] = "t = 0"; });
  mut("events unsorted", [](auto& j) {
    if (j["events"].size() >= 2) std::swap(j["events"][0], j["events"][1]);
  });
  mut("events doubled", [&](auto& j) {
    auto e = j["events"], i = j["intervals"];
    for (const auto& x : J["events"]) e.push_back(x);
    for (const auto& x : J["intervals"]) i.push_back(x);
    j["events"] = e;
    j["intervals"] = i;
  });
  mut("interval e1 huge", [](auto& j) { j["intervals"][0]["e1"] = 1e20; });
  mut("interval e1 -1", [](auto& j) { j["intervals"][0]["e1"] = -1; });
  mut("interval e2 float", [](auto& j) { j["intervals"][0]["e2"] = 1.5; });
  mut("interval e1 other", [&](auto& j) { j["intervals"][0]["e1"] = (j["intervals"][0]["e1"].template get<std::size_t>() + 1) % P.size(); });
  mut("interval from_event out of range", [](auto& j) { j["intervals"][0]["from_event"] = j["events"].size(); });
  mut("interval upper_edges huge", [](auto& j) { j["intervals"][0]["upper_edges"].push_back(1u << 31); });
  mut("interval triangular changed", [](auto& j) {
    auto& t = j["intervals"][0]["triangular_edges"];
    if (t.empty()) t.push_back(0);
    else t.erase(t.size() - 1);
  });
  mut("interval defined flipped", [](auto& j) { j["intervals"][0]["defined"] = !j["intervals"][0]["defined"].template get<bool>(); });
  mut("interval sample changed", [](auto& j) { j["intervals"][0]["sample_t"] = "12345/7"; });
  mut("interval not object", [](auto& j) { j["intervals"][0] = 5; });
  mut("intervals missing key", [](auto& j) { j["intervals"][0].erase("sample_t"); });
  bad.push_back({"deep nesting", std::string(200000, '[') + std::string(200000, ']')});
  bad.push_back({"huge number", "{\"format\": \"cagekit-fixed-distance\", \"version\": 1e999999}"});
  int refused = 0;
  for (const auto& [what, text] : bad) {
    std::istringstream in(text);
    try {
      (void)FixedDistanceStructure::load(in, P);
      ADD_FAILURE() << what << ": accepted";
    } catch (const InputError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()), "") << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": not an InputError: " << e.what();
    }
  }
  std::cout << "[review loader] " << refused << " of " << bad.size() << " hostile files refused with InputError\n";
  // the wrong polygon
  {
    std::vector<Point2> v = P.vertices();
    v[0].x = std::nextafter(v[0].x, -1e300);
    if (auto Q = try_convex(v)) {
      std::istringstream in(good);
      EXPECT_THROW((void)FixedDistanceStructure::load(in, *Q), InputError);
    }
  }
}

// The CLI: preprocess, then query --structure on a stdin batch of generated lines (caging, not
// caging, near K, ±1 ulp, fingers inside / on ∂P, renamed fingers, two-finger lines) must print
// exactly what plain query prints.
TEST(FixedDistanceReview, CliStructureEqualsPlainQuery) {
  std::mt19937_64 rng(777004);
  std::uniform_real_distribution<double> U(0, 1);
  const Polygon P = test::random_convex_polygon(rng, 9);
  const double d = fixed_test::pick_distance(P, 0.62);
  const CagingSolver solver(P, d);
  std::string poly = "{\"vertices\": [";
  for (std::size_t i = 0; i < P.size(); ++i)
    poly += std::string(i ? ", " : "") + "[" + g17(P.vertices()[i].x) + ", " + g17(P.vertices()[i].y) + "]";
  poly += "]}";
  const std::string pf = test::temp_file(poly), sf = test::temp_file("", ".cks.json");
  auto r = test::run_cli({"preprocess", pf, "--distance", g17(d), "-o", sf});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string lines;
  int n3 = 0;
  auto line = [&](std::initializer_list<Point2> f) {
    for (const auto& p : f) lines += g17(p.x) + " " + g17(p.y) + " ";
    lines += "\n";
    ++n3;
  };
  for (int bi = 0; bi < 14 && n3 < 160; ++bi) {
    const auto B = fixed_test::random_base(P, d, rng);
    if (!B) continue;
    for (double h : {1e-9, 1e-3, 0.02, 0.3})
      if (auto c = fixed_test::third_above(P, *B, 0.15 + 0.7 * U(rng), h)) {
        line({B->a, B->b, *c});
        if (h == 0.02) line({*c, B->a, B->b}), line({B->b, B->a, *c});
      }
    if (const auto hb = fixed_test::boundary_heights(P, solver, *B, 0.5, Exact(d), 1e-10))
      for (double h : {hb->first, hb->second})
        if (auto c = fixed_test::third_above(P, *B, 0.5, h)) line({B->a, B->b, *c});
    const Point2 b2{std::nextafter(B->b.x, 1e300), B->b.y};
    if (auto c = fixed_test::third_above(P, *B, 0.5, 0.01)) line({B->a, b2, *c});
    line({B->a, B->b, P.vertices()[rng() % P.size()]});  // c on ∂P
    line({B->a, B->b, {0.0, 0.0}});                       // c inside (random polygons contain 0)
    line({B->a, B->b});                                   // two fingers
  }
  const auto plain = test::run_cli({"query", pf}, lines);
  const auto with = test::run_cli({"query", pf, "--structure", sf}, lines);
  const auto withj = test::run_cli({"query", pf, "--structure", sf, "--json"}, lines);
  EXPECT_EQ(with.exit_code, plain.exit_code) << with.err << plain.err;
  // line by line, to name the first difference
  std::istringstream a(plain.out), b(with.out), in(lines), jj(withj.out);
  std::string la, lb, li, lj;
  int k = 0, diffs = 0, by_structure = 0;
  while (std::getline(a, la)) {
    std::getline(b, lb);
    std::getline(in, li);
    std::getline(jj, lj);
    ++k;
    if (lj.find("\"structure\"") != std::string::npos) ++by_structure;
    if (la != lb && diffs++ < 5) ADD_FAILURE() << "line " << k << " '" << li << "': plain '" << la << "' vs structure '" << lb << "' (" << lj << ")";
  }
  std::cout << "[review cli] " << k << " lines, " << by_structure << " answered by the structure, " << diffs << " differences\n";
  EXPECT_EQ(with.out, plain.out);
  EXPECT_GT(by_structure, 20);
}

// Orientations next to the events of the canonical space: base directions with rational
// tan(α/2) = r / s within 0, ±1/s of an event's t (s = 2^8 .. 2^24; Pythagorean directions
// ((s² - r²), ∓2rs) / (r² + s²), d = (r² + s²) 2^-e so that b = a + d u is exact), both
// orientations of the base line and both sides; c above P, next to ∂P and next to K. This
// drives locate() and the walk's first event next to t0.
TEST(FixedDistanceReview, NearEventOrientations) {
  const std::uint64_t seed = test::test_seed(777005);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const int scale = review_scale();
  Stats st;
  std::vector<std::string> fails;
  for (int rep = 0; rep < scale; ++rep)
    for (std::size_t n : {3, 4, 5, 6, 8, 12}) {
      const Polygon P = test::random_convex_polygon(rng, n);
      double wmin = 1e300;
      for (int k = 0; k < 16; ++k) {
        const double an = M_PI * k / 16, nx = std::cos(an), ny = std::sin(an);
        double lo = 1e300, hi = -1e300;
        for (const auto& v : P.vertices()) lo = std::min(lo, v.x * nx + v.y * ny), hi = std::max(hi, v.x * nx + v.y * ny);
        wmin = std::min(wmin, hi - lo);
      }
      const double target = (0.5 + 0.3 * U(rng)) * wmin;
      for (double sden : {256.0, 65536.0, 16777216.0}) {
        // d = den 2^-e with den = r² + s² ~ s² (1 + t²): pick e from the first event's den below
        std::optional<CagingSolver> probe;
        // the events depend on d: fix d from s alone (den ≈ s² (1 + t²) varies per event, so
        // each event gets its own structure)
        const double dd0 = target;
        try {
          probe.emplace(P, dd0);
        } catch (const InputError&) {
          continue;
        }
        std::vector<double> evts;
        for (const auto& e : probe->space().events())
          if (!e.angle.infinite && std::fabs(e.angle.t_double()) < 50) evts.push_back(e.angle.t_double());
        std::shuffle(evts.begin(), evts.end(), rng);
        if (evts.size() > 3) evts.resize(3);
        for (double tev : evts) {
          const double r0 = std::round(tev * sden);
          for (double delta : {-1.0, 0.0, 1.0}) {
            const double r = r0 + delta, s = sden;
            const double den = r * r + s * s;  // exact (< 2^53)
            const int e = static_cast<int>(std::ceil(std::log2(den / target)));
            const double d = std::ldexp(den, -e);
            if (!(d > 0.3 * target && d < 1.01 * target)) continue;
            std::optional<FixedDistanceStructure> S;
            std::optional<CagingSolver> solver;
            try {
              S.emplace(P, d);
              solver.emplace(P, d);
            } catch (const InputError&) {
              continue;
            }
            ++st.polygons;
            Checker ck{P, d, Exact(d), *S, *solver, nullptr, st, fails};
            std::unique_ptr<three_finger::PlacementDecider> gd;
            if (n <= 8) {
              three_finger::PlacementOptions po;
              po.method = three_finger::PlacementMethod::connectivity_graph;
              gd = std::make_unique<three_finger::PlacementDecider>(P, po);
              ck.gd = gd.get();
            }
            // cos α = (s² - r²)/den, sin α = 2rs/den; u = (cos α, -sin α) (σ = +1) or -u
            const double px = s * s - r * r, py = -2 * r * s;  // exact integers
            for (int sg : {1, -1}) {
              const Point2 step{sg * std::ldexp(px, -e), sg * std::ldexp(py, -e)};  // = d u, exact
              const Point2 u{step.x / d, step.y / d};
              const Point2 nrm{-u.y, u.x};
              double smin = 1e300, smax = -1e300;
              for (const auto& v : P.vertices()) smin = std::min(smin, v.x * nrm.x + v.y * nrm.y), smax = std::max(smax, v.x * nrm.x + v.y * nrm.y);
              for (int bi = 0; bi < 3; ++bi) {
                const double off = smin + (smax - smin) * (0.05 + 0.9 * U(rng));
                double lo, hi;
                if (!fixed_test::chord(P, u, off, lo, hi) || hi - lo >= d) continue;
                const double start = lo - (d - (hi - lo)) * (0.1 + 0.8 * U(rng));
                const double g = std::ldexp(1.0, -e);
                const Point2 a{std::round((start * u.x + off * nrm.x) / g) * g, std::round((start * u.y + off * nrm.y) / g) * g};
                const Point2 b{a.x + step.x, a.y + step.y};
                if (!ck.at_d(a, b) || P.locate(a) < 0 || P.locate(b) < 0) continue;
                fixed_test::Base B;
                B.a = a, B.b = b, B.u = u, B.s = a.x * nrm.x + a.y * nrm.y;
                for (int side = 0; side < 2; ++side) {
                  B.up = side == 0 ? nrm : Point2{-nrm.x, -nrm.y};
                  for (double h : {1e-10, 1e-5, 0.01, 0.1})
                    if (auto c = fixed_test::third_above(P, B, 0.1 + 0.8 * U(rng), h)) ck.check(a, b, *c, "near event", bi == 0);
                  if (const auto hb = fixed_test::boundary_heights(P, *solver, B, 0.5, Exact(d), 1e-11))
                    for (double h : {hb->first, hb->second})
                      if (auto c = fixed_test::third_above(P, B, 0.5, h)) ck.check(a, b, *c, "near event, near K", true);
                }
              }
            }
          }
        }
      }
    }
  report("near events", st, fails);
  EXPECT_EQ(st.mismatches, 0);
  EXPECT_GT(st.answered, 100);
}

// α = π exactly (t = ∞): a horizontal base above P's widest horizontal chord (either finger
// order), c below P, next to ∂P and next to K; and the same scene mirrored (α = 0) for contrast.
TEST(FixedDistanceReview, AlphaPi) {
  const std::uint64_t seed = test::test_seed(777006);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  Stats st;
  std::vector<std::string> fails;
  for (int rep = 0; rep < 3 * review_scale(); ++rep)
    for (std::size_t n : {3, 4, 5, 7, 10, 16}) {
      const Polygon P = test::random_convex_polygon(rng, n);
      double ymin = 1e300, ymax = -1e300;
      for (const auto& v : P.vertices()) ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
      const double d = fixed_test::pick_distance(P, 0.5 + 0.3 * U(rng));
      std::optional<FixedDistanceStructure> S;
      std::optional<CagingSolver> solver;
      try {
        S.emplace(P, d);
        solver.emplace(P, d);
      } catch (const InputError&) {
        continue;
      }
      ++st.polygons;
      three_finger::PlacementOptions po;
      po.method = three_finger::PlacementMethod::connectivity_graph;
      const three_finger::PlacementDecider gd(P, po);
      Checker ck{P, d, Exact(d), *S, *solver, &gd, st, fails};
      for (int bi = 0; bi < 8; ++bi) {
        const bool top = bi % 2 == 0;  // top: α = π; bottom: α = 0
        const double y = fixed_test::grid(top ? ymax - (ymax - ymin) * 0.3 * U(rng) : ymin + (ymax - ymin) * 0.3 * U(rng));
        double lo, hi;
        if (!fixed_test::chord(P, {1, 0}, y, lo, hi) || hi - lo >= d) continue;
        const double x0 = fixed_test::grid(lo - (d - (hi - lo)) * (0.1 + 0.8 * U(rng)));
        Point2 a{x0, y}, b{x0 + d, y};
        if (bi % 4 >= 2) std::swap(a, b);
        if (P.locate(a) < 0 || P.locate(b) < 0) continue;
        fixed_test::Base B;
        B.a = a, B.b = b, B.u = {b.x > a.x ? 1.0 : -1.0, 0.0};
        B.s = a.x * -B.u.y + a.y * B.u.x;
        B.up = {0, top ? -1.0 : 1.0};
        for (double h : {1e-10, 1e-4, 0.02, 0.2})
          if (auto c = fixed_test::third_above(P, B, 0.1 + 0.8 * U(rng), h)) ck.check(a, b, *c, top ? "alpha = pi" : "alpha = 0", true);
        if (const auto hb = fixed_test::boundary_heights(P, *solver, B, 0.5, Exact(d), 1e-11))
          for (double h : {hb->first, hb->second})
            if (auto c = fixed_test::third_above(P, B, 0.5, h)) ck.check(a, b, *c, top ? "alpha = pi, near K" : "alpha = 0, near K", true);
      }
    }
  report("alpha = pi", st, fails);
  EXPECT_EQ(st.mismatches, 0);
  EXPECT_GT(st.caging, 5);
}
