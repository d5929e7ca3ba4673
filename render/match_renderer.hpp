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
  Point to_pixel(double x, double y, int width, int height) const;
};

/// A layer drawn over the match by whoever asks (an agent's belief, a chosen target, a
/// heat map). The renderer calls draw() after the players and the ball, with the
/// canvas' view set to pitch metres (rcss coordinates: x right, y down the screen).
class Overlay {
 public:
  virtual ~Overlay() = default;
  virtual void draw(Canvas& canvas, const Frame& frame) const = 0;
};

struct MatchRenderOptions {
  CanvasOptions canvas;
  double player_scale = 2.0;   ///< players drawn at this multiple of their true radius
  bool flags = false;          ///< draw the rcss landmark flags
  bool view_cones = true;
  int ball_trail = 10;         ///< previous ball positions drawn (needs Frame::ball_trail)
};

/// Renders frames of a match; keeps its canvas between frames (reuse one per thread).
class MatchRenderer {
 public:
  explicit MatchRenderer(const MatchRenderOptions& options = {});
  ~MatchRenderer();

  /// Draws `frame` and the overlays (in order) and returns the picture.
  Image draw(const Frame& frame, const std::vector<const Overlay*>& overlays = {});
  /// The pitch ↔ pixel mapping of the pictures this renderer draws.
  const PitchGeometry& geometry() const;
  Canvas& canvas();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
