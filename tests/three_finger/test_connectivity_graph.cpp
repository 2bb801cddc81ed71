// SPDX-License-Identifier: GPL-3.0-or-later
// The exact connectivity graph G_δ (thesis Lemma 5.2.4) deciding one three-finger placement:
// theorem tests (immobilizing grasps pulled back cage, far hands do not, invariance under
// similarities, mirroring and finger permutation) and agreement with the certifying search.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/connectivity_graph.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using three_finger::ConnectivityGraph;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// Equilateral-like triangle; the incircle touches the edges at their midpoints, where three
// fingers form an immobilizing grasp (concurrent normals through the incentre).
Polygon triangle() { return poly({{0, 0}, {2, 0}, {1, 1.7320508075688772}}); }

// Three fingers at the edge midpoints of a triangle pulled back outwards by `gap`.
std::vector<Point2> midpoint_fingers(const Polygon& P, double gap) {
  std::vector<Point2> f;
  for (std::size_t i = 0; i < 3; ++i) {
    const Point2 a = P.vertex(i), b = P.vertex(i + 1);
    const double dx = b.x - a.x, dy = b.y - a.y, L = std::hypot(dx, dy);
    f.push_back({(a.x + b.x) / 2 + gap * dy / L, (a.y + b.y) / 2 - gap * dx / L});
  }
  return f;
}

bool cages(const ConnectivityGraph& g, const std::vector<Point2>& f) { return g.decide(f[0], f[1], f[2]).caging; }

}  // namespace

TEST(ConnectivityGraph, PulledBackImmobilizingGraspCages) {
  const Polygon P = triangle();
  ConnectivityGraph g(P);
  for (double gap : {0.0, 0.01, 0.05, 0.1}) {
    const auto f = midpoint_fingers(P, gap);
    const auto d = g.decide(f[0], f[1], f[2]);
    EXPECT_TRUE(d.caging) << "gap " << gap << ": " << d.reason;
    std::cerr << "gap " << gap << ": " << d.reason << " nodes " << d.stats.nodes_visited << " triples "
              << d.stats.triples_evaluated << " facets " << d.stats.facets_tested << " exact "
              << d.stats.exact_fallbacks << " s " << d.stats.seconds << "\n";
  }
  for (double gap : {0.6, 1.0, 3.0}) {
    const auto f = midpoint_fingers(P, gap);
    const auto d = g.decide(f[0], f[1], f[2]);
    EXPECT_FALSE(d.caging) << "gap " << gap << ": " << d.reason;
    std::cerr << "gap " << gap << ": " << d.reason << " nodes " << d.stats.nodes_visited << " s "
              << d.stats.seconds << "\n";
  }
}

