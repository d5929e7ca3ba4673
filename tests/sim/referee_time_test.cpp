// TimeRef, kickOff and callHalfTime (spec §7.2), the first kick-off's type assignment (§2.4).
// Halves are shortened to 10 cycles (half_time = extra_half_time = 1 s).
#include <algorithm>

#include "referee_fixture.hpp"
#include "sim/perceive.hpp"
#include "sim/text/percept_text.hpp"

namespace referee_test {
namespace {

class RefereeTime : public RefereeFixture {
 protected:
  int l1 = 0, r1 = 0;
  void SetUp() override {
    params.server.half_time = 1;
    params.server.extra_half_time = 1;
    build();
  }
  void build() {
    make();
    l1 = add(Side::Left, 1, -10.0, 0.0);
    r1 = add(Side::Right, 1, 10.0, 5.0, false, 180.0);
    take();
  }
  /// Kick-off, play_on, and steps until the referee stops play (at most n steps).
  void play_half(int n = 10) {
    sim->kick_off();
    mode(PlayMode::PlayOn);
    for (int i = 0; i < n && w().mode == PlayMode::PlayOn; ++i) step();
  }
};

TEST_F(RefereeTime, HalvesAndExtraHalves) {
  EXPECT_EQ(params.server.half_time_cycles(), 10);
  w().wind_vector = {1.0, 2.0};
  play_half();
  EXPECT_EQ(w().time, 10);
  EXPECT_EQ(w().mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(texts(), (std::vector<std::string>{"kick_off_l", "play_on", "half_time", "before_kick_off"}));
  EXPECT_EQ(core().kick_off_side(), Side::Right);
  EXPECT_EQ(w().wind_vector, Vec2(-1.0, -2.0));  // reversed at half time

  // Second half: the right team kicks off; at the end of normal time, level, extra time.
  sim->kick_off();
  mode(PlayMode::PlayOn);
  pl(l1).capacity = 5.0;  // after the kick-off's recoverAll
  while (w().mode == PlayMode::PlayOn) step();
  EXPECT_EQ(w().time, 20);
  EXPECT_EQ(texts(), (std::vector<std::string>{"kick_off_r", "play_on", "time_extended", "before_kick_off"}));
  EXPECT_EQ(pl(l1).capacity, params.server.stamina_capacity);  // reset for extra time only

  // Extra-time kick-offs do not restore stamina.
  pl(l1).stamina = 5000.0;
  sim->kick_off();
  EXPECT_EQ(w().mode, PlayMode::KickOff_Left);
  EXPECT_EQ(pl(l1).stamina, 5000.0);
  mode(PlayMode::PlayOn);
  while (w().mode == PlayMode::PlayOn) step();
  EXPECT_EQ(w().time, 30);
  take();
  play_half();
  EXPECT_EQ(take().front().text, "kick_off_r");
  // At the end of extra time, still level: the shoot-out starts.
  EXPECT_EQ(w().time, 40);
  EXPECT_TRUE(sim::referee::is_penalty_shootout(w().mode));
}

TEST_F(RefereeTime, DecidedMatchEndsWithNormalTime) {
  play_half();
  play_half(9);
  w().score = {1, 0};
  take();
  step();
  EXPECT_EQ(w().time, 20);
  EXPECT_EQ(texts(), (std::vector<std::string>{"time_up", "time_over"}));
  EXPECT_EQ(w().mode, PlayMode::TimeOver);
  step(3);  // nothing moves on in time_over
  EXPECT_EQ(w().time, 20);
  EXPECT_EQ(w().stoppage, 3);
}

TEST_F(RefereeTime, GoldenGoalEndsExtraTimeAtOnce) {
  params.server.golden_goal = true;
  build();
  play_half();
  play_half();
  sim->kick_off();
  mode(PlayMode::PlayOn);
  step(3);
  w().score = {0, 1};
  take();
  step();
  EXPECT_EQ(texts(), (std::vector<std::string>{"time_up", "time_over"}));
  EXPECT_EQ(w().time, 24);
}

TEST_F(RefereeTime, GoldenGoalInExtraTimeIsTimeOverInsteadOfAGoalMode) {
  params.server.golden_goal = true;
  build();
  play_half();
  play_half();
  sim->kick_off();
  mode(PlayMode::PlayOn);
  ball(51.0, 0.0, 1.5, 0.0);
  ref().kick_taken(l1, 1.0);
  take();
  step(2);
  EXPECT_EQ(texts(), (std::vector<std::string>{"goal_l_1", "time_over"}));
  EXPECT_EQ(w().mode, PlayMode::TimeOver);
}

TEST_F(RefereeTime, NoShootoutMeansTimeUpAtTheEnd) {
  params.server.penalty_shoot_outs = false;
  build();
  for (int half = 0; half < 4; ++half) play_half();
  EXPECT_EQ(w().mode, PlayMode::TimeOver);
  EXPECT_EQ(w().time, 40);
  EXPECT_EQ(take().back().text, "time_over");
}

TEST_F(RefereeTime, MissingTeamEndsTheMatchAtNormalTime) {
  params.server.half_time = 1;
  make();
  sim->set_team_name(Side::Right, "");
  l1 = add(Side::Left, 1, -10.0, 0.0);
  play_half();
  play_half();
  EXPECT_EQ(w().mode, PlayMode::TimeOver);
  const auto said = texts();
  EXPECT_NE(std::find(said.begin(), said.end(), "time_up_without_a_team"), said.end());
}

TEST_F(RefereeTime, KickOffOnlyAtAHalfBoundary) {
  sim->kick_off();
  mode(PlayMode::PlayOn);
  step(5);
  take();
  sim->kick_off();
  EXPECT_EQ(w().mode, PlayMode::PlayOn);
  EXPECT_TRUE(take().empty());
}

TEST_F(RefereeTime, KickOffRecoversStaminaInNormalTime) {
  pl(l1).stamina = 100.0;
  pl(r1).effort = 0.7;
  sim->kick_off();
  EXPECT_EQ(pl(l1).stamina, params.server.stamina_max);
  EXPECT_EQ(pl(r1).effort, 1.0);
  EXPECT_EQ(w().ball.pos, Vec2(0.0, 0.0));
}

TEST_F(RefereeTime, HalfTimeSendsIntrudersHome) {
  play_half(9);
  place(l1, 20.0, 0.0);
  step();
  EXPECT_EQ(w().mode, PlayMode::BeforeKickOff);
  EXPECT_LE(pl(l1).pos.x, 0.0);  // a random point of the own half
}

class RefereeTypes : public RefereeFixture {
 protected:
  void SetUp() override {
    params.player.allow_mult_default_type = false;
    make();
  }
};

TEST_F(RefereeTypes, FirstKickOffAssignsDistinctTypesGoalieFirst) {
  for (int u = 1; u <= 11; ++u) add(Side::Left, u, -3.0 * u, 30.0, u == 1);
  add(Side::Right, 1, 10.0, 30.0);
  add(Side::Right, 2, 20.0, 30.0, true);
  add(Side::Right, 3, 30.0, 30.0);
  sim->set_player_type(sim::slot_of(Side::Left, 5), 7);  // a coach's choice is kept
  sim->kick_off();
  const int expected_left[11] = {0, 1, 2, 3, 7, 4, 5, 6, 8, 9, 10};
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(w().player(Side::Left, u).type, expected_left[u - 1]) << u;
  EXPECT_EQ(w().player(Side::Right, 2).type, 0);  // the goalie comes first
  EXPECT_EQ(w().player(Side::Right, 1).type, 1);
  EXPECT_EQ(w().player(Side::Right, 3).type, 2);
  const auto subs = ref().take_substitutions();
  EXPECT_EQ(subs.size(), 9u + 2u);  // every change, none for unchanged players
}

TEST_F(RefereeTypes, NoAssignmentWithMultipleDefaultTypesAllowed) {
  params.player.allow_mult_default_type = true;
  make();
  for (int u = 1; u <= 3; ++u) add(Side::Left, u, -3.0 * u, 30.0, u == 1);
  sim->kick_off();
  for (int u = 1; u <= 3; ++u) EXPECT_EQ(w().player(Side::Left, u).type, 0);
}

TEST_F(RefereeTypes, NoAssignmentAfterTimeZero) {
  params.server.half_time = 1;
  make();
  for (int u = 1; u <= 3; ++u) add(Side::Left, u, -3.0 * u, 30.0, u == 1);
  add(Side::Right, 1, 10.0, 30.0);
  mode(PlayMode::PlayOn);
  step(10);
  sim->kick_off();
  EXPECT_EQ(w().mode, PlayMode::KickOff_Right);
  for (int u = 1; u <= 3; ++u) EXPECT_EQ(w().player(Side::Left, u).type, 0);
}

}  // namespace
}  // namespace referee_test

namespace referee_test {
namespace {
using sim::Perception;
using sim::Percept;
using sim::PlayerTypeChange;

// The first kick-off's substitutions reach the clients once, as rcssserver's
// broadcastSubstitution sends them: teammates learn the type, opponents only the unum, clients
// before v7 nothing.
TEST_F(RefereeTypes, SubstitutionsAreToldOnceTeammatesLearnTheType) {
  add(Side::Left, 1, -3.0, 30.0, true);
  add(Side::Left, 2, -6.0, 30.0);
  add(Side::Left, 3, -9.0, 30.0);
  add(Side::Right, 1, 10.0, 30.0, true);
  sim->connect(Side::Right, 2, false, 6);  // an old client
  Perception perception(1);
  sim->kick_off();
  sim->step();
  perception.sense(*sim);
  const Percept& l1 = perception.percept(sim::slot_of(Side::Left, 1));
  const Percept& r1 = perception.percept(sim::slot_of(Side::Right, 1));
  const Percept& r2 = perception.percept(sim::slot_of(Side::Right, 2));
  // Left 2 and 3 get types 1 and 2 (the goalie keeps 0); Right 2 gets 1.
  const std::vector<PlayerTypeChange> to_left{{2, 1}, {3, 2}, {2, -1}};
  const std::vector<PlayerTypeChange> to_right{{2, -1}, {3, -1}, {2, 1}};
  EXPECT_EQ(l1.player_types, to_left);
  EXPECT_EQ(r1.player_types, to_right);
  EXPECT_TRUE(r2.player_types.empty());
  EXPECT_EQ(sim::format_player_type_change(l1.player_types[0]), "(change_player_type 2 1)");
  EXPECT_EQ(sim::format_player_type_change(r1.player_types[0]), "(change_player_type 2)");
  sim->step();
  perception.sense(*sim);
  EXPECT_TRUE(perception.percept(sim::slot_of(Side::Left, 1)).player_types.empty());  // told once
}

}  // namespace
}  // namespace referee_test
