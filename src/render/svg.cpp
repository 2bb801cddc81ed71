// SPDX-License-Identifier: GPL-3.0-or-later
// SVG canvas and sheet layout (include/cagekit/render/svg.hpp). Display only.
#include "cagekit/render/svg.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

namespace cagekit::render {

Style fill_style(std::string fill, double fill_opacity, std::string stroke) {
  Style s;
  s.fill = std::move(fill);
  s.fill_opacity = fill_opacity;
  s.stroke = std::move(stroke);
  return s;
}

Style line_style(std::string stroke, double stroke_px, std::string dash_px) {
  Style s;
  s.stroke = std::move(stroke);
  s.stroke_px = stroke_px;
  s.dash_px = std::move(dash_px);
  return s;
}

Point2 apply(const Pose& pose, const Point2& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {c * p.x - s * p.y + pose.x, s * p.x + c * p.y + pose.y};
}

void Bounds::add(const Point2& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  if (empty) {
    xmin = xmax = p.x;
    ymin = ymax = p.y;
    empty = false;
    return;
  }
  xmin = std::min(xmin, p.x);
  xmax = std::max(xmax, p.x);
  ymin = std::min(ymin, p.y);
  ymax = std::max(ymax, p.y);
}

void Bounds::add(const Bounds& b) {
  if (b.empty) return;
  add(Point2{b.xmin, b.ymin});
  add(Point2{b.xmax, b.ymax});
}

void Bounds::add_disk(const Point2& c, double r) {
  if (!std::isfinite(r)) return;
  r = std::abs(r);
  add(Point2{c.x - r, c.y - r});
  add(Point2{c.x + r, c.y + r});
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return "0";
  double r = std::round(v * 100.0) / 100.0;
  if (r == 0) r = 0;  // turns -0 into 0
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::fixed, 2);
  std::string s(buf, res.ptr);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters other than tab/newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') out += ' ';
        else out += ch;
    }
  }
  return out;
}

namespace {

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

std::vector<Point2> finite_only(const std::vector<Point2>& pts) {
  std::vector<Point2> out;
  out.reserve(pts.size());
  for (const auto& p : pts)
    if (finite(p)) out.push_back(p);
  return out;
}

/// Number of code points of a UTF-8 string (for text width estimates).
std::size_t utf8_length(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
  return n;
}

/// Estimated width of a text in pixels (DejaVu Sans averages about 0.6 em per glyph).
double text_width(const std::string& s, double size_px) { return 0.6 * size_px * utf8_length(s); }

std::string sanitize_id(const std::string& s) {
  std::string out;
  for (char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '-' || ch == '_';
    out += ok ? ch : '-';
  }
  return out.empty() ? std::string("layer") : out;
}

/// World -> screen map of one panel: sx = ox + s (x - x0), sy = oy - s (y - y0).
struct Map {
  double s = 1, ox = 0, oy = 0, x0 = 0, y0 = 0;
  double sx(double x) const { return ox + s * (x - x0); }
  double sy(double y) const { return oy - s * (y - y0); }
};

/// Unwrap angles so consecutive values differ by at most pi (smooth interpolation).
std::vector<double> unwrap(const std::vector<Pose>& poses) {
  std::vector<double> out;
  out.reserve(poses.size());
  for (const auto& p : poses) {
    double t = p.theta;
    if (!out.empty()) {
      const double twopi = 2 * std::numbers::pi;
      t -= twopi * std::round((t - out.back()) / twopi);
    }
    out.push_back(t);
  }
  return out;
}

class Writer {
 public:
  std::ostringstream o;
  std::string n(double v) const { return format_number(v); }

  void paint(const Style& st, double scale, bool allow_fill = true) {
    o << " fill=\"" << xml_escape(allow_fill ? st.fill : std::string("none")) << "\"";
    if (allow_fill && st.fill != "none" && st.fill_opacity != 1) o << " fill-opacity=\"" << n(st.fill_opacity) << "\"";
    o << " stroke=\"" << xml_escape(st.stroke) << "\"";
    if (st.stroke != "none") {
      const double w = st.stroke_world >= 0 ? st.stroke_world * scale : st.stroke_px;
      o << " stroke-width=\"" << n(w) << "\"";
      if (st.stroke_opacity != 1) o << " stroke-opacity=\"" << n(st.stroke_opacity) << "\"";
      if (!st.dash_px.empty()) o << " stroke-dasharray=\"" << xml_escape(st.dash_px) << "\"";
      if (st.round) o << " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
      else o << " stroke-linejoin=\"miter\" stroke-miterlimit=\"4\"";
    }
    if (st.opacity != 1) o << " opacity=\"" << n(st.opacity) << "\"";
  }

