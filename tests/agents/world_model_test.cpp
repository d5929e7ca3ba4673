// The world model from percepts alone: the inverse quantization, the referee's messages,
// own pose from the seen flags and lines, the ball, and the whole model fed by
// sim::Perception in a running stadium, checked against the true state it never reads.
#include "agents/world_model/world_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "agents/world_model/field_marks.hpp"
#include "agents/world_model/seen_quantities.hpp"
#include "agents/world_model/self_localization.hpp"
#include "chaser_fixture.hpp"
#include "sim/landmarks.hpp"
#include "sim/see.hpp"

namespace {

using namespace chaser_test;
using agents::world_model::BallBelief;
using agents::world_model::fit_pose;
using agents::world_model::head_from_line;
using agents::world_model::PlayState;
using agents::world_model::Pose;
using agents::world_model::Range;
using agents::world_model::seen_distance_range;
using agents::world_model::WorldModel;

double angle_error_deg(double a, double b) { return std::fabs(sim::rad2deg(sim::normalize_angle(a - b))); }

// --- the inverse quantization -------------------------------------------------------------

TEST(SeenQuantities, DistanceRangesHoldTheTrueDistanceAndNoMore) {
  for (const double step : {0.1, 0.01}) {
    double widest = 0.0;
    for (double d = 0.05; d < 125.0; d += 0.0137) {
      const double n = sim::quantized_see_distance(d, d, step);
      const Range r = seen_distance_range(n, step);
      ASSERT_TRUE(r.contains(d)) << "step " << step << " d " << d << " n " << n << " [" << r.lo << ", " << r.hi << "]";
      // One log step, or the 0.1 rounding where that is coarser (one grid point either side).
      widest = std::max(widest, (r.hi - r.lo) / std::max(d * step, 0.1));
    }
    EXPECT_LT(widest, 2.3) << "step " << step;
  }
  // A ball printed at 1 m: q = exp(0) exactly, so d lies within half a log step of 1.
  const Range one = seen_distance_range(1.0, 0.1);
  EXPECT_NEAR(one.lo, std::exp(-0.05), 1e-12);
  EXPECT_NEAR(one.hi, std::exp(0.05), 1e-12);
}

TEST(SeenQuantities, ChangeTermsAndAnglesInvertTheirRounding) {
  // DCHG = n·Quantize(r_dist/d, 0.02): 11·0.04 = 0.44 means r_dist/d in [0.03, 0.05].
  const Range ratio = agents::world_model::dist_change_ratio_range(0.44, 11.0);
  EXPECT_NEAR(ratio.lo, 0.03, 1e-12);
  EXPECT_NEAR(ratio.hi, 0.05, 1e-12);
  const Range dir = agents::world_model::dir_change_range(-1.3);
  EXPECT_NEAR(dir.lo, -1.35, 1e-12);
  EXPECT_NEAR(dir.hi, -1.25, 1e-12);
  // Rad2IDeg truncates toward zero: 15 is [15, 16), -15 is (-16, -15], 0 is (-1, 1).
  EXPECT_EQ(agents::world_model::truncated_degrees_range(15).mid(), 15.5);
  EXPECT_EQ(agents::world_model::truncated_degrees_range(-15).mid(), -15.5);
  EXPECT_EQ(agents::world_model::truncated_degrees_range(0).mid(), 0.0);
  EXPECT_EQ(agents::world_model::rounded_degrees_range(7).lo, 6.5);
}

// --- the landmarks the client carries ------------------------------------------------------

TEST(FieldMarks, AgreeWithTheServersLandmarks) {
  const auto& server = sim::landmarks();
  ASSERT_EQ(server.size(), agents::world_model::kMarks.size());
  for (std::size_t i = 0; i < server.size(); ++i)
    EXPECT_EQ(agents::world_model::kMarks[i], server[i].pos) << server[i].short_name;
}

// --- the referee's messages ---------------------------------------------------------------

TEST(PlayState, ModesScoresHoldsAndTheShootOutGoal) {
  PlayState s;
  EXPECT_EQ(s.mode, PlayMode::BeforeKickOff);
  EXPECT_EQ(s.hear("kick_off_l"), agents::world_model::RefereeEvent::Mode);
  EXPECT_EQ(s.mode, PlayMode::KickOff_Left);
  s.hear("play_on");
  EXPECT_EQ(s.mode, PlayMode::PlayOn);
  s.hear("goal_r_2");
  EXPECT_EQ(s.mode, PlayMode::AfterGoal_Right);
  EXPECT_EQ(s.score(Side::Right), 2);
  EXPECT_EQ(s.score(Side::Left), 0);
  s.hear("foul_charge_r");
  EXPECT_EQ(s.mode, PlayMode::Foul_Charge_Right);
  // The goalie's catch, then its free kick: held until the kick ends the free kick.
  EXPECT_EQ(s.hear("goalie_catch_ball_l"), agents::world_model::RefereeEvent::GoalieCatch);
  s.hear("free_kick_l");
  EXPECT_EQ(s.holder, Side::Left);
  s.hear("play_on");
  EXPECT_EQ(s.holder, Side::Neutral);
  // A catch outside the area is a catch fault: no hold.
  s.hear("goalie_catch_ball_r");
  s.hear("catch_fault_r");
  EXPECT_EQ(s.holder, Side::Neutral);
  EXPECT_EQ(s.mode, PlayMode::CatchFault_Right);
  EXPECT_EQ(s.hear("penalty_onfield_l"), agents::world_model::RefereeEvent::Onfield);
  EXPECT_EQ(s.shootout_goal_x, -52.5);
  // Not play modes: no change.
  EXPECT_EQ(s.hear("half_time"), agents::world_model::RefereeEvent::None);
  EXPECT_EQ(s.hear("yellow_card_l_5"), agents::world_model::RefereeEvent::None);
  EXPECT_EQ(s.hear("goal_kick_l"), agents::world_model::RefereeEvent::Mode);
  EXPECT_EQ(s.mode, PlayMode::GoalKick_Left);
}

// --- own pose from one see ------------------------------------------------------------------

TEST(SelfLocalization, HeadFromTheSeenLine) {
  // Facing the right line from inside (normal 0): DIR = sigma + 90 with sigma = -head.
  EXPECT_NEAR(head_from_line(1, 90, false), 0.0, 1e-12);
  EXPECT_NEAR(sim::rad2deg(head_from_line(1, 60, false)), 30.0, 1e-9);
  EXPECT_NEAR(sim::rad2deg(head_from_line(1, -60, false)), -30.0, 1e-9);
  // The top line from inside has normal -90: a head of -90 sees it straight on.
  EXPECT_NEAR(sim::rad2deg(head_from_line(2, 90, false)), -90.0, 1e-9);
  // From beyond the left line (x < -52.5) the same DIR means a head 180 degrees round.
  EXPECT_NEAR(angle_error_deg(head_from_line(0, 60, true), head_from_line(0, 60, false) + sim::kPi), 0.0, 1e-9);
}

// Flags and goals a see names with a distance.
int named_flags(const sim::See& see) {
  int n = 0;
  for (const auto& o : see.objects)
    n += (o.kind == sim::SeenKind::Flag || o.kind == sim::SeenKind::Goal) && !o.close && o.has_dist ? 1 : 0;
  return n;
}

class LocalizationTest : public ::testing::Test {
 protected:
  sim::Params params = quiet_params(false);
  std::unique_ptr<sim::Simulator> sim;
  sim::Rng rng{7, 7};
  sim::See see;

