// SPDX-License-Identifier: GPL-3.0-or-later
// Capture ranges of disk-finger immobilizing grasps (two_finger/disk_capture.hpp): the exact
// hourglass value, agreement with the decider and the certifying search just inside and just
// outside each range's far end, the R -> 0 limit against the point-finger capture ranges, and the
// theorem "an immobilizing grasp pulled back by a tiny clearance cages".
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/two_finger/capture_range.hpp"
#include "cagekit/two_finger/disk_capture.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

Polygon example(const std::string& name) {
  return read_polygon(std::string(CAGEKIT_SOURCE_DIR) + "/examples/" + name + ".json");
}

// The placement of a range's pull path at centre distance w (the path of disk_capture.hpp:
// a0 + sigma t e, b0 - sigma t e, width (1 + 2 sigma t)|e|).
std::pair<Point2, Point2> at_width(const two_finger::DiskCaptureRange& c, double w) {
  const double ex = c.start_a.x - c.start_b.x, ey = c.start_a.y - c.start_b.y;
  const double sigma = c.squeezing ? 1 : -1;
  const double t = sigma * (w / c.start_width - 1) / 2;
  return {{c.start_a.x + sigma * t * ex, c.start_a.y + sigma * t * ey},
          {c.start_b.x - sigma * t * ex, c.start_b.y - sigma * t * ey}};
}

struct Case {
  std::string name;
  Polygon polygon;
  double r;
};

std::vector<Case> cases(std::mt19937_64& rng) {
  std::vector<Case> out;
  out.push_back({"hourglass r=3/8", example("hourglass"), 0.375});
  // The flask's slot has width 1: below R = 1/2 a disk passes through it, above it a disk in the
  // cavity is in a bounded pocket of F_R.
  out.push_back({"flask r=0.45", example("flask"), 0.45});
  out.push_back({"flask r=0.55", example("flask"), 0.55});
  out.push_back({"cup r=0.3", example("cup"), 0.3});
  out.push_back({"C n26 r=1", test::load_shape("glyphs", "dejavusans-bold_u0043_C_n26.json"), 1.0});
  out.push_back({"two n31 r=1", test::load_shape("glyphs", "dejavusans-bold_u0032_two_n31.json"), 1.0});
  out.push_back({"asterisk n18 r=0.5", test::load_shape("glyphs", "dejavusans-bold_u002A_asterisk_n18.json"), 0.5});
  for (int i = 0; i < 3; ++i) {
    const Polygon P = test::random_star_polygon(rng, 14 + 4 * i, 0.25, 1.0);
    out.push_back({"star " + std::to_string(i), P, 0.01 * P.bbox().diagonal()});
  }
  return out;
}

}  // namespace

TEST(DiskCaptureRanges, HourglassWaistExact) {
  const Polygon P = example("hourglass");
  const double r = 0.375;
  const two_finger::DiskFingerDecider D(P, r);
  const auto imm = grasps::immobilizing_grasps(P, r, r);
  const auto ranges = two_finger::disk_capture_ranges(P, r, D, imm);
  ASSERT_EQ(ranges.size(), 1u);
  const auto& c = ranges[0];
  EXPECT_TRUE(c.squeezing);
  EXPECT_NEAR(c.grasp_distance, 3.25, 1e-12);  // centres in the notches, each touching both notch edges
  EXPECT_EQ(c.end, two_finger::RangeEnd::exact);
  // The part escapes when the fingers are 6 + 2r apart (the full width of P_r).
  EXPECT_EQ(c.far_exact, "6 + 3/4");
  EXPECT_EQ(c.limited_by, "critical distance");
  EXPECT_LE(c.far_lo, 6.75);
  EXPECT_GE(c.far_hi, 6.75);
  const auto rep = two_finger::disk_cageability(P, r, D, grasps::equilibrium_grasps(P, r, r), ranges);
  EXPECT_EQ(rep.answer, two_finger::Cageability::yes);
}

