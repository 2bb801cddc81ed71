// SPDX-License-Identifier: GPL-3.0-or-later
// The convex path of `cagekit caging-set`: the exact caging curve K(q') (thesis 7.4-7.5, 8.4.2)
// for base fingers given in P's frame, as JSON / text / SVG (caging_set_convex.hpp).
#include "caging_set_convex.hpp"

#include <chrono>
#include <cmath>
#include <optional>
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
  const render::Style poly = render::fill_style("#d8d8d8", 1.0, "#333333");
  cv.layer("polygon");
  cv.polygon(k.polygon, poly);
  const render::Style reg = render::fill_style("#7fb3e6", 0.8);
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
  if (k.clipped) {
    // C(q) itself: the runs of the exact cells; P[q] outlined
    for (const auto& c : k.region)
      for (const auto& run : c.runs) {
        std::vector<Point2> r = run.bottom_polyline;
        for (std::size_t i = run.top_polyline.size(); i-- > 0;) r.push_back(run.top_polyline[i]);
        cv.polygon(r, reg);
      }
    render::Style pq;
    pq.fill = "none";
    pq.stroke = "#000000";
    pq.stroke_px = 1.2;
    cv.layer("polygon_q");
    cv.polygon(k.polygon_q, pq);
    cv.legend({render::SwatchKind::line, pq, {}, "P[q] (the given placement)"});
  } else {
    for (const auto& p : k.pieces) {
      if (p.kind == "empty" || p.polyline.size() < 2) continue;
      std::vector<Point2> r;
      for (const auto& q : p.polyline) r.push_back({q.x, upper(q.x)});
      for (std::size_t i = p.polyline.size(); i-- > 0;) r.push_back(p.polyline[i]);
      cv.polygon(r, reg);
    }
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
  cv.legend({render::SwatchKind::area, reg, {}, k.clipped ? "C(q) (Theorem 6.3.4)" : "C (between the boundary of P and K)"});
  return cv.to_svg(width);
}

std::string& convex_fallback_reason() {
  static std::string reason;
  return reason;
}

namespace {

// The thesis frame for base fingers a, b in P's frame: p -> R(-phi)(p - a), which needs a
// rotation with rational cosine and sine, i.e. |b - a| rational. Empty string: ok.
std::string thesis_frame(const Point2& a, const Point2& b, Exact& r, Exact& cph, Exact& sph) {
  const Exact ux = Exact(b.x) - Exact(a.x), uy = Exact(b.y) - Exact(a.y);
  const Exact r2 = ux * ux + uy * uy;
  mpz_class num = r2.get_num(), den = r2.get_den();
  if (sgn(r2) == 0) return "the base fingers coincide";
  if (!mpz_perfect_square_p(num.get_mpz_t()) || !mpz_perfect_square_p(den.get_mpz_t()))
    return "|b - a| is irrational (the thesis frame needs a rotation with rational cosine and sine)";
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), num.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), den.get_mpz_t());
  r = Exact(rn, rd);
  r.canonicalize();
  if (Exact(r.get_d()) != r) return "|b - a| is not representable as a double";
  cph = ux / r, sph = uy / r;
  return "";
}

}  // namespace