  void SetUp() override {
    sim = std::make_unique<sim::Simulator>(params, 3);
    sim->connect(Side::Left, 2);
  }
  // The see of the left number 2 standing at `pos` with body `body_deg` and neck `neck_deg`.
  const sim::See& look(Vec2 pos, double body_deg, double neck_deg, sim::ViewWidth width) {
    sim::Player& p = sim->world().player(Side::Left, 2);
    p.pos = pos;
    p.body = sim::normalize_angle(sim::deg2rad(body_deg));
    p.neck = sim::deg2rad(neck_deg);
    p.view_width = width;
    sim::build_see(*sim, slot(Side::Left, 2), rng, see);
    return see;
  }
};

TEST_F(LocalizationTest, OwnPoseWithinTheQuantizationEverywhereOnThePitch) {
  double worst_pos = 0.0, worst_head = 0.0, sum_pos = 0.0;
  int n = 0, blind = 0;
  for (double x = -51.0; x <= 51.0; x += 8.5)
    for (double y = -32.0; y <= 32.0; y += 8.0)
      for (double body = -180.0; body < 180.0; body += 37.0)
        for (const auto width : {sim::ViewWidth::Narrow, sim::ViewWidth::Normal, sim::ViewWidth::Wide}) {
          const sim::See& s = look({x, y}, body, 0.0, width);
          const auto fit = fit_pose(s, std::nullopt, params.server.quantize_step_l);
          if (named_flags(s) == 0) {
            // Facing out of a corner with a narrow view: no flag to go by (a line alone
            // gives the head angle, not the position).
            EXPECT_FALSE(fit.has_value());
            ++blind;
            continue;
          }
          ASSERT_TRUE(fit.has_value()) << x << " " << y << " " << body;
          const double e = (fit->pose.pos - Vec2{x, y}).r();
          const double h = angle_error_deg(fit->pose.head, sim::deg2rad(body));
          worst_pos = std::max(worst_pos, e);
          worst_head = std::max(worst_head, h);
          sum_pos += e;
          ++n;
          ASSERT_LT(e, 1.0) << "at (" << x << ", " << y << ") body " << body << " width " << int(width);
          ASSERT_LT(h, 1.0) << "at (" << x << ", " << y << ") body " << body << " width " << int(width);
        }
  std::cout << n << " poses: mean position error " << sum_pos / n << " m, worst " << worst_pos << " m, worst head "
            << worst_head << " deg; " << blind << " without a flag\n";
  EXPECT_LT(blind, n / 50);
  EXPECT_LT(sum_pos / n, 0.15);
}

TEST_F(LocalizationTest, OffThePitchTheOtherReadingOfTheLinesIsTaken) {
  // Beyond the left goal line and the top touch line, looking back in or along the line.
  const struct { Vec2 pos; double body; } cases[] = {
      {{-55.0, 0.0}, 0.0}, {{-55.0, 5.0}, 120.0}, {{0.0, -37.0}, 90.0}, {{20.0, -37.0}, -20.0},
      {{54.0, 36.0}, -135.0}, {{-54.0, -36.0}, 45.0},
  };
  for (const auto& c : cases) {
    const sim::See& s = look(c.pos, c.body, 0.0, sim::ViewWidth::Normal);
    const auto fit = fit_pose(s, std::nullopt, params.server.quantize_step_l);
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT((fit->pose.pos - c.pos).r(), 1.0) << c.pos.x << " " << c.pos.y << " " << c.body;
    EXPECT_LT(angle_error_deg(fit->pose.head, sim::deg2rad(c.body)), 1.0) << c.pos.x << " " << c.pos.y;
  }
}

TEST_F(LocalizationTest, TheHeadIsBodyPlusNeckAndFlagsWithin20mGiveCentimetres) {
  // Near the centre circle: many flags within 20 m, each printed to 0.1 m and a degree.
  const sim::See& s = look({-3.0, 8.0}, 30.0, -45.0, sim::ViewWidth::Normal);
  const auto fit = fit_pose(s, std::nullopt, params.server.quantize_step_l);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->pose.pos - Vec2{-3.0, 8.0}).r(), 0.3);
  EXPECT_LT(angle_error_deg(fit->pose.head, sim::deg2rad(-15.0)), 0.5);
  EXPECT_GE(fit->marks, 5);
}