TEST(DiskCaptureRanges, AgreeWithDeciderAndCertifierAtTheEnds) {
  std::mt19937_64 rng(test::test_seed(61));
  certify::SearchOptions so;
  so.time_limit_seconds = 0.3;
  so.max_cells = 300'000;
  std::size_t ranges_known = 0, inside = 0, outside = 0, compared = 0, collision_ends = 0;
  for (const auto& cs : cases(rng)) {
    const Polygon& P = cs.polygon;
    const double r = cs.r;
    const Exact r2 = to_exact(r) * to_exact(r);
    const two_finger::DiskFingerDecider D(P, r);
    const auto ranges = two_finger::disk_capture_ranges(P, r, D, grasps::immobilizing_grasps(P, r, r));
    int used = 0;
    for (const auto& c : ranges) {
      if (c.end == two_finger::RangeEnd::unknown) continue;
      if (++used > 4) break;
      ++ranges_known;
      EXPECT_LE(c.far_lo, c.far_hi) << cs.name;
      const double d0 = c.grasp_distance;
      // The end that bounds the range from inside (certified: every w strictly between d0 and
      // it cages).
      const double near_end = c.squeezing ? c.far_lo : c.far_hi;
      const double far_end = c.squeezing ? c.far_hi : c.far_lo;
      if (!std::isfinite(near_end)) continue;
      for (double f : {0.5, 0.98}) {
        const double w = c.squeezing ? c.start_width + f * (near_end - c.start_width)
                                     : c.start_width - f * (c.start_width - near_end);
        const auto [a, b] = at_width(c, w);
        if (!P.admits_disk(a, r2) || !P.admits_disk(b, r2)) {
          ADD_FAILURE() << cs.name << ": placement inside the range not admissible, w=" << w;
          continue;
        }
        ++inside;
        const auto d = D.decide({a, b});
        EXPECT_NE(d.verdict, two_finger::DiskVerdict::not_caging) << cs.name << " w=" << w << " " << d.method;
        const auto s = certify::certify_cage(P, {a, b}, r, so);
        EXPECT_NE(s.verdict, certify::CageVerdict::not_caging) << cs.name << " w=" << w << " (d0=" << d0 << ")";
        if (s.verdict != certify::CageVerdict::unknown && d.verdict != two_finger::DiskVerdict::undecided) ++compared;
      }
      if (c.limited_by == "collision") {
        ++collision_ends;
        // At the collision a moving disk touches P: at the far placement (display doubles) one
        // finger's distance to P is r up to rounding.
        const auto [a, b] = at_width(c, c.squeezing ? c.far_lo : c.far_hi);
        double dmin = INFINITY;
        for (std::size_t i = 0; i < P.size(); ++i)
          for (const Point2& f : {a, b})
            dmin = std::min(dmin, std::sqrt(squared_distance_point_segment(f, P.vertex(i), P.vertex(i + 1)).get_d()));
        EXPECT_NEAR(dmin, r, 1e-7 * (r + P.bbox().diagonal())) << cs.name;
        continue;
      }
      if (c.limited_by != "critical distance" || !std::isfinite(far_end) || far_end <= 0) continue;
      // Just outside the critical end: not squeezing (stretching) caging, so the decider never
      // reports that kind there, and decider and certifier agree wherever both decide.
      const double w_out = c.squeezing ? far_end + 0.02 * (far_end - d0) : far_end - 0.02 * (d0 - far_end);
      if (c.squeezing ? false : w_out <= 0) continue;
      const auto [a, b] = at_width(c, w_out);
      if (!P.admits_disk(a, r2) || !P.admits_disk(b, r2)) continue;
      ++outside;
      const auto d = D.decide({a, b});
      if (d.kind_known) {
        if (c.squeezing)
          EXPECT_TRUE(d.kind != two_finger::CageKind::squeezing && d.kind != two_finger::CageKind::both) << cs.name;
        else
          EXPECT_TRUE(d.kind != two_finger::CageKind::stretching && d.kind != two_finger::CageKind::both) << cs.name;
      }
      if (d.verdict == two_finger::DiskVerdict::undecided) continue;
      const auto s = certify::certify_cage(P, {a, b}, r, so);
      if (s.verdict == certify::CageVerdict::unknown) continue;
      ++compared;
      EXPECT_EQ(d.verdict == two_finger::DiskVerdict::caging, s.verdict == certify::CageVerdict::caging)
          << cs.name << " outside w=" << w_out << " " << d.method << "; certifier: " << s.reason;
    }
  }
  std::cout << "[disk capture] ranges with a known end " << ranges_known << ", inside placements " << inside
            << ", outside placements " << outside << ", compared with the certifier " << compared
            << ", collision ends " << collision_ends << "\n";
  EXPECT_GT(ranges_known, 10u);
  EXPECT_GT(inside, 20u);
  EXPECT_GT(outside, 5u);
  EXPECT_GT(compared, 5u);
}

