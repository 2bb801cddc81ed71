// SPDX-License-Identifier: GPL-3.0-or-later
// Hunt for wrong verdicts, part 1 (point fingers, through the command line): a verdict of
// `cagekit query` must not depend on how the same polygon is written down, nor on the names or
// the order of the fingers, nor on the order of the lines in a batch, nor on exact similarity
// maps of the scene (design notes, "Facts that make good tests"). Not covered before: the
// same polygon re-encoded (another start vertex, clockwise, every edge split at its midpoint by
// a collinear vertex — fingers at edge midpoints then sit exactly on vertices —, a repeated
// closing vertex, a duplicated vertex, WKT, GeoJSON Feature), batch order, `--json` against the
// plain words, and on hand shapes a suite author would use (T, E, S, star, arrow, dumbbell, bowl,
// regular-ish octagon/hexagon, plus, ...). All coordinates are dyadic, so every map is exact.
// Also: two-finger lines placed at *exactly* a critical distance reported by query (rational
// squares written as sums of two dyadic squares), where the verdict must be not-caging (the
// caging set of Thm 3.2.2 is open: at d_max a squeezing pair reaches the saddle), and the JSON
// detail must be consistent with the verdict for every line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "cagekit/geometry/kernel.hpp"
#include "support/test_support.hpp"
#include "test_hunt_util.hpp"

using namespace cagekit;
using namespace cagekit::hunt;

namespace {

struct Variant {
  std::string name;
  std::string file;
  std::function<Point2(const Point2&)> map;
};

std::vector<Variant> variants(const std::vector<Point2>& v) {
  const auto id = [](const Point2& p) { return p; };
  std::vector<Variant> out;
  const std::size_t n = v.size();
  std::vector<Point2> rot(v.begin() + 2, v.end());
  rot.insert(rot.end(), v.begin(), v.begin() + 2);
  out.push_back({"start vertex 2", write_json(rot), id});
  out.push_back({"clockwise", write_json(std::vector<Point2>(v.rbegin(), v.rend())), id});
  std::vector<Point2> sub;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = v[i], b = v[(i + 1) % n];
    sub.push_back(a);
    sub.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
  }
  out.push_back({"edges split at midpoints", write_json(sub), id});
  std::vector<Point2> closing = v;
  closing.push_back(v.front());
  out.push_back({"repeated closing vertex", write_json(closing), id});
  std::vector<Point2> dup = v;
  dup.insert(dup.begin() + 1, v[1]);
  out.push_back({"duplicated vertex", write_json(dup), id});
  out.push_back({"WKT", write_wkt(v), id});
  out.push_back({"GeoJSON Feature", write_geojson_feature(v), id});
  auto mapped = [&](const char* name, std::function<Point2(const Point2&)> f, bool reverse) {
    std::vector<Point2> w;
    for (const auto& p : v) w.push_back(f(p));
    if (reverse) std::reverse(w.begin(), w.end());
    out.push_back({name, write_json(w), f});
  };
  mapped("translate (1024, -2048)", [](const Point2& p) { return Point2{p.x + 1024, p.y - 2048}; }, false);
  mapped("rot90", [](const Point2& p) { return Point2{-p.y, p.x}; }, false);
  mapped("mirror x", [](const Point2& p) { return Point2{-p.x, p.y}; }, false);  // file becomes clockwise
  mapped("scale 2^-3", [](const Point2& p) { return Point2{std::ldexp(p.x, -3), std::ldexp(p.y, -3)}; }, false);
  mapped("scale 2^5 + rot270", [](const Point2& p) { return Point2{std::ldexp(p.y, 5), -std::ldexp(p.x, 5)}; }, false);
  return out;
}

std::string mapped_line(const std::string& l, const std::function<Point2(const Point2&)>& f) {
  auto pts = parse_line(l);
  for (auto& p : pts) p = f(p);
  return line_of(pts);
}

