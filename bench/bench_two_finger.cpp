// SPDX-License-Identifier: GPL-3.0-or-later
// Two-finger caging (thesis chapters 3-4): preprocessing CPU time and memory for n ~ 50, 200,
// 1000 (and 5000 with CAGEKIT_BENCH_BIG=1: about 3 GB), the fitted growth exponent, the query
// time per placement, `query` against `check` (the certifier) on the same placements, and the
// chapter 4 scan against the sweeps it skips. Medians of repeated runs (the machine is shared:
// CPU times of this process, not wall times).
// Run: build/bench/bench_two_finger [--quick] [--only=builds|queries|degenerate|chapter4|output|check|big]
//      [--profile=vertex|edge|wall|tie|mixed]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/extremal_grasps.hpp"
#include "support/test_support.hpp"

using namespace cagekit;

namespace {

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
double fit_exponent(const std::vector<double>& n, const std::vector<double>& t) {
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n.size(); ++k) mx += std::log(n[k]), my += std::log(t[k]);
  mx /= static_cast<double>(n.size());
  my /= static_cast<double>(n.size());
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    sxy += (std::log(n[k]) - mx) * (std::log(t[k]) - my);
    sxx += (std::log(n[k]) - mx) * (std::log(n[k]) - mx);
  }
  return sxy / sxx;
}

struct Case {
  const char* sub;
  const char* file;
};

std::vector<Point2> free_placements(const Polygon& p, std::mt19937_64& rng, std::size_t count) {
  const auto& b = p.bbox();
  std::uniform_real_distribution<double> ux(b.xmin, b.xmax), uy(b.ymin, b.ymax);
  std::vector<Point2> pts;
  while (pts.size() < count) {
    const Point2 x{ux(rng), uy(rng)};
    if (p.locate(x) > 0) pts.push_back(x);
  }
  return pts;
}

// Preprocessing: median CPU time of `reps` builds, structure size, peak RSS (cases run in
// increasing n, so the process peak after a case is that case's peak).
void bench_builds(bool big, bool quick, bool big_only = false) {
  std::vector<Case> cases = {
      {"countries", "italy_ITA_n50.json"},     {"countries", "japan_JPN_n50.json"},
      {"countries", "norway_NOR_n50.json"},    {"glyphs", "dejavusans_u273A_uni273A_n48.json"},
      {"countries", "italy_ITA_n200.json"},    {"countries", "japan_JPN_n200.json"},
      {"countries", "norway_NOR_n197.json"},   {"glyphs", "dejavusans-bold_u0047_G_n494.json"},
      {"glyphs", "dejavusans_u0043_C_n488.json"}, {"countries", "italy_ITA_n972.json"},
      {"countries", "japan_JPN_n1012.json"},   {"countries", "norway_NOR_n989.json"},
      {"countries", "croatia_HRV_n1000.json"}, {"countries", "australia_AUS_n994.json"},
  };
  if (big_only) cases.clear();
  if (big || big_only) {
    cases.push_back({"countries", "australia_AUS_n4978.json"});
    cases.push_back({"countries", "norway_NOR_n5000.json"});
  }
  std::printf("\n== preprocessing (CagingQuery::build), median CPU seconds ==\n");
  std::printf("%-36s %5s %6s %8s %8s %9s %9s %8s %8s %s\n", "shape", "n", "reps", "cpu_s", "wall_s", "struct_MB",
              "peakRSS_MB", "exact", "keyed", "path");
  std::vector<double> cn, ct;
  for (const Case& c : cases) {
    const Polygon p = test::load_shape(c.sub, c.file);
    const int reps = quick ? 1 : p.size() <= 250 ? 7 : p.size() <= 1100 ? 5 : 3;
    std::vector<double> cpu, wall;
    two_finger::BuildStats st;
    for (int r = 0; r < reps; ++r) {
      const double c0 = cpu_now();
      const auto w0 = std::chrono::steady_clock::now();
      auto q = two_finger::CagingQuery::build(p);
      cpu.push_back(cpu_now() - c0);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
      st = q.stats();
    }
    const double t = median(cpu);
    std::printf("%-36s %5zu %6d %8.3f %8.3f %9.1f %9.1f %8zu %8zu %s\n", c.file, p.size(), reps, t, median(wall),
                static_cast<double>(st.bytes) / 1e6, static_cast<double>(peak_rss_kb()) / 1e3, st.exact_resolutions,
                st.keyed_resolutions, two_finger::to_string(st.path));
    std::fflush(stdout);
    if (std::string(c.sub) == "countries") cn.push_back(static_cast<double>(p.size())), ct.push_back(t);
  }
  std::printf("fitted growth exponent of the build CPU time over the countries (n = %.0f ... %.0f): t ~ n^%.2f\n",
              cn.front(), cn.back(), fit_exponent(cn, ct));
}