TEST(DiskCaptureRanges, SmallRadiusApproachesPointFingerRanges) {
  std::mt19937_64 rng(test::test_seed(67));
  std::vector<std::pair<std::string, Polygon>> polys = {
      {"hourglass", example("hourglass")},
      {"C n26", test::load_shape("glyphs", "dejavusans-bold_u0043_C_n26.json")},
      {"star", test::random_star_polygon(rng, 16, 0.25, 1.0)}};
  std::size_t matched = 0;
  for (const auto& [name, P] : polys) {
    const double r = 1e-4 * P.bbox().diagonal();
    const auto q = two_finger::CagingQuery::build(P);
    const auto pr = two_finger::capture_ranges(P, q, grasps::immobilizing_grasps(P, 0, 0));
    const two_finger::DiskFingerDecider D(P, r);
    const auto dr = two_finger::disk_capture_ranges(P, r, D, grasps::immobilizing_grasps(P, r, r));
    for (const auto& pc : pr) {
      const Point2 u = pc.grasp.finger[0].contacts.at(0), v = pc.grasp.finger[1].contacts.at(0);
      const double pfar = pc.grasp.kind == grasps::GraspKind::squeezing ? pc.hi : pc.lo;
      if (!std::isfinite(pfar)) continue;
      for (const auto& c : dr) {
        if (c.end == two_finger::RangeEnd::unknown || (pc.grasp.kind == grasps::GraspKind::squeezing) != c.squeezing)
          continue;
        const Point2 cu = c.grasp.finger[0].centre, cv = c.grasp.finger[1].centre;
        auto near = [&](const Point2& x, const Point2& y) { return std::hypot(x.x - y.x, x.y - y.y) < 10 * r; };
        if (!((near(cu, u) && near(cv, v)) || (near(cu, v) && near(cv, u)))) continue;
        const double dfar = c.squeezing ? c.far_lo : c.far_hi;
        if (!std::isfinite(dfar)) continue;
        EXPECT_NEAR(c.grasp_distance, pc.grasp_distance, 4 * r) << name;
        EXPECT_NEAR(dfar, pfar, 0.01 * pfar + 1e3 * r) << name << " point range (" << pc.lo << ", " << pc.hi
                                                        << ") disk far [" << c.far_lo << ", " << c.far_hi << "]";
        ++matched;
        break;
      }
    }
    std::cout << "[disk capture R->0] " << name << ": " << pr.size() << " point ranges, " << dr.size()
              << " disk ranges, matched so far " << matched << "\n";
  }
  EXPECT_GE(matched, 3u);
}

TEST(DiskCaptureRanges, PulledBackImmobilizingGraspsCage) {
  std::mt19937_64 rng(test::test_seed(71));
  certify::SearchOptions so;
  so.time_limit_seconds = 0.2;
  so.max_cells = 200'000;
  std::size_t grasps_seen = 0, confirmed = 0, certifier_caging = 0;
  for (const auto& cs : cases(rng)) {
    const Polygon& P = cs.polygon;
    const two_finger::DiskFingerDecider D(P, cs.r);
    const auto eq = grasps::equilibrium_grasps(P, cs.r, cs.r);
    const auto ranges = two_finger::disk_capture_ranges(P, cs.r, D, grasps::immobilizing_grasps(P, cs.r, cs.r));
    for (const auto& c : ranges) {
      ++grasps_seen;
      // The theorem: never "not caging" at the pulled-back start, by either method.
      EXPECT_NE(c.start_verdict, two_finger::DiskVerdict::not_caging) << cs.name << " " << c.decider_method;
      if (c.end != two_finger::RangeEnd::unknown) ++confirmed;
      if (c.status.find("not admissible") != std::string::npos) continue;
      if (grasps_seen % 3 != 0) continue;  // the certifier on a third of them (time)
      const auto s = certify::certify_cage(P, {c.start_a, c.start_b}, cs.r, so);
      EXPECT_NE(s.verdict, certify::CageVerdict::not_caging) << cs.name;
      certifier_caging += s.verdict == certify::CageVerdict::caging;
    }
    const auto rep = two_finger::disk_cageability(P, cs.r, D, eq, ranges);
    if (!ranges.empty()) EXPECT_EQ(rep.answer, two_finger::Cageability::yes) << cs.name;
  }
  std::cout << "[disk capture theorem] grasps " << grasps_seen << ", decider-confirmed starts " << confirmed
            << ", certifier caging " << certifier_caging << "\n";
  EXPECT_GT(grasps_seen, 10u);
  EXPECT_GT(confirmed * 10, grasps_seen * 7);
}

