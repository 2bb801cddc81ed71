// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of C(a, b) (thesis 5.3): equilibrium curves, the exact arrangement of E_P(a, b) ∪ ∂P,
// exact face samples, and (separately) the labels. Convex: regular n-gons on integer-rounded
// coordinates; non-convex: star polygons (alternating radii 10 and 6). Base fingers below P.
// Counters: n, curves, supports, arrangement edges, faces, regions, peak RSS (MB).
// The geometry runs use a constant oracle (no search) so they time the arrangement alone;
// BM_Labelled_* use the PlacementDecider (certifying search, 5 s budget per region).
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>

#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"

namespace {

using namespace cagekit;
using namespace cagekit::three_finger;

// Coordinates rounded to 1/64: small exact rationals, like measured part outlines.
double r64(double v) { return std::round(v * 64) / 64; }

Polygon convex(int n) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n;
    v.push_back({r64(10 * std::cos(t)), r64(10 * std::sin(t))});
  }
  return Polygon::from_vertices(v);
}

Polygon star(int n) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n, r = i % 2 ? 6 : 10;
    v.push_back({r64(r * std::cos(t)), r64(r * std::sin(t))});
  }
  return Polygon::from_vertices(v);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

void run(benchmark::State& state, const Polygon& P, bool labelled) {
  const Point2 a{-3, -10.5}, b{3, -10.5};
  CagingSet cs;
  for (auto _ : state) {
    if (labelled) {
      PlacementOptions o;
      o.time_limit_seconds = 5;
      PlacementDecider d(P, o);
      cs = caging_set(P, a, b, [&](const Point2& x, const Point2& y, const Point2& z) {
        return d.decide(x, y, z).verdict;
      });
    } else {
      cs = caging_set(P, a, b, [](const Point2&, const Point2&, const Point2&) {
        return PlacementVerdict::non_caging;
      });
    }
    benchmark::DoNotOptimize(cs);
  }
  state.counters["n"] = static_cast<double>(P.size());
  state.counters["curves"] = static_cast<double>(cs.curves.size());
  state.counters["supports"] = static_cast<double>(cs.counts.supports);
  state.counters["edges"] = static_cast<double>(cs.counts.arrangement_edges);
  state.counters["faces"] = static_cast<double>(cs.counts.faces);
  state.counters["regions"] = static_cast<double>(cs.counts.regions);
  state.counters["arr_s"] = cs.timings.arrangement;
  state.counters["samples_s"] = cs.timings.samples;
  state.counters["labels_s"] = cs.timings.labels;
  state.counters["curves_s"] = cs.timings.curves;
  state.counters["polylines_s"] = cs.timings.polylines;
  state.counters["total_s"] = cs.timings.total;
  state.counters["lines"] = static_cast<double>(cs.counts.sample_lines);
  state.counters["searched"] = static_cast<double>(cs.counts.faces_searched);
  state.counters["caging_faces"] = static_cast<double>(cs.counts.caging_faces);
  state.counters["rss_MB"] = peak_rss_mb();
}

void BM_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), false); }
void BM_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), false); }
void BM_Labelled_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), true); }
void BM_Labelled_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), true); }

}  // namespace

BENCHMARK(BM_Convex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Star)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Labelled_Convex)->Arg(8)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Labelled_Star)->Arg(8)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
