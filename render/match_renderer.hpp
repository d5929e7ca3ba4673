// Draws one Frame of a match as a broadcast-style diagram: the pitch to scale, the
// players, the ball with its trail, the score line; overlays on top.
#pragma once
#include <memory>
#include <vector>

#include "render/canvas.hpp"
#include "render/frame.hpp"

namespace render {

/// Where things land on the canvas: pitch metres ↔ pixels for the current layout.
struct PitchGeometry {
  double metres_x0 = 0, metres_y0 = 0, metres_x1 = 0, metres_y1 = 0;  ///< the view rectangle
  /// Pixel (column, row from the top) of a pitch point (x right, y down as in rcss).
  /// Continuous: pixel (i, j) covers [i, i+1) × [j, j+1), so its centre is (i + 0.5, j + 0.5).
  Point to_pixel(double x, double y, int width, int height) const;
  /// Pixels per metre on a `width`-pixel-wide canvas.
  double pixels_per_metre(int width) const { return width / (metres_x1 - metres_x0); }
};

/// The layout of a `width` × `height` picture: the score bar's height in pixels on top and
/// the pitch (with a margin for the goals and the outer flags) centred below it, metres
/// the same size along both axes.
double score_bar_height(int width, int height);
PitchGeometry pitch_layout(int width, int height);

/// Where an overlay goes in the drawing order.
enum class OverlayLayer {
  BelowPlayers,  ///< over the pitch, under players and ball (heat maps)
  AbovePlayers,  ///< over players and ball (beliefs, targets)
};

/// A layer drawn over the match by whoever asks (an agent's belief, a chosen target, a
/// heat map). The renderer calls draw() after the players and the ball (or before them for
/// layer() == BelowPlayers), with the canvas' view set to pitch metres (rcss coordinates:
/// x right, y down the screen). The score bar is drawn over all overlays.
class Overlay {
 public:
  virtual ~Overlay() = default;
  virtual void draw(Canvas& canvas, const Frame& frame) const = 0;
  virtual OverlayLayer layer() const { return OverlayLayer::AbovePlayers; }
};

/// Colours of a match picture.
struct Palette {
  Color grass{36, 122, 52};
  Color grass_stripe{42, 134, 59};
  Color lines{236, 240, 236};
  Color goal{24, 26, 28};
  Color team[2] = {{250, 204, 21}, {220, 38, 38}};     ///< left, right
  Color goalie[2] = {{40, 200, 230}, {168, 85, 247}};  ///< left, right
  Color team_text[2] = {{20, 20, 20}, {255, 255, 255}};
  Color outline{18, 18, 20};
  Color ball{255, 255, 255};
  Color bar{22, 26, 32};
  Color bar_text{240, 240, 240};
};

struct MatchRenderOptions {
  CanvasOptions canvas;
  double player_scale = 3.0;   ///< players drawn at this multiple of their true radius
  bool flags = false;          ///< draw the rcss landmark flags
  bool view_cones = true;
  int ball_trail = 10;         ///< previous ball positions drawn (needs Frame::ball_trail)
  bool stamina_bars = true;
  bool kickable_areas = true;  ///< a faint ring at each player's kickable distance
  Palette palette;
};

/// Renders frames of a match; keeps its canvas between frames (reuse one per thread).
class MatchRenderer {
 public:
  explicit MatchRenderer(const MatchRenderOptions& options = {});
  ~MatchRenderer();

  /// Draws `frame` and the overlays (in order) and returns the picture.
  Image draw(const Frame& frame, const std::vector<const Overlay*>& overlays = {});
  /// The same into `out`, reusing its storage.
  void draw(const Frame& frame, Image& out, const std::vector<const Overlay*>& overlays = {});
  /// The pitch ↔ pixel mapping of the pictures this renderer draws.
  const PitchGeometry& geometry() const;
  const MatchRenderOptions& options() const;
  Canvas& canvas();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
