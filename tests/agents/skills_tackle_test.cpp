// Tackle (agents/skills/tackle): the success probability against seeded tackles in the
// simulator, the ball's velocity after a tackle, and the foul risk against the referee.
#include "agents/skills/tackle.hpp"

#include <cmath>
#include <random>

#include "tests/agents/ball_skills_fixture.hpp"

namespace ball_skills_test {
namespace {

using agents::skills::foul_applies;
using agents::skills::foul_risk;
using agents::skills::Mover;
using agents::skills::tackle_ball_velocity;
using agents::skills::tackle_probability;
using agents::skills::tackle_toward;
using agents::skills::TackleVictim;

/// Seeded tackles per situation.
constexpr int kTries = 400;

/// The fraction of `kTries` seeded copies of `base` in which the tackler's `cmd` succeeds.
double success_rate(const sim::Simulator& base, int slot, const sim::Command& cmd) {
  int ok = 0;
  for (int k = 0; k < kTries; ++k) {
    sim::Simulator s = base;
    s.rng().reseed(1000 + static_cast<std::uint64_t>(k), 3);
    s.execute(slot, cmd);
    const std::uint32_t st = s.world().at(slot).state;
    ok += (st & sim::TACKLE) && !(st & sim::TACKLE_FAULT);
  }
  return static_cast<double>(ok) / kTries;
}

/// Allowed gap between a success rate over kTries and its probability p (5 sigma).
double binomial_tolerance(double p) { return 5.0 * std::sqrt(p * (1.0 - p) / kTries) + 1e-12; }

class TackleTest : public SkillsFixture {};

TEST_F(TackleTest, ProbabilityMatchesSeededTackles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int positive = 0;
  for (int trial = 0; trial < 16; ++trial) {
    place(kKicker, 0, {0.0, 0.0}, 360.0 * u(rng) - 180.0);
    // Ball in the box around the tackle area, in front and behind.
    const Vec2 b = Vec2{-0.5 + 2.6 * u(rng), -1.4 + 2.8 * u(rng)}.rotated(player().body);
    put_ball(b);
    const double p = tackle_probability(sp(), mover(), b);
    positive += p > 0.0;
    const double rate = success_rate(sim(), kKicker, sim::Command::tackle(0.0));
    EXPECT_NEAR(rate, p, binomial_tolerance(p)) << "ball " << b.x << "," << b.y;
    if (p == 0.0) {
      EXPECT_EQ(rate, 0.0);
    }
  }
  EXPECT_GE(positive, 6);
}

TEST_F(TackleTest, IntentionalFoulUsesTheFoulExponent) {
  place(kKicker, 0, {0.0, 0.0}, 0.0);
  const Vec2 b{1.5, 0.6};
  put_ball(b);
  place(kOpponent, 0, {2.3, 0.6}, 180.0);  // has the ball kickable
  const std::vector<Mover> opp{mover(kOpponent)};
  ASSERT_TRUE(foul_applies(sp(), b, opp));
  const double p = tackle_probability(sp(), mover(), b, true);
  EXPECT_GT(p, tackle_probability(sp(), mover(), b, false));  // a larger exponent: a likelier success
  EXPECT_NEAR(success_rate(sim(), kKicker, sim::Command::tackle(0.0, true)), p, binomial_tolerance(p));
  park_opponent();
  EXPECT_FALSE(foul_applies(sp(), b, std::vector<Mover>{mover(kOpponent)}));
}

TEST_F(TackleTest, BallVelocityAfterATackle) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    place(kKicker, 0, {0.0, 0.0}, 360.0 * u(rng) - 180.0);
    put_ball(Vec2{0.2 + 1.5 * u(rng), -0.8 + 1.6 * u(rng)}.rotated(player().body),
             Vec2::polar(1.5 * u(rng), 2.0 * sim::kPi * u(rng)));
    const double dir = 2.0 * sim::kPi * u(rng) - sim::kPi;
    const Vec2 expected = tackle_ball_velocity(sp(), mover(), ball(), dir);
    // The last trial's tackle froze the tackler: release it.
    sim().world().at(kKicker).tackle_cycles = 0;
    sim().world().at(kKicker).command_done = false;
    sim().force_next_tackle_outcome(true);
    run(kKicker, tackle_toward(sp(), mover(), dir));
    const Vec2 got = sim().world().ball.vel / sp().ball_decay;
    EXPECT_NEAR(got.x, expected.x, 1e-9);
    EXPECT_NEAR(got.y, expected.y, 1e-9);
  }
}

