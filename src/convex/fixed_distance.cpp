// SPDX-License-Identifier: GPL-3.0-or-later
// FixedDistanceStructure: preprocessed three-finger caging queries at a fixed base distance d
// (thesis section 8.4.1; docs/convex.md, "Fixed base distance (chapter 8)").
#include "cagekit/convex/fixed_distance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/convex/canonical.hpp"
#include "cagekit/geometry/errors.hpp"
#include "convex/fixed_distance_tree.hpp"
#include "convex/fixed_distance_walk.hpp"

namespace cagekit::convex {

const char* to_string(FixedDistanceVerdict v) {
  switch (v) {
    case FixedDistanceVerdict::caging: return "caging";
    case FixedDistanceVerdict::not_caging: return "not-caging";
    case FixedDistanceVerdict::not_applicable: return "not-applicable";
  }
  return "?";
}

namespace {

constexpr const char* kFormat = "cagekit-fixed-distance";
constexpr int kVersion = 2;  // version 1: no subdivision (still read)

// Sign of l - r (minus = true) or l + r (minus = false) with l = (p1 - p0)(q1 - q0),
// r = (p2 - p3)(q2 - q3) over double inputs, certified by Shewchuk's static bound for orient2d
// (ccwerrboundA = (3 + 16 eps) eps, eps = 2^-53: the two differences of each product, the two
// products and the final sum each round once; the bound covers |det - computed| for
// either sign of the second term). The build uses -ffp-contract=off, so no fused multiply-add
// changes the rounding sequence. Returns 0 when the sign is not certain (including the
// underflow range, where the relative bound does not hold, and overflow).
inline int certified_sign(double l, double r, bool minus) {
  const double det = minus ? l - r : l + r;
  const double sum = std::fabs(l) + std::fabs(r);
  if (!std::isfinite(det) || !std::isfinite(sum) || sum < 1e-280) return 0;
  const double err = 3.3306690738754716e-16 * sum;
  if (det > err) return 1;
  if (det < -err) return -1;
  return 0;
}
// orientation of (a, b, p): > 0 when p is left of a -> b.
inline int orient_f(const Point2& a, const Point2& b, const Point2& p) {
  return certified_sign((b.x - a.x) * (p.y - a.y), (b.y - a.y) * (p.x - a.x), true);
}
// sign of (p - v) . (b - a)
inline int dot_f(const Point2& v, const Point2& p, const Point2& a, const Point2& b) {
  return certified_sign((p.x - v.x) * (b.x - a.x), (p.y - v.y) * (b.y - a.y), false);
}

std::string rational_string(const Exact& v) {
  Exact w = v;
  w.canonicalize();
  return w.get_str();
}

[[noreturn]] void bad_file(const std::string& what) {
  throw InputError(InputErrorCode::parse_error, "structure file: " + what);
}
[[noreturn]] void mismatch(const std::string& what) {
  throw InputError(InputErrorCode::bad_parameter, "structure file does not match: " + what);
}

}  // namespace

struct FixedDistanceStructure::Impl {
  Polygon polygon;
  double d_double;
  Exact d, d2;
  FixedDistanceOptions options;
  CagingSolver solver;
  std::size_t curve_count = 0;
  // the interval-arithmetic θ-walk over per-interval polynomial data (absent when the polygon
  // has degenerate equilibrium families: the exact path refuses those too)
  std::unique_ptr<detail::FloatWalker> walker;
  // the certified subdivision of (θ, c_x) (fixed_distance_tree.hpp), when options.tree
  std::unique_ptr<detail::CertifiedTree> tree;
  double tree_seconds = 0;
  mutable FixedDistanceStats stats;

  Impl(const Polygon& P, double dd, const FixedDistanceOptions& opt, bool build_tree = true)
      : polygon(P), d_double(dd), d(dd), d2(Exact(dd) * Exact(dd)), options(opt), solver(P, dd) {
    const auto curves = two_finger_equilibrium_curves(solver.space(), EquilibriumOptions{true});
    curve_count = curves.size();
    if (solver.skipped().empty()) {
      walker = std::make_unique<detail::FloatWalker>(solver.space(), curves);
      walker->set_quiet_skip(options.quiet_segments);
    }
    if (build_tree) make_tree();
  }