  void points(const std::vector<Point2>& pts, const Map& m) {
    o << " points=\"";
    bool first = true;
    for (const auto& p : pts) {
      if (!first) o << ' ';
      first = false;
      o << n(m.sx(p.x)) << ',' << n(m.sy(p.y));
    }
    o << "\"";
  }

  void text(double x, double y, const std::string& s, const TextStyle& t) {
    o << "<text x=\"" << n(x) << "\" y=\"" << n(y) << "\" font-size=\"" << n(t.size_px)
      << "\" text-anchor=\"" << xml_escape(t.anchor) << "\" fill=\"" << xml_escape(t.fill) << "\"";
    if (t.bold) o << " font-weight=\"bold\"";
    if (t.halo)
      o << " stroke=\"#ffffff\" stroke-width=\"" << n(std::max(2.0, t.size_px / 4))
        << "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    o << ">" << xml_escape(s) << "</text>\n";
  }

  void marker(double x, double y, const MarkerStyle& mk) {
    const double r = mk.radius_px;
    switch (mk.shape) {
      case MarkerStyle::Shape::circle:
        o << "<circle cx=\"" << n(x) << "\" cy=\"" << n(y) << "\" r=\"" << n(r) << "\" fill=\""
          << xml_escape(mk.fill) << "\" stroke=\"" << xml_escape(mk.stroke) << "\" stroke-width=\""
          << n(mk.stroke_px) << "\"/>\n";
        break;
      case MarkerStyle::Shape::square:
        o << "<rect x=\"" << n(x - r) << "\" y=\"" << n(y - r) << "\" width=\"" << n(2 * r)
          << "\" height=\"" << n(2 * r) << "\" fill=\"" << xml_escape(mk.fill) << "\" stroke=\""
          << xml_escape(mk.stroke) << "\" stroke-width=\"" << n(mk.stroke_px) << "\"/>\n";
        break;
      case MarkerStyle::Shape::cross:
        o << "<path d=\"M " << n(x - r) << ' ' << n(y - r) << " L " << n(x + r) << ' ' << n(y + r)
          << " M " << n(x - r) << ' ' << n(y + r) << " L " << n(x + r) << ' ' << n(y - r)
          << "\" fill=\"none\" stroke=\"" << xml_escape(mk.fill) << "\" stroke-width=\""
          << n(std::max(1.5, mk.stroke_px)) << "\" stroke-linecap=\"round\"/>\n";
        break;
    }
  }

