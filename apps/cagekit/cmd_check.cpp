// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit check POLYGON [--radius R] [--radius2 S] [--json] [--witness] [--budget S]
// [--max-cells N] [--max-levels L]`: the certifying search in SE(2) for each arrangement read
// from stdin (line format: ../shared/reference/cli-contract.md; soundness: docs/certifier.md).
// --radius2 (an extension): two-finger lines with finger a of radius R and finger b of radius S
// (thesis chapter 3, r != s); a three-finger line is then invalid.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cagekit/certify/escape_search.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/render/scene.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {

namespace {

// FILE for the first picture, FILE-k.svg (before the extension) for the k-th.
std::string numbered_path(const std::string& file, std::size_t k) {
  if (k == 1) return file;
  const std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + "-" + std::to_string(k) + p.extension().string())).string();
}

void write_check_svg(const std::string& file, const std::string& polygon_path, const Polygon& polygon,
                     const std::vector<Point2>& fingers, double radius, const certify::SearchResult& r) {
  render::Scene scene;
  scene.polygon = polygon.vertices();
  scene.radius = radius;
  scene.fingers = fingers;
  add_free_space_pockets(scene, polygon, radius);
  scene.title = std::filesystem::path(polygon_path).stem().string() + ": " + certify::to_string(r.verdict);
  if (r.verdict == certify::CageVerdict::not_caging) {
    for (const auto& q : r.escape_path) scene.escape.push_back({q.x, q.y, q.theta});
    scene.title += " (verified escape, " + std::to_string(r.escape_path.size()) + " poses)";
  } else if (r.verdict == certify::CageVerdict::caging && r.level >= 0) {
    std::ostringstream os;
    os << " (flood closed at cell " << r.cell_size_xy << " x " << r.cell_size_theta << " rad)";
    scene.title += os.str();
  }
  const std::string svg =
      scene.escape.empty() ? render::render_scene_svg(scene) : render::render_escape_filmstrip_svg(scene);
  write_text_file(file, svg);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto* sub = app.add_subcommand("check", "Certifying search in SE(2): caging / not-caging / unknown per arrangement on stdin");
  struct Args {
    std::string path;
    double radius = 0;
    double radius2 = 0;
    bool json = false;
    bool witness = false;
    std::string svg;
    certify::SearchOptions options;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("POLYGON", a->path, "polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--radius", a->radius, "finger radius (0: point fingers)")->capture_default_str();
  auto* radius2_opt = sub->add_option(
      "--radius2", a->radius2,
      "radius S of the second finger (two-finger lines only; default: --radius); the first finger has --radius");
  sub->add_flag("--json", a->json, "one JSON object per line with resolution, cells, seconds");
  sub->add_flag("--witness", a->witness, "with --json: include the escape poses [x, y, theta]");
  sub->add_option("--svg", a->svg,
                  "draw each arrangement's verdict: the escape motion as a filmstrip (not-caging), or the "
                  "placement (caging/unknown); the first arrangement goes to FILE, the k-th to FILE-k.svg");
  sub->add_option("--budget", a->options.time_limit_seconds,
                  "time limit in seconds per arrangement (<= 0: none)")->capture_default_str();
  // An unsigned option would otherwise take "-5" as a huge count.
  const CLI::Validator at_least_one(
      [](std::string& v) {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        return end != v.c_str() && *end == '\0' && x >= 1 ? std::string() : "must be an integer >= 1, got " + v;
      },
      "INT>=1");
  sub->add_option("--max-cells", a->options.max_cells, "cell budget per arrangement")
      ->check(at_least_one)
      ->capture_default_str();
  sub->add_option("--max-levels", a->options.max_levels, "resolution levels (each halves the cell size)")
      ->check(at_least_one)
      ->capture_default_str();
  set_example(sub,
              "echo '-40 0 40 0' | cagekit check glyph_U.json --radius 1 --json\n"
              "  echo '-40 0 40 0' | cagekit check glyph_U.json --radius 1 --radius2 0.5   # unequal disks");
  sub->callback([a, radius2_opt] {
    const Polygon polygon = read_polygon(a->path);
    const Exact r2a = parse_radius(a->radius);
    const bool unequal = radius2_opt->count() > 0 && a->radius2 != a->radius;
    const Exact r2b = unequal ? parse_radius(a->radius2, "--radius2") : r2a;
    // Lines are parsed against the smaller radius; each finger is then checked with its own.
    const Exact r2 = r2a < r2b ? r2a : r2b;
    if (unequal && !a->svg.empty())
      throw InputError(InputErrorCode::unsupported, "--svg draws one finger radius: it cannot be combined with --radius2");
    if (a->options.max_levels < 1 || a->options.max_cells < 1)
      throw InputError(InputErrorCode::bad_parameter, "--max-levels and --max-cells must be >= 1");
    std::size_t drawn = 0;
    // Progress for long runs, on stderr and only when it is a terminal (CLI conventions).
    std::size_t arrangement = 0;
    if (stderr_is_terminal()) {
      a->options.progress = [&arrangement](const certify::SearchProgress& pr) {
        std::cerr << "\rcheck: arrangement " << arrangement << ", level " << pr.level << ", "
                  << pr.cells_explored << " cells, " << static_cast<int>(pr.seconds) << " s   " << std::flush;
        return true;
      };
    }
    exit_code_slot() = run_batch(std::cin, std::cout, polygon, r2, a->json, [&](const std::vector<Point2>& fingers) {
      ++arrangement;
      std::vector<double> radii(fingers.size(), a->radius);
      if (unequal) {
        if (fingers.size() != 2)
          throw InputError(InputErrorCode::bad_finger, "--radius2 applies to two-finger lines only");
        radii[1] = a->radius2;
        for (std::size_t k = 0; k < 2; ++k)
          if (!polygon.admits_disk(fingers[k], k == 0 ? r2a : r2b))
            throw InputError(InputErrorCode::bad_finger,
                             std::string("finger ") + (k == 0 ? "a" : "b") + " penetrates the polygon (" +
                                 (k == 0 ? "--radius" : "--radius2") + ")",
                             static_cast<long>(k));
      }
      const certify::SearchResult r = certify::certify_cage(polygon, fingers, radii, a->options);
      if (a->options.progress) std::cerr << "\r\033[K" << std::flush;
      Verdict v;
      v.verdict = certify::to_string(r.verdict);
      if (!a->svg.empty()) write_check_svg(numbered_path(a->svg, ++drawn), a->path, polygon, fingers, a->radius, r);
      if (a->json) {
        v.detail["level"] = r.level;
        v.detail["cell_size_xy"] = r.cell_size_xy;
        v.detail["cell_size_theta"] = r.cell_size_theta;
        v.detail["cells"] = r.cells_explored;
        v.detail["seconds"] = r.seconds;
        v.detail["reason"] = r.reason;
        v.detail["escape_poses"] = r.escape_path.size();
        if (a->witness) {
          nlohmann::json poses = nlohmann::json::array();
          for (const auto& p : r.escape_path) poses.push_back({p.x, p.y, p.theta});
          v.detail["escape_path"] = poses;
        }
      }
      return v;
    });
  });
}

}  // namespace cagekit::cli
