// The match picture: a golden image of the kick-off, the ball and players on the pixels
// their coordinates give, the score bar's text, overlays in their layers.
#include "render/match_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/demo_frame.hpp"
#include "render/overlays.hpp"
#include "sim/log/rcg_reader.hpp"
#include "render_test_env.hpp"

namespace {

using render::Color;
using render::Frame;
using render::Image;
using render::MatchRenderer;
using render::MatchRenderOptions;
using render_test::pixel;
using render_test::same_rgb;

MatchRenderOptions options(int w, int h) {
  render_test::pin_driver();
  MatchRenderOptions o;
  o.canvas.width = w;
  o.canvas.height = h;
  return o;
}

Frame empty_frame() {
  Frame f = render::kickoff_frame();
  for (auto& p : f.players) p.enabled = false;
  return f;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, n = 0;
  double sx = 0, sy = 0;
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
    sx += x + 0.5;
    sy += y + 0.5;
    ++n;
  }
  double cx() const { return (x0 + x1 + 1) / 2.0; }
  double cy() const { return (y0 + y1 + 1) / 2.0; }
};

Box find(const Image& im, Color c, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = im.width;
  if (y1 < 0) y1 = im.height;
  Box b;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (same_rgb(pixel(im, x, y), c)) b.add(x, y);
  return b;
}

// Golden image: the kick-off picture at 640×416. Tolerance: every channel of at least
// 99.95% of the pixels within 2 of the stored picture, and no channel anywhere off by more
// than 48 (room for a glyph edge of another FreeType build). Measured: llvmpipe is exact
// with 256- and 128-bit vectors (LP_NATIVE_VECTOR_WIDTH=128); softpipe differs by at most 2
// on 2.9% of the pixels. PITCH_UPDATE_GOLDEN=1 rewrites the stored picture.
TEST(MatchRenderer, KickOffMatchesTheGoldenImage) {
  MatchRenderer r(options(640, 416));
  const Image im = r.draw(render::kickoff_frame());
  const std::string golden = render_test::data_path("kickoff_640x416.png");
  if (std::getenv("PITCH_UPDATE_GOLDEN")) {
    render::write_png(golden, im);
    GTEST_SKIP() << "golden image rewritten: " << golden;
  }
  const Image want = render::read_png(golden);
  ASSERT_EQ(want.width, im.width);
  ASSERT_EQ(want.height, im.height);
  int off = 0, worst = 0;
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(im.rgba[i + k]) - int(want.rgba[i + k])));
    worst = std::max(worst, d);
    if (d > 2) ++off;
  }
  const int pixels = im.width * im.height;
  if (off > pixels / 2000 || worst > 48) {
    const std::string got = (std::filesystem::temp_directory_path() / "kickoff_640x416.actual.png").string();
    render::write_png(got, im);
    ADD_FAILURE() << off << " pixels differ by more than 2 (worst " << worst << "); picture written to " << got;
  }
}

TEST(MatchRenderer, TheBallLandsWhereItsCoordinatesSay) {
  MatchRenderer r(options(1280, 832));
  for (sim::Vec2 at : {sim::Vec2(12.3, -7.9), sim::Vec2(-30.77, 21.42), sim::Vec2(44.05, 2.6)}) {
    Frame f = empty_frame();
    f.ball = at;
    const Image im = r.draw(f);
    const int bar = static_cast<int>(render::score_bar_height(im.width, im.height));
    const Box b = find(im, {255, 255, 255, 255}, 0, bar);  // the bar's right panel has white text
    ASSERT_GT(b.n, 10) << "no ball pixels at " << at.x << "," << at.y;
    const render::Point want = r.geometry().to_pixel(at.x, at.y, im.width, im.height);
    EXPECT_NEAR(b.sx / b.n, want.x, 0.3) << at.x;
    EXPECT_NEAR(b.sy / b.n, want.y, 0.3) << at.y;
    EXPECT_LT(b.x1 - b.x0, 10);  // nothing else pure white on an empty pitch
  }
}

