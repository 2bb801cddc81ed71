// SPDX-License-Identifier: GPL-3.0-or-later
// Two point-finger caging: squeezing and stretching sweeps over the product of the vertical
// decomposition of F_0 ∩ Q with itself (thesis sections 3.2-3.3). The correctness argument
// (convex sublevel sets per cell pair; superlevel sets retract onto the 1-skeleton; the box
// projection) is written out in docs/two-finger.md.
#include "cagekit/two_finger/caging.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <type_traits>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <tuple>
#include <stdexcept>
#include <cstdlib>
#include <memory>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/predicates.hpp"
#include "cagekit/geometry/vertical_decomposition.hpp"
#include "cagekit/two_finger/extremal_grasps.hpp"
#include "../geometry/expansion.hpp"

namespace cagekit::two_finger {

const char* to_string(CageKind k) {
  switch (k) {
    case CageKind::none: return "none";
    case CageKind::squeezing: return "squeezing";
    case CageKind::stretching: return "stretching";
    case CageKind::both: return "both";
  }
  return "none";
}

const char* to_string(BuildPath p) {
  switch (p) {
    case BuildPath::full: return "full";
    case BuildPath::squeezing_only: return "squeezing-only";
    case BuildPath::stretching_only: return "stretching-only";
    case BuildPath::no_extremal_grasp: return "no-extremal-grasp";
    case BuildPath::convex: return "convex";
  }
  return "full";
}

namespace {

constexpr double kEps = 1.1102230246251565e-16;  // 2^-53

template <class T>
struct P2 {
  T x, y;
};

template <class T>
T dist2_pp(const P2<T>& a, const P2<T>& b) {
  const T dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

template <class T>
T dist2_ps(const P2<T>& p, const P2<T>& a, const P2<T>& b) {
  const T abx = b.x - a.x, aby = b.y - a.y, apx = p.x - a.x, apy = p.y - a.y;
  const T len2 = abx * abx + aby * aby;
  const T t = abx * apx + aby * apy;
  if (len2 == 0 || t <= 0) return apx * apx + apy * apy;
  if (t >= len2) return dist2_pp(p, b);
  const T cr = abx * apy - aby * apx;
  return cr * cr / len2;
}

/// A point-segment distance between vertices of the complex: vertex p to segment [a, b]
/// (a <= b; a == b is the point-point distance). Identical witnesses have identical exact
/// values, which lets the sort skip exact arithmetic on exact ties of the same feature pair.
struct Witness {
  int p = -1, a = -1, b = -1;
  friend bool operator==(const Witness& x, const Witness& y) { return x.p == y.p && x.a == y.a && x.b == y.b; }
  friend bool operator<(const Witness& x, const Witness& y) {
    return x.p != y.p ? x.p < y.p : x.a != y.a ? x.a < y.a : x.b < y.b;
  }
};

/// A double squared distance with the candidate attaining it. `sure`: every other candidate
/// is more than 2*err larger, so the witness attains the exact minimum too.
struct WDist {
  double w = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
  Witness wit;
  bool sure = true;
};

/// Allocator for the O(n^2) arrays of the build: blocks of 64 MB and more are aligned to 2 MB
/// and marked for transparent huge pages (Linux; the sweeps access them at random, and with
/// 4 KB pages nearly every access also misses the TLB at n ~ 5000). Smaller blocks and other
/// systems: the default allocator.
template <class T>
struct BigAllocator {
  using value_type = T;
  static constexpr std::size_t kBig = std::size_t{64} << 20, kAlign = std::size_t{2} << 20;
  BigAllocator() = default;
  template <class U>
  BigAllocator(const BigAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
#ifdef __linux__
    if (bytes >= kBig) {
      void* p = std::aligned_alloc(kAlign, (bytes + kAlign - 1) / kAlign * kAlign);
      if (!p) throw std::bad_alloc();
      madvise(p, bytes, MADV_HUGEPAGE);  // advisory: ignored where not available
      return static_cast<T*>(p);
    }
#endif
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) {
#ifdef __linux__
    if (n * sizeof(T) >= kBig) {
      std::free(p);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }
  template <class U>
  bool operator==(const BigAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const BigAllocator<U>&) const { return false; }
};
template <class T>
using BigVector = std::vector<T, BigAllocator<T>>;

/// Union-find over nodes with circular member lists and a "target" flag per root (Kruskal
/// sweep; the "maximal report" of section 3.3 assigns a level to all members of a component
/// when it first joins the target). All per-node fields in one 16-byte record: the sweeps
/// touch nodes in the (random) order of their weights, and one cache line per node visit
/// instead of one per field is what the n ~ 5000 build needs (docs/performance.md). Union by
/// rank (which root survives does not change any level: a component's levels are assigned to
/// all its members at once).
struct Sweep {
  struct Node {
    std::uint32_t parent, next, level;
    std::uint8_t rank, target, active, pad;
  };
  BigVector<Node> node;
  static constexpr std::uint32_t kNoLevel = 0xffffffffu;

  explicit Sweep(std::size_t n) : node(n) {
    for (std::size_t k = 0; k < n; ++k)
      node[k] = {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k), kNoLevel, 0, 0, 0, 0};
  }
  std::uint32_t find(std::uint32_t x) {
    while (node[x].parent != x) {
      node[x].parent = node[node[x].parent].parent;
      x = node[x].parent;
    }
    return x;
  }
  void assign(std::uint32_t root, std::uint32_t lev) {
    std::uint32_t x = root;
    do {
      node[x].level = lev;
      x = node[x].next;
    } while (x != root);
  }
  /// Make the component of u a target at level lev (assigning it to the members).
  void make_target(std::uint32_t u, std::uint32_t lev) {
    const std::uint32_t r = find(u);
    if (node[r].target) return;
    assign(r, lev);
    node[r].target = 1;
  }
  /// Join u and v at level lev. Returns true when a non-target component joined the target.
  bool unite(std::uint32_t u, std::uint32_t v, std::uint32_t lev) {
    std::uint32_t ru = find(u), rv = find(v);
    if (ru == rv) return false;
    bool reported = false;
    if (node[ru].target != node[rv].target) {
      assign(node[ru].target ? rv : ru, lev);
      reported = true;
    }
    if (node[ru].rank < node[rv].rank) std::swap(ru, rv);
    node[rv].parent = ru;
    if (node[ru].rank == node[rv].rank) ++node[ru].rank;
    std::swap(node[ru].next, node[rv].next);
    node[ru].target = node[ru].target | node[rv].target;
    return reported;
  }
  /// The levels, node by node (the kept part of the structure).
  std::vector<std::uint32_t> levels() const {
    std::vector<std::uint32_t> out(node.size());
    for (std::size_t k = 0; k < node.size(); ++k) out[k] = node[k].level;
    return out;
  }
};

inline std::size_t pair_index(std::uint32_t i, std::uint32_t j) {
  if (i > j) std::swap(i, j);
  return static_cast<std::size_t>(j) * (j + 1) / 2 + i;
}

inline std::pair<std::uint32_t, std::uint32_t> pair_of(std::size_t k) {
  std::size_t j = static_cast<std::size_t>((std::sqrt(8.0 * static_cast<double>(k) + 1.0) - 1.0) / 2.0);
  while (j * (j + 1) / 2 > k) --j;
  while ((j + 1) * (j + 2) / 2 <= k) ++j;
  return {static_cast<std::uint32_t>(k - j * (j + 1) / 2), static_cast<std::uint32_t>(j)};
}

struct Event {
  double w;           // approximate squared distance
  std::uint64_t ref;  // what it is (recomputable exactly)
};

/// |u - v| for doubles u, v as the pair (s, e) with s = fl(|u - v|) and e = |u - v| - s exactly
/// (TwoSum, error-free under round-to-nearest). s is the rounding of the exact value, so equal
/// exact values give equal pairs, and lexicographic order on (s, e) is the exact order of
/// |u - v| (rounding is monotone; e breaks ties of s).
inline std::pair<double, double> abs_diff_exact(double u, double v) {
  if (u < v) std::swap(u, v);
  const double s = u - v, bb = s - u;
  return {s, (u - (s - bb)) + (-v - bb)};
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct CagingQuery::Impl {
  Polygon polygon;
  BoundingBox box;
  VerticalDecomposition vd;
  bool fast_path = false;
  bool sq_skip = false, st_skip = false;  // sweeps proven empty by the chapter 4 scan
  bool filtered_ties = true;
  bool st_explore = true;  // output-sensitive stretching sweep (TwoFingerOptions::stretching_exploration)
  BuildStats stats;
  double err = 0;  // absolute error bound of every double squared distance below (see docs)

  // Squeezing: nodes = unordered cell pairs; levels = events (ref: interior edge index * C + cell).
  std::vector<int> interior_edges;  // edge ids with two cells (vertical walls)
  std::vector<std::uint32_t> sq_level;
  std::vector<Event> sq_levels;     // sq_levels[0] is the zero level

  // Stretching: nodes = unordered vertex pairs; levels: node activations (ref = node index) or
  // dip edges (ref = kDip | edge * V + q).
  static constexpr std::uint64_t kDip = 1ull << 63;
  std::vector<std::uint32_t> st_level;
  // Level of a node never reached by the exploration: its component contains a target at its
  // own weight (critical minimum distance >= |pq|: not stretching caging at any query).
  static constexpr std::uint32_t kOwnLevel = 0xfffffffeu;
  // Stretching node of the vertex pair {p, q}: pair_index of their ranks in a Hilbert order
  // of the vertices, so that a vertex pair and its neighbours along edges of the complex (one
  // finger moves to an adjacent vertex) are mostly close in memory; st_pair inverts it
  // (vertex ids, smaller first).
  std::vector<std::uint32_t> st_rank, st_vertex;
  std::size_t st_node(int p, int q) const {
    return pair_index(st_rank[static_cast<std::size_t>(p)], st_rank[static_cast<std::size_t>(q)]);
  }
  std::pair<int, int> st_pair(std::uint64_t node) const {
    const auto [i, j] = pair_of(node);
    const int p = static_cast<int>(st_vertex[i]), q = static_cast<int>(st_vertex[j]);
    return {std::min(p, q), std::max(p, q)};
  }
  std::vector<Event> st_levels;

  Impl(const Polygon& p) : polygon(p) {}

  // ---- weights with witnesses, and their exact values ------------------------------------
  std::vector<P2<double>> D;  // vertex coordinates, nearest doubles
  std::vector<P2<Exact>> X;   // vertex coordinates, exact
  P2<Exact> xv(int v) const { return X[v]; }
  P2<double> dv(int v) const { return D[v]; }

  // Candidate "vertex p to segment [a,b]". When the double projection test proves that the
  // nearest point is an endpoint, the witness is the canonical point pair, so that the same
  // vertex pair found through different candidates is recognized as one value.
  double dot_err = 0;  // absolute error bound of the double dot products (docs)
  void add_candidate(WDist& m, int p, int a, int b) const {
    if (a > b) std::swap(a, b);
    const P2<double>& P = D[p];
    const P2<double>& A = D[a];
    const P2<double>& B = D[b];
    const double abx = B.x - A.x, aby = B.y - A.y, apx = P.x - A.x, apy = P.y - A.y;
    const double len2 = abx * abx + aby * aby;
    const double t = abx * apx + aby * apy;
    // Which feature is nearest: decided by the double dot product when its error bound
    // allows, else exactly. The witness is then the true nearest feature pair.
    int branch;  // 0: endpoint a, 1: endpoint b, 2: interior
    if (a == b || t < -dot_err) branch = 0;
    else if (t > len2 + dot_err) branch = 1;
    else if (t > dot_err && t < len2 - dot_err) branch = 2;
    else branch = exact_branch(p, a, b);
    Witness w;
    double d;
    if (branch <= 1) {
      const int q = branch == 0 ? a : b;
      const P2<double>& Q = D[q];
      if (yrank[p] == yrank[q]) {
        // Same ordinate: the horizontal gap (the same value also arises from walls).
        w = {-2, std::min(xrep[p], xrep[q]), std::max(xrep[p], xrep[q])};
        d = (P.x - Q.x) * (P.x - Q.x);
      } else {
        w = {std::min(p, q), std::max(p, q), std::max(p, q)};
        const double qx = P.x - Q.x, qy = P.y - Q.y;
        d = qx * qx + qy * qy;
      }
    } else if (A.x == B.x) {
      // Vertical segment, foot of the perpendicular inside: the distance is the horizontal
      // gap between two abscissae (parallel walls give many equal candidates).
      const int xa = xrep[p], xb = xrep[a];
      w = {-2, std::min(xa, xb), std::max(xa, xb)};
      d = (P.x - A.x) * (P.x - A.x);
    } else {
      w = {p, a, b};
      d = dist2_ps(P, A, B);
    }
    if (w == m.wit) return;
    if (d < m.w) {
      m.second = m.w;
      m.w = d;
      m.wit = w;
    } else if (d < m.second) {
      m.second = d;
    }
  }
  void finish(WDist& m) const { m.sure = m.second - m.w > 2 * err; }
  std::vector<int> xrep;  // per vertex: the smallest vertex id with the same abscissa
  std::vector<int> yrank;  // per vertex: rank of its exact ordinate (equal ordinates, equal rank)

  // Exact nearest feature of segment [a, b] (a != b) to p: 0 endpoint a, 1 endpoint b,
  // 2 interior; with te = (b-a).(p-a), le = |b-a|^2: te <= 0 -> 0, te >= le -> 1, else 2.
  // Abscissae are doubles (exact) and ordinates are ranked exactly once, so vertical and
  // horizontal segments -- walls, box sides, and nearly all near-degenerate cases -- need no
  // rational arithmetic: there te = (yb-ya)(yp-ya) and te >= le iff (yb-ya)(yp-yb) >= 0
  // (resp. with abscissae).
  int exact_branch(int p, int a, int b) const {
    auto sg = [](auto u, auto v) { return (u > v) - (u < v); };
    int s_ab, s_ap, s_bp;
    if (filtered_ties && D[a].x == D[b].x) {
      s_ab = sg(yrank[b], yrank[a]), s_ap = sg(yrank[p], yrank[a]), s_bp = sg(yrank[p], yrank[b]);
    } else if (filtered_ties && yrank[a] == yrank[b]) {
      s_ab = sg(D[b].x, D[a].x), s_ap = sg(D[p].x, D[a].x), s_bp = sg(D[p].x, D[b].x);
    } else {
      const P2<Exact>& Pe = X[p];
      const P2<Exact>& Ae = X[a];
      const P2<Exact>& Be = X[b];
      const Exact ex = Be.x - Ae.x, ey = Be.y - Ae.y;
      const Exact te = ex * (Pe.x - Ae.x) + ey * (Pe.y - Ae.y);
      const Exact le = ex * ex + ey * ey;
      return sgn(te) <= 0 ? 0 : te >= le ? 1 : 2;
    }
    if (s_ab * s_ap <= 0) return 0;
    return s_ab * s_bp >= 0 ? 1 : 2;
  }
  std::vector<std::uint8_t> y_is_double;  // per vertex: the exact ordinate is its double
  /// When the exact value of w is (u - v)^2 for two doubles u, v -- a horizontal gap between
  /// two abscissae, or two vertices on one vertical line with double ordinates -- its exact
  /// sort key |u - v| as an error-free pair (no rational arithmetic needed).
  bool diff_key(const Witness& w, std::pair<double, double>& key) const {
    if (w.p == -2) {
      key = abs_diff_exact(D[w.a].x, D[w.b].x);
      return true;
    }
    if (w.a == w.b && D[w.p].x == D[w.a].x && y_is_double[w.p] && y_is_double[w.a]) {
      key = abs_diff_exact(D[w.p].y, D[w.a].y);
      return true;
    }
    return false;
  }
  // Scaled integer coordinates: every double coordinate is an integer multiple of 2^emin
  // (frexp mantissa times a power of two), XI = x / 2^emin exactly; YI likewise for vertices
  // whose ordinate is a double. Squared distances then scale by 2^(-2 emin).
  int emin = 0;
  std::vector<mpz_class> XI, YI;
  void init_scaled() {
    auto low_exp = [](double v, int& out) {
      if (v == 0) return;
      int ex = 0;
      const double m = std::frexp(v, &ex);
      const long long M = static_cast<long long>(std::ldexp(m, 53));
      out = std::min(out, ex - 53 + __builtin_ctzll(static_cast<unsigned long long>(M < 0 ? -M : M)));
    };
    int e = std::numeric_limits<int>::max();
    for (std::size_t v = 0; v < D.size(); ++v) {
      low_exp(D[v].x, e);
      if (y_is_double[v]) low_exp(D[v].y, e);
    }
    emin = e == std::numeric_limits<int>::max() ? 0 : e;
    auto scaled = [&](double v) {
      if (v == 0) return mpz_class(0);
      int ex = 0;
      const double m = std::frexp(v, &ex);
      long long M = static_cast<long long>(std::ldexp(m, 53));
      const int tz = __builtin_ctzll(static_cast<unsigned long long>(M < 0 ? -M : M));
      M /= (1LL << tz);  // exact: M is an odd multiple of 2^tz
      mpz_class z(static_cast<long>(M));
      mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(ex - 53 + tz - emin));  // >= 0 by emin
      return z;
    };
    XI.resize(D.size());
    YI.resize(D.size());
    for (std::size_t v = 0; v < D.size(); ++v) {
      XI[v] = scaled(D[v].x);
      if (y_is_double[v]) YI[v] = scaled(D[v].y);
    }
  }
  mutable mpz_class t_ax, t_ay, t_px, t_py, t_cr, t_m1, t_m2;  // scratch (the build is single-threaded)
  /// The exact value of w times 2^(-2 emin) as num/den (den > 0), when all coordinates
  /// involved are doubles; false otherwise.
  bool int_value(const Witness& w, mpz_class& num, mpz_class& den) const {
    if (w.p == -2) {
      mpz_sub(t_ax.get_mpz_t(), XI[w.a].get_mpz_t(), XI[w.b].get_mpz_t());
      mpz_mul(num.get_mpz_t(), t_ax.get_mpz_t(), t_ax.get_mpz_t());
      den = 1;
      return true;
    }
    if (!y_is_double[w.p] || !y_is_double[w.a] || !y_is_double[w.b]) return false;
    if (w.a == w.b) {
      mpz_sub(t_ax.get_mpz_t(), XI[w.p].get_mpz_t(), XI[w.a].get_mpz_t());
      mpz_sub(t_ay.get_mpz_t(), YI[w.p].get_mpz_t(), YI[w.a].get_mpz_t());
      mpz_mul(num.get_mpz_t(), t_ax.get_mpz_t(), t_ax.get_mpz_t());
      mpz_addmul(num.get_mpz_t(), t_ay.get_mpz_t(), t_ay.get_mpz_t());
      den = 1;
      return true;
    }
    // Interior witness: cross(b - a, p - a)^2 / |b - a|^2.
    mpz_sub(t_ax.get_mpz_t(), XI[w.b].get_mpz_t(), XI[w.a].get_mpz_t());
    mpz_sub(t_ay.get_mpz_t(), YI[w.b].get_mpz_t(), YI[w.a].get_mpz_t());
    mpz_sub(t_px.get_mpz_t(), XI[w.p].get_mpz_t(), XI[w.a].get_mpz_t());
    mpz_sub(t_py.get_mpz_t(), YI[w.p].get_mpz_t(), YI[w.a].get_mpz_t());
    mpz_mul(t_cr.get_mpz_t(), t_ax.get_mpz_t(), t_py.get_mpz_t());
    mpz_submul(t_cr.get_mpz_t(), t_ay.get_mpz_t(), t_px.get_mpz_t());
    mpz_mul(num.get_mpz_t(), t_cr.get_mpz_t(), t_cr.get_mpz_t());
    mpz_mul(den.get_mpz_t(), t_ax.get_mpz_t(), t_ax.get_mpz_t());
    mpz_addmul(den.get_mpz_t(), t_ay.get_mpz_t(), t_ay.get_mpz_t());
    return true;
  }
  /// x * 2^(-2 emin) as num/den.
  void scale_rational(const Exact& x, mpz_class& num, mpz_class& den) const {
    num = x.get_num();
    den = x.get_den();
    if (emin <= 0) mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), static_cast<mp_bitcnt_t>(-2 * emin));
    else mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(2 * emin));
  }
  int frac_cmp(const mpz_class& n1, const mpz_class& d1, const mpz_class& n2, const mpz_class& d2) const {
    if (d1 == 1 && d2 == 1) return mpz_cmp(n1.get_mpz_t(), n2.get_mpz_t());
    mpz_mul(t_m1.get_mpz_t(), n1.get_mpz_t(), d2.get_mpz_t());
    mpz_mul(t_m2.get_mpz_t(), n2.get_mpz_t(), d1.get_mpz_t());
    return mpz_cmp(t_m1.get_mpz_t(), t_m2.get_mpz_t());
  }
  std::vector<mpz_class> fnum, fden;  // per-run buffers of sort_events
  Exact exact_ps(const Witness& w) const {
    if (w.p == -2) {
      const Exact g = X[w.a].x - X[w.b].x;
      return g * g;
    }
    return dist2_ps(X[w.p], X[w.a], X[w.b]);
  }

