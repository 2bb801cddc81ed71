// SPDX-License-Identifier: GPL-3.0-or-later
// Review of the disk-finger sandwich (two_finger/disk_fingers.hpp, geometry/offset.hpp): attacks
// on its soundness argument. Narrow slots of width near 2R (holes of P ⊕ D_R, exactly 2R is an
// open gate), exactly touching fingers (at a vertex along an axis, on an axis-parallel edge),
// placements stepped to within 1e-3 .. 1e-6 of the critical distance, symmetries (mirror,
// quarter turn, scaling by 2, finger swap: exact in doubles, and the k-gons are not symmetric
// after rounding, so both sides are independent computations), three fingers, tiny and large R,
// and the CLI contract (query never prints `unknown`).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/free_space.hpp"
#include "cagekit/geometry/offset.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using two_finger::DiskFingerDecider;
using two_finger::DiskVerdict;

namespace {

Polygon poly(std::vector<Point2> v) { return Polygon::from_vertices(std::move(v)); }

// A 12s x 10s hollow box (s = 4R, wall thickness s) with a slot of width w in its top wall,
// centred at x = 6s. The cavity holds a disk of radius R; whether it can leave depends on w vs 2R
// only (the slot is a parallel-walled channel of length s).
Polygon flask(double R, double w) {
  const double s = 4 * R, W = 12 * s, H = 10 * s, t = s, cx = W / 2;
  return poly({{0, 0}, {W, 0}, {W, H}, {cx + w / 2, H}, {cx + w / 2, H - t}, {W - t, H - t}, {W - t, t}, {t, t},
               {t, H - t}, {cx - w / 2, H - t}, {cx - w / 2, H}, {0, H}});
}

bool in_P_r(const Polygon& P, const Point2& p, const Exact& r2) {
  return P.locate(p) <= 0 || P.squared_distance_to_boundary(p) <= r2;
}

std::string polygon_json(const Polygon& P) {
  std::ostringstream js;
  js.precision(17);
  js << "{\"vertices\": [";
  for (std::size_t i = 0; i < P.size(); ++i) js << (i ? "," : "") << "[" << P.vertices()[i].x << "," << P.vertices()[i].y << "]";
  js << "]}";
  return js.str();
}


// --- 1. Slots of width near 2R -------------------------------------------------------------

TEST(DiskReview, SlotOfWidthExactly2RIsAnOpenGateNeverACage) {
  // R = 1/2, slot width exactly 1: a disk in the cavity leaves by a pure translation touching
  // both slot walls (the free space is closed). The part is not caged by a finger in the cavity
  // and one far above; no component of F_R is bounded.
  const double R = 0.5;
  const Polygon P = flask(R, 2 * R);
  const FreeSpace fs = FreeSpace::build(P, R);
  EXPECT_EQ(fs.pocket_count(), 0u);
  const Point2 inside{12, 10}, far_above{12, 30}, far_right{40, 10};
  EXPECT_EQ(fs.component_of(inside), 0);
  const DiskFingerDecider D(P, R);
  for (const auto& other : {far_above, far_right}) {
    const auto d = D.decide({inside, other});
    EXPECT_NE(d.verdict, DiskVerdict::caging) << d.method;
  }
  // A finger touching both slot walls exactly (centre on the slot axis), the other far away.
  const Point2 in_slot{12, 19};
  ASSERT_TRUE(P.admits_disk(in_slot, Exact(R) * Exact(R)));
  EXPECT_NE(D.decide({in_slot, far_right}).verdict, DiskVerdict::caging);
  // The outer sum closes the slot (a hole, filled), the inner one does not.
  const auto out = certified_offset(P, R, 32, OffsetSide::outer);
  const auto in = certified_offset(P, R, 32, OffsetSide::inner);
  ASSERT_TRUE(out.polygon) << out.failure;
  EXPECT_EQ(out.holes, 1u);
  ASSERT_TRUE(in.polygon) << in.failure;
  EXPECT_EQ(in.holes, 0u);
  EXPECT_LT(out.polygon->locate(inside), 0);    // filled: the cavity finger is inside P_out
  EXPECT_GT(in.polygon->locate(inside), 0);     // and outside P_in
}

TEST(DiskReview, SlotJustNarrowerThan2RIsAPocketThatCages) {
  const double R = 0.5;
  const Polygon P = flask(R, 2 * R * (1 - 1e-6));
  const DiskFingerDecider D(P, R);
  const auto d = D.decide({{12, 10}, {40, 10}});
  EXPECT_EQ(d.verdict, DiskVerdict::caging) << d.method;
  EXPECT_EQ(d.sides, 0);  // the pocket theorem
  // Independent check: the certifier without its own pocket shortcut (which shares FreeSpace).
  certify::SearchOptions so;
  so.time_limit_seconds = 5;
  so.use_free_space_pockets = false;
  const auto c = certify::certify_cage(P, {{12, 10}, {40, 10}}, R, so);
  if (c.verdict != certify::CageVerdict::unknown) EXPECT_EQ(c.verdict, certify::CageVerdict::caging) << c.reason;
}

TEST(DiskReview, SlotJustWiderThan2RIsDecidedNotCagingByARefinedLevel) {
  // Width 2R (1 + 1e-3): P_R has no hole; P ⊕ Q_out closes the slot at k = 32 (gap 4.8e-3 R per
  // side) but not at k = 128 (3.0e-4 R per side < 1e-3 R / 2), where the cavity finger is
  // outside P_out and the point fingers escape.
  const double R = 0.5;
  const Polygon P = flask(R, 2 * R * (1 + 1e-3));
  const DiskFingerDecider D(P, R);
  const auto d = D.decide({{12, 10}, {40, 10}});
  EXPECT_EQ(d.verdict, DiskVerdict::not_caging) << d.method;
  EXPECT_GE(d.sides, 128) << d.method;
  const auto lv = D.levels();
  ASSERT_FALSE(lv.empty());
  EXPECT_EQ(lv[0].outer_holes, 1u);  // k = 32: the outer bound had closed the slot
  certify::SearchOptions so;
  so.time_limit_seconds = 5;
  const auto c = certify::certify_cage(P, {{12, 10}, {40, 10}}, R, so);
  if (c.verdict != certify::CageVerdict::unknown) EXPECT_EQ(c.verdict, certify::CageVerdict::not_caging) << c.reason;
}

TEST(DiskReview, BoundsAroundASlotOfWidth2RIncludeAndExcludeExactly) {
  // Brute-force inclusion test concentrated in the slot, where P_R's boundary pinches: points of
  // the inner bound are in P_R, points of P_R are in the outer bound (exact membership).
  const double R = 0.5;
  const Exact r2 = Exact(R) * Exact(R);
  for (double w : {2 * R, 2 * R * (1 - 1e-9), 2 * R * (1 + 1e-9), 2 * R * 1.01}) {
    const Polygon P = flask(R, w);
    for (int k : {32, 128}) {
      const auto in = certified_offset(P, R, k, OffsetSide::inner);
      const auto out = certified_offset(P, R, k, OffsetSide::outer);
      ASSERT_TRUE(out.polygon) << w << " " << k << ": " << out.failure;
      std::mt19937_64 rng(1234 + k);
      std::uniform_real_distribution<double> ux(12 - 2, 12 + 2), uy(17, 21);
      for (int s = 0; s < 3000; ++s) {
        const Point2 p{ux(rng), uy(rng)};
        const bool pr = in_P_r(P, p, r2);
        if (in.polygon && in.polygon->locate(p) <= 0) EXPECT_TRUE(pr) << "inner leaves P_r at " << p.x << "," << p.y;
        if (pr) EXPECT_LE(out.polygon->locate(p), 0) << "P_r leaves outer at " << p.x << "," << p.y;
      }
      // The slot axis at mid-height: in F_R (distance exactly R when w = 2R), never inside P_in.
      if (in.polygon) EXPECT_GT(in.polygon->locate({12, 19}), 0);
    }
  }
}

TEST(DiskReview, SlotExactlyAsWideAsTheOuterKgonTouchesItselfAndStaysSound) {
  // The slot walls x = 0 and x = 2 rho with rho the k = 32 outer k-gon's vertex radius exactly as
  // offset_cgal.cpp computes it (vertices at angles 0 and pi lie at x = +-rho): the two offset
  // walls of P ⊕ Q_out coincide along the slot (a degenerate, self-touching sum). Whatever CGAL
  // returns, the rounded bound must contain P_R or be refused; the cavity finger is not caged.
  const double R = 0.5;
  const int k = 32;
  const double maxabs = 20, m = (maxabs + 2 * R) * 0x1p-44;
  const double rho = (R + m) / std::cos(M_PI / k) * (1.0 + 0x1p-30), w = 2 * rho;
  const Polygon P = poly({{-12, 0}, {12, 0}, {12, 20}, {w, 20}, {w, 18}, {10, 18}, {10, 2}, {-10, 2}, {-10, 18}, {0, 18}, {0, 20}, {-12, 20}});
  ASSERT_EQ(P.max_abs_coordinate(), maxabs);
  const auto out = certified_offset(P, R, k, OffsetSide::outer);
  std::cout << "[disk review, self-touching sum] holes " << out.holes << ", failure '" << out.failure << "'\n";
  const Exact r2 = Exact(R) * Exact(R);
  if (out.polygon) {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> ux(-1, w + 1), uy(16, 21);
    for (int s = 0; s < 4000; ++s) {
      const Point2 p{ux(rng), uy(rng)};
      if (in_P_r(P, p, r2)) EXPECT_LE(out.polygon->locate(p), 0) << p.x << "," << p.y;
    }
  }
  const DiskFingerDecider D(P, R);
  const auto d = D.decide({{0, 10}, {30, 10}});
  EXPECT_NE(d.verdict, DiskVerdict::caging) << d.method;
}

// --- 2. Exactly touching fingers --------------------------------------------------------------

TEST(DiskReview, FingersTouchingAtVerticesAlongAnAxisNeverContradictTheCertifier) {
  // An H with integer coordinates; R = 1/2. Fingers at a vertex + (±R, 0) or (0, ±R) (distance
  // exactly R when that vertex is the nearest feature), paired among themselves.
  const Polygon P = poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}});
  const double R = 0.5;
  const Exact r2 = Exact(R) * Exact(R);
  std::vector<Point2> touch;
  for (const auto& v : P.vertices())
    for (const Point2 d : {Point2{R, 0}, Point2{-R, 0}, Point2{0, R}, Point2{0, -R}}) {
      const Point2 p{v.x + d.x, v.y + d.y};
      if (P.locate(p) > 0 && P.squared_distance_to_boundary(p) == r2) touch.push_back(p);
    }
  ASSERT_GT(touch.size(), 10u);
  const DiskFingerDecider D(P, R);
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  so.max_cells = 400'000;
  std::size_t decided = 0, compared = 0, pairs = 0;
  for (std::size_t i = 0; i < touch.size(); ++i)
    for (std::size_t j = i + 1; j < touch.size(); j += 3) {
      ++pairs;
      const auto d = D.decide({touch[i], touch[j]});
      // A touching finger lies in int P_out (P_out contains a neighbourhood of P_R): the sandwich
      // says "not caging" for it only after lifting the hand off ∂P_R by an exact translation, or
      // by translating the hand to infinity (sliding along sides at distance exactly R).
      if (d.verdict == DiskVerdict::not_caging)
        EXPECT_NE(d.method.find("translate"), std::string::npos) << d.method;
      if (d.verdict == DiskVerdict::undecided) continue;
      ++decided;
      const auto c = certify::certify_cage(P, {touch[i], touch[j]}, R, so);
      if (c.verdict == certify::CageVerdict::unknown) continue;
      ++compared;
      EXPECT_EQ(d.verdict == DiskVerdict::caging, c.verdict == certify::CageVerdict::caging)
          << touch[i].x << "," << touch[i].y << " " << touch[j].x << "," << touch[j].y << ": " << d.method << " / "
          << c.reason;
    }
  std::cout << "[disk review, touching] pairs " << pairs << ", decided " << decided << ", compared " << compared << "\n";
  EXPECT_GT(pairs, 10u);
}

