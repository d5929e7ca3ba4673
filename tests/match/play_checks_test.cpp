// The play checks on constructed sequences of world states (exact counts).
#include "tools/match/play_checks.hpp"

#include <gtest/gtest.h>

namespace {

using pitch::PlayChecksCollector;
using sim::PlayMode;

sim::World world_of(PlayMode mode, sim::Vec2 ball_vel = {}) {
  sim::World w;
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    sim::Player& p = w.at(s);
    p.side = s < 11 ? sim::Side::Left : sim::Side::Right;
    p.unum = s < 11 ? s + 1 : s - 10;
    p.enabled = true;
    p.stamina = s < 11 ? 8000.0 : 6000.0;
  }
  w.mode = mode;
  w.ball.vel = ball_vel;
  return w;
}

TEST(PlayChecks, AStillBallInPlayForMoreThanAHundredCyclesIsOneStuckSpell) {
  PlayChecksCollector c;
  for (int i = 0; i < pitch::kStuckCycles; ++i) c.observe(world_of(PlayMode::PlayOn));
  EXPECT_EQ(c.checks().stuck_spells, 0);  // exactly 100: not yet
  for (int i = 0; i < 50; ++i) c.observe(world_of(PlayMode::PlayOn));
  EXPECT_EQ(c.checks().stuck_spells, 1);  // one spell however long it lasts
  c.observe(world_of(PlayMode::PlayOn, {0.5, 0.0}));
  for (int i = 0; i <= pitch::kStuckCycles; ++i) c.observe(world_of(PlayMode::PlayOn));
  EXPECT_EQ(c.checks().stuck_spells, 2);
  // A still ball in a set play is not stuck play.
  PlayChecksCollector d;
  for (int i = 0; i < 300; ++i) d.observe(world_of(PlayMode::FreeKick_Left));
  EXPECT_EQ(d.checks().stuck_spells, 0);
}

TEST(PlayChecks, ADropBallStraightAfterASetPlayIsATimeout) {
  PlayChecksCollector c;
  c.observe(world_of(PlayMode::KickIn_Right));
  c.observe(world_of(PlayMode::Drop_Ball));
  EXPECT_EQ(c.checks().set_play_timeouts, 1);
  // The ball-stuck referee's drop ball in play is not.
  c.observe(world_of(PlayMode::PlayOn));
  c.observe(world_of(PlayMode::Drop_Ball));
  EXPECT_EQ(c.checks().set_play_timeouts, 1);
}

TEST(PlayChecks, IllegalActionsAreCountedForTheTeamThatDidThem) {
  PlayChecksCollector c;
  c.observe(world_of(PlayMode::PlayOn));
  c.observe(world_of(PlayMode::Back_Pass_Right));
  c.observe(world_of(PlayMode::FreeKick_Left));
  c.observe(world_of(PlayMode::PlayOn));
  c.observe(world_of(PlayMode::CatchFault_Left));
  c.observe(world_of(PlayMode::CatchFault_Left));  // the same entry, one count
  c.observe(world_of(PlayMode::PlayOn));
  c.observe(world_of(PlayMode::Free_Kick_Fault_Right));
  const pitch::PlayChecks& k = c.checks();
  EXPECT_EQ(k.back_pass_catches, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(k.catch_faults, (std::array<int, 2>{1, 0}));
  EXPECT_EQ(k.free_kick_faults, (std::array<int, 2>{0, 1}));
}

TEST(PlayChecks, LowestStaminaIsTheLeastTeamMean) {
  PlayChecksCollector c;
  sim::World w = world_of(PlayMode::PlayOn, {1.0, 0.0});
  c.observe(w);
  w.at(0).stamina = 2500.0;  // left mean (10·8000 + 2500)/11
  c.observe(w);
  w.at(0).stamina = 8000.0;
  c.observe(w);
  EXPECT_DOUBLE_EQ(c.checks().lowest_stamina[0], (10 * 8000.0 + 2500.0) / 11.0);
  EXPECT_DOUBLE_EQ(c.checks().lowest_stamina[1], 6000.0);
}

}  // namespace
