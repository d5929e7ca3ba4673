// The ball as one player believes it to be, from its see entries (spec §8.3–§8.5) and the
// rcss ball motion (§3.4) in between. A sighting does not give the ball's position and
// velocity, only intervals (the quantization of distance, direction and change terms); the
// belief keeps its prediction where the prediction lies inside those intervals (moved onto
// their edge when just outside) and restarts from the middle of the intervals when the
// prediction is clearly off (a kick or a collision it could not know of). Alongside, it keeps
// the variance of its position and velocity (motion_variance.hpp): set by the quantization of
// the see that fixed it (sighting_variance.hpp), grown by the rcss ball motion while unseen.
#pragma once
#include "agents/world_model/motion_variance.hpp"
#include "agents/world_model/self_localization.hpp"
#include "sim/percept.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {

inline constexpr int kNeverSeen = 1 << 20;

struct BallBelief {
  sim::Vec2 pos, vel;            ///< global frame
  bool known = false;            ///< located at least once (seen, or placed by the referee)
  int pos_age = kNeverSeen;      ///< cycles since the ball was seen (0: this cycle)
  int vel_age = kNeverSeen;      ///< cycles since its velocity was measured
  double pos_error = 100.0;      ///< rough bound of the position error (m)
  double vel_error = 3.0;        ///< rough bound of the velocity error (m/cycle)
  bool lost = false;             ///< it should have been seen where believed, and was not
  bool surprised = false;        ///< the last sighting contradicted the prediction (someone played it)
  sim::Vec2 seen_pos;            ///< where the last sighting put it
  double seen_error = 100.0;     ///< and how well
  double seen_var = kUnknownPosVariance;  ///< and the variance per coordinate it had then (m²)
  /// Variances per coordinate of position and velocity (m², (m/cycle)²), and their covariance.
  MotionVariance var{kUnknownPosVariance, kUnknownVelVariance, 0.0};
  int seen_age = kNeverSeen;     ///< cycles since this player itself saw it (pos_age counts heard news too)
  bool heard = false;            ///< the estimate comes from a teammate's message, not seen since

  /// Variance of each coordinate of a ball never located (m²): anywhere on the pitch.
  static constexpr double kUnknownPosVariance = 1e4;
  /// Variance of each coordinate of an unknown ball velocity: up to ball_speed_max (3) (m/cycle)².
  static constexpr double kUnknownVelVariance = 4.5;

  double pos_sigma() const { return var.pos_sigma(); }
  double vel_sigma() const { return var.vel_sigma(); }

  /// One cycle of motion without a kick: p += v, v *= decay; the bounds and variances grow by
  /// the motion noise (ball_rand·|v| per cycle), the velocity's variance never beyond what
  /// `ball_speed_max` allows.
  void predict(double ball_decay, double ball_rand, double ball_speed_max = 3.0);

  /// Places the ball (the referee put it there, at rest): known as if just seen.
  void place(sim::Vec2 at);

  /// A see entry of the ball seen from `self` (head angle included) moving at `self_vel`, with
  /// own position and velocity variances `self_pos_var`, `self_vel_var`. `quantize_step` is the
  /// server's quantize_step (0.1). Without change terms, a sighting one cycle after the last
  /// gives the velocity as the displacement times `ball_decay`.
  void observe(const sim::SeenObject& seen, const Pose& self, sim::Vec2 self_vel, double quantize_step,
               double ball_decay, double self_pos_var = 0.0, double self_vel_var = 0.0);

  /// A see without the ball: if the belief puts it where the see would have shown it
  /// (inside the view cone, or within `visible_distance`), it is not there: lost.
  void missed(const Pose& self, double view_half_angle, double visible_distance);
};

}  // namespace agents::world_model