  detail::TreeOptions tree_options() const {
    detail::TreeOptions t;
    t.tolerance = options.tree_tolerance;
    t.max_depth = options.tree_max_depth;
    t.max_nodes = options.tree_max_nodes;
    return t;
  }
  double polygon_size() const {
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& v : polygon.vertices())
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x), ymin = std::min(ymin, v.y), ymax = std::max(ymax, v.y);
    return std::max(xmax - xmin, ymax - ymin);
  }
  void make_tree() {
    if (!options.tree || !options.filters || !walker) return;
    const auto t0 = std::chrono::steady_clock::now();
    tree = std::make_unique<detail::CertifiedTree>(detail::CertifiedTree::build(*walker, polygon_size(), tree_options()));
    tree_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  bool at_distance(const Point2& p, const Point2& q) const {
    // double filter: |dx^2 + dy^2 - d^2| beyond a generous relative bound means "not equal"
    const double dx = q.x - p.x, dy = q.y - p.y;
    const double s = dx * dx + dy * dy, t = d_double * d_double;
    if (std::isfinite(s) && std::isfinite(t) && std::fabs(s - t) > 1e-12 * (s + t) + 1e-300) return false;
    const Exact ex = Exact(q.x) - Exact(p.x), ey = Exact(q.y) - Exact(p.y);
    return ex * ex + ey * ey == d2;
  }

  // Is the finger certainly outside int P (some edge line strictly separates it)? Otherwise
  // the exact location decides; int P: InputError bad_finger.
  void require_admissible(const Point2& f, const char* name) const {
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i)
      if (orient_f(v[i], v[(i + 1) % n], f) < 0) return;
    if (polygon.locate(f) < 0)
      throw InputError(InputErrorCode::bad_finger, std::string("finger ") + name + " lies inside the polygon");
  }

  // Lemma 6.3.1 (vertical enclosure) needs int P to meet the segment [p, q]: certified miss?
  // Separating axis theorem for the convex sets int P and [p, q]: a separating line is parallel
  // to an edge of P or to the segment.
  bool segment_certainly_meets(const Point2& p, const Point2& q) const {
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& a = v[i];
      const Point2& b = v[(i + 1) % n];
      if (!(orient_f(a, b, p) > 0 || orient_f(a, b, q) > 0)) return false;
    }
    bool pos = false, negv = false;
    for (std::size_t i = 0; i < n; ++i) {
      const int s = orient_f(p, q, v[i]);
      pos = pos || s > 0;
      negv = negv || s < 0;
    }
    return pos && negv;
  }

  bool segment_certainly_misses(const Point2& p, const Point2& q) const {
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2& a = v[i];
      const Point2& b = v[(i + 1) % n];
      if (orient_f(a, b, p) < 0 && orient_f(a, b, q) < 0) return true;
    }
    int first = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const int s = orient_f(p, q, v[i]);
      if (s == 0) return false;
      if (i == 0) first = s;
      else if (s != first) return false;
    }
    return true;
  }

  // c vertically above P[q] (Lemma 6.3.1) needs the projection of c on the base direction
  // b - a to lie in P's projection (closed): certified outside?
  bool projection_certainly_outside(const Point2& a, const Point2& b, const Point2& c) const {
    const auto& v = polygon.vertices();
    int first = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const int s = dot_f(v[i], c, a, b);
      if (s == 0) return false;
      if (i == 0) first = s;
      else if (s != first) return false;
    }
    return true;
  }

  // Section 6.1 + Lemma 6.3.1 (vertical enclosure) in P's frame, certified. The thesis frame has
  // x along u = b - a and y along n = u turned by +90°; CagingSolver::decide renames the base
  // fingers (turns the scene by π: x along -u, y along -n) unless the base line (the longest
  // chord parallel to u) lies on the +n side of the line ab. The chord length L(y) is concave;
  // with the line ab crossing the edges e (upwards: the right side of the CCW polygon) and e'
  // (downwards) and no vertex on it, L is linear there with slope sign -sign(cross(e, e')):
  // > 0 puts the base line on the +n side (sigma = +1), < 0 on the -n side (sigma = -1).
  // In the normalized frame ("up" = sigma n, "right" = sigma u) Lemma 6.3.1 needs c on or above
  // the upper chain, and the outward normals of the vertically adjacent features of b1, b2, c
  // (the edge met by the vertical line, or the vertical half-plane when the line misses P) to
  // positively span the plane (a triangle). Any uncertain sign (e.g. a vertical line through a
  // vertex, where the thesis allows either edge): false, and the exact path decides.
  struct Feat {
    long edge = -1;  // >= 0: an edge of P
    int side = 0;    // edge < 0: the vertical half-plane with outward normal side * sigma * u
  };
  // sign of cross(D(f), D(g)), D = the outward normal turned by +90° (an edge: its direction;
  // a half-plane with normal N: (-N_y, N_x)), so that cross(D_f, D_g) = cross(N_f, N_g).
  int cross_sign(const Feat& f, const Feat& g, int sigma, const Point2& a, const Point2& b) const {
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    if (f.edge >= 0 && g.edge >= 0) {
      const Point2 &p0 = v[f.edge], &p1 = v[(f.edge + 1) % n], &q0 = v[g.edge], &q1 = v[(g.edge + 1) % n];
      return certified_sign((p1.x - p0.x) * (q1.y - q0.y), (p1.y - p0.y) * (q1.x - q0.x), true);
    }
    if (f.edge < 0 && g.edge < 0) return 2;  // two parallel normals: exactly 0, never spanning
    // cross(e, (-N_y, N_x)) = e . N with N = side sigma u
    const Feat& e = f.edge >= 0 ? f : g;
    const Feat& h = f.edge >= 0 ? g : f;
    const int s = h.side * sigma * dot_f(v[e.edge], v[(e.edge + 1) % n], a, b);
    return f.edge >= 0 ? s : -s;
  }
  // The feature of P vertically adjacent to p (normalized frame), and whether p is below P.
  // false: not certain.
  bool adjacent(const Point2& p, int sigma, const Point2& a, const Point2& b, Feat& f, int& where) const {
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    long lower = -1, upper = -1;
    int left = 0, right = 0;  // vertices left / right of p's column (certified)
    for (std::size_t i = 0; i < n; ++i) {
      const int s0 = sigma * dot_f(v[i], p, a, b), s1 = sigma * dot_f(v[(i + 1) % n], p, a, b);
      if (s0 == 0) return false;
      (s0 > 0 ? left : right)++;
      if (s0 > 0 && s1 < 0) lower = static_cast<long>(i);  // runs to the right: lower chain
      if (s0 < 0 && s1 > 0) upper = static_cast<long>(i);
    }
    if (left == 0 || right == 0) {  // the vertical line misses P
      f.edge = -1;
      f.side = left == 0 ? -1 : 1;  // p left of P: outward normal -x
      where = 0;
      return true;
    }
    if (lower < 0 || upper < 0) return false;
    const Point2 &l0 = v[lower], &l1 = v[(lower + 1) % n], &u0 = v[upper], &u1 = v[(upper + 1) % n];
    if (orient_f(l0, l1, p) < 0) {
      f.edge = lower, where = -1;  // below P
      return true;
    }
    const int ou = orient_f(u0, u1, p);
    if (ou < 0) {
      f.edge = upper, where = 1;  // above P
      return true;
    }
    if (ou > 0 && orient_f(l0, l1, p) > 0) return false;  // inside P: not for a filter
    return false;
  }
  // nullptr and `sure` = true: the arrangement certainly encloses P[q] (with `sigma` the
  // normalization); nullptr and sure = false: not certain either way.
  const char* certainly_not_enclosing(const Point2& a, const Point2& b, const Point2& c, bool& sure, int& sigma_out) const {
    sure = false;
    const auto& v = polygon.vertices();
    const std::size_t n = v.size();
    long up = -1, down = -1;  // the edges crossing the line ab upwards / downwards
    int s0 = orient_f(a, b, v[0]);
    if (s0 == 0) return nullptr;
    for (std::size_t i = 0; i < n; ++i) {
      const int s1 = orient_f(a, b, v[(i + 1) % n]);
      if (s1 == 0) return nullptr;
      if (s0 < 0 && s1 > 0) up = static_cast<long>(i);
      if (s0 > 0 && s1 < 0) down = static_cast<long>(i);
      s0 = s1;
    }
    if (up < 0 || down < 0) return nullptr;
    const int cr = cross_sign(Feat{up, 0}, Feat{down, 0}, 1, a, b);
    if (cr == 0) return nullptr;
    const int sigma = -cr;
    Feat fa, fb, fc;
    int wa, wb, wc;
    if (!adjacent(c, sigma, a, b, fc, wc)) return nullptr;
    if (wc == 0) return "c is not vertically above P (outside its projection on the base line)";
    if (wc < 0) return "c is below P in the normalized thesis frame (section 6.1)";
    if (!adjacent(a, sigma, a, b, fa, wa) || !adjacent(b, sigma, a, b, fb, wb)) return nullptr;
    const int x1 = cross_sign(fa, fb, sigma, a, b), x2 = cross_sign(fb, fc, sigma, a, b),
              x3 = cross_sign(fc, fa, sigma, a, b);
    if (x1 == 0 || x2 == 0 || x3 == 0) return nullptr;
    if (x1 == 2 || !(x1 == x2 && x2 == x3))
      return "the vertically adjacent half-planes of the fingers bound no triangle (Lemma 6.3.1)";
    sure = segment_certainly_meets(a, b) && segment_certainly_meets(b, c) && segment_certainly_meets(c, a);
    sigma_out = sigma;
    return nullptr;
  }

  // Is the normalized orientation of the base pair (a, b) exactly an event of the canonical
  // space (exact rationals: t = sin / (1 + cos) of the thesis frame, turned by pi when sigma < 0,
  // as orientation_of(q) after normalize in CagingSolver::decide), with no finger on an edge of P
  // perpendicular to a -> b? Called only when the interval walk could not locate t among the
  // events (t's enclosure meets an event's), i.e. O(log n) exact root comparisons on a rare path.
  bool exactly_at_event(const Point2& a, const Point2& b, const Point2& c, int sigma) const {
    const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y);
    Exact cs = ux / d, sn = -uy / d;
    if (sigma < 0) cs = -cs, sn = -sn;
    if (cs == Exact(-1)) return false;  // α = π: not this path
    if (solver.space().interval_of(Orientation::from_t(Exact(sn / (1 + cs))))) return false;
    const auto& V = polygon.vertices();
    for (std::size_t j = 0; j < V.size(); ++j) {
      const Point2& p = V[j];
      const Point2& q = V[(j + 1) % V.size()];
      const Exact ex = Exact(q.x) - Exact(p.x), ey = Exact(q.y) - Exact(p.y);
      if (ex * ux + ey * uy != 0) continue;  // not perpendicular to the base line
      for (const Point2* f : {&a, &b, &c}) {
        const Exact fx = Exact(f->x) - Exact(p.x), fy = Exact(f->y) - Exact(p.y);
        if (ex * fy - ey * fx != 0) continue;
        const Exact s = ex * fx + ey * fy;
        if (s >= 0 && s <= ex * ex + ey * ey) return false;  // on the edge: the exact path names it
      }
    }
    return true;
  }

  FixedDistanceAnswer decide(const Point2& a, const Point2& b, const Point2& c, int pair) const {
    FixedDistanceAnswer out;
    out.base_pair = pair;
    if (options.filters) {
      const char* miss = nullptr;
      bool sure = false;
      int sigma = 0;
      if (segment_certainly_misses(a, b)) miss = "the base segment misses int P";
      else if (segment_certainly_misses(b, c) || segment_certainly_misses(c, a))
        miss = "a side of the finger triangle misses int P";
      else if (projection_certainly_outside(a, b, c))
        miss = "c is not vertically above or below P (outside its projection on the base line)";
      else if (const char* why = certainly_not_enclosing(a, b, c, sure, sigma))
        miss = why;
      if (miss) {
        out.verdict = FixedDistanceVerdict::not_caging;
        out.method = std::string("filter (certified, Lemma 6.3.1): ") + miss;
        ++stats.filtered;
        return out;
      }
      if (sure && walker) {
        // the canonical decision (Theorem 6.3.4): the θ-walk in interval arithmetic at the
        // normalized orientation t = sin / (1 + cos), c in the thesis frame
        using detail::Iv;
        auto dn = [](double x) { return std::nextafter(x, -INFINITY); };
        auto up = [](double x) { return std::nextafter(x, INFINITY); };
        auto sub = [&](double x, double y) { return Iv{dn(x - y), up(x - y)}; };
        auto mul = [&](const Iv& x, const Iv& y) {
          const double p[4] = {x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi};
          return Iv{dn(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
        };
        auto add = [&](const Iv& x, const Iv& y) { return Iv{dn(x.lo + y.lo), up(x.hi + y.hi)}; };
        auto neg = [](const Iv& x) { return Iv{-x.hi, -x.lo}; };
        auto divd = [&](const Iv& x, double k) {  // k > 0
          return Iv{dn(std::min(x.lo / k, x.hi / k)), up(std::max(x.lo / k, x.hi / k))};
        };
        const Iv cph = divd(sub(b.x, a.x), d_double), sph = divd(sub(b.y, a.y), d_double);
        const Iv dx = sub(c.x, a.x), dy = sub(c.y, a.y);
        Iv tx = add(mul(cph, dx), mul(sph, dy)), ty = add(mul(cph, dy), neg(mul(sph, dx)));
        Iv cs = cph, sn = neg(sph);
        if (sigma < 0) {
          cs = neg(cs), sn = neg(sn);
          tx = add(Iv{d_double, d_double}, neg(tx)), ty = neg(ty);
        }
        const Iv den = add(Iv{1, 1}, cs);
        // α = π exactly: b - a = -sigma d (1, 0)
        const bool at_pi = b.y == a.y && (sigma > 0 ? b.x < a.x : b.x > a.x);
        if ((at_pi || den.lo > 0) && std::isfinite(tx.lo + tx.hi + ty.lo + ty.hi)) {
          Iv t{0, 0};
          if (!at_pi) {
            const double q[4] = {sn.lo / den.lo, sn.lo / den.hi, sn.hi / den.lo, sn.hi / den.hi};
            t = Iv{dn(*std::min_element(q, q + 4)), up(*std::max_element(q, q + 4))};
          }
          if (tree && !at_pi) {
            if (const auto k = walker->locate(t)) {
              const int r = tree->query(*walker, *k, t, tx, ty);
              if (r != 0) {
                out.verdict = r > 0 ? FixedDistanceVerdict::caging : FixedDistanceVerdict::not_caging;
                out.method = "certified subdivision (Lemma 6.2.10, Cor. 7.4.3)";
                ++stats.tree;
                return out;
              }
            }
          }
          std::string why;
          detail::WalkDetail wd;
          const int r = walker->decide(t, tx, ty, &why, at_pi, 0, &wd);
          stats.segments_walked += wd.walked;
          stats.segments_skipped += wd.skipped;
          if (r != 0) {
            out.verdict = r > 0 ? FixedDistanceVerdict::caging : FixedDistanceVerdict::not_caging;
            out.method = "interval theta-walk (certified, Cor. 7.4.3)";
            out.reason = why;
            ++stats.walked;
            return out;
          }
          if (!at_pi && wd.interval < 0 && exactly_at_event(a, b, c, sigma)) {
            // The short exact stage: the orientation is exactly an event of the canonical space
            // (e.g. an edge of P perpendicular to the base line turns vertical, section 6.1).
            // The filters certified the vertical enclosure (sure), so CagingSolver::decide gets
            // past normalize and Lemma 6.3.1 to decide_canonical, which refuses an event
            // orientation (InputError unsupported) — the same answer as the exact path, without
            // its O(n^2) exact base diameter. A finger on an edge perpendicular to the base line
            // (the other refusal on that way) is excluded by exactly_at_event.
            ++stats.exact;
            ++stats.exact_event;
            ++stats.not_applicable;
            out.exact = true;
            out.verdict = FixedDistanceVerdict::not_applicable;
            out.method = "exact path unsupported: caging set at an event orientation of the canonical space";
            return out;
          }
        }
      }
    }
    // The thesis frame: thesis = R(-phi) (p - a), cos phi = (b - a)_x / d, sin phi = (b - a)_y / d.
    const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y);
    const Exact cph = ux / d, sph = uy / d;
    ExactPlacement q;
    q.cos = cph;
    q.sin = -sph;
    const Exact ax(a.x), ay(a.y);
    q.translation = {Exact(-(cph * ax + sph * ay)), Exact(sph * ax - cph * ay)};
    const Exact cx = Exact(c.x) - ax, cy = Exact(c.y) - ay;
    const ExactPoint2 ct{Exact(cph * cx + sph * cy), Exact(cph * cy - sph * cx)};
    ++stats.exact;
    out.exact = true;
    try {
      const CanonicalDecision r = solver.decide(q, ct);
      out.reason = r.reason;
      if (r.verdict == CageVerdict::boundary) {
        out.verdict = FixedDistanceVerdict::not_applicable;
        out.method = "critical arrangement (exact): " + r.reason;
        ++stats.not_applicable;
        return out;
      }
      out.verdict = r.verdict == CageVerdict::caging ? FixedDistanceVerdict::caging
                                                     : FixedDistanceVerdict::not_caging;
      out.method = "exact: theta-walk (Thm 6.3.4, Cor. 7.4.3)";
      return out;
    } catch (const InputError& e) {
      if (e.code() == InputErrorCode::bad_finger) throw;
      out.verdict = FixedDistanceVerdict::not_applicable;
      out.method = std::string("exact path unsupported: ") + e.what();
      ++stats.not_applicable;
      return out;
    }
  }
};

