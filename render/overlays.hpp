// Ready-made overlay layers for MatchRenderer::draw: an agent's belief (particles and an
// uncertainty ellipse), a chosen target (pass / shot / dribble arrow with a label), a heat
// map (a grid of values through a colour ramp), and a layer made of any function. New
// layers derive from render::Overlay (match_renderer.hpp); the renderer's core stays as is.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "render/match_renderer.hpp"
#include "sim/field.hpp"
#include "sim/vec2.hpp"

namespace render {

/// Any drawing function as a layer.
class FunctionOverlay : public Overlay {
 public:
  using Fn = std::function<void(Canvas&, const Frame&)>;
  explicit FunctionOverlay(Fn fn, OverlayLayer layer = OverlayLayer::AbovePlayers)
      : fn_(std::move(fn)), layer_(layer) {}
  void draw(Canvas& canvas, const Frame& frame) const override { fn_(canvas, frame); }
  OverlayLayer layer() const override { return layer_; }

 private:
  Fn fn_;
  OverlayLayer layer_;
};

/// Where an agent believes something is: weighted particles and/or a Gaussian ellipse.
struct BeliefOverlay : Overlay {
  struct Particle {
    sim::Vec2 pos;
    double weight = 1.0;
  };
  std::vector<Particle> particles;  ///< drawn as dots, opacity by weight / max weight
  double particle_radius_px = 2.0;
  bool ellipse = false;             ///< draw the ellipse of mean / covariance below
  sim::Vec2 mean;
  double cov_xx = 1.0, cov_xy = 0.0, cov_yy = 1.0;  ///< m², pitch coordinates (y down)
  double sigmas = 2.0;              ///< ellipse radius in standard deviations
  Color color{255, 64, 160};

  void draw(Canvas& canvas, const Frame& frame) const override;
};

/// A chosen action's target: an arrow from `from` to `to` with a label near its head.
struct TargetOverlay : Overlay {
  enum class Kind { Pass, Shot, Dribble };
  Kind kind = Kind::Pass;
  sim::Vec2 from, to;
  std::string label;  ///< e.g. "pass 11 (0.82)"; empty: the kind's name
  Color color{0, 0, 0, 0};  ///< alpha 0: the kind's colour (pass cyan, shot orange, dribble white)

  void draw(Canvas& canvas, const Frame& frame) const override;
  /// The colour used for `kind` when `color` is left transparent.
  static Color kind_color(Kind kind);
  static const char* kind_name(Kind kind);
};

/// A grid of values over a rectangle of the pitch, through a colour ramp, under the players.
struct HeatMapOverlay : Overlay {
  /// The covered rectangle (m); the whole pitch by default.
  double x0 = -sim::field::kPitchHalfLength, y0 = -sim::field::kPitchHalfWidth;
  double x1 = sim::field::kPitchHalfLength, y1 = sim::field::kPitchHalfWidth;
  int cols = 0, rows = 0;
  std::vector<double> values;  ///< rows × cols, row 0 at y0, column 0 at x0; NaN cells are skipped
  double lo = 0.0, hi = 0.0;   ///< the ramp's range; lo == hi: the values' own min and max
  int alpha = 150;             ///< cell opacity 0..255

  void draw(Canvas& canvas, const Frame& frame) const override;
  OverlayLayer layer() const override { return OverlayLayer::BelowPlayers; }
};

/// The heat-map ramp: t in [0, 1] from dark blue through cyan, green and yellow to red
/// (clamped outside).
Color heat_color(double t);

}  // namespace render
