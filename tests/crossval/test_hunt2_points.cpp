// SPDX-License-Identifier: GPL-3.0-or-later
// Session-6 hunt (docs/testing.md, finding 5), point fingers: `cagekit query` on the shared
// country outlines with hundreds and thousands of vertices, two and three fingers exactly on
// vertices, on exact edge midpoints, on the extension of an edge beyond its end (collinear with
// it), just outside and free, re-queried under maps that are exact in double: a quarter turn,
// a mirror (the file then clockwise), 2^k scalings, the reversed vertex order, another start
// vertex, every edge split at its midpoint where that is a double, and every permutation of the
// fingers. Any verdict change, any valid line without a verdict, and any disagreement with
// `check` where it decides is a bug. Always on: two countries with n = 200, 100 lines each (48 s wall on the loaded machine);
// CAGEKIT_HUNT2_SWEEP=1 runs the 15 countries with 150 <= n <= 250, 400 lines each (not timed; n ~ 1000 costs seconds per three-finger line) (scripts/hunt2_points.py
// is the same hunt in Python, for other binaries).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>

#include "cagekit/geometry/predicates.hpp"
#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

bool sweep() { return std::getenv("CAGEKIT_HUNT2_SWEEP") != nullptr; }

bool is_verdict(const std::string& s) { return s == "caging" || s == "not-caging"; }

// Exact double midpoint of a and b, if it is one (a + b rounds at most once; halving is exact).
std::optional<Point2> exact_mid(const Point2& a, const Point2& b) {
  const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
  if (to_exact(m.x) * 2 != to_exact(a.x) + to_exact(b.x) || to_exact(m.y) * 2 != to_exact(a.y) + to_exact(b.y))
    return std::nullopt;
  return m;
}

std::vector<Point2> placements(const Polygon& p, std::mt19937_64& rng) {
  const auto& v = p.vertices();
  const std::size_t n = v.size();
  std::vector<Point2> out;
  const auto& bb = p.bbox();
  const double diag = std::hypot(bb.xmax - bb.xmin, bb.ymax - bb.ymin);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = v[(i + n - 1) % n], b = v[i], c = v[(i + 1) % n];
    out.push_back(b);
    if (auto m = exact_mid(b, c)) out.push_back(*m);
    for (int k : {1, 4}) {  // on the line of edge (a, b), beyond b: exact when the sum is
      const Point2 e{b.x + std::ldexp(b.x - a.x, -k), b.y + std::ldexp(b.y - a.y, -k)};
      if (to_exact(e.x) == to_exact(b.x) + (to_exact(b.x) - to_exact(a.x)) / (1 << k) &&
          to_exact(e.y) == to_exact(b.y) + (to_exact(b.y) - to_exact(a.y)) / (1 << k))
        out.push_back(e);
    }
    const double dx = c.x - b.x, dy = c.y - b.y, l = std::hypot(dx, dy);
    for (double eps : {1e-3, 1e-6})
      out.push_back({(b.x + c.x) / 2 + eps * diag * dy / l, (b.y + c.y) / 2 - eps * diag * dx / l});
  }
  std::uniform_real_distribution<double> ux(bb.xmin - 0.2 * diag, bb.xmax + 0.2 * diag),
      uy(bb.ymin - 0.2 * diag, bb.ymax + 0.2 * diag);
  for (int k = 0; k < 100; ++k) out.push_back({ux(rng), uy(rng)});
  std::vector<Point2> ok;
  for (const auto& q : out)
    if (p.locate(q) >= 0) ok.push_back(q);
  return ok;
}

struct Map {
  std::string name;
  std::function<std::vector<Point2>(const std::vector<Point2>&)> polygon;
  std::function<Point2(const Point2&)> finger;
};

std::vector<Map> exact_maps() {
  auto same = [](const Point2& q) { return q; };
  return {
      {"rot90", [](auto v) { for (auto& q : v) q = {-q.y, q.x}; return v; }, [](const Point2& q) { return Point2{-q.y, q.x}; }},
      {"mirror", [](auto v) { for (auto& q : v) q = {-q.x, q.y}; return v; }, [](const Point2& q) { return Point2{-q.x, q.y}; }},
      {"scale2^-7", [](auto v) { for (auto& q : v) q = {std::ldexp(q.x, -7), std::ldexp(q.y, -7)}; return v; },
       [](const Point2& q) { return Point2{std::ldexp(q.x, -7), std::ldexp(q.y, -7)}; }},
      {"scale2^9", [](auto v) { for (auto& q : v) q = {std::ldexp(q.x, 9), std::ldexp(q.y, 9)}; return v; },
       [](const Point2& q) { return Point2{std::ldexp(q.x, 9), std::ldexp(q.y, 9)}; }},
      {"reversed", [](auto v) { std::reverse(v.begin(), v.end()); return v; }, same},
      {"start", [](auto v) { std::rotate(v.begin(), v.begin() + v.size() / 3, v.end()); return v; }, same},
      {"split", [](const std::vector<Point2>& v) {
         std::vector<Point2> s;
         for (std::size_t i = 0; i < v.size(); ++i) {
           s.push_back(v[i]);
           if (auto m = exact_mid(v[i], v[(i + 1) % v.size()])) s.push_back(*m);
         }
         return s;
       }, same},
  };
}

