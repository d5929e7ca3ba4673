// tackle (spec §4.6, Q7).
#include <cmath>

#include "tests/sim/physics_fixture.hpp"

namespace sim::testing {
namespace {

class TackleTest : public PhysicsTest {};

TEST_F(TackleTest, BallBehindIsACertainFault) {
  sim().trainer_move_ball({-31.0, 0.0}, {0.0, 0.0});
  run(0, Command::tackle(0.0));
  EXPECT_EQ(player().state & (TACKLE | TACKLE_FAULT), TACKLE_FAULT);
  EXPECT_EQ(player().count.tackle, 1);
  EXPECT_TRUE(ball().vel.is_zero());
}

TEST_F(TackleTest, OutOfReachIsACertainFault) {
  sim().trainer_move_ball({-27.9, 0.0}, {0.0, 0.0});  // 2.1 m ahead: fail >= 1
  run(0, Command::tackle(0.0));
  EXPECT_EQ(player().state & (TACKLE | TACKLE_FAULT), TACKLE_FAULT);
}

TEST_F(TackleTest, SuccessPushesTheBall) {
  sim().trainer_move_ball({-29.0, 0.0}, {0.0, 0.0});
  sim().force_next_tackle_outcome(true);
  run(0, Command::tackle(0.0));
  EXPECT_EQ(player().state & (TACKLE | TACKLE_FAULT), TACKLE);
  // (0 + (100 - 0) * (1 - 0)) * 0.027 * (1 - 0.5 * 0 / pi) = 2.7
  EXPECT_NEAR(ball().vel.x, 2.7 * 0.94, 1e-12);
}

TEST_F(TackleTest, DirectionalTackleAndZeroBackPower) {
  sim().trainer_move_ball({-29.0, 0.0}, {0.0, 0.0});
  sim().force_next_tackle_outcome(true);
  run(0, Command::tackle(90.0));
  EXPECT_NEAR(ball().vel.y, 2.7 * 0.5 * 0.94, 1e-12);
  sim().trainer_move_ball({-29.0, 0.0}, {0.0, 0.0});
  for (int i = 0; i < 10; ++i) sim().step();
  sim().force_next_tackle_outcome(true);
  run(0, Command::tackle(180.0));  // max_back_tackle_power = 0
  EXPECT_NEAR(ball().vel.r(), 0.0, 1e-15);
}

TEST_F(TackleTest, FailedDrawShowsBothBitsAndLeavesTheBall) {
  sim().trainer_move_ball({-29.0, 0.0}, {0.0, 0.0});
  sim().force_next_tackle_outcome(false);
  run(0, Command::tackle(0.0));
  EXPECT_EQ(player().state & (TACKLE | TACKLE_FAULT), TACKLE | TACKLE_FAULT);
  EXPECT_TRUE(ball().vel.is_zero());
}

TEST_F(TackleTest, FreezesBodyCommandsForNineCycles) {
  sim().trainer_move_ball({-31.0, 0.0}, {0.0, 0.0});
  run(0, Command::tackle(0.0));  // even a failed tackle freezes (Q7)
  for (int cycle = 1; cycle <= 9; ++cycle) {
    EXPECT_EQ(player().tackle_cycles, 10 - cycle);
    EXPECT_TRUE(player().state & TACKLE_FAULT) << cycle;
    run(0, Command::dash(100.0));
    EXPECT_EQ(player().count.dash, 0) << "cycle " << cycle;
  }
  EXPECT_EQ(player().tackle_cycles, 0);
  run(0, Command::dash(100.0));
  EXPECT_EQ(player().count.dash, 1);
}

TEST_F(TackleTest, SuccessProbabilityFollowsTheFailFormula) {
  // Ball 1.6 m ahead: p(success) = 1 - 0.8^6 = 0.737856. 2000 seeded tries.
  Params p = quiet_params();
  PlayerType t = default_player_type(p);
  SimulatorOptions o;
  o.referee_enabled = false;
  Simulator s(p, {t}, 99, o);
  s.connect(Side::Left, 1);
  s.trainer_change_mode(PlayMode::PlayOn);
  int successes = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    s.trainer_move_player(0, {0.0, 0.0}, 0.0, Vec2{0.0, 0.0});
    s.trainer_move_ball({1.6, 0.0}, {0.0, 0.0});
    s.world().players[0].command_done = false;
    s.world().players[0].tackle_cycles = 0;
    s.world().players[0].state = STAND;
    s.execute(0, Command::tackle(0.0));
    if ((s.world().players[0].state & (TACKLE | TACKLE_FAULT)) == TACKLE) ++successes;
  }
  const double rate = static_cast<double>(successes) / n;
  const double expected = 1.0 - std::pow(0.8, 6);
  EXPECT_NEAR(rate, expected, 4.0 * std::sqrt(expected * (1 - expected) / n));
}

}  // namespace
}  // namespace sim::testing
