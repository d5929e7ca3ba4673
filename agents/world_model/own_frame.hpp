// The world as one player believes it, mirrored so that its team always attacks +x.
// The server keeps one global frame (spec §1.1) in which the right team attacks -x.
// Mirroring is a rotation by pi, so relative angles (turn moments, kick and dash
// directions) are the same in both frames, and the move command takes own-frame
// coordinates because the server mirrors it (x·side, y·side).
#pragma once
#include <array>

#include "agents/team.hpp"
#include "agents/world_model/world_model.hpp"
#include "sim/playmode.hpp"
#include "sim/vec2.hpp"

namespace agents::world_model {

/// Cycles after which a player not seen since is left out of the chaser's reasoning.
inline constexpr int kForgetCycles = 60;

/// One player as this agent believes it to be, in the own frame.
struct PlayerView {
  bool enabled = false;                  ///< oneself, or seen within kForgetCycles
  bool goalie = false;
  int unum = 1;
  sim::Vec2 pos, vel;
  double body = 0.0;                     ///< own-frame body angle (rad)
  int age = 0;                           ///< cycles since seen (0 for oneself)
  char action = 0;                       ///< seen kicking 'k' or tackling 't' (when age is 0)
  /// Oneself: from sense_body (recovery modelled); others: assumed fresh.
  double stamina = 8000.0, recovery = 1.0, effort = 1.0;
  const sim::PlayerType* type = nullptr; ///< teammates: told at connection; opponents: the default type

  double kickable_area(double ball_size) const { return type->kickable_area(ball_size); }
};

/// The match as this agent believes it, in the own frame.
struct OwnFrame {
  sim::Side side = sim::Side::Left;
  double sign = 1.0;                     ///< +1 left, -1 right
  sim::Vec2 ball, ball_vel;
  bool ball_known = false;               ///< the ball has been located
  bool ball_lost = false;                ///< not where it was believed to be: search for it
  int ball_age = 0;                      ///< cycles since the ball was seen
  std::array<PlayerView, sim::kTeamSize> mates;  ///< index unum-1, self included
  std::array<PlayerView, sim::kTeamSize> opps;   ///< index unum-1
  int self_unum = 1;
  sim::PlayMode play_mode = sim::PlayMode::BeforeKickOff;
  bool our_goalie_holds = false;         ///< our goalie has the ball in its hands
  double shootout_goal_x = 0.0;          ///< global x of the shoot-out goal, 0 unknown
  int catch_ban = 0;                     ///< own catch ban (steps)
  bool located = false;                  ///< own position known (a see or a move has fixed it)
  double neck = 0.0;                     ///< own neck angle (rad, relative to the body)
  sim::ViewWidth view_width = sim::ViewWidth::Normal;
  const AgentInput* input = nullptr;
  const world_model::WorldModel* wm = nullptr;

  const PlayerView& me() const { return mates[static_cast<std::size_t>(self_unum - 1)]; }
  const sim::ServerParams& sp() const { return input->sp(); }
  sim::PlayMode mode() const { return play_mode; }

  /// Global → own frame.
  sim::Vec2 to_own(sim::Vec2 global) const { return global * sign; }
  /// Own → global frame (the same map: it is its own inverse).
  sim::Vec2 to_global(sim::Vec2 own) const { return own * sign; }
  /// Global angle → own-frame angle.
  double angle_to_own(double global) const { return sign > 0 ? global : sim::normalize_angle(global + sim::kPi); }

  /// True when the ball is within this player's kickable area.
  bool kickable(const PlayerView& p) const;
};

/// The x our players must stay behind (own frame): max(second-largest opponent x, ball x, 0),
/// as the offside referee computes it (spec §7.7), from the opponents this view knows.
double offside_line(const OwnFrame& f);

/// The own-frame view of what `wm` believes (`input` gives the connection facts).
OwnFrame make_own_frame(const AgentInput& input, const world_model::WorldModel& wm);

}  // namespace agents::world_model
