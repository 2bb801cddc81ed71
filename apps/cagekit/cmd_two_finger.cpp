// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit two-finger POLYGON [--radius R] [--radius2 S] [--json]`: all two-finger caging
// arrangements (thesis Theorem 3.3.3), summarized: cageable at all, reported squeezing and
// stretching nodes, sizes and timings.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/render/scene.hpp"
#include "cagekit/two_finger/capture_range.hpp"
#include "cagekit/two_finger/caging.hpp"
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
  render::CurveLayer sq{"squeezing capture range", {}, {}, false, render::SwatchKind::line};
  sq.style.stroke = "#c0392b";
  sq.style.stroke_px = 2.5;
  render::CurveLayer st{"stretching capture range", {}, {}, false, render::SwatchKind::line};
  st.style.stroke = "#1e8449";
  st.style.stroke_px = 2.5;
  render::CurveLayer contacts{"immobilizing grasp contacts", {}, {}, true, render::SwatchKind::area};
  contacts.style.fill = "#111111";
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
    render::CurveLayer in_sq{"b caging with a: squeezing (exact verdicts on a raster)", {}, {}, true, render::SwatchKind::area};
    in_sq.style.fill = "#f1948a";
    in_sq.style.fill_opacity = 0.75;
    in_sq.style.stroke = "none";
    render::CurveLayer in_st{"b caging with a: stretching", {}, {}, true, render::SwatchKind::area};
    in_st.style.fill = "#82e0aa";
    in_st.style.fill_opacity = 0.75;
    in_st.style.stroke = "none";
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
  sub->add_option("--slice-resolution", *resolution, "raster cells across the --slice picture")
      ->check(CLI::Range(10, 1000))->capture_default_str();
  set_example(sub, "cagekit two-finger examples/hourglass.json --json");
  sub->callback([path, r, s, s_opt, json, svg, slice, resolution] {
    const Polygon p = read_polygon(*path);
    parse_radius(*r, "--radius");
    const double s_val = s_opt->count() > 0 ? *s : *r;
    parse_radius(s_val, "--radius2");
    if (*r > 0 || s_val > 0)
      // The exact structure of P ⊕ D_r is not built (docs/two-finger.md, "Disk fingers"); single
      // placements are decided exactly by the certified sandwich of `query --radius`.
      throw InputError(InputErrorCode::unsupported,
                       "two-finger with disk fingers (--radius/--radius2 > 0): the caging structure of P ⊕ D_R is not "
                       "built; `cagekit query POLYGON --radius R` decides disk-finger placements exactly (certified "
                       "sandwich, docs/two-finger.md \"Disk fingers\")");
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
    std::optional<Point2> slice_at;
    if (!slice->empty()) {
      slice_at = Point2{(*slice)[0], (*slice)[1]};
      if (!std::isfinite(slice_at->x) || !std::isfinite(slice_at->y) || p.locate(*slice_at) < 0)
        throw InputError(InputErrorCode::bad_finger, "--slice finger must be a finite point outside the polygon");
    }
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
