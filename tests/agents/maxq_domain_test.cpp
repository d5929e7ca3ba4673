// The soccer hierarchy of the `maxq` team (agents/maxq/soccer_domain.hpp): the planner's own
// checks on random states, its race against brute force and against the exact reach model,
// and the choices the planner makes in positions whose answer is known.
#include "agents/maxq/soccer_domain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "agents/maxq/maxq_options.hpp"
#include "agents/maxq/maxq_play.hpp"
#include "agents/maxq/possession_value.hpp"
#include "agents/registry.hpp"
#include "agents/skills/reach.hpp"
#include "planner/domain_checks.hpp"
#include "sim/field.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/rng.hpp"

namespace {

using namespace agents::maxq;
namespace field = sim::field;

const sim::ServerParams& server() {
  static const sim::ServerParams sp;
  return sp;
}

DomainSetup everyone_known() {
  DomainSetup d;
  d.sp = &server();
  for (PlayerInfo& p : d.players) p.known = true;
  d.players[0].goalie = d.players[kOpponentBase].goalie = true;
  d.players[0].reach = d.players[kOpponentBase].reach = 1.6;
  return d;
}

sim::Vec2 random_point(sim::Rng& rng, double inset = 2.0) {
  return {rng.drand(-field::kPitchHalfLength + inset, field::kPitchHalfLength - inset),
          rng.drand(-field::kPitchHalfWidth + inset, field::kPitchHalfWidth - inset)};
}

// A random situation: everyone somewhere, the ball with one of ours (the actor), loose, or
// with one of theirs.
SoccerState random_state(sim::Rng& rng, DomainSetup& d) {
  SoccerState s;
  for (Spot& p : s.pos) p = random_point(rng);
  s.pos[0] = {-50.0, rng.drand(-5.0, 5.0)};
  s.pos[kOpponentBase] = {50.0, rng.drand(-5.0, 5.0)};
  s.actor = 1 + rng.irand(sim::kTeamSize - 1);
  const int kind = rng.irand(3);
  if (kind == 0) {
    s.holder = s.actor;
    s.ball = s.pos[static_cast<std::size_t>(s.actor)];
    s.phase = Phase::Ours;
  } else {
    s.ball = random_point(rng);
    s.holder = kind == 2 ? kOpponentBase + 1 + rng.irand(sim::kTeamSize - 1) : -1;
    if (s.holder >= 0) s.ball = s.pos[static_cast<std::size_t>(s.holder)];
    s.phase = rng.bernoulli(0.5) ? Phase::Ours : Phase::Theirs;
    if (s.holder >= 0) s.phase = Phase::Theirs;
    RootFacts& r = d.root;
    r.actor_cycles = 1 + rng.irand(30);
    r.actor_point = random_point(rng);
    r.mate = 1 + rng.irand(sim::kTeamSize - 1);
    r.mate_cycles = 1 + rng.irand(30);
    r.mate_point = random_point(rng);
    r.opp_cycles = 1 + rng.irand(30);
    r.opp_point = random_point(rng);
    r.may_intercept = rng.bernoulli(0.5);
    r.may_block = rng.bernoulli(0.5);
    r.block_point = random_point(rng);
    r.block_cycles = 1 + rng.irand(20);
    r.may_mark = rng.bernoulli(0.5);
    r.man = random_point(rng);
    r.mark_cycles = 1 + rng.irand(20);
  }
  s.key = SoccerDomain::hash(s);
  return s;
}

TEST(MaxqDomain, PassesThePlannersChecksOnRandomStates) {
  sim::Rng rng(11, 0);
  int checked = 0;
  for (int i = 0; i < 150; ++i) {
    DomainSetup d = everyone_known();
    const SoccerState s = random_state(rng, d);
    SoccerDomain domain;
    domain.begin(d);
    // The heuristic and every reward are within a goal's worth.
    const auto errors = planner::check_domain(domain, {s}, 1.0, 2);
    ASSERT_TRUE(errors.empty()) << "state " << i << ": " << errors.front();
    ++checked;
  }
  EXPECT_EQ(checked, 150);
}

TEST(MaxqDomain, CheckFindsWeightsThatDoNotSumToOne) {
  // The check itself can fail: a domain whose completion loses weight is caught.
  struct Leaky : SoccerDomain {
    void completion(planner::TaskRef t, const State& s, planner::TaskRef child, const planner::CompletionRequest& r,
                    std::vector<planner::Weighted<State>>& out) const {
      SoccerDomain::completion(t, s, child, r, out);
      if (t.kind == kAttack) out.back().weight *= 0.5;
    }
  };
  sim::Rng rng(12, 0);
  DomainSetup d = everyone_known();
  SoccerState s = random_state(rng, d);
  s.holder = s.actor;
  s.ball = s.pos[static_cast<std::size_t>(s.actor)];
  s.phase = Phase::Ours;
  s.key = SoccerDomain::hash(s);
  Leaky leaky;
  leaky.begin(d);
  EXPECT_FALSE(planner::check_domain(leaky, {s}, 1.0, 1).empty());
}

TEST(MaxqDomain, RewardsAndHeuristicStayWithinAGoal) {
  sim::Rng rng(13, 0);
  for (int i = 0; i < 200; ++i) {
    DomainSetup d = everyone_known();
    const SoccerState s = random_state(rng, d);
    SoccerDomain domain;
    domain.begin(d);
    for (int b = 0; b < kBehaviours; ++b) {
      const Macro& m = domain.macro(s, b);
      if (!m.applicable) continue;
      ASSERT_LE(std::fabs(m.reward), 1.0) << "behaviour " << b;
      ASSERT_GE(m.p, 0.0);
      ASSERT_LE(m.p, 1.0);
    }
    EXPECT_LE(std::fabs(domain.heuristic({kAttack, 0}, s)), kMaxPossessionValue);
  }
}

// The skipping search of first_reach gives what a cycle-by-cycle search does.
TEST(MaxqRace, FirstReachEqualsTheCycleByCycleSearch) {
  sim::Rng rng(21, 0);
  int reached = 0;
  for (int i = 0; i < 3000; ++i) {
    const sim::Vec2 from = random_point(rng, 5.0);
    const sim::Vec2 vel = sim::Vec2::polar(rng.drand(0.3, 3.0), rng.drand(-3.14, 3.14));
    const BallPath path = ball_path(from, vel, 0.94, 7.01);
    const Racer r{random_point(rng), rng.drand(0.9, 1.2), rng.drand(0.9, 1.6), rng.irand(2)};
    int brute = kNever;
    const int last = std::min(kPathCycles, path.out == kNever ? kPathCycles : path.out - 1);
    for (int t = 1; t <= last && brute == kNever; ++t) {
      const double run = r.reach + r.speed * std::max(0, t - r.delay);
      if ((path.at[static_cast<std::size_t>(t)] - r.pos).r() <= run) brute = t;
    }
    const int got = first_reach(path, r);
    if (brute != kNever) {
      ++reached;
      ASSERT_EQ(got, brute) << "case " << i;
    } else {
      ASSERT_TRUE(got == kNever || got > last) << "case " << i;
    }
  }
  EXPECT_GT(reached, 300);
}

// The reachable-state check never prunes what a player really reaches: the exact reach model
// (skills::reach, the server's noise-free body physics cycle by cycle) brings players from
// rest, facing anywhere, to random points; each arrival passes the check in its cycles.
TEST(MaxqRace, ReachableCheckNeverPrunesAReachedState) {
  const sim::PlayerType type;
  sim::Rng rng(22, 0);
  DomainSetup d = everyone_known();
  d.players[3].speed = type.player_speed_max;
  d.players[3].reach = type.kickable_area(server().ball_size);
  SoccerDomain domain;
  domain.begin(d);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    agents::skills::Mover m;
    m.pos = random_point(rng, 10.0);
    m.body = rng.drand(-3.14, 3.14);
    m.type = &type;
    const sim::Vec2 point = m.pos + sim::Vec2::polar(rng.drand(1.0, 25.0), rng.drand(-3.14, 3.14));
    const agents::skills::Reach r =
        agents::skills::reach(m, {point, type.kickable_area(server().ball_size)}, server());
    if (!r.reachable()) continue;
    SoccerState s;
    s.pos[3] = m.pos;
    EXPECT_TRUE(domain.reachable(s, 3, point, r.cycles)) << "case " << i << " in " << r.cycles << " cycles";
    // And the check does prune: a cycle fewer than the distance allows at top speed fails.
    const double gap = (point - m.pos).r() - d.players[3].reach;
    if (gap > 2.0 * type.player_speed_max) {
      EXPECT_FALSE(domain.reachable(s, 3, point, static_cast<int>(gap / type.player_speed_max) - 1));
    }
    ++checked;
  }
  EXPECT_GT(checked, 350);
}

