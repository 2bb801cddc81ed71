// SPDX-License-Identifier: GPL-3.0-or-later
// `cagekit canonical POLYGON --distance d [--svg out.svg] [--json]`: the canonical arrangement
// space of a convex polygon with base fingers at (0,0) and (d,0) (thesis chapter 6): critical
// angles, the touched-edge sequence with exact events, surface patches, triangular borders
// and two-finger equilibrium curves; the (x, theta) projection as in figures 6.14 and 6.18.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cagekit/convex/canonical.hpp"
#include "cagekit/convex/equilibrium.hpp"
#include "cagekit/convex/translation.hpp"
#include "cagekit/geometry/errors.hpp"
#include "cagekit/geometry/polygon_io.hpp"
#include "cagekit/convex/caging_curve.hpp"
#include "cagekit/render/svg.hpp"
#include "caging_set_convex.hpp"
#include "cli_common.hpp"
#include "commands.hpp"

namespace cagekit::cli {
namespace {

using namespace cagekit::convex;

struct CanonicalArgs {
  std::string path;
  double distance = 0;
  std::string svg;
  bool json = false;
  int samples = 720;  // drawing resolution over the full circle of orientations
  double width = 900;
  std::vector<double> at;     // optional orientation alpha: report P[alpha]
  std::vector<double> third;  // optional third finger (x, y) at P[alpha]
  bool caging_set = false;    // with --at: K(alpha) and C(alpha)
  std::string caging_svg;     // with --at: draw C(alpha) shaded, K bold
  std::size_t columns = 96;   // x samples of the traced K
  bool exact_curve = false;   // with --at: K(alpha) as exact pieces and break points
  std::string exact_svg;      // with --at: draw the exact K(alpha)
};

// P[alpha], C(alpha) shaded, K(alpha) bold, the fingers (thesis frame).
std::string draw_caging_set(const ConvexCagingSet& cs, const std::vector<double>& third, double width) {
  render::SvgCanvas cv;
  cv.set_title("caging set C(alpha) (shaded) and caging curve K(alpha) (bold)");
  const render::Style poly = render::fill_style("#d8d8d8", 1.0, "#333333");
  cv.layer("polygon");
  cv.polygon(cs.polygon, poly);
  const render::Style reg = render::fill_style("#7fb3e6", 0.8);
  const render::Style k = render::line_style("#0b3d91", 2.6);
  cv.layer("caging_set");
  for (const auto& r : cs.regions) cv.polygon(r, reg);
  cv.layer("caging_curve");
  for (const auto& c : cs.curve) cv.polyline(c, k);
  cv.layer("fingers");
  render::MarkerStyle m;
  cv.marker({0, 0}, m);
  cv.marker({to_double(cs.d), 0}, m);
  if (third.size() == 2) {
    render::MarkerStyle t;
    t.fill = "#c0392b";
    cv.marker({third[0], third[1]}, t);
  }
  cv.legend({render::SwatchKind::area, poly, {}, "P[alpha]"});
  cv.legend({render::SwatchKind::area, reg, {}, "C(alpha) (traced by exact membership)"});
  cv.legend({render::SwatchKind::line, k, {}, "K(alpha)"});
  return cv.to_svg(width);
}

std::string q_str(const Exact& v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

nlohmann::json root_json(const OrientationRoot& r) {
  return {{"alpha", r.alpha()}, {"t", r.infinite ? nlohmann::json("inf") : nlohmann::json(r.t_double())},
          {"exact", r.describe()}};
}

// Orientation ranges of an interval as doubles (to > from; may exceed pi when wrapping).
std::pair<double, double> alpha_range(const CanonicalSpace& cs, const CanonicalInterval& iv) {
  double a = cs.events()[iv.from_event].angle.alpha();
  double b = cs.events()[iv.to_event].angle.alpha();
  if (b <= a) b += 2 * M_PI;
  return {a, b};
}

double reduce(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

std::string draw(const CanonicalSpace& cs, const std::vector<EquilibriumCurve>& curves, const CanonicalArgs& args) {
  const Polygon& P = cs.polygon();
  const std::size_t n = P.size();
  const double d = cs.distance_double();
  struct Sample {
    double alpha;
    std::vector<double> x;  // world x of every vertex of P[alpha]
  };
  // Sample the defined intervals.
  std::vector<std::vector<Sample>> per_interval(cs.intervals().size());
  double xmin = 0, xmax = d;
  for (std::size_t i = 0; i < cs.intervals().size(); ++i) {
    const auto& iv = cs.intervals()[i];
    if (!iv.defined) continue;
    const auto [a, b] = alpha_range(cs, iv);
    const int k = std::max(3, static_cast<int>(std::ceil(args.samples * (b - a) / (2 * M_PI))));
    for (int j = 0; j <= k; ++j) {
      const double al = a + (b - a) * (j == 0 ? 1e-9 : j == k ? 1 - 1e-9 : double(j) / k);
      const Orientation o = Orientation::from_alpha(reduce(al));
      if (cs.interval_of(o) != i) continue;
      const auto cp = canonical_placement(P, cs.distance(), o);
      if (!cp) continue;
      Sample s{al, {}};
      for (const auto& v : cp->vertices) {
        s.x.push_back(to_double(v.x));
        xmin = std::min(xmin, s.x.back());
        xmax = std::max(xmax, s.x.back());
      }
      per_interval[i].push_back(std::move(s));
    }
  }
  const double span = std::max(xmax - xmin, d);
  const double ys = 0.6 * span / M_PI;  // world y per radian: the picture is about 1.2 wide per high
  auto pt = [&](double x, double alpha) { return Point2{x, ys * alpha}; };

  render::SvgCanvas cv;
  cv.set_title("Canonical arrangement space, (x, θ) projection, d = " + render::format_number(d));
  cv.include(render::Bounds{xmin, -ys * M_PI, xmax, ys * M_PI, false});

  render::Style frame;
  frame.stroke = "#bbbbbb";
  frame.stroke_px = 0.8;
  cv.layer("frame");
  for (double a : {-M_PI, M_PI}) cv.polyline({pt(xmin, a), pt(xmax, a)}, frame);
  render::Style fingers = frame;
  fingers.dash_px = "2 3";
  fingers.stroke = "#555555";
  cv.polyline({pt(0, -M_PI), pt(0, M_PI)}, fingers);
  cv.polyline({pt(d, -M_PI), pt(d, M_PI)}, fingers);
  render::TextStyle ts;
  ts.size_px = 11;
  ts.anchor = "start";
  ts.dx_px = 4;
  ts.dy_px = 3;
  for (int k = -2; k <= 2; ++k) {
    static const char* lab[] = {"-π", "-π/2", "0", "π/2", "π"};
    cv.text(pt(xmin, k * M_PI / 2), std::string("θ = ") + lab[k + 2], ts);
  }
  render::TextStyle tb = ts;
  tb.anchor = "middle";
  tb.dx_px = 0;
  tb.dy_px = -14;
  cv.text(pt(0, -M_PI), "x = 0 (b1)", tb);
  cv.text(pt(d, -M_PI), "x = d (b2)", tb);

  // Event lines: touched edges change (gray), critical angles (red).
  render::Style evs = frame;
  evs.stroke = "#cccccc";
  evs.stroke_px = 0.6;
  render::Style crit = frame;
  crit.stroke = "#c0392b";
  crit.stroke_px = 1.0;
  crit.dash_px = "5 3";
  cv.layer("events");
  for (const auto& e : cs.events()) {
    bool is_crit = false, is_touch = false;
    for (auto k : e.kinds) {
      is_crit |= k == EventKind::critical;
      is_touch |= k == EventKind::b1_vertex || k == EventKind::b2_vertex;
    }
    if (is_crit) cv.polyline({pt(xmin, e.angle.alpha()), pt(xmax, e.angle.alpha())}, crit);
    else if (is_touch) cv.polyline({pt(xmin, e.angle.alpha()), pt(xmax, e.angle.alpha())}, evs);
  }

  // Loci of the upper-chain vertices (gray) and the triangular borders (bold).
  render::Style locus;
  locus.stroke = "#999999";
  locus.stroke_px = 0.8;
  render::Style border;
  border.stroke = "#1f3a93";
  border.stroke_px = 2.4;
  auto polylines = [&](std::size_t i, std::size_t vtx, const render::Style& st) {
    std::vector<Point2> line;
    double last = 0;
    for (const auto& s : per_interval[i]) {
      const double a = reduce(s.alpha);
      if (!line.empty() && a < last) {  // wrapped through pi
        cv.polyline(line, st);
        line.clear();
      }
      line.push_back(pt(s.x[vtx], a));
      last = a;
    }
    if (line.size() >= 2) cv.polyline(line, st);
  };
  cv.layer("vertex loci");
  for (std::size_t i = 0; i < cs.intervals().size(); ++i) {
    const auto& iv = cs.intervals()[i];
    if (!iv.defined) continue;
    std::vector<bool> up(n, false);
    for (std::size_t e : iv.upper_edges) up[e] = up[(e + 1) % n] = true;
    for (std::size_t v = 0; v < n; ++v)
      if (up[v]) polylines(i, v, locus);
  }
  cv.layer("triangular borders");
  const auto borders = cs.triangular_borders();
  for (const auto& b : borders) polylines(b.interval, b.vertex, border);
  // Horizontal border pieces where a border jumps at an event, and at critical angles.
  for (std::size_t i = 0; i < cs.intervals().size(); ++i) {
    const std::size_t j = (i + 1) % cs.intervals().size();
    const auto& A = per_interval[i];
    const auto& B = per_interval[j];
    long la = -1, ra = -1, lb = -1, rb = -1;
    for (const auto& b : borders) {
      if (b.interval == i) (b.left ? la : ra) = static_cast<long>(b.vertex);
      if (b.interval == j) (b.left ? lb : rb) = static_cast<long>(b.vertex);
    }
    const double a = cs.events()[cs.intervals()[i].to_event].angle.alpha();
    if (la >= 0 && !A.empty()) {
      const double xl0 = A.back().x[la], xr0 = A.back().x[ra];
      if (lb < 0 || B.empty()) cv.polyline({pt(xl0, a), pt(xr0, a)}, border);
      else {
        cv.polyline({pt(xl0, a), pt(B.front().x[lb], a)}, border);
        cv.polyline({pt(xr0, a), pt(B.front().x[rb], a)}, border);
      }
    } else if (lb >= 0 && !B.empty()) {
      cv.polyline({pt(B.front().x[lb], a), pt(B.front().x[rb], a)}, border);
    }
  }

  // Two-finger equilibrium curves (enclosing side only, Lemma 6.3.7).
  render::Style eq1;
  eq1.stroke = "#27ae60";
  eq1.stroke_px = 1.6;
  eq1.dash_px = "7 4";
  render::Style eq2 = eq1;
  eq2.stroke = "#d35400";
  eq2.dash_px = "2 3";
  cv.layer("equilibrium curves");
  for (const auto& c : curves)
    for (const auto& pc : c.pieces) {
      if (!pc.enclosing_side) continue;
      double a = pc.from.alpha(), b = pc.to.alpha();
      if (b <= a) b += 2 * M_PI;
      const int k = std::max(3, static_cast<int>(std::ceil(args.samples * (b - a) / (2 * M_PI))));
      std::vector<Point2> line;
      double last = 0;
      for (int j = 0; j <= k; ++j) {
        const double al = reduce(a + (b - a) * double(j) / k);
        const Orientation o = Orientation::from_alpha(al);
        const ExactPoint2 p = curve_point(c, cs.distance(), o);
        // Lemma 6.3.7: only the part vertically above the triangular patches matters; draw
        // that part (display only: a double-precision test on the sampled orientation).
        bool shown = false;
        if (const auto iv = cs.interval_of(o); iv && !cs.intervals()[*iv].triangular_edges.empty()) {
          if (const auto cp = canonical_placement(P, cs.distance(), o)) {
            const auto& tri = cs.intervals()[*iv].triangular_edges;
            for (std::size_t e : tri) {
              const auto& A = cp->vertices[e];
              const auto& B = cp->vertices[(e + 1) % n];
              const double ax = to_double(A.x), bx = to_double(B.x), px = to_double(p.x);
              if (px <= std::max(ax, bx) && px >= std::min(ax, bx)) {
                const double yt = to_double(A.y) + (to_double(B.y) - to_double(A.y)) * (px - ax) / (bx - ax);
                shown = to_double(p.y) >= yt;
              }
            }
          }
        }
        if (!shown) {
          if (line.size() >= 2) cv.polyline(line, c.base_finger == 1 ? eq1 : eq2);
          line.clear();
          continue;
        }
        if (!line.empty() && al < last) {
          cv.polyline(line, c.base_finger == 1 ? eq1 : eq2);
          line.clear();
        }
        line.push_back(pt(to_double(p.x), al));
        last = al;
      }
      if (line.size() >= 2) cv.polyline(line, c.base_finger == 1 ? eq1 : eq2);
    }

  render::LegendEntry le;
  le.kind = render::SwatchKind::line;
  le.style = locus, le.label = "upper-chain vertex loci";
  cv.legend(le);
  le.style = border, le.label = "triangular borders";
  cv.legend(le);
  le.style = eq1, le.label = "two-finger equilibrium (b1), above triangular patches";
  cv.legend(le);
  le.style = eq2, le.label = "two-finger equilibrium (b2), above triangular patches";
  cv.legend(le);
  le.style = crit, le.label = "critical angles";
  cv.legend(le);
  le.style = evs, le.label = "touched edges change";
  cv.legend(le);
  return cv.to_svg(args.width);
}

}  // namespace

void add_canonical_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "canonical", "Canonical arrangement space of a convex polygon with base fingers at (0,0), (d,0)");
  auto a = std::make_shared<CanonicalArgs>();
  sub->add_option("POLYGON", a->path, "convex polygon file (JSON, WKT or GeoJSON)")->required();
  sub->add_option("--distance,-d", a->distance, "distance d between the base fingers")->required();
  sub->add_option("--svg", a->svg, "write the (x, theta) projection to this SVG file");
  sub->add_flag("--json", a->json, "print the summary as JSON");
  sub->add_option("--samples", a->samples, "drawing resolution over the circle of orientations (default 720)");
  sub->add_option("--width", a->width, "SVG width in pixels (default 900)");
  sub->add_option("--at", a->at, "report the canonical placement P[alpha] at this orientation (radians; "
                                 "the exact orientation used is t = tan(alpha/2) rounded to a double)")
      ->expected(1);
  sub->add_option("--third", a->third, "with --at: third finger X Y; report vertical enclosure (6.3.1) and "
                                       "whether it blocks escape by translation (Lemma 7.3.1)")
      ->expected(2);
  sub->add_flag("--caging-set", a->caging_set,
                "with --at: the caging set C(alpha) and caging curve K(alpha) of P[alpha] (exact "
                "membership, Lemma 7.4.2; K traced by bisection for reports); with --third also the "
                "exact verdict of that finger");
  sub->add_option("--caging-svg", a->caging_svg, "with --at: draw C(alpha) shaded and K(alpha) bold");
  sub->add_option("--columns", a->columns, "x samples of the traced K(alpha) (default 96)");
  sub->add_flag("--exact-curve", a->exact_curve,
                "with --at: K(alpha) exactly: pieces (curve kind, inducing features, polynomials) "
                "and break points as isolated algebraic numbers (docs/convex.md)");
  sub->add_option("--exact-svg", a->exact_svg, "with --at: draw the exact K(alpha) and C(alpha)");
  set_example(sub, "cagekit canonical hexagon.json --distance 1.2 --svg canonical.svg --json");
  sub->callback([a] {
    const Polygon P = read_polygon(a->path);
    if (!P.is_convex())
      throw InputError(InputErrorCode::bad_parameter, "canonical: the polygon is not convex");
    if (a->samples < 8 || a->samples > 100000)
      throw InputError(InputErrorCode::bad_parameter, "--samples must be in [8, 100000]");
    const CanonicalSpace cs(P, a->distance);
    std::vector<std::string> skipped;
    EquilibriumOptions eo;
    eo.skip_degenerate = true;
    const auto curves = two_finger_equilibrium_curves(cs, eo, &skipped);
    const auto patches = cs.patches();
    std::size_t tri = 0;
    for (const auto& p : patches) tri += p.triangular;

    nlohmann::json j;
    j["vertices"] = P.size();
    j["distance"] = a->distance;
    j["critical_angles"] = nlohmann::json::array();
    for (const auto& r : cs.critical_angles()) j["critical_angles"].push_back(root_json(r));
    j["events"] = nlohmann::json::array();
    for (const auto& e : cs.events()) {
      nlohmann::json ej = root_json(e.angle);
      ej["kinds"] = nlohmann::json::array();
      for (auto k : e.kinds) ej["kinds"].push_back(to_string(k));
      ej["causes"] = e.causes;
      if (e.vertex_b1 >= 0) ej["vertex_b1"] = e.vertex_b1;
      if (e.vertex_b2 >= 0) ej["vertex_b2"] = e.vertex_b2;
      j["events"].push_back(ej);
    }
    // The touched-edge sequence: maximal runs of defined intervals with the same (e1, e2).
    j["touched_edges"] = nlohmann::json::array();
    for (const auto& iv : cs.intervals()) {
      if (!iv.defined) continue;
      auto& seq = j["touched_edges"];
      if (!seq.empty() && seq.back()["e1"] == iv.e1 && seq.back()["e2"] == iv.e2 &&
          seq.back()["to_event"] == iv.from_event) {
        seq.back()["to_event"] = iv.to_event;
        seq.back()["to_alpha"] = cs.events()[iv.to_event].angle.alpha();
        continue;
      }
      seq.push_back({{"e1", iv.e1}, {"e2", iv.e2}, {"from_event", iv.from_event}, {"to_event", iv.to_event},
                     {"from_alpha", cs.events()[iv.from_event].angle.alpha()},
                     {"to_alpha", cs.events()[iv.to_event].angle.alpha()}, {"sample_t", q_str(iv.sample_t)}});
    }
    {  // the sequence is cyclic: join the last run with the first across alpha = pi
      auto& seq = j["touched_edges"];
      if (seq.size() > 1 && seq.front()["e1"] == seq.back()["e1"] && seq.front()["e2"] == seq.back()["e2"] &&
          seq.back()["to_event"] == seq.front()["from_event"]) {
        seq.back()["to_event"] = seq.front()["to_event"];
        seq.back()["to_alpha"] = seq.front()["to_alpha"];
        seq.erase(seq.begin());
      }
    }
    std::size_t pieces = 0, enclosing = 0;
    for (const auto& c : curves)
      for (const auto& p : c.pieces) ++pieces, enclosing += p.enclosing_side;
    j["intervals"] = cs.intervals().size();
    j["patches"] = {{"total", patches.size()}, {"triangular", tri}};
    j["triangular_border_pieces"] = cs.triangular_borders().size();
    j["equilibrium_curves"] = {{"curves", curves.size()}, {"pieces", pieces},
                               {"enclosing_pieces", enclosing}, {"skipped_degenerate", skipped}};
    if (!a->third.empty() && a->at.empty())
      throw InputError(InputErrorCode::bad_parameter, "--third needs --at");
    if ((a->caging_set || !a->caging_svg.empty()) && a->at.empty())
      throw InputError(InputErrorCode::bad_parameter, "--caging-set / --caging-svg need --at");
    if ((a->exact_curve || !a->exact_svg.empty()) && a->at.empty())
      throw InputError(InputErrorCode::bad_parameter, "--exact-curve / --exact-svg need --at");
    if (!a->at.empty()) {
      const Orientation o = Orientation::from_alpha(a->at[0]);
      nlohmann::json pj = {{"alpha", o.alpha()}, {"t", q_str(o.t)}};
      const auto cp = canonical_placement(P, cs.distance(), o);
      pj["defined"] = cp.has_value();
      if (cp) {
        pj["cos"] = q_str(cp->placement.cos);
        pj["sin"] = q_str(cp->placement.sin);
        pj["translation"] = {q_str(cp->placement.translation.x), q_str(cp->placement.translation.y)};
        pj["touched1"] = to_string(cp->touched1);
        pj["touched2"] = to_string(cp->touched2);
        pj["base_diameter"] = to_double(cp->base_diameter);
        pj["lower_base_y"] = to_double(cp->lower_base_y);
        pj["upper_base_y"] = to_double(cp->upper_base_y);
        nlohmann::json vs = nlohmann::json::array();
        for (const auto& v : cp->vertices) vs.push_back({to_double(v.x), to_double(v.y)});
        pj["vertices"] = vs;
        if (!a->third.empty()) {
          if (!std::isfinite(a->third[0]) || !std::isfinite(a->third[1]))
            throw InputError(InputErrorCode::bad_finger, "--third: non-finite coordinate");
          const ExactPoint2 c{Exact(a->third[0]), Exact(a->third[1])};
          if (segment_meets_interior(P, cp->placement, c, c))
            throw InputError(InputErrorCode::bad_finger, "--third: the finger is inside P[alpha]");
          const EnclosureReport er = vertical_enclosure(P, cp->placement, cs.distance(), c);
          pj["third"] = {{"encloses", er.encloses}, {"triangle", er.triangle},
                         {"vertically_above", er.c_vertically_above},
                         {"above_upper_base_line", c.y >= cp->upper_base_y},
                         {"blocks_translation", blocks_translation(P, cp->placement, cs.distance(), c)}};
        }
        if (a->caging_set || !a->caging_svg.empty()) {
          if (a->columns < 2 || a->columns > 100000)
            throw InputError(InputErrorCode::bad_parameter, "--columns must be in [2, 100000]");
          CagingCurveOptions co;
          co.columns = a->columns;
          const CagingSolver solver(P, a->distance, co);
          if (!a->third.empty()) {
            const ExactPoint2 c{Exact(a->third[0]), Exact(a->third[1])};
            const CanonicalDecision dec = solver.decide_canonical(o, c);
            pj["third"]["caging"] = to_string(dec.verdict);
            pj["third"]["caging_reason"] = dec.reason;
          }
          const ConvexCagingSet set = solver.caging_set(cp->placement);
          nlohmann::json sj = {{"area", set.area}, {"columns", set.columns.size()},
                               {"decisions", set.decisions},
                               {"model", "exact membership per probe (Lemma 7.4.2 walk); K traced by "
                                         "bisection at sampled x: a picture, not exact break points"}};
          sj["pieces"] = nlohmann::json::array();
          for (const auto& pc : set.pieces)
            sj["pieces"].push_back({{"x_from", set.columns[pc.first_column].x},
                                    {"x_to", set.columns[pc.first_column + pc.column_count - 1].x},
                                    {"columns", pc.column_count}, {"witness", pc.witness}});
          nlohmann::json kj = nlohmann::json::array();
          for (const auto& c : set.curve) {
            nlohmann::json line = nlohmann::json::array();
            for (const auto& q : c) line.push_back({q.x, q.y});
            kj.push_back(line);
          }
          sj["curve"] = kj;
          j["caging_set"] = sj;
          if (!a->caging_svg.empty()) write_text_file(a->caging_svg, draw_caging_set(set, a->third, a->width));
        }
        if (a->exact_curve || !a->exact_svg.empty()) {
          const CagingSolver solver(P, a->distance);
          const ExactCagingCurve k = solver.exact_caging_curve(o);
          j["exact_caging_curve"] = exact_curve_json(k);
          if (!a->exact_svg.empty()) write_text_file(a->exact_svg, draw_exact_curve(k, a->distance, a->width));
        }
      }
      j["placement"] = pj;
    }
    if (!a->svg.empty()) {
      const std::string svg = draw(cs, curves, *a);
      write_text_file(a->svg, svg);
    }
    if (a->json) {
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "critical angles: " << j["critical_angles"].size() << "\n";
      for (const auto& r : cs.critical_angles())
        std::cout << "  alpha = " << r.alpha() << "  (t = " << r.t_double() << "; exact root with --json)\n";
      std::cout << "events: " << cs.events().size() << "\nintervals: " << cs.intervals().size()
                << "\ntouched-edge runs: " << j["touched_edges"].size() << "\n";
      for (const auto& s : j["touched_edges"])
        std::cout << "  alpha in (" << s["from_alpha"].get<double>() << ", " << s["to_alpha"].get<double>()
                  << "): e1 = edge " << s["e1"] << ", e2 = edge " << s["e2"] << "\n";
      std::cout << "surface patches: " << patches.size() << " (" << tri << " triangular)\n"
                << "two-finger equilibrium curves: " << curves.size() << " (" << pieces << " pieces)\n";
      if (!skipped.empty()) std::cout << "not modelled (degenerate families): " << skipped.size() << "\n";
      if (j.contains("placement")) std::cout << "placement: " << j["placement"].dump() << "\n";
      if (j.contains("caging_set")) {
        const auto& sj = j["caging_set"];
        std::cout << "caging set: area " << sj["area"].get<double>() << " (traced, " << sj["columns"]
                  << " columns, " << sj["decisions"] << " exact decisions)\n";
        for (const auto& pc : sj["pieces"])
          std::cout << "  K over x in [" << pc["x_from"].get<double>() << ", " << pc["x_to"].get<double>()
                    << "]: " << pc["witness"].get<std::string>() << "\n";
      }
      if (j.contains("exact_caging_curve")) {
        const auto& kj = j["exact_caging_curve"];
        std::cout << "exact caging curve: " << kj["pieces"].size() << " pieces"
                  << (kj["exact"].get<bool>() ? " (all break points exact, piece sequence certified)"
                                              : kj["sequence_certified"].get<bool>() ? " (some break points only bracketed)"
                                                                                     : " (piece sequence not certified)")
                  << ", area " << kj["area"].get<double>() << "\n";
        for (std::size_t i = 0; i < kj["pieces"].size(); ++i)
          std::cout << "  x in [" << kj["breaks"][i]["x"].get<double>() << ", " << kj["breaks"][i + 1]["x"].get<double>()
                    << "]: " << kj["pieces"][i]["kind"].get<std::string>() << " ("
                    << kj["pieces"][i]["features"].get<std::string>() << ")\n";
      }
      if (!a->exact_svg.empty()) std::cout << "wrote " << a->exact_svg << "\n";
      if (!a->caging_svg.empty()) std::cout << "wrote " << a->caging_svg << "\n";
      if (!a->svg.empty()) std::cout << "wrote " << a->svg << "\n";
    }
    exit_code_slot() = kExitOk;
  });
}

}  // namespace cagekit::cli
