// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the equilibrium curves E_P(a, b) (thesis section 5.2.1): every sampled point of
// every curve is mapped back onto P and checked, independently of the enumeration, to be an
// equilibrium grasp (Thm 2.1.3 with the wrench model of Fig. 2.2/2.3) whose base fingers are
// at distance d; hand counts on small polygons; invariance under rigid motions and mirroring.
//
// Tolerance: the samples are evaluated in double precision from exact data; all checks use a
// relative tolerance of 1e-7 of the scene size (the evaluation loses at most a few ulps per
// operation on well-conditioned families; 1e-7 leaves room for ill-conditioned line
// intersections while still catching any wrong family, whose errors are of order 1).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/equilibrium_curves.hpp"
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace cagekit::three_finger {
namespace {

struct V2 {
  double x, y;
};
V2 sub(const Point2& a, const Point2& b) { return {a.x - b.x, a.y - b.y}; }
double crs(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
double dt(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double nrm(V2 a) { return std::hypot(a.x, a.y); }
V2 unit(V2 a) {
  const double l = nrm(a);
  return {a.x / l, a.y / l};
}

// Force cone of a contact: generators (one for an edge, two for a vertex). Unit vectors.
struct Contact {
  Point2 at;
  std::vector<V2> gen;
};

Contact contact(const Polygon& P, const Feature& f, const Point2& x) {
  const std::size_t n = P.size();
  auto normal = [&](std::size_t e) {
    const V2 u = sub(P.edge_target(e), P.edge_source(e));
    return unit(V2{-u.y, u.x});
  };
  Contact c{x, {}};
  if (f.kind == Feature::Kind::edge) c.gen = {normal(f.index)};
  if (f.kind == Feature::Kind::vertex) c.gen = {normal((f.index + n - 1) % n), normal(f.index)};
  return c;
}

// Is unit direction g in the cone (angular tolerance tol)?
bool in_cone(const Contact& c, V2 g, double tol) {
  g = unit(g);
  if (c.gen.size() == 1) return dt(g, c.gen[0]) > 0 && std::fabs(crs(g, c.gen[0])) <= tol;
  const V2 a = c.gen[0], b = c.gen[1];
  const double s = crs(a, b) > 0 ? 1 : -1;
  return s * crs(a, g) >= -tol && s * crs(g, b) >= -tol && dt(g, a) + dt(g, b) > -tol;
}

// Independent equilibrium check of a grasp with contacts (two or three). Returns "" if OK.
std::string check_equilibrium(const std::vector<Contact>& cs, double scale, double tol) {
  if (cs.size() == 2) {
    const V2 u = unit(sub(cs[1].at, cs[0].at));
    const V2 mu{-u.x, -u.y};
    if ((in_cone(cs[0], u, tol) && in_cone(cs[1], mu, tol)) ||
        (in_cone(cs[0], mu, tol) && in_cone(cs[1], u, tol)))
      return "";
    return "two-finger: the line through the fingers is not a common line of action";
  }
  // Edge contacts have a fixed line of action; find two non-parallel fixed lines.
  std::vector<int> fixed, vert;
  for (int i = 0; i < 3; ++i) (cs[i].gen.size() == 1 ? fixed : vert).push_back(i);
  if (fixed.size() == 1 && vert.size() == 2) {
    // Two vertex contacts: search the common point X along the edge contact's line of action
    // (dense sampling of mu over +-20 scene sizes), or parallel forces.
    const Contact &ce = cs[fixed[0]], &v1 = cs[vert[0]], &v2 = cs[vert[1]];
    const V2 n = ce.gen[0];
    auto try_dirs = [&](V2 g1, V2 g2) {
      for (double s1 : {1.0, -1.0})
        for (double s2 : {1.0, -1.0}) {
          const V2 f1{s1 * g1.x, s1 * g1.y}, f2{s2 * g2.x, s2 * g2.y};
          if (!in_cone(v1, f1, tol) || !in_cone(v2, f2, tol)) continue;
          std::vector<V2> dd(3);
          dd[fixed[0]] = n, dd[vert[0]] = unit(f1), dd[vert[1]] = unit(f2);
          const double k1 = crs(dd[1], dd[2]), k2 = crs(dd[2], dd[0]), k3 = crs(dd[0], dd[1]);
          if ((k1 >= -tol && k2 >= -tol && k3 >= -tol) || (k1 <= tol && k2 <= tol && k3 <= tol)) return true;
        }
      return false;
    };
    const int N = 20000;
    for (int i = 0; i <= N; ++i) {
      const double mu = scale * 20 * (2.0 * i / N - 1);
      const Point2 X{ce.at.x + mu * n.x, ce.at.y + mu * n.y};
      const V2 g1 = sub(X, v1.at), g2 = sub(X, v2.at);
      if (nrm(g1) < 1e-12 || nrm(g2) < 1e-12) continue;
      if (try_dirs(unit(g1), unit(g2))) return "";
    }
    // parallel: both vertex forces along +-n, betweenness along the edge direction
    for (double s1 : {1.0, -1.0})
      for (double s2 : {1.0, -1.0}) {
        if (!in_cone(v1, V2{s1 * n.x, s1 * n.y}, tol) || !in_cone(v2, V2{s2 * n.x, s2 * n.y}, tol)) continue;
        const V2 t{-n.y, n.x};
        double sg[3], tau[3];
        sg[fixed[0]] = 1, sg[vert[0]] = s1, sg[vert[1]] = s2;
        for (int i = 0; i < 3; ++i) tau[i] = dt(V2{cs[i].at.x, cs[i].at.y}, t);
        if (sg[0] == sg[1] && sg[1] == sg[2]) continue;
        int lone = sg[0] == sg[1] ? 2 : (sg[0] == sg[2] ? 1 : 0);
        const double lo = std::min(tau[(lone + 1) % 3], tau[(lone + 2) % 3]);
        const double hi = std::max(tau[(lone + 1) % 3], tau[(lone + 2) % 3]);
        if (tau[lone] >= lo - tol * scale && tau[lone] <= hi + tol * scale) return "";
      }
    return "two vertex contacts: no common point of action found";
  }
  if (fixed.size() < 2) return "test cannot handle three vertex contacts";
  const Contact &c1 = cs[fixed[0]], &c2 = cs[fixed[1]];
  const V2 n1 = c1.gen[0], n2 = c2.gen[0];
  std::vector<V2> dirs(3);
  dirs[fixed[0]] = n1;
  dirs[fixed[1]] = n2;
  const int third = vert.empty() ? fixed[2] : vert[0];
  const Contact& c3 = cs[third];
  if (std::fabs(crs(n1, n2)) > 1e-6) {
    // X = c1 + s n1 on the line of c2: cross(X - c2, n2) = 0
    const double s = crs(sub(c2.at, c1.at), n2) / crs(n1, n2);
    const Point2 X{c1.at.x + s * n1.x, c1.at.y + s * n1.y};
    const V2 g = sub(X, c3.at);
    if (c3.gen.size() == 1) {
      if (std::fabs(crs(g, c3.gen[0])) > tol * scale) return "lines of action not concurrent";
      dirs[third] = c3.gen[0];
    } else {
      if (nrm(g) < tol * scale) return "";  // every cone direction passes through X
      const V2 gu = unit(g);
      if (in_cone(c3, gu, tol)) dirs[third] = gu;
      else if (in_cone(c3, V2{-gu.x, -gu.y}, tol)) dirs[third] = V2{-gu.x, -gu.y};
      else return "vertex cone does not contain the line of action";
    }
    // angle condition: positive spanning (closed)
    const double k1 = crs(dirs[1], dirs[2]), k2 = crs(dirs[2], dirs[0]), k3 = crs(dirs[0], dirs[1]);
    const bool ok = (k1 >= -tol && k2 >= -tol && k3 >= -tol) || (k1 <= tol && k2 <= tol && k3 <= tol);
    return ok ? "" : "angle condition violated";
  }
  // Parallel fixed lines: the third must be parallel, forces balance with betweenness.
  V2 n3;
  if (c3.gen.size() == 1) n3 = c3.gen[0];
  else if (in_cone(c3, n1, tol)) n3 = n1;
  else if (in_cone(c3, V2{-n1.x, -n1.y}, tol)) n3 = V2{-n1.x, -n1.y};
  else return "parallel lines of action, third not parallel";
  if (std::fabs(crs(n3, n1)) > tol) return "parallel lines of action, third not parallel";
  dirs[third] = n3;
  const V2 t{-n1.y, n1.x};
  double sg[3], tau[3];
  for (int i = 0; i < 3; ++i) sg[i] = dt(dirs[i], n1) > 0 ? 1 : -1, tau[i] = dt(V2{cs[i].at.x, cs[i].at.y}, t);
  if (sg[0] == sg[1] && sg[1] == sg[2]) return "parallel forces all in one direction";
  int lone = sg[0] == sg[1] ? 2 : (sg[0] == sg[2] ? 1 : 0);
  const double lo = std::min(tau[(lone + 1) % 3], tau[(lone + 2) % 3]);
  const double hi = std::max(tau[(lone + 1) % 3], tau[(lone + 2) % 3]);
  if (tau[lone] < lo - tol * scale || tau[lone] > hi + tol * scale) return "parallel: not between";
  return "";
}

double dist_point_segment(const Point2& p, const Point2& a, const Point2& b) {
  const V2 ab = sub(b, a), ap = sub(p, a);
  double t = dt(ap, ab) / dt(ab, ab);
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ab.x), p.y - (a.y + t * ab.y));
}

// Verify one curve at `samples` interior parameters. Returns failures (empty = fine).
std::vector<std::string> verify_curve(const Polygon& P, const Point2& a, const Point2& b,
                                      const EquilibriumCurve& c, int samples = 7) {
  std::vector<std::string> fails;
  const double scale = P.bbox().diagonal() + std::hypot(a.x, a.y) + std::hypot(b.x, b.y);
  const double tol = 1e-7;
  const double d = std::hypot(b.x - a.x, b.y - a.y);
  auto on_feature = [&](const Feature& f, const Point2& x) {
    if (f.kind == Feature::Kind::vertex) {
      const Point2 v = P.vertex(f.index);
      return std::hypot(v.x - x.x, v.y - x.y) <= tol * scale;
    }
    if (f.kind == Feature::Kind::edge)
      return dist_point_segment(x, P.edge_source(f.index), P.edge_target(f.index)) <= tol * scale;
    // free finger: in F up to the tolerance
    if (P.locate(x) >= 0) return true;
    double best = 1e300;
    for (std::size_t e = 0; e < P.size(); ++e)
      best = std::min(best, dist_point_segment(x, P.edge_source(e), P.edge_target(e)));
    return best <= tol * scale;
  };
  for (int i = 1; i <= samples; ++i) {
    const double t = c.parameter.lo + (c.parameter.hi - c.parameter.lo) * i / (samples + 1);
    const GraspSample g = c.at(t);
    auto fail = [&](const std::string& why) {
      fails.push_back(std::string(to_string(c.grasp)) + " t=" + std::to_string(t) + ": " + why);
    };
    if (std::fabs(std::hypot(g.q.x - g.p.x, g.q.y - g.p.y) - d) > tol * scale) fail("|pq| != d");
    // congruence of (p, q, r) and (a, b, c)
    const double dpr = std::hypot(g.r.x - g.p.x, g.r.y - g.p.y), dac = std::hypot(g.c.x - a.x, g.c.y - a.y);
    const double dqr = std::hypot(g.r.x - g.q.x, g.r.y - g.q.y), dbc = std::hypot(g.c.x - b.x, g.c.y - b.y);
    if (std::fabs(dpr - dac) > tol * scale || std::fabs(dqr - dbc) > tol * scale) fail("not congruent");
    const double o1 = crs(sub(g.q, g.p), sub(g.r, g.p)), o2 = crs(sub(b, a), sub(g.c, a));
    if (std::fabs(o1) > tol * scale * scale && o1 * o2 < 0) fail("orientation reversed");
    if (!on_feature(c.feature_a, g.p)) fail("finger a off its feature");
    if (!on_feature(c.feature_b, g.q)) fail("finger b off its feature");
    if (!on_feature(c.feature_c, g.r)) fail("finger c off its feature");
    std::vector<Contact> cs;
    if (c.feature_a.kind != Feature::Kind::none) cs.push_back(contact(P, c.feature_a, g.p));
    if (c.feature_b.kind != Feature::Kind::none) cs.push_back(contact(P, c.feature_b, g.q));
    cs.push_back(contact(P, c.feature_c, g.r));
    const std::string eq = check_equilibrium(cs, scale, 1e-6);
    if (!eq.empty()) fail(eq);
    // the point lies on the exact support
    if (c.circle) {
      const double cx = c.circle->center.x.get_d(), cy = c.circle->center.y.get_d();
      const double rr = std::sqrt(c.circle->radius2.get_d());
      if (std::fabs(std::hypot(g.c.x - cx, g.c.y - cy) - rr) > tol * scale) fail("off its circle");
    }
    if (c.limacon) {
      const double sx = c.limacon->pole.x.get_d(), sy = c.limacon->pole.y.get_d();
      const double ox = c.limacon->circle_center.x.get_d() - sx, oy = c.limacon->circle_center.y.get_d() - sy;
      const double X = g.c.x - sx, Y = g.c.y - sy, r2 = X * X + Y * Y;
      const double lhs = r2 - 2 * (ox * X + oy * Y);
      const double val = lhs * lhs - c.limacon->k2.get_d() * r2;
      if (std::fabs(val) > 1e-6 * std::pow(scale, 4)) fail("off its limacon");
    }
    if (c.segment) {
      const Point2 s0 = c.segment->source.to_double(), s1 = c.segment->target.to_double();
      if (dist_point_segment(g.c, s0, s1) > tol * scale) fail("off its segment");
    }
  }
  return fails;
}

std::map<std::string, int> count_by_grasp(const std::vector<EquilibriumCurve>& cs) {
  std::map<std::string, int> m;
  for (const auto& c : cs) ++m[to_string(c.grasp)];
  return m;
}

void expect_all_verified(const Polygon& P, const Point2& a, const Point2& b,
                         const std::vector<EquilibriumCurve>& cs) {
  int bad = 0;
  for (const auto& c : cs) {
    for (const auto& f : verify_curve(P, a, b, c)) {
      if (++bad <= 10) ADD_FAILURE() << f;
    }
  }
  EXPECT_EQ(bad, 0);
}

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// Right triangle (0,0), (4,0), (0,3) with d = 1, base fingers far away.
TEST(EquilibriumCurves, RightTriangleHandCounts) {
  const Polygon P = poly({{0, 0}, {4, 0}, {0, 3}});
  const Point2 a{10, 0}, b{11, 0};
  const auto cs = equilibrium_curves(P, a, b);
  auto m = count_by_grasp(cs);
  // 1(b): all three vertex pairs are two-finger equilibria (each pair's segment direction is in
  // one cone and its opposite in the other); 2 choices of the third finger x 2 choices of the
  // involved base finger, one arc each (the free finger's circle of radius 1 leaves P once).
  EXPECT_EQ(m["two_finger_vertex_vertex"], 12);
  // 1(a): only the altitude from the right-angle vertex to the hypotenuse has its foot inside.
  EXPECT_EQ(m["two_finger_edge_vertex"], 4);
  EXPECT_EQ(m["two_finger_parallel_edges"], 0);
  // 2(c): the three normals of a triangle positively span the plane; every ordered pair of edges
  // (6) admits base fingers at distance 1 near their common corner, one arc each.
  EXPECT_EQ(m["three_edges"], 6);
  expect_all_verified(P, a, b, cs);
}

TEST(EquilibriumCurves, SquareHasParallelFamilies) {
  // Unit-ish square 0..4, d = 2.5 (no vertex pair at distance 2.5).
  const Polygon P = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const Point2 a{-3, 1}, b{-3, 3.5};
  const auto cs = equilibrium_curves(P, a, b);
  auto m = count_by_grasp(cs);
  EXPECT_GT(m["two_finger_parallel_edges"], 0);
  EXPECT_GT(m["three_edges"], 0);
  expect_all_verified(P, a, b, cs);
}

TEST(EquilibriumCurves, NonConvexLShape) {
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}});
  const Point2 a{3, 3}, b{4.5, 4.1};
  const auto cs = equilibrium_curves(P, a, b);
  expect_all_verified(P, a, b, cs);
  EXPECT_GT(cs.size(), 0u);
}

