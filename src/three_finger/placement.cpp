// SPDX-License-Identifier: GPL-3.0-or-later
#include "cagekit/three_finger/placement.hpp"

#include <chrono>
#include <optional>
#include <string>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/three_finger/connectivity_graph.hpp"
#include "cagekit/two_finger/caging.hpp"

namespace cagekit::three_finger {

struct PlacementDecider::Impl {
  const Polygon& polygon;
  PlacementOptions options;
  two_finger::CagingQuery pairs;
  // Empty when the polygon is outside the graph's validated magnitude range (it says why in
  // `graph_unsupported`); decisions then go to the sound certifier.
  std::optional<ConnectivityGraph> graph;
  std::string graph_unsupported;
  Impl(const Polygon& p, const PlacementOptions& o)
      : polygon(p), options(o), pairs(two_finger::CagingQuery::build(p)) {
    try {
      graph.emplace(p);
    } catch (const InputError& e) {
      if (e.code() != InputErrorCode::unsupported) throw;
      graph_unsupported = e.what();
    }
  }
};

PlacementDecider::PlacementDecider(const Polygon& polygon, const PlacementOptions& options)
    : impl_(std::make_unique<Impl>(polygon, options)) {}
PlacementDecider::~PlacementDecider() = default;
PlacementDecider::PlacementDecider(PlacementDecider&&) noexcept = default;
PlacementDecider& PlacementDecider::operator=(PlacementDecider&&) noexcept = default;

PlacementDecision PlacementDecider::decide(const Point2& a, const Point2& b, const Point2& c) const {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  for (const Point2* f : {&a, &b, &c})
    if (impl_->polygon.locate(*f) < 0)
      throw InputError(InputErrorCode::bad_finger, "a finger lies in the interior of the polygon");
  PlacementDecision d;
  // 1. A caging pair makes the triple caging (monotonicity in the set of fingers).
  const std::pair<const Point2*, const Point2*> pairs[] = {{&a, &b}, {&b, &c}, {&a, &c}};
  static const char* names[] = {"a, b", "b, c", "a, c"};
  for (int k = 0; k < 3; ++k) {
    if (*pairs[k].first == *pairs[k].second) continue;
    if (impl_->pairs.query(*pairs[k].first, *pairs[k].second).caging) {
      d.verdict = PlacementVerdict::caging;
      d.method = std::string("two-finger sub-cage (exact): fingers ") + names[k] + " alone cage P";
      d.seconds = elapsed();
      return d;
    }
  }
  // 2. The connectivity graph G_δ (exact), or on request the certifying search.
  if (impl_->options.method == PlacementMethod::connectivity_graph && !impl_->graph)
    d.graph_not_applicable = impl_->graph_unsupported;
  if (impl_->options.method == PlacementMethod::connectivity_graph && impl_->graph) {
    try {
      const ConnectivityDecision g = impl_->graph->decide(a, b, c);
      d.verdict = g.caging ? PlacementVerdict::caging : PlacementVerdict::non_caging;
      d.method = "connectivity graph G_δ (exact): " + g.reason;
      d.graph_nodes = g.stats.nodes_visited;
      d.seconds = elapsed();
      return d;
    } catch (const InputError& e) {
      // e.g. a finger beyond the graph's coordinate range: the sound certifier decides instead
      if (e.code() != InputErrorCode::unsupported) throw;
      d.graph_not_applicable = e.what();
    }
  }
  const std::string fallback =
      d.graph_not_applicable.empty() ? "" : " (connectivity graph not applicable: " + d.graph_not_applicable + ")";
  certify::SearchOptions so;
  so.time_limit_seconds = impl_->options.time_limit_seconds;
  so.max_cells = impl_->options.max_cells;
  so.max_levels = impl_->options.max_levels;
  const certify::SearchResult r = certify::certify_cage(impl_->polygon, {a, b, c}, 0.0, so);
  d.verdict = r.verdict == certify::CageVerdict::caging       ? PlacementVerdict::caging
              : r.verdict == certify::CageVerdict::not_caging ? PlacementVerdict::non_caging
                                                              : PlacementVerdict::undecided;
  d.method = "certifying search: " + r.reason + fallback;
  d.seconds = elapsed();
  return d;
}

}  // namespace cagekit::three_finger
