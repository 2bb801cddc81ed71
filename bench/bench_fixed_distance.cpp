// SPDX-License-Identifier: GPL-3.0-or-later
// FixedDistanceStructure (thesis chapter 8; docs/performance.md, "Fixed base distance"):
// preprocessing time and file size vs n, query time vs n on a random and a near-boundary set of
// placements (median per query, and how often the exact path ran), and the direct decisions
// (CagingSolver::decide, three_finger::PlacementDecider = G_δ) on the same placements in the same
// run. Random convex n-gons (tests/support), seed 8100 + n; d = 5 j / 16 at about 0.65 of P's
// smallest extent; base fingers at distance exactly d in axis and 3-4-5 directions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "../src/convex/fixed_distance_tree.hpp"
#include "convex/fixed_distance_support.hpp"
#include "support/test_support.hpp"

using namespace cagekit;
using namespace cagekit::convex;
using namespace cagekit::fixed_test;

namespace {

struct Placement {
  Point2 a, b, c;
};

struct Scene {
  Polygon P;
  double d = 0;
  std::unique_ptr<FixedDistanceStructure> S;      // with the certified subdivision (default)
  std::unique_ptr<FixedDistanceStructure> S_old;  // version-1 path: filters, interval walk, exact
  std::unique_ptr<FixedDistanceStructure> S_plain;  // the same without the quiet-segment shortcut
  std::unique_ptr<CagingSolver> solver;
  std::vector<Placement> random, near;
};

// The structure with the certified subdivision, built on first use (its build dominates the
// set-up time and only BM_Structure* / BM_Preprocess need it).
const FixedDistanceStructure& with_tree(Scene& s) {
  if (!s.S) {
    FixedDistanceOptions o;
    o.tree = true;  // default budget (FixedDistanceOptions::tree_max_nodes)
    s.S = std::make_unique<FixedDistanceStructure>(s.P, s.d, o);
  }
  return *s.S;
}

Scene& scene(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Scene>> cache;
  auto& s = cache[n];
  if (s) return *s;
  std::mt19937_64 rng(8100 + n);
  for (;;) {
    auto sc = std::make_unique<Scene>(Scene{test::random_convex_polygon(rng, n)});
    sc->d = pick_distance(sc->P, 0.65);
    try {
      FixedDistanceOptions old;
      old.tree = false;
      sc->S_old = std::make_unique<FixedDistanceStructure>(sc->P, sc->d, old);
      old.quiet_segments = false;
      sc->S_plain = std::make_unique<FixedDistanceStructure>(sc->P, sc->d, old);
      sc->solver = std::make_unique<CagingSolver>(sc->P, sc->d);
      if (!sc->solver->skipped().empty()) continue;
    } catch (const InputError&) {
      continue;
    }
    std::uniform_real_distribution<double> U(0, 1);
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& v : sc->P.vertices())
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    const double size = std::max(xmax - xmin, ymax - ymin);
    const Exact de(sc->d);
    for (int k = 0; k < 3000 && (sc->random.size() < 200 || (sc->near.size() < 40 && k < 600)); ++k) {
      const auto B = random_base(sc->P, sc->d, rng);
      if (!B) continue;
      // random set: half just above P (where caging placements are), half anywhere in the box
      for (int j = 0; j < 4 && sc->random.size() < 200; ++j) {
        std::optional<Point2> c;
        if (j < 2) c = third_above(sc->P, *B, 0.05 + 0.9 * U(rng), size * 0.05 * U(rng));
        else c = Point2{xmin - 0.3 * size + 1.6 * size * U(rng), ymin - 0.3 * size + 1.6 * size * U(rng)};
        if (c && sc->P.locate(*c) >= 0) sc->random.push_back({B->a, B->b, *c});
      }
      for (double frac : {0.3, 0.5, 0.7}) {
        if (sc->near.size() >= 40) break;
        const auto hb = boundary_heights(sc->P, *sc->solver, *B, frac, de, 1e-9 * size);
        if (hb)
          for (double off : {-1e-9, 1e-9}) {
            const auto c = third_above(sc->P, *B, frac, 0.5 * (hb->first + hb->second) + off * size);
            if (c && sc->P.locate(*c) >= 0) sc->near.push_back({B->a, B->b, *c});
          }
      }
    }
    s = std::move(sc);
    return *s;
  }
}

