// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit caging-set POLYGON --base ax ay bx by`: the three-finger caging set C(a, b) of
// thesis chapter 5: the exact arrangement of the equilibrium curves E_P(a, b) and ∂P, its faces
// labelled by the placement oracle (three_finger::PlacementDecider), K(a, b), the caging area
// (docs/three-finger.md). `--curves-only` prints the equilibrium curves alone.
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/render/scene.hpp"
#include "cagekit/three_finger/caging_set.hpp"
#include "cagekit/three_finger/equilibrium_curves.hpp"
#include "cagekit/three_finger/placement.hpp"
#include "caging_set_convex.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

using namespace three_finger;

nlohmann::json exact_json(const Exact& v) { return v.get_str(); }
nlohmann::json exact_json(const QuadNum& v) {
  if (v.is_rational()) return v.alpha().get_str();
  return {{"alpha", v.alpha().get_str()}, {"beta", v.beta().get_str()}, {"D", v.radicand().get_str()}};
}
nlohmann::json point_json(const ExactPoint2& p) { return {exact_json(p.x), exact_json(p.y)}; }
nlohmann::json point_json(const QPoint& p) { return {exact_json(p.x), exact_json(p.y)}; }

nlohmann::json feature_json(const Feature& f) {
  switch (f.kind) {
    case Feature::Kind::none: return {{"kind", "free"}};
    case Feature::Kind::vertex: return {{"kind", "vertex"}, {"index", f.index}};
    case Feature::Kind::edge: return {{"kind", "edge"}, {"index", f.index}};
  }
  return nullptr;
}

nlohmann::json root_json(const DirectionRoot& r) {
  return {{"c0", exact_json(r.c0)}, {"cx", exact_json(r.cx)}, {"cy", exact_json(r.cy)},
          {"branch", r.branch}, {"angle", r.angle}};
}

nlohmann::json curve_json(const EquilibriumCurve& c, double tol, bool with_polyline) {
  nlohmann::json j = {{"type", to_string(c.type)},
                      {"grasp", to_string(c.grasp)},
                      {"features",
                       {{"a", feature_json(c.feature_a)},
                        {"b", feature_json(c.feature_b)},
                        {"c", feature_json(c.feature_c)}}},
                      {"interval_exact", c.interval_exact}};
  nlohmann::json s;
  if (c.circle) s = {{"center", point_json(c.circle->center)}, {"radius2", exact_json(c.circle->radius2)}};
  if (c.limacon)
    s = {{"pole", point_json(c.limacon->pole)},
         {"circle_center", point_json(c.limacon->circle_center)},
         {"circle_radius2", exact_json(c.limacon->circle_radius2)},
         {"k2", exact_json(c.limacon->k2)},
         {"equation", "(|X|^2 - 2 (O - s).X)^2 = k^2 |X|^2, X = x - s"}};
  if (c.segment) s = {{"source", point_json(c.segment->source)}, {"target", point_json(c.segment->target)}};
  j["support"] = s;
  nlohmann::json p = {{"kind", c.parameter.kind == ParameterKind::direction ? "direction" : "slide"},
                      {"lo", c.parameter.lo},
                      {"hi", c.parameter.hi}};
  if (c.parameter.kind == ParameterKind::direction) {
    p["meaning"] = "polar angle of q - p (finger b minus finger a) in the frame of P, |q - p| = d";
    p["full_circle"] = c.parameter.full_circle;
    if (c.parameter.lo_root) p["lo_root"] = root_json(*c.parameter.lo_root);
    if (c.parameter.hi_root) p["hi_root"] = root_json(*c.parameter.hi_root);
  } else {
    p["meaning"] = c.parameter.slide_meaning;
    p["lo_exact"] = exact_json(*c.parameter.lo_exact);
    p["hi_exact"] = exact_json(*c.parameter.hi_exact);
  }
  j["parameter"] = p;
  if (with_polyline) {
    nlohmann::json pl = nlohmann::json::array();
    for (const Point2& q : c.polyline(tol)) pl.push_back({q.x, q.y});
    j["polyline"] = pl;
  }
  return j;
}

