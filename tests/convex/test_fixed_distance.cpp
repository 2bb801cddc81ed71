// SPDX-License-Identifier: GPL-3.0-or-later
// FixedDistanceStructure (thesis chapter 8, section 8.4.1; docs/convex.md, "Fixed base distance
// (chapter 8)"): its verdicts against the direct exact decision CagingSolver::decide and the
// connectivity graph G_δ (three_finger::PlacementDecider), near the caging curve, in 3-4-5 frames,
// at degenerate placements; the file format round trip and its validation; the CLI.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "convex/fixed_distance_support.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;
using namespace cagekit::fixed_test;

namespace {

Polygon hexagon() {
  return read_polygon(std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json");
}

// Andrew's monotone chain (exact orientation predicate), for convex hulls of shared shapes.
Polygon convex_hull(const Polygon& P) { return Polygon::from_vertices(cagekit::convex_hull(P.vertices())); }

struct Tally {
  int placements = 0, caging = 0, filtered = 0, walked = 0, exact = 0, not_applicable = 0, gdelta = 0, near = 0;
};

three_finger::PlacementOptions gdelta_options() {
  three_finger::PlacementOptions po;
  po.method = three_finger::PlacementMethod::connectivity_graph;
  return po;
}

// One placement: structure == direct decide (when the structure answers) == G_δ.
void check_one(const Polygon& P, const FixedDistanceStructure& S, const CagingSolver& solver,
               const three_finger::PlacementDecider* gd, const Point2& a, const Point2& b, const Point2& c,
               const Exact& d, Tally& t, const std::string& what) {
  if (P.locate(a) < 0 || P.locate(b) < 0 || P.locate(c) < 0) return;
  SCOPED_TRACE(what + ": a = (" + std::to_string(a.x) + ", " + std::to_string(a.y) + "), b = (" +
               std::to_string(b.x) + ", " + std::to_string(b.y) + "), c = (" + std::to_string(c.x) + ", " +
               std::to_string(c.y) + ")");
  ++t.placements;
  const FixedDistanceAnswer ans = S.query(a, b, c);
  std::optional<CageVerdict> direct;
  try {
    direct = direct_decide(solver, a, b, c, d);
  } catch (const InputError& e) {
    EXPECT_NE(e.code(), InputErrorCode::bad_finger);
  }
  if (ans.verdict == FixedDistanceVerdict::not_applicable) {
    ++t.not_applicable;
    // only critical arrangements or unsupported cases
    EXPECT_TRUE(!direct || *direct == CageVerdict::boundary) << ans.method;
  } else {
    if (ans.exact) ++t.exact;
    else if (ans.method.rfind("interval", 0) == 0) ++t.walked;
    else ++t.filtered;
    ASSERT_TRUE(direct.has_value()) << ans.method;
    EXPECT_EQ(ans.verdict == FixedDistanceVerdict::caging, *direct == CageVerdict::caging)
        << "structure (" << ans.method << ") vs CagingSolver::decide";
    if (ans.verdict == FixedDistanceVerdict::caging) ++t.caging;
  }
  if (gd && ans.verdict != FixedDistanceVerdict::not_applicable) {
    const auto r = gd->decide(a, b, c);
    ASSERT_NE(r.verdict, three_finger::PlacementVerdict::undecided);
    ++t.gdelta;
    EXPECT_EQ(r.verdict == three_finger::PlacementVerdict::caging, ans.verdict == FixedDistanceVerdict::caging)
        << "structure (" << ans.method << ") vs G_δ (" << r.method << ")";
  }
}

// Random and near-boundary placements around one polygon.
void exercise(const Polygon& P, double d, std::mt19937_64& rng, int bases, Tally& t, bool with_gdelta = true) {
  std::optional<FixedDistanceStructure> S;
  std::optional<CagingSolver> solver;
  try {
    S.emplace(P, d);
    solver.emplace(P, d);
  } catch (const InputError& e) {
    ASSERT_EQ(e.code(), InputErrorCode::unsupported) << e.what();
    return;  // general-position violation: documented refusal
  }
  std::unique_ptr<three_finger::PlacementDecider> gd;
  if (with_gdelta) gd = std::make_unique<three_finger::PlacementDecider>(P, gdelta_options());
  const Exact de(d);
  std::uniform_real_distribution<double> U(0, 1);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : P.vertices())
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  const double size = std::max(xmax - xmin, ymax - ymin);
  for (int k = 0; k < bases; ++k) {
    const auto B = random_base(P, d, rng);
    if (!B) continue;
    // third finger at random heights above P, and anywhere in the box
    for (int j = 0; j < 4; ++j) {
      const auto c = third_above(P, *B, 0.05 + 0.9 * U(rng), size * (j < 2 ? 0.02 : 0.3) * U(rng) * U(rng));
      if (c) check_one(P, *S, *solver, j % 2 == 0 ? gd.get() : nullptr, B->a, B->b, *c, de, t, "above");
    }
    for (int j = 0; j < 3; ++j) {
      const Point2 c{xmin - 0.3 * size + 1.6 * size * U(rng), ymin - 0.3 * size + 1.6 * size * U(rng)};
      check_one(P, *S, *solver, j == 0 ? gd.get() : nullptr, B->a, B->b, c, de, t, "box");
    }
    // the three base-pair orders: (b, c) and (c, a) as base pairs
    if (const auto c = third_above(P, *B, 0.5, size * 0.01)) {
      const FixedDistanceAnswer r0 = S->query(B->a, B->b, *c), r1 = S->query(*c, B->a, B->b),
                                r2 = S->query(B->b, *c, B->a);
      EXPECT_EQ(r1.base_pair, 1);
      EXPECT_EQ(r2.base_pair, 2);
      EXPECT_EQ(r0.verdict, r1.verdict);
      EXPECT_EQ(r0.verdict, r2.verdict);
    }
    // near the caging curve: exact bisection along a column, then c stepped across K
    for (double frac : {0.3, 0.5, 0.7}) {
      const auto hb = boundary_heights(P, *solver, *B, frac, de, 1e-9 * size);
      if (!hb) continue;
      ++t.near;
      const double hK = 0.5 * (hb->first + hb->second);
      int idx = 0;
      for (double off : {-1e-7, -2e-9, 2e-9, 1e-7}) {
        const auto c = third_above(P, *B, frac, hK + off * size);
        if (c) check_one(P, *S, *solver, (idx++ % 2 == 0) ? gd.get() : nullptr, B->a, B->b, *c, de, t, "near K");
      }
    }
  }
}

}  // namespace

