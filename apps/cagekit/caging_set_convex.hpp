// SPDX-License-Identifier: GPL-3.0-or-later
// The convex path of `cagekit caging-set` (thesis chapters 6-7, section 8.4.2): the exact
// caging curve K of the canonical placement for base fingers a, b in P's frame, as JSON and SVG.
// Used by `cagekit canonical --exact-curve` and meant to be called from cmd_caging_set.cpp for
// convex polygons (unless the general algorithm is forced).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::cli {

/// JSON of an exact caging curve: `exact`, `model`, `breaks` (exact, how, defining polynomial
/// in u with its isolating interval, the map x = xn(u)/xd(u), an exact enclosure and a double),
/// `pieces` (kind, features, wall, curve polynomials, from/to break indices, polyline), `area`.
nlohmann::json exact_curve_json(const convex::ExactCagingCurve& k, bool with_polyline = true);

/// SVG: P (gray), C shaded between ∂P and K, K bold, one colour per piece kind, break points.
std::string draw_exact_curve(const convex::ExactCagingCurve& k, double d, double width = 900);

/// `cagekit caging-set POLYGON --base ax ay bx by` for a convex P: prints the exact K (text or
/// JSON) and writes the SVG when `svg` is non-empty. Returns the exit code. Throws InputError
/// (unsupported) when |b - a| is irrational or the polygon has degenerate equilibrium families;
/// the caller may then fall back to the general algorithm.
int run_convex_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json,
                          const std::string& svg, double width = 900);

/// The automatic convex path of `cagekit caging-set`: when P is convex, |b - a| rational, the
/// polygon has no unsupported degeneracy and the exact K is certified (sequence and breaks),
/// prints C(q) (JSON: "algorithm": "convex", regions, caging_curve, area, timings) and returns
/// true. Otherwise returns false with the reason in convex_fallback_reason() (the general
/// algorithm then runs and reports it as "convex_path"), or, with `force` (--convex), throws
/// InputError(unsupported) naming the reason.
bool try_convex_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json, const std::string& svg,
                           bool force, double width = 900);
/// Why the last try_convex_caging_set fell back (empty: it did not, or was not tried).
std::string& convex_fallback_reason();

}  // namespace cagekit::cli