TEST(MaxqRace, ProbabilityRisesWithTheAdvantage) {
  double last = 0.0;
  for (int adv = -12; adv <= 12; ++adv) {
    const double p = race_probability(adv);
    EXPECT_GE(p, last) << adv;
    last = p;
  }
  EXPECT_EQ(race_probability(advantage(3, kNever)), 1.0);
  EXPECT_EQ(race_probability(advantage(kNever, 3)), 0.0);
  EXPECT_LT(race_probability(0), 0.5);
  // A ball at the feet: kept as the margin grows, certain beyond the sure lead.
  last = 0.0;
  for (int margin = -12; margin <= 12; ++margin) {
    EXPECT_GE(keep_probability(margin), last) << margin;
    last = keep_probability(margin);
  }
  EXPECT_EQ(keep_probability(kSureLead), 1.0);
  EXPECT_EQ(keep_probability(-kSureLead), 0.0);
  EXPECT_LT(keep_probability(-2), 0.1);  // an opponent there first: mostly lost (no floor of the pass fit)
  EXPECT_LT(keep_probability(-2), race_probability(-2));
  EXPECT_GT(race_probability(3), 0.85);
}

// --- decisions in positions whose answer is known ---------------------------------------

// Our player 9 with the ball; everyone else far away unless placed.
PlannedSituation holder_at(sim::Vec2 ball) {
  PlannedSituation ps;
  ps.setup = everyone_known();
  ps.setup.attack_depth = 3;
  for (int i = 0; i < kPlayers; ++i) ps.setup.players[static_cast<std::size_t>(i)].known = false;
  SoccerState& s = ps.root;
  s.actor = s.holder = 8;
  s.ball = ball;
  s.phase = Phase::Ours;
  s.pos[8] = ball;
  ps.setup.players[8].known = true;
  return ps;
}
void place(PlannedSituation& ps, int i, sim::Vec2 p) {
  ps.root.pos[static_cast<std::size_t>(i)] = p;
  ps.setup.players[static_cast<std::size_t>(i)].known = true;
}
// A decision of planners made for it (nothing kept from an earlier one).
Plan fresh_plan(const PlannedSituation& ps, const MaxqOptions& o) { return Planners().plan(ps, o); }