  // Candidates of dist(wall edge e, cell t) and dist(cell i, cell j): disjoint convex sets,
  // so the distance is attained at a vertex of one of them against a side of the other.
  template <class F>
  void sq_event_candidates(std::size_t ie, std::size_t t, const F& f) const {
    const VdEdge& e = vd.edges()[interior_edges[ie]];
    const int* c = vd.cells()[t].corner;
    for (int i = 0; i < 4; ++i) {
      f(e.u, c[i], c[(i + 1) % 4]);
      f(e.v, c[i], c[(i + 1) % 4]);
      f(c[i], e.u, e.v);
    }
  }
  template <class F>
  void cell_pair_candidates(std::size_t i, std::size_t j, const F& f) const {
    const int* ci = vd.cells()[i].corner;
    const int* cj = vd.cells()[j].corner;
    for (int k = 0; k < 4; ++k)
      for (int l = 0; l < 4; ++l) {
        f(ci[k], cj[l], cj[(l + 1) % 4]);
        f(cj[k], ci[l], ci[(l + 1) % 4]);
      }
  }
  template <class G>
  WDist witnessed(const G& gen) const {
    WDist m;
    gen([&](int p, int a, int b) { add_candidate(m, p, a, b); });
    finish(m);
    return m;
  }
  template <class G>
  Exact exact_min(const G& gen) const {
    Exact best;
    bool have = false;
    gen([&](int p, int a, int b) {
      const Exact d = dist2_ps(X[p], X[std::min(a, b)], X[std::max(a, b)]);
      if (!have || d < best) {
        best = d;
        have = true;
      }
    });
    return best;
  }
  WDist sq_wdist(std::uint64_t ref) const {
    const std::size_t C = vd.cells().size();
    return witnessed([&](const auto& f) { sq_event_candidates(ref / C, ref % C, f); });
  }
  Exact sq_exact_ref(std::uint64_t ref) const {
    const WDist w = sq_wdist(ref);
    if (w.sure) return exact_ps(w.wit);
    const std::size_t C = vd.cells().size();
    return exact_min([&](const auto& f) { sq_event_candidates(ref / C, ref % C, f); });
  }
  WDist st_wdist(std::uint64_t ref) const {
    WDist m;
    const std::size_t V = vd.vertices().size();
    if (ref & kDip) {
      const std::uint64_t r = ref & ~kDip;
      const VdEdge& e = vd.edges()[r / V];
      m.wit = {static_cast<int>(r % V), e.u, e.v};
    } else {
      const auto [i, j] = st_pair(ref);
      m.wit = {i, j, j};
    }
    m.w = dist2_ps(D[m.wit.p], D[m.wit.a], D[m.wit.b]);
    return m;
  }
  Exact st_exact_ref(std::uint64_t ref) const { return exact_ps(st_wdist(ref).wit); }
  Exact sq_exact(std::uint32_t lev) const { return lev == 0 ? Exact(0) : sq_exact_ref(sq_levels[lev].ref); }
  Exact st_exact(std::uint32_t lev) const { return st_exact_ref(st_levels[lev].ref); }

