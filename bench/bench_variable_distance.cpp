// SPDX-License-Identifier: GPL-3.0-or-later
// Chapter 9, any base distance (docs/performance.md, "Any base distance"): the lower rigid
// translate structure (Lemma 9.3.4) vs the direct O(n) reference and canonical_placement (O(n^2));
// its build time; the escaping-distance query of VariableDistanceStructure over 16 distinct base
// distances with a warm per-d cache and with a cold one (capacity 1, every query a new d), vs the
// direct path: a fresh CagingSolver per d + decide, and a cached solver + decide (the θ-walk).
// Random convex n-gons (tests/support), seed 9100 + n; placements as in
// tests/convex/test_variable_distance.cpp (rational |b - a|, third finger just above P).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/variable_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;

namespace {

double grid(double x) { return std::round(x * 1048576.0) / 1048576.0; }

// The top of P[q] over the thesis abscissa x (doubles: choosing placements only).
double top_at(const Polygon& P, const ExactPlacement& q, double x) {
  double top = -1e300;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const ExactPoint2 u = q.apply(P.vertex(i)), v = q.apply(P.vertex(i + 1));
    const double ux = to_double(u.x), vx = to_double(v.x), uy = to_double(u.y), vy = to_double(v.y);
    if ((ux - x) * (vx - x) > 0 || ux == vx) continue;
    top = std::max(top, uy + (x - ux) * (vy - uy) / (vx - ux));
  }
  return top;
}

struct Query {
  Point2 a, b, c;
  Exact d;
  ExactPlacement q;
  ExactPoint2 ct;
};

struct Scene {
  Polygon P;
  std::unique_ptr<VariableDistanceStructure> warm;
  std::vector<Query> queries;  // 16 distinct d, 4 placements each
};

Scene& scene(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Scene>> cache;
  auto& s = cache[n];
  if (s) return *s;
  std::mt19937_64 rng(9100 + n);
  s = std::make_unique<Scene>(Scene{test::random_convex_polygon(rng, n)});
  const Polygon& P = s->P;
  s->warm = std::make_unique<VariableDistanceStructure>(P);
  const double L = std::max(P.bbox().xmax - P.bbox().xmin, P.bbox().ymax - P.bbox().ymin);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> pq(2, 40);
  int distinct = 0;
  for (int tries = 0; distinct < 16 && tries < 2000; ++tries) {
    int p = pq(rng), q = pq(rng) - 1;
    if (q >= p) continue;
    const double len = (0.3 + 0.5 * u(rng)) * L;
    const double sc = std::max(1.0, std::round(len / (p * p + q * q) * 1048576.0)) / 1048576.0;
    const Point2 w{sc * (p * p - q * q), sc * 2 * p * q};
    std::optional<RigidTranslate> t;
    try {
      t = s->warm->translates().query(ExactPoint2(Point2{0, 0}), ExactPoint2(w));
    } catch (const InputError&) {
      continue;
    }
    if (!t) continue;
    const double dn = std::hypot(w.x, w.y), o = 0.01 * L;
    const Point2 a{grid(to_double(t->p.x) + w.y / dn * o), grid(to_double(t->p.y) - w.x / dn * o)};
    const Point2 b{a.x + w.x, a.y + w.y};
    if (P.locate(a) < 0 || P.locate(b) < 0) continue;
    const Exact d = *rational_sqrt(Exact(Exact(w.x) * w.x + Exact(w.y) * w.y));
    ExactPlacement qq;
    qq.cos = Exact(w.x) / d;
    qq.sin = Exact(-w.y) / d;
    const ExactPoint2 ra = ExactPlacement{qq.cos, qq.sin, {Exact(0), Exact(0)}}.apply(a);
    qq.translation = {Exact(-ra.x), Exact(-ra.y)};
    std::vector<Query> mine;
    try {
      for (int k = 0; k < 4; ++k) {
        const double x = to_double(d) * (0.3 + 0.4 * u(rng));
        const double y = top_at(P, qq, x) + (0.002 + 0.05 * u(rng) * u(rng)) * L;
        const double cs = to_double(qq.cos), sn = to_double(qq.sin);
        const Point2 c{a.x + cs * x + sn * y, a.y - sn * x + cs * y};
        if (P.locate(c) <= 0) continue;
        (void)s->warm->query(a, b, c);  // skip lines the algorithms refuse (general position)
        mine.push_back({a, b, c, d, qq, qq.apply(c)});
      }
    } catch (const InputError& e) {
      if (std::getenv("VD_BENCH_DEBUG")) std::fprintf(stderr, "n=%zu skip: %s\n", n, e.what());
      continue;
    }
    if (mine.empty()) continue;
    ++distinct;
    for (auto& m : mine) s->queries.push_back(std::move(m));
  }
  if (s->queries.empty()) throw std::runtime_error("bench_variable_distance: no placements for n = " + std::to_string(n));
  return *s;
}

