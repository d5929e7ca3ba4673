// The see message (spec §8.2–§8.7, §1.3): landmarks, schedule, view cone, distances, change
// terms, names, flags, lines, low quality, protocol versions, the Gaussian model. Exact values
// where the model is deterministic (computed by hand or with the spec's formulas).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/landmarks.hpp"
#include "sim/perceive.hpp"
#include "sim/see.hpp"
#include "sim/text/see_text.hpp"
#include "sim/simulator.hpp"

namespace {

using sim::deg2rad;
using sim::See;
using sim::SeenKind;
using sim::SeenObject;
using sim::Side;
using sim::Vec2;
using sim::ViewWidth;

// --- landmarks ---------------------------------------------------------------------------

TEST(Landmarks, FiftyFiveInSeeOrderWithPositionsAndVersions) {
  const auto& l = sim::landmarks();
  ASSERT_EQ(l.size(), 55u);
  EXPECT_EQ(l[0].short_name, "f c");
  EXPECT_EQ(l[0].long_name, "flag c");
  EXPECT_EQ(l[7].short_name, "f g r b");
  EXPECT_EQ(l[7].pos, Vec2(52.5, 7.01));  // Q10: +-7.01, not goal_width/2
  EXPECT_EQ(l[8].short_name, "g r");
  EXPECT_EQ(l[8].long_name, "goal r");
  EXPECT_TRUE(l[8].goal);
  EXPECT_TRUE(l[11].goal);
  EXPECT_EQ(l[11].short_name, "g l");
  EXPECT_EQ(l[15].short_name, "f p r t");
  EXPECT_EQ(l[15].pos, Vec2(36.0, -20.16));
  EXPECT_EQ(l[19].short_name, "f t 0");
  EXPECT_EQ(l[19].pos, Vec2(0.0, -39.0));
  EXPECT_EQ(l[24].short_name, "f t r 50");
  EXPECT_EQ(l[29].short_name, "f t l 50");
  EXPECT_EQ(l[29].pos, Vec2(-50.0, -39.0));
  EXPECT_EQ(l[41].short_name, "f r 0");
  EXPECT_EQ(l[41].pos, Vec2(57.5, 0.0));
  EXPECT_EQ(l[54].short_name, "f l b 30");
  EXPECT_EQ(l[54].long_name, "flag l b 30");
  EXPECT_EQ(l[54].pos, Vec2(-57.5, 30.0));
  int goals = 0, v4 = 0;
  for (int i = 0; i < 55; ++i) {
    goals += l[static_cast<std::size_t>(i)].goal ? 1 : 0;
    EXPECT_EQ(l[static_cast<std::size_t>(i)].min_version, i < 19 ? 3 : 4) << i;
    v4 += l[static_cast<std::size_t>(i)].min_version == 4 ? 1 : 0;
  }
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(v4, 36);
}

TEST(Landmarks, LookupByShortOrLongName) {
  EXPECT_EQ(sim::landmark_index("f c t"), 1);
  EXPECT_EQ(sim::landmark_index("flag c t"), 1);
  EXPECT_EQ(sim::landmark_index("goal l"), 11);
  EXPECT_EQ(sim::landmark_index("f b l 40"), 39);
  EXPECT_EQ(sim::landmark_index("f x"), -1);
  EXPECT_EQ(sim::field_line_index("l b"), 3);
  EXPECT_EQ(sim::field_line_index("line l"), 0);
  EXPECT_EQ(sim::field_line_index("l z"), -1);
  EXPECT_TRUE(sim::field_lines()[0].vertical);
  EXPECT_FALSE(sim::field_lines()[2].vertical);
  EXPECT_EQ(sim::field_lines()[2].coord, -34.0);
}

// --- a small stadium -----------------------------------------------------------------------

class SeeTest : public ::testing::Test {
 protected:
  SeeTest() { reset(); }

