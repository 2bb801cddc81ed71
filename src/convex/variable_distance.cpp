// SPDX-License-Identifier: GPL-3.0-or-later
// Thesis chapter 9 for convex polygons: the lower rigid translate (9.3.3, Lemma 9.3.4) and the
// three-finger caging query of 9.5.1 through the escaping distance (docs/convex.md, "Any base
// distance (chapter 9)"). Every decision is an exact rational sign; floating point only filters
// the vertex-height and direction comparisons of the O(n^3) build where its error bound proves
// the sign.
#include "cagekit/convex/variable_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "cagekit/geometry/errors.hpp"

namespace cagekit::convex {
namespace {

constexpr double kU = 1.2e-16;  // a bound on the unit round-off of double (2^-53 = 1.11e-16)

ExactPoint2 sub(const ExactPoint2& a, const ExactPoint2& b) { return {Exact(a.x - b.x), Exact(a.y - b.y)}; }
ExactPoint2 add(const ExactPoint2& a, const ExactPoint2& b) { return {Exact(a.x + b.x), Exact(a.y + b.y)}; }
Exact dot(const ExactPoint2& a, const ExactPoint2& b) { return a.x * b.x + a.y * b.y; }
Exact cross(const ExactPoint2& a, const ExactPoint2& b) { return a.x * b.y - a.y * b.x; }
// The "vertical" direction of section 9.3 for the base direction w (scaled by |w|).
ExactPoint2 perp(const ExactPoint2& w) { return {Exact(-w.y), w.x}; }

// Half of the direction circle: 0 for angles in [0, pi), 1 for [pi, 2 pi). Exact.
int half(const ExactPoint2& v) { return (sgn(v.y) > 0 || (sgn(v.y) == 0 && sgn(v.x) > 0)) ? 0 : 1; }

// Exact angular order of two non-zero directions in [0, 2 pi); ad, bd: double approximations
// (relative error <= kU per coordinate) used as a filter for the cross product.
int compare_angle(const ExactPoint2& a, const ExactPoint2& b, const double* ad = nullptr, const double* bd = nullptr) {
  const int ha = half(a), hb = half(b);
  if (ha != hb) return ha < hb ? -1 : 1;
  if (ad && bd) {
    const double t1 = ad[0] * bd[1], t2 = ad[1] * bd[0];
    const double c = t1 - t2;
    const double err = 8 * kU * (std::fabs(t1) + std::fabs(t2));
    if (c > err) return -1;
    if (c < -err) return 1;
  }
  const int s = sgn(cross(a, b));
  return s > 0 ? -1 : (s < 0 ? 1 : 0);
}

// Where on the chain edge e (endpoints u, v) the horizontal line at height y (heights h = ν·x)
// lies, as its s = w·x coordinate. A horizontal edge (a bottom or top edge parallel to w) is the
// whole chord extent at its height: the leftmost end for the left chain, the rightmost else.
Exact s_on_edge(const ExactPoint2& u, const ExactPoint2& v, const ExactPoint2& w, const Exact& y, bool left_chain) {
  const ExactPoint2 nu = perp(w);
  const Exact hu = dot(nu, u), hv = dot(nu, v), su = dot(w, u), sv = dot(w, v);
  if (hu == hv) return left_chain ? std::min(su, sv) : std::max(su, sv);
  return Exact(su + (y - hu) * (sv - su) / (hv - hu));
}

// The chord p -> p + w with p on the supporting line of edge l (left chain) and p + w on that of
// edge r (right chain): two linear equations, an exact rational solution (section 9.3.3).
RigidTranslate solve_chord(const std::vector<ExactPoint2>& V, std::size_t l, std::size_t r, const ExactPoint2& a,
                           const ExactPoint2& w) {
  const std::size_t n = V.size();
  const ExactPoint2 &A = V[l], &B = V[(l + 1) % n], &C = V[r], &D = V[(r + 1) % n];
  const ExactPoint2 nl = perp(sub(B, A)), nr = perp(sub(D, C));
  const Exact cl = dot(nl, A), cr = Exact(dot(nr, C) - dot(nr, w));
  const Exact det = nl.x * nr.y - nl.y * nr.x;
  if (sgn(det) == 0) throw std::logic_error("lower rigid translate: parallel chain edges at a width crossing");
  RigidTranslate t;
  t.p = {Exact((cl * nr.y - nl.y * cr) / det), Exact((nl.x * cr - cl * nr.x) / det)};
  t.q = add(t.p, w);
  t.translation = sub(t.p, a);
  t.edge_p = l, t.edge_q = r;
  auto feature = [&](const ExactPoint2& x, std::size_t e) {
    if (x == V[e]) return Feature{Feature::Kind::vertex, e};
    if (x == V[(e + 1) % n]) return Feature{Feature::Kind::vertex, (e + 1) % n};
    return Feature{Feature::Kind::edge, e};
  };
  t.feature_p = feature(t.p, l);
  t.feature_q = feature(t.q, r);
  return t;
}

[[noreturn]] void throw_family() {
  throw InputError(InputErrorCode::unsupported,
                   "lower rigid translate: the bottom edge is parallel to the base fingers and longer than their "
                   "distance (a one-parameter family of lowest translates, outside the general position of section 6.1)");
}

std::vector<ExactPoint2> exact_vertices(const Polygon& P) {
  std::vector<ExactPoint2> V;
  V.reserve(P.size());
  for (const auto& p : P.vertices()) V.emplace_back(p);
  return V;
}

void require_convex(const Polygon& P, const char* what) {
  if (!P.is_convex()) throw InputError(InputErrorCode::bad_parameter, std::string(what) + ": the polygon is not convex");
}

}  // namespace

std::optional<RigidTranslate> lower_rigid_translate_reference(const Polygon& polygon, const ExactPoint2& a,
                                                              const ExactPoint2& b) {
  require_convex(polygon, "lower rigid translate");
  const std::vector<ExactPoint2> V = exact_vertices(polygon);
  const std::size_t n = V.size();
  const ExactPoint2 w = sub(b, a), nu = perp(w);
  const Exact d2 = dot(w, w);
  if (sgn(d2) == 0) throw InputError(InputErrorCode::bad_finger, "lower rigid translate: the base fingers coincide");
  std::vector<Exact> h(n), s(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = dot(nu, V[i]), s[i] = dot(w, V[i]);
  std::size_t bot = 0, top = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (h[i] < h[bot]) bot = i;
    if (h[i] > h[top]) top = i;
  }
  // A bottom edge parallel to w: start at its first vertex (CCW), so it is on the right chain.
  if (h[(bot + n - 1) % n] == h[bot]) bot = (bot + n - 1) % n;
  std::size_t lv = bot, rv = bot;  // current lower vertices of the left / right chain edges
  while (lv != top || rv != top) {
    const std::size_t nl = (lv + n - 1) % n, nr = (rv + 1) % n;
    const bool right = lv == top || (rv != top && h[nr] <= h[nl]);
    const std::size_t le = (lv + n - 1) % n, re = rv;  // the current chain edges
    if (right) {
      const Exact W = s[nr] - s_on_edge(V[le], V[lv], w, h[nr], true);
      if (W >= d2) {
        if (h[rv] == h[nr] && W > d2) throw_family();
        return solve_chord(V, le, re, a, w);
      }
      rv = nr;
    } else {
      const Exact W = s_on_edge(V[rv], V[nr], w, h[nl], false) - s[nl];
      if (W >= d2) {
        if (h[lv] == h[nl] && W > d2) throw_family();
        return solve_chord(V, le, re, a, w);
      }
      lv = nl;
    }
  }
  return std::nullopt;
}

LowerRigidTranslateStructure::LowerRigidTranslateStructure(const Polygon& polygon) : polygon_(polygon) {
  require_convex(polygon_, "lower rigid translate structure");
  v_ = exact_vertices(polygon_);
  n_ = v_.size();
  if (n_ > 4096)
    throw InputError(InputErrorCode::bad_parameter,
                     "lower rigid translate structure: more than 4096 vertices (O(n^3) tables)");
  // 1. The critical directions v_j - v_i, sorted exactly by angle, equal directions merged.
  struct Cand {
    ExactPoint2 e;
    double d[2];
    Dir dir;
  };
  std::vector<Cand> cand;
  cand.reserve(n_ * (n_ - 1));
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < n_; ++j)
      if (i != j) {
        Cand c;
        c.e = sub(v_[j], v_[i]);
        c.d[0] = to_double(c.e.x), c.d[1] = to_double(c.e.y);
        c.dir = {i, j};
        cand.push_back(std::move(c));
      }
  std::sort(cand.begin(), cand.end(),
            [](const Cand& x, const Cand& y) { return compare_angle(x.e, y.e, x.d, y.d) < 0; });
  std::vector<ExactPoint2> de;
  std::vector<std::array<double, 2>> dd;
  for (auto& c : cand) {
    if (!de.empty() && compare_angle(de.back(), c.e, dd.back().data(), c.d) == 0) continue;
    de.push_back(c.e);
    dd.push_back({c.d[0], c.d[1]});
    dirs_.push_back(c.dir);
    dirs_d_.push_back(c.d[0]);
    dirs_d_.push_back(c.d[1]);
  }
  const std::size_t K = dirs_.size();
  order_.resize(K * n_);
  assoc_.resize(K * n_);
  // 2. Per interval (dirs_[k], dirs_[k+1]): the vertices by height at the sample direction
  // dirs_[k] + dirs_[k+1] (strictly inside: consecutive gaps are below pi since with every
  // direction its opposite is critical), by insertion sort from the previous interval.
  std::vector<std::uint32_t> ord(n_);
  for (std::size_t i = 0; i < n_; ++i) ord[i] = static_cast<std::uint32_t>(i);
  std::vector<double> hd(n_), he(n_);
  std::vector<double> vx(n_), vy(n_);
  for (std::size_t i = 0; i < n_; ++i) vx[i] = polygon_.vertex(i).x, vy[i] = polygon_.vertex(i).y;
  vd_.resize(2 * n_);
  for (std::size_t i = 0; i < n_; ++i) {
    vd_[2 * i] = vx[i], vd_[2 * i + 1] = vy[i];
    rmax_ = std::max(rmax_, std::fabs(vx[i]) + std::fabs(vy[i]));
  }
  for (std::size_t k = 0; k < K; ++k) {
    const ExactPoint2 smp = add(de[k], de[(k + 1) % K]);
    const ExactPoint2 nu = perp(smp);
    const double nx = to_double(nu.x), ny = to_double(nu.y);
    for (std::size_t i = 0; i < n_; ++i) {
      const double t1 = nx * vx[i], t2 = ny * vy[i];
      hd[i] = t1 + t2;
      he[i] = 4 * kU * (std::fabs(t1) + std::fabs(t2));
    }
    auto below = [&](std::uint32_t i, std::uint32_t j) {  // height(i) < height(j)?
      const double g = hd[j] - hd[i];
      const double e = he[i] + he[j] + 2 * kU * std::fabs(g);
      if (g > e) return true;
      if (g < -e) return false;
      return sgn(dot(nu, sub(v_[j], v_[i]))) > 0;
    };
    for (std::size_t i = 1; i < n_; ++i) {
      const std::uint32_t x = ord[i];
      std::size_t j = i;
      while (j > 0 && below(x, ord[j - 1])) {
        ord[j] = ord[j - 1];
        --j;
      }
      ord[j] = x;
    }
    std::copy(ord.begin(), ord.end(), order_.begin() + static_cast<std::ptrdiff_t>(k * n_));
    // 3. Chains and associated edges: the right chain runs CCW from the lowest to the highest
    // vertex; each vertex's associated edge is the edge of the opposite chain at its height.
    const std::size_t bot = ord[0], top = ord[n_ - 1];
    const std::size_t span = (top + n_ - bot) % n_;
    std::size_t lastL = bot, lastR = bot;
    std::int32_t* as = assoc_.data() + k * n_;
    as[0] = -1;
    as[n_ - 1] = -1;
    for (std::size_t i = 1; i + 1 < n_; ++i) {
      const std::size_t v = ord[i];
      const bool rightc = (v + n_ - bot) % n_ < span;
      if (rightc) {
        as[i] = static_cast<std::int32_t>((lastL + n_ - 1) % n_);
        lastR = v;
      } else {
        as[i] = static_cast<std::int32_t>(lastR) | (1 << 30);
        lastL = v;
      }
    }
  }
}

