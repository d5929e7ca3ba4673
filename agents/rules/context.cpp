#include "agents/rules/context.hpp"

#include <algorithm>
#include <cmath>

#include "agents/skills/catch_area.hpp"
#include "agents/skills/clear.hpp"
#include "agents/skills/dribble.hpp"
#include "agents/skills/hold.hpp"
#include "agents/skills/kick_to.hpp"
#include "agents/skills/nav_to.hpp"
#include "agents/skills/stamina_budget.hpp"
#include "agents/team_play/set_play.hpp"
#include "sim/field.hpp"

namespace agents::rules {
namespace {

namespace field = sim::field;

constexpr int kOpponentBase = sim::kTeamSize;
/// Opponents unseen for longer than this are left out of the kick skills' safety checks.
constexpr int kOpponentMaxAge = 10;
/// At most this many of an opponent's unseen cycles count as time it has spent running (each
/// adds a cycle's run in every direction: the full age would make a stale opponent reach all).
constexpr int kOpponentAgeCap = 1;
/// Beyond this distance a positioning run faces its point and dashes straight (the exact
/// reach model plans the last metres), turning only when more than the tolerance off.
constexpr double kFarRunDistance = 8.0;
constexpr double kFarRunToleranceDeg = 12.0;
/// A dribble turns the body with the ball first when its direction is this far off the body.
constexpr double kDribbleTurnDeg = 25.0;
/// Clears go within this angle of the direction of the opponent's penalty spot.
constexpr double kClearHalfWidthDeg = 75.0;

const skills::Interception kNone{};

skills::Mover mover_of(const PlayerView& p) {
  skills::Mover m;
  m.pos = p.pos;
  m.vel = p.vel;
  m.body = p.body;
  m.type = p.type;
  m.stamina = p.stamina;
  m.effort = p.effort;
  m.recovery = p.recovery;
  m.goalie = p.goalie;
  return m;
}

// The penalty area a goalie may catch in (own frame): ours for our goalie, theirs for theirs.
skills::CatchZone penalty_zone(bool ours) {
  const double front = field::kPenaltyAreaFrontX, back = field::kPitchHalfLength, half = field::kPenaltyAreaHalfWidth;
  if (ours) return {{-back, -half}, {-front, half}};
  return {{front, -half}, {back, half}};
}

}  // namespace

Context::Context(const OwnFrame& frame, const Memory& mem, const skills::KickArea& area)
    : f(frame), memory(mem), area_(area) {
  single_kick_ = world_model::situation_of(f.mode(), f.side) == Situation::OurSetPlay;
  table_index_.fill(-1);
  players_.reserve(2 * sim::kTeamSize);
  for (int i = 0; i < 2 * sim::kTeamSize; ++i) {
    const bool mate = i < kOpponentBase;
    const PlayerView& p = mate ? f.mates[static_cast<std::size_t>(i)] : f.opps[static_cast<std::size_t>(i - kOpponentBase)];
    movers_[static_cast<std::size_t>(i)] = mover_of(p);
    if (!p.enabled) continue;
    skills::TablePlayer tp;
    tp.mover = movers_[static_cast<std::size_t>(i)];
    // Teammates count as seen now (an optimistic guess of theirs would make nobody go), the
    // opponents' unseen cycles (capped) as time they have spent running: the safe side of each.
    tp.age = mate ? 0 : std::min(p.age, kOpponentAgeCap);
    tp.teammate = mate;
    tp.self = mate && p.unum == f.self_unum;
    tp.unum = p.unum;
    if (p.goalie) tp.catch_zone = penalty_zone(mate);
    table_index_[static_cast<std::size_t>(i)] = static_cast<int>(players_.size());
    players_.push_back(tp);
    if (!mate && p.age <= kOpponentMaxAge) opponents_.push_back(tp.mover);
  }
  solve_contenders();

  // Our fastest: the goalie only when it gets the ball inside its area, the locked taker never.
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    const skills::Interception& it = intercept_of(unum - 1);
    if (!it.reachable() || unum == memory.locked_taker) continue;
    if (unum == 1 && !team_play::in_own_penalty_area(it.point, 0.5)) continue;
    if (fastest_mate_ == 0 || it.cycles < mate_cycles(fastest_mate_)) fastest_mate_ = unum;
  }
  for (int i = kOpponentBase; i < 2 * sim::kTeamSize; ++i) {
    const skills::Interception& it = intercept_of(i);
    if (it.reachable() && (fastest_opp_ < 0 || it.cycles < intercept_of(fastest_opp_).cycles)) fastest_opp_ = i;
  }

  offside_x_ = world_model::offside_line(f);
}