namespace {

// A point on the boundary of P (edge e at parameter s) pushed outwards by `out`.
Point2 boundary_point(const Polygon& P, std::size_t e, double s, double out) {
  const Point2 a = P.vertex(e), b = P.vertex(e + 1);
  const double dx = b.x - a.x, dy = b.y - a.y, L = std::hypot(dx, dy);
  return {a.x + s * dx + out * dy / L, a.y + s * dy - out * dx / L};
}

struct Tally {
  int agree = 0, disagree = 0, unknown = 0, caging = 0;
  double graph_s = 0, cert_s = 0;
  std::size_t nodes = 0;
};

// One placement: G_δ against the certifier (skipped when a finger is inside P or the
// certifier is undecided); the tally counts agreements, and a disagreement fails the test.
void tally_against_certifier(const Polygon& P, const ConnectivityGraph& g, const certify::SearchOptions& so,
                             const std::vector<Point2>& f, Tally& t) {
  bool bad = false;
  for (const Point2& p : f) bad = bad || P.locate(p) < 0;
  if (bad) return;
  const auto d = g.decide(f[0], f[1], f[2]);
  const auto r = certify::certify_cage(P, f, 0.0, so);
  t.graph_s += d.stats.seconds;
  t.cert_s += r.seconds;
  t.nodes = std::max(t.nodes, d.stats.nodes_visited);
  if (r.verdict == certify::CageVerdict::unknown) {
    ++t.unknown;
    return;
  }
  const bool c = r.verdict == certify::CageVerdict::caging;
  t.caging += c;
  if (c == d.caging) {
    ++t.agree;
  } else {
    ++t.disagree;
    ADD_FAILURE() << "disagreement: graph " << d.caging << " (" << d.reason << "), certifier " << c << " ("
                  << r.reason << ") fingers " << f[0].x << " " << f[0].y << " " << f[1].x << " " << f[1].y << " "
                  << f[2].x << " " << f[2].y;
  }
}

// Random placements near P: fingers on random edges pushed out by a random clearance.
void cross_check(const Polygon& P, std::mt19937_64& rng, int placements, Tally& t, double max_out) {
  ConnectivityGraph g(P);
  std::uniform_int_distribution<std::size_t> edge(0, P.size() - 1);
  std::uniform_real_distribution<double> s01(0.05, 0.95), out(0.0, max_out);
  const double scale = P.bbox().diagonal();
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_levels = 8;
  for (int k = 0; k < placements; ++k) {
    std::vector<Point2> f;
    for (int i = 0; i < 3; ++i) f.push_back(boundary_point(P, edge(rng), s01(rng), out(rng) * scale));
    tally_against_certifier(P, g, so, f, t);
  }
}

// The boundary point of a polygon star-shaped around the origin in direction phi, pushed out
// along the ray by `out`.
Point2 ray_point(const Polygon& P, double phi, double out) { return test::star_ray_point(P, phi, out); }

// Three fingers around P at roughly 120 degrees: cages often when the clearance is small.
void cross_check_spread(const Polygon& P, std::mt19937_64& rng, int placements, Tally& t, double max_out) {
  ConnectivityGraph g(P);
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), jit(-0.5, 0.5), out(0.0, max_out);
  const double scale = P.bbox().diagonal();
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_levels = 8;
  for (int k = 0; k < placements; ++k) {
    const double phi = ang(rng);
    std::vector<Point2> f;
    for (int i = 0; i < 3; ++i) f.push_back(ray_point(P, phi + 2 * M_PI * i / 3 + jit(rng), out(rng) * scale));
    tally_against_certifier(P, g, so, f, t);
  }
}

}  // namespace

TEST(ConnectivityGraph, AgreesWithCertifierOnSpreadFingers) {
  const std::uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  Tally t;
  for (int k = 0; k < 6; ++k) {
    const Polygon P = test::random_star_polygon(rng, 6 + 2 * k, 0.5, 1.0);
    cross_check_spread(P, rng, 15, t, 0.03);
    cross_check_spread(P, rng, 10, t, 0.01);
    const Polygon C = test::random_convex_polygon(rng, 5 + k);
    cross_check_spread(C, rng, 15, t, 0.03);
  }
  std::cerr << "seed " << seed << ": agree " << t.agree << " (caging " << t.caging << "), disagree " << t.disagree
            << ", certifier unknown " << t.unknown << "; graph " << t.graph_s << " s, certifier " << t.cert_s
            << " s, max nodes " << t.nodes << "\n";
  EXPECT_EQ(t.disagree, 0);
}

TEST(ConnectivityGraph, AgreesWithCertifierOnRandomStarPolygons) {
  const std::uint64_t seed = test::test_seed(20261213);
  std::mt19937_64 rng(seed);
  Tally t;
  for (int k = 0; k < 6; ++k) {
    const Polygon P = test::random_star_polygon(rng, 6 + 2 * k);
    cross_check(P, rng, 12, t, 0.08);
    cross_check(P, rng, 12, t, 0.02);
    const Polygon C = test::random_convex_polygon(rng, 5 + k);
    cross_check(C, rng, 12, t, 0.02);
  }
  std::cerr << "seed " << seed << ": agree " << t.agree << " (caging " << t.caging << "), disagree " << t.disagree
            << ", certifier unknown " << t.unknown << "; graph " << t.graph_s << " s, certifier " << t.cert_s
            << " s, max nodes " << t.nodes << "\n";
  EXPECT_EQ(t.disagree, 0);
}

