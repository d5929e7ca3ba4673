// sense_body (spec §8.1, §4.11): the player's own body, read from the post-step world before
// the collision flags are cleared (the simulator clears them lazily, before the next command).
#include <cmath>

#include "sim/arm_state.hpp"
#include "sim/protocol_angles.hpp"
#include "sim/perceive.hpp"

namespace sim {

SenseBody make_sense_body(const Simulator& sim, int slot) {
  const Player& p = sim.world().at(slot);
  const ServerParams& sp = sim.sp();
  SenseBody s;
  s.time = sim.world().time;
  s.view_high = p.view_high;
  s.view_width = p.view_width;
  s.stamina = p.stamina;
  s.effort = p.effort;
  s.capacity = p.capacity;
  s.speed = quantize(p.vel.r(), 0.01);
  // Relative to the head; at rest th(v) = 0, so the direction is -(body + neck).
  s.speed_dir = rad2ideg(normalize_angle(p.vel.th() - p.body - p.neck));
  s.head_angle = rad2ideg(p.neck);
  s.count = p.count;

  const ArmState arm = arm_state(p, sp);
  s.arm_movable = arm.cycles_till_movable;
  s.arm_expires = arm.cycles_till_expires;
  // rcss rounds the target to 0.1 (distance) and 0.1 degree, then sends the direction as an int.
  s.arm_target_dist = std::rint(arm.rel_target.r() * 10.0) * 0.1;
  s.arm_target_dir = static_cast<int>(std::rint(rad2deg(arm.rel_target.th()) * 10.0) * 0.1);

  s.focus_side = p.attention_side;
  s.focus_unum = p.attention_side == Side::Neutral ? 0 : p.attention_unum;
  s.tackle_expires = p.tackle_cycles;
  s.collision_ball = p.collided_ball;
  s.collision_player = p.collided_player;
  s.collision_post = p.collided_post;
  s.foul_charged = p.foul_cycles;
  s.card = p.red_card ? SenseBody::Card::Red : p.yellow_cards > 0 ? SenseBody::Card::Yellow : SenseBody::Card::None;
  s.focus_dist = p.focus_dist;
  s.focus_dir = rad2deg(p.focus_dir);
  return s;
}

}  // namespace sim