  void reset(sim::Params params = {}) {
    s_ = std::make_unique<sim::Simulator>(params, std::vector<sim::PlayerType>{sim::default_player_type(params)}, 7);
    s_->set_team_name(Side::Left, "Left");
    s_->set_team_name(Side::Right, "Right");
  }

  /// Connects a player and puts it at `pos`, body/neck in degrees.
  sim::Player& put(Side side, int unum, Vec2 pos, double body = 0.0, double neck = 0.0, int version = 19) {
    s_->connect(side, unum, false, version);
    sim::Player& p = s_->world().player(side, unum);
    p.pos = pos;
    p.body = p.body_pending = deg2rad(body);
    p.neck = p.neck_pending = deg2rad(neck);
    return p;
  }

  See see(Side side = Side::Left, int unum = 1) {
    See out;
    sim::build_see(*s_, sim::slot_of(side, unum), rng_, out);
    return out;
  }

  std::string text(Side side = Side::Left, int unum = 1) {
    return sim::format_see(see(side, unum), sim::see_text_style(*s_, sim::slot_of(side, unum)));
  }

  /// The text of the entry whose name starts with `name` (e.g. "(f c t)"), or "" if absent.
  std::string entry(const std::string& name, Side side = Side::Left, int unum = 1) {
    const See v = see(side, unum);
    const auto style = sim::see_text_style(*s_, sim::slot_of(side, unum));
    for (const SeenObject& e : v.objects) {
      const std::string t = sim::format_see_object(e, style);
      if (t.rfind("(" + name, 0) == 0) return t;
    }
    return "";
  }

