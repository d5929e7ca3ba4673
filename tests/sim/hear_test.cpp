// hear (spec §8.9): the message forms, the direction relative to the listener's body (truncated),
// audio_cut_dist, the per-listener capacities (one teammate and one opponent message a cycle by
// default), attentionto, the uniform order from the listener's own stream, partial hearing and
// the ear settings, and the referee's announcements.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/hear.hpp"
#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim {
namespace {

constexpr int L1 = 0, L2 = 1, L3 = 2, R1 = 11, R2 = 12;

/// L1 listens at (-30, 0) facing 0; L2, L3, R1, R2 stand around it.
class HearTest : public testing::PhysicsTest {
 protected:
  explicit HearTest(Params params = testing::quiet_params()) : PhysicsTest(params) {
    sim().connect(Side::Left, 2);
    sim().connect(Side::Left, 3);
    sim().connect(Side::Right, 1);
    sim().connect(Side::Right, 2);
    place(L2, {-20.0, 5.0}, 0.0);   // 26.57 degrees from L1
    place(L3, {-31.0, -10.0}, 0.0);  // -95.71 degrees
    place(R1, {-40.0, 1.0}, 180.0);  // 174.29 degrees
    place(R2, {0.0, 20.0}, 180.0);   // 33.69 degrees, 36.06 m
  }

  /// The hear messages of `listener` for the says of the cycle just stepped, as text.
  std::vector<std::string> heard(int listener, const Ear& ear = {}) {
    std::array<Vec2, kNumPlayers> pos{};
    for (int s = 0; s < kNumPlayers; ++s) pos[static_cast<std::size_t>(s)] = world().at(s).pos;
    std::vector<Hear> out;
    make_hears(sim(), listener, pos, ear, rng_, out);
    std::vector<std::string> text;
    for (const Hear& h : out) text.push_back(format_hear(h));
    return text;
  }
  void say(int slot, const std::string& msg) { sim().execute(slot, Command::say(msg)); }

  Rng rng_{42, StreamId::SeeNoiseBase, 0};
};

using Texts = std::vector<std::string>;

TEST_F(HearTest, OwnTeammateAndOpponentForms) {
  say(L1, "mine");
  say(L2, "pass");
  say(R1, "(x)+1");
  sim().step();
  // Own messages first; the teammate at 26.57 degrees is heard at 26 (truncated), the
  // opponent behind at 174, in random order.
  Texts t = heard(L1);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], "(hear 1 self \"mine\")");
  std::sort(t.begin() + 1, t.end());
  EXPECT_EQ(t, (Texts{"(hear 1 self \"mine\")", "(hear 1 174 opp \"(x)+1\")", "(hear 1 26 our 2 \"pass\")"}));
}

TEST_F(HearTest, DirectionIsRelativeToTheBodyNotTheHead) {
  run(L1, Command::turn_neck(60));
  say(L2, "a");
  sim().step();
  EXPECT_EQ(heard(L1), (Texts{"(hear 2 26 our 2 \"a\")"}));
  run(L1, Command::turn(30));  // body 30: 26.57 - 30 = -3.43 -> -3
  say(L2, "b");
  sim().step();
  EXPECT_EQ(heard(L1), (Texts{"(hear 4 -3 our 2 \"b\")"}));
}

TEST_F(HearTest, AudioCutDistance) {
  place(R2, {20.0, 0.0}, 0.0);  // exactly 50 m: heard
  say(R2, "near");
  sim().step();
  EXPECT_EQ(heard(L1), (Texts{"(hear 1 0 opp \"near\")"}));
  place(R2, {20.001, 0.0}, 0.0);  // beyond audio_cut_dist
  say(R2, "far");
  sim().step();
  EXPECT_TRUE(heard(L1).empty());
  // The speaker itself always hears its own message.
  EXPECT_EQ(heard(R2), (Texts{"(hear 2 self \"far\")"}));
}

