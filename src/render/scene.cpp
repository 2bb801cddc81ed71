// SPDX-License-Identifier: GPL-3.0-or-later
// Scene pictures (include/cagekit/render/scene.hpp): single picture, escape filmstrip and
// escape animation. Display only: nothing drawn here is used for a decision.
#include "cagekit/render/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include "cagekit/geometry/errors.hpp"

namespace cagekit::render {

namespace {

// Palette (colour-blind safe enough: blue / amber / red / teal are well apart in hue and
// lightness).
const char* const kPolyFill = "#4a6fa5";
const char* const kPolyStroke = "#1f3b63";
const char* const kOffsetFill = "#c9d7ec";
const char* const kPocketFill = "#f6c85f";
const char* const kPocketStroke = "#b07d10";
const char* const kFingerFill = "#d1495b";
const char* const kFingerStroke = "#7a1020";
const char* const kTrace = "#2a9d8f";

/// Shortest round-trip text of a double, for labels ("2", "0.5", "1e-05").
std::string short_number(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

LegendEntry entry(SwatchKind kind, const Style& style, std::string label) {
  LegendEntry e;
  e.kind = kind;
  e.style = style;
  e.label = std::move(label);
  return e;
}

std::string finger_name(std::size_t i) {
  if (i < 26) return std::string(1, static_cast<char>('a' + i));
  return "f" + std::to_string(i + 1);
}

/// P's style; a thinner outline for dense polygons (country outlines), whose fjords would
/// otherwise fill in.
Style polygon_style(std::size_t n = 0) {
  Style s;
  s.fill = kPolyFill;
  s.stroke = kPolyStroke;
  s.stroke_px = n > 1000 ? 0.8 : 1.5;
  return s;
}

/// P ⊕ D_r as a picture: filling P and stroking its boundary with width 2r (world units)
/// and round joins and caps paints exactly the points within distance r of P, i.e. the
/// Minkowski sum of P with the disk D_r (every boundary point sweeps a disk of radius r; the
/// round joins are the disks at the vertices). Display only, not geometry.
Style offset_style(double r) {
  Style s;
  s.fill = kOffsetFill;
  s.stroke = kOffsetFill;
  s.stroke_world = 2 * r;
  s.round = true;
  return s;
}

Style pocket_style() {
  Style s = fill_style(kPocketFill, 0.55, kPocketStroke);
  s.stroke_px = 1.2;
  return s;
}

Style ghost_style() {
  Style s = line_style(kPolyStroke, 1, "4 3");
  s.stroke_opacity = 0.45;
  return s;
}

Style final_style() {
  Style s = fill_style(kTrace, 0.12, kTrace);
  s.stroke_px = 1.6;
  return s;
}

Style trace_style() {
  Style s = line_style(kTrace, 2);
  s.round = true;
  return s;
}

std::vector<Point2> moved(const std::vector<Point2>& body, const Pose& q) {
  std::vector<Point2> out;
  out.reserve(body.size());
  for (const auto& p : body) out.push_back(apply(q, p));
  return out;
}

/// Largest distance of a vertex from the reference point (turns rotation into length).
double body_radius(const std::vector<Point2>& polygon, const Point2& ref) {
  double r = 0;
  for (const auto& p : polygon) r = std::max(r, std::hypot(p.x - ref.x, p.y - ref.y));
  return r;
}

/// Cumulative motion length at each pose.
std::vector<double> motion_length(const Scene& scene) {
  const Point2 ref = reference_point(scene.polygon);
  const double R = body_radius(scene.polygon, ref);
  std::vector<double> cum(scene.escape.size(), 0.0);
  for (std::size_t i = 1; i < scene.escape.size(); ++i) {
    const Point2 a = apply(scene.escape[i - 1], ref), b = apply(scene.escape[i], ref);
    double d = std::hypot(b.x - a.x, b.y - a.y) + R * std::abs(scene.escape[i].theta - scene.escape[i - 1].theta);
    if (!std::isfinite(d)) d = 0;
    cum[i] = cum[i - 1] + d;
  }
  return cum;
}

/// Trace of the reference point, thinned to at most ~2000 points.
std::vector<Point2> trace(const Scene& scene, std::size_t upto) {
  const Point2 ref = reference_point(scene.polygon);
  const std::size_t n = std::min(upto + 1, scene.escape.size());
  const std::size_t step = std::max<std::size_t>(1, n / 2000);
  std::vector<Point2> out;
  for (std::size_t i = 0; i < n; i += step) out.push_back(apply(scene.escape[i], ref));
  if (n > 0 && (n - 1) % step != 0) out.push_back(apply(scene.escape[n - 1], ref));
  return out;
}

/// Arrow at the end of the trace, its direction taken over the last few percent of the
/// polygon's size (the last step of a dense path is too short to give a visible head).
void draw_arrow_head(SvgCanvas& c, const Scene& scene, const std::vector<Point2>& tr) {
  if (tr.size() < 2) return;
  Bounds b;
  for (const auto& p : scene.polygon) b.add(p);
  const double min_len = 0.04 * std::hypot(b.width(), b.height());
  const Point2 end = tr.back();
  std::size_t k = tr.size() - 2;
  while (k > 0 && std::hypot(tr[k].x - end.x, tr[k].y - end.y) < min_len) --k;
  if (tr[k] == end) return;
  c.arrow(tr[k], end, trace_style(), 12);
}

/// Pockets are in P's body frame (components of F_r around P): they move with P.
void draw_pockets(SvgCanvas& c, const Scene& scene, const Pose& q) {
  if (scene.pockets.empty()) return;
  c.layer("pockets");
  for (const auto& ring : scene.pockets) c.closed_curve(moved(ring, q), pocket_style());
  c.legend(entry(SwatchKind::area, pocket_style(), "free-space pocket"));
}

/// P ⊕ D_r (if shown) and P at pose q.
void draw_polygon_at(SvgCanvas& c, const Scene& scene, const Pose& q) {
  const auto pts = moved(scene.polygon, q);
  if (scene.show_offset && scene.radius > 0) {
    c.layer("offset");
    c.polygon(pts, offset_style(scene.radius));
    c.legend(entry(SwatchKind::area, offset_style(scene.radius), "P \u2295 D_r (r = " + short_number(scene.radius) + ")"));
  }
  c.layer("polygon");
  c.polygon(pts, polygon_style(pts.size()));
  c.legend(entry(SwatchKind::area, polygon_style(), "P (polygon)"));
}

/// Extra curves describe the configuration at the first pose (body frame of P there).
void draw_curves(SvgCanvas& c, const Scene& scene, const Pose& q) {
  for (const auto& L : scene.curves) {
    c.layer("curves-" + L.name);
    for (const auto& curve : L.curves) {
      if (L.closed) c.closed_curve(moved(curve, q), L.style);
      else c.polyline(moved(curve, q), L.style);
    }
    c.legend(entry(L.swatch, L.style, L.name));
  }
}

void draw_fingers(SvgCanvas& c, const Scene& scene, const RenderOptions& opt) {
  if (scene.fingers.empty()) return;
  c.layer("fingers");
  Style disk;
  disk.fill = kFingerFill;
  disk.fill_opacity = 0.85;
  disk.stroke = kFingerStroke;
  disk.stroke_px = 1.2;
  MarkerStyle centre;
  centre.fill = kFingerStroke;
  // A point finger is only its marker, so it gets a larger one; a disk finger's centre dot
  // stays small so that the disk shows even when r is a few pixels.
  centre.radius_px = scene.radius > 0 ? 2.5 : 4.5;
  centre.stroke_px = scene.radius > 0 ? 1 : 1.5;
  TextStyle label;
  label.bold = true;
  label.fill = kFingerStroke;
  label.size_px = 13;
  label.dx_px = 7;
  label.dy_px = 7;
  for (std::size_t i = 0; i < scene.fingers.size(); ++i) {
    const Point2& f = scene.fingers[i];
    if (scene.radius > 0) c.circle(f, scene.radius, disk);
    c.marker(f, centre);
    if (opt.finger_labels) c.text(f, finger_name(i), label);
  }
  if (scene.radius > 0) c.legend(entry(SwatchKind::area, disk, "finger (disk of radius r)"));
  else {
    LegendEntry e;
    e.kind = SwatchKind::marker;
    e.marker = centre;
    e.label = "finger (point)";
    c.legend(e);
  }
}

/// Poses evenly spaced along the motion, for ghosts (excluding first and last).
std::vector<std::size_t> ghost_indices(const Scene& scene, std::size_t ghosts) {
  auto idx = motion_frames(scene, ghosts + 2);
  if (idx.size() <= 2) return {};
  return std::vector<std::size_t>(idx.begin() + 1, idx.end() - 1);
}

/// The overview: everything in one panel.
SvgCanvas overview(const Scene& scene, const RenderOptions& opt) {
  SvgCanvas c;
  // Layer order (bottom to top): pockets, P ⊕ D_r, ghosts and final pose, P, curves, trace,
  // fingers. Layers are written in the order they are first selected; empty ones are omitted.
  for (const char* name : {"pockets", "offset", "ghosts", "polygon"}) c.layer(name);
  const Pose start = scene.escape.empty() ? Pose{} : scene.escape.front();
  draw_pockets(c, scene, start);
  draw_polygon_at(c, scene, start);
  if (scene.escape.size() > 1) {
    c.layer("ghosts");
    const auto ghosts = ghost_indices(scene, opt.ghosts);
    for (std::size_t i : ghosts) c.polygon(moved(scene.polygon, scene.escape[i]), ghost_style());
    if (!ghosts.empty()) c.legend(entry(SwatchKind::line, ghost_style(), "intermediate poses"));
    c.polygon(moved(scene.polygon, scene.escape.back()), final_style());
    c.legend(entry(SwatchKind::area, final_style(), "final pose"));
  }
  draw_curves(c, scene, start);
  if (scene.escape.size() > 1) {
    c.layer("trace");
    const auto tr = trace(scene, scene.escape.size() - 1);
    c.polyline(tr, trace_style());
    draw_arrow_head(c, scene, tr);
    MarkerStyle start_mark;
    start_mark.fill = kTrace;
    start_mark.radius_px = 3.5;
    c.marker(tr.front(), start_mark);
    c.legend(entry(SwatchKind::line, trace_style(), "escape path of the centroid"));
  }
  draw_fingers(c, scene, opt);
  return c;
}

void require_motion(const Scene& scene, const char* what) {
  if (scene.escape.empty())
    throw InputError(InputErrorCode::bad_parameter, std::string(what) + " needs an escape motion (no poses given)");
}

}  // namespace

Point2 reference_point(const std::vector<Point2>& polygon) {
  if (polygon.empty()) return {0, 0};
  // Area centroid relative to the first vertex (better conditioned for far-away shapes).
  const Point2 o = polygon.front();
  double a2 = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& p = polygon[i];
    const Point2& q = polygon[(i + 1) % polygon.size()];
    const double px = p.x - o.x, py = p.y - o.y, qx = q.x - o.x, qy = q.y - o.y;
    const double cr = px * qy - qx * py;
    a2 += cr;
    cx += (px + qx) * cr;
    cy += (py + qy) * cr;
  }
  if (a2 != 0 && std::isfinite(a2)) return {o.x + cx / (3 * a2), o.y + cy / (3 * a2)};
  double sx = 0, sy = 0;
  for (const auto& p : polygon) {
    sx += p.x;
    sy += p.y;
  }
  return {sx / polygon.size(), sy / polygon.size()};
}

std::vector<std::size_t> motion_frames(const Scene& scene, std::size_t max_frames) {
  const std::size_t n = scene.escape.size();
  if (n == 0 || max_frames == 0) return {};
  if (n <= max_frames) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  if (max_frames == 1) return {0};
  const auto cum = motion_length(scene);
  const double total = cum.back();
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < max_frames; ++k) {
    std::size_t idx;
    if (k == 0) idx = 0;
    else if (k + 1 == max_frames) idx = n - 1;
    else if (total > 0) {
      const double target = total * static_cast<double>(k) / static_cast<double>(max_frames - 1);
      idx = static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
    } else {
      idx = k * (n - 1) / (max_frames - 1);
    }
    // Strictly increasing, leaving room for the remaining frames before the last pose.
    const std::size_t lo = out.empty() ? 0 : out.back() + 1;
    const std::size_t hi = n - (max_frames - k);
    idx = std::clamp(idx, lo, std::max(lo, hi));
    out.push_back(idx);
  }
  return out;
}

