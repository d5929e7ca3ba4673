#include "agents/skills/intercept_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/skills/body_physics.hpp"
#include "agents/skills/catch_area.hpp"
#include "agents/skills/stamina_budget.hpp"
#include "sim/field.hpp"

namespace agents::skills {
namespace {

/// Slack (m) of the distance bound, against rounding.
constexpr double kBoundSlack = 1.0e-6;

/// Cycles whose acceleration bound a RangeBound keeps for the bounds along a line.
constexpr int kRecordedCycles = 256;

/// Effort (in effort_inc steps) a plan of the reach model may have beyond a player that
/// dashes at full capped power from the start: its rest cycles (turns, at most kMaxTurns)
/// keep its stamina higher, twice over for the cycles that stay above effort_inc_thr.
constexpr double kEffortLead = 2.0 * kMaxTurns;

/// A bound on how far a plan of the reach model takes the player from where it stands in n
/// cycles: each cycle's speed is at most max(|v|, min(speed_max, |v| + a)), a the largest
/// acceleration of a full-power dash with the stamina cap of stamina_budget (dashing at
/// full capped power every cycle uses the stamina soonest, which no plan beats) and the
/// effort that dashing leaves, plus the lead of kEffortLead; none while idle.
class RangeBound {
 public:
  RangeBound(const Mover& m, const sim::ServerParams& sp, const DashPolicy& policy)
      : m_(m), sp_(sp), power_(policy.power), speed_(m.vel.r()),
        effort_top_(std::max(m.effort, m.type->effort_max)) {}

  /// The bound for `n` cycles (n never decreasing between calls).
  double upto(int n) {
    while (cycles_ < n) step();
    return covered_;
  }

  /// The same along one line, `along` the projection of the velocity on it: with the
  /// accelerations of upto (times `rate`, the most of them a dash gives along the line),
  /// after `coasting` cycles without any. Only for n + coasting within kRecordedCycles
  /// (upto(n) called before); beyond it the isotropic bound.
  double upto_along(int n, double along, double rate, int coasting) {
    if (n + coasting > kRecordedCycles) return upto(n + coasting);
    const sim::PlayerType& t = *m_.type;
    double p = along;
    double covered = 0.0;
    for (int i = 0; i < n + coasting; ++i) {
      const double a = i < coasting ? 0.0 : rate * accel_[static_cast<std::size_t>(i - coasting)];
      // The capped speed along the line: at most the speed cap, never below 0 when capped.
      const double v = std::max(p, std::min(t.player_speed_max, std::max(0.0, p + a)));
      covered += v;
      p = v * t.player_decay;
    }
    return covered;
  }

 private:
  void step() {
    const sim::PlayerType& t = *m_.type;
    double accel = 0.0;
    if (cycles_ >= m_.idle_cycles) {
      const double power = std::fabs(stamina_capped_power(m_, power_, sp_));
      const double effort = std::min(effort_top_, m_.effort + kEffortLead * sp_.effort_inc);
      accel = std::min(sp_.player_accel_max, effort * power * t.dash_power_rate);
      m_.stamina = std::max(0.0, m_.stamina - std::min(power, m_.stamina + t.extra_stamina));
    }
    if (cycles_ < kRecordedCycles) accel_[static_cast<std::size_t>(cycles_)] = accel;
    const double v = std::max(speed_, std::min(t.player_speed_max, speed_ + accel));
    covered_ += v;
    speed_ = v * t.player_decay;
    recover_stamina(m_, sp_);
    ++cycles_;
  }

