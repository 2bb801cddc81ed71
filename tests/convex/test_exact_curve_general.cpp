// SPDX-License-Identifier: GPL-3.0-or-later
// The convex path of `cagekit caging-set` (exact C(q) cells from the certified K(q'), docs/convex.md)
// against the general three-finger caging set of chapter 5 (exact arrangement, one exact label
// per face): every labelled face's interior points lie inside the convex C(q) iff the face is
// labelled caging. The hexagon and random convex polygons (n = 3..8), base fingers on a
// horizontal line below P (|b - a| rational), just outside P.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/caging_set.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

double dyadic(double x) { return std::ldexp(std::floor(std::ldexp(x, 20)), -20); }

double lerp_y(const std::vector<Point2>& pl, double x) {
  for (std::size_t i = 1; i < pl.size(); ++i)
    if (x <= pl[i].x || i + 1 == pl.size()) {
      const double t = pl[i].x == pl[i - 1].x ? 0 : (x - pl[i - 1].x) / (pl[i].x - pl[i - 1].x);
      return pl[i - 1].y + t * (pl[i].y - pl[i - 1].y);
    }
  return pl.back().y;
}

// Exact membership of the thesis-frame point (x, y) in the cells of C(q): the cell by the exact
// enclosures of its ends, each run's bounding curves evaluated exactly at x (K(q') by an exact
// column enclosure, lines and edges rationally). 1 inside, 0 outside, -1 undecided (on a cell end
// or on a bounding curve within the enclosure).
struct Frame {
  const CagingSolver* s;
  std::vector<ExactPoint2> pq, pc;  // P[q], P[q'] (thesis frame)
};
Exact edge_y(const std::vector<ExactPoint2>& w, std::size_t j, const Exact& x) {
  const auto& A = w[j];
  const auto& B = w[(j + 1) % w.size()];
  return A.y + (B.y - A.y) * (x - A.x) / (B.x - A.x);
}
int bound(const Frame& f, const std::string& name, const Exact& x, const Exact& y) {
  // sign of y - curve(x): +1 above, -1 below, 0 undecided
  auto num_after = [&](const std::string& key) { return std::stoul(name.substr(name.find(key) + key.size())); };
  Exact v;
  if (name.rfind("caging_curve", 0) == 0 || name == "boundary_of_P_canonical") {
    const auto top = f.s->column_top(Orientation::from_t(Exact(0)), x, Exact(1e-30));
    if (name == "boundary_of_P_canonical" && !top.empty) return 0;
    if (y > top.y_hi) return 1;
    if (y < top.y_lo) return -1;
    return 0;
  }
  if (name.rfind("boundary_of_P_q", 0) == 0) v = edge_y(f.pq, num_after("edge "), x);
  else if (name.rfind("boundary_of_P_canonical", 0) == 0) v = edge_y(f.pc, num_after("edge "), x);
  else if (name.rfind("enclosure_line", 0) == 0) {
    const bool b2 = name.find("b2") != std::string::npos;
    const ExactPoint2 b{b2 ? Exact(f.s->space().distance()) : Exact(0), Exact(0)};
    const auto& V = f.pq[num_after("vertex ")];
    v = b.y + (V.y - b.y) * (x - b.x) / (V.x - b.x);
  } else {
    ADD_FAILURE() << "unknown curve " << name;
    return 0;
  }
  return y > v ? 1 : (y < v ? -1 : 0);
}
int in_cells(const Frame& f, const ExactCagingCurve& k, const Exact& x, const Exact& y) {
  for (const auto& c : k.region) {
    if (!(x > c.from.lo && x < c.to.hi)) continue;
    if (!(x > c.from.hi && x < c.to.lo)) return -1;
    for (const auto& r : c.runs) {
      const int lo = bound(f, r.bottom, x, y), hi = bound(f, r.top, x, y);
      if (lo == 0 || hi == 0) return -1;
      if (lo > 0 && hi < 0) return 1;
    }
    return 0;
  }
  return 0;
}

}  // namespace