namespace {

// The interceptions of `players` on the ball path of `path` (a table built with no players):
// exact for every player `exact(i)` says, and for each side's contenders, the players that
// can still be as fast as their side's best exact answer; for the others a lower bound (no
// plan, lower_bound set). A player counts towards its side's best when `leads(i)`. The
// side's first player and its cycles, and every player as fast, are the same as if everyone
// were solved exactly.
//
// The bound: no player covers more than player_speed_max a cycle (the step caps the speed),
// so it needs at least (distance - reach) / speed_max cycles, less its age; `reach` is its
// whole kickable (or sure catch) reach, larger than the table's buffered goal.
template <class Exact, class Leads>
std::vector<skills::Interception> solve_contenders(const skills::InterceptTable& path_table,
                                                   const std::vector<skills::TablePlayer>& players,
                                                   const sim::ServerParams& sp, sim::Vec2 ball, Exact exact,
                                                   Leads leads) {
  const auto path = path_table.ball_path();
  const skills::TableOptions options;
  const int n = static_cast<int>(players.size());
  std::vector<skills::Interception> found(static_cast<std::size_t>(n));
  std::vector<std::pair<int, int>> order;  // (bound, player)
  order.reserve(players.size());
  for (int i = 0; i < n; ++i) {
    const skills::TablePlayer& p = players[static_cast<std::size_t>(i)];
    const sim::PlayerType& type = *p.mover.type;
    double reach = type.kickable_area(sp.ball_size);
    if (p.catch_zone) reach = std::max(reach, skills::sure_catch_reach(type, sp));
    int bound = skills::kUnreachable;
    for (int t = 0; t < static_cast<int>(path.size()); ++t) {
      // distance - reach <= run, compared squared (both sides are positive).
      const double within = reach + (t + p.age) * type.player_speed_max + 1e-6;
      if ((path[static_cast<std::size_t>(t)] - p.mover.pos).r2() <= within * within) {
        bound = t;
        break;
      }
    }
    if (bound == skills::kUnreachable && !path.empty()) {
      const double gap = (path.back() - p.mover.pos).r() - reach;
      bound = std::max(static_cast<int>(path.size()), static_cast<int>(std::floor(gap / type.player_speed_max)) - p.age);
    }
    skills::Interception& it = found[static_cast<std::size_t>(i)];
    it.player = i;
    it.cycles = bound;
    it.lower_bound = true;
    it.point = path.empty() ? ball : path[static_cast<std::size_t>(std::min<int>(bound, static_cast<int>(path.size()) - 1))];
    order.emplace_back(bound, i);
  }
  std::sort(order.begin(), order.end());  // (bound, player): no two alike
  int best[2] = {skills::kUnreachable, skills::kUnreachable};
  for (const auto& [bound, i] : order) {
    const skills::TablePlayer& p = players[static_cast<std::size_t>(i)];
    int& side_best = best[p.teammate ? 0 : 1];
    const bool must = exact(i);
    if (!must && bound > side_best) continue;
    // Searched no further than the side's best: a player that needs longer cannot be first
    // of its side (ties are found), so a lower bound does.
    skills::Interception it = path_table.solve(p, sp, options, must ? skills::kUnreachable : side_best);
    it.player = i;
    found[static_cast<std::size_t>(i)] = it;
    if (leads(i)) side_best = std::min(side_best, it.cycles);
  }
  return found;
}

}  // namespace

void Context::solve_contenders() {
  table_.build({f.ball, f.ball_vel}, {}, sp());
  found_ = rules::solve_contenders(
      table_, players_, sp(), f.ball, [](int) { return false; },
      [&](int i) {
        // The goalie (outside its area) and the locked taker may not count as our fastest.
        const skills::TablePlayer& p = players_[static_cast<std::size_t>(i)];
        return !p.teammate || (p.unum != 1 && p.unum != memory.locked_taker);
      });
}

const skills::Interception& Context::self_intercept() const {
  const int t = table_index_[static_cast<std::size_t>(f.self_unum - 1)];
  if (t < 0) return kNone;
  skills::Interception& it = found_[static_cast<std::size_t>(t)];
  if (it.lower_bound) {
    it = table_.solve(players_[static_cast<std::size_t>(t)], sp(), skills::TableOptions{});
    it.player = t;
  }
  return it;
}

const skills::Interception& Context::intercept_of(int index) const {
  const int t = table_index_[static_cast<std::size_t>(index)];
  return t < 0 ? kNone : found_[static_cast<std::size_t>(t)];
}

sim::Vec2 Context::lighthouse() const {
  const skills::Interception* best = nullptr;
  for (const skills::Interception& it : found_)
    if (it.reachable() && (best == nullptr || it.cycles < best->cycles)) best = &it;
  return best == nullptr ? f.ball : best->point;
}

Race Context::race(sim::Vec2 from, sim::Vec2 vel, int receiver) const {
  // The kick leaves from where the ball lies now, so nobody takes it at cycle 0 (a player
  // with it kickable now does not): the race is run on the path from cycle 1, each racer one
  // cycle older (t + age is unchanged), and one cycle added back.
  std::vector<skills::TablePlayer> racers;
  racers.reserve(sim::kTeamSize + 1);
  for (const skills::TablePlayer& p : players_)
    if (!p.teammate || p.unum == receiver) {
      racers.push_back(p);
      ++racers.back().age;
    }
  skills::InterceptTable path;
  path.build({from + vel, vel * sp().ball_decay}, {}, sp());
  const auto found = rules::solve_contenders(
      path, racers, sp(), from + vel, [&](int i) { return racers[static_cast<std::size_t>(i)].teammate; },
      [](int) { return true; });
  Race r;
  auto later = [](int cycles) { return cycles == skills::kUnreachable ? cycles : cycles + 1; };
  for (std::size_t i = 0; i < racers.size(); ++i) {
    if (racers[i].teammate) r.mate = later(found[i].cycles);
    else r.opp = std::min(r.opp, later(found[i].cycles));
  }
  return r;
}

