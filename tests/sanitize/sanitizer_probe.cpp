// What the sanitized build (PITCH_SANITIZE=ON) must report, run by ctest with tools/lsan.supp:
//   sanitizer_probe clean     draws on an OSMesa canvas and frees everything of pitch's: exit 0
//                             (Mesa's own leak under OSMesaMakeCurrent is suppressed)
//   sanitizer_probe leak      the same, then loses 1234 bytes of its own: LeakSanitizer reports them
//                             (the suppression names Mesa's library, not whatever runs beside it)
//   sanitizer_probe overflow  a signed int overflow: UBSan ends the process (no recovery)
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/canvas.hpp"

namespace {
char* volatile lost = nullptr;
}

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "overflow") {
    volatile int big = INT_MAX;
    const int sum = big + argc;  // INT_MAX + 2
    std::printf("recovered: %d\n", sum);  // never reached with -fno-sanitize-recover
    return 0;
  }
  if (mode != "clean" && mode != "leak") {
    std::fprintf(stderr, "usage: sanitizer_probe clean|leak|overflow\n");
    return 2;
  }
  {
    render::CanvasOptions options;
    options.width = 64;
    options.height = 64;
    render::Canvas canvas(options);
    canvas.clear(render::Color{40, 120, 40, 255});
    canvas.disc(render::Point{32, 32}, 10, render::Color{255, 255, 255, 255});
    (void)canvas.read();
  }
  if (mode == "leak") {
    lost = static_cast<char*>(std::malloc(1234));
    lost[0] = 1;
    lost = nullptr;
  }
  return 0;
}