TEST(ConnectivityGraph, LargerPolygons) {
  std::mt19937_64 rng(test::test_seed(11));
  for (std::size_t n : {16, 32, 64}) {
    Tally t;
    const Polygon P = test::random_star_polygon(rng, n, 0.5, 1.0);
    cross_check_spread(P, rng, 10, t, 0.03);
    std::cerr << "n " << n << ": agree " << t.agree << " (caging " << t.caging << "), disagree " << t.disagree
              << ", unknown " << t.unknown << "; graph " << t.graph_s << " s, certifier " << t.cert_s << " s, max nodes "
              << t.nodes << "\n";
    EXPECT_EQ(t.disagree, 0);
  }
}

namespace {

// A random star polygon with vertices snapped to the dyadic grid 2^-16, so that translations
// by integers, quarter turns, mirroring and scaling by 2 are exact in doubles.
Polygon dyadic_star(std::mt19937_64& rng, std::size_t n) {
  for (;;) {
    const Polygon P = test::random_star_polygon(rng, n, 0.5, 1.0);
    std::vector<Point2> v;
    for (std::size_t i = 0; i < P.size(); ++i)
      v.push_back({std::ldexp(std::round(std::ldexp(P.vertex(i).x, 16)), -16),
                   std::ldexp(std::round(std::ldexp(P.vertex(i).y, 16)), -16)});
    try {
      return Polygon::from_vertices(v);
    } catch (const InputError&) {
    }
  }
}
Point2 snap(Point2 p) {
  return {std::ldexp(std::round(std::ldexp(p.x, 16)), -16), std::ldexp(std::round(std::ldexp(p.y, 16)), -16)};
}

}  // namespace

TEST(ConnectivityGraph, InvariantUnderExactSimilaritiesMirroringAndPermutation) {
  const std::uint64_t seed = test::test_seed(99);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), jit(-0.5, 0.5), out(0.0, 0.05);
  using Map = Point2 (*)(Point2);
  const std::vector<std::pair<const char*, Map>> maps = {
      {"quarter turn", [](Point2 p) { return Point2{-p.y, p.x}; }},
      {"half turn", [](Point2 p) { return Point2{-p.x, -p.y}; }},
      {"mirror", [](Point2 p) { return Point2{-p.x, p.y}; }},
      {"translate", [](Point2 p) { return Point2{p.x + 37, p.y - 12}; }},
      {"scale", [](Point2 p) { return Point2{2 * p.x, 2 * p.y}; }},
      {"shrink", [](Point2 p) { return Point2{p.x / 4, p.y / 4}; }},
  };
  int caging = 0, total = 0;
  for (int k = 0; k < 4; ++k) {
    const Polygon P = dyadic_star(rng, 7 + 3 * k);
    ConnectivityGraph g(P);
    std::vector<std::pair<std::string, ConnectivityGraph>> moved;
    std::vector<Polygon> mp;
    mp.reserve(maps.size());
    for (const auto& [name, m] : maps) {
      std::vector<Point2> v;
      for (std::size_t i = 0; i < P.size(); ++i) v.push_back(m(P.vertex(i)));
      mp.push_back(Polygon::from_vertices(v));
    }
    for (int j = 0; j < 8; ++j) {
      const double phi = ang(rng);
      std::vector<Point2> f;
      for (int i = 0; i < 3; ++i) f.push_back(snap(ray_point(P, phi + 2 * M_PI * i / 3 + jit(rng), out(rng))));
      bool bad = false;
      for (const Point2& p : f) bad = bad || P.locate(p) < 0;
      if (bad) continue;
      const bool v0 = cages(g, f);
      caging += v0;
      ++total;
      // Permutations of the fingers.
      const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
      for (const auto& q : perm) EXPECT_EQ(cages(g, {f[q[0]], f[q[1]], f[q[2]]}), v0) << "permutation";
      for (std::size_t m = 0; m < maps.size(); ++m) {
        ConnectivityGraph gm(mp[m]);
        const Map map = maps[m].second;
        EXPECT_EQ(cages(gm, {map(f[0]), map(f[1]), map(f[2])}), v0) << maps[m].first << " seed " << seed;
      }
    }
  }
  std::cerr << "seed " << seed << ": " << total << " placements, " << caging << " caging\n";
  EXPECT_GT(caging, 0);
  EXPECT_LT(caging, total);
}

