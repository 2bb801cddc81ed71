// SPDX-License-Identifier: GPL-3.0-or-later
// Rotational lift-off of touching disk-finger hands (src/two_finger/disk_rotation.cpp, used by
// DiskFingerDecider::decide; docs/two-finger.md "Lifting the hand off ∂P_r by a rotation").
//  1. The exact swept-arc certificate at first and second order on a square (hand-checked cases).
//  2. The certificate against dense exact sampling of the arcs (a second opinion, not a proof):
//     every arc it accepts has every sample at squared distance >= r² from P.
//  3. Lines of the session-6 hunt (scripts/hunt2_disks.py seed 3, docs/testing.md finding 5)
//     whose contact normals positively span the plane (no lifting translation): decided
//     not-caging through a rotation; the rotation named in the method is re-verified by dense
//     exact sampling, the rotated rounded hand has clearance > r, and the certifier never says
//     caging (and agrees where it decides).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <random>

#include "../../src/two_finger/disk_rotation.hpp"
#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using two_finger::detail::arc_clear;

namespace {

Polygon poly(std::vector<Point2> v, double s = 1) {
  for (auto& p : v) p = {s * p.x, s * p.y};
  return Polygon::from_vertices(std::move(v));
}

// Exact squared distance from a rational point to a segment (independent of the library).
Exact sq_dist(const Exact& px, const Exact& py, const Point2& a, const Point2& b) {
  const Exact ax(a.x), ay(a.y), ex = Exact(b.x) - ax, ey = Exact(b.y) - ay;
  const Exact l2 = ex * ex + ey * ey;
  Exact t = ((px - ax) * ex + (py - ay) * ey) / l2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Exact dx = px - ax - t * ex, dy = py - ay - t * ey;
  return dx * dx + dy * dy;
}

// Samples the arc of f about c through 2 atan(t) at n + 1 rational parameters τ = t j / n
// (the rotation by 2 atan(τ) has rational cosine and sine); the least squared distance to P.
Exact sampled_min(const Polygon& P, const Point2& c, const Point2& f, const Exact& t, int n) {
  Exact best = -1;
  const Exact ax = Exact(f.x) - Exact(c.x), ay = Exact(f.y) - Exact(c.y);
  for (int j = 0; j <= n; ++j) {
    const Exact tau = t * j / n, d = 1 + tau * tau, co = (1 - tau * tau) / d, si = 2 * tau / d;
    const Exact x = Exact(c.x) + co * ax - si * ay, y = Exact(c.y) + si * ax + co * ay;
    for (std::size_t i = 0; i < P.size(); ++i) {
      const Exact s = sq_dist(x, y, P.edge_source(i), P.edge_target(i));
      if (best < 0 || s < best) best = s;
    }
  }
  return best;
}

Exact pow2(int k, int sign) { return Exact(mpz_class(sign), mpz_class(1) << k); }

}  // namespace