double median_us(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void preprocess(benchmark::State& st, bool tree) {
  const std::size_t n = static_cast<std::size_t>(st.range(0));
  Scene& s = scene(n);
  std::size_t bytes = 0;
  FixedDistanceTreeInfo info;
  double load_s = 0;
  for (auto _ : st) {
    FixedDistanceOptions o;
    o.tree = tree;
    FixedDistanceStructure S(s.P, s.d, o);
    std::ostringstream out;
    S.save(out);
    bytes = out.str().size();
    info = S.tree_info();
    st.PauseTiming();
    std::istringstream in(out.str());
    const auto t0 = std::chrono::steady_clock::now();
    const auto L = FixedDistanceStructure::load(in, s.P, o);
    load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(L.event_count());
    st.ResumeTiming();
    benchmark::DoNotOptimize(bytes);
  }
  st.counters["events"] = static_cast<double>(s.S_old->event_count());
  st.counters["file_bytes"] = static_cast<double>(bytes);
  st.counters["d"] = s.d;
  st.counters["tree_nodes"] = static_cast<double>(info.nodes);
  st.counters["tree_certified"] = static_cast<double>(info.certified);
  st.counters["tree_walker_calls"] = static_cast<double>(info.walker_calls);
  st.counters["tree_build_s"] = info.build_seconds;
  st.counters["load_s"] = load_s;  // wall clock: rebuild + verification of every certificate
}
void BM_Preprocess(benchmark::State& st) { preprocess(st, true); }
void BM_PreprocessOld(benchmark::State& st) { preprocess(st, false); }

template <class F>
void run_set(benchmark::State& st, const std::vector<Placement>& set, F&& one) {
  if (set.empty()) {
    st.SkipWithError("no placements");
    return;
  }
  std::vector<double> us;
  for (const auto& p : set) {
    const auto t0 = std::chrono::steady_clock::now();
    one(p);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::size_t i = 0;
  for (auto _ : st) {
    one(set[i]);
    i = (i + 1) % set.size();
  }
  st.counters["median_us"] = median_us(us);
  st.counters["placements"] = static_cast<double>(set.size());
}

void structure_set(benchmark::State& st, bool near, bool old = false, bool plain = false) {
  Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  const auto& set = near ? s.near : s.random;
  const FixedDistanceStructure& S = plain ? *s.S_plain : old ? *s.S_old : with_tree(s);
  S.reset_stats();
  std::size_t caging = 0;
  // per-stage times of the first pass over the set (which stage answered each placement)
  std::vector<double> t_filter, t_walk, t_exact, t_all;
  for (const auto& p : set) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto a = S.query(p.a, p.b, p.c);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    t_all.push_back(us);
    (a.exact ? t_exact : a.method.rfind("filter", 0) == 0 ? t_filter : t_walk).push_back(us);
  }
  auto mean = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m += x;
    return v.empty() ? 0.0 : m / static_cast<double>(v.size());
  };
  st.counters["mean_us"] = mean(t_all);
  st.counters["filter_median_us"] = median_us(t_filter);
  st.counters["walk_median_us"] = median_us(t_walk);
  st.counters["walk_mean_us"] = mean(t_walk);
  st.counters["exact_mean_us"] = mean(t_exact);
  {
    const auto& k = S.stats();
    const double w = static_cast<double>(std::max<std::size_t>(1, k.walked + k.exact));
    st.counters["segs_walked"] = static_cast<double>(k.segments_walked) / w;  // per interval walk
    st.counters["segs_skipped"] = static_cast<double>(k.segments_skipped) / w;
  }
  S.reset_stats();
  run_set(st, set, [&](const Placement& p) {
    const auto a = S.query(p.a, p.b, p.c);
    caging += a.verdict == FixedDistanceVerdict::caging;
    benchmark::DoNotOptimize(a);
  });
  const auto& k = S.stats();
  const double q = static_cast<double>(std::max<std::size_t>(1, k.queries));
  st.counters["exact_fraction"] = static_cast<double>(k.exact) / q;        // the exact walk ran
  st.counters["exact_event_fraction"] = static_cast<double>(k.exact_event) / q;  // of which: short exact stage (event orientation)
  st.counters["walk_fraction"] = static_cast<double>(k.walked) / q;        // interval θ-walk
  st.counters["filter_fraction"] = static_cast<double>(k.filtered) / q;    // certified rejection
  st.counters["tree_fraction"] = static_cast<double>(k.tree) / q;          // certified subdivision
  st.counters["caging_fraction"] = static_cast<double>(caging) / static_cast<double>(std::max<std::size_t>(1, k.queries));
}
void BM_StructureRandom(benchmark::State& st) { structure_set(st, false); }
void BM_StructureNear(benchmark::State& st) { structure_set(st, true); }
void BM_OldStructureRandom(benchmark::State& st) { structure_set(st, false, true); }
void BM_OldStructureNear(benchmark::State& st) { structure_set(st, true, true); }
void BM_PlainWalkRandom(benchmark::State& st) { structure_set(st, false, true, true); }
void BM_PlainWalkNear(benchmark::State& st) { structure_set(st, true, true, true); }

void direct_set(benchmark::State& st, bool near) {
  const Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  const Exact de(s.d);
  run_set(st, near ? s.near : s.random, [&](const Placement& p) {
    try {
      benchmark::DoNotOptimize(direct_decide(*s.solver, p.a, p.b, p.c, de));
    } catch (const InputError&) {
    }
  });
}
void BM_DirectRandom(benchmark::State& st) { direct_set(st, false); }
void BM_DirectNear(benchmark::State& st) { direct_set(st, true); }

