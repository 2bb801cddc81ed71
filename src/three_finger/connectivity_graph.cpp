// SPDX-License-Identifier: GPL-3.0-or-later
// The δ-connectivity graph G_δ of thesis section 5.2.2 (Lemma 5.2.4), searched implicitly from
// one placement. Proofs and the exact model: docs/three-finger.md, "Deciding one placement".
#include "cagekit/three_finger/connectivity_graph.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cagekit/convex/orientation.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/vertical_decomposition.hpp"

namespace cagekit::three_finger {
namespace {

// ---------------------------------------------------------------------------------------------
// Interval arithmetic with outward rounding. Every operation rounds to nearest and then moves
// each end one ulp outwards, so the exact real result lies in the interval (the rounding error of
// one IEEE operation is at most half an ulp). Exact zeros and units are kept exact, so that
// structurally zero cross products (parallel walls) are recognised without a fallback. Overflow
// and NaN give intervals whose sign is unknown, which sends the predicate to the exact path.
// Hot arithmetic: always inlined (the profile showed these as out-of-line calls).
#define CK_INLINE inline __attribute__((always_inline))

struct Iv {
  double lo = 0, hi = 0;
};
// nextafter(x, ∓∞) on the bit pattern (the libm call dominated the profile). NaN stays NaN;
// ±∞ moves to ±DBL_MAX on the inward side only, which keeps enclosures valid.
CK_INLINE double dn(double x) {
  if (x != x) return x;
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  if (x == -INFINITY) return x;
  const auto b = std::bit_cast<std::int64_t>(x);
  return std::bit_cast<double>(x > 0 ? b - 1 : b + 1);
}
CK_INLINE double up(double x) { return -dn(-x); }
CK_INLINE Iv ipt(double x) { return {x, x}; }
CK_INLINE bool is_zero(const Iv& a) { return a.lo == 0 && a.hi == 0; }
CK_INLINE bool is_unit(const Iv& a, double s) { return a.lo == s && a.hi == s; }
CK_INLINE Iv operator-(const Iv& a) { return {-a.hi, -a.lo}; }
CK_INLINE bool is_point(const Iv& a) { return a.lo == a.hi; }
CK_INLINE Iv operator+(const Iv& a, const Iv& b) {
  if (is_zero(a)) return b;
  if (is_zero(b)) return a;
  if (is_point(a) && is_point(b)) {
    // TwoSum (Knuth): the rounding error of a + b, exact in round-to-nearest. An exact sum of
    // input values stays a point, so a wall abscissa minus itself is recognised as zero.
    const double s = a.lo + b.lo, bb = s - a.lo, err = (a.lo - (s - bb)) + (b.lo - bb);
    if (err == 0 && std::isfinite(s)) return {s, s};
  }
  return {dn(a.lo + b.lo), up(a.hi + b.hi)};
}
CK_INLINE Iv operator-(const Iv& a, const Iv& b) { return a + (-b); }
CK_INLINE Iv hull4(double p1, double p2, double p3, double p4) {
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return {-INFINITY, INFINITY};
  return {dn(std::min(std::min(p1, p2), std::min(p3, p4))), up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
CK_INLINE Iv operator*(const Iv& a, const Iv& b) {
  if (is_zero(a) || is_zero(b)) return {0, 0};
  if (is_unit(a, 1)) return b;
  if (is_unit(a, -1)) return -b;
  if (is_unit(b, 1)) return a;
  if (is_unit(b, -1)) return -a;
  if (is_point(a) && is_point(b)) {
    // Exact products of doubles stay points (fma gives the rounding error; away from underflow).
    const double p = a.lo * b.lo;
    if (std::isfinite(p) && std::fabs(p) > 1e-280 && std::fma(a.lo, b.lo, -p) == 0) return {p, p};
  }
  return hull4(a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi);
}
// Requires 0 not in b (checked by the caller through isgn).
CK_INLINE Iv operator/(const Iv& a, const Iv& b) {
  return hull4(a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi);
}
// Requires a.lo >= 0.
CK_INLINE Iv isqrt(const Iv& a) { return {std::max(0.0, dn(std::sqrt(a.lo))), up(std::sqrt(a.hi))}; }
// +1 / -1 / 0 when proven, 2 when unknown.
CK_INLINE int isgn(const Iv& a) {
  if (a.lo > 0 && a.hi >= a.lo) return 1;
  if (a.hi < 0 && a.lo <= a.hi) return -1;
  if (is_zero(a)) return 0;
  return 2;
}
CK_INLINE Iv iv_of(const Exact& q) {
  const double d = q.get_d();  // truncation: error below one ulp
  if (!std::isfinite(d)) return {-INFINITY, INFINITY};
  return {dn(d), up(d)};
}

// ---------------------------------------------------------------------------------------------
// Half-planes n·y <= h constraining one finger (thesis section 5.1.2: cells of T).
// line >= 0: supporting segment `line` of the decomposition (left end a, right end b),
//   dir = +1: below it, n = (-dy, dx); dir = -1: above it, n = (dy, -dx); h = n·a.
// line == -1: a vertical wall x = x0, dir = +1: x <= x0 (n = (1, 0)); dir = -1: x >= x0.
struct HP {
  int finger = 0;
  int line = -1;
  int dir = 1;
  double x0 = 0;
  friend bool operator==(const HP& p, const HP& q) {
    return p.finger == q.finger && p.line == q.line && p.dir == q.dir && (p.line >= 0 || p.x0 == q.x0);
  }
  friend bool operator<(const HP& p, const HP& q) {
    if (p.finger != q.finger) return p.finger < q.finger;
    if (p.line != q.line) return p.line < q.line;
    if (p.dir != q.dir) return p.dir < q.dir;
    return p.line < 0 && p.x0 < q.x0;
  }
};

struct ExHP {
  Exact nx, ny, h, al, be;  // normal, offset, α = n·f, β = n·J f
};

// A Farkas combination: the half-plane Σ λ_k (h_k − u α_k − v β_k) >= 0 of (u, v), λ the extreme
// ray of {λ >= 0 : Σ λ_k n_k = 0} supported on m = 2 opposite or m = 3 positively spanning normals.
// Sorted, so that equal recipes denote equal constraints (λ is unique up to a positive factor).
struct Recipe {
  std::array<HP, 3> k{};
  int m = 0;
  friend bool operator==(const Recipe& a, const Recipe& b) {
    if (a.m != b.m) return false;
    for (int i = 0; i < a.m; ++i)
      if (!(a.k[i] == b.k[i])) return false;
    return true;
  }
};

struct Tables;  // per-decision data: polygon segments and the fingers

// Identity of two roots (recipe, kind, branch of each), for the memo of exact comparisons.
struct RootKeyPair {
  static constexpr std::size_t kHalf = 15;
  std::array<std::int64_t, 2 * kHalf> k{};
  friend bool operator==(const RootKeyPair& a, const RootKeyPair& b) { return a.k == b.k; }
};
struct RootKeyPairHash {
  std::size_t operator()(const RootKeyPair& p) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : p.k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// A finite end point of an arc: t = tan(θ/2), a root of q(t) = (A+C) t² − 2B t + (C − A)
// (A u + B v = C on the circle u = (1−t²)/(1+t²), v = 2t/(1+t²)).
// kind 0: simple root (B + σ√(A²+B²−C²))/(A+C); 1: double root B/(A+C); 2: root (C−A)/(2B) of the
// linear case A + C = 0; 3: the constant t = 0 (the input orientation).
struct RootData {
  const Tables* tab = nullptr;
  Recipe rec;
  int kind = 0;
  int sigma = 0;
  Iv t;
  mutable std::unique_ptr<convex::OrientationRoot> ex;  // exact form, computed on demand
};

// An end of a piece on the extended line [−∞, +∞] (both infinities are the angle θ = π).
struct End {
  int inf = 0;  // -1: −∞, +1: +∞, 0: the finite root r
  const RootData* r = nullptr;
};

struct Piece {
  End lo, hi;
};
// An arc of Θ: a piece, or for wrap = true the arc {t >= lo} ∪ {∞} ∪ {t <= hi} through θ = π.
struct Arc {
  End lo, hi;
  bool wrap = false;
};

struct Tables {
  const VerticalDecomposition* vd = nullptr;
  std::vector<Exact> sdx, sdy;  // exact segment direction b − a
  std::vector<Iv> idx, idy;
  std::array<Point2, 3> f{};
  bool filter = true;  // ConnectivityOptions::interval_filter
  mutable std::unordered_map<RootKeyPair, int, RootKeyPairHash> cmp_memo;  // per decision
  // Cross products of the base normals (dir = +1) of supporting lines, line index l = line + 1
  // (0: the vertical walls), filled lazily: cross(N_a, N_b) = dir_a dir_b X[l_a][l_b]. When the
  // cross product is zero, `dot` is the sign of the dot product of the base normals.
  struct Cross {
    Iv v;
    signed char s = 0, dot = 0;
    bool done = false;
  };
  std::size_t L = 0;
  mutable std::vector<Cross> X;  // L*L entries when L <= kDenseLines, else empty
  static constexpr std::size_t kDenseLines = 512;

  ExHP exact(const HP& p) const {
    ExHP e;
    const Point2& fi = f[p.finger];
    if (p.line < 0) {
      e.nx = p.dir;
      e.ny = 0;
      e.h = Exact(p.dir) * Exact(p.x0);
    } else {
      const Point2& a = vd->segment_left(p.line);
      if (p.dir > 0) {
        e.nx = -sdy[p.line];
        e.ny = sdx[p.line];
      } else {
        e.nx = sdy[p.line];
        e.ny = -sdx[p.line];
      }
      e.h = e.nx * Exact(a.x) + e.ny * Exact(a.y);
    }
    const Exact fx(fi.x), fy(fi.y);
    e.al = e.nx * fx + e.ny * fy;
    e.be = e.ny * fx - e.nx * fy;
    return e;
  }

  Iv base_nx(int line) const { return line < 0 ? ipt(1) : -idy[line]; }
  Iv base_ny(int line) const { return line < 0 ? ipt(0) : idx[line]; }
  // Cross (and, if zero, dot sign) of the base normals of two lines; exact signs.
  Cross cross_of(int la, int lb, std::size_t& fallbacks) const {
    Cross c;
    c.done = true;
    if (la == lb || (la < 0 && lb < 0)) {
      c.v = {0, 0};
      c.s = 0;
      c.dot = 1;
      return c;
    }
    c.v = base_nx(la) * base_ny(lb) - base_ny(la) * base_nx(lb);
    int sg = filter ? isgn(c.v) : 2;
    if (sg == 2) {
      ++fallbacks;
      HP pa{0, la, 1, 0}, pb{0, lb, 1, 0};
      const ExHP ea = exact(pa), eb = exact(pb);
      sg = sgn(ea.nx * eb.ny - ea.ny * eb.nx);
      if (sg == 0) {
        c.v = {0, 0};
        c.dot = static_cast<signed char>(sgn(ea.nx * eb.nx + ea.ny * eb.ny));
      }
    } else if (sg == 0) {
      int d = isgn(base_nx(la) * base_nx(lb) + base_ny(la) * base_ny(lb));
      if (d == 2) {
        ++fallbacks;
        HP pa{0, la, 1, 0}, pb{0, lb, 1, 0};
        const ExHP ea = exact(pa), eb = exact(pb);
        d = sgn(ea.nx * eb.nx + ea.ny * eb.ny);
      }
      c.dot = static_cast<signed char>(d);
    }
    c.s = static_cast<signed char>(sg);
    return c;
  }
  const Cross& cross(int la, int lb, std::size_t& fallbacks, Cross& scratch) const {
    if (X.empty()) return scratch = cross_of(la, lb, fallbacks);
    Cross& c = X[(la + 1) * L + (lb + 1)];
    if (!c.done) c = cross_of(la, lb, fallbacks);
    return c;
  }

  // Exact coefficients (A, B, C) of a recipe.
  void exact_abc(const Recipe& r, Exact& A, Exact& B, Exact& C) const {
    ExHP e[3];
    for (int i = 0; i < r.m; ++i) e[i] = exact(r.k[i]);
    Exact lam[3];
    if (r.m == 2) {
      lam[0] = -(e[0].nx * e[1].nx + e[0].ny * e[1].ny);
      lam[1] = e[0].nx * e[0].nx + e[0].ny * e[0].ny;
    } else {
      auto cr = [&](int i, int j) { return Exact(e[i].nx * e[j].ny - e[i].ny * e[j].nx); };
      lam[0] = cr(1, 2);
      lam[1] = cr(2, 0);
      lam[2] = cr(0, 1);
      if (sgn(lam[0]) < 0)
        for (int i = 0; i < 3; ++i) lam[i] = -lam[i];
    }
    A = 0, B = 0, C = 0;
    for (int i = 0; i < r.m; ++i) {
      A += lam[i] * e[i].al;
      B += lam[i] * e[i].be;
      C += lam[i] * e[i].h;
    }
  }
};

Iv iv_of_root(const convex::OrientationRoot& r) {
  if (sgn(r.q) == 0 || sgn(r.D) == 0) return iv_of(r.p);
  const Iv D = iv_of(r.D);
  return iv_of(r.p) + iv_of(r.q) * isqrt({std::max(0.0, D.lo), D.hi});
}

const convex::OrientationRoot& exact_root(const RootData& d) {
  if (d.ex) return *d.ex;
  auto r = std::make_unique<convex::OrientationRoot>();
  if (d.kind == 3) {
    r->p = 0;
  } else {
    Exact A, B, C;
    d.tab->exact_abc(d.rec, A, B, C);
    const Exact a2 = A + C;
    if (d.kind == 0) {
      r->p = B / a2;
      r->q = Exact(d.sigma) / a2;
      r->D = A * A + B * B - C * C;
    } else if (d.kind == 1) {
      r->p = B / a2;
    } else {
      r->p = (C - A) / (2 * B);
    }
    r->p.canonicalize();
    r->q.canonicalize();
    r->D.canonicalize();
  }
  d.ex = std::move(r);
  return *d.ex;
}

// The identity of a root: kind, branch and recipe (the root is a function of these).
std::array<std::int64_t, RootKeyPair::kHalf> root_key(const RootData& d) {
  std::array<std::int64_t, RootKeyPair::kHalf> k{};
  k[0] = d.kind;
  k[1] = d.sigma;
  k[2] = d.rec.m;
  for (int i = 0; i < d.rec.m; ++i) {
    const HP& h = d.rec.k[i];
    k[3 + 4 * i] = h.finger;
    k[4 + 4 * i] = h.line;
    k[5 + 4 * i] = h.dir;
    k[6 + 4 * i] = h.line < 0 ? std::bit_cast<std::int64_t>(h.x0) : 0;
  }
  return k;
}

// Three-way comparison of two ends: interval filter, then identical recipes, then exact.
int cmp(const End& x, const End& y, std::size_t& fallbacks) {
  if (x.inf != 0 || y.inf != 0) return (x.inf == y.inf) ? 0 : (x.inf < y.inf ? -1 : 1);
  if (x.r == y.r) return 0;
  const RootData& a = *x.r;
  const RootData& b = *y.r;
  if (a.tab->filter) {
    if (a.t.hi < b.t.lo) return -1;
    if (b.t.hi < a.t.lo) return 1;
  }
  if (a.kind != 3 && a.kind == b.kind && a.sigma == b.sigma && a.rec == b.rec) return 0;
  // Exact comparison, memoized per pair of root identities: the same two roots meet again and
  // again (e.g. a finger at a cell corner where three of its lines concur makes different
  // recipes define one root, in every facet of that corner).
  const auto ka = root_key(a), kb = root_key(b);
  const bool swapped = kb < ka;
  RootKeyPair key;
  std::copy((swapped ? kb : ka).begin(), (swapped ? kb : ka).end(), key.k.begin());
  std::copy((swapped ? ka : kb).begin(), (swapped ? ka : kb).end(), key.k.begin() + RootKeyPair::kHalf);
  auto [it, inserted] = a.tab->cmp_memo.try_emplace(key, 0);
  if (inserted) {
    ++fallbacks;
    const int r = convex::compare(exact_root(a), exact_root(b));
    it->second = swapped ? -r : r;
  }
  return swapped ? -it->second : it->second;
}

// Is the point `x` (a finite end, or θ = π when x.inf != 0) on the arc?
bool arc_contains(const Arc& a, const End& x, std::size_t& fb) {
  if (x.inf != 0) return a.wrap || a.lo.inf == -1 || a.hi.inf == 1;
  if (a.wrap) return cmp(x, a.lo, fb) >= 0 || cmp(x, a.hi, fb) <= 0;
  return cmp(a.lo, x, fb) <= 0 && cmp(x, a.hi, fb) <= 0;
}
// A point of the arc (an end, or θ = π).
End representative(const Arc& a) {
  if (a.wrap) return End{1, nullptr};
  return a.lo;
}

// Stable storage for the end points of one decision: `persistent` for the cached Θ_τ,
// `scratch` for facets (reset before each facet; their arcs are only used while that facet is
// processed). Avoids one allocation and reference count per end point.
class Arena {
 public:
  RootData* make() {
    if (used_ == chunks_.size() * kChunk) chunks_.push_back(std::make_unique<RootData[]>(kChunk));
    RootData* d = &chunks_[used_ / kChunk][used_ % kChunk];
    ++used_;
    d->ex.reset();
    return d;
  }
  void reset() { used_ = 0; }

 private:
  static constexpr std::size_t kChunk = 256;
  std::vector<std::unique_ptr<RootData[]>> chunks_;
  std::size_t used_ = 0;
};

// One half-plane with its interval data.
struct HPI {
  HP hp;
  Iv nx, ny, h, al, be;
};

class ThetaComputer {
 public:
  ThetaComputer(const Tables& t, ConnectivityStats& s) : tab_(t), st_(s) {}

  RootData* constant_zero() {
    RootData* d = persistent_.make();
    d->tab = &tab_;
    d->kind = 3;
    d->t = {0, 0};
    return d;
  }

  HPI make(const HP& p) const {
    HPI r;
    r.hp = p;
    const Point2& fi = tab_.f[p.finger];
    if (p.line < 0) {
      r.nx = ipt(p.dir);
      r.ny = ipt(0);
      r.h = ipt(p.dir * p.x0);
    } else {
      const Point2& a = tab_.vd->segment_left(p.line);
      if (p.dir > 0) {
        r.nx = -tab_.idy[p.line];
        r.ny = tab_.idx[p.line];
      } else {
        r.nx = tab_.idy[p.line];
        r.ny = -tab_.idx[p.line];
      }
      r.h = r.nx * ipt(a.x) + r.ny * ipt(a.y);
    }
    r.al = r.nx * ipt(fi.x) + r.ny * ipt(fi.y);
    r.be = r.ny * ipt(fi.x) - r.nx * ipt(fi.y);
    return r;
  }

  // Θ = {w ∈ S¹ : ∃ p with n_k·(R_w f_{i(k)} + p) <= h_k for all k}, as disjoint closed arcs in
  // increasing t order (a wrap arc first). Empty vector: Θ = ∅.
  // Θ of three finger sets (H: their half-planes, each tagged with its finger; ids[i]: an id of
  // finger i's set, equal ids meaning equal sets). within == nullptr: Θ_τ of a triple (end points
  // kept for the whole decision); otherwise the arcs of a facet inside `within` (end points valid
  // until the next facet). The Farkas combinations that involve only two fingers depend only on
  // those two sets: their intersection is cached per (finger pair, set pair) for the decision.
  std::vector<Arc> theta(const std::vector<HPI>& H, const std::array<std::uint32_t, 3>& ids,
                         const Arc* within = nullptr) {
    Arena* const arena = within ? &scratch_ : &persistent_;
    if (within) scratch_.reset();
    const int n = static_cast<int>(H.size());
    // Cross products of normals (exact sign; interval value for λ), from the line table.
    cr_.assign(n * n, Iv{});
    cs_.assign(n * n, 0);
    dt_.assign(n * n, 0);
    Tables::Cross scratch;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const Tables::Cross& x = tab_.cross(H[a].hp.line, H[b].hp.line, st_.exact_fallbacks, scratch);
        const int d = H[a].hp.dir * H[b].hp.dir;
        const Iv c = d > 0 ? x.v : -x.v;
        cr_[a * n + b] = c;
        cr_[b * n + a] = -c;
        cs_[a * n + b] = d * x.s;
        cs_[b * n + a] = -d * x.s;
        dt_[a * n + b] = d * x.dot;
        dt_[b * n + a] = d * x.dot;
      }
    for (auto& v : by_finger_) v.clear();
    for (int a = 0; a < n; ++a) by_finger_[H[a].hp.finger].push_back(a);
    // Start from the whole circle, or from the arc `within` (facets: only their part inside the
    // node's arc matters, and each arc of Θ_φ lies inside or outside it).
    pieces_.clear();
    if (!within) {
      pieces_.push_back(Piece{End{-1, nullptr}, End{1, nullptr}});
    } else if (within->wrap) {
      pieces_.push_back(Piece{End{-1, nullptr}, within->hi});
      pieces_.push_back(Piece{within->lo, End{1, nullptr}});
    } else {
      pieces_.push_back(Piece{within->lo, within->hi});
    }
    // Two-finger combinations, cached.
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const std::uint64_t key = static_cast<std::uint64_t>(i * 3 + j) | (static_cast<std::uint64_t>(ids[i]) << 4) |
                                  (static_cast<std::uint64_t>(ids[j]) << 34);
        auto it = pair_cache_.find(key);
        if (it == pair_cache_.end()) {
          std::vector<Piece> saved;
          saved.swap(pieces_);
          pieces_.assign(1, Piece{End{-1, nullptr}, End{1, nullptr}});
          arena_ = &persistent_;
          pair_pieces(H, i, j);
          it = pair_cache_.emplace(key, std::move(pieces_)).first;
          pieces_.swap(saved);
        }
        cons_ = it->second;
        if (!intersect()) return {};
      }
    // Combinations with one half-plane of each finger.
    arena_ = arena;
    for (int a : by_finger_[0])
      for (int b : by_finger_[1]) {
        const int sab = cs_[a * n + b];
        if (sab == 0) continue;
        for (int c : by_finger_[2])
          if (!triple(H, n, a, b, c, sab)) return {};
      }
    return glue();
  }

 private:
  // The combinations of fingers i and j alone (both present), intersected into pieces_.
  void pair_pieces(const std::vector<HPI>& H, int i, int j) {
    const int n = static_cast<int>(H.size());
    std::vector<int>& U = pair_idx_;
    U.clear();
    U.insert(U.end(), by_finger_[i].begin(), by_finger_[i].end());
    U.insert(U.end(), by_finger_[j].begin(), by_finger_[j].end());
    // Opposite pairs.
    for (int a : by_finger_[i])
      for (int b : by_finger_[j]) {
        if (cs_[a * n + b] != 0 || dt_[a * n + b] >= 0) continue;
        const Iv l0 = -(H[a].nx * H[b].nx + H[a].ny * H[b].ny);
        const Iv l1 = H[a].nx * H[a].nx + H[a].ny * H[a].ny;
        Recipe r;
        r.m = 2;
        r.k[0] = H[a].hp, r.k[1] = H[b].hp;
        sort_recipe(r);
        if (!add(l0 * H[a].al + l1 * H[b].al, l0 * H[a].be + l1 * H[b].be, l0 * H[a].h + l1 * H[b].h, r)) return;
      }
    // Positively spanning triples with both fingers.
    const int m = static_cast<int>(U.size());
    for (int x = 0; x < m; ++x)
      for (int y = x + 1; y < m; ++y) {
        const int a = U[x], b = U[y];
        const int sab = cs_[a * n + b];
        if (sab == 0) continue;
        for (int z = y + 1; z < m; ++z) {
          const int c = U[z];
          if (H[a].hp.finger == H[b].hp.finger && H[b].hp.finger == H[c].hp.finger) continue;
          if (!triple(H, n, a, b, c, sab)) return;
        }
      }
  }

  // The triple (a, b, c) if its normals span the plane positively; false when Θ became empty.
  bool triple(const std::vector<HPI>& H, int n, int a, int b, int c, int sab) {
    if (cs_[b * n + c] != sab || cs_[c * n + a] != sab) return true;
    Iv l0 = cr_[b * n + c], l1 = cr_[c * n + a], l2 = cr_[a * n + b];
    if (sab < 0) l0 = -l0, l1 = -l1, l2 = -l2;
    Recipe r;
    r.m = 3;
    r.k[0] = H[a].hp, r.k[1] = H[b].hp, r.k[2] = H[c].hp;
    sort_recipe(r);
    return add(l0 * H[a].al + l1 * H[b].al + l2 * H[c].al, l0 * H[a].be + l1 * H[b].be + l2 * H[c].be,
               l0 * H[a].h + l1 * H[b].h + l2 * H[c].h, r);
  }

  const Tables& tab_;
  ConnectivityStats& st_;
  std::array<std::vector<int>, 3> by_finger_;
  std::vector<int> pair_idx_;
  std::unordered_map<std::uint64_t, std::vector<Piece>> pair_cache_;
  std::vector<Iv> cr_;
  std::vector<int> cs_, dt_;
  std::vector<Piece> pieces_, tmp_, cons_;
  Arena persistent_, scratch_;
  Arena* arena_ = &persistent_;

  static void sort_recipe(Recipe& r) { std::sort(r.k.begin(), r.k.begin() + r.m); }

  RootData* root(const Recipe& r, int kind, int sigma) {
    RootData* d = arena_->make();
    d->tab = &tab_;
    d->rec = r;
    d->kind = kind;
    d->sigma = sigma;
    return d;
  }

  // Intersect the current pieces with the feasible set of A u + B v <= C on S¹. False: empty.
  bool add(const Iv& A, const Iv& B, const Iv& C, const Recipe& r) {
    ++st_.constraints;
    cons_.clear();
    // Interval classification; any unknown sign goes to the exact path.
    const Iv Q = C * C - (A * A + B * B);
    const int sC = isgn(C), sQ = isgn(Q);
    const Iv a2 = A + C;
    const int sA2 = isgn(a2), sB = isgn(B);
    int eC, eQ, eA2, eB;
    bool exact = !tab_.filter || sC == 2 || sQ == 2;
    if (!exact && sQ < 0) exact = sA2 == 2 || (sA2 == 0 && sB == 2);
    if (!exact && sQ == 0 && sC < 0) exact = sA2 == 2;
    Exact EA, EB, EC;
    if (exact) {
      tab_.exact_abc(r, EA, EB, EC);
      ++st_.exact_fallbacks;
      eC = sgn(EC);
      eQ = sgn(EC * EC - EA * EA - EB * EB);
      eA2 = sgn(EA + EC);
      eB = sgn(EB);
    } else {
      eC = sC, eQ = sQ, eA2 = sA2, eB = sB;
    }
    if (eQ >= 0 && eC >= 0) return true;  // C >= |(A, B)|: the whole circle
    if (eQ > 0) {                          // C < −|(A, B)|: nothing
      pieces_.clear();
      return false;
    }
    auto finish = [&](RootData* d) {
      if (exact) {
        exact_root(*d);
        d->t = iv_of_root(*d->ex);
      }
      return End{0, d};
    };
    if (eQ == 0) {  // tangent: the single point −(A, B)/|C|
      if (eA2 == 0) {
        cons_.push_back({End{-1, nullptr}, End{-1, nullptr}});
        cons_.push_back({End{1, nullptr}, End{1, nullptr}});
      } else {
        RootData* d = root(r, 1, 0);
        if (!exact) d->t = B / a2;
        End e = finish(d);
        cons_.push_back({e, e});
      }
      return intersect();
    }
    // A proper arc: two distinct end points.
    if (eA2 == 0) {  // one end point at θ = π
      auto d = root(r, 2, 0);
      if (!exact) d->t = (C - A) / (ipt(2) * B);
      End e = finish(d);
      if (eB > 0) {
        cons_.push_back({End{-1, nullptr}, e});
        cons_.push_back({End{1, nullptr}, End{1, nullptr}});
      } else {
        cons_.push_back({End{-1, nullptr}, End{-1, nullptr}});
        cons_.push_back({e, End{1, nullptr}});
      }
      return intersect();
    }
    Iv sq;
    if (!exact) sq = isqrt({std::max(0.0, (-Q).lo), (-Q).hi});
    auto dm = root(r, 0, -1), dp = root(r, 0, +1);
    if (!exact) {
      dm->t = (B - sq) / a2;
      dp->t = (B + sq) / a2;
    }
    End em = finish(dm), ep = finish(dp);
    if (eA2 > 0) {  // q opens upwards: t <= smaller root (σ = −1) or t >= larger root
      cons_.push_back({End{-1, nullptr}, em});
      cons_.push_back({ep, End{1, nullptr}});
    } else {  // between the roots; σ = +1 is the smaller one
      cons_.push_back({ep, em});
    }
    return intersect();
  }

  bool intersect() {
    tmp_.clear();
    std::size_t i = 0, j = 0;
    std::size_t& fb = st_.exact_fallbacks;
    while (i < pieces_.size() && j < cons_.size()) {
      const Piece& p = pieces_[i];
      const Piece& q = cons_[j];
      const End& lo = cmp(p.lo, q.lo, fb) >= 0 ? p.lo : q.lo;
      const int h = cmp(p.hi, q.hi, fb);
      const End& hi = h <= 0 ? p.hi : q.hi;
      if (cmp(lo, hi, fb) <= 0) tmp_.push_back({lo, hi});
      if (h <= 0) ++i;
      else ++j;
    }
    pieces_.swap(tmp_);
    return !pieces_.empty();
  }

  std::vector<Arc> glue() const {
    std::vector<Arc> out;
    if (pieces_.empty()) return out;
    const bool starts = pieces_.front().lo.inf == -1;
    const bool ends = pieces_.back().hi.inf == 1;
    if (pieces_.size() == 1 || !(starts && ends)) {
      for (const Piece& p : pieces_) out.push_back({p.lo, p.hi, false});
      return out;
    }
    out.push_back({pieces_.back().lo, pieces_.front().hi, true});
    for (std::size_t k = 1; k + 1 < pieces_.size(); ++k) out.push_back({pieces_[k].lo, pieces_[k].hi, false});
    return out;
  }
};

constexpr double kMaxMagnitude = 1e60;
constexpr double kMinDiagonal = 1e-30;

struct Box2 {
  double xl, xh, yl, yh;
};
// Conservative lower/upper bounds of the distances between points of two boxes.
inline double box_min_dist(const Box2& a, const Box2& b) {
  const double dx = std::max({0.0, a.xl - b.xh, b.xl - a.xh});
  const double dy = std::max({0.0, a.yl - b.yh, b.yl - a.yh});
  // hypot, not sqrt(dx² + dy²): the square overflows beyond ~1e154 and +inf would prune a
  // feasible facet (found by the review tests at coordinates 2^513). An overflow of hypot itself
  // means a true distance > DBL_MAX, which does exceed every finite finger distance.
  return std::hypot(dx, dy);
}
inline double box_max_dist(const Box2& a, const Box2& b) {
  const double dx = std::max(a.xh - b.xl, b.xh - a.xl);
  const double dy = std::max(a.yh - b.yl, b.yh - a.yl);
  return std::hypot(dx, dy);  // +inf on overflow: no pruning (conservative)
}
inline Box2 widen(Box2 b) {
  const double s = 1e-9 * (std::fabs(b.xl) + std::fabs(b.xh) + std::fabs(b.yl) + std::fabs(b.yh)) + 1e-300;
  return {b.xl - s, b.xh + s, b.yl - s, b.yh + s};
}

struct CellInfo {
  std::array<HP, 4> hp;  // x >= x_left, x <= x_right, above lower, below upper (finger unset)
  Box2 box;
  struct Wall {
    int other;
    bool other_right;
    int edge;  // index in VerticalDecomposition::edges()
    // e = t ∩ t' = {x = x0} ∩ {y >= the higher of the two lower lines at x0} ∩ {y <= the lower
    // of the two upper lines}: whether that lower / upper line is the left cell's.
    bool lower_left, upper_left;
    Box2 box;
  };
  std::vector<Wall> walls;
  std::vector<HP> box_sides;  // reversed half-planes of the sides on ∂Q
};

}  // namespace

struct ConnectivityGraph::Impl {
  const Polygon& polygon;
  ConnectivityOptions options;
  double bound = 0;  // hand size the current box allows (margin > bound)
  BoundingBox Q{};
  std::unique_ptr<VerticalDecomposition> vd;
  std::vector<CellInfo> cells;
  Tables tab;
  std::size_t builds = 0;

