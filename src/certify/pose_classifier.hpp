// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: classification of boxes of poses (surely free / surely blocked / mixed) with a
// Lipschitz bound, and the exact test of a pure translation. Used by the search and by
// verify_escape. The numeric argument is in docs/certifier.md.
#pragma once

#include <cstdint>
#include <vector>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::certify::detail {

enum class BoxClass : std::uint8_t { free = 1, blocked = 2, mixed = 3 };

/// Relative size of the safety margin: m = kMarginRel * (scene scale + |box centre|). It
/// dominates every rounding error of the double evaluation (< 100 eps times the same scale).
constexpr double kMarginRel = 1e-9;

/// The polygon's edges in a bucket grid (for distances) and in horizontal rows (for the
/// crossing-number sign), plus the fingers and the escape shell.
class Scene {
 public:
  /// One radius per finger (radii.size() == fingers.size(); the caller validates).
  Scene(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii);

  /// Classify the closed box centre (cx, cy, ct) with half-widths (hx, hy, ht). A box is free
  /// only if every finger clears P by more than its own radius + free_margins * m on the whole
  /// box.
  /// With `about_ref` the translation coordinates are those of the reference point c
  /// (t' = t + R(theta) c, the search's coordinates: rotations turn P about c, so the lever
  /// |f - t'| is the finger's distance from c); otherwise they are the pose's t.
  BoxClass classify(double cx, double cy, double ct, double hx, double hy, double ht,
                    double free_margins, bool about_ref) const;

  /// Is the reference point's position t' surely in the escape shell |t' - g| > rho_f + R_c?
  bool in_shell(double x, double y) const;
  /// t' = t + R(theta) c for a pose.
  void to_ref(const Pose& q, double& x, double& y) const;
  /// Smallest / largest distance from g to the rectangle [x0,x1] x [y0,y1].
  double min_dist_to_g(double x0, double x1, double y0, double y1) const;
  double max_dist_to_g(double x0, double x1, double y0, double y1) const;

  /// Exact test that the pure translation at theta = 0 from (ax, ay) to (bx, by) keeps every
  /// finger admissible: each finger's swept segment in the polygon frame, [f - a, f - b], stays
  /// at distance >= its radius from ∂P and outside int P (rational arithmetic, filtered). Requires the
  /// start pose to be free.
  bool translation_is_free_exact(double ax, double ay, double bx, double by) const;

  /// A direction (dx, dy) in which to translate the polygon so that every finger within `near`
  /// of ∂P moves away from its nearest boundary point (the sum of the unit vectors from those
  /// points to the fingers, negated: the fingers move by -t in the polygon frame). A heuristic
  /// for the first move only; the exact test decides. False if no finger is that near.
  bool push_direction(double near, double& dx, double& dy) const;

  double shell_radius() const { return shell_radius_; }
  double ref_x() const { return cx_; }
  double ref_y() const { return cy_; }
  double gx() const { return gx_; }
  double gy() const { return gy_; }
  /// R_c: radius of the disk about the reference point c that contains P.
  double polygon_radius() const { return rp_; }
  double finger_radius_sum() const { return rho_f_; }
  double scale() const { return scale_; }
  const std::vector<Point2>& fingers() const { return fingers_; }

 private:
  // Smallest distance from p to the edges with a point within `reach` of p (INFINITY if none).
  double nearest_edge_distance(double px, double py, double reach) const;
  // -1 if p (the computed point) is in int P, +1 otherwise (boundary counts either way; the
  // signed distance is continuous there). Exact for the double point p.
  int side(double px, double py) const;
  int bucket_x(double x) const;
  int bucket_y(double y) const;

  const Polygon& polygon_;
  std::vector<Point2> fingers_;
  std::vector<double> r_;   // radius of each finger
  std::vector<Exact> r2_;   // its exact square
  std::vector<double> ax_, ay_, bx_, by_;  // edges
  double x0_ = 0, y0_ = 0, inv_cell_ = 1;   // bucket grid origin and 1 / cell size
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> bucket_start_, bucket_edges_;  // CSR, bucket = iy * nx + ix
  std::vector<std::uint32_t> row_start_, row_edges_;        // CSR per row iy
  mutable std::vector<std::uint32_t> stamp_;
  mutable std::uint32_t stamp_now_ = 0;
  BoundingBox bbox_;
  double cx_ = 0, cy_ = 0, gx_ = 0, gy_ = 0, rho_f_ = 0, rp_ = 0, shell_radius_ = 0, scale_ = 1;
};

}  // namespace cagekit::certify::detail
