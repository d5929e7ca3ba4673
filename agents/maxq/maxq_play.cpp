#include "agents/maxq/maxq_play.hpp"

#include <algorithm>

#include "agents/rules/plays.hpp"
#include "agents/rules/thresholds.hpp"
#include "agents/skills/catch_area.hpp"
#include "agents/team_play/formation.hpp"
#include "agents/team_play/set_play.hpp"

namespace agents::maxq {
namespace {

/// Opponents unseen for longer than this are left out of the plan; teammates unseen for
/// longer are not passed to (rules: kMaxReceiverAge).
constexpr int kOpponentMaxAge = 10;

/// Options a plan view keeps (the chosen one and the best alternatives).
constexpr std::size_t kViewOptions = 5;

int cycles_of(int skills_cycles) { return skills_cycles == skills::kUnreachable ? kNever : skills_cycles; }

// A player believed on the ball now (seen lately within its kickable area and a little).
bool on_ball(const world_model::OwnFrame& f, const world_model::PlayerView& p) {
  if (!p.enabled || p.age > 3) return false;
  return (p.pos - f.ball).r() <= p.kickable_area(f.sp().ball_size) + 0.3;
}

}  // namespace

PlannedSituation plan_input(const rules::Context& c, int depth) {
  const world_model::OwnFrame& f = c.f;
  const sim::ServerParams& sp = f.sp();
  PlannedSituation ps;
  DomainSetup& d = ps.setup;
  SoccerState& s = ps.root;
  d.sp = &sp;
  d.attack_depth = depth;
  for (int i = 0; i < kPlayers; ++i) {
    const bool mate = i < kOpponentBase;
    const world_model::PlayerView& p = mate ? f.mates[static_cast<std::size_t>(i)] : f.opps[static_cast<std::size_t>(i - kOpponentBase)];
    PlayerInfo& info = d.players[static_cast<std::size_t>(i)];
    const bool self = mate && p.unum == f.self_unum;
    info.known = p.enabled && p.type != nullptr && (self || p.age <= (mate ? rules::kMaxReceiverAge : kOpponentMaxAge));
    if (!info.known) continue;
    info = player_info(*p.type, p.goalie, !mate, p.age, sp);
    s.pos[static_cast<std::size_t>(i)] = p.pos;
  }
  // Opponents not seen lately are assumed where a team of our formation would stand, their
  // goalie in front of its goal: a shot is not planned past a goalie nobody looked at (the
  // number of a far player is not seen, so a goalie is often known only as "a player").
  bool goalie_known = false;
  for (int i = kOpponentBase; i < kPlayers; ++i)
    goalie_known = goalie_known || (d.players[static_cast<std::size_t>(i)].known && d.players[static_cast<std::size_t>(i)].goalie);
  const sim::PlayerType& default_type = f.input->type(0);
  for (int i = kOpponentBase; i < kPlayers; ++i) {
    PlayerInfo& info = d.players[static_cast<std::size_t>(i)];
    if (info.known) continue;
    const int unum = i - kOpponentBase + 1;
    const bool goalie = unum == 1 && !goalie_known;
    info = player_info(default_type, goalie, true, kOpponentMaxAge, sp);
    s.pos[static_cast<std::size_t>(i)] = -team_play::home_position(unum, -f.ball, team_play::Layout::Defend);
  }
  const int me = f.self_unum - 1;
  s.actor = me;
  s.ball = f.ball;
  s.holder = -1;
  if (f.kickable(c.me()) && c.memory.locked_taker != f.self_unum) {
    s.holder = me;
    s.phase = Phase::Ours;
  } else {
    for (const world_model::PlayerView& p : f.opps)
      if (s.holder < 0 && on_ball(f, p)) s.holder = kOpponentBase + p.unum - 1;
    for (const world_model::PlayerView& p : f.mates)
      if (s.holder < 0 && p.unum != f.self_unum && on_ball(f, p)) s.holder = p.unum - 1;
    s.phase = s.holder >= kOpponentBase ? Phase::Theirs
              : s.holder >= 0           ? Phase::Ours
              : c.we_control()          ? Phase::Ours
                                        : Phase::Theirs;
  }

  // The real ball's race, from the interception table (the holder's own is not needed).
  RootFacts& r = d.root;
  if (s.holder != me) {
    const skills::Interception& mine = c.self_intercept();
    r.actor_cycles = cycles_of(mine.cycles);
    r.actor_point = mine.point;
  }
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    if (unum == f.self_unum || unum == c.memory.locked_taker) continue;
    const skills::Interception& it = c.intercept_of(unum - 1);
    if (!it.reachable() || (unum == 1 && !team_play::in_own_penalty_area(it.point, 0.5))) continue;
    if (r.mate < 0 || it.cycles < r.mate_cycles) r.mate = unum - 1, r.mate_cycles = it.cycles, r.mate_point = it.point;
  }
  if (c.fastest_opp() >= 0) {
    r.opp_cycles = cycles_of(c.fastest_opp_cycles());
    r.opp_point = c.intercept_of(c.fastest_opp()).point;
  } else {
    r.opp_point = f.ball;
  }
  r.may_intercept = c.fastest_mate() == f.self_unum;
  const sim::Vec2 at = c.lighthouse();
  if (!c.we_control() && at.x < rules::kBlockZoneX && rules::second_fastest_mate(c) == f.self_unum) {
    r.may_block = true;
    r.block_point = rules::block_point(c);
    r.block_cycles = cycles_to({c.me().pos, d.players[static_cast<std::size_t>(me)].speed,
                                d.players[static_cast<std::size_t>(me)].reach, 1},
                               r.block_point);
  }
  if (!c.we_control() && team_play::role_of(f.self_unum).line == team_play::Line::Defender && at.x < rules::kMarkZoneX) {
    if (const auto m = rules::marking(c)) {
      r.may_mark = true;
      r.man = m->man;
      r.mark_cycles = cycles_to({c.me().pos, d.players[static_cast<std::size_t>(me)].speed, 0.7, 1}, m->place);
    }
  }
  // Off the ball the choice (go for the ball, or keep one's place) is valued one step ahead:
  // the depth of the search is spent on the ball holder's chains.
  if (s.holder != me) d.attack_depth = 1;
  s.key = SoccerDomain::hash(s);
  return ps;
}

