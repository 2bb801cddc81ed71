// SPDX-License-Identifier: GPL-3.0-or-later
// Decision time per three-finger placement through the exact connectivity graph G_δ (thesis
// Lemma 5.2.4, three_finger/connectivity_graph.hpp), against the certifying search on the same
// placements. Convex (random_convex_polygon) and non-convex (random_star_polygon) polygons,
// n = 8, 16, 32, 64; 24 placements each: three fingers roughly 120 degrees apart around the
// polygon with a random clearance up to 3% of the diameter (about half of them cage).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/three_finger/connectivity_graph.hpp"
#include "support/test_support.hpp"

namespace {

using namespace cagekit;

Point2 ray_point(const Polygon& P, double phi, double out) { return test::star_ray_point(P, phi, out); }

struct Scene {
  Polygon polygon;
  std::vector<std::array<Point2, 3>> placements;
};

Scene scene(bool convex, std::size_t n) {
  std::mt19937_64 rng(1000 + n + (convex ? 7 : 0));
  Scene s{convex ? test::random_convex_polygon(rng, n) : test::random_star_polygon(rng, n, 0.5, 1.0), {}};
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), jit(-0.5, 0.5), out(0.0, 0.03);
  const double d = s.polygon.bbox().diagonal();
  while (s.placements.size() < 24) {
    const double phi = ang(rng);
    std::array<Point2, 3> f;
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      f[i] = ray_point(s.polygon, phi + 2 * M_PI * i / 3 + jit(rng), out(rng) * d);
      ok = ok && s.polygon.locate(f[i]) >= 0;
    }
    if (ok) s.placements.push_back(f);
  }
  return s;
}

void BM_Graph(benchmark::State& state, bool convex) {
  const Scene s = scene(convex, static_cast<std::size_t>(state.range(0)));
  three_finger::ConnectivityGraph g(s.polygon);
  std::size_t caging = 0, nodes = 0, fallbacks = 0, decisions = 0;
  for (auto _ : state) {
    for (const auto& f : s.placements) {
      const auto d = g.decide(f[0], f[1], f[2]);
      caging += d.caging;
      nodes += d.stats.nodes_visited;
      fallbacks += d.stats.exact_fallbacks;
      ++decisions;
    }
  }
  state.counters["n"] = static_cast<double>(s.polygon.size());
  state.counters["caging_frac"] = static_cast<double>(caging) / decisions;
  state.counters["nodes_mean"] = static_cast<double>(nodes) / decisions;
  state.counters["exact_fallbacks_mean"] = static_cast<double>(fallbacks) / decisions;
  state.counters["per_placement"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Certifier(benchmark::State& state, bool convex) {
  const Scene s = scene(convex, static_cast<std::size_t>(state.range(0)));
  certify::SearchOptions so;
  so.time_limit_seconds = 2;
  // The graph's time on the same placements, for the ratio.
  three_finger::ConnectivityGraph g(s.polygon);
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& f : s.placements) benchmark::DoNotOptimize(g.decide(f[0], f[1], f[2]));
  const double graph_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t unknown = 0, decisions = 0;
  double cert_s = 0;
  for (auto _ : state) {
    for (const auto& f : s.placements) {
      const auto r = certify::certify_cage(s.polygon, {f[0], f[1], f[2]}, 0.0, so);
      unknown += r.verdict == certify::CageVerdict::unknown;
      cert_s += r.seconds;
      ++decisions;
    }
  }
  state.counters["n"] = static_cast<double>(s.polygon.size());
  state.counters["unknown_frac"] = static_cast<double>(unknown) / decisions;
  state.counters["per_placement"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["certifier_over_graph"] = (cert_s / decisions) / (graph_s / s.placements.size());
}

void BM_Graph_Convex(benchmark::State& s) { BM_Graph(s, true); }
void BM_Graph_NonConvex(benchmark::State& s) { BM_Graph(s, false); }
void BM_Certifier_Convex(benchmark::State& s) { BM_Certifier(s, true); }
void BM_Certifier_NonConvex(benchmark::State& s) { BM_Certifier(s, false); }

}  // namespace

BENCHMARK(BM_Graph_Convex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Graph_NonConvex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Certifier_Convex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Certifier_NonConvex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
