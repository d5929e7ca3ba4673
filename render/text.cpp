// FreeType glyphs: rendered once per (face, size, glyph) as 8-bit coverage, kept in a
// shelf-packed atlas texture; when the atlas fills up it is cleared and refilled.
#include "render/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>

namespace render {

struct TextEngine::Face {
  FT_Face face = nullptr;
  std::string path;
  int id = 0;
  long size26 = -1;  ///< the char size currently set
  ~Face() {
    if (face) FT_Done_Face(face);
  }
};

namespace {

FT_Library lib(void* p) { return static_cast<FT_Library>(p); }

std::unique_ptr<TextEngine::Face> open_face(FT_Library library, const std::string& path, int id);

// Hinted outlines at the light target keep stems crisp without distorting widths much.
constexpr FT_Int32 kLoadFlags = FT_LOAD_DEFAULT | FT_LOAD_TARGET_LIGHT;

}  // namespace

std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = p[i];
    int extra = 0;
    char32_t cp = 0;
    if (c < 0x80) {
      cp = c;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      cp = c & 0x07;
    } else {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      if (i + static_cast<std::size_t>(k) >= n || (p[i + k] & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

namespace {

std::unique_ptr<TextEngine::Face> open_face(FT_Library library, const std::string& path, int id) {
  auto f = std::make_unique<TextEngine::Face>();
  f->path = path;
  f->id = id;
  const FT_Error err = FT_New_Face(library, path.c_str(), 0, &f->face);
  if (err) {
    f->face = nullptr;
    throw RenderError(path + ": cannot load the font (FreeType error " + std::to_string(err) + ")");
  }
  if (!FT_IS_SCALABLE(f->face)) throw RenderError(path + ": not a scalable (TrueType/OpenType) font");
  return f;
}

}  // namespace

TextEngine::TextEngine(const std::string& regular_path, const std::string& bold_path) {
  FT_Library l = nullptr;
  if (FT_Init_FreeType(&l)) throw RenderError("FreeType: cannot start the library");
  library_ = l;
  try {
    regular_ = open_face(l, regular_path.empty() ? kDefaultFont : regular_path, 0);
    bold_ = open_face(l, bold_path.empty() ? kDefaultBoldFont : bold_path, 1);
  } catch (...) {
    regular_.reset();
    bold_.reset();
    FT_Done_FreeType(l);
    throw;
  }
}

TextEngine::~TextEngine() {
  regular_.reset();
  bold_.reset();
  if (library_) FT_Done_FreeType(lib(library_));
}

TextEngine::Glyph& TextEngine::glyph(Face& f, unsigned index, long size26) {
  const std::uint64_t key = (static_cast<std::uint64_t>(f.id) << 56) | (static_cast<std::uint64_t>(size26) << 24) | index;
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  if (f.size26 != size26) {
    if (FT_Set_Char_Size(f.face, 0, size26, 72, 72))
      throw RenderError(f.path + ": cannot set the size " + std::to_string(size26 / 64.0) + " px");
    f.size26 = size26;
  }
  if (FT_Load_Glyph(f.face, index, kLoadFlags))
    throw RenderError(f.path + ": cannot load glyph " + std::to_string(index));
  Glyph g;
  g.advance = f.face->glyph->advance.x;
  return cache_.emplace(key, g).first->second;
}

bool TextEngine::place_in_atlas(Glyph& g, Face& f, unsigned index, Backend& backend) {
  // Render the glyph (the cache entry may be older than the face's current glyph slot).
  if (FT_Load_Glyph(f.face, index, kLoadFlags) || FT_Render_Glyph(f.face->glyph, FT_RENDER_MODE_NORMAL))
    throw RenderError(f.path + ": cannot render glyph " + std::to_string(index));
  const FT_Bitmap& bm = f.face->glyph->bitmap;
  g.left = f.face->glyph->bitmap_left;
  g.top = f.face->glyph->bitmap_top;
  g.w = static_cast<int>(bm.width);
  g.h = static_cast<int>(bm.rows);
  if (g.w == 0 || g.h == 0) {
    g.atlas_x = g.atlas_y = 0;
    return true;
  }
  if (g.w + 1 > kAtlasSize || g.h + 1 > kAtlasSize)
    throw RenderError(f.path + ": glyph " + std::to_string(index) + " is larger than the glyph atlas");
  bool reset = false;
  if (!atlas_ready_) {
    backend.reset_atlas(kAtlasSize);
    atlas_ready_ = true;
  }
  if (shelf_x_ + g.w + 1 > kAtlasSize) {  // next shelf
    shelf_y_ += shelf_h_;
    shelf_x_ = 0;
    shelf_h_ = 0;
  }
  if (shelf_y_ + g.h + 1 > kAtlasSize) {  // full: start over
    backend.reset_atlas(kAtlasSize);
    for (auto& [key, other] : cache_) other.atlas_x = other.atlas_y = -1;
    shelf_x_ = shelf_y_ = shelf_h_ = 0;
    reset = true;
  }
  g.atlas_x = shelf_x_;
  g.atlas_y = shelf_y_;
  backend.upload_atlas(g.atlas_x, g.atlas_y, g.w, g.h, bm.buffer, bm.pitch);
  shelf_x_ += g.w + 1;
  if (g.h + 1 > shelf_h_) shelf_h_ = g.h + 1;
  return !reset;
}

long TextEngine::kerning(Face& f, unsigned prev, unsigned next) {
  if (!prev || !FT_HAS_KERNING(f.face)) return 0;
  FT_Vector k{0, 0};
  if (FT_Get_Kerning(f.face, prev, next, FT_KERNING_DEFAULT, &k)) return 0;
  return k.x;
}

namespace {
long size_26_6(double size_px) {
  if (!(size_px > 0.0) || size_px > 2000.0)
    throw RenderError("text size " + std::to_string(size_px) + " px is not in (0, 2000]");
  return std::lround(size_px * 64.0);
}
}  // namespace

double TextEngine::width(const std::string& utf8, double size_px, bool bold) {
  Face& f = face(bold);
  const long size26 = size_26_6(size_px);
  long pen = 0;
  unsigned prev = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const unsigned index = FT_Get_Char_Index(f.face, cp);
    if (f.size26 != size26) {
      FT_Set_Char_Size(f.face, 0, size26, 72, 72);
      f.size26 = size26;
    }
    pen += kerning(f, prev, index);
    pen += glyph(f, index, size26).advance;
    prev = index;
  }
  return pen / 64.0;
}

std::vector<PlacedGlyph> TextEngine::layout(const std::string& utf8, double size_px, bool bold, double x,
                                            double baseline, Backend& backend) {
  Face& f = face(bold);
  const long size26 = size_26_6(size_px);
  const std::vector<char32_t> cps = decode_utf8(utf8);
  const int x0 = static_cast<int>(std::lround(x));
  const int y0 = static_cast<int>(std::lround(baseline));
  // At most two passes: if the atlas is cleared half-way, glyphs placed before it are stale.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<PlacedGlyph> out;
    out.reserve(cps.size());
    long pen = 0;
    unsigned prev = 0;
    bool stale = false;
    for (char32_t cp : cps) {
      const unsigned index = FT_Get_Char_Index(f.face, cp);
      if (f.size26 != size26) {
        FT_Set_Char_Size(f.face, 0, size26, 72, 72);
        f.size26 = size26;
      }
      pen += kerning(f, prev, index);
      Glyph& g = glyph(f, index, size26);
      if (g.atlas_x < 0 && !place_in_atlas(g, f, index, backend)) stale = true;
      if (g.w > 0 && g.h > 0)
        out.push_back({x0 + static_cast<int>((pen + 32) >> 6) + g.left, y0 - g.top, g.w, g.h, g.atlas_x, g.atlas_y});
      pen += g.advance;
      prev = index;
    }
    if (!stale || pass == 1) return out;
  }
  return {};
}

}  // namespace render