  Impl(const Polygon& p, const ConnectivityOptions& o) : polygon(p), options(o) {
    // The conservative double pruning and the interval filter are validated up to this scale
    // (the same limit as the two-finger structure; docs/numeric-model.md, "Magnitude ranges").
    // Beyond them the review tests found failures (wrong prunes at 2^513, an internal
    // inconsistencies at 2^-150 and 2^-545, with underflowing intermediate values): refuse clearly.
    polygon.require_magnitudes(kMaxMagnitude, kMinDiagonal, "the connectivity graph G_δ");
    if (o.hand_size_bound > 0) build(o.hand_size_bound);
  }

  void build(double D) {
    // Margin > D: a finger on ∂Q puts every finger outside bbox(P) on one side.
    double b = 1;
    while (b < D) b *= 2;
    bound = b;
    const BoundingBox& pb = polygon.bbox();
    const double margin = std::ceil(b + 0.1 * pb.diagonal() + 1);
    if (!std::isfinite(margin) || !std::isfinite(pb.xmax + margin) || !std::isfinite(pb.xmin - margin))
      throw InputError(InputErrorCode::unsupported, "connectivity graph: the hand is too large for the box construction");
    // Each side at least `margin` from bbox(P), checked exactly: beyond 2^53 the rounded sum
    // pb.xmax + margin can collapse onto P (review tests), so step outwards until it holds.
    const Exact m(margin);
    auto outward = [&](double edge, double dir) {
      double side = dir > 0 ? std::ceil(edge + margin) : std::floor(edge - margin);
      // Steps of at least 1 keep the sides integers (as the rest of the module assumes).
      while (dir * (Exact(side) - Exact(edge)) < m)
        side += dir * std::max(1.0, std::nextafter(std::fabs(side), HUGE_VAL) - std::fabs(side));
      if (!std::isfinite(side))
        throw InputError(InputErrorCode::unsupported, "connectivity graph: the hand is too large for the box construction");
      return side;
    };
    Q = {outward(pb.xmin, -1), outward(pb.ymin, -1), outward(pb.xmax, +1), outward(pb.ymax, +1)};
    vd = std::make_unique<VerticalDecomposition>(VerticalDecomposition::build(polygon, Q));
    ++builds;
    const int n = static_cast<int>(polygon.size());
    const int nseg = n + 2;
    tab.vd = vd.get();
    tab.filter = options.interval_filter;
    tab.sdx.resize(nseg), tab.sdy.resize(nseg), tab.idx.resize(nseg), tab.idy.resize(nseg);
    for (int s = 0; s < nseg; ++s) {
      const Point2 &a = vd->segment_left(s), &c = vd->segment_right(s);
      tab.sdx[s] = Exact(c.x) - Exact(a.x);
      tab.sdy[s] = Exact(c.y) - Exact(a.y);
      tab.idx[s] = ipt(c.x) - ipt(a.x);
      tab.idy[s] = ipt(c.y) - ipt(a.y);
    }
    tab.L = static_cast<std::size_t>(nseg) + 1;
    tab.X.assign(tab.L <= Tables::kDenseLines ? tab.L * tab.L : 0, Tables::Cross{});
    const auto& V = vd->vertices();
    const auto& C = vd->cells();
    if (C.size() >= (std::size_t{1} << 21))
      throw InputError(InputErrorCode::unsupported, "connectivity graph: more than 2^21 trapezoids");
    cells.assign(C.size(), {});
    for (std::size_t i = 0; i < C.size(); ++i) {
      const VdCell& c = C[i];
      CellInfo& ci = cells[i];
      ci.hp[0] = {0, -1, -1, c.x_left};
      ci.hp[1] = {0, -1, 1, c.x_right};
      ci.hp[2] = {0, c.lower, -1, 0};
      ci.hp[3] = {0, c.upper, 1, 0};
      Box2 bx{c.x_left, c.x_right, INFINITY, -INFINITY};
      for (int v : c.boundary) bx.yl = std::min(bx.yl, V[v].approx.y), bx.yh = std::max(bx.yh, V[v].approx.y);
      ci.box = widen(bx);
      if (c.x_left == Q.xmin) ci.box_sides.push_back({0, -1, 1, Q.xmin});
      if (c.x_right == Q.xmax) ci.box_sides.push_back({0, -1, -1, Q.xmax});
      if (c.lower == n) ci.box_sides.push_back({0, n, 1, 0});
      if (c.upper == n + 1) ci.box_sides.push_back({0, n + 1, -1, 0});
    }
    for (std::size_t ei = 0; ei < vd->edges().size(); ++ei) {
      const VdEdge& e = vd->edges()[ei];
      if (e.cell_b < 0) continue;
      const VdVertex &u = V[e.u], &w = V[e.v];
      if (u.x != w.x) throw std::logic_error("connectivity graph: an interior edge is not a wall");
      const Box2 eb = widen({u.x, u.x, std::min(u.approx.y, w.approx.y), std::max(u.approx.y, w.approx.y)});
      const bool b_right = C[e.cell_b].x_left == u.x;
      const VdCell& L = C[b_right ? e.cell_a : e.cell_b];
      const VdCell& R = C[b_right ? e.cell_b : e.cell_a];
      const Exact x0(u.x);
      const bool lower_left = vd->segment_y(L.lower, x0) >= vd->segment_y(R.lower, x0);
      const bool upper_left = vd->segment_y(L.upper, x0) <= vd->segment_y(R.upper, x0);
      cells[e.cell_a].walls.push_back({e.cell_b, b_right, static_cast<int>(ei), lower_left, upper_left, eb});
      cells[e.cell_b].walls.push_back({e.cell_a, !b_right, static_cast<int>(ei), lower_left, upper_left, eb});
    }
  }

