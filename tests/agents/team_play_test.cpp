// The formation and the set-play positions of agents/team_play.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agents/team_play/formation.hpp"
#include "agents/team_play/set_play.hpp"
#include "sim/field.hpp"

namespace {

namespace tp = agents::team_play;
using sim::PlayMode;

TEST(TeamPlayFormation, RolesAreFourThreeThree) {
  EXPECT_EQ(tp::role_of(1).line, tp::Line::Goalie);
  for (int u = 2; u <= 5; ++u) EXPECT_EQ(tp::role_of(u).line, tp::Line::Defender) << u;
  for (int u = 6; u <= 8; ++u) EXPECT_EQ(tp::role_of(u).line, tp::Line::Midfielder) << u;
  for (int u = 9; u <= 11; ++u) EXPECT_EQ(tp::role_of(u).line, tp::Line::Forward) << u;
  EXPECT_EQ(tp::role_of(2).flank, tp::Flank::Left);
  EXPECT_EQ(tp::role_of(5).flank, tp::Flank::Right);
  EXPECT_EQ(tp::role_of(7).flank, tp::Flank::Centre);
}

TEST(TeamPlayFormation, LinesAreOrderedAndFollowTheBall) {
  for (const tp::Layout layout : {tp::Layout::Attack, tp::Layout::Defend}) {
    for (const double bx : {-40.0, 0.0, 40.0}) {
      const sim::Vec2 ball{bx, 10.0};
      const double def = tp::home_position(3, ball, layout).x;
      const double mid = tp::home_position(7, ball, layout).x;
      const double fwd = tp::home_position(10, ball, layout).x;
      EXPECT_LT(def, mid) << bx;
      EXPECT_LT(mid, fwd) << bx;
      // Left to right inside a line.
      EXPECT_LT(tp::home_position(2, ball, layout).y, tp::home_position(5, ball, layout).y);
    }
    // The block moves up with the ball, and towards its side.
    EXPECT_LT(tp::home_position(7, {-30.0, 0.0}, layout).x, tp::home_position(7, {30.0, 0.0}, layout).x);
    EXPECT_LT(tp::home_position(7, {0.0, -20.0}, layout).y, tp::home_position(7, {0.0, 20.0}, layout).y);
  }
  // The front line reaches kMaxX with the ball on the opponent's goal line (Attack).
  EXPECT_NEAR(tp::home_position(10, {52.5, 0.0}, tp::Layout::Attack).x, tp::kMaxX, 1e-9);
  // Defend is more compact than Attack.
  const double attack_len = tp::home_position(10, {0.0, 0.0}, tp::Layout::Attack).x - tp::home_position(3, {0.0, 0.0}, tp::Layout::Attack).x;
  const double defend_len = tp::home_position(10, {0.0, 0.0}, tp::Layout::Defend).x - tp::home_position(3, {0.0, 0.0}, tp::Layout::Defend).x;
  EXPECT_LT(defend_len, attack_len);
}

TEST(TeamPlayFormation, StrategicPositionsNeverWaitOffside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-52.0, 52.0), y(-33.0, 33.0), line(0.0, 52.0);
  for (int i = 0; i < 2000; ++i) {
    const sim::Vec2 ball{x(rng), y(rng)};
    const double offside = std::max(ball.x, line(rng));
    for (int unum = 2; unum <= 11; ++unum) {
      const sim::Vec2 p = tp::strategic_position(unum, ball, tp::Layout::Attack, offside);
      EXPECT_LE(p.x, offside - tp::kOffsideBuffer + 1e-9) << unum;
      if (tp::role_of(unum).line == tp::Line::Defender) {
        EXPECT_LE(p.x, 0.0);
      }
      EXPECT_LE(std::fabs(p.y), tp::kMaxY);
    }
  }
  // A forward is held behind a low offside line.
  EXPECT_DOUBLE_EQ(tp::strategic_position(10, {20.0, 0.0}, tp::Layout::Attack, 25.0).x, 24.0);
}