  void item(const SvgCanvas::Item& it, const Map& m) {
    using K = SvgCanvas::Item::Kind;
    switch (it.kind) {
      case K::polygon:
        o << "<polygon";
        points(it.pts[0], m);
        paint(it.style, m.s);
        o << "/>\n";
        break;
      case K::polyline:
        o << "<polyline";
        points(it.pts[0], m);
        paint(it.style, m.s, false);
        o << "/>\n";
        break;
      case K::rings: {
        o << "<path d=\"";
        bool first = true;
        for (const auto& ring : it.pts) {
          for (std::size_t i = 0; i < ring.size(); ++i) {
            if (!first) o << ' ';
            first = false;
            o << (i == 0 ? "M " : "L ") << n(m.sx(ring[i].x)) << ' ' << n(m.sy(ring[i].y));
          }
          o << " Z";
        }
        o << "\" fill-rule=\"evenodd\"";
        paint(it.style, m.s);
        o << "/>\n";
        break;
      }
      case K::circle:
        o << "<circle cx=\"" << n(m.sx(it.c.x)) << "\" cy=\"" << n(m.sy(it.c.y)) << "\" r=\""
          << n(std::abs(it.r) * m.s) << "\"";
        paint(it.style, m.s);
        o << "/>\n";
        break;
      case K::marker:
        marker(m.sx(it.c.x), m.sy(it.c.y), it.marker);
        break;
      case K::text:
        text(m.sx(it.c.x) + it.text.dx_px, m.sy(it.c.y) - it.text.dy_px, it.s, it.text);
        break;
      case K::arrow: {
        const double ax = m.sx(it.pts[0][0].x), ay = m.sy(it.pts[0][0].y);
        const double bx = m.sx(it.pts[0][1].x), by = m.sy(it.pts[0][1].y);
        const double len = std::hypot(bx - ax, by - ay);
        if (len < 1e-6) break;
        const double ux = (bx - ax) / len, uy = (by - ay) / len;
        const double head = std::min(it.r, 0.8 * len);
        const double cx = bx - head * ux, cy = by - head * uy;
        Style line = it.style;
        o << "<line x1=\"" << n(ax) << "\" y1=\"" << n(ay) << "\" x2=\"" << n(cx) << "\" y2=\"" << n(cy) << "\"";
        paint(line, m.s, false);
        o << "/>\n";
        const double w = 0.45 * head;
        o << "<polygon points=\"" << n(bx) << ',' << n(by) << ' ' << n(cx - w * uy) << ',' << n(cy + w * ux)
          << ' ' << n(cx + w * uy) << ',' << n(cy - w * ux) << "\" fill=\"" << xml_escape(it.style.stroke)
          << "\" stroke=\"none\"";
        if (it.style.opacity != 1) o << " opacity=\"" << n(it.style.opacity) << "\"";
        if (it.style.stroke_opacity != 1) o << " fill-opacity=\"" << n(it.style.stroke_opacity) << "\"";
        o << "/>\n";
        break;
      }
      case K::moving: {
        // Screen image of world point R(θ)p + t is  S(t) + R_svg(-θ) (s·F·p)  with F the y flip
        // (F R(θ) F = R(-θ)), so the polygon is written once in scaled, flipped body
        // coordinates and moved by a translate and a rotate animation (in that nesting).
        const auto angles = unwrap(it.poses);
        std::string tvals, rvals;
        for (std::size_t i = 0; i < it.poses.size(); ++i) {
          if (i) {
            tvals += ';';
            rvals += ';';
          }
          tvals += n(m.sx(it.poses[i].x)) + ' ' + n(m.sy(it.poses[i].y));
          rvals += n(-angles[i] * 180 / std::numbers::pi);
        }
        const std::string t0 = n(m.sx(it.poses[0].x)) + ' ' + n(m.sy(it.poses[0].y));
        const std::string r0 = n(-angles[0] * 180 / std::numbers::pi);
        const std::string dur = n(it.duration_s) + "s";
        o << "<g transform=\"translate(" << t0 << ")\">\n<animateTransform attributeName=\"transform\" "
          << "type=\"translate\" values=\"" << tvals << "\" dur=\"" << dur << "\" repeatCount=\"indefinite\"/>\n";
        o << "<g transform=\"rotate(" << r0 << ")\">\n<animateTransform attributeName=\"transform\" "
          << "type=\"rotate\" values=\"" << rvals << "\" dur=\"" << dur << "\" repeatCount=\"indefinite\"/>\n";
        Map body;
        body.s = m.s;
        o << "<polygon";
        points(it.pts[0], body);
        paint(it.style, m.s);
        o << "/>\n</g>\n</g>\n";
        break;
      }
    }
  }
};

}  // namespace

void SvgCanvas::layer(const std::string& name) {
  for (std::size_t i = 0; i < layers_.size(); ++i)
    if (layers_[i].name == name) {
      current_ = i;
      return;
    }
  layers_.push_back({name, {}});
  current_ = layers_.size() - 1;
}

std::size_t SvgCanvas::add_item(Item item) {
  if (current_ == static_cast<std::size_t>(-1)) layer("main");
  items_.push_back(std::move(item));
  layers_[current_].items.push_back(items_.size() - 1);
  return items_.size() - 1;
}

namespace {
double half_world_stroke(const Style& st) {
  return (st.stroke != "none" && st.stroke_world > 0 && std::isfinite(st.stroke_world)) ? st.stroke_world / 2 : 0;
}
void add_points(Bounds& b, const std::vector<Point2>& pts, double pad) {
  for (const auto& p : pts) b.add_disk(p, pad);
}
}  // namespace