std::size_t filmstrip_panel_count(const Scene& scene, const RenderOptions& options) {
  return 1 + motion_frames(scene, options.max_frames).size();
}

std::string render_scene_svg(const Scene& scene, const RenderOptions& opt) {
  SvgCanvas c = overview(scene, opt);
  if (!opt.legend) c.clear_legend();
  SheetOptions so;
  so.width_px = opt.width_px;
  SvgSheet sheet(so);
  sheet.set_title(scene.title);
  sheet.add_panel(c);
  return sheet.to_svg();
}

std::string render_escape_filmstrip_svg(const Scene& scene, const RenderOptions& opt) {
  require_motion(scene, "the filmstrip");
  const auto frames = motion_frames(scene, opt.max_frames);
  SheetOptions so;
  so.width_px = opt.width_px;
  so.columns = std::max(1, opt.columns);
  so.frames = true;
  so.padding_px = 10;
  so.max_aspect = 1.2;
  SvgSheet sheet(so);
  sheet.set_title(scene.title);

  SvgCanvas first = overview(scene, opt);
  Bounds view = first.bounds();
  std::vector<SvgCanvas> panels;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::size_t i = frames[k];
    SvgCanvas c;
    draw_pockets(c, scene, scene.escape[i]);
    draw_polygon_at(c, scene, scene.escape[i]);
    if (i > 0) {
      c.layer("trace");
      Style faint = trace_style();
      faint.stroke_opacity = 0.6;
      c.polyline(trace(scene, i), faint);
    }
    draw_fingers(c, scene, opt);
    view.add(c.bounds());
    panels.push_back(std::move(c));
  }
  sheet.set_view(view);
  if (!opt.legend) first.clear_legend();
  sheet.add_panel(first, "overview: " + std::to_string(scene.escape.size()) + " poses");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (!opt.legend) panels[k].clear_legend();
    sheet.add_panel(panels[k], std::to_string(k + 1) + ". pose " + std::to_string(frames[k] + 1) + " of " +
                                   std::to_string(scene.escape.size()));
  }
  return sheet.to_svg();
}