std::string name_of(int b) {
  if (b < kPassBase) return "shoot";
  if (b < kDribbleBase) return "pass to " + std::to_string((b - kPassBase) / kLeads + 1);
  if (b < kHold) return "dribble";
  return "behaviour " + std::to_string(b);
}

TEST(MaxqDecision, ShootsPastAGoalieOutOfPositionWhenPressed) {
  PlannedSituation ps = holder_at({42.0, -3.0});
  place(ps, kOpponentBase, {51.0, -4.5});     // their goalie at the near post
  place(ps, kOpponentBase + 4, {43.2, -2.6});  // two defenders on the ball
  place(ps, kOpponentBase + 5, {42.0, -1.7});
  ps.root.key = SoccerDomain::hash(ps.root);
  Planners planners;
  for (const Search search : {Search::BestFirst, Search::MaxqOp}) {
    MaxqOptions o;
    o.search = search;
    const Plan p = planners.plan(ps, o);
    EXPECT_LT(p.behaviour, kPassBase) << name_of(p.behaviour);
    EXPECT_GT(p.value, 0.5);
    // At the far post, away from the goalie.
    EXPECT_GT(planners.domain().macro(ps.root, p.behaviour).target.y, 0.0);
  }
}

TEST(MaxqDecision, PassesToTheFreeForwardWhenPressedInMidfield) {
  PlannedSituation ps = holder_at({0.0, 0.0});
  place(ps, kOpponentBase + 5, {1.5, 0.5});   // pressed from in front
  place(ps, kOpponentBase + 6, {-1.0, 1.5});  // and from behind
  place(ps, 10, {18.0, -8.0});                // our forward 11 free ahead
  place(ps, kOpponentBase, {50.0, 0.0});
  ps.root.key = SoccerDomain::hash(ps.root);
  Planners planners;
  const Plan p = planners.plan(ps, MaxqOptions{});
  // A pass, or a clear that the forward wins: the ball goes to number 11, most likely kept.
  ASSERT_GE(p.behaviour, kPassBase);
  const Macro& m = planners.domain().macro(ps.root, p.behaviour);
  EXPECT_EQ(m.next_holder, 10) << name_of(p.behaviour);
  EXPECT_GT(m.p, 0.8);
}

