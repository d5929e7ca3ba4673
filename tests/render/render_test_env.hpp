// Shared by the render tests: the pinned software driver and small pixel helpers.
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "render/canvas.hpp"
#include "render/image.hpp"

namespace render_test {

/// Pins Mesa to llvmpipe. Must run before the first OSMesa context of the process, so
/// every test that makes a Canvas calls it first (setting the same value again is harmless).
inline void pin_driver() { ::setenv("GALLIUM_DRIVER", "llvmpipe", 1); }

inline render::Color pixel(const render::Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return {p[0], p[1], p[2], p[3]};
}

inline bool same_rgb(render::Color a, render::Color b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

inline std::string data_path(const std::string& name) { return std::string(PITCH_TEST_DATA) + "/render/" + name; }

}  // namespace render_test
