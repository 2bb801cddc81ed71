// SPDX-License-Identifier: GPL-3.0-or-later
// The exact caging curve K(α) of a convex polygon (CagingSolver::exact_caging_curve,
// docs/convex.md "Exact caging curve") against the traced K (every break point inside the
// traced brackets), against exact membership decisions just above / below every piece, and
// against the general three-finger caging set of chapter 5 on small convex polygons.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "convex_test_util.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/caging_set.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

Polygon hexagon() {
  return Polygon::from_vertices({{0.995, 0.0799}, {0.3624, 0.7456}, {-0.4161, 0.7274}, {-0.99, 0.1129},
                  {-0.5748, -0.6546}, {0.4685, -0.7068}});
}

[[maybe_unused]] void dump(const ExactCagingCurve& k) {
  for (std::size_t i = 0; i < k.pieces.size(); ++i) {
    std::cerr << "break " << k.breaks[i].x.approx << " (" << k.breaks[i].how << ", exact " << k.breaks[i].exact << ")\n";
    std::cerr << "  piece " << k.pieces[i].kind << " [" << k.pieces[i].features << "] wall: " << k.pieces[i].wall << "\n";
  }
  std::cerr << "break " << k.breaks.back().x.approx << "\n";
  std::cerr << "columns " << k.column_walks << " area " << k.area << "\n";
}


using cagekit::convex::test_util::mid_distance;

using cagekit::convex::test_util::pick_orientation;

struct Scene {
  Polygon P;
  double d;
  Orientation o;
};

// The hexagon of docs/examples and random convex polygons (seed logged by test_seed).
std::vector<Scene> scenes(std::size_t random_count) {
  std::vector<Scene> out{{hexagon(), 1.75, Orientation::from_alpha(0.05)}};
  std::mt19937_64 rng(test::test_seed(20261220));
  for (std::size_t i = 0; out.size() < random_count + 1 && i < 4 * random_count; ++i) {
    const Polygon P = test::random_convex_polygon(rng, 5 + i % 4);
    const double d = mid_distance(P, 0.3 + 0.4 * static_cast<double>(i % 3) / 2);
    try {
      CagingSolver s(P, d);
      Orientation o;
      if (!pick_orientation(s, rng, o)) continue;
      out.push_back({P, d, o});
    } catch (const InputError&) {
    }
  }
  return out;
}

// A rational strictly between two breaks (inside the piece).
Exact inside(const ExactBreak& a, const ExactBreak& b) { return (a.x.hi + b.x.lo) / 2; }

}  // namespace

// K(x) of the exact curve inside the traced bracket at every traced column, and the traced
// empty columns empty; breaks increasing with disjoint enclosures.
TEST(ExactCurve, AgreesWithTracedCurve) {
  std::size_t columns = 0, nonempty = 0, pieces = 0, exact_breaks = 0, unsupported = 0, curves = 0;
  for (const auto& sc : scenes(6)) {
    const CagingSolver s(sc.P, sc.d);
    ExactCagingCurve k;
    try {
      k = s.exact_caging_curve(sc.o);
    } catch (const InputError& e) {
      std::cerr << "[exact K] skipped (" << e.what() << ")\n";
      ++unsupported;
      continue;
    }
    ++curves;
    ASSERT_EQ(k.breaks.size(), k.pieces.size() + 1);
    for (std::size_t i = 0; i + 1 < k.breaks.size(); ++i) {
      EXPECT_LE(k.breaks[i].x.hi, k.breaks[i + 1].x.lo) << i;
      exact_breaks += k.breaks[i].exact;
    }
    pieces += k.pieces.size();
    CagingCurveOptions opt;
    opt.columns = 24;
    opt.bisection_steps = 24;
    const auto cp = canonical_placement(sc.P, Exact(sc.d), sc.o);
    const auto tr = s.caging_set(cp->placement, opt);
    double span = 0;
    for (const auto& v : tr.polygon) span = std::max({span, std::fabs(v.x), std::fabs(v.y)});
    for (const auto& col : tr.columns) {
      const auto top = s.column_top(sc.o, Exact(col.x), Exact(1e-15));
      ++columns;
      if (col.top <= col.bottom) {
        EXPECT_TRUE(top.empty) << "x = " << col.x << " exact K " << top.key << " at " << top.y_lo.get_d();
        continue;
      }
      ++nonempty;
      EXPECT_FALSE(top.empty) << "x = " << col.x;
      // traced: col.top caging, col.top + 4 * span * 2^-24 (plus rounding) not caging
      const double tol = std::ldexp(8 * span, -24) + 1e-12;
      EXPECT_GE(top.y_hi.get_d(), col.top - 1e-12) << "x = " << col.x << " " << top.key;
      EXPECT_LE(top.y_lo.get_d(), col.top + tol) << "x = " << col.x << " " << top.key;
    }
  }
  std::cout << "[exact K vs traced] curves " << curves << " (unsupported " << unsupported << "), pieces " << pieces
            << ", exact breaks " << exact_breaks << ", traced columns " << columns << " (non-empty " << nonempty
            << ")\n";
  EXPECT_GE(curves, 4u);
  EXPECT_GT(nonempty, 10u);
}