TEST(DiskReview, TouchingFingersAboveAndBelowTheHBarAgreeWithTheCertifier) {
  // The H's bar (y in [4, 6]) between a finger touching its top (y = 6 + R) and one touching its
  // bottom (y = 4 - R), both exactly at distance R: the bar cannot pass either finger.
  const Polygon P = poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}});
  const double R = 0.5;
  const DiskFingerDecider D(P, R);
  // In the upper notch touching the bar top (y = 6 + R) and in the lower notch touching the bar
  // bottom (y = 4 - R): the bar is held between them (squeezing); exact touching.
  const Point2 a{5, 6.5}, b{5, 3.5};
  const auto d = D.decide({a, b});
  // The fingers touch P, so they lie inside int P_out: only the inner side (caging) can answer.
  certify::SearchOptions so;
  so.time_limit_seconds = 2;
  EXPECT_EQ(d.verdict, DiskVerdict::caging) << d.method;  // the inner side holds the bar too
  const auto c = certify::certify_cage(P, {a, b}, R, so);
  if (d.verdict != DiskVerdict::undecided && c.verdict != certify::CageVerdict::unknown)
    EXPECT_EQ(d.verdict == DiskVerdict::caging, c.verdict == certify::CageVerdict::caging) << d.method << " / " << c.reason;
  EXPECT_LE(d.critical_max.lo, d.critical_max.hi);
  EXPECT_LE(d.critical_min.lo, d.critical_min.hi);
}

