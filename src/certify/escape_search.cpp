// SPDX-License-Identifier: GPL-3.0-or-later
// The certifying search in SE(2) (docs/certifier.md): per resolution level, a best-first
// search for an escape through surely-free cells (face-connected) and a flood over the cells
// that are not surely blocked (corner-connected), both starting at the identity pose.
#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/free_space.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <string>
#include <vector>

#include "cagekit/geometry/errors.hpp"
#include "adaptive_search.hpp"
#include "pose_classifier.hpp"
#include "search_common.hpp"

namespace cagekit::certify {

const char* to_string(CageVerdict v) {
  switch (v) {
    case CageVerdict::caging: return "caging";
    case CageVerdict::not_caging: return "not-caging";
    case CageVerdict::unknown: return "unknown";
  }
  return "unknown";
}

namespace {

using detail::BoxClass;
using detail::Scene;
using Clock = std::chrono::steady_clock;

constexpr double kTwoPi = 6.283185307179586;
constexpr int kIndexBits = 21;                     // x and y cell indices: |i| < 2^20
constexpr std::int64_t kIndexLimit = (1 << 20) - 2;
constexpr int kMaxThetaBits = 22;                  // theta cells: N <= 2^22

std::uint64_t pack(std::int64_t i, std::int64_t j, std::int64_t k) {
  return (static_cast<std::uint64_t>(i + (1 << 20)) << (kIndexBits + kMaxThetaBits)) |
         (static_cast<std::uint64_t>(j + (1 << 20)) << kMaxThetaBits) | static_cast<std::uint64_t>(k);
}
void unpack(std::uint64_t key, std::int64_t& i, std::int64_t& j, std::int64_t& k) {
  k = static_cast<std::int64_t>(key & ((1u << kMaxThetaBits) - 1));
  j = static_cast<std::int64_t>((key >> kMaxThetaBits) & ((1u << kIndexBits) - 1)) - (1 << 20);
  i = static_cast<std::int64_t>(key >> (kIndexBits + kMaxThetaBits)) - (1 << 20);
}

// Per-cell record. parent: 0..5 face direction it was reached from (escape search), 7 = root.
struct CellInfo {
  BoxClass cls = BoxClass::mixed;
  std::uint8_t escape_seen = 0;
  std::uint8_t flood_seen = 0;
  std::uint8_t parent = 7;
};

struct CellKeyHash {
  std::uint64_t operator()(std::uint64_t x) const {
    x ^= x >> 31;
    x *= 0x9e3779b97f4a7c15ULL;
    x ^= x >> 29;
    return x;
  }
};
// Packed cell index -> CellInfo. The key ~0 never occurs: indices are bounded by kIndexLimit.
using CellMap = detail::FlatMap<std::uint64_t, CellInfo, CellKeyHash>;

using detail::Stop;

// One resolution level. Cells live in the coordinates (t', theta) of the reference point c
// (t' = t + R(theta) c): full width w in x and y, centred at c + (i w, j w), and N cells in
// theta centred at k 2π/N; the identity pose is the centre of cell (0, 0, 0).
class Level {
 public:
  Level(const Scene& scene, int level, double h, std::int64_t n_theta, std::size_t& cells,
        const SearchOptions& opt, Clock::time_point t0)
      : scene_(scene), level_(level), h_(h), w_(2 * h), n_theta_(n_theta),
        dtheta_(kTwoPi / static_cast<double>(n_theta)), cells_(cells), opt_(opt), t0_(t0) {}

  double cell_width() const { return w_; }
  double theta_width() const { return dtheta_; }
  Stop stop() const { return stop_; }

  // Classification of cell (i, j, k), cached. Returns nullptr when the budget stops the search.
  CellInfo* cell(std::int64_t i, std::int64_t j, std::int64_t k) {
    if (std::llabs(i) > kIndexLimit || std::llabs(j) > kIndexLimit) {
      stop_ = Stop::resolution;
      return nullptr;
    }
    const std::uint64_t key = pack(i, j, k);
    if (CellInfo* c = map_.find(key)) return c;
    if (!check_budget()) return nullptr;
    CellInfo v;
    v.cls = scene_.classify(cx(i), cy(j), static_cast<double>(k) * dtheta_, h_, h_, 0.5 * dtheta_,
                            2.0, true);
    ++cells_;
    return &map_.emplace(key, v);
  }