FixedDistanceStructure::FixedDistanceStructure(const Polygon& polygon, double d, const FixedDistanceOptions& options) {
  if (!polygon.is_convex())
    throw InputError(InputErrorCode::bad_parameter, "fixed-distance structure: the polygon is not convex");
  if (!std::isfinite(d) || !(d > 0))
    throw InputError(InputErrorCode::bad_parameter, "fixed-distance structure: d must be finite and > 0");
  impl_ = std::make_unique<Impl>(polygon, d, options);
}
FixedDistanceStructure::FixedDistanceStructure(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FixedDistanceStructure::~FixedDistanceStructure() = default;
FixedDistanceStructure::FixedDistanceStructure(FixedDistanceStructure&&) noexcept = default;
FixedDistanceStructure& FixedDistanceStructure::operator=(FixedDistanceStructure&&) noexcept = default;

const Polygon& FixedDistanceStructure::polygon() const { return impl_->polygon; }
double FixedDistanceStructure::distance() const { return impl_->d_double; }
std::size_t FixedDistanceStructure::event_count() const { return impl_->solver.space().events().size(); }
std::size_t FixedDistanceStructure::interval_count() const { return impl_->solver.space().intervals().size(); }
std::size_t FixedDistanceStructure::equilibrium_curve_count() const {
  return impl_->curve_count;
}
const std::vector<std::string>& FixedDistanceStructure::skipped() const { return impl_->solver.skipped(); }
bool FixedDistanceStructure::at_distance(const Point2& p, const Point2& q) const { return impl_->at_distance(p, q); }
const FixedDistanceStats& FixedDistanceStructure::stats() const { return impl_->stats; }
FixedDistanceTreeInfo FixedDistanceStructure::tree_info() const {
  FixedDistanceTreeInfo i;
  if (!impl_->tree) return i;
  i.nodes = impl_->tree->nodes.size();
  i.roots = impl_->tree->roots.size();
  i.certified = impl_->tree->stats.certified;
  i.walker_calls = impl_->tree->stats.walker_calls;
  i.build_seconds = impl_->tree_seconds;
  return i;
}
void FixedDistanceStructure::reset_stats() const { impl_->stats = {}; }

FixedDistanceAnswer FixedDistanceStructure::query(const Point2& a, const Point2& b, const Point2& c) const {
  ++impl_->stats.queries;
  impl_->require_admissible(a, "a");
  impl_->require_admissible(b, "b");
  impl_->require_admissible(c, "c");
  // The verdict of three fingers does not depend on their names: any pair at distance d may
  // serve as the base pair.
  if (impl_->at_distance(a, b)) return impl_->decide(a, b, c, 0);
  if (impl_->at_distance(b, c)) return impl_->decide(b, c, a, 1);
  if (impl_->at_distance(c, a)) return impl_->decide(c, a, b, 2);
  ++impl_->stats.not_applicable;
  FixedDistanceAnswer out;
  out.method = "no pair of fingers at distance exactly d";
  return out;
}

// ---- file format (docs/formats.md, "Fixed-distance structure") ----

namespace {

nlohmann::json tables_json(const CanonicalSpace& s) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : s.events()) {
    nlohmann::json j;
    j["infinite"] = e.angle.infinite;
    j["t"] = e.angle.infinite ? nlohmann::json(nullptr) : nlohmann::json(e.angle.t_double());
    j["exact"] = e.angle.describe();
    nlohmann::json kinds = nlohmann::json::array();
    for (auto k : e.kinds) kinds.push_back(to_string(k));
    j["kinds"] = kinds;
    ev.push_back(j);
  }
  nlohmann::json iv = nlohmann::json::array();
  for (const auto& i : s.intervals()) {
    nlohmann::json j;
    j["from_event"] = i.from_event;
    j["to_event"] = i.to_event;
    j["sample_t"] = rational_string(i.sample_t);
    j["defined"] = i.defined;
    j["e1"] = i.e1;
    j["e2"] = i.e2;
    j["upper_edges"] = i.upper_edges;
    j["triangular_edges"] = i.triangular_edges;
    iv.push_back(j);
  }
  return {{"events", ev}, {"intervals", iv}};
}

