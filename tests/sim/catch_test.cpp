// catch (spec §4.7) without the referee: areas, ban, success placement and the punch.
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class CatchTest : public PhysicsTest {
 protected:
  CatchTest() {
    sim().connect(Side::Left, 2, true);
    place(1, {-50.0, 0.0}, 0.0);
  }
  Player& goalie() { return player(1); }
};

TEST_F(CatchTest, SuccessPlacesTheGoalieAtTouchingDistance) {
  sim().trainer_move_ball({-49.0, 0.0}, {-0.8, 0.0});
  sim().execute(1, Command::catch_ball(0.0));
  EXPECT_EQ(goalie().state & (CATCH | CATCH_FAULT), CATCH);
  // Touching distance sits on the collision threshold: a 1e-10 nudge may follow, as on the server.
  EXPECT_NEAR((ball().pos - goalie().pos).r(), 0.085 + 0.3, 1e-9);
  EXPECT_TRUE(ball().vel.is_zero());
  EXPECT_TRUE(goalie().vel.is_zero());
  EXPECT_EQ(goalie().count.catch_, 1);
}

TEST_F(CatchTest, OutsideTheAreaFailsWithoutCounting) {
  sim().trainer_move_ball({-48.5, 0.0}, {0.0, 0.0});  // q = (1.5, 0) > 1.2
  sim().execute(1, Command::catch_ball(0.0));
  EXPECT_EQ(goalie().state & (CATCH | CATCH_FAULT), CATCH | CATCH_FAULT);
  EXPECT_EQ(goalie().count.catch_, 0);
  EXPECT_EQ(goalie().catch_ban, 5);  // the ban starts before the area test
}

TEST_F(CatchTest, DirectionIsClampedToNinetyDegrees) {
  sim().trainer_move_ball({-50.8, 0.0}, {0.0, 0.0});  // 0.8 m behind
  sim().execute(1, Command::catch_ball(180.0));      // clamped to 90: q = (0, 0.8)
  EXPECT_TRUE(goalie().state & CATCH_FAULT);
}

TEST_F(CatchTest, NonGoalieAndBanAreFaults) {
  sim().trainer_move_ball({-29.0, 0.0}, {0.0, 0.0});
  sim().execute(0, Command::catch_ball(0.0));
  EXPECT_EQ(player().state & (CATCH | CATCH_FAULT), CATCH | CATCH_FAULT);
  EXPECT_EQ(player().count.catch_, 0);

  sim().trainer_move_ball({-48.5, 0.0}, {0.0, 0.0});
  run(1, Command::catch_ball(0.0));  // misses, starts the ban
  sim().trainer_move_ball({-49.0, 0.0}, {0.0, 0.0});
  sim().execute(1, Command::catch_ball(0.0));
  EXPECT_TRUE(goalie().state & CATCH_FAULT);
  EXPECT_EQ(goalie().count.catch_, 0);
}

TEST_F(CatchTest, FailureInsideTheStretchedAreaPunches) {
  Params p = quiet_params();
  PlayerType t = default_player_type(p);
  PlayerType stretched = t;
  stretched.id = 1;
  stretched.catchable_area_l_stretch = 1.3;  // l_min 0.84, l_max 1.56
  SimulatorOptions o;
  o.referee_enabled = false;
  Simulator s(p, {t, stretched}, 5, o);
  s.connect(Side::Left, 1, true);
  s.set_player_type(0, 1);
  s.trainer_change_mode(PlayMode::PlayOn);
  s.trainer_move_player(0, {-50.0, 0.0}, 0.0, Vec2{0.0, 0.0});
  // q.x = 1.5559: success probability (1.56 - 1.5559)/0.72 is tiny; repeat until a punch.
  bool punched = false;
  for (int i = 0; i < 20 && !punched; ++i) {
    s.trainer_move_player(0, {-50.0, 0.0}, 0.0, Vec2{0.0, 0.0});
    s.trainer_move_ball({-48.4441, 0.0}, {-1.0, 0.0});
    s.world().ball.accel = {0.0, 0.0};
    Player& g = s.world().players[0];
    g.catch_ban = 0;
    g.command_done = false;
    g.state = STAND | GOALIE;
    s.execute(0, Command::catch_ball(0.0));
    if (g.state & CATCH_FAULT) {
      punched = true;
      // The velocity is reflected about the catch direction: (-1, 0) becomes (1, 0).
      EXPECT_NEAR(s.world().ball.accel.x, 2.0, 1e-12);
      EXPECT_EQ(g.count.catch_, 1);
    }
  }
  EXPECT_TRUE(punched);
}

}  // namespace
}  // namespace sim::testing
