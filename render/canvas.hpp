// An off-screen drawing surface with a small 2D painter: the one place that knows the
// graphics back end. Callers (the match renderer, overlays, the batch report) draw in
// their own coordinates through this interface only, so replacing OSMesa by an EGL or
// a software back end later touches no caller.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace render {

/// An sRGB colour with alpha (0 transparent .. 255 opaque).
struct Color {
  unsigned char r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Color&, const Color&) = default;
};

/// A point in the canvas' current view coordinates.
struct Point {
  double x = 0.0, y = 0.0;
};

enum class Align { Left, Center, Right };

/// Which of the two faces text uses.
enum class Weight { Regular, Bold };

/// Canvas construction options.
struct CanvasOptions {
  int width = 1280;
  int height = 832;
  /// GL multisampling per pixel on top of the Canvas' own edge anti-aliasing (every
  /// shape's edges get a one-pixel coverage ramp whatever this says). 1: none, the fast
  /// default; 4 on llvmpipe costs about five times the drawing time for little gain.
  int samples = 1;
  std::string font_path;       ///< TrueType font for text; empty: DejaVu Sans (fonts-dejavu-core)
  std::string bold_font_path;  ///< for Weight::Bold; empty: DejaVu Sans Bold
};

/// The back end behind a Canvas (OSMesa today). Not used by callers directly.
class Backend;

/// An off-screen RGBA surface. Coordinates: the view rectangle given to set_view maps
/// onto the whole canvas, x to the right and y *up* (pitch coordinates: pass
/// y0 > y1 to get y down); the default view is pixels with y down from the top-left.
/// Line widths and text sizes are in pixels. Throws RenderError when the back end
/// cannot start or a font cannot be loaded (the message names the font's path).
///
/// Threads: canvases on different threads draw at the same time (each has its own OSMesa
/// context), and several canvases may take turns on one thread. A canvas may be made on
/// one thread and handed to another before it draws; once it has drawn it stays on that
/// thread (OSMesa keeps its context current there).
class Canvas {
 public:
  explicit Canvas(const CanvasOptions& options = {});
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;

  /// Shows the rectangle [x0, x1] × [y0, y1] of view coordinates on the whole canvas
  /// (x0 → left edge, x1 → right edge, y0 → bottom edge, y1 → top edge).
  void set_view(double x0, double y0, double x1, double y1);
  /// Back to pixel coordinates, origin at the top-left, y down.
  void set_pixel_view();
  /// Pixels per view unit along x in the current view.
  double pixels_per_unit() const;

  void clear(Color c);
  /// Sets the pixels whose centres lie inside the axis-aligned rectangle with corners a and
  /// b to `c`: no blending, no anti-aliasing (edges snap to pixel boundaries). The fast way
  /// to paint large areas (grass stripes, panels); flushes the drawing queue.
  void clear_rect(Point a, Point b, Color c);
  void line(Point a, Point b, double width_px, Color c);
  void polyline(const std::vector<Point>& points, double width_px, Color c, bool closed = false);
  void rect(Point a, Point b, Color fill);                 ///< axis-aligned, filled
  void polygon(const std::vector<Point>& points, Color fill);  ///< convex, filled
  /// Raw triangles (three points each) with one colour per point, interpolated across each
  /// triangle, no edge anti-aliasing: for tilings whose shared edges must not show (heat maps).
  void mesh(const std::vector<Point>& points, const std::vector<Color>& colors);
  void disc(Point centre, double radius, Color fill);      ///< radius in view units
  void circle(Point centre, double radius, double width_px, Color c);
  /// Arc of a circle from angle `from_deg` to `to_deg` (counter-clockwise in view
  /// coordinates, 0° along +x), outline only.
  void arc(Point centre, double radius, double from_deg, double to_deg, double width_px, Color c);
  /// Filled circular sector (a view cone), same angle convention as arc.
  void sector(Point centre, double radius, double from_deg, double to_deg, Color fill);
  /// Text with its baseline at `at`; size is the pixel height of the em square.
  void text(Point at, const std::string& utf8, double size_px, Color c, Align align = Align::Left);
  void text(Point at, const std::string& utf8, double size_px, Color c, Align align, Weight weight);
  /// Width in pixels that text() would draw (the pen advance).
  double text_width(const std::string& utf8, double size_px) const;
  double text_width(const std::string& utf8, double size_px, Weight weight) const;

  /// A view point in canvas pixels (x right, y down from the top-left corner; pixel (i, j)
  /// covers [i, i+1) × [j, j+1)).
  Point to_pixels(Point view) const;
  /// What draws the pixels, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

  /// Keeps a copy of everything drawn so far, e.g. a background that every picture shares.
  void store_background();
  /// Puts the stored copy back in place of the whole canvas (much cheaper than drawing it
  /// again); false and nothing changes when none was stored.
  bool restore_background();

  /// Everything drawn so far, resolved (anti-aliased), top row first.
  Image read() const;
  /// The same into `out`, reusing its storage (frame loops).
  void read(Image& out) const;

 private:
  struct Impl;  // view, text engine, scratch geometry
  std::unique_ptr<Backend> backend_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