// Query time per placement at n ~ 1000: 4096 random free placements, paired (i, 7i+1);
// median over 7 passes of the per-placement mean.
void bench_queries(bool quick) {
  std::printf("\n== query time per placement (CagingQuery::query), median of 7 passes ==\n");
  for (const Case& c : {Case{"countries", "italy_ITA_n972.json"}, Case{"countries", "japan_JPN_n1012.json"},
                        Case{"countries", "norway_NOR_n989.json"}}) {
    const Polygon p = test::load_shape(c.sub, c.file);
    const auto q = two_finger::CagingQuery::build(p);
    std::mt19937_64 rng(1);
    const auto pts = free_placements(p, rng, 4096);
    std::vector<double> per;
    std::size_t caging = 0, total = 0;
    for (int pass = 0; pass < (quick ? 1 : 7); ++pass) {
      const double c0 = cpu_now();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto r = q.query(pts[i], pts[(i * 7 + 1) % pts.size()]);
        caging += r.caging;
        ++total;
      }
      per.push_back((cpu_now() - c0) / static_cast<double>(pts.size()));
    }
    std::printf("%-24s n=%5zu  %.3f us/placement  (caging fraction %.3f)\n", c.file, p.size(), 1e6 * median(per),
                static_cast<double>(caging) / static_cast<double>(total));
  }
}

