// SPDX-License-Identifier: GPL-3.0-or-later
// Chapter 9 (any base distance; docs/convex.md, "Any base distance (chapter 9)"): the lower rigid
// translate structure of Lemma 9.3.4 against the direct O(n) reference and against
// canonical_placement; the escaping-distance query of 9.5.1 against CagingSolver::decide for the
// same d on random convex polygons and glyph hulls with many base distances; placements just
// below / above the escaping distance; the CLI and a few decisive `cagekit check` verdicts.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cagekit/convex/variable_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

Polygon convex_hull(const Polygon& P) { return Polygon::from_vertices(cagekit::convex_hull(P.vertices())); }

double grid(double x) { return std::round(x * 1048576.0) / 1048576.0; }  // multiples of 2^-20

double size_of(const Polygon& P) { return std::max(P.bbox().xmax - P.bbox().xmin, P.bbox().ymax - P.bbox().ymin); }

// A base direction with rational length, both exactly doubles: s (p^2 - q^2, 2pq), |w| = s (p^2 + q^2),
// turned by a random multiple of 90 degrees.
Point2 rational_direction(std::mt19937_64& rng, double length) {
  std::uniform_int_distribution<int> pq(1, 40), quarter(0, 3);
  int p = pq(rng), q = pq(rng);
  while (q == p) q = pq(rng);
  if (q > p) std::swap(p, q);
  const double s = std::max(1.0, std::round(length / (p * p + q * q) * 1048576.0)) / 1048576.0;
  Point2 w{s * (p * p - q * q), s * 2 * p * q};
  for (int k = quarter(rng); k > 0; --k) w = {-w.y, w.x};
  return w;
}

// The thesis frame of a base pair: q = R(. - a) with R w = (|w|, 0).
ExactPlacement frame_of(const Point2& a, const Point2& b, const Exact& d) {
  ExactPlacement q;
  q.cos = Exact(Exact(b.x) - Exact(a.x)) / d;
  q.sin = Exact(Exact(a.y) - Exact(b.y)) / d;
  const ExactPoint2 ra = ExactPlacement{q.cos, q.sin, {Exact(0), Exact(0)}}.apply(a);
  q.translation = {Exact(-ra.x), Exact(-ra.y)};
  return q;
}

// The top of P[q] over the thesis abscissa x (doubles: test sampling only).
double top_at(const Polygon& P, const ExactPlacement& q, double x) {
  double top = -1e300;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExactPoint2 u = q.apply(P.vertex(i)), v = q.apply(P.vertex(i + 1));
    const double ux = to_double(u.x), vx = to_double(v.x), uy = to_double(u.y), vy = to_double(v.y);
    if ((ux - x) * (vx - x) > 0 || ux == vx) continue;
    top = std::max(top, uy + (x - ux) * (vy - uy) / (vx - ux));
  }
  return top;
}

// A point of P's frame given in the thesis frame of (a, b), rounded to doubles.
Point2 from_thesis(const Point2& a, const ExactPlacement& q, double x, double y) {
  const double c = to_double(q.cos), s = to_double(q.sin);
  return {a.x + c * x + s * y, a.y - s * x + c * y};
}

std::vector<Polygon> scenes(std::mt19937_64& rng) {
  std::vector<Polygon> out;
  for (std::size_t n = 3; n <= 32; n += (n < 10 ? 1 : 3)) out.push_back(test::random_convex_polygon(rng, n));
  for (const auto& f : test::shape_files("glyphs", 4, 40)) {
    if (out.size() >= 26) break;
    try {
      out.push_back(convex_hull(test::load_shape("glyphs", f)));
    } catch (const InputError&) {
    }
  }
  return out;
}

}  // namespace