  /// sign(level - d2) where level's double is w with |w - exact| <= err.
  template <class F, class G, class H>
  int compare_level(double w, const F& exact, const G& d2, double d2_approx, double d2_err, const H& witness) const {
    const double slack = err + d2_err;
    if (w - d2_approx > slack) return 1;
    if (d2_approx - w > slack) return -1;
    const int c = witness();  // exact without GMP for the common witnesses, 2 otherwise
    if (c != 2) return c;
    return sgn(exact() - d2());
  }

  void build_squeezing();
  void build_stretching();
  int st_event_cmp(const Event& a, const Event& b) const;
  void sort_events(BigVector<Event>& ev, bool decreasing, bool squeezing);
  std::pair<int, int> ascend(const Point2& a, const Point2& b, int ca, int cb) const;
  int ascend_corner(const P2<double>& start, const P2<double>& other, int other_vertex, int cell) const;
  int witness_compare(const Witness& w, const Point2& a, const Point2& b) const;
  double M = 0;                                 // coordinate scale (box)
};

void CagingQuery::Impl::sort_events(BigVector<Event>& ev, bool decreasing, bool squeezing) {
  // Sort by the double key, then order exactly every run of keys within 2*err of their
  // neighbours (keys further apart are ordered correctly by their doubles). Inside a run,
  // events with the same witness have the same exact value; exact arithmetic runs once per
  // distinct witness, and not at all when the run has a single witness.
  if (decreasing)
    std::sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) { return a.w > b.w; });
  else
    std::sort(ev.begin(), ev.end(), [](const Event& a, const Event& b) { return a.w < b.w; });
  std::size_t i = 0;
  struct Item {
    WDist wd;
    Event e;
    Exact x;
  };
  std::vector<Item> buf;
  std::vector<std::pair<double, double>> key_buf;
  std::vector<std::size_t> idx_buf;
  while (i < ev.size()) {
    std::size_t j = i + 1;
    while (j < ev.size() && std::fabs(ev[j].w - ev[j - 1].w) <= 2 * err) ++j;
    if (j - i > 1) {
      buf.clear();
      bool uniform = true;
      for (std::size_t k = i; k < j; ++k) {
        buf.push_back({squeezing ? sq_wdist(ev[k].ref) : st_wdist(ev[k].ref), ev[k], Exact()});
        if (!buf.back().wd.sure || !(buf.back().wd.wit == buf.front().wd.wit)) uniform = false;
      }
      bool keyed = !uniform && filtered_ties;
      std::vector<std::pair<double, double>>& keys = key_buf;
      keys.resize(buf.size());
      for (std::size_t k = 0; k < buf.size() && keyed; ++k) keyed = buf[k].wd.sure && diff_key(buf[k].wd.wit, keys[k]);
      if (keyed) {
        // Every value is the square of a difference of two doubles: exact order without GMP.
        std::vector<std::size_t>& idx = idx_buf;
        idx.resize(buf.size());
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
          return decreasing ? keys[b] < keys[a] : keys[a] < keys[b];
        });
        for (std::size_t k = i; k < j; ++k) ev[k] = buf[idx[k - i]].e;
        stats.keyed_resolutions += buf.size();
      } else if (!uniform && filtered_ties) {
        // Exact values as fractions num/den of scaled integers (all doubles are integer
        // multiples of 2^emin, so witnesses on double coordinates need only integer products
        // and no gcd); witnesses on rational ordinates (wall endpoints on sloped edges) are
        // computed in rationals and scaled. Sorted by exact cross-multiplication.
        std::sort(buf.begin(), buf.end(), [](const Item& a, const Item& b) { return a.wd.wit < b.wd.wit; });
        if (fnum.size() < buf.size()) fnum.resize(buf.size()), fden.resize(buf.size());
        for (std::size_t k = 0; k < buf.size(); ++k) {
          if (k > 0 && buf[k].wd.sure && buf[k - 1].wd.sure && buf[k].wd.wit == buf[k - 1].wd.wit) {
            fnum[k] = fnum[k - 1];
            fden[k] = fden[k - 1];
            continue;
          }
          if (!buf[k].wd.sure || !int_value(buf[k].wd.wit, fnum[k], fden[k])) {
            const Exact x = squeezing ? sq_exact_ref(buf[k].e.ref) : st_exact_ref(buf[k].e.ref);
            scale_rational(x, fnum[k], fden[k]);
          }
          ++stats.exact_resolutions;
        }
        std::vector<std::size_t>& idx = idx_buf;
        idx.resize(buf.size());
        std::iota(idx.begin(), idx.end(), std::size_t{0});
        std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
          const int c = frac_cmp(fnum[a], fden[a], fnum[b], fden[b]);
          return decreasing ? c > 0 : c < 0;
        });
        for (std::size_t k = i; k < j; ++k) ev[k] = buf[idx[k - i]].e;
      } else if (!uniform) {
        std::sort(buf.begin(), buf.end(), [](const Item& a, const Item& b) { return a.wd.wit < b.wd.wit; });
        for (std::size_t k = 0; k < buf.size(); ++k) {
          if (k > 0 && buf[k].wd.sure && buf[k - 1].wd.sure && buf[k].wd.wit == buf[k - 1].wd.wit) {
            buf[k].x = buf[k - 1].x;
            continue;
          }
          buf[k].x = squeezing ? sq_exact_ref(buf[k].e.ref) : st_exact_ref(buf[k].e.ref);
          ++stats.exact_resolutions;
        }
        std::sort(buf.begin(), buf.end(), [decreasing](const Item& a, const Item& b) {
          return decreasing ? a.x > b.x : a.x < b.x;
        });
        for (std::size_t k = i; k < j; ++k) ev[k] = buf[k - i].e;
      }
    }
    i = j;
  }
}