bool try_convex_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json, const std::string& svg,
                           bool force, double width) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  Exact r, cph, sph;
  std::optional<convex::CagingSolver> solver;
  convex::ExactCagingCurve k;
  double ms_solver = 0, ms_curve = 0;
  if (!P.is_convex()) why = "the polygon is not convex";
  // invalid fingers: the general path reports them (the same error either way)
  if (why.empty() && (P.locate(a) < 0 || P.locate(b) < 0)) {
    if (!force) {
      convex_fallback_reason() = "a base finger is inside P";
      return false;
    }
    throw InputError(InputErrorCode::bad_finger, "a base finger is inside the polygon");
  }
  if (why.empty()) why = thesis_frame(a, b, r, cph, sph);
  convex::ExactPlacement q;
  if (why.empty()) {
    q.cos = cph;
    q.sin = -sph;
    const Exact ax(a.x), ay(a.y);
    q.translation = {Exact(-(cph * ax + sph * ay)), Exact(-(-sph * ax + cph * ay))};
    try {
      solver.emplace(P, r.get_d());
      ms_solver = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!solver->skipped().empty()) why = "degenerate two-finger equilibrium families: " + solver->skipped().front();
    } catch (const InputError& e) {
      why = e.what();
    }
  }
  if (why.empty()) {
    const auto t1 = std::chrono::steady_clock::now();
    try {
      k = solver->exact_caging_curve(q);
      if (!k.sequence_certified) why = "the piece sequence of K is not certified: " + k.uncertified_why;
      for (const auto& br : k.breaks)
        if (!br.exact && why.empty()) why = "a break point of K is not exact: " + br.how;
    } catch (const InputError& e) {
      why = e.what();
    }
    ms_curve = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  }
  if (!why.empty()) {
    if (force) throw InputError(InputErrorCode::unsupported, "convex caging set (--convex): " + why);
    convex_fallback_reason() = why;
    return false;
  }
  // thesis frame -> P's frame: p = R(phi) p' + a (after undoing the renaming `swapped`)
  const double c = cph.get_d(), sn = sph.get_d(), dd = r.get_d();
  auto to_p = [&](Point2 p) {
    if (k.swapped) p = {dd - p.x, -p.y};
    return Point2{c * p.x - sn * p.y + a.x, sn * p.x + c * p.y + a.y};
  };
  if (!svg.empty()) write_text_file(svg, draw_exact_curve(k, dd, width));
  const double ms_total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (json) {
    nlohmann::json j;
    j["algorithm"] = "convex";
    j["convex_path"] = "used (thesis chapters 6-7: canonical placement, certified exact K(q'), C(q) by Theorem 6.3.4)";
    j["polygon"] = {{"vertices", P.size()}, {"convex", true}};
    j["base"] = {{a.x, a.y}, {b.x, b.y}};
    j["caging_area"] = k.region_area;
    j["model"] = k.model;
    j["frame"] = {{"cos", cph.get_str()}, {"sin", sph.get_str()}, {"origin", {a.x, a.y}}, {"d", r.get_str()},
                  {"swapped", k.swapped},
                  {"note", "curves and cells in the thesis frame (b1 = (0,0), b2 = (d,0)); p = R(phi) p' + a "
                           "after (x, y) -> (d - x, -y) when swapped; `regions` polylines in P's frame"}};
    j["caging_curve"] = exact_curve_json(k);
    // the regions of C(q) in P's frame: one closed polyline per run of consecutive cells
    nlohmann::json regions = nlohmann::json::array();
    for (const auto& cell : k.region)
      for (const auto& run : cell.runs) {
        nlohmann::json pl = nlohmann::json::array();
        for (const auto& p : run.bottom_polyline) {
          const Point2 w = to_p(p);
          pl.push_back({w.x, w.y});
        }
        for (std::size_t i = run.top_polyline.size(); i-- > 0;) {
          const Point2 w = to_p(run.top_polyline[i]);
          pl.push_back({w.x, w.y});
        }
        regions.push_back({{"bottom", run.bottom}, {"top", run.top}, {"x_from", cell.from.approx},
                           {"x_to", cell.to.approx}, {"outline", pl}});
      }
    j["regions"] = regions;
    j["timings_ms"] = {{"solver", ms_solver}, {"curve", ms_curve}, {"total", ms_total}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "algorithm: convex (certified exact caging curve, d = " << dd << ")\n"
              << k.model << "\n"
              << "pieces of K(q'): " << k.pieces.size() << " (all break points exact, sequence certified), "
              << "C(q): " << k.region.size() << " cells, caging area " << k.region_area << "\n";
    for (std::size_t i = 0; i < k.pieces.size(); ++i)
      std::cout << "  x in [" << k.breaks[i].x.approx << ", " << k.breaks[i + 1].x.approx << "]: "
                << k.pieces[i].kind << " (" << k.pieces[i].features << ")\n";
    for (const auto& cell : k.region)
      for (const auto& run : cell.runs)
        std::cout << "  C(q) over (" << cell.from.approx << ", " << cell.to.approx << "): above " << run.bottom
                  << ", below " << run.top << "\n";
    std::cout << "time: " << ms_total << " ms\n";
    if (!svg.empty()) std::cout << "wrote " << svg << "\n";
  }
  return true;
}

int run_convex_caging_set(const Polygon& P, const Point2& a, const Point2& b, bool json,
                          const std::string& svg, double width) {
  try_convex_caging_set(P, a, b, json, svg, true, width);
  return kExitOk;
}

}  // namespace cagekit::cli
