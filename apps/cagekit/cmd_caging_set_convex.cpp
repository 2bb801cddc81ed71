// SPDX-License-Identifier: GPL-3.0-or-later
// The convex path of `cagekit caging-set`: the exact caging curve K(q') (thesis 7.4-7.5, 8.4.2)
// for base fingers given in P's frame, as JSON / text / SVG (caging_set_convex.hpp).
#include "caging_set_convex.hpp"

#include <cmath>
#include <iostream>

#include "cagekit/geometry/errors.hpp"
#include "cagekit/render/svg.hpp"
#include "cli_common.hpp"

namespace cagekit::cli {

namespace {
std::string q_string(const Exact& v) { return v.get_str(); }
}  // namespace

nlohmann::json exact_curve_json(const convex::ExactCagingCurve& k, bool with_polyline) {
  nlohmann::json j;
  j["exact"] = k.exact;
  j["sequence_certified"] = k.sequence_certified;
  j["certified_gaps"] = k.certified_gaps;
  j["uncertified_gaps"] = k.uncertified_gaps;
  if (!k.uncertified_why.empty()) j["uncertified_why"] = k.uncertified_why;
  j["model"] = k.model;
  j["swapped"] = k.swapped;
  j["area"] = k.area;
  j["column_walks"] = k.column_walks;
  j["seconds"] = {{"columns", k.seconds_columns}, {"certify", k.seconds_certify}, {"breaks", k.seconds_breaks}};
  j["breaks"] = nlohmann::json::array();
  for (const auto& b : k.breaks) {
    nlohmann::json bj = {{"exact", b.exact}, {"how", b.how}, {"x", b.x.approx},
                         {"x_enclosure", {q_string(b.x.lo), q_string(b.x.hi)}}};
    if (b.exact)
      bj["algebraic"] = {{"poly_u", b.x.poly},
                         {"u_interval", {q_string(b.x.u_lo), q_string(b.x.u_hi)}},
                         {"u_exact", b.x.u_exact},
                         {"x_num", b.x.xn},
                         {"x_den", b.x.xd}};
    else
      bj["bracket"] = {q_string(b.bracket_lo), q_string(b.bracket_hi)};
    j["breaks"].push_back(bj);
  }
  if (k.clipped) {
    // C(q) itself (Theorem 6.3.4): exact x-cells, each with its runs between two named curves
    nlohmann::json rg = nlohmann::json::array();
    auto ax = [](const convex::AlgebraicX& x) {
      return nlohmann::json{{"x", x.approx}, {"x_enclosure", {q_string(x.lo), q_string(x.hi)}},
                            {"poly_u", x.poly}, {"u_interval", {q_string(x.u_lo), q_string(x.u_hi)}},
                            {"x_num", x.xn}, {"x_den", x.xd}};
    };
    for (const auto& c : k.region) {
      nlohmann::json cj = {{"from", ax(c.from)}, {"to", ax(c.to)}, {"runs", nlohmann::json::array()}};
      for (const auto& r : c.runs) {
        nlohmann::json rj = {{"bottom", r.bottom}, {"top", r.top}};
        if (with_polyline) {
          nlohmann::json bp = nlohmann::json::array(), tp = nlohmann::json::array();
          for (const auto& q : r.bottom_polyline) bp.push_back({q.x, q.y});
          for (const auto& q : r.top_polyline) tp.push_back({q.x, q.y});
          rj["bottom_polyline"] = bp, rj["top_polyline"] = tp;
        }
        cj["runs"].push_back(rj);
      }
      rg.push_back(cj);
    }
    j["region"] = rg;
    j["region_area"] = k.region_area;
  }
  j["pieces"] = nlohmann::json::array();
  for (std::size_t i = 0; i < k.pieces.size(); ++i) {
    const auto& p = k.pieces[i];
    nlohmann::json pj = {{"kind", p.kind}, {"features", p.features}, {"wall", p.wall},
                         {"from_break", i}, {"to_break", i + 1}};
    if (p.kind == "event_polygon_edge")
      pj["curve"] = {{"line_a_tau", p.px}, {"line_b_tau", p.py}, {"line_c_tau", p.pw}, {"tau", p.event}};
    else if (p.kind != "empty")
      pj["curve"] = {{"x_num_t", p.px}, {"y_num_t", p.py}, {"den_t", p.pw}};
    if (with_polyline) {
      nlohmann::json pl = nlohmann::json::array();
      for (const auto& q : p.polyline) pl.push_back({q.x, q.y});
      pj["polyline"] = pl;
    }
    j["pieces"].push_back(pj);
  }
  return j;
}

std::string draw_exact_curve(const convex::ExactCagingCurve& k, double d, double width) {
  render::SvgCanvas cv;
  cv.set_title("exact caging curve K (bold, one colour per piece kind) and caging set C (shaded)");
  render::Style poly;
  poly.fill = "#d8d8d8";
  poly.stroke = "#333333";
  cv.layer("polygon");
  cv.polygon(k.polygon, poly);
  render::Style reg;
  reg.fill = "#7fb3e6";
  reg.stroke = "none";
  reg.fill_opacity = 0.8;
  cv.layer("caging_set");
  auto upper = [&](double x) {
    double best = -1e300;
    const auto& w = k.polygon;
    for (std::size_t j = 0; j < w.size(); ++j) {
      const auto& a = w[j];
      const auto& b = w[(j + 1) % w.size()];
      if (a.x == b.x || x < std::min(a.x, b.x) - 1e-12 || x > std::max(a.x, b.x) + 1e-12) continue;
      best = std::max(best, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
    }
    return best;
  };
  for (const auto& p : k.pieces) {
    if (p.kind == "empty" || p.polyline.size() < 2) continue;
    std::vector<Point2> r;
    for (const auto& q : p.polyline) r.push_back({q.x, upper(q.x)});
    for (std::size_t i = p.polyline.size(); i-- > 0;) r.push_back(p.polyline[i]);
    cv.polygon(r, reg);
  }
  cv.layer("caging_curve");
  const std::vector<std::pair<std::string, std::string>> colours = {
      {"vertex_trajectory", "#0b3d91"}, {"three_finger_equilibrium", "#8e44ad"},
      {"two_finger_equilibrium", "#27ae60"}, {"event_polygon_edge", "#d35400"}};
  for (const auto& [kind, colour] : colours) {
    render::Style s;
    s.stroke = colour;
    s.stroke_px = 2.6;
    bool any = false;
    for (const auto& p : k.pieces)
      if (p.kind == kind) cv.polyline(p.polyline, s), any = true;
    if (any) cv.legend({render::SwatchKind::line, s, {}, "K: " + kind});
  }
  cv.layer("breaks");
  render::MarkerStyle bm;
  bm.fill = "#000000";
  for (std::size_t i = 1; i + 1 < k.breaks.size(); ++i) {
    const double x = k.breaks[i].x.approx;
    const auto& p = k.pieces[i - 1];
    const double y = p.kind == "empty" || p.polyline.empty() ? upper(x) : p.polyline.back().y;
    cv.marker({x, y}, bm);
  }
  cv.layer("fingers");
  render::MarkerStyle m;
  cv.marker({0, 0}, m);
  cv.marker({d, 0}, m);
  cv.legend({render::SwatchKind::area, poly, {}, "P (canonical placement)"});
  cv.legend({render::SwatchKind::area, reg, {}, "C (between the boundary of P and K)"});
  return cv.to_svg(width);
}

int run_convex_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json,
                          const std::string& svg, double width) {
  if (!P.is_convex()) throw InputError(InputErrorCode::bad_parameter, "convex caging set: the polygon is not convex");
  const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y);
  const Exact r2 = ux * ux + uy * uy;
  mpz_class num = r2.get_num(), den = r2.get_den();
  if (sgn(r2) == 0 || !mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t()))
    throw InputError(InputErrorCode::unsupported,
                     "convex caging set: |b - a| must be rational (the thesis frame needs a rotation "
                     "with rational cosine and sine)");
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), num.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), den.get_mpz_t());
  Exact r(rn, rd);
  r.canonicalize();
  if (Exact(r.get_d()) != r)
    throw InputError(InputErrorCode::unsupported, "convex caging set: |b - a| is not representable as a double");
  // thesis frame: p -> R(-phi)(p - a), cos phi = ux / r, sin phi = uy / r
  const Exact cph = ux / r, sph = uy / r;
  convex::ExactPlacement q;
  q.cos = cph;
  q.sin = -sph;
  const Exact ax(a.x), ay(a.y);
  q.translation = {Exact(-(cph * ax + sph * ay)), Exact(-(-sph * ax + cph * ay))};
  const convex::CagingSolver solver(P, r.get_d());
  const convex::ExactCagingCurve k = solver.exact_caging_curve(q);
  if (!svg.empty()) write_text_file(svg, draw_exact_curve(k, r.get_d(), width));
  if (json) {
    nlohmann::json j;
    j["algorithm"] = "convex (thesis chapters 6-7: canonical placement, exact K)";
    j["frame"] = {{"cos", cph.get_str()}, {"sin", sph.get_str()}, {"origin", {a.x, a.y}}, {"d", r.get_str()}};
    j["caging_curve"] = exact_curve_json(k);
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "algorithm: convex (exact caging curve of the canonical placement, d = " << r.get_d() << ")\n"
              << k.model << "\n"
              << "pieces: " << k.pieces.size() << (k.exact ? " (all break points exact)" : " (some break points only bracketed)")
              << ", area " << k.area << "\n";
    for (std::size_t i = 0; i < k.pieces.size(); ++i)
      std::cout << "  x in [" << k.breaks[i].x.approx << ", " << k.breaks[i + 1].x.approx << "]: "
                << k.pieces[i].kind << " (" << k.pieces[i].features << ")\n";
    if (!svg.empty()) std::cout << "wrote " << svg << "\n";
  }
  return kExitOk;
}

}  // namespace cagekit::cli