void CagingQuery::Impl::build_squeezing() {
  // Nodes: unordered cell pairs {t1, t2} (the fingers are interchangeable point fingers, so
  // the swap is an automorphism of the weighted graph and the quotient has the same
  // bottleneck values). Node {t1,t2} holds the convex set {(a,b) in t1 x t2 : |ab| <= delta}.
  // Targets: pairs of cells that intersect (share a vertex of the complex, or equal): they
  // contain coincident fingers. Events: for each wall piece w between cells t1, t1' and each
  // cell t2, the facet w x t2 joins {t1,t2} and {t1',t2} from delta = dist(w, t2).
  const auto& cells = vd.cells();
  const auto& edges = vd.edges();
  const std::size_t C = cells.size();
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (edges[e].cell_b >= 0) interior_edges.push_back(static_cast<int>(e));
  const std::size_t N = C * (C + 1) / 2;
  Sweep sw(N);
  sq_levels.push_back({0.0, 0});
  for (std::size_t c = 0; c < C; ++c) sw.make_target(static_cast<std::uint32_t>(pair_index(c, c)), 0);
  for (const auto& vc : vd.vertex_cells())
    for (std::size_t i = 0; i < vc.size(); ++i)
      for (std::size_t j = i + 1; j < vc.size(); ++j) sw.make_target(static_cast<std::uint32_t>(pair_index(vc[i], vc[j])), 0);

  // An event whose wall meets t (t contains an endpoint of the wall: cells and edges of the
  // complex meet in common faces) joins two target nodes: skip it.
  std::vector<std::uint8_t> touches(C, 0);
  BigVector<Event> ev;
  ev.reserve(interior_edges.size() * C);
  for (std::size_t k = 0; k < interior_edges.size(); ++k) {
    const VdEdge& w = edges[interior_edges[k]];
    for (int c : vd.vertex_cells()[w.u]) touches[c] = 1;
    for (int c : vd.vertex_cells()[w.v]) touches[c] = 1;
    for (std::size_t t = 0; t < C; ++t)
      if (!touches[t]) ev.push_back({sq_wdist(k * C + t).w, k * C + t});
    for (int c : vd.vertex_cells()[w.u]) touches[c] = 0;
    for (int c : vd.vertex_cells()[w.v]) touches[c] = 0;
  }
  sort_events(ev, false, true);
  stats.squeezing_nodes = N;
  stats.squeezing_events = ev.size();
  for (const Event& e : ev) {
    const VdEdge& w = edges[interior_edges[e.ref / C]];
    const std::uint32_t t = static_cast<std::uint32_t>(e.ref % C);
    const std::uint32_t u = static_cast<std::uint32_t>(pair_index(w.cell_a, t));
    const std::uint32_t v = static_cast<std::uint32_t>(pair_index(w.cell_b, t));
    const std::uint32_t lev = static_cast<std::uint32_t>(sq_levels.size());
    if (sw.unite(u, v, lev)) sq_levels.push_back(e);
  }
  sq_level = sw.levels();
  for (std::size_t k = 0; k < N; ++k)
    if (sq_level[k] == Sweep::kNoLevel) throw std::logic_error("squeezing sweep: a node never joined");
}

// Exact order of stretching events (sign of value(a) - value(b)), ties of exact values broken
// by ref: the order sort_events produces, up to the order among exactly equal values (which
// changes no level value). Doubles decide when the keys are more than 2 err apart; otherwise
// error-free keys or exact values of the witnesses.
int CagingQuery::Impl::st_event_cmp(const Event& a, const Event& b) const {
  if (a.w - b.w > 2 * err) return 1;
  if (b.w - a.w > 2 * err) return -1;
  if (a.ref == b.ref) return 0;
  const Witness wa = st_wdist(a.ref).wit, wb = st_wdist(b.ref).wit;
  int c = 0;
  if (!(wa == wb)) {
    std::pair<double, double> ka, kb;
    if (filtered_ties && diff_key(wa, ka) && diff_key(wb, kb)) c = ka < kb ? -1 : kb < ka ? 1 : 0;
    else c = sgn(exact_ps(wa) - exact_ps(wb));
  }
  if (c != 0) return c;
  return a.ref < b.ref ? 1 : -1;
}

