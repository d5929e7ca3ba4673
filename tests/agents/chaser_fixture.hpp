// A stadium for chaser scenarios: noise off, referee on, 2×11 players connected and
// placed by the test, each with its own ChaserAgent; helpers to run one agent or whole cycles.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "agents/chaser/chaser_agent.hpp"
#include "agents/chaser/formation.hpp"
#include "agents/chaser/own_frame.hpp"
#include "sim/simulator.hpp"

namespace chaser_test {

using sim::PlayMode;
using sim::Side;
using sim::Vec2;

inline sim::Params quiet_params() {
  sim::Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  p.player.allow_mult_default_type = true;  // every player type 0
  return p;
}

inline int slot(Side side, int unum) { return sim::slot_of(side, unum); }

class ChaserFixture : public ::testing::Test {
 protected:
  sim::Params params = quiet_params();
  std::unique_ptr<sim::Simulator> sim;
  std::vector<std::unique_ptr<agents::chaser::ChaserAgent>> agents;

  /// Builds the stadium with all 22 players connected (unum 1 goalie) at their kick-off
  /// positions (right side mirrored), facing the opponent goal, in `mode`.
  void make(PlayMode mode = PlayMode::PlayOn) {
    sim = std::make_unique<sim::Simulator>(params, 1);
    sim->set_team_name(Side::Left, "L");
    sim->set_team_name(Side::Right, "R");
    agents.clear();
    for (Side side : {Side::Left, Side::Right}) {
      for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
        sim->connect(side, unum, unum == 1);
        const double sign = side == Side::Left ? 1.0 : -1.0;
        const Vec2 p = agents::chaser::kick_off_position(unum) * sign;
        sim->trainer_move_player(slot(side, unum), p, side == Side::Left ? 0.0 : 180.0, Vec2{});
        agents.push_back(std::make_unique<agents::chaser::ChaserAgent>(agents::AgentSetup{side, unum, 1}));
      }
    }
    if (mode != PlayMode::BeforeKickOff) sim->trainer_change_mode(mode);
    sim->take_announcements();
  }

  sim::World& w() { return sim->world(); }
  sim::Player& pl(int s) { return w().players[static_cast<std::size_t>(s)]; }
  void place(int s, Vec2 pos, double body_deg = 0.0, Vec2 vel = {}) { sim->trainer_move_player(s, pos, body_deg, vel); }
  void ball(Vec2 pos, Vec2 vel = {}) { sim->trainer_move_ball(pos, vel); }

  agents::AgentInput input(int s) const {
    agents::AgentInput in;
    in.fullstate = &sim->world();
    in.params = &sim->params();
    in.types = &sim->types();
    in.side = s < sim::kTeamSize ? Side::Left : Side::Right;
    in.unum = s % sim::kTeamSize + 1;
    return in;
  }
  /// What the agent of slot `s` decides now (nothing is executed).
  sim::Commands act(int s) {
    sim::Commands out;
    agents[static_cast<std::size_t>(s)]->act(input(s), out);
    return out;
  }
  /// One cycle as the match runner plays it: every agent acts and is executed, then a step.
  void cycle() {
    for (int s = 0; s < sim::kNumPlayers; ++s) sim->execute(s, act(s));
    sim->step();
  }
};

}  // namespace chaser_test
