// SPDX-License-Identifier: GPL-3.0-or-later
// The exact convex caging set (convex/caging_curve.hpp) against the theorems of thesis
// chapter 6 and against the certifying search (certify_cage) and three_finger::PlacementDecider
// on random convex polygons: only decisive certifier verdicts count; a disagreement is a bug.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <iostream>
#include <random>

#include "convex_test_util.hpp"
#include "cagekit/certify/escape_search.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/translation.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

certify::SearchOptions quick() {
  certify::SearchOptions o;
  o.max_levels = 7;
  o.max_cells = 400'000;
  o.time_limit_seconds = 0.5;
  return o;
}

using cagekit::convex::test_util::mid_distance;

// The fingers of a canonical arrangement taken to P's frame (rounded; base fingers pushed
// 1e-9 off their edges, far below any resolution the certifier could call a cage).
bool body_fingers(const Polygon& P, const CanonicalPlacement& cp, const Exact& d, const ExactPoint2& c,
                  std::vector<Point2>& f) {
  const Exact co = cp.placement.cos, si = cp.placement.sin;
  auto body = [&](const Exact& x, const Exact& y) {
    const Exact dx = x - cp.placement.translation.x, dy = y - cp.placement.translation.y;
    return Point2{to_double(Exact(co * dx + si * dy)), to_double(Exact(-si * dx + co * dy))};
  };
  f = {body(0, 0), body(d, 0), body(c.x, c.y)};
  for (int i = 0; i < 2; ++i) {
    const Feature e = i == 0 ? cp.touched1 : cp.touched2;
    if (e.kind != Feature::Kind::edge) return false;
    const Point2 a = P.edge_source(e.index), b = P.edge_target(e.index);
    const double ux = b.x - a.x, uy = b.y - a.y, len = std::hypot(ux, uy);
    f[i].x += 1e-9 * uy / len;
    f[i].y -= 1e-9 * ux / len;
  }
  for (const auto& p : f)
    if (P.locate(p) != 1) return false;
  return true;
}

using cagekit::convex::test_util::pick_orientation;



// Exact h(x) by bisection of the exact membership at rational x (test helper).
struct Column {
  Exact x, bottom, top;
  bool empty = true;
};
Column column(const CagingSolver& s, const CanonicalPlacement& cp, double xd, int steps) {
  Column col;
  col.x = Exact(xd);
  std::optional<Exact> best;
  const auto& w = cp.vertices;
  for (std::size_t j = 0; j < w.size(); ++j) {
    const auto& a = w[j];
    const auto& b = w[(j + 1) % w.size()];
    if (a.x == b.x || col.x < std::min(a.x, b.x) || col.x > std::max(a.x, b.x)) continue;
    const Exact y = a.y + (b.y - a.y) * (col.x - a.x) / (b.x - a.x);
    if (!best || y > *best) best = y;
  }
  col.bottom = col.top = best.value_or(Exact(0));
  Exact lo = col.bottom + Exact(1e-7), hi = col.bottom + Exact(10.0);
  if (s.decide_canonical(cp.orientation, {col.x, lo}).verdict != CageVerdict::caging) return col;
  col.empty = false;
  for (int k = 0; k < steps; ++k) {
    Exact mid(0.5 * (lo.get_d() + hi.get_d()));
    if (!(lo < mid && mid < hi)) mid = (lo + hi) / 2;
    (s.decide_canonical(cp.orientation, {col.x, mid}).verdict == CageVerdict::caging ? lo : hi) = mid;
  }
  col.top = lo;
  return col;
}

}  // namespace