// Square [0, 4]², r = 1/2, finger f = (4.5, 2) touching the right side at its midpoint.
TEST(DiskRotationLiftOff, ArcCertificateIsExactAtFirstAndSecondOrder) {
  const Polygon P = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const Exact r2(0.25);
  const Point2 f{4.5, 2};
  auto clear = [&](double cx, double cy, int k, int s) { return arc_clear(P, r2, ExactPoint2(Point2{cx, cy}), f, pow2(k, s)); };
  // about the square's centre the finger runs along a circle of radius 2.5 < |corner| = 2.83:
  // it moves toward the side at second order (x = 2 + 2.5 cos φ decreases) in both senses
  EXPECT_FALSE(clear(2, 2, 10, 1));
  EXPECT_FALSE(clear(2, 2, 10, -1));
  // about (4.5, -100): velocity (∓102, 0), first order toward (ω > 0) or away (ω < 0)
  EXPECT_FALSE(clear(4.5, -100, 12, 1));
  EXPECT_TRUE(clear(4.5, -100, 12, -1));
  // tangent motions: about (-100, 2) the circle bends into the side, about (100, 2) away from it
  EXPECT_FALSE(clear(-100, 2, 12, 1));
  EXPECT_FALSE(clear(-100, 2, 12, -1));
  EXPECT_TRUE(clear(100, 2, 12, 1));
  EXPECT_TRUE(clear(100, 2, 12, -1));
  // the finger itself as centre: it does not move
  EXPECT_TRUE(clear(4.5, 2, 1, 1));
  // a finger touching the corner (4, 4) at 53.13 degrees, rotated about the corner: it stays at
  // distance exactly r from the corner, and at distance >= r from both sides while its direction
  // stays in the corner's normal cone [0, 90] degrees: ±7.15 degrees pass, +53.13 does not.
  const Exact h = Exact(1) / 2;  // tan(φ/2) = 1/2: φ = 53.13 degrees
  const Point2 f2{4.375, 4.5};  // (4, 4) + (5/8)(3/5, 4/5), r = 5/8
  const Exact q2 = Exact(25) / 64;
  EXPECT_TRUE(arc_clear(P, q2, ExactPoint2(Point2{4, 4}), f2, pow2(4, 1)));   // turning toward the top side's normal
  EXPECT_TRUE(arc_clear(P, q2, ExactPoint2(Point2{4, 4}), f2, pow2(4, -1)));  // toward the right side's normal
  EXPECT_FALSE(arc_clear(P, q2, ExactPoint2(Point2{4, 4}), f2, h));           // 53 degrees ccw: past the top side's normal
  EXPECT_TRUE(arc_clear(P, q2, ExactPoint2(Point2{4, 4}), f2, -h));           // 53 degrees cw: exactly onto the right side's normal
}

TEST(DiskRotationLiftOff, ArcCertificateAgreesWithDenseExactSampling) {
  std::mt19937_64 rng(test::test_seed(7301));
  const std::vector<Polygon> polys = {
      poly({{0, 0}, {6, 0}, {6, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {0, 5}}, 8),                          // U
      poly({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}}, 8),      // hourglass
      poly({{0, 0}, {4, 3}, {8, 0}, {4, -3}}, 8),                                                          // rhomb
  };
  const double r = 1105.0 / 256;
  const Exact r2 = Exact(r) * Exact(r);
  std::size_t accepted = 0, rejected = 0, rejected_clear = 0;
  for (const Polygon& P : polys) {
    const auto bb = P.bbox();
    std::uniform_real_distribution<double> ux(bb.xmin - 10, bb.xmax + 10), uy(bb.ymin - 10, bb.ymax + 10);
    for (int n = 0; n < 60; ++n) {
      // dyadic coordinates (exact), the finger admissible
      const Point2 f{std::round(ux(rng) * 64) / 64, std::round(uy(rng) * 64) / 64};
      if (!P.admits_disk(f, r2)) continue;
      const Point2 c{std::round(ux(rng) * 16) / 16, std::round(uy(rng) * 16) / 16};
      const Exact t = pow2(1 + static_cast<int>(rng() % 6), rng() % 2 ? 1 : -1);
      const Exact m = sampled_min(P, c, f, t, 400);
      if (arc_clear(P, r2, ExactPoint2(c), f, t)) {
        ++accepted;
        EXPECT_GE(m, r2) << "accepted arc comes closer than r: f=(" << f.x << ", " << f.y << ") c=(" << c.x << ", " << c.y
                         << ") t=" << t.get_str();
      } else {
        ++rejected;
        rejected_clear += m >= r2;  // sound, not complete: counted, not asserted
      }
    }
  }
  std::printf("[disk-rotation] arcs: %zu accepted (all samples clear), %zu rejected (%zu of them clear at every sample)\n",
              accepted, rejected, rejected_clear);
  EXPECT_GE(accepted, 30u);
  EXPECT_GE(rejected, 5u);
}