std::size_t LowerRigidTranslateStructure::interval_of(const ExactPoint2& w) const {
  // The last critical direction <= w (cyclically): binary search on the exact angular order.
  std::size_t lo = 0, hi = dirs_.size();  // invariant: dirs_[< lo] <= w, dirs_[>= hi] > w
  const double wd[2] = {to_double(w.x), to_double(w.y)};
  const int hw = half(w);
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    const double* ed = dirs_d_.data() + 2 * mid;
    // the half of a direction is exact from the double approximation (to_double keeps signs)
    const int he = (ed[1] > 0 || (ed[1] == 0 && ed[0] > 0)) ? 0 : 1;
    int cmp;
    if (he != hw) {
      cmp = he < hw ? -1 : 1;
    } else {
      const double t1 = ed[0] * wd[1], t2 = ed[1] * wd[0], c = t1 - t2;
      const double err = 8 * kU * (std::fabs(t1) + std::fabs(t2));
      if (c > err) cmp = -1;
      else if (c < -err) cmp = 1;
      else cmp = compare_angle(sub(v_[dirs_[mid].j], v_[dirs_[mid].i]), w);
    }
    if (cmp <= 0) lo = mid + 1;
    else hi = mid;
  }
  return lo == 0 ? dirs_.size() - 1 : lo - 1;
}

