// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit two-finger POLYGON [--radius R] [--radius2 S] [--json]`: all two-finger caging
// arrangements (thesis Theorem 3.3.3), summarized: cageable at all, reported squeezing and
// stretching nodes, sizes and timings. With equal disk fingers (--radius R > 0): the immobilizing
// grasps of P_R with their capture ranges (two_finger/disk_capture.hpp; exact or certified
// bounds, labelled) and what the thesis allows concluding about cageability; the caging sets of
// P_R are not built (docs/two-finger.md, "Capture ranges of disk fingers").
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cagekit/geometry/offset.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/render/scene.hpp"
#include "cagekit/two_finger/capture_range.hpp"
#include "cagekit/two_finger/caging.hpp"
#include "cagekit/two_finger/disk_capture.hpp"
#include "cagekit/two_finger/disk_fingers.hpp"
#include "cagekit/two_finger/unequal_disks.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

nlohmann::json range_json(const two_finger::CaptureRange& c) {
  const auto& g = c.grasp;
  return {{"kind", grasps::to_string(g.kind)},
          {"contact_a", {g.finger[0].contacts.at(0).x, g.finger[0].contacts.at(0).y}},
          {"contact_b", {g.finger[1].contacts.at(0).x, g.finger[1].contacts.at(0).y}},
          {"grasp_distance", c.grasp_distance},
          {"range", {c.lo, std::isfinite(c.hi) ? nlohmann::json(c.hi) : nlohmann::json("inf")}},
          {"limited_by_collision", c.limited_by_collision},
          {"critical_distance_squared", c.critical_squared}};
}