TEST(DiskCaptureRanges, CageabilityWithoutImmobilizingGrasps) {
  std::mt19937_64 rng(test::test_seed(73));
  // Convex: never cageable by two fingers.
  const Polygon convex = test::random_convex_polygon(rng, 9);
  const double r = 0.05;
  const two_finger::DiskFingerDecider Dc(convex, r);
  const auto eqc = grasps::equilibrium_grasps(convex, r, r);
  const auto rc = two_finger::disk_capture_ranges(convex, r, Dc, grasps::immobilizing_grasps(convex, r, r));
  EXPECT_TRUE(rc.empty());
  EXPECT_EQ(two_finger::disk_cageability(convex, r, Dc, eqc, rc).answer, two_finger::Cageability::no);
  // The cup with a disk too large for its opening's walls to hold from inside... its squeezing
  // grasps exist; a rectangle with a notch has parallel edges: the answer is never "no" from
  // Lemma 3.2.6 when parallel edges are present and nothing is immobilizing.
  const Polygon rect = Polygon::from_vertices({{0, 0}, {4, 0}, {4, 1}, {0, 1}});
  const two_finger::DiskFingerDecider Dr(rect, 0.1);
  const auto eqr = grasps::equilibrium_grasps(rect, 0.1, 0.1);
  const auto rr = two_finger::disk_capture_ranges(rect, 0.1, Dr, grasps::immobilizing_grasps(rect, 0.1, 0.1));
  EXPECT_TRUE(rr.empty());
  EXPECT_TRUE(two_finger::has_parallel_edges(rect));
  EXPECT_EQ(two_finger::disk_cageability(rect, 0.1, Dr, eqr, rr).answer, two_finger::Cageability::no);  // convex
  // A non-convex L (parallel edges, no immobilizing disk grasp at this radius?): whatever the
  // grasps, the rule never answers "no" through Lemma 3.2.6 with parallel edges.
  const Polygon L = Polygon::from_vertices({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}});
  const two_finger::DiskFingerDecider Dl(L, 0.1);
  const auto eql = grasps::equilibrium_grasps(L, 0.1, 0.1);
  const auto rl = two_finger::disk_capture_ranges(L, 0.1, Dl, grasps::immobilizing_grasps(L, 0.1, 0.1));
  const auto repl = two_finger::disk_cageability(L, 0.1, Dl, eql, rl);
  EXPECT_TRUE(repl.parallel_edges);
  if (rl.empty() && repl.family_cages == 0) EXPECT_EQ(repl.answer, two_finger::Cageability::unknown) << repl.reason;
  // Bad radii.
  EXPECT_THROW(two_finger::disk_capture_ranges(L, -1, Dl, eql), InputError);
  EXPECT_THROW(two_finger::disk_capture_ranges(L, std::nan(""), Dl, eql), InputError);
}

TEST(DiskCaptureRanges, FlaskSlotHalfWidthMatters) {
  // The flask's slot is 1 wide. At R = 0.55 a disk in the cavity cannot leave it (a bounded
  // pocket of F_R): the squeezing grasp through the slot (inner centre touching both slot
  // corners from below) cages for every admissible pull, and its range ends exactly where the
  // inner disk reaches the cavity floor: width 1.458... + 2·(8.77 - 1.55) ≈ 15.9. At R = 0.45
  // the disk passes the slot and no such grasp exists.
  const Polygon P = example("flask");
  {
    const double r = 0.55;
    const two_finger::DiskFingerDecider D(P, r);
    const auto ranges = two_finger::disk_capture_ranges(P, r, D, grasps::immobilizing_grasps(P, r, r));
    int pocket = 0;
    for (const auto& c : ranges) {
      if (!c.critical_infinite) continue;
      ++pocket;
      if (!c.squeezing || c.grasp_distance > 2) continue;
      EXPECT_EQ(c.end, two_finger::RangeEnd::exact);
      EXPECT_EQ(c.limited_by, "collision");
      const double below = std::min(c.grasp.finger[0].centre.y, c.grasp.finger[1].centre.y);
      EXPECT_NEAR(c.far_lo, c.grasp_distance + 2 * (below - 1.55), 1e-6);
      EXPECT_LE(c.far_lo, c.far_hi);
    }
    EXPECT_GE(pocket, 1);
  }
  {
    const double r = 0.45;
    const two_finger::DiskFingerDecider D(P, r);
    const auto ranges = two_finger::disk_capture_ranges(P, r, D, grasps::immobilizing_grasps(P, r, r));
    for (const auto& c : ranges) EXPECT_FALSE(c.critical_infinite);
    for (const auto& c : ranges) EXPECT_FALSE(c.squeezing && c.grasp_distance < 2);
  }
}