void CagingQuery::Impl::build_stretching() {
  // Nodes: unordered vertex pairs {p, q} of the complex (the 1-skeleton of the product complex
  // carries the components of every superlevel set, docs/two-finger.md). Weight |pq|. Targets:
  // p or q on the box boundary (the pair can then stretch to far apart). Edges {p,q}-{p',q}
  // for every complex edge pp', weight dist(q, pp') <= min(|pq|, |p'q|); an edge whose weight
  // equals that minimum ("flat": the projection of q is not strictly inside pp') is joined when
  // its second endpoint appears; the others ("dip" edges) are separate events.
  const auto& V = vd.vertices();
  const auto& edges = vd.edges();
  const std::size_t nv = V.size();
  const std::size_t N = nv * (nv + 1) / 2;
  const double M = std::max({std::fabs(box.xmin), std::fabs(box.xmax), std::fabs(box.ymin), std::fabs(box.ymax)});
  const double dot_err = 64 * kEps * M * M;
  // dip(q, e): the projection of q lies strictly inside edge e. Exact (filtered).
  auto dip = [&](std::size_t q, std::size_t e) {
    const int u = edges[e].u, w = edges[e].v;
    if (static_cast<int>(q) == u || static_cast<int>(q) == w) return false;
    const P2<double> Q = dv(static_cast<int>(q)), U = dv(u), W = dv(w);
    const double d1 = (Q.x - U.x) * (W.x - U.x) + (Q.y - U.y) * (W.y - U.y);
    const double d2 = (Q.x - W.x) * (U.x - W.x) + (Q.y - W.y) * (U.y - W.y);
    if (d1 < -dot_err || d2 < -dot_err) return false;
    if (d1 > dot_err && d2 > dot_err) return true;
    // Exact: the projection is strictly inside iff the nearest feature is the interior.
    return exact_branch(static_cast<int>(q), u, w) == 2;
  };
  {
    // Hilbert order of the vertices on a 2^16 grid over the box (any order is correct; this
    // one keeps neighbours in the complex close, see st_node).
    auto hilbert = [](std::uint32_t x, std::uint32_t y) {
      std::uint64_t d = 0;
      for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
        const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
        d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
        if (ry == 0) {
          if (rx == 1) x = 0xffffu - x, y = 0xffffu - y;
          std::swap(x, y);
        }
      }
      return d;
    };
    auto grid = [](double v, double lo, double hi) {
      const double t = (v - lo) / (hi - lo) * 65535.0;
      return static_cast<std::uint32_t>(std::clamp(t, 0.0, 65535.0));
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> key(nv);
    for (std::size_t v = 0; v < nv; ++v)
      key[v] = {hilbert(grid(D[v].x, box.xmin, box.xmax), grid(D[v].y, box.ymin, box.ymax)), static_cast<std::uint32_t>(v)};
    std::sort(key.begin(), key.end());
    st_rank.assign(nv, 0);
    st_vertex.assign(nv, 0);
    for (std::size_t r = 0; r < nv; ++r) st_vertex[r] = key[r].second, st_rank[key[r].second] = static_cast<std::uint32_t>(r);
  }
  const auto& vedges = vd.vertex_edges();
  if (st_explore) {
    // Output-sensitive variant (docs/two-finger.md, "Stretching by local exploration"): the
    // same events in the same exact order, but only those of components that are born
    // without a target, each explored from its birth node until it first touches a target or
    // a node it has not reached (whose component then contains a target).
    auto node_w = [&](std::uint32_t p, std::uint32_t q) { return dist2_pp(D[std::min(p, q)], D[std::max(p, q)]); };
    // Possible births: non-target nodes without a flat edge to a neighbour whose key is more
    // than 2 err larger (such a neighbour certainly comes first and is active at activation).
    // A superset of the births is enough: a non-birth seed just joins what it touches.
    struct Item {
      Event e;
      std::uint32_t origin;  // explored node that pushed it (kNone: a seed)
    };
    constexpr std::uint32_t kNone = 0xffffffffu;
    std::vector<Item> heap;
    for (std::uint32_t j = 0; j < nv; ++j)
      for (std::uint32_t i = 0; i <= j; ++i) {
        const std::uint32_t p = st_vertex[i], q = st_vertex[j];
        if (V[p].on_box || V[q].on_box) continue;
        const double w = node_w(p, q);
        bool seed = true;
        for (int side = 0; side < 2 && seed; ++side) {
          const std::uint32_t moving = side == 0 ? p : q, fixed = side == 0 ? q : p;
          for (int ed : vedges[moving]) {
            const std::uint32_t other = static_cast<std::uint32_t>(edges[ed].u == static_cast<int>(moving) ? edges[ed].v : edges[ed].u);
            if (node_w(other, fixed) > w + 2 * err && !dip(fixed, static_cast<std::size_t>(ed))) {
              seed = false;
              break;
            }
          }
        }
        if (seed) heap.push_back({{w, pair_index(i, j)}, kNone});
      }
    auto heap_less = [this](const Item& a, const Item& b) { return st_event_cmp(a.e, b.e) < 0; };
    std::make_heap(heap.begin(), heap.end(), heap_less);
    // st_level doubles as the map explored node -> union-find id (kOwnLevel: not reached);
    // the levels replace the ids at the end.
    st_level.assign(N, kOwnLevel);
    std::vector<std::uint32_t> node_of;  // union-find id -> node
    Sweep sw(0);
    auto id_of = [&](std::uint32_t node) { return st_level[node] == kOwnLevel ? kNone : st_level[node]; };
    std::size_t processed = 0;
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), heap_less);
      const Item it = heap.back();
      heap.pop_back();
      const Event& e = it.e;
      // Events of components that already contain a target change no level: skipped (an
      // event that also concerns a non-target explored component was pushed by it too).
      const std::uint32_t oid = it.origin == kNone ? kNone : id_of(it.origin);
      if (oid != kNone && sw.node[sw.find(oid)].target) continue;
      const std::uint32_t lev = static_cast<std::uint32_t>(st_levels.size());
      bool used = false;
      ++processed;
      if (e.ref & kDip) {
        const std::uint64_t r = e.ref & ~kDip;
        const VdEdge& g = edges[r / nv];
        const int q = static_cast<int>(r % nv);
        const std::uint32_t n1 = static_cast<std::uint32_t>(st_node(g.u, q)), n2 = static_cast<std::uint32_t>(st_node(g.v, q));
        const std::uint32_t other = n1 == it.origin ? n2 : n1;
        // The other end is active (a dip weight is below both end weights): explored, or in
        // a component with a target.
        const std::uint32_t yid = id_of(other);
        if (yid != kNone) used = sw.unite(oid, yid, lev);
        else sw.make_target(oid, lev), used = true;
      } else {
        const std::uint32_t node = static_cast<std::uint32_t>(e.ref);
        if (id_of(node) != kNone) continue;  // already activated (pushed more than once)
        const std::uint32_t uid = static_cast<std::uint32_t>(sw.node.size());
        sw.node.push_back({uid, uid, Sweep::kNoLevel, 0, 0, 0, 0});
        st_level[node] = uid;
        node_of.push_back(node);
        const auto [vi, vj] = st_pair(e.ref);
        const std::uint32_t i = static_cast<std::uint32_t>(vi), j = static_cast<std::uint32_t>(vj);
        if (V[i].on_box || V[j].on_box) {
          sw.make_target(uid, lev);
          used = true;
        }
        for (int side = 0; side < 2; ++side) {
          const std::uint32_t moving = side == 0 ? i : j, fixed = side == 0 ? j : i;
          for (int ed : vedges[moving]) {
            const std::uint32_t other = static_cast<std::uint32_t>(edges[ed].u == static_cast<int>(moving) ? edges[ed].v : edges[ed].u);
            const std::uint32_t nb = static_cast<std::uint32_t>(st_node(static_cast<int>(other), static_cast<int>(fixed)));
            if (dip(fixed, static_cast<std::size_t>(ed))) {
              const std::uint64_t ref = kDip | (static_cast<std::uint64_t>(ed) * nv + fixed);
              heap.push_back({{st_wdist(ref).w, ref}, node});
              std::push_heap(heap.begin(), heap.end(), heap_less);
              continue;
            }
            const std::uint32_t nid = id_of(nb);
            const Event ne{node_w(other, fixed), nb};
            if (nid != kNone) {
              used |= sw.unite(uid, nid, lev);
            } else if (st_event_cmp(ne, e) > 0) {
              // Active (it comes first in the exact order) but not reached: its component
              // contains a target.
              sw.make_target(uid, lev);
              used = true;
            } else {
              heap.push_back({ne, node});
              std::push_heap(heap.begin(), heap.end(), heap_less);
            }
          }
        }
      }
      if (used) st_levels.push_back(e);
    }
    stats.stretching_nodes = N;
    stats.stretching_events = processed;
    stats.stretching_explored = node_of.size();
    for (std::size_t k = 0; k < node_of.size(); ++k) {
      const std::uint32_t lv = sw.node[k].level;
      if (lv == Sweep::kNoLevel) throw std::logic_error("stretching exploration: a node never joined");
      st_level[node_of[k]] = lv;
    }
    return;
  }
  BigVector<Event> ev;
  ev.reserve(N + N / 2);
  // Node keys: dist2_pp is exactly symmetric in its arguments, so these are the doubles
  // st_wdist and the neighbour test below compute for the same pair.
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i <= j; ++i) ev.push_back({dist2_pp(D[st_vertex[i]], D[st_vertex[j]]), pair_index(i, j)});
  for (std::size_t e = 0; e < edges.size(); ++e)
    for (std::size_t q = 0; q < nv; ++q)
      if (dip(q, e)) {
        const std::uint64_t ref = kDip | (e * nv + q);
        ev.push_back({st_wdist(ref).w, ref});
      }
  sort_events(ev, true, false);
  stats.stretching_nodes = N;
  stats.stretching_events = ev.size();
  Sweep sw(N);
  for (const Event& e : ev) {
    const std::uint32_t lev = static_cast<std::uint32_t>(st_levels.size());
    bool used = false;
    if (e.ref & kDip) {
      const std::uint64_t r = e.ref & ~kDip;
      const VdEdge& g = edges[r / nv];
      const std::uint32_t q = static_cast<std::uint32_t>(r % nv);
      used = sw.unite(static_cast<std::uint32_t>(st_node(g.u, static_cast<int>(q))),
                      static_cast<std::uint32_t>(st_node(g.v, static_cast<int>(q))), lev);
    } else {
      const std::uint32_t node = static_cast<std::uint32_t>(e.ref);
      const auto [vi, vj] = st_pair(e.ref);
      const std::uint32_t i = static_cast<std::uint32_t>(vi), j = static_cast<std::uint32_t>(vj);
      sw.node[node].active = 1;
      if (V[i].on_box || V[j].on_box) {
        sw.make_target(node, lev);
        used = true;
      }
      // Flat edges to already active neighbours: first finger moves along an edge at i, or
      // the second along an edge at j. A neighbour whose double key is more than 2 err below
      // this one's comes later in the sorted order (keys that far apart are in exact order,
      // sort_events), so it is not active: skipped without touching its record (a cache
      // miss at large n).
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t moving = side == 0 ? i : j, fixed = side == 0 ? j : i;
        for (int ed : vedges[moving]) {
          const std::uint32_t other = static_cast<std::uint32_t>(edges[ed].u == static_cast<int>(moving) ? edges[ed].v : edges[ed].u);
          if (dist2_pp(D[std::min(other, fixed)], D[std::max(other, fixed)]) < e.w - 2 * err) continue;
          const std::uint32_t nb = static_cast<std::uint32_t>(st_node(static_cast<int>(other), static_cast<int>(fixed)));
          if (!sw.node[nb].active || dip(fixed, static_cast<std::size_t>(ed))) continue;
          used |= sw.unite(node, nb, lev);
        }
      }
    }
    if (used) st_levels.push_back(e);
  }
  st_level = sw.levels();
  for (std::size_t k = 0; k < N; ++k)
    if (st_level[k] == Sweep::kNoLevel) throw std::logic_error("stretching sweep: a node never joined");
}

