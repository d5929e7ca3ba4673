// tackle (spec §4.6): a probabilistic push on the ball that freezes the tackler.
#include <algorithm>
#include <cmath>

#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace sim {

void Simulator::do_tackle(Player& p, const Command& c) {
  if (p.command_done) return;
  // A forced outcome applies to this tackle only, whether or not it reaches the draw.
  const std::optional<bool> forced = forced_tackle_;
  forced_tackle_.reset();
  const ServerParams& sp = model_->params.server;
  const int slot = slot_of(p.side, p.unum);
  p.command_done = true;
  p.leg_l.used = p.leg_r.used = true;
  p.tackle_cycles = sp.tackle_cycles;
  ++p.count.tackle;

  Ball& ball = world_.ball;
  const Vec2 b = (ball.pos - p.pos).rotated(-p.body);
  const double tackle_dist = b.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(tackle_dist) <= 1.0e-5) {
    p.state |= TACKLE_FAULT;
    return;
  }
  // An intentional foul needs an opponent that has the ball kickable.
  bool foul = false;
  if (c.foul) {
    for (const Player& o : world_.players)
      if (o.enabled && o.side != p.side && ball_kickable(o)) {
        foul = true;
        break;
      }
  }
  const double exponent = foul ? sp.foul_exponent : sp.tackle_exponent;
  const double fail = std::pow(std::fabs(b.x) / tackle_dist, exponent) +
                      std::pow(std::fabs(b.y) / sp.tackle_width, exponent);
  if (fail >= 1.0) {
    p.state |= TACKLE_FAULT;
    if (referee_) referee_->failed_tackle_taken(slot);
    return;
  }
  bool success;
  if (forced) {
    success = *forced;
  } else {
    success = rng_.bernoulli(1.0 - fail);
  }
  if (!success) {
    p.state |= TACKLE | TACKLE_FAULT;
    if (referee_) referee_->failed_tackle_taken(slot);
    return;
  }
  p.state |= TACKLE;
  if (kick_forbidden() && !(world_.mode == PlayMode::CatchFault_Left || world_.mode == PlayMode::CatchFault_Right))
    return;
  if (foul) p.tackle_cycles = 0;

  // Protocol v12+: the argument is a direction.
  const double angle = deg2rad(std::clamp(c.a, sp.minmoment, sp.maxmoment));
  double eff = (sp.max_back_tackle_power +
                (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / kPi)) *
               sp.tackle_power_rate;
  eff *= 1.0 - 0.5 * std::fabs(b.th()) / kPi;
  Vec2 accel = Vec2::polar(eff, angle + p.body);

  const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
  const double speed_rate = 0.5 + 0.5 * ball.vel.r() / (sp.ball_speed_max * sp.ball_decay);
  const double max_rand = kick_rand(p) * sp.tackle_rand_factor * 1.0 * (pos_rate + speed_rate);
  const double noise_r = rng_.drand(0.0, max_rand);
  const double noise_th = rng_.drand(-kPi, kPi);
  accel += Vec2::polar(noise_r, noise_th);

  ball.accel += accel;
  world_.ball_holder = -1;
  if (referee_) referee_->tackle_taken(slot, accel.r(), foul);
}

}  // namespace sim
