// SPDX-License-Identifier: GPL-3.0-or-later
// Time of the certifying search (`cagekit check`) per placement, for the glyph U of DejaVu
// Sans at three sizes (n = 30, 114, 462), over a fixed set of caging and not-caging
// placements. Reports the median and the maximum CPU time over the placements
// (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <ctime>
#include <string>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "support/test_support.hpp"

namespace {

using namespace cagekit;

struct Placement {
  std::vector<Point2> fingers;
  double radius;
};

// Hand-picked placements (tests/certify/test_certify.cpp explains the cages): squeezing cages
// across the bottom of the U, and placements that escape (between the arms, outside the arms,
// a pair farther apart than the arms are thick, far away).
const std::vector<Placement>& placements() {
  static const std::vector<Placement> p{
      {{{0, -28}, {0, -37.5}}, 0.0},                // caging (squeezing)
      {{{0, -27}, {0, -38.5}}, 1.0},                // caging (squeezing, disks)
      {{{0, -28}, {0, -38}}, 0.0},                  // caging
      {{{-18, 20}, {18, 20}}, 0.0},                 // not caging: slides off downwards
      {{{-31, 0}, {31, 0}, {0, -38.5}}, 0.5},       // not caging: slides up
      {{{0, -25}, {0, -40}}, 0.0},                  // not caging: walks up an arm
      {{{-5, 50}, {5, 50}}, 0.0},                   // not caging: above the U
  };
  return p;
}

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

void BM_check_glyph_U(benchmark::State& state) {
  static const char* files[] = {"dejavusans_u0055_U_n30.json", "dejavusans_u0055_U_n114.json",
                                "dejavusans_u0055_U_n462.json"};
  const Polygon poly = test::load_shape("glyphs", files[state.range(0)]);
  std::vector<double> ms;
  int caging = 0, not_caging = 0, unknown = 0;
  for (auto _ : state) {
    caging = not_caging = unknown = 0;
    for (const Placement& pl : placements()) {
      // Thread CPU time: the machine is shared, wall time would count other people's jobs.
      const double t0 = thread_cpu_ms();
      const auto res = certify::certify_cage(poly, pl.fingers, pl.radius);
      ms.push_back(thread_cpu_ms() - t0);
      benchmark::DoNotOptimize(res.verdict);
      caging += res.verdict == certify::CageVerdict::caging;
      not_caging += res.verdict == certify::CageVerdict::not_caging;
      unknown += res.verdict == certify::CageVerdict::unknown;
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["n"] = static_cast<double>(poly.size());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["max_ms"] = ms.back();
  state.counters["caging"] = caging;
  state.counters["not_caging"] = not_caging;
  state.counters["unknown"] = unknown;
}
BENCHMARK(BM_check_glyph_U)->DenseRange(0, 2)->Iterations(3)->Unit(benchmark::kMillisecond);

// Random placements near the boundary (boundary points pushed out along the edge normal by 0,
// 0.1 or 1; the glyphs have diameter 100) of four glyphs with n ~ 110, with state.range(0)
// fingers. Fixed seed: the same placements every run.
void BM_check_random_near_boundary(benchmark::State& state) {
  static const char* files[] = {"dejavusans_u0055_U_n114.json", "dejavusans_u0043_C_n111.json",
                                "dejavusans_u0053_S_n115.json", "dejavusans_u0032_two_n110.json"};
  const std::size_t k = static_cast<std::size_t>(state.range(0));
  std::vector<std::pair<const Polygon*, std::vector<Point2>>> cases;
  static std::vector<Polygon> polys;
  if (polys.empty())
    for (const char* f : files) polys.push_back(test::load_shape("glyphs", f));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Polygon& p : polys) {
    for (int t = 0; t < 10; ++t) {
      std::vector<Point2> f;
      while (f.size() < k) {
        const std::size_t e = rng() % p.size();
        const Point2 a = p.edge_source(e), b = p.edge_target(e);
        const double s = u(rng), len = std::hypot(b.x - a.x, b.y - a.y);
        const double gap = std::array<double, 3>{0, 0.1, 1}[rng() % 3];
        const Point2 q{a.x + s * (b.x - a.x) + gap * (b.y - a.y) / len, a.y + s * (b.y - a.y) - gap * (b.x - a.x) / len};
        if (p.admits_disk(q, 0)) f.push_back(q);
      }
      cases.push_back({&p, f});
    }
  }
  std::vector<double> ms;
  int caging = 0, not_caging = 0, unknown = 0;
  for (auto _ : state) {
    caging = not_caging = unknown = 0;
    for (const auto& c : cases) {
      const double t0 = thread_cpu_ms();
      const auto res = certify::certify_cage(*c.first, c.second, 0.0);
      ms.push_back(thread_cpu_ms() - t0);
      caging += res.verdict == certify::CageVerdict::caging;
      not_caging += res.verdict == certify::CageVerdict::not_caging;
      unknown += res.verdict == certify::CageVerdict::unknown;
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.counters["max_ms"] = ms.back();
  state.counters["caging"] = caging;
  state.counters["not_caging"] = not_caging;
  state.counters["unknown"] = unknown;
}
BENCHMARK(BM_check_random_near_boundary)->DenseRange(2, 3)->Iterations(1)->Unit(benchmark::kMillisecond);

// Adaptive (default) against uniform refinement on the same placements in one run: state.range(0)
// = 0 generic placements (the glyph U set above, n = 30, default options), 1 near-critical
// placements (docs/certifier.md: hourglass, point fingers at 1 % and 0.5 % below the critical
// distance 6, disks r = 0.2 at 1 % and 0.5 % below 6.4; four fingers 1 % inside sqrt(2) on a
// square), with max_levels 12, max_cells 4e7 and a 20 s limit per placement.
void BM_check_adaptive_vs_uniform(benchmark::State& state) {
  struct Case {
    Polygon p;
    std::vector<Point2> f;
    double r;
  };
  std::vector<Case> cases;
  const bool near = state.range(0) == 1;
  certify::SearchOptions o;
  if (near) {
    const Polygon hg = Polygon::from_vertices(
        {{0, 0}, {6, 0}, {6, 3}, {4, 4.5}, {6, 6}, {6, 9}, {0, 9}, {0, 6}, {2, 4.5}, {0, 3}});
    for (double d : {5.94, 5.97}) cases.push_back({hg, {{3 - d / 2, 4.5}, {3 + d / 2, 4.5}}, 0.0});
    for (double d : {6.336, 6.368}) cases.push_back({hg, {{3 - d / 2, 4.5}, {3 + d / 2, 4.5}}, 0.2});
    const double c = std::sqrt(2.0) * 0.99;
    cases.push_back({Polygon::from_vertices({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), {{c, 0}, {-c, 0}, {0, c}, {0, -c}}, 0.0});
    o.max_levels = 12;
    o.max_cells = 40'000'000;
    o.time_limit_seconds = 20;
  } else {
    const Polygon u = test::load_shape("glyphs", "dejavusans_u0055_U_n30.json");
    for (const Placement& pl : placements()) cases.push_back({u, pl.fingers, pl.radius});
  }
  for (auto _ : state) {
    for (int mode = 0; mode < 2; ++mode) {
      o.adaptive = mode == 0;
      std::vector<double> ms;
      int decided = 0;
      for (const Case& c : cases) {
        const double t0 = thread_cpu_ms();
        const auto res = certify::certify_cage(c.p, c.f, c.r, o);
        ms.push_back(thread_cpu_ms() - t0);
        decided += res.verdict != certify::CageVerdict::unknown;
      }
      std::sort(ms.begin(), ms.end());
      const std::string tag = mode == 0 ? "adaptive_" : "uniform_";
      state.counters[tag + "median_ms"] = ms[ms.size() / 2];
      state.counters[tag + "max_ms"] = ms.back();
      state.counters[tag + "decided"] = decided;
    }
  }
  state.counters["placements"] = static_cast<double>(cases.size());
}
BENCHMARK(BM_check_adaptive_vs_uniform)->DenseRange(0, 1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