TEST_F(HearTest, OneTeammateAndOneOpponentPerCycle) {
  say(L2, "two");
  say(L3, "three");
  say(R1, "r1");
  say(R2, "r2");
  sim().step();
  const Texts t = heard(L1);
  ASSERT_EQ(t.size(), 2u) << ::testing::PrintToString(t);
  int ours = 0, opps = 0;
  for (const std::string& m : t) (m.find(" our ") != std::string::npos ? ours : opps)++;
  EXPECT_EQ(ours, 1);
  EXPECT_EQ(opps, 1);
  EXPECT_EQ(player(L1).hear_capacity_our, 0);
  EXPECT_EQ(player(L1).hear_capacity_opp, 0);
  // The step gives the capacity back (hear_inc 1, capped at hear_max 1).
  say(L2, "again");
  sim().step();
  EXPECT_EQ(player(L1).hear_capacity_our, 1);
  EXPECT_EQ(heard(L1), (Texts{"(hear 2 26 our 2 \"again\")"}));
}

TEST_F(HearTest, TheOrderIsUniformFromTheListenersStream) {
  int from_l2 = 0;
  const int cycles = 400;
  for (int i = 0; i < cycles; ++i) {
    say(L2, "a");
    say(L3, "b");
    sim().step();
    const Texts t = heard(L1);
    ASSERT_EQ(t.size(), 1u);
    if (t[0].find(" our 2 ") != std::string::npos) ++from_l2;
  }
  // Binomial(400, 1/2): 200 +- 10 (sd); 150..250 is five standard deviations.
  EXPECT_GT(from_l2, 150);
  EXPECT_LT(from_l2, 250);
  // The physics stream is never touched by hearing.
  say(L2, "a");
  say(L3, "b");
  sim().step();
  Rng expected = sim().rng();
  heard(L1);
  EXPECT_EQ(sim().rng().next(), expected.next());
}

TEST_F(HearTest, AttentionToIsHeardFirst) {
  Command attention;
  attention.type = CommandType::AttentionTo;
  attention.message = "our";
  attention.unum = 3;
  sim().execute(L1, attention);
  for (int i = 0; i < 50; ++i) {
    say(L2, "a");
    say(L3, "b");
    sim().step();
    EXPECT_EQ(heard(L1), (Texts{"(hear " + std::to_string(i + 1) + " -95 our 3 \"b\")"}));
  }
  // Focused on an opponent: the teammate message is not affected.
  attention.message = "opp";
  attention.unum = 2;
  sim().execute(L1, attention);
  say(L2, "a");
  say(R1, "r1");
  say(R2, "r2");
  sim().step();
  const Texts t = heard(L1);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NE(std::find(t.begin(), t.end(), "(hear 51 33 opp \"r2\")"), t.end()) << ::testing::PrintToString(t);
  EXPECT_NE(std::find(t.begin(), t.end(), "(hear 51 26 our 2 \"a\")"), t.end()) << ::testing::PrintToString(t);
}

TEST_F(HearTest, PartialHearingAndTheEar) {
  Command attention;
  attention.type = CommandType::AttentionTo;
  attention.message = "our";
  attention.unum = 2;
  sim().execute(L1, attention);
  say(L2, "a");
  say(L3, "b");
  say(R1, "c");
  say(R2, "d");
  sim().step();
  Ear ear;
  ear.partial = {true, true};
  const Texts t = heard(L1, ear);
  ASSERT_EQ(t.size(), 4u) << ::testing::PrintToString(t);
  EXPECT_EQ(t[0], "(hear 1 26 our 2 \"a\")");
  // The rest in random order: L3 beyond capacity (short form), one opponent full, one short.
  EXPECT_NE(std::find(t.begin(), t.end(), "(hear 1 our 3)"), t.end());
  EXPECT_EQ(std::count(t.begin(), t.end(), "(hear 1 opp)"), 1);

  // Ear off for the right side: no opponent message, and no opponent capacity used.
  player(L1).hear_capacity_opp = 1;
  player(L1).hear_capacity_our = 1;
  Ear left_only;
  left_only.complete = {true, false};
  const Texts l = heard(L1, left_only);
  EXPECT_EQ(l, (Texts{"(hear 1 26 our 2 \"a\")"}));
  EXPECT_EQ(player(L1).hear_capacity_opp, 1);
}

