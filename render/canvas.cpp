// The Canvas: view transform, shapes tessellated with anti-aliased edges, text laid out by
// FreeType; the back end only blends the triangles.
#include "render/canvas.hpp"

#include <cmath>

#include "render/backend.hpp"
#include "render/tessellate.hpp"
#include "render/text.hpp"

namespace render {

namespace {
constexpr double kDeg2Rad = 3.14159265358979323846 / 180.0;

// The radius of the polygon vertices that gives a circle's (or sector's) area with chords
// `step` radians apart: an inscribed polygon would be short by about a third of the chord
// error along the whole edge, which the coverage test sees.
void send(Backend& b, const Mesh& m) {
  b.triangles(m.vertices.data(), m.vertices.size(), m.indices.data(), m.indices.size());
}

double vertex_radius(double radius, double step) {
  const double s = std::sin(step);
  return s > 1e-12 ? radius * std::sqrt(step / s) : radius;
}
}

struct Canvas::Impl {
  Impl(const CanvasOptions& o) : text(o.font_path, o.bold_font_path) {}
  TextEngine text;
  // View: pixel = ((x - x0) * sx, (y - ytop) * sy).
  double x0 = 0, ytop = 0, sx = 1, sy = 1;
  Mesh tris;
  std::vector<Px> pts;

  Px px(Point p) const { return {(p.x - x0) * sx, (p.y - ytop) * sy}; }

  /// pts := the n vertices of a whole circle, spaced so the polygon has the circle's area.
  void circle_points(Point centre, double radius) {
    pts.clear();
    const double r_px = radius * std::max(std::fabs(sx), std::fabs(sy));
    const int n = circle_segments(r_px);
    const double vr = vertex_radius(radius, 2.0 * 3.14159265358979323846 / n);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / n;
      pts.push_back(px({centre.x + vr * std::cos(a), centre.y + vr * std::sin(a)}));
    }
  }

  /// pts := the n + 1 vertices of the arc from from_deg over span degrees, both ends included.
  void arc_points(Point centre, double radius, double from_deg, double span) {
    pts.clear();
    const double r_px = radius * std::max(std::fabs(sx), std::fabs(sy));
    const int n = circle_segments(r_px, span);
    const double vr = vertex_radius(radius, std::fabs(span) / n * kDeg2Rad);
    for (int i = 0; i <= n; ++i) {
      const double a = (from_deg + span * i / n) * kDeg2Rad;
      pts.push_back(px({centre.x + vr * std::cos(a), centre.y + vr * std::sin(a)}));
    }
  }
};

