// The kickable area of one player type as the kick skills search it: rings of ball places
// around the body (in the body frame), each with the largest push a kick gives a ball there
// (spec §4.5), plus the one-kick physics every kick skill shares: the push that gives a ball
// a wanted velocity, the kick command for a push, and the ball and kicker positions over the
// cycles of a kick sequence.
#pragma once
#include <optional>
#include <vector>

#include "agents/skills/mover.hpp"
#include "sim/command.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// Clearance kept between the ball and the kicker's body at every place of the grid (m):
/// the ball collides when closer than player_size + ball_size (spec §6.2). With the
/// clearance below, it keeps about 99 % of noisy multi-kick plans free of collisions and
/// losses (tests/agents/skills_kick_test.cpp, NoisyKickTest).
inline constexpr double kBodyClearance = 0.12;
/// Clearance kept inside the kickable area's edge at every place of the grid (m), so that
/// the noise of a real kick does not lose the ball.
inline constexpr double kEdgeClearance = 0.15;
/// Number of rings of places between the two clearances.
inline constexpr int kRings = 4;
/// Places on the outermost ring; inner rings have proportionally fewer (10 degree steps
/// outside, about the same spacing in metres inside).
inline constexpr int kOuterRingPlaces = 36;
/// Fewest places on a ring.
inline constexpr int kMinRingPlaces = 12;

/// One place of the grid: the ball's offset from the kicker in the body frame (x forward)
/// and the largest push a kick gives a ball there (kick_power_rate factor, maxpower and
/// ball_accel_max included).
struct KickPlace {
  sim::Vec2 rel;
  double max_accel = 0.0;
};

/// The largest push (ball acceleration) a kick gives a ball at `rel` (offset from the kicker,
/// same frame as `body`) in direction `dir` (same frame), from the type's kick power rate and
/// the kick's power and direction limits (minpower/maxpower, minmoment/maxmoment), capped at
/// ball_accel_max. 0 when the ball is not kickable there.
double max_kick_accel(const sim::ServerParams& sp, const sim::PlayerType& type, sim::Vec2 rel, double body,
                      double dir);

/// The kick that pushes a ball at `rel` (offset from the kicker) by `accel` (same frame as
/// `body`); none when no kick within the limits can.
std::optional<sim::Command> kick_for_accel(const sim::ServerParams& sp, const sim::PlayerType& type, sim::Vec2 rel,
                                           double body, sim::Vec2 accel);

/// Where the kicker stands `cycles` steps from now while it only kicks (no dash: it moves
/// by its velocity, which decays by player_decay each step).
sim::Vec2 drifted(const Mover& m, int cycles);

/// The grid of ball places of one player type. It keeps references to `sp` and `type`,
/// which must outlive it; it is cheap to build (a few microseconds) and immutable, so one per
/// type can be shared by every player and thread.
class KickArea {
 public:
  KickArea(const sim::ServerParams& sp, const sim::PlayerType& type);

  const std::vector<KickPlace>& places() const { return places_; }
  const sim::PlayerType& type() const { return *type_; }
  const sim::ServerParams& sp() const { return *sp_; }
  /// True when every kick direction is open at full power (the default ±180 moments): the
  /// places' max_accel then holds in every direction.
  bool all_directions() const { return all_directions_; }
  /// Distance from the kicker's centre below which the ball collides with it.
  double collision_dist() const { return collision_dist_; }
  /// Kickable distance (centre to centre).
  double kickable_dist() const { return kickable_dist_; }

 private:
  const sim::ServerParams* sp_;
  const sim::PlayerType* type_;
  std::vector<KickPlace> places_;
  bool all_directions_ = true;
  double collision_dist_ = 0.0;
  double kickable_dist_ = 0.0;
};

}  // namespace agents::skills
