#include "agents/skills/opponent_reach.hpp"

#include <algorithm>

#include "agents/skills/kick_area.hpp"

namespace agents::skills {

namespace {

/// The push of a full dash at effort `m.effort`, capped by player_accel_max.
double full_dash(const sim::ServerParams& sp, const Mover& m) {
  return std::min(sp.player_accel_max, sp.max_dash_power * m.type->dash_power_rate * m.effort);
}

}  // namespace

double run_distance(const sim::ServerParams& sp, const Mover& m, int cycles) {
  const sim::PlayerType& t = *m.type;
  const double accel = full_dash(sp, m);
  double speed = 0.0, dist = 0.0;
  for (int k = m.idle_cycles; k < cycles; ++k) {
    speed = std::min(speed + accel, t.player_speed_max);
    dist += speed;
    speed *= t.player_decay;
  }
  return dist;
}

ReachTrack::ReachTrack(const sim::ServerParams& sp, const Mover& m)
    : type_(m.type), kickable_(m.type->kickable_area(sp.ball_size)), accel_(full_dash(sp, m)),
      idle_(m.idle_cycles), pos_(m.pos), vel_(m.vel) {}

ReachDisc ReachTrack::next() {
  // The same steps as drifted() and run_distance(), one cycle at a time.
  pos_ += vel_;
  vel_ *= type_->player_decay;
  if (cycle_ >= idle_) {
    run_speed_ = std::min(run_speed_ + accel_, type_->player_speed_max);
    run_ += run_speed_;
    run_speed_ *= type_->player_decay;
  }
  ++cycle_;
  return {pos_, kickable_ + run_};
}

ReachDisc reach_disc(const sim::ServerParams& sp, const Mover& m, int cycles) {
  return {drifted(m, cycles), m.type->kickable_area(sp.ball_size) + run_distance(sp, m, cycles)};
}

double reach_margin(const sim::ServerParams& sp, const Mover& m, sim::Vec2 ball, int cycles) {
  return reach_disc(sp, m, cycles).margin(ball);
}

}  // namespace agents::skills
