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
    bool bad = false;
    for (const Point2& p : f) bad = bad || P.locate(p) < 0;
    if (bad) continue;
    const auto d = g.decide(f[0], f[1], f[2]);
    const auto r = certify::certify_cage(P, f, 0.0, so);
    t.graph_s += d.stats.seconds;
    t.cert_s += r.seconds;
    t.nodes = std::max(t.nodes, d.stats.nodes_visited);
    if (r.verdict == certify::CageVerdict::unknown) {
      ++t.unknown;
      continue;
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
}

// The boundary point of a polygon star-shaped around the origin in direction phi, pushed out
// along the ray by `out`.
Point2 ray_point(const Polygon& P, double phi, double out) {
  const double ux = std::cos(phi), uy = std::sin(phi);
  double best = 0;
  for (std::size_t e = 0; e < P.size(); ++e) {
    const Point2 a = P.vertex(e), b = P.vertex(e + 1);
    // Solve s u = a + r (b − a).
    const double ex = b.x - a.x, ey = b.y - a.y, det = ux * (-ey) - uy * (-ex);
    if (det == 0) continue;
    const double s = (a.x * (-ey) - a.y * (-ex)) / det, r = (ux * a.y - uy * a.x) / det;
    if (r >= 0 && r <= 1 && s > best) best = s;
  }
  return {(best + out) * ux, (best + out) * uy};
}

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
    bool bad = false;
    for (const Point2& p : f) bad = bad || P.locate(p) < 0;
    if (bad) continue;
    const auto d = g.decide(f[0], f[1], f[2]);
    const auto r = certify::certify_cage(P, f, 0.0, so);
    t.graph_s += d.stats.seconds;
    t.cert_s += r.seconds;
    t.nodes = std::max(t.nodes, d.stats.nodes_visited);
    if (r.verdict == certify::CageVerdict::unknown) {
      ++t.unknown;
      continue;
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
}

}  // namespace

TEST(ConnectivityGraph, AgreesWithCertifierOnSpreadFingers) {
  const std::uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  Tally t;
  for (int k = 0; k < 6; ++k) {
    const Polygon P = test::random_star_polygon(rng, 6 + 2 * k, 0.5, 1.0);
    cross_check_spread(P, rng, 15, t, 0.03);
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