// Lines of P: `want` caging and `want` not-caging lines of 2 and 3 fingers each (as many as
// found among random picks from the candidates), decided by this tree's query.
std::vector<std::string> pick_lines(const std::string& file, const Polygon& p, std::mt19937_64& rng,
                                    std::size_t want, std::size_t* caging) {
  const auto c = candidates(p, rng);
  std::uniform_int_distribution<std::size_t> u(0, c.size() - 1);
  std::vector<std::string> all;
  for (std::size_t k = 0; k < 2000; ++k) {
    std::vector<Point2> f;
    const std::size_t m = k < 800 ? 2 : 3;
    while (f.size() < m) f.push_back(c[u(rng)]);
    all.push_back(line_of(f));
  }
  const auto b = run_lines("query", file, {}, all);
  EXPECT_EQ(b.exit_code, 0) << file << ": " << b.err;
  EXPECT_EQ(b.out.size(), all.size()) << file;
  std::vector<std::string> out;
  std::size_t cg[2] = {0, 0}, nc[2] = {0, 0};
  for (std::size_t i = 0; i < std::min(all.size(), b.out.size()); ++i) {
    const int three = i >= 800;
    if (b.out[i] == "caging" && cg[three] < want) {
      ++cg[three];
      out.push_back(all[i]);
    } else if (b.out[i] == "not-caging" && nc[three] < want) {
      ++nc[three];
      out.push_back(all[i]);
    }
  }
  *caging += cg[0] + cg[1];
  return out;
}

std::vector<std::string> permutations_of(const std::string& l) {
  auto f = parse_line(l);
  std::vector<int> idx(f.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  std::vector<std::string> out;
  while (std::next_permutation(idx.begin(), idx.end())) {  // skips the identity
    std::vector<Point2> g;
    for (int i : idx) g.push_back(f[i]);
    out.push_back(line_of(g));
  }
  return out;
}

}  // namespace

TEST(HuntInvariance, ReencodedPolygonsMapsPermutationsAndBatchOrderKeepVerdicts) {
  std::mt19937_64 rng(test::test_seed(20261214));
  std::size_t compared = 0, caging = 0;
  for (const auto& s : hunt_shapes()) {
    const std::string file = write_json(s.v, s.name);
    const Polygon p = Polygon::from_vertices(s.v);
    const auto lines = pick_lines(file, p, rng, 25, &caging);
    ASSERT_FALSE(lines.empty()) << s.name;
    const auto base = run_lines("query", file, {}, lines);
    ASSERT_EQ(base.out.size(), lines.size()) << s.name << ": " << base.err;
    EXPECT_EQ(base.exit_code, 0) << s.name;

    for (const auto& var : variants(s.v)) {
      std::vector<std::string> ml;
      for (const auto& l : lines) ml.push_back(mapped_line(l, var.map));
      const auto r = run_lines("query", var.file, {}, ml);
      ASSERT_EQ(r.out.size(), lines.size()) << s.name << " / " << var.name << ": " << r.err;
      EXPECT_EQ(r.exit_code, 0) << s.name << " / " << var.name;
      for (std::size_t i = 0; i < lines.size(); ++i, ++compared)
        EXPECT_EQ(r.out[i], base.out[i]) << s.name << " / " << var.name << ": echo '" << ml[i] << "' | cagekit query "
                                         << var.file << "   (original: '" << lines[i] << "' on " << file << ")";
    }

    // Renaming the fingers: every permutation in one batch.
    std::vector<std::string> perm;
    std::vector<std::size_t> of;
    for (std::size_t i = 0; i < lines.size(); ++i)
      for (const auto& q : permutations_of(lines[i])) {
        perm.push_back(q);
        of.push_back(i);
      }
    const auto rp = run_lines("query", file, {}, perm);
    ASSERT_EQ(rp.out.size(), perm.size()) << s.name << ": " << rp.err;
    for (std::size_t k = 0; k < perm.size(); ++k, ++compared)
      EXPECT_EQ(rp.out[k], base.out[of[k]]) << s.name << ": echo '" << perm[k] << "' | cagekit query " << file
                                            << "   (as written: '" << lines[of[k]] << "')";

    // Batch order (the decider and the structures are reused between lines), one line alone,
    // and --json against the plain words.
    std::vector<std::string> rev(lines.rbegin(), lines.rend());
    const auto rr = run_lines("query", file, {}, rev);
    ASSERT_EQ(rr.out.size(), lines.size()) << s.name;
    for (std::size_t i = 0; i < lines.size(); ++i, ++compared)
      EXPECT_EQ(rr.out[lines.size() - 1 - i], base.out[i]) << s.name << " reversed batch: '" << lines[i] << "'";
    for (std::size_t i = 0; i < lines.size(); i += 15, ++compared) {
      const auto one = run_lines("query", file, {}, {lines[i]});
      ASSERT_EQ(one.out.size(), 1u) << s.name;
      EXPECT_EQ(one.out[0], base.out[i]) << s.name << " alone: '" << lines[i] << "'";
    }
    const auto rj = run_lines("query", file, {"--json"}, lines);
    ASSERT_EQ(rj.out.size(), lines.size()) << s.name;
    for (std::size_t i = 0; i < lines.size(); ++i, ++compared) {
      const auto j = nlohmann::json::parse(rj.out[i]);
      EXPECT_EQ(j.at("verdict").get<std::string>(), base.out[i]) << s.name << " --json: '" << lines[i] << "'";
      EXPECT_EQ(j.at("line").get<std::size_t>(), i + 1);
    }
  }
  std::printf("[hunt-invariance] %zu comparisons, %zu caging lines among the picked ones\n", compared, caging);
  EXPECT_GT(caging, 250u);  // the picks must contain cages, or the comparisons prove little
}

