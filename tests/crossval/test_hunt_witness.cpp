// SPDX-License-Identifier: GPL-3.0-or-later
// Hunt for wrong verdicts, part 4: every `not-caging` of `cagekit check` comes with an escape
// motion (`--json --witness`); earlier tests re-verified two-finger witnesses through the
// library. Here the witnesses of three-finger lines (and two-finger ones, point and disk
// fingers) on the hand shapes are re-checked from the command line output alone: dense sampling
// of the piecewise-linear pose path with the exact admissibility test of the moved fingers
// (Polygon::admits_disk), and the last pose must be in the escape shell of docs/certifier.md
// (|R(θ)c + t − g| > ρ_f + R_c: from there a translation takes P to infinity).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "cagekit/geometry/kernel.hpp"
#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

struct Pose {
  double x, y, theta;
};

// Fingers seen from the polygon frame at pose q: f' = R(-θ)(f - t).
Point2 to_frame(const Point2& f, const Pose& q) {
  const double c = std::cos(q.theta), s = std::sin(q.theta);
  const double dx = f.x - q.x, dy = f.y - q.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

// Largest penetration depth / diag(P) of a finger over the sampled path (0: none).
double worst_depth(const Polygon& p, const std::vector<Point2>& f, double r, const std::vector<Pose>& path) {
  const double diag = p.bbox().diagonal();
  const Exact r2 = to_exact(r) * to_exact(r);
  double reach = 0;
  for (const auto& g : f)
    for (const auto& q : path) reach = std::max(reach, std::hypot(g.x - q.x, g.y - q.y));
  double worst = 0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose &a = path[i], &b = path[i + 1];
    const double move = std::abs(b.x - a.x) + std::abs(b.y - a.y) + std::abs(b.theta - a.theta) * reach;
    const int steps = std::min(20000, std::max(4, static_cast<int>(std::ceil(move / (2e-3 * diag)))));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      const Pose q{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.theta + (b.theta - a.theta) * t};
      for (const auto& g : f) {
        const Point2 h = to_frame(g, q);
        if (p.admits_disk(h, r2)) continue;
        const double d = std::sqrt(to_double(p.squared_distance_to_boundary(h)));
        worst = std::max(worst, (p.locate(h) < 0 ? d + r : r - d) / diag);
      }
    }
  }
  return worst;
}

// The last pose in the escape shell (docs/certifier.md, "Escape shell"), with a relative slack.
bool in_shell(const Polygon& p, const std::vector<Point2>& f, double r, const Pose& q) {
  const auto& bb = p.bbox();
  const Point2 c{(bb.xmin + bb.xmax) / 2, (bb.ymin + bb.ymax) / 2};
  double rc = 0;
  for (const auto& v : p.vertices()) rc = std::max(rc, std::hypot(v.x - c.x, v.y - c.y));
  double gx0 = f[0].x, gx1 = f[0].x, gy0 = f[0].y, gy1 = f[0].y;
  for (const auto& g : f) gx0 = std::min(gx0, g.x), gx1 = std::max(gx1, g.x), gy0 = std::min(gy0, g.y), gy1 = std::max(gy1, g.y);
  const Point2 g{(gx0 + gx1) / 2, (gy0 + gy1) / 2};
  double rf = 0;
  for (const auto& h : f) rf = std::max(rf, std::hypot(h.x - g.x, h.y - g.y));
  rf += r;
  const double cs = std::cos(q.theta), sn = std::sin(q.theta);
  const Point2 placed{cs * c.x - sn * c.y + q.x, sn * c.x + cs * c.y + q.y};
  return std::hypot(placed.x - g.x, placed.y - g.y) > (rf + rc) * (1 - 1e-9);
}

}  // namespace

TEST(HuntWitness, EscapeMotionsOfCheckAreCollisionFreeAndReachTheShell) {
  std::mt19937_64 rng(test::test_seed(31));
  std::size_t witnesses = 0, three = 0, disks = 0;
  for (const auto& s : hunt_shapes()) {
    const Polygon p = Polygon::from_vertices(s.v);
    const std::string file = write_json(s.v, s.name);
    const auto c = candidates(p, rng);
    std::uniform_int_distribution<std::size_t> u(0, c.size() - 1);
    for (const double r : {0.0, 1.0 / 32}) {
      std::vector<std::string> lines;
      for (int k = 0; k < 14; ++k) {
        std::vector<Point2> f;
        const int m = k < 4 ? 2 : 3;
        while (static_cast<int>(f.size()) < m) {
          const Point2 q = c[u(rng)];
          if (p.admits_disk(q, to_exact(r) * to_exact(r))) f.push_back(q);
        }
        lines.push_back(line_of(f));
      }
      const auto k = run_lines("check", file, {"--json", "--witness", "--budget", "0.5", "--radius", fmt(r)}, lines);
      ASSERT_EQ(k.out.size(), lines.size()) << s.name << ": " << k.err;
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto j = nlohmann::json::parse(k.out[i]);
        if (j.at("verdict") != "not-caging") continue;
        std::vector<Pose> path;
        for (const auto& e : j.at("escape_path")) path.push_back({e[0].get<double>(), e[1].get<double>(), e[2].get<double>()});
        ASSERT_GE(path.size(), 1u) << s.name << " '" << lines[i] << "'";
        const auto f = parse_line(lines[i]);
        ++witnesses;
        three += f.size() == 3;
        disks += r > 0;
        const std::string where =
            s.name + ": echo '" + lines[i] + "' | cagekit check " + file + " --json --witness --radius " + fmt(r);
        EXPECT_EQ(path.front().x, 0.0) << where;
        EXPECT_EQ(path.front().y, 0.0) << where;
        EXPECT_EQ(path.front().theta, 0.0) << where;
        EXPECT_LT(worst_depth(p, f, r, path), 1e-9) << where;
        EXPECT_TRUE(in_shell(p, f, r, path.back())) << where << " (last pose " << path.back().x << ", " << path.back().y
                                                    << ", " << path.back().theta << ")";
      }
    }
  }
  std::printf("[hunt-witness] %zu escape motions re-checked (%zu three-finger, %zu disk fingers)\n", witnesses, three, disks);
  EXPECT_GT(three, 100u);
  EXPECT_GT(disks, 50u);
}