class HearCapacityTest : public HearTest {
 protected:
  static Params two_a_cycle() {
    Params p = testing::quiet_params();
    p.server.hear_max = 2;
    p.server.hear_inc = 2;
    return p;
  }
  HearCapacityTest() : HearTest(two_a_cycle()) {}
};

TEST_F(HearCapacityTest, HearMaxAndDecay) {
  say(L2, "a");
  say(L3, "b");
  sim().step();
  EXPECT_EQ(heard(L1).size(), 2u);
  EXPECT_EQ(player(L1).hear_capacity_our, 0);
}

TEST_F(HearTest, ManyMessagesInOneCycle) {
  // More candidates than the inline buffer holds (64): every one is delivered once, in full or short.
  for (int i = 0; i < 70; ++i) say(L2, std::string("m").append(std::to_string(i)));
  sim().step();
  Ear ear;
  ear.partial = {true, true};
  const Texts t = heard(L1, ear);
  ASSERT_EQ(t.size(), 70u);
  EXPECT_EQ(std::count(t.begin(), t.end(), "(hear 1 our 2)"), 69);
  EXPECT_EQ(t[0].rfind("(hear 1 26 our 2 \"m", 0), 0u) << t[0];
  // Without partial hearing the one full message is all there is.
  player(L1).hear_capacity_our = 1;
  EXPECT_EQ(heard(L1).size(), 1u);
}

// A decay above the capacity: nothing is ever heard in full.
TEST_F(HearTest, DecayAboveMaxHearsNothing) {
  Params p = testing::quiet_params();
  p.server.hear_decay = 2;
  Simulator s(p, std::vector<PlayerType>{default_player_type(p)}, 7, SimulatorOptions{false, true});
  s.connect(Side::Left, 1);
  s.connect(Side::Left, 2);
  s.execute(L2, Command::say("x"));
  s.step();
  std::array<Vec2, kNumPlayers> pos{};
  std::vector<Hear> out;
  make_hears(s, L1, pos, Ear{}, rng_, out);
  EXPECT_TRUE(out.empty());
}

TEST(RefereeHears, OneMessagePerAnnouncementInOrder) {
  std::vector<Hear> out;
  append_referee_hears({{0, "play_on"}, {7, "goal_l_1"}, {7, "kick_off_r"}}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(format_hear(out[0]), "(hear 0 referee play_on)");
  EXPECT_EQ(format_hear(out[1]), "(hear 7 referee goal_l_1)");
  EXPECT_EQ(format_hear(out[2]), "(hear 7 referee kick_off_r)");
}

}  // namespace
}  // namespace sim

namespace sim {
namespace {

TEST(HearRange, MeasuredWhereThePlayersStoodWhenTheSayWasMade) {
  Params params;
  params.server.player_rand = 0.0;
  SimulatorOptions o;
  o.referee_enabled = false;
  Simulator s(params, {default_player_type(params)}, 1, o);
  s.connect(Side::Left, 1);
  s.connect(Side::Left, 2);
  s.trainer_change_mode(PlayMode::PlayOn);
  s.trainer_move_player(0, {0.0, 0.0}, 0.0, Vec2{0.0, 0.0});
  s.trainer_move_player(1, {49.9, 0.0}, 0.0, Vec2{0.9, 0.0});  // within 50 m now, beyond after the step
  s.execute(0, Command::say("hi"));
  s.step();
  ASSERT_GT(s.world().players[1].pos.x, 50.0);
  EXPECT_DOUBLE_EQ(s.say_positions()[1].x, 49.9);
  Perception perception(1);
  perception.sense(s);
  bool heard = false;
  for (const Hear& h : perception.percept(1).hears) heard = heard || h.message == "hi";
  EXPECT_TRUE(heard);
}

}  // namespace
}  // namespace sim
