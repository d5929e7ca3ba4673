// turn and turn_neck (spec §4.2, §4.3): they write the pending angles, committed in the step.
#include <algorithm>

#include "sim/simulator.hpp"

namespace sim {

double Simulator::player_rand(const Player& p) const {
  const ServerParams& sp = model_->params.server;
  if (!sp.team_actuator_noise) return sp.player_rand;
  return sp.player_rand * (p.side == Side::Left ? sp.prand_factor_l : sp.prand_factor_r);
}

double Simulator::kick_rand(const Player& p) const {
  const ServerParams& sp = model_->params.server;
  const double r = type_of(p).kick_rand;
  if (!sp.team_actuator_noise) return r;
  return r * (p.side == Side::Left ? sp.kick_rand_factor_l : sp.kick_rand_factor_r);
}

void Simulator::do_turn(Player& p, const Command& c) {
  if (p.command_done) return;
  const ServerParams& sp = model_->params.server;
  const double moment = deg2rad(std::clamp(c.a, sp.minmoment, sp.maxmoment));
  const double rand = player_rand(p);
  p.body_pending = normalize_angle(p.body + (1.0 + rng_.drand(-rand, rand)) * moment /
                                                (1.0 + type_of(p).inertia_moment * p.vel.r()));
  ++p.count.turn;
  p.command_done = true;
  p.leg_l.used = p.leg_r.used = true;
}

void Simulator::do_turn_neck(Player& p, const Command& c) {
  if (p.turn_neck_done) return;
  const ServerParams& sp = model_->params.server;
  const double moment = deg2rad(std::clamp(c.a, sp.minneckmoment, sp.maxneckmoment));
  p.neck_pending = std::clamp(p.neck + moment, deg2rad(sp.minneckang), deg2rad(sp.maxneckang));
  ++p.count.turn_neck;
  p.turn_neck_done = true;
}

}  // namespace sim