// --- 3. Near critical distances ------------------------------------------------------------------

TEST(DiskReview, HourglassSqueezeSteppedToWithinOneMillionthOfCritical) {
  // Hourglass waist squeeze: critical maximum distance 6 + 2R exactly (the wide parts). Pairs at
  // (6 + 2R)(1 ∓ eps) for eps down to 1e-6: never a wrong side; at 1e-6 the sandwich gap (1.9e-5 R
  // at k = 512) may leave it undecided.
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  for (double R : {0.375}) {
    const DiskFingerDecider D(P, R);
    const double crit = 6 + 2 * R;
    for (double eps : {1e-2, 1e-4, 1e-5, 1e-6}) {
      const double hin = crit * (1 - eps) / 2, hout = crit * (1 + eps) / 2;
      const auto in = D.decide({{3 - hin, 4.5}, {3 + hin, 4.5}});
      const auto out = D.decide({{3 - hout, 4.5}, {3 + hout, 4.5}});
      EXPECT_NE(in.verdict, DiskVerdict::not_caging) << R << " " << eps << " " << in.method;
      EXPECT_NE(out.verdict, DiskVerdict::caging) << R << " " << eps << " " << out.method;
      if (eps >= 1e-4) {
        EXPECT_EQ(in.verdict, DiskVerdict::caging) << R << " " << eps << " " << in.method;
        EXPECT_EQ(out.verdict, DiskVerdict::not_caging) << R << " " << eps << " " << out.method;
      }
      // The enclosure of the critical maximum distance of the caging pair contains 6 + 2R up to
      // display rounding (for the non-caging pair the bottleneck is |ab| itself).
      if (in.verdict == DiskVerdict::caging) {
        EXPECT_LE(in.critical_max.lo, crit * (1 + 1e-12)) << R << " " << eps;
        if (std::isfinite(in.critical_max.hi)) EXPECT_GE(in.critical_max.hi, crit * (1 - 1e-12)) << R << " " << eps;
      }
      if (out.verdict == DiskVerdict::not_caging) EXPECT_GE(out.critical_max.hi, 2 * hout * (1 - 1e-12));
    }
  }
}