// The picture: P, each immobilizing grasp with its capture range drawn on the grasp line (from
// the contacts to the finger positions at the far end of the range), and with --slice the
// second-finger positions b that cage together with a, as a raster of EXACT query verdicts at
// cell centres (a picture of exact answers; the raster itself is display only).
void write_two_finger_svg(const std::string& file, const std::string& path, const Polygon& p,
                          const two_finger::CagingQuery& q, const std::vector<two_finger::CaptureRange>& ranges,
                          const std::optional<Point2>& slice, int resolution) {
  render::Scene scene;
  scene.polygon = p.vertices();
  scene.title = std::filesystem::path(path).stem().string() + " \u2014 two-finger cages";
  auto sq = render::line_layer("squeezing capture range", "#c0392b", 2.5);
  auto st = render::line_layer("stretching capture range", "#1e8449", 2.5);
  auto contacts = render::area_layer("immobilizing grasp contacts", "#111111", 1.0, "#222222");
  const double dot = 0.006 * p.bbox().diagonal();
  auto square = [](double x0, double y0, double x1, double y1) {
    return std::vector<Point2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  for (const auto& c : ranges) {
    const Point2 u = c.grasp.finger[0].contacts.at(0), v = c.grasp.finger[1].contacts.at(0);
    auto& layer = c.grasp.kind == grasps::GraspKind::squeezing ? sq : st;
    if (std::isfinite(c.far_a.x) && c.hi > c.lo) {
      layer.curves.push_back({u, c.far_a});
      layer.curves.push_back({v, c.far_b});
    }
    contacts.curves.push_back(square(u.x - dot, u.y - dot, u.x + dot, u.y + dot));
    contacts.curves.push_back(square(v.x - dot, v.y - dot, v.x + dot, v.y + dot));
  }
  if (slice) {
    auto in_sq = render::area_layer("b caging with a: squeezing (exact verdicts on a raster)", "#f1948a", 0.75);
    auto in_st = render::area_layer("b caging with a: stretching", "#82e0aa", 0.75);
    const auto& bb = p.bbox();
    const double m = 0.15 * bb.diagonal();
    const double x0 = bb.xmin - m, y0 = bb.ymin - m, w = bb.xmax - bb.xmin + 2 * m, h = bb.ymax - bb.ymin + 2 * m;
    const double cell = std::max(w, h) / resolution;
    const int nx = static_cast<int>(std::ceil(w / cell)), ny = static_cast<int>(std::ceil(h / cell));
    for (int j = 0; j < ny; ++j) {
      // Run-length rectangles per row keep the file small.
      int run_start = -1, run_kind = 0;
      auto flush = [&](int i_end) {
        if (run_start < 0 || run_kind == 0) return;
        auto poly = square(x0 + run_start * cell, y0 + j * cell, x0 + i_end * cell, y0 + (j + 1) * cell);
        (run_kind == 1 ? in_sq : in_st).curves.push_back(poly);
      };
      for (int i = 0; i <= nx; ++i) {
        int kind = 0;
        if (i < nx) {
          const Point2 b{x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell};
          if (p.locate(b) >= 0 && !(b == *slice)) {
            const auto r = q.query(*slice, b);
            if (r.caging) kind = r.kind == two_finger::CageKind::stretching ? 2 : 1;
          }
        }
        if (kind != run_kind) {
          flush(i);
          run_start = i;
          run_kind = kind;
        }
      }
    }
    if (!in_sq.curves.empty()) scene.curves.push_back(in_sq);
    if (!in_st.curves.empty()) scene.curves.push_back(in_st);
    scene.fingers = {*slice};
  }
  for (auto* layer : {&sq, &st, &contacts})
    if (!layer->curves.empty()) scene.curves.push_back(*layer);
  write_text_file(file, render::render_scene_svg(scene));
}


// ---- Disk fingers (equal radii) ----------------------------------------------------------

constexpr const char* kDiskCagingSetUnavailable =
    "the caging sets of disk fingers (cells of F_R x F_R with their critical distances) are not built: there is no "
    "exact cell structure of P_R = P + D_R (its offset edges are generally irrational, its cells are not convex); "
    "single placements are decided by `cagekit query --radius R` (docs/two-finger.md, \"Disk fingers\")";

nlohmann::json bounds_json(double lo, double hi) {
  return {lo, std::isfinite(hi) ? nlohmann::json(hi) : nlohmann::json(nullptr)};
}

nlohmann::json disk_range_json(const two_finger::DiskCaptureRange& c) {
  const auto& g = c.grasp;
  nlohmann::json contacts_a = nlohmann::json::array(), contacts_b = nlohmann::json::array();
  for (const auto& q : g.finger[0].contacts) contacts_a.push_back({q.x, q.y});
  for (const auto& q : g.finger[1].contacts) contacts_b.push_back({q.x, q.y});
  nlohmann::json j = {
      {"kind", grasps::to_string(g.kind)},
      {"centre_a", {g.finger[0].centre.x, g.finger[0].centre.y}},
      {"centre_b", {g.finger[1].centre.x, g.finger[1].centre.y}},
      {"contacts_a", contacts_a},
      {"contacts_b", contacts_b},
      {"grasp_distance", c.grasp_distance},
      {"grasp_distance_exact", c.grasp_distance_exact.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.grasp_distance_exact)},
      {"start", {{"a", {c.start_a.x, c.start_a.y}}, {"b", {c.start_b.x, c.start_b.y}}, {"width", c.start_width}}},
      {"decider", {{"verdict", c.start_verdict == two_finger::DiskVerdict::caging       ? "caging"
                               : c.start_verdict == two_finger::DiskVerdict::not_caging ? "not-caging"
                                                                                         : "undecided"},
                   {"method", c.decider_method}}},
      {"critical_distance_bounds", c.critical_infinite ? nlohmann::json({nullptr, nullptr}) : bounds_json(c.critical.lo, c.critical.hi)},
      {"critical_distance_exact", c.critical_exact.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.critical_exact)},
      {"critical_infinite", c.critical_infinite},
      {"collision", c.collision ? nlohmann::json({{"width_bounds", {c.collision_lo, c.collision_hi}}, {"exact", c.collision_exact}})
                                : nlohmann::json(nullptr)},
      {"end", two_finger::to_string(c.end)},
      {"limited_by", c.limited_by}};
  if (c.end != two_finger::RangeEnd::unknown) {
    // The open interval of centre distances that cage; the far end enclosed by far_bounds.
    const nlohmann::json far_lo = std::isfinite(c.far_lo) ? nlohmann::json(c.far_lo) : nlohmann::json("inf");
    const nlohmann::json far_hi = std::isfinite(c.far_hi) ? nlohmann::json(c.far_hi) : nlohmann::json(nullptr);
    j["range"] = c.squeezing ? nlohmann::json({c.grasp_distance, far_lo}) : nlohmann::json({far_hi, c.grasp_distance});
    j["far_bounds"] = {far_lo, far_hi};
    j["far_exact"] = c.far_exact.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.far_exact);
  } else {
    j["range"] = nullptr;
  }
  if (!c.status.empty()) j["status"] = c.status;
  return j;
}

