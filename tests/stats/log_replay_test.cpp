// replay_log on a small log made here with the rcg writer's line functions: one world per
// show line, a before_kick_off world where show times jump, and the rebuilt fields (on the
// field from STAND, the yellow card from its bit, the goalie holding the ball after a catch).
#include "tools/stats/log_replay.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/log/rcg_writer.hpp"

namespace {

using sim::PlayMode;

constexpr int kRightGoalie = 11;  // slot of r1
constexpr int kLeftFour = 3;      // slot of l4

sim::World start_world() {
  sim::World w;
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    sim::Player& p = w.at(s);
    p.side = s < 11 ? sim::Side::Left : sim::Side::Right;
    p.unum = s % 11 + 1;
    p.enabled = true;
    p.goalie = p.unum == 1;
    p.state = sim::STAND | (p.goalie ? sim::GOALIE : 0u);
    p.pos = {p.side == sim::Side::Left ? -10.0 : 10.0, -30.0 + 5.0 * p.unum};
  }
  return w;
}

// The lines of one logged step.
void log_step(std::string& text, const sim::World& w, const sim::Params& params) {
  sim::rcg_append_playmode(text, w.time, w.mode);
  text += '\n';
  sim::rcg_append_show(text, w, params, 6);
  text += '\n';
}

TEST(LogReplay, WorldsPerShowLineWithTheRebuiltFields) {
  const sim::Params params;
  std::string text = "ULG6\n";
  sim::World w = start_world();
  w.time = 1;
  w.mode = PlayMode::KickOff_Left;
  log_step(text, w, params);
  // The right goalie catches (counter up, CATCH without CATCH_FAULT): the step ends in free_kick_r.
  w.time = 2;
  w.mode = PlayMode::FreeKick_Right;
  w.at(kRightGoalie).count.catch_ = 1;
  w.at(kRightGoalie).state |= sim::CATCH;
  log_step(text, w, params);
  // Still held in the next step; then the goalie kicks.
  w.time = 3;
  w.at(kRightGoalie).state &= ~static_cast<std::uint32_t>(sim::CATCH);
  log_step(text, w, params);
  w.time = 4;
  w.mode = PlayMode::PlayOn;
  w.at(kRightGoalie).count.kick = 1;
  log_step(text, w, params);
  // Half time: the steps in before_kick_off are not logged; the show time jumps 4 → 7.
  // l4 has a yellow card.
  w.time = 7;
  w.mode = PlayMode::KickOff_Right;
  w.at(kLeftFour).state |= sim::YELLOW_CARD;
  w.at(kLeftFour).yellow_cards = 1;
  log_step(text, w, params);

  const sim::RcgLog log = sim::parse_rcg(text, "made.rcg");
  ASSERT_EQ(log.frames.size(), 5u);
  std::vector<sim::World> seen;
  pitch::replay_log(log, sim::params_from_log(log), [&](const sim::World& world) { seen.push_back(world); });
  ASSERT_EQ(seen.size(), 6u);  // 5 show lines and one before_kick_off wait
  EXPECT_EQ(seen[0].mode, PlayMode::KickOff_Left);
  EXPECT_EQ(seen[0].ball_holder, -1);
  EXPECT_TRUE(seen[0].at(0).enabled);
  EXPECT_EQ(seen[1].ball_holder, kRightGoalie);
  EXPECT_EQ(seen[2].ball_holder, kRightGoalie);
  EXPECT_EQ(seen[3].ball_holder, -1);  // kicked
  EXPECT_EQ(seen[4].mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(seen[4].time, 6);
  EXPECT_EQ(seen[4].at(kRightGoalie).count.kick, 1);  // the wait holds the previous step's players
  EXPECT_EQ(seen[5].mode, PlayMode::KickOff_Right);
  EXPECT_EQ(seen[5].at(kLeftFour).yellow_cards, 1);
  EXPECT_EQ(seen[4].at(kLeftFour).yellow_cards, 0);
}

TEST(LogReplay, ASentOffPlayerIsOffTheField) {
  const sim::Params params;
  std::string text = "ULG6\n";
  sim::World w = start_world();
  w.time = 1;
  w.mode = PlayMode::PlayOn;
  w.at(4).enabled = false;
  w.at(4).red_card = true;
  w.at(4).state = sim::RED_CARD;
  log_step(text, w, params);
  const sim::RcgLog log = sim::parse_rcg(text, "red.rcg");
  std::vector<sim::World> seen;
  pitch::replay_log(log, sim::params_from_log(log), [&](const sim::World& world) { seen.push_back(world); });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_FALSE(seen[0].at(4).enabled);
  EXPECT_TRUE(seen[0].at(4).red_card);
  EXPECT_TRUE(seen[0].at(5).enabled);
}

}  // namespace
