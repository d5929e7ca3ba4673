// agents/skills/intercept_table: the predicted cycle against the simulator's (noise off, the
// player running its interception with NavTo each cycle until the ball is kickable or, for
// a goalie, surely catchable), over random situations and all 18 player types; the bound
// that skips cycles against a scan without it; order, age and catch zone.
#include "agents/skills/intercept_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "agents/skills/catch_area.hpp"
#include "agents/skills/nav_to.hpp"
#include "move_skills_fixture.hpp"

namespace {

using namespace move_skills_test;
using agents::skills::InterceptTable;
using agents::skills::Mover;
using agents::skills::TablePlayer;

/// Situations of the accuracy test, spread evenly over the player types.
constexpr int kSituations = 11'520;
/// Cycles past the prediction after which a run counts as failed.
constexpr int kOvertime = 30;

/// The simulator's own answer for a goalie: a catch direction on a 0.25° grid puts the
/// ball into the sure area (rotation as the server does it), independently of catch_area.
bool catchable_by_grid(const sim::Player& g, const sim::PlayerType& t, Vec2 ball, const sim::ServerParams& sp) {
  const double l_min = sp.catchable_area_l - sp.catchable_area_l * (t.catchable_area_l_stretch - 1.0);
  for (double dir = sp.min_catch_angle; dir <= sp.max_catch_angle; dir += 0.25) {
    const Vec2 q = (ball - g.pos).rotated(-(g.body + sim::deg2rad(dir)));
    if (q.x >= 0.0 && q.x <= l_min && std::fabs(q.y) <= 0.5 * sp.catchable_area_w) return true;
  }
  return false;
}

/// A random situation: the player anywhere in the middle of the pitch, moving, partly
/// tired; the ball within 25 m, rolling at up to 3 m/cycle. Goalies in 25% of them.
struct Situation {
  int type = 0;
  bool goalie = false;
  Vec2 pos, vel, ball, ball_vel;
  double body = 0.0, stamina = 8000.0, effort = 1.0;
};

Situation draw_situation(Draw& d, int type, const sim::PlayerType& t) {
  Situation s;
  s.type = type;
  s.goalie = d.chance(0.25);
  s.pos = {d.uniform(-35.0, 35.0), d.uniform(-25.0, 25.0)};
  s.vel = d.polar(0.0, t.player_speed_max * t.player_decay);
  s.body = d.angle();
  s.stamina = d.chance(0.2) ? d.uniform(2300.0, 3000.0) : d.uniform(3000.0, 8000.0);
  s.effort = d.chance(0.7) ? t.effort_max : d.uniform(t.effort_min, t.effort_max);
  s.ball = s.pos + d.polar(0.0, 25.0);
  s.ball_vel = d.polar(0.0, 3.0);
  return s;
}

TEST(SkillsInterceptTable, PredictsTheSimulatedCycle) {
  const sim::Params params = quiet_params();
  Solo field_player(params, false);
  Solo goalie(params, true);
  const sim::ServerParams& sp = field_player.sp();
  const int n_types = static_cast<int>(field_player.types().size());
  ASSERT_EQ(n_types, 18);
  agents::skills::TableOptions options;
  options.out_margin = -1.0;  // the referee is off: follow the ball anywhere
  InterceptTable table;
  Draw draw(20261221);
  double abs_error = 0.0;
  int runs = 0, worst_optimism = -1000, exact = 0, skipped = 0, catches = 0;
  std::vector<int> runs_by_type(static_cast<std::size_t>(n_types), 0);
  for (int i = 0; i < kSituations; ++i) {
    const int type = i % n_types;
    const sim::PlayerType& t = field_player.types()[static_cast<std::size_t>(type)];
    const Situation s = draw_situation(draw, type, t);
    Solo& solo = s.goalie ? goalie : field_player;
    solo.place(type, s.pos, s.body, s.vel);
    solo.player().stamina = s.stamina;
    solo.player().effort = s.effort;
    solo.set_ball(s.ball, s.ball_vel);
    TablePlayer tp;
    tp.mover = solo.mover();
    if (s.goalie) tp.catch_zone = agents::skills::CatchZone{{-200.0, -200.0}, {200.0, 200.0}};
    table.build(solo.ball_state(), {&tp, 1}, sp, options);
    const int predicted = table.of(0).cycles;
    // Keep clear of the goal posts (|x| = 52.5), which the model does not know.
    bool near_posts = false;
    for (Vec2 p : table.ball_path().first(std::min<std::size_t>(table.ball_path().size(), predicted + 1u)))
      near_posts = near_posts || std::fabs(p.x) > 49.0;
    if (!table.of(0).reachable() || near_posts) {
      ++skipped;
      continue;
    }
    const agents::skills::ReachGoal goal = table.of(0).goal;
    int actual = -1;
    bool caught = false;
    for (int cycle = 0; cycle <= predicted + kOvertime; ++cycle) {
      const sim::Player& p = solo.player();
      const double ka = t.kickable_area(sp.ball_size);
      if ((solo.ball().pos - p.pos).r2() <= ka * ka) {
        actual = cycle;
        break;
      }
      if (s.goalie && catchable_by_grid(p, t, solo.ball().pos, sp)) {
        actual = cycle;
        caught = true;
        break;
      }
      // The interception, executed: NavTo toward the predicted point, to be met then.
      const Mover me = solo.mover();
      solo.run(agents::skills::nav_plan_by(me, goal, predicted - cycle, sp, options.policy).command);
    }
    ASSERT_GE(actual, 0) << "situation " << i << ": not reached " << kOvertime << " cycles after the prediction "
                         << predicted;
    ++runs;
    ++runs_by_type[static_cast<std::size_t>(type)];
    catches += caught ? 1 : 0;
    abs_error += std::abs(predicted - actual);
    exact += predicted == actual ? 1 : 0;
    worst_optimism = std::max(worst_optimism, actual - predicted);
    EXPECT_GE(predicted, actual - 1) << "situation " << i;
  }
  const double mae = abs_error / runs;
  std::printf("intercept table: %d runs (%d skipped), %d caught, MAE %.4f cycles, exact %.2f%%, worst optimism %d\n",
              runs, skipped, catches, mae, 100.0 * exact / runs, worst_optimism);
  EXPECT_LE(mae, 0.5);
  EXPECT_LE(worst_optimism, 1);
  EXPECT_GE(runs, 10'000);
  EXPECT_GT(catches, 100);
  for (int n : runs_by_type) EXPECT_GT(n, 500);
}

// The cycles the bound skips are cycles the exact model cannot make: the table equals a
// scan that asks reach_by at every ball cycle, for many players, ages and idle cycles.
TEST(SkillsInterceptTable, TheBoundSkipsOnlyCyclesThatCannotBeMade) {
  Solo solo;
  const sim::ServerParams& sp = solo.sp();
  InterceptTable table;
  Draw draw(77);
  int compared = 0, late = 0;
  for (int i = 0; i < 150; ++i) {
    std::vector<TablePlayer> players(8);
    for (std::size_t k = 0; k < players.size(); ++k) {
      const int type = draw.below(18);
      const sim::PlayerType& t = solo.types()[static_cast<std::size_t>(type)];
      Situation s = draw_situation(draw, type, t);
      TablePlayer& tp = players[k];
      tp.mover.pos = s.pos;
      tp.mover.vel = s.vel;
      tp.mover.body = s.body;
      tp.mover.type = &t;
      tp.mover.stamina = s.stamina;
      tp.mover.effort = s.effort;
      tp.mover.idle_cycles = draw.chance(0.1) ? draw.below(4) : 0;
      tp.age = draw.chance(0.3) ? draw.below(4) : 0;
      tp.teammate = k % 2 == 0;
    }
    const agents::skills::BallState ball{{draw.uniform(-20.0, 20.0), draw.uniform(-15.0, 15.0)}, draw.polar(0.0, 3.0)};
    table.build(ball, players, sp);
    for (std::size_t k = 0; k < players.size(); ++k) {
      const TablePlayer& tp = players[k];
      const double radius = tp.mover.type->kickable_area(sp.ball_size) - agents::skills::kKickBuffer;
      int scan = agents::skills::kUnreachable;
      const auto path = table.ball_path();
      for (std::size_t t = 0; t < path.size(); ++t) {
        if (agents::skills::reach_by(tp.mover, {path[t], radius, false}, static_cast<int>(t) + tp.age, sp).reachable()) {
          scan = static_cast<int>(t);
          break;
        }
      }
      const int cycles = table.of(static_cast<int>(k)).cycles;
      if (scan == agents::skills::kUnreachable) {
        EXPECT_GE(cycles, static_cast<int>(path.size()) - 1);  // after the path, or off the pitch
        ++late;
      } else {
        EXPECT_EQ(cycles, scan) << "case " << i << " player " << k;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 800);
  std::printf("bound check: %d interceptions on the path equal the full scan, %d after it\n", compared, late);
}

TEST(SkillsInterceptTable, OrdersPlayersAndCountsAgeAsTimeSpent) {
  Solo solo;
  const sim::ServerParams& sp = solo.sp();
  const sim::PlayerType* t = &solo.types()[0];
  auto standing = [&](Vec2 pos, bool teammate, bool self, int age) {
    TablePlayer p;
    p.mover.pos = pos;
    p.mover.body = 0.0;
    p.mover.type = t;
    p.teammate = teammate;
    p.self = self;
    p.age = age;
    return p;
  };
  // A ball lying still at the origin; players at rest along +x, facing it from behind... facing +x.
  std::vector<TablePlayer> players{standing({6.0, 0.0}, true, true, 0), standing({3.0, 0.0}, false, false, 0),
                                   standing({9.0, 0.0}, true, false, 0), standing({9.0, 0.0}, true, false, 3)};
  InterceptTable table;
  table.build({{0.0, 0.0}, {0.0, 0.0}}, players, sp);
  const auto ordered = table.ordered();
  ASSERT_EQ(ordered.size(), 4u);
  EXPECT_EQ(ordered[0].player, 1);
  EXPECT_EQ(ordered[1].player, 0);
  EXPECT_EQ(table.fastest_opponent()->player, 1);
  EXPECT_EQ(table.self()->player, 0);
  // The seen-3-cycles-ago copy of player 2 needs 3 cycles less (never below 0).
  const int fresh = table.of(2).cycles;
  EXPECT_GT(fresh, 3);
  EXPECT_EQ(table.of(3).cycles, fresh - 3);
  EXPECT_EQ(table.fastest_teammate()->player, 3);
  for (std::size_t i = 1; i < ordered.size(); ++i) EXPECT_LE(ordered[i - 1].cycles, ordered[i].cycles);
  // The plan to the still ball is the reach model's.
  const double radius = t->kickable_area(sp.ball_size) - agents::skills::kKickBuffer;
  EXPECT_EQ(table.of(0).cycles, agents::skills::reach(players[0].mover, {{0.0, 0.0}, radius, false}, sp).cycles);
}

TEST(SkillsInterceptTable, AGoalieCatchesOnlyInItsZoneAndThePathEndsOffThePitch) {
  Solo solo;
  const sim::ServerParams& sp = solo.sp();
  TablePlayer g;
  g.mover.pos = {-40.0, 0.0};
  g.mover.body = 0.0;
  g.mover.type = &solo.types()[0];
  g.mover.goalie = true;
  // The ball flies past 1.15 m beside the goalie: out of its kickable area (1.035), inside
  // its sure catch area (1.2, the catch turned by 90°), so only the catch gets it at once.
  const agents::skills::BallState ball{{-40.0, 1.15}, {3.0, 0.0}};
  InterceptTable table;
  table.build(ball, {&g, 1}, sp);
  const int kick_only = table.of(0).cycles;
  g.catch_zone = agents::skills::CatchZone{{-52.5, -20.16}, {-36.0, 20.16}};
  table.build(ball, {&g, 1}, sp);
  EXPECT_TRUE(table.of(0).goal.catchable);
  EXPECT_EQ(table.of(0).cycles, 0);
  EXPECT_GT(kick_only, 0);
  g.catch_zone = agents::skills::CatchZone{{-52.5, 10.0}, {-36.0, 20.16}};  // elsewhere
  table.build(ball, {&g, 1}, sp);
  EXPECT_EQ(table.of(0).cycles, kick_only);
  // A fast ball away from a far player leaves the pitch first: unreachable.
  TablePlayer far;
  far.mover.pos = {-40.0, 0.0};
  far.mover.type = &solo.types()[0];
  table.build({{40.0, 0.0}, {3.0, 0.0}}, {&far, 1}, sp);
  EXPECT_FALSE(table.of(0).reachable());
  EXPECT_EQ(table.fastest_teammate(), nullptr);
}

}  // namespace