// Random convex polygons n = 3..64 (seeded, logged), 3-4-5 and axis-parallel base directions.
TEST(FixedDistance, RandomConvexPolygonsAgreeWithDirectAndGDelta) {
  const std::uint64_t seed = test::test_seed(20261213);
  std::mt19937_64 rng(seed);
  Tally t;
  int polygons = 0;
  for (std::size_t n : {3, 4, 5, 6, 7, 8, 10, 12, 16, 24, 32, 48, 64}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.55 + 0.25 * std::uniform_real_distribution<double>(0, 1)(rng));
    SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) + " d " + std::to_string(d));
    exercise(P, d, rng, n <= 16 ? 6 : 3, t, /*with_gdelta=*/n <= 32);
    ++polygons;
  }
  std::cout << "[fixed distance] seed " << seed << ": " << polygons << " polygons, " << t.placements
            << " placements (" << t.caging << " caging), filtered " << t.filtered << ", interval walk " << t.walked
            << ", exact walk " << t.exact << ", not applicable " << t.not_applicable << ", G_δ compared " << t.gdelta
            << ", columns near K " << t.near << "\n";
  EXPECT_GT(t.caging, 2);  // seed-dependent (59 with the default seed)
  EXPECT_GT(t.filtered, 10);
  EXPECT_GT(t.walked, 20);
  EXPECT_GE(t.near, 1);  // seed-dependent (25 with the default seed)
  EXPECT_GT(t.gdelta, 30);
}

