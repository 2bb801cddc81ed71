// SPDX-License-Identifier: GPL-3.0-or-later
// A small SVG canvas in world coordinates: the one picture module used by the CLI
// (`cagekit render`), the docs and failing tests (style notes item 12: a failure that draws
// itself is half debugged).
//
// World coordinates have y pointing up; SVG has y pointing down. The canvas records
// primitives in world coordinates and maps them to *screen* coordinates (pixels) only when
// the document is written, once the content bounding box -- and so the scale -- is known.
// Everything is emitted in screen units with a fixed number format (at most two decimals),
// so a polygon of size 10^-2 and one of size 10^4 both fill the picture, stroke widths and
// finger markers keep their on-screen size, and the output is byte-for-byte deterministic.
//
// Display only: nothing here is geometry. Coordinates are converted to double and rounded
// to 0.01 px; no verdict may ever be read off a picture.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cagekit/geometry/kernel.hpp"

namespace cagekit::render {

/// A rigid motion of the plane: world(p) = R(theta) p + (x, y). In a scene the polygon
/// moves and the fingers stay fixed.
struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;  // radians, counterclockwise
};

/// Apply a pose to a point in the body frame.
Point2 apply(const Pose& pose, const Point2& p);

/// An axis-parallel box; empty until a finite point is added.
struct Bounds {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool empty = true;
  void add(const Point2& p);                 // ignores non-finite points
  void add(const Bounds& b);
  void add_disk(const Point2& c, double r);  // the box of a disk
  double width() const { return empty ? 0 : xmax - xmin; }
  double height() const { return empty ? 0 : ymax - ymin; }
};

/// How a shape is painted. Colours are SVG colour strings ("#4a6fa5", "none").
struct Style {
  std::string fill = "none";
  std::string stroke = "#222222";
  double stroke_px = 1.0;      // stroke width in screen pixels ...
  double stroke_world = -1.0;  // ... unless >= 0: stroke width in world units (then scaled)
  double fill_opacity = 1.0;
  double stroke_opacity = 1.0;
  double opacity = 1.0;        // group opacity of the element
  std::string dash_px;         // stroke-dasharray in screen pixels, e.g. "6 4"; empty: solid
  bool round = false;          // round line joins and caps (needed for P ⊕ D_r, see scene.hpp)
};

/// A filled area, outlined in `stroke` ("none": no outline).
Style fill_style(std::string fill, double fill_opacity = 1.0, std::string stroke = "none");

/// A stroked line of `stroke_px` screen pixels, dashed by `dash_px` (empty: solid).
Style line_style(std::string stroke, double stroke_px = 1.0, std::string dash_px = {});

/// A point marker whose size is in screen pixels (it does not scale with the shape).
struct MarkerStyle {
  enum class Shape { circle, cross, square };
  Shape shape = Shape::circle;
  double radius_px = 3.5;
  std::string fill = "#111111";
  std::string stroke = "#ffffff";
  double stroke_px = 1.2;
};

/// A text label; size and offset in screen pixels.
struct TextStyle {
  double size_px = 13;
  std::string fill = "#222222";
  std::string anchor = "start";  // "start" | "middle" | "end"
  double dx_px = 0;              // offset right of the anchor point
  double dy_px = 0;              // offset *up* from the anchor point (world sense)
  bool bold = false;
  bool halo = true;              // white outline behind the glyphs, for legibility on shapes
};

/// What a legend swatch looks like.
enum class SwatchKind { area, line, marker };

struct LegendEntry {
  SwatchKind kind = SwatchKind::area;
  Style style;          // area and line swatches
  MarkerStyle marker;   // marker swatches
  std::string label;
};

/// A drawing in world coordinates, organized in named layers (SVG groups), plus a title and
/// a legend. Layers are written in the order they were first selected; primitives within a
/// layer in the order they were added. Non-finite points are left out of the drawing.
class SvgCanvas {
 public:
  /// Select (creating on first use) the layer the next primitives go to. Default: "main".
  void layer(const std::string& name);