void SvgCanvas::add_path(bool closed, const std::vector<Point2>& pts, const Style& style) {
  auto f = finite_only(pts);
  if (f.empty()) return;
  add_points(bounds_, f, half_world_stroke(style));
  Item it;
  it.kind = closed ? Item::Kind::polygon : Item::Kind::polyline;
  it.pts = {std::move(f)};
  it.style = style;
  add_item(std::move(it));
}

void SvgCanvas::polygon(const std::vector<Point2>& pts, const Style& style) {
  add_path(true, pts, style);
}

void SvgCanvas::closed_curves(const std::vector<std::vector<Point2>>& rings, const Style& style) {
  Item it;
  it.kind = Item::Kind::rings;
  for (const auto& r : rings) {
    auto f = finite_only(r);
    if (f.empty()) continue;
    add_points(bounds_, f, half_world_stroke(style));
    it.pts.push_back(std::move(f));
  }
  if (it.pts.empty()) return;
  it.style = style;
  add_item(std::move(it));
}

void SvgCanvas::polyline(const std::vector<Point2>& pts, const Style& style) {
  add_path(false, pts, style);
}

void SvgCanvas::circle(const Point2& c, double r, const Style& style) {
  if (!finite(c) || !std::isfinite(r)) return;
  bounds_.add_disk(c, std::abs(r) + half_world_stroke(style));
  Item it;
  it.kind = Item::Kind::circle;
  it.c = c;
  it.r = r;
  it.style = style;
  add_item(std::move(it));
}

void SvgCanvas::marker(const Point2& p, const MarkerStyle& style) {
  if (!finite(p)) return;
  bounds_.add(p);
  Item it;
  it.kind = Item::Kind::marker;
  it.c = p;
  it.marker = style;
  add_item(std::move(it));
}

void SvgCanvas::arrow(const Point2& a, const Point2& b, const Style& style, double head_px) {
  if (!finite(a) || !finite(b)) return;
  bounds_.add(a);
  bounds_.add(b);
  Item it;
  it.kind = Item::Kind::arrow;
  it.pts = {{a, b}};
  it.r = head_px;
  it.style = style;
  add_item(std::move(it));
}

void SvgCanvas::text(const Point2& p, const std::string& s, const TextStyle& style) {
  if (!finite(p)) return;
  bounds_.add(p);
  Item it;
  it.kind = Item::Kind::text;
  it.c = p;
  it.s = s;
  it.text = style;
  add_item(std::move(it));
}

void SvgCanvas::moving_polygon(const std::vector<Point2>& body, const std::vector<Pose>& poses,
                               double duration_s, const Style& style) {
  auto f = finite_only(body);
  std::vector<Pose> ok;
  for (const auto& q : poses)
    if (std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.theta)) ok.push_back(q);
  if (f.empty() || ok.empty()) return;
  const double pad = half_world_stroke(style);
  for (const auto& q : ok)
    for (const auto& p : f) bounds_.add_disk(apply(q, p), pad);
  Item it;
  it.kind = Item::Kind::moving;
  it.pts = {std::move(f)};
  it.poses = std::move(ok);
  it.duration_s = duration_s > 0 && std::isfinite(duration_s) ? duration_s : 1.0;
  it.style = style;
  add_item(std::move(it));
}

void SvgCanvas::legend(const LegendEntry& entry) {
  for (const auto& e : legend_)
    if (e.label == entry.label) return;
  legend_.push_back(entry);
}

std::string SvgCanvas::to_svg(double width_px) const {
  SheetOptions opt;
  opt.width_px = width_px;
  SvgSheet sheet(opt);
  sheet.set_title(title_);
  sheet.add_panel(*this);
  return sheet.to_svg();
}

void SvgSheet::add_panel(const SvgCanvas& canvas, std::string caption) {
  panels_.emplace_back(canvas, std::move(caption));
}