// The hexagon of docs/examples and the convex hulls of a few shared shapes.
TEST(FixedDistance, HexagonAndShapeHulls) {
  const std::uint64_t seed = test::test_seed(6801);
  std::mt19937_64 rng(seed);
  Tally t;
  {
    const Polygon P = hexagon();
    exercise(P, 1.25, rng, 5, t);
    // the documented base of docs/convex.md: a caging third finger and one above K
    const FixedDistanceStructure S(P, 1.75);
    const CagingSolver solver(P, 1.75);
    const Point2 a{-0.875, -0.125}, b{0.875, -0.125};
    for (double y : {0.7, 0.75, 0.8, 0.9, 1.2})
      check_one(P, S, solver, nullptr, a, b, {0.0, y}, Exact(1.75), t, "hexagon");
  }
  int hulls = 0;
  for (const auto& f : test::shape_files("glyphs", 6, 60)) {
    if (hulls >= 3) break;
    Polygon H = convex_hull(test::load_shape("glyphs", f));
    if (H.size() < 5) continue;
    SCOPED_TRACE("hull of " + f + " seed " + std::to_string(seed));
    const double d = pick_distance(H, 0.6);
    std::optional<CagingSolver> s;
    try {
      s.emplace(H, d);
      if (!s->skipped().empty()) continue;  // antiparallel edges: every exact query not applicable
    } catch (const InputError&) {
      continue;
    }
    exercise(H, d, rng, 3, t);
    ++hulls;
  }
  std::cout << "[fixed distance hulls] seed " << seed << ": " << hulls << " hulls, " << t.placements
            << " placements (" << t.caging << " caging), filtered " << t.filtered << ", interval walk " << t.walked
            << ", exact walk " << t.exact << ", not applicable " << t.not_applicable << "\n";
  EXPECT_GT(t.caging, 0);
}

// Degenerate placements: c on ∂P (a vertex, an edge point), base fingers on vertices; exactness of
// the distance test (|ab| slightly off d is not applicable).
TEST(FixedDistance, DegeneratePlacementsAndDistance) {
  const std::uint64_t seed = test::test_seed(6802);
  std::mt19937_64 rng(seed);
  Tally t;
  int touching = 0;
  for (std::size_t n : {5, 8, 13}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.7);
    std::optional<FixedDistanceStructure> S;
    std::optional<CagingSolver> solver;
    try {
      S.emplace(P, d);
      solver.emplace(P, d);
    } catch (const InputError&) {
      continue;
    }
    const three_finger::PlacementDecider gd(P, gdelta_options());
    const auto& v = P.vertices();
    // base finger a on a vertex, b = a + d u outside
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t di = 0; di < directions().size(); ++di) {
        const Point2 a = v[i], b = offset(a, d, di);
        if (!S->at_distance(a, b)) continue;  // rounded: not at distance d exactly, skip
        if (P.locate(b) != 1) continue;
        // c: every other vertex (on ∂P), and a point pushed out from it
        for (std::size_t k = 0; k < v.size(); k += 2) {
          if (k == i) continue;
          check_one(P, *S, *solver, &gd, a, b, v[k], Exact(d), t, "vertex base, c on a vertex");
          ++touching;
        }
      }
    // c on an edge (midpoint, exact in doubles when representable)
    if (const auto B = random_base(P, d, rng)) {
      for (std::size_t k = 0; k < v.size(); ++k) {
        const Point2 m{0.5 * (v[k].x + v[(k + 1) % v.size()].x), 0.5 * (v[k].y + v[(k + 1) % v.size()].y)};
        check_one(P, *S, *solver, &gd, B->a, B->b, m, Exact(d), t, "c on an edge");
      }
      // |ab| != d by one ulp: not applicable
      const Point2 b2{std::nextafter(B->b.x, 1e300), B->b.y};
      if (P.locate(b2) == 1) {
        const auto c = third_above(P, *B, 0.5, 0.01);
        if (c && !S->at_distance(*c, B->a) && !S->at_distance(*c, b2))
          EXPECT_EQ(S->query(B->a, b2, *c).verdict, FixedDistanceVerdict::not_applicable);
      }
      // a finger inside P: bad_finger
      const Point2 inside{(v[0].x + v[1].x + v[2].x) / 3, (v[0].y + v[1].y + v[2].y) / 3};
      EXPECT_THROW(
          {
            try {
              S->query(B->a, B->b, inside);
            } catch (const InputError& e) {
              EXPECT_EQ(e.code(), InputErrorCode::bad_finger);
              throw;
            }
          },
          InputError);
    }
  }
  std::cout << "[fixed distance degenerate] seed " << seed << ": " << t.placements << " placements ("
            << touching << " with touching fingers), caging " << t.caging << ", not applicable "
            << t.not_applicable << ", G_δ compared " << t.gdelta << "\n";
  EXPECT_GT(t.placements, 20);
}

