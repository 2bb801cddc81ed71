// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: exact candidate critical distances for disk fingers (two_finger/disk_fingers.hpp,
// "snapping"). A critical distance of F_{<=δ} or F_{>=δ} at which a component's caging status
// changes is the finger distance of a two-finger equilibrium grasp of P_r (Rimon and Blake 1996,
// Prop. 3.3, as used in thesis section 2.2 and chapter 4, section 4.4: components merge only at
// squeezing / stretching equilibrium grasps). This module holds a SUPERSET of those distances,
// exactly (CORE::Expr), so that "no candidate in an interval" and "exactly one candidate in an
// interval" are exact statements.
#pragma once

#include <memory>
#include <string>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/geometry/polygon.hpp"

namespace cagekit::two_finger::detail {

class GraspDistances {
 public:
  /// All equilibrium grasps of P with two disk fingers of radius r (grasps::equilibrium_grasps),
  /// turned into exact candidate distances: closed forms sqrt(c) ± 2r as given; for a finger at
  /// a concave vertex of P_r every centre that is at distance r from both its features (all
  /// branches and offset sides) and, against a single-contact finger, both signs of ± r.
  /// complete() is false when the enumeration skipped degenerate configurations or a grasp has
  /// a shape not handled here: then nothing may be concluded from the candidates.
  static GraspDistances build(const Polygon& polygon, double r);
  bool complete() const;
  std::size_t size() const;

  /// How many distinct candidates lie in the interval between sqrt(lo2) and sqrt(hi2) (each
  /// end open or closed), capped at 2; with exactly one, its text and nearest double.
  struct Hits {
    int count = 0;
    std::string text;
    double value = 0;
  };
  Hits in_interval(const Exact& lo2, bool lo_open, const Exact& hi2, bool hi_open) const;

  GraspDistances();
  ~GraspDistances();
  GraspDistances(GraspDistances&&) noexcept;
  GraspDistances& operator=(GraspDistances&&) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cagekit::two_finger::detail
