// The Canvas on the pinned software driver: driver check, exact colours, orientation,
// anti-aliased coverage, text, errors, several canvases on several threads.
#include "render/canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "render/text.hpp"
#include "render_test_env.hpp"

namespace {

using render::Canvas;
using render::CanvasOptions;
using render::Color;
using render_test::pixel;
using render_test::same_rgb;

constexpr Color kBlack{0, 0, 0, 255};
constexpr Color kRed{200, 30, 40, 255};

CanvasOptions small(int w = 160, int h = 100) {
  render_test::pin_driver();
  CanvasOptions o;
  o.width = w;
  o.height = h;
  return o;
}

// Coverage of `fill` over `bg` at a pixel, from the red channel (bg.r != fill.r).
double coverage(const render::Image& im, int x, int y, Color bg, Color fill) {
  return (pixel(im, x, y).r - bg.r) / static_cast<double>(fill.r - bg.r);
}

TEST(Canvas, RunsOnThePinnedSoftwareDriver) {
  Canvas c(small());
  EXPECT_NE(c.renderer().find("llvmpipe"), std::string::npos) << c.renderer();
  EXPECT_EQ(c.width(), 160);
  EXPECT_EQ(c.height(), 100);
}

TEST(Canvas, ClearAndPixelAlignedRectsGiveExactColours) {
  Canvas c(small());
  const Color bg{12, 34, 56, 255};
  c.clear(bg);
  c.rect({10, 20}, {30, 50}, kRed);  // pixels 10..29 × 20..49
  const render::Image im = c.read();
  ASSERT_EQ(im.width, 160);
  ASSERT_EQ(im.height, 100);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const bool inside = x >= 10 && x < 30 && y >= 20 && y < 50;
      ASSERT_EQ(pixel(im, x, y), inside ? kRed : bg) << x << "," << y;
    }
}

TEST(Canvas, ClearRectSnapsToPixelCentres) {
  Canvas c(small());
  c.clear(kBlack);
  c.clear_rect({10.4, 5.6}, {20.5, 9.0}, kRed);  // centres 10.5..19.5 and 6.5..8.5
  const render::Image im = c.read();
  EXPECT_EQ(pixel(im, 10, 6), kRed);
  EXPECT_EQ(pixel(im, 19, 8), kRed);
  EXPECT_EQ(pixel(im, 9, 6), kBlack);
  EXPECT_EQ(pixel(im, 20, 6), kBlack);
  EXPECT_EQ(pixel(im, 10, 5), kBlack);
  EXPECT_EQ(pixel(im, 10, 9), kBlack);
}

TEST(Canvas, TopOfTheViewIsRowZero) {
  Canvas c(small());
  c.clear(kBlack);
  // Pixel view: y down from the top.
  c.rect({0, 0}, {160, 10}, kRed);
  render::Image im = c.read();
  EXPECT_EQ(pixel(im, 80, 0), kRed);
  EXPECT_EQ(pixel(im, 80, 9), kRed);
  EXPECT_EQ(pixel(im, 80, 10), kBlack);
  EXPECT_EQ(pixel(im, 80, 99), kBlack);
  // A y-up view (y1 > y0): the largest y is the top edge.
  c.clear(kBlack);
  c.set_view(0, 0, 16, 10);
  c.rect({0, 9}, {16, 10}, kRed);
  im = c.read();
  EXPECT_EQ(pixel(im, 80, 0), kRed);
  EXPECT_EQ(pixel(im, 80, 9), kRed);
  EXPECT_EQ(pixel(im, 80, 10), kBlack);
  EXPECT_EQ(pixel(im, 80, 99), kBlack);
  // Left is column 0 in both.
  c.clear(kBlack);
  c.rect({0, 0}, {1, 10}, kRed);
  im = c.read();
  EXPECT_EQ(pixel(im, 0, 50), kRed);
  EXPECT_EQ(pixel(im, 159, 50), kBlack);
}