// The same placements with the filters and the interval walk switched off (every query runs
// the exact walk): equal verdicts, so the fast stages are checked against the exact one inside
// the structure too.
TEST(FixedDistance, FiltersOffEqualsFiltersOn) {
  const std::uint64_t seed = test::test_seed(6804);
  std::mt19937_64 rng(seed);
  int compared = 0, caging = 0;
  for (std::size_t n : {5, 9, 20}) {
    const Polygon P = test::random_convex_polygon(rng, n);
    const double d = pick_distance(P, 0.5);
    std::optional<FixedDistanceStructure> fast, slow;
    std::optional<CagingSolver> solver;
    try {
      fast.emplace(P, d);
      solver.emplace(P, d);
      FixedDistanceOptions off;
      off.filters = false;
      slow.emplace(P, d, off);
    } catch (const InputError&) {
      continue;
    }
    for (int k = 0; k < 6; ++k) {
      const auto B = random_base(P, d, rng);
      if (!B) continue;
      const double frac = 0.2 + 0.6 * std::uniform_real_distribution<double>(0, 1)(rng);
      std::vector<double> hs{0.001, 0.01, 0.05, 0.2};
      if (const auto hb = boundary_heights(P, *solver, *B, frac, Exact(d), 1e-7))
        hs = {0.3 * hb->first, 0.9 * hb->first, hb->first, hb->second, 1.1 * hb->second + 1e-6};
      for (double h : hs) {
        const auto c = third_above(P, *B, frac, h);
        if (!c || P.locate(*c) < 0) continue;
        const auto a = fast->query(B->a, B->b, *c), b = slow->query(B->a, B->b, *c);
        EXPECT_TRUE(b.exact || b.verdict == FixedDistanceVerdict::not_applicable) << b.method;
        if (a.verdict == FixedDistanceVerdict::not_applicable || b.verdict == FixedDistanceVerdict::not_applicable) continue;
        ++compared;
        caging += a.verdict == FixedDistanceVerdict::caging;
        EXPECT_EQ(a.verdict, b.verdict) << "seed " << seed << " n " << n << ": " << a.method << " vs " << b.method;
      }
    }
    EXPECT_EQ(slow->stats().filtered + slow->stats().walked, 0u);
  }
  std::cout << "[fixed distance filters off] seed " << seed << ": " << compared << " compared, " << caging << " caging\n";
  EXPECT_GT(compared, 30);
}

