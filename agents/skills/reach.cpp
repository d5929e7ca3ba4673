#include "agents/skills/reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/skills/body_physics.hpp"
#include "agents/skills/catch_area.hpp"
#include "agents/skills/stamina_budget.hpp"

namespace agents::skills {
namespace {

/// A straight dash (0° or 180°) is taken while its line passes within this part of the
/// goal radius of the point; otherwise the dash turns toward the point.
constexpr double kStraightLineFraction = 0.5;
/// Aim error (rad) below which a body counts as facing its aim: more turns would be wasted.
constexpr double kAimTolerance = 1.0e-6;
/// Slack (m) of the distance bound that abandons a plan, against rounding.
constexpr double kBoundSlack = 1.0e-6;
/// Dash cycles between two tests of a plan's bound (each test costs about a cycle's work).
constexpr int kBoundEvery = 4;
/// The most turns of any plan (DashPolicy::max_turns beyond it are not tried).
constexpr int kMaxPlanTurns = kMaxTurns;
/// A point this near (m), or one the body line passes close to, is tried straight on
/// first, before the turns.
constexpr double kNearPoint = 3.0;

/// Added to the tabulated dash reach rate: covers the 1° table step in the point's direction
/// (the rate changes by at most 1 per radian) and the 0.25° search step in the dash's.
constexpr double kReachRateSlack = 0.015;

/// Buckets of the cosine table of dash_reach_rate_cos over [−1, 1].
constexpr int kCosBuckets = 180;

/// The tabulated upper bounds of dash_reach_rate: by |angle| = 0°, 1°, .., 180°, and by the
/// angle's cosine in kCosBuckets buckets (each the largest over the angles it holds), for
/// one pair of side and back dash rates (one table per thread, rebuilt when they change).
struct ReachRates {
  double side = -1.0, back = -1.0;
  std::array<double, 181> by_angle{};
  std::array<double, kCosBuckets + 1> by_cos{};
};

const ReachRates& reach_rates(const sim::ServerParams& sp) {
  thread_local ReachRates table;
  if (table.side != sp.side_dash_rate || table.back != sp.back_dash_rate) {
    table.side = sp.side_dash_rate;
    table.back = sp.back_dash_rate;
    for (int a = 0; a <= 180; ++a) {
      double best = 0.0;
      for (int q = -720; q <= 720; ++q) {
        const double dir = 0.25 * q;
        best = std::max(best, dash_dir_rate(dir, sp) * std::cos(sim::deg2rad(dir - a)));
      }
      table.by_angle[static_cast<std::size_t>(a)] = std::min(1.0, best + kReachRateSlack);
    }
    // Bucket b holds cosines in [−1 + 2b/N, −1 + 2(b+1)/N]: angles from acos of its top to
    // acos of its bottom, rounded outward to whole degrees.
    for (int b = 0; b <= kCosBuckets; ++b) {
      const double c_lo = std::max(-1.0, -1.0 + 2.0 * b / kCosBuckets);
      const double c_hi = std::min(1.0, -1.0 + 2.0 * (b + 1) / kCosBuckets);
      const int a_lo = static_cast<int>(std::floor(sim::rad2deg(std::acos(c_hi))));
      const int a_hi = std::min(180, static_cast<int>(std::ceil(sim::rad2deg(std::acos(c_lo)))));
      double best = 0.0;
      for (int a = a_lo; a <= a_hi; ++a) best = std::max(best, table.by_angle[static_cast<std::size_t>(a)]);
      table.by_cos[static_cast<std::size_t>(b)] = best;
    }
  }
  return table;
}

/// dash_reach_rate_cos's table lookup.
double reach_rate_of_cos(double cosine, const sim::ServerParams& sp) {
  const double c = std::clamp(cosine, -1.0, 1.0);
  const auto b = static_cast<std::size_t>(std::clamp(static_cast<int>((c + 1.0) * (0.5 * kCosBuckets)), 0, kCosBuckets));
  return reach_rates(sp).by_cos[b];
}

/// The direction vectors of a dash loop, recomputed only when the angles change.
class Axes {
 public:
  /// polar(1, body).
  sim::Vec2 of_body(double body) {
    if (!has_body_ || body != body_) {
      body_ = body;
      body_unit_ = sim::Vec2::polar(1.0, body);
      has_body_ = true;
    }
    return body_unit_;
  }
  /// polar(1, angle), after of_body(body) for the current body.
  sim::Vec2 of_angle(double angle) {
    if (angle == body_) return body_unit_;
    if (!has_angle_ || angle != angle_) {
      angle_ = angle;
      unit_ = sim::Vec2::polar(1.0, angle);
      has_angle_ = true;
    }
    return unit_;
  }

