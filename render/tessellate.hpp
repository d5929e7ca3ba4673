// Anti-aliased shapes as triangles with a one-pixel coverage ramp along every edge
// ("analytic" anti-aliasing): a pixel whose centre lies d pixels inside an edge gets the
// coverage clamp(d + 0.5, 0, 1), which is what a box filter gives for a straight edge.
// Interior pixels keep the exact colour. Back-end neutral; internal to the render library.
#pragma once
#include <vector>

#include "render/backend.hpp"
#include "render/canvas.hpp"

namespace render {

/// A point in surface pixels (x right, y down).
struct Px {
  double x = 0, y = 0;
};

/// Indexed triangles: shapes share the vertices of neighbouring triangles (a ramp strip
/// has four vertices per cross-section, not twelve), which is most of the back end's work.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  void clear() {
    vertices.clear();
    indices.clear();
  }
  std::uint32_t add(const Vertex& v) {
    vertices.push_back(v);
    return static_cast<std::uint32_t>(vertices.size() - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) { indices.insert(indices.end(), {a, b, c}); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    indices.insert(indices.end(), {a, b, c, a, c, d});
  }
};

/// Appends a filled convex polygon (either winding) with feathered edges.
void fill_convex(const std::vector<Px>& points, Color c, Mesh& out);
/// Appends a stroke of `width` pixels along `points` (mitred joins, feathered butt ends).
/// Strokes thinner than a pixel are drawn one pixel wide at proportionally lower alpha.
void stroke(const std::vector<Px>& points, double width, Color c, bool closed, Mesh& out);
/// Appends a filled triangle fan around `centre` over the ring `rim` (no feathering at the
/// centre, feathered along the rim): sectors wider than 180°.
void fill_fan(Px centre, const std::vector<Px>& rim, Color c, Mesh& out);

/// Segments for a circle of `radius_px` whose chords stay within 0.25 px of the circle.
int circle_segments(double radius_px, double span_deg = 360.0);

}  // namespace render