  std::unique_ptr<sim::Simulator> s_;
  sim::Rng rng_{11, sim::StreamId::SeeNoiseBase};
};

// --- schedule ------------------------------------------------------------------------------

TEST_F(SeeTest, SynchSeeIntervalsAreOneTwoThreeCycles) {
  sim::Player& p = put(Side::Left, 1, {0, 0});
  ASSERT_TRUE(p.synch_see);
  const ViewWidth widths[] = {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide};
  for (int w = 0; w < 3; ++w) {
    p.view_width = widths[w];
    p.see_counter = 0;
    EXPECT_EQ(sim::see_interval(p), w + 1);
    std::string pattern;
    for (int k = 0; k < 6; ++k) pattern += sim::see_try(p) ? 'S' : '.';
    EXPECT_EQ(pattern, w == 0 ? "SSSSSS" : w == 1 ? ".S.S.S" : "..S..S");
  }
}

TEST_F(SeeTest, TheCounterRestartsOnlyWhenASeeIsSentAndUsesTheWidthInForce) {
  sim::Player& p = put(Side::Left, 1, {0, 0});
  p.view_width = ViewWidth::Wide;
  EXPECT_FALSE(sim::see_try(p));
  EXPECT_FALSE(sim::see_try(p));
  EXPECT_EQ(p.see_counter, 2);
  p.view_width = ViewWidth::Narrow;  // counter 3 >= 1: due at once
  EXPECT_TRUE(sim::see_try(p));
  EXPECT_EQ(p.see_counter, 0);
  p.view_width = ViewWidth::Normal;
  EXPECT_FALSE(sim::see_try(p));
  EXPECT_EQ(p.see_counter, 1);
}

TEST_F(SeeTest, ClassicIntervalsAreTwoFourEightTriesHalvedForLowQuality) {
  sim::Player& p = put(Side::Left, 1, {0, 0}, 0, 0, 17);
  ASSERT_FALSE(p.synch_see);
  const ViewWidth widths[] = {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide};
  const int high[] = {2, 4, 8}, low[] = {1, 2, 4};
  for (int w = 0; w < 3; ++w) {
    p.view_width = widths[w];
    p.view_high = true;
    EXPECT_EQ(sim::see_interval(p), high[w]);
    p.view_high = false;
    EXPECT_EQ(sim::see_interval(p), low[w]);
  }
}

TEST_F(SeeTest, ClassicTriesFollowThe37msGrid) {
  int after_step = 0, after_commands = 0;
  for (int phase = 0; phase < 3; ++phase) {
    after_step += sim::classic_see_tries(phase).after_step;
    after_commands += sim::classic_see_tries(phase).after_commands;
  }
  EXPECT_EQ(after_step + after_commands, 8);  // 300 ms / 37.5 ms
  EXPECT_EQ(sim::classic_see_tries(2).after_step, 1);
  EXPECT_EQ(sim::classic_see_tries(5).after_step, 1);
  // Sees per 3 cycles (README, checked against the v17 trace): narrow/high 4, normal/high 2,
  // wide/high 1, narrow/low 8, normal/low 4, wide/low 2.
  sim::Player& p = put(Side::Left, 1, {0, 0}, 0, 0, 17);
  const ViewWidth widths[] = {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide};
  const int per3_high[] = {4, 2, 1}, per3_low[] = {8, 4, 2};
  for (int q = 0; q < 2; ++q) {
    for (int w = 0; w < 3; ++w) {
      p.view_width = widths[w];
      p.view_high = q == 0;
      p.see_counter = 0;
      int sees = 0;
      for (int cycle = 0; cycle < 300; ++cycle) {
        const auto tries = sim::classic_see_tries(cycle);
        for (int k = 0; k < tries.after_step + tries.after_commands; ++k) sees += sim::see_try(p) ? 1 : 0;
      }
      EXPECT_EQ(sees, (q == 0 ? per3_high[w] : per3_low[w]) * 100) << q << " " << w;
    }
  }
}

TEST_F(SeeTest, MakeSeeRunsTheScheduleAndSkipsDisabledPlayers) {
  sim::Player& p = put(Side::Left, 1, {0, 0});
  p.see_counter = 0;  // normal view: every second cycle
  EXPECT_FALSE(sim::make_see(*s_, 0, rng_).has_value());
  const auto second = sim::make_see(*s_, 0, rng_);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->time, 0);
  EXPECT_FALSE(second->objects.empty());
  EXPECT_FALSE(sim::make_see(*s_, 5, rng_).has_value());  // slot 5 is not connected
  See reused;
  EXPECT_FALSE(sim::make_classic_see_after_commands(*s_, 0, rng_, reused));  // synch-see player
  // make_see_into reuses the storage of its See.
  EXPECT_FALSE(sim::make_see_into(*s_, 0, rng_, reused));
  EXPECT_TRUE(sim::make_see_into(*s_, 0, rng_, reused));
  const auto* data = reused.objects.data();
  sim::make_see_into(*s_, 0, rng_, reused);
  EXPECT_TRUE(sim::make_see_into(*s_, 0, rng_, reused));
  EXPECT_EQ(reused.objects.data(), data);
}

TEST_F(SeeTest, ClassicMakeSeeMakesTheTriesOfEachPartOfTheCycle) {
  sim::Player& p = put(Side::Left, 1, {0, 0}, 0, 0, 17);
  p.view_width = ViewWidth::Narrow;
  p.view_high = false;  // interval 1: every try is due
  See out;
  s_->world().time = 2;  // phase 2: one try after the step, one after the commands
  p.see_counter = 0;
  EXPECT_TRUE(sim::make_see_into(*s_, 0, rng_, out));
  EXPECT_TRUE(sim::make_classic_see_after_commands(*s_, 0, rng_, out));
  p.view_width = ViewWidth::Wide;
  p.view_high = true;  // interval 8
  p.see_counter = 5;
  s_->world().time = 3;  // phase 0: two tries after the step
  EXPECT_FALSE(sim::make_see_into(*s_, 0, rng_, out));
  EXPECT_EQ(p.see_counter, 7);
  EXPECT_TRUE(sim::make_classic_see_after_commands(*s_, 0, rng_, out));
  EXPECT_EQ(p.see_counter, 0);
  // In a stoppage mode time stands still; the steps still advance the grid.
  s_->world().time = 3;
  s_->world().stoppage = 2;
  EXPECT_EQ(sim::classic_see_phase(s_->world()), 2);
}