  ConnectivityDecision decide(const Point2& a, const Point2& b, const Point2& c);
};

namespace {
inline std::uint64_t tkey(const std::array<int, 3>& t) {
  return static_cast<std::uint64_t>(t[0]) | (static_cast<std::uint64_t>(t[1]) << 21) |
         (static_cast<std::uint64_t>(t[2]) << 42);
}
}  // namespace

ConnectivityDecision ConnectivityGraph::Impl::decide(const Point2& a, const Point2& b, const Point2& c) {
  const auto t0 = std::chrono::steady_clock::now();
  ConnectivityDecision out;
  ConnectivityStats& st = out.stats;
  auto finish = [&](bool caging, std::string why) {
    out.caging = caging;
    out.reason = std::move(why);
    st.cells = cells.size();
    st.box_builds = builds;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const std::array<Point2, 3> f{a, b, c};
  for (const Point2& p : f) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw InputError(InputErrorCode::bad_finger, "a finger has a non-finite coordinate");
    if (polygon.locate(p) < 0) throw InputError(InputErrorCode::bad_finger, "a finger lies in the interior of the polygon");
  }
  // Hand size D (an upper bound in double; only "margin > D" matters).
  double D = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) D = std::max(D, std::hypot(f[i].x - f[j].x, f[i].y - f[j].y));
  D = D * (1 + 1e-9) + 1e-300;
  if (!std::isfinite(D)) throw InputError(InputErrorCode::unsupported, "connectivity graph: the hand is too large for double bounds");
  if (!vd || D >= bound) build(std::max(D, 2 * bound));
  // A finger outside the box or on it: every finger is then beyond bbox(P) on one side
  // (margin > D), and translating the hand away escapes (Lemma 1 of docs/three-finger.md).
  for (const Point2& p : f)
    if (!(p.x > Q.xmin && p.x < Q.xmax && p.y > Q.ymin && p.y < Q.ymax))
      return finish(false, "a finger is farther than the hand size from P (translation escapes)");