void BM_LowerRigidTranslate_Structure(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    benchmark::DoNotOptimize(s.warm->translates().query(ExactPoint2(q.a), ExactPoint2(q.b)));
  }
  st.counters["intervals"] = static_cast<double>(s.warm->translates().interval_count());
}

void BM_LowerRigidTranslate_Reference(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    benchmark::DoNotOptimize(lower_rigid_translate_reference(s.P, ExactPoint2(q.a), ExactPoint2(q.b)));
  }
}

void BM_CanonicalPlacement(benchmark::State& st) {  // chapter 6's O(n^2) canonical placement
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    const Orientation o = Orientation::from_t(Exact(q.q.sin / (1 + q.q.cos)));
    benchmark::DoNotOptimize(canonical_placement(s.P, q.d, o));
  }
}

void BM_LowerRigidTranslate_Build(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(LowerRigidTranslateStructure(s.P));
}

// Escaping-distance query, per-d solvers cached (16 distinct d, all fit the cache).
void BM_EscapingDistance_WarmCache(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  for (const Query& q : s.queries) (void)s.warm->query(q.a, q.b, q.c);
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    benchmark::DoNotOptimize(s.warm->query(q.a, q.b, q.c));
  }
  st.counters["distinct_d"] = static_cast<double>(s.warm->solvers_built());
}

// Cached solver + decide (the θ-walk of Cor. 7.4.3) on the same placements.
void BM_Decide_CachedSolver(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    benchmark::DoNotOptimize(s.warm->solver(q.d).decide(q.q, q.ct));
  }
}

// Every query a new d: the structure with cache capacity 1 over the 16 distances in turn (each
// consecutive query has another d), vs a fresh CagingSolver per query + decide.
void BM_EscapingDistance_ColdCache(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  VariableDistanceOptions opt;
  opt.cache_capacity = 1;
  const VariableDistanceStructure V(s.P, opt);
  std::vector<const Query*> order;  // one placement per distance, distances alternating
  for (const Query& q : s.queries)
    if (order.empty() || !(order.back()->d == q.d)) order.push_back(&q);
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = *order[i++ % order.size()];
    benchmark::DoNotOptimize(V.query(q.a, q.b, q.c));
  }
}

void BM_Decide_FreshSolver(benchmark::State& st) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  std::size_t i = 0;
  for (auto _ : st) {
    const Query& q = s.queries[i++ % s.queries.size()];
    const CagingSolver solver(s.P, to_double(q.d));
    benchmark::DoNotOptimize(solver.decide(q.q, q.ct));
  }
}

}  // namespace

BENCHMARK(BM_LowerRigidTranslate_Structure)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LowerRigidTranslate_Reference)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CanonicalPlacement)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LowerRigidTranslate_Build)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_EscapingDistance_WarmCache)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Decide_CachedSolver)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EscapingDistance_ColdCache)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond)->Iterations(8);
BENCHMARK(BM_Decide_FreshSolver)->RangeMultiplier(2)->Range(8, 128)->Unit(benchmark::kMillisecond)->Iterations(8);

BENCHMARK_MAIN();