TEST(Canvas, DiscEdgesAreAntiAliasedAndCoverTheirArea) {
  Canvas c(small(200, 200));
  const Color bg{0, 0, 0, 255}, fill{250, 250, 250, 255};
  c.clear(bg);
  const double r = 37.3;
  c.disc({100.2, 99.7}, r, fill);
  const render::Image im = c.read();
  double sum = 0;
  int partial = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const double k = coverage(im, x, y, bg, fill);
      sum += k;
      if (k > 0.05 && k < 0.95) ++partial;
    }
  const double area = 3.14159265358979 * r * r;
  EXPECT_NEAR(sum, area, area * 0.003);
  EXPECT_GT(partial, 150);  // an aliased edge would have none
  EXPECT_EQ(pixel(im, 100, 100), fill);  // exact colour inside
  EXPECT_EQ(pixel(im, 100, 100 + 40), bg);
}

TEST(Canvas, LinesCoverTheirWidthTimesLength) {
  for (double width : {0.5, 1.0, 2.5, 6.0}) {
    Canvas c(small(200, 100));
    const Color bg{0, 0, 0, 255}, fill{250, 250, 250, 255};
    c.clear(bg);
    c.line({20.3, 30.0}, {170.3, 70.0}, width, fill);
    const render::Image im = c.read();
    double sum = 0;
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 200; ++x) sum += coverage(im, x, y, bg, fill);
    const double expect = width * std::hypot(150.0, 40.0);
    EXPECT_NEAR(sum, expect, expect * 0.03 + 1.0) << "width " << width;
  }
}

TEST(Canvas, SectorFollowsTheAngleConvention) {
  Canvas c(small(100, 100));
  c.clear(kBlack);
  // Pixel view is y down: 0..90° counter-clockwise in view coordinates is the lower right.
  c.sector({50, 50}, 40, 0, 90, kRed);
  const render::Image im = c.read();
  EXPECT_EQ(pixel(im, 65, 65), kRed);
  EXPECT_EQ(pixel(im, 35, 65), kBlack);
  EXPECT_EQ(pixel(im, 65, 35), kBlack);
  // Wider than 180°.
  c.clear(kBlack);
  c.sector({50, 50}, 40, 45, 315, kRed);
  const render::Image im2 = c.read();
  EXPECT_EQ(pixel(im2, 30, 50), kRed);
  EXPECT_EQ(pixel(im2, 80, 50), kBlack);
}

TEST(Canvas, TranslucentColoursBlendOver) {
  Canvas c(small());
  c.clear({0, 0, 200, 255});
  c.rect({0, 0}, {160, 100}, {200, 0, 0, 128});
  const render::Image im = c.read();
  const Color p = pixel(im, 50, 50);
  EXPECT_NEAR(p.r, 100, 1);
  EXPECT_NEAR(p.b, 100, 1);
  EXPECT_EQ(p.a, 255);
}

TEST(Canvas, TextDrawsGlyphsWhereAsked) {
  Canvas c(small(200, 60));
  c.clear(kBlack);
  const double w = c.text_width("372", 20);
  EXPECT_GT(w, 25);
  EXPECT_LT(w, 45);
  EXPECT_GT(c.text_width("372", 20, render::Weight::Bold), w);
  EXPECT_NEAR(c.text_width("372372", 20), 2 * w, 1.0);
  c.text({100, 40}, "372", 20, {255, 255, 255, 255}, render::Align::Center);
  const render::Image im = c.read();
  int inside = 0, outside = 0, x_min = 1000, x_max = -1, y_min = 1000, y_max = -1;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 200; ++x) {
      if (pixel(im, x, y).r == 0) continue;
      const bool in_box = x >= 100 - w / 2 - 2 && x <= 100 + w / 2 + 2 && y >= 40 - 20 && y <= 42;
      (in_box ? inside : outside)++;
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  EXPECT_GT(inside, 60);
  EXPECT_EQ(outside, 0);
  EXPECT_LE(y_max, 40);        // digits sit on the baseline
  EXPECT_GE(y_min, 40 - 16);   // and are about 0.73 em tall
  EXPECT_LE(y_min, 40 - 12);
  EXPECT_NEAR((x_min + x_max + 1) / 2.0, 100.0, 2.0);
}

