// Text for a Canvas: FreeType faces (DejaVu Sans and Bold by default), UTF-8 layout with
// hinted advances and kerning, and a glyph atlas that the back end holds as a texture.
// Internal to the render library.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/backend.hpp"

namespace render {

/// The TrueType files a Canvas uses when CanvasOptions name none (fonts-dejavu-core).
inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDefaultBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

/// One glyph placed on the surface: its bitmap's top-left pixel and its atlas rectangle.
struct PlacedGlyph {
  int x = 0, y = 0, w = 0, h = 0;
  int atlas_x = 0, atlas_y = 0;
};

class TextEngine {
 public:
  /// Loads both faces; throws RenderError naming the path of a font that does not load.
  TextEngine(const std::string& regular_path, const std::string& bold_path);
  ~TextEngine();
  TextEngine(const TextEngine&) = delete;
  TextEngine& operator=(const TextEngine&) = delete;

  /// Advance width in pixels of `utf8` at `size_px`.
  double width(const std::string& utf8, double size_px, bool bold);
  /// Places the glyphs of `utf8` with the pen starting at (x, baseline) (both rounded to
  /// whole pixels so bitmaps land on the pixel grid), uploading new glyphs to the atlas.
  std::vector<PlacedGlyph> layout(const std::string& utf8, double size_px, bool bold, double x,
                                  double baseline, Backend& backend);

  struct Face;  // a FreeType face and the size set on it (defined in text.cpp)

 private:
  struct Glyph {
    long advance = 0;  ///< 26.6 pixels
    int left = 0, top = 0, w = 0, h = 0;
    int atlas_x = -1, atlas_y = -1;  ///< -1: not in the atlas yet
  };
  Glyph& glyph(Face& face, unsigned index, long size26);
  bool place_in_atlas(Glyph& g, Face& face, unsigned index, Backend& backend);
  long kerning(Face& face, unsigned prev, unsigned next);
  Face& face(bool bold) { return bold ? *bold_ : *regular_; }

  void* library_ = nullptr;  // FT_Library, kept opaque so FreeType stays inside text.cpp
  std::unique_ptr<Face> regular_, bold_;
  std::unordered_map<std::uint64_t, Glyph> cache_;
  // Shelf packing of the atlas.
  static constexpr int kAtlasSize = 1024;
  bool atlas_ready_ = false;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_h_ = 0;
};

/// Decodes UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> decode_utf8(const std::string& s);

}  // namespace render
