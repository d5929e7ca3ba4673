// The match statistics collector on constructed sequences of world states (exact counts),
// one real kick through the simulator, and a whole short match's invariants.
#include "tools/match/match_stats.hpp"

#include <gtest/gtest.h>

#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/simulator.hpp"
#include "tools/match/match.hpp"

namespace {

using pitch::MatchStatsCollector;
using sim::PlayMode;
using sim::Side;
using sim::Vec2;

constexpr int L(int unum) { return unum - 1; }        // left slot
constexpr int R(int unum) { return 10 + unum; }       // right slot

// 22 players spread out far from the ball, play_on, ball at rest at the centre.
sim::World base_world() {
  sim::World w;
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    sim::Player& p = w.at(s);
    p.side = s < 11 ? Side::Left : Side::Right;
    p.unum = s < 11 ? s + 1 : s - 10;
    p.enabled = true;
    p.goalie = p.unum == 1;
    p.pos = {(p.side == Side::Left ? -20.0 : 20.0), -30.0 + 5.0 * p.unum};
    p.state = sim::STAND;
  }
  w.mode = PlayMode::PlayOn;
  return w;
}

// Feeds states to a collector: each helper changes the world as one step would and observes it.
struct Feed {
  MatchStatsCollector c{sim::ServerParams{}};
  sim::World w = base_world();

  // The end of a step: the per-step state bits clear, as resetState does.
  void clear_bits() {
    for (auto& p : w.players) p.state &= ~(sim::BALL_COLLIDE | sim::BALL_TO_PLAYER | sim::KICK | sim::CATCH);
  }
  void step() { c.observe(w); clear_bits(); }
  void kick(int slot, Vec2 ball_pos, Vec2 ball_vel) {
    ++w.at(slot).count.kick;
    w.at(slot).state |= sim::KICK;
    w.ball.pos = ball_pos;
    w.ball.vel = ball_vel;
    step();
  }
  void collide(int slot) {
    w.at(slot).state |= sim::BALL_COLLIDE;
    step();
  }
  void mode(PlayMode m) {
    w.mode = m;
    step();
  }
  const pitch::TeamStats& left() const { return c.stats().team[0]; }
  const pitch::TeamStats& right() const { return c.stats().team[1]; }
};

