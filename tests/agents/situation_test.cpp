#include "agents/world_model/situation.hpp"

#include <gtest/gtest.h>

namespace {

using agents::world_model::Situation;
using agents::world_model::situation_of;
using sim::PlayMode;
using sim::Side;

TEST(Situation, SetPlaysBelongToTheirTaker) {
  EXPECT_EQ(situation_of(PlayMode::KickIn_Left, Side::Left), Situation::OurSetPlay);
  EXPECT_EQ(situation_of(PlayMode::KickIn_Left, Side::Right), Situation::TheirSetPlay);
  EXPECT_EQ(situation_of(PlayMode::GoalKick_Right, Side::Right), Situation::OurSetPlay);
  EXPECT_EQ(situation_of(PlayMode::CornerKick_Right, Side::Left), Situation::TheirSetPlay);
  EXPECT_EQ(situation_of(PlayMode::KickOff_Left, Side::Left), Situation::OurSetPlay);
  EXPECT_EQ(situation_of(PlayMode::IndFreeKick_Right, Side::Right), Situation::OurSetPlay);
  EXPECT_EQ(situation_of(PlayMode::FreeKick_Left, Side::Right), Situation::TheirSetPlay);
}

TEST(Situation, OffencesBelongToTheOffender) {
  EXPECT_EQ(situation_of(PlayMode::OffSide_Left, Side::Left), Situation::OurOffence);
  EXPECT_EQ(situation_of(PlayMode::OffSide_Left, Side::Right), Situation::TheirOffence);
  EXPECT_EQ(situation_of(PlayMode::Foul_Charge_Right, Side::Left), Situation::TheirOffence);
  EXPECT_EQ(situation_of(PlayMode::Back_Pass_Right, Side::Right), Situation::OurOffence);
  EXPECT_EQ(situation_of(PlayMode::Free_Kick_Fault_Left, Side::Left), Situation::OurOffence);
  EXPECT_EQ(situation_of(PlayMode::CatchFault_Right, Side::Left), Situation::TheirOffence);
  EXPECT_EQ(situation_of(PlayMode::IllegalDefense_Left, Side::Right), Situation::TheirOffence);
}

TEST(Situation, UnsidedAndPenaltyModes) {
  EXPECT_EQ(situation_of(PlayMode::BeforeKickOff, Side::Left), Situation::BeforeKickOff);
  EXPECT_EQ(situation_of(PlayMode::AfterGoal_Right, Side::Left), Situation::AfterGoal);
  EXPECT_EQ(situation_of(PlayMode::PlayOn, Side::Right), Situation::PlayOn);
  EXPECT_EQ(situation_of(PlayMode::Drop_Ball, Side::Right), Situation::PlayOn);
  EXPECT_EQ(situation_of(PlayMode::TimeOver, Side::Left), Situation::Idle);
  EXPECT_EQ(situation_of(PlayMode::Pause, Side::Left), Situation::Idle);
  EXPECT_EQ(situation_of(PlayMode::PenaltySetup_Right, Side::Right), Situation::OurPenalty);
  EXPECT_EQ(situation_of(PlayMode::PenaltyTaken_Right, Side::Left), Situation::TheirPenalty);
  EXPECT_EQ(situation_of(PlayMode::PenaltyScore_Left, Side::Left), Situation::OurPenalty);
}

}  // namespace