// --- distances --------------------------------------------------------------------------

TEST(SeeDistance, QuantizationModel) {
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(std::sqrt(18.0), std::sqrt(18.0), 0.01), 4.3);
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(10.0, 10.0, 0.1), 10.0);
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(36.0, 36.0, 0.01), 35.9);
  // A focus point 10 m ahead: f = 26 for an object at 36 m.
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(36.0, 26.0, 0.01), 36.0);
  EXPECT_EQ(sim::quantized_see_distance(0.0, 0.0, 0.01), 0.0);
}

TEST(SeeDistance, LogScaleRintTiesToEven) {
  const double d = 20.0;
  const double x = std::log(d + sim::kEps);
  const double q25 = x / 2.5, q35 = x / 3.5;
  ASSERT_EQ(x / q25, 2.5);
  ASSERT_EQ(x / q35, 3.5);
  // 2.5 rounds to 2 and 3.5 to 4 (not away from zero: 3 and 4).
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(d, d, q25), 11.0);   // exp(2 q) = 10.986
  EXPECT_DOUBLE_EQ(sim::quantized_see_distance(d, d, q35), 30.7);   // exp(4 q) = 30.683
}

// --- content ---------------------------------------------------------------------------

TEST_F(SeeTest, SpecExampleFlagCentreTopWithChangeTerms) {
  put(Side::Left, 1, {-3, -37});
  EXPECT_EQ(entry("(f c t)"), "((f c t) 4.3 45 0 0)");
}

TEST_F(SeeTest, SpecExamplePlayersFromTheCentre) {
  put(Side::Left, 1, {0, 0});
  put(Side::Left, 2, {10, 5});
  put(Side::Right, 3, {-1, 1.5});
  s_->world().ball.pos = {3, 1};
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 11 27 0 0 0 0)");
  EXPECT_EQ(entry("(P)"), "((P) 1.8 124)");
  EXPECT_EQ(entry("(b)"), "((b) 3.3 18 0 0)");
  EXPECT_EQ(entry("(f c)"), "((f c) 0 0 0 0)");  // at the own position: zero changes
  EXPECT_EQ(entry("(l "), "((l r) 52.5 90)");
}

TEST_F(SeeTest, ViewConeIsStrictAndCloseObjectsNeedVisibleDistance) {
  sim::Player& p = put(Side::Left, 1, {0, 0});
  p.view_width = ViewWidth::Wide;  // 180 degrees: +-90 is outside
  put(Side::Left, 2, {0, 2});      // exactly 90 degrees, 2 m: a close entry
  put(Side::Left, 3, {0, -10});    // exactly -90 degrees, 10 m: not sent
  EXPECT_EQ(entry("(f c t)"), "");
  EXPECT_EQ(entry("(f c b)"), "");
  EXPECT_EQ(entry("(P)"), "((P) 2 90)");
  EXPECT_EQ(entry("(p "), "");
  // The ball behind: sent up to visible_distance (3 m) inclusive.
  s_->world().ball.pos = {-3, 0};
  EXPECT_EQ(entry("(B)"), "((B) 3 180)");
  s_->world().ball.pos = {-3.0001, 0};
  EXPECT_EQ(entry("(B)"), "");
}

TEST_F(SeeTest, PlayersInSlotOrderWithoutSelfAndDisabled) {
  put(Side::Left, 4, {0, 0});
  put(Side::Right, 2, {5, -1});
  put(Side::Left, 7, {6, 1});
  put(Side::Left, 9, {7, 0});
  s_->world().player(Side::Left, 9).enabled = false;
  const See v = see(Side::Left, 4);
  std::vector<std::pair<Side, int>> players;
  for (const SeenObject& e : v.objects)
    if (e.kind == SeenKind::Player) players.emplace_back(e.team, e.unum);
  ASSERT_EQ(players.size(), 2u);
  EXPECT_EQ(players[0], std::make_pair(Side::Left, 7));
  EXPECT_EQ(players[1], std::make_pair(Side::Right, 2));
}

