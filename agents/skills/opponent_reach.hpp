// How far another player can get in a few cycles, noise-free and without turning: the
// simple reach estimate the ball skills use to keep the ball away from opponents. It is an
// upper bound on a straight run (full dashes from rest, as if already facing the right way),
// on top of the drift the player's velocity gives it anyway.
#pragma once
#include "agents/skills/mover.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// Distance `m` can run beyond its drift in `cycles` cycles: full dashes (max_dash_power at
/// effort `m.effort`, capped by player_accel_max and the type's speed) from rest, after its
/// idle cycles.
double run_distance(const sim::ServerParams& sp, const Mover& m, int cycles);

/// Where `m` may have the ball `cycles` cycles from now: its kickable area around its
/// drifted position, grown by run_distance.
struct ReachDisc {
  sim::Vec2 centre;
  double radius = 0.0;
  /// By how much a ball at `ball` is out of the disc (negative: inside).
  double margin(sim::Vec2 ball) const { return (ball - centre).r() - radius; }
};
ReachDisc reach_disc(const sim::ServerParams& sp, const Mover& m, int cycles);

/// The reach discs of `m` cycle after cycle (1, 2, ...), each from the last in constant time.
class ReachTrack {
 public:
  ReachTrack(const sim::ServerParams& sp, const Mover& m);
  /// The disc one cycle later than the last one returned (the first call: cycle 1).
  ReachDisc next();

 private:
  const sim::PlayerType* type_;
  double kickable_, accel_;
  int idle_;
  int cycle_ = 0;
  sim::Vec2 pos_, vel_;         ///< the drift
  double run_speed_ = 0.0, run_ = 0.0;
};

/// By how much a ball at `ball`, `cycles` cycles from now, is out of `m`'s reach then
/// (reach_disc); negative when `m` may have it kickable.
double reach_margin(const sim::ServerParams& sp, const Mover& m, sim::Vec2 ball, int cycles);

}  // namespace agents::skills
