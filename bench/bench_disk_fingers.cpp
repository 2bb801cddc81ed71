// SPDX-License-Identifier: GPL-3.0-or-later
// Disk fingers in `cagekit query --radius R`: the certified sandwich (two_finger/disk_fingers.hpp)
// against the previous path, the certifying search alone (certify::certify_cage with the CLI's
// settings but a smaller budget). Reports, per polygon and radius: the build time of each
// sandwich level, the fraction of lines each level decides, the time per line, and for a subset
// of the same lines the certifier's time per line and its undecided count (docs/performance.md).
//   ./build/bench/bench_disk_fingers [--quick] [--budget=SECONDS] [--three (three-finger table only)]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/offset.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Case {
  std::string name;
  Polygon polygon;
};

// Lines: random admissible pairs around the polygon, pairs from the squeezing report of the
// point-finger structure on the k = 32 inner bound (cell centroids: mostly caging), and for
// every caging one eight pairs stepped along its line to 0.9, 0.98, 0.999, 0.99999, 1.00001, 1.001, 1.02, 1.1 times
// its critical distance (the hard lines: near critical on both sides).
std::vector<std::vector<Point2>> lines_for(const Polygon& P, double r, const two_finger::DiskFingerDecider& D,
                                           std::mt19937_64& rng, int count) {
  const Exact r2 = Exact(r) * Exact(r);
  const auto& b = P.bbox();
  const double m = 0.15 * b.diagonal();
  std::uniform_real_distribution<double> ux(b.xmin - m, b.xmax + m), uy(b.ymin - m, b.ymax + m);
  std::vector<std::vector<Point2>> out;
  auto ok = [&](const Point2& p) { return P.admits_disk(p, r2); };
  auto add = [&](const Point2& a, const Point2& c) {
    out.push_back({a, c});
    const auto d = D.decide({a, c}, two_finger::DiskQueryOptions{true});
    if (d.verdict != two_finger::DiskVerdict::caging || !d.kind_known || d.kind != two_finger::CageKind::squeezing ||
        !std::isfinite(d.critical_max.hi))
      return;
    const double crit = 0.5 * (d.critical_max.lo + d.critical_max.hi);
    const double len = std::sqrt(to_double(squared_distance(a, c)));
    const Point2 mid{(a.x + c.x) / 2, (a.y + c.y) / 2}, u{(c.x - a.x) / len, (c.y - a.y) / len};
    for (double f : {0.9, 0.98, 0.999, 0.99999, 1.00001, 1.001, 1.02, 1.1}) {
      const double h = crit * f / 2;
      const Point2 a2{mid.x - u.x * h, mid.y - u.y * h}, c2{mid.x + u.x * h, mid.y + u.y * h};
      if (ok(a2) && ok(c2)) out.push_back({a2, c2});
    }
  };
  const auto in = certified_offset(P, r, 32, OffsetSide::inner);
  if (in.polygon) {
    const auto q = two_finger::CagingQuery::build(*in.polygon);
    const auto sq = q.squeezing_report();
    auto centroid = [&](int cell) {
      const auto o = q.cell_outline(cell);
      Point2 c{0, 0};
      for (const auto& v : o) c = {c.x + v.x / o.size(), c.y + v.y / o.size()};
      return c;
    };
    for (int k = 0; k < count / 8 && !sq.empty(); ++k) {
      const auto& nd = sq[rng() % sq.size()];
      const Point2 a = centroid(nd.first), c = centroid(nd.second);
      if (ok(a) && ok(c) && a != c) add(a, c);
    }
  }
  // Pairs of points just outside two random edges (pushed out along the outer normal by
  // 1 to 1.5 r): squeezing across thin parts is common among them; every other line uniform.
  std::uniform_real_distribution<double> u01(0, 1);
  auto near_edge = [&]() {
    const std::size_t e = rng() % P.size();
    const Point2 p = P.vertex(e), q = P.vertex(e + 1);
    const double t = u01(rng), len = std::hypot(q.x - p.x, q.y - p.y), s = r * (1 + 0.5 * u01(rng));
    // P is counterclockwise: the outer normal of edge (p, q) is (dy, -dx) / len
    return Point2{p.x + t * (q.x - p.x) + s * (q.y - p.y) / len, p.y + t * (q.y - p.y) - s * (q.x - p.x) / len};
  };
  int guard = 0;
  while (static_cast<int>(out.size()) < count && ++guard < 200000) {
    const bool uniform = guard % 2 == 0;
    const Point2 a = uniform ? Point2{ux(rng), uy(rng)} : near_edge(), c = uniform ? Point2{ux(rng), uy(rng)} : near_edge();
    if (ok(a) && ok(c) && a != c) add(a, c);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  double budget = 2.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a.rfind("--budget=", 0) == 0) budget = std::stod(a.substr(9));
  }
  std::vector<Case> cases;
  std::mt19937_64 rng(20261213);
  cases.push_back({"hourglass n=10", Polygon::from_vertices({{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9},
                                                             {0, 6}, {2, 4.5}, {0, 3}})});
  for (const char* f : {"dejavusans_u0043_C_n32.json", "dejavusans_u0055_U_n30.json", "dejavusans_u0053_S_n30.json",
                        "dejavusans_u0047_G_n117.json"}) {
    try {
      cases.push_back({f, test::load_shape("glyphs", f)});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "skip %s: %s\n", f, e.what());
    }
  }
  cases.push_back({"random star n=16", test::random_star_polygon(rng, 16, 0.3, 1.0)});
  const int count = quick ? 40 : 200;
  const bool three_only = [&] {
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]) == "--three") return true;
    return false;
  }();
  const int cert_every = quick ? 4 : 5;  // the certifier runs on every cert_every-th line
  std::printf("| polygon | r/diag | lines | build k=32 / 128 / 512 (s) | decided by k=32 / 128 / 512 / certifier | "
              "sandwich per line (median, max) | certifier per line (median, max; lines; unknown) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& c : cases) {
    if (three_only) break;
    for (double rel : {0.01, 0.03}) {
      const double r = rel * c.polygon.bbox().diagonal();
      two_finger::DiskFingerDecider warm(c.polygon, r);  // generates the lines (and their steps)
      const auto lines = lines_for(c.polygon, r, warm, rng, count);
      // Timed: a fresh decider, so the level builds are counted once, as in one CLI run.
      two_finger::DiskFingerDecider D(c.polygon, r);
      std::map<int, int> by_level;
      int undecided = 0;
      std::vector<double> t;
      for (const auto& f : lines) {
        const double t0 = now();
        const auto d = D.decide(f);
        t.push_back(now() - t0);
        if (d.verdict == two_finger::DiskVerdict::undecided) ++undecided; else ++by_level[d.sides];
      }
      const auto lv = D.levels();
      std::string builds;
      for (std::size_t i = 0; i < 3; ++i) {
        char buf[64];
        if (i < lv.size())
          std::snprintf(buf, sizeof buf, "%.3f", lv[i].seconds_offsets + lv[i].seconds_two_finger);
        else
          std::snprintf(buf, sizeof buf, "-");
        builds += (i ? " / " : "") + std::string(buf);
      }
      // Per-line time without the builds: the decide() calls minus the build time charged to them.
      std::sort(t.begin(), t.end());
      certify::SearchOptions so;
      so.time_limit_seconds = budget;
      so.max_cells = 40'000'000;
      so.max_levels = 12;
      std::vector<double> tc;
      int cert_unknown = 0;
      for (std::size_t i = 0; i < lines.size(); i += cert_every) {
        const auto s = certify::certify_cage(c.polygon, lines[i], r, so);
        tc.push_back(s.seconds);
        cert_unknown += s.verdict == certify::CageVerdict::unknown;
      }
      std::sort(tc.begin(), tc.end());
      const int pockets = by_level[0];
      std::printf("| %s | %.2f | %zu | %s | %d / %d / %d / %d%s | %.1f µs, %.3f s | %.3f s, %.2f s; %zu; %d |\n",
                  c.name.c_str(), rel, lines.size(), builds.c_str(), by_level[32], by_level[128], by_level[512],
                  undecided, pockets ? (" (+" + std::to_string(pockets) + " pocket)").c_str() : "",
                  1e6 * t[t.size() / 2], t.back(), tc.empty() ? 0 : tc[tc.size() / 2], tc.empty() ? 0 : tc.back(),
                  tc.size(), cert_unknown);
      std::fflush(stdout);
    }
  }
  // Three-finger lines: three disks just outside random edges (pushed out by 1 to 1.5 r), on
  // the smaller polygons (each line is two G_δ decisions on the bounds).
  std::printf("\n| polygon (three fingers) | r/diag | lines | decided by k=32 / 128 / 512 / certifier | "
              "sandwich per line (median, max) | certifier per line (median, max; lines; unknown) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const auto& c = cases[ci];
    if (c.polygon.size() > 40) continue;
    const double rel = 0.02, r = rel * c.polygon.bbox().diagonal();
    const Exact r2 = Exact(r) * Exact(r);
    const Polygon& P = c.polygon;
    std::uniform_real_distribution<double> u01(0, 1);
    auto near_edge = [&]() {
      const std::size_t e = rng() % P.size();
      const Point2 p = P.vertex(e), q = P.vertex(e + 1);
      const double t = u01(rng), len = std::hypot(q.x - p.x, q.y - p.y), s = r * (1 + 0.5 * u01(rng));
      return Point2{p.x + t * (q.x - p.x) + s * (q.y - p.y) / len, p.y + t * (q.y - p.y) - s * (q.x - p.x) / len};
    };
    std::vector<std::vector<Point2>> lines;
    for (int guard = 0; static_cast<int>(lines.size()) < (quick ? 10 : 40) && guard < 100000; ++guard) {
      std::vector<Point2> f = {near_edge(), near_edge(), near_edge()};
      if (P.admits_disk(f[0], r2) && P.admits_disk(f[1], r2) && P.admits_disk(f[2], r2)) lines.push_back(f);
    }
    two_finger::DiskFingerDecider D(P, r);
    std::map<int, int> by_level;
    int undecided = 0, caging = 0;
    std::vector<double> t;
    for (const auto& f : lines) {
      const double t0 = now();
      const auto d = D.decide(f);
      t.push_back(now() - t0);
      if (d.verdict == two_finger::DiskVerdict::undecided) ++undecided; else ++by_level[d.sides];
      caging += d.verdict == two_finger::DiskVerdict::caging;
    }
    std::sort(t.begin(), t.end());
    certify::SearchOptions so;
    so.time_limit_seconds = budget;
    so.max_cells = 40'000'000;
    so.max_levels = 12;
    std::vector<double> tc;
    int cert_unknown = 0;
    for (std::size_t i = 0; i < lines.size(); i += 4) {
      const auto s = certify::certify_cage(P, lines[i], r, so);
      tc.push_back(s.seconds);
      cert_unknown += s.verdict == certify::CageVerdict::unknown;
    }
    std::sort(tc.begin(), tc.end());
    std::printf("| %s | %.2f | %zu (%d caging) | %d / %d / %d / %d | %.2f ms, %.3f s | %.3f s, %.2f s; %zu; %d |\n",
                c.name.c_str(), rel, lines.size(), caging, by_level[32], by_level[128], by_level[512], undecided,
                1e3 * t[t.size() / 2], t.back(), tc.empty() ? 0 : tc[tc.size() / 2], tc.empty() ? 0 : tc.back(),
                tc.size(), cert_unknown);
    std::fflush(stdout);
  }
  return 0;
}