Canvas::Canvas(const CanvasOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw RenderError("canvas size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                      " is not positive");
  if (options.samples < 1 || options.samples > 64)
    throw RenderError("canvas samples " + std::to_string(options.samples) + " is not in 1..64");
  impl_ = std::make_unique<Impl>(options);  // fonts first: a bad path fails before GL starts
  backend_ = make_backend(options.width, options.height, options.samples);
  set_pixel_view();
}

Canvas::~Canvas() = default;

int Canvas::width() const { return backend_->width(); }
int Canvas::height() const { return backend_->height(); }
std::string Canvas::renderer() const { return backend_->renderer(); }

void Canvas::set_view(double x0, double y0, double x1, double y1) {
  if (!(x1 != x0) || !(y1 != y0) || !std::isfinite(x0 + x1 + y0 + y1))
    throw RenderError("canvas view [" + std::to_string(x0) + ", " + std::to_string(x1) + "] x [" +
                      std::to_string(y0) + ", " + std::to_string(y1) + "] is empty");
  impl_->x0 = x0;
  impl_->ytop = y1;
  impl_->sx = width() / (x1 - x0);
  impl_->sy = height() / (y0 - y1);
}

void Canvas::set_pixel_view() { set_view(0, height(), width(), 0); }

double Canvas::pixels_per_unit() const { return std::fabs(impl_->sx); }

Point Canvas::to_pixels(Point view) const {
  const Px p = impl_->px(view);
  return {p.x, p.y};
}

void Canvas::clear(Color c) { backend_->clear(c); }

void Canvas::clear_rect(Point a, Point b, Color c) {
  const Px p = impl_->px(a), q = impl_->px(b);
  // Pixel i has its centre at i + 0.5: it is inside [lo, hi) when lo <= i + 0.5 < hi.
  auto first = [](double lo) { return static_cast<int>(std::ceil(lo - 0.5)); };
  const int x0 = first(std::min(p.x, q.x)), x1 = first(std::max(p.x, q.x));
  const int y0 = first(std::min(p.y, q.y)), y1 = first(std::max(p.y, q.y));
  backend_->clear_rect(x0, y0, x1, y1, c);
}

void Canvas::line(Point a, Point b, double width_px, Color c) {
  impl_->tris.clear();
  stroke({impl_->px(a), impl_->px(b)}, width_px, c, false, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::polyline(const std::vector<Point>& points, double width_px, Color c, bool closed) {
  auto& pts = impl_->pts;
  pts.clear();
  for (const Point& p : points) pts.push_back(impl_->px(p));
  impl_->tris.clear();
  stroke(pts, width_px, c, closed, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::rect(Point a, Point b, Color fill) {
  const Px p = impl_->px(a), q = impl_->px(b);
  impl_->tris.clear();
  fill_convex({{p.x, p.y}, {q.x, p.y}, {q.x, q.y}, {p.x, q.y}}, fill, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::polygon(const std::vector<Point>& points, Color fill) {
  auto& pts = impl_->pts;
  pts.clear();
  for (const Point& p : points) pts.push_back(impl_->px(p));
  impl_->tris.clear();
  fill_convex(pts, fill, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::mesh(const std::vector<Point>& points, const std::vector<Color>& colors) {
  if (points.size() != colors.size() || points.size() % 3 != 0)
    throw RenderError("canvas mesh: " + std::to_string(points.size()) + " points and " +
                      std::to_string(colors.size()) + " colours (need one colour per point, three points per triangle)");
  Mesh& t = impl_->tris;
  t.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Px p = impl_->px(points[i]);
    Vertex v;
    v.x = static_cast<float>(p.x);
    v.y = static_cast<float>(p.y);
    v.r = colors[i].r;
    v.g = colors[i].g;
    v.b = colors[i].b;
    v.a = colors[i].a;
    t.indices.push_back(t.add(v));
  }
  send(*backend_, t);
}

void Canvas::disc(Point centre, double radius, Color fill) {
  if (!(radius > 0)) return;
  impl_->circle_points(centre, radius);
  auto& pts = impl_->pts;
  impl_->tris.clear();
  fill_convex(pts, fill, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::circle(Point centre, double radius, double width_px, Color c) {
  if (!(radius > 0)) return;
  impl_->circle_points(centre, radius);
  auto& pts = impl_->pts;
  impl_->tris.clear();
  stroke(pts, width_px, c, true, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::arc(Point centre, double radius, double from_deg, double to_deg, double width_px, Color c) {
  if (!(radius > 0) || from_deg == to_deg) return;
  impl_->arc_points(centre, radius, from_deg, to_deg - from_deg);
  auto& pts = impl_->pts;
  impl_->tris.clear();
  stroke(pts, width_px, c, false, impl_->tris);
  send(*backend_, impl_->tris);
}

void Canvas::sector(Point centre, double radius, double from_deg, double to_deg, Color fill) {
  if (!(radius > 0) || from_deg == to_deg) return;
  const double span = to_deg - from_deg;
  if (std::fabs(span) >= 360.0) {
    disc(centre, radius, fill);
    return;
  }
  impl_->arc_points(centre, radius, from_deg, span);
  auto& pts = impl_->pts;
  impl_->tris.clear();
  if (std::fabs(span) <= 180.0) {
    pts.insert(pts.begin(), impl_->px(centre));
    fill_convex(pts, fill, impl_->tris);
  } else {
    fill_fan(impl_->px(centre), pts, fill, impl_->tris);
  }
  send(*backend_, impl_->tris);
}

void Canvas::text(Point at, const std::string& utf8, double size_px, Color c, Align align) {
  text(at, utf8, size_px, c, align, Weight::Regular);
}

void Canvas::text(Point at, const std::string& utf8, double size_px, Color c, Align align, Weight weight) {
  if (utf8.empty() || c.a == 0) return;
  const bool bold = weight == Weight::Bold;
  Px p = impl_->px(at);
  if (align != Align::Left) {
    const double w = impl_->text.width(utf8, size_px, bold);
    p.x -= align == Align::Center ? w / 2.0 : w;
  }
  const std::vector<PlacedGlyph> glyphs = impl_->text.layout(utf8, size_px, bold, p.x, p.y, *backend_);
  Mesh& t = impl_->tris;
  t.clear();
  for (const PlacedGlyph& g : glyphs) {
    auto v = [&](int dx, int dy) {
      Vertex r;
      r.x = static_cast<float>(g.x + dx);
      r.y = static_cast<float>(g.y + dy);
      r.u = static_cast<float>(g.atlas_x + dx);
      r.v = static_cast<float>(g.atlas_y + dy);
      r.r = c.r;
      r.g = c.g;
      r.b = c.b;
      r.a = c.a;
      return r;
    };
    const Vertex a = v(0, 0), b = v(g.w, 0), d = v(g.w, g.h), e = v(0, g.h);
    const std::uint32_t ia = t.add(a), ib = t.add(b), id = t.add(d), ie = t.add(e);
    t.quad(ia, ib, id, ie);
  }
  backend_->atlas_triangles(t.vertices.data(), t.vertices.size(), t.indices.data(), t.indices.size());
}

double Canvas::text_width(const std::string& utf8, double size_px) const {
  return text_width(utf8, size_px, Weight::Regular);
}

double Canvas::text_width(const std::string& utf8, double size_px, Weight weight) const {
  return impl_->text.width(utf8, size_px, weight == Weight::Bold);
}

void Canvas::store_background() { backend_->store_copy(); }
bool Canvas::restore_background() { return backend_->restore_copy(); }

Image Canvas::read() const {
  Image out;
  backend_->read(out);
  return out;
}

void Canvas::read(Image& out) const { backend_->read(out); }

}  // namespace render
