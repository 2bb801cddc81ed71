// SPDX-License-Identifier: GPL-3.0-or-later
// Two disk fingers of radii r != s: exact theorems and the monotonicity sandwich between the
// equal-radius cases min(r, s) and max(r, s) (header; docs/two-finger.md, "Unequal radii").
#include "cagekit/two_finger/unequal_disks.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/free_space.hpp"

#include "certified_sqrt.hpp"
#include "disk_escape.hpp"

namespace cagekit::two_finger {

namespace {

bool has_squeezing(CageKind k) { return k == CageKind::squeezing || k == CageKind::both; }
bool has_stretching(CageKind k) { return k == CageKind::stretching || k == CageKind::both; }

}  // namespace

struct UnequalDiskDecider::Impl {
  const Polygon polygon;  // a copy: the decider may outlive the caller's polygon
  double r = 0, s = 0, m = 0, M = 0;
  Exact r2, s2, M2;
  UnequalDiskOptions options;
  bool convex = false;
  // Built on first use.
  mutable std::optional<CagingQuery> point;                 // m == 0: the exact point structure
  mutable std::unique_ptr<DiskFingerDecider> lower, upper;  // radius m > 0 / radius M > 0
  mutable std::optional<FreeSpace> fs_r, fs_s;
  mutable bool fs_refused = false;
  mutable std::string lower_refused, upper_refused;

  Impl(const Polygon& p, double ra, double rb, const UnequalDiskOptions& o) : polygon(p), r(ra), s(rb), options(o) {
    for (double v : {ra, rb})
      if (!std::isfinite(v) || v < 0)
        throw InputError(InputErrorCode::bad_parameter, "finger radii must be finite numbers >= 0");
    m = std::min(r, s);
    M = std::max(r, s);
    r2 = to_exact(r) * to_exact(r);
    s2 = to_exact(s) * to_exact(s);
    M2 = to_exact(M) * to_exact(M);
    convex = p.is_convex();
  }

  // A finger in a bounded pocket of its own free space never leaves it (exact).
  std::string pocket(const Point2& a, const Point2& b) const {
    if (!options.use_free_space_pockets || fs_refused) return {};
    try {
      if (r > 0 && !fs_r) fs_r = FreeSpace::build(polygon, r);
      if (s > 0 && !fs_s) {
        if (s == r && fs_r) fs_s = fs_r;  // copies share the built structure
        else fs_s = FreeSpace::build(polygon, s);
      }
    } catch (const InputError&) {
      fs_refused = true;  // magnitude range of the module: only a shortcut, skipped
      return {};
    }
    if (fs_r && fs_r->component_of(a) > 0) return "theorem: finger a lies in a bounded pocket of F_r (exact)";
    if (fs_s && fs_s->component_of(b) > 0) return "theorem: finger b lies in a bounded pocket of F_s (exact)";
    return {};
  }
};

UnequalDiskDecider::UnequalDiskDecider(const Polygon& polygon, double r, double s, const UnequalDiskOptions& options)
    : impl_(std::make_unique<Impl>(polygon, r, s, options)) {}
UnequalDiskDecider::~UnequalDiskDecider() = default;
UnequalDiskDecider::UnequalDiskDecider(UnequalDiskDecider&&) noexcept = default;
UnequalDiskDecider& UnequalDiskDecider::operator=(UnequalDiskDecider&&) noexcept = default;
double UnequalDiskDecider::radius_a() const { return impl_->r; }
double UnequalDiskDecider::radius_b() const { return impl_->s; }

UnequalDiskDecision UnequalDiskDecider::decide(const Point2& a, const Point2& b, const DiskQueryOptions& q) const {
  const Impl& I = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !I.polygon.admits_disk(a, I.r2))
    throw InputError(InputErrorCode::bad_finger, "finger a penetrates the polygon (radius r)", 0);
  if (!std::isfinite(b.x) || !std::isfinite(b.y) || !I.polygon.admits_disk(b, I.s2))
    throw InputError(InputErrorCode::bad_finger, "finger b penetrates the polygon (radius s)", 1);
  UnequalDiskDecision d;
  auto done = [&]() {
    d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return d;
  };
  if (I.convex) {
    // Each finger's obstacle in the plane of translations of P is a convex set; the complement
    // of two convex sets in the plane is connected and unbounded (docs/two-finger.md).
    d.verdict = DiskVerdict::not_caging;
    d.method = "theorem: two disk fingers of any radii never cage a convex polygon";
    d.kind_known = true;
    d.kind = CageKind::none;
    return done();
  }
  if (std::string why = I.pocket(a, b); !why.empty()) {
    d.verdict = DiskVerdict::caging;
    d.method = why;
    return done();
  }
  if (!I.options.monotonicity) {
    d.method = "no theorem applies (monotonicity sandwich off)";
    return done();
  }
  std::optional<bool> squeezing, stretching;
  double max_lo = 0, max_hi = std::numeric_limits<double>::infinity();
  double min_lo = 0, min_hi = std::numeric_limits<double>::infinity();
  std::string why_lower, why_upper;
  const std::vector<Point2> f{a, b};

