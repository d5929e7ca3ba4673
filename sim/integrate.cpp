// Movement of the ball and the players in one step (spec §3.3 step 3, §3.4, §3.5):
// the seeded shuffle, rcss's own integrator with its caps, noise, wind and decay.
#include <cmath>

#include "sim/simulator.hpp"

namespace sim {

Vec2 Vec2::rotated(double a) const {
  const double len = r();
  const double ang = th();
  return polar(len, ang + a);
}

Vec2 Simulator::wind(double weight, Vec2 vel) {
  // Q6: no wind at all while wind_rand < EPS, whatever the wind force.
  if (world_.wind_rand < kEps) return {0.0, 0.0};
  const double speed = vel.r();
  const double wr = world_.wind_rand;
  const double wx = rng_.drand(-wr, wr);
  const double wy = rng_.drand(-wr, wr);
  return {speed * (world_.wind_vector.x + wx) / (weight * 10000.0),
          speed * (world_.wind_vector.y + wy) / (weight * 10000.0)};
}

void Simulator::integrate(bool is_ball, int slot) {
  const ServerParams& sp = model_->params.server;
  Player* player = is_ball ? nullptr : &world_.at(slot);
  Vec2& pos = is_ball ? world_.ball.pos : player->pos;
  Vec2& vel = is_ball ? world_.ball.vel : player->vel;
  Vec2& accel = is_ball ? world_.ball.accel : player->accel;
  const PlayerType* type = is_ball ? nullptr : &type_of(*player);

  // 1. Acceleration and speed caps, only when there is an acceleration (Q5).
  if (!accel.is_zero()) {
    double accel_max = is_ball ? sp.ball_accel_max : sp.player_accel_max;
    double speed_max = is_ball ? sp.ball_speed_max : type->player_speed_max;
    if (!is_ball && pos.y < 0.0) {
      const double slowness = player->side == Side::Left ? sp.slowness_on_top_for_left_team
                                                         : sp.slowness_on_top_for_right_team;
      accel_max *= slowness;
      speed_max *= slowness;
    }
    if (accel.r() > accel_max) accel = accel.normalized(accel_max);
    vel += accel;
    if (vel.r() > speed_max) vel = vel.normalized(speed_max);
  }
  // 2. Players commit the angles written by the last cycle's commands.
  if (player) {
    player->body = player->body_pending;
    player->neck = player->neck_pending;
  }
  // 3. Motion noise, after the cap.
  const double rand = is_ball ? sp.ball_rand : player_rand(*player);
  const double noise_r = rng_.drand(0.0, rand * vel.r());
  const double noise_th = rng_.drand(-kPi, kPi);
  vel += Vec2::polar(noise_r, noise_th);
  // 4. Wind.
  vel += wind(is_ball ? sp.ball_weight : sp.player_weight, vel);
  // 5. Goal posts may bounce the object; 6. move by what remains.
  Vec2 disp = vel;
  goal_posts(pos, vel, disp, is_ball ? sp.ball_size : type->player_size, player);
  pos += disp;
  // 7. Decay; 8. clear the acceleration.
  vel *= is_ball ? sp.ball_decay : type->player_decay;
  accel = {0.0, 0.0};
}

void Simulator::move_objects() {
  movable_.clear();
  movable_.push_back(-1);
  for (int slot = 0; slot < kNumPlayers; ++slot)
    if (world_.at(slot).enabled) movable_.push_back(slot);
  if (model_->options.shuffle_objects) rng_.shuffle(movable_.begin(), movable_.end());
  for (int id : movable_) integrate(id < 0, id);
  collisions();
  if (world_.ball_holder >= 0) {
    const Player& g = world_.at(world_.ball_holder);
    world_.ball.pos = g.pos + Vec2::polar(type_of(g).player_size + model_->params.server.ball_size, g.body);
  }
}

}  // namespace sim