TEST(VariableDistance, LowerRigidTranslateMatchesReference) {
  const auto seed = test::test_seed(20261214);
  std::cerr << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  int compared = 0, found = 0, critical_dirs = 0;
  for (const Polygon& P : scenes(rng)) {
    const LowerRigidTranslateStructure S(P);
    const double L = size_of(P);
    std::uniform_real_distribution<double> u(-1, 1), f(0.05, 1.3);
    for (int k = 0; k < 60; ++k) {
      Point2 w;
      if (k % 5 == 4) {  // exactly a critical direction (a vertex difference): an interval end
        std::uniform_int_distribution<std::size_t> vi(0, P.size() - 1);
        const std::size_t i = vi(rng), j = (i + 1 + vi(rng) % (P.size() - 1)) % P.size();
        const double t = f(rng);
        w = {(P.vertex(j).x - P.vertex(i).x) * t, (P.vertex(j).y - P.vertex(i).y) * t};
        ++critical_dirs;
      } else {
        w = {u(rng) * L, u(rng) * L};
      }
      const Point2 a{grid(u(rng) * 2 * L), grid(u(rng) * 2 * L)};
      const ExactPoint2 A(a), B{Exact(A.x + Exact(w.x)), Exact(A.y + Exact(w.y))};
      std::optional<RigidTranslate> r, s;
      bool thrown_r = false, thrown_s = false;
      try { r = lower_rigid_translate_reference(P, A, B); } catch (const InputError&) { thrown_r = true; }
      try { s = S.query(A, B); } catch (const InputError&) { thrown_s = true; }
      ASSERT_EQ(thrown_r, thrown_s);
      ASSERT_EQ(r.has_value(), s.has_value()) << "n = " << P.size() << " k = " << k;
      ++compared;
      if (!r) continue;
      ++found;
      EXPECT_TRUE(r->p == s->p && r->q == s->q) << "n = " << P.size() << " k = " << k;
      EXPECT_TRUE(r->feature_p == s->feature_p && r->feature_q == s->feature_q);
      // on the boundary (exactly on the closed edges named), at the right offset
      for (const auto& [pt, e] : {std::pair{s->p, s->edge_p}, std::pair{s->q, s->edge_q}}) {
        const ExactPoint2 u0(P.vertex(e)), u1(P.vertex(e + 1));
        EXPECT_EQ(sgn((u1.x - u0.x) * (pt.y - u0.y) - (u1.y - u0.y) * (pt.x - u0.x)), 0);
        EXPECT_LE(sgn((pt.x - u0.x) * (pt.x - u1.x) + (pt.y - u0.y) * (pt.y - u1.y)), 0);
      }
      EXPECT_TRUE(Exact(s->q.x - s->p.x) == Exact(w.x) && Exact(s->q.y - s->p.y) == Exact(w.y));
    }
  }
  std::cerr << "compared " << compared << " (" << found << " with a translate, " << critical_dirs
            << " at critical directions)\n";
  EXPECT_GT(found, compared / 3);
}

TEST(VariableDistance, LowerRigidTranslateIsTheCanonicalPlacement) {
  // The canonical placement P[alpha] of chapter 6 (for the orientation of the base pair) is the
  // thesis-frame image of the lower rigid translate.
  const auto seed = test::test_seed(777);
  std::cerr << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  int compared = 0;
  for (std::size_t n = 3; n <= 16; ++n) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const LowerRigidTranslateStructure S(P);
    const double L = size_of(P);
    std::uniform_real_distribution<double> f(0.1, 1.1);
    for (int k = 0; k < 8; ++k) {
      const Point2 w = rational_direction(rng, f(rng) * L);
      const Point2 a{0, 0}, b{w.x, w.y};
      const auto d = rational_sqrt(Exact(Exact(w.x) * w.x + Exact(w.y) * w.y));
      ASSERT_TRUE(d);
      const ExactPlacement q = frame_of(a, b, *d);
      const Orientation o = q.cos == -1 ? Orientation::pi() : Orientation::from_t(Exact(q.sin / (1 + q.cos)));
      std::optional<CanonicalPlacement> cp;
      try {
        cp = canonical_placement(P, *d, o);
      } catch (const InputError&) {
        continue;
      }
      const auto t = S.query(ExactPoint2(a), ExactPoint2(b));
      ASSERT_EQ(cp.has_value(), t.has_value());
      if (!t) continue;
      // thesis(x) = R (x - p): translation = -R p
      const ExactPoint2 rp = ExactPlacement{q.cos, q.sin, {Exact(0), Exact(0)}}.apply(Point2{0, 0});
      const Exact tx = -(q.cos * t->p.x - q.sin * t->p.y) + rp.x, ty = -(q.sin * t->p.x + q.cos * t->p.y) + rp.y;
      EXPECT_TRUE(tx == cp->placement.translation.x && ty == cp->placement.translation.y) << "n = " << n;
      ++compared;
    }
  }
  std::cerr << "compared " << compared << " canonical placements\n";
  EXPECT_GT(compared, 40);
}