TEST_F(LocalizationTest, NoNamedFlagNoFit) {
  sim::See empty;
  EXPECT_FALSE(fit_pose(empty, std::nullopt, 0.01).has_value());
  // Close (F) entries do not name their flag: a client cannot place itself by them.
  sim::SeenObject close;
  close.kind = sim::SeenKind::Flag;
  close.id = 0;
  close.close = true;
  close.dist = 1.0;
  empty.objects.push_back(close);
  EXPECT_FALSE(fit_pose(empty, std::nullopt, 0.01).has_value());
}

// --- the ball ------------------------------------------------------------------------------

TEST(BallBelief, KeepsAPredictionTheSeeAllowsAndRestartsFromOneItDoesNot) {
  BallBelief b;
  const Pose self{{0.0, 0.0}, 0.0};
  sim::SeenObject seen;
  seen.kind = sim::SeenKind::Ball;
  seen.dist = 10.0;
  seen.dir = 0;
  b.observe(seen, self, {}, 0.1, 0.94);
  EXPECT_TRUE(b.known);
  EXPECT_EQ(b.pos_age, 0);
  // 10 m printed: the middle of [exp(22.5·0.1)... ] lies within half a log step.
  EXPECT_NEAR(b.pos.x, 10.0, 0.5);
  EXPECT_NEAR(b.pos.y, 0.0, 1e-9);
  EXPECT_FALSE(b.surprised);
  // Believed a little off, but inside what the next see allows: kept, not reset.
  b.pos = {10.2, 0.05};
  b.pos_error = 0.1;
  b.observe(seen, self, {}, 0.1, 0.94);
  EXPECT_NEAR(b.pos.x, 10.2, 1e-9);
  EXPECT_NEAR(b.pos.y, 0.05, 1e-9);
  EXPECT_FALSE(b.surprised);
  // Far off: the see wins, and the belief says it was surprised (someone played the ball).
  b.pos = {14.0, 3.0};
  b.pos_error = 0.1;
  b.observe(seen, self, {}, 0.1, 0.94);
  EXPECT_NEAR(b.pos.x, 10.0, 0.5);
  EXPECT_TRUE(b.surprised);
}