// Decisive verdicts of the certifying search agree (a few placements).
TEST(FixedDistance, AgreesWithCertifierWhereDecisive) {
  const std::uint64_t seed = test::test_seed(6803);
  std::mt19937_64 rng(seed);
  const Polygon P = test::random_convex_polygon(rng, 6);
  const double d = pick_distance(P, 0.65);
  const FixedDistanceStructure S(P, d);
  const CagingSolver solver(P, d);
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_levels = 8;
  so.max_cells = 600'000;
  int decisive = 0, caging = 0;
  for (int k = 0; k < 10; ++k) {
    const auto B = random_base(P, d, rng);
    if (!B) continue;
    const auto hb = boundary_heights(P, solver, *B, 0.5, Exact(d), 1e-6);
    std::vector<double> hs{0.4};
    if (hb) hs = {0.5 * hb->first, hb->second * 3 + 0.01};
    for (double h : hs) {
      const auto c = third_above(P, *B, 0.5, h);
      if (!c || P.locate(*c) != 1) continue;
      const auto a = S.query(B->a, B->b, *c);
      if (a.verdict == FixedDistanceVerdict::not_applicable) continue;
      const auto r = certify::certify_cage(P, {B->a, B->b, *c}, 0.0, so);
      if (r.verdict == certify::CageVerdict::unknown) continue;
      ++decisive;
      caging += a.verdict == FixedDistanceVerdict::caging;
      EXPECT_EQ(r.verdict == certify::CageVerdict::caging, a.verdict == FixedDistanceVerdict::caging)
          << "seed " << seed << " certifier: " << r.reason << "; structure: " << a.method;
    }
  }
  std::cout << "[fixed distance certifier] seed " << seed << ": " << decisive << " decisive, " << caging
            << " caging\n";
  EXPECT_GT(decisive, 2);
}