TEST_F(SeeTest, BodyAndHeadDirectionsRelativeToTheObserversHead) {
  put(Side::Left, 1, {0, 0}, 10, -40);  // head at -30
  put(Side::Right, 5, {5, -3}, 90, 30);
  sim::Player& g = put(Side::Right, 1, {6, -1}, -170, 0);
  g.goalie = true;
  // BODY = 90 - (-30) = 120, HEAD = 120 + 30 = 150; the goalie: -170 + 30 = -140.
  const std::string e = entry("(p \"Right\" 5)");
  EXPECT_NE(e.find(" 120 150)"), std::string::npos) << e;
  const std::string ge = entry("(p \"Right\" 1 goalie)");
  EXPECT_NE(ge.find(" -140 -140)"), std::string::npos) << ge;
}

TEST_F(SeeTest, FarPlayersLoseTheirNumberNeverTheTeamForV18Plus) {
  put(Side::Left, 1, {0, 0});
  put(Side::Right, 2, {15, 0});  // n < 20: always the number
  put(Side::Right, 3, {45, 0});  // n >= 40: never the number, always the team (v18+)
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(entry("(p \"Right\" 2)"), "((p \"Right\" 2) 14.9 0 0 0 0 0)");
    EXPECT_EQ(entry("(p \"Right\")"), "((p \"Right\") 44.7 0)");
  }
}

TEST_F(SeeTest, OlderClientsLoseTheTeamBeyondSixtyMetres) {
  put(Side::Left, 1, {-30, 0}, 0, 0, 17);
  put(Side::Right, 3, {35, 0});  // 65 m: P_team >= 1
  put(Side::Right, 4, {5, 0});   // 35 m: the team always (P_team < 0), the number at random
  EXPECT_EQ(entry("(p)"), "((p) 66.7 0)");
  int with_number = 0;
  for (int k = 0; k < 200; ++k) with_number += entry("(p \"Right\" 4)").empty() ? 0 : 1;
  // P_unum = (34.8 - 20) / 20 = 0.74: about 52 of 200 keep the number.
  EXPECT_GT(with_number, 25);
  EXPECT_LT(with_number, 85);
}

TEST_F(SeeTest, FixedTeamNamesReplaceTheOpponentsName) {
  sim::Params params;
  params.server.fixed_teamname_l = "TeamL";
  params.server.fixed_teamname_r = "TeamR";
  reset(params);
  put(Side::Left, 1, {0, 0});
  put(Side::Left, 2, {5, 0});
  put(Side::Right, 2, {6, 1});
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 5 0 0 0 0 0)");
  EXPECT_EQ(entry("(p \"TeamR\" 2)"), "((p \"TeamR\" 2) 6 9 0 0 0 0)");
  const auto style = sim::see_text_style(*s_, sim::slot_of(Side::Right, 2));
  EXPECT_EQ(style.team_names[0], "TeamL");
  EXPECT_EQ(style.team_names[1], "Right");
}

TEST_F(SeeTest, TackleAndKickFlags) {
  sim::Player& self = put(Side::Left, 1, {0, 0});
  sim::Player& a = put(Side::Left, 2, {5, 0});
  sim::Player& b = put(Side::Left, 3, {6, 2});
  a.tackle_cycles = 3;
  a.state |= sim::KICK;  // tackling wins
  b.state |= sim::KICK | sim::KICK_FAULT;  // a faulty kick still shows
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 5 0 0 0 0 0 t)");
  EXPECT_EQ(entry("(p \"Left\" 3)"), "((p \"Left\" 3) 6 18 0 0 0 0 k)");
  self.version = 12;  // v8-12: t only
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 5 0 0 0 0 0 t)");
  EXPECT_EQ(entry("(p \"Left\" 3)"), "((p \"Left\" 3) 6 18 0 0 0 0)");
  self.version = 7;
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 5 0 0 0 0 0)");
}