namespace {

planner::BestFirst<SoccerDomain>::Options best_first_options(const MaxqOptions& options) {
  planner::BestFirst<SoccerDomain>::Options o;
  o.max_search_node = options.nodes;
  return o;
}
planner::MaxqOp<SoccerDomain>::Options maxq_op_options(const MaxqOptions& options) {
  planner::MaxqOp<SoccerDomain>::Options o;
  o.refresh_probability = 0.0;  // the searches here draw nothing
  o.max_evaluations = static_cast<std::int64_t>(options.nodes) * kEvaluationsPerNode;
  return o;
}

}  // namespace

Plan Planners::plan(const PlannedSituation& situation, const MaxqOptions& options) {
  domain_.begin(situation.setup);
  if (!rng_) rng_ = std::make_unique<planner::SplitMix64Source>(0);
  // MaxSearchStep is the situation's: the holder's depth, or 1 off the ball.
  auto bf_options = best_first_options(options);
  bf_options.max_search_step = situation.setup.attack_depth;
  Plan p;
  if (options.search == Search::BestFirst) {
    if (!best_first_ || best_first_->options().max_search_node != bf_options.max_search_node ||
        best_first_->options().max_search_step != bf_options.max_search_step)
      best_first_ = std::make_unique<planner::BestFirst<SoccerDomain>>(domain_, bf_options, *rng_);
    best_first_->clear();
    const auto e = best_first_->evaluate(domain_.root(), situation.root);
    p.behaviour = e.action;
    p.value = e.value;
    // Root is searched at level 0; the Attack or Defense search inside it at level 1.
    p.choices = best_first_->root_choices(1);
  } else {
    if (!maxq_op_ || made_for_.nodes != options.nodes)
      maxq_op_ = std::make_unique<planner::MaxqOp<SoccerDomain>>(domain_, maxq_op_options(options), *rng_);
    maxq_op_->clear();
    const auto e = maxq_op_->evaluate(domain_.root(), situation.root);
    p.behaviour = e.action;
    p.value = e.value;
  }
  made_for_ = options;
  p.models = domain_.models();
  return p;
}

