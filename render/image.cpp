// PNG files through libpng: encoding into memory (then one write and a rename) so a failure
// never leaves a half-written frame, and reading back for the tests and tools.
#include "render/image.hpp"

#include "sim/output_file.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

namespace render {
namespace {

// libpng reports errors through a callback that must not return; we throw through it
// (libpng is C but built with unwinding-safe frames on Debian; the png structs are freed by
// the guards below as the exception unwinds).
[[noreturn]] void throw_png_error(png_structp png, png_const_charp msg) {
  const auto* where = static_cast<const std::string*>(png_get_error_ptr(png));
  throw RenderError(*where + ": " + msg);
}

void ignore_png_warning(png_structp, png_const_charp) {}

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}

void no_flush(png_structp) {}

// AND of every pixel word, alpha byte checked at the end: no branch in the loop, so it
// vectorises (a tenth of a millisecond for a 1280×832 frame).
bool fully_opaque(const Image& image) {
  const std::size_t n = image.rgba.size() / 4;
  const std::uint8_t* p = image.rgba.data();
  std::uint32_t all = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t w;
    std::memcpy(&w, p + i * 4, 4);
    all &= w;
  }
  std::uint8_t bytes[4];
  std::memcpy(bytes, &all, 4);
  return bytes[3] == 255;
}

void check_image(const Image& image, const std::string& where) {
  if (image.width <= 0 || image.height <= 0)
    throw RenderError(where + ": empty image (" + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + ")");
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw RenderError(where + ": image holds " + std::to_string(image.rgba.size()) + " bytes, " +
                      std::to_string(image.width) + "x" + std::to_string(image.height) + " RGBA needs " +
                      std::to_string(static_cast<std::size_t>(image.width) * image.height * 4));
}

std::vector<std::uint8_t> encode(const Image& image, int compression, const std::string& where) {
  check_image(image, where);
  if (compression < 0 || compression > 9)
    throw RenderError(where + ": PNG compression level " + std::to_string(compression) + " is not in 0..9");
  std::vector<std::uint8_t> out;
  out.reserve(image.rgba.size() / 8);

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&where),
                                            throw_png_error, ignore_png_warning);
  if (!png) throw RenderError(where + ": cannot start libpng");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp& p;
    png_infop& i;
    ~Guard() { png_destroy_write_struct(&p, &i); }
  } guard{png, info};
  if (!info) throw RenderError(where + ": cannot start libpng");

  // An opaque picture (every match frame) goes out as RGB: a quarter less to filter and
  // deflate, and it reads back with alpha 255, the same pixels.
  const bool rgb = fully_opaque(image);
  png_set_write_fn(png, &out, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, compression);
  // No filter: deflate's fast level already finds the flat grass one pixel or one row back.
  // Measured on the 1280×832 kick-off picture at level 1 (CPU ms, bytes): NONE 8.9 / 109 k,
  // UP 10.4 / 94 k, SUB 10.5 / 121 k, adaptive (all five) 27 / 93 k. Speed wins: a match is
  // thousands of frames at 60 per second.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_write_info(png, info);
  if (rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the alpha byte of each RGBA pixel
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(image.rgba.data() + stride * static_cast<std::size_t>(y)));
  png_write_end(png, nullptr);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int compression) {
  return encode(image, compression, "PNG encoder");
}

void write_png(const std::string& path, const Image& image, int compression) {
  try {
    sim::check_replaceable(path);  // refuse a device or FIFO before the encoding work
    const std::vector<std::uint8_t> bytes = encode(image, compression, path);
    // No fsync: pictures are cheap to draw again, and a frame directory holds thousands.
    sim::write_file_replacing(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                              /*do_fsync=*/false);
  } catch (const sim::OutputFileError& e) {
    throw RenderError(e.what());
  }
}

Image read_png(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw RenderError(path + ": cannot open (" + std::strerror(errno) + ")");
  struct FileGuard {
    std::FILE* f;
    ~FileGuard() { std::fclose(f); }
  } file_guard{f};
  unsigned char sig[8];
  if (std::fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw RenderError(path + ": not a PNG file");

  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, const_cast<std::string*>(&path),
                                           throw_png_error, ignore_png_warning);
  if (!png) throw RenderError(path + ": cannot start libpng");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp& p;
    png_infop& i;
    ~Guard() { png_destroy_read_struct(&p, &i, nullptr); }
  } guard{png, info};
  if (!info) throw RenderError(path + ": cannot start libpng");

  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int type = png_get_color_type(png, info);
  if (depth != 8 || (type != PNG_COLOR_TYPE_RGB && type != PNG_COLOR_TYPE_RGBA))
    throw RenderError(path + ": only 8-bit RGB or RGBA PNG is read (bit depth " + std::to_string(depth) +
                      ", colour type " + std::to_string(type) + ")");
  if (type == PNG_COLOR_TYPE_RGB) png_set_filler(png, 255, PNG_FILLER_AFTER);
  png_read_update_info(png, info);

  Image image;
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] = image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  return image;
}

}  // namespace render