TEST_F(SeeTest, PointingDirectionCarriesDistanceDependentNoise) {
  put(Side::Left, 1, {0, 0});
  sim::Player& near = put(Side::Left, 2, {5, 0}, 90, 0);
  sim::Player& far = put(Side::Left, 3, {60, 10}, 0, 0);
  near.arm_timer = 0;
  near.arm_target = {5, 10};  // straight along its head: 90 for an observer facing 0
  far.arm_timer = 0;
  far.arm_target = {60, -20};  // -90
  double sum_near = 0, sum_far = 0, sum_far2 = 0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    const See v = see();
    for (const SeenObject& e : v.objects) {
      if (e.kind != SeenKind::Player) continue;
      ASSERT_TRUE(e.pointing);
      if (e.unum == 2) {
        EXPECT_NEAR(e.point_dir, 90, 8);  // sigma is about 1.25 degrees at 5 m
        sum_near += e.point_dir;
      } else {
        const double d = e.point_dir + 90.0;
        sum_far += d;
        sum_far2 += d * d;
      }
    }
  }
  EXPECT_NEAR(sum_near / n, 90.0, 0.5);
  // At 60.8 m sigma = (60.8/125.1)^4 (180 - 1.25) + 1.25 = 11.2 degrees.
  const double mean = sum_far / n, sd = std::sqrt(sum_far2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 2.0);
  EXPECT_NEAR(sd, 11.2, 1.5);
  near.arm_timer = s_->sp().point_to_duration;  // no longer pointing
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 5 0 0 0 90 90)");
}

TEST_F(SeeTest, ChangeTermsOfMovingObjects) {
  sim::Player& self = put(Side::Left, 1, {-10, 0});
  s_->world().ball.pos = {0, 0};
  s_->world().ball.vel = {0, 1};
  // r_dir = 1/10 rad = 5.7296 degrees -> 5.7; r_dist = 0.
  EXPECT_EQ(entry("(b)"), "((b) 10 0 0 5.7)");
  s_->world().ball.vel = {-0.5, 0};
  self.vel = {0.5, 0};
  // r_dist = -1: DCHG = 10 * Quantize(-0.1, 0.02) = -1; r_dir = 0.
  EXPECT_EQ(entry("(b)"), "((b) 10 0 -1 0)");
  // The flag at the ball's place, seen while running: Delta v = -self.vel, r_dist = -0.5;
  // Quantize(-0.05, 0.02) = rint(-2.5) * 0.02 = -0.04 (ties to even), so DCHG = -0.4.
  EXPECT_EQ(entry("(f c)"), "((f c) 10 0 -0.4 0)");
}

TEST_F(SeeTest, SignedZerosFollowIeeeArithmetic) {
  // Facing -x from (5, -36), all at rest. (f t 0) at (0, -39) and (f t l 10) at (-10, -39)
  // have e.x < 0 and e.y < 0, so r_dist = 0*e.x + 0*e.y = -0 and DCHG prints -0.
  put(Side::Left, 1, {5, -36}, 180, 0);
  EXPECT_EQ(entry("(f t 0)"), "((f t 0) 5.8 31 -0 0)");
  EXPECT_EQ(entry("(f t l 10)"), "((f t l 10) 15.3 11 -0 0)");
  // (f c t) at (0, -34): e.x < 0 < e.y gives r_dist = +0 and r_dir = -0, printed 0 0:
  // the exact-zero test of DIRCHG also catches -0.
  EXPECT_EQ(entry("(f c t)"), "((f c t) 5.4 -22 0 0)");
}