// Ascend from (a, b) in cells (ca, cb) along non-decreasing finger distance to a vertex pair:
// push a away from b to the boundary of its cell, slide it along that boundary edge in the
// non-decreasing direction to a vertex p (the squared distance is convex along the edge),
// then the same for b with a fixed at p. Exact. Precondition a != b.
std::pair<int, int> CagingQuery::Impl::ascend(const Point2& a, const Point2& b, int ca, int cb) const {
  auto run = [&](const P2<Exact>& start, const P2<Exact>& other, int cell) {
    const auto& bd = vd.cells()[cell].boundary;
    const std::size_t k = bd.size();
    const Exact dx = start.x - other.x, dy = start.y - other.y;
    // Exit parameter of start + s*(dx,dy) from the convex cell (ccw: inside is left of edges).
    Exact best;
    bool have = false;
    std::vector<P2<Exact>> pts(k);
    for (std::size_t i = 0; i < k; ++i) pts[i] = xv(bd[i]);
    for (std::size_t i = 0; i < k; ++i) {
      const P2<Exact>& u = pts[i];
      const P2<Exact>& w = pts[(i + 1) % k];
      const Exact ex = w.x - u.x, ey = w.y - u.y;
      const Exact c1 = ex * dy - ey * dx;  // cross(w-u, dir)
      if (sgn(c1) >= 0) continue;
      Exact c0 = ex * (start.y - u.y) - ey * (start.x - u.x);  // cross(w-u, start-u) >= 0
      if (sgn(c0) < 0) c0 = 0;
      const Exact s = c0 / (-c1);
      if (!have || s < best) {
        best = s;
        have = true;
      }
    }
    if (!have) throw std::logic_error("ascend: unbounded cell");
    const P2<Exact> hit{start.x + best * dx, start.y + best * dy};
    for (std::size_t i = 0; i < k; ++i) {
      const P2<Exact>& u = pts[i];
      const P2<Exact>& w = pts[(i + 1) % k];
      const Exact ex = w.x - u.x, ey = w.y - u.y;
      if (sgn(ex * (hit.y - u.y) - ey * (hit.x - u.x)) != 0) continue;
      const Exact t0 = ex * (hit.x - u.x) + ey * (hit.y - u.y);
      const Exact t1 = ex * (hit.x - w.x) + ey * (hit.y - w.y);
      if (sgn(t0) < 0 || sgn(t1) > 0) continue;
      // d/dt |u + t(w-u) - other|^2 has the sign of (w-u).(hit-other).
      const Exact g = ex * (hit.x - other.x) + ey * (hit.y - other.y);
      return sgn(g) >= 0 ? bd[(i + 1) % k] : bd[i];
    }
    throw std::logic_error("ascend: exit point on no edge");
  };
  const P2<Exact> ae{to_exact(a.x), to_exact(a.y)}, be{to_exact(b.x), to_exact(b.y)};
  const int p = run(ae, be, ca);
  const int q = run(be, xv(p), cb);
  return {p, q};
}

// Filtered ascent of one finger (docs/two-finger.md, "Query", step 5): a corner v of the
// cell with (v - start).(start - other) >= 0. The segment from start to v lies in the convex
// cell, and the squared distance to `other` along it is convex with slope
// 2 (v - start).(start - other) >= 0 at start, so it never decreases: the fingers reach
// (v, other) inside F x F with distance >= |start other|. Such a corner exists (start is a
// convex combination of the corners). Any vertex reached this way gives the answer of the
// exact ascent (all vertex pairs of g's component of F_{>=|ab|} have the same critical
// minimum distance below |ab|). The corner with the largest double value is taken when that
// value exceeds its error bound; otherwise (start on the boundary with `other` straight
// behind it, or at a corner: value 0) the sign is decided exactly by expansions on double
// coordinates, else in rationals (a few products, not the whole exact ascent).
// other_vertex: -1 when `other` is exactly the given doubles (finger b), else the vertex it
// approximates (finger a at the vertex p).
int CagingQuery::Impl::ascend_corner(const P2<double>& start, const P2<double>& other, int other_vertex,
                                     int cell) const {
  const VdCell& c = vd.cells()[cell];
  // start on a vertex of the complex: the empty path.
  for (int v : c.boundary)
    if (D[v].x == start.x && D[v].y == start.y && y_is_double[v]) return v;
  const double gx = start.x - other.x, gy = start.y - other.y;
  int best = -1;
  double bval = 0;
  for (int i = 0; i < 4; ++i) {
    const P2<double>& V = D[c.corner[i]];
    const double val = (V.x - start.x) * gx + (V.y - start.y) * gy;
    if (best < 0 || val > bval) best = i, bval = val;
  }
  // |error| < 40 eps M^2 (used: 256 eps M^2): all points lie in the box, so coordinates are
  // at most M and differences at most 2M in magnitude; the rounded ordinates of corners and of
  // `other` are within eps M of the exact ones, each computed difference within 3 eps M of the
  // exact one, each product within 16 eps M^2, plus the rounding of the sum. Underflow (tiny
  // polygons) adds at most 2^-1075 per operation: the 2^-1066 term.
  if (bval > 256 * kEps * M * M + 0x1p-1066) return c.corner[best];
  // Near zero: start on a side with `other` straight behind it. Exact signs, by expansions
  // when all coordinates are doubles, else in rationals.
  using expansion::exact_range;
  const bool other_double = other_vertex < 0 || y_is_double[other_vertex];
  const bool range = exact_range(start.x) && exact_range(start.y) && exact_range(other.x) && exact_range(other.y);
  for (int i = 0; i < 4; ++i) {
    const int v = c.corner[i];
    if (other_double && range && y_is_double[v] && exact_range(D[v].x) && exact_range(D[v].y)) {
      expansion::Sum s;
      s.add_diff_product(D[v].x, start.x, start.x, other.x);
      s.add_diff_product(D[v].y, start.y, start.y, other.y);
      if (s.sign() >= 0) return v;
    } else {
      const Exact sx(start.x), sy(start.y);
      const Exact ox = other_vertex < 0 ? Exact(other.x) : X[other_vertex].x;
      const Exact oy = other_vertex < 0 ? Exact(other.y) : X[other_vertex].y;
      if (sgn((X[v].x - sx) * (sx - ox) + (X[v].y - sy) * (sy - oy)) >= 0) return v;
    }
  }
  throw std::logic_error("two-finger query: no ascending corner");  // impossible: start is in the cell
}

// sign(value(w) - |ab|^2) exactly without GMP when the witness's value is a square of a
// difference of two doubles (horizontal gap) or a squared distance between two vertices with
// double coordinates; 2 when it is neither (the caller then compares in rationals).
int CagingQuery::Impl::witness_compare(const Witness& w, const Point2& a, const Point2& b) const {
  using expansion::exact_range;
  for (double v : {a.x, a.y, b.x, b.y})
    if (!exact_range(v)) return 2;
  expansion::Sum s;
  if (w.p == -2) {
    const double u = D[w.a].x, v = D[w.b].x;
    if (!exact_range(u) || !exact_range(v)) return 2;
    s.add_diff_product(u, v, u, v);
  } else if (w.a == w.b && y_is_double[w.p] && y_is_double[w.a]) {
    const P2<double>& P = D[w.p];
    const P2<double>& Q = D[w.a];
    if (!exact_range(P.x) || !exact_range(P.y) || !exact_range(Q.x) || !exact_range(Q.y)) return 2;
    s.add_diff_product(P.x, Q.x, P.x, Q.x);
    s.add_diff_product(P.y, Q.y, P.y, Q.y);
  } else {
    return 2;
  }
  s.add_diff_product(a.x, b.x, b.x, a.x);  // - (ax - bx)^2
  s.add_diff_product(a.y, b.y, b.y, a.y);
  return s.sign();
}

