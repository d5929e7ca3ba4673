// The graphics back end behind a Canvas: a fixed pipeline that blends coloured triangles
// and alpha-textured triangles (glyphs) into an off-screen RGBA surface and reads it back.
// Everything above it (tessellation, anti-aliased edges, text layout) is back-end neutral,
// so a new back end (EGL, pure software) implements only this class and make_backend.
// Internal to the render library: callers use Canvas.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "render/canvas.hpp"
#include "render/image.hpp"

namespace render {

/// A vertex in surface pixels (x right, y down from the top-left corner of the picture),
/// with a straight (not premultiplied) colour; texture coordinates in texels for glyphs.
struct Vertex {
  float x = 0, y = 0;
  float u = 0, v = 0;
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;

  virtual int width() const = 0;
  virtual int height() const = 0;
  /// What draws the pixels, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string renderer() const = 0;

  /// Fills the whole surface with `c` (alpha included), no blending.
  virtual void clear(Color c) = 0;
  /// Sets the pixels of columns [x0, x1) and rows [y0, y1) (clipped to the surface) to `c`,
  /// no blending.
  virtual void clear_rect(int x0, int y0, int x1, int y1, Color c) = 0;
  /// Blends indexed triangles (three indices into `v` each), source-over.
  virtual void triangles(const Vertex* v, std::size_t vertex_count, const std::uint32_t* index,
                         std::size_t index_count) = 0;

  /// Keeps a copy of everything drawn so far (a background that does not change between
  /// pictures); restore_copy() puts it back, much faster than drawing it again.
  virtual void store_copy() = 0;
  /// Back to the stored copy; false (and nothing changes) when none was stored.
  virtual bool restore_copy() = 0;

  /// The glyph atlas: a single-channel coverage texture of `size` × `size` texels, all zero.
  virtual void reset_atlas(int size) = 0;
  /// Copies `w` × `h` coverage bytes (rows top first, `pitch` bytes apart) to texel (x, y).
  virtual void upload_atlas(int x, int y, int w, int h, const std::uint8_t* data, int pitch) = 0;
  /// Blends indexed triangles whose colour alpha is multiplied by the atlas coverage at (u, v).
  virtual void atlas_triangles(const Vertex* v, std::size_t vertex_count, const std::uint32_t* index,
                               std::size_t index_count) = 0;

  /// Everything drawn so far, resolved, top row first, into `out` (resized as needed).
  virtual void read(Image& out) = 0;
};

/// The back end of this build (OSMesa). `samples` > 1 asks for multisampling on top of the
/// Canvas' own edge anti-aliasing. Throws RenderError when it cannot start.
std::unique_ptr<Backend> make_backend(int width, int height, int samples);

}  // namespace render