TEST(Canvas, RightAlignedTextEndsAtThePoint) {
  Canvas c(small(200, 60));
  c.clear(kBlack);
  c.text({150, 40}, "88", 24, {255, 255, 255, 255}, render::Align::Right, render::Weight::Bold);
  const render::Image im = c.read();
  int x_max = -1;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 200; ++x)
      if (pixel(im, x, y).r > 0) x_max = std::max(x_max, x);
  EXPECT_GE(x_max, 145);
  EXPECT_LE(x_max, 150);
}

TEST(Canvas, BadFontPathIsAnErrorNamingIt) {
  CanvasOptions o = small();
  o.font_path = "/nonexistent/fonts/Nope.ttf";
  try {
    Canvas c(o);
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/fonts/Nope.ttf"), std::string::npos) << e.what();
  }
  o.font_path.clear();
  o.bold_font_path = "/nonexistent/Bold.ttf";
  EXPECT_THROW({ Canvas c(o); }, render::RenderError);
}

TEST(Canvas, BadSizesAndMeshesAreErrors) {
  CanvasOptions o = small();
  o.width = 0;
  EXPECT_THROW({ Canvas c(o); }, render::RenderError);
  Canvas c(small());
  EXPECT_THROW(c.mesh({{0, 0}, {1, 0}, {1, 1}}, {kRed}), render::RenderError);
  EXPECT_THROW(c.set_view(0, 0, 0, 1), render::RenderError);
}

TEST(Canvas, MeshTilesWithoutSeams) {
  Canvas c(small(100, 100));
  c.clear(kBlack);
  std::vector<render::Point> pts;
  for (int k = 0; k < 4; ++k) {  // four 25-wide columns, each two triangles
    const double x0 = 25.0 * k + 0.37, x1 = x0 + 25.0;
    pts.insert(pts.end(), {{x0, 0}, {x1, 0}, {x1, 100}, {x0, 0}, {x1, 100}, {x0, 100}});
  }
  c.mesh(pts, std::vector<Color>(pts.size(), Color{200, 30, 40, 128}));
  const render::Image im = c.read();
  for (int x = 1; x < 100; ++x) EXPECT_EQ(pixel(im, x, 50).r, pixel(im, 50, 50).r) << x;
}

// The same drawing on several threads at once, each with its own canvas, gives the
// single-threaded picture.
void scene(Canvas& c) {
  c.clear({20, 90, 40, 255});
  for (int i = 0; i < 30; ++i) {
    c.disc({10.0 + 5 * i, 20.0 + (i % 7) * 9}, 3.5, {250, 200, 20, 255});
    c.line({0, 1.0 * i}, {160, 100 - 1.0 * i}, 1.5, {255, 255, 255, 180});
  }
  c.text({5, 95}, "pitch 2:1", 14, {255, 255, 255, 255});
}

TEST(Canvas, CanvasesOnSeveralThreadsDrawTheSamePicture) {
  Canvas single(small());
  scene(single);
  const render::Image expect = single.read();
  std::vector<render::Image> got(3);
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&got, t] {
      Canvas c(small());
      for (int round = 0; round < 3; ++round) {
        scene(c);
        got[static_cast<std::size_t>(t)] = c.read();
      }
    });
  for (auto& th : threads) th.join();
  for (const auto& im : got) EXPECT_EQ(im.rgba, expect.rgba);
  // The first canvas still works on this thread after the others.
  scene(single);
  EXPECT_EQ(single.read().rgba, expect.rgba);
}

