#include "tools/render_jobs/render_sheet.hpp"

#include <algorithm>
#include <cstring>

#include "render/canvas.hpp"
#include "render/match_renderer.hpp"
#include "tools/render_jobs/render_frames.hpp"

namespace pitch {
namespace {

using sim::PlayMode;

bool is_kick_off(PlayMode m) { return m == PlayMode::KickOff_Left || m == PlayMode::KickOff_Right; }
bool is_goal(PlayMode m) { return m == PlayMode::AfterGoal_Left || m == PlayMode::AfterGoal_Right; }
// The modes between halves and after the match: no half is being played.
bool is_break(PlayMode m) {
  return m == PlayMode::BeforeKickOff || m == PlayMode::FirstHalfOver || m == PlayMode::TimeOver;
}
sim::Side side_of(PlayMode m) {
  return m == PlayMode::KickOff_Left || m == PlayMode::AfterGoal_Left ? sim::Side::Left : sim::Side::Right;
}

const std::string& team_name(const sim::RcgFrame& f, sim::Side side) {
  static const std::string kLeft = "left", kRight = "right";
  const std::string& n = f.team_names[side == sim::Side::Left ? 0 : 1];
  if (!n.empty()) return n;
  return side == sim::Side::Left ? kLeft : kRight;
}

}  // namespace

std::vector<int> half_boundaries(const sim::ServerParams& sp) {
  std::vector<int> out;
  const int half = sp.half_time_cycles();
  if (half <= 0) return out;
  for (int k = 1; k <= sp.nr_normal_halfs; ++k) out.push_back(half * k);
  const int normal = half * std::max(0, sp.nr_normal_halfs);
  const int extra = sp.extra_half_time_cycles();
  if (extra > 0)
    for (int k = 1; k <= sp.nr_extra_halfs; ++k) out.push_back(normal + extra * k);
  return out;
}

std::vector<Moment> sheet_moments(const std::vector<sim::RcgFrame>& frames, const std::vector<int>& boundaries) {
  const std::size_t n = frames.size();
  // Which frames end a half.
  std::vector<bool> half_end(n, false);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!is_break(frames[i].mode) && is_break(frames[i + 1].mode)) half_end[i] = true;
  for (int b : boundaries) {
    // The last frame in play at or before b, when the log goes on past b.
    std::size_t last = n;
    bool past = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (frames[i].time > b) {
        past = true;
        break;
      }
      if (!is_break(frames[i].mode)) last = i;
    }
    if (past && last < n) half_end[last] = true;
  }

  std::vector<Moment> out;
  int half = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const PlayMode mode = frames[i].mode;
    const bool mode_starts = i == 0 || frames[i - 1].mode != mode || half_end[i - 1];
    if (mode_starts && is_kick_off(mode)) out.push_back({i, MomentKind::KickOff, side_of(mode), half});
    if (mode_starts && is_goal(mode)) out.push_back({i, MomentKind::Goal, side_of(mode), half});
    if (half_end[i]) out.push_back({i, MomentKind::HalfEnd, sim::Side::Neutral, half++});
    else if (i + 1 == n && !is_break(mode)) out.push_back({i, MomentKind::LogEnd, sim::Side::Neutral, half});
  }
  return out;
}

std::string moment_label(const Moment& m, const sim::RcgFrame& f) {
  std::string what;
  switch (m.kind) {
    case MomentKind::KickOff: what = "kick-off " + team_name(f, m.side); break;
    case MomentKind::Goal: what = "goal " + team_name(f, m.side); break;
    case MomentKind::HalfEnd: what = "end of half " + std::to_string(m.half); break;
    case MomentKind::LogEnd: what = "log ends"; break;
  }
  std::string label = "cycle " + std::to_string(f.time);
  if (f.stoppage > 0) label += " (stoppage " + std::to_string(f.stoppage) + ")";
  label += " \u00b7 " + what + " \u00b7 " + std::to_string(f.score[0]) + "-" + std::to_string(f.score[1]);
  if (f.has_penalties) label += " (pen " + std::to_string(f.pen_score[0]) + "-" + std::to_string(f.pen_score[1]) + ")";
  return label;
}

render::Image contact_sheet(const sim::RcgLog& log, const std::vector<Moment>& moments, const SheetOptions& options) {
  if (moments.empty()) throw RenderInputError("--sheet: " + log.path + " has no frame to show");
  const int tw = options.thumbnail.width, th = options.thumbnail.height;
  const int columns = std::clamp(options.columns, 1, static_cast<int>(moments.size()));
  const int rows = (static_cast<int>(moments.size()) + columns - 1) / columns;
  // Layout in pixels: a margin round everything, the title band, then cells of a
  // thumbnail with its label band under it.
  constexpr int kMargin = 12, kTitle = 44, kLabel = 30;
  const int width = columns * tw + (columns + 1) * kMargin;
  const int height = kTitle + rows * (th + kLabel + kMargin) + kMargin;
  if (width > kMaxFrameSide || height > kMaxFrameSide)
    throw RenderInputError("--sheet: " + std::to_string(moments.size()) + " moments make a sheet of " +
                           std::to_string(width) + "x" + std::to_string(height) + " pixels, more than " +
                           std::to_string(kMaxFrameSide) + " a side");
  const auto cell_x = [&](std::size_t k) { return kMargin + static_cast<int>(k % columns) * (tw + kMargin); };
  const auto cell_y = [&](std::size_t k) { return kTitle + static_cast<int>(k / columns) * (th + kLabel + kMargin); };

  // The text first, on a canvas of the whole sheet (the canvas draws no pictures)...
  render::CanvasOptions co;
  co.width = width;
  co.height = height;
  render::Canvas canvas(co);
  canvas.set_pixel_view();
  canvas.clear({27, 31, 36, 255});
  canvas.text({static_cast<double>(kMargin), kTitle - 14.0}, options.title, 22.0, {235, 238, 242, 255});
  for (std::size_t k = 0; k < moments.size(); ++k) {
    const sim::RcgFrame& f = log.frames[moments[k].frame];
    const render::Color ink = moments[k].kind == MomentKind::Goal ? render::Color{255, 214, 90, 255}
                                                                  : render::Color{215, 220, 226, 255};
    // 16 px text, smaller where a long label (stoppage, shoot-out) would run past its cell.
    const std::string label = moment_label(moments[k], f);
    const double size = std::min(16.0, 16.0 * (tw - 4) / std::max(1.0, canvas.text_width(label, 16.0)));
    canvas.text({static_cast<double>(cell_x(k)), static_cast<double>(cell_y(k) + th + kLabel - 9)}, label, size, ink);
  }
  render::Image sheet = canvas.read();

  // ...then each moment's picture copied into its cell, row by row.
  render::MatchRenderOptions ro;
  ro.canvas.width = tw;
  ro.canvas.height = th;
  render::MatchRenderer renderer(ro);
  LogFrames frames(log, static_cast<std::size_t>(ro.ball_trail));
  for (std::size_t k = 0; k < moments.size(); ++k) {
    const render::Image thumb = renderer.draw(frames.frame(moments[k].frame));
    const int x0 = cell_x(k), y0 = cell_y(k);
    for (int y = 0; y < th; ++y)
      std::memcpy(sheet.rgba.data() + (static_cast<std::size_t>(y0 + y) * width + x0) * 4, thumb.at(0, y),
                  static_cast<std::size_t>(tw) * 4);
  }
  return sheet;
}

}  // namespace pitch