Exact LowerRigidTranslateStructure::width_at(std::size_t k, std::size_t pos, const ExactPoint2& w,
                                             std::vector<Exact>* cache) const {
  if (cache && sgn((*cache)[pos]) >= 0) return (*cache)[pos];
  Exact W = 0;
  const std::int32_t as = assoc_[k * n_ + pos];
  if (as >= 0) {
    const std::size_t v = order_[k * n_ + pos];
    const bool left = (as >> 30) & 1;
    const std::size_t e = static_cast<std::size_t>(as & ((1 << 30) - 1));
    const Exact y = dot(perp(w), v_[v]);
    const Exact so = s_on_edge(v_[e], v_[(e + 1) % n_], w, y, !left);
    const Exact sv = dot(w, v_[v]);
    W = left ? Exact(so - sv) : Exact(sv - so);
  }
  if (cache) (*cache)[pos] = W;
  return W;
}

bool LowerRigidTranslateStructure::approx_width(std::size_t k, std::size_t pos, const double* wd, double M, double& val,
                                                double& err) const {
  const std::int32_t as = assoc_[k * n_ + pos];
  if (as < 0) {
    val = 0, err = 0;
    return true;
  }
  const std::size_t v = order_[k * n_ + pos];
  const bool left = (as >> 30) & 1;
  const std::size_t e = static_cast<std::size_t>(as & ((1 << 30) - 1)), f = (e + 1) % n_;
  auto h = [&](std::size_t i) { return -wd[1] * vd_[2 * i] + wd[0] * vd_[2 * i + 1]; };
  auto s = [&](std::size_t i) { return wd[0] * vd_[2 * i] + wd[1] * vd_[2 * i + 1]; };
  // Every h, s above is within eh = 4 u M of its exact value (w rounded: u M; products, sum: 3 u M).
  const double eh = 4 * kU * M;
  const double y = h(v), h0 = h(e), h1 = h(f), s0 = s(e), s1 = s(f), sv = s(v);
  const double den = h1 - h0, num = y - h0;
  if (!(std::fabs(den) > 64 * eh)) return false;
  const double r = num / den;
  const double er = (3 * eh + (std::fabs(r) + 0.01) * 3 * eh) / (std::fabs(den) - 3 * eh) + 4 * kU * (1 + std::fabs(r));
  const double so = s0 + r * (s1 - s0);
  const double es = eh + std::fabs(s1 - s0) * er + std::fabs(r) * 2 * eh + 8 * kU * (std::fabs(s0) + std::fabs(r * (s1 - s0)));
  val = left ? so - sv : sv - so;
  err = 2 * (eh + es + 4 * kU * (std::fabs(so) + std::fabs(sv)));  // factor 2: safety
  return true;
}