TEST(Canvas, TwoCanvasesTakeTurnsOnOneThread) {
  Canvas a(small()), b(small());
  a.clear(kRed);
  b.clear(kBlack);
  a.rect({0, 0}, {10, 10}, kBlack);
  b.rect({0, 0}, {10, 10}, kRed);
  const render::Image ia = a.read(), ib = b.read();
  EXPECT_EQ(pixel(ia, 5, 5), kBlack);
  EXPECT_EQ(pixel(ia, 50, 50), kRed);
  EXPECT_EQ(pixel(ib, 5, 5), kRed);
  EXPECT_EQ(pixel(ib, 50, 50), kBlack);
}

TEST(Canvas, MultisamplingIsAvailable) {
  CanvasOptions o = small();
  o.samples = 4;
  Canvas c(o);
  c.clear(kBlack);
  c.rect({10, 20}, {30, 50}, kRed);
  const render::Image im = c.read();
  EXPECT_EQ(pixel(im, 20, 30), kRed);
  EXPECT_EQ(pixel(im, 50, 30), kBlack);
}

}  // namespace

namespace {

TEST(Canvas, StoredBackgroundComesBackWhole) {
  Canvas c(small());
  EXPECT_FALSE(c.restore_background());  // none stored yet
  c.clear({10, 20, 30, 255});
  c.disc({80, 50}, 20, kRed);
  c.store_background();
  const render::Image want = c.read();
  c.rect({0, 0}, {160, 100}, {0, 255, 0, 255});
  c.text({10, 50}, "x", 20, {255, 255, 255, 255});
  EXPECT_TRUE(c.restore_background());
  EXPECT_EQ(c.read().rgba, want.rgba);
  c.disc({10, 10}, 5, kBlack);  // drawing goes on over the restored copy
  EXPECT_EQ(pixel(c.read(), 10, 10), kBlack);
}

TEST(TextDecode, Utf8CodePointsAndBadBytes) {
  EXPECT_EQ(render::decode_utf8("a\xC3\xBC\xE2\x82\xAC\xF0\x9F\x98\x80"),
            (std::vector<char32_t>{U'a', 0xFC, 0x20AC, 0x1F600}));
  EXPECT_EQ(render::decode_utf8("\xFF" "b"), (std::vector<char32_t>{0xFFFD, U'b'}));
  EXPECT_EQ(render::decode_utf8("\xC3"), (std::vector<char32_t>{0xFFFD}));       // cut short
  EXPECT_EQ(render::decode_utf8("\xE2\x28\xA1"), (std::vector<char32_t>{0xFFFD, U'(', 0xFFFD}));
}

TEST(Canvas, NonAsciiTextHasWidth) {
  Canvas c(small());
  EXPECT_GT(c.text_width("Müller", 16), c.text_width("Mller", 16));
}

}  // namespace

namespace {

TEST(Canvas, CanvasesMadeHereDrawOnWorkerThreads) {
  Canvas single(small());
  scene(single);
  const render::Image expect = single.read();
  std::vector<std::unique_ptr<Canvas>> canvases;
  for (int t = 0; t < 3; ++t) canvases.push_back(std::make_unique<Canvas>(small()));
  std::vector<render::Image> got(canvases.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < canvases.size(); ++t)
    threads.emplace_back([&, t] {
      scene(*canvases[t]);
      got[t] = canvases[t]->read();
    });
  for (auto& th : threads) th.join();
  for (const auto& im : got) EXPECT_EQ(im.rgba, expect.rgba);
}

}  // namespace

namespace {

// Filling the glyph atlas (1024×1024 texels) starts it over; text drawn afterwards, and a
// string laid out across the reset, looks the same as before.
TEST(Canvas, TextSurvivesAFullGlyphAtlas) {
  Canvas c(small(300, 80));
  auto hello = [&] {
    c.clear(kBlack);
    c.text({10, 60}, "Hello 42", 40, {255, 255, 255, 255});
    return c.read();
  };
  const render::Image before = hello();
  std::string all;
  for (char ch = 33; ch < 127; ++ch) all.push_back(ch);
  for (int size = 20; size < 120; size += 3) c.text({0, 40}, all, size, {255, 255, 255, 255});  // far past 1024²
  EXPECT_EQ(hello().rgba, before.rgba);
}

}  // namespace