// --- 4. Symmetries (metamorphic; no oracle needed) -------------------------------------------

struct Xf {
  int kind;  // 0 mirror x -> -x, 1 quarter turn, 2 scale by 2 (exact in doubles)
  Point2 operator()(const Point2& p) const {
    switch (kind) {
      case 0: return {-p.x, p.y};
      case 1: return {-p.y, p.x};
      default: return {2 * p.x, 2 * p.y};
    }
  }
  double radius(double r) const { return kind == 2 ? 2 * r : r; }
};

TEST(DiskReview, SymmetricInstancesNeverGetOppositeVerdicts) {
  std::mt19937_64 rng(test::test_seed(2026));
  std::vector<Polygon> polys = {
      poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}),
      poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}}),
      flask(0.5, 1.0 * (1 + 1e-3))};
  for (int k = 0; k < 3; ++k) polys.push_back(test::random_star_polygon(rng, 9 + 2 * k, 0.25, 1.0));
  int glyphs = 0;
  for (const auto& f : test::shape_files("glyphs", 12, 30)) {
    const Polygon g = test::load_shape("glyphs", f);
    if (g.is_convex() || (rng() % 40) != 0) continue;
    polys.push_back(g);
    if (++glyphs >= 3) break;
  }
  std::size_t both = 0, caging = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    const double R = 0.02 * P.bbox().diagonal();
    const Exact r2 = Exact(R) * Exact(R);
    const DiskFingerDecider D(P, R);
    std::vector<std::vector<Point2>> lines;
    const auto& b = P.bbox();
    std::uniform_real_distribution<double> ux(b.xmin - 3 * R, b.xmax + 3 * R), uy(b.ymin - 3 * R, b.ymax + 3 * R);
    for (int g = 0; g < 4000 && lines.size() < 24; ++g) {
      std::vector<Point2> f = {{ux(rng), uy(rng)}, {ux(rng), uy(rng)}};
      if (lines.size() % 6 == 5) f.push_back({ux(rng), uy(rng)});
      bool ok = true;
      for (const auto& p : f) ok = ok && P.admits_disk(p, r2);
      if (ok) lines.push_back(f);
    }
    for (int kind = 0; kind < 3; ++kind) {
      const Xf x{kind};
      std::vector<Point2> v;
      for (const auto& p : P.vertices()) v.push_back(x(p));
      const DiskFingerDecider Dx(Polygon::from_vertices(v), x.radius(R));
      for (const auto& f : lines) {
        const auto d = D.decide(f);
        std::vector<Point2> fx;
        for (const auto& p : f) fx.push_back(x(p));
        std::reverse(fx.begin(), fx.end());  // also swaps the fingers
        const auto dx = Dx.decide(fx);
        if (d.verdict == DiskVerdict::undecided || dx.verdict == DiskVerdict::undecided) continue;
        ++both;
        caging += d.verdict == DiskVerdict::caging;
        EXPECT_EQ(d.verdict, dx.verdict) << "polygon " << pi << " transform " << kind << ": " << d.method << " / "
                                         << dx.method;
      }
    }
  }
  std::cout << "[disk review, symmetries] compared " << both << " (" << caging << " caging)\n";
  EXPECT_GT(both, 100u);
}

