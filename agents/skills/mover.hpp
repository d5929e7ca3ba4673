// What the skills know of a player and of the ball: plain values in one frame, chosen by the
// caller (the global frame, or a team's own frame, which is the global frame turned by pi:
// the rcss motion is the same in both). Skills read only these and the server parameters, so
// that the same code drives every team and is tested directly against sim::Simulator.
#pragma once
#include "sim/player_type.hpp"
#include "sim/vec2.hpp"

namespace agents::skills {

/// One player as a skill sees it. `vel` is the velocity as sense_body (or a see) reports it:
/// the one stored after the last step, already decayed, that the next step moves by (plus the
/// next dash's acceleration).
struct Mover {
  sim::Vec2 pos, vel;
  double body = 0.0;                      ///< body angle (rad), in the caller's frame
  const sim::PlayerType* type = nullptr;  ///< never null when a skill is called
  double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 130600.0;
  int idle_cycles = 0;                    ///< cycles before it can act (tackle or lying)
  bool goalie = false;
};

/// The ball as a skill sees it (velocity as stored after the last step).
struct BallState {
  sim::Vec2 pos, vel;
};

}  // namespace agents::skills
