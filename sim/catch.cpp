// catch (spec §4.7): the goalie's catch, its ban, its areas and the punch on failure.
#include <algorithm>

#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace sim {

void Simulator::do_catch(Player& p, const Command& c) {
  if (p.command_done) return;
  const ServerParams& sp = model_->params.server;
  const int slot = slot_of(p.side, p.unum);
  const double dir = deg2rad(std::clamp(c.a, sp.min_catch_angle, sp.max_catch_angle));
  p.command_done = true;
  p.state |= CATCH;
  const PlayMode m = world_.mode;
  const bool shootout = m >= PlayMode::PenaltySetup_Left && m <= PlayMode::PenaltyScore_Right;
  if (!p.goalie || p.catch_ban > 0 || !(m == PlayMode::PlayOn || shootout)) {
    p.state |= CATCH_FAULT;
    return;
  }
  p.catch_ban = sp.catch_ban_cycle;

  const PlayerType& t = type_of(p);
  const double delta = sp.catchable_area_l * (t.catchable_area_l_stretch - 1.0);
  const double l_max = sp.catchable_area_l + delta;
  const double l_min = sp.catchable_area_l - delta;
  const double half_w = sp.catchable_area_w * 0.5;
  Ball& ball = world_.ball;
  const Vec2 q = (ball.pos - p.pos).rotated(-(p.body + dir));
  auto inside = [&](double len) { return q.x >= 0.0 && q.x <= len && q.y >= -half_w && q.y <= half_w; };
  if (!inside(l_max)) {
    p.state |= CATCH_FAULT;
    return;
  }
  bool success;
  if (inside(l_min)) {
    success = rng_.bernoulli(sp.catch_probability);
  } else {
    const double prob = std::clamp(sp.catch_probability * (1.0 - (q.x - l_min) / (l_max - l_min)), 0.0, 1.0);
    success = rng_.bernoulli(prob);
  }
  ++p.count.catch_;
  p.goalie_moves_since_catch = 0;
  if (success) {
    // The goalie steps along the goalie->ball line to touching distance and faces the ball.
    const Vec2 rel = ball.pos - p.pos;
    p.pos = ball.pos - rel.normalized(sp.ball_size + t.player_size);
    p.body_pending = rel.th();
    p.vel = {0.0, 0.0};
    ball.vel = {0.0, 0.0};
    ball.accel = {0.0, 0.0};
    ball_caught(slot);
    return;
  }
  // Punch: the ball velocity is reflected about the catch direction.
  p.state |= CATCH_FAULT;
  const double frame = p.body + dir;
  Vec2 v = ball.vel.rotated(-frame);
  v.x = -v.x;
  v = v.rotated(frame);
  ball.accel += v - ball.vel;
  if (referee_) {
    referee_->ball_touched(slot);
    referee_->ball_punched(slot);
  }
}

}  // namespace sim