/// A stadium with the referee on, for the foul judgement.
class FoulRiskTest : public ::testing::Test {
 protected:
  void make(double red_card_probability) {
    params_.server.red_card_probability = red_card_probability;
    base_ = std::make_unique<sim::Simulator>(params_, quiet_types(params_), 7);
    base_->connect(sim::Side::Left, 1, false);
    base_->connect(sim::Side::Right, 1, false);
    base_->trainer_change_mode(sim::PlayMode::PlayOn);
    // The tackler faces the ball; the victim stands between them, facing the same way, with the ball.
    base_->trainer_move_player(0, {0.0, 0.0}, 0.0, Vec2{});
    base_->trainer_move_ball({1.6, 0.0}, {});
    base_->trainer_move_player(kVictim, {0.9, 0.1}, 0.0, Vec2{});
    // One step, so that the victim's dash counter (live at connection) has run out.
    base_->step();
  }
  Mover mover(int slot) const {
    const sim::Player& p = base_->world().at(slot);
    Mover m;
    m.pos = p.pos;
    m.body = p.body;
    m.type = &base_->type_of(p);
    return m;
  }
  /// Rates over seeded successful tackles of a foul call and a yellow card.
  std::pair<double, double> rates(bool victim_dashes, bool foul) {
    int calls = 0, yellows = 0;
    for (int k = 0; k < kTries; ++k) {
      sim::Simulator s = *base_;
      s.rng().reseed(500 + static_cast<std::uint64_t>(k), 5);
      if (victim_dashes) s.execute(kVictim, sim::Command::dash(50.0));
      s.force_next_tackle_outcome(true);
      s.execute(0, sim::Command::tackle(0.0, foul));
      calls += s.world().mode == sim::PlayMode::Foul_Charge_Left;
      yellows += s.world().at(0).yellow_cards > 0 || s.world().at(0).red_card;
    }
    return {static_cast<double>(calls) / kTries, static_cast<double>(yellows) / kTries};
  }
  void check(bool victim_dashes, bool foul) {
    const Vec2 ball = base_->world().ball.pos;
    const std::vector<TackleVictim> victims{{mover(kVictim), victim_dashes}};
    const auto risk = foul_risk(base_->sp(), mover(0), ball, victims, foul);
    const auto [call, yellow] = rates(victim_dashes, foul);
    SCOPED_TRACE(::testing::Message() << "dashing " << victim_dashes << " foul " << foul);
    EXPECT_NEAR(call, risk.call, binomial_tolerance(risk.call));
    EXPECT_NEAR(yellow, risk.yellow, binomial_tolerance(risk.yellow));
  }

  static constexpr int kVictim = sim::kTeamSize;
  sim::Params params_ = quiet_params();
  std::unique_ptr<sim::Simulator> base_;
};

TEST_F(FoulRiskTest, ChargesAndCardsMatchTheReferee) {
  make(0.5);
  const auto risk = foul_risk(base_->sp(), mover(0), base_->world().ball.pos,
                              std::vector<TackleVictim>{{mover(kVictim), true}}, false);
  EXPECT_DOUBLE_EQ(risk.call, 0.5);     // the type's foul_detect_probability
  EXPECT_DOUBLE_EQ(risk.yellow, 0.25);  // called, then red_card_probability
  for (bool dashing : {false, true})
    for (bool foul : {false, true}) check(dashing, foul);
}

TEST(FoulRisk, SecondYellowIsRed) {
  const sim::Params params = quiet_params();
  const sim::PlayerType t = sim::default_player_type(params);
  Mover tackler, victim;
  tackler.type = victim.type = &t;
  victim.pos = {0.9, 0.1};
  const std::vector<TackleVictim> victims{{victim, true}};
  const auto once = foul_risk(params.server, tackler, {1.6, 0.0}, victims, true, false);
  const auto twice = foul_risk(params.server, tackler, {1.6, 0.0}, victims, true, true);
  EXPECT_DOUBLE_EQ(once.red, 0.0);  // red_card_probability 0 by default
  EXPECT_GT(twice.red, 0.0);
  EXPECT_DOUBLE_EQ(twice.red, once.yellow);
}

}  // namespace
}  // namespace ball_skills_test
