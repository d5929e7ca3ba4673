// KickTo (agents/skills/kick_to): plans executed in the simulator, made again every cycle
// as an agent does, over seeded random situations and all player types: noise-free (exact
// speed, direction and number of kicks), with limited kick directions, and with real noise.
#include "agents/skills/kick_to.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "tests/agents/ball_skills_fixture.hpp"

namespace ball_skills_test {
namespace {

using agents::skills::KickArea;
using agents::skills::KickPlan;
using agents::skills::KickTarget;
using agents::skills::kick_to;
using agents::skills::max_kick_speeds;
using agents::skills::Mover;

/// Requested speed error allowed (relative) and direction error allowed (degrees).
constexpr double kSpeedTolerance = 0.02;
constexpr double kDirTolerance = 1.0;

class KickToTest : public SkillsFixture {
 protected:
  explicit KickToTest(sim::Params params = quiet_params()) : SkillsFixture(std::move(params)) {}

  /// A random kickable situation: type, body, kicker velocity, ball place and velocity.
  void random_situation(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int type = static_cast<int>(rng() % static_cast<unsigned>(type_count()));
    const sim::PlayerType& t = sim().types()[static_cast<std::size_t>(type)];
    const double body = 360.0 * u(rng) - 180.0;
    const Vec2 pvel = Vec2::polar(0.4 * u(rng), 2.0 * sim::kPi * u(rng));
    place(kKicker, type, {0.0, 0.0}, body, pvel);
    const double near = t.player_size + sp().ball_size + 0.02;
    const double far = t.kickable_area(sp().ball_size) - 0.02;
    const Vec2 rel = Vec2::polar(near + (far - near) * u(rng), 2.0 * sim::kPi * u(rng));
    put_ball(rel, Vec2::polar(1.5 * u(rng), 2.0 * sim::kPi * u(rng)));
  }

  /// Outcome of one executed plan.
  struct Outcome {
    bool kicked = false;      ///< the ball left after the planned number of kicks
    bool collided = false;    ///< the ball touched the kicker in between
    bool reached = false;     ///< the first plan reached the requested speed
    int planned = 0, used = 0;
    double speed_err = 0.0;   ///< relative, against the first plan's speed
    double dir_err = 0.0;     ///< degrees
    bool opponent_touch = false;  ///< the ball was in the opponent's kickable area between kicks
  };

  /// Plans and kicks every cycle until a one-kick plan has been sent, then measures the ball.
  Outcome execute(const KickTarget& target, double speed, bool with_opponent = false) {
    Outcome out;
    const KickArea area(sp(), *mover().type);
    double planned_speed = 0.0;
    for (int cycle = 0; cycle < agents::skills::kMaxKicks + 1; ++cycle) {
      std::vector<Mover> opponents;
      if (with_opponent) opponents.push_back(mover(kOpponent));
      const KickPlan plan = kick_to(area, mover(), ball(), target, speed, opponents);
      if (plan.kicks == 0) return out;
      if (cycle == 0) {
        out.planned = plan.kicks;
        out.reached = plan.reached;
        planned_speed = plan.speed;
        // Out of reach: the agent settles for the fastest speed the plan offers.
        speed = plan.speed;
      }
      const Vec2 kick_from = ball().pos;
      run(kKicker, plan.first);
      ++out.used;
      if (player().collided_ball) out.collided = true;
      if (plan.kicks == 1) {
        const Vec2 v = sim().world().ball.vel / sp().ball_decay;  // the velocity before the step's decay
        const Vec2 u = target.unit_from(kick_from);
        out.speed_err = std::fabs(v.r() - planned_speed) / std::max(planned_speed, 1e-9);
        out.dir_err = planned_speed < 1e-6 ? 0.0 : std::fabs(sim::rad2deg(sim::normalize_angle(v.th() - u.th())));
        out.kicked = true;
        return out;
      }
      if (!kickable()) return out;
      if (with_opponent && kickable(kOpponent)) out.opponent_touch = true;
    }
    return out;
  }
};

TEST_F(KickToTest, RandomSituationsLeaveAtTheRequestedVelocityInThePlannedKicks) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kTrials = 400;
  double worst_speed = 0.0, worst_dir = 0.0;
  int reached = 0, by_kicks[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < kTrials; ++trial) {
    random_situation(rng);
    const double speed = 0.3 + 2.7 * u(rng);
    const bool to_point = trial % 2 == 1;
    const KickTarget target = to_point ? KickTarget::at(Vec2::polar(5.0 + 25.0 * u(rng), 2.0 * sim::kPi * u(rng)))
                                       : KickTarget::toward(2.0 * sim::kPi * u(rng) - sim::kPi);
    const Outcome o = execute(target, speed);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << " speed " << speed);
    ASSERT_TRUE(o.kicked);
    EXPECT_FALSE(o.collided);
    EXPECT_EQ(o.used, o.planned);
    EXPECT_LE(o.speed_err, kSpeedTolerance);
    EXPECT_LE(o.dir_err, kDirTolerance);
    worst_speed = std::max(worst_speed, o.speed_err);
    worst_dir = std::max(worst_dir, o.dir_err);
    reached += o.reached;
    ++by_kicks[o.planned];
  }
  std::printf("KickTo over %d situations: worst speed error %.3g %%, worst direction error %.3g deg; "
              "requested speed reached in %d; plans of 1/2/3 kicks: %d/%d/%d\n",
              kTrials, 100.0 * worst_speed, worst_dir, reached, by_kicks[1], by_kicks[2], by_kicks[3]);
  // Speeds up to ball_speed_max are mostly reachable within three kicks.
  EXPECT_GE(reached, kTrials * 9 / 10);
}