  /// Filled and/or stroked closed polygon.
  void polygon(const std::vector<Point2>& pts, const Style& style);
  /// A closed curve given as a polyline (drawn closed; same as polygon, kept for clarity at
  /// call sites that draw sampled curves such as free-space pocket outlines).
  void closed_curve(const std::vector<Point2>& pts, const Style& style) { polygon(pts, style); }
  /// Several closed curves as one path with the even-odd rule (rings with holes).
  void closed_curves(const std::vector<std::vector<Point2>>& rings, const Style& style);
  /// Open polyline (fill ignored).
  void polyline(const std::vector<Point2>& pts, const Style& style);
  /// Circle of world radius r (a disk when style.fill is set).
  void circle(const Point2& c, double r, const Style& style);
  /// Point marker of fixed screen size.
  void marker(const Point2& p, const MarkerStyle& style);
  /// Straight arrow from a to b with a head of head_px screen pixels.
  void arrow(const Point2& a, const Point2& b, const Style& style, double head_px = 10);
  /// Text label anchored at p.
  void text(const Point2& p, const std::string& s, const TextStyle& style = {});
  /// A polygon given in its body frame, animated (SVG SMIL) through `poses` over
  /// `duration_s` seconds, repeating. The first pose is also the static picture shown by
  /// viewers without animation support.
  void moving_polygon(const std::vector<Point2>& body, const std::vector<Pose>& poses,
                      double duration_s, const Style& style);

  /// Add a box to the content bounds without drawing (e.g. to share a view between panels).
  void include(const Bounds& b) { bounds_.add(b); }

  void set_title(std::string title) { title_ = std::move(title); }
  const std::string& title() const { return title_; }
  /// Add a legend entry (entries with a label already present are ignored).
  void legend(const LegendEntry& entry);
  const std::vector<LegendEntry>& legend_entries() const { return legend_; }
  void clear_legend() { legend_.clear(); }

  /// World bounding box of everything drawn (world-unit strokes and disks included; screen
  /// sized markers, arrow heads and text only by their anchor points -- the margins cover them).
  const Bounds& bounds() const { return bounds_; }

  /// Standalone SVG document of this canvas alone, `width_px` wide (title, drawing, legend).
  std::string to_svg(double width_px = 800) const;

  // Implementation detail exposed for SvgSheet; not part of the drawing API.
  struct Item;
  struct Layer {
    std::string name;
    std::vector<std::size_t> items;
  };
  const std::vector<Item>& items() const { return items_; }
  const std::vector<Layer>& layers() const { return layers_; }

 private:
  std::vector<Item> items_;
  std::vector<Layer> layers_;
  std::size_t current_ = static_cast<std::size_t>(-1);
  Bounds bounds_;
  std::string title_;
  std::vector<LegendEntry> legend_;
  std::size_t add_item(Item item);
  void add_path(bool closed, const std::vector<Point2>& pts, const Style& style);  // polygon or polyline
};

/// A recorded primitive (public only so that SvgSheet can write it).
struct SvgCanvas::Item {
  enum class Kind { polygon, rings, polyline, circle, marker, arrow, text, moving } kind = Kind::polygon;
  std::vector<std::vector<Point2>> pts;  // one ring, several rings, or {a, b} for arrows
  Point2 c;                              // circle centre, marker or text anchor
  double r = 0;                          // circle radius (world) or arrow head (px)
  Style style;
  MarkerStyle marker;
  TextStyle text;
  std::string s;                         // text
  std::vector<Pose> poses;               // moving polygon
  double duration_s = 0;
};

/// Layout of a sheet of panels.
struct SheetOptions {
  double width_px = 800;   // total width of the document
  int columns = 1;         // panels per row
  double margin_px = 20;   // around the sheet
  double gap_px = 14;      // between panels
  double padding_px = 14;  // inside a panel, around the fitted content (room for markers)
  bool frames = false;     // draw a thin frame around each panel
  double max_aspect = 1.6;  // panel height / width is clamped to [1 / 4, max_aspect]
};

/// Several canvases laid out in a grid on one SVG document, all shown at the same scale
/// over a shared world box (the union of their bounds, or `set_view`), with one title and
/// one legend (the union of the panels' legend entries, in order of first appearance).
class SvgSheet {
 public:
  explicit SvgSheet(SheetOptions options = {}) : opt_(options) {}
  void add_panel(const SvgCanvas& canvas, std::string caption = "");
  void set_title(std::string title) { title_ = std::move(title); }
  void set_view(const Bounds& world) { view_ = world; }
  std::size_t panel_count() const { return panels_.size(); }
  std::string to_svg() const;

 private:
  SheetOptions opt_;
  std::vector<std::pair<SvgCanvas, std::string>> panels_;  // copies: the sheet owns them
  std::string title_;
  Bounds view_;
};

/// Fixed number format of the output: at most two decimals, no trailing zeros, no "-0".
std::string format_number(double v);
/// Escape &, <, >, " and ' for XML text and attribute values.
std::string xml_escape(const std::string& s);

}  // namespace cagekit::render
