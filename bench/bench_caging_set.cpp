// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of C(a, b) (thesis 5.3): equilibrium curves, the exact arrangement of E_P(a, b) ∪ ∂P,
// exact face samples, and (separately) the labels. Convex: random convex n-gons; non-convex:
// random star polygons (fixed seeds, coordinates rounded to 1/64). Base fingers below P.
// Counters: n, curves, supports, arrangement edges, faces, regions, phase CPU seconds, peak RSS
// (MB, process-wide: run one size per process for per-size figures).
// The geometry runs use a constant oracle (no decision) so they time the arrangement alone;
// BM_Labelled_* use the default PlacementDecider (exact G_δ) for every face outside P.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <optional>
#include <random>

#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "support/test_support.hpp"

namespace {

using namespace cagekit;
using namespace cagekit::three_finger;

// Coordinates rounded to 1/64: small exact rationals, like measured part outlines.
double r64(double v) { return std::round(v * 64) / 64; }

// Random convex n-gon (fixed seed per n): vertices on the circle of radius 10 at jittered
// angles 2 pi (i + 1/2 + u) / n, u uniform in [-0.3, 0.3] (no parallel edges in general).
Polygon convex(int n) {
  std::mt19937 rng(1000 + n);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5 + u(rng)) / n;
    v.push_back({r64(10 * std::cos(t)), r64(10 * std::sin(t))});
  }
  return Polygon::from_vertices(v);
}

// Random star n-gon (n even, fixed seed per n): radii 10 and 6 alternating, each scaled by
// 1 + w, w uniform in [-0.05, 0.05], at angles jittered as above by up to 0.2 of a step.
Polygon star(int n) {
  std::mt19937 rng(2000 + n);
  std::uniform_real_distribution<double> u(-0.2, 0.2), w(-0.05, 0.05);
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5 + u(rng)) / n, r = (i % 2 ? 6 : 10) * (1 + w(rng));
    v.push_back({r64(r * std::cos(t)), r64(r * std::sin(t))});
  }
  return Polygon::from_vertices(v);
}

// The regular n-gon and the regular star (radii 10, 6) of the earlier measurements: symmetric,
// so many equilibrium curves share supports (regular convex n = 8: 128 curves on 13 supports;
// the random convex 8-gon: 168 curves on 135 supports), and even n gives parallel edges.
Polygon regular_convex(int n) {
  std::vector<Point2> v;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + 0.5) / n;
    v.push_back({r64(10 * std::cos(t)), r64(10 * std::sin(t))});
  }
  return Polygon::from_vertices(v);
}
Polygon regular_star(int n) {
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

// Base fingers 0.05 outside the midpoints of edges 0 and n/3 (outward normal (dy, -dx) of a
// counterclockwise edge), rounded to 1/64 (scripts/caging_set_vs_check.sh does the same), so
// that C(a, b) is not empty and the translation-escape clip region is large.
std::pair<Point2, Point2> base_at_part(const Polygon& P) {
  const auto& V = P.vertices();
  const std::size_t n = V.size();
  auto push = [&](std::size_t e) {
    const Point2 p = V[e], q = V[(e + 1) % n];
    const double dx = q.x - p.x, dy = q.y - p.y, l = std::hypot(dx, dy);
    return Point2{r64((p.x + q.x) / 2 + 0.05 * dy / l), r64((p.y + q.y) / 2 - 0.05 * dx / l)};
  };
  return {push(0), push(n / 3)};
}

// clip: CagingSetOptions::clip_pieces (false: the arrangement before clipping).
void run(benchmark::State& state, const Polygon& P, bool labelled, bool pieces = true,
         bool clip = true, std::optional<std::pair<Point2, Point2>> base = std::nullopt,
         bool pockets = true) {
  CagingSetOptions opt;
  opt.clip_pockets = pockets;  // false: half-planes and int P only (the clipping before)
  opt.curve_pieces = pieces;  // false: whole circles and limaçons (the earlier arrangement)
  opt.clip_pieces = clip;
  Point2 a{-3, -11}, b{3, -11};  // below P (all radii <= 10.5)
  if (base) a = base->first, b = base->second;
  CagingSet cs;
  for (auto _ : state) {
    if (labelled) {
      PlacementDecider d(P);
      cs = caging_set(P, a, b, [&](const Point2& x, const Point2& y, const Point2& z) {
        return d.decide(x, y, z).verdict;
      }, opt);
    } else {
      cs = caging_set(P, a, b, [](const Point2&, const Point2&, const Point2&) {
        return PlacementVerdict::non_caging;
      }, opt);
    }
    benchmark::DoNotOptimize(cs);
  }
  state.counters["n"] = static_cast<double>(P.size());
  state.counters["oracle_calls"] = static_cast<double>(cs.counts.oracle_calls);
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
  state.counters["caging_area"] = cs.caging_area;
  state.counters["supports_in_pieces"] = static_cast<double>(cs.counts.supports_in_pieces);
  state.counters["supports_whole"] = static_cast<double>(cs.counts.supports_whole);
  state.counters["arcs_dropped"] = static_cast<double>(cs.counts.piece_arcs_dropped);
  state.counters["clip_halfplanes"] = static_cast<double>(cs.counts.clip_halfplanes);
  state.counters["clip_arcs"] = static_cast<double>(cs.counts.clip_arcs);
  state.counters["clip_outside"] = static_cast<double>(cs.counts.clip_dropped_outside);
  state.counters["clip_inside"] = static_cast<double>(cs.counts.clip_dropped_inside);
  state.counters["clip_kept"] = static_cast<double>(cs.counts.clip_kept);
  state.counters["clip_s"] = cs.timings.clip;
  state.counters["clip_pockets"] = static_cast<double>(cs.counts.clip_pockets);
  state.counters["clip_pocket_dirs"] = static_cast<double>(cs.counts.clip_pocket_directions);
  state.counters["clip_pocket_dropped"] = static_cast<double>(cs.counts.clip_dropped_pocket);
  state.counters["clip_curves_skipped"] = static_cast<double>(cs.counts.clip_curves_skipped);
  state.counters["clip_supports_dropped"] = static_cast<double>(cs.counts.clip_supports_dropped);
  state.counters["undecided_faces"] = static_cast<double>(cs.counts.undecided_faces);
  state.counters["faces_sampled_by_ulps"] = static_cast<double>(cs.counts.faces_sampled_by_ulps);
  state.counters["rss_MB"] = peak_rss_mb();
}

// The glyph C (DejaVu Sans Bold, n = 26), base fingers left of it (docs/performance.md).
Polygon glyph_c() { return cagekit::test::load_shape("glyphs", "dejavusans-bold_u0043_C_n26.json"); }

void BM_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), false); }
void BM_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), false); }
void BM_RegularConvex(benchmark::State& s) { run(s, regular_convex(static_cast<int>(s.range(0))), false); }
void BM_RegularStar(benchmark::State& s) { run(s, regular_star(static_cast<int>(s.range(0))), false); }
void BM_Labelled_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), true); }
void BM_Labelled_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), true); }
void BM_Labelled_RegularConvex(benchmark::State& s) { run(s, regular_convex(static_cast<int>(s.range(0))), true); }
void BM_Labelled_RegularStar(benchmark::State& s) { run(s, regular_star(static_cast<int>(s.range(0))), true); }
// The earlier arrangement (whole circles and limaçons), for the ratio.
void BM_Whole_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), false, false); }
void BM_Whole_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), false, false); }
void BM_Whole_RegularConvex(benchmark::State& s) { run(s, regular_convex(static_cast<int>(s.range(0))), false, false); }
void BM_Whole_RegularStar(benchmark::State& s) { run(s, regular_star(static_cast<int>(s.range(0))), false, false); }

