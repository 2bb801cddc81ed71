// SPDX-License-Identifier: GPL-3.0-or-later
// Two disk fingers of radii r != s (two_finger/unequal_disks.hpp; docs/two-finger.md, "Unequal
// radii"): the decider against the certifying search with one radius per finger (what
// `cagekit check --radius R --radius2 S` runs) on glyphs, random star polygons, a slot and a
// pocket, with 0 disagreements wherever both are decisive; swapping (a, r) with (b, s) keeps the
// verdict; r = s agrees with the equal-radius decider; and the CLI end to end.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "cagekit/two_finger/unequal_disks.hpp"
#include "support/test_support.hpp"

namespace cagekit::two_finger {
namespace {

Polygon slot_bar() {
  return Polygon::from_vertices({{-10, -3}, {10, -3}, {10, 3}, {0.5, 3}, {0.5, 1}, {8, 1}, {8, -1},
                                 {-8, -1}, {-8, 1}, {-0.5, 1}, {-0.5, 3}, {-10, 3}});
}
Polygon pocket_block() {
  return Polygon::from_vertices({{0, 0}, {10, 0}, {10, 10}, {5.5, 10}, {5.5, 8}, {7, 8}, {7, 3},
                                 {3, 3}, {3, 8}, {4.5, 8}, {4.5, 10}, {0, 10}});
}

struct Shape {
  std::string name;
  Polygon p;
  double r, s;
};

std::vector<Shape> shapes(std::mt19937_64& rng) {
  std::vector<Shape> out;
  for (const char* f : {"dejavusans_u0055_U_n30.json", "dejavusans_u0053_S_n30.json", "dejavusans_u0032_two_n32.json",
                        "dejavusans-bold_u0043_C_n26.json", "dejavusans-bold_u0035_five_n30.json",
                        "dejavusans-bold_u002A_asterisk_n18.json", "dejavusans-bold_u0037_seven_n7.json",
                        "dejavusans-bold_u003C_less_n7.json"})
    out.push_back({f, test::load_shape("glyphs", f), 0.5, 1.5});
  for (int k = 0; k < 2; ++k) {
    // Random non-convex stars of radius ~1, scaled to ~50 so the radii match the glyphs'.
    const Polygon star = test::random_star_polygon(rng, 12);
    std::vector<Point2> v;
    for (const Point2& q : star.vertices()) v.push_back({q.x * 50, q.y * 50});
    out.push_back({"star" + std::to_string(k), Polygon::from_vertices(v), 0.5, 1.5});
  }
  out.push_back({"slot", slot_bar(), 0.3, 0.6});
  out.push_back({"pocket", pocket_block(), 0.3, 1.0});
  return out;
}

certify::SearchOptions oracle_budget() {
  certify::SearchOptions o;
  o.max_cells = 150'000;
  o.time_limit_seconds = 0;  // deterministic
  return o;
}

// Placements: pulled-back immobilizing grasps of (r, s) (likely cages) and the same pulled far
// (likely not), then random admissible pairs near P.
std::vector<std::pair<Point2, Point2>> placements(std::mt19937_64& rng, const Shape& sh, std::size_t count) {
  std::vector<std::pair<Point2, Point2>> out;
  const Exact r2 = to_exact(sh.r) * to_exact(sh.r), s2 = to_exact(sh.s) * to_exact(sh.s);
  const auto imm = grasps::immobilizing_grasps(sh.p, sh.r, sh.s);
  for (const auto& g : imm.grasps) {
    if (g.family || out.size() + 2 > count / 3) continue;
    const Point2 c0 = g.finger[0].centre, c1 = g.finger[1].centre;
    const double sign = g.kind == grasps::GraspKind::squeezing ? 1.0 : -1.0;
    for (double t : {1e-3, 0.08}) {
      const double ex = c0.x - c1.x, ey = c0.y - c1.y;
      const Point2 a{c0.x + sign * t * ex, c0.y + sign * t * ey}, b{c1.x - sign * t * ex, c1.y - sign * t * ey};
      if (sh.p.admits_disk(a, r2) && sh.p.admits_disk(b, s2)) out.push_back({a, b});
    }
  }
  const BoundingBox bb = sh.p.bbox();
  const double pad = 0.1 * bb.diagonal();
  std::uniform_real_distribution<double> ux(bb.xmin - pad, bb.xmax + pad), uy(bb.ymin - pad, bb.ymax + pad);
  for (int guard = 0; out.size() < count && guard < 100000; ++guard) {
    const Point2 a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
    if (sh.p.admits_disk(a, r2) && sh.p.admits_disk(b, s2)) out.push_back({a, b});
  }
  return out;
}

bool definite(DiskVerdict v) { return v != DiskVerdict::undecided; }
certify::CageVerdict as_certify(DiskVerdict v) {
  return v == DiskVerdict::caging ? certify::CageVerdict::caging : certify::CageVerdict::not_caging;
}

TEST(UnequalRadii, AgreesWithTheCertifierAndIsSymmetric) {
  std::mt19937_64 rng(test::test_seed(20261214));
  std::size_t total = 0, decided = 0, oracle_decisive = 0, compared = 0, caging = 0;
  for (const Shape& sh : shapes(rng)) {
    const UnequalDiskDecider d(sh.p, sh.r, sh.s);
    const UnequalDiskDecider swapped(sh.p, sh.s, sh.r);
    for (const auto& [a, b] : placements(rng, sh, 30)) {
      ++total;
      const auto v = d.decide(a, b);
      const auto w = swapped.decide(b, a);
      // Swapping the fingers with their radii is the same hand.
      if (definite(v.verdict) && definite(w.verdict))
        EXPECT_EQ(v.verdict, w.verdict) << sh.name << " (" << a.x << ", " << a.y << ") (" << b.x << ", " << b.y << ")";
      const auto o = certify::certify_cage(sh.p, {a, b}, std::vector<double>{sh.r, sh.s}, oracle_budget());
      decided += definite(v.verdict);
      oracle_decisive += o.verdict != certify::CageVerdict::unknown;
      caging += v.verdict == DiskVerdict::caging || o.verdict == certify::CageVerdict::caging;
      if (definite(v.verdict) && o.verdict != certify::CageVerdict::unknown) {
        ++compared;
        EXPECT_EQ(as_certify(v.verdict), o.verdict)
            << sh.name << " r " << sh.r << " s " << sh.s << " a (" << a.x << ", " << a.y << ") b (" << b.x << ", "
            << b.y << "): decider " << v.method << "; certifier " << o.reason;
      }
    }
  }
  RecordProperty("placements", static_cast<int>(total));
  RecordProperty("decided", static_cast<int>(decided));
  RecordProperty("compared", static_cast<int>(compared));
  std::cout << "unequal radii: " << total << " placements, decider decided " << decided << ", certifier decisive "
            << oracle_decisive << ", compared " << compared << ", caging " << caging << "\n";
  EXPECT_GE(total, 300u);
  EXPECT_GE(compared, total / 2);  // the comparison is not vacuous
  EXPECT_GE(caging, 10u);          // and it sees cages
}

TEST(UnequalRadii, EqualRadiiMatchTheEqualRadiusDecider) {
  std::mt19937_64 rng(test::test_seed(77));
  const Polygon u = test::load_shape("glyphs", "dejavusans_u0055_U_n30.json");
  const UnequalDiskDecider d(u, 1.0, 1.0);
  const DiskFingerDecider e(u, 1.0);
  Shape sh{"U", u, 1.0, 1.0};
  int n = 0;
  for (const auto& [a, b] : placements(rng, sh, 40)) {
    const auto v = d.decide(a, b);
    const auto w = e.decide({a, b});
    if (definite(v.verdict) && definite(w.verdict)) EXPECT_EQ(v.verdict, w.verdict);
    // The r = s decider is the equal-radius one plus theorems: it decides at least as often.
    if (definite(w.verdict)) EXPECT_TRUE(definite(v.verdict));
    ++n;
  }
  EXPECT_GE(n, 30);
}

TEST(UnequalRadii, TheoremsAndBadInput) {
  const Polygon sq = Polygon::from_vertices({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const UnequalDiskDecider c(sq, 0.5, 2);
  const auto v = c.decide({-0.5, 2}, {6, 2});
  EXPECT_EQ(v.verdict, DiskVerdict::not_caging);
  EXPECT_NE(v.method.find("convex"), std::string::npos);
  // Finger b (radius 2) would overlap the square at x = 5.
  EXPECT_THROW(c.decide({-0.5, 2}, {5, 2}), InputError);
  EXPECT_THROW(UnequalDiskDecider(sq, -1, 1), InputError);
  // The big finger in the pocket cages; the small one does not by itself.
  const UnequalDiskDecider pk(pocket_block(), 0.3, 1.0);
  EXPECT_EQ(pk.decide({20, 20}, {5, 5.5}).verdict, DiskVerdict::caging);
  EXPECT_NE(pk.decide({5, 5.5}, {20, 20}).verdict, DiskVerdict::caging);
}

TEST(UnequalRadii, CliQueryMatchesCheck) {
  const std::string u = test::shapes_dir() + "/glyphs/dejavusans_u0055_U_n30.json";
  // Line 3: finger b (radius 1) overlaps the U's bottom; line 4: three fingers.
  const std::string lines = "0 -27 0 -38.5\n-40 0 40 0\n0 -28 0 -38.2\n-18 20 18 20 0 45\n";
  const auto q = test::run_cli({"query", u, "--radius", "0.5", "--radius2", "1"}, lines);
  const auto c = test::run_cli({"check", u, "--radius", "0.5", "--radius2", "1"}, lines);
  EXPECT_EQ(q.exit_code, 2);  // invalid lines present
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_EQ(q.out,
            "caging\nnot-caging\ninvalid: finger b penetrates the polygon (--radius2)\n"
            "invalid: --radius2 applies to two-finger lines only (three fingers need one radius)\n");
  std::istringstream qs(q.out), cs(c.out);
  std::string ql, cl;
  for (int k = 0; k < 2 && std::getline(qs, ql) && std::getline(cs, cl); ++k) EXPECT_EQ(ql, cl) << "line " << k;
  // Swapped fingers and radii: the same verdicts.
  const auto sw = test::run_cli({"query", u, "--radius", "1", "--radius2", "0.5"}, "0 -38.5 0 -27\n40 0 -40 0\n");
  EXPECT_EQ(sw.out, "caging\nnot-caging\n");
  // two-finger answers unequal radii (grasps; capture ranges unknown with a reason).
  const auto tf = test::run_cli({"two-finger", u, "--radius", "0.5", "--radius2", "1", "--json"});
  EXPECT_EQ(tf.exit_code, 0) << tf.err;
  EXPECT_NE(tf.out.find("\"radius2\":1.0"), std::string::npos) << tf.out;
  EXPECT_NE(tf.out.find("not implemented"), std::string::npos);
}

}  // namespace
}  // namespace cagekit::two_finger