 private:
  bool has_body_ = false, has_angle_ = false;
  double body_ = 0.0, angle_ = 0.0;
  sim::Vec2 body_unit_, unit_;
};

}  // namespace

double dash_reach_rate_cos(double cosine, const sim::ServerParams& sp) { return reach_rate_of_cos(cosine, sp); }

double dash_reach_rate(double angle, const sim::ServerParams& sp) {
  const std::array<double, 181>& table = reach_rates(sp).by_angle;
  const double a = std::min(180.0, std::fabs(sim::rad2deg(sim::normalize_angle(angle))));
  const auto lo = static_cast<std::size_t>(std::floor(a));
  const std::size_t hi = std::min<std::size_t>(lo + 1, 180);
  return std::max(table[lo], table[hi]);
}

namespace {

/// A dash step with the vectors body_physics::dash takes.
struct DashMove {
  DashStep step;
  sim::Vec2 unit, body_unit;
};

DashMove choose_dash(const Mover& m, sim::Vec2 point, double radius, Hemisphere hemisphere, const DashPolicy& policy,
                     const sim::ServerParams& sp, Axes& axes) {
  const sim::Vec2 u = axes.of_body(m.body);
  const sim::Vec2 to = point - (m.pos + m.vel);  // from where the player drifts to
  const double along = u.dot(to);
  const double side = u.x * to.y - u.y * to.x;
  const bool straight = std::fabs(side) <= radius * kStraightLineFraction;
  double dir;
  if (straight && along >= 0.0 && hemisphere == Hemisphere::Any) {
    dir = dash_direction(0.0, sp);
  } else if (straight && along < 0.0 && policy.back) {
    dir = dash_direction(180.0, sp);
  } else {
    double want = sim::rad2deg(sim::normalize_angle(to.th() - m.body));
    if (!policy.omni) {
      want = (hemisphere == Hemisphere::Back || (policy.back && std::fabs(want) > 90.0)) ? 180.0 : 0.0;
    } else if (hemisphere == Hemisphere::Back && std::fabs(want) < 90.0) {
      want = std::copysign(90.0, want);
    } else if (!policy.back && std::fabs(want) > 90.0) {
      want = std::copysign(90.0, want);
    }
    dir = dash_direction(want, sp);
  }
  DashMove move;
  move.step.dir = dir;
  move.body_unit = u;
  move.unit = axes.of_angle(sim::normalize_angle(m.body + sim::deg2rad(dir)));
  // Full power, unless it carries the next position past the point along the dash.
  double power = stamina_capped_power(m, policy.power, sp);
  const double accel_per_power = m.effort * dash_dir_rate(dir, sp) * m.type->dash_power_rate;
  const double needed = move.unit.dot(to);
  if (accel_per_power > 0.0 && needed < accel_per_power * power) power = std::max(0.0, needed) / accel_per_power;
  move.step.power = power;
  return move;
}

/// What one reach search needs of its goal and its player.
class Search {
 public:
  Search(const Mover& m, const ReachGoal& goal, const sim::ServerParams& sp, const DashPolicy& policy)
      : goal_(goal), sp_(sp), policy_(policy), radius2_(goal.radius * goal.radius) {
    const sim::PlayerType& t = *m.type;
    const double catch_reach = goal.catchable ? sure_catch_reach(t, sp) : 0.0;
    catch_reach2_ = catch_reach * catch_reach;
    done_radius_ = std::max(goal.radius, catch_reach);
    decay_ = t.player_decay;
    // The largest acceleration of any dash to come: effort never passes max(now, effort_max).
    const double power = std::min(std::fabs(policy.power), std::max(sp.max_dash_power, -sp.min_dash_power));
    const double accel = std::min(sp.player_accel_max, std::max(m.effort, t.effort_max) * power * t.dash_power_rate);
    accel_ = accel;
    speed_max_ = t.player_speed_max;
    pace_ = std::min(t.player_speed_max, accel / (1.0 - decay_));
  }

  bool reached(const Mover& m) const {
    const double d2 = (goal_.point - m.pos).r2();
    if (d2 <= radius2_) return true;
    return goal_.catchable && d2 <= catch_reach2_ && sure_catchable(m, goal_.point, sp_);
  }

  /// True when the goal cannot be reached in `cycles` more cycles. While turning: the
  /// distance beyond what the player drifts (|vel|/(1 − decay)) and the top pace of any
  /// dash (every capped speed ≤ player_speed_max and ≤ accel/(1 − decay), spec §3.4) can
  /// cover. While dashing (the body no longer turns): the same along the line to the point,
  /// with the acceleration a dash can give along it (dash_reach_rate).
  bool hopeless(const Mover& m, int cycles, bool dashing, sim::Vec2 body_unit = {}) const {
    const sim::Vec2 to = goal_.point - m.pos;
    const double dist = to.r();
    const double gap = dist - done_radius_;
    if (gap <= 0.0) return false;
    if (!dashing) return gap > m.vel.r() / (1.0 - decay_) + cycles * pace_ + kBoundSlack;
    const double rate = reach_rate_of_cos(to.dot(body_unit) / dist, sp_);
    const double pace = std::min(speed_max_, rate * accel_ / (1.0 - decay_));
    const double drift = std::max(0.0, m.vel.dot(to) / dist) / (1.0 - decay_);
    return gap > drift + cycles * pace + kBoundSlack;
  }

