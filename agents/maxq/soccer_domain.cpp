#include "agents/maxq/soccer_domain.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "agents/maxq/possession_value.hpp"
#include "agents/skills/catch_area.hpp"
#include "sim/field.hpp"

namespace agents::maxq {
namespace {

namespace field = sim::field;
using planner::TaskRef;

/// The reward of a goal, and of every cycle a macro takes (a faster attack is worth more).
constexpr double kGoalReward = 1.0;
constexpr double kCycleCost = 0.002;
/// Shots: considered within this distance of the goal centre, at this first speed, at
/// targets this far inside the posts.
constexpr double kShootRange = 35.0;
constexpr double kShotSpeed = 2.6;
constexpr double kShotPostMargin = 0.8;
/// Passes: as the rules team plays them (agents/rules/thresholds.hpp), the speed capped at
/// what two kicks give.
constexpr double kMinPassDistance = 4.0;
constexpr double kMaxPassDistance = 35.0;
constexpr double kPassEndSpeed = 0.9;
constexpr double kMaxKickSpeed = 2.7;
constexpr sim::Vec2 kLeadOffsets[kLeads] = {{0.0, 0.0}, {4.0, 0.0}, {8.0, 0.0}, {2.5, 3.0},
                                            {2.5, -3.0}, {6.0, 5.0}, {6.0, -5.0}};
/// Dribbles: directions (degrees, own frame), cycles of one macro, and the pace of a
/// kick-and-run as a share of top speed.
constexpr double kDribbleDirections[kDribbles] = {0.0, 30.0, -30.0, 60.0, -60.0, 90.0, -90.0, 180.0};
constexpr int kDribbleCycles = 6;
constexpr double kDribblePace = 0.65;
/// Hold: cycles one hold keeps the ball.
constexpr int kHoldCycles = 2;
/// Clears: directions tried (degrees, own frame) at the top kick speed.
constexpr double kClearDirections[] = {0.0, 30.0, -30.0, 60.0, -60.0};
/// Points on the pitch a planned ball must stay inside by (m).
constexpr double kPitchInset = 1.0;
/// The opponents' run in a planned macro: the two nearest the ball run at it (stopping this
/// far from it), the others cover this share of their run towards it.
constexpr double kChaseStop = 1.0;
constexpr double kShiftShare = 0.3;
/// Pressing wins a ball half as often as the race says; marking cuts a pass to the man with
/// this share of the race's probability (the share of passes that go to him).
constexpr double kBlockWin = 0.5;
constexpr double kMarkShare = 0.25;
/// The mark's race: the pass to the man takes this many cycles.
constexpr int kMarkPassCycles = 8;

constexpr int kBehaviourIndexBase = 3;

bool inside(sim::Vec2 p, double inset) {
  return std::fabs(p.x) <= field::kPitchHalfLength - inset && std::fabs(p.y) <= field::kPitchHalfWidth - inset;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}
std::uint64_t bits(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

bool ball_behaviour(int b) { return b < kIntercept; }

// A state's key is the hash of the root state and of the macro steps that led to it (a
// planned state is a function of those): cheap, and distinct wherever the contents are.
constexpr std::uint64_t kOverTag = 0x4f766572ull, kFinishedTag = 0x46696e69ull;

SoccerState over(const SoccerState& s) {
  SoccerState n = s;
  n.phase = Phase::Over;
  n.finished = -1;
  n.key = mix(s.key, kOverTag);
  return n;
}

}  // namespace

void SoccerDomain::begin(const DomainSetup& setup) {
  setup_ = setup;
  if (cache_.empty()) cache_.resize(2048);
  if (++generation_ == 0) {  // wrapped: clear the stamps
    for (Slot& sl : cache_) sl.generation = 0;
    generation_ = 1;
  }
  models_ = 0;
}

std::uint64_t SoccerDomain::hash(const State& s) {
  std::uint64_t h = 0x243f6a8885a308d3ull;
  for (const Spot& p : s.pos) h = mix(mix(h, bits(p.x)), bits(p.y));
  h = mix(mix(h, bits(s.ball.x)), bits(s.ball.y));
  h = mix(h, static_cast<std::uint64_t>(s.holder + 1) | static_cast<std::uint64_t>(s.actor) << 8 |
                 static_cast<std::uint64_t>(s.phase) << 16 | static_cast<std::uint64_t>(s.finished + 1) << 24 |
                 static_cast<std::uint64_t>(s.cycle) << 40);
  return h;
}

int SoccerDomain::task_index(TaskRef t) const {
  switch (t.kind) {
    case kRoot: return 0;
    case kAttack: return 1;
    case kDefense: return 2;
    case kBehaviour: return kBehaviourIndexBase + t.arg;
    case kKickTo:
    case kNavTo: return kBehaviourIndexBase + kBehaviours + t.arg;
    default: return kBehaviourIndexBase + 2 * kBehaviours + t.arg;
  }
}

PlayerInfo player_info(const sim::PlayerType& type, bool goalie, bool opponent, int age, const sim::ServerParams& sp) {
  PlayerInfo info;
  info.known = true;
  info.goalie = goalie;
  info.speed = type.player_speed_max;
  info.reach = type.kickable_area(sp.ball_size);
  if (goalie) info.reach = std::max(info.reach, skills::sure_catch_reach(type, sp));
  info.delay = opponent && age > 0 ? 0 : 1;
  return info;
}

Racer SoccerDomain::racer(const State& s, int i) const {
  const PlayerInfo& info = setup_.players[static_cast<std::size_t>(i)];
  return {s.pos[static_cast<std::size_t>(i)], info.speed, info.reach, info.delay};
}

bool SoccerDomain::reachable(const State& s, int i, sim::Vec2 point, int cycles) const {
  const PlayerInfo& info = setup_.players[static_cast<std::size_t>(i)];
  const double gap = (point - s.pos[static_cast<std::size_t>(i)]).r() - info.reach;
  return gap <= info.speed * cycles + 1e-9;
}

double SoccerDomain::offside_x(const State& s) const {
  double first = 0.0, second = 0.0;
  for (int i = kOpponentBase; i < kPlayers; ++i) {
    if (!setup_.players[static_cast<std::size_t>(i)].known) continue;
    const double x = s.pos[static_cast<std::size_t>(i)].x;
    if (x > first) second = first, first = x;
    else if (x > second) second = x;
  }
  return std::max(second, s.ball.x);
}

int SoccerDomain::opponents_reach(const State& s, const BallPath& path, int* who, int limit) const {
  int best = kNever;
  for (int i = kOpponentBase; i < kPlayers; ++i) {
    if (!setup_.players[static_cast<std::size_t>(i)].known) continue;
    // Only a player faster than the best so far matters.
    const int t = first_reach(path, racer(s, i), best == kNever ? limit : best - 1);
    if (t < best) {
      best = t;
      if (who != nullptr) *who = i;
    }
  }
  return best;
}

SoccerState SoccerDomain::advance(const State& s, int holder, sim::Vec2 point, int cycles) const {
  State n = s;
  n.finished = -1;
  n.holder = n.actor = holder;
  n.ball = point;
  n.pos[static_cast<std::size_t>(holder)] = point;
  n.cycle = s.cycle + cycles;
  n.key = mix(mix(mix(s.key, static_cast<std::uint64_t>(holder) << 32 | static_cast<std::uint32_t>(cycles)), bits(point.x)),
              bits(point.y));
  n.phase = Phase::Ours;
  // The two opponents nearest the new ball run at it.
  int near[2] = {-1, -1};
  double dist[2] = {1e9, 1e9};
  for (int i = kOpponentBase; i < kPlayers; ++i) {
    if (!setup_.players[static_cast<std::size_t>(i)].known) continue;
    const double d = (s.pos[static_cast<std::size_t>(i)] - point).r();
    if (d < dist[0]) {
      near[1] = near[0], dist[1] = dist[0];
      near[0] = i, dist[0] = d;
    } else if (d < dist[1]) {
      near[1] = i, dist[1] = d;
    }
  }
  for (int i = kOpponentBase; i < kPlayers; ++i) {
    const PlayerInfo& info = setup_.players[static_cast<std::size_t>(i)];
    if (!info.known) continue;
    const sim::Vec2 p = n.pos[static_cast<std::size_t>(i)];
    const sim::Vec2 to = point - p;
    const double d = to.r();
    if (d < 1e-9) continue;
    const double run = info.speed * std::max(0, cycles - info.delay);
    const bool chases = i == near[0] || i == near[1];
    const double step = chases ? std::min(run, std::max(0.0, d - kChaseStop)) : std::min(run * kShiftShare, d);
    n.pos[static_cast<std::size_t>(i)] = p + to * (step / d);
  }
  return n;
}

const Macro& SoccerDomain::macro(const State& s, int b) const {
  const std::size_t mask = cache_.size() - 1;
  std::size_t i = static_cast<std::size_t>(mix(s.key, static_cast<std::uint64_t>(b))) & mask;
  for (std::size_t probe = 0; probe < 8; ++probe, i = (i + 1) & mask) {
    Slot& sl = cache_[i];
    if (sl.generation == generation_ && sl.key == s.key && sl.b == b) return sl.macro;
    if (sl.generation != generation_) {
      sl.generation = generation_;
      sl.key = s.key;
      sl.b = b;
      sl.macro = compute(s, b);
      ++models_;
      return sl.macro;
    }
  }
  // A full neighbourhood: the first slot is taken over.
  Slot& sl = cache_[static_cast<std::size_t>(mix(s.key, static_cast<std::uint64_t>(b))) & mask];
  sl.key = s.key;
  sl.b = b;
  sl.macro = compute(s, b);
  ++models_;
  return sl.macro;
}

Macro SoccerDomain::compute(const State& s, int b) const {
  if (s.phase == Phase::Over) return {};
  if (ball_behaviour(b)) {
    if (s.phase != Phase::Ours || s.holder != s.actor) return {};
    if (b < kPassBase) return shoot(s, b - kShootBase);
    if (b < kDribbleBase) return pass(s, (b - kPassBase) / kLeads, (b - kPassBase) % kLeads);
    if (b < kHold) return dribble(s, b - kDribbleBase);
    if (b == kHold) return hold(s);
    return clear(s);
  }
  return off_ball(s, b);
}

Macro SoccerDomain::shoot(const State& s, int t) const {
  const sim::ServerParams& sp = *setup_.sp;
  const sim::Vec2 goal{field::kPitchHalfLength, 0.0};
  Macro m;
  if ((goal - s.ball).r() > kShootRange) return m;
  const double half = sp.goal_width / 2.0 - kShotPostMargin;
  m.target = {field::kPitchHalfLength, -half + 2.0 * half * t / (kShots - 1)};
  m.speed = std::min(kShotSpeed, sp.ball_speed_max);
  const BallPath path = ball_path(s.ball, (m.target - s.ball).normalized(m.speed), sp.ball_decay, sp.goal_width / 2.0);
  if (path.goal == kNever) return m;
  int who = -1;
  const int opp = opponents_reach(s, path, &who);
  const double p_goal = race_probability(advantage(path.goal, opp));
  // Missed: the opponent who stops it has the ball there; else a goal kick of theirs.
  const sim::Vec2 stopped = opp == kNever ? sim::Vec2{field::kPitchHalfLength - 5.0, 0.0} : path.at[static_cast<std::size_t>(opp)];
  m.applicable = true;
  m.reward = p_goal * kGoalReward + (1.0 - p_goal) * their_possession_value(stopped) - kCycleCost * path.goal;
  m.p = 0.0;
  m.cycles = path.goal;
  return m;
}

Macro SoccerDomain::pass(const State& s, int receiver, int lead) const {
  const sim::ServerParams& sp = *setup_.sp;
  Macro m;
  const PlayerInfo& info = setup_.players[static_cast<std::size_t>(receiver)];
  if (receiver == s.actor || !info.known || info.goalie) return m;
  const sim::Vec2 at = s.pos[static_cast<std::size_t>(receiver)];
  // Offside is judged where the receiver stands at the kick (a through ball to an onside
  // receiver is fair).
  if (at.x > offside_x(s) && at.x > s.ball.x) return m;
  m.target = at + kLeadOffsets[lead];
  if (!inside(m.target, kPitchInset)) return m;
  const double dist = (m.target - s.ball).r();
  if (dist < kMinPassDistance || dist > kMaxPassDistance) return m;
  const double wanted = kPassEndSpeed + dist * (1.0 - sp.ball_decay);
  m.speed = std::min(wanted, kMaxKickSpeed);
  if (m.speed < 0.9 * wanted) return m;
  const BallPath path = ball_path(s.ball, (m.target - s.ball).normalized(m.speed), sp.ball_decay, sp.goal_width / 2.0);
  const int mate = first_reach(path, racer(s, receiver));
  if (mate == kNever) return m;
  int who = -1;
  // Beyond the sure lead the race is won whoever comes later.
  const int opp = opponents_reach(s, path, &who, mate >= kNever - kSureLead ? kNever : mate + kSureLead);
  m.applicable = true;
  m.advantage = advantage(mate, opp);
  m.p = race_probability(m.advantage);
  m.next_holder = receiver;
  m.cycles = std::min(mate, kPathCycles);
  m.point = path.at[static_cast<std::size_t>(m.cycles)];
  // The reachable-state check: a receive point the receiver cannot reach is not a state.
  if (!reachable(s, receiver, m.point, mate)) m.p = 0.0;
  const sim::Vec2 lost = opp == kNever ? m.point : path.at[static_cast<std::size_t>(std::min(opp, kPathCycles))];
  m.reward = (1.0 - m.p) * their_possession_value(lost) - kCycleCost * m.cycles;
  return m;
}

Macro SoccerDomain::dribble(const State& s, int d) const {
  Macro m;
  const PlayerInfo& me = setup_.players[static_cast<std::size_t>(s.actor)];
  m.direction = sim::deg2rad(kDribbleDirections[d]);
  const sim::Vec2 dir = sim::Vec2::polar(1.0, m.direction);
  const double step = kDribblePace * me.speed;
  const sim::Vec2 end = s.ball + dir * (step * kDribbleCycles);
  if (!inside(end, kPitchInset)) return m;
  // The worst margin along the way: an opponent's cycles to a point of the run less the
  // dribbler's.
  int margin = kNever;
  sim::Vec2 lost = end;
  for (int k = 1; k <= kDribbleCycles; ++k) {
    const sim::Vec2 q = s.ball + dir * (step * k);
    for (int i = kOpponentBase; i < kPlayers; ++i) {
      if (!setup_.players[static_cast<std::size_t>(i)].known) continue;
      const int lead = cycles_to(racer(s, i), q) - k;
      if (lead < margin) margin = lead, lost = q;
    }
  }
  m.applicable = true;
  m.p = margin == kNever ? 1.0 : keep_probability(margin);
  m.next_holder = s.actor;
  m.point = end;
  m.cycles = kDribbleCycles;
  m.target = end;
  m.reward = (1.0 - m.p) * their_possession_value(lost) - kCycleCost * kDribbleCycles;
  return m;
}

Macro SoccerDomain::hold(const State& s) const {
  Macro m;
  int opp = kNever;
  for (int i = kOpponentBase; i < kPlayers; ++i)
    if (setup_.players[static_cast<std::size_t>(i)].known) opp = std::min(opp, cycles_to(racer(s, i), s.ball));
  m.applicable = true;
  m.p = keep_probability(advantage(kHoldCycles, opp));
  m.next_holder = s.actor;
  m.point = s.ball;
  m.cycles = kHoldCycles;
  m.reward = (1.0 - m.p) * their_possession_value(s.ball) - kCycleCost * kHoldCycles;
  return m;
}

Macro SoccerDomain::clear(const State& s) const {
  const sim::ServerParams& sp = *setup_.sp;
  Macro best;
  double best_q = -1e9;
  for (const double deg : kClearDirections) {
    Macro m;
    m.speed = std::min(kMaxKickSpeed, sp.ball_speed_max);
    const sim::Vec2 vel = sim::Vec2::polar(m.speed, sim::deg2rad(deg));
    const BallPath path = ball_path(s.ball, vel, sp.ball_decay, sp.goal_width / 2.0);
    int mate_t = kNever, mate = -1;
    for (int i = 1; i < sim::kTeamSize; ++i) {
      if (i == s.actor || !setup_.players[static_cast<std::size_t>(i)].known) continue;
      const int t = first_reach(path, racer(s, i), mate_t == kNever ? kNever : mate_t - 1);
      if (t < mate_t) mate_t = t, mate = i;
    }
    const int opp = opponents_reach(s, path, nullptr, mate_t >= kNever - kSureLead ? kNever : mate_t + kSureLead);
    const int end = std::min(kPathCycles, path.out == kNever ? kPathCycles : path.out - 1);
    m.applicable = true;
    m.target = path.at[static_cast<std::size_t>(end)];
    if (mate >= 0) {
      m.p = race_probability(advantage(mate_t, opp));
      m.next_holder = mate;
      m.cycles = std::min(mate_t, kPathCycles);
      m.point = path.at[static_cast<std::size_t>(m.cycles)];
    }
    const sim::Vec2 lost = opp == kNever ? m.target : path.at[static_cast<std::size_t>(std::min(opp, kPathCycles))];
    m.reward = (1.0 - m.p) * their_possession_value(lost) - kCycleCost * std::min(end, opp);
    // The direction is chosen by this one step's value (the completion's continuation
    // valued by the possession there).
    const double q = m.reward + m.p * possession_value(m.point);
    if (q > best_q) best_q = q, best = m;
  }
  return best;
}

Macro SoccerDomain::off_ball(const State& s, int b) const {
  const RootFacts& r = setup_.root;
  Macro m;
  if (s.holder == s.actor && s.phase == Phase::Ours) return m;  // the holder plays the ball
  const double p_me = race_probability(advantage(r.actor_cycles, r.opp_cycles));
  const double p_mate = r.mate < 0 ? 0.0 : race_probability(advantage(r.mate_cycles, r.opp_cycles));
  const bool loose = s.holder < 0;
  // Their ball where they get it (or have it).
  const sim::Vec2 theirs_at = loose ? r.opp_point : s.ball;
  const double theirs = their_possession_value(theirs_at);
  if (s.phase == Phase::Ours) {
    if (b == kIntercept && loose && r.may_intercept) {
      m.applicable = true;
      m.p = p_me;
      m.next_holder = s.actor;
      m.point = r.actor_point;
      m.cycles = std::min(r.actor_cycles, 200);
      m.reward = (1.0 - p_me) * theirs - kCycleCost * m.cycles;
    } else if (b == kPosition) {
      m.applicable = true;
      if (loose) {
        m.p = p_mate;
        m.next_holder = r.mate;
        m.point = r.mate_point;
        m.cycles = std::min(r.mate_cycles, 200);
        m.reward = (1.0 - p_mate) * theirs - kCycleCost * std::min(m.cycles, 200);
      } else {
        m.p = 1.0;  // a teammate has the ball: its decision comes next
        m.next_holder = s.holder;
        m.point = s.ball;
      }
    }
    return m;
  }
  // Defence: one step; each behaviour's value is the expected possession after it.
  const double formation = loose && r.mate >= 0 ? p_mate * possession_value(r.mate_point) + (1.0 - p_mate) * theirs : theirs;
  m.p = 0.0;
  switch (b) {
    case kFormation:
      m.applicable = true;
      m.reward = formation;
      break;
    case kIntercept:
      if (!r.may_intercept || r.actor_cycles == kNever) break;
      m.applicable = true;
      m.reward = p_me * possession_value(r.actor_point) + (1.0 - p_me) * formation;
      break;
    case kBlock: {
      if (!r.may_block) break;
      const int they_play = loose ? r.opp_cycles + 2 : 2;
      const double p = kBlockWin * keep_probability(advantage(r.block_cycles, they_play));
      m.applicable = true;
      m.reward = p * possession_value(r.block_point) + (1.0 - p) * formation;
      break;
    }
    case kMark: {
      if (!r.may_mark) break;
      const double p = kMarkShare * keep_probability(advantage(r.mark_cycles, kMarkPassCycles));
      m.applicable = true;
      // A pass to the man that is cut is our ball where he stood instead of theirs.
      m.reward = formation + p * (possession_value(r.man) - their_possession_value(r.man));
      break;
    }
    default:
      break;
  }
  return m;
}

bool SoccerDomain::is_active(TaskRef t, const State& s) const {
  switch (t.kind) {
    case kRoot: return s.phase != Phase::Over;
    case kAttack: return s.phase == Phase::Ours;
    case kDefense: return s.phase == Phase::Theirs;
    case kBehaviour: return macro(s, t.arg).applicable;
    default: return true;
  }
}

bool SoccerDomain::is_task_terminal(TaskRef t, const State& s) const {
  switch (t.kind) {
    case kRoot: return s.phase == Phase::Over || s.finished == 0;
    case kAttack:
    case kDefense: return s.phase == Phase::Over;
    case kPrimitive: return false;
    default: return s.finished == task_index(t);
  }
}

void SoccerDomain::children(TaskRef t, const State& s, std::vector<TaskRef>& out) const {
  switch (t.kind) {
    case kRoot:
      out.push_back({kAttack, 0});
      out.push_back({kDefense, 0});
      return;
    case kAttack:
      if (s.holder == s.actor) {
        for (int b = kShootBase; b < kIntercept; ++b)
          if (macro(s, b).applicable) out.push_back({kBehaviour, b});
      } else {
        out.push_back({kBehaviour, kPosition});
        if (macro(s, kIntercept).applicable) out.push_back({kBehaviour, kIntercept});
      }
      return;
    case kDefense:
      for (const int b : {kFormation, kIntercept, kBlock, kMark})
        if (macro(s, b).applicable) out.push_back({kBehaviour, b});
      return;
    case kBehaviour:
      out.push_back({ball_behaviour(t.arg) ? kKickTo : kNavTo, t.arg});
      return;
    case kKickTo:
    case kNavTo:
      out.push_back({kPrimitive, t.arg});
      return;
    default:
      return;
  }
}

void SoccerDomain::completion(TaskRef t, const State& s, TaskRef child, const planner::CompletionRequest&,
                              std::vector<planner::Weighted<State>>& out) const {
  State n = s;
  switch (t.kind) {
    case kRoot:
      n.finished = 0;
      n.key = mix(s.key, kFinishedTag);
      out.push_back({n, 1.0});
      return;
    case kAttack: {
      const Macro& m = macro(s, child.arg);
      if (m.p > 0.0) {
        if (child.arg == kPosition && s.holder >= 0) {  // the teammate with the ball decides next
          State next = s;
          next.actor = s.holder;
          next.finished = -1;
          next.key = mix(s.key, static_cast<std::uint64_t>(s.holder) + 1);
          out.push_back({next, m.p});
        } else {
          out.push_back({advance(s, m.next_holder, m.point, m.cycles), m.p});
        }
      }
      if (m.p < 1.0) out.push_back({over(s), 1.0 - m.p});
      return;
    }
    case kDefense:
      out.push_back({over(s), 1.0});
      return;
    default:  // a behaviour's skill, or a skill's primitive, has completed
      n.finished = task_index(t);
      n.key = mix(s.key, kFinishedTag + static_cast<std::uint64_t>(n.finished));
      out.push_back({n, 1.0});
      return;
  }
}

double SoccerDomain::heuristic(TaskRef t, const State& s) const {
  if (t.kind != kRoot && t.kind != kAttack && t.kind != kDefense) return 0.0;
  switch (s.phase) {
    case Phase::Ours: return possession_value(s.holder >= 0 ? s.ball : setup_.root.mate_point);
    case Phase::Theirs: return their_possession_value(s.ball);
    case Phase::Over: return 0.0;
  }
  return 0.0;
}

double SoccerDomain::reward(const State& s, planner::Action a) const { return macro(s, a).reward; }

void SoccerDomain::successors(const State& s, planner::Action a, std::vector<planner::Outcome<State>>& out) const {
  std::vector<planner::Weighted<State>> ends;
  const TaskRef parent{s.phase == Phase::Theirs ? kDefense : kAttack, 0};
  const double r = reward(s, a);
  if (!macro(s, a).applicable) {
    out.push_back({s, 1.0, r});
    return;
  }
  completion(parent, s, {kBehaviour, a}, {}, ends);
  for (const auto& e : ends) out.push_back({e.state, e.weight, r});
}

planner::Outcome<SoccerState> SoccerDomain::sample(const State& s, planner::Action a, planner::RandomSource& rng) const {
  std::vector<planner::Outcome<State>> all;
  successors(s, a, all);
  double u = rng.uniform01();
  for (const auto& o : all) {
    if (u < o.probability) return o;
    u -= o.probability;
  }
  return all.back();
}

}  // namespace agents::maxq
