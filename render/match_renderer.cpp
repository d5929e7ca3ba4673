// The broadcast diagram: pitch (stripes, lines, areas, goals), then BelowPlayers overlays,
// view cones, players, ball and trail, AbovePlayers overlays, and the score bar on top.
#include "render/match_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/field.hpp"
#include "sim/landmarks.hpp"
#include "sim/playmode.hpp"

namespace render {
namespace {

namespace g = sim::field;

constexpr double kHalfLength = g::kPitchHalfLength;
constexpr double kHalfWidth = g::kPitchHalfWidth;
constexpr double kMarginX = 6.0;           // room for the goals and the x = ±57.5 flags
constexpr double kMarginY = 5.5;           // room for the y = ±39 flags
constexpr double kStripe = 7.5;            // 14 mowing stripes over the length
constexpr double kRad2Deg = 180.0 / 3.14159265358979323846;

Color with_alpha(Color c, int a) {
  c.a = static_cast<unsigned char>(std::clamp(a, 0, 255));
  return c;
}

Color mix(Color a, Color b, double t) {
  auto m = [&](unsigned char x, unsigned char y) {
    return static_cast<unsigned char>(std::lround(x + (y - x) * std::clamp(t, 0.0, 1.0)));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

std::string mode_text(const Frame& f) { return std::string(sim::playmode_name(f.mode)); }

std::string time_text(const Frame& f) {
  std::string s = std::to_string(f.time);
  if (f.stoppage > 0) {
    s.push_back('+');
    s += std::to_string(f.stoppage);
  }
  return s;
}

}  // namespace

Point PitchGeometry::to_pixel(double x, double y, int width, int height) const {
  return {(x - metres_x0) / (metres_x1 - metres_x0) * width, (y - metres_y0) / (metres_y1 - metres_y0) * height};
}

double score_bar_height(int width, int height) {
  // About 40 px at 1280×832; never more than a tenth of the picture.
  return std::round(std::min(height * 0.048, width * 0.04));
}

PitchGeometry pitch_layout(int width, int height) {
  const double bar = score_bar_height(width, height);
  const double avail = std::max(1.0, height - bar);
  const double ppm = std::min(width / (g::kPitchLength + 2 * kMarginX), avail / (g::kPitchWidth + 2 * kMarginY));
  PitchGeometry geo;
  geo.metres_x0 = -width / 2.0 / ppm;
  geo.metres_x1 = width / 2.0 / ppm;
  // The pitch centre sits in the middle of the area below the bar.
  const double centre_row = bar + avail / 2.0;
  geo.metres_y0 = -centre_row / ppm;
  geo.metres_y1 = (height - centre_row) / ppm;
  return geo;
}

struct MatchRenderer::Impl {
  explicit Impl(const MatchRenderOptions& o)
      : options(o), canvas(o.canvas), geo(pitch_layout(canvas.width(), canvas.height())) {
    scale = std::clamp(canvas.height() / 832.0, 0.35, 3.0);
    ppm = geo.pixels_per_metre(canvas.width());
  }

  MatchRenderOptions options;
  Canvas canvas;
  PitchGeometry geo;
  double scale = 1.0;  // UI sizes (text, bars) relative to a 1280×832 picture
  double ppm = 10.0;

  // The pitch is the same in every picture of a match: drawn once, then copied.
  bool background_ready = false;
  double background_goal_width = 0.0;

  double px(double pixels) const { return pixels * scale; }          // UI pixels
  double m(double pixels) const { return pixels * scale / ppm; }     // UI pixels as metres
  // Pitch lines: about their true 12 cm where that is wide, never thinner than 1.5 UI pixels.
  double line_width() const { return std::max(std::max(1.0, px(1.5)), 0.108 * ppm); }
  void pitch_view() { canvas.set_view(geo.metres_x0, geo.metres_y1, geo.metres_x1, geo.metres_y0); }

  void draw_pitch(const Frame& f);
  void draw_goal(double side, double goal_width);
  void draw_flags();
  void draw_cone(const FramePlayer& p);
  void draw_player(const FramePlayer& p);
  void draw_label(const FramePlayer& p);  // number and cards, over every disc
  void draw_ball(const Frame& f);
  void draw_score_bar(const Frame& f);
};

void MatchRenderer::Impl::draw_pitch(const Frame& f) {
  const Palette& pal = options.palette;
  canvas.clear(pal.grass);
  // Stripes: every other 7.5 m band, counted from the left goal line, over the whole picture.
  const double top = geo.metres_y0, bottom = geo.metres_y1;
  const int first = static_cast<int>(std::floor((geo.metres_x0 + kHalfLength) / kStripe));
  const int last = static_cast<int>(std::ceil((geo.metres_x1 + kHalfLength) / kStripe));
  for (int k = first; k <= last; ++k) {
    if ((k % 2 + 2) % 2 != 1) continue;
    const double x = -kHalfLength + k * kStripe;
    canvas.clear_rect({x, top}, {x + kStripe, bottom}, pal.grass_stripe);
  }

  const double lw = line_width();
  const Color lc = pal.lines;
  canvas.polyline({{-kHalfLength, -kHalfWidth}, {kHalfLength, -kHalfWidth}, {kHalfLength, kHalfWidth},
                   {-kHalfLength, kHalfWidth}},
                  lw, lc, true);
  canvas.line({0, -kHalfWidth}, {0, kHalfWidth}, lw, lc);
  canvas.circle({0, 0}, g::kCenterCircleRadius, lw, lc);
  canvas.disc({0, 0}, std::max(0.25, 2.0 / ppm), lc);
  for (double s : {-1.0, 1.0}) {
    const double gx = s * kHalfLength;
    // Penalty area, goal area (open rectangles on the goal line).
    const double pax = gx - s * g::kPenaltyAreaLength, pay = g::kPenaltyAreaHalfWidth;
    canvas.polyline({{gx, -pay}, {pax, -pay}, {pax, pay}, {gx, pay}}, lw, lc);
    const double gax = gx - s * g::kGoalAreaLength, gay = g::kGoalAreaHalfWidth;
    canvas.polyline({{gx, -gay}, {gax, -gay}, {gax, gay}, {gx, gay}}, lw, lc);
    // Penalty spot and the arc outside the area (radius 9.15 around the spot).
    const double spot = gx - s * g::kPenaltySpotDist;
    canvas.disc({spot, 0}, std::max(0.2, 1.6 / ppm), lc);
    const double half = std::acos((g::kPenaltyAreaLength - g::kPenaltySpotDist) / g::kCenterCircleRadius) * kRad2Deg;
    const double facing = s < 0 ? 0.0 : 180.0;
    canvas.arc({spot, 0}, g::kCenterCircleRadius, facing - half, facing + half, lw, lc);
  }
  // Corner arcs, each inside its quarter (angles counter-clockwise in view coordinates, y down).
  canvas.arc({-kHalfLength, -kHalfWidth}, g::kCornerArcRadius, 0, 90, lw, lc);
  canvas.arc({kHalfLength, -kHalfWidth}, g::kCornerArcRadius, 90, 180, lw, lc);
  canvas.arc({kHalfLength, kHalfWidth}, g::kCornerArcRadius, 180, 270, lw, lc);
  canvas.arc({-kHalfLength, kHalfWidth}, g::kCornerArcRadius, 270, 360, lw, lc);
  draw_goal(-1.0, f.goal_width);
  draw_goal(1.0, f.goal_width);
  if (options.flags) draw_flags();
}

void MatchRenderer::Impl::draw_goal(double s, double goal_width) {
  const Palette& pal = options.palette;
  const double gx = s * kHalfLength, back = gx + s * g::kGoalDepth, hw = goal_width / 2.0;
  canvas.rect({std::min(gx, back), -hw}, {std::max(gx, back), hw}, pal.goal);
  // The net: a few light lines across the goal's depth.
  const Color net = with_alpha(pal.lines, 70);
  for (int k = 1; k < 8; ++k) {
    const double y = -hw + goal_width * k / 8.0;
    canvas.line({gx, y}, {back, y}, 1.0, net);
  }
  const double lw = line_width();
  canvas.polyline({{gx, -hw}, {back, -hw}, {back, hw}, {gx, hw}}, lw, pal.lines);
  // Posts at their true place, drawn large enough to see.
  const double post_r = std::max(g::kGoalPostRadius, 2.5 / ppm);
  for (double y : {-hw - g::kGoalPostRadius, hw + g::kGoalPostRadius}) {
    canvas.disc({gx, y}, post_r, pal.lines);
    canvas.circle({gx, y}, post_r, 1.0, pal.outline);
  }
}

void MatchRenderer::Impl::draw_flags() {
  const double h = std::max(0.35, 3.0 / ppm);
  for (const sim::Landmark& l : sim::landmarks()) {
    if (l.goal) continue;
    canvas.rect({l.pos.x - h, l.pos.y - h}, {l.pos.x + h, l.pos.y + h}, Color{255, 255, 255, 200});
    canvas.polyline({{l.pos.x - h, l.pos.y - h}, {l.pos.x + h, l.pos.y - h}, {l.pos.x + h, l.pos.y + h},
                     {l.pos.x - h, l.pos.y + h}},
                    1.0, Color{0, 0, 0, 160}, true);
  }
}

void MatchRenderer::Impl::draw_cone(const FramePlayer& p) {
  // A translucent wedge with its two edges drawn: the view's direction and width at a
  // glance without hiding the grass (no arc: it would double the triangles for little).
  const double r = std::max(3.0, p.size * options.player_scale * 4.0);
  const double dir = p.head_deg(), half = p.view_width_deg / 2.0;
  const bool high = p.view_high;
  canvas.sector({p.pos.x, p.pos.y}, r, dir - half, dir + half, Color{255, 255, 255, static_cast<unsigned char>(high ? 40 : 22)});
  const Color edge{235, 255, 255, static_cast<unsigned char>(high ? 130 : 70)};
  const double a0 = (dir - half) / kRad2Deg, a1 = (dir + half) / kRad2Deg;
  canvas.polyline({{p.pos.x + r * std::cos(a0), p.pos.y + r * std::sin(a0)}, {p.pos.x, p.pos.y},
                   {p.pos.x + r * std::cos(a1), p.pos.y + r * std::sin(a1)}},
                  px(1.0), edge);
}

void MatchRenderer::Impl::draw_player(const FramePlayer& p) {
  const Palette& pal = options.palette;
  const int side = p.side == sim::Side::Right ? 1 : 0;
  const Point c{p.pos.x, p.pos.y};
  const double r = p.size * options.player_scale;

  if (options.kickable_areas) canvas.circle(c, p.kickable_area, px(1.0), Color{255, 255, 255, 60});

  // Action marks: rings just outside the disc.
  double ring = r + m(3.0);
  auto mark = [&](Color col, double width) {
    canvas.circle(c, ring, width, col);
    ring += m(width + 1.0);
  };
  if (p.has(sim::KICK)) mark(Color{255, 255, 255, 255}, px(2.5));
  if (p.has(sim::KICK_FAULT)) mark(Color{255, 255, 255, 140}, px(1.5));
  if (p.has(sim::TACKLE)) mark(Color{255, 140, 0, 255}, px(2.5));
  if (p.has(sim::TACKLE_FAULT)) mark(Color{255, 140, 0, 140}, px(1.5));
  if (p.has(sim::CATCH)) mark(Color{0, 230, 255, 255}, px(2.5));
  if (p.has(sim::CATCH_FAULT)) mark(Color{0, 230, 255, 140}, px(1.5));
  if (p.has(sim::PLAYER_COLLIDE) || p.has(sim::BALL_COLLIDE) || p.has(sim::POST_COLLIDE))
    mark(Color{255, 40, 90, 255}, px(2.0));
  if (p.has(sim::FOUL_CHARGED)) mark(Color{200, 60, 255, 255}, px(2.0));

  const Color body = p.goalie ? pal.goalie[side] : pal.team[side];
  canvas.disc(c, r, body);
  canvas.circle(c, r, std::max(1.0, px(1.5)), pal.outline);
  // Body direction: a dark bar from the centre through the rim.
  const double a = p.body_deg / kRad2Deg;
  canvas.line(c, {c.x + (r + m(2.0)) * std::cos(a), c.y + (r + m(2.0)) * std::sin(a)}, std::max(1.5, px(2.0)),
              pal.outline);
  canvas.disc(c, std::max(m(1.5), r * 0.18), pal.outline);

  // Stamina bar below the disc.
  if (options.stamina_bars && p.stamina_max > 0) {
    const double frac = std::clamp(p.stamina / p.stamina_max, 0.0, 1.0);
    const double w = std::max(m(20.0), 2.0 * r), h = m(4.0);
    const Point b0{c.x - w / 2, c.y + r + m(3.0)};
    canvas.rect(b0, {b0.x + w, b0.y + h}, Color{0, 0, 0, 170});
    const Color col = frac > 0.6 ? Color{90, 230, 90} : (frac > 0.3 ? Color{250, 210, 50} : Color{245, 70, 60});
    if (frac > 0) canvas.rect({b0.x + m(0.75), b0.y + m(0.75)}, {b0.x + m(0.75) + (w - m(1.5)) * frac, b0.y + h - m(0.75)}, col);
  }
  // The arm: a thin line to the pointed spot.
  if (p.pointing) canvas.line(c, {p.point_to.x, p.point_to.y}, px(1.0), with_alpha(body, 150));
}

void MatchRenderer::Impl::draw_label(const FramePlayer& p) {
  const Palette& pal = options.palette;
  const Point c{p.pos.x, p.pos.y};
  const double r = p.size * options.player_scale;
  // Uniform number to the upper right, with a shadow for contrast on any background.
  const double size = std::max(8.0, px(13.0));
  const Point at{c.x + r + m(2.0), c.y - m(2.0)};
  canvas.text({at.x + m(1.0), at.y + m(1.0)}, std::to_string(p.unum), size, Color{0, 0, 0, 170}, Align::Left,
              Weight::Bold);
  canvas.text(at, std::to_string(p.unum), size, Color{255, 255, 255}, Align::Left, Weight::Bold);

  // Cards: a small card left of the number's position, above the disc.
  if (p.has(sim::YELLOW_CARD) || p.has(sim::RED_CARD)) {
    const Color card = p.has(sim::RED_CARD) ? Color{230, 30, 30} : Color{255, 230, 0};
    const Point k0{c.x - r - m(7.0), c.y - r - m(9.0)};
    canvas.rect(k0, {k0.x + m(6.0), k0.y + m(8.5)}, card);
    canvas.polyline({k0, {k0.x + m(6.0), k0.y}, {k0.x + m(6.0), k0.y + m(8.5)}, {k0.x, k0.y + m(8.5)}}, 1.0,
                    pal.outline, true);
  }
}

void MatchRenderer::Impl::draw_ball(const Frame& f) {
  const Palette& pal = options.palette;
  const double r = std::max(f.ball_size * options.player_scale, 3.5 * scale / ppm);
  // Trail: older positions fainter and smaller.
  const std::size_t n = std::min<std::size_t>(f.ball_trail.size(), static_cast<std::size_t>(std::max(0, options.ball_trail)));
  const std::size_t start = f.ball_trail.size() - n;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = (i + 1.0) / (n + 1.0);  // 0 old .. 1 new
    const sim::Vec2 q = f.ball_trail[start + i];
    canvas.disc({q.x, q.y}, r * (0.4 + 0.45 * t), with_alpha(pal.ball, static_cast<int>(40 + 140 * t)));
  }
  // Velocity: a short line showing where the ball goes in the next three cycles (undecayed).
  const double speed = std::hypot(f.ball_vel.x, f.ball_vel.y);
  if (speed > 0.05)
    canvas.line({f.ball.x, f.ball.y}, {f.ball.x + f.ball_vel.x * 3.0, f.ball.y + f.ball_vel.y * 3.0}, px(1.5),
                with_alpha(pal.ball, 150));
  canvas.disc({f.ball.x, f.ball.y}, r, pal.ball);
  canvas.circle({f.ball.x, f.ball.y}, r, std::max(1.0, px(1.5)), pal.outline);
}

void MatchRenderer::Impl::draw_score_bar(const Frame& f) {
  const Palette& pal = options.palette;
  canvas.set_pixel_view();
  const double W = canvas.width();
  const double bar = score_bar_height(canvas.width(), canvas.height());
  if (bar < 4) return;
  const double text = std::round(bar * 0.5);
  const double base = std::round(bar * 0.5 + text * 0.36);  // baseline: caps centred in the bar
  const double side_w = std::round(W * 0.34);
  canvas.clear_rect({0, 0}, {W, bar}, pal.bar);
  canvas.clear_rect({0, 0}, {side_w, bar}, pal.team[0]);
  canvas.clear_rect({W - side_w, 0}, {W, bar}, pal.team[1]);
  const double pad = std::round(bar * 0.35);
  auto name = [&](int i) { return f.team_names[i].empty() ? std::string(i == 0 ? "left" : "right") : f.team_names[i]; };
  auto score = [&](int i) {
    std::string s = std::to_string(f.score[i]);
    if (f.has_penalties) {
      s += " (";
      s += std::to_string(f.pen_score[i]);
      s.push_back(')');
    }
    return s;
  };
  canvas.text({pad, base}, name(0), text, pal.team_text[0], Align::Left, Weight::Bold);
  canvas.text({side_w - pad, base}, score(0), text * 1.1, pal.team_text[0], Align::Right, Weight::Bold);
  canvas.text({W - pad, base}, name(1), text, pal.team_text[1], Align::Right, Weight::Bold);
  canvas.text({W - side_w + pad, base}, score(1), text * 1.1, pal.team_text[1], Align::Left, Weight::Bold);
  const double mid = W / 2.0;
  canvas.text({mid - pad * 0.5, base}, mode_text(f), text, pal.bar_text, Align::Right);
  canvas.text({mid + pad * 0.5, base}, time_text(f), text, mix(pal.bar_text, Color{255, 220, 120}, 0.5), Align::Left,
              Weight::Bold);
}

MatchRenderer::MatchRenderer(const MatchRenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
MatchRenderer::~MatchRenderer() = default;

const PitchGeometry& MatchRenderer::geometry() const { return impl_->geo; }
const MatchRenderOptions& MatchRenderer::options() const { return impl_->options; }
Canvas& MatchRenderer::canvas() { return impl_->canvas; }

Image MatchRenderer::draw(const Frame& frame, const std::vector<const Overlay*>& overlays) {
  Image out;
  draw(frame, out, overlays);
  return out;
}

void MatchRenderer::draw(const Frame& frame, Image& out, const std::vector<const Overlay*>& overlays) {
  Impl& s = *impl_;
  s.pitch_view();
  if (!s.background_ready || s.background_goal_width != frame.goal_width || !s.canvas.restore_background()) {
    s.draw_pitch(frame);
    s.canvas.store_background();
    s.background_ready = true;
    s.background_goal_width = frame.goal_width;
  }
  auto layer = [&](OverlayLayer which) {
    for (const Overlay* o : overlays) {
      if (!o || o->layer() != which) continue;
      s.pitch_view();
      o->draw(s.canvas, frame);
    }
    s.pitch_view();
  };
  layer(OverlayLayer::BelowPlayers);
  if (s.options.view_cones)
    for (const FramePlayer& p : frame.players)
      if (p.enabled) s.draw_cone(p);
  for (const FramePlayer& p : frame.players)
    if (p.enabled) s.draw_player(p);
  for (const FramePlayer& p : frame.players)
    if (p.enabled) s.draw_label(p);
  s.draw_ball(frame);
  layer(OverlayLayer::AbovePlayers);
  s.draw_score_bar(frame);
  s.canvas.read(out);
}

}  // namespace render