TEST(MatchRenderer, PlayersLandWhereTheirCoordinatesSayAtTheirScaledSize) {
  MatchRenderOptions o = options(1280, 832);
  o.view_cones = false;
  MatchRenderer r(o);
  Frame f = empty_frame();
  f.ball = {0, 30};
  render::FramePlayer& left = f.players[4];
  left.enabled = true;
  left.pos = {-20.37, 10.61};
  left.body_deg = 0;
  render::FramePlayer& right = f.players[sim::kTeamSize + 6];
  right.enabled = true;
  right.pos = {15.2, -12.9};
  right.body_deg = 90;
  render::FramePlayer& keeper = f.players[sim::kTeamSize];
  keeper.enabled = true;
  keeper.pos = {48.0, 1.0};
  const Image im = r.draw(f);
  const double ppm = r.geometry().pixels_per_metre(im.width);
  const auto& pal = o.palette;
  for (const auto* p : {&left, &right, &keeper}) {
    const int side = p->side == sim::Side::Right ? 1 : 0;
    const Color c = p->goalie ? pal.goalie[side] : pal.team[side];
    const render::Point want = r.geometry().to_pixel(p->pos.x, p->pos.y, im.width, im.height);
    const int r_px = static_cast<int>(std::ceil(p->size * o.player_scale * ppm)) + 2;
    const Box b = find(im, c, static_cast<int>(want.x) - r_px, static_cast<int>(want.y) - r_px,
                       static_cast<int>(want.x) + r_px + 1, static_cast<int>(want.y) + r_px + 1);
    ASSERT_GT(b.n, 20) << p->unum;
    EXPECT_NEAR(b.cx(), want.x, 0.75) << p->unum;
    EXPECT_NEAR(b.cy(), want.y, 0.75) << p->unum;
    // The fill's extent is the scaled radius less the inner half of the 1.5 px outline and
    // its half-pixel ramp.
    EXPECT_NEAR((b.x1 - b.x0 + 1) / 2.0, p->size * o.player_scale * ppm - 1.25, 0.75) << p->unum;
  }
  // Left half of the pitch is the left of the picture, negative y the top.
  const render::Point lp = r.geometry().to_pixel(left.pos.x, left.pos.y, im.width, im.height);
  EXPECT_LT(lp.x, im.width / 2);
  EXPECT_GT(lp.y, im.height / 2);
}

TEST(MatchRenderer, GeometryKeepsMetresSquareAndThePitchBelowTheBar) {
  for (auto [w, h] : {std::pair{1280, 832}, std::pair{640, 416}, std::pair{1920, 1080}, std::pair{800, 800}}) {
    const render::PitchGeometry g = render::pitch_layout(w, h);
    const double sx = w / (g.metres_x1 - g.metres_x0), sy = h / (g.metres_y1 - g.metres_y0);
    EXPECT_NEAR(sx, sy, 1e-9);
    const render::Point top_left = g.to_pixel(-52.5, -34, w, h), bottom_right = g.to_pixel(52.5, 34, w, h);
    EXPECT_GT(top_left.x, 0);
    EXPECT_GT(top_left.y, render::score_bar_height(w, h));
    EXPECT_LT(bottom_right.x, w);
    EXPECT_LT(bottom_right.y, h);
    EXPECT_NEAR(g.to_pixel(0, 0, w, h).x, w / 2.0, 1e-9);
  }
}

TEST(MatchRenderer, TheScoreBarShowsNamesScoreModeAndCycle) {
  MatchRenderOptions o = options(1280, 832);
  MatchRenderer r(o);
  Frame f = empty_frame();
  f.team_names = {"HELIOS_L", "HELIOS_R"};
  f.mode = sim::PlayMode::PlayOn;
  f.time = 372;
  const Image a = r.draw(f);
  const int bar = static_cast<int>(render::score_bar_height(1280, 832));
  // Text pixels in each panel: not the panel's colour.
  auto ink = [&](const Image& im, int x0, int x1, Color panel) {
    int n = 0;
    for (int y = 0; y < bar; ++y)
      for (int x = x0; x < x1; ++x)
        if (!same_rgb(pixel(im, x, y), panel)) ++n;
    return n;
  };
  EXPECT_GT(ink(a, 0, 200, o.palette.team[0]), 100);       // left name
  EXPECT_GT(ink(a, 1080, 1280, o.palette.team[1]), 100);   // right name
  EXPECT_GT(ink(a, 500, 780, o.palette.bar), 100);         // mode and cycle
  // A goal changes only the bar, at the left score.
  f.score = {3, 0};
  const Image b = r.draw(f);
  Box diff;
  for (int y = 0; y < b.height; ++y)
    for (int x = 0; x < b.width; ++x)
      if (pixel(a, x, y) != pixel(b, x, y)) diff.add(x, y);
  ASSERT_GT(diff.n, 20);
  EXPECT_LT(diff.y1, bar);
  EXPECT_GT(diff.x0, 300);
  EXPECT_LT(diff.x1, 1280 * 0.34);
  // So does the cycle, in the middle.
  f.time = 373;
  const Image c = r.draw(f);
  Box tdiff;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (pixel(b, x, y) != pixel(c, x, y)) tdiff.add(x, y);
  ASSERT_GT(tdiff.n, 5);
  EXPECT_LT(tdiff.y1, bar);
  EXPECT_GT(tdiff.x0, 640);
  EXPECT_LT(tdiff.x1, 1280 - 1280 * 0.34);
}