void gdelta_set(benchmark::State& st, bool near) {
  const Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  static std::map<std::size_t, std::unique_ptr<three_finger::PlacementDecider>> deciders;
  auto& g = deciders[s.P.size()];
  if (!g) g = std::make_unique<three_finger::PlacementDecider>(s.P);
  run_set(st, near ? s.near : s.random, [&](const Placement& p) { benchmark::DoNotOptimize(g->decide(p.a, p.b, p.c)); });
}
void BM_GDeltaRandom(benchmark::State& st) { gdelta_set(st, false); }
void BM_GDeltaNear(benchmark::State& st) { gdelta_set(st, true); }

// The certified subdivision alone, on canonical placements with a uniformly random orientation
// (the placements above have only the 8 base directions of the generators): c at a random x over
// P[θ] and a random height up to 0.05 of P's size above ∂P[θ]. Counters: the fraction the tree
// answers, and how many of those answers the exact decide_canonical confirms (all of them).
void BM_TreeCanonical(benchmark::State& st) {
  const Scene& s = scene(static_cast<std::size_t>(st.range(0)));
  const auto curves = two_finger_equilibrium_curves(s.solver->space(), EquilibriumOptions{true});
  const detail::FloatWalker W(s.solver->space(), curves);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const auto& v : s.P.vertices())
    xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
  const double size = std::max(xmax - xmin, ymax - ymin);
  detail::CertifiedTree T = detail::CertifiedTree::build(W, size, detail::TreeOptions{});
  struct Q {
    std::size_t k;
    double t, x, y;
  };
  std::vector<Q> qs;
  std::mt19937_64 rng(77 + s.P.size());
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 20000 && qs.size() < 2000; ++i) {
    const double t = std::tan((U(rng) - 0.5) * 3.14159265358979);
    const auto k = W.locate({t, t});
    if (!k || !W.interval_defined(*k)) continue;
    double lo = 1e300, hi = -1e300;
    for (std::size_t v = 0; v < W.vertex_count(); ++v) {
      double x, y;
      W.vertex_at(*k, v, t, x, y);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    const double x = lo + (hi - lo) * U(rng);
    std::size_t j;
    if (!W.chain_edge_at(*k, t, x, j)) continue;
    double xr, yr, xl, yl;
    W.vertex_at(*k, j, t, xr, yr);
    W.vertex_at(*k, (j + 1) % W.vertex_count(), t, xl, yl);
    qs.push_back({*k, t, x, yl + (x - xl) * (yr - yl) / (xr - xl) + 0.05 * size * U(rng)});
  }
  std::size_t answered = 0, confirmed = 0, caging = 0;
  for (const auto& q : qs) {
    const int a = T.query(W, q.k, {q.t, q.t}, {q.x, q.x}, {q.y, q.y});
    if (a == 0) continue;
    ++answered;
    caging += a > 0;
    const auto r = s.solver->decide_canonical(Orientation::from_t(Exact(q.t)), ExactPoint2{Exact(q.x), Exact(q.y)});
    confirmed += (a > 0) == (r.verdict == CageVerdict::caging) && r.verdict != CageVerdict::boundary;
  }
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& q = qs[i];
    benchmark::DoNotOptimize(T.query(W, q.k, {q.t, q.t}, {q.x, q.x}, {q.y, q.y}));
    i = (i + 1) % qs.size();
  }
  st.counters["placements"] = static_cast<double>(qs.size());
  st.counters["tree_fraction"] = static_cast<double>(answered) / static_cast<double>(std::max<std::size_t>(qs.size(), 1));
  st.counters["tree_caging"] = static_cast<double>(caging);
  st.counters["confirmed"] = static_cast<double>(confirmed);
  st.counters["tree_nodes"] = static_cast<double>(T.nodes.size());
}

#define SIZES ->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()
BENCHMARK(BM_Preprocess) SIZES->Iterations(1);
BENCHMARK(BM_PreprocessOld) SIZES->Iterations(1);
BENCHMARK(BM_StructureRandom) SIZES;
BENCHMARK(BM_OldStructureRandom) SIZES;
BENCHMARK(BM_StructureNear) SIZES;
BENCHMARK(BM_OldStructureNear) SIZES;
BENCHMARK(BM_PlainWalkRandom) SIZES;
BENCHMARK(BM_PlainWalkNear) SIZES;
BENCHMARK(BM_TreeCanonical) SIZES;
BENCHMARK(BM_DirectRandom) SIZES;
BENCHMARK(BM_DirectNear) SIZES;
BENCHMARK(BM_GDeltaRandom) SIZES;
BENCHMARK(BM_GDeltaNear) SIZES;

}  // namespace

BENCHMARK_MAIN();