nlohmann::json num_or_null(bool has, double v) { return has ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json tree_json(const detail::CertifiedTree& t) {
  nlohmann::json j;
  j["tolerance"] = t.options.tolerance;
  j["max_depth"] = t.options.max_depth;
  j["max_nodes"] = t.options.max_nodes;
  j["t_clip"] = t.options.t_clip;
  nlohmann::json roots = nlohmann::json::array();
  for (const auto& r : t.roots) roots.push_back({r.interval, r.t_lo, r.t_hi, r.x_lo, r.x_hi, r.node});
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : t.nodes)
    nodes.push_back({n.axis, n.split, n.left, n.right, n.kind, n.edge, n.shear, num_or_null(n.has_cage, n.cage_to),
                     num_or_null(n.has_free, n.free_from)});
  j["roots"] = roots;
  j["nodes"] = nodes;
  return j;
}

// Parses the "tree" object (types and ranges only: the certificates are verified afterwards).
detail::CertifiedTree tree_from_json(const nlohmann::json& j) {
  detail::CertifiedTree t;
  if (!j.is_object()) bad_file("\"tree\" is not an object");
  for (const char* k : {"tolerance", "t_clip"})
    if (!j.contains(k) || !j[k].is_number()) bad_file(std::string("tree: missing number \"") + k + "\"");
  for (const char* k : {"max_depth", "max_nodes"})
    if (!j.contains(k) || !j[k].is_number_unsigned()) bad_file(std::string("tree: missing integer \"") + k + "\"");
  for (const char* k : {"roots", "nodes"})
    if (!j.contains(k) || !j[k].is_array()) bad_file(std::string("tree: missing array \"") + k + "\"");
  t.options.tolerance = j["tolerance"].get<double>();
  t.options.t_clip = j["t_clip"].get<double>();
  t.options.max_depth = static_cast<int>(std::min<std::uint64_t>(j["max_depth"].get<std::uint64_t>(), 1000));
  t.options.max_nodes = j["max_nodes"].get<std::size_t>();
  const auto& nodes = j["nodes"];
  if (nodes.size() >= (std::size_t{1} << 31)) bad_file("tree: too many nodes");
  auto num = [&](const nlohmann::json& v, const std::string& where) {
    if (!v.is_number()) bad_file(where + " is not a number");
    return v.get<double>();
  };
  auto idx = [&](const nlohmann::json& v, const std::string& where) {
    if (!v.is_number_integer()) bad_file(where + " is not an integer");
    const auto x = v.get<std::int64_t>();
    if (x < 0 || x >= static_cast<std::int64_t>(std::max<std::size_t>(nodes.size(), 1))) bad_file(where + " out of range");
    return static_cast<std::uint32_t>(x);
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto& a = nodes[i];
    const std::string w = "tree node " + std::to_string(i);
    if (!a.is_array() || a.size() != 9) bad_file(w + " is not a 9-element array");
    detail::TreeNode n;
    if (!a[0].is_number_integer() || a[0].get<std::int64_t>() < -1 || a[0].get<std::int64_t>() > 1) bad_file(w + ": bad axis");
    n.axis = static_cast<std::int8_t>(a[0].get<std::int64_t>());
    n.split = num(a[1], w + " split");
    n.left = a[2].is_number_integer() && a[2].get<std::int64_t>() == 0 ? 0 : idx(a[2], w + " left");
    n.right = a[3].is_number_integer() && a[3].get<std::int64_t>() == 0 ? 0 : idx(a[3], w + " right");
    if (!a[4].is_number_integer() || a[4].get<std::int64_t>() < 0 || a[4].get<std::int64_t>() > 2) bad_file(w + ": bad kind");
    n.kind = static_cast<std::int8_t>(a[4].get<std::int64_t>());
    if (!a[5].is_number_integer() || a[5].get<std::int64_t>() < -1 || a[5].get<std::int64_t>() > (1 << 30)) bad_file(w + ": bad edge");
    n.edge = static_cast<std::int32_t>(a[5].get<std::int64_t>());
    n.shear = num(a[6], w + " shear");
    n.has_cage = !a[7].is_null();
    if (n.has_cage) n.cage_to = num(a[7], w + " cage_to");
    n.has_free = !a[8].is_null();
    if (n.has_free) n.free_from = num(a[8], w + " free_from");
    t.nodes.push_back(n);
    if (n.kind != 0) ++t.stats.certified;
  }
  for (std::size_t i = 0; i < j["roots"].size(); ++i) {
    const auto& a = j["roots"][i];
    const std::string w = "tree root " + std::to_string(i);
    if (!a.is_array() || a.size() != 6 || !a[0].is_number_unsigned()) bad_file(w + " is not [interval, t_lo, t_hi, x_lo, x_hi, node]");
    detail::TreeRoot r;
    r.interval = a[0].get<std::size_t>();
    r.t_lo = num(a[1], w + " t_lo"), r.t_hi = num(a[2], w + " t_hi");
    r.x_lo = num(a[3], w + " x_lo"), r.x_hi = num(a[4], w + " x_hi");
    r.node = idx(a[5], w + " node");
    t.roots.push_back(r);
  }
  t.stats.nodes = t.nodes.size();
  return t;
}

}  // namespace

