// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit grasps POLYGON --radius R [--radius2 S] [--json] [--all]`: two-finger immobilizing
// grasps (default) or all two-finger equilibrium grasps (--all) with disk fingers
// (docs/grasps.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/grasps/equilibrium.hpp"
#include "cagekit/grasps/immobilization.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/render/scene.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

using grasps::FeatureKind;
using grasps::TwoFingerGrasp;

std::string qtext(const Exact& q) {
  return q.get_den() == 1 ? q.get_num().get_str() : q.get_num().get_str() + "/" + q.get_den().get_str();
}

nlohmann::json point_json(const Point2& p) { return nlohmann::json::array({p.x, p.y}); }

nlohmann::json finger_json(const grasps::FingerPlacement& f) {
  nlohmann::json j;
  j["radius"] = f.radius;
  nlohmann::json feats = nlohmann::json::array();
  for (const auto& c : f.features) {
    nlohmann::json fj = {{"kind", c.kind == FeatureKind::vertex ? "vertex" : "edge"}, {"index", c.index}};
    if (c.kind == FeatureKind::edge) fj["side"] = {c.side_first, c.side_last};
    feats.push_back(fj);
  }
  j["features"] = feats;
  nlohmann::json cs = nlohmann::json::array();
  for (const auto& p : f.contacts) cs.push_back(point_json(p));
  j["contacts"] = cs;
  j["centre"] = point_json(f.centre);
  if (f.contact_exact) j["contact_exact"] = {qtext(f.contact_exact->x), qtext(f.contact_exact->y)};
  if (f.centre_exact) j["centre_exact"] = {qtext(f.centre_exact->x), qtext(f.centre_exact->y)};
  return j;
}

nlohmann::json grasp_json(const TwoFingerGrasp& g) {
  nlohmann::json j;
  j["kind"] = grasps::to_string(g.kind);
  j["immobilizing"] = g.immobilizing;
  j["local_minimum"] = g.local_minimum;
  j["local_maximum"] = g.local_maximum;
  j["strict"] = g.strict;
  j["distance"] = g.distance.value;
  nlohmann::json d = {{"text", g.distance.exact_text}, {"closed_form", g.distance.closed_form}};
  if (g.distance.closed_form) {
    d["contact_squared"] = qtext(g.distance.contact_squared);
    d["radius_sign"] = g.distance.radius_sign;
  }
  j["distance_exact"] = d;
  j["fingers"] = {finger_json(g.finger[0]), finger_json(g.finger[1])};
  if (g.family) {
    // Exact rational ends (open, at corners of P) or algebraic ends (closed, where a disk
    // starts touching another part of P): then only the value is given.
    j["family"] = {{"t_lo", g.family->t_lo_exact ? nlohmann::json(qtext(g.family->t_lo)) : nlohmann::json("algebraic")},
                   {"t_hi", g.family->t_hi_exact ? nlohmann::json(qtext(g.family->t_hi)) : nlohmann::json("algebraic")},
                   {"t_lo_value", g.family->t_lo_value},
                   {"t_hi_value", g.family->t_hi_value},
                   {"contact0_ends", {point_json(g.family->contact0_ends[0]), point_json(g.family->contact0_ends[1])}},
                   {"contact1_ends", {point_json(g.family->contact1_ends[0]), point_json(g.family->contact1_ends[1])}}};
  }
  return j;
}

std::string feature_text(const grasps::FingerPlacement& f) {
  std::ostringstream os;
  for (std::size_t i = 0; i < f.features.size(); ++i) {
    if (i) os << "+";
    os << (f.features[i].kind == FeatureKind::vertex ? "v" : "e") << f.features[i].index;
  }
  os << " @(" << f.centre.x << ", " << f.centre.y << ")";
  return os.str();
}

}  // namespace

namespace {

// A picture of the listed grasps: the segment between the two finger centres of each grasp
// (squeezing and stretching in their own layers), the finger disks, and P ⊕ D_r.
void write_grasps_svg(const std::string& file, const std::string& polygon_path, const Polygon& p,
                      double r, double s, const std::vector<const TwoFingerGrasp*>& shown) {
  render::Scene scene;
  scene.polygon = p.vertices();
  scene.radius = std::max(r, s);
  scene.show_offset = scene.radius > 0;
  auto squeeze = render::line_layer("squeezing grasp (centre to centre)", "#c0392b", 1.6);
  auto stretch = render::line_layer("stretching grasp (centre to centre)", "#1e8449", 1.6, "5 3");
  auto disks = render::area_layer("finger disk", "#e74c3c", 0.35, "#922b21");
  for (const TwoFingerGrasp* g : shown) {
    const Point2 a = g->finger[0].centre, b = g->finger[1].centre;
    (g->kind == grasps::GraspKind::squeezing ? squeeze : stretch).curves.push_back({a, b});
    for (const auto& f : g->finger) {
      // A point finger is drawn as a small disk of 0.4 % of the picture's diagonal.
      const double rad = f.radius > 0 ? f.radius : 0.004 * p.bbox().diagonal();
      std::vector<Point2> circle;
      for (int k = 0; k < 32; ++k)
        circle.push_back({f.centre.x + rad * std::cos(k * M_PI / 16), f.centre.y + rad * std::sin(k * M_PI / 16)});
      disks.curves.push_back(circle);
    }
  }
  for (auto* layer : {&squeeze, &stretch, &disks})
    if (!layer->curves.empty()) scene.curves.push_back(*layer);
  scene.title = std::filesystem::path(polygon_path).stem().string() + " \u2014 " +
                std::to_string(shown.size()) + " grasps";
  write_text_file(file, render::render_scene_svg(scene));
}

}  // namespace