namespace {

// u^2 + v^2 = s with u, v multiples of 2^-m (m <= 6), s a non-negative rational; empty if none.
std::vector<std::pair<double, double>> dyadic_two_squares(const Exact& s) {
  std::vector<std::pair<double, double>> out;
  for (int m = 0; m <= 6 && out.empty(); ++m) {
    Exact t = s * Exact(1 << (2 * m));
    t.canonicalize();
    if (t.get_den() != 1 || t.get_num() > 1'000'000'000) continue;
    const long T = t.get_num().get_si();
    for (long u = 0; u * u <= T; ++u) {
      const long r = T - u * u;
      const long w = std::lround(std::sqrt(static_cast<double>(r)));
      for (long z : {w - 1, w, w + 1})
        if (z >= 0 && z * z == r) out.push_back({std::ldexp(double(u), -m), std::ldexp(double(z), -m)});
    }
  }
  return out;
}

Exact sq_dist(const Point2& a, const Point2& b) {
  const Exact dx = to_exact(b.x) - to_exact(a.x), dy = to_exact(b.y) - to_exact(a.y);
  return dx * dx + dy * dy;
}

// The detail of a two-finger --json line must agree with its verdict (exactly, as rationals).
void expect_consistent(const nlohmann::json& j, const Point2& a, const Point2& b, const std::string& where) {
  const std::string v = j.at("verdict").get<std::string>(), kind = j.at("kind").get<std::string>();
  const Exact d2 = sq_dist(a, b);
  const Exact cmax(j.at("critical_max_distance_squared").get<std::string>());
  const Exact cmin(j.at("critical_min_distance_squared").get<std::string>());
  EXPECT_EQ(v == "caging", kind != "none") << where << " " << j.dump();
  if (kind == "squeezing" || kind == "both") EXPECT_LT(d2, cmax) << where << " " << j.dump();
  if (kind == "stretching" || kind == "both") EXPECT_GT(d2, cmin) << where << " " << j.dump();
}

}  // namespace

TEST(HuntInvariance, TwoFingersExactlyAtTheirCriticalDistanceDoNotCage) {
  std::mt19937_64 rng(test::test_seed(1214));
  std::size_t at_critical = 0, consistent = 0;
  for (const auto& s : hunt_shapes()) {
    const std::string file = write_json(s.v, s.name);
    const Polygon p = Polygon::from_vertices(s.v);
    const auto c = candidates(p, rng);
    std::uniform_int_distribution<std::size_t> u(0, c.size() - 1);
    std::vector<std::string> lines;
    for (int k = 0; k < 3000; ++k) lines.push_back(line_of({c[u(rng)], c[u(rng)]}));
    const auto r = run_lines("query", file, {"--json"}, lines);
    ASSERT_EQ(r.out.size(), lines.size()) << s.name << ": " << r.err;
    // Critical values of the caging lines, each with up to 12 of its placements.
    std::map<std::pair<std::string, std::string>, std::vector<std::pair<Point2, Point2>>> crit;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto j = nlohmann::json::parse(r.out[i]);
      const auto f = parse_line(lines[i]);
      expect_consistent(j, f[0], f[1], s.name + ": '" + lines[i] + "'");
      ++consistent;
      if (j.at("verdict") != "caging" || j.at("kind") == "both") continue;
      const std::string kind = j.at("kind").get<std::string>();
      const bool sq = kind == "squeezing";
      auto& v = crit[{kind, j.at(sq ? "critical_max_distance_squared" : "critical_min_distance_squared").get<std::string>()}];
      if (v.size() < 12) v.push_back({f[0], f[1]});
    }
    // Pairs exactly at the critical distance, near the caging placements, in the directions
    // of the dyadic decompositions closest to the original one.
    std::vector<std::string> test_lines;
    std::vector<std::pair<std::string, std::string>> key;
    std::uniform_real_distribution<double> jit(-0.05, 0.05);
    auto snap = [](double x) { return std::ldexp(std::nearbyint(std::ldexp(x, 10)), -10); };
    for (const auto& [k, placements] : crit) {
      const auto dec = dyadic_two_squares(Exact(k.second));
      if (dec.empty()) continue;
      std::vector<std::pair<double, double>> dirs;
      for (const auto& [x, y] : dec)
        for (int sx : {1, -1})
          for (int sy : {1, -1}) {
            dirs.push_back({sx * x, sy * y});
            dirs.push_back({sx * y, sy * x});
          }
      for (const auto& [a, b] : placements) {
        const double dx = b.x - a.x, dy = b.y - a.y;
        std::sort(dirs.begin(), dirs.end(), [&](const auto& e, const auto& f) {
          return (e.first * dx + e.second * dy) / std::hypot(e.first, e.second) >
                 (f.first * dx + f.second * dy) / std::hypot(f.first, f.second);
        });
        for (int t = 0; t < 2; ++t)
          for (int rep = 0; rep < 4; ++rep) {
            const auto [wx, wy] = dirs[t];
            const double sc = std::hypot(dx, dy);
            // squeezing: keep the midpoint; stretching: keep finger a (both jittered a little)
            const Point2 a2 = k.first == "squeezing"
                                  ? Point2{snap((a.x + b.x - wx) / 2 + (rep ? jit(rng) * sc : 0)),
                                           snap((a.y + b.y - wy) / 2 + (rep ? jit(rng) * sc : 0))}
                                  : Point2{snap(a.x + (rep ? jit(rng) * sc : 0)), snap(a.y + (rep ? jit(rng) * sc : 0))};
            const Point2 b2{a2.x + wx, a2.y + wy};
            if (p.locate(a2) < 0 || p.locate(b2) < 0) continue;
            test_lines.push_back(line_of({a2, b2}));
            key.push_back(k);
          }
      }
    }
    if (test_lines.empty()) continue;
    const auto t = run_lines("query", file, {"--json"}, test_lines);
    ASSERT_EQ(t.out.size(), test_lines.size()) << s.name << ": " << t.err;
    for (std::size_t i = 0; i < test_lines.size(); ++i) {
      const auto j = nlohmann::json::parse(t.out[i]);
      const auto f = parse_line(test_lines[i]);
      const std::string where = s.name + ": echo '" + test_lines[i] + "' | cagekit query " + file + " --json";
      expect_consistent(j, f[0], f[1], where);
      ++consistent;
      const char* field = key[i].first == "squeezing" ? "critical_max_distance_squared" : "critical_min_distance_squared";
      if (j.at(field).get<std::string>() == key[i].second) {  // the same critical value: the pair is exactly at it
        ++at_critical;
        EXPECT_EQ(j.at("verdict"), "not-caging") << where;
      }
    }
  }
  std::printf("[hunt-critical] %zu lines checked for consistency, %zu placed exactly at a critical distance\n",
              consistent, at_critical);
  EXPECT_GT(at_critical, 150u);
}
