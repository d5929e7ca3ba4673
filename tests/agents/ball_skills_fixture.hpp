// A noise-free stadium for the ball skills: the 18 generated player types with their kick
// noise off, no referee, play_on, a kicker (left 1) and an opponent (right 1) placed by the
// test; Movers and BallStates read from it as a skill would get them.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "agents/skills/mover.hpp"
#include "sim/simulator.hpp"

namespace ball_skills_test {

using sim::Vec2;

inline sim::Params quiet_params() {
  sim::Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  p.player.random_seed = 12345;  // the same 18 types in every run
  return p;
}

/// The player types of `p` with their kick noise off.
inline std::vector<sim::PlayerType> quiet_types(const sim::Params& p) {
  std::vector<sim::PlayerType> types = sim::generate_player_types(p, 0);
  for (sim::PlayerType& t : types) t.kick_rand = 0.0;
  return types;
}

class SkillsFixture : public ::testing::Test {
 protected:
  static constexpr int kKicker = 0;                  ///< left 1
  static constexpr int kOpponent = sim::kTeamSize;  ///< right 1
  static constexpr Vec2 kBallAside{-40.0, -30.0};    ///< where the ball waits while players are placed

  explicit SkillsFixture(sim::Params params = quiet_params()) : params_(std::move(params)) {
    sim::SimulatorOptions o;
    o.referee_enabled = false;
    sim_ = std::make_unique<sim::Simulator>(params_, quiet_types(params_), 7, o);
    sim_->connect(sim::Side::Left, 1, false);
    sim_->connect(sim::Side::Right, 1, false);
    sim_->trainer_change_mode(sim::PlayMode::PlayOn);
    park_opponent();
  }

  sim::Simulator& sim() { return *sim_; }
  const sim::ServerParams& sp() const { return sim_->sp(); }
  const sim::Player& player(int slot = kKicker) const { return sim_->world().at(slot); }
  int type_count() const { return static_cast<int>(sim_->types().size()); }

  /// Places player `slot` with type `type`, body `body_deg` and velocity `vel`; the ball is
  /// moved out of the way meanwhile (a relocation resolves collisions at once), then back.
  void place(int slot, int type, Vec2 pos, double body_deg, Vec2 vel = {}) {
    const sim::Ball b = sim_->world().ball;
    sim_->trainer_move_ball(kBallAside, {});
    sim_->set_player_type(slot, type);
    sim_->trainer_move_player(slot, pos, body_deg, vel);
    sim_->trainer_move_ball(b.pos, b.vel);
    clear_collision_flags();
  }
  void put_ball(Vec2 pos, Vec2 vel = {}) {
    sim_->trainer_move_ball(pos, vel);
    clear_collision_flags();
  }
  /// Forgets collisions of the set-up (they would otherwise show after the first step).
  void clear_collision_flags() {
    for (sim::Player& p : sim_->world().players) p.collided_ball = p.collided_player = false;
  }
  /// Moves the opponent far away, where it plays no part.
  void park_opponent() { sim_->trainer_move_player(kOpponent, {40.0, 30.0}, 0.0, Vec2{}); }

  /// Player `slot` as a skill sees it.
  agents::skills::Mover mover(int slot = kKicker) const {
    const sim::Player& p = player(slot);
    agents::skills::Mover m;
    m.pos = p.pos;
    m.vel = p.vel;
    m.body = p.body;
    m.type = &sim_->type_of(p);
    m.stamina = p.stamina;
    m.effort = p.effort;
    m.recovery = p.recovery;
    return m;
  }
  agents::skills::BallState ball() const { return {sim_->world().ball.pos, sim_->world().ball.vel}; }
  bool kickable(int slot = kKicker) const {
    const double area = sim_->type_of(player(slot)).kickable_area(sp().ball_size);
    return (sim_->world().ball.pos - player(slot).pos).r() <= area;
  }
  void run(int slot, const sim::Command& c) {
    sim_->execute(slot, c);
    sim_->step();
  }

  sim::Params params_;
  std::unique_ptr<sim::Simulator> sim_;
};

}  // namespace ball_skills_test