void add_grasps_command(CLI::App& app) {
  auto* sub = app.add_subcommand("grasps", "Two-finger immobilizing (or all equilibrium) grasps with disk fingers");
  auto path = std::make_shared<std::string>();
  auto r = std::make_shared<double>(0.0);
  auto s = std::make_shared<double>(-1.0);
  auto json = std::make_shared<bool>(false);
  auto all = std::make_shared<bool>(false);
  sub->add_option("POLYGON", *path, "polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--radius,-r", *r, "radius of finger 0 (0: point fingers)");
  auto* s_opt = sub->add_option("--radius2", *s, "radius of finger 1 (default: the same as --radius)");
  sub->add_flag("--json", *json, "print the grasps as one JSON object");
  sub->add_flag("--all", *all, "list all equilibrium grasps, not only the immobilizing ones");
  auto svg = std::make_shared<std::string>();
  sub->add_option("--svg", *svg, "also draw the listed grasps (segments between the finger centres) to this SVG file");
  set_example(sub, "cagekit grasps part.json --radius 0.5 --all --json");
  sub->callback([path, r, s, s_opt, json, all, svg] {
    parse_radius(*r, "--radius");
    const bool given = s_opt->count() > 0;
    if (given) parse_radius(*s, "--radius2");
    const double s_value = given ? *s : *r;
    const Polygon p = read_polygon(*path);
    const grasps::GraspSet eq = grasps::equilibrium_grasps(p, *r, s_value);
    std::size_t squeezing = 0, stretching = 0, families = 0, immobilizing = 0;
    for (const auto& g : eq.grasps) {
      (g.kind == grasps::GraspKind::squeezing ? squeezing : stretching) += 1;
      families += g.family.has_value();
      immobilizing += g.immobilizing;
    }
    for (const auto& line : eq.skipped) std::cerr << "note: " << line << "\n";
    std::vector<const TwoFingerGrasp*> shown;
    for (const auto& g : eq.grasps)
      if (*all || g.immobilizing) shown.push_back(&g);
    if (!svg->empty()) write_grasps_svg(*svg, *path, p, *r, s_value, shown);
    if (*json) {
      nlohmann::json j;
      j["vertices"] = p.size();
      j["radius"] = *r;
      j["radius2"] = s_value;
      j["equilibrium"] = eq.grasps.size();
      j["squeezing"] = squeezing;
      j["stretching"] = stretching;
      j["families"] = families;
      j["immobilizing"] = immobilizing;
      j["listed"] = *all ? "all" : "immobilizing";
      nlohmann::json list = nlohmann::json::array();
      for (const auto* g : shown) list.push_back(grasp_json(*g));
      j["grasps"] = list;
      j["skipped"] = eq.skipped;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "vertices: " << p.size() << "\nradii: " << *r << " " << s_value
                << "\nequilibrium grasps: " << eq.grasps.size() << " (squeezing " << squeezing
                << ", stretching " << stretching << ", families " << families << ")"
                << "\nimmobilizing grasps: " << immobilizing << "\n";
      std::size_t k = 0;
      for (const auto* g : shown) {
        std::cout << "#" << k++ << " " << grasps::to_string(g->kind)
                  << (g->immobilizing ? " immobilizing" : "") << (g->family ? " family" : "")
                  << (g->local_minimum ? " min" : "") << (g->local_maximum ? " max" : "")
                  << " d=" << g->distance.value << " (" << g->distance.exact_text << ") "
                  << feature_text(g->finger[0]) << " | " << feature_text(g->finger[1]);
        if (g->family)
          std::cout << " t in " << (g->family->t_lo_exact ? "(" : "[") << g->family->t_lo_value << ", "
                    << g->family->t_hi_value << (g->family->t_hi_exact ? ")" : "]");
        std::cout << "\n";
      }
    }
    exit_code_slot() = kExitOk;
  });
}

}  // namespace cagekit::cli