const char* verdict_name(PlacementVerdict v) {
  switch (v) {
    case PlacementVerdict::caging: return "caging";
    case PlacementVerdict::non_caging: return "not-caging";
    case PlacementVerdict::undecided: return "undecided";
  }
  return "undecided";
}

nlohmann::json polyline_json(const std::vector<Point2>& pl) {
  nlohmann::json j = nlohmann::json::array();
  for (const Point2& q : pl) j.push_back({q.x, q.y});
  return j;
}

// The full caging set: regions, faces, pieces, K(a, b), counts, timings.
void run_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json,
                    bool with_polyline, double tolerance, const std::string& svg,
                    double budget, bool merge_faces, bool whole_curves, bool no_clip) {
  PlacementOptions popt;
  popt.time_limit_seconds = budget;
  PlacementDecider decider(P, popt);
  PlacementOracle oracle = [&decider](const Point2& x, const Point2& y, const Point2& z) {
    return decider.decide(x, y, z).verdict;
  };
  CagingSetOptions copt;
  copt.merge_faces = merge_faces;
  copt.curve_pieces = !whole_curves;
  copt.clip_pieces = !no_clip;
  const CagingSet cs = caging_set(P, a, b, oracle, copt);
  if (!svg.empty()) {
    render::Scene scene;
    scene.polygon = P.vertices();
    scene.fingers = {a, b};
    scene.title = "caging set C(a,b): " + std::to_string(cs.counts.caging_faces) +
                  " caging faces, K(a,b) " + std::to_string(cs.caging_curve.size()) + " pieces";
    auto shade = render::area_layer("caging set C(a,b)", "#9b5de5", 0.35);
    auto undecided = render::area_layer("undecided faces", "#f4a261", 0.35);
    for (const CagingFace& f : cs.faces) {
      if (f.inside_polygon || !f.bounded) continue;
      if (f.label != PlacementVerdict::caging && f.label != PlacementVerdict::undecided) continue;
      // Outer boundary of the face (holes are other faces, drawn on top in their colour).
      auto& layer = f.label == PlacementVerdict::caging ? shade : undecided;
      layer.curves.push_back(f.outline);
    }
    auto thin = render::line_layer("equilibrium curves E_P(a,b)", "#888888", 0.6);
    auto bold = render::line_layer("caging curve K(a,b)", "#d62728", 2.5);
    for (const ArrangementPiece& pc : cs.pieces) {
      // Support arcs that carry no equilibrium piece are not drawn.
      if (pc.polygon_edge >= 0 || (pc.curves.empty() && !pc.on_caging_curve)) continue;
      (pc.on_caging_curve ? bold : thin).curves.push_back(pc.polyline);
    }
    for (auto* l : {&shade, &undecided, &thin, &bold})
      if (!l->curves.empty()) scene.curves.push_back(*l);
    write_text_file(svg, render::render_scene_svg(scene));
  }
  const auto& c = cs.counts;
  if (json) {
    nlohmann::json j;
    j["polygon"] = {{"vertices", P.size()}, {"convex", P.is_convex()}};
    j["algorithm"] = "general";
    if (!convex_fallback_reason().empty()) j["convex_path"] = convex_fallback_reason();
    j["base"] = {{a.x, a.y}, {b.x, b.y}};
    j["base_pair_cages"] = cs.base_pair_cages;
    j["caging_area"] = cs.caging_area;
    j["model"] = "exact arrangement (CGAL algebraic curves) of E_P(a,b) and the polygon; one "
                 "exact interior point per region labelled by the placement oracle";
    j["curves"] = nlohmann::json::array();
    for (const auto& cv : cs.curves) j["curves"].push_back(curve_json(cv, tolerance, with_polyline));
    j["supports"] = nlohmann::json::array();
    for (const auto& s : cs.supports)
      j["supports"].push_back({{"type", to_string(s.type)}, {"whole_curve", s.whole_curve},
                               {"equation", s.equation}, {"curves", s.curves}});
    j["pieces"] = nlohmann::json::array();
    for (const auto& pc : cs.pieces) {
      nlohmann::json q = {{"support", pc.support}, {"polygon_edge", pc.polygon_edge},
                          {"curves", pc.curves}, {"source", pc.source}, {"target", pc.target},
                          {"faces", {pc.face_left, pc.face_right}},
                          {"caging_curve", pc.on_caging_curve},
                          {"may_carry_equilibrium", pc.may_carry_equilibrium}};
      if (!pc.curves.empty()) {
        const auto& cv = cs.curves[pc.curves.front()];
        q["curve_type"] = to_string(cv.type);
        q["features"] = {{"a", feature_json(cv.feature_a)}, {"b", feature_json(cv.feature_b)},
                         {"c", feature_json(cv.feature_c)}};
      }
      if (with_polyline) q["polyline"] = polyline_json(pc.polyline);
      j["pieces"].push_back(q);
    }
    j["faces"] = nlohmann::json::array();
    for (std::size_t i = 0; i < cs.faces.size(); ++i) {
      const auto& f = cs.faces[i];
      nlohmann::json q = {{"bounded", f.bounded}, {"inside_polygon", f.inside_polygon},
                          {"area", f.area}, {"pieces", f.boundary_pieces},
                          {"curves", f.boundary_curves}};
      if (!f.inside_polygon) q["label"] = verdict_name(f.label), q["region"] = f.region;
      if (f.has_interior_point) q["interior_point"] = {f.interior_point.x, f.interior_point.y};
      j["faces"].push_back(q);
    }
    j["regions"] = nlohmann::json::array();
    for (const auto& r : cs.regions) {
      nlohmann::json q = {{"label", verdict_name(r.label)}, {"bounded", r.bounded},
                          {"faces", r.faces}, {"area", r.area}, {"method", r.method}};
      if (r.bounded) q["interior_point"] = {r.interior_point.x, r.interior_point.y};
      j["regions"].push_back(q);
    }
    j["caging_curve"] = cs.caging_curve;
    j["counts"] = {{"curves", cs.curves.size()}, {"supports", c.supports},
                   {"arrangement_vertices", c.arrangement_vertices},
                   {"arrangement_edges", c.arrangement_edges}, {"faces", c.faces},
                   {"faces_outside", c.faces_outside}, {"regions", c.regions},
                   {"oracle_calls", c.oracle_calls}, {"caging_faces", c.caging_faces},
                   {"undecided_faces", c.undecided_faces},
                   {"caging_curve_pieces", c.caging_curve_pieces},
                   {"sample_lines", c.sample_lines}, {"faces_searched", c.faces_searched},
                   {"supports_in_pieces", c.supports_in_pieces}, {"supports_whole", c.supports_whole},
                   {"piece_arcs_kept", c.piece_arcs_kept}, {"piece_arcs_dropped", c.piece_arcs_dropped},
                   {"clip_halfplanes", c.clip_halfplanes}, {"clip_dropped_outside", c.clip_dropped_outside},
                   {"clip_dropped_inside", c.clip_dropped_inside}, {"clip_pockets", c.clip_pockets},
                   {"clip_pocket_directions", c.clip_pocket_directions},
                   {"clip_dropped_pocket", c.clip_dropped_pocket},
                   {"clip_supports_dropped", c.clip_supports_dropped},
                   {"faces_sampled_by_ulps", c.faces_sampled_by_ulps}};
    const auto& t = cs.timings;
    j["timings_ms"] = {{"curves", 1e3 * t.curves}, {"arrangement", 1e3 * t.arrangement},
                       {"samples", 1e3 * t.samples}, {"polylines", 1e3 * t.polylines},
                       {"labels", 1e3 * t.labels}, {"total", 1e3 * t.total}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "curves: " << cs.curves.size() << " (supports: " << c.supports << ")\n"
              << "arrangement: " << c.arrangement_vertices << " vertices, " << c.arrangement_edges
              << " edges, " << c.faces << " faces (" << c.faces_outside << " outside P)\n"
              << "regions: " << c.regions << ", oracle calls: " << c.oracle_calls << "\n";
    if (cs.base_pair_cages) std::cout << "the base fingers alone cage P: C(a,b) = F\n";
    std::cout << "caging faces: " << c.caging_faces << ", undecided faces: " << c.undecided_faces
              << ", K(a,b) pieces: " << c.caging_curve_pieces << "\n"
              << "caging area: " << cs.caging_area << "\n";
    for (std::size_t i = 0; i < cs.regions.size(); ++i) {
      const auto& r = cs.regions[i];
      if (!r.bounded || r.label == PlacementVerdict::non_caging) continue;
      std::cout << "  region " << i << ": " << verdict_name(r.label) << ", area " << r.area
                << ", " << r.faces.size() << " faces, sample (" << r.interior_point.x << ", "
                << r.interior_point.y << ")\n";
    }
    std::cout << "CPU time: " << 1e3 * cs.timings.total << " ms (arrangement "
              << 1e3 * cs.timings.arrangement << " ms, labels " << 1e3 * cs.timings.labels
              << " ms)\n";
  }
}

}  // namespace