std::vector<Point2> circle_polygon(const Point2& c, double r, int k = 40) {
  std::vector<Point2> out;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return out;
}

struct DiskSliceTally {
  std::size_t caging = 0, not_caging = 0, undecided = 0, inadmissible = 0;
};

// The picture for disk fingers: P, ∂P_R (the certified outer 64-gon bound, display), each
// immobilizing grasp's finger disks and its capture range on the grasp line (centre to the far
// end's lower enclosure), and with --slice the second-finger centres decided by the
// DiskFingerDecider at raster cell centres: caging / not caging / undecided (decided verdicts at
// sample points, never an exact region).
DiskSliceTally write_disk_svg(const std::string& file, const std::string& path, const Polygon& p, double r,
                              const two_finger::DiskFingerDecider& decider,
                              const std::vector<two_finger::DiskCaptureRange>& ranges,
                              const std::optional<Point2>& slice, int resolution) {
  DiskSliceTally tally;
  render::Scene scene;
  scene.polygon = p.vertices();
  scene.radius = 0;
  scene.title = std::filesystem::path(path).stem().string() + " \u2014 two disk fingers, R = " + std::to_string(r);
  const auto outer = certified_offset(p, r, 64, OffsetSide::outer);
  if (outer.polygon) {
    auto pr = render::line_layer("\u2202P_R (certified outer 64-gon bound, display)", "#555555", 1.0, "4 3");
    pr.closed = true;
    pr.curves.push_back(outer.polygon->vertices());
    scene.curves.push_back(pr);
  }
  auto sq = render::line_layer("squeezing capture range (centres)", "#c0392b", 2.5);
  auto st = render::line_layer("stretching capture range (centres)", "#1e8449", 2.5);
  auto disks = render::area_layer("finger disks at the immobilizing grasps", "#34495e", 0.35, "#111111");
  for (const auto& c : ranges) {
    const Point2 u = c.grasp.finger[0].centre, v = c.grasp.finger[1].centre;
    disks.curves.push_back(circle_polygon(u, r));
    disks.curves.push_back(circle_polygon(v, r));
    if (c.end == two_finger::RangeEnd::unknown) continue;
    auto& layer = c.squeezing ? sq : st;
    layer.curves.push_back({u, c.far_a});
    layer.curves.push_back({v, c.far_b});
  }
  if (slice) {
    const Exact r2 = to_exact(r) * to_exact(r);
    auto lc = render::area_layer("b decided caging with a (decider verdicts at raster cell centres)", "#f1948a", 0.75);
    auto ln = render::area_layer("b decided not caging", "#d6eaf8", 0.6);
    auto lu = render::area_layer("b undecided by the decider", "#f7dc6f", 0.9);
    const auto& bb = p.bbox();
    const double m = 0.15 * bb.diagonal() + r;
    const double x0 = bb.xmin - m, y0 = bb.ymin - m, w = bb.xmax - bb.xmin + 2 * m, h = bb.ymax - bb.ymin + 2 * m;
    const double cell = std::max(w, h) / resolution;
    const int nx = static_cast<int>(std::ceil(w / cell)), ny = static_cast<int>(std::ceil(h / cell));
    auto square = [](double xa, double ya, double xb, double yb) {
      return std::vector<Point2>{{xa, ya}, {xb, ya}, {xb, yb}, {xa, yb}};
    };
    for (int j = 0; j < ny; ++j) {
      int run_start = -1, run_kind = 0;
      auto flush = [&](int i_end) {
        if (run_start < 0 || run_kind == 0) return;
        auto poly = square(x0 + run_start * cell, y0 + j * cell, x0 + i_end * cell, y0 + (j + 1) * cell);
        (run_kind == 1 ? lc : run_kind == 2 ? ln : lu).curves.push_back(poly);
      };
      for (int i = 0; i <= nx; ++i) {
        int kind = 0;
        if (i < nx) {
          const Point2 b{x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell};
          if (!p.admits_disk(b, r2) || b == *slice) {
            ++tally.inadmissible;
          } else {
            const auto d = decider.decide({*slice, b});
            if (d.verdict == two_finger::DiskVerdict::caging) {
              kind = 1;
              ++tally.caging;
            } else if (d.verdict == two_finger::DiskVerdict::not_caging) {
              kind = 2;
              ++tally.not_caging;
            } else {
              kind = 3;
              ++tally.undecided;
            }
          }
        }
        if (kind != run_kind) {
          flush(i);
          run_start = i;
          run_kind = kind;
        }
      }
    }
    for (auto* layer : {&ln, &lc, &lu})
      if (!layer->curves.empty()) scene.curves.push_back(*layer);
    scene.fingers = {*slice};
    scene.radius = r;
  }
  for (auto* layer : {&disks, &sq, &st})
    if (!layer->curves.empty()) scene.curves.push_back(*layer);
  write_text_file(file, render::render_scene_svg(scene));
  return tally;
}