// --- 5. Radius extremes -------------------------------------------------------------------------

TEST(DiskReview, TinyRadiusFallsBackToPItselfAndStaysSound) {
  // r below 4 m (m = (max|P| + 2r) 2^-44): P ⊕ Q_in is not built, P itself is the inner bound.
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  for (double R : {1e-300, 1e-15, 1e-12, 1e-9}) {
    const DiskFingerDecider D(P, R);
    const auto sq = D.decide({{1, 4.5}, {5, 4.5}});  // point-finger squeeze in the notches
    EXPECT_EQ(sq.verdict, DiskVerdict::caging) << R << " " << sq.method;
    EXPECT_LE(sq.critical_max.lo, 6 + 2 * R + 1e-12);
    const auto far = D.decide({{-1, 4.5}, {7, 4.5}});
    EXPECT_EQ(far.verdict, DiskVerdict::not_caging) << R << " " << far.method;
  }
}

TEST(DiskReview, LargeRadiusThreeFingersAgreeWithTheCertifier) {
  // R comparable to and larger than the part: P_R is almost a disk. Three disks around it at
  // 120 degrees hold it when they nearly touch P_R's boundary, not when they stand far off.
  const Polygon P = poly({{0, 0}, {4, 0}, {4, 3}, {2.5, 1}, {0, 3}});  // a notched quadrilateral
  certify::SearchOptions so;
  so.time_limit_seconds = 2;
  so.max_cells = 2'000'000;
  std::size_t compared = 0;
  for (double R : {2.0, 10.0}) {
    const Exact r2 = Exact(R) * Exact(R);
    const DiskFingerDecider D(P, R);
    for (double c : {0.05, 0.3, 2.0}) {
      std::vector<Point2> f;
      bool ok = true;
      for (int j = 0; j < 3; ++j) {
        const double t = 2 * M_PI * j / 3 + 0.3;
        // from the centroid-ish point (2, 1.2) outwards until admissible plus clearance c R
        double s = 0.1;
        Point2 p;
        do {
          s *= 1.05;
          p = {2 + s * std::cos(t), 1.2 + s * std::sin(t)};
        } while (!P.admits_disk(p, r2));
        f.push_back({2 + (s + c * R) * std::cos(t), 1.2 + (s + c * R) * std::sin(t)});
        ok = ok && P.admits_disk(f.back(), r2);
      }
      if (!ok) continue;
      const auto d = D.decide(f);
      if (d.verdict == DiskVerdict::undecided) continue;
      const auto cc = certify::certify_cage(P, f, R, so);
      if (cc.verdict == certify::CageVerdict::unknown) continue;
      ++compared;
      EXPECT_EQ(d.verdict == DiskVerdict::caging, cc.verdict == certify::CageVerdict::caging)
          << "R=" << R << " c=" << c << ": " << d.method << " / " << cc.reason;
    }
    // Two fingers on a part whose P_R is not convex (the notch's arcs meet inward): one above
    // the notch vertex (2.5, 1), one below the bottom edge, each just admissible plus 0.01.
    double up = R;
    while (!P.admits_disk({2.5, 1 + up}, r2)) up *= 1.01;
    const std::vector<Point2> f2 = {{2.5, 1 + up + 0.01}, {2, -R - 0.01}};
    const auto d2 = D.decide(f2);
    if (d2.verdict != DiskVerdict::undecided) {
      const auto c2 = certify::certify_cage(P, f2, R, so);
      if (c2.verdict != certify::CageVerdict::unknown) {
        ++compared;
        EXPECT_EQ(d2.verdict == DiskVerdict::caging, c2.verdict == certify::CageVerdict::caging) << d2.method;
      }
    }
  }
  std::cout << "[disk review, large R] compared " << compared << "\n";
}