// Degenerate placements at n ~ 1000 (and the U glyph): the cases that leave the generic
// floating-point path of the query. Sets of 1024 placements each:
//   vertex  both fingers exactly on polygon vertices (ties with the vertex pairs' own levels);
//   edge    both fingers exactly on polygon edges (points a + t (b - a), t = k/8, kept when
//           exactly on the boundary);
//   wall    a on the vertical line through a polygon vertex, b on the same vertical line
//           (vertically aligned, on slab boundaries);
//   tie     a on a polygon vertex, b at the same ordinate on the vertical line of another
//           vertex: |ab| is a horizontal gap between two abscissae, exactly the kind of
//           value the squeezing levels take;
//   mixed   a on a vertex, b on an edge.
// Median over 7 passes of the per-placement mean CPU time; the exact path (exact_only) is
// timed on the same placements for comparison, and every answer is checked against it.
struct DegenerateSets {
  std::vector<std::pair<std::string, std::vector<std::pair<Point2, Point2>>>> sets;
};
DegenerateSets degenerate_sets(const Polygon& p, std::mt19937_64& rng, std::size_t count) {
  const std::size_t n = p.size();
  std::uniform_int_distribution<std::size_t> uv(0, n - 1);
  const auto& bb = p.bbox();
  std::uniform_real_distribution<double> uy(bb.ymin, bb.ymax), u01(0, 1);
  auto on_edge = [&]() {
    for (;;) {
      const std::size_t i = uv(rng);
      const Point2 a = p.vertex(i), b = p.vertex(i + 1);
      const double t = static_cast<double>(1 + rng() % 7) / 8.0;
      const Point2 x{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      if (p.locate(x) == 0) return x;
    }
  };
  auto on_wall = [&](double x) {
    for (;;) {
      const Point2 q{x, uy(rng)};
      if (p.locate(q) >= 0) return q;
    }
  };
  DegenerateSets d;
  std::vector<std::pair<Point2, Point2>> s;
  for (std::size_t k = 0; k < count; ++k) s.push_back({p.vertex(uv(rng)), p.vertex(uv(rng))});
  d.sets.push_back({"vertex", s});
  s.clear();
  for (std::size_t k = 0; k < count; ++k) s.push_back({on_edge(), on_edge()});
  d.sets.push_back({"edge", s});
  s.clear();
  for (std::size_t k = 0; k < count; ++k) {
    const double x = p.vertex(uv(rng)).x;
    s.push_back({on_wall(x), on_wall(x)});
  }
  d.sets.push_back({"wall", s});
  s.clear();
  while (s.size() < count) {
    const Point2 a = p.vertex(uv(rng));
    const Point2 b{p.vertex(uv(rng)).x, a.y};
    if (p.locate(b) >= 0) s.push_back({a, b});
  }
  d.sets.push_back({"tie", s});
  s.clear();
  for (std::size_t k = 0; k < count; ++k) s.push_back({p.vertex(uv(rng)), on_edge()});
  d.sets.push_back({"mixed", s});
  return d;
}

// --profile=SET: only the default query on one degenerate set of Italy n = 972, ~50 passes
// (for perf record).
void profile_degenerate(const std::string& set) {
  const Polygon p = test::load_shape("countries", "italy_ITA_n972.json");
  const auto q = two_finger::CagingQuery::build(p);
  std::mt19937_64 rng(5);
  const DegenerateSets d = degenerate_sets(p, rng, 1024);
  for (const auto& [name, pl] : d.sets) {
    if (name != set) continue;
    const double c0 = cpu_now();
    std::size_t caging = 0;
    for (int pass = 0; pass < 50; ++pass)
      for (const auto& [a, b] : pl) caging += q.query(a, b).caging;
    std::printf("%s: %.3f us/placement (%zu caging)\n", name.c_str(), 1e6 * (cpu_now() - c0) / (50.0 * pl.size()), caging);
  }
}

void bench_degenerate(bool quick) {
  std::printf("\n== degenerate placements: query time per placement, median of 7 passes (CPU) ==\n");
  std::printf("%-24s %5s %-7s %12s %12s %8s %9s %s\n", "shape", "n", "set", "default_us", "exact_us", "ratio",
              "caging", "agree");
  for (const Case& c : {Case{"countries", "italy_ITA_n972.json"}, Case{"countries", "japan_JPN_n1012.json"},
                        Case{"countries", "norway_NOR_n989.json"}, Case{"glyphs", "dejavusans_u0055_U_n114.json"}}) {
    const Polygon p = test::load_shape(c.sub, c.file);
    const auto q = two_finger::CagingQuery::build(p);
    std::mt19937_64 rng(5);
    const DegenerateSets d = degenerate_sets(p, rng, quick ? 256 : 1024);
    two_finger::QueryOptions exact;
    exact.exact_only = true;
    for (const auto& [name, pl] : d.sets) {
      auto time = [&](const two_finger::QueryOptions& o) {
        std::vector<double> per;
        for (int pass = 0; pass < (quick ? 1 : 7); ++pass) {
          const double c0 = cpu_now();
          std::size_t sink = 0;
          for (const auto& [a, b] : pl) sink += q.query(a, b, o).caging;
          per.push_back((cpu_now() - c0) / static_cast<double>(pl.size()));
          if (sink == 0xffffffff) std::printf(" ");
        }
        return median(per);
      };
      const double td = time({}), te = time(exact);
      std::size_t caging = 0, agree = 0;
      two_finger::QueryOptions ev;
      ev.exact_values = true;
      two_finger::QueryOptions eev = exact;
      eev.exact_values = true;
      for (const auto& [a, b] : pl) {
        const auto r1 = q.query(a, b, ev), r2 = q.query(a, b, eev);
        caging += r1.caging;
        agree += r1.kind == r2.kind && r1.critical_max_distance.squared == r2.critical_max_distance.squared &&
                 r1.critical_min_distance.squared == r2.critical_min_distance.squared;
      }
      std::printf("%-24s %5zu %-7s %12.3f %12.3f %8.1f %9zu %zu/%zu\n", c.file, p.size(), name.c_str(), 1e6 * td,
                  1e6 * te, te / td, caging, agree, pl.size());
      std::fflush(stdout);
    }
  }
}

// query vs check on the same placements, side by side: random free pairs and pairs inside
// reported caging cells. check = certify::certify_cage with default options (one run each;
// query: median of 2000 repetitions).
void bench_query_vs_check(bool quick) {
  std::printf("\n== query vs check (certifier) on the same placements ==\n");
  for (const Case& c : {Case{"glyphs", "dejavusans_u0055_U_n114.json"}, Case{"countries", "italy_ITA_n200.json"}}) {
    const Polygon p = test::load_shape(c.sub, c.file);
    const auto q = two_finger::CagingQuery::build(p);
    std::mt19937_64 rng(7);
    auto pts = free_placements(p, rng, quick ? 6 : 12);
    std::vector<std::pair<Point2, Point2>> pl;
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2) pl.push_back({pts[i], pts[i + 1]});
    if (std::string(c.file).find("_U_") != std::string::npos) {
      // bench_check.cpp's hand-picked point-finger placements of this U: two squeezing cages
      // across its bottom, three escapes (off downwards, up an arm, above the U).
      for (const auto& ab : {std::pair<Point2, Point2>{{0, -28}, {0, -37.5}}, {{0, -28}, {0, -38}},
                             {{-18, 20}, {18, 20}}, {{0, -25}, {0, -40}}, {{-5, 50}, {5, 50}}})
        pl.push_back(ab);
    }
    // Caging placements: centres of reported squeezing cell pairs, when admissible.
    const auto rep = q.squeezing_report();
    for (std::size_t k = 0; k < rep.size() && pl.size() < (quick ? 6u : 12u); k += std::max<std::size_t>(1, rep.size() / 6)) {
      auto centre = [&](int cell) {
        const auto o = q.cell_outline(cell);
        Point2 s{0, 0};
        for (const auto& v : o) s.x += v.x / static_cast<double>(o.size()), s.y += v.y / static_cast<double>(o.size());
        return s;
      };
      const Point2 a = centre(rep[k].first), b = centre(rep[k].second);
      if (p.locate(a) > 0 && p.locate(b) > 0 && q.query(a, b).caging) pl.push_back({a, b});
    }
    std::printf("%s (n=%zu)\n%4s %-10s %-12s %12s %12s %10s\n", c.file, p.size(), "#", "query", "check", "query_us",
                "check_ms", "ratio");
    std::vector<double> tq, tc;
    int agree = 0, decided = 0;
    for (std::size_t k = 0; k < pl.size(); ++k) {
      const auto [a, b] = pl[k];
      std::vector<double> rq;
      two_finger::QueryResult r;
      for (int rep2 = 0; rep2 < 5; ++rep2) {
        const double c0 = cpu_now();
        for (int it = 0; it < 400; ++it) r = q.query(a, b);
        rq.push_back((cpu_now() - c0) / 400);
      }
      const double c1 = cpu_now();
      const auto cr = certify::certify_cage(p, {a, b}, 0.0);
      const double t_check = cpu_now() - c1;
      const double t_query = median(rq);
      tq.push_back(t_query);
      tc.push_back(t_check);
      if (cr.verdict != certify::CageVerdict::unknown) {
        ++decided;
        agree += (cr.verdict == certify::CageVerdict::caging) == r.caging;
      }
      std::printf("%4zu %-10s %-12s %12.3f %12.3f %10.0f\n", k, r.caging ? "caging" : "not-caging",
                  certify::to_string(cr.verdict), 1e6 * t_query, 1e3 * t_check, t_check / t_query);
      std::fflush(stdout);
    }
    std::printf("median: query %.3f us, check %.3f ms, ratio check/query %.0f; verdicts agree on %d of %d decided\n",
                1e6 * median(tq), 1e3 * median(tc), median(tc) / median(tq), agree, decided);
  }
}