std::string fmt_end(double v) {
  if (std::isinf(v)) return "inf";
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

void run_two_finger_disks(const std::string& path, const Polygon& p, double r, bool json, const std::string& svg,
                          const std::optional<Point2>& slice, int resolution, const std::vector<int>& sides) {
  const auto t0 = std::chrono::steady_clock::now();
  auto secs = [](std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  };
  const auto equilibrium = grasps::equilibrium_grasps(p, r, r);
  const auto immobilizing = grasps::immobilizing_grasps(p, r, r);
  const double t_grasps = secs(t0);
  for (const auto& why : equilibrium.skipped) std::cerr << "note: grasp enumeration skipped: " << why << "\n";
  const auto t1 = std::chrono::steady_clock::now();
  two_finger::DiskFingerOptions dopt;
  if (!sides.empty()) dopt.sides = sides;
  const two_finger::DiskFingerDecider decider(p, r, dopt);
  const auto ranges = two_finger::disk_capture_ranges(p, r, decider, immobilizing);
  const double t_ranges = secs(t1);
  const auto t2 = std::chrono::steady_clock::now();
  const auto cage = two_finger::disk_cageability(p, r, decider, equilibrium, ranges);
  const double t_cage = secs(t2);
  const auto t3 = std::chrono::steady_clock::now();
  DiskSliceTally tally;
  if (!svg.empty()) tally = write_disk_svg(svg, path, p, r, decider, ranges, slice, resolution);
  const double t_svg = secs(t3);
  const double total = secs(t0);
  std::size_t n_sq = 0, n_st = 0;
  for (const auto& c : ranges) (c.squeezing ? n_sq : n_st)++;
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& L : decider.levels())
    levels.push_back({{"sides", L.sides},
                      {"inner_vertices", L.inner_vertices},
                      {"outer_vertices", L.outer_vertices},
                      {"inner_gap", L.inner_gap},
                      {"outer_gap", L.outer_gap}});
  nlohmann::json jr = nlohmann::json::array();
  for (const auto& c : ranges) jr.push_back(disk_range_json(c));
  nlohmann::json j = {
      {"vertices", p.size()},
      {"fingers", "disk"},
      {"radius", r},
      {"cageable", cage.answer == two_finger::Cageability::unknown ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(cage.answer == two_finger::Cageability::yes)},
      {"cageable_status", two_finger::to_string(cage.answer)},
      {"cageable_reason", cage.reason},
      {"parallel_edges", cage.parallel_edges},
      {"immobilizing_grasps", cage.immobilizing},
      {"immobilizing_squeezing", n_sq},
      {"immobilizing_stretching", n_st},
      {"equilibrium_families", cage.families},
      {"families_certified_caging", cage.family_cages},
      {"grasp_enumeration_skipped", equilibrium.skipped.size()},
      {"capture_ranges", jr},
      {"caging_set", {{"available", false}, {"reason", kDiskCagingSetUnavailable}}},
      {"decider_levels", levels},
      {"seconds", {{"grasps", t_grasps}, {"capture_ranges", t_ranges}, {"cageability", t_cage}, {"svg", t_svg}, {"total", total}}}};
  if (slice)
    j["slice"] = {{"a", {slice->x, slice->y}},
                  {"resolution", resolution},
                  {"caging", tally.caging},
                  {"not_caging", tally.not_caging},
                  {"undecided", tally.undecided},
                  {"inadmissible", tally.inadmissible},
                  {"note", "decider verdicts at raster cell centres (display), not an exact region"}};
  if (json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "two disk fingers of radius " << r << " (points against P_R = P + D_R)\n"
            << "cageable by two disk fingers: " << two_finger::to_string(cage.answer) << " (" << cage.reason << ")\n"
            << "immobilizing grasps of P_R: " << cage.immobilizing << " (" << n_sq << " squeezing, " << n_st
            << " stretching); equilibrium families on parallel sides: " << cage.families << "\n"
            << "caging sets: not available for disk fingers (no exact cell structure of P_R; use `cagekit query "
               "--radius R` for placements)\n"
            << "time: " << total << " s (grasps " << t_grasps << " s, capture ranges " << t_ranges << " s)\n";
  if (slice)
    std::cout << "slice at (" << slice->x << ", " << slice->y << "): " << tally.caging << " cells decided caging, "
              << tally.not_caging << " not caging, " << tally.undecided << " undecided (decider verdicts at cell "
              << "centres, not an exact region)\n";
  std::cout << "capture ranges (finger centre distances w; 'exact' = an exact number, 'bounds' = a certified "
               "enclosure of the far end):\n";
  for (const auto& c : ranges) {
    const auto& g = c.grasp;
    std::cout << "  " << grasps::to_string(g.kind) << " at centres (" << g.finger[0].centre.x << ", "
              << g.finger[0].centre.y << ") | (" << g.finger[1].centre.x << ", " << g.finger[1].centre.y
              << "), distance " << c.grasp_distance
              << (c.grasp_distance_exact.empty() ? "" : " = " + c.grasp_distance_exact) << ": ";
    if (c.end == two_finger::RangeEnd::unknown) {
      std::cout << "range unknown (" << c.status << ")\n";
      continue;
    }
    // Exact: the exact number; bounds: its certified enclosure [lo, hi].
    // ("algebraic": a snapped equilibrium-grasp distance with a finger at a concave vertex of
    // P_R, identified exactly but without a closed form here: shown with its enclosure).
    const std::string encl = c.far_lo == c.far_hi ? fmt_end(c.far_lo)
                                                  : "[" + fmt_end(c.far_lo) + ", " + fmt_end(c.far_hi) + "]";
    // A collision end is shown by its (tight) enclosure, its exact form after the range.
    const bool snapped_end = c.limited_by == "critical distance";
    const std::string far = c.end != two_finger::RangeEnd::exact || c.far_exact.empty() ? encl
                            : !snapped_end ? fmt_end(c.far_lo)
                            : c.far_exact == "algebraic" ? "an algebraic number in " + encl
                                                         : c.far_exact;
    if (c.squeezing)
      std::cout << "caged for w in (" << c.grasp_distance << ", " << far << ")";
    else
      std::cout << "caged for w in (" << far << ", " << c.grasp_distance << ")";
    std::cout << " [" << two_finger::to_string(c.end)
              << (c.end == two_finger::RangeEnd::exact && !snapped_end ? ": " + c.far_exact : std::string())
              << "; ends at the " << c.limited_by << "]\n";
  }
}


// Unequal radii r != s (thesis chapter 3; docs/two-finger.md, "Unequal radii"): the equilibrium
// and immobilizing grasps of P with disks r (finger a) and s (finger b) are exact
// (src/grasps/); cageability follows from the theorems that hold for any radii; capture ranges
// need the critical distances of F_r x F_s along each grasp line, which no exact structure here
// computes (the point-finger structure over two obstacle polygons is not implemented), so each
// range is reported unknown, with the decider's verdict at the pulled-back start placement.
void run_two_finger_unequal(const Polygon& p, double r, double s, bool json) {
  const auto t0 = std::chrono::steady_clock::now();
  auto secs = [](std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
  };
  const auto equilibrium = grasps::equilibrium_grasps(p, r, s);
  const auto immobilizing = grasps::immobilizing_grasps(p, r, s);
  const double t_grasps = secs(t0);
  for (const auto& why : equilibrium.skipped) std::cerr << "note: grasp enumeration skipped: " << why << "\n";
  std::size_t n_imm = 0, n_sq = 0, n_st = 0, families = 0;
  for (const auto& g : equilibrium.grasps) families += g.family.has_value();
  for (const auto& g : immobilizing.grasps) {
    if (g.family) continue;
    ++n_imm;
    (g.kind == grasps::GraspKind::squeezing ? n_sq : n_st)++;
  }
  std::string cageable = "unknown", why;
  if (n_imm > 0) {
    cageable = "yes";
    why = "an immobilizing grasp exists; pulled back by a tiny clearance it cages (thesis 3.2.2)";
  } else if (p.is_convex()) {
    cageable = "no";
    why = "convex polygon: two disks of any radii never cage it";
  } else {
    why = "no immobilizing grasp, but for r != s the converse (Lemma 3.2.6, cageable iff immobilizable) "
          "is not applied here";
  }
  const auto t1 = std::chrono::steady_clock::now();
  const two_finger::UnequalDiskDecider decider(p, r, s);
  const Exact r2 = to_exact(r) * to_exact(r), s2 = to_exact(s) * to_exact(s);
  const std::string range_reason =
      "capture ranges of unequal disks need the critical distances of F_r x F_s along the grasp line "
      "(asymmetric point-finger structure over P + D_r and P + D_s: not implemented); query single "
      "placements with `cagekit query --radius R --radius2 S`";
  nlohmann::json jr = nlohmann::json::array();
  std::ostringstream lines;
  for (const auto& g : immobilizing.grasps) {
    if (g.family) continue;
    const Point2 c0 = g.finger[0].centre, c1 = g.finger[1].centre;
    // Pulled back: apart for squeezing, together for stretching, by 1e-6 of the grasp distance.
    const double sign = g.kind == grasps::GraspKind::squeezing ? 1.0 : -1.0;
    const double ex = c0.x - c1.x, ey = c0.y - c1.y, t = 1e-6 * sign;
    const Point2 a0{c0.x + t * ex, c0.y + t * ey}, b0{c1.x - t * ex, c1.y - t * ey};
    std::string verdict = "not admissible", method = "the pulled-back start placement penetrates P";
    if (p.admits_disk(a0, r2) && p.admits_disk(b0, s2)) {
      const auto d = decider.decide(a0, b0);
      verdict = d.verdict == two_finger::DiskVerdict::caging       ? "caging"
                : d.verdict == two_finger::DiskVerdict::not_caging ? "not-caging"
                                                                   : "undecided";
      method = d.method;
    }
    jr.push_back({{"kind", grasps::to_string(g.kind)},
                  {"centres", {{c0.x, c0.y}, {c1.x, c1.y}}},
                  {"grasp_distance", g.distance.value},
                  {"grasp_distance_exact", g.distance.exact_text},
                  {"start", {{a0.x, a0.y}, {b0.x, b0.y}}},
                  {"start_verdict", verdict},
                  {"start_method", method},
                  {"end", "unknown"},
                  {"status", range_reason}});
    lines << "  " << grasps::to_string(g.kind) << " at centres (" << c0.x << ", " << c0.y << ") | (" << c1.x << ", "
          << c1.y << "), distance " << g.distance.value
          << (g.distance.exact_text.empty() ? "" : " = " + g.distance.exact_text) << ": range unknown; pulled-back start "
          << verdict << " (" << method << ")\n";
  }
  const double t_starts = secs(t1);
  const double total = secs(t0);
  if (json) {
    nlohmann::json j = {
        {"vertices", p.size()},
        {"fingers", "disk"},
        {"radius", r},
        {"radius2", s},
        {"cageable", cageable == "unknown" ? nlohmann::json(nullptr) : nlohmann::json(cageable == "yes")},
        {"cageable_status", cageable},
        {"cageable_reason", why},
        {"immobilizing_grasps", n_imm},
        {"immobilizing_squeezing", n_sq},
        {"immobilizing_stretching", n_st},
        {"equilibrium_grasps", equilibrium.grasps.size()},
        {"equilibrium_families", families},
        {"grasp_enumeration_skipped", equilibrium.skipped.size()},
        {"capture_ranges", jr},
        {"caging_set", {{"available", false}, {"reason", "unequal radii: no exact cell structure of F_r x F_s"}}},
        {"seconds", {{"grasps", t_grasps}, {"start_placements", t_starts}, {"total", total}}}};
    std::cout << j.dump() << "\n";
    return;
  }
  std::cout << "two disk fingers of radii r = " << r << " (finger a) and s = " << s
            << " (finger b; points against P + D_r and P + D_s)\n"
            << "cageable by these two disk fingers: " << cageable << " (" << why << ")\n"
            << "immobilizing grasps: " << n_imm << " (" << n_sq << " squeezing, " << n_st
            << " stretching); equilibrium grasps: " << equilibrium.grasps.size() << ", families on parallel sides: "
            << families << "\n"
            << "caging sets: not available for unequal radii (use `cagekit query --radius R --radius2 S` for placements)\n"
            << "time: " << total << " s (grasps " << t_grasps << " s)\n"
            << "capture ranges: unknown for unequal radii (" << range_reason << ")\n"
            << lines.str();
}

}  // namespace