// save/load round trip and rejected files.
TEST(FixedDistance, FileRoundTripAndValidation) {
  const Polygon P = hexagon();
  const FixedDistanceStructure S(P, 1.75);
  std::stringstream ss;
  S.save(ss);
  const std::string text = ss.str();
  {
    std::istringstream in(text);
    const auto L = FixedDistanceStructure::load(in, P);
    EXPECT_EQ(L.event_count(), S.event_count());
    EXPECT_EQ(L.interval_count(), S.interval_count());
    EXPECT_EQ(L.distance(), 1.75);
    const Point2 a{-0.875, -0.125}, b{0.875, -0.125};
    for (double y : {0.75, 0.8, 1.2}) EXPECT_EQ(L.query(a, b, {0, y}).verdict, S.query(a, b, {0, y}).verdict);
  }
  const nlohmann::json j = nlohmann::json::parse(text);
  auto rejects = [&](const std::string& bad, const std::string& what, const Polygon& poly) {
    std::istringstream in(bad);
    try {
      FixedDistanceStructure::load(in, poly);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_TRUE(e.code() == InputErrorCode::parse_error || e.code() == InputErrorCode::bad_parameter) << what;
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  };
  rejects(text.substr(0, text.size() / 2), "truncated", P);
  rejects("[]", "not an object", P);
  auto mutate = [&](auto&& f, const std::string& what) {
    nlohmann::json k = j;
    f(k);
    rejects(k.dump(), what, P);
  };
  mutate([](nlohmann::json& k) { k["format"] = "something-else"; }, "format");
  mutate([](nlohmann::json& k) { k["version"] = 3; }, "version");
  mutate([](nlohmann::json& k) { k.erase("version"); }, "no version");
  mutate([](nlohmann::json& k) { k["d"] = 1.5; }, "d vs d_exact");
  mutate([](nlohmann::json& k) { k["d"] = 1.5; k["d_exact"] = "3/2"; }, "other d");
  mutate([](nlohmann::json& k) { k["polygon"][2][0] = 0.0; }, "polygon vertex");
  mutate([](nlohmann::json& k) { k["polygon"].erase(0); }, "polygon size");
  mutate([](nlohmann::json& k) { std::swap(k["events"][0], k["events"][1]); }, "unsorted events");
  mutate([](nlohmann::json& k) { k["intervals"][0]["e1"] = 99; }, "edge index out of range");
  mutate([](nlohmann::json& k) { k["intervals"][0]["e1"] = (k["intervals"][0]["e1"].get<int>() + 1) % 6; }, "e1 changed");
  mutate([](nlohmann::json& k) { k["intervals"].erase(0); }, "size mismatch");
  mutate([](nlohmann::json& k) { k["events"][3]["exact"] = "t = 0"; }, "event changed");
  // a different polygon given with the file
  rejects(text, "other polygon", test::random_convex_polygon(*std::make_unique<std::mt19937_64>(5), 6));
}

// Non-convex polygons are refused.
TEST(FixedDistance, RefusesNonConvex) {
  const Polygon P = Polygon::from_vertices({{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}});
  EXPECT_THROW(FixedDistanceStructure(P, 1.0), InputError);
}

// CLI: preprocess, then query --structure equals plain query line by line.
TEST(FixedDistanceCli, PreprocessAndQueryStructure) {
  const std::string poly = std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json";
  const std::string file = test::temp_file("", ".cks.json");
  auto r = test::run_cli({"preprocess", poly, "--distance", "1.75", "-o", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("events: "), std::string::npos);
  EXPECT_NE(r.out.find("build time: "), std::string::npos);
  EXPECT_NE(r.out.find("file size: "), std::string::npos);
  // lines: caging and not caging at |ab| = d, a 3-4-5 base (1.75 * (0.6, 0.8) = (1.05, 1.4)),
  // a line at another distance, a two-finger line, an invalid line, a comment
  const std::string lines =
      "# comment\n"
      "-0.875 -0.125 0.875 -0.125 0 0.75\n"
      "-0.875 -0.125 0.875 -0.125 0 1.2\n"
      "-0.875 -0.125 0.875 -0.125 5 5\n"
      "-0.8 -0.125 0.8 -0.125 0 0.75\n"
      "-0.5 -0.75 0.55 0.65 -0.7 0.5\n"
      "0 0.75 -0.875 -0.125 0.875 -0.125\n"
      "-2 0 2 0\n"
      "0 0 1 1 2 2\n";
  const auto plain = test::run_cli({"query", poly}, lines);
  const auto with = test::run_cli({"query", poly, "--structure", file}, lines);
  EXPECT_EQ(plain.exit_code, 2);  // the invalid line
  EXPECT_EQ(with.exit_code, plain.exit_code);
  EXPECT_EQ(with.out, plain.out);
  const auto js = test::run_cli({"query", poly, "--structure", file, "--json"}, lines);
  std::istringstream in(js.out);
  std::string line;
  std::vector<nlohmann::json> rows;
  while (std::getline(in, line)) rows.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0]["method"], "structure");
  EXPECT_EQ(rows[2]["method"], "structure");
  EXPECT_NE(rows[3]["method"], "structure");  // |ab| = 1.6: the direct path
  EXPECT_EQ(rows[5]["method"], "structure");  // base pair (b, c)
  EXPECT_EQ(rows[7]["verdict"], "invalid");
  // `cagekit check` (certifying search) where it is decisive
  {
    const std::string three =
        "-0.875 -0.125 0.875 -0.125 0 0.75\n-0.875 -0.125 0.875 -0.125 0 1.2\n-0.875 -0.125 0.875 -0.125 5 5\n";
    const auto chk = test::run_cli({"check", poly}, three);
    const auto st = test::run_cli({"query", poly, "--structure", file}, three);
    std::istringstream ci(chk.out), si(st.out);
    std::string cl, sl;
    int decisive = 0;
    while (std::getline(ci, cl) && std::getline(si, sl)) {
      if (cl == "unknown") continue;
      ++decisive;
      EXPECT_EQ(cl, sl);
    }
    EXPECT_GE(decisive, 2) << chk.out << chk.err;
  }
  // a non-convex polygon with --structure, a bad file, a file for another polygon: exit 2
  const std::string nonconvex = test::temp_file(R"({"vertices": [[0,0],[4,0],[4,4],[2,1],[0,4]]})");
  r = test::run_cli({"query", nonconvex, "--structure", file}, lines);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not convex"), std::string::npos) << r.err;
  r = test::run_cli({"preprocess", nonconvex, "--distance", "1", "-o", test::temp_file("")});
  EXPECT_EQ(r.exit_code, 2);
  const std::string broken = test::temp_file(R"({"format": "cagekit-fixed-distance", "version": 7})");
  r = test::run_cli({"query", poly, "--structure", broken}, lines);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("version"), std::string::npos) << r.err;
  const std::string square = test::temp_file(R"({"vertices": [[0,0],[3,0],[3.5,2],[0,3]]})");
  r = test::run_cli({"query", square, "--structure", file}, lines);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
}