TEST_F(SeeTest, OneLineInsideThePitchUpToTwoOutside) {
  put(Side::Left, 1, {0, 0}, 0, -90);
  EXPECT_EQ(entry("(l "), "((l t) 34.1 90)");
  sim::Player& p = put(Side::Left, 1, {-55, -30}, 10, 0);
  (void)p;
  std::vector<std::string> lines;
  const See v = see();
  for (const SeenObject& e : v.objects)
    if (e.kind == SeenKind::Line) lines.push_back(sim::format_see_object(e, sim::see_text_style(*s_, 0)));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "((l l) 2.5 80)");
  EXPECT_EQ(lines[1], "((l r) 108.9 80)");
  // Inside, looking into a corner: l r is seen first and is the only one.
  put(Side::Left, 1, {50, 30}, 45, 0);
  int count = 0;
  for (const SeenObject& e : see().objects) count += e.kind == SeenKind::Line ? 1 : 0;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(entry("(l "), "((l r) 3.5 45)");
}

TEST_F(SeeTest, LowQualityGivesDirectionsOnly) {
  sim::Player& self = put(Side::Left, 1, {0, 0}, 0, 0, 17);
  self.view_width = ViewWidth::Normal;  // classic: 90 degrees
  self.view_high = false;
  put(Side::Right, 1, {5, -2});
  put(Side::Right, 3, {-1, 1.5});
  s_->world().ball.pos = {3, 1};
  EXPECT_EQ(entry("(f c)"), "((f c) 0)");
  EXPECT_EQ(entry("(b)"), "((b) 18)");
  EXPECT_EQ(entry("(p \"Right\" 1)"), "((p \"Right\" 1) -22)");
  EXPECT_EQ(entry("(P)"), "((P) 124)");
  EXPECT_EQ(entry("(l "), "((l r) 90)");
  self.neck = deg2rad(-90);
  EXPECT_EQ(entry("(F)"), "((F) 90)");
  EXPECT_EQ(entry("(l "), "((l t) 90)");
}

TEST_F(SeeTest, ProtocolVersionsChangeNamesDirectionsAndFields) {
  sim::Player& self = put(Side::Left, 1, {0, 0});
  put(Side::Left, 2, {10, 5.3});  // 27.92 degrees
  self.version = 6;  // truncated directions
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 11 27 0 0 0 0)");
  self.version = 7;
  EXPECT_EQ(entry("(p \"Left\" 2)"), "((p \"Left\" 2) 11 28 0 0 0 0)");
  self.version = 5;  // long names
  EXPECT_EQ(entry("(player \"Left\" 2)"), "((player \"Left\" 2) 11 27 0 0 0 0)");
  EXPECT_EQ(entry("(flag c)"), "((flag c) 0 0 0 0)");
  EXPECT_EQ(entry("(line r)"), "((line r) 52.5 90)");
  self.version = 4;  // body only
  EXPECT_EQ(entry("(player \"Left\" 2)"), "((player \"Left\" 2) 11 27 0 0 0)");
  self.version = 3;  // no body, no outer flags
  EXPECT_EQ(entry("(player \"Left\" 2)"), "((player \"Left\" 2) 11 27 0 0)");
  EXPECT_EQ(entry("(flag r 0)"), "");
  self.version = 4;
  EXPECT_EQ(entry("(flag r 0)"), "((flag r 0) 57.4 0)");
}

TEST_F(SeeTest, FocusPointMovesDistancesForV18PlusOnly) {
  sim::Player& self = put(Side::Left, 1, {0, 0});
  EXPECT_EQ(entry("(f p r c)"), "((f p r c) 35.9 0)");
  self.focus_dist = 10.0;  // focus point (10, 0): f = 26 for the flag at 36 m
  EXPECT_EQ(entry("(f p r c)"), "((f p r c) 36 0)");
  self.version = 17;  // the focus point is the own position
  EXPECT_EQ(entry("(f p r c)"), "((f p r c) 35.9 0)");
}

