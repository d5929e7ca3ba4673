// move (spec §4.8).
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class MoveTest : public PhysicsTest {};

TEST_F(MoveTest, BeforeKickOffMovesAtOnceAndMirrorsTheRightTeam) {
  sim().trainer_change_mode(PlayMode::BeforeKickOff);
  sim().connect(Side::Right, 3);
  sim().execute(0, Command::move(-10.0, 5.0));
  sim().execute(slot_of(Side::Right, 3), Command::move(-10.0, 5.0));
  EXPECT_EQ(player().pos, Vec2(-10.0, 5.0));
  EXPECT_EQ(sim().world().player(Side::Right, 3).pos, Vec2(10.0, -5.0));
  EXPECT_EQ(player().count.move, 1);
  EXPECT_TRUE(player().command_done);
}

TEST_F(MoveTest, IgnoredInPlayOnWithoutUsingTheBodyCommand) {
  sim().execute(0, Command::move(-10.0, 5.0));
  EXPECT_EQ(player().pos, Vec2(-30.0, 0.0));
  EXPECT_EQ(player().count.move, 0);
  run(0, Command::dash(100.0));
  EXPECT_EQ(player().count.dash, 1);
}

TEST_F(MoveTest, MoveOntoAnotherPlayerCollides) {
  sim().trainer_change_mode(PlayMode::BeforeKickOff);
  sim().connect(Side::Left, 2);
  sim().execute(0, Command::move(-10.0, 0.0));
  sim().execute(1, Command::move(-10.2, 0.0));
  EXPECT_GE((player(0).pos - player(1).pos).r(), 0.6);
  EXPECT_TRUE(player(1).state & PLAYER_COLLIDE);
}

}  // namespace
}  // namespace sim::testing
