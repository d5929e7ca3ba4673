// A stadium for team scenarios: noise off, referee on, 2×11 players connected and
// placed by the test, each with its own agent of the team under test (ChaserFixture: the
// chaser; StadiumFixture<A> for any agent class A with a constructor from AgentSetup), in a
// sim::Match whose cycles are played as the match runner plays them (Match::play_cycle). With `fullstate` (the default) the server sends fullstate to both
// sides, so decisions can be checked against exact values; without it the agents see only
// their sense_body, see and hear messages.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "agents/chaser/chaser_agent.hpp"
#include "agents/chaser/formation.hpp"
#include "agents/world_model/own_frame.hpp"
#include "agents/world_model/world_model.hpp"
#include "agents/agent_input.hpp"
#include "sim/match.hpp"
#include "sim/simulator.hpp"

namespace chaser_test {

using sim::PlayMode;
using sim::Side;
using sim::Vec2;

inline sim::Params quiet_params(bool fullstate = true) {
  sim::Params p;
  p.server.player_rand = 0.0;
  p.server.ball_rand = 0.0;
  p.server.kick_rand = 0.0;
  p.server.wind_none = true;
  p.server.fullstate_l = fullstate;
  p.server.fullstate_r = fullstate;
  p.player.allow_mult_default_type = true;  // every player type 0
  return p;
}

inline int slot(Side side, int unum) { return sim::slot_of(side, unum); }

/// The first body command of `c` (neither turn_neck, change_view nor say), or nullptr.
inline const sim::Command* body_command(const sim::Commands& c) {
  for (const auto& x : c)
    if (x.type != sim::CommandType::TurnNeck && x.type != sim::CommandType::ChangeView &&
        x.type != sim::CommandType::Say)
      return &x;
  return nullptr;
}

/// Where the stadium puts a player at the start: `Start(unum)` in the own frame.
template <class AgentT, Vec2 (*Start)(int)>
class StadiumFixture : public ::testing::Test {
 protected:
  sim::Params params = quiet_params();
  std::unique_ptr<sim::Match> match;
  sim::Simulator* sim = nullptr;  ///< the match's simulator
  std::vector<std::unique_ptr<AgentT>> agents;

  /// Builds the stadium with all 22 players connected (unum 1 goalie) at their start
  /// positions (right side mirrored), facing the opponent goal, in `mode`.
  void make(PlayMode mode = PlayMode::PlayOn) {
    match = std::make_unique<sim::Match>(sim::Simulator(params, 1), 1);
    sim = &match->sim();
    sim->set_team_name(Side::Left, "L");
    sim->set_team_name(Side::Right, "R");
    agents.clear();
    for (Side side : {Side::Left, Side::Right}) {
      for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
        sim->connect(side, unum, unum == 1);
        const double sign = side == Side::Left ? 1.0 : -1.0;
        const Vec2 p = Start(unum) * sign;
        sim->trainer_move_player(slot(side, unum), p, side == Side::Left ? 0.0 : 180.0, Vec2{});
        agents.push_back(std::make_unique<AgentT>(agents::AgentSetup{side, unum, 1}));
      }
    }
    // The mode change is announced: the agents hear it with their first percept.
    if (mode != PlayMode::BeforeKickOff) sim->trainer_change_mode(mode);
    dirty = true;
  }

  sim::World& w() { return sim->world(); }
  sim::Player& pl(int s) { return w().at(s); }
  void place(int s, Vec2 pos, double body_deg = 0.0, Vec2 vel = {}) {
    sim->trainer_move_player(s, pos, body_deg, vel);
    dirty = true;
  }
  void ball(Vec2 pos, Vec2 vel = {}) {
    sim->trainer_move_ball(pos, vel);
    dirty = true;
  }
  /// Marks the world as changed behind the fixture's back (e.g. sim->kick_off()).
  void changed() { dirty = true; }

  /// The input of slot `s` as the match runner builds it; the sensors run first when the
  /// world changed since they last did.
  agents::AgentInput input(int s) {
    sense_if_changed();
    return agents::make_agent_input(*sim, match->percepts(), s);
  }
  /// What the agent of slot `s` decides now (nothing is executed).
  sim::Commands act(int s) {
    sim::Commands out;
    agents[static_cast<std::size_t>(s)]->act(input(s), out);
    return out;
  }
  /// The body command the agent of slot `s` decides now; fails the test when there is none.
  sim::Command act_body(int s) {
    const sim::Commands c = act(s);
    const sim::Command* b = body_command(c);
    EXPECT_NE(b, nullptr) << "slot " << s;
    return b != nullptr ? *b : sim::Command{};
  }
  /// One cycle as the match runner plays it (Match::play_cycle): every agent acts on its
  /// percepts, the commands are executed in the drawn order, then the step.
  void cycle() {
    struct Players final : sim::CycleDriver {
      StadiumFixture& fx;
      explicit Players(StadiumFixture& f) : fx(f) {}
      void decide(const sim::Match&, int s, sim::Commands& out) override { out = fx.act(s); }
    } players(*this);
    sense_if_changed();
    match->play_cycle(players);
  }

  /// The own frame of slot `s` as a fresh world model builds it from the current input
  /// (valid until the next call).
  const agents::world_model::OwnFrame& frame(int s) {
    frame_input_ = input(s);
    frame_wm_ = std::make_unique<agents::world_model::WorldModel>(frame_input_.side, frame_input_.unum);
    frame_wm_->update(frame_input_);
    frame_ = agents::world_model::make_own_frame(frame_input_, *frame_wm_);
    return frame_;
  }

 private:
  void sense_if_changed() {
    if (dirty || !match->sensed()) {
      match->sense();
      dirty = false;
    }
  }

  bool dirty = true;
  agents::AgentInput frame_input_;
  std::unique_ptr<agents::world_model::WorldModel> frame_wm_;
  agents::world_model::OwnFrame frame_;
};

inline Vec2 chaser_start(int unum) { return agents::chaser::kick_off_position(unum); }

using ChaserFixture = StadiumFixture<agents::chaser::ChaserAgent, &chaser_start>;

}  // namespace chaser_test