  // Distance still to go to the shell from the centre of column (i, j) (search priority).
  double to_shell(std::int64_t i, std::int64_t j) const {
    const double d = std::hypot(cx(i) - scene_.gx(), cy(j) - scene_.gy());
    return std::max(0.0, scene_.shell_radius() - d);
  }

  // Best-first search through surely-free cells, face-connected, from the start cells to a
  // cell whose centre is in the escape shell. On success fills `path` (identity first).
  bool escape(const std::vector<std::pair<std::uint64_t, std::vector<Pose>>>& starts,
              std::vector<Pose>& path) {
    using Item = std::pair<double, std::uint64_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    for (const auto& s : starts) {
      CellInfo* c = map_.find(s.first);
      if (!c || c->cls != BoxClass::free || c->escape_seen) continue;
      c->escape_seen = 1;
      c->parent = 7;
      std::int64_t i, j, k;
      unpack(s.first, i, j, k);
      open.push({to_shell(i, j), s.first});
    }
    static const int di[6] = {1, -1, 0, 0, 0, 0}, dj[6] = {0, 0, 1, -1, 0, 0}, dk[6] = {0, 0, 0, 0, 1, -1};
    while (!open.empty()) {
      const std::uint64_t key = open.top().second;
      open.pop();
      std::int64_t i, j, k;
      unpack(key, i, j, k);
      if (scene_.in_shell(cx(i), cy(j))) {
        reconstruct(key, starts, path);
        return true;
      }
      for (int d = 0; d < 6; ++d) {
        const std::int64_t ni = i + di[d], nj = j + dj[d];
        const std::int64_t nk = (k + dk[d] + n_theta_) % n_theta_;
        CellInfo* c = cell(ni, nj, nk);
        if (!c) return false;
        if (c->cls != BoxClass::free || c->escape_seen) continue;
        c->escape_seen = 1;
        c->parent = static_cast<std::uint8_t>(d);
        open.push({to_shell(ni, nj), pack(ni, nj, nk)});
      }
    }
    return false;
  }

  // Flood over the cells that are not surely blocked, corner-connected (26 neighbours, theta
  // wrapping), from the identity's cell. Returns true when it closes without any flooded cell
  // meeting the closed region |t - g| >= shell radius.
  bool flood_closes() {
    using Item = std::pair<double, std::uint64_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    CellInfo* c0 = cell(0, 0, 0);
    if (!c0) return false;
    // The identity is free (fingers admissible), so its cell is never surely blocked.
    if (c0->cls == BoxClass::blocked) return false;
    c0->flood_seen = 1;
    open.push({to_shell(0, 0), pack(0, 0, 0)});
    while (!open.empty()) {
      const std::uint64_t key = open.top().second;
      open.pop();
      std::int64_t i, j, k;
      unpack(key, i, j, k);
      const double x = cx(i), y = cy(j);
      if (scene_.max_dist_to_g(x - h_, x + h_, y - h_, y + h_) * (1 + 1e-9) >= scene_.shell_radius())
        return false;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int e = -1; e <= 1; ++e) {
            if (a == 0 && b == 0 && e == 0) continue;
            const std::int64_t nk = (k + e + n_theta_) % n_theta_;
            CellInfo* c = cell(i + a, j + b, nk);
            if (!c) return false;
            if (c->cls == BoxClass::blocked || c->flood_seen) continue;
            c->flood_seen = 1;
            open.push({to_shell(i + a, j + b), pack(i + a, j + b, nk)});
          }
    }
    return stop_ == Stop::none;
  }

  double cx(std::int64_t i) const { return scene_.ref_x() + static_cast<double>(i) * w_; }
  double cy(std::int64_t j) const { return scene_.ref_y() + static_cast<double>(j) * w_; }