struct Tally {
  std::size_t lines = 0, caging = 0, compared_maps = 0, compared_check = 0;
};

void hunt_one(const std::string& file, std::size_t nlines, std::size_t ncheck, std::mt19937_64& rng, Tally& t) {
  const Polygon p = test::load_shape("countries", file);
  const std::vector<Point2> v = p.vertices();
  const auto cand = placements(p, rng);
  ASSERT_GT(cand.size(), 10u);
  std::uniform_int_distribution<std::size_t> uc(0, cand.size() - 1), uv(0, v.size() - 1), ustep(2, 6);
  std::vector<std::vector<Point2>> hands;
  for (std::size_t i = 0; i < nlines; ++i) {
    if (i % 4 == 0) {  // two vertices a few apart: local pinches across a bay or a peninsula
      const std::size_t j = uv(rng);
      hands.push_back({v[j], v[(j + ustep(rng)) % v.size()]});
    } else {
      hands.push_back({cand[uc(rng)], cand[uc(rng)]});
      if (i % 2 == 1) hands.back().push_back(cand[uc(rng)]);
    }
  }
  std::vector<std::string> lines;
  for (const auto& h : hands) lines.push_back(line_of(h));
  const std::string poly = write_json(v, "country");
  const auto q = run_lines("query", poly, {}, lines);
  EXPECT_EQ(q.exit_code, 0) << file << ": " << q.err;
  ASSERT_EQ(q.out.size(), lines.size()) << file << ": " << q.err;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_TRUE(is_verdict(q.out[i])) << "echo '" << lines[i] << "' | cagekit query " << poly << " -> " << q.out[i];
    t.caging += q.out[i] == "caging";
  }
  t.lines += lines.size();
  for (const auto& m : exact_maps()) {
    const std::string mpoly = write_json(m.polygon(v), "country-" + m.name);
    std::vector<std::string> ml;
    for (const auto& h : hands) {
      std::vector<Point2> g;
      for (const auto& f : h) g.push_back(m.finger(f));
      ml.push_back(line_of(g));
    }
    const auto r = run_lines("query", mpoly, {}, ml);
    ASSERT_EQ(r.out.size(), ml.size()) << file << " " << m.name << ": " << r.err;
    for (std::size_t i = 0; i < ml.size(); ++i, ++t.compared_maps)
      EXPECT_EQ(r.out[i], q.out[i]) << m.name << ": echo '" << lines[i] << "' | cagekit query " << poly << "  vs  echo '"
                                    << ml[i] << "' | cagekit query " << mpoly;
  }
  // every permutation of the fingers
  std::vector<std::string> pl, expect;
  for (std::size_t i = 0; i < hands.size(); ++i) {
    std::vector<int> idx(hands[i].size());
    for (std::size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int>(k);
    while (std::next_permutation(idx.begin(), idx.end())) {
      std::vector<Point2> g;
      for (int k : idx) g.push_back(hands[i][k]);
      pl.push_back(line_of(g));
      expect.push_back(q.out[i]);
    }
  }
  const auto pr = run_lines("query", poly, {}, pl);
  ASSERT_EQ(pr.out.size(), pl.size()) << file << ": " << pr.err;
  for (std::size_t i = 0; i < pl.size(); ++i, ++t.compared_maps)
    EXPECT_EQ(pr.out[i], expect[i]) << "permutation: echo '" << pl[i] << "' | cagekit query " << poly;
  // check (sound when it decides) on every caging line and some others
  std::vector<std::string> cl, cq;
  for (std::size_t i = 0; i < lines.size() && cl.size() < ncheck; ++i)
    if (q.out[i] == "caging" || i % 5 == 0) {
      cl.push_back(lines[i]);
      cq.push_back(q.out[i]);
    }
  const auto k = run_lines("check", poly, {"--budget", "0.3"}, cl);
  ASSERT_EQ(k.out.size(), cl.size()) << file << ": " << k.err;
  for (std::size_t i = 0; i < cl.size(); ++i) {
    if (!is_verdict(k.out[i])) continue;
    ++t.compared_check;
    EXPECT_EQ(cq[i], k.out[i]) << "echo '" << cl[i] << "' | cagekit query " << poly << " (check says " << k.out[i] << ")";
  }
}

}  // namespace

TEST(Hunt2Points, CountriesKeepVerdictsUnderExactMapsAndAgreeWithCheck) {
  std::mt19937_64 rng(test::test_seed(61));
  std::vector<std::string> files = {"italy_ITA_n200.json", "japan_JPN_n200.json"};
  std::size_t nlines = 100, ncheck = 20;
  if (sweep()) {
    files.clear();
    for (const auto& f : test::shape_files("countries", 150, 250)) files.push_back(f.substr(f.rfind('/') + 1));
    nlines = 400;
    ncheck = 60;
  }
  Tally t;
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    hunt_one(f, nlines, ncheck, rng, t);
  }
  std::printf("[hunt2-points] %zu polygons, %zu lines (%zu caging), %zu re-queries under exact maps and permutations, "
              "%zu compared with check\n",
              files.size(), t.lines, t.caging, t.compared_maps, t.compared_check);
  EXPECT_GT(t.caging, 0u);
}
