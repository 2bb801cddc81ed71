// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit escaping-distance POLYGON [--json]`: the three-finger caging query of thesis section
// 9.5.1 for ANY base distance (convex polygons, point fingers; docs/convex.md, "Any base
// distance (chapter 9)"). Lines as for `query` ("ax ay bx by cx cy"); each is decided by
// convex::VariableDistanceStructure: vertical enclosure (Lemma 6.3.1), the canonical arrangement
// from the lower rigid translate (Lemma 6.3.2, 9.3.3), and the verdict caging iff the height of
// the third finger is below the escaping distance of the canonical arrangement.
#include <iostream>
#include <sstream>

#include "cagekit/convex/variable_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

std::string exact_str(const Exact& x) {
  Exact c = x;
  c.canonicalize();
  return c.get_str();
}
std::string point_str(const ExactPoint2& p) {
  std::ostringstream s;
  s << "(" << to_double(p.x) << ", " << to_double(p.y) << ")";
  return s.str();
}
nlohmann::json point_json(const ExactPoint2& p) {
  return {{"x", to_double(p.x)}, {"y", to_double(p.y)}, {"x_exact", exact_str(p.x)}, {"y_exact", exact_str(p.y)}};
}
const char* verdict_word(convex::CageVerdict v) {
  switch (v) {
    case convex::CageVerdict::caging: return "caging";
    case convex::CageVerdict::boundary: return "boundary";
    default: return "not-caging";
  }
}

}  // namespace

void add_escaping_distance_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "escaping-distance",
      "Convex polygon, any base distance (thesis 9.5.1): caging verdict and escaping distance of three-finger lines");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("POLYGON", *path, "convex polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_flag("--json", *json, "one JSON object per line with the escaping distance, canonical arrangement, features");
  set_example(sub, "echo '-0.8 -0.4 0.8 -0.4 -0.1 0.76' | cagekit escaping-distance docs/examples/convex-hexagon.json");
  sub->callback([path, json] {
    const Polygon p = read_polygon(*path);
    if (!p.is_convex())
      throw InputError(InputErrorCode::bad_parameter,
                       "escaping-distance: the polygon is not convex (chapter 9 is for convex polygons)");
    const convex::VariableDistanceStructure vds(p);
    const bool want_json = *json;
    auto decide = [&](const std::vector<Point2>& f) {
      if (f.size() != 3)
        throw InputError(InputErrorCode::bad_finger, "escaping-distance needs three fingers (ax ay bx by cx cy)");
      const auto r = vds.query(f[0], f[1], f[2]);
      Verdict v;
      const std::string word = verdict_word(r.verdict);
      std::ostringstream esc;
      if (r.has_escaping_distance) {
        esc << to_double(r.escape_lo);
        if (r.escape_lo == r.escape_hi) esc << " = " << exact_str(r.escape_lo);
        else esc << " in [" << to_double(r.escape_lo) << ", " << to_double(r.escape_hi) << "]";
        esc << " on " << r.escape_kind << " (" << r.escape_features << ")";
      }
      if (!want_json) {
        std::ostringstream s;
        s << word << "  height " << to_double(r.c_thesis.y);
        if (r.has_escaping_distance) s << "  escaping distance " << esc.str();
        else s << "  no escaping distance (" << r.reason << ")";
        if (r.translate)
          s << "  canonical p " << point_str(r.translate->p) << " on " << convex::to_string(r.translate->feature_p)
            << ", q " << point_str(r.translate->q) << " on " << convex::to_string(r.translate->feature_q)
            << ", c " << point_str(r.canonical_c);
        v.verdict = s.str();
        return v;
      }
      v.verdict = word;
      auto& j = v.detail;
      j["reason"] = r.reason;
      j["method"] = r.method;
      j["base_distance"] = to_double(r.d);
      j["base_distance_exact"] = exact_str(r.d);
      j["swapped"] = r.swapped;
      j["height"] = to_double(r.c_thesis.y);
      j["height_exact"] = exact_str(r.c_thesis.y);
      j["encloses"] = r.encloses;
      j["canonical"] = r.canonical;
      if (r.translate) {
        j["lower_rigid_translate"] = {{"p", point_json(r.translate->p)},
                                      {"q", point_json(r.translate->q)},
                                      {"feature_p", convex::to_string(r.translate->feature_p)},
                                      {"feature_q", convex::to_string(r.translate->feature_q)},
                                      {"edge_p", r.translate->edge_p},
                                      {"edge_q", r.translate->edge_q},
                                      {"translation", point_json(r.translate->translation)}};
        j["canonical_c"] = point_json(r.canonical_c);
      }
      if (r.has_escaping_distance) {
        j["escaping_distance"] = to_double(r.escape_lo);
        j["escaping_distance_lo"] = exact_str(r.escape_lo);
        j["escaping_distance_hi"] = exact_str(r.escape_hi);
        j["escaping_distance_exact"] = r.escape_lo == r.escape_hi;
        j["escaping_distance_description"] = esc.str();
        j["escaping_curve"] = {{"kind", r.escape_kind}, {"key", r.escape_key}, {"features", r.escape_features},
                               {"wall", r.escape_wall}};
      }
      if (r.has_squeezed)
        j["squeezed"] = {{"height", to_double(r.squeezed_height)}, {"feature", convex::to_string(r.squeezed_feature)}};
      return v;
    };
    exit_code_slot() = run_batch(std::cin, std::cout, p, Exact(0), want_json, decide);
  });
}

}  // namespace cagekit::cli