  tab.f = f;
  tab.cmp_memo.clear();
  ThetaComputer tc(tab, st);
  double fd[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) fd[i][j] = std::hypot(f[i].x - f[j].x, f[i].y - f[j].y);
  // Conservative necessary condition: finger sets in boxes X_i must allow |f_i f_j|. The boxes are
  // widened (1e-9 relative) and the slack covers the rounding of the double distances (relative
  // to d, and absolute to the finger coordinates' magnitude), so nothing feasible is pruned.
  double fmag = 0;
  for (const Point2& p : f) fmag = std::max({fmag, std::fabs(p.x), std::fabs(p.y)});
  const double tol = 1e-9 * fmag + 1e-300;
  auto feasible = [&](const std::array<const Box2*, 3>& X) {
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double d = fd[i][j];
        if (box_min_dist(*X[i], *X[j]) > d * (1 + 1e-9) + tol) return false;
        if (box_max_dist(*X[i], *X[j]) < d * (1 - 1e-9) - tol) return false;
      }
    return true;
  };
  // Interval data of the four half-planes of each (finger, cell), computed once per decision.
  std::array<std::vector<std::array<HPI, 4>>, 3> hpi;
  std::array<std::vector<char>, 3> hpi_done;
  for (int i = 0; i < 3; ++i) {
    hpi[i].resize(cells.size());
    hpi_done[i].assign(cells.size(), 0);
  }
  auto cell_hpi = [&](int cell, int finger) -> const std::array<HPI, 4>& {
    if (!hpi_done[finger][cell]) {
      for (int k = 0; k < 4; ++k) {
        HP h = cells[cell].hp[k];
        h.finger = finger;
        hpi[finger][cell][k] = tc.make(h);
      }
      hpi_done[finger][cell] = 1;
    }
    return hpi[finger][cell];
  };
  auto cell_hps = [&](int cell, int finger, std::vector<HPI>& H) {
    for (const HPI& h : cell_hpi(cell, finger)) H.push_back(h);
  };
  struct Entry {
    std::vector<Arc> arcs;
    std::vector<char> seen;
  };
  std::unordered_map<std::uint64_t, Entry> cache;
  std::vector<HPI> H;
  auto theta_of = [&](const std::array<int, 3>& t) -> Entry& {
    auto [it, inserted] = cache.try_emplace(tkey(t));
    if (inserted) {
      ++st.triples_evaluated;
      H.clear();
      for (int i = 0; i < 3; ++i) cell_hps(t[i], i, H);
      it->second.arcs = tc.theta(H, {static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                                      static_cast<std::uint32_t>(t[2])});
      it->second.seen.assign(it->second.arcs.size(), 0);
    }
    return it->second;
  };
  auto arc_of = [&](const Entry& e, const End& x) {
    for (std::size_t k = 0; k < e.arcs.size(); ++k)
      if (arc_contains(e.arcs[k], x, st.exact_fallbacks)) return static_cast<int>(k);
    return -1;
  };

