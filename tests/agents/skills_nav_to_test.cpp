// agents/skills/nav_to and reach: NavTo, sent every cycle in the noise-free simulator,
// arrives in the number of cycles the reach model predicted (forward, backward and
// omni-direction plans, several player types); the stamina cap holds; the reach model's
// choices in clear cases.
#include "agents/skills/nav_to.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agents/skills/stamina_budget.hpp"
#include "move_skills_fixture.hpp"

namespace {

using namespace move_skills_test;
using agents::skills::Approach;
using agents::skills::Mover;
using agents::skills::ReachGoal;

/// Which way a plan moves, from its first command.
enum class Kind { Turn, TurnBack, Forward, Backward, Omni };

Kind kind_of(const agents::skills::NavPlan& plan) {
  if (plan.reach.approach == Approach::Turn) return Kind::Turn;
  if (plan.reach.approach == Approach::TurnBack) return Kind::TurnBack;
  const double dir = std::fabs(plan.command.left.dir);
  return dir == 0.0 ? Kind::Forward : dir == 180.0 ? Kind::Backward : Kind::Omni;
}

TEST(SkillsNavTo, ArrivesInThePredictedCycles) {
  Solo solo;
  const sim::ServerParams& sp = solo.sp();
  Draw draw(4242);
  int counts[5] = {0, 0, 0, 0, 0};
  int exact = 0, runs = 0;
  for (int i = 0; i < 3000; ++i) {
    const int type = (i * 5) % 18;  // types 0, 5, 10, 15, 2, ...
    const sim::PlayerType& t = solo.types()[static_cast<std::size_t>(type)];
    // Draws named in turn, in the order gcc made them: a call's arguments have no fixed order
    // (clang draws the first first), and both compilers must test the same situations.
    const Vec2 vel = draw.polar(0.0, t.player_speed_max * t.player_decay);
    const double body = draw.angle();
    const Vec2 pos{draw.uniform(-30.0, 30.0), draw.uniform(-20.0, 20.0)};
    solo.place(type, pos, body, vel);
    solo.player().stamina = draw.uniform(2500.0, 8000.0);
    // Near points (where back and sideways dashes pay) as often as far ones.
    const double reach_dist = draw.chance(0.5) ? draw.uniform(0.5, 4.0) : draw.uniform(4.0, 30.0);
    const Vec2 point = solo.player().pos + draw.polar(reach_dist, reach_dist);
    const double precision = draw.uniform(0.2, 1.5);
    const double power = draw.chance(0.7) ? 100.0 : draw.uniform(40.0, 100.0);
    agents::skills::DashPolicy policy;
    policy.power = power;
    const ReachGoal goal{point, precision, false};
    const agents::skills::NavPlan first = agents::skills::nav_plan(solo.mover(), goal, sp, policy);
    if (first.reach.cycles == 0) continue;
    ASSERT_TRUE(first.reach.reachable());
    ++counts[static_cast<int>(kind_of(first))];
    int actual = -1;
    for (int cycle = 0; cycle <= first.reach.cycles; ++cycle) {
      if ((solo.player().pos - point).r() <= precision) {
        actual = cycle;
        break;
      }
      solo.run(agents::skills::nav_to(solo.mover(), point, precision, power, sp));
    }
    ASSERT_GE(actual, 1) << "situation " << i << ": not there after the predicted " << first.reach.cycles;
    ++runs;
    exact += actual == first.reach.cycles ? 1 : 0;
  }
  std::printf("nav_to: %d runs, %.2f%% in exactly the predicted cycles (turn %d, turn back %d, forward %d, "
              "backward %d, omni %d)\n",
              runs, 100.0 * exact / runs, counts[0], counts[1], counts[2], counts[3], counts[4]);
  EXPECT_GE(exact, runs * 99 / 100);
  for (Kind k : {Kind::Turn, Kind::Forward, Kind::Backward, Kind::Omni}) EXPECT_GT(counts[static_cast<int>(k)], 30);
}

TEST(SkillsNavTo, StaminaStaysAboveTheFloor) {
  for (const bool negative_power : {false, true}) {
    sim::Params params = quiet_params();
    if (negative_power) params.server.min_dash_power = -100.0;  // a dash may cost double
    Solo solo(params);
    const sim::ServerParams& sp = solo.sp();
    const double floor = agents::skills::stamina_floor(sp);
    Draw draw(99);
    double lowest = 1e9;
    for (int i = 0; i < 60; ++i) {
      const int type = i % 18;
      solo.place(type, {0.0, 0.0}, draw.angle(), {0.0, 0.0});
      sim::Player& p = solo.player();
      p.stamina = floor + draw.uniform(1.0, 400.0);
      Vec2 target = draw.polar(2.0, 30.0);
      for (int cycle = 0; cycle < 80; ++cycle) {
        const Mover me = solo.mover();
        // Points all around (some behind: backward dashes), a new one once there; or a
        // negative-power dash.
        if ((me.pos - target).r() <= 0.5) target = me.pos + draw.polar(2.0, 30.0);
        sim::Command c = agents::skills::nav_to(me, target, 0.5, 100.0, sp);
        if (negative_power && cycle % 2 == 1)
          c = sim::Command::dash(agents::skills::stamina_capped_power(me, -100.0, sp), 0.0);
        const double before = p.stamina;
        const double recovery = p.recovery;
        solo.run(c);
        // What the dash left: the stamina after the step less what the step gave back
        // (the capacity is ample and the stamina far below its maximum).
        const double gain = recovery * solo.types()[static_cast<std::size_t>(type)].stamina_inc_max;
        const double in_step = p.stamina - gain;
        if (c.type == sim::CommandType::Dash) lowest = std::min(lowest, in_step);
        EXPECT_GE(in_step, floor - 1e-9) << "type " << type << " cycle " << cycle << " from " << before;
        EXPECT_EQ(p.recovery, 1.0);
      }
    }
    // The cap binds: the dashes go right down to the floor.
    EXPECT_LT(lowest, floor + 1.0);
  }
}

TEST(SkillsReach, ChoosesTheFasterWay) {
  Solo solo;
  const sim::ServerParams& sp = solo.sp();
  solo.place(0, {0.0, 0.0}, 0.0, {0.0, 0.0});
  const Mover me = solo.mover();
  // Within the radius: nothing to do.
  EXPECT_EQ(agents::skills::reach(me, {{0.5, 0.0}, 1.0, false}, sp).cycles, 0);
  // 2 m straight behind: dashing backwards beats turning round.
  const auto behind = agents::skills::reach(me, {{-2.0, 0.0}, 0.5, false}, sp);
  EXPECT_EQ(behind.approach, Approach::Dash);
  EXPECT_EQ(behind.first->left.dir, 180.0);
  // 0.9 m to the side: a sideways dash (0.24 + 0.336 m) ties with a turn and a dash.
  const auto side = agents::skills::reach(me, {{0.0, 0.9}, 0.5, false}, sp);
  EXPECT_EQ(side.approach, Approach::Dash);
  EXPECT_EQ(side.first->left.dir, 90.0);
  // 20 m behind: a turn first (at rest one turn faces it).
  const auto far_behind = agents::skills::reach(me, {{-20.0, 0.0}, 0.5, false}, sp);
  EXPECT_EQ(far_behind.approach, Approach::Turn);
  EXPECT_EQ(far_behind.turns, 1);
  // Straight ahead, 10 m: the count of full dashes from rest (0.6, 0.84, 0.936, .. → 1.0 m/cycle).
  const auto ahead = agents::skills::reach(me, {{10.5, 0.0}, 0.5, false}, sp);
  Mover m = me;
  int dashes = 0;
  while (m.pos.x < 10.0) {
    m.vel += Vec2{0.6, 0.0};
    m.pos += m.vel;
    m.vel *= 0.4;
    ++dashes;
  }
  EXPECT_EQ(ahead.cycles, dashes);
  // Idle cycles come first; a limit makes it unreachable.
  Mover idle = me;
  idle.idle_cycles = 3;
  EXPECT_EQ(agents::skills::reach(idle, {{10.5, 0.0}, 0.5, false}, sp).cycles, dashes + 3);
  EXPECT_FALSE(agents::skills::reach(me, {{10.5, 0.0}, 0.5, false}, sp, {}, dashes - 1).reachable());
}

}  // namespace
