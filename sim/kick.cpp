// kick (spec §4.5): an immediate push on the ball, with kick noise.
#include <algorithm>
#include <cmath>

#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace sim {

bool Simulator::kick_forbidden() const {
  const PlayMode m = world_.mode;
  return m == PlayMode::BeforeKickOff || m == PlayMode::TimeOver || is_stoppage_mode(m);
}

void Simulator::do_kick(Player& p, const Command& c) {
  if (p.command_done) return;
  const ServerParams& sp = model_->params.server;
  p.command_done = true;
  p.kick_cycles = 1;
  p.state |= KICK;
  if (kick_forbidden()) {
    p.state |= KICK_FAULT;
    return;
  }
  const int slot = slot_of(p.side, p.unum);
  if (!ball_kickable(p)) {
    p.state |= KICK_FAULT;
    if (referee_) referee_->failed_kick_taken(slot);
    return;
  }
  const PlayerType& t = type_of(p);
  const double power = std::clamp(c.a, sp.minpower, sp.maxpower);
  const double dir = deg2rad(std::clamp(c.b, sp.minmoment, sp.maxmoment));
  Ball& ball = world_.ball;
  const Vec2 rel = ball.pos - p.pos;
  const double dir_diff = std::fabs(normalize_angle(rel.th() - p.body));
  const double dist_ball = rel.r() - t.player_size - sp.ball_size;
  const double eff = power * t.kick_power_rate *
                     (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / t.kickable_margin);
  Vec2 accel = Vec2::polar(eff, dir + p.body);

  const double pos_rate = 0.5 + 0.25 * (dir_diff / kPi + dist_ball / t.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * ball.vel.r() / (sp.ball_speed_max * sp.ball_decay);
  const double max_rand = kick_rand(p) * (power / sp.maxpower) * (pos_rate + speed_rate);
  const double noise_r = rng_.drand(0.0, max_rand);
  const double noise_th = rng_.drand(-kPi, kPi);
  accel += Vec2::polar(noise_r, noise_th);

  ball.accel += accel;
  if (referee_) referee_->kick_taken(slot, accel.r());
  world_.ball_holder = -1;
  ++p.count.kick;
}

}  // namespace sim