CagingQuery::CagingQuery(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CagingQuery::CagingQuery(CagingQuery&&) noexcept = default;
CagingQuery& CagingQuery::operator=(CagingQuery&&) noexcept = default;
CagingQuery::~CagingQuery() = default;

const BuildStats& CagingQuery::stats() const { return impl_->stats; }
std::vector<Point2> CagingQuery::cell_outline(int cell) const {
  std::vector<Point2> out;
  for (int v : impl_->vd.cells().at(static_cast<std::size_t>(cell)).boundary) out.push_back(impl_->vd.vertices()[v].approx);
  return out;
}
Point2 CagingQuery::vertex_point(int vertex) const { return impl_->vd.vertices().at(static_cast<std::size_t>(vertex)).approx; }
std::size_t CagingQuery::cell_count() const { return impl_->fast_path ? 0 : impl_->vd.cells().size(); }

CagingQuery CagingQuery::build(const Polygon& polygon, const TwoFingerOptions& options) {
  // The witnessed double weights (docs/two-finger.md) need squared distances of squared
  // coordinates to stay finite and normal.
  polygon.require_magnitudes(1e60, 0.0, "the two-finger structure");
  if (!(options.radius_a == 0 && options.radius_b == 0)) {
    if (!(options.radius_a >= 0 && options.radius_b >= 0) || !std::isfinite(options.radius_a) ||
        !std::isfinite(options.radius_b))
      throw InputError(InputErrorCode::bad_parameter, "finger radii must be finite and >= 0");
    throw InputError(InputErrorCode::unsupported,
                     "the exact two-finger structure for disk fingers (radius > 0, P ⊕ D_r) is not "
                     "implemented: this structure is for point fingers only; disk-finger placements are "
                     "decided by two_finger::DiskFingerDecider (cagekit query --radius)");
  }
  auto impl = std::make_unique<Impl>(polygon);
  Impl& m = *impl;
  const BoundingBox& pb = polygon.bbox();
  const double margin = options.box_margin_rel * pb.diagonal() + options.box_margin_abs;
  if (!(margin > 0) || !std::isfinite(margin))
    throw InputError(InputErrorCode::bad_parameter, "two-finger: box margin must be positive");
  m.box = {std::floor(pb.xmin - margin), std::floor(pb.ymin - margin), std::ceil(pb.xmax + margin),
           std::ceil(pb.ymax + margin)};
  // Every double squared distance of this module is computed from coordinates of magnitude
  // <= M (decomposition vertices lie in the box) with a few dozen roundings: its absolute
  // error is far below 1024 * eps * M^2 (docs/two-finger.md, "numeric model").
  const double M = std::max({std::fabs(m.box.xmin), std::fabs(m.box.xmax), std::fabs(m.box.ymin),
                             std::fabs(m.box.ymax), m.box.xmax - m.box.xmin, m.box.ymax - m.box.ymin});
  m.err = 1024 * kEps * M * M;
  if (options.convex_fast_path && polygon.is_convex()) {
    // Convex polygons cannot be caged by two fingers (thesis chapter 1, Figure 1.5 remark;
    // chapter 4): every arrangement is answered "not caging" without the O(n^2) structure.
    m.fast_path = true;
    m.stats.fast_path = true;
    m.stats.path = BuildPath::convex;
    return CagingQuery(std::move(impl));
  }
  m.filtered_ties = options.filtered_ties;
  m.st_explore = options.stretching_exploration;
  if (options.extremal_fast_path) {
    // Chapter 4: a squeezing (stretching) cage needs a minimum (maximum) grasp; without a
    // candidate the corresponding sweep would report nothing (proof: extremal_grasps.hpp).
    const auto ts = std::chrono::steady_clock::now();
    const ExtremalGraspScan scan = scan_extremal_grasps(polygon);
    m.stats.seconds_extremal_scan = seconds_since(ts);
    m.stats.minimum_witness = scan.minimum_witness;
    m.stats.maximum_witness = scan.maximum_witness;
    m.sq_skip = !scan.minimum_candidate;
    m.st_skip = !scan.maximum_candidate;
    if (m.sq_skip && m.st_skip) {
      m.fast_path = true;
      m.stats.fast_path = true;
      m.stats.path = BuildPath::no_extremal_grasp;
      return CagingQuery(std::move(impl));
    }
    m.stats.path = m.sq_skip ? BuildPath::stretching_only : m.st_skip ? BuildPath::squeezing_only : BuildPath::full;
  }
  auto t0 = std::chrono::steady_clock::now();
  m.vd = VerticalDecomposition::build(polygon, m.box);
  m.dot_err = 64 * kEps * M * M;
  m.M = M;
  {
    std::map<Coord, int> first;
    for (std::size_t v = 0; v < m.vd.vertices().size(); ++v) {
      auto it = first.try_emplace(m.vd.vertices()[v].x, static_cast<int>(v)).first;
      m.xrep.push_back(it->second);
    }
  }
  for (const auto& v : m.vd.vertices()) {
    m.D.push_back({v.approx.x, v.approx.y});
    m.X.push_back({to_exact(v.x), v.y});
  }
  for (const auto& v : m.vd.vertices()) m.y_is_double.push_back(v.y == Exact(v.approx.y) ? 1 : 0);
  m.init_scaled();
  {
    // Exact ranks of the ordinates: sorted by the nearest doubles (rounding is monotone, so
    // different doubles order the exact values the same way), exact comparison on equal ones.
    std::vector<int> order(m.X.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int u, int w) {
      return m.D[u].y != m.D[w].y ? m.D[u].y < m.D[w].y : m.X[u].y < m.X[w].y;
    });
    m.yrank.assign(m.X.size(), 0);
    for (std::size_t k = 1; k < order.size(); ++k)
      m.yrank[order[k]] = m.yrank[order[k - 1]] + (m.X[order[k]].y == m.X[order[k - 1]].y ? 0 : 1);
  }
  m.stats.seconds_decomposition = seconds_since(t0);
  // Node indices of the sweeps are 32-bit (4 bytes per node keeps n = 1000 at ~40 MB).
  const std::size_t nv = m.vd.vertices().size();
  if (nv * (nv + 1) / 2 >= 0xffffffffull)
    throw InputError(InputErrorCode::unsupported,
                     "two-finger structure: polygon too large (" + std::to_string(polygon.size()) +
                         " vertices; the O(n^2) structure supports up to about 30000)");
  m.stats.vertices = m.vd.vertices().size();
  m.stats.cells = m.vd.cells().size();
  m.stats.edges = m.vd.edges().size();
  t0 = std::chrono::steady_clock::now();
  if (!m.sq_skip) m.build_squeezing();
  m.stats.seconds_squeezing = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  if (!m.st_skip) m.build_stretching();
  m.stats.seconds_stretching = seconds_since(t0);
  m.stats.bytes = (m.sq_level.size() + m.st_level.size()) * sizeof(std::uint32_t) +
                  (m.sq_levels.size() + m.st_levels.size()) * sizeof(Event);
  return CagingQuery(std::move(impl));
}

namespace {

// A pair with a finger beyond the structure's coordinate range (1e60) still gets a verdict when
// one of two exact arguments, which need no structure, shows that it cannot cage:
// (1) both fingers outside the closed bounding box B of P, and one of the four axis directions
//     sweeps P (inside the half-strip of B in that direction) past neither finger: P translates
//     away to infinity;
// (2) |ab| > diag(B) >= diam(P): for every orientation the obstacle slices a - R P and b - R P
//     (the translations that put a finger into P) are disjoint compact disks, and the complement
//     of two disjoint sets with connected complements is connected (Janiszewski / Alexander
//     duality): P translates to infinity within its own orientation.
bool far_pair_cannot_cage(const Polygon& p, const Point2& a, const Point2& b) {
  const BoundingBox& bb = p.bbox();
  const Exact x0 = to_exact(bb.xmin), x1 = to_exact(bb.xmax), y0 = to_exact(bb.ymin), y1 = to_exact(bb.ymax);
  auto outside = [&](const Point2& f) {
    const Exact x = to_exact(f.x), y = to_exact(f.y);
    return x < x0 || x > x1 || y < y0 || y > y1;
  };
  if (outside(a) && outside(b)) {
    // half-strips swept by P moving -y, +y, -x, +x
    auto misses = [&](const Point2& f, int dir) {
      const Exact x = to_exact(f.x), y = to_exact(f.y);
      switch (dir) {
        case 0: return x < x0 || x > x1 || y > y1;
        case 1: return x < x0 || x > x1 || y < y0;
        case 2: return y < y0 || y > y1 || x > x1;
        default: return y < y0 || y > y1 || x < x0;
      }
    };
    for (int dir = 0; dir < 4; ++dir)
      if (misses(a, dir) && misses(b, dir)) return true;
  }
  const Exact dx = to_exact(b.x) - to_exact(a.x), dy = to_exact(b.y) - to_exact(a.y);
  const Exact w = x1 - x0, h = y1 - y0;
  return Exact(dx * dx + dy * dy) > Exact(w * w + h * h);
}

}  // namespace

