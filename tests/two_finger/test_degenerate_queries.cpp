// SPDX-License-Identifier: GPL-3.0-or-later
// The floating-point filters of the two-finger query on degenerate placements (fingers exactly
// on vertices, on edges, on vertical slab boundaries and vertically aligned, at exact ties of
// squared distances): the default query (corner ascent with error bounds, expansion arithmetic
// near zero, expansion comparison of tie witnesses) must give exactly the answers of the exact
// path (QueryOptions::exact_only: rational push-and-slide ascent, rational comparisons), and
// the expansion arithmetic must give the exact signs.
#include <gtest/gtest.h>

#include <random>

#include "../../src/geometry/expansion.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::two_finger;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// Degenerate placements of P: pairs of vertices, of points exactly on edges, of points on one
// vertical line through a vertex, horizontal pairs from a vertex to the vertical line of another
// (|ab| a gap between two abscissae), vertex-edge pairs, and the vertex pairs of the
// stretching report (fingers exactly at a caging vertex pair, where admissible).
std::vector<std::pair<Point2, Point2>> degenerate_placements(const Polygon& p, const CagingQuery& q,
                                                             std::mt19937_64& rng, std::size_t per_kind) {
  const std::size_t n = p.size();
  std::uniform_int_distribution<std::size_t> uv(0, n - 1);
  const auto& bb = p.bbox();
  std::uniform_real_distribution<double> uy(bb.ymin - 1, bb.ymax + 1);
  auto on_edge = [&]() {
    for (;;) {
      const std::size_t i = uv(rng);
      const Point2 a = p.vertex(i), b = p.vertex(i + 1);
      const double t = static_cast<double>(1 + rng() % 7) / 8.0;
      const Point2 x{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (p.locate(x) == 0) return x;
    }
  };
  auto on_line = [&](double x) {
    for (;;) {
      const Point2 c{x, uy(rng)};
      if (p.locate(c) >= 0) return c;
    }
  };
  std::vector<std::pair<Point2, Point2>> out;
  for (std::size_t k = 0; k < per_kind; ++k) {
    out.push_back({p.vertex(uv(rng)), p.vertex(uv(rng))});
    out.push_back({on_edge(), on_edge()});
    const double x = p.vertex(uv(rng)).x;
    out.push_back({on_line(x), on_line(x)});
    out.push_back({p.vertex(uv(rng)), on_edge()});
    const Point2 a = p.vertex(uv(rng)), b{p.vertex(uv(rng)).x, a.y};
    if (p.locate(b) >= 0) out.push_back({a, b});
    // On a vertex of P and straight behind it on the ray from another vertex.
    const Point2 c = p.vertex(uv(rng)), d = p.vertex(uv(rng));
    const Point2 e{2 * d.x - c.x, 2 * d.y - c.y};
    if (p.locate(e) >= 0) out.push_back({d, e});
  }
  const auto rep = q.stretching_report();
  for (std::size_t k = 0; k < rep.size() && k < 4 * per_kind; k += 1 + rep.size() / (4 * per_kind)) {
    const Point2 a = q.vertex_point(rep[k].first), b = q.vertex_point(rep[k].second);
    if (p.locate(a) >= 0 && p.locate(b) >= 0) out.push_back({a, b});
  }
  return out;
}

// An H lying on its side (vertical edges, equal abscissae), a flat cavity, a comb with
// parallel teeth: many exact ties and vertical alignments.
std::vector<Polygon> shapes(std::mt19937_64& rng) {
  std::vector<Polygon> v;
  v.push_back(poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}}));
  v.push_back(poly({{0, 0}, {20, 0}, {20, 6}, {11, 6}, {11, 4}, {18, 4}, {18, 2}, {2, 2}, {2, 4}, {9, 4}, {9, 6}, {0, 6}}));
  v.push_back(poly({{0, 0}, {9, 0}, {9, 5}, {8, 5}, {8, 1}, {6, 1}, {6, 5}, {5, 5}, {5, 1}, {3, 1}, {3, 5}, {2, 5}, {2, 1},
                    {1, 1}, {1, 5}, {0, 5}}));
  for (int k = 0; k < 3; ++k) v.push_back(test::random_star_polygon(rng, 10 + 8 * k));
  for (const char* f : {"dejavusans_u0055_U_n114.json", "dejavusans-bold_u0048_H_n12.json", "dejavusans_u004D_M_n13.json"})
    v.push_back(test::load_shape("glyphs", f));
  v.push_back(test::load_shape("countries", "italy_ITA_n200.json"));
  return v;
}

}  // namespace

