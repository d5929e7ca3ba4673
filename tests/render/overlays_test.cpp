// The ready overlay layers draw where their pitch coordinates say, in their colours.
#include "render/overlays.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "render/demo_frame.hpp"
#include "render_test_env.hpp"

namespace {

using render::Color;
using render::Image;
using render_test::pixel;

struct Scene {
  render::MatchRenderer renderer;
  render::Frame frame;
  Scene() : renderer(opts()), frame(render::kickoff_frame()) {
    for (auto& p : frame.players) p.enabled = false;
    frame.ball = {0, 30};
  }
  static render::MatchRenderOptions opts() {
    render_test::pin_driver();
    render::MatchRenderOptions o;
    o.canvas.width = 640;
    o.canvas.height = 416;
    return o;
  }
  render::Point px(double x, double y) const { return renderer.geometry().to_pixel(x, y, 640, 416); }
};

int count_near(const Image& im, Color c, int tol) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const Color p = pixel(im, x, y);
      if (std::abs(p.r - c.r) <= tol && std::abs(p.g - c.g) <= tol && std::abs(p.b - c.b) <= tol) ++n;
    }
  return n;
}

TEST(Overlays, HeatColourRampEndsAndMiddle) {
  EXPECT_EQ(render::heat_color(0.0), (Color{20, 30, 140, 255}));
  EXPECT_EQ(render::heat_color(1.0), (Color{230, 30, 30, 255}));
  EXPECT_EQ(render::heat_color(0.5), (Color{40, 200, 70, 255}));
  EXPECT_EQ(render::heat_color(-3.0), render::heat_color(0.0));
  EXPECT_EQ(render::heat_color(std::nan("")), render::heat_color(0.0));
  EXPECT_EQ(render::heat_color(7.0), render::heat_color(1.0));
}

TEST(Overlays, HeatMapCellsTakeTheRampColours) {
  Scene s;
  render::HeatMapOverlay heat;
  heat.x0 = -40;
  heat.x1 = 40;
  heat.y0 = -20;
  heat.y1 = 20;
  heat.cols = 2;
  heat.rows = 1;
  heat.values = {0.0, 10.0};
  heat.alpha = 255;
  const Image im = s.renderer.draw(s.frame, {&heat});
  const render::Point a = s.px(-20, 10), b = s.px(20, -10);
  EXPECT_EQ(pixel(im, int(a.x), int(a.y)), render::heat_color(0.0));
  EXPECT_EQ(pixel(im, int(b.x), int(b.y)), render::heat_color(1.0));
  heat.values = {1.0};
  EXPECT_THROW(s.renderer.draw(s.frame, {&heat}), render::RenderError);
}

TEST(Overlays, BeliefEllipseFollowsTheCovariance) {
  Scene s;
  render::BeliefOverlay belief;
  belief.ellipse = true;
  belief.mean = {10, -5};
  belief.cov_xx = 16.0;  // sigma 4 m along x
  belief.cov_yy = 1.0;   // sigma 1 m along y
  belief.sigmas = 1.0;
  belief.color = {255, 0, 255, 255};
  const Image im = s.renderer.draw(s.frame, {&belief});
  // The outline crosses the x axis 4 m from the mean, the y axis 1 m from it.
  auto magenta_near = [&](double x, double y) {
    const render::Point p = s.px(x, y);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Color c = pixel(im, int(p.x) + dx, int(p.y) + dy);
        if (c.r > 200 && c.g < 80 && c.b > 200) return true;
      }
    return false;
  };
  EXPECT_TRUE(magenta_near(14, -5));
  EXPECT_TRUE(magenta_near(6, -5));
  EXPECT_TRUE(magenta_near(10, -4));
  EXPECT_FALSE(magenta_near(10, -1));  // 4 m off along y: outside
  EXPECT_FALSE(magenta_near(12, -3.5));
}

TEST(Overlays, ParticlesAreDotsWithWeightedOpacity) {
  Scene s;
  render::BeliefOverlay belief;
  belief.particles = {{{-20, -10}, 1.0}, {{20, 10}, 0.1}};
  belief.particle_radius_px = 3.0;
  belief.color = {255, 0, 255, 255};
  const Image im = s.renderer.draw(s.frame, {&belief});
  const render::Point a = s.px(-20, -10), b = s.px(20, 10);
  const Color full = pixel(im, int(a.x), int(a.y)), faint = pixel(im, int(b.x), int(b.y));
  EXPECT_EQ(full, (Color{255, 0, 255, 255}));
  EXPECT_GT(faint.r, 60);
  EXPECT_LT(faint.r, 200);
}

TEST(Overlays, TargetArrowRunsFromTheKickerToTheTargetWithALabel) {
  Scene s;
  render::TargetOverlay target;
  target.kind = render::TargetOverlay::Kind::Shot;
  target.from = {30, 0};
  target.to = {52.5, 3};
  target.label = "shot 0.91";
  const Image plain = s.renderer.draw(s.frame);
  const Image im = s.renderer.draw(s.frame, {&target});
  const Color c = render::TargetOverlay::kind_color(target.kind);
  EXPECT_GT(count_near(im, c, 10), count_near(plain, c, 10) + 60);
  const render::Point mid = s.px(41.25, 1.5);
  EXPECT_EQ(pixel(im, int(mid.x), int(mid.y)), c);
  // The label is to the upper right of the target.
  const render::Point t = s.px(52.5, 3);
  int ink = 0;
  for (int y = int(t.y) - 30; y < int(t.y); ++y)
    for (int x = int(t.x) + 5; x < std::min(640, int(t.x) + 90); ++x)
      if (pixel(im, x, y) != pixel(plain, x, y)) ++ink;
  EXPECT_GT(ink, 40);
  EXPECT_STREQ(render::TargetOverlay::kind_name(render::TargetOverlay::Kind::Dribble), "dribble");
}

}  // namespace