// --- 6. CLI contract --------------------------------------------------------------------------

TEST(DiskReview, QueryNeverPrintsUnknownAndDecidesTheZeroWidthSlot) {
  // The flask with a slot of width exactly 2R: the cavity finger is inside P_out at every level
  // and the certifier cannot see the zero-width passage, so the sandwich levels leave the line
  // undecided (it used to stop query with exit 1). The straight escape decides it: the cavity
  // finger slides out through the slot touching both of its walls. No `unknown`, every line
  // answered, exit 0.
  const double R = 0.5;
  const Polygon P = flask(R, 2 * R);
  const std::string path = test::temp_file(polygon_json(P));
  const auto r = test::run_cli({"query", path, "--radius", "0.5", "--budget", "0.5"}, "-2 10 50 10\n12 10 40 10\n-2 10 50 10\n");
  EXPECT_EQ(r.out.find("unknown"), std::string::npos) << r.out;
  EXPECT_EQ(r.out, "not-caging\nnot-caging\nnot-caging\n") << r.err;
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // JSON: the enclosures are ordered, kind present when settled.
  const auto j = test::run_cli({"query", path, "--radius", "0.5", "--json"}, "-2 10 50 10\n");
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_NE(j.out.find("\"verdict\":\"not-caging\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"kind\":\"none\""), std::string::npos) << j.out;
}

// --- 6b. Snapping (disk_snap.cpp): a caging line in a coarse level's gap ------------------------
//
// Snapping decides a line in the sandwich gap "not caging" when no candidate equilibrium-grasp
// distance of P_R lies between |ab| and the outer bound. If the candidate set missed the true
// critical distance, a caging line in the gap would be called not caging. Oracle: decider B
// (k = 512 only) proves a line caging by its inner side; the same line lies in the gap of decider
// A (k = 32 only, same polygon and R), where snapping acts: A must never say not-caging. Lines:
// caging pairs stepped along their finger line to just inside B's certified lower bound of the
// critical maximum distance (squeezing) or just outside its upper bound of the critical minimum
// distance (stretching).