// Session-6 hunt, seed 3 (scripts/hunt2_disks.py 3 10 5 1 3; two-disk lines from other seeds):
// exit 1 before, every contact blocked for translations. Shapes of the script scaled by 8.
TEST(DiskRotationLiftOff, TouchingHandsWhoseContactsSpanThePlaneAreDecidedByARotation) {
  struct Line {
    const char* shape;
    double r;
    std::vector<Point2> f;
  };
  const double r1 = 1105.0 / 2048, r2 = 1105.0 / 256;
  const std::map<std::string, Polygon> shapes = {
      {"tri", poly({{0, 0}, {4, 0}, {0, 3}}, 8)},
      {"T", poly({{0, 0}, {6, 0}, {6, 1}, {3.5, 1}, {3.5, 5}, {2.5, 5}, {2.5, 1}, {0, 1}}, 8)},
      {"U", poly({{0, 0}, {6, 0}, {6, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {0, 5}}, 8)},
      {"C", poly({{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 5}, {5, 5}, {5, 1}, {1, 1}, {1, 5}, {2, 5}, {2, 6}, {0, 6}}, 8)},
      {"plus", poly({{1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {2, 2}, {2, 3}, {1, 3}, {1, 2}, {0, 2}, {0, 1}, {1, 1}}, 8)},
      {"rhomb", poly({{0, 0}, {4, 3}, {8, 0}, {4, -3}}, 8)},
      {"octagon", poly({{1, 0}, {2, 0}, {3, 1}, {3, 2}, {2, 3}, {1, 3}, {0, 2}, {0, 1}}, 8)},
  };
  const std::vector<Line> lines = {
      {"tri", r1, {{-0.32373046875, -0.431640625}, {0.20751953125, 24.498046875}, {32.20751953125, -0.498046875}}},
      {"tri", r2, {{35.453125, -2.58984375}, {-4.31640625, 24.0}, {35.453125, 2.58984375}}},
      {"T", r2, {{-4.31640625, 2.0}, {24.0, -4.31640625}, {31.453125, 42.58984375}}},
      {"U", r2, {{-3.453125, 42.58984375}, {-3.453125, -2.58984375}, {52.31640625, 30.0}}},
      {"U", r2, {{12.0, -4.31640625}, {11.453125, 42.58984375}, {-3.984375, 41.66015625}}},
      {"C", r1, {{31.568359375, 39.67626953125}, {48.25390625, 48.47607421875}, {48.25390625, -0.47607421875}}},
      {"plus", r1, {{-0.53955078125, 12.0}, {24.0, 16.53955078125}, {4.0, 7.46044921875}}},
      {"rhomb", r1, {{-0.53955078125, 0.0}, {64.498046875, 0.20751953125}, {-0.431640625, -0.32373046875}}},
      {"rhomb", r2, {{67.453125, -2.58984375}, {29.41015625, 27.453125}, {30.33984375, -27.984375}}},
      {"octagon", r1, {{7.67626953125, -0.431640625}, {24.47607421875, 16.25390625}, {-0.498046875, 16.20751953125}}},
      // two disks (scripts/hunt2_disks.py SEED 10 2 1 2, seeds 1, 4, 5): no lifting translation either
      {"plus", r1, {{16.53955078125, 4.0}, {7.46044921875, 24.0}}},
      {"C", r1, {{39.46044921875, 32.0}, {16.53955078125, 40.0}}},
      {"C", r2, {{24.0, 12.31640625}, {48.0, -4.31640625}}},
      {"plus", r1, {{24.25390625, 7.52392578125}, {7.74609375, 24.47607421875}}},
  };
  certify::SearchOptions so;
  so.time_limit_seconds = 0.5;
  std::size_t rotated = 0, search_decided = 0, turned_decided = 0;
  std::map<std::pair<std::string, double>, std::unique_ptr<two_finger::DiskFingerDecider>> deciders;
  for (const Line& l : lines) {
    const Polygon& P = shapes.at(l.shape);
    auto& dec = deciders[{l.shape, l.r}];
    if (!dec) dec = std::make_unique<two_finger::DiskFingerDecider>(P, l.r);
    const auto d = dec->decide(l.f);
    const std::string where = std::string(l.shape) + " r=" + std::to_string(l.r) + ": " + d.method;
    ASSERT_EQ(d.verdict, two_finger::DiskVerdict::not_caging) << where;
    double cx = 0, cy = 0;
    char sign = 0;
    int k = 0;
    const auto at = d.method.find("rotation about (");
    ASSERT_NE(at, std::string::npos) << where;
    const std::string rest = d.method.substr(at);
    if (std::sscanf(rest.c_str(), "rotation about (%lf, %lf) by 2 atan(2^-%d)", &cx, &cy, &k) == 3) {
      sign = '+';
    } else if (std::sscanf(rest.c_str(), "rotation about (%lf, %lf) by 2 atan(-2^-%d)", &cx, &cy, &k) == 3) {
      sign = '-';
    }
    ASSERT_NE(sign, 0) << where;
    ++rotated;
    // Second opinion on the rotation: dense exact sampling of every finger's arc, and clearance
    // > r of the rotated hand (exact), as the widened-radius decision needs.
    const Exact t = pow2(k, sign == '+' ? 1 : -1);
    const Exact R2 = Exact(l.r) * Exact(l.r);
    std::vector<Point2> turned;  // the rotated hand, rounded to doubles
    for (const Point2& p : l.f) {
      EXPECT_GE(sampled_min(P, {cx, cy}, p, t, 2000), R2) << where;
      const Exact tt = t * t, dd = 1 + tt, co = (1 - tt) / dd, si = 2 * t / dd;
      const Exact ax = Exact(p.x) - Exact(cx), ay = Exact(p.y) - Exact(cy);
      const Exact x = Exact(cx) + co * ax - si * ay, y = Exact(cy) + si * ax + co * ay;
      Exact m = -1;
      for (std::size_t i = 0; i < P.size(); ++i) {
        const Exact s = sq_dist(x, y, P.edge_source(i), P.edge_target(i));
        if (m < 0 || s < m) m = s;
      }
      EXPECT_GT(m, R2) << where << ": rotated finger without clearance";
      turned.push_back({x.get_d(), y.get_d()});
    }
    // The certifier cannot prove "not caging" from a touching start (no surely free cell at the
    // start), so it is asked twice: on the original hand (must never say caging) and on the
    // rotated hand, which has clearance (must agree where it decides).
    const auto s = certify::certify_cage(P, l.f, l.r, so);
    EXPECT_NE(s.verdict, certify::CageVerdict::caging) << where << " / search: " << s.reason;
    search_decided += s.verdict == certify::CageVerdict::not_caging;
    if (P.admits_disk(turned[0], R2) && P.admits_disk(turned[1], R2) && (turned.size() < 3 || P.admits_disk(turned[2], R2))) {
      const auto st = certify::certify_cage(P, turned, l.r, so);
      EXPECT_NE(st.verdict, certify::CageVerdict::caging) << where << " / search on the rotated hand: " << st.reason;
      turned_decided += st.verdict == certify::CageVerdict::not_caging;
    }
  }
  std::printf("[disk-rotation] %zu of %zu hunt lines decided not-caging by a rotation, %zu also by the search (0.5 s), "
              "%zu rotated hands not-caging by the search\n",
              rotated, lines.size(), search_decided, turned_decided);
}

// Quarter-turn escapes (pinched channels; disk_fingers.cpp, quarter_turn_escape): the flask's
// mouth is exactly 2R wide, so no outer bound and no certifier cell sees through it. Each such
// verdict names its motion; the translation, the quarter-turn arcs and the final rays are
// re-verified by dense sampling in doubles (a second opinion; the proof is exact).
TEST(DiskRotationLiftOff, QuarterTurnEscapesThroughAnExactlyPinchedMouthAreSampledClear) {
  const Polygon flask = poly({{0, 0}, {12, 0}, {12, 10}, {6.5, 10}, {6.5, 9}, {11, 9}, {11, 1}, {1, 1}, {1, 9}, {5.5, 9}, {5.5, 10}, {0, 10}});
  const Polygon cup = poly({{0, 0}, {10, 0}, {10, 8}, {8, 8}, {8, 2}, {2, 2}, {2, 8}, {0, 8}});
  struct Case {
    const Polygon* P;
    double r;
    std::vector<Point2> f;
  };
  std::vector<Case> cases;
  for (double r : {0.5, 0.49999904632568359375}) {
    cases.push_back({&flask, r, {{6, 9.5}, {6, -0.5}}});  // a in the mouth, b under the bottom
    cases.push_back({&flask, r, {{3, 5}, {9, 5}}});       // both in the cavity
    cases.push_back({&flask, r, {{6, 5}, {6, 20}, {6, -5}}});
  }
  // random three-finger hands on the cup (as in DiskFingerSandwich.StraightEscapeVerdictsHaveClearRays)
  std::mt19937_64 rng(test::test_seed(7));
  std::uniform_real_distribution<double> U(-3, 13);
  const Exact q2 = Exact(0.25);
  for (int it = 0; it < 300; ++it) {
    std::vector<Point2> f;
    while (f.size() < 3) {
      const Point2 p{std::ldexp(std::round(std::ldexp(U(rng), 3)), -3), std::ldexp(std::round(std::ldexp(U(rng), 3)), -3)};
      if (cup.admits_disk(p, q2)) f.push_back(p);
    }
    cases.push_back({&cup, 0.5, f});
  }
  two_finger::DiskFingerOptions o;
  o.snap = false;
  std::map<std::pair<const Polygon*, double>, std::unique_ptr<two_finger::DiskFingerDecider>> deciders;
  std::size_t turned = 0, flask_turned = 0;
  for (const Case& c : cases) {
    auto& dec = deciders[{c.P, c.r}];
    if (!dec) {
      if (c.P == &cup) o.sides = {3};  // coarse, so that many lines reach the escapes
      else o.sides = two_finger::DiskFingerOptions{}.sides;
      dec = std::make_unique<two_finger::DiskFingerDecider>(*c.P, c.r, o);
    }
    const auto d = dec->decide(c.f);
    if (c.P == &flask) {
      EXPECT_EQ(d.verdict, two_finger::DiskVerdict::not_caging) << d.method;
    }
    double vx, vy, cx, cy;
    char sign, dirword[16];
    std::size_t side;
    const auto at = d.method.find("the hand translated by (");
    if (at == std::string::npos || d.method.find("turned by") == std::string::npos) continue;
    ASSERT_EQ(std::sscanf(d.method.c_str() + at,
                          "the hand translated by (%lf, %lf), turned by %c90 degrees about (%lf, %lf) and then translated "
                          "to infinity in the direction %15s side %zu",
                          &vx, &vy, &sign, &cx, &cy, dirword, &side),
              7)
        << d.method;
    EXPECT_EQ(d.verdict, two_finger::DiskVerdict::not_caging);
    ++turned;
    flask_turned += c.P == &flask;
    const Polygon& P = *c.P;
    const double w = sign == '+' ? 1 : -1, s = std::string(dirword) == "of" ? 1 : -1;
    const Point2 a = P.edge_source(side), b = P.edge_target(side);
    const double dx = s * (b.x - a.x), dy = s * (b.y - a.y), dn = std::hypot(dx, dy);
    auto clear = [&](const Point2& m) {
      return std::sqrt(P.squared_distance_to_boundary(m).get_d()) >= c.r - 1e-9 && P.locate(m) > 0;
    };
    for (const Point2& q : c.f) {
      for (int j = 0; j <= 512; ++j) ASSERT_TRUE(clear({q.x + vx * j / 512, q.y + vy * j / 512})) << d.method;
      const Point2 q1{q.x + vx, q.y + vy};
      for (int j = 0; j <= 1024; ++j) {
        const double ph = w * (M_PI / 2) * j / 1024, ax = q1.x - cx, ay = q1.y - cy;
        ASSERT_TRUE(clear({cx + std::cos(ph) * ax - std::sin(ph) * ay, cy + std::sin(ph) * ax + std::cos(ph) * ay})) << d.method;
      }
      const Point2 q2p{cx - w * (q1.y - cy), cy + w * (q1.x - cx)};
      for (double t = 0; t < 40; t += 1.0 / 64) ASSERT_TRUE(clear({q2p.x + t * dx / dn, q2p.y + t * dy / dn})) << d.method;
    }
  }
  std::printf("[disk-rotation] %zu quarter-turn escapes (%zu of the 6 flask lines), all sampled clear\n", turned, flask_turned);
  EXPECT_EQ(flask_turned, 6u);
}
