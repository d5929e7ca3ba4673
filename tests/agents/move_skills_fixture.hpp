// A noise-free stadium with one player (and the ball), referee off, play_on, for the
// movement skills: its state read as a skills::Mover, commands executed and stepped.
// The 18 player types come from sim::generate_player_types with a fixed seed.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "agents/skills/mover.hpp"
#include "sim/simulator.hpp"

namespace move_skills_test {

using sim::Vec2;

/// Seed of the player types of every skills test.
inline constexpr std::uint32_t kTypeSeed = 2026;

inline sim::Params quiet_params() {
  sim::Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  return p;
}

/// One stadium with the player in slot 0 and the ball.
class Solo {
 public:
  explicit Solo(const sim::Params& params = quiet_params(), bool goalie = false) {
    sim::SimulatorOptions options;
    options.referee_enabled = false;
    sim_ = std::make_unique<sim::Simulator>(params, sim::generate_player_types(params, kTypeSeed), 1, options);
    sim_->connect(sim::Side::Left, 1, goalie);
    sim_->trainer_change_mode(sim::PlayMode::PlayOn);
    sim_->trainer_move_ball({0.0, 60.0}, {0.0, 0.0});  // out of the way
  }

  sim::Simulator& sim() { return *sim_; }
  sim::Player& player() { return sim_->world().at(0); }
  sim::Ball& ball() { return sim_->world().ball; }
  const sim::ServerParams& sp() const { return sim_->sp(); }
  const std::vector<sim::PlayerType>& types() const { return sim_->types(); }

  /// Sets the type (stamina reset to full), the place, body (rad) and velocity.
  void place(int type, Vec2 pos, double body, Vec2 vel) {
    sim_->set_player_type(0, type);
    sim_->trainer_move_player(0, pos, std::nullopt, vel);
    player().body = player().body_pending = body;
  }
  void set_ball(Vec2 pos, Vec2 vel) { sim_->trainer_move_ball(pos, vel); }

  /// The player as the skills see it (exact: fullstate-like).
  agents::skills::Mover mover() const {
    const sim::Player& p = sim_->world().at(0);
    agents::skills::Mover m;
    m.pos = p.pos;
    m.vel = p.vel;
    m.body = p.body;
    m.type = &sim_->types()[static_cast<std::size_t>(p.type)];
    m.stamina = p.stamina;
    m.effort = p.effort;
    m.recovery = p.recovery;
    m.capacity = p.capacity;
    m.goalie = p.goalie;
    return m;
  }
  agents::skills::BallState ball_state() const { return {sim_->world().ball.pos, sim_->world().ball.vel}; }

  void run(const sim::Command& c) {
    sim_->execute(0, c);
    sim_->step();
  }

 private:
  std::unique_ptr<sim::Simulator> sim_;
};

/// Uniform draws of the random situations.
class Draw {
 public:
  explicit Draw(std::uint32_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  double angle() { return uniform(-sim::kPi, sim::kPi); }
  Vec2 polar(double r_lo, double r_hi) {
    // The angle first, as gcc drew it: a call's arguments have no fixed order (clang takes the first first).
    const double th = angle();
    return Vec2::polar(uniform(r_lo, r_hi), th);
  }

 private:
  std::mt19937 rng_;
};

}  // namespace move_skills_test