TEST(DiskReview, SnappingNeverCallsACagingLineOfACoarseGapNotCaging) {
  std::mt19937_64 rng(test::test_seed(99));
  std::vector<Polygon> polys = {
      poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}),
      poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}}),
      poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}})};
  for (int k = 0; k < 3; ++k) polys.push_back(test::random_star_polygon(rng, 8 + 3 * k, 0.3, 1.0));
  int glyphs = 0;
  for (const auto& f : test::shape_files("glyphs", 10, 24)) {
    const Polygon g = test::load_shape("glyphs", f);
    if (g.is_convex() || (rng() % 25) != 0) continue;
    polys.push_back(g);
    if (++glyphs >= 2) break;
  }
  two_finger::DiskQueryOptions qb;
  qb.bounds = true;
  std::size_t in_gap = 0, a_undecided = 0, a_snapped_kept = 0, tried = 0;
  for (std::size_t pi = 0; pi < polys.size(); ++pi) {
    const Polygon& P = polys[pi];
    for (double rel : {pi % 2 ? 0.01 : 0.03}) {
      const double R = rel * P.bbox().diagonal();
      const Exact r2 = Exact(R) * Exact(R);
      two_finger::DiskFingerOptions oa, ob;
      oa.sides = {32};
      ob.sides = {512};
      const DiskFingerDecider A(P, R, oa), B(P, R, ob);
      const auto& bb = P.bbox();
      const double m = 0.1 * bb.diagonal();
      std::uniform_real_distribution<double> ux(bb.xmin - m, bb.xmax + m), uy(bb.ymin - m, bb.ymax + m);
      int found = 0;
      for (int g = 0; g < 3000 && found < 4; ++g) {
        const Point2 a{ux(rng), uy(rng)}, c{ux(rng), uy(rng)};
        if (!P.admits_disk(a, r2) || !P.admits_disk(c, r2) || a == c) continue;
        const auto d0 = A.decide({a, c});
        if (d0.verdict != DiskVerdict::caging) continue;
        ++found;
        const auto db = B.decide({a, c}, qb);
        if (db.verdict != DiskVerdict::caging || !db.kind_known) continue;
        const double len = std::sqrt(to_double(squared_distance(a, c)));
        const Point2 mid{(a.x + c.x) / 2, (a.y + c.y) / 2}, u{(c.x - a.x) / len, (c.y - a.y) / len};
        std::vector<double> targets;
        if (db.kind != two_finger::CageKind::stretching && db.critical_max.lo > len)
          for (double e : {1e-4, 1e-6, 1e-9}) targets.push_back(db.critical_max.lo * (1 - e));
        if (db.kind != two_finger::CageKind::squeezing && db.critical_min.hi < len)
          for (double e : {1e-4, 1e-6, 1e-9}) targets.push_back(db.critical_min.hi * (1 + e));
        for (double t : targets) {
          const Point2 a2{mid.x - u.x * t / 2, mid.y - u.y * t / 2}, c2{mid.x + u.x * t / 2, mid.y + u.y * t / 2};
          if (!P.admits_disk(a2, r2) || !P.admits_disk(c2, r2)) continue;
          ++tried;
          const auto b2 = B.decide({a2, c2});
          if (b2.verdict != DiskVerdict::caging) continue;  // B's proof is the oracle
          const auto a2d = A.decide({a2, c2});
          if (a2d.sides == 32 && a2d.verdict == DiskVerdict::caging) continue;  // not in A's gap
          ++in_gap;
          a_undecided += a2d.verdict == DiskVerdict::undecided;
          a_snapped_kept += a2d.method.find("candidate critical distance lies between") != std::string::npos;
          EXPECT_NE(a2d.verdict, DiskVerdict::not_caging)
              << "polygon " << pi << " R=" << R << " line " << a2.x << " " << a2.y << " " << c2.x << " " << c2.y
              << ": B (k=512) proves caging (" << b2.method << "), A (k=32) says " << a2d.method;
        }
      }
    }
  }
  std::cout << "[disk review, snapping] stepped lines " << tried << ", caging by k=512 and in the k=32 gap " << in_gap
            << " (A undecided " << a_undecided << ", of which a candidate blocked the snap " << a_snapped_kept << ")\n";
  EXPECT_GT(in_gap, 5u);
}

TEST(DiskReview, HBarSqueezeHasAnAlgebraicCriticalDistanceFromAConcaveVertexOfPr) {
  // Fingers above and below the H's bar on x = 5, R = 1/2. The squeeze breaks when the upper
  // finger sits wedged in the notch corner (3, 6) (centre (3.5, 6.5), a concave vertex of P_R)
  // and the lower one passes the convex vertex (7, 0): crit_max = sqrt(54.5) + 1/2 = 7.88241...
  // (derived by hand; it must lie in the certified enclosure, which snapping reports as the one
  // "algebraic" candidate). Lines well inside / outside agree with the certifier.
  const Polygon P = poly({{0, 0}, {3, 0}, {3, 4}, {7, 4}, {7, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 6}, {3, 6}, {3, 10}, {0, 10}});
  const double R = 0.5;
  const DiskFingerDecider D(P, R);
  two_finger::DiskQueryOptions qb;
  qb.bounds = true;
  const double crit = std::sqrt(54.5) + 0.5;
  auto line = [](double d) { return std::vector<Point2>{{5, 5 + d / 2}, {5, 5 - d / 2}}; };
  const auto near = D.decide(line(7.882), qb);
  ASSERT_EQ(near.verdict, DiskVerdict::caging) << near.method;
  EXPECT_LE(near.critical_max.lo, crit);
  EXPECT_GE(near.critical_max.hi, crit);
  EXPECT_EQ(near.critical_max_exact, "algebraic");
  // Just outside the derived value but inside the k = 32 enclosure: never caging.
  EXPECT_NE(D.decide(line(crit * (1 + 1e-6))).verdict, DiskVerdict::caging);
  for (double e : {1e-6, 1e-7, 1e-9}) {
    // inside: in the gap at every level when above P_in's bound; snapping must keep it open
    const auto v = D.decide(line(crit * (1 - e)));
    EXPECT_NE(v.verdict, DiskVerdict::not_caging) << e << " " << v.method;
  }
  certify::SearchOptions so;
  so.time_limit_seconds = 3;
  for (double d : {7.80, 7.95}) {
    const auto v = D.decide(line(d));
    ASSERT_NE(v.verdict, DiskVerdict::undecided) << d << " " << v.method;
    const auto c = certify::certify_cage(P, line(d), R, so);
    if (c.verdict != certify::CageVerdict::unknown)
      EXPECT_EQ(v.verdict == DiskVerdict::caging, c.verdict == certify::CageVerdict::caging) << d << " " << c.reason;
    EXPECT_EQ(v.verdict, d < crit ? DiskVerdict::caging : DiskVerdict::not_caging) << d;
  }
}

