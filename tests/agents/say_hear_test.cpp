// Say and hear through the simulator's own hear model (sim/hear.cpp): a teammate who sees
// the ball tells it, and a player who cannot see it then believes it where it is; out of
// audio_cut_dist nothing arrives; messages the codec did not write, or that come from where
// the sender could not be, are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "agents/world_model/say_codec.hpp"
#include "agents/world_model/say_policy.hpp"
#include "agents/world_model/world_model.hpp"
#include "chaser_fixture.hpp"

namespace {

using namespace chaser_test;
namespace wm = agents::world_model;

class SayHearTest : public ChaserFixture {
 protected:
  void SetUp() override { params = quiet_params(false); }

  // Speaker left 9 near a rolling ball; listener left 6 facing away from it, `listener_x` along x.
  void stage(double listener_x) {
    make(PlayMode::PlayOn);
    place(speaker, {10.0, 0.0}, 0.0);
    place(listener, {listener_x, 0.0}, 180.0);
    ball({14.0, 2.0}, {0.6, 0.1});
  }
  // The listener's input with its hears taken out: what it would believe without them.
  agents::AgentInput deaf_input(sim::Percept& copy) {
    agents::AgentInput in = input(listener);
    copy = *in.percept;
    copy.hears.clear();
    in.percept = &copy;
    return in;
  }

  // Plays `cycles` cycles: both update; the speaker says say_this_cycle's message.
  void play(int cycles, wm::WorldModel& talk, wm::WorldModel& hear, wm::WorldModel& deaf) {
    for (int c = 0; c < cycles; ++c) {
      talk.update(input(speaker));
      hear.update(input(listener));
      heard += hear.heard_messages();
      sim::Percept copy;
      deaf.update(deaf_input(copy));
      if (const auto m = wm::say_this_cycle(talk)) {
        sim->execute(speaker, {sim::Command::say(*m)});
        ++said;
      }
      sim->step();
      changed();
    }
    hear.update(input(listener));
    heard += hear.heard_messages();
    sim::Percept copy;
    deaf.update(deaf_input(copy));
  }

  const int speaker = slot(Side::Left, 9);
  const int listener = slot(Side::Left, 6);
  int said = 0, heard = 0;
};

TEST_F(SayHearTest, AHeardBallIsBelievedWhereItIsAndTheSenderToo) {
  stage(-10.0);
  wm::WorldModel talk(Side::Left, 9), hear(Side::Left, 6), deaf(Side::Left, 6);
  play(6, talk, hear, deaf);
  ASSERT_GE(said, 2);
  EXPECT_EQ(heard, said);  // one teammate message a cycle fits the hear capacity
  EXPECT_EQ(hear.refused_messages(), 0);
  // The listener never saw the ball: the deaf copy does not know it.
  EXPECT_FALSE(deaf.ball().known);
  ASSERT_TRUE(hear.ball().known);
  EXPECT_TRUE(hear.ball().heard);
  EXPECT_EQ(hear.ball().seen_age, wm::kNeverSeen);
  EXPECT_LE(hear.ball().pos_age, 2);
  // The speaker saw it 4.5 m away; the message adds its quantization and one step.
  EXPECT_LT((hear.ball().pos - w().ball.pos).r(), 0.6);
  EXPECT_LT((hear.ball().vel - w().ball.vel).r(), 0.15);
  EXPECT_LT(hear.ball().pos_sigma(), 0.5);
  // And the speaker itself, behind the listener's back: within the message's metre.
  const wm::PlayerBelief& mate = hear.player(true, 9);
  ASSERT_TRUE(mate.seen);
  EXPECT_LT((mate.pos - pl(speaker).pos).r(), 1.5);
  EXPECT_FALSE(deaf.player(true, 9).seen);
}

TEST_F(SayHearTest, BeyondTheAudioCutDistanceNothingArrives) {
  stage(10.0 - params.server.audio_cut_dist - 5.0);
  wm::WorldModel talk(Side::Left, 9), hear(Side::Left, 6), deaf(Side::Left, 6);
  play(6, talk, hear, deaf);
  ASSERT_GE(said, 2);
  EXPECT_EQ(heard, 0);
  EXPECT_FALSE(hear.ball().known);
}

TEST_F(SayHearTest, AnOwnSeeOfTheBallIsNotReplacedByAVaguerMessage) {
  // The listener sees the ball itself from 2 m: its own belief is better than the speaker's.
  make(PlayMode::PlayOn);
  place(speaker, {-2.0, 0.0}, 0.0);
  place(listener, {12.0, 2.0}, 180.0);
  ball({14.0, 2.0});
  wm::WorldModel talk(Side::Left, 9), hear(Side::Left, 6), deaf(Side::Left, 6);
  play(12, talk, hear, deaf);  // the speaker's turn comes at least once in 11 cycles
  ASSERT_GE(heard, 1);
  ASSERT_TRUE(hear.ball().known);
  EXPECT_FALSE(hear.ball().heard);
  EXPECT_EQ(hear.ball().seen_age, deaf.ball().seen_age);
  EXPECT_LT((hear.ball().pos - w().ball.pos).r(), 0.15);
  EXPECT_LT(hear.ball().pos_sigma(), 0.15);
}

TEST_F(SayHearTest, ForeignAndImplausibleMessagesAreRefused) {
  make(PlayMode::PlayOn);
  place(listener, {0.0, 0.0}, 0.0);
  ball({30.0, 30.0});
  wm::WorldModel model(Side::Left, 6);
  model.update(input(listener));
  changed();
  model.update(input(listener));
  ASSERT_TRUE(model.self().located);
  const wm::BallBelief before = model.ball();

  sim::Percept p = *input(listener).percept;
  p.see.reset();
  p.sense_body.time += 1;
  sim::Hear h;
  h.source = sim::Hear::Source::Teammate;
  h.unum = 9;
  h.dir = 0;
  for (const char* text : {"hello12345", "(ball 3 4)", "", "AAAAAAAAAAAAAAAAAAAAAAAA"}) {
    h.message = text;
    p.hears.push_back(h);
  }
  // A well-formed message whose sender is 20 m to the left (dir -90) heard from straight ahead.
  wm::SayMessage m;
  m.sender = {0.0, -20.0};
  m.has_ball = true;
  m.ball_pos = {5.0, 5.0};
  m.ball_pos_sigma = 0.1;
  h.message = wm::encode_say(m);
  p.hears.push_back(h);
  // An opponent's message and a partial one are not even read.
  h.source = sim::Hear::Source::Opponent;
  p.hears.push_back(h);
  h.source = sim::Hear::Source::Teammate;
  h.partial = true;
  p.hears.push_back(h);

  agents::AgentInput in = input(listener);
  in.percept = &p;
  model.update(in);
  EXPECT_EQ(model.heard_messages(), 0);
  EXPECT_EQ(model.refused_messages(), 5);
  EXPECT_FALSE(model.ball().heard);
  EXPECT_NEAR((model.ball().pos - before.pos).r(), (before.vel).r(), 1e-9);  // only its own prediction

  // The same message heard from where its sender is: taken.
  p.hears.clear();
  h.partial = false;
  h.dir = -90;
  p.hears.push_back(h);
  p.sense_body.time += 1;
  model.update(in);
  EXPECT_EQ(model.heard_messages(), 1);
  EXPECT_TRUE(model.ball().heard);
  EXPECT_LT((model.ball().pos - Vec2(5.0, 5.0)).r(), 0.2);
}

}  // namespace