TEST(TeamPlayFormation, KickOffPositionsAreInTheOwnHalfAndOutOfTheCircle) {
  for (const bool ours : {true, false}) {
    for (int unum = 1; unum <= 11; ++unum) {
      const sim::Vec2 p = tp::kick_off_position(unum, ours);
      // A move to x >= -player_size draws the server's warning (spec §4.8).
      EXPECT_LT(p.x, -0.3) << unum;
      if (!ours || (unum != 9 && unum != 10)) {
        EXPECT_GT(p.r(), sim::field::kCenterCircleRadius) << unum;
      }
    }
  }
  EXPECT_LT(tp::kick_off_position(10, true).r(), 1.0);
}

TEST(TeamPlaySetPlay, TheirSetPlaysKeepClearOfTheBall) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-50.0, 50.0), y(-32.0, 32.0);
  for (const PlayMode mode : {PlayMode::FreeKick_Right, PlayMode::KickIn_Right, PlayMode::CornerKick_Right,
                              PlayMode::IndFreeKick_Right, PlayMode::GoalKick_Right}) {
    for (int i = 0; i < 300; ++i) {
      sim::Vec2 ball{x(rng), y(rng)};
      // Their goal kick is taken from their goal area (own frame: x > 47).
      if (mode == PlayMode::GoalKick_Right) ball = {47.0 + 5.5 * (ball.x + 50.0) / 100.0, ball.y * 9.16 / 32.0};
      for (int unum = 2; unum <= 11; ++unum) {
        const sim::Vec2 p = tp::set_play_position(unum, mode, sim::Side::Left, ball, 52.5);
        EXPECT_GE((p - ball).r(), tp::kSetPlayClearance - 1e-9) << sim::playmode_name(mode) << " " << unum;
        if (mode == PlayMode::GoalKick_Right) {
          EXPECT_FALSE(tp::in_their_penalty_area(p)) << unum << " at " << p.x << "," << p.y;
        }
      }
    }
  }
}

TEST(TeamPlaySetPlay, OurCornerSendsTheForwardsIntoTheBox) {
  // The right side's corner kick read by the right team: ours.
  for (const double corner_y : {-33.5, 33.5}) {
    for (int unum = 9; unum <= 11; ++unum) {
      const sim::Vec2 p = tp::set_play_position(unum, PlayMode::CornerKick_Right, sim::Side::Right, {52.5, corner_y}, 52.5);
      EXPECT_TRUE(tp::in_their_penalty_area(p)) << unum;
    }
  }
  // The first forward goes to the near post: the corner's side.
  EXPECT_GT(tp::set_play_position(9, PlayMode::CornerKick_Left, sim::Side::Left, {52.5, 33.5}, 52.5).y, 0.0);
  EXPECT_LT(tp::set_play_position(9, PlayMode::CornerKick_Left, sim::Side::Left, {52.5, -33.5}, 52.5).y, 0.0);
}

TEST(TeamPlaySetPlay, TakerIsTheFastestFieldPlayerOrTheGoalie) {
  std::array<int, 11> cycles{};
  cycles.fill(20);
  cycles[6] = 4;   // unum 7
  cycles[8] = 4;   // unum 9: a tie goes to the lower unum
  cycles[0] = 1;   // the goalie never takes a field set play
  cycles[3] = -1;  // unknown
  EXPECT_EQ(tp::set_play_taker(cycles, PlayMode::FreeKick_Left, false), 7);
  EXPECT_EQ(tp::set_play_taker(cycles, PlayMode::GoalKick_Left, false), 1);
  EXPECT_EQ(tp::set_play_taker(cycles, PlayMode::FreeKick_Left, true), 1);
  cycles.fill(-1);
  EXPECT_EQ(tp::set_play_taker(cycles, PlayMode::KickIn_Left, false), 0);
}

}  // namespace
