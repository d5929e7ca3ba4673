// Whole matches with the referee on: 22 players sending seeded random body commands
// through short halves, extra time and (when level) the shoot-out. The match must run to
// time_over, keep its bookkeeping sane, and reproduce bit for bit from the same seed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "sim/referee/referee.hpp"
#include "sim/simulator.hpp"

namespace {

using sim::PlayMode;
using sim::Side;

struct MatchSummary {
  int steps = 0;
  int time = 0;
  std::array<int, 2> score{};
  std::array<int, 2> pen_score{};
  std::vector<std::string> said;
  std::uint64_t positions_hash = 0;
};

MatchSummary play_match(std::uint64_t seed, int max_steps) {
  sim::Params params;
  params.server.half_time = 20;        // 200 cycles
  params.server.extra_half_time = 10;  // 100 cycles
  params.server.foul_detect_probability = 0.5;
  params.server.red_card_probability = 0.2;
  sim::Simulator s(params, seed);
  s.set_team_name(Side::Left, "L");
  s.set_team_name(Side::Right, "R");
  for (Side side : {Side::Left, Side::Right})
    for (int u = 1; u <= 11; ++u) s.connect(side, u, u == 1);
  // Spread out in the own half.
  for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
    const double sgn = slot < sim::kTeamSize ? -1.0 : 1.0;
    s.trainer_move_player(slot, {sgn * (5.0 + 4.0 * (slot % 11)), -25.0 + 5.0 * (slot % 11)}, std::nullopt,
                          std::nullopt);
  }
  sim::Rng agent(seed, sim::StreamId::AgentBase);
  MatchSummary out;
  s.kick_off();
  for (int n = 0; n < max_steps && s.world().mode != PlayMode::TimeOver; ++n) {
    sim::World& w = s.world();
    if (w.mode == PlayMode::BeforeKickOff) s.kick_off();
    for (int slot = 0; slot < sim::kNumPlayers; ++slot) {
      const sim::Player& p = w.at(slot);
      if (!p.enabled) continue;
      const sim::Vec2 to_ball = w.ball.pos - p.pos;
      const double ball_dir = sim::rad2deg(sim::normalize_angle(to_ball.th() - p.body));
      const double r = agent.uniform01();
      if (r < 0.5) {
        s.execute(slot, sim::Command::turn(ball_dir));
      } else if (r < 0.8) {
        s.execute(slot, sim::Command::dash(100.0));
      } else if (r < 0.9) {
        // Draws named in turn (a call's arguments have no fixed order: gcc takes the last first).
        const double dir = agent.drand(-180.0, 180.0);
        s.execute(slot, sim::Command::kick(agent.drand(0.0, 100.0), dir));
      } else if (r < 0.95) {
        const bool foul = agent.uniform01() < 0.5;
        s.execute(slot, sim::Command::tackle(agent.drand(-90.0, 90.0), foul));
      } else if (p.goalie) {
        s.execute(slot, sim::Command::catch_ball(ball_dir));
      } else if (w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::AfterGoal_Left ||
                 w.mode == PlayMode::AfterGoal_Right) {
        const double y = agent.drand(-30.0, 30.0);
        s.execute(slot, sim::Command::move(-agent.drand(1.0, 50.0), y));
      }
    }
    const int time_before = w.time;
    s.step();
    ++out.steps;
    EXPECT_GE(w.time, time_before);
    EXPECT_LE(std::fabs(w.ball.pos.x), 60.0);
    EXPECT_LE(std::fabs(w.ball.pos.y), 42.0);
    for (const auto& m : s.take_announcements()) out.said.push_back(std::to_string(m.time) + " " + m.text);
  }
  const sim::World& w = s.world();
  out.time = w.time;
  out.score = w.score;
  out.pen_score = w.pen_score;
  for (const sim::Player& p : w.players) {
    std::uint64_t bits;
    std::memcpy(&bits, &p.pos.x, sizeof bits);
    out.positions_hash = out.positions_hash * 1000003u ^ bits;
    std::memcpy(&bits, &p.pos.y, sizeof bits);
    out.positions_hash = out.positions_hash * 1000003u ^ bits;
  }
  return out;
}

TEST(RefereeMatch, RandomPlayRunsToTheEndAndReproduces) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const MatchSummary a = play_match(seed, 20000);
    EXPECT_GE(a.time, 400) << seed;  // at least the two normal halves
    ASSERT_FALSE(a.said.empty());
    EXPECT_NE(a.said.back().find("time_over"), std::string::npos) << seed << ": " << a.said.back();
    const MatchSummary b = play_match(seed, 20000);
    EXPECT_EQ(a.said, b.said) << seed;
    EXPECT_EQ(a.positions_hash, b.positions_hash) << seed;
    EXPECT_EQ(a.steps, b.steps) << seed;
  }
}

}  // namespace