// The binary searches of base_lines / query: width comparisons settled by the filter where its
// bound proves them, otherwise exactly.
struct LowerRigidTranslateStructure::Searcher {
  const LowerRigidTranslateStructure& S;
  std::size_t k;
  const ExactPoint2& w;
  double wd[2];
  double M, d2d, d2e;
  std::vector<Exact> cache;
  std::vector<double> av, ae;
  std::vector<signed char> state;  // 0 unknown, 1 approx ok, 2 approx refused
  Searcher(const LowerRigidTranslateStructure& s, std::size_t k_, const ExactPoint2& w_)
      : S(s), k(k_), w(w_), cache(s.n_, Exact(-1)), av(s.n_), ae(s.n_), state(s.n_, 0) {
    wd[0] = to_double(w.x), wd[1] = to_double(w.y);
    M = (std::fabs(wd[0]) + std::fabs(wd[1])) * S.rmax_;
    d2d = wd[0] * wd[0] + wd[1] * wd[1];
    d2e = 8 * kU * d2d;
  }
  bool approx(std::size_t pos) {
    if (state[pos] == 0) state[pos] = S.approx_width(k, pos, wd, M, av[pos], ae[pos]) ? 1 : 2;
    return state[pos] == 1;
  }
  Exact exact(std::size_t pos) { return S.width_at(k, pos, w, &cache); }
  // W(i) <= W(j)?
  bool le(std::size_t i, std::size_t j) {
    if (approx(i) && approx(j)) {
      const double g = av[j] - av[i], e = ae[i] + ae[j];
      if (g > e) return true;
      if (g < -e) return false;
    }
    return exact(i) <= exact(j);
  }
  // W(i) >= x, with x exact and approximated by xd +- xe
  bool ge(std::size_t i, const Exact& x, double xd, double xe) {
    if (approx(i)) {
      const double g = av[i] - xd, e = ae[i] + xe;
      if (g > e) return true;
      if (g < -e) return false;
    }
    return exact(i) >= x;
  }
  // The first position of maximal chord width: the width is concave in the height (P convex),
  // so W(pos + 1) <= W(pos) is monotone in pos.
  std::size_t first_widest() {
    std::size_t lo = 0, hi = S.n_ - 2;
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (le(mid + 1, mid)) hi = mid;
      else lo = mid + 1;
    }
    return lo;
  }
};