  // The pose (in the user's convention) whose reference point is at c + (i w, j w) with angle
  // theta: t = (i w, j w) + (I - R(theta)) c (exactly (i w, j w) at theta = 0).
  Pose user_pose(std::int64_t i, std::int64_t j, double theta) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double rx = scene_.ref_x(), ry = scene_.ref_y();
    return {static_cast<double>(i) * w_ + (rx - (c * rx - s * ry)),
            static_cast<double>(j) * w_ + (ry - (s * rx + c * ry)), theta};
  }

 private:
  bool check_budget() {
    if (cells_ >= opt_.max_cells) {
      stop_ = Stop::budget;
      return false;
    }
    if ((cells_ & 0x3fff) == 0) {
      const Stop s = detail::poll_limits(opt_, t0_, level_, cells_);
      if (s != Stop::none) {
        stop_ = s;
        return false;
      }
    }
    return true;
  }

  void reconstruct(std::uint64_t goal, const std::vector<std::pair<std::uint64_t, std::vector<Pose>>>& starts,
                   std::vector<Pose>& path) {
    static const int di[6] = {1, -1, 0, 0, 0, 0}, dj[6] = {0, 0, 1, -1, 0, 0}, dk[6] = {0, 0, 0, 0, 1, -1};
    std::vector<int> dirs;
    std::uint64_t key = goal;
    for (;;) {
      CellInfo* c = map_.find(key);
      if (c->parent == 7) break;
      const int d = c->parent;
      dirs.push_back(d);
      std::int64_t i, j, k;
      unpack(key, i, j, k);
      key = pack(i - di[d], j - dj[d], (k - dk[d] + n_theta_) % n_theta_);
    }
    path.clear();
    for (const auto& s : starts)
      if (s.first == key) path = s.second;
    std::int64_t i, j, k;
    unpack(key, i, j, k);
    // Start cells lie at theta index 0 (the identity's column); unwrap theta along the path.
    double ku = static_cast<double>(k);
    path.push_back(user_pose(i, j, ku * dtheta_));
    for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) {
      if (dk[*it] != 0) {
        // A rotation about c is an arc in the user's coordinates; straight segments between
        // quarter steps stay within a fraction of the cell's translational slack of it.
        for (double f : {0.25, 0.5, 0.75}) path.push_back(user_pose(i, j, (ku + f * dk[*it]) * dtheta_));
      }
      i += di[*it];
      j += dj[*it];
      ku += dk[*it];
      path.push_back(user_pose(i, j, ku * dtheta_));
    }
  }

  const Scene& scene_;
  int level_;
  double h_, w_;
  std::int64_t n_theta_;
  double dtheta_;
  std::size_t& cells_;
  const SearchOptions& opt_;
  Clock::time_point t0_;
  CellMap map_{~std::uint64_t{0}};
  Stop stop_ = Stop::none;
};

void validate(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii) {
  for (double radius : radii)
    if (!std::isfinite(radius) || radius < 0)
      throw InputError(InputErrorCode::bad_parameter, "finger radius must be a finite number >= 0");
  if (fingers.empty()) throw InputError(InputErrorCode::bad_finger, "at least one finger is needed");
  if (radii.size() != fingers.size())
    throw InputError(InputErrorCode::bad_parameter,
                     "one radius per finger is needed (" + std::to_string(fingers.size()) + " fingers, " +
                         std::to_string(radii.size()) + " radii)");
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    const Exact r2 = to_exact(radii[k]) * to_exact(radii[k]);
    if (!std::isfinite(fingers[k].x) || !std::isfinite(fingers[k].y))
      throw InputError(InputErrorCode::bad_finger, "finger " + std::to_string(k) + " has a non-finite coordinate",
                       static_cast<long>(k));
    if (!polygon.admits_disk(fingers[k], r2))
      throw InputError(InputErrorCode::bad_finger, "finger " + std::to_string(k) + " penetrates the polygon",
                       static_cast<long>(k));
  }
}

using detail::stop_reason;

double power_of_two_at_most(double v) { return std::exp2(std::floor(std::log2(v))); }

}  // namespace