// Each piece is what the exact column says at an interior rational x, and membership decisions
// just below K are caging, just above not caging (empty pieces: just above ∂P not caging).
TEST(ExactCurve, MembershipAboveAndBelowEveryPiece) {
  std::size_t checked = 0, below_caging = 0, above_non = 0;
  for (const auto& sc : scenes(6)) {
    const CagingSolver s(sc.P, sc.d);
    ExactCagingCurve k;
    try {
      k = s.exact_caging_curve(sc.o);
    } catch (const InputError&) {
      continue;
    }
    for (std::size_t i = 0; i < k.pieces.size(); ++i) {
      if (!k.breaks[i].exact || !k.breaks[i + 1].exact) continue;
      const Exact x = inside(k.breaks[i], k.breaks[i + 1]);
      const auto top = s.column_top(sc.o, x, Exact(1e-18));
      EXPECT_EQ(top.kind, k.pieces[i].kind) << "piece " << i << " x = " << x.get_d();
      const Exact delta(1e-9);
      ++checked;
      const auto above = s.decide_canonical(sc.o, ExactPoint2{x, Exact(top.y_hi + delta)});
      EXPECT_EQ(above.verdict, CageVerdict::non_caging) << "piece " << i << " " << k.pieces[i].kind << " x = " << x.get_d();
      above_non += above.verdict == CageVerdict::non_caging;
      if (top.empty) continue;
      const Exact y = top.y_lo - delta;
      const auto below = s.decide_canonical(sc.o, ExactPoint2{x, y});
      if (below.reason.find("inside") != std::string::npos) continue;  // a sliver thinner than delta
      EXPECT_EQ(below.verdict, CageVerdict::caging) << "piece " << i << " " << k.pieces[i].kind << " x = " << x.get_d() << " " << below.reason;
      below_caging += below.verdict == CageVerdict::caging;
    }
  }
  std::cout << "[exact K membership] pieces checked " << checked << ", above non-caging " << above_non
            << ", below caging " << below_caging << "\n";
  EXPECT_GT(checked, 10u);
  EXPECT_GT(below_caging, 3u);
}

namespace {
double dyadic(double x) { return std::ldexp(std::floor(std::ldexp(x, 20)), -20); }
}  // namespace

// The general caging set of chapter 5 (exact arrangement, one exact label per face): every
// labelled face's interior points agree with the exact K of the canonical placement (Theorem
// 6.3.4: c ∈ C(q) iff (q, c) vertically encloses P[q] and c lies below K(q')).
TEST(ExactCurve, AgreesWithGeneralCagingSet) {
  std::mt19937_64 rng(test::test_seed(5312));
  std::size_t compared = 0, caging = 0, scenes_done = 0;
  for (int trial = 0; trial < 8 && scenes_done < 1; ++trial) {
    const Polygon P = test::random_convex_polygon(rng, 5);
    double ymin = 1e300, ymax = -1e300;
    for (const auto& v : P.vertices()) ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    const double y0 = dyadic(ymin + 0.15 * (ymax - ymin));
    double xl = 1e300, xr = -1e300;
    const auto& V = P.vertices();
    for (std::size_t i = 0; i < V.size(); ++i) {
      const Point2 s0 = V[i], t0 = V[(i + 1) % V.size()];
      if ((s0.y - y0) * (t0.y - y0) > 0 || s0.y == t0.y) continue;
      const double x = s0.x + (y0 - s0.y) / (t0.y - s0.y) * (t0.x - s0.x);
      xl = std::min(xl, x), xr = std::max(xr, x);
    }
    const Point2 a{dyadic(xl) - std::ldexp(1.0, -18), y0}, b{dyadic(xr) + std::ldexp(1.0, -18), y0};
    if (P.locate(a) < 0 || P.locate(b) < 0) continue;
    std::optional<CagingSolver> s;
    try {
      s.emplace(P, b.x - a.x);
    } catch (const InputError&) {
      continue;
    }
    ExactPlacement q;
    q.translation = ExactPoint2{Exact(-a.x), Exact(-a.y)};
    const Orientation o = Orientation::from_t(Exact(0));
    const auto iv = s->space().interval_of(o);
    if (!iv || !s->space().intervals()[*iv].defined) continue;
    ExactCagingCurve k;
    three_finger::CagingSet g;
    try {
      k = s->exact_caging_curve(q);
      g = three_finger::caging_set(P, a, b);
    } catch (const InputError& e) {
      std::cerr << "[exact K vs general] skipped: " << e.what() << "\n";
      continue;
    }
    ++scenes_done;
    for (const auto& f : g.faces) {
      if (f.inside_polygon || !f.bounded || f.label == three_finger::PlacementVerdict::undecided) continue;
      for (int w = 0; w < 2; ++w) {
        if (w == 0 && !f.has_interior_point) continue;
        if (w == 1 && !f.has_second_point) continue;
        const Point2 c = w == 0 ? f.interior_point : f.second_point;
        const ExactPoint2 ct{Exact(Exact(c.x) - Exact(a.x)), Exact(Exact(c.y) - Exact(a.y))};
        const bool gc = f.label == three_finger::PlacementVerdict::caging;
        const auto dec = s->decide(q, ct);
        if (dec.verdict == CageVerdict::boundary) continue;
        EXPECT_EQ(gc, dec.verdict == CageVerdict::caging) << "c = (" << c.x << ", " << c.y << ") " << dec.reason;
        if (dec.verdict == CageVerdict::caging) {
          // then c lies strictly below the exact K(q') at its column
          const auto top = s->column_top(o, ct.x, Exact(1e-18));
          EXPECT_FALSE(top.empty);
          EXPECT_LT(ct.y, top.y_hi) << top.key;
        }
        ++compared;
        caging += gc;
      }
    }
  }
  std::cout << "[exact K vs general caging set] scenes " << scenes_done << ", face points " << compared
            << " (caging " << caging << ")\n";
  EXPECT_GE(scenes_done, 1u);
}