LowerRigidTranslateStructure::BaseLines LowerRigidTranslateStructure::base_lines(const ExactPoint2& w) const {
  if (sgn(w.x) == 0 && sgn(w.y) == 0) throw InputError(InputErrorCode::bad_finger, "base lines: zero direction");
  const std::size_t k = interval_of(w);
  Searcher X(*this, k, w);
  const std::size_t first = X.first_widest();
  std::size_t a = first, b = n_ - 1;  // last pos with W == Wmax
  while (a < b) {
    const std::size_t mid = (a + b + 1) / 2;
    if (X.le(first, mid)) a = mid;
    else b = mid - 1;
  }
  const ExactPoint2 nu = perp(w);
  BaseLines out;
  out.lower = dot(nu, v_[order_[k * n_ + first]]);
  out.upper = dot(nu, v_[order_[k * n_ + a]]);
  out.width = X.exact(first);
  return out;
}

std::optional<RigidTranslate> LowerRigidTranslateStructure::query(const ExactPoint2& a, const ExactPoint2& b) const {
  const ExactPoint2 w = sub(b, a);
  const Exact d2 = dot(w, w);
  if (sgn(d2) == 0) throw InputError(InputErrorCode::bad_finger, "lower rigid translate: the base fingers coincide");
  const std::size_t k = interval_of(w);
  Searcher X(*this, k, w);
  const std::size_t top = X.first_widest();
  if (!X.ge(top, d2, X.d2d, X.d2e)) return std::nullopt;
  // The first position (in [1, top]) whose width reaches |w|^2 (W(0) = 0 < |w|^2).
  std::size_t x = 1, y = top;
  while (x < y) {
    const std::size_t mid = (x + y) / 2;
    if (X.ge(mid, d2, X.d2d, X.d2e)) y = mid;
    else x = mid + 1;
  }
  const std::size_t i = x;
  const std::uint32_t* ord = order_.data() + k * n_;
  const std::size_t u = ord[i - 1];
  const ExactPoint2 nu = perp(w);
  std::size_t le, re;
  if (i - 1 == 0) {
    le = (u + n_ - 1) % n_, re = u;
  } else {
    const std::int32_t as = assoc_[k * n_ + i - 1];
    const bool left = (as >> 30) & 1;
    const std::size_t e = static_cast<std::size_t>(as & ((1 << 30) - 1));
    if (left) le = (u + n_ - 1) % n_, re = e;
    else re = u, le = e;
  }
  if (dot(nu, v_[u]) == dot(nu, v_[ord[i]]) && X.exact(i) > d2) throw_family();
  // At a direction parallel to the bottom edge the interval's lowest vertex may be either end of
  // it; the edge on the chain of the other end is then horizontal and the solve still holds.
  return solve_chord(v_, le, re, a, w);
}