TEST(VariableDistance, VerdictEqualsDecideAndFlipsAtTheEscapingDistance) {
  const auto seed = test::test_seed(4242);
  std::cerr << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  int queries = 0, caging = 0, disagreements = 0, unsupported = 0, flips = 0, with_escape = 0;
  std::vector<double> distances;
  for (const Polygon& P : scenes(rng)) {
    const VariableDistanceStructure V(P);
    const double L = size_of(P);
    std::uniform_real_distribution<double> f(0.15, 1.0), u(0, 1), off(0.0, 0.05);
    for (int dk = 0; dk < 3; ++dk) {
      const Point2 w = rational_direction(rng, f(rng) * L);
      // base fingers: below the lower rigid translate (or slightly above it), on the 2^-20 grid
      std::optional<RigidTranslate> t;
      try {
        t = V.translates().query(ExactPoint2(Point2{0, 0}), ExactPoint2(w));
      } catch (const InputError&) {
        continue;
      }
      if (!t) continue;
      const double dn = std::hypot(w.x, w.y), o = off(rng) * L;
      const Point2 a{grid(to_double(t->p.x) + w.y / dn * o), grid(to_double(t->p.y) - w.x / dn * o)};
      const Point2 b{a.x + w.x, a.y + w.y};
      // (a translate away from P can still put a finger inside: the shorter chords shift sideways)
      if (P.locate(a) < 0 || P.locate(b) < 0) continue;
      const auto d = rational_sqrt(Exact(Exact(w.x) * w.x + Exact(w.y) * w.y));
      ASSERT_TRUE(d);
      distances.push_back(to_double(*d));
      const ExactPlacement q = frame_of(a, b, *d);
      double xmin = 1e300, xmax = -1e300;
      for (const auto& v : P.vertices()) {
        const ExactPoint2 p = q.apply(v);
        xmin = std::min(xmin, to_double(p.x)), xmax = std::max(xmax, to_double(p.x));
      }
      for (int k = 0; k < 12; ++k) {
        const double x0 = std::max(xmin, 0.0), x1 = std::min(xmax, to_double(*d));
        const double x = x0 + (0.05 + 0.9 * u(rng)) * (x1 - x0), y = top_at(P, q, x) + u(rng) * u(rng) * u(rng) * 0.3 * L;
        const Point2 c = from_thesis(a, q, x, y);
        EscapingDistanceResult r;
        CanonicalDecision ref;
        bool thrown_r = false, thrown_ref = false;
        try { r = V.query(a, b, c); } catch (const InputError&) { thrown_r = true; }
        const ExactPoint2 ct = ExactPlacement{q.cos, q.sin, q.translation}.apply(c);
        try { ref = V.solver(*d).decide(q, ct); } catch (const InputError&) { thrown_ref = true; }
        if (thrown_r || thrown_ref) {
          ++unsupported;
          continue;
        }
        ++queries;
        if (r.verdict != ref.verdict) {
          ++disagreements;
          std::cerr << "disagreement n = " << P.size() << " d = " << to_double(*d) << ": " << to_string(r.verdict)
                    << " (" << r.reason << ") vs decide " << to_string(ref.verdict) << " (" << ref.reason << ")\n";
        }
        caging += r.verdict == CageVerdict::caging;
        if (!r.has_escaping_distance) continue;
        ++with_escape;
        // Just below and just above the escaping distance, on the same vertical line.
        const double K = to_double(r.escape_lo), eps = 1e-7 * L;
        if (r.swapped) continue;  // the thesis frame was renamed; keep to the unrenamed case
        for (int side = 0; side < 2; ++side) {
          const Point2 c2 = from_thesis(a, q, x, side == 0 ? K - eps : K + eps);
          EscapingDistanceResult r2;
          try { r2 = V.query(a, b, c2); } catch (const InputError&) { continue; }
          if (side == 1) {
            EXPECT_NE(r2.verdict, CageVerdict::caging) << "above the escaping distance, n = " << P.size();
          } else if (r2.canonical && r2.c_thesis.y > r2.squeezed_height) {
            EXPECT_EQ(r2.verdict, CageVerdict::caging) << "below the escaping distance, n = " << P.size();
          }
          const ExactPoint2 ct2 = q.apply(c2);
          CanonicalDecision ref2;
          try { ref2 = V.solver(*d).decide(q, ct2); } catch (const InputError&) { continue; }
          EXPECT_EQ(r2.verdict, ref2.verdict);
          if (r2.verdict != ref2.verdict) ++disagreements;
          ++flips;
        }
      }
    }
    EXPECT_LE(V.solvers_built(), 3u);
  }
  std::sort(distances.begin(), distances.end());
  distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
  std::cerr << "queries " << queries << " (caging " << caging << ", with escaping distance " << with_escape
            << "), near-escape probes " << flips << ", skipped (unsupported) " << unsupported << ", distinct d "
            << distances.size() << ", disagreements " << disagreements << "\n";
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(caging, 10);
  EXPECT_GT(flips, 20);
  EXPECT_GT(distances.size(), 40u);
}