TEST(HeadsIntoGoal, FreeRollWithDecayWithinTheMouth) {
  // Reach of vel (2, 0) with decay 0.94: 2 / 0.06 = 33.3 m.
  EXPECT_TRUE(pitch::heads_into_goal({40.0, 0.0}, {2.0, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  // 0.5 / 0.06 = 8.33 m < 12.5 m: stops short.
  EXPECT_FALSE(pitch::heads_into_goal({40.0, 0.0}, {0.5, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  // dx 10 at vel.x 2: 5 vel-lengths; y at the line 0 + 5 * 1.5 = 7.5, exactly the half width.
  EXPECT_TRUE(pitch::heads_into_goal({42.5, 0.0}, {2.0, 1.5}, 0.94, Side::Left, 52.5, 7.5));
  EXPECT_FALSE(pitch::heads_into_goal({42.5, 0.0}, {2.0, 1.5}, 0.94, Side::Left, 52.5, 7.49));
  // Moving away, at rest, already beyond the line.
  EXPECT_FALSE(pitch::heads_into_goal({40.0, 0.0}, {-2.0, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  EXPECT_FALSE(pitch::heads_into_goal({40.0, 0.0}, {0.0, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  EXPECT_FALSE(pitch::heads_into_goal({53.0, 0.0}, {1.0, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  // The right team attacks the goal at x = -52.5.
  EXPECT_TRUE(pitch::heads_into_goal({-40.0, 3.0}, {-2.0, 0.0}, 0.94, Side::Right, 52.5, 7.01));
  EXPECT_FALSE(pitch::heads_into_goal({-40.0, 3.0}, {2.0, 0.0}, 0.94, Side::Right, 52.5, 7.01));
  // Just reaching the line or not: 12.5 m needs vel.x 0.75 (0.75 / 0.06).
  EXPECT_TRUE(pitch::heads_into_goal({40.0, 0.0}, {0.76, 0.0}, 0.94, Side::Left, 52.5, 7.01));
  EXPECT_FALSE(pitch::heads_into_goal({40.0, 0.0}, {0.74, 0.0}, 0.94, Side::Left, 52.5, 7.01));
}

TEST(MatchStats, ShotsAndGoals) {
  Feed f;
  f.step();
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});   // heading in: a shot
  EXPECT_EQ(f.left().shots, 1);
  f.step();
  f.w.score[0] = 1;                         // ... and it goes in: the goal is that shot
  f.mode(PlayMode::AfterGoal_Left);
  EXPECT_EQ(f.left().goals, 1);
  EXPECT_EQ(f.left().shots, 1);
  f.mode(PlayMode::KickOff_Right);
  f.mode(PlayMode::PlayOn);
  f.kick(L(10), {0.0, 0.0}, {0.0, 2.0});   // not towards the goal
  EXPECT_EQ(f.left().shots, 1);
  // A goal with no predicted shot (a deflection) is a shot too.
  f.w.score[0] = 2;
  f.mode(PlayMode::AfterGoal_Left);
  EXPECT_EQ(f.left().goals, 2);
  EXPECT_EQ(f.left().shots, 2);
  f.mode(PlayMode::KickOff_Right);
  f.mode(PlayMode::PlayOn);
  // A shot the right goalie touches, then a goal: the touch ends the shot, the goal is another.
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});
  f.collide(R(1));
  f.w.score[0] = 3;
  f.mode(PlayMode::AfterGoal_Left);
  EXPECT_EQ(f.left().goals, 3);
  EXPECT_EQ(f.left().shots, 4);
  // The right team's shot at x = -52.5, scored in the same step as the kick: one shot.
  f.mode(PlayMode::PlayOn);
  f.w.at(R(9)).count.kick++;
  f.w.ball.pos = {-52.6, 0.0};
  f.w.score[1] = 1;
  f.mode(PlayMode::AfterGoal_Right);
  EXPECT_EQ(f.right().goals, 1);
  EXPECT_EQ(f.right().shots, 1);
  EXPECT_EQ(f.left().shots, 4);
  // A kick while not in play_on after the step (a shoot-out) is not a shot.
  f.mode(PlayMode::PenaltyTaken_Left);
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});
  EXPECT_EQ(f.left().shots, 4);
}

TEST(MatchStats, PassesCompleted) {
  Feed f;
  f.step();
  f.kick(L(5), {0.0, 0.0}, {1.0, 0.0});
  f.step();
  f.collide(L(7));                          // team mate: completed
  EXPECT_EQ(f.left().passes, 1);
  f.kick(L(7), {5.0, 0.0}, {1.0, 0.0});
  f.kick(R(3), {8.0, 0.0}, {-1.0, 0.0});    // intercepted
  EXPECT_EQ(f.left().passes, 1);
  f.collide(R(4));                          // the interceptor's kick reaches a team mate
  EXPECT_EQ(f.right().passes, 1);
  // The kicker's own touches keep the pass pending: one pass, not two.
  f.kick(L(5), {0.0, 0.0}, {1.0, 0.0});
  f.kick(L(5), {1.0, 0.0}, {1.0, 0.0});
  f.collide(L(5));
  f.collide(L(6));
  EXPECT_EQ(f.left().passes, 2);
  // The ball goes out before a team mate touches it: no pass.
  f.kick(L(2), {0.0, 30.0}, {0.0, 2.0});
  f.mode(PlayMode::KickIn_Right);
  f.w.mode = PlayMode::PlayOn;
  f.collide(L(3));
  EXPECT_EQ(f.left().passes, 2);
  // A pass to an offside team mate is called offside, not completed.
  f.kick(L(8), {0.0, 0.0}, {1.0, 0.0});
  f.w.at(L(9)).state |= sim::BALL_COLLIDE;
  f.mode(PlayMode::OffSide_Left);
  EXPECT_EQ(f.left().passes, 2);
  EXPECT_EQ(f.left().offsides, 1);
  // A kick-in taken to a team mate (the mode turns play_on in the kick's step) is a pass.
  f.mode(PlayMode::KickIn_Left);
  f.w.mode = PlayMode::PlayOn;
  f.kick(L(4), {0.0, 34.0}, {0.0, -1.0});
  f.collide(L(6));
  EXPECT_EQ(f.left().passes, 3);
  // Both teams touch in one step: contested, nothing completed.
  f.kick(L(6), {0.0, 30.0}, {1.0, 0.0});
  f.w.at(L(7)).state |= sim::BALL_COLLIDE;
  f.collide(R(7));
  EXPECT_EQ(f.left().passes, 3);
  EXPECT_EQ(f.right().passes, 1);
}

TEST(MatchStats, PassAttempts) {
  Feed f;
  f.step();
  const auto attempts = [&f](int side) { return f.c.pass_attempts()[static_cast<std::size_t>(side)]; };
  f.kick(L(5), {0.0, 0.0}, {1.0, 0.0});
  f.collide(L(7));                          // completed: 1 of 1
  EXPECT_EQ(f.left().passes, 1);
  EXPECT_EQ(attempts(0), 1);
  f.kick(L(7), {5.0, 0.0}, {1.0, 0.0});
  f.collide(R(3));                          // intercepted: 1 of 2
  EXPECT_EQ(attempts(0), 2);
  EXPECT_EQ(f.left().passes, 1);
  // A dribble (kicks by one player) lost to an opponent is one failed attempt.
  f.kick(L(8), {0.0, 0.0}, {1.0, 0.0});
  f.kick(L(8), {1.0, 0.0}, {1.0, 0.0});
  f.kick(L(8), {2.0, 0.0}, {1.0, 0.0});
  f.collide(R(4));
  EXPECT_EQ(attempts(0), 3);
  // The right team's kick goes out before anyone touches it: a failed attempt.
  f.kick(R(4), {0.0, 30.0}, {0.0, 2.0});
  f.mode(PlayMode::KickIn_Left);
  EXPECT_EQ(attempts(1), 1);
  EXPECT_EQ(f.right().passes, 0);
  f.w.mode = PlayMode::PlayOn;
  // Both teams touch in the step after a kick: contested, a failed attempt.
  f.kick(L(2), {0.0, 0.0}, {1.0, 0.0});
  f.w.at(L(3)).state |= sim::BALL_COLLIDE;
  f.collide(R(7));
  EXPECT_EQ(attempts(0), 4);
  EXPECT_EQ(f.left().passes, 1);
  // A shot is no attempt: not when it goes in, nor when the goalie saves it ...
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});
  f.collide(R(1));
  EXPECT_EQ(f.left().shots, 1);
  EXPECT_EQ(attempts(0), 4);
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});
  f.w.score[0] = 1;
  f.mode(PlayMode::AfterGoal_Left);
  EXPECT_EQ(attempts(0), 4);
  // ... but it is one when a team mate receives it (then it is a completed pass too).
  f.mode(PlayMode::PlayOn);
  f.kick(L(9), {40.0, 0.0}, {2.0, 0.0});
  f.collide(L(10));
  EXPECT_EQ(f.left().passes, 2);
  EXPECT_EQ(attempts(0), 5);
  // The end of a half cuts a pending pass off: no attempt.
  f.kick(L(10), {0.0, 0.0}, {0.0, 1.0});
  f.mode(PlayMode::BeforeKickOff);
  EXPECT_EQ(attempts(0), 5);
  EXPECT_EQ(attempts(1), 1);
}

TEST(MatchStats, TacklesAndCatchesAreTouches) {
  Feed f;
  f.step();
  f.kick(L(5), {0.0, 0.0}, {1.0, 0.0});
  // A successful tackle by a team mate completes the pass.
  auto& t = f.w.at(L(6));
  ++t.count.tackle;
  t.state |= sim::TACKLE;
  f.step();
  EXPECT_EQ(f.left().passes, 1);
  // A failed tackle (TACKLE_FAULT) touches nothing: the tackler's pass stays pending.
  auto& failed = f.w.at(R(6));
  ++failed.count.tackle;
  failed.state |= sim::TACKLE | sim::TACKLE_FAULT;
  f.step();
  f.collide(L(8));
  EXPECT_EQ(f.left().passes, 2);
  EXPECT_EQ(f.right().passes, 0);
  // The goalie's catch attempt that reaches the ball (counter rises) is a touch.
  f.kick(L(9), {0.0, 0.0}, {-1.0, 0.0});
  ++f.w.at(L(1)).count.catch_;
  f.step();
  EXPECT_EQ(f.left().passes, 3);
}

TEST(MatchStats, PossessionByLastTouchThenNearest) {
  Feed f;
  // Nobody has touched the ball: the nearest player's team (left 6 at (-20, 0) is 20 m away,
  // right 6 at (20, 0) too: a tie) — move the ball towards the left.
  f.w.ball.pos = {-5.0, 0.0};
  f.step();
  f.step();
  EXPECT_EQ(f.left().possession_cycles, 2);
  // The exact tie counts for nobody.
  f.w.ball.pos = {0.0, 0.0};
  f.step();
  EXPECT_EQ(f.left().possession_cycles, 2);
  EXPECT_EQ(f.right().possession_cycles, 0);
  EXPECT_EQ(f.c.stats().play_on_cycles, 3);
  // The right team touches: theirs while the ball is nearer the left players.
  f.w.ball.pos = {-19.0, 0.0};
  f.collide(R(6));
  f.step();
  f.step();
  EXPECT_EQ(f.right().possession_cycles, 3);
  // Stoppages do not count; after the ball was dead the nearest rule applies again.
  f.mode(PlayMode::FreeKick_Left);
  f.step();
  EXPECT_EQ(f.c.stats().play_on_cycles, 6);
  f.mode(PlayMode::PlayOn);
  EXPECT_EQ(f.left().possession_cycles, 3);
  EXPECT_EQ(f.right().possession_cycles, 3);
  EXPECT_DOUBLE_EQ(f.c.stats().possession_share(0), 0.5);
}

TEST(MatchStats, ModeEntriesAndCards) {
  Feed f;
  f.step();
  f.mode(PlayMode::Foul_Charge_Right);
  f.step();                                  // the same mode again: one foul
  f.mode(PlayMode::FreeKick_Left);           // the free kick after the foul
  f.mode(PlayMode::PlayOn);
  f.mode(PlayMode::OffSide_Left);
  f.mode(PlayMode::FreeKick_Right);
  f.mode(PlayMode::PlayOn);
  f.mode(PlayMode::CornerKick_Left);
  f.mode(PlayMode::PlayOn);
  f.mode(PlayMode::CornerKick_Left);
  f.mode(PlayMode::PlayOn);
  f.w.ball_holder = R(1);                    // the right goalie caught the ball
  f.mode(PlayMode::FreeKick_Right);
  f.w.ball_holder = -1;
  f.mode(PlayMode::PlayOn);
  f.mode(PlayMode::IndFreeKick_Left);
  f.mode(PlayMode::Foul_Charge_Left);
  EXPECT_EQ(f.left().fouls, 1);
  EXPECT_EQ(f.right().fouls, 1);
  EXPECT_EQ(f.left().offsides, 1);
  EXPECT_EQ(f.right().offsides, 0);
  EXPECT_EQ(f.left().corner_kicks, 2);
  EXPECT_EQ(f.right().corner_kicks, 0);
  EXPECT_EQ(f.left().free_kicks, 2);
  EXPECT_EQ(f.right().free_kicks, 1);

  auto& p = f.w.at(L(4));
  p.yellow_cards = 1;
  f.step();
  f.step();
  EXPECT_EQ(f.left().yellow_cards, 1);
  p.red_card = true;                         // the second yellow
  f.step();
  f.w.at(R(2)).red_card = true;
  f.step();
  f.step();
  EXPECT_EQ(f.left().yellow_cards, 1);
  EXPECT_EQ(f.left().red_cards, 1);
  EXPECT_EQ(f.right().red_cards, 1);
  EXPECT_EQ(f.right().yellow_cards, 0);
}

TEST(MatchStats, ARealKickTowardsTheGoalIsAShot) {
  sim::Params p;
  sim::SimulatorOptions o;
  o.referee_enabled = false;
  sim::Simulator s(p, std::vector<sim::PlayerType>{sim::default_player_type(p)}, 3, o);
  s.connect(Side::Left, 9);
  s.connect(Side::Right, 1, true);
  s.trainer_change_mode(PlayMode::PlayOn);
  s.trainer_move_player(sim::slot_of(Side::Left, 9), {35.0, 0.0}, 0.0, Vec2{0.0, 0.0});
  s.trainer_move_player(sim::slot_of(Side::Right, 1), {50.0, 20.0}, 0.0, Vec2{0.0, 0.0});
  s.trainer_move_ball({35.7, 0.0}, {0.0, 0.0});
  MatchStatsCollector c(p.server);
  s.execute(sim::slot_of(Side::Left, 9), sim::Command::kick(100.0, 0.0));
  s.step();
  c(s);
  EXPECT_EQ(c.stats().team[0].shots, 1);
  EXPECT_EQ(c.stats().team[1].shots, 0);
  // The same kick sideways is no shot.
  s.trainer_move_player(sim::slot_of(Side::Left, 9), {35.0, 0.0}, 90.0, Vec2{0.0, 0.0});
  s.trainer_move_ball({35.0, 0.7}, {0.0, 0.0});
  s.execute(sim::slot_of(Side::Left, 9), sim::Command::kick(100.0, 0.0));
  s.step();
  c(s);
  EXPECT_EQ(c.stats().team[0].shots, 1);
  EXPECT_EQ(s.world().at(sim::slot_of(Side::Left, 9)).count.kick, 2);
}

TEST(MatchStats, AWholeShortMatchIsConsistent) {
  pitch::MatchConfig m;
  m.write_log = false;
  m.seed = 11;
  m.overrides = {"server::half_time=20", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  MatchStatsCollector c(pitch::match_params(m).server);
  const pitch::MatchResult r = pitch::run_match(m, [&c](const sim::Simulator& s) { c(s); });
  const pitch::MatchStats& st = c.stats();
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(st.team[static_cast<std::size_t>(t)].goals, r.score[static_cast<std::size_t>(t)]);
    EXPECT_GE(st.team[static_cast<std::size_t>(t)].shots, st.team[static_cast<std::size_t>(t)].goals);
  }
  EXPECT_GT(st.play_on_cycles, 200);
  EXPECT_LE(st.team[0].possession_cycles + st.team[1].possession_cycles, st.play_on_cycles);
  EXPECT_GE(st.team[0].possession_cycles + st.team[1].possession_cycles, st.play_on_cycles - 5);
  EXPECT_GT(st.team[0].passes + st.team[1].passes, 0);
}

}  // namespace
