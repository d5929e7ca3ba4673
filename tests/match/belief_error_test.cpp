// The belief measurement over a real (short) match: the chaser's beliefs give finite, small
// errors where they see, and a belief that is never updated gives large ones through the
// same measurement.
#include "tools/match/belief_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "agents/team.hpp"
#include "sim/match.hpp"

namespace {

using pitch::BeliefItem;
using pitch::BeliefSubset;

pitch::MatchConfig short_match(std::uint64_t seed) {
  pitch::MatchConfig c;
  c.seed = seed;
  c.write_log = false;
  c.overrides = {"server::half_time=10", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  return c;
}

TEST(BeliefError, AShortChaserMatchGivesFiniteSmallErrors) {
  const pitch::BeliefReport r = pitch::measure_belief(short_match(3));
  EXPECT_EQ(r.result.cycles, 200);
  EXPECT_EQ(r.without_belief, 0);
  EXPECT_GT(r.decisions, 22L * 200);
  for (int i = 0; i < pitch::kBeliefItems; ++i) {
    const auto all = r.errors.summary(static_cast<BeliefItem>(i), BeliefSubset::All);
    ASSERT_GT(all.n, 1000) << i;
    EXPECT_TRUE(std::isfinite(all.median) && std::isfinite(all.p95)) << i;
    EXPECT_LE(all.median, all.p95) << i;
    EXPECT_GE(all.in95, 0.0);
    EXPECT_LE(all.in95, 1.0);
  }
  const auto self = r.errors.summary(BeliefItem::OwnPosition, BeliefSubset::All);
  EXPECT_LT(self.median, 0.2);
  const auto ball_seen = r.errors.summary(BeliefItem::Ball, BeliefSubset::SeenNow);
  ASSERT_GT(ball_seen.n, 1000);
  EXPECT_LT(ball_seen.median, 1.0);
  // Unseen for 5 cycles is worse than seen now, for the other players.
  const auto opp_now = r.errors.summary(BeliefItem::Opponents, BeliefSubset::SeenNow);
  const auto opp_old = r.errors.summary(BeliefItem::Opponents, BeliefSubset::Unseen5);
  ASSERT_GT(opp_old.n, 100);
  EXPECT_LT(opp_now.median, opp_old.median);
  const std::string table = pitch::format_belief_report(r);
  EXPECT_NE(table.find("own position"), std::string::npos);
  EXPECT_NE(table.find("not seen for >= 5 cycles"), std::string::npos);
}

TEST(BeliefError, ABeliefThatIsNeverUpdatedGivesLargeErrors) {
  // The same match measured twice per decision: the agents' beliefs, and for each player a
  // model that was updated once at its first decision and never again (a stub's belief).
  pitch::BeliefErrors real, stale;
  std::vector<std::unique_ptr<agents::world_model::WorldModel>> frozen(sim::kNumPlayers);
  const pitch::DecideObserver decided = [&](const sim::Match& match, int slot, const agents::Agent& agent,
                                            sim::Commands&) {
    const agents::world_model::WorldModel* b = agent.belief();
    ASSERT_NE(b, nullptr);
    real.add(match.world(), slot, *b);
    auto& f = frozen[static_cast<std::size_t>(slot)];
    if (!f && b->self().located && b->ball().known) f = std::make_unique<agents::world_model::WorldModel>(*b);
    if (f) stale.add(match.world(), slot, *f);
  };
  pitch::run_match(short_match(4), {}, decided);
  const auto real_ball = real.summary(BeliefItem::Ball, BeliefSubset::All);
  const auto stale_ball = stale.summary(BeliefItem::Ball, BeliefSubset::All);
  ASSERT_GT(stale_ball.n, 1000);
  EXPECT_GT(stale_ball.median, 5.0);
  EXPECT_GT(stale_ball.median, 5.0 * real_ball.median);
  EXPECT_GT(stale.summary(BeliefItem::OwnPosition, BeliefSubset::All).median,
            5.0 * real.summary(BeliefItem::OwnPosition, BeliefSubset::All).median);
  // A frozen belief keeps its tiny kick-off variances: its 95 % circles miss.
  EXPECT_LT(stale_ball.in95, 0.5);
}

}  // namespace

namespace {

// The rules team's vision keeps the ball in view: in a short match from percepts the ball is
// rarely unseen for 5 cycles or more, and its belief is good where it was seen.
TEST(BeliefError, TheRulesTeamKeepsTheBallInView) {
  pitch::MatchConfig c = short_match(5);
  c.left_team = "rules";
  c.right_team = "rules";
  const pitch::BeliefReport r = pitch::measure_belief(c);
  EXPECT_EQ(r.without_belief, 0);
  const auto all = r.errors.summary(BeliefItem::Ball, BeliefSubset::All);
  const auto old = r.errors.summary(BeliefItem::Ball, BeliefSubset::Unseen5);
  ASSERT_GT(all.n, 22L * 150);
  EXPECT_LT(static_cast<double>(old.n) / static_cast<double>(all.n), 0.10);
  EXPECT_LT(all.median, 0.5);
  // The team speaks (say_this_cycle), and hears: what it said reached teammates.
  EXPECT_GT(r.heard, 0);
}

}  // namespace