std::optional<Exact> rational_sqrt(const Exact& x) {
  if (sgn(x) < 0) return std::nullopt;
  Exact c = x;
  c.canonicalize();
  if (!mpz_perfect_square_p(c.get_num_mpz_t()) || !mpz_perfect_square_p(c.get_den_mpz_t())) return std::nullopt;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), c.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), c.get_den_mpz_t());
  Exact r(n, d);
  r.canonicalize();
  return r;
}

namespace {

std::vector<ExactPoint2> placed_vertices(const Polygon& P, const ExactPlacement& q) {
  std::vector<ExactPoint2> out;
  out.reserve(P.size());
  for (const auto& v : P.vertices()) out.push_back(q.apply(v));
  return out;
}

bool strictly_inside_convex(const std::vector<ExactPoint2>& W, const ExactPoint2& c) {
  const std::size_t n = W.size();
  for (std::size_t i = 0; i < n; ++i)
    if (sgn(cross(sub(W[(i + 1) % n], W[i]), sub(c, W[i]))) <= 0) return false;
  return true;
}

Orientation orientation_of(const ExactPlacement& q) {
  if (q.cos == Exact(-1)) return Orientation::pi();
  return Orientation::from_t(Exact(q.sin / (1 + q.cos)));
}

}  // namespace

VariableDistanceStructure::VariableDistanceStructure(const Polygon& polygon, const VariableDistanceOptions& options)
    : polygon_(polygon), options_(options), lrt_(polygon) {
  const auto& bb = polygon_.bbox();
  size_ = Exact(std::max(bb.xmax - bb.xmin, bb.ymax - bb.ymin));
  if (options_.cache_capacity == 0) options_.cache_capacity = 1;
}

VariableDistanceStructure::~VariableDistanceStructure() = default;

const CagingSolver& VariableDistanceStructure::solver(const Exact& d) const {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->first == d) {
      ++hits_;
      cache_.splice(cache_.begin(), cache_, it);
      return *cache_.front().second;
    }
  const double dd = to_double(d);
  if (Exact(dd) != d)
    throw InputError(InputErrorCode::unsupported, "the base distance is not exactly a double (CagingSolver takes a double d)");
  auto s = std::make_unique<CagingSolver>(polygon_, dd, options_.solver);
  ++built_;
  cache_.emplace_front(d, std::move(s));
  while (cache_.size() > options_.cache_capacity) cache_.pop_back();
  return *cache_.front().second;
}