TEST(BallBelief, ChangeTermsGiveTheVelocity) {
  BallBelief b;
  // Seen straight ahead at 5 m, moving away at 0.5 m/cycle and across at 5·(1.0 deg) per cycle.
  sim::SeenObject seen;
  seen.kind = sim::SeenKind::Ball;
  seen.dist = 5.0;
  seen.dir = 0;
  seen.has_change = true;
  seen.dist_change = 5.0 * sim::quantize(0.5 / 5.0, 0.02);
  seen.dir_change = 1.0;
  b.observe(seen, Pose{{0.0, 0.0}, 0.0}, {0.1, 0.0}, 0.1, 0.94);
  EXPECT_NEAR(b.vel.x, 0.6, 0.06);                        // own 0.1 plus 0.5 away
  EXPECT_NEAR(b.vel.y, sim::deg2rad(1.0) * 5.0, 0.01);   // r_dir·d
  EXPECT_EQ(b.vel_age, 0);
}

TEST(BallBelief, MissingWhereItShouldBeSeenMeansLost) {
  BallBelief b;
  b.place({10.0, 0.0});
  b.missed(Pose{{0.0, 0.0}, sim::kPi}, sim::deg2rad(60.0), 3.0);  // looking away
  EXPECT_FALSE(b.lost);
  b.missed(Pose{{0.0, 0.0}, 0.0}, sim::deg2rad(60.0), 3.0);  // looking at it
  EXPECT_TRUE(b.lost);
  b.place({1.0, 0.0});
  b.missed(Pose{{0.0, 0.0}, sim::kPi}, sim::deg2rad(60.0), 3.0);  // behind, but within 3 m
  EXPECT_TRUE(b.lost);
}

// --- the whole model, fed as the runner feeds it --------------------------------------------

class WorldModelTest : public ChaserFixture {
 protected:
  void SetUp() override { params = quiet_params(false); }
  // A fresh model for slot `s`, updated with the current percept of `s`.
  std::unique_ptr<WorldModel> model_of(int s) {
    const agents::AgentInput in = input(s);
    auto wm = std::make_unique<WorldModel>(in.side, in.unum);
    wm->update(in);
    return wm;
  }
};

