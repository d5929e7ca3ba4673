// The Perception driver: every enabled player gets referee messages, a sense_body of the new
// cycle, hear and see on its schedule; unconnected slots get nothing; the same seed gives the
// same percepts; and perceiving never changes the physics (its draws come from the players'
// own streams, never the physics stream).
#include <gtest/gtest.h>

#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"
#include "tests/sim/physics_fixture.hpp"

namespace sim {
namespace {

/// Two teams of three with the default noise, kicked off; the same commands every run.
std::unique_ptr<Simulator> small_match(std::uint64_t seed) {
  auto s = std::make_unique<Simulator>(Params{}, seed);
  s->set_team_name(Side::Left, "A");
  s->set_team_name(Side::Right, "B");
  for (Side side : {Side::Left, Side::Right})
    for (int unum = 1; unum <= 3; ++unum) {
      s->connect(side, unum, unum == 1);
      s->execute(slot_of(side, unum), Command::move(-10.0 * unum, 5.0 * unum - 10.0));
    }
  s->kick_off();
  return s;
}

void play_cycle(Simulator& s, int cycle) {
  for (int slot : {0, 1, 2, 11, 12, 13}) {
    s.execute(slot, cycle % 7 == slot % 7 ? Command::turn(40.0) : Command::dash(70.0));
    if ((cycle + slot) % 5 == 0) s.execute(slot, Command::say(std::string("m").append(std::to_string(cycle))));
  }
  s.step();
}

std::vector<std::string> texts(const Perception& p, int slot, int version = 19) {
  std::vector<std::string> out;
  const Percept& q = p.percept(slot);
  for (const Hear& h : q.referee) out.push_back(format_hear(h));
  out.push_back(format_sense_body(q.sense_body, version));
  for (const Hear& h : q.hears) out.push_back(format_hear(h));
  return out;
}

TEST(Perception, EveryEnabledPlayerEveryCycle) {
  auto s = small_match(3);
  Perception perception(3);
  play_cycle(*s, 0);
  perception.sense(*s);
  for (int slot = 0; slot < kNumPlayers; ++slot) {
    const Percept& p = perception.percept(slot);
    if (!s->world().at(slot).enabled) {
      EXPECT_TRUE(p.referee.empty() && p.hears.empty() && !p.see && !p.fullstate) << slot;
      EXPECT_EQ(p.sense_body.time, 0) << slot;
      continue;
    }
    EXPECT_EQ(p.sense_body.time, s->world().time) << slot;
    // The move before the kick-off was this cycle's one body command: the dash or turn was refused.
    EXPECT_EQ(p.sense_body.count.move, 1) << slot;
    EXPECT_EQ(p.sense_body.count.dash + p.sense_body.count.turn, 0) << slot;
    // kick_off() announced the kick-off before the step.
    ASSERT_EQ(p.referee.size(), 1u) << slot;
    EXPECT_EQ(format_hear(p.referee[0]), "(hear 0 referee kick_off_l)");
  }
}

TEST(Perception, SeeFollowsTheSchedule) {
  auto s = small_match(3);
  Perception perception(3);
  int sees = 0;
  for (int cycle = 0; cycle < 6; ++cycle) {
    play_cycle(*s, cycle);
    perception.sense(*s);
    if (perception.percept(0).see) {
      ++sees;
      EXPECT_EQ(perception.percept(0).see->time, s->world().time);
    }
  }
  EXPECT_EQ(sees, 3);  // normal view in synch-see mode: every second cycle
}

TEST(Perception, TheSameSeedGivesTheSamePercepts) {
  auto a = small_match(11);
  auto b = small_match(11);
  Perception pa(99), pb(99);
  int hears = 0;
  for (int cycle = 0; cycle < 60; ++cycle) {
    play_cycle(*a, cycle);
    play_cycle(*b, cycle);
    pa.sense(*a);
    pb.sense(*b);
    for (int slot : {0, 1, 2, 11, 12, 13}) {
      ASSERT_EQ(texts(pa, slot), texts(pb, slot)) << "cycle " << cycle << " slot " << slot;
      hears += static_cast<int>(pa.percept(slot).hears.size());
      EXPECT_EQ(pa.percept(slot).see.has_value(), pb.percept(slot).see.has_value());
    }
  }
  EXPECT_GT(hears, 60);  // says were heard
}

TEST(Perception, PerceivingNeverChangesThePhysics) {
  // Noise on (rcss defaults): any draw from the physics stream would move the players.
  auto sensed = small_match(5);
  auto plain = small_match(5);
  Perception perception(5);
  for (int cycle = 0; cycle < 200; ++cycle) {
    play_cycle(*sensed, cycle);
    play_cycle(*plain, cycle);
    perception.sense(*sensed);
  }
  const World& x = sensed->world();
  const World& y = plain->world();
  EXPECT_EQ(x.ball.pos, y.ball.pos);
  EXPECT_EQ(x.ball.vel, y.ball.vel);
  for (std::size_t i = 0; i < x.players.size(); ++i) {
    EXPECT_EQ(x.players[i].pos, y.players[i].pos) << i;
    EXPECT_EQ(x.players[i].vel, y.players[i].vel) << i;
    EXPECT_EQ(x.players[i].body, y.players[i].body) << i;
    EXPECT_EQ(x.players[i].stamina, y.players[i].stamina) << i;
  }
  EXPECT_EQ(sensed->rng().next(), plain->rng().next());
}

TEST(Perception, StreamsDifferBySeedAndPlayer) {
  // Two teammates' says compete for a listener's one teammate slot: which one is heard is
  // drawn from the listener's stream, so another perception seed gives another sequence.
  auto run = [](std::uint64_t perception_seed) {
    auto s = small_match(2);
    Perception p(perception_seed);
    std::string heard;
    for (int cycle = 0; cycle < 40; ++cycle) {
      s->execute(1, Command::say("two"));
      s->execute(2, Command::say("three"));
      s->step();
      p.sense(*s);
      for (const Hear& h : p.percept(0).hears) heard += h.message.substr(0, 2);
    }
    return heard;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(Perception, FullStateOnlyForTheSideThatHasIt) {
  for (const auto& [left, right] : {std::pair{false, false}, std::pair{true, false}, std::pair{false, true}}) {
    Params params;
    params.server.fullstate_l = left;
    params.server.fullstate_r = right;
    Simulator s(params, 4);
    s.connect(Side::Left, 1);
    s.connect(Side::Right, 1);
    Perception perception(4);
    s.step();
    perception.sense(s);
    EXPECT_EQ(perception.percept(0).fullstate.has_value(), left);
    EXPECT_EQ(perception.percept(11).fullstate.has_value(), right);
    EXPECT_FALSE(perception.percept(1).fullstate.has_value());  // not connected
    if (left) {
      EXPECT_EQ(perception.percept(0).fullstate->time, 0);  // before_kick_off: time stands
      EXPECT_EQ(perception.percept(0).fullstate->mode, "before_kick_off");
      EXPECT_EQ(perception.percept(0).fullstate->players.size(), 2u);
    }
  }
}

class PerceptionHearTest : public testing::PhysicsTest {
 protected:
  PerceptionHearTest() {
    sim().connect(Side::Left, 2);
    sim().connect(Side::Right, 1);
    place(1, {-20.0, 5.0}, 0.0);     // 26.57 degrees from L1 at (-30, 0)
    place(11, {-40.0, 1.0}, 180.0);  // L2 is at 11.31 degrees from R1, -168.69 from its body
  }
};

TEST_F(PerceptionHearTest, RefereeMessagesThenSays) {
  Perception perception(5);
  sim().trainer_change_mode(PlayMode::KickOff_Left);
  sim().execute(1, Command::say("go"));
  sim().step();
  perception.sense(sim());
  // The fixture's play_on and the kick_off_l, both announced at time 0, to every player.
  for (int slot : {0, 1, 11}) {
    const Percept& p = perception.percept(slot);
    ASSERT_EQ(p.referee.size(), 2u) << slot;
    EXPECT_EQ(format_hear(p.referee[0]), "(hear 0 referee play_on)");
    EXPECT_EQ(format_hear(p.referee[1]), "(hear 0 referee kick_off_l)");
    ASSERT_EQ(p.hears.size(), 1u) << slot;
  }
  EXPECT_TRUE(perception.percept(5).referee.empty());  // L6 is not connected
  EXPECT_EQ(format_hear(perception.percept(1).hears[0]), "(hear 1 self \"go\")");
  EXPECT_EQ(format_hear(perception.percept(0).hears[0]), "(hear 1 26 our 2 \"go\")");
  EXPECT_EQ(format_hear(perception.percept(11).hears[0]), "(hear 1 -168 opp \"go\")");
  EXPECT_EQ(player(0).hear_capacity_our, 0);  // used up in the world
  // Announcements are drained and says belong to one cycle: the next cycle has neither.
  sim().step();
  perception.sense(sim());
  EXPECT_TRUE(perception.percept(0).referee.empty());
  EXPECT_TRUE(perception.percept(0).hears.empty());
}

}  // namespace
}  // namespace sim