  Mover m_;  ///< its stamina and effort as it dashes at full capped power every cycle
  const sim::ServerParams& sp_;
  double power_;
  double speed_;
  double effort_top_;
  double covered_ = 0.0;
  int cycles_ = 0;
  std::array<double, kRecordedCycles> accel_;  ///< the acceleration bound of each cycle (written as upto steps)
};

}  // namespace

void InterceptTable::predict_ball(const BallState& ball, const sim::ServerParams& sp, const TableOptions& options) {
  const double max_x = sim::field::kPitchHalfLength + options.out_margin;
  const double max_y = sim::field::kPitchHalfWidth + options.out_margin;
  auto outside = [&](sim::Vec2 p) { return options.out_margin >= 0.0 && (std::fabs(p.x) > max_x || std::fabs(p.y) > max_y); };
  path_leaves_pitch_ = false;
  path_len_ = 0;
  sim::Vec2 pos = ball.pos;
  sim::Vec2 vel = ball.vel;
  for (int t = 0; t <= kBallHorizon; ++t) {
    if (outside(pos)) {
      path_leaves_pitch_ = true;
      return;
    }
    path_[static_cast<std::size_t>(path_len_++)] = pos;
    if (vel.r2() < kBallStopSpeed * kBallStopSpeed) return;
    pos += vel;
    vel *= sp.ball_decay;
  }
}

Interception InterceptTable::solve(const TablePlayer& player, const sim::ServerParams& sp,
                                   const TableOptions& options, int max_cycles) const {
  const Mover& m = player.mover;
  const double radius = m.type->kickable_area(sp.ball_size) - options.kick_buffer;
  const bool may_catch = player.catch_zone.has_value() && m.goalie;
  const double bound_radius = may_catch ? std::max(radius, sure_catch_reach(*m.type, sp)) : radius;
  auto goal_at = [&](sim::Vec2 p) { return ReachGoal{p, radius, may_catch && player.catch_zone->contains(p)}; };
  auto found = [&](int t, sim::Vec2 p, const ReachGoal& goal, const Reach& r) {
    Interception it;
    it.cycles = t;
    it.point = p;
    it.goal = goal;
    it.reach = r;
    return it;
  };

  // Bounds on the distance (m) it can cover toward a point in n cycles. Dashing without a
  // turn: at most the full-power range, and at most the drift plus n times the top pace
  // along that line (dash_reach_rate). Turning first: the first cycle only drifts.
  RangeBound straight(m, sp, options.policy);
  Mover coasted = m;
  coast(coasted, sp);
  coasted.idle_cycles = std::max(0, m.idle_cycles - 1);
  RangeBound after_turn(coasted, sp, options.policy);
  const sim::PlayerType& type = *m.type;
  const double accel = std::min(sp.player_accel_max, std::max(m.effort, type.effort_max) *
                                                         std::min(std::fabs(options.policy.power), sp.max_dash_power) *
                                                         type.dash_power_rate);
  const double first_drift = m.vel.r();
  const sim::Vec2 body_unit = sim::Vec2::polar(1.0, m.body);
  if (path_len_ == 0) return {};
  // Past the path the ball lies still at its last point (unless the path left the pitch).
  const int last = path_len_ - 1 + (path_leaves_pitch_ ? 0 : kReachHorizon);
  const int searched = std::min(last, max_cycles);
  for (int t = 0; t <= searched; ++t) {
    const sim::Vec2 p = path_[static_cast<std::size_t>(std::min(t, path_len_ - 1))];
    const int n = t + player.age;
    const sim::Vec2 to = p - m.pos;
    const double dist = to.r();
    const double gap = dist - bound_radius;
    if (gap > 0.0) {
      const double pace = std::min(type.player_speed_max,
                                   dash_reach_rate_cos(to.dot(body_unit) / dist, sp) * accel / (1.0 - type.player_decay));
      const double drift = std::max(0.0, m.vel.dot(to) / dist) / (1.0 - type.player_decay);
      const double dashing = std::min(straight.upto(n), drift + n * pace);
      const double turning = n >= 1 ? first_drift + after_turn.upto(n - 1) : 0.0;
      if (gap > std::max(dashing, turning) + kBoundSlack) continue;
      // Closer: the same along the line to the point (the start velocity may point away).
      const double along = m.vel.dot(to) / dist;
      const double rate = dash_reach_rate_cos(to.dot(body_unit) / dist, sp);
      const double dashing_along = straight.upto_along(n, along, rate, 0);
      const double turning_along = n >= 1 ? after_turn.upto_along(n - 1, along, 1.0, 1) : 0.0;
      if (gap > std::max(dashing_along, turning_along) + kBoundSlack) continue;
    }
    const ReachGoal goal = goal_at(p);
    const Reach r = reach_by(m, goal, n, sp, options.policy);
    if (r.reachable()) return found(t, p, goal, r);
  }
  if (searched == last) return {};
  Interception bound;
  bound.cycles = searched + 1;
  bound.point = path_[static_cast<std::size_t>(std::min(searched + 1, path_len_ - 1))];
  bound.lower_bound = true;
  return bound;
}

void InterceptTable::build(const BallState& ball, std::span<const TablePlayer> players, const sim::ServerParams& sp,
                           const TableOptions& options) {
  predict_ball(ball, sp, options);
  count_ = static_cast<int>(std::min<std::size_t>(players.size(), by_player_.size()));
  fastest_teammate_ = fastest_opponent_ = self_ = -1;
  for (int i = 0; i < count_; ++i) {
    Interception it = solve(players[static_cast<std::size_t>(i)], sp, options);
    it.player = i;
    by_player_[static_cast<std::size_t>(i)] = it;
    ordered_[static_cast<std::size_t>(i)] = it;
  }
  std::stable_sort(ordered_.begin(), ordered_.begin() + count_,
                   [](const Interception& a, const Interception& b) { return a.cycles < b.cycles; });
  for (int i = 0; i < count_; ++i) {
    const Interception& it = ordered_[static_cast<std::size_t>(i)];
    const TablePlayer& p = players[static_cast<std::size_t>(it.player)];
    if (p.self && self_ < 0) self_ = it.player;
    if (!it.reachable()) continue;
    if (p.teammate && !p.self && fastest_teammate_ < 0) fastest_teammate_ = it.player;
    if (!p.teammate && fastest_opponent_ < 0) fastest_opponent_ = it.player;
  }
}

}  // namespace agents::skills