QueryResult CagingQuery::query(const Point2& a, const Point2& b, const QueryOptions& qo) const {
  const Impl& m = *impl_;
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    throw InputError(InputErrorCode::bad_finger, "finger coordinates must be finite");
  for (const Point2* f : {&a, &b})
    if (std::fabs(f->x) > 1e60 || std::fabs(f->y) > 1e60) {
      if (far_pair_cannot_cage(m.polygon, a, b)) {
        QueryResult r;  // not caging either way: both critical distances are |ab|
        r.critical_max_distance.value = r.critical_min_distance.value = std::hypot(b.x - a.x, b.y - a.y);
        if (qo.exact_values) {
          const Exact dx = to_exact(b.x) - to_exact(a.x), dy = to_exact(b.y) - to_exact(a.y);
          r.critical_max_distance.squared = r.critical_min_distance.squared = Exact(dx * dx + dy * dy).get_str();
        }
        return r;
      }
      throw InputError(InputErrorCode::unsupported, "the two-finger structure supports finger coordinates up to 1e60 in magnitude");
    }
  // Point location once per finger (exact orientation tests): a finger inside the box and
  // not located is in int P; outside the box it is admissible, and its box projection is
  // located instead (squeezing at the projection, docs step 6).
  auto clampp = [&](const Point2& p) {
    return Point2{std::clamp(p.x, m.box.xmin, m.box.xmax), std::clamp(p.y, m.box.ymin, m.box.ymax)};
  };
  auto cell_of = [&](const Point2& p, const char* message) {
    if (m.fast_path) {
      if (m.polygon.locate(p) < 0) throw InputError(InputErrorCode::bad_finger, message);
      return -1;
    }
    const bool in_box = p.x >= m.box.xmin && p.x <= m.box.xmax && p.y >= m.box.ymin && p.y <= m.box.ymax;
    const int c = m.vd.locate(in_box ? p : clampp(p));
    if (c < 0 && in_box) throw InputError(InputErrorCode::bad_finger, message);
    if (c < 0) throw std::logic_error("two-finger query: point location failed");
    return c;
  };
  const int ta = cell_of(a, "finger a penetrates the polygon");
  const int tb = cell_of(b, "finger b penetrates the polygon");
  Exact d2_store;
  bool d2_known = false;
  auto d2 = [&]() -> const Exact& {
    if (!d2_known) {
      d2_store = squared_distance(a, b);
      d2_known = true;
    }
    return d2_store;
  };
  const double ddx = a.x - b.x, ddy = a.y - b.y;
  const double d2a = ddx * ddx + ddy * ddy;
  const double d2e = 8 * kEps * d2a;
  QueryResult r;
  const double delta = std::sqrt(d2a);
  r.critical_max_distance.value = delta;
  r.critical_min_distance.value = delta;
  if (qo.exact_values) r.critical_max_distance.squared = r.critical_min_distance.squared = d2().get_str();
  if (m.fast_path) return r;  // convex: critical max = critical min = |ab| (not caging either way)

  const bool filters = !qo.exact_only;
  bool squeezing = false, stretching = false;
  if (!m.sq_skip) {
    // Squeezing at the box projection (docs: projection onto the convex box Q is 1-Lipschitz
    // and maps F_0 into F_0, so it preserves the answer at the same delta).
    const std::uint32_t lev = m.sq_level[pair_index(ta, tb)];
    const double w = m.sq_levels[lev].w;
    auto witness = [&] {
      if (!filters) return 2;
      if (lev == 0) return a == b ? 0 : -1;  // level 0 against |ab|^2 (exact comparison of doubles)
      const WDist wd = m.sq_wdist(m.sq_levels[lev].ref);
      return wd.sure ? m.witness_compare(wd.wit, a, b) : 2;
    };
    const int c = m.compare_level(w, [&] { return m.sq_exact(lev); }, d2, d2a, d2e, witness);
    squeezing = c > 0;
    if (squeezing) {
      r.critical_max_distance.value = std::sqrt(w);
      if (qo.exact_values) r.critical_max_distance.squared = m.sq_exact(lev).get_str();
    }
  }
  // Stretching: a finger outside the open box can always be pulled to far apart (docs).
  auto inside_box = [&](const Point2& p) {
    return p.x > m.box.xmin && p.x < m.box.xmax && p.y > m.box.ymin && p.y < m.box.ymax;
  };
  if (!m.st_skip && inside_box(a) && inside_box(b) && !(a == b)) {
    // Finger a first (b fixed), then b with a at the vertex p reached: the corner ascent
    // (doubles with an error bound; expansions or rationals on degenerate placements), or,
    // with exact_only, the exact rational push-and-slide ascent (an independent method: both
    // reach vertex pairs of g's component, with the same answer).
    int p = -1, q = -1;
    if (filters) {
      p = m.ascend_corner({a.x, a.y}, {b.x, b.y}, -1, ta);
      q = m.ascend_corner({b.x, b.y}, m.D[p], p, tb);
    } else {
      std::tie(p, q) = m.ascend(a, b, ta, tb);
    }
    const std::uint32_t lev = m.st_level[m.st_node(p, q)];
    if (lev != Impl::kOwnLevel) {
      const double w = m.st_levels[lev].w;
      auto witness = [&] { return filters ? m.witness_compare(m.st_wdist(m.st_levels[lev].ref).wit, a, b) : 2; };
      const int c = m.compare_level(w, [&] { return m.st_exact(lev); }, d2, d2a, d2e, witness);
      stretching = c < 0;
    }
    if (stretching) {
      const double w = m.st_levels[lev].w;
      r.critical_min_distance.value = std::sqrt(w);
      if (qo.exact_values) r.critical_min_distance.squared = m.st_exact(lev).get_str();
    }
  }
  r.caging = squeezing || stretching;
  r.kind = squeezing && stretching ? CageKind::both
           : squeezing             ? CageKind::squeezing
           : stretching            ? CageKind::stretching
                                   : CageKind::none;
  return r;
}

std::vector<ReportedNode> CagingQuery::squeezing_report() const {
  const Impl& m = *impl_;
  std::vector<ReportedNode> out;
  if (m.fast_path || m.sq_skip) return out;
  const std::size_t C = m.vd.cells().size();
  for (std::size_t j = 0; j < C; ++j)
    for (std::size_t i = 0; i <= j; ++i) {
      const std::uint32_t lev = m.sq_level[pair_index(i, j)];
      if (lev == 0) continue;  // contains coincident fingers
      // Non-target cells are disjoint: dist(t_i, t_j) is attained at a corner against a side.
      const WDist own = m.witnessed([&](const auto& f) { m.cell_pair_candidates(i, j, f); });
      const WDist crit = m.sq_wdist(m.sq_levels[lev].ref);
      bool report;
      if (crit.w - own.w > 2 * m.err) report = true;
      else if (own.w - crit.w > 2 * m.err) report = false;
      else if (own.sure && crit.sure && own.wit == crit.wit) report = false;
      else {
        const Exact o = own.sure ? m.exact_ps(own.wit)
                                 : m.exact_min([&](const auto& f) { m.cell_pair_candidates(i, j, f); });
        report = m.sq_exact(lev) > o;
      }
      if (report) out.push_back({static_cast<int>(i), static_cast<int>(j), std::sqrt(crit.w), std::sqrt(own.w)});
    }
  return out;
}

std::vector<ReportedNode> CagingQuery::stretching_report() const {
  const Impl& m = *impl_;
  std::vector<ReportedNode> out;
  if (m.fast_path || m.st_skip) return out;
  const std::size_t nv = m.vd.vertices().size();
  for (std::size_t j = 0; j < nv; ++j)
    for (std::size_t i = 0; i <= j; ++i) {
      const std::size_t node = m.st_node(static_cast<int>(i), static_cast<int>(j));
      const std::uint32_t lev = m.st_level[node];
      if (lev == Impl::kOwnLevel) continue;  // never reached by the exploration: not caging
      const Event& e = m.st_levels[lev];
      if (e.ref == node) continue;  // joined the target at its own distance
      const WDist own = m.st_wdist(node);
      const WDist crit = m.st_wdist(e.ref);
      bool report;
      if (own.w - crit.w > 2 * m.err) report = true;
      else if (crit.w - own.w > 2 * m.err) report = false;
      else if (own.wit == crit.wit) report = false;
      else report = m.exact_ps(crit.wit) < m.exact_ps(own.wit);
      if (report) out.push_back({static_cast<int>(i), static_cast<int>(j), std::sqrt(crit.w), std::sqrt(own.w)});
    }
  return out;
}

CagingSetSummary caging_set(const Polygon& polygon, const TwoFingerOptions& options) {
  return caging_set(CagingQuery::build(polygon, options));
}

CagingSetSummary caging_set(const CagingQuery& q) {
  CagingSetSummary s;
  s.squeezing = q.squeezing_report();
  s.stretching = q.stretching_report();
  s.squeezing_nodes = s.squeezing.size();
  s.stretching_nodes = s.stretching.size();
  for (const auto& r : s.squeezing) s.max_squeezing_critical = std::max(s.max_squeezing_critical, r.critical);
  s.cageable = !s.squeezing.empty() || !s.stretching.empty();
  s.stats = q.stats();
  return s;
}

}  // namespace cagekit::two_finger
