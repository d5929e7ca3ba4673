// A stadium with noise off and no referee, for exact tests of one command or rule.
#pragma once
#include <gtest/gtest.h>

#include "sim/simulator.hpp"

namespace sim::testing {

inline Params quiet_params() {
  Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  return p;
}

/// Noise-off stadium with one or more players in play_on, referee off.
class PhysicsTest : public ::testing::Test {
 protected:
  explicit PhysicsTest(Params params = quiet_params()) {
    PlayerType t = default_player_type(params);
    SimulatorOptions options;
    options.referee_enabled = false;
    sim_ = std::make_unique<Simulator>(params, std::vector<PlayerType>{t}, 7, options);
    sim_->connect(Side::Left, 1, false);
    sim_->trainer_change_mode(PlayMode::PlayOn);
    sim_->trainer_move_ball({0.0, 30.0}, {0.0, 0.0});
    place(0, {-30.0, 0.0}, 0.0);
  }
  Simulator& sim() { return *sim_; }
  World& world() { return sim_->world(); }
  Player& player(int slot = 0) { return sim_->world().at(slot); }
  Ball& ball() { return sim_->world().ball; }
  void place(int slot, Vec2 pos, double body_deg, Vec2 vel = {0.0, 0.0}) {
    sim_->trainer_move_player(slot, pos, body_deg, vel);
  }
  void run(int slot, const Command& c) {
    sim_->execute(slot, c);
    sim_->step();
  }

  std::unique_ptr<Simulator> sim_;
};

}  // namespace sim::testing