TEST(ConnectivityGraph, ImmobilizingGraspsOfTrianglesPulledBackCage) {
  // Fingers at the touch points of the incircle: concurrent normals through the incentre, an
  // immobilizing grasp; pulled back by a small clearance the triangle is caged (design notes),
  // far away it is not.
  std::mt19937_64 rng(test::test_seed(5));
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0;
  for (int k = 0; k < 12; ++k) {
    const Point2 A{u(rng), u(rng)}, B{u(rng), u(rng)}, C{u(rng), u(rng)};
    const double cr = (B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x);
    if (std::fabs(cr) < 0.3) continue;
    const Polygon P = cr > 0 ? poly({A, B, C}) : poly({A, C, B});
    // Incentre and touch points.
    const Point2 v[3] = {P.vertex(0), P.vertex(1), P.vertex(2)};
    const double la = std::hypot(v[1].x - v[2].x, v[1].y - v[2].y), lb = std::hypot(v[2].x - v[0].x, v[2].y - v[0].y),
                 lc = std::hypot(v[0].x - v[1].x, v[0].y - v[1].y), s = la + lb + lc;
    const Point2 I{(la * v[0].x + lb * v[1].x + lc * v[2].x) / s, (la * v[0].y + lb * v[1].y + lc * v[2].y) / s};
    // Acute angles keep the immobilization second-order robust; skip very flat triangles.
    ConnectivityGraph g(P);
    auto fingers = [&](double gap) {
      std::vector<Point2> f;
      for (int e = 0; e < 3; ++e) {
        const Point2 a = v[e], b = v[(e + 1) % 3];
        const double dx = b.x - a.x, dy = b.y - a.y, L = std::hypot(dx, dy);
        const double t = ((I.x - a.x) * dx + (I.y - a.y) * dy) / (L * L);
        f.push_back({a.x + t * dx + gap * dy / L, a.y + t * dy - gap * dx / L});
      }
      return f;
    };
    const double inr = std::fabs(cr) / s;
    const auto near = fingers(1e-3 * inr);
    const auto d = g.decide(near[0], near[1], near[2]);
    EXPECT_TRUE(d.caging) << "triangle " << k << ": " << d.reason;
    const auto far = fingers(4 * s);
    EXPECT_FALSE(cages(g, far)) << "triangle " << k;
    ++tested;
  }
  EXPECT_GT(tested, 4);
}

TEST(ConnectivityGraph, TwoFingerCageMakesEveryThirdFingerCage) {
  // Hourglass: two fingers in the notches at the waist cage it alone (chapter 3); adding any
  // third finger only removes free motions (the graph decides this on its own).
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  ConnectivityGraph g(P);
  for (const Point2 c : {Point2{3, -1}, Point2{3, 10}, Point2{-2, 1}, Point2{7, 8}, Point2{1.5, 4.5}}) {
    const auto d = g.decide({1, 4.5}, {5, 4.5}, c);
    EXPECT_TRUE(d.caging) << c.x << " " << c.y << ": " << d.reason;
  }
  // Wider than the part: not caging, whatever the third finger far away.
  EXPECT_FALSE(g.decide({-1, 4.5}, {7, 4.5}, {3, 20}).caging);
}

