// agents/skills/body_physics: one cycle of the model is the simulator's cycle, to the bit,
// for turns, dashes in every direction and power (short stamina included) and coasting.
#include "agents/skills/body_physics.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "move_skills_fixture.hpp"

namespace {

using namespace move_skills_test;
using agents::skills::Mover;

void expect_same(const Mover& model, const sim::Player& p) {
  EXPECT_EQ(model.pos, p.pos);
  EXPECT_EQ(model.vel, p.vel);
  EXPECT_EQ(model.body, p.body);
  EXPECT_EQ(model.stamina, p.stamina);
  EXPECT_EQ(model.effort, p.effort);
  EXPECT_EQ(model.recovery, p.recovery);
  EXPECT_EQ(model.capacity, p.capacity);
}

TEST(SkillsBodyPhysics, OneCycleIsTheSimulatorsToTheBit) {
  Solo solo;
  Draw draw(11);
  int dashes = 0, turns = 0, short_dashes = 0;
  for (int i = 0; i < 3000; ++i) {
    const int type = i % static_cast<int>(solo.types().size());
    // Draws named in turn, in gcc's order (a call's arguments have no fixed order; clang's differs).
    const Vec2 vel = draw.polar(0.0, 1.2);
    const double body = draw.angle();
    const Vec2 pos{draw.uniform(-40.0, 40.0), draw.uniform(-30.0, 30.0)};
    solo.place(type, pos, body, vel);
    sim::Player& p = solo.player();
    p.stamina = draw.chance(0.3) ? draw.uniform(0.0, 40.0) : draw.uniform(1000.0, 8000.0);
    p.effort = draw.uniform(solo.types()[static_cast<std::size_t>(type)].effort_min, 1.0);
    p.recovery = draw.uniform(0.5, 1.0);
    p.capacity = draw.chance(0.1) ? draw.uniform(0.0, 30.0) : 130600.0;
    Mover m = solo.mover();
    const int kind = draw.below(3);
    if (kind == 0) {
      const double moment = draw.uniform(-200.0, 200.0);
      agents::skills::turn(m, moment, solo.sp());
      solo.run(sim::Command::turn(moment));
      ++turns;
    } else if (kind == 1) {
      const double power = draw.uniform(-20.0, 110.0);
      const double dir = draw.chance(0.3) ? 180.0 * draw.below(2) : draw.uniform(-190.0, 190.0);
      if (p.stamina + solo.types()[static_cast<std::size_t>(type)].extra_stamina < std::min(power, 100.0)) ++short_dashes;
      agents::skills::dash(m, power, dir, solo.sp());
      solo.run(sim::Command::dash(power, dir));
      ++dashes;
    } else {
      agents::skills::coast(m, solo.sp());
      solo.sim().step();
    }
    expect_same(m, solo.player());
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(dashes, 900);
  EXPECT_GT(turns, 900);
  EXPECT_GT(short_dashes, 30);  // the unequal leg shares (and their rotation) are covered
}

TEST(SkillsBodyPhysics, DirectionRatesAndSteps) {
  const sim::ServerParams sp;
  EXPECT_DOUBLE_EQ(agents::skills::dash_dir_rate(0.0, sp), 1.0);
  EXPECT_DOUBLE_EQ(agents::skills::dash_dir_rate(90.0, sp), sp.side_dash_rate);
  EXPECT_DOUBLE_EQ(agents::skills::dash_dir_rate(-180.0, sp), sp.back_dash_rate);
  EXPECT_DOUBLE_EQ(agents::skills::dash_dir_rate(135.0, sp), 0.5 * (sp.side_dash_rate + sp.back_dash_rate));
  EXPECT_DOUBLE_EQ(agents::skills::dash_direction(44.6, sp), 45.0);
  EXPECT_DOUBLE_EQ(agents::skills::dash_direction(-200.0, sp), -180.0);
}

TEST(SkillsBodyPhysics, TurnMomentAllowsForInertia) {
  Solo solo;
  solo.place(0, {0.0, 0.0}, 0.0, {0.5, 0.0});
  const Mover m = solo.mover();
  // 20° at speed 0.5 needs 20·(1 + 5·0.5) = 70°; 60° would need 210° and is clamped to 180.
  EXPECT_NEAR(agents::skills::turn_moment(m, sim::deg2rad(20.0), solo.sp()), 70.0, 1e-12);
  EXPECT_DOUBLE_EQ(agents::skills::turn_moment(m, sim::deg2rad(60.0), solo.sp()), 180.0);
}

}  // namespace