  std::array<int, 3> start{};
  for (int i = 0; i < 3; ++i) {
    start[i] = vd->locate(f[i]);
    if (start[i] < 0) throw std::logic_error("connectivity graph: a finger was not located");
  }
  Entry& e0 = theta_of(start);
  RootData* zero = tc.constant_zero();
  const int arc0 = arc_of(e0, End{0, zero});
  if (arc0 < 0) throw std::logic_error("connectivity graph: the start orientation is not in its Θ_τ");

  struct QItem {
    double prio;
    std::size_t order;
    std::array<int, 3> t;
    int arc;
    bool operator<(const QItem& o) const { return prio != o.prio ? prio > o.prio : order > o.order; }
  };
  auto prio_of = [&](const std::array<int, 3>& t, std::size_t order) {
    if (!options.best_first) return static_cast<double>(order);
    double p = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const Box2& x = cells[t[i]].box;
      p = std::min({p, x.xl - Q.xmin, Q.xmax - x.xh, x.yl - Q.ymin, Q.ymax - x.yh});
    }
    return p;
  };
  std::priority_queue<QItem> queue;
  std::size_t order = 0;
  e0.seen[arc0] = 1;
  queue.push({prio_of(start, order), order, start, arc0});
  ++order;
  std::vector<HPI> HF;
  while (!queue.empty()) {
    const QItem it = queue.top();
    queue.pop();
    ++st.nodes_visited;
    const std::array<int, 3> t = it.t;
    // Copy the arc: the cache may rehash while neighbours are evaluated.
    const Arc I = cache.at(tkey(t)).arcs[it.arc];
    for (int i = 0; i < 3; ++i) {
      const CellInfo& ci = cells[t[i]];
      // Targets: finger i on a side of Q.
      for (std::size_t k = 0; k < ci.box_sides.size(); ++k) {
        HP side = ci.box_sides[k];
        std::array<const Box2*, 3> X{&cells[t[0]].box, &cells[t[1]].box, &cells[t[2]].box};
        if (!feasible(X)) {
          ++st.facets_pruned;
          continue;
        }
        ++st.facets_tested;
        HF.clear();
        for (int j = 0; j < 3; ++j) cell_hps(t[j], j, HF);
        side.finger = i;
        HF.push_back(tc.make(side));
        std::array<std::uint32_t, 3> ids{static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                                         static_cast<std::uint32_t>(t[2])};
        ids[i] = static_cast<std::uint32_t>(cells.size() + vd->edges().size() + 4 * t[i] + k);
        if (!tc.theta(HF, ids, &I).empty())
          return finish(false, "a node of G_δ reaches the box boundary (" + std::to_string(st.nodes_visited) +
                                     " nodes visited)");
      }
      // Neighbours across the walls of t_i.
      for (const CellInfo::Wall& w : ci.walls) {
        std::array<const Box2*, 3> X{&cells[t[0]].box, &cells[t[1]].box, &cells[t[2]].box};
        X[i] = &w.box;
        if (!feasible(X)) {
          ++st.facets_pruned;
          continue;
        }
        std::array<int, 3> t2 = t;
        t2[i] = w.other;
        // Nothing new behind this facet when every arc of τ' is already queued or visited.
        if (auto c2 = cache.find(tkey(t2)); c2 != cache.end() &&
            std::all_of(c2->second.seen.begin(), c2->second.seen.end(), [](char v) { return v != 0; })) {
          ++st.facets_skipped;
          continue;
        }
        ++st.facets_tested;
        HF.clear();
        // e = t_i ∩ t_i' = the wall line x = x0 between the higher lower line and the lower upper line.
        const int left = w.other_right ? t[i] : w.other, right = w.other_right ? w.other : t[i];
        const std::array<HPI, 4>& hl = cell_hpi(left, i);
        const std::array<HPI, 4>& hr = cell_hpi(right, i);
        HF.push_back(hl[1]);
        HF.push_back(hr[0]);
        HF.push_back(w.lower_left ? hl[2] : hr[2]);
        HF.push_back(w.upper_left ? hl[3] : hr[3]);
        for (int j = 0; j < 3; ++j)
          if (j != i) cell_hps(t[j], j, HF);
        // Θ_φ ∩ I: exactly the arcs of Θ_φ inside I (each lies inside or outside I).
        std::array<std::uint32_t, 3> ids{static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                                         static_cast<std::uint32_t>(t[2])};
        ids[i] = static_cast<std::uint32_t>(cells.size() + w.edge);
        const std::vector<Arc> phi = tc.theta(HF, ids, &I);
        for (const Arc& J : phi) {
          const End rep = representative(J);
          Entry& e2 = theta_of(t2);
          const int k = arc_of(e2, rep);
          if (k < 0) throw std::logic_error("connectivity graph: a facet arc lies in no arc of its triple");
          if (e2.seen[k]) continue;
          e2.seen[k] = 1;
          queue.push({prio_of(t2, order), order, t2, k});
          ++order;
        }
      }
    }
  }
  return finish(true, "the component of G_δ is bounded (" + std::to_string(st.nodes_visited) + " nodes)");
}

ConnectivityGraph::ConnectivityGraph(const Polygon& polygon, const ConnectivityOptions& options)
    : impl_(std::make_unique<Impl>(polygon, options)) {}
ConnectivityGraph::~ConnectivityGraph() = default;
ConnectivityGraph::ConnectivityGraph(ConnectivityGraph&&) noexcept = default;
ConnectivityGraph& ConnectivityGraph::operator=(ConnectivityGraph&&) noexcept = default;

ConnectivityDecision ConnectivityGraph::decide(const Point2& a, const Point2& b, const Point2& c) const {
  for (const Point2* f : {&a, &b, &c})
    if (std::fabs(f->x) > kMaxMagnitude || std::fabs(f->y) > kMaxMagnitude)
      throw InputError(InputErrorCode::unsupported,
                       "the connectivity graph G_δ supports finger coordinates up to 1e60 in magnitude");
  return impl_->decide(a, b, c);
}

}  // namespace cagekit::three_finger