TEST(ConnectivityGraph, FingersTouchingTheBoundaryAndFarHands) {
  const Polygon P = triangle();
  ConnectivityGraph g(P);
  // Fingers exactly on the edge midpoints (touching is admissible): an immobilizing grasp; its
  // component of the closed free space is a single point, hence bounded.
  const auto on = midpoint_fingers(P, 0);
  EXPECT_TRUE(cages(g, on));
  // A huge hand rebuilds the box and still decides.
  EXPECT_FALSE(g.decide({-1000, 0}, {1000, 0}, {0, 1000}).caging);
  EXPECT_TRUE(cages(g, midpoint_fingers(P, 0.05)));
  // Coincident fingers are fine (effectively two fingers: a triangle is never caged by two).
  EXPECT_FALSE(g.decide({1, -0.1}, {1, -0.1}, {1, 2}).caging);
  EXPECT_THROW(g.decide({1, 0.5}, {5, 5}, {-5, 5}), InputError);
}

TEST(ConnectivityGraph, PlacementDeciderUsesTheGraphAndTheCertifierOnRequest) {
  const Polygon P = triangle();
  const auto f = midpoint_fingers(P, 0.05);
  three_finger::PlacementDecider dg(P);
  const auto a = dg.decide(f[0], f[1], f[2]);
  EXPECT_EQ(a.verdict, three_finger::PlacementVerdict::caging);
  EXPECT_NE(a.method.find("connectivity graph G_δ (exact)"), std::string::npos) << a.method;
  three_finger::PlacementOptions o;
  o.method = three_finger::PlacementMethod::certify;
  o.time_limit_seconds = 20;
  three_finger::PlacementDecider dc(P, o);
  const auto b = dc.decide(f[0], f[1], f[2]);
  EXPECT_EQ(b.verdict, three_finger::PlacementVerdict::caging);
  EXPECT_NE(b.method.find("certifying search"), std::string::npos) << b.method;
}

TEST(ConnectivityGraph, QueryNeverExitsOneForPointFingers) {
  const std::string poly_file = test::temp_file(R"({"vertices": [[0,0],[2,0],[1,1.7320508075688772]]})");
  const auto f = midpoint_fingers(triangle(), 0.05);
  std::string lines;
  for (const Point2& p : f) lines += std::to_string(p.x) + " " + std::to_string(p.y) + " ";
  lines += "\n0 -0.5 2 -0.5 1 3\n";
  const auto r = test::run_cli({"query", poly_file}, lines);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "caging\nnot-caging\n");
  const auto c = test::run_cli({"query", poly_file, "--three-finger-method", "certify"}, lines);
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(c.out, "caging\nnot-caging\n");
  const auto j = test::run_cli({"query", poly_file, "--json"}, lines);
  EXPECT_NE(j.out.find("connectivity graph"), std::string::npos) << j.out;
}

TEST(ConnectivityGraph, AgreesWithCertifierOnGlyphs) {
  std::mt19937_64 rng(test::test_seed(3));
  const auto files = test::shape_files("glyphs", 8, 30);
  ASSERT_FALSE(files.empty());
  Tally t;
  for (std::size_t k = 0; k < files.size() && k < 60; k += 6) {
    const Polygon P = test::load_shape("glyphs", files[k]);
    cross_check(P, rng, 6, t, 0.02);
  }
  std::cerr << "glyphs: agree " << t.agree << " (caging " << t.caging << "), disagree " << t.disagree
            << ", certifier unknown " << t.unknown << "; graph " << t.graph_s << " s, certifier " << t.cert_s
            << " s, max nodes " << t.nodes << "\n";
  EXPECT_EQ(t.disagree, 0);
}