// Theorems 6.2.8-6.2.11 and Lemma 6.2.10 on the exact membership, and its verdicts against the
// certifying search, on random convex polygons, third fingers on both sides of K near and far.
TEST(ConvexCagingCurve, AgreesWithCertifierAndTheorems) {
  const std::uint64_t seed = test::test_seed(20261214);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int exact_caging = 0, exact_non = 0, decisive = 0, agree = 0, unknown = 0, columns_nonempty = 0, n_cert_caging = 0;
  int polygons = 0;
  const auto t_start = std::chrono::steady_clock::now();
  for (int trial = 0; trial < 60 && polygons < 10; ++trial) {
    const Polygon P = test::random_convex_polygon(rng, 5 + trial % 4);
    const double d = mid_distance(P, 0.3 + 0.4 * u(rng));
    std::optional<CagingSolver> s;
    try {
      s.emplace(P, d);
      if (!s->skipped().empty()) continue;
    } catch (const InputError&) {
      continue;  // general-position violation (documented unsupported)
    }
    Orientation o;
    if (!pick_orientation(*s, rng, o)) continue;
    const auto cp = canonical_placement(P, Exact(d), o);
    ASSERT_TRUE(cp);
    ++polygons;
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    double xmin = 1e300, xmax = -1e300;
    for (const auto& v : cp->vertices) xmin = std::min(xmin, to_double(v.x)), xmax = std::max(xmax, to_double(v.x));
    std::vector<std::pair<ExactPoint2, CageVerdict>> probes;
    // columns: where a coarse traced C(alpha) is non-empty, plus random ones
    std::vector<double> xs;
    {
      CagingCurveOptions co;
      co.columns = 20;
      co.bisection_steps = 4;
      for (const auto& col : s->caging_set(cp->placement, co).columns)
        if (col.top > col.bottom && xs.size() < 5) xs.push_back(col.x);
    }
    while (xs.size() < 7) xs.push_back(xmin + (xmax - xmin) * (0.05 + 0.9 * u(rng)));
    for (const double xd : xs) {
      const Column col = column(*s, *cp, xd, 18);
      const double b = to_double(col.bottom), t = to_double(col.top);
      if (!col.empty) {
        ++columns_nonempty;
        const double h = t - b;
        // Lemma 6.2.8 (above the upper base line) and 6.2.9 (vertically above P)
        EXPECT_GE(col.top, cp->upper_base_y) << "Lemma 6.2.8";
        EXPECT_TRUE(vertically_above(P, cp->placement, {col.x, col.top})) << "Lemma 6.2.9";
        // Lemma 6.2.10: squeezing keeps the cage (exact)
        for (double f : {0.25, 0.5, 0.75})
          EXPECT_EQ(s->decide_canonical(o, {col.x, Exact(b + f * h)}).verdict, CageVerdict::caging) << "Lemma 6.2.10";
        // Lemma 7.3.1: C(alpha) ⊂ X[alpha]
        EXPECT_TRUE(blocks_translation(P, cp->placement, Exact(d), {col.x, Exact(b + 0.5 * h)}));
        for (double f : {0.3, 0.85}) probes.push_back({{col.x, Exact(b + f * h)}, CageVerdict::caging});
        for (double f : {1.15, 2.5}) probes.push_back({{col.x, Exact(b + f * h)}, CageVerdict::non_caging});
      } else {
        for (double f : {0.01, 0.2}) probes.push_back({{col.x, Exact(b + f * (xmax - xmin))}, CageVerdict::non_caging});
      }
    }
    for (auto& [c, expected] : probes) {
      const CanonicalDecision dec = s->decide_canonical(o, c);
      if (dec.verdict == CageVerdict::boundary) continue;
      // the probes were placed by bisection of the same exact membership: consistency
      EXPECT_EQ(dec.verdict, expected);
      (dec.verdict == CageVerdict::caging ? exact_caging : exact_non)++;
      std::vector<Point2> f;
      if (!body_fingers(P, *cp, Exact(d), c, f)) continue;
      const auto r = certify::certify_cage(P, f, 0.0, quick());
      if (r.verdict == certify::CageVerdict::unknown) {
        ++unknown;
        continue;
      }
      ++decisive;
      const bool cert_caging = r.verdict == certify::CageVerdict::caging;
      if (cert_caging == (dec.verdict == CageVerdict::caging)) ++agree;
      if (cert_caging && dec.verdict == CageVerdict::caging) ++n_cert_caging;
      EXPECT_EQ(cert_caging, dec.verdict == CageVerdict::caging)
          << "exact " << to_string(dec.verdict) << " (" << dec.reason << ") vs certifier " << r.reason
          << " at c = (" << to_double(c.x) << ", " << to_double(c.y) << ")";
    }
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::cout << "[convex caging set] seed " << seed << ": " << polygons << " polygons, " << columns_nonempty
            << " non-empty columns; exact caging " << exact_caging << ", non-caging " << exact_non
            << "; certifier decisive " << decisive << " (agree " << agree << ", of them caging " << n_cert_caging << "), unknown " << unknown << "; "
            << sec << " s\n";
  EXPECT_GE(polygons, 3);
  EXPECT_GT(exact_caging, 0);
  EXPECT_GT(decisive, 10);
  EXPECT_GT(n_cert_caging, 0) << "no caging verdict confirmed by the certifier";
}

// Theorem 6.3.4 (C(q) ⊂ C(q')) with q = P[alpha] lifted off the base fingers, and the verdicts
// at q against the certifier and three_finger::PlacementDecider.
TEST(ConvexCagingCurve, NonCanonicalPlacementsAndPlacementDecider) {
  const std::uint64_t seed = test::test_seed(6304);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  three_finger::PlacementOptions po;
  po.time_limit_seconds = 0.5;
  po.max_levels = 7;
  po.max_cells = 400'000;
  int checked = 0, subset_ok = 0, decider_decisive = 0, cert_decisive = 0, polygons = 0;
  for (int trial = 0; trial < 30 && polygons < 4; ++trial) {
    const Polygon P = test::random_convex_polygon(rng, 5 + trial % 3);
    const double d = mid_distance(P, 0.3 + 0.4 * u(rng));
    std::optional<CagingSolver> s;
    try {
      s.emplace(P, d);
      if (!s->skipped().empty()) continue;
    } catch (const InputError&) {
      continue;
    }
    Orientation o;
    if (!pick_orientation(*s, rng, o)) continue;
    const auto cp = canonical_placement(P, Exact(d), o);
    ASSERT_TRUE(cp);
    ++polygons;
    const three_finger::PlacementDecider decider(P, po);
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    double xmin = 1e300, xmax = -1e300;
    for (const auto& v : cp->vertices) xmin = std::min(xmin, to_double(v.x)), xmax = std::max(xmax, to_double(v.x));
    for (int k = 0; k < 6; ++k) {
      const Column col = column(*s, *cp, xmin + (xmax - xmin) * (0.05 + 0.9 * u(rng)), 14);
      const double b = to_double(col.bottom), h = to_double(col.top) - b;
      // q: P[alpha] translated up by a small amount (the base fingers stay outside)
      ExactPlacement q = cp->placement;
      const Exact lift(0.02 * (xmax - xmin) * u(rng));
      q.translation.y += lift;
      for (double f : {0.5, 1.5}) {
        const double yy = col.empty ? b + 0.05 * (xmax - xmin) * f : b + f * h;
        const ExactPoint2 c{col.x, Exact(yy) + lift};
        // c must be outside P[q]
        CanonicalDecision dq;
        try {
          dq = s->decide(q, c);
        } catch (const InputError& e) {
          // lifting P pushes a base finger inside when it touches an edge of the upper-left or
          // upper-right chain (the widest chord is then low): not a valid placement
          EXPECT_EQ(e.code(), InputErrorCode::bad_finger);
          continue;
        }
        if (dq.verdict == CageVerdict::boundary) continue;
        ++checked;
        // Theorem 6.3.4: C(q) ⊂ C(q')
        if (dq.verdict == CageVerdict::caging) {
          EXPECT_EQ(s->decide_canonical(o, c).verdict, CageVerdict::caging) << "Theorem 6.3.4";
          ++subset_ok;
        }
        // to P's frame
        const Exact co = q.cos, si = q.sin;
        auto body = [&](const Exact& x, const Exact& y) {
          const Exact dx = x - q.translation.x, dy = y - q.translation.y;
          return Point2{to_double(Exact(co * dx + si * dy)), to_double(Exact(-si * dx + co * dy))};
        };
        const Point2 a = body(0, 0), bb = body(Exact(d), 0), cc = body(c.x, c.y);
        if (P.locate(a) != 1 || P.locate(bb) != 1 || P.locate(cc) != 1) continue;
        const auto r = certify::certify_cage(P, {a, bb, cc}, 0.0, quick());
        if (r.verdict != certify::CageVerdict::unknown) {
          ++cert_decisive;
          EXPECT_EQ(r.verdict == certify::CageVerdict::caging, dq.verdict == CageVerdict::caging)
              << "certifier: " << r.reason << "; exact: " << dq.reason;
        }
        if (k % 2 == 0) {
          const auto pd = decider.decide(a, bb, cc);
          if (pd.verdict != three_finger::PlacementVerdict::undecided) {
            ++decider_decisive;
            EXPECT_EQ(pd.verdict == three_finger::PlacementVerdict::caging, dq.verdict == CageVerdict::caging)
                << "PlacementDecider (" << pd.method << ") vs exact (" << dq.reason << ")";
          }
        }
      }
    }
  }
  std::cout << "[convex non-canonical] seed " << seed << ": " << polygons << " polygons, " << checked
            << " placements, caging (then also at q') " << subset_ok << ", certifier decisive " << cert_decisive
            << ", PlacementDecider decisive " << decider_decisive << "\n";
  EXPECT_GT(cert_decisive, 5);
}

// caging_set(P, a, b) in P's own frame: x-monotone columns, a rational |b - a| (3-4-5) frame,
// and the documented unsupported cases.
TEST(ConvexCagingCurve, CagingSetFramesAndErrors) {
  const Polygon P = read_polygon(std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json");
  // Base fingers on the horizontal line y = -0.125, just outside P (the chord there is shorter
  // than d = 1.75 and the widest chord is above it).
  const Point2 a{-0.875, -0.125}, b{0.875, -0.125};
  ASSERT_EQ(P.locate(a), 1);
  ASSERT_EQ(P.locate(b), 1);
  CagingCurveOptions opt;
  opt.columns = 24;
  opt.bisection_steps = 14;
  const ConvexCagingSet ab = caging_set(P, a, b, opt);
  const ConvexCagingSet ba = caging_set(P, b, a, opt);
  EXPECT_FALSE(ab.swapped);
  EXPECT_TRUE(ba.swapped);  // P lies below the line from b to a: the fingers are renamed (6.1)
  EXPECT_FALSE(ab.canonical);
  ASSERT_FALSE(ab.columns.empty());
  for (std::size_t i = 1; i < ab.columns.size(); ++i) EXPECT_LT(ab.columns[i - 1].x, ab.columns[i].x);  // Thm 6.2.11
  EXPECT_GT(ab.area, 0);
  EXPECT_NEAR(ab.area, ba.area, 1e-9 + 0.02 * ab.area);  // renaming the base fingers is a symmetry
  // regions are returned in P's frame: the traced K lies outside P
  for (const auto& cu : ab.curve)
    for (const auto& p : cu) EXPECT_GE(P.locate(p), 0);
  // the exact verdicts agree with the traced set: a point halfway up a non-empty column cages
  const CagingSolver solver(P, 1.75, opt);
  for (const auto& col : ab.columns) {
    if (!(col.top > col.bottom)) continue;
    const ExactPoint2 c{Exact(col.x), Exact(0.5 * (col.top + col.bottom))};
    EXPECT_EQ(solver.decide(ab.placement, c).verdict, CageVerdict::caging);
    EXPECT_EQ(solver.decide(ab.placement, {c.x, Exact(col.top + 0.5)}).verdict, CageVerdict::non_caging);
  }
  // a rotated base with |b - a| = 1.25 rational (3-4-5 direction) is supported
  EXPECT_NO_THROW(caging_set(P, {0.25, -1.0}, {1.0, 0.0}, opt));
  // |b - a| irrational: unsupported (no rational rotation to the thesis frame)
  try {
    caging_set(P, {-0.875, -0.125}, {0.875, -0.1}, opt);
    ADD_FAILURE() << "expected unsupported";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), InputErrorCode::unsupported);
  }
}


// `cagekit canonical --at ALPHA --caging-set --caging-svg F --third X Y`
TEST(ConvexCagingCurve, Cli) {
  const std::string poly = std::string(CAGEKIT_SOURCE_DIR) + "/docs/examples/convex-hexagon.json";
  const std::string svg = test::temp_file("", ".svg");
  const auto r = test::run_cli({"canonical", poly, "--distance", "1.75", "--at", "0.05", "--caging-set", "--columns",
                                "24", "--caging-svg", svg, "--third", "0.9", "0.9", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("caging_set"));
  EXPECT_GT(j["caging_set"]["area"].get<double>(), 0);
  EXPECT_EQ(j["caging_set"]["columns"].get<int>(), 24);
  EXPECT_FALSE(j["caging_set"]["pieces"].empty());
  EXPECT_EQ(j["placement"]["third"]["caging"], "caging");
  std::ifstream in(svg);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("K(alpha)"), std::string::npos);
  // --caging-set without --at is a usage error (exit 2)
  const auto bad = test::run_cli({"canonical", poly, "--distance", "1.75", "--caging-set"});
  EXPECT_EQ(bad.exit_code, 2);
}