std::optional<sim::Command> Context::go_to(sim::Vec2 target, double precision, double power) const {
  const skills::Mover& m = mover(f.self_unum - 1);
  const sim::Vec2 to = target - (m.pos + m.vel);
  if (to.r() > kFarRunDistance) {
    // Far away the first command hardly depends on the plan: face the point, then run at it
    // (stamina-capped). The exact model takes over for the last metres.
    if (auto t = face(target, kFarRunToleranceDeg)) return t;
    return sim::Command::dash(skills::stamina_capped_power(m, power, sp()), 0.0);
  }
  skills::DashPolicy policy;
  policy.power = power;
  const skills::NavPlan plan = skills::nav_plan(mover(f.self_unum - 1), {target, precision, false}, sp(), policy);
  if (plan.reach.cycles == 0) return std::nullopt;
  return plan.command;
}

std::optional<sim::Command> Context::face(sim::Vec2 target, double tolerance_deg) const {
  const PlayerView& p = me();
  const double off = sim::normalize_angle((target - (p.pos + p.vel)).th() - p.body);
  if (std::fabs(sim::rad2deg(off)) <= tolerance_deg) return std::nullopt;
  // The moment that turns by `off` at the current speed (rcss divides by 1 + inertia·speed).
  const double moment = sim::rad2deg(off) * (1.0 + p.type->inertia_moment * p.vel.r());
  return sim::Command::turn(std::clamp(moment, sp().minmoment, sp().maxmoment));
}

std::optional<sim::Command> Context::intercept() const {
  const skills::Interception& it = self_intercept();
  if (!it.reachable()) return go_to(table_.ball_path().empty() ? f.ball : table_.ball_path().back(), 0.5, sp().max_dash_power);
  skills::DashPolicy policy;
  policy.power = sp().max_dash_power;
  // Be at the interception point by its cycle, and wait there for the ball.
  return skills::nav_plan_by(mover(f.self_unum - 1), it.goal, it.cycles, sp(), policy).command;
}

sim::Command Context::kick_to(sim::Vec2 target, double speed) const {
  if (single_kick_) speed = std::min(speed, max_speed(target, 1));
  return skills::kick_to(area_, mover(f.self_unum - 1), {f.ball, f.ball_vel}, skills::KickTarget::at(target), speed,
                         opponents_)
      .first;
}

double Context::max_speed(sim::Vec2 target, int kicks) const {
  const auto speeds = skills::max_kick_speeds(area_, mover(f.self_unum - 1), {f.ball, f.ball_vel},
                                              skills::KickTarget::at(target), opponents_);
  if (single_kick_) kicks = 1;
  return speeds[static_cast<std::size_t>(std::clamp(kicks, 1, skills::kMaxKicks) - 1)];
}

std::optional<sim::Command> Context::dribble(double direction) const {
  const skills::Mover& m = mover(f.self_unum - 1);
  const skills::BallState ball{f.ball, f.ball_vel};
  if (std::fabs(sim::rad2deg(sim::normalize_angle(direction - m.body))) > kDribbleTurnDeg) {
    const skills::TurnWithBall t = skills::turn_with_ball(area_, m, ball, direction, opponents_);
    if (!t.valid || t.safety <= 0.0) return std::nullopt;
    return t.kick_first ? t.kick : t.turn;
  }
  const skills::DribblePlan plan = skills::best_kick_and_run(area_, m, ball, direction, opponents_);
  if (!plan.valid) return std::nullopt;
  return plan.kick;
}

sim::Command Context::hold() const {
  const skills::HoldPlan h = skills::hold_ball(area_, mover(f.self_unum - 1), {f.ball, f.ball_vel}, opponents_);
  if (!h.valid) return clear();
  if (h.kick) return h.command;
  if (auto t = face({field::kPitchHalfLength, 0.0}, 10.0)) return *t;
  return h.command;
}

sim::Command Context::clear() const {
  // Around the direction of the opponent's penalty spot: up the pitch, and into it from a
  // touch line or a corner.
  const double base = (sim::Vec2{field::kPitchHalfLength - field::kPenaltySpotDist, 0.0} - f.ball).th();
  const skills::ClearPlan plan = skills::clear_ball(area_, mover(f.self_unum - 1), {f.ball, f.ball_vel}, opponents_,
                                                    base, sim::deg2rad(kClearHalfWidthDeg));
  if (!single_kick_ || plan.kick.kicks <= 1) return plan.kick.first;
  // One kick in the chosen direction, as fast as one kick sends it.
  const sim::Vec2 target = f.ball + sim::Vec2::polar(30.0, plan.dir);
  return kick_to(target, max_speed(target, 1));
}

}  // namespace agents::rules
