// The world as one team sees it: mirrored so that the team always attacks +x.
// The server keeps one global frame (spec §1.1) in which the right team attacks -x.
// Mirroring is a rotation by pi, so relative angles (turn moments, kick and dash
// directions) are the same in both frames, and the move command takes own-frame
// coordinates because the server mirrors it (x·side, y·side).
#pragma once
#include <array>

#include "agents/team.hpp"
#include "sim/playmode.hpp"
#include "sim/vec2.hpp"

namespace agents::chaser {

/// One player, in the own frame.
struct PlayerView {
  bool enabled = false;
  bool goalie = false;
  int unum = 1;
  sim::Vec2 pos, vel;
  double body = 0.0;                     ///< own-frame body angle (rad)
  const sim::Player* raw = nullptr;      ///< the world's record (stamina, counters, flags)
  const sim::PlayerType* type = nullptr;

  double kickable_area(double ball_size) const { return type->kickable_area(ball_size); }
};

/// The match from one side, in the own frame.
struct OwnFrame {
  sim::Side side = sim::Side::Left;
  double sign = 1.0;                     ///< +1 left, -1 right
  sim::Vec2 ball, ball_vel;
  std::array<PlayerView, sim::kTeamSize> mates;  ///< index unum-1, self included
  std::array<PlayerView, sim::kTeamSize> opps;   ///< index unum-1
  int self_unum = 1;
  const AgentInput* input = nullptr;

  const PlayerView& me() const { return mates[static_cast<std::size_t>(self_unum - 1)]; }
  const sim::ServerParams& sp() const { return input->sp(); }
  sim::PlayMode mode() const { return input->world().mode; }

  /// Global → own frame.
  sim::Vec2 to_own(sim::Vec2 global) const { return global * sign; }
  /// Own → global frame (the same map: it is its own inverse).
  sim::Vec2 to_global(sim::Vec2 own) const { return own * sign; }
  /// Global angle → own-frame angle.
  double angle_to_own(double global) const { return sign > 0 ? global : sim::normalize_angle(global + sim::kPi); }

  /// True when the ball is within this player's kickable area.
  bool kickable(const PlayerView& p) const;
};

/// Builds the own-frame view of `input`'s side.
OwnFrame make_own_frame(const AgentInput& input);

}  // namespace agents::chaser