TEST(VariableDistance, CacheIsBounded) {
  std::mt19937_64 rng(5);
  const Polygon P = test::random_convex_polygon(rng, 8);
  VariableDistanceOptions opt;
  opt.cache_capacity = 2;
  const VariableDistanceStructure V(P, opt);
  for (double d : {0.5, 0.75, 0.5, 0.625, 0.5}) (void)V.solver(Exact(d));
  EXPECT_EQ(V.solvers_built(), 3u);  // 0.5 stays (most recently used), 0.75 evicted by 0.625
  EXPECT_EQ(V.cache_hits(), 2u);
}

TEST(VariableDistance, Cli) {
  const std::string hex = std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json";
  const Polygon P = read_polygon(hex);
  const VariableDistanceStructure V(P);
  // find a caging and a non-caging line
  std::mt19937_64 rng(11);
  std::string cage_line, free_line;
  std::uniform_real_distribution<double> u(0, 1);
  const double L = size_of(P);
  for (int k = 0; k < 400 && (cage_line.empty() || free_line.empty()); ++k) {
    const Point2 w = rational_direction(rng, (0.3 + 0.6 * u(rng)) * L);
    const auto t = V.translates().query(ExactPoint2(Point2{0, 0}), ExactPoint2(w));
    if (!t) continue;
    const double dn = std::hypot(w.x, w.y), o = 0.03 * L;
    const Point2 a{grid(to_double(t->p.x) + w.y / dn * o), grid(to_double(t->p.y) - w.x / dn * o)};
    const Point2 b{a.x + w.x, a.y + w.y};
    const auto d = rational_sqrt(Exact(Exact(w.x) * w.x + Exact(w.y) * w.y));
    const ExactPlacement q = frame_of(a, b, *d);
    const double x = to_double(*d) * (0.2 + 0.6 * u(rng));
    const Point2 c = from_thesis(a, q, x, top_at(P, q, x) + L * 0.3 * u(rng) * u(rng));
    try {
      const auto r = V.query(a, b, c);
      std::ostringstream s;
      s.precision(17);
      s << a.x << " " << a.y << " " << b.x << " " << b.y << " " << c.x << " " << c.y;
      if (r.verdict == CageVerdict::caging && cage_line.empty()) cage_line = s.str();
      if (r.verdict == CageVerdict::non_caging && r.has_escaping_distance && free_line.empty()) free_line = s.str();
    } catch (const InputError&) {
    }
  }
  ASSERT_FALSE(cage_line.empty());
  ASSERT_FALSE(free_line.empty());
  auto res = test::run_cli({"escaping-distance", hex, "--json"}, cage_line + "\n" + free_line + "\n");
  EXPECT_EQ(res.exit_code, 0) << res.err;
  std::istringstream lines(res.out);
  std::string l1, l2;
  std::getline(lines, l1);
  std::getline(lines, l2);
  const auto j1 = nlohmann::json::parse(l1), j2 = nlohmann::json::parse(l2);
  EXPECT_EQ(j1["verdict"], "caging");
  EXPECT_EQ(j2["verdict"], "not-caging");
  EXPECT_TRUE(j1.contains("escaping_distance"));
  EXPECT_TRUE(j1.contains("lower_rigid_translate"));
  EXPECT_LT(j1["height"].get<double>(), j1["escaping_distance"].get<double>() + 1e-9);
  // plain output names the escaping distance
  res = test::run_cli({"escaping-distance", hex}, cage_line + "\n");
  EXPECT_EQ(res.out.rfind("caging", 0), 0u) << res.out;
  EXPECT_NE(res.out.find("escaping distance"), std::string::npos);
  // bad lines: invalid, exit 2
  res = test::run_cli({"escaping-distance", hex}, "1 2 3\n0 0 1 0\n");
  EXPECT_EQ(res.exit_code, 2);
  EXPECT_NE(res.out.find("invalid: "), std::string::npos);
  // non-convex polygon: error, exit 2
  const std::string nc = test::temp_file(R"({"vertices": [[0,0],[4,0],[4,4],[2,1],[0,4]]})");
  res = test::run_cli({"escaping-distance", nc}, cage_line + "\n");
  EXPECT_EQ(res.exit_code, 2);
  EXPECT_NE(res.err.find("error:"), std::string::npos) << res.err;
  // a few decisive verdicts of the certifying search agree
  for (const std::string& line : {cage_line, free_line}) {
    const auto e = test::run_cli({"escaping-distance", hex, "--json"}, line + "\n");
    const auto c = test::run_cli({"check", hex, "--budget", "20"}, line + "\n");
    const auto ej = nlohmann::json::parse(e.out.substr(0, e.out.find('\n')));
    std::string cv = c.out.substr(0, c.out.find('\n'));
    if (cv == "caging" || cv == "not-caging") EXPECT_EQ(ej["verdict"].get<std::string>(), cv) << line;
    std::cerr << "check: " << cv << ", escaping-distance: " << ej["verdict"] << "\n";
  }
}