TEST(ConnectivityGraph, ExactPathAgreesWithFilterOnDegenerateScenes) {
  // Axis-parallel polygons with small integer coordinates and fingers on a half-integer grid:
  // parallel edges, equal abscissae, hands exactly as wide as the part, tangencies — the exact
  // fallbacks run. The all-exact search (filter off) must give the same verdicts, and the
  // certifier must agree wherever it is decisive.
  const std::vector<Polygon> polys = {
      poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}}),
      poly({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}),
      poly({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}),
      poly({{0, 0}, {2, 0}, {1, 2}}),
  };
  std::mt19937_64 rng(test::test_seed(17));
  std::uniform_int_distribution<int> grid(-4, 12);
  three_finger::ConnectivityOptions exact_only;
  exact_only.interval_filter = false;
  certify::SearchOptions so;
  so.time_limit_seconds = 0.3;
  so.max_levels = 7;
  int compared = 0, caging = 0, cert_decisive = 0;
  std::size_t filtered_fallbacks = 0;
  for (const Polygon& P : polys) {
    ConnectivityGraph g(P), ge(P, exact_only);
    for (int k = 0; k < 30; ++k) {
      std::vector<Point2> f;
      for (int i = 0; i < 3; ++i) f.push_back({grid(rng) / 2.0 - 1, grid(rng) / 2.0 - 1});
      bool bad = false;
      for (const Point2& p : f) bad = bad || P.locate(p) < 0;
      if (bad) continue;
      const auto d = g.decide(f[0], f[1], f[2]);
      const auto e = ge.decide(f[0], f[1], f[2]);
      filtered_fallbacks += d.stats.exact_fallbacks;
      EXPECT_EQ(d.caging, e.caging) << f[0].x << " " << f[0].y << " " << f[1].x << " " << f[1].y << " " << f[2].x
                                    << " " << f[2].y;
      ++compared;
      caging += d.caging;
      const auto r = certify::certify_cage(P, f, 0.0, so);
      if (r.verdict != certify::CageVerdict::unknown) {
        ++cert_decisive;
        EXPECT_EQ(r.verdict == certify::CageVerdict::caging, d.caging)
            << "certifier: " << r.reason << "; graph: " << d.reason << "; fingers " << f[0].x << " " << f[0].y << " "
            << f[1].x << " " << f[1].y << " " << f[2].x << " " << f[2].y;
      }
    }
  }
  std::cerr << compared << " placements (" << caging << " caging), certifier decisive on " << cert_decisive
            << ", exact fallbacks with the filter: " << filtered_fallbacks << "\n";
  EXPECT_GT(compared, 50);
  EXPECT_GT(filtered_fallbacks, 0u);
}

TEST(ConnectivityGraph, ExactPathAgreesWithFilterOnRandomScenes) {
  std::mt19937_64 rng(test::test_seed(23));
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), jit(-0.5, 0.5), out(0.0, 0.03);
  three_finger::ConnectivityOptions exact_only;
  exact_only.interval_filter = false;
  int compared = 0, caging = 0;
  for (int k = 0; k < 4; ++k) {
    const Polygon P = test::random_star_polygon(rng, 6 + 2 * k, 0.5, 1.0);
    three_finger::ConnectivityOptions bfs;
    bfs.best_first = false;
    ConnectivityGraph g(P), ge(P, exact_only), gb(P, bfs);
    for (int j = 0; j < 6; ++j) {
      const double phi = ang(rng);
      std::vector<Point2> f;
      for (int i = 0; i < 3; ++i) f.push_back(ray_point(P, phi + 2 * M_PI * i / 3 + jit(rng), out(rng)));
      bool bad = false;
      for (const Point2& p : f) bad = bad || P.locate(p) < 0;
      if (bad) continue;
      const auto d = g.decide(f[0], f[1], f[2]);
      const auto e = ge.decide(f[0], f[1], f[2]);
      EXPECT_EQ(d.caging, e.caging);
      EXPECT_EQ(d.stats.nodes_visited, e.stats.nodes_visited);  // same graph, same search order
      const auto b = gb.decide(f[0], f[1], f[2]);                // breadth-first: same verdict
      EXPECT_EQ(d.caging, b.caging);
      if (d.caging) EXPECT_EQ(d.stats.nodes_visited, b.stats.nodes_visited);  // the whole component
      ++compared;
      caging += d.caging;
    }
  }
  EXPECT_GT(compared, 10);
  EXPECT_GT(caging, 0);
}