SearchResult certify_cage(const Polygon& polygon, const std::vector<Point2>& fingers, double radius,
                          const SearchOptions& options) {
  if (!std::isfinite(radius) || radius < 0)
    throw InputError(InputErrorCode::bad_parameter, "finger radius must be a finite number >= 0");
  return certify_cage(polygon, fingers, std::vector<double>(fingers.size(), radius), options);
}

SearchResult certify_cage(const Polygon& polygon, const std::vector<Point2>& fingers,
                          const std::vector<double>& radii, const SearchOptions& options) {
  validate(polygon, fingers, radii);
  const auto t0 = Clock::now();
  SearchResult res;
  // A finger in a bounded component of its free space F_r (r its own radius) can never leave
  // it while the polygon moves (its position in the polygon frame moves continuously inside
  // F_r), so the polygon's free component is bounded: a cage (design notes; thesis 3.3 step 3).
  // The components are exact (geometry/free_space.hpp), so this shortcut is as sound as the
  // search. One free space per distinct radius.
  if (options.use_free_space_pockets && polygon.max_abs_coordinate() <= 1e150 &&
      polygon.bbox().diagonal() >= 1e-150) {
    std::vector<double> done;
    for (std::size_t k0 = 0; k0 < fingers.size(); ++k0) {
      const double radius = radii[k0];
      if (!(radius > 0) || std::find(done.begin(), done.end(), radius) != done.end()) continue;
      done.push_back(radius);
      const FreeSpace fs = FreeSpace::build(polygon, radius);
      if (fs.pocket_count() == 0) continue;
      for (std::size_t k = 0; k < fingers.size(); ++k) {
        if (radii[k] == radius && fs.component_of(fingers[k]) > 0) {
          res.verdict = CageVerdict::caging;
          res.reason = "finger " + std::to_string(k) + " lies in a bounded pocket of the free space F_r (exact)";
          res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
          return res;
        }
      }
    }
  }
  const double radius = *std::max_element(radii.begin(), radii.end());  // the largest: lever bound
  const Scene scene(polygon, fingers, radii);
  std::size_t cells = 0;
  // Base cell: a power of two (cell centres i*w are then exact) about a quarter of the
  // scene's radius; theta cells chosen so that the rotation term of the Lipschitz bound
  // (theta half-width times the largest lever |f - t| in the search box) is at most h.
  // Where the classification is tight a finger is near P, so its lever |f - t'| = |f' - c| is
  // at most about R_c + r; farther cells get a looser (still valid) bound.
  const double lever = scene.polygon_radius() + radius;
  const double h0 = 0.5 * power_of_two_at_most(0.25 * (scene.polygon_radius() + scene.finger_radius_sum()));
  // Adaptive mode (docs/certifier.md, "Adaptive refinement"): the uniform levels are cheap
  // while the cells are few and decide most placements, so they run first, on at most 5e5
  // cells (a quarter of the budget if less); what they leave undecided goes to the
  // hierarchical search with the rest of the budget.
  const bool adaptive = options.adaptive;
  SearchOptions uniform_options = options;
  if (adaptive) uniform_options.max_cells = std::max<std::size_t>(1, std::min<std::size_t>(options.max_cells / 4, 500'000));
  const int uniform_levels = options.max_levels;
  std::string last_reason = "budget exhausted";
  bool verify_failed = false;
  bool interrupted = false;  // time limit or cancelled: no adaptive phase
  for (int lv = 0; lv < uniform_levels; ++lv) {
    const double h = std::ldexp(h0, -lv);
    const double want = M_PI * lever / h;
    std::int64_t n_theta = 16;
    while (static_cast<double>(n_theta) < want && n_theta < (std::int64_t{1} << kMaxThetaBits)) n_theta *= 2;
    Level level(scene, lv, h, n_theta, cells, uniform_options, t0);
    res.level = lv;
    res.cell_size_xy = level.cell_width();
    res.cell_size_theta = level.theta_width();
    if (options.progress &&
        !options.progress(SearchProgress{lv, cells, std::chrono::duration<double>(Clock::now() - t0).count()})) {
      last_reason = "cancelled";
      interrupted = true;
      break;
    }

    // Start cells of the escape search: the identity's cell, or, when it is not surely free
    // (a finger touches P or the clearance is below this resolution), a pure translation
    // verified exactly into a surely-free cell.
    std::vector<std::pair<std::uint64_t, std::vector<Pose>>> starts;
    CellInfo* c0 = level.cell(0, 0, 0);
    if (!c0) {
      last_reason = stop_reason(level.stop());
      break;
    }
    if (c0->cls == BoxClass::free) {
      starts.push_back({pack(0, 0, 0), {}});
    } else {
      // Directions: the 16 points of the square ring max(|a|, |b|) = 2 on the integer grid,
      // scaled by len / 2 (exact for the power-of-two lengths used: axis-parallel moves slide
      // exactly along axis-parallel edges).
      static const int ring[16][2] = {{2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {-1, 2}, {-2, 2}, {-2, 1},
                                      {-2, 0}, {-2, -1}, {-2, -2}, {-1, -2}, {0, -2}, {1, -2}, {2, -2}, {2, -1}};
      int exact_tests = 0;
      const double w = level.cell_width();
      // First the direction pushing every nearby finger away from P (two touching fingers on
      // different edges leave a narrow cone of directions that the ring may miss).
      double px, py;
      if (scene.push_direction(w, px, py)) {
        for (double len : {w, 2 * w, 4 * w}) {
          const Pose q1{len * px, len * py, 0.0};
          const std::int64_t i = std::llround(q1.x / w), j = std::llround(q1.y / w);
          CellInfo* c = level.cell(i, j, 0);
          if (!c || starts.size() >= 2) break;
          if (c->cls != BoxClass::free) continue;
          ++exact_tests;
          if (scene.translation_is_free_exact(0, 0, q1.x, q1.y)) starts.push_back({pack(i, j, 0), {Pose{0, 0, 0}, q1}});
        }
      }
      for (double len : {w, 2 * w, 4 * w}) {
        for (int d = 0; d < 16 && starts.size() < 2 && exact_tests < 12; ++d) {
          const Pose q1{0.5 * len * ring[d][0], 0.5 * len * ring[d][1], 0.0};
          const std::int64_t i = std::llround(q1.x / w), j = std::llround(q1.y / w);
          CellInfo* c = level.cell(i, j, 0);
          if (!c) break;
          if (c->cls != BoxClass::free) continue;
          ++exact_tests;
          if (scene.translation_is_free_exact(0, 0, q1.x, q1.y))
            starts.push_back({pack(i, j, 0), {Pose{0, 0, 0}, q1}});
        }
      }
    }
    std::vector<Pose> path;
    if (!starts.empty() && level.escape(starts, path)) {
      if (verify_escape(polygon, fingers, radii, path)) {
        res.verdict = CageVerdict::not_caging;
        res.escape_path = std::move(path);
        res.reason = "escape path through surely-free cells, re-verified";
        break;
      }
      verify_failed = true;  // would be a bug; never reported as a verdict
    }
    if (level.stop() != Stop::none) {
      last_reason = stop_reason(level.stop());
      break;
    }
    if (level.flood_closes()) {
      res.verdict = CageVerdict::caging;
      res.reason = "flood over not-surely-blocked cells closed inside the escape shell";
      break;
    }
    if (level.stop() != Stop::none) {
      last_reason = stop_reason(level.stop());
      break;
    }
    last_reason = "undecided at the finest level tried (max_levels)";
  }
  if (last_reason == "time limit" || last_reason == "cancelled") interrupted = true;
  if (adaptive && res.verdict == CageVerdict::unknown && !interrupted && options.max_levels >= 1 &&
      cells < options.max_cells) {
    // The same root cells and per-depth angle counts as the uniform levels.
    std::vector<std::int64_t> n_theta;
    for (int lv = 0; lv < options.max_levels; ++lv) {
      const double want = M_PI * lever / std::ldexp(h0, -lv);
      std::int64_t nt = 16;
      while (static_cast<double>(nt) < want && nt < (std::int64_t{1} << kMaxThetaBits)) nt *= 2;
      n_theta.push_back(std::max(nt, n_theta.empty() ? nt : n_theta.back()));
    }
    SearchOptions rest = options;
    // The hierarchy keeps every cell it classified (about 250 bytes each with the cached
    // adjacency lists), unlike a uniform level: capped at 4e6 cells (~1 GB).
    rest.max_cells = std::min<std::size_t>(options.max_cells - cells, 4'000'000);
    const std::size_t before = cells;
    if (options.progress) {
      rest.progress = [&options, before](const SearchProgress& p) {
        return options.progress(SearchProgress{p.level, before + p.cells_explored, p.seconds});
      };
    }
    res = detail::adaptive_search(polygon, fingers, radii, scene, h0, n_theta, rest, t0);
    if (verify_failed && res.verdict == CageVerdict::unknown) res.reason += " (an escape path failed re-verification)";
    res.cells_explored += cells;
    res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
  }
  if (res.verdict == CageVerdict::unknown)
    res.reason = last_reason + (verify_failed ? " (an escape path failed re-verification)" : "");
  res.cells_explored = cells;
  res.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return res;
}

bool verify_escape(const Polygon& polygon, const std::vector<Point2>& fingers, double radius,
                   const std::vector<Pose>& path) {
  return verify_escape(polygon, fingers, std::vector<double>(fingers.size(), radius), path);
}

bool verify_escape(const Polygon& polygon, const std::vector<Point2>& fingers, const std::vector<double>& radii,
                   const std::vector<Pose>& path) {
  try {
    validate(polygon, fingers, radii);
  } catch (const InputError&) {
    return false;
  }
  if (path.empty() || !(path.front() == Pose{0, 0, 0})) return false;
  for (const Pose& p : path)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) return false;
  const Scene scene(polygon, fingers, radii);
  double ex_, ey_;
  scene.to_ref(path.back(), ex_, ey_);
  if (!scene.in_shell(ex_, ey_)) return false;
  std::size_t boxes = 0;
  constexpr std::size_t kMaxBoxes = 4'000'000;
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Pose& a = path[s];
    const Pose& b = path[s + 1];
    // A pure translation at theta = 0 is checked exactly (this is what lets a motion start
    // from a placement where a finger touches P, whose clearance is 0).
    if (a.theta == 0 && b.theta == 0 && scene.translation_is_free_exact(a.x, a.y, b.x, b.y)) continue;
    // Otherwise cover the segment by boxes (bounding boxes of sub-segments) that are surely
    // free, bisecting the parameter interval as needed.
    std::vector<std::pair<double, int>> stack{{0.0, 0}};  // (start parameter, depth)
    while (!stack.empty()) {
      const auto [u0, depth] = stack.back();
      stack.pop_back();
      const double u1 = u0 + std::ldexp(1.0, -depth);
      auto at = [&](double u, double p, double q) { return p + (q - p) * u; };
      const double x0 = at(u0, a.x, b.x), x1 = at(u1, a.x, b.x);
      const double y0 = at(u0, a.y, b.y), y1 = at(u1, a.y, b.y);
      const double t0 = at(u0, a.theta, b.theta), t1 = at(u1, a.theta, b.theta);
      // Inflate half-widths by the rounding of the interpolation (far below the margin).
      const double ex = 1e-15 * (std::fabs(a.x) + std::fabs(b.x) + 1), ey = 1e-15 * (std::fabs(a.y) + std::fabs(b.y) + 1);
      const double et = 1e-15 * (std::fabs(a.theta) + std::fabs(b.theta) + 1);
      const BoxClass c = scene.classify(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (t0 + t1),
                                        0.5 * std::fabs(x1 - x0) + ex, 0.5 * std::fabs(y1 - y0) + ey,
                                        0.5 * std::fabs(t1 - t0) + et, 1.0, false);
      if (++boxes > kMaxBoxes) return false;
      if (c == BoxClass::free) continue;
      if (c == BoxClass::blocked || depth >= 50) return false;
      stack.push_back({u0 + std::ldexp(1.0, -(depth + 1)), depth + 1});
      stack.push_back({u0, depth + 1});
    }
  }
  return true;
}

}  // namespace cagekit::certify