EscapingDistanceResult VariableDistanceStructure::query(const Point2& a_in, const Point2& b_in,
                                                        const Point2& c_in) const {
  const Polygon& P = polygon_;
  EscapingDistanceResult out;
  ExactPoint2 A(a_in), B(b_in);
  const ExactPoint2 C(c_in);
  if (A == B) throw InputError(InputErrorCode::bad_finger, "the base fingers coincide");
  ExactPoint2 w = sub(B, A);
  const auto d = rational_sqrt(dot(w, w));
  if (!d)
    throw InputError(InputErrorCode::unsupported,
                     "the base distance |b - a| is irrational: the thesis frame (b1 = (0,0), b2 = (d,0)) needs a "
                     "rotation with rational cosine and sine");
  out.d = *d;
  if (P.locate(a_in) < 0 || P.locate(b_in) < 0) throw InputError(InputErrorCode::bad_finger, "a base finger lies inside P");
  // The thesis frame: a -> (0, 0), b -> (d, 0); P[q] = q(P) with q = R(. - a).
  ExactPlacement q;
  q.cos = w.x / *d;
  q.sin = -w.y / *d;
  auto rot = [&](const ExactPoint2& v) {
    return ExactPoint2{Exact(q.cos * v.x - q.sin * v.y), Exact(q.sin * v.x + q.cos * v.y)};
  };
  {
    const ExactPoint2 ra = rot(A);
    q.translation = {Exact(-ra.x), Exact(-ra.y)};
  }
  ExactPoint2 c = rot(sub(C, A));
  if (P.locate(c_in) < 0) {
    out.reason = "c inside P (not a valid arrangement)";
    out.placement = q, out.c_thesis = c;
    return out;
  }
  // Section 6.1: the lower base line must lie above the base fingers' line; with P below it the
  // fingers are renamed (a <-> b), otherwise C(q) is empty (Lemmas 6.2.6, 6.2.7). O(log n).
  {
    const auto bl = lrt_.base_lines(w);
    const Exact ya = dot(perp(w), A);
    if (bl.lower > ya) {
    } else if (bl.upper < ya) {
      out.swapped = true;
      std::swap(A, B);
      w = sub(B, A);
      ExactPlacement r;
      r.cos = -q.cos;
      r.sin = -q.sin;
      r.translation = {Exact(*d - q.translation.x), Exact(-q.translation.y)};
      q = r;
      c = {Exact(*d - c.x), Exact(-c.y)};
    } else {
      out.placement = q, out.c_thesis = c;
      out.reason = "the base line of P[q] meets the line of the base fingers: C(q) is empty (Lemmas 6.2.6, 6.2.7)";
      return out;
    }
  }
  out.placement = q;
  out.c_thesis = c;
  // (i) Lemma 6.3.1: vertical enclosure.
  const EnclosureReport enc = vertical_enclosure(P, q, *d, c);
  if (enc.meets_b1b2 && enc.meets_b2c && enc.meets_cb1)
    for (const ExactPoint2& f : {ExactPoint2{Exact(0), Exact(0)}, ExactPoint2{*d, Exact(0)}, c})
      if (on_vertical_edge(P, q, f))
        throw InputError(InputErrorCode::unsupported,
                         "a finger lies on an edge of P[q] perpendicular to the base line (outside the general "
                         "position of section 6.1: its vertically adjacent feature is not defined)");
  out.encloses = enc.encloses;
  if (!enc.encloses) {
    out.reason = "(q, c) does not vertically enclose P[q] (Lemma 6.3.1)";
    return out;
  }
  // (ii) Lemma 6.3.2: the canonical arrangement from the lower rigid translate (9.3.3).
  out.translate = lrt_.query(A, B);
  if (!out.translate) {
    out.reason = "no rigid translate of the base fingers on the boundary (base diameter < d): no canonical "
                 "arrangement (Lemma 6.3.2)";
    return out;
  }
  const ExactPoint2 rt = rot(out.translate->translation);
  ExactPlacement qc = q;
  qc.translation = sub(q.translation, rt);
  out.canonical_placement = qc;
  out.canonical_c = add(C, out.translate->translation);
  const std::vector<ExactPoint2> Wc = placed_vertices(P, qc);
  if (strictly_inside_convex(Wc, c)) {
    out.reason = "c inside P[q']: the canonical arrangement does not exist (Lemma 6.3.2)";
    return out;
  }
  if (!vertically_above(P, qc, c)) {
    out.reason = "c not vertically above P[q'] (Lemma 6.2.9)";
    return out;
  }
  out.canonical = true;
  // The boundary grasp of Figure 9.3: c squeezed vertically onto the upper chain of P[q'].
  {
    const std::size_t n = Wc.size();
    for (std::size_t i = 0; i < n && !out.has_squeezed; ++i) {
      const ExactPoint2 &u = Wc[i], &v = Wc[(i + 1) % n];
      if (!(v.x < u.x) || c.x < v.x || c.x > u.x) continue;  // upper chain edges run right to left
      out.has_squeezed = true;
      if (c.x == u.x) out.squeezed_height = u.y, out.squeezed_feature = {Feature::Kind::vertex, i};
      else if (c.x == v.x) out.squeezed_height = v.y, out.squeezed_feature = {Feature::Kind::vertex, (i + 1) % n};
      else {
        out.squeezed_height = u.y + (c.x - u.x) * (v.y - u.y) / (v.x - u.x);
        out.squeezed_feature = {Feature::Kind::edge, i};
      }
    }
  }
  // (iii) The escaping distance: K(x), the top of the column of C(q') at c's abscissa
  // (Corollary 7.4.3 / Lemma 7.5.1; the column is an interval above P[q'] by Lemma 6.2.10).
  const CagingSolver& s = solver(*d);
  if (!s.skipped().empty())
    throw InputError(InputErrorCode::unsupported,
                     "degenerate two-finger equilibrium families (antiparallel edges) were left out: a caging verdict "
                     "could be wrong (" + s.skipped().front() + ")");
  const Orientation o = orientation_of(q);
  if (!s.space().interval_of(o))
    throw InputError(InputErrorCode::unsupported,
                     "the orientation of the base fingers is exactly an event of the canonical space");
  Exact width = size_;
  for (int k = 0; k > options_.first_width_log2; --k) width /= 2;
  out.method = "column formula";
  for (int lg = options_.first_width_log2;; lg -= 24) {
    const auto ct = s.column_top(o, c.x, width);
    if (ct.empty) {
      out.reason = "the column of C(q') at c's abscissa is empty: the canonical arrangement does not cage";
      out.verdict = CageVerdict::non_caging;
      return out;
    }
    out.has_escaping_distance = true;
    out.escape_lo = ct.y_lo, out.escape_hi = ct.y_hi;
    out.escape_kind = ct.kind, out.escape_key = ct.key, out.escape_features = ct.features, out.escape_wall = ct.wall;
    if (c.y < ct.y_lo) {
      out.verdict = CageVerdict::caging;
      out.reason = "height below the escaping distance of the canonical arrangement";
      return out;
    }
    if (c.y > ct.y_hi) {
      out.verdict = CageVerdict::non_caging;
      out.reason = "height above the escaping distance of the canonical arrangement";
      return out;
    }
    if (ct.y_lo == ct.y_hi || lg - 24 < options_.last_width_log2) break;
    for (int k = 0; k < 24; ++k) width /= 2;
  }
  // The height lies in a tiny enclosure of K(x): decide exactly by the θ-walk (ties: boundary).
  const CanonicalDecision r = s.decide(q, c);
  out.verdict = r.verdict;
  out.method = "column formula + exact θ-walk (tie)";
  out.reason = r.verdict == CageVerdict::boundary ? "height equals the escaping distance (a critical arrangement)"
                                                  : r.reason;
  return out;
}

}  // namespace cagekit::convex