TEST(ConnectivityGraph, ExactContactGraspOnDyadicTriangle) {
  // Triangle (0,0), (2,0), (1,2): fingers exactly at (1,0), (0.5,1), (1.5,1) touch the three
  // edges, and the normals meet at (1, 0.75) (an immobilizing grasp; exact input). The closed
  // free space makes the component a single point: caging, with and without the filter. Pulled
  // back by 1/16 it still cages (and the certifier confirms when decisive); by 1 it does not.
  const Polygon P = poly({{0, 0}, {2, 0}, {1, 2}});
  three_finger::ConnectivityOptions exact_only;
  exact_only.interval_filter = false;
  ConnectivityGraph g(P), ge(P, exact_only);
  EXPECT_TRUE(g.decide({1, 0}, {0.5, 1}, {1.5, 1}).caging);
  EXPECT_TRUE(ge.decide({1, 0}, {0.5, 1}, {1.5, 1}).caging);
  const double e = 1.0 / 16;
  const std::vector<Point2> back{{1, -e}, {0.5 - e, 1}, {1.5 + e, 1}};
  const auto d = g.decide(back[0], back[1], back[2]);
  EXPECT_TRUE(d.caging) << d.reason;
  EXPECT_TRUE(ge.decide(back[0], back[1], back[2]).caging);
  certify::SearchOptions so;
  so.time_limit_seconds = 2;
  const auto r = certify::certify_cage(P, back, 0.0, so);
  if (r.verdict != certify::CageVerdict::unknown) EXPECT_EQ(r.verdict, certify::CageVerdict::caging) << r.reason;
  EXPECT_FALSE(g.decide({1, -1}, {-0.5, 1}, {2.5, 1}).caging);
  EXPECT_FALSE(ge.decide({1, -1}, {-0.5, 1}, {2.5, 1}).caging);
  // Dyadic perturbations of the grasp (multiples of 1/32): many touch edges exactly or sit on
  // lines through vertices; filter and exact path agree, and the certifier where decisive.
  std::mt19937_64 rng(test::test_seed(29));
  std::uniform_int_distribution<int> step(-2, 24);
  so.time_limit_seconds = 0.3;
  so.max_levels = 8;
  int cages = 0, total = 0;
  const Point2 base[3] = {{1, 0}, {0.5, 1}, {1.5, 1}};
  const Point2 dir[3] = {{0, -1}, {-1, 0}, {1, 0}};
  for (int k = 0; k < 80; ++k) {
    std::vector<Point2> f;
    for (int i = 0; i < 3; ++i) {
      const double s = step(rng) / 32.0, t = step(rng) / 64.0;
      f.push_back({base[i].x + s * dir[i].x - t * dir[i].y, base[i].y + s * dir[i].y + t * dir[i].x});
    }
    bool bad = false;
    for (const Point2& p : f) bad = bad || P.locate(p) < 0;
    if (bad) continue;
    const bool v = g.decide(f[0], f[1], f[2]).caging;
    EXPECT_EQ(v, ge.decide(f[0], f[1], f[2]).caging);
    const auto c = certify::certify_cage(P, f, 0.0, so);
    if (c.verdict != certify::CageVerdict::unknown)
      EXPECT_EQ(c.verdict == certify::CageVerdict::caging, v)
          << f[0].x << " " << f[0].y << " " << f[1].x << " " << f[1].y << " " << f[2].x << " " << f[2].y;
    cages += v;
    ++total;
  }
  std::cerr << total << " perturbed grasps, " << cages << " caging\n";
  EXPECT_GT(cages, 0);
  EXPECT_LT(cages, total);
}