TEST_F(WorldModelTest, TheInputCarriesPerceptsOnlyUnlessFullstateIsOn) {
  make(PlayMode::PlayOn);
  for (int s = 0; s < sim::kNumPlayers; ++s) {
    const agents::AgentInput in = input(s);
    EXPECT_NE(in.percept, nullptr);
    EXPECT_EQ(in.fullstate, nullptr);
    EXPECT_FALSE(model_of(s)->from_fullstate());
  }
  params.server.fullstate_r = true;  // the debug option, for one side
  make(PlayMode::PlayOn);
  EXPECT_EQ(input(slot(Side::Left, 4)).fullstate, nullptr);
  ASSERT_NE(input(slot(Side::Right, 4)).fullstate, nullptr);
  const auto wm = model_of(slot(Side::Right, 4));
  EXPECT_TRUE(wm->from_fullstate());
  EXPECT_EQ(wm->self().pos, pl(slot(Side::Right, 4)).pos);
  EXPECT_EQ(wm->ball().pos, w().ball.pos);
  EXPECT_EQ(wm->mode(), PlayMode::PlayOn);
}

TEST_F(WorldModelTest, PoseBallAndModeFromTheFirstPercepts) {
  make(PlayMode::PlayOn);
  place(slot(Side::Left, 7), {-10.0, 5.0}, 20.0);
  place(slot(Side::Right, 7), {10.0, -5.0}, 200.0);  // right side, facing about -x
  ball({0.0, 2.0});
  // The mode is announced once: both models must take the same first percept.
  const int players[2] = {slot(Side::Left, 7), slot(Side::Right, 7)};
  std::unique_ptr<WorldModel> models[2] = {model_of(players[0]), model_of(players[1])};
  // A see comes every other cycle with the normal view: sense until one has come.
  for (int k = 0; k < 3 && !(models[0]->self().located && models[1]->self().located); ++k) {
    changed();
    for (int i = 0; i < 2; ++i) models[i]->update(input(players[i]));
  }
  for (int i = 0; i < 2; ++i) {
    const int s = players[i];
    const WorldModel& wm = *models[i];
    ASSERT_TRUE(wm.self().located) << s;
    EXPECT_EQ(wm.mode(), PlayMode::PlayOn);
    EXPECT_LT((wm.self().pos - pl(s).pos).r(), 0.3) << s;
    EXPECT_LT(angle_error_deg(wm.self().body, pl(s).body), 1.0) << s;
    ASSERT_TRUE(wm.ball().known) << s;
    // The ball 10.2 m away is printed to its log step (5%): within 0.6 m.
    EXPECT_LT((wm.ball().pos - w().ball.pos).r(), 0.6) << s;
  }
}

TEST_F(WorldModelTest, RefereePlacementsAndTheScore) {
  make(PlayMode::PlayOn);
  ball({30.0, 20.0});
  const int s = slot(Side::Right, 9);
  agents::AgentInput in = input(s);
  WorldModel wm(in.side, in.unum);
  wm.update(in);
  // A hand-built percept: only the referee speaks.
  sim::Percept p;
  p.sense_body.time = 5;
  sim::Hear h;
  h.message = "goal_l_1";
  p.referee.push_back(h);
  h.message = "kick_off_r";
  p.referee.push_back(h);
  in.percept = &p;
  wm.update(in);
  EXPECT_EQ(wm.mode(), PlayMode::KickOff_Right);
  EXPECT_EQ(wm.score_opp(), 1);
  EXPECT_EQ(wm.score_own(), 0);
  EXPECT_EQ(wm.ball().pos, Vec2(0.0, 0.0));
  EXPECT_EQ(wm.ball().vel, Vec2(0.0, 0.0));
  // Corner kick for the right team after the ball went out at their goal's bottom side.
  p.referee.clear();
  h.message = "play_on";
  p.referee.push_back(h);
  wm.update(in);
  p.referee.clear();
  h.message = "corner_kick_r";
  p.referee.push_back(h);
  wm.update(in);  // the belief of the ball is still at (0, 0): y sign picks the top corner
  EXPECT_EQ(wm.ball().pos, Vec2(-52.5 + params.server.ckick_margin, -34.0 + params.server.ckick_margin));
}

