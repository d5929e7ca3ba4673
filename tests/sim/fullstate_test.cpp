// fullstate (spec §8.8): off by default, on per side through server::fullstate_l/r; the mode
// (goalie_catch_ball_* while a goalie holds the ball in a free kick), the own counters and arm,
// the score as (own, opponent), global unmirrored values, the players in slot order, the arm
// direction in radians (Q8) and the state and card flags.
#include <gtest/gtest.h>

#include "sim/fullstate.hpp"
#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim {
namespace {

class FullStateTest : public testing::PhysicsTest {
 protected:
  static Params with_fullstate(bool left, bool right) {
    Params p = testing::quiet_params();
    p.server.fullstate_l = left;
    p.server.fullstate_r = right;
    return p;
  }
  explicit FullStateTest(Params p = with_fullstate(true, false)) : PhysicsTest(p) {
    sim().connect(Side::Right, 9);
    place(slot_of(Side::Right, 9), {10.0, -20.0}, 180.0, {0.5, -0.25});
  }
};

TEST_F(FullStateTest, OffByDefaultOnPerSide) {
  EXPECT_FALSE(Params{}.server.fullstate_l);
  EXPECT_FALSE(Params{}.server.fullstate_r);
  EXPECT_TRUE(fullstate_on(sim().sp(), Side::Left));
  EXPECT_FALSE(fullstate_on(sim().sp(), Side::Right));
}

TEST_F(FullStateTest, TheWholeMessage) {
  run(0, Command::pointto(10.0, 45.0));
  world().score = {1, 2};
  const FullState f = make_fullstate(sim(), 0);
  // The right player moved by its velocity and decayed (player_decay 0.4); the arm's own
  // direction is in degrees (45), the player list's in radians (0.785398).
  EXPECT_EQ(format_fullstate(f),
            "(fullstate 1 (pmode play_on) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) "
            "(arm (movable 4) (expires 19) (target 10 45) (count 1)) (score 1 2) ((b) 0 30 0 0) "
            "((p l 1 0) -30 0 0 0 0 0 10 0.785398 (focus_point 0 0) (stamina 8000 1 1 130600)) "
            "((p r 9 0) 10.5 -20.25 0.2 -0.1 180 0 (focus_point 0 0) (stamina 8000 1 1 130600)))");
  // The right team sees the score as its own first.
  const FullState r = make_fullstate(sim(), slot_of(Side::Right, 9));
  EXPECT_EQ(r.score_own, 2);
  EXPECT_EQ(r.score_opp, 1);
  EXPECT_EQ(r.players.size(), 2u);
  EXPECT_EQ(r.players[0].side, Side::Left);  // slot order, not the listener first
}

TEST_F(FullStateTest, FlagsAndCards) {
  Player& me = player(0);
  me.tackle_cycles = 3;
  me.state |= KICK;
  me.foul_cycles = 2;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].action, 't');  // tackling wins
  me.tackle_cycles = 0;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].action, 'k');
  me.state &= ~KICK;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].action, 'f');
  me.foul_cycles = 0;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].action, 0);
  me.yellow_cards = 1;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].card, 'y');
  me.red_card = true;
  EXPECT_EQ(make_fullstate(sim(), 0).players[0].card, 'r');
  me.goalie = true;
  EXPECT_NE(format_fullstate(make_fullstate(sim(), 0)).find("((p l 1 g 0) "), std::string::npos);
}

TEST_F(FullStateTest, GoalieCatchModeWhileTheBallIsHeld) {
  world().mode = PlayMode::FreeKick_Right;
  EXPECT_EQ(make_fullstate(sim(), 0).mode, "free_kick_r");
  world().ball_holder = slot_of(Side::Right, 9);
  EXPECT_EQ(make_fullstate(sim(), 0).mode, "goalie_catch_ball_r");
  world().mode = PlayMode::FreeKick_Left;
  EXPECT_EQ(make_fullstate(sim(), 0).mode, "goalie_catch_ball_l");
  world().mode = PlayMode::PlayOn;
  EXPECT_EQ(make_fullstate(sim(), 0).mode, "play_on");
}

}  // namespace
}  // namespace sim