// --- 7. Bugs the review found, fixed (minimal repros) ------------------------------------------

const char* kHourglass = "{\"vertices\": [[0,0],[6,0],[6,3],[4,4.5],[6,6],[6,9],[0,9],[0,6],[2,4.5],[0,3]]}";

TEST(DiskReviewFixedBugs, HugeRadiusValidLineIsReportedInvalidByTheSandwich) {
  // R = 1e100: two disks far left and right of the hourglass, clearly not caging. `check` and
  // `query --disk-method certify` answer not-caging; `query` (sandwich) prints
  // "invalid: the two-finger structure supports finger coordinates up to 1e60 in magnitude" and
  // exits 2: CagingQuery::query's InputError(unsupported) escapes DiskFingerDecider::decide and
  // run_batch turns it into an invalid line (cli-contract: invalid is for bad lines only). At
  // R = 1e200 the same happens with FreeSpace::build's "radius too large to represent the far
  // frame" (the pocket step), for check too.
  const std::string path = test::temp_file(kHourglass);
  const auto q = test::run_cli({"query", path, "--radius", "1e100"}, "-1.5e100 4.5 1.5e100 4.5\n");
  EXPECT_EQ(q.out, "not-caging\n") << q.err;
  EXPECT_EQ(q.exit_code, 0);
}

TEST(DiskReviewFixedBugs, RadiusNearDblMaxMustNotCrash) {
  // R = 1e308 (finite, accepted by parse_radius): FreeSpace::build computes R0 = 2 diag + 2r + 1
  // = inf and converts it to mpq (free_space.cpp, far frame: ex(R0) before the isfinite test):
  // GMP raises SIGFPE, query and check die with exit 136. Without the pocket step the sandwich
  // would hit the same in certified_offset (offset_cgal.cpp: M = max|P| + 2r = inf, m = inf,
  // Exact(m)). Run in a child process.
  const std::string path = test::temp_file(kHourglass);
  const auto q = test::run_cli({"query", path, "--radius", "1e308"}, "-1.5e308 4.5 1.5e308 4.5\n");
  EXPECT_TRUE(q.exit_code == 0 || q.exit_code == 1 || q.exit_code == 2) << q.exit_code << " " << q.err;
  const auto c = test::run_cli({"check", path, "--radius", "1e308"}, "-1.5e308 4.5 1.5e308 4.5\n");
  EXPECT_TRUE(c.exit_code == 0 || c.exit_code == 1 || c.exit_code == 2) << c.exit_code << " " << c.err;
}

TEST(DiskReviewFixedBugs, CertifiedOffsetWithRadiusNearDblMaxThrowsInsteadOfCrashing) {
  const Polygon P = poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
  EXPECT_EXIT(
      {
        try {
          (void)certified_offset(P, 1e308, 32, OffsetSide::outer);
        } catch (const std::exception&) {
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(DiskReviewFixedBugs, SnappingCandidatesWriteCoreDiagnosticsIntoTheWorkingDirectory) {
  // `cagekit query GLYPH --radius 1 --json` with one plain not-caging line (decided at k = 32 by
  // the outer side) creates ./Core_Diagnostics with "CORE WARNING (Filter.h: 141): possible zero
  // divisor!": with bounds, snap_values() (disk_fingers.cpp) builds the snapping candidates
  // (disk_snap.cpp, CORE::Expr divisions) before checking that a kind is settled, and CORE writes
  // its diagnostics file into the current directory (the library must not write files; it also
  // litters the repository root when tests run from there). Checked in a temporary directory.
  const Polygon P = test::load_shape("glyphs", "dejavusans-bold_u27B9_uni27B9_n31.json");
  const auto dir = std::filesystem::temp_directory_path() / ("cagekit_core_diag_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  {
    const DiskFingerDecider D(P, 1.0);
    two_finger::DiskQueryOptions qb;
    qb.bounds = true;
    const auto d = D.decide({{37.357126334897806, 32.15337810535808}, {32.40758425433503, 37.60106259551195}}, qb);
    EXPECT_EQ(d.verdict, DiskVerdict::not_caging) << d.method;
  }
  const bool written = std::filesystem::exists(dir / "Core_Diagnostics");
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(written);
}

}  // namespace