/// Kicks limited to ±60 degrees off the body and to positive power.
sim::Params narrow_kick_params() {
  sim::Params p = quiet_params();
  p.server.minmoment = -60.0;
  p.server.maxmoment = 60.0;
  p.server.minpower = 0.0;
  return p;
}

class NarrowKickTest : public KickToTest {
 protected:
  NarrowKickTest() : KickToTest(narrow_kick_params()) {}
};

TEST_F(NarrowKickTest, PlansHoldWhenKicksPushOnlyForward) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int reached = 0, multi = 0, planned = 0;
  for (int trial = 0; trial < 150; ++trial) {
    random_situation(rng);
    const double speed = 0.3 + 2.0 * u(rng);
    // Every push has a forward part: the ball can only be sent forward.
    const KickTarget target = KickTarget::toward(player().body + sim::deg2rad(100.0 * u(rng) - 50.0));
    if (kick_to(KickArea(sp(), *mover().type), mover(), ball(), target, speed).kicks == 0) continue;
    ++planned;
    const Outcome o = execute(target, speed);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    ASSERT_TRUE(o.kicked);
    EXPECT_FALSE(o.collided);
    EXPECT_EQ(o.used, o.planned);
    EXPECT_LE(o.speed_err, kSpeedTolerance);
    EXPECT_LE(o.dir_err, kDirTolerance);
    reached += o.reached;
    multi += o.planned > 1;
  }
  std::printf("narrow kicks: %d of 150 planned, requested speed reached in %d, %d plans of several kicks\n", planned,
              reached, multi);
  EXPECT_GE(planned, 120);
  EXPECT_GE(multi, 30);  // the ball is brought round in front before the kick away
}

TEST_F(KickToTest, ModerateSpeedsAreAlwaysReached) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    random_situation(rng);
    const double speed = 0.5 + 1.5 * u(rng);
    const KickPlan plan = kick_to(KickArea(sp(), *mover().type), mover(), ball(),
                                  KickTarget::toward(2.0 * sim::kPi * u(rng)), speed);
    EXPECT_TRUE(plan.reached) << "trial " << trial;
    EXPECT_NEAR(plan.speed, speed, 1e-12);
  }
}

TEST_F(KickToTest, TooFastARequestGivesTheFastestReachable) {
  place(kKicker, 0, {0.0, 0.0}, 0.0);
  put_ball({0.6, 0.0});
  const KickArea area(sp(), *mover().type);
  const KickPlan plan = kick_to(area, mover(), ball(), KickTarget::toward(0.0), 5.0);
  EXPECT_FALSE(plan.reached);
  const auto best = max_kick_speeds(area, mover(), ball(), KickTarget::toward(0.0));
  EXPECT_NEAR(plan.speed, best[2], 1e-9);
  EXPECT_GT(plan.speed, 2.5);
}

TEST_F(KickToTest, MaxSpeedsGrowWithTheKicksAndAreReached) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    random_situation(rng);
    const KickArea area(sp(), *mover().type);
    const KickTarget target = KickTarget::toward(2.0 * sim::kPi * u(rng));
    const auto best = max_kick_speeds(area, mover(), ball(), target);
    EXPECT_LE(best[0], best[1]);
    EXPECT_LE(best[1], best[2]);
    for (int n = 0; n < agents::skills::kMaxKicks; ++n) {
      if (best[static_cast<std::size_t>(n)] <= 0.0) continue;
      // Just at the limit: reachable in n + 1 kicks or fewer; a little above: not in n + 1.
      const KickPlan at = kick_to(area, mover(), ball(), target, best[static_cast<std::size_t>(n)] - 1e-9);
      EXPECT_TRUE(at.reached);
      EXPECT_LE(at.kicks, n + 1);
      if (best[static_cast<std::size_t>(n)] < sp().ball_speed_max - 0.01) {
        const KickPlan above = kick_to(area, mover(), ball(), target, best[static_cast<std::size_t>(n)] + 0.01);
        EXPECT_TRUE(!above.reached || above.kicks > n + 1);
      }
    }
  }
}