// Without clipping (the arrangement before), for the ratio.
void BM_NoClip_Convex(benchmark::State& s) { run(s, convex(static_cast<int>(s.range(0))), false, true, false); }
void BM_NoClip_Star(benchmark::State& s) { run(s, star(static_cast<int>(s.range(0))), false, true, false); }
// Base fingers at the part (C(a, b) not empty), exact G_δ labels; with and without clipping.
void BM_AtPart_Convex(benchmark::State& s) {
  const Polygon P = convex(static_cast<int>(s.range(0)));
  run(s, P, true, true, true, base_at_part(P));
}
void BM_AtPart_Star(benchmark::State& s) {
  const Polygon P = star(static_cast<int>(s.range(0)));
  run(s, P, true, true, true, base_at_part(P));
}
void BM_AtPartNoClip_Convex(benchmark::State& s) {
  const Polygon P = convex(static_cast<int>(s.range(0)));
  run(s, P, true, true, false, base_at_part(P));
}
void BM_AtPartNoClip_Star(benchmark::State& s) {
  const Polygon P = star(static_cast<int>(s.range(0)));
  run(s, P, true, true, false, base_at_part(P));
}
// Clipped by the half-planes and int P only, not in the pockets of conv(P) \ P (the ratio).
void BM_NoPocket_Star(benchmark::State& s) {
  run(s, star(static_cast<int>(s.range(0))), false, true, true, std::nullopt, false);
}
void BM_AtPartNoPocket_Star(benchmark::State& s) {
  const Polygon P = star(static_cast<int>(s.range(0)));
  run(s, P, true, true, true, base_at_part(P), false);
}
// Glyph C, labelled; range(0) = 1: clipped, 0: not clipped, 2: clipped without pockets.
void BM_GlyphC(benchmark::State& s) {
  run(s, glyph_c(), true, true, s.range(0) != 0, std::pair<Point2, Point2>{{-45, -5}, {-45, 10}},
      s.range(0) != 2);
}

}  // namespace

// One size per process for a peak-memory figure per size: scripts/bench_caging_set.sh runs
// --benchmark_filter='^BM_Convex/32/' etc. with a time limit.
BENCHMARK(BM_Convex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Star)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RegularConvex)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_RegularStar)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
#define CAGEKIT_SIZES ->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1)
BENCHMARK(BM_Labelled_Convex) CAGEKIT_SIZES;
BENCHMARK(BM_Labelled_Star) CAGEKIT_SIZES;
BENCHMARK(BM_Labelled_RegularConvex) CAGEKIT_SIZES;
BENCHMARK(BM_Labelled_RegularStar) CAGEKIT_SIZES;
BENCHMARK(BM_Whole_Convex) CAGEKIT_SIZES;
BENCHMARK(BM_Whole_Star) CAGEKIT_SIZES;
BENCHMARK(BM_Whole_RegularConvex) CAGEKIT_SIZES;
BENCHMARK(BM_Whole_RegularStar) CAGEKIT_SIZES;
BENCHMARK(BM_NoClip_Convex) CAGEKIT_SIZES;
BENCHMARK(BM_NoClip_Star) CAGEKIT_SIZES;
BENCHMARK(BM_AtPart_Convex) CAGEKIT_SIZES;
BENCHMARK(BM_AtPart_Star) CAGEKIT_SIZES;
BENCHMARK(BM_AtPartNoClip_Convex) CAGEKIT_SIZES;
BENCHMARK(BM_AtPartNoClip_Star) CAGEKIT_SIZES;
BENCHMARK(BM_NoPocket_Star) CAGEKIT_SIZES;
BENCHMARK(BM_AtPartNoPocket_Star) CAGEKIT_SIZES;
BENCHMARK(BM_GlyphC)->Arg(1)->Arg(0)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
