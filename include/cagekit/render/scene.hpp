// SPDX-License-Identifier: GPL-3.0-or-later
// Pictures of caging problems: a polygon P, disk fingers of radius r, and whatever the
// algorithms found (free-space pockets, an escape motion, caging sets, equilibrium curves).
// Used by `cagekit render`, the docs (docs/rendering.md) and failing tests. Display only.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"
#include "cagekit/render/svg.hpp"

namespace cagekit::render {

/// An extra layer of curves supplied by a later module (caging sets, equilibrium curves).
struct CurveLayer {
  std::string name;                          // layer id and legend label
  std::vector<std::vector<Point2>> curves;   // polylines (closed ones: set `closed`)
  Style style;                               // e.g. {.fill = "#9b5de5", .fill_opacity = 0.3}
  bool closed = false;                       // draw every curve closed (filled if style.fill)
  SwatchKind swatch = SwatchKind::line;      // how the legend shows it
};

/// A layer of open polylines stroked in `stroke` (legend: a line); `dash_px` as in Style.
CurveLayer line_layer(std::string name, std::string stroke, double stroke_px, std::string dash_px = {});

/// A layer of closed curves filled with `fill` (legend: an area); stroke "none" draws no outline.
CurveLayer area_layer(std::string name, std::string fill, double fill_opacity, std::string stroke = "none",
                      double stroke_px = 1.0);

/// Everything one picture shows. The polygon, the pockets and the extra curves are given in
/// P's body frame, the fingers in the world frame. Without an escape motion the body frame is
/// the world frame; with one, everything of P is drawn at the first pose (usually the
/// identity) and the motion on top. In the motion panels and the animation the pockets (parts
/// of P's free space) move with P; the extra curves are shown in the overview only, as they
/// describe the starting configuration.
struct Scene {
  std::vector<Point2> polygon;               // P, either orientation (Polygon::vertices())
  double radius = 0;                         // finger radius r (0: point fingers)
  std::vector<Point2> fingers;               // finger centres, labelled a, b, c, ...
  bool show_offset = true;                   // draw P ⊕ D_r under P when r > 0
  std::vector<std::vector<Point2>> pockets;  // free-space pocket outlines (closed polylines)
  std::vector<Pose> escape;                  // escape motion of P (fingers fixed), in order
  std::vector<CurveLayer> curves;            // extra layers, drawn above P, below the fingers
  std::string title;                         // picture title (empty: none)
};

struct RenderOptions {
  double width_px = 800;                 // document width in pixels
  std::size_t max_frames = 8;            // filmstrip: motion panels after the overview
  int columns = 3;                       // filmstrip: panels per row
  std::size_t ghosts = 5;                // intermediate poses drawn in the overview
  double duration_s = 6;                 // animation: length of one loop in seconds
  std::size_t max_animation_poses = 120; // animation: poses kept (linear in between)
  bool legend = true;                    // draw the legend box
  bool finger_labels = true;             // label fingers a, b, c, ...
};

/// One picture of the scene: pockets, P ⊕ D_r, P, extra curves, the escape motion overview
/// (trace of the reference point, ghosted intermediate poses, final pose) if any, fingers,
/// title and legend.
std::string render_scene_svg(const Scene& scene, const RenderOptions& options = {});

/// The escape motion as a filmstrip: an overview panel (as render_scene_svg) followed by
/// panels showing P (and P ⊕ D_r) at evenly spaced poses along the motion with the fixed
/// fingers, all at one scale. Throws InputError(bad_parameter) if scene.escape is empty.
std::string render_escape_filmstrip_svg(const Scene& scene, const RenderOptions& options = {});

/// The escape motion as an SVG SMIL animation (a looping single panel; browsers play it,
/// static viewers show the first pose). Throws InputError(bad_parameter) without a motion.
std::string render_escape_animation_svg(const Scene& scene, const RenderOptions& options = {});

/// Indices of the poses shown by the filmstrip: at most max_frames, evenly spaced along the
/// motion's length (translation of the reference point plus rotation times the polygon's
/// radius about it), always the first and the last pose, strictly increasing.
std::vector<std::size_t> motion_frames(const Scene& scene, std::size_t max_frames);

/// Number of panels render_escape_filmstrip_svg draws: 1 + motion_frames(...).size().
std::size_t filmstrip_panel_count(const Scene& scene, const RenderOptions& options = {});

/// The polygon's reference point whose trace is drawn: its area centroid in the body frame
/// (the vertex average for a degenerate polygon).
Point2 reference_point(const std::vector<Point2>& polygon);

}  // namespace cagekit::render