void FixedDistanceStructure::save(std::ostream& out) const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  nlohmann::json vs = nlohmann::json::array();
  for (const auto& v : impl_->polygon.vertices()) vs.push_back({v.x, v.y});
  j["polygon"] = vs;
  j["d"] = impl_->d_double;
  j["d_exact"] = rational_string(impl_->d);
  const CanonicalSpace& s = impl_->solver.space();
  const nlohmann::json t = tables_json(s);
  j["events"] = t["events"];
  j["intervals"] = t["intervals"];
  j["equilibrium_curves"] = equilibrium_curve_count();
  j["skipped_degenerate"] = impl_->solver.skipped();
  if (impl_->tree) j["tree"] = tree_json(*impl_->tree);
  out << j.dump() << '\n';
}

FixedDistanceStructure FixedDistanceStructure::load(std::istream& in, const Polygon& polygon,
                                                    const FixedDistanceOptions& options) {
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    bad_file(std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) bad_file("not a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != kFormat)
    bad_file(std::string("format must be \"") + kFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer())
    bad_file("missing integer \"version\"");
  const long version = j["version"].get<long>();
  if (version != kVersion && version != 1)
    bad_file("unsupported version " + std::to_string(j["version"].get<long>()) + " (this build reads version " +
             std::to_string(kVersion) + ")");
  for (const char* k : {"polygon", "events", "intervals"})
    if (!j.contains(k) || !j[k].is_array()) bad_file(std::string("missing array \"") + k + "\"");
  if (!j.contains("d") || !j["d"].is_number()) bad_file("missing number \"d\"");
  if (!j.contains("d_exact") || !j["d_exact"].is_string()) bad_file("missing string \"d_exact\"");
  // the polygon must be the one given, exactly
  const auto& pv = polygon.vertices();
  const auto& fv = j["polygon"];
  if (fv.size() != pv.size())
    mismatch("the file's polygon has " + std::to_string(fv.size()) + " vertices, the given one " +
             std::to_string(pv.size()));
  for (std::size_t i = 0; i < pv.size(); ++i) {
    const auto& p = fv[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      bad_file("polygon vertex " + std::to_string(i) + " is not [x, y]");
    if (p[0].get<double>() != pv[i].x || p[1].get<double>() != pv[i].y)
      mismatch("polygon vertex " + std::to_string(i) + " differs from the given polygon");
  }
  const double d = j["d"].get<double>();
  if (!std::isfinite(d) || !(d > 0)) bad_file("d must be finite and > 0");
  if (j["d_exact"].get<std::string>() != rational_string(Exact(d))) bad_file("d and d_exact disagree");
  // table sanity before the (expensive) rebuild
  const auto& ev = j["events"];
  const auto& iv = j["intervals"];
  if (ev.empty()) bad_file("no events");
  if (iv.size() != ev.size()) bad_file("the numbers of events and intervals differ");
  double prev = -std::numeric_limits<double>::infinity();
  bool seen_inf = false;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const auto& e = ev[i];
    if (!e.is_object() || !e.contains("infinite") || !e["infinite"].is_boolean() || !e.contains("t") ||
        !e.contains("exact") || !e["exact"].is_string())
      bad_file("event " + std::to_string(i) + " is malformed");
    if (e["infinite"].get<bool>()) {
      if (seen_inf || i + 1 != ev.size()) bad_file("event " + std::to_string(i) + ": t = inf must be last");
      seen_inf = true;
      continue;
    }
    if (!e["t"].is_number()) bad_file("event " + std::to_string(i) + ": t is not a number");
    const double t = e["t"].get<double>();
    if (!(t >= prev)) bad_file("events are not sorted by t (event " + std::to_string(i) + ")");
    prev = t;
  }
  const std::size_t n = pv.size();
  for (std::size_t i = 0; i < iv.size(); ++i) {
    const auto& x = iv[i];
    auto idx = [&](const char* k, std::size_t bound) {
      if (!x.is_object() || !x.contains(k) || !x[k].is_number_unsigned() || x[k].get<std::size_t>() >= bound)
        bad_file("interval " + std::to_string(i) + ": \"" + k + "\" missing or out of range");
    };
    idx("from_event", ev.size());
    idx("to_event", ev.size());
    idx("e1", n);
    idx("e2", n);
    if (!x.contains("defined") || !x["defined"].is_boolean()) bad_file("interval " + std::to_string(i) + ": \"defined\"");
    for (const char* k : {"upper_edges", "triangular_edges"}) {
      if (!x.contains(k) || !x[k].is_array()) bad_file("interval " + std::to_string(i) + ": \"" + k + "\"");
      for (const auto& e : x[k])
        if (!e.is_number_unsigned() || e.get<std::size_t>() >= n)
          bad_file("interval " + std::to_string(i) + ": edge index out of range in \"" + k + "\"");
    }
  }
  std::unique_ptr<Impl> impl;
  try {
    impl = std::make_unique<Impl>(polygon, d, options, /*build_tree=*/false);
  } catch (const InputError& e) {
    mismatch(std::string("rebuilding the structure failed: ") + e.what());
  }
  const nlohmann::json t = tables_json(impl->solver.space());
  if (t["events"].size() != ev.size())
    mismatch("the file has " + std::to_string(ev.size()) + " events, the rebuilt structure " +
             std::to_string(t["events"].size()));
  for (std::size_t i = 0; i < ev.size(); ++i) {
    if (t["events"][i]["exact"] != ev[i]["exact"] || t["events"][i]["infinite"] != ev[i]["infinite"] ||
        t["events"][i]["t"] != ev[i]["t"])
      mismatch("event " + std::to_string(i) + " differs from the rebuilt one");
  }
  for (std::size_t i = 0; i < iv.size(); ++i)
    for (const char* k : {"from_event", "to_event", "sample_t", "defined", "e1", "e2", "upper_edges", "triangular_edges"})
      if (!iv[i].contains(k) || t["intervals"][i][k] != iv[i][k])
        mismatch("interval " + std::to_string(i) + " (\"" + k + "\") differs from the rebuilt one");
  // The subdivision: never trusted. Its shape and every certificate are re-checked on the
  // rebuilt interval data (a wrong certificate is refused, never used).
  if (version >= 2 && j.contains("tree") && !j["tree"].is_null()) {
    detail::CertifiedTree tree = tree_from_json(j["tree"]);
    if (impl->options.tree && impl->options.filters && impl->walker) {
      const auto t0 = std::chrono::steady_clock::now();
      std::string why;
      if (!tree.verify(*impl->walker, &why)) mismatch("the certified subdivision does not verify: " + why);
      tree.index(impl->walker->interval_count());
      impl->tree = std::make_unique<detail::CertifiedTree>(std::move(tree));
      impl->tree_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  return FixedDistanceStructure(std::move(impl));
}

}  // namespace cagekit::convex
