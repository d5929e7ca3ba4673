// fullstate (spec §8.8, rcss FullStateSenderPlayer): global, unmirrored values as the server
// holds them, the play mode (goalie_catch_ball_l|r while a goalie holds the ball in a free
// kick), the listener's own counters and arm, the score as (own, opponent), the ball, then
// every enabled player in slot order.
#include "sim/fullstate.hpp"

#include "sim/arm_state.hpp"
#include "sim/perceive.hpp"
#include "sim/protocol_angles.hpp"

namespace sim {

bool fullstate_on(const ServerParams& sp, Side side) {
  return side == Side::Right ? sp.fullstate_r : sp.fullstate_l;
}

void fill_fullstate(const Simulator& sim, int slot, FullState& f) {
  const World& w = sim.world();
  const ServerParams& sp = sim.sp();
  const Player& self = w.at(slot);
  f.time = w.time;
  if (w.ball_holder >= 0 && w.mode == PlayMode::FreeKick_Left) f.mode = "goalie_catch_ball_l";
  else if (w.ball_holder >= 0 && w.mode == PlayMode::FreeKick_Right) f.mode = "goalie_catch_ball_r";
  else f.mode = playmode_name(w.mode);
  f.view_high = self.view_high;
  f.view_width = self.view_width;
  f.count = self.count;
  const ArmState arm = arm_state(self, sp);
  f.arm_movable = arm.cycles_till_movable;
  f.arm_expires = arm.cycles_till_expires;
  // The own arm: the distance unrounded, the direction rounded to whole degrees.
  f.arm_target_dist = arm.rel_target.r();
  f.arm_target_dir = rad2ideg_round(arm.rel_target.th());
  const int own = side_index(self.side);
  f.score_own = w.score[static_cast<std::size_t>(own)];
  f.score_opp = w.score[static_cast<std::size_t>(1 - own)];
  f.ball_x = w.ball.pos.x;
  f.ball_y = w.ball.pos.y;
  f.ball_vx = w.ball.vel.x;
  f.ball_vy = w.ball.vel.y;
  f.players.clear();
  for (const Player& p : w.players) {
    if (!p.enabled) continue;
    FullStatePlayer& e = f.players.emplace_back();
    e.side = p.side;
    e.unum = p.unum;
    e.goalie = p.goalie;
    e.type = p.type;
    e.x = p.pos.x;
    e.y = p.pos.y;
    e.vx = p.vel.x;
    e.vy = p.vel.y;
    e.body = rad2deg(p.body);
    e.neck = rad2deg(p.neck);
    const ArmState a = arm_state(p, sp);
    e.pointing = a.pointing;
    if (a.pointing) {
      // Q8: every player's entry, the listener's own included, gives the direction in radians.
      e.arm_dist = a.rel_target.r();
      e.arm_dir = a.rel_target.th();
    }
    e.focus_dist = p.focus_dist;
    e.focus_dir = rad2deg(p.focus_dir);
    e.stamina = p.stamina;
    e.effort = p.effort;
    e.recovery = p.recovery;
    e.capacity = p.capacity;
    e.action = p.tackle_cycles > 0 ? 't' : (p.state & KICK) ? 'k' : p.foul_cycles > 0 ? 'f' : 0;
    e.card = p.red_card ? 'r' : p.yellow_cards > 0 ? 'y' : 0;
  }
}

FullState make_fullstate(const Simulator& sim, int slot) {
  FullState f;
  fill_fullstate(sim, slot, f);
  return f;
}

}  // namespace sim
