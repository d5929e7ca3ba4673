// The step: time bookkeeping per mode (spec §3.1), movement, wind (Q6), seeded noise.
#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class StepTest : public PhysicsTest {};

TEST_F(StepTest, TimeAdvancesInPlayOnButNotInStoppageModes) {
  sim().step();
  EXPECT_EQ(world().time, 1);
  EXPECT_EQ(world().stoppage, 0);
  sim().trainer_change_mode(PlayMode::AfterGoal_Left);
  sim().step();
  sim().step();
  EXPECT_EQ(world().time, 1);
  EXPECT_EQ(world().stoppage, 2);
  sim().trainer_change_mode(PlayMode::TimeOver);
  sim().step();
  EXPECT_EQ(world().time, 1);
  EXPECT_EQ(world().stoppage, 3);
}

TEST_F(StepTest, BeforeKickOffFreezesMotionButCommitsAngles) {
  sim().trainer_change_mode(PlayMode::BeforeKickOff);
  place(0, {-30.0, 0.0}, 0.0, {0.5, 0.0});
  sim().execute(0, Command::turn(45.0));
  sim().step();
  EXPECT_EQ(player().pos, Vec2(-30.0, 0.0));
  EXPECT_TRUE(player().vel.is_zero());
  EXPECT_NEAR(player().body, deg2rad(45.0 / (1.0 + 5.0 * 0.5)), 1e-15);
  EXPECT_EQ(world().time, 0);
}

TEST_F(StepTest, BallRollsWithDecay) {
  sim().trainer_move_ball({-30.0, 10.0}, {4.0, 0.0});  // above ball_speed_max: not capped
  sim().step();
  EXPECT_DOUBLE_EQ(ball().pos.x, -26.0);
  EXPECT_DOUBLE_EQ(ball().vel.x, 4.0 * 0.94);
}

TEST(StepWind, NoWindWithoutWindRand) {
  Params p = quiet_params();
  p.server.wind_none = false;
  p.server.wind_force = 50.0;
  p.server.wind_rand = 0.0;
  SimulatorOptions o;
  o.referee_enabled = false;
  Simulator s(p, {default_player_type(p)}, 3, o);
  s.trainer_change_mode(PlayMode::PlayOn);
  s.trainer_move_ball({0.0, 0.0}, {1.0, 0.0});
  s.step();
  EXPECT_DOUBLE_EQ(s.world().ball.vel.y, 0.0);  // Q6
  p.server.wind_rand = 0.1;
  Simulator w(p, {default_player_type(p)}, 3, o);
  w.trainer_change_mode(PlayMode::PlayOn);
  w.trainer_move_ball({0.0, 0.0}, {1.0, 0.0});
  w.step();
  EXPECT_GT(w.world().ball.vel.x, 0.94);  // pushed along +x by wind_dir 0
}

TEST(StepNoise, SameSeedSameMotionOtherSeedOther) {
  auto roll = [](std::uint64_t seed) {
    Params p;  // default noise
    SimulatorOptions o;
    o.referee_enabled = false;
    Simulator s(p, {default_player_type(p)}, seed, o);
    s.connect(Side::Left, 1);
    s.trainer_change_mode(PlayMode::PlayOn);
    s.trainer_move_ball({-30.0, 0.0}, {2.0, 0.0});
    for (int i = 0; i < 20; ++i) {
      s.execute(0, Command::dash(100.0));
      s.step();
    }
    return std::make_pair(s.world().ball.pos, s.world().players[0].pos);
  };
  EXPECT_EQ(roll(11), roll(11));
  EXPECT_NE(roll(11).first, roll(12).first);
  // Motion noise: the ball does not roll exactly straight.
  EXPECT_NE(roll(11).first.y, 0.0);
}

}  // namespace
}  // namespace sim::testing