TEST(TwoFingerDegenerate, FilteredAnswersEqualTheExactPathOnDegeneratePlacements) {
  std::mt19937_64 rng(test::test_seed(31));
  QueryOptions fil, ex;
  fil.exact_values = ex.exact_values = true;
  ex.exact_only = true;
  std::size_t total = 0, caging = 0, on_boundary = 0;
  for (const Polygon& p : shapes(rng)) {
    const auto q = CagingQuery::build(p);
    for (const auto& [a, b] : degenerate_placements(p, q, rng, 40)) {
      const auto r = q.query(a, b, fil), e = q.query(a, b, ex);
      ASSERT_EQ(r.kind, e.kind) << "(" << a.x << "," << a.y << ") (" << b.x << "," << b.y << ")";
      ASSERT_EQ(r.critical_max_distance.squared, e.critical_max_distance.squared);
      ASSERT_EQ(r.critical_min_distance.squared, e.critical_min_distance.squared);
      // Swapping the fingers runs the ascent in the other order: same answer.
      const auto s = q.query(b, a, fil);
      ASSERT_EQ(s.kind, r.kind);
      ASSERT_EQ(s.critical_min_distance.squared, r.critical_min_distance.squared);
      ++total;
      caging += r.caging;
      on_boundary += p.locate(a) == 0 && p.locate(b) == 0;
    }
  }
  RecordProperty("placements", static_cast<int>(total));
  EXPECT_GT(total, 1500u);
  EXPECT_GT(caging, 20u);        // the slow paths of the filters are exercised on cages too
  EXPECT_GT(on_boundary, 300u);  // both fingers on the boundary of P
}

// Expansion signs against GMP on near-degenerate inputs (exactly collinear points on a grid,
// points perturbed by one ulp, mixed magnitudes).
TEST(TwoFingerDegenerate, ExpansionSignsAreExact) {
  std::mt19937_64 rng(test::test_seed(37));
  std::uniform_int_distribution<int> ui(-1000, 1000);
  std::uniform_real_distribution<double> ur(-1, 1);
  int zero = 0;
  for (int it = 0; it < 20000; ++it) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 80) - 40);
    Point2 a{ui(rng) * scale, ui(rng) * scale}, b{ui(rng) * scale, ui(rng) * scale};
    const double t = ui(rng) / 64.0;
    Point2 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    if (it % 3 == 1) c.x = std::nextafter(c.x, 1e300);
    if (it % 3 == 2) a = {a.x + ur(rng) * 1e-7 * scale, a.y};
    const int s = expansion::orientation_sign(a.x, a.y, b.x, b.y, c.x, c.y);
    ASSERT_EQ(s, orientation(a, b, c));
    zero += s == 0;
    // sign(|ab|^2 - |cd|^2) and a dot product of differences.
    const Point2 d{c.x + ui(rng) * scale, c.y};
    expansion::Sum sum;
    sum.add_diff_product(a.x, b.x, a.x, b.x);
    sum.add_diff_product(a.y, b.y, a.y, b.y);
    sum.add_diff_product(c.x, d.x, d.x, c.x);
    sum.add_diff_product(c.y, d.y, d.y, c.y);
    ASSERT_EQ(sum.sign(), sgn(squared_distance(a, b) - squared_distance(c, d)));
    expansion::Sum dot;
    dot.add_diff_product(b.x, a.x, c.x, d.x);
    dot.add_diff_product(b.y, a.y, c.y, d.y);
    const Exact de = (Exact(b.x) - Exact(a.x)) * (Exact(c.x) - Exact(d.x)) + (Exact(b.y) - Exact(a.y)) * (Exact(c.y) - Exact(d.y));
    ASSERT_EQ(dot.sign(), sgn(de));
  }
  EXPECT_GT(zero, 2000);  // exact zeros are really tested
}

// Power-of-two scalings are exact and never change a verdict; at 2^-600 the squared distances
// underflow and every double filter must give way to exact arithmetic (expansions outside
// their range fall back to GMP).
TEST(TwoFingerDegenerate, ExtremeScalesKeepTheVerdictsOfDegeneratePlacements) {
  std::mt19937_64 rng(test::test_seed(47));
  std::vector<Point2> hv = {{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}};
  const Polygon p = poly(hv);
  const auto q = CagingQuery::build(p);
  const auto pl = degenerate_placements(p, q, rng, 25);
  std::size_t caging = 0;
  for (int e : {-600, -200, 150}) {
    std::vector<Point2> sv;
    for (const auto& v : hv) sv.push_back({std::ldexp(v.x, e), std::ldexp(v.y, e)});
    const auto qs = CagingQuery::build(poly(sv));
    for (const auto& [a, b] : pl) {
      const Point2 as{std::ldexp(a.x, e), std::ldexp(a.y, e)}, bs{std::ldexp(b.x, e), std::ldexp(b.y, e)};
      const auto r = q.query(a, b), s = qs.query(as, bs);
      ASSERT_EQ(r.kind, s.kind) << "scale 2^" << e << " (" << a.x << "," << a.y << ") (" << b.x << "," << b.y << ")";
      caging += r.caging;
    }
  }
  EXPECT_GT(caging, 10u);
}