TEST_F(WorldModelTest, FollowsAPlayedMatchWithinItsQuantization) {
  // Chaser agents playing from percepts; each agent's belief is checked against the truth.
  make(PlayMode::BeforeKickOff);
  sim->kick_off();
  changed();
  std::vector<double> self_err, ball_near_err;
  int located = 0, samples = 0;
  for (int c = 0; c < 400; ++c) {
    // The runner's cycle, with each belief compared with the state it was formed in.
    for (int s = 0; s < sim::kNumPlayers; ++s) {
      const sim::Commands cmds = act(s);
      const WorldModel& wm = agents[static_cast<std::size_t>(s)]->world_model();
      if (c >= 3) {  // the first see comes within two cycles (normal view)
        ++samples;
        if (wm.self().located) {
          ++located;
          self_err.push_back((wm.self().pos - pl(s).pos).r());
          const Vec2 rel_true = w().ball.pos - pl(s).pos;
          if (rel_true.r() < 5.0 && wm.ball().pos_age == 0)
            ball_near_err.push_back(((wm.ball().pos - wm.self().pos) - rel_true).r());
        }
      }
      sim->execute(s, cmds);
    }
    sim->step();
    changed();
  }
  ASSERT_FALSE(ball_near_err.empty());
  std::sort(self_err.begin(), self_err.end());
  std::sort(ball_near_err.begin(), ball_near_err.end());
  const auto pct = [](const std::vector<double>& v, double q) { return v[static_cast<std::size_t>(q * (v.size() - 1))]; };
  std::cout << "self: median " << pct(self_err, 0.5) << " p99 " << pct(self_err, 0.99) << " m; ball within 5 m: median "
            << pct(ball_near_err, 0.5) << " p99 " << pct(ball_near_err, 0.99) << " m over " << ball_near_err.size() << "\n";
  EXPECT_EQ(located, samples);  // everyone has placed itself by the first cycles after kick-off
  EXPECT_LT(pct(self_err, 0.5), 0.1);
  EXPECT_LT(pct(self_err, 0.99), 0.5);
  // The ball within 5 m, seen this cycle: its offset from the player to 5% (the log step) plus a little.
  EXPECT_LT(pct(ball_near_err, 0.5), 0.15);
  EXPECT_LT(pct(ball_near_err, 0.99), 0.4);
}

TEST_F(WorldModelTest, DeadReckonsBetweenSees) {
  make(PlayMode::PlayOn);
  const int s = slot(Side::Left, 6);
  place(s, {-20.0, -10.0}, 0.0);
  ball({30.0, 30.0});
  agents::AgentInput in = input(s);
  WorldModel wm(in.side, in.unum);
  // Dash straight on for 12 cycles with the normal view (a see every other cycle).
  int without_see = 0;
  for (int c = 0; c < 12; ++c) {
    wm.update(input(s));
    if (c > 2 && wm.self().located) {
      EXPECT_LT((wm.self().pos - pl(s).pos).r(), 0.15) << "cycle " << c;
      if (wm.see_age() > 0) ++without_see;
    }
    const sim::Commands cmds = {sim::Command::dash(100.0)};
    wm.sent(cmds);
    sim->execute(s, cmds);
    sim->step();
    changed();
  }
  EXPECT_GE(without_see, 3);
}

TEST_F(WorldModelTest, OwnKickIsPredictedUntilTheNextSee) {
  make(PlayMode::PlayOn);
  const int s = slot(Side::Left, 10);
  ball({0.6, 0.0});
  place(slot(Side::Right, 10), {20.0, 20.0}, 180.0);
  place(s, {0.0, 0.0}, 0.0);
  // Two updates make sure a see has placed both.
  WorldModel wm(Side::Left, 10);
  wm.update(input(s));
  changed();
  wm.update(input(s));
  ASSERT_TRUE(wm.ball().known);
  const sim::Commands kick = {sim::Command::kick(60.0, 0.0)};
  wm.sent(kick);
  sim->execute(s, kick);
  sim->step();
  changed();
  wm.update(input(s));
  EXPECT_TRUE(wm.kicked());
  // Noise is off: the belief's velocity follows the kick model from its belief of the ball.
  EXPECT_LT((wm.ball().vel - w().ball.vel).r(), 0.1);
  EXPECT_LT((wm.ball().pos - w().ball.pos).r(), 0.2);
}

}  // namespace