// Depth 2 sees the receiver's shot (the virtual agent): a pass to a forward free in front of a
// goal its goalie has left is worth that forward's shot, where depth 1 sees only the
// possession value at the reception.
TEST(MaxqDecision, DeeperSearchValuesTheReceiversShot) {
  PlannedSituation ps = holder_at({30.0, -25.0});
  place(ps, kOpponentBase, {51.0, -6.0});       // the goalie at the near post
  place(ps, kOpponentBase + 2, {36.0, -18.0});  // defenders on the line from the ball to the goal
  place(ps, kOpponentBase + 3, {38.0, -16.0});
  place(ps, kOpponentBase + 4, {44.0, -14.0});  // the last defender, far from 10: he is onside
  place(ps, 9, {34.0, 8.0});                    // our 10, free in front of goal
  ps.root.key = SoccerDomain::hash(ps.root);
  Planners planners;
  MaxqOptions o;
  o.depth = 2;
  ps.setup.attack_depth = 2;
  const Plan deep = planners.plan(ps, o);
  ASSERT_GE(deep.behaviour, kPassBase);
  EXPECT_EQ((deep.behaviour - kPassBase) / kLeads, 9) << name_of(deep.behaviour);
  o.depth = 1;
  ps.setup.attack_depth = 1;
  const Plan shallow = planners.plan(ps, o);
  EXPECT_GT(deep.value, shallow.value + 0.2);
}

TEST(MaxqDecision, SameInputSameChoiceAndBudgetsAreCounts) {
  PlannedSituation ps = holder_at({10.0, 5.0});
  sim::Rng rng(31, 0);
  for (int i = 0; i < kPlayers; ++i)
    if (i != 8) place(ps, i, random_point(rng));
  ps.root.key = SoccerDomain::hash(ps.root);
  MaxqOptions o;
  o.nodes = 4;
  const Plan pa = fresh_plan(ps, o), pb = fresh_plan(ps, o);
  EXPECT_EQ(pa.behaviour, pb.behaviour);
  EXPECT_EQ(pa.value, pb.value);
  EXPECT_EQ(pa.models, pb.models);
  // A larger node budget computes more models.
  o.nodes = 32;
  EXPECT_GT(fresh_plan(ps, o).models, pa.models);
  // Planners kept from decision to decision (as the agent keeps them) decide as fresh ones.
  Planners kept;
  for (const int nodes : {4, 32, 4}) {
    o.nodes = nodes;
    const Plan fresh = fresh_plan(ps, o), again = kept.plan(ps, o);
    EXPECT_EQ(fresh.behaviour, again.behaviour);
    EXPECT_EQ(fresh.value, again.value);
    EXPECT_EQ(fresh.models, again.models);
  }
}

// --- the team's options ---------------------------------------------------------------

TEST(MaxqOptions, ParsesEachOptionAndRejectsBadOnes) {
  const MaxqOptions o = parse_maxq_options("depth=2,nodes=500,search=maxq-op");
  EXPECT_EQ(o.depth, 2);
  EXPECT_EQ(o.nodes, 500);
  EXPECT_EQ(o.search, Search::MaxqOp);
  EXPECT_EQ(parse_maxq_options("").depth, MaxqOptions{}.depth);
  for (const char* bad : {"depth=5", "depth=0", "depth=x", "nodes=-1", "search=uct", "depth", "=3", "speed=3", "depth=3,",
                          "depth=3,,nodes=2", "depth=2x"})
    EXPECT_THROW(parse_maxq_options(bad), std::invalid_argument) << bad;
}

TEST(MaxqOptions, TeamNamesCarryOptionsAndBadOnesAreNamed) {
  EXPECT_EQ(agents::make_team("maxq:depth=2,search=maxq-op")->name(), "maxq");
  EXPECT_EQ(agents::make_team("maxq")->name(), "maxq");
  try {
    agents::make_team("maxq:depth=7");
    FAIL() << "no error";
  } catch (const agents::UnknownTeam& e) {
    EXPECT_NE(std::string(e.what()).find("maxq:depth=7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth"), std::string::npos) << e.what();
  }
  EXPECT_THROW(agents::make_team("rules:depth=3"), agents::UnknownTeam);
  EXPECT_THROW(agents::make_team("maxq:"), agents::UnknownTeam);
}

}  // namespace