// Output size against the quadratic structure (the quantity an output-sensitive algorithm,
// thesis section 4.4, would be charged for): reported caging cell pairs / vertex pairs
// (the thesis's c, as nodes of this structure) against all nodes, and the chapter 4 scan.
void bench_output_size() {
  std::printf("\n== output size: reported caging nodes vs all nodes ==\n");
  std::printf("%-36s %5s %10s %10s %8s %10s %10s %8s\n", "shape", "n", "sq_nodes", "sq_caging", "sq_%", "st_nodes",
              "st_caging", "st_%");
  std::vector<Case> cases = {{"countries", "italy_ITA_n200.json"},   {"countries", "japan_JPN_n200.json"},
                             {"countries", "norway_NOR_n197.json"},  {"glyphs", "dejavusans-bold_u0047_G_n494.json"},
                             {"glyphs", "dejavusans_u0055_U_n114.json"}, {"countries", "italy_ITA_n972.json"},
                             {"countries", "japan_JPN_n1012.json"},  {"countries", "norway_NOR_n989.json"}};
  for (const Case& c : cases) {
    const Polygon p = test::load_shape(c.sub, c.file);
    const auto s = two_finger::caging_set(p);
    auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
    std::printf("%-36s %5zu %10zu %10zu %8.3f %10zu %10zu %8.3f\n", c.file, p.size(), s.stats.squeezing_nodes,
                s.squeezing_nodes, pct(s.squeezing_nodes, s.stats.squeezing_nodes), s.stats.stretching_nodes,
                s.stretching_nodes, pct(s.stretching_nodes, s.stats.stretching_nodes));
    std::fflush(stdout);
  }
}