TEST(MatchRenderer, OverlaysDrawInTheirLayerInPitchMetres) {
  MatchRenderOptions o = options(640, 416);
  o.view_cones = false;
  MatchRenderer r(o);
  Frame f = empty_frame();
  render::FramePlayer& p = f.players[2];
  p.enabled = true;
  p.pos = {-10, 5};
  const Color cover{10, 20, 250, 255};
  const render::Point at = r.geometry().to_pixel(-10, 5, 640, 416);
  // Above the players: the player disappears under a filled square around him.
  render::FunctionOverlay above([&](render::Canvas& c, const Frame&) { c.rect({-13, 2}, {-7, 8}, cover); });
  Image im = r.draw(f, {&above});
  EXPECT_EQ(pixel(im, static_cast<int>(at.x), static_cast<int>(at.y)), cover);
  // Below: the player's colour is on top.
  render::FunctionOverlay below([&](render::Canvas& c, const Frame&) { c.rect({-13, 2}, {-7, 8}, cover); },
                                render::OverlayLayer::BelowPlayers);
  im = r.draw(f, {&below});
  EXPECT_GT(find(im, o.palette.team[0]).n, 10);
  EXPECT_EQ(pixel(im, static_cast<int>(at.x) + 12, static_cast<int>(at.y)), cover);  // 2.4 m right
  // The score bar stays over every overlay.
  render::FunctionOverlay everywhere([&](render::Canvas& c, const Frame&) { c.rect({-80, -60}, {80, 60}, cover); });
  im = r.draw(f, {&everywhere});
  EXPECT_EQ(pixel(im, 320, 2), o.palette.bar);
  EXPECT_EQ(pixel(im, 320, 300), cover);
}

TEST(MatchRenderer, MarksCardsConesAndStaminaChangeThePicture) {
  MatchRenderOptions o = options(640, 416);
  MatchRenderer r(o);
  MatchRenderOptions no_cones = o;
  no_cones.view_cones = false;
  MatchRenderer bare(no_cones);
  Frame f = empty_frame();
  render::FramePlayer& p = f.players[3];
  p.enabled = true;
  p.pos = {0, 10};
  p.view_width_deg = 120;
  auto changed = [](const Image& a, const Image& b) {
    int n = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
      if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++n;
    return n;
  };
  const Image plain = r.draw(f);
  for (std::uint32_t bit : {sim::KICK, sim::TACKLE, sim::CATCH, sim::PLAYER_COLLIDE, sim::YELLOW_CARD, sim::RED_CARD}) {
    p.state = sim::STAND | bit;
    EXPECT_GT(changed(r.draw(f), plain), 8) << "state bit 0x" << std::hex << bit;
  }
  p.state = sim::STAND;
  // The cone's area follows the view width.
  p.view_width_deg = 60;
  const int narrow = changed(r.draw(f), bare.draw(f));
  p.view_width_deg = 180;
  const int wide = changed(r.draw(f), bare.draw(f));
  EXPECT_GT(narrow, 50);
  EXPECT_GT(wide, narrow * 2);
  p.view_width_deg = 120;
  p.stamina = 1000;
  EXPECT_GT(changed(r.draw(f), plain), 5);  // the stamina bar
}

}  // namespace

