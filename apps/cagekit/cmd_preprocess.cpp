// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit preprocess POLYGON --distance d -o FILE`: build the fixed-distance structure of a
// convex polygon (thesis chapter 8; convex/fixed_distance.hpp) and write it in the versioned
// JSON format of docs/formats.md, for `cagekit query POLYGON --structure FILE`.
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cagekit/convex/fixed_distance.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {

void add_preprocess_command(CLI::App& app) {
  auto* sub = app.add_subcommand("preprocess",
                                 "Build the fixed-base-distance structure of a convex polygon (thesis ch. 8)");
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto d = std::make_shared<double>(0.0);
  auto json = std::make_shared<bool>(false);
  auto opt = std::make_shared<convex::FixedDistanceOptions>();
  sub->add_option("POLYGON", *path, "convex polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--distance", *d, "the base distance d (> 0)")->required();
  sub->add_option("-o,--output", *out, "structure file to write")->required();
  sub->add_flag("--json", *json, "print the summary as JSON");
  sub->add_flag("--tree", opt->tree,
                "also build the certified subdivision of (theta, c_x) and store it (docs/convex.md; slow, "
                "answers few queries at the default budget)");
  sub->add_option("--tree-nodes", opt->tree_max_nodes, "node budget of the subdivision")
      ->capture_default_str();
  sub->add_option("--tree-tolerance", opt->tree_tolerance, "wanted certified gap per cell, relative to P's size")
      ->capture_default_str();
  set_example(sub, "cagekit preprocess docs/examples/convex-hexagon.json --distance 1.75 -o hex.cks");
  sub->callback([path, out, d, json, opt] {
    const Polygon p = read_polygon(*path);
    if (!p.is_convex())
      throw InputError(InputErrorCode::bad_parameter,
                       "preprocess: the polygon is not convex (the fixed-distance structure is for convex polygons)");
    const auto t0 = std::chrono::steady_clock::now();
    const convex::FixedDistanceStructure s(p, *d, *opt);
    const auto tree = s.tree_info();
    const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream text;
    s.save(text);
    write_text_file(*out, text.str());
    const std::size_t bytes = text.str().size();
    if (*json) {
      nlohmann::json j = {{"vertices", p.size()},          {"d", *d},
                          {"events", s.event_count()},     {"intervals", s.interval_count()},
                          {"equilibrium_curves", s.equilibrium_curve_count()},
                          {"skipped_degenerate", s.skipped()},
                          {"build_seconds", build},        {"file_bytes", bytes},
                          {"tree_nodes", tree.nodes},      {"tree_certified", tree.certified},
                          {"file", *out}};
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "n: " << p.size() << "\nd: " << *d << "\nevents: " << s.event_count()
                << "\nintervals: " << s.interval_count()
                << "\nequilibrium curves: " << s.equilibrium_curve_count() << "\nbuild time: " << build
                << " s\nfile size: " << bytes << " bytes\nfile: " << *out << "\n";
      if (tree.nodes > 0)
        std::cout << "certified subdivision: " << tree.nodes << " nodes, " << tree.certified << " certified ("
                  << tree.build_seconds << " s)\n";
      if (!s.skipped().empty())
        std::cout << "note: " << s.skipped().size()
                  << " degenerate equilibrium families: queries that need the exact path use the direct algorithm\n";
    }
    exit_code_slot() = kExitOk;
  });
}

}  // namespace cagekit::cli
