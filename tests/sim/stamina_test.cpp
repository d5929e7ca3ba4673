// The stamina model (spec §5).
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class StaminaTest : public PhysicsTest {};

TEST_F(StaminaTest, RecoveryAndEffortFallBelowTheirThresholds) {
  player().stamina = 2000.0;  // below 0.3 * 8000
  sim().step();
  EXPECT_DOUBLE_EQ(player().recovery, 1.0 - 0.002);
  EXPECT_DOUBLE_EQ(player().effort, 1.0 - 0.005);
  EXPECT_DOUBLE_EQ(player().stamina, 2000.0 + 0.998 * 45.0);
}

TEST_F(StaminaTest, EffortRecoversAboveSixtyPercentButRecoveryNever) {
  player().effort = 0.7;
  player().recovery = 0.6;
  player().stamina = 5000.0;
  sim().step();
  EXPECT_DOUBLE_EQ(player().effort, 0.71);
  EXPECT_DOUBLE_EQ(player().recovery, 0.6);
}

TEST_F(StaminaTest, FloorsAtTheTypeMinimum) {
  player().stamina = 0.0;
  player().effort = 0.6;
  player().recovery = 0.5;
  sim().step();
  EXPECT_DOUBLE_EQ(player().effort, 0.6);
  EXPECT_DOUBLE_EQ(player().recovery, 0.5);
}

TEST_F(StaminaTest, CapacityLimitsTheGain) {
  player().stamina = 1000.0;
  player().capacity = 10.0;
  sim().step();
  EXPECT_DOUBLE_EQ(player().stamina, 1010.0);
  EXPECT_DOUBLE_EQ(player().capacity, 0.0);
  sim().step();
  EXPECT_DOUBLE_EQ(player().stamina, 1010.0);
}

TEST_F(StaminaTest, ExtraStaminaLetsADashUseMoreThanWhatIsLeft) {
  player().stamina = 30.0;
  run(0, Command::dash(100.0));  // needs 100, may use 30 + 50 = 80
  EXPECT_DOUBLE_EQ(player().stamina, 0.0 + 45.0 * player().recovery);
}

TEST_F(StaminaTest, RecoverResetsEverything) {
  player().stamina = 10.0;
  player().effort = 0.6;
  player().recovery = 0.5;
  player().capacity = 3.0;
  sim().trainer_recover();
  EXPECT_DOUBLE_EQ(player().stamina, 8000.0);
  EXPECT_DOUBLE_EQ(player().effort, 1.0);
  EXPECT_DOUBLE_EQ(player().recovery, 1.0);
  EXPECT_DOUBLE_EQ(player().capacity, 130600.0);
}

}  // namespace
}  // namespace sim::testing