std::string render_escape_animation_svg(const Scene& scene, const RenderOptions& opt) {
  require_motion(scene, "the animation");
  const auto idx = motion_frames(scene, std::max<std::size_t>(2, opt.max_animation_poses));
  std::vector<Pose> poses;
  for (std::size_t i : idx) poses.push_back(scene.escape[i]);

  SvgCanvas c;
  if (!scene.pockets.empty()) {
    c.layer("pockets");
    for (const auto& ring : scene.pockets) c.moving_polygon(ring, poses, opt.duration_s, pocket_style());
    c.legend(entry(SwatchKind::area, pocket_style(), "free-space pocket"));
  }
  c.layer("ghosts");
  c.polygon(moved(scene.polygon, scene.escape.front()), ghost_style());
  c.legend(entry(SwatchKind::line, ghost_style(), "start pose"));
  c.polygon(moved(scene.polygon, scene.escape.back()), final_style());
  c.legend(entry(SwatchKind::area, final_style(), "final pose"));
  if (scene.show_offset && scene.radius > 0) {
    c.layer("offset");
    c.moving_polygon(scene.polygon, poses, opt.duration_s, offset_style(scene.radius));
    c.legend(entry(SwatchKind::area, offset_style(scene.radius), "P \u2295 D_r (r = " + short_number(scene.radius) + ")"));
  }
  c.layer("polygon");
  c.moving_polygon(scene.polygon, poses, opt.duration_s, polygon_style(scene.polygon.size()));
  c.legend(entry(SwatchKind::area, polygon_style(), "P (polygon, moving)"));
  draw_curves(c, scene, scene.escape.front());
  if (scene.escape.size() > 1) {
    c.layer("trace");
    const auto tr = trace(scene, scene.escape.size() - 1);
    c.polyline(tr, trace_style());
    draw_arrow_head(c, scene, tr);
    c.legend(entry(SwatchKind::line, trace_style(), "escape path of the centroid"));
  }
  draw_fingers(c, scene, opt);
  if (!opt.legend) c.clear_legend();
  SheetOptions so;
  so.width_px = opt.width_px;
  SvgSheet sheet(so);
  sheet.set_title(scene.title);
  sheet.add_panel(c);
  return sheet.to_svg();
}

CurveLayer line_layer(std::string name, std::string stroke, double stroke_px, std::string dash_px) {
  return {std::move(name), {}, line_style(std::move(stroke), stroke_px, std::move(dash_px)), false, SwatchKind::line};
}

CurveLayer area_layer(std::string name, std::string fill, double fill_opacity, std::string stroke, double stroke_px) {
  CurveLayer l{std::move(name), {}, fill_style(std::move(fill), fill_opacity, std::move(stroke)), true, SwatchKind::area};
  l.style.stroke_px = stroke_px;
  return l;
}

}  // namespace cagekit::render