  /// The result of one plan: cycles (−1 when it does not arrive within the limit), whether
  /// its turns left the body on its aim, and its first command.
  struct Run {
    int cycles = -1;
    bool aimed = false;
    bool pointless = false;  ///< already facing the aim: the plan would only waste a turn
    sim::Command first;
    Mover end;               ///< the player when it arrives (the cycle after its idle ones)
  };

  Run run(const Mover& start, Approach approach, int turns, int limit) const {
    Run r;
    const Hemisphere hemisphere = approach == Approach::TurnBack ? Hemisphere::Back : Hemisphere::Any;
    if (limit < 1) return r;
    if (turns == 0 ? hopeless(start, limit, true, sim::Vec2::polar(1.0, start.body))
                   : hopeless(start, std::max(0, limit - turns), false))
      return r;
    Mover m = start;
    int cycle = 0;
    if (turns > 0) {
      // Aim from where the turning cycles leave the player (turns do not accelerate).
      sim::Vec2 p = m.pos, v = m.vel;
      for (int i = 0; i < turns; ++i) {
        p += v;
        v *= decay_;
      }
      double aim = (goal_.point - p).th();
      if (approach == Approach::TurnBack) aim = sim::normalize_angle(aim + sim::kPi);
      // A first turn smaller than the straight dash's tolerance would only buy a cycle of
      // rest: the Dash plan covers that aim.
      const double to_aim = (goal_.point - p).r();
      const double tolerance = to_aim > 0.0 ? std::asin(std::min(1.0, goal_.radius * kStraightLineFraction / to_aim)) : 0.0;
      for (int i = 0; i < turns; ++i) {
        const double error = sim::normalize_angle(aim - m.body);
        if (i == 0 && std::fabs(error) <= std::max(kAimTolerance, tolerance)) {
          r.pointless = true;
          return r;
        }
        const double moment = turn_moment(m, error, sp_);
        if (i == 0) r.first = sim::Command::turn(moment);
        turn(m, moment, sp_);
        ++cycle;
        if (reached(m)) {
          r.cycles = cycle;
          r.end = m;
          return r;
        }
        if (hopeless(m, limit - cycle, false)) return r;
      }
      r.aimed = std::fabs(sim::normalize_angle(aim - m.body)) <= kAimTolerance;
    }
    Axes axes;
    while (cycle < limit) {
      const DashMove d = choose_dash(m, goal_.point, goal_.radius, hemisphere, policy_, sp_, axes);
      if (cycle == 0) r.first = sim::Command::dash(d.step.power, d.step.dir);
      dash(m, d.step.power, d.step.dir, d.unit, d.body_unit, sp_);
      ++cycle;
      if (reached(m)) {
        r.cycles = cycle;
        r.end = m;
        return r;
      }
      if (cycle % kBoundEvery == 0 && hopeless(m, limit - cycle, true, axes.of_body(m.body))) return r;
    }
    return r;
  }

