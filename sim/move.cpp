// move (spec §4.8): placement before kick-off and after goals, and the goalie's free-kick moves.
#include "sim/simulator.hpp"

namespace sim {

void Simulator::do_move(Player& p, const Command& c) {
  if (p.command_done) return;
  const ServerParams& sp = model_->params.server;
  const int slot = slot_of(p.side, p.unum);
  const PlayMode m = world_.mode;
  const Vec2 target{c.a * side_sign(p.side), c.b * side_sign(p.side)};
  if (m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoal_Left || m == PlayMode::AfterGoal_Right) {
    p.pos = target;
    collisions();
  } else if ((m == PlayMode::FreeKick_Left || m == PlayMode::FreeKick_Right) && world_.ball_holder == slot) {
    if (sp.goalie_max_moves < 0 || p.goalie_moves_since_catch < sp.goalie_max_moves) {
      p.pos = target;
      ++p.goalie_moves_since_catch;
    } else {
      // (error too_many_moves): the body command is used up all the same.
      p.command_done = true;
      return;
    }
  } else {
    return;  // ignored silently; the body command is not used up
  }
  p.leg_l.used = p.leg_r.used = true;
  p.command_done = true;
  ++p.count.move;
}

}  // namespace sim