// Chapter 4: the minimum/maximum grasp scan against the sweeps it lets the build skip.
void bench_chapter4(bool quick) {
  std::printf("\n== chapter 4 scan: build with the scan vs the full structure, median CPU seconds ==\n");
  std::vector<std::pair<std::string, Polygon>> polys;
  for (const char* f : {"dejavusans-bold_u0047_G_n494.json", "dejavusans-bold_u004A_J_n486.json",
                        "dejavusans_u2660_spade_n475.json", "dejavusans_u0028_parenleft_n514.json",
                        "dejavusans_u2726_uni2726_n512.json", "dejavusans_u27A4_uni27A4_n4.json"})
    polys.push_back({f, test::load_shape("glyphs", f)});
  polys.push_back({"italy_ITA_n972.json", test::load_shape("countries", "italy_ITA_n972.json")});
  // A 1000-gon on a circle (angles jittered so that no two sides are parallel, except that
  // vertices 0 and n/2 sit at angles 0 and pi) with vertex 0 pushed inward past its chord by
  // 5 % of pi/n of the half chord: a reflex corner whose normal cone is narrower than the
  // angle under which it sees any side perpendicularly; opposite it only a convex corner. Not
  // convex, not cageable.
  {
    const int n = 1000;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> jit(-0.2, 0.2);
    std::vector<double> ang(n);
    for (int k = 0; k < n; ++k) ang[k] = 2 * M_PI * k / n + (k % (n / 2) == 0 ? 0.0 : jit(rng) * 2 * M_PI / n);
    std::vector<Point2> v;
    for (int k = 0; k < n; ++k) v.push_back({50 * std::cos(ang[k]), 50 * std::sin(ang[k])});
    const Point2 a = v[n - 1], b = v[1];
    const double xc = a.x + (b.x - a.x) * (0 - a.y) / (b.y - a.y);  // chord meets the x axis
    const double half = 0.5 * std::hypot(b.x - a.x, b.y - a.y);
    v[0] = {xc - 0.05 * (M_PI / n) * half, 0};
    polys.push_back({"dented 1000-gon", Polygon::from_vertices(v)});
  }
  std::printf("%-36s %5s %-18s %10s %10s %10s\n", "shape", "n", "path", "scan_s", "with_scan_s", "full_s");
  for (const auto& [name, p] : polys) {
    two_finger::TwoFingerOptions full;
    full.extremal_fast_path = false;
    std::vector<double> a, b;
    two_finger::BuildStats st;
    for (int r = 0; r < (quick ? 1 : 3); ++r) {
      double c0 = cpu_now();
      auto q1 = two_finger::CagingQuery::build(p);
      a.push_back(cpu_now() - c0);
      st = q1.stats();
      c0 = cpu_now();
      auto q2 = two_finger::CagingQuery::build(p, full);
      b.push_back(cpu_now() - c0);
    }
    std::printf("%-36s %5zu %-18s %10.2e %10.3f %10.3f\n", name.c_str(), p.size(), two_finger::to_string(st.path),
                st.seconds_extremal_scan, median(a), median(b));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string only, profile;  // --only=builds|queries|degenerate|chapter4|output|check|big
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") quick = true;
    if (a.rfind("--only=", 0) == 0) only = a.substr(7);
    if (a.rfind("--profile=", 0) == 0) profile = a.substr(10);
  }
  if (!profile.empty()) {
    profile_degenerate(profile);
    return 0;
  }
  const char* big = std::getenv("CAGEKIT_BENCH_BIG");
  if (only.empty() || only == "builds") bench_builds(big && std::string(big) == "1", quick);
  if (only == "big") bench_builds(true, quick, true);  // only the n ~ 5000 cases (about 3 GB)
  if (only.empty() || only == "queries") bench_queries(quick);
  if (only.empty() || only == "degenerate") bench_degenerate(quick);
  if (only.empty() || only == "chapter4") bench_chapter4(quick);
  if (only.empty() || only == "output") bench_output_size();
  if (only.empty() || only == "check") bench_query_vs_check(quick);
  return 0;
}