  // Lower side (m, m): more free poses; its cages are cages of (r, s).
  if (I.m == 0) {
    if (!I.point) I.point = CagingQuery::build(I.polygon);
    QueryOptions qo;
    // Bounds from the exact squares, rounded outwards and checked exactly: rounding the display
    // double's square root underflows at tiny magnitudes (review 7).
    qo.exact_values = q.bounds;
    const QueryResult res = I.point->query(a, b, qo);
    if (has_squeezing(res.kind)) squeezing = true;
    if (has_stretching(res.kind)) stretching = true;
    if (q.bounds) {
      max_lo = detail::lower_of(res.critical_max_distance);  // infinity when infinite
      if (!res.critical_min_distance.infinite) min_hi = detail::upper_of(res.critical_min_distance);
    }
    if (res.caging) {
      d.verdict = DiskVerdict::caging;
      d.method = "monotonicity: the smaller radius for both fingers (point fingers, exact structure) cages";
    }
    why_lower = res.caging ? "" : "point fingers (radius min(r, s) = 0) do not cage";
  } else if (I.lower_refused.empty()) {
    try {
      if (!I.lower) I.lower = std::make_unique<DiskFingerDecider>(I.polygon, I.m, I.options.disk);
      const DiskDecision L = I.lower->decide(f, q);
      if (L.kind_known) {
        if (has_squeezing(L.kind)) squeezing = true;
        if (has_stretching(L.kind)) stretching = true;
      }
      max_lo = L.critical_max.lo;
      min_hi = L.critical_min.hi;
      if (L.verdict == DiskVerdict::caging) {
        d.verdict = DiskVerdict::caging;
        d.method = "monotonicity: disks of the smaller radius min(r, s) for both fingers cage (" + L.method + ")";
      }
      why_lower = L.verdict == DiskVerdict::not_caging ? "disks of radius min(r, s) do not cage"
                                                       : "radius min(r, s) undecided (" + L.method + ")";
    } catch (const InputError& e) {
      I.lower_refused = e.what();
    }
  }
  if (!I.lower_refused.empty()) why_lower = "radius min(r, s) refused: " + I.lower_refused;

  // Upper side (M, M), when the smaller finger is also admissible for M: fewer free poses; its
  // escapes are escapes of (r, s).
  const bool upper_admissible = I.polygon.admits_disk(a, I.M2) && I.polygon.admits_disk(b, I.M2);
  if (d.verdict == DiskVerdict::undecided || q.bounds) {
    if (!upper_admissible) {
      why_upper = "the smaller finger does not admit a disk of radius max(r, s)";
    } else if (I.upper_refused.empty()) {
      try {
        if (!I.upper) {
          if (I.M == I.m && I.lower) {
            // r == s: one decider serves both sides.
          } else {
            I.upper = std::make_unique<DiskFingerDecider>(I.polygon, I.M, I.options.disk);
          }
        }
        const DiskFingerDecider& U = I.upper ? *I.upper : *I.lower;
        const DiskDecision H = U.decide(f, q);
        if (H.kind_known) {
          if (!has_squeezing(H.kind) && !squeezing) squeezing = false;
          if (!has_stretching(H.kind) && !stretching) stretching = false;
        }
        max_hi = H.critical_max.hi;
        min_lo = H.critical_min.lo;
        if (H.verdict == DiskVerdict::not_caging && d.verdict == DiskVerdict::undecided) {
          d.verdict = DiskVerdict::not_caging;
          d.method = "monotonicity: disks of the larger radius max(r, s) for both fingers do not cage (" + H.method + ")";
        }
        why_upper = H.verdict == DiskVerdict::caging ? "disks of radius max(r, s) cage"
                                                     : "radius max(r, s) undecided (" + H.method + ")";
      } catch (const InputError& e) {
        I.upper_refused = e.what();
      }
    }
    if (!I.upper_refused.empty()) why_upper = "radius max(r, s) refused: " + I.upper_refused;
  }
  if (d.verdict == DiskVerdict::not_caging) {
    squeezing = false;
    stretching = false;
  }
  if (squeezing && stretching) {
    d.kind_known = true;
    d.kind = *squeezing ? (*stretching ? CageKind::both : CageKind::squeezing)
                        : (*stretching ? CageKind::stretching : CageKind::none);
  }
  if (q.bounds) {
    d.critical_max = DistanceBounds{max_lo, max_hi};
    d.critical_min = DistanceBounds{min_lo, min_hi};
  }
  if (d.verdict == DiskVerdict::undecided) {
    // Straight escape to infinity along a side of P, each finger at distance >= its own radius
    // (exact; detail::straight_escape): decides slides the sandwich cannot see, e.g. both fingers
    // in the column of a slot that only the smaller finger fits (review 7).
    int sense = 0;
    if (const auto side = detail::straight_escape(I.polygon, {I.r, I.s}, {I.r2, I.s2}, f, &sense)) {
      d.verdict = DiskVerdict::not_caging;
      d.method = "theorem: the hand translates to infinity along side " + std::to_string(*side) + " of P (" +
                 (sense > 0 ? "its" : "against its") +
                 " direction), each finger keeping distance >= its own radius from P (exact): P escapes";
      return done();
    }
    d.method = "sandwich between equal radii undecided: " + why_lower + "; " +
               (why_upper.empty() ? std::string("max(r, s) not tried") : why_upper);
  }
  return done();
}

}  // namespace cagekit::two_finger