void add_two_finger_command(CLI::App& app) {
  auto* sub = app.add_subcommand("two-finger", "All two-finger caging arrangements (summary)");
  auto path = std::make_shared<std::string>();
  auto r = std::make_shared<double>(0.0);
  auto s = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  sub->add_option("POLYGON", *path, "polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--radius", *r, "radius r of the first finger (default 0)");
  auto* s_opt = sub->add_option("--radius2", *s, "radius s of the second finger (default: same as --radius)");
  sub->add_flag("--json", *json, "print the summary as JSON");
  auto svg = std::make_shared<std::string>();
  auto slice = std::make_shared<std::vector<double>>();
  auto resolution = std::make_shared<int>(160);
  sub->add_option("--svg", *svg, "draw P, the immobilizing grasps with their capture ranges (and the --slice region)");
  sub->add_option("--slice", *slice, "with --svg: first finger at (ax, ay); shade the second-finger positions that cage")
      ->expected(2);
  auto* res_opt = sub->add_option("--slice-resolution", *resolution,
                                  "raster cells across the --slice picture (disk fingers: default 60)")
      ->check(CLI::Range(10, 1000))->capture_default_str();
  auto sides = std::make_shared<std::vector<int>>();
  sub->add_option("--disk-sides", *sides,
                  "disk fingers: sides k of the sandwich levels tried in order (default 32 128 512; the k = 512 level "
                  "of a polygon with a few hundred vertices costs minutes and GBs, see docs/performance.md)")
      ->check(CLI::Range(8, 4096));
  set_example(sub,
              "cagekit two-finger examples/hourglass.json --radius 0.375 --json\n"
              "  cagekit two-finger examples/hourglass.json --radius 0.25 --radius2 0.5   # unequal disks");
  sub->callback([path, r, s, s_opt, res_opt, json, svg, slice, resolution, sides] {
    const Polygon p = read_polygon(*path);
    parse_radius(*r, "--radius");
    const double s_val = s_opt->count() > 0 ? *s : *r;
    parse_radius(s_val, "--radius2");
    if (s_opt->count() > 0 && s_val != *r) {
      // Unequal radii: grasps, cageability theorems and start verdicts; no picture (the
      // renderer draws one radius) and no capture ranges (docs/two-finger.md, "Unequal radii").
      if (!svg->empty() || !slice->empty())
        throw InputError(InputErrorCode::unsupported,
                         "--svg / --slice with unequal radii (--radius2 S != --radius R): pictures draw one finger "
                         "radius; run without them, or query placements with `cagekit query --radius R --radius2 S`");
      run_two_finger_unequal(p, *r, s_val, *json);
      exit_code_slot() = kExitOk;
      return;
    }
    std::optional<Point2> slice_at;
    if (!slice->empty()) {
      slice_at = Point2{(*slice)[0], (*slice)[1]};
      const Exact r2 = to_exact(*r) * to_exact(*r);
      if (!std::isfinite(slice_at->x) || !std::isfinite(slice_at->y) || !p.admits_disk(*slice_at, r2))
        throw InputError(InputErrorCode::bad_finger,
                         *r > 0 ? "--slice finger must be a finite point whose disk of radius R does not overlap the polygon"
                                : "--slice finger must be a finite point outside the polygon");
    }
    if (*r > 0) {
      run_two_finger_disks(*path, p, *r, *json, *svg, slice_at, res_opt->count() > 0 ? *resolution : 60, *sides);
      exit_code_slot() = kExitOk;
      return;
    }
    two_finger::TwoFingerOptions opt;
    opt.radius_a = *r;
    opt.radius_b = s_val;
    const auto t0 = std::chrono::steady_clock::now();
    const auto query = two_finger::CagingQuery::build(p, opt);
    const double t_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto sum = two_finger::caging_set(query);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& st = sum.stats;
    nlohmann::json j = {{"vertices", p.size()},
                        {"cageable", sum.cageable},
                        {"fast_path", st.fast_path},
                        {"path", two_finger::to_string(st.path)},
                        {"extremal_scan",
                         {{"minimum_candidate", st.minimum_witness},
                          {"maximum_candidate", st.maximum_witness},
                          {"seconds", st.seconds_extremal_scan}}},
                        {"squeezing_nodes", sum.squeezing_nodes},
                        {"stretching_nodes", sum.stretching_nodes},
                        {"max_squeezing_critical_distance", sum.max_squeezing_critical},
                        {"complex", {{"vertices", st.vertices}, {"cells", st.cells}, {"edges", st.edges}}},
                        {"graph",
                         {{"squeezing_nodes", st.squeezing_nodes},
                          {"squeezing_events", st.squeezing_events},
                          {"stretching_nodes", st.stretching_nodes},
                          {"stretching_events", st.stretching_events},
                          {"exact_resolutions", st.exact_resolutions},
                          {"keyed_resolutions", st.keyed_resolutions},
                          {"bytes", st.bytes}}},
                        {"seconds",
                         {{"decomposition", st.seconds_decomposition},
                          {"squeezing", st.seconds_squeezing},
                          {"stretching", st.seconds_stretching},
                          {"build", t_build},
                          {"total", total}}}};
    // Capture ranges of the immobilizing grasps (point fingers; the structure refuses disks).
    const auto immobilizing = grasps::immobilizing_grasps(p, *r, s_val);
    const auto ranges = two_finger::capture_ranges(p, query, immobilizing);
    nlohmann::json jr = nlohmann::json::array();
    for (const auto& c : ranges) jr.push_back(range_json(c));
    j["capture_ranges"] = jr;
    if (!svg->empty()) write_two_finger_svg(*svg, *path, p, query, ranges, slice_at, *resolution);
    if (*json) {
      std::cout << j.dump() << "\n";
    } else {
      const char* why = "";
      switch (st.path) {
        case two_finger::BuildPath::full: why = "full structure (squeezing and stretching sweeps)"; break;
        case two_finger::BuildPath::squeezing_only:
          why = "squeezing sweep only: no maximum-grasp candidate, so no stretching cage (chapter 4)";
          break;
        case two_finger::BuildPath::stretching_only:
          why = "stretching sweep only: no minimum-grasp candidate, so no squeezing cage (chapter 4)";
          break;
        case two_finger::BuildPath::no_extremal_grasp:
          why = "no structure: no minimum or maximum grasp candidate, so no cage (chapter 4)";
          break;
        case two_finger::BuildPath::convex: why = "no structure: convex polygon"; break;
      }
      std::cout << "cageable by two point fingers: " << (sum.cageable ? "yes" : "no")
                << (st.path == two_finger::BuildPath::convex ? " (convex polygon)" : "") << "\n"
                << "path: " << why << "\n"
                << "squeezing cell pairs with cages: " << sum.squeezing_nodes << "\n"
                << "stretching vertex pairs with cages: " << sum.stretching_nodes << "\n"
                << "complex: " << st.vertices << " vertices, " << st.cells << " cells, " << st.edges
                << " edges\n"
                << "time: " << total << " s\n"
                << "immobilizing grasps with capture ranges: " << ranges.size() << "\n";
      for (const auto& c : ranges) {
        const auto& g = c.grasp;
        std::cout << "  " << grasps::to_string(g.kind) << " at (" << g.finger[0].contacts.at(0).x << ", "
                  << g.finger[0].contacts.at(0).y << ") | (" << g.finger[1].contacts.at(0).x << ", "
                  << g.finger[1].contacts.at(0).y << "), distance " << c.grasp_distance
                  << ": caged for finger distances in (" << c.lo << ", " << c.hi << ")"
                  << (c.limited_by_collision ? " [ends where a finger meets P]" : "") << "\n";
      }
    }
    exit_code_slot() = kExitOk;
  });
}

}  // namespace cagekit::cli