TEST(ConnectivityGraph, CoincidentThirdFingerMatchesTheExactTwoFingerStructure) {
  // With c = a the hand is the two-finger hand (a, b): G_δ and the chapter-3 structure are two
  // independent exact algorithms and must agree everywhere, near-critical placements included.
  const Polygon hourglass =
      poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  std::mt19937_64 rng(test::test_seed(31));
  std::vector<Polygon> polys{hourglass};
  for (int k = 0; k < 4; ++k) polys.push_back(test::random_star_polygon(rng, 8 + 2 * k, 0.3, 1.0));
  int compared = 0, caging = 0, near = 0;
  for (const Polygon& P : polys) {
    const auto q = two_finger::CagingQuery::build(P);
    ConnectivityGraph g(P);
    const BoundingBox& bb = P.bbox();
    std::uniform_real_distribution<double> ux(bb.xmin - 0.2 * (bb.xmax - bb.xmin), bb.xmax + 0.2 * (bb.xmax - bb.xmin));
    std::uniform_real_distribution<double> uy(bb.ymin - 0.2 * (bb.ymax - bb.ymin), bb.ymax + 0.2 * (bb.ymax - bb.ymin));
    std::uniform_int_distribution<std::size_t> edge(0, P.size() - 1);
    std::uniform_real_distribution<double> s01(0.05, 0.95), out(0.0, 0.05);
    for (int k = 0; k < 40; ++k) {
      // Half the pairs near the boundary (where two-finger cages live), half anywhere.
      Point2 a, b;
      if (k % 2 == 0) {
        a = boundary_point(P, edge(rng), s01(rng), out(rng) * bb.diagonal());
        b = boundary_point(P, edge(rng), s01(rng), out(rng) * bb.diagonal());
      } else {
        a = {ux(rng), uy(rng)};
        b = {ux(rng), uy(rng)};
      }
      if (P.locate(a) < 0 || P.locate(b) < 0 || a == b) continue;
      const bool two = q.query(a, b).caging;
      const auto d = g.decide(a, b, a);
      EXPECT_EQ(d.caging, two) << "a " << a.x << " " << a.y << " b " << b.x << " " << b.y << ": " << d.reason;
      ++compared;
      caging += two;
      if (!two) continue;
      // Near-critical: stretch b away from a until the two-finger verdict flips (bisection with
      // the exact structure), then compare both algorithms right at the flip.
      auto at = [&](double t) { return Point2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; };
      double lo = 1, hi = 1;
      while (hi < 64 && P.locate(at(hi)) >= 0 && q.query(a, at(hi)).caging) lo = hi, hi *= 1.25;
      if (hi >= 64) continue;
      for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
        const double m = 0.5 * (lo + hi);
        const Point2 bm = at(m);
        if (P.locate(bm) >= 0 && q.query(a, bm).caging) lo = m;
        else hi = m;
      }
      for (double t : {lo, hi, lo - 1e-9, hi + 1e-9}) {
        const Point2 bt = at(t);
        if (P.locate(bt) < 0) continue;
        const bool ref = q.query(a, bt).caging;
        EXPECT_EQ(g.decide(a, bt, a).caging, ref) << "near-critical a " << a.x << " " << a.y << " t " << t;
        ++near;
      }
    }
  }
  // The hourglass waist, exactly: squeezing cage.
  ConnectivityGraph gh(hourglass);
  EXPECT_TRUE(gh.decide({1, 4.5}, {5, 4.5}, {1, 4.5}).caging);
  std::cerr << compared << " two-finger hands, " << caging << " caging, " << near << " near-critical\n";
  EXPECT_GT(caging, 0);
}