namespace {

// Every player of a real rcssserver show line (cycle 372 of the 600-cycle helios log, the
// picture soccerwindow2 shows as frame 400) is drawn in its colour at its place.
TEST(MatchRenderer, DrawsTheRealServersShowLine) {
  const sim::RcgLog log = sim::read_rcg(std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz");
  const sim::Params params = sim::params_from_log(log);
  const std::vector<sim::PlayerType> types = sim::player_types_from_log(log);
  MatchRenderOptions o = options(1280, 832);
  o.view_cones = false;
  MatchRenderer r(o);
  const Frame f = render::make_frame(log.frames[400], params, types);
  ASSERT_EQ(f.time, 372);
  const Image im = r.draw(f);
  const double ppm = r.geometry().pixels_per_metre(im.width);
  int checked = 0;
  for (const render::FramePlayer& p : f.players) {
    ASSERT_TRUE(p.enabled);
    bool crowded = false;  // another player's disc may cover this one
    for (const render::FramePlayer& q : f.players)
      if (&q != &p && std::hypot(q.pos.x - p.pos.x, q.pos.y - p.pos.y) < 3 * p.size * o.player_scale) crowded = true;
    if (crowded) continue;
    // Half way to the rim, behind the body direction: the team (or goalie) colour.
    const double back = (p.body_deg + 180.0) * 3.14159265358979 / 180.0, d = 0.5 * p.size * o.player_scale;
    const render::Point at = r.geometry().to_pixel(p.pos.x + d * std::cos(back), p.pos.y + d * std::sin(back), im.width, im.height);
    const int side = p.side == sim::Side::Right ? 1 : 0;
    const Color want = p.goalie ? o.palette.goalie[side] : o.palette.team[side];
    EXPECT_TRUE(same_rgb(pixel(im, static_cast<int>(at.x), static_cast<int>(at.y)), want))
        << (side ? "r" : "l") << p.unum << " at " << at.x << "," << at.y << " ppm " << ppm;
    ++checked;
  }
  EXPECT_GE(checked, 18);
}

TEST(MatchRenderer, RepeatedFramesGiveTheSamePicture) {
  MatchRenderer r(options(640, 416));
  Frame a = render::kickoff_frame();
  Frame b = a;
  b.ball = {20, 10};
  b.players[3].pos = {-5, -5};
  const Image first = r.draw(a);
  const Image other = r.draw(b);
  EXPECT_NE(first.rgba, other.rgba);
  EXPECT_EQ(r.draw(a).rgba, first.rgba);  // the cached pitch is restored, nothing of b stays
  // Another goal width redraws the pitch.
  Frame wide = a;
  wide.goal_width = 20.0;
  EXPECT_NE(r.draw(wide).rgba, first.rgba);
  EXPECT_EQ(r.draw(a).rgba, first.rgba);
}

TEST(MatchRenderer, TheBallTrailFadesBehindTheBall) {
  MatchRenderer r(options(1280, 832));
  Frame f = empty_frame();
  f.ball = {10, 0};
  const Image plain = r.draw(f);
  f.ball_trail = {{4, 0}, {6, 0}, {8, 0}};
  const Image trail = r.draw(f);
  auto brightness = [&](const Image& im, double x) {
    const render::Point p = r.geometry().to_pixel(x, 0, im.width, im.height);
    return pixel(im, static_cast<int>(p.x), static_cast<int>(p.y)).g;
  };
  EXPECT_GT(brightness(trail, 8), brightness(plain, 8));
  EXPECT_GT(brightness(trail, 8), brightness(trail, 4));  // newer is brighter
  EXPECT_GT(brightness(trail, 4), brightness(plain, 4));
}

TEST(MatchRenderer, FlagsAreDrawnWhenAsked) {
  MatchRenderOptions o = options(1280, 832);
  MatchRenderer plain(o);
  o.flags = true;
  MatchRenderer flagged(o);
  const Frame f = empty_frame();
  const Image a = plain.draw(f), b = flagged.draw(f);
  // The flag "f t l 50" at (-50, -39), outside the pitch.
  const render::Point p = flagged.geometry().to_pixel(-50, -39, 1280, 832);
  EXPECT_NE(pixel(a, static_cast<int>(p.x), static_cast<int>(p.y)), pixel(b, static_cast<int>(p.x), static_cast<int>(p.y)));
  EXPECT_GT(pixel(b, static_cast<int>(p.x), static_cast<int>(p.y)).r, 200);
}

}  // namespace
