// SPDX-License-Identifier: GPL-3.0-or-later
// Timing of the convex caging set (convex/caging_curve.hpp, thesis chapters 6-7) on random
// convex n-gons, n = 8 ... 256: building the structure (canonical space, two-finger
// equilibrium curves, per-interval polynomials), one exact membership decision (median third
// finger just above P[alpha]), and the traced caging set C(alpha) with 64 columns x 16
// bisection steps. Fit the growth exponents with scripts in docs/convex.md ("Cost").
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/caging_set.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

struct Setup {
  Polygon P;
  double d = 0;
  Orientation o;
};

Setup make(std::size_t n) {
  std::mt19937_64 rng(1000 + n);
  Setup s{test::random_convex_polygon(rng, n), 0, {}};
  double lo = 1e300, hi = 0;
  for (int k = 0; k < 90; ++k) {
    const double w =
        to_double(base_diameter(s.P, Orientation::from_alpha(-M_PI + 2 * M_PI * (k + 0.5) / 90)).length);
    lo = std::min(lo, w), hi = std::max(hi, w);
  }
  s.d = lo + 0.5 * (hi - lo);
  // an orientation where P[alpha] exists: the one of the widest sampled base diameter
  double best = 0;
  for (int k = 0; k < 90; ++k) {
    const Orientation o = Orientation::from_alpha(-M_PI + 2 * M_PI * (k + 0.37) / 90);
    const double w = to_double(base_diameter(s.P, o).length);
    if (w > best) best = w, s.o = o;
  }
  return s;
}

void BM_Build(benchmark::State& state) {
  const Setup s = make(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    CagingSolver solver(s.P, s.d);
    benchmark::DoNotOptimize(solver);
    state.counters["intervals"] = static_cast<double>(solver.space().intervals().size());
  }
  state.counters["n"] = static_cast<double>(state.range(0));
}