void add_caging_set_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "caging-set", "Three-finger caging set C(a,b) for base fingers a, b (thesis chapter 5)");
  auto path = std::make_shared<std::string>();
  auto base = std::make_shared<std::vector<double>>();
  auto json = std::make_shared<bool>(false);
  auto curves_only = std::make_shared<bool>(false);
  auto no_polyline = std::make_shared<bool>(false);
  auto tol = std::make_shared<double>(0.0);
  auto svg = std::make_shared<std::string>();
  sub->add_option("POLYGON", *path, "polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--base", *base, "base fingers: ax ay bx by")->expected(4)->required();
  sub->add_flag("--json", *json, "print the result as one JSON object");
  sub->add_flag("--curves-only", *curves_only,
                "report the equilibrium curves E_P(a,b) only (no arrangement, no labels)");
  auto budget = std::make_shared<double>(60.0);
  sub->add_option("--budget", *budget,
                  "seconds of certifying search per label, used only where the exact connectivity graph "
                  "does not apply (default 60; undecided after)");
  auto merge = std::make_shared<bool>(false);
  sub->add_flag("--merge-faces", *merge,
                "ask one label per region of faces merged across arcs that carry no equilibrium piece "
                "(fewer labels; the merge test uses double-precision polylines with a margin, "
                "docs/three-finger.md) instead of one exact label per face");
  auto whole_curves = std::make_shared<bool>(false);
  sub->add_flag("--whole-curves", *whole_curves,
                "insert the whole circles and limaçons instead of only their valid pieces (the earlier, "
                "slower arrangement; same caging set)");
  auto no_clip = std::make_shared<bool>(false);
  sub->add_flag("--no-clip", *no_clip,
                "insert the curve arcs inside P and outside the translation-escape region too (the earlier, "
                "slower arrangement; same caging set)");
  sub->add_flag("--no-polyline", *no_polyline, "omit the drawing polylines from the JSON");
  sub->add_option("--tolerance", *tol, "polyline chordal tolerance (default: diagonal/2000)");
  sub->add_option("--svg", *svg, "write a drawing of P, the base fingers and the curves (SVG)");
  auto convex_path = std::make_shared<bool>(false), general = std::make_shared<bool>(false);
  sub->add_flag("--convex", *convex_path,
                "force the convex path (thesis chapters 6-7, docs/convex.md; the default for convex polygons "
                "when it applies) and fail if it does not apply");
  sub->add_flag("--general", *general, "force the general algorithm (chapter 5) also for convex polygons");
  set_example(sub, "cagekit caging-set examples/cup.json --base 3 3 7 3.5 --json --svg cup.svg");
  sub->callback([=] {
    const Polygon P = read_polygon(*path);
    const Point2 a{(*base)[0], (*base)[1]}, b{(*base)[2], (*base)[3]};
    if (*convex_path && (*curves_only || *general))
      throw InputError(InputErrorCode::bad_parameter, "--convex excludes --curves-only and --general");
    if (!*curves_only && !*general && (P.is_convex() || *convex_path) &&
        try_convex_caging_set(P, a, b, *json, *svg, *convex_path)) {
      exit_code_slot() = kExitOk;
      return;
    }
    if (*general && P.is_convex()) convex_fallback_reason() = "not used (--general)";
    if (!*curves_only) {
      const double tolerance = *tol > 0 ? *tol : P.bbox().diagonal() / 2000;
      run_caging_set(P, a, b, *json, !*no_polyline, tolerance, *svg, *budget, *merge, *whole_curves, *no_clip);
      exit_code_slot() = kExitOk;
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    EquilibriumCurveStats stats;
    const auto curves = equilibrium_curves(P, a, b, {}, &stats);
    const auto t1 = std::chrono::steady_clock::now();
    const double tolerance = *tol > 0 ? *tol : P.bbox().diagonal() / 2000;
    std::map<std::string, int> by_type, by_grasp;
    for (const auto& c : curves) ++by_type[to_string(c.type)], ++by_grasp[to_string(c.grasp)];
    const double ms_curves = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (!svg->empty()) {
      render::Scene scene;
      scene.polygon = P.vertices();
      scene.fingers = {a, b};
      scene.title = "equilibrium curves E_P(a,b): " + std::to_string(curves.size()) + " curves";
      const std::pair<CurveType, const char*> layers[] = {{CurveType::circular_arc, "#1f77b4"},
                                                          {CurveType::segment, "#2ca02c"},
                                                          {CurveType::limacon, "#d62728"}};
      for (const auto& [type, colour] : layers) {
        auto layer = render::line_layer(std::string(to_string(type)) + "s", colour, 1.0);
        for (const auto& c : curves)
          if (c.type == type) layer.curves.push_back(c.polyline(tolerance));
        if (!layer.curves.empty()) scene.curves.push_back(std::move(layer));
      }
      write_text_file(*svg, render::render_scene_svg(scene));
    }
    if (*json) {
      nlohmann::json j;
      j["polygon"] = {{"vertices", P.size()}, {"convex", P.is_convex()}};
      j["base"] = {{a.x, a.y}, {b.x, b.y}};
      const Exact dx = Exact(b.x) - Exact(a.x), dy = Exact(b.y) - Exact(a.y);
      j["d2"] = Exact(dx * dx + dy * dy).get_str();
      j["curves"] = nlohmann::json::array();
      for (const auto& c : curves) j["curves"].push_back(curve_json(c, tolerance, !*no_polyline));
      j["counts"] = {{"curves", curves.size()}, {"by_type", by_type}, {"by_grasp", by_grasp},
                     {"families_examined", stats.families_examined},
                     {"isolated_point_families_skipped", stats.isolated_point_families_skipped},
                     {"base_pair_equilibrium", stats.base_pair_equilibrium}};
      j["faces"] = {{"status", "not computed"}, {"reason", "--curves-only"}};
      const auto t2 = std::chrono::steady_clock::now();
      j["timings_ms"] = {{"curves", ms_curves},
                         {"output", std::chrono::duration<double, std::milli>(t2 - t1).count()}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "curves: " << curves.size() << "\n";
      for (const auto& [k, v] : by_type) std::cout << "  " << k << ": " << v << "\n";
      std::cout << "by grasp type:\n";
      for (const auto& [k, v] : by_grasp) std::cout << "  " << k << ": " << v << "\n";
      if (stats.base_pair_equilibrium)
        std::cout << "note: the base fingers alone form an equilibrium grasp at distance d "
                     "(critical two-finger distance)\n";
      std::cout << "faces: not computed (--curves-only)\n";
      std::cout << "time: " << ms_curves << " ms\n";
    }
    exit_code_slot() = kExitOk;
  });
}

}  // namespace cagekit::cli