TEST(EquilibriumCurves, RandomPolygonsVerified) {
  const auto seed = test::test_seed(20261213);
  std::mt19937_64 rng(seed);
  for (int it = 0; it < 6; ++it) {
    const Polygon P = it % 2 ? test::random_convex_polygon(rng, 7) : test::random_star_polygon(rng, 8);
    std::uniform_real_distribution<double> U(-2, 2), D(0.2, 1.2), A(0, 6.28);
    Point2 a{3 + U(rng), U(rng)};
    const double d = D(rng), th = A(rng);
    Point2 b{a.x + d * std::cos(th), a.y + d * std::sin(th)};
    std::vector<EquilibriumCurve> cs;
    try {
      cs = equilibrium_curves(P, a, b);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
      continue;
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + " iteration " + std::to_string(it));
    expect_all_verified(P, a, b, cs);
  }
}

}  // namespace
}  // namespace cagekit::three_finger

namespace cagekit::three_finger {
namespace {

// x -> S x + t with S = [[3,-4],[4,3]] (rotation by atan2(4,3) and scaling by 5): exact in
// doubles for the small dyadic inputs used here, and a similarity maps equilibrium grasps onto
// equilibrium grasps (Thm 2.1.3 is invariant), so E_P(a,b) must map exactly.
struct Similarity {
  double tx = 0, ty = 0;
  Point2 operator()(const Point2& p) const { return {3 * p.x - 4 * p.y + tx, 4 * p.x + 3 * p.y + ty}; }
  ExactPoint2 operator()(const ExactPoint2& p) const {
    return {3 * p.x - 4 * p.y + Exact(tx), 4 * p.x + 3 * p.y + Exact(ty)};
  }
  QPoint operator()(const QPoint& p) const {
    return {Q3() * p.x - Q4() * p.y + QuadNum(Exact(tx)), Q4() * p.x + Q3() * p.y + QuadNum(Exact(ty))};
  }
  static QuadNum Q3() { return QuadNum(3); }
  static QuadNum Q4() { return QuadNum(4); }
};

std::string key(const EquilibriumCurve& c) {
  auto f = [](const Feature& x) {
    return std::to_string(static_cast<int>(x.kind)) + ":" + std::to_string(x.index);
  };
  return std::string(to_string(c.grasp)) + "/" + to_string(c.type) + "/" + f(c.feature_a) + "/" +
         f(c.feature_b) + "/" + f(c.feature_c);
}

// Every curve of `A` mapped by `S` has an exactly equal support among the curves of `B` with
// the same key, and the counts per key agree.
void expect_similar(const std::vector<EquilibriumCurve>& A, const std::vector<EquilibriumCurve>& B,
                    const Similarity& S) {
  std::map<std::string, std::vector<const EquilibriumCurve*>> mb;
  for (const auto& c : B) mb[key(c)].push_back(&c);
  std::map<std::string, int> ka, kb;
  for (const auto& c : A) ++ka[key(c)];
  for (const auto& c : B) ++kb[key(c)];
  EXPECT_EQ(ka, kb);
  int unmatched = 0;
  for (const auto& c : A) {
    bool found = false;
    for (const EquilibriumCurve* o : mb[key(c)]) {
      if (c.circle && o->circle && S(c.circle->center) == o->circle->center &&
          25 * c.circle->radius2 == o->circle->radius2)
        found = true;
      if (c.limacon && o->limacon && S(c.limacon->pole) == o->limacon->pole &&
          S(c.limacon->circle_center) == o->limacon->circle_center &&
          25 * c.limacon->k2 == o->limacon->k2)
        found = true;
      if (c.segment && o->segment && S(c.segment->source) == o->segment->source &&
          S(c.segment->target) == o->segment->target)
        found = true;
      // same parameter span (direction families are rotated, slides are unchanged)
      if (found && std::fabs((c.parameter.hi - c.parameter.lo) - (o->parameter.hi - o->parameter.lo)) > 1e-9)
        found = false;
      if (found) break;
    }
    if (!found && ++unmatched <= 5) ADD_FAILURE() << "no image for curve " << key(c);
  }
  EXPECT_EQ(unmatched, 0);
}

TEST(EquilibriumCurves, SimilarityOfTheWholeSceneMapsCurvesExactly) {
  const std::vector<Point2> L = {{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}};
  const Point2 a{3, 3}, b{4.5, 4.25};
  const Similarity S{1.5, -2.25};
  std::vector<Point2> L2;
  for (const auto& p : L) L2.push_back(S(p));
  const auto A = equilibrium_curves(poly(L), a, b);
  const auto B = equilibrium_curves(poly(L2), S(a), S(b));
  expect_similar(A, B, S);
}

TEST(EquilibriumCurves, MovingOnlyTheBaseMovesTheCurvesRigidly) {
  // E_P(a, b) depends on P and d only up to the placement of the frame (a, b): a rigid motion
  // T of the base maps every curve by T. Rotation by 90 degrees and a translation (exact).
  const Polygon P = poly({{0, 0}, {4, 0}, {5, 3}, {1, 4}, {-1, 2}});
  const Point2 a{7, 1}, b{8, 3.5};
  auto T = [](const Point2& p) { return Point2{-p.y + 20, p.x - 5}; };
  const auto A = equilibrium_curves(P, a, b);
  const auto B = equilibrium_curves(P, T(a), T(b));
  ASSERT_EQ(A.size(), B.size());
  std::map<std::string, int> ka, kb;
  for (const auto& c : A) ++ka[key(c)];
  for (const auto& c : B) ++kb[key(c)];
  EXPECT_EQ(ka, kb);
  // Same parameter (the grasp in the frame of P is the same), image moved by T.
  for (std::size_t i = 0; i < A.size(); ++i) {
    ASSERT_EQ(key(A[i]), key(B[i]));
    const double t = 0.5 * (A[i].parameter.lo + A[i].parameter.hi);
    const Point2 ca = T(A[i].at(t).c), cb = B[i].at(t).c;
    EXPECT_NEAR(ca.x, cb.x, 1e-9);
    EXPECT_NEAR(ca.y, cb.y, 1e-9);
  }
}

TEST(EquilibriumCurves, MirroredSceneHasTheSameCounts) {
  const std::vector<Point2> L = {{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}};
  const Point2 a{3, 3}, b{4.5, 4.25};
  std::vector<Point2> M;
  for (const auto& p : L) M.push_back({-p.x, p.y});
  const auto A = equilibrium_curves(poly(L), a, b);
  const auto B = equilibrium_curves(poly(M), Point2{-a.x, a.y}, Point2{-b.x, b.y});
  std::map<std::string, int> ka, kb;
  for (const auto& c : A) ++ka[std::string(to_string(c.grasp)) + to_string(c.type)];
  for (const auto& c : B) ++kb[std::string(to_string(c.grasp)) + to_string(c.type)];
  EXPECT_EQ(ka, kb);
  expect_all_verified(poly(M), Point2{-a.x, a.y}, Point2{-b.x, b.y}, B);
}

TEST(EquilibriumCurves, GlyphCurvesVerified) {
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u002B_plus_n12.json");
  const Point2 a{-45, -5}, b{-45, 10};
  const auto cs = equilibrium_curves(P, a, b);
  EXPECT_GT(cs.size(), 100u);
  expect_all_verified(P, a, b, cs);
}

TEST(EquilibriumCurves, BadFingersAndDegeneraciesAreReported) {
  const Polygon P = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  try {
    equilibrium_curves(P, {1, 1}, {5, 5});
    ADD_FAILURE() << "finger inside accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), InputErrorCode::bad_finger);
  }
  EXPECT_THROW(equilibrium_curves(P, {5, 5}, {5, 5}), InputError);
}

// d = 4 = side length of the square: both base fingers at vertices at distance exactly d
// (outside the thesis's general position) give base_at_vertex families with two vertex
// contacts; every sample is verified, and the third finger sliding on the opposite edge while
// a, b sit on the two bottom corners is found (three parallel forces).
TEST(EquilibriumCurves, VertexPairAtDistanceD) {
  const Polygon P = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const Point2 a{-1, 0}, b{-1, 4};
  const auto cs = equilibrium_curves(P, a, b);
  int vv = 0;
  for (const auto& c : cs)
    vv += c.feature_a.kind == Feature::Kind::vertex && c.feature_b.kind == Feature::Kind::vertex;
  EXPECT_GT(vv, 0);
  expect_all_verified(P, a, b, cs);
  const Polygon T = poly({{0, 0}, {4, 0}, {1, 3}});  // |v0 v1| = 4
  const auto ct = equilibrium_curves(T, {10, 0}, {14, 0});
  expect_all_verified(T, {10, 0}, {14, 0}, ct);
}

TEST(EquilibriumCurves, PolylineFollowsTheCurve) {
  const Polygon P = poly({{0, 0}, {4, 0}, {0, 3}});
  const auto cs = equilibrium_curves(P, {10, 0}, {11, 0});
  for (const auto& c : cs) {
    const auto pl = c.polyline(1e-3);
    ASSERT_GE(pl.size(), 2u);
    const Point2 s = c.at(c.parameter.lo).c, e = c.at(c.parameter.hi).c;
    EXPECT_NEAR(pl.front().x, s.x, 1e-12);
    EXPECT_NEAR(pl.back().y, e.y, 1e-12);
  }
}

TEST(CagingSetCli, CurvesOnlyJsonAndFaces) {
  const std::string f = test::temp_file(R"({"vertices": [[0,0],[4,0],[0,3]]})");
  auto r = test::run_cli({"caging-set", f, "--base", "10", "0", "11", "0", "--curves-only", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["counts"]["curves"].get<int>(), static_cast<int>(j["curves"].size()));
  EXPECT_EQ(j["faces"]["status"], "not computed");
  EXPECT_TRUE(j["curves"][0].contains("polyline"));
  EXPECT_TRUE(j["curves"][0].contains("support"));
  // Without --curves-only the faces are computed (test_caging_set.cpp).
  r = test::run_cli({"caging-set", f, "--base", "10", "0", "11", "0", "--budget", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("caging area"), std::string::npos);
  const std::string svg = test::temp_file("", ".svg");
  r = test::run_cli({"caging-set", f, "--base", "10", "0", "11", "0", "--curves-only", "--svg", svg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  {
    std::ifstream in(svg);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<svg"), std::string::npos);
    EXPECT_NE(text.find("limacons"), std::string::npos);
  }
  r = test::run_cli({"caging-set", f, "--base", "1", "1", "11", "0", "--curves-only"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("inside"), std::string::npos);
}

}  // namespace
}  // namespace cagekit::three_finger

namespace cagekit::three_finger {
namespace {

// Completeness oracle, independent of the enumeration: sample the grasp space directly (base
// finger a along each edge, b on the circle of radius d around it, third finger derived from
// Thm 2.1.3), keep grasps that are equilibria with a safety margin 1e-3 in every inequality,
// and require their image c to lie on an output curve with the same inducing features.
struct Oracle {
  const Polygon& P;
  Point2 a, b;
  double d, scale;
  std::map<std::string, std::vector<std::vector<Point2>>> lines;  // key -> polylines
  int checked = 0, missed = 0;

  Oracle(const Polygon& P_, const Point2& a_, const Point2& b_, const std::vector<EquilibriumCurve>& cs)
      : P(P_), a(a_), b(b_) {
    d = std::hypot(b.x - a.x, b.y - a.y);
    scale = P.bbox().diagonal();
    for (const auto& c : cs) lines[fkey(c.feature_a, c.feature_b, c.feature_c)].push_back(c.polyline(1e-5 * scale));
  }
  static std::string fkey(const Feature& x, const Feature& y, const Feature& z) {
    auto f = [](const Feature& u) { return std::to_string(static_cast<int>(u.kind)) + ":" + std::to_string(u.index); };
    return f(x) + "/" + f(y) + "/" + f(z);
  }
  V2 normal(std::size_t e) const {
    const V2 u = sub(P.edge_target(e), P.edge_source(e));
    return unit(V2{-u.y, u.x});
  }
  bool strictly_in_cone(std::size_t i, V2 g, double m) const {
    const std::size_t n = P.size();
    const V2 n1 = normal((i + n - 1) % n), n2 = normal(i);
    const double s = crs(n1, n2);
    if (std::fabs(s) < 1e-9) return false;
    g = unit(g);
    return (s > 0 ? 1 : -1) * crs(n1, g) > m && (s > 0 ? 1 : -1) * crs(g, n2) > m;
  }
  static bool strictly_span(V2 f1, V2 f2, V2 f3, double m) {
    f1 = unit(f1), f2 = unit(f2), f3 = unit(f3);
    const double k1 = crs(f2, f3), k2 = crs(f3, f1), k3 = crs(f1, f2);
    return (k1 > m && k2 > m && k3 > m) || (k1 < -m && k2 < -m && k3 < -m);
  }
  Point2 place(const Point2& p, const Point2& q, const Point2& r) const {
    const double vx = q.x - p.x, vy = q.y - p.y, wx = b.x - a.x, wy = b.y - a.y, dd = vx * vx + vy * vy;
    const double cs = (vx * wx + vy * wy) / dd, sn = (vx * wy - vy * wx) / dd, x = r.x - p.x, y = r.y - p.y;
    return {a.x + cs * x - sn * y, a.y + sn * x + cs * y};
  }
  void expect_on_curve(const std::string& k, const Point2& c, const std::string& what) {
    ++checked;
    double best = 1e300;
    for (const auto& pl : lines[k])
      for (std::size_t i = 0; i + 1 < pl.size(); ++i) best = std::min(best, dist_point_segment(c, pl[i], pl[i + 1]));
    if (best > 1e-4 * scale) {
      if (++missed <= 5) ADD_FAILURE() << "equilibrium grasp not on any curve: " << what << " " << k << " dist " << best;
    }
  }
  // Points q on edge l at distance d from p (interior, with margin).
  std::vector<Point2> at_distance_on_edge(const Point2& p, std::size_t l) const {
    const Point2 s = P.edge_source(l), t = P.edge_target(l);
    const V2 u = sub(t, s), e = sub(s, p);
    const double A = dt(u, u), B = 2 * dt(u, e), C = dt(e, e) - d * d, D = B * B - 4 * A * C;
    std::vector<Point2> out;
    if (D <= 0) return out;
    for (double sg : {1.0, -1.0}) {
      const double mu = (-B + sg * std::sqrt(D)) / (2 * A);
      if (mu > 1e-3 && mu < 1 - 1e-3) out.push_back({s.x + mu * u.x, s.y + mu * u.y});
    }
    return out;
  }

  void run(int samples) {
    const std::size_t n = P.size();
    const double m = 1e-3;
    for (std::size_t k = 0; k < n; ++k) {
      const Point2 ks = P.edge_source(k), kt = P.edge_target(k);
      for (int si = 1; si < samples; ++si) {
        const double s = double(si) / samples;
        const Point2 p{ks.x + s * (kt.x - ks.x), ks.y + s * (kt.y - ks.y)};
        for (std::size_t l = 0; l < n; ++l) {
          const V2 nk = normal(k), nl = normal(l);
          if (std::fabs(crs(nk, nl)) < 1e-3) continue;  // parallel families: not sampled here
          for (const Point2& q : at_distance_on_edge(p, l)) {
            // X: intersection of the normal lines at p and q.
            const double tt = crs(sub(q, p), nl) / crs(nk, nl);
            const Point2 X{p.x + tt * nk.x, p.y + tt * nk.y};
            for (std::size_t mm = 0; mm < n; ++mm) {  // 2(c)
              const V2 nm = normal(mm);
              if (!strictly_span(nk, nl, nm, m)) continue;
              const Point2 ms = P.edge_source(mm), mt = P.edge_target(mm);
              const V2 um = sub(mt, ms);
              const double lam = dt(sub(X, ms), um) / dt(um, um);
              if (lam < 1e-3 || lam > 1 - 1e-3) continue;
              const Point2 r{ms.x + lam * um.x, ms.y + lam * um.y};
              expect_on_curve(fkey(Feature::edge(k), Feature::edge(l), Feature::edge(mm)), place(p, q, r), "2(c)");
            }
            for (std::size_t j = 0; j < n; ++j) {  // 2(b)
              const Point2 w = P.vertex(j);
              const V2 g = sub(X, w);
              if (nrm(g) < 1e-3 * scale) continue;
              for (double sg : {1.0, -1.0}) {
                const V2 gs{sg * g.x, sg * g.y};
                if (strictly_in_cone(j, gs, m) && strictly_span(gs, nk, nl, m))
                  expect_on_curve(fkey(Feature::edge(k), Feature::edge(l), Feature::vertex(j)), place(p, q, w), "2(b)");
              }
            }
          }
        }
      }
    }
    // 2(a): base finger at vertex i, the other on edge l, third sliding on edge mm.
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 vi = P.vertex(i);
      for (std::size_t l = 0; l < n; ++l)
        for (const Point2& q : at_distance_on_edge(vi, l))
          for (std::size_t mm = 0; mm < n; ++mm) {
            const V2 nl = normal(l), nm = normal(mm);
            if (std::fabs(crs(nl, nm)) < 1e-3) continue;
            const Point2 ms = P.edge_source(mm), mt = P.edge_target(mm);
            for (int si = 1; si < samples; ++si) {
              const double s = double(si) / samples;
              const Point2 r{ms.x + s * (mt.x - ms.x), ms.y + s * (mt.y - ms.y)};
              const double tt = crs(sub(r, q), nm) / crs(nl, nm);
              const Point2 X{q.x + tt * nl.x, q.y + tt * nl.y};
              const V2 g = sub(X, vi);
              if (nrm(g) < 1e-3 * scale) continue;
              for (double sg : {1.0, -1.0}) {
                const V2 gs{sg * g.x, sg * g.y};
                if (!strictly_in_cone(i, gs, m) || !strictly_span(gs, nl, nm, m)) continue;
                expect_on_curve(fkey(Feature::vertex(i), Feature::edge(l), Feature::edge(mm)), place(vi, q, r), "2(a)");
                expect_on_curve(fkey(Feature::edge(l), Feature::vertex(i), Feature::edge(mm)), place(q, vi, r), "2(a)");
              }
            }
          }
    }
  }
};

TEST(EquilibriumCurves, CompletenessAgainstSampledGraspSpace) {
  const auto seed = test::test_seed(777);
  std::mt19937_64 rng(seed);
  int total = 0;
  for (int it = 0; it < 4; ++it) {
    const Polygon P = it % 2 ? test::random_convex_polygon(rng, 6) : test::random_star_polygon(rng, 7);
    std::uniform_real_distribution<double> D(0.3, 1.0), A(0, 6.28);
    const Point2 a{4, 0.5};
    const double d = D(rng), th = A(rng);
    const Point2 b{a.x + d * std::cos(th), a.y + d * std::sin(th)};
    std::vector<EquilibriumCurve> cs;
    try {
      cs = equilibrium_curves(P, a, b);
    } catch (const InputError& e) {
      ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
      continue;
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + " iteration " + std::to_string(it));
    Oracle o(P, a, b, cs);
    o.run(24);
    EXPECT_EQ(o.missed, 0);
    total += o.checked;
  }
  EXPECT_GT(total, 50);  // the oracle did find equilibrium grasps to check
}

TEST(EquilibriumCurves, CompletenessOnLShape) {
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}});
  const Point2 a{3, 3}, b{4.5, 4.25};
  const auto cs = equilibrium_curves(P, a, b);
  Oracle o(P, a, b, cs);
  o.run(30);
  EXPECT_EQ(o.missed, 0);
  EXPECT_GT(o.checked, 10);
}

}  // namespace
}  // namespace cagekit::three_finger

namespace cagekit::three_finger {
namespace {

TEST(EquilibriumCurves, BasePairEquilibriumIsFlagged) {
  const Polygon P = poly({{0, 0}, {6, 0}, {4.5, 3}, {1, 3}});
  EquilibriumCurveStats st;
  const auto cs = equilibrium_curves(P, {10, 0}, {10, 3}, {}, &st);  // d = 3 = width
  EXPECT_TRUE(st.base_pair_equilibrium);
  expect_all_verified(P, {10, 0}, {10, 3}, cs);
  equilibrium_curves(P, {10, 0}, {10, 2.5}, {}, &st);
  EXPECT_FALSE(st.base_pair_equilibrium);
}

}  // namespace
}  // namespace cagekit::three_finger

#include "cagekit/certify/escape_search.hpp"

namespace cagekit::three_finger {
namespace {

double dist_segments(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double o1 = crs(sub(b, a), sub(c, a)), o2 = crs(sub(b, a), sub(d, a));
  const double o3 = crs(sub(d, c), sub(a, c)), o4 = crs(sub(d, c), sub(b, c));
  if (o1 * o2 < 0 && o3 * o4 < 0) return 0;
  return std::min({dist_point_segment(a, c, d), dist_point_segment(b, c, d), dist_point_segment(c, a, b),
                   dist_point_segment(d, a, b)});
}

// Theorem 5.2.1 (K(a,b) ⊂ E_P(a,b)) checked with the certifier: along rays leaving an
// immobilizing grasp of a triangle (fingers at the edge midpoints, pulled back by 0.02), the
// certified verdict of (a, b, c) changes from caging to not caging; bisection with definite
// verdicts narrows the change to a short segment, which must meet an equilibrium curve.
TEST(EquilibriumCurves, CagingBoundaryLiesOnEquilibriumCurves) {
  const Polygon P = poly({{0, 0}, {4, 0}, {2, 3.5}});
  const Point2 a{2.0, -0.02}, b{0.9826351371575108, 1.7599227787671368};
  const auto cs = equilibrium_curves(P, a, b);
  std::vector<std::vector<Point2>> pls;
  for (const auto& c : cs) pls.push_back(c.polyline(1e-5));
  certify::SearchOptions opt;
  opt.time_limit_seconds = 3;
  opt.max_cells = 300'000;  // near-critical placements give unknown quickly
  auto verdict = [&](const Point2& c) {
    if (P.locate(c) < 0) return certify::CageVerdict::unknown;
    return certify::certify_cage(P, {a, b, c}, 0.0, opt).verdict;
  };
  const Point2 m{3, 1.75};
  int checked = 0;
  for (double ang : {-0.5, 0.0, 0.5}) {
    const double nx = std::cos(ang) * 0.8682431421244594 - std::sin(ang) * 0.49613893835683387;
    const double ny = std::sin(ang) * 0.8682431421244594 + std::cos(ang) * 0.49613893835683387;
    auto at = [&](double t) { return Point2{m.x + t * nx, m.y + t * ny}; };
    // Definite verdicts on a coarse grid of the ray; then every change between consecutive
    // definite samples is narrowed by a few bisection steps (while definite).
    std::vector<std::pair<double, certify::CageVerdict>> samples;
    for (int i = 0; i <= 30; ++i) {
      const double t = 0.05 + 0.2 * i;
      const auto v = verdict(at(t));
      if (v != certify::CageVerdict::unknown) samples.emplace_back(t, v);
    }
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
      if (samples[i].second == samples[i + 1].second) continue;
      double lo = samples[i].first, hi = samples[i + 1].first;
      const auto vlo = samples[i].second;
      for (int it = 0; it < 6; ++it) {
        const double mid = 0.5 * (lo + hi);
        const auto v = verdict(at(mid));
        if (v == certify::CageVerdict::unknown) break;
        (v == vlo ? lo : hi) = mid;
      }
      double best = 1e300;
      for (const auto& pl : pls)
        for (std::size_t j = 0; j + 1 < pl.size(); ++j)
          best = std::min(best, dist_segments(at(lo), at(hi), pl[j], pl[j + 1]));
      for (std::size_t e = 0; e < P.size(); ++e)
        best = std::min(best, dist_segments(at(lo), at(hi), P.edge_source(e), P.edge_target(e)));
      EXPECT_LE(best, 1e-4) << "verdict changes on [" << lo << ", " << hi << "] of ray " << ang
                            << " away from every equilibrium curve";
      ++checked;
    }
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace cagekit::three_finger

namespace cagekit::three_finger {
namespace {

// Exact check of the support data (circle centre of 2(c), limaçon of 2(b)): an exact grasp of
// the family is built here from scratch in Q(sqrt d^2) — direction v = sqrt(d^2) e with a
// rational unit e, contacts on the two base edges' lines, the normals' intersection X, the third
// contact — and its image c must satisfy the support equation exactly.
TEST(EquilibriumCurves, SupportEquationsHoldExactly) {
  const Polygon P = poly({{0, 0}, {6, 0}, {6.5, 2}, {2, 2.5}, {1.5, 5}, {-0.5, 4}});
  const Point2 a{3, 3.5}, b{4.25, 4.75};
  const auto cs = equilibrium_curves(P, a, b);
  const Exact d2 = Exact(1.25) * Exact(1.25) * 2;
  auto E = [](double x) { return QuadNum(Exact(x)); };
  auto V = [&](long i) { return QPoint(P.vertex(i)); };
  auto U = [&](long i) { return V(i + 1) - V(i); };
  const QPoint A(a), B(b);
  int circles = 0, limacons = 0;
  for (const auto& c : cs) {
    if (c.parameter.kind != ParameterKind::direction) continue;
    const bool three = c.grasp == GraspType::three_edges, lim = c.type == CurveType::limacon;
    if (!three && !lim) continue;
    const long k = c.feature_a.index, l = c.feature_b.index;
    // rational unit vector near the middle of the interval
    const double th = 0.5 * (c.parameter.lo + c.parameter.hi);
    // e1 at angle th/2 (Pythagorean parametrization, m = tan(th/4)); e = e1 squared, angle th
    const Exact m(std::tan(th / 4));
    const Exact den = 1 + m * m;
    const QPoint e1(QuadNum((1 - m * m) / den), QuadNum(2 * m / den));  // angle th/2
    const QPoint e(e1.x * e1.x - e1.y * e1.y, E(2) * e1.x * e1.y);     // angle th
    const QuadNum sd = QuadNum::sqrt_of(d2);
    const QPoint v(sd * e.x, sd * e.y);
    // p = V_k + s U_k, q = V_l + t U_l with q - p = v: s U_k - t U_l = V_l - V_k - v
    const QPoint rhs = V(l) - V(k) - v;
    const QuadNum det = cross(U(k), QuadNum(-1) * U(l));
    const QuadNum s = cross(rhs, QuadNum(-1) * U(l)) / det;
    const QPoint p = V(k) + s * U(k), q = p + v;
    const QuadNum dk = dot(p, U(k)), dl = dot(q, U(l)), dd = cross(U(k), U(l));
    const QPoint X((dk * U(l).y - dl * U(k).y) / dd, (U(k).x * dl - U(l).x * dk) / dd);
    QPoint r;
    if (three) {
      const long mm = c.feature_c.index;
      const QPoint N = perp(U(mm));
      r = X - (dot(X - V(mm), N) / dot(N, N)) * N;
    } else {
      r = V(c.feature_c.index);
    }
    const QPoint W = B - A;
    const QuadNum cs_ = dot(v, W) / QuadNum(d2), sn = cross(v, W) / QuadNum(d2);
    const QPoint rp = r - p;
    const QPoint cc(A.x + cs_ * rp.x - sn * rp.y, A.y + sn * rp.x + cs_ * rp.y);
    if (three) {
      ASSERT_TRUE(c.circle);
      const QPoint z = cc - QPoint(c.circle->center);
      EXPECT_EQ(dot(z, z), QuadNum(c.circle->radius2)) << "three_edges circle, edges " << k << "," << l;
      ++circles;
    } else {
      ASSERT_TRUE(c.limacon);
      const QPoint Xs = cc - QPoint(c.limacon->pole);
      const QPoint Os = QPoint(c.limacon->circle_center) - QPoint(c.limacon->pole);
      const QuadNum r2 = dot(Xs, Xs), lhs = r2 - E(2) * dot(Os, Xs);
      EXPECT_EQ(lhs * lhs, QuadNum(c.limacon->k2) * r2) << "limacon, edges " << k << "," << l;
      ++limacons;
    }
  }
  EXPECT_GT(circles, 0);
  EXPECT_GT(limacons, 0);
}

}  // namespace
}  // namespace cagekit::three_finger