void BM_Decide(benchmark::State& state) {
  const Setup s = make(static_cast<std::size_t>(state.range(0)));
  const CagingSolver solver(s.P, s.d);
  const auto cp = canonical_placement(s.P, Exact(s.d), s.o);
  // third fingers just above the top of P[alpha] at several x
  std::vector<ExactPoint2> cs;
  Exact xmin = cp->vertices[0].x, xmax = xmin;
  for (const auto& v : cp->vertices) xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
  for (int k = 1; k <= 8; ++k) {
    const Exact x = xmin + (xmax - xmin) * Exact(k, 9);
    Exact top = -1e9;
    const auto& w = cp->vertices;
    for (std::size_t j = 0; j < w.size(); ++j) {
      const auto& a = w[j];
      const auto& b = w[(j + 1) % w.size()];
      if (a.x == b.x || x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
      top = std::max(top, Exact(a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)));
    }
    cs.push_back({Exact(x.get_d()), Exact(top.get_d() + 1e-3 * Exact(xmax - xmin).get_d())});
  }
  std::size_t caging = 0;
  // warm: the per-interval polynomials are built on first use (their cost is in BM_CagingSet)
  for (const auto& c : cs) benchmark::DoNotOptimize(solver.decide_canonical(s.o, c));
  for (auto _ : state) {
    caging = 0;
    for (const auto& c : cs) caging += solver.decide_canonical(s.o, c).verdict == CageVerdict::caging;
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["decisions"] = 8;
  state.counters["caging_of_8"] = static_cast<double>(caging);
}

void BM_CagingSet(benchmark::State& state) {
  const Setup s = make(static_cast<std::size_t>(state.range(0)));
  CagingCurveOptions opt;
  opt.columns = 64;
  opt.bisection_steps = 16;
  const CagingSolver solver(s.P, s.d, opt);
  const auto cp = canonical_placement(s.P, Exact(s.d), s.o);
  double area = 0;
  std::size_t decisions = 0;
  for (auto _ : state) {
    const auto set = solver.caging_set(cp->placement);
    area = set.area, decisions = set.decisions;
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["area"] = area;
  state.counters["decisions"] = static_cast<double>(decisions);
}


// The exact caging curve K(alpha) (pieces + exact break points), cold solver each time
// (building the canonical space is BM_Build; here the per-interval curves are built on first
// use inside the timing).
void BM_ExactCurve(benchmark::State& state) {
  const Setup s = make(static_cast<std::size_t>(state.range(0)));
  const CagingSolver solver(s.P, s.d);
  std::size_t pieces = 0, walks = 0, exact = 0, certified = 0, uncert = 0, igaps = 0;
  double sc = 0, sb = 0, sz = 0;
  ExactCurveOptions opt;
  opt.certify = state.range(1) != 0;
  opt.filters = state.range(2) != 0;
  std::size_t fd = 0, ff = 0;
  for (auto _ : state) {
    const auto k = solver.exact_caging_curve(s.o, opt);
    fd = k.filter_decided, ff = k.filter_fallbacks;
    pieces = k.pieces.size(), walks = k.column_walks, exact = k.exact;
    certified = k.sequence_certified, uncert = k.uncertified_gaps, igaps = k.interval_gaps;
    sc = k.seconds_columns, sb = k.seconds_breaks, sz = k.seconds_certify;
  }
  state.counters["s_columns"] = sc;
  state.counters["s_breaks"] = sb;
  state.counters["s_certify"] = sz;
  state.counters["certified"] = static_cast<double>(certified);
  state.counters["uncertified_gaps"] = static_cast<double>(uncert);
  state.counters["interval_gaps"] = static_cast<double>(igaps);
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["pieces"] = static_cast<double>(pieces);
  state.counters["column_walks"] = static_cast<double>(walks);
  state.counters["all_exact"] = static_cast<double>(exact);
  state.counters["filter_decided"] = static_cast<double>(fd);
  state.counters["filter_fallbacks"] = static_cast<double>(ff);
}

// Convex exact K vs the general caging set of chapter 5 (three_finger::caging_set) on the same
// scene: base fingers slightly outside P on a horizontal chord (dyadic), so the thesis frame is
// a translation; the convex side includes building its solver.
double dyadic(double x) { return std::ldexp(std::floor(std::ldexp(x, 20)), -20); }
struct ChordScene {
  Polygon P;
  Point2 a, b;
};
ChordScene chord_scene(std::size_t n) {
  std::mt19937_64 rng(4000 + n);
  ChordScene sc{test::random_convex_polygon(rng, n), {}, {}};
  double ymin = 1e300, ymax = -1e300;
  for (const auto& v : sc.P.vertices()) ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  const double y0 = dyadic(ymin + 0.15 * (ymax - ymin));
  double xl = 1e300, xr = -1e300;
  const auto& V = sc.P.vertices();
  for (std::size_t i = 0; i < V.size(); ++i) {
    const Point2 s0 = V[i], t0 = V[(i + 1) % V.size()];
    if ((s0.y - y0) * (t0.y - y0) > 0 || s0.y == t0.y) continue;
    const double x = s0.x + (y0 - s0.y) / (t0.y - s0.y) * (t0.x - s0.x);
    xl = std::min(xl, x), xr = std::max(xr, x);
  }
  sc.a = {dyadic(xl) - std::ldexp(1.0, -18), y0};
  sc.b = {dyadic(xr) + std::ldexp(1.0, -18), y0};
  return sc;
}
void BM_ConvexVsGeneral_Convex(benchmark::State& state) {
  const ChordScene sc = chord_scene(static_cast<std::size_t>(state.range(0)));
  std::size_t pieces = 0;
  ExactCurveOptions opt;
  opt.filters = state.range(1) != 0;
  for (auto _ : state) {
    const CagingSolver solver(sc.P, sc.b.x - sc.a.x);
    ExactPlacement q;
    q.translation = ExactPoint2{Exact(-sc.a.x), Exact(-sc.a.y)};
    try {
      pieces = solver.exact_caging_curve(q, opt).pieces.size();
    } catch (const InputError& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["pieces"] = static_cast<double>(pieces);
}
void BM_ConvexVsGeneral_General(benchmark::State& state) {
  const ChordScene sc = chord_scene(static_cast<std::size_t>(state.range(0)));
  std::size_t faces = 0;
  for (auto _ : state) faces = three_finger::caging_set(sc.P, sc.a, sc.b).faces.size();
  state.counters["n"] = static_cast<double>(state.range(0));
  state.counters["faces"] = static_cast<double>(faces);
}

}  // namespace

BENCHMARK(BM_Build)->RangeMultiplier(2)->Range(8, 256)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Decide)->RangeMultiplier(2)->Range(8, 256)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_CagingSet)->RangeMultiplier(2)->Range(8, 256)->Unit(benchmark::kMillisecond)->Iterations(1);
// second argument: 1 = certified piece sequence (the default), 0 = sampled sequence only;
// third: 1 = floating-point interval filters (the default), 0 = every step exact (the path
// before the filters: before/after in one run)
BENCHMARK(BM_ExactCurve)
    ->ArgsProduct({{8, 16, 32, 64, 100, 128, 256}, {1, 0}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// second argument: filters on (1) / off (0)
BENCHMARK(BM_ConvexVsGeneral_Convex)
    ->ArgsProduct({{8, 16, 32}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_ConvexVsGeneral_General)->Arg(8)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