 private:
  const ReachGoal& goal_;
  const sim::ServerParams& sp_;
  const DashPolicy& policy_;
  double radius2_ = 0.0, catch_reach2_ = 0.0, done_radius_ = 0.0;
  double decay_ = 0.4;
  double accel_ = 1.0, speed_max_ = 1.0, pace_ = 1.0;
};

/// Whether the goal keeps holding from `held` (the player at cycle `from`, idle before
/// `idle_cycles`) up to `deadline`, the player holding at the point as NavTo does.
bool holds_until(Mover held, int from, int deadline, int idle_cycles, const Search& search, const ReachGoal& goal,
                 const DashPolicy& policy, const sim::ServerParams& sp) {
  for (int cycle = from; cycle < deadline; ++cycle) {
    if (cycle < idle_cycles) {
      coast(held, sp);
    } else {
      const DashStep d = dash_toward(held, goal.point, goal.radius, Hemisphere::Any, policy, sp);
      dash(held, d.power, d.dir, sp);
    }
    if (!search.reached(held)) return false;
  }
  return true;
}

/// A plan of the family, in the order that breaks ties.
struct PlanId {
  Approach approach;
  int turns;
};

/// The plans to try, the likely fastest first: straight on when the point lies on the body
/// line or near, else the turn first (the order only saves work: ties still go to the listed order).
int plan_order(const Mover& m, const ReachGoal& goal, const DashPolicy& policy, PlanId* out) {
  // Ahead: the body line passes within the straight dash's tolerance of the point.
  const sim::Vec2 to = goal.point - (m.pos + m.vel);
  const sim::Vec2 u = sim::Vec2::polar(1.0, m.body);
  const bool ahead = to.r2() <= kNearPoint * kNearPoint ||
                     (u.dot(to) > 0.0 && std::fabs(u.x * to.y - u.y * to.x) <= goal.radius * kStraightLineFraction);
  const int max_turns = std::min(policy.max_turns, kMaxPlanTurns);
  int n = 0;
  if (ahead) out[n++] = {Approach::Dash, 0};
  for (int turns = 1; turns <= max_turns; ++turns) out[n++] = {Approach::Turn, turns};
  if (!ahead) out[n++] = {Approach::Dash, 0};
  if (policy.back)
    for (int turns = 1; turns <= max_turns; ++turns) out[n++] = {Approach::TurnBack, turns};
  return n;
}

/// The rank of a plan in the tie-breaking order: Dash, Turn 1.., TurnBack 1...
int tie_rank(PlanId id) {
  switch (id.approach) {
    case Approach::Dash: return 0;
    case Approach::Turn: return id.turns;
    case Approach::TurnBack: return kMaxPlanTurns + id.turns;
  }
  return 0;
}

/// The plan search. Without a deadline: the fastest plan within `limit`. With one (`limit`
/// is then the deadline): the first plan, in plan_order, that arrives by it and keeps the
/// goal up to it.
Reach search_plans(const Mover& m0, const Search& search, const ReachGoal& goal, const DashPolicy& policy,
                   const sim::ServerParams& sp, int limit, bool deadline) {
  Reach out;
  auto accept = [&](const Mover& at, int cycles) {
    return !deadline || holds_until(at, cycles, limit, m0.idle_cycles, search, goal, policy, sp);
  };
  if (search.reached(m0)) {
    if (accept(m0, 0)) out.cycles = 0;
    return out;
  }
  // Cycles the player cannot act: it drifts.
  Mover m = m0;
  int idle = 0;
  while (idle < m0.idle_cycles) {
    if (idle >= limit) return out;
    coast(m, sp);
    ++idle;
    if (search.reached(m)) {
      if (accept(m, idle)) out.cycles = out.idle = idle;
      return out;
    }
  }
  m.idle_cycles = 0;

  const int budget = limit - idle;
  int best = kUnreachable;
  int best_rank = 0;
  PlanId order[1 + 2 * kMaxPlanTurns];
  const int n = plan_order(m, goal, policy, order);
  bool stop_turns[3] = {false, false, false};  // per approach: more turns cannot help
  for (int i = 0; i < n; ++i) {
    const PlanId id = order[i];
    bool& stop = stop_turns[static_cast<int>(id.approach)];
    if (stop) continue;
    const int rank = tie_rank(id);
    int plan_limit = budget;
    if (best != kUnreachable) plan_limit = rank < best_rank ? best : best - 1;
    const Search::Run r = search.run(m, id.approach, id.turns, plan_limit);
    if (r.pointless || r.aimed) stop = true;
    if (r.cycles <= 0) continue;
    if (deadline && !holds_until(r.end, idle + r.cycles, limit, m0.idle_cycles, search, goal, policy, sp)) continue;
    best = r.cycles;
    best_rank = rank;
    out.approach = id.approach;
    out.turns = id.turns;
    out.first = r.first;
    if (deadline) break;
  }
  if (best == kUnreachable) {
    out.first.reset();
    return out;
  }
  out.cycles = idle + best;
  out.idle = idle;
  if (idle > 0) out.first.reset();
  return out;
}

}  // namespace

bool goal_reached(const Mover& m, const ReachGoal& goal, const sim::ServerParams& sp) {
  return Search(m, goal, sp, DashPolicy{}).reached(m);
}

Reach reach(const Mover& m, const ReachGoal& goal, const sim::ServerParams& sp, const DashPolicy& policy, int limit) {
  return search_plans(m, Search(m, goal, sp, policy), goal, policy, sp, limit, false);
}

Reach reach_by(const Mover& m, const ReachGoal& goal, int deadline, const sim::ServerParams& sp,
               const DashPolicy& policy) {
  return search_plans(m, Search(m, goal, sp, policy), goal, policy, sp, deadline, true);
}

DashStep dash_toward(const Mover& m, sim::Vec2 point, double radius, Hemisphere hemisphere, const DashPolicy& policy,
                     const sim::ServerParams& sp) {
  Axes axes;
  return choose_dash(m, point, radius, hemisphere, policy, sp, axes).step;
}

}  // namespace agents::skills