TEST_F(KickToTest, WaitingPlacesStayOutOfTheOpponentsReach) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int safe_multi = 0;
  for (int trial = 0; trial < 150; ++trial) {
    random_situation(rng);
    // An opponent standing 2.5 to 3.5 m away, on a random side.
    const Vec2 at = Vec2::polar(2.5 + u(rng), 2.0 * sim::kPi * u(rng));
    place(kOpponent, 0, at, 0.0);
    const double speed = 2.2 + 0.8 * u(rng);
    const KickTarget target = KickTarget::toward(2.0 * sim::kPi * u(rng));
    const KickPlan first = kick_to(KickArea(sp(), *mover().type), mover(), ball(), target, speed,
                                   std::vector<Mover>{mover(kOpponent)});
    const Outcome o = execute(target, speed, true);
    ASSERT_TRUE(o.kicked);
    EXPECT_FALSE(o.collided);
    if (first.kicks > 1 && first.safety >= 0.0) {
      ++safe_multi;
      EXPECT_FALSE(o.opponent_touch) << "trial " << trial;
    }
  }
  EXPECT_GT(safe_multi, 30);
}

TEST_F(KickToTest, NoPlanWhenTheBallIsNotKickable) {
  place(kKicker, 0, {0.0, 0.0}, 0.0);
  put_ball({3.0, 0.0});
  const KickPlan plan = kick_to(KickArea(sp(), *mover().type), mover(), ball(), KickTarget::toward(0.0), 1.0);
  EXPECT_EQ(plan.kicks, 0);
}

/// The stadium with its real noise: kick_rand of the types, ball_rand and player_rand.
class NoisyKickTest : public SkillsFixture {
 protected:
  NoisyKickTest() : SkillsFixture(noisy_params()) {
    sim::SimulatorOptions o;
    o.referee_enabled = false;
    sim_ = std::make_unique<sim::Simulator>(params_, sim::generate_player_types(params_, 0), 7, o);
    sim_->connect(sim::Side::Left, 1, false);
    sim_->connect(sim::Side::Right, 1, false);
    sim_->trainer_change_mode(sim::PlayMode::PlayOn);
    park_opponent();
  }
  static sim::Params noisy_params() {
    sim::Params p;
    p.player.random_seed = 12345;
    return p;
  }
};

TEST_F(NoisyKickTest, TheClearancesKeepTheBallThroughNoisyKicks) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kTrials = 300;
  int lost = 0, collided = 0, multi = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const int type = static_cast<int>(rng() % static_cast<unsigned>(type_count()));
    const sim::PlayerType& t = sim().types()[static_cast<std::size_t>(type)];
    place(kKicker, type, {0.0, 0.0}, 360.0 * u(rng) - 180.0, Vec2::polar(0.3 * u(rng), 2.0 * sim::kPi * u(rng)));
    const double near = t.player_size + sp().ball_size + 0.1;
    const double far = t.kickable_area(sp().ball_size) - 0.1;
    put_ball(Vec2::polar(near + (far - near) * u(rng), 2.0 * sim::kPi * u(rng)),
             Vec2::polar(0.8 * u(rng), 2.0 * sim::kPi * u(rng)));
    const KickArea area(sp(), t);
    const KickTarget target = KickTarget::toward(2.0 * sim::kPi * u(rng));
    double speed = 1.5 + 1.5 * u(rng);
    for (int cycle = 0; cycle < 5; ++cycle) {
      const KickPlan plan = kick_to(area, mover(), ball(), target, speed);
      if (plan.kicks == 0) {
        ++lost;
        break;
      }
      if (cycle == 0) {
        multi += plan.kicks > 1;
        speed = plan.speed;
      }
      run(kKicker, plan.first);
      if (player().collided_ball) ++collided;
      if (plan.kicks == 1) break;
    }
  }
  std::printf("noisy KickTo over %d situations (%d of several kicks): ball lost in %d, collisions %d\n", kTrials,
              multi, lost, collided);
  EXPECT_LE(lost, kTrials / 50);
  EXPECT_LE(collided, kTrials / 50);
}

}  // namespace
}  // namespace ball_skills_test