std::string behaviour_name(int b) {
  if (b >= kShootBase && b < kPassBase) return "shot";
  if (b >= kPassBase && b < kDribbleBase) return "pass " + std::to_string((b - kPassBase) / kLeads + 1);
  if (b >= kDribbleBase && b < kHold) return "dribble";
  switch (b) {
    case kHold: return "hold";
    case kClear: return "clear";
    case kIntercept: return "intercept";
    case kPosition: return "position";
    case kBlock: return "block";
    case kMark: return "mark";
    case kFormation: return "formation";
    default: return "none";
  }
}

std::optional<sim::Command> carry_out(const rules::Context& c, int b, const Macro& m) {
  const bool pressed = c.fastest_opp_cycles() <= rules::kPressedCycles;
  if (b >= kShootBase && b < kPassBase) return c.kick_to(m.target, c.max_speed(m.target, pressed ? 1 : 2));
  if (b >= kPassBase && b < kDribbleBase) return c.kick_to(m.target, std::min(m.speed, c.max_speed(m.target, 2)));
  if (b >= kDribbleBase && b < kHold) {
    if (auto d = c.dribble(m.direction)) return d;
    return c.hold();
  }
  switch (b) {
    case kHold: return c.hold();
    case kClear: return c.kick_to(m.target, c.max_speed(m.target, pressed ? 1 : 2));
    case kIntercept: return c.intercept();
    case kBlock: return rules::block(c);
    case kMark:
      if (auto mk = rules::mark(c)) return mk;
      return rules::go_home(c);
    default: return rules::go_home(c);
  }
}

std::optional<sim::Command> MaxqChooser::play_on(const rules::Context& c) {
  const std::int64_t start = thread_cpu_ns();
  std::optional<sim::Command> cmd = decide(c);
  times_.add(thread_cpu_ns() - start);
  return cmd;
}

void MaxqChooser::record_view(const rules::Context& c, const PlannedSituation& ps) {
  const SoccerDomain& d = planners_.domain();
  const double sign = c.f.sign;
  view_.unum = c.me().unum;
  view_.holder = ps.root.holder == ps.root.actor;
  view_.from = (view_.holder ? ps.root.ball : c.me().pos) * sign;
  view_.options.clear();
  std::vector<std::pair<int, double>> choices = last_.choices;
  if (choices.empty() && last_.behaviour >= 0) choices.emplace_back(last_.behaviour, last_.value);
  std::stable_sort(choices.begin(), choices.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (choices.size() > kViewOptions) choices.resize(kViewOptions);  // the chosen one is the first
  for (const auto& [b, q] : choices) {
    if (b < 0 || q <= -1e5) continue;  // inapplicable
    const Macro& m = d.macro(ps.root, b);
    PlanView::Option o;
    o.kind = b < kPassBase ? PlanView::Option::Kind::Shot
             : b < kDribbleBase ? PlanView::Option::Kind::Pass
             : b < kHold ? PlanView::Option::Kind::Dribble
                         : PlanView::Option::Kind::Other;
    o.label = behaviour_name(b);
    const sim::Vec2 to = o.kind == PlanView::Option::Kind::Other ? (m.p > 0.0 ? m.point : ps.root.ball) : m.target;
    o.to = to * sign;
    o.value = q;
    o.chosen = b == last_.behaviour;
    view_.options.push_back(o);
  }
}

std::optional<sim::Command> MaxqChooser::decide(const rules::Context& c) {
  if (c.memory.locked_taker == c.me().unum) return rules::go_home(c);
  const PlannedSituation ps = plan_input(c, options_.depth);
  last_ = planners_.plan(ps, options_);
  record_view(c, ps);
  if (last_.behaviour < 0) return rules::go_home(c);
  // The hold that has lasted too long (the referee would move play on) is not taken again.
  if (last_.behaviour == kHold && c.memory.hold_cycles >= rules::kMaxHoldCycles) return c.clear();
  return carry_out(c, last_.behaviour, planners_.domain().macro(ps.root, last_.behaviour));
}

}  // namespace agents::maxq