TEST_F(SeeTest, GaussianModelDrawsUnroundedDistances) {
  sim::Player& self = put(Side::Left, 1, {0, 0});
  put(Side::Left, 2, {20, 0});
  self.gaussian_see = true;
  // Player: sigma = 20 * 0.0125 + 20 * 0.0125 = 0.5; flag (f p r c) at 36 m: 36 * 0.0025 = 0.09.
  double sp = 0, sp2 = 0, sf = 0, sf2 = 0;
  const int n = 2000;
  bool unrounded = false;
  for (int k = 0; k < n; ++k) {
    const See v = see();
    for (const SeenObject& e : v.objects) {
      if (e.kind == SeenKind::Player) {
        sp += e.dist;
        sp2 += e.dist * e.dist;
        unrounded = unrounded || std::fabs(e.dist * 10 - std::rint(e.dist * 10)) > 1e-6;
        // DCHG = Quantize(r_dist * n / d, 0.01) = 0 at rest.
        EXPECT_EQ(e.dist_change, 0.0);
      } else if (e.kind == SeenKind::Flag && e.id == 14) {
        sf += e.dist;
        sf2 += e.dist * e.dist;
      } else if (e.kind == SeenKind::Line) {
        EXPECT_EQ(e.dist, 52.5);  // lines keep the quantization model
      }
    }
  }
  EXPECT_TRUE(unrounded);
  const double mp = sp / n, mf = sf / n;
  EXPECT_NEAR(mp, 20.0, 0.05);
  EXPECT_NEAR(std::sqrt(sp2 / n - mp * mp), 0.5, 0.05);
  EXPECT_NEAR(mf, 36.0, 0.01);
  EXPECT_NEAR(std::sqrt(sf2 / n - mf * mf), 0.09, 0.01);
}

TEST_F(SeeTest, TheLandmarksSentAreExactlyThoseInTheConeOrClose) {
  // Random observers everywhere, every width: a landmark is sent iff |alpha| < half (rcss's
  // angle, computed here the slow way) and d < 125.096, or d <= 3 (the cone pre-test of
  // build_see must never change that).
  sim::Player& self = put(Side::Left, 1, {0, 0});
  sim::Rng r(3, 0x51);
  const ViewWidth widths[] = {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide};
  const double halves[] = {deg2rad(60.0) * 0.5, deg2rad(120.0) * 0.5, deg2rad(180.0) * 0.5};
  int sent = 0;
  for (int k = 0; k < 3000; ++k) {
    self.pos = {r.drand(-60, 60), r.drand(-42, 42)};
    if (k % 10 == 0) self.pos = sim::landmarks()[static_cast<std::size_t>(r.irand(55))].pos + Vec2{r.drand(-3, 3), 0};
    self.body = r.drand(-sim::kPi, sim::kPi);
    self.neck = deg2rad(r.drand(-90, 90));
    self.view_width = widths[k % 3];
    std::vector<int> want, got;
    for (int i = 0; i < sim::kNumLandmarks; ++i) {
      const Vec2 rel = sim::landmarks()[static_cast<std::size_t>(i)].pos - self.pos;
      const double d = std::sqrt(rel.x * rel.x + rel.y * rel.y);
      const double a = sim::normalize_angle(sim::normalize_angle(rel.th() - self.body) - self.neck);
      if ((std::fabs(a) < halves[k % 3] && d < 125.09596316435179) || d <= 3.0) want.push_back(i);
    }
    for (const SeenObject& e : see().objects)
      if (e.kind == SeenKind::Flag || e.kind == SeenKind::Goal) got.push_back(e.id);
    ASSERT_EQ(got, want) << "observer " << self.pos.x << " " << self.pos.y << " width " << k % 3;
    sent += static_cast<int>(got.size());
  }
  EXPECT_GT(sent, 3000 * 10);
}

TEST_F(SeeTest, SeesTheCommittedAnglesNotThePendingOnes) {
  sim::Player& self = put(Side::Left, 1, {0, 0});
  self.neck_pending = deg2rad(-90);  // a turn_neck of this cycle: visible after the next step
  EXPECT_EQ(entry("(l "), "((l r) 52.5 90)");
}

}  // namespace
