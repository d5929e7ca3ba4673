// A picture in memory and its PNG file. Rows are stored top row first (the order a PNG
// and a viewer use), whatever order the drawing back end produced them in.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace render {

/// Rendering or image I/O failed: the message names the file or the back end and the problem.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 8-bit RGBA pixels, top row first, no padding between rows.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  /// The pixel at column x, row y (y = 0 is the top row).
  const std::uint8_t* at(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
};

/// Writes `image` as an 8-bit RGB(A) PNG; `compression` is zlib's level 0..9 (the
/// default favours speed: frames of a match compress well at level 1). Writes to a
/// temporary beside `path` and renames it, so a failure never leaves a half file.
/// Throws RenderError naming the path.
void write_png(const std::string& path, const Image& image, int compression = 1);

/// Encodes `image` as PNG bytes in memory (same format as write_png).
std::vector<std::uint8_t> encode_png(const Image& image, int compression = 1);

/// Reads an 8-bit RGB or RGBA PNG back (RGB is returned with alpha 255). Throws RenderError.
Image read_png(const std::string& path);

}  // namespace render