TEST(ExactCurveGeneral, ConvexPathEqualsGeneralCagingSet) {
  std::mt19937_64 rng(test::test_seed(20261302));
  std::vector<Polygon> polys{Polygon::from_vertices({{0.995, 0.0799}, {0.3624, 0.7456}, {-0.4161, 0.7274},
                                                     {-0.99, 0.1129}, {-0.5748, -0.6546}, {0.4685, -0.7068}})};
  // n = 7, 8 take most of the time of the general algorithm (about 90 s CPU for n = 3..8; all
  // agreed, docs/convex.md); the suite runs n = 3..6, CAGEKIT_CONVEX_GENERAL_FULL=1 all of them
  const std::size_t nmax = std::getenv("CAGEKIT_CONVEX_GENERAL_FULL") ? 8 : 6;
  for (std::size_t n = 3; n <= 8; ++n) {
    const Polygon P = test::random_convex_polygon(rng, n);  // drawn anyway: same polygons either way
    if (n <= nmax) polys.push_back(P);
  }
  std::size_t scenes = 0, compared = 0, caging = 0, skipped_near = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    double ymin = 1e300, ymax = -1e300;
    for (const auto& v : P.vertices()) ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    for (double f : {0.12, 0.3}) {
      const double y0 = pi == 0 ? -0.125 : dyadic(ymin + f * (ymax - ymin));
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
      ExactCagingCurve k;
      three_finger::CagingSet g;
      std::optional<CagingSolver> so;
      Frame fr{nullptr, {}, {}};
      try {
        so.emplace(P, b.x - a.x);
        const CagingSolver& s = *so;
        ExactPlacement q;
        q.translation = ExactPoint2{Exact(-a.x), Exact(-a.y)};
        fr.s = &s;
        for (const auto& v : P.vertices()) fr.pq.push_back(q.apply(v));
        fr.pc = canonical_placement(P, Exact(b.x - a.x), Orientation::from_t(Exact(0)))->vertices;
        k = s.exact_caging_curve(q);
        if (!k.sequence_certified) {
          std::cerr << "[convex vs general] not certified: " << k.uncertified_why << "\n";
          continue;
        }
        g = three_finger::caging_set(P, a, b);
      } catch (const InputError& e) {
        std::cerr << "[convex vs general] skipped: " << e.what() << "\n";
        continue;
      }
      ASSERT_FALSE(k.swapped);
      ++scenes;
      for (const auto& fc : g.faces) {
        if (fc.inside_polygon || !fc.bounded || fc.label == three_finger::PlacementVerdict::undecided) continue;
        for (int w = 0; w < 2; ++w) {
          if (w == 0 && !fc.has_interior_point) continue;
          if (w == 1 && !fc.has_second_point) continue;
          const Point2 c = w == 0 ? fc.interior_point : fc.second_point;
          const int in = in_cells(fr, k, Exact(Exact(c.x) - Exact(a.x)), Exact(Exact(c.y) - Exact(a.y)));
          if (in < 0) {
            ++skipped_near;
            continue;
          }
          const bool gc = fc.label == three_finger::PlacementVerdict::caging;
          EXPECT_EQ(gc, in == 1) << "polygon " << pi << " c = (" << c.x << ", " << c.y << ")";
          ++compared;
          caging += gc;
        }
      }
      // the areas agree (doubles: the general area from its exact faces' outlines)
      EXPECT_NEAR(k.region_area, g.caging_area, 1e-3 * (1 + g.caging_area)) << "polygon " << pi;
      break;
    }
  }
  std::cout << "[convex path vs general caging set] scenes " << scenes << ", face points " << compared
            << " (caging " << caging << ", too close to a boundary " << skipped_near << ")\n";
  EXPECT_GE(scenes, 4u);
}
