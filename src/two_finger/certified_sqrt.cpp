// SPDX-License-Identifier: GPL-3.0-or-later
#include "certified_sqrt.hpp"

#include <cmath>
#include <limits>

#include <gmpxx.h>

namespace cagekit::two_finger::detail {

std::pair<double, double> sqrt_enclosure(const Exact& q) {
  if (q <= 0) return {0.0, 0.0};
  mpf_class f(q, 192);
  f = sqrt(f);
  const double d = f.get_d();
  double lo = d, hi = d;
  for (int i = 0; i < 8 && Exact(lo) * Exact(lo) > q; ++i) lo = std::nextafter(lo, 0.0);
  for (int i = 0; i < 8 && std::isfinite(hi) && Exact(hi) * Exact(hi) < q; ++i)
    hi = std::nextafter(hi, std::numeric_limits<double>::infinity());
  if (Exact(lo) * Exact(lo) > q) lo = 0;
  if (!std::isfinite(hi) || Exact(hi) * Exact(hi) < q) hi = std::numeric_limits<double>::infinity();
  return {lo, hi};
}

double lower_of(const CriticalDistance& c) {
  return c.infinite ? std::numeric_limits<double>::infinity() : sqrt_enclosure(Exact(c.squared)).first;
}
double upper_of(const CriticalDistance& c) {
  return c.infinite ? std::numeric_limits<double>::infinity() : sqrt_enclosure(Exact(c.squared)).second;
}

}  // namespace cagekit::two_finger::detail