namespace {

/// A non-degenerate world box to fit: the content, widened where it is a point or a segment.
Bounds fit_box(Bounds b) {
  if (b.empty) {
    b.xmin = b.ymin = -1;
    b.xmax = b.ymax = 1;
    b.empty = false;
    return b;
  }
  double w = b.width(), h = b.height();
  if (w == 0 && h == 0) {
    const double mag = std::abs(b.xmin) + std::abs(b.ymin);
    w = h = mag > 0 ? 0.1 * mag : 1.0;
  } else if (w == 0) {
    w = 0.25 * h;
  } else if (h == 0) {
    h = 0.25 * w;
  }
  const double cx = 0.5 * (b.xmin + b.xmax), cy = 0.5 * (b.ymin + b.ymax);
  b.xmin = cx - w / 2;
  b.xmax = cx + w / 2;
  b.ymin = cy - h / 2;
  b.ymax = cy + h / 2;
  return b;
}

constexpr double kLegendFont = 12;
constexpr double kLegendRow = 20;
constexpr double kSwatchW = 24, kSwatchH = 12;

}  // namespace

std::string SvgSheet::to_svg() const {
  Writer w;
  const double W = std::max(100.0, opt_.width_px);
  const double inner = W - 2 * opt_.margin_px;
  const std::size_t npanels = std::max<std::size_t>(1, panels_.size());
  const std::size_t cols = std::clamp<std::size_t>(opt_.columns < 1 ? 1 : opt_.columns, 1, npanels);
  const std::size_t rows = (npanels + cols - 1) / cols;
  const double panel_w = (inner - (cols - 1) * opt_.gap_px) / cols;

  Bounds view = view_;
  if (view.empty)
    for (const auto& p : panels_) view.add(p.first.bounds());
  view = fit_box(view);
  const double aspect = std::clamp(view.height() / view.width(), 0.25, opt_.max_aspect);
  const double pad = opt_.padding_px;
  // The aspect applies to the padded area, so content of aspect >= 1/4 fills the width.
  const double panel_h = (panel_w - 2 * pad) * aspect + 2 * pad;
  const double scale = std::min((panel_w - 2 * pad) / view.width(), (panel_h - 2 * pad) / view.height());

  bool captions = false;
  for (const auto& p : panels_) captions |= !p.second.empty();
  const double caption_h = captions ? 18 : 0;
  const double title_h = title_.empty() ? 0 : 34;

  // Legend: the union of the panels' entries, flowed in rows.
  std::vector<LegendEntry> legend;
  for (const auto& p : panels_)
    for (const auto& e : p.first.legend_entries())
      if (std::none_of(legend.begin(), legend.end(), [&](const LegendEntry& x) { return x.label == e.label; }))
        legend.push_back(e);
  struct Placed {
    double x, y;
  };
  std::vector<Placed> placed;
  double legend_h = 0;
  if (!legend.empty()) {
    const double lpad = 10, avail = inner - 2 * lpad;
    double x = 0, y = 0;
    for (const auto& e : legend) {
      const double ew = kSwatchW + 6 + text_width(e.label, kLegendFont) + 18;
      if (x > 0 && x + ew > avail) {
        x = 0;
        y += kLegendRow;
      }
      placed.push_back({lpad + x, lpad + y});
      x += ew;
    }
    legend_h = y + kLegendRow + 2 * lpad - 6;
  }

  const double grid_top = opt_.margin_px + title_h;
  const double grid_h = rows * (panel_h + caption_h) + (rows - 1) * opt_.gap_px;
  const double legend_top = grid_top + grid_h + (legend.empty() ? 0 : opt_.gap_px);
  const double H = legend_top + legend_h + opt_.margin_px;

  auto& o = w.o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << w.n(W) << "\" height=\"" << w.n(H)
    << "\" viewBox=\"0 0 " << w.n(W) << ' ' << w.n(H)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  if (!title_.empty()) o << "<title>" << xml_escape(title_) << "</title>\n";
  o << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << w.n(W) << "\" height=\"" << w.n(H)
    << "\" fill=\"#ffffff\"/>\n";
  if (!title_.empty()) {
    // Bold DejaVu averages ~0.66 em per glyph: shrink a long title to the width (down to
    // 11 px), then cut it with an ellipsis.
    TextStyle t;
    t.bold = true;
    t.halo = false;
    const double per_em = 0.66 * static_cast<double>(utf8_length(title_));
    t.size_px = std::clamp(inner / std::max(1.0, per_em), 11.0, 18.0);
    std::string shown = title_;
    const auto fits = static_cast<std::size_t>(inner / (0.66 * t.size_px));
    if (utf8_length(shown) > fits && fits > 1) {
      std::size_t cut = 0, count = 0;  // byte offset of code point number fits - 1
      while (cut < shown.size() && count < fits - 1) {
        ++cut;
        while (cut < shown.size() && (static_cast<unsigned char>(shown[cut]) & 0xC0) == 0x80) ++cut;
        ++count;
      }
      shown = shown.substr(0, cut) + "\u2026";
    }
    w.text(opt_.margin_px, opt_.margin_px + 18, shown, t);
  }

  for (std::size_t k = 0; k < panels_.size(); ++k) {
    const SvgCanvas& c = panels_[k].first;
    const double px = opt_.margin_px + (k % cols) * (panel_w + opt_.gap_px);
    const double py = grid_top + (k / cols) * (panel_h + caption_h + opt_.gap_px);
    Map m;
    m.s = scale;
    m.x0 = view.xmin;
    m.y0 = view.ymax;
    // Centre the fitted view inside the panel.
    m.ox = px + 0.5 * (panel_w - scale * view.width());
    m.oy = py + 0.5 * (panel_h - scale * view.height());
    const std::string prefix = panels_.size() > 1 ? "panel" + std::to_string(k) + "-" : std::string("layer-");
    o << "<g class=\"panel\" id=\"panel" << k << "\">\n";
    if (opt_.frames)
      o << "<rect class=\"frame\" x=\"" << w.n(px) << "\" y=\"" << w.n(py) << "\" width=\"" << w.n(panel_w)
        << "\" height=\"" << w.n(panel_h) << "\" fill=\"none\" stroke=\"#b0b0b0\" stroke-width=\"1\"/>\n";
    for (const auto& L : c.layers()) {
      if (L.items.empty()) continue;
      o << "<g class=\"layer\" id=\"" << prefix << sanitize_id(L.name) << "\">\n";
      for (std::size_t idx : L.items) w.item(c.items()[idx], m);
      o << "</g>\n";
    }
    if (!panels_[k].second.empty()) {
      TextStyle t;
      t.size_px = 12;
      t.anchor = "middle";
      t.halo = false;
      t.fill = "#444444";
      w.text(px + panel_w / 2, py + panel_h + 14, panels_[k].second, t);
    }
    o << "</g>\n";
  }

  if (!legend.empty()) {
    const double lx = opt_.margin_px, ly = legend_top;
    o << "<g class=\"legend\" id=\"legend\">\n";
    o << "<rect x=\"" << w.n(lx) << "\" y=\"" << w.n(ly) << "\" width=\"" << w.n(inner) << "\" height=\""
      << w.n(legend_h) << "\" rx=\"4\" fill=\"#f8f8f8\" stroke=\"#c8c8c8\" stroke-width=\"1\"/>\n";
    for (std::size_t i = 0; i < legend.size(); ++i) {
      const auto& e = legend[i];
      const double x = lx + placed[i].x, y = ly + placed[i].y;
      const double cy = y + kSwatchH / 2 + 1;
      o << "<g class=\"legend-entry\">\n";
      switch (e.kind) {
        case SwatchKind::area: {
          Style st = e.style;
          if (st.stroke_world >= 0) {  // a world-width stroke would swamp the swatch
            st.stroke_world = -1;
            st.stroke_px = 1;
          }
          o << "<rect x=\"" << w.n(x) << "\" y=\"" << w.n(y + 1) << "\" width=\"" << w.n(kSwatchW)
            << "\" height=\"" << w.n(kSwatchH) << "\"";
          w.paint(st, 1);
          o << "/>\n";
          break;
        }
        case SwatchKind::line: {
          Style st = e.style;
          if (st.stroke_world >= 0) {
            st.stroke_world = -1;
            st.stroke_px = 2;
          }
          o << "<line x1=\"" << w.n(x) << "\" y1=\"" << w.n(cy) << "\" x2=\"" << w.n(x + kSwatchW) << "\" y2=\""
            << w.n(cy) << "\"";
          w.paint(st, 1, false);
          o << "/>\n";
          break;
        }
        case SwatchKind::marker:
          w.marker(x + kSwatchW / 2, cy, e.marker);
          break;
      }
      TextStyle t;
      t.size_px = kLegendFont;
      t.halo = false;
      w.text(x + kSwatchW + 6, y + kSwatchH, e.label, t);
      o << "</g>\n";
    }
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace cagekit::render
