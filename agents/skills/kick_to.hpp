// KickTo: the kick sequence (one to three kicks) that sends the ball off in a wanted
// direction, or at a wanted point, at a wanted first speed (the speed the ball moves by in
// the step after the last kick). Between kicks the ball waits at places of the kicker's
// KickArea grid, out of its body and, where possible, out of the opponents' reach; the
// ball moves and decays and the kicker drifts by its velocity between kicks, exactly as the
// noise-free rcss step does (spec §3.4, §4.5, §6.2). Only the first kick is sent: the plan is
// meant to be made again every cycle.
#pragma once
#include <array>
#include <memory>
#include <span>

#include "agents/skills/kick_area.hpp"

namespace agents::skills {

/// Most kicks in one plan.
inline constexpr int kMaxKicks = 3;

/// Where the ball should go: a direction, or a point (the direction then runs from where
/// the ball is at the last kick to the point).
struct KickTarget {
  bool is_point = false;
  double dir = 0.0;  ///< radians, in the caller's frame (when !is_point)
  sim::Vec2 point;   ///< in the caller's frame (when is_point)

  static KickTarget toward(double dir_rad) { return {false, dir_rad, {}}; }
  static KickTarget at(sim::Vec2 p) { return {true, 0.0, p}; }
  /// The unit vector along which a ball kicked at `from` should leave.
  sim::Vec2 unit_from(sim::Vec2 from) const;
};

/// A kick sequence and what it is expected to do.
struct KickPlan {
  int kicks = 0;                   ///< 1..kMaxKicks; 0 when the ball is not kickable (no plan)
  sim::Command first;              ///< the kick to send this cycle (unset when kicks == 0)
  sim::Vec2 ball_vel;              ///< the ball's velocity right after the last kick (before the step's decay)
  double speed = 0.0;              ///< |ball_vel|
  bool reached = false;            ///< speed is the requested one (false: the fastest possible instead)
  std::array<sim::Vec2, kMaxKicks - 1> via{};  ///< the ball after each kick but the last (kicks - 1 used)
  double safety = 0.0;             ///< least opponent reach margin at the via places (m; large: none near)
};

/// The part of the search that does not depend on where the ball should go (the kicker's
/// places at the next cycles, their reach margins, the first kick's options), made once
/// for many targets (a clear tries dozens of directions).
class KickPlanner {
 public:
  /// `area` is the kicker's type and must outlive the planner.
  KickPlanner(const KickArea& area, const Mover& me, const BallState& ball, std::span<const Mover> opponents = {});
  ~KickPlanner();
  KickPlanner(KickPlanner&&) noexcept;
  KickPlanner& operator=(KickPlanner&&) noexcept;

  bool kickable() const;
  /// kick_to for this situation.
  KickPlan plan(const KickTarget& target, double speed, int max_kicks = kMaxKicks) const;
  /// max_kick_speeds for this situation.
  std::array<double, kMaxKicks> max_speeds(const KickTarget& target) const;

  class Search;

 private:
  std::unique_ptr<const Search> search_;
};

/// The plan that gives the ball `speed` (capped at ball_speed_max) toward `target` in the
/// fewest kicks that keep the ball out of the opponents' reach in between (the fewest kicks
/// at all, and the safest places, when none does). When no plan of up to kMaxKicks kicks
/// reaches the speed, the plan for the fastest reachable one. `area` is the kicker's type;
/// `max_kicks` (1..kMaxKicks) limits the plan's length.
KickPlan kick_to(const KickArea& area, const Mover& me, const BallState& ball, const KickTarget& target, double speed,
                 std::span<const Mover> opponents = {}, int max_kicks = kMaxKicks);

/// The fastest first speed toward `target` with at most 1, 2, 3 kicks (entry n-1), counting
/// only sequences whose waiting places are out of the opponents' reach; 0 where none.
std::array<double, kMaxKicks> max_kick_speeds(const KickArea& area, const Mover& me, const BallState& ball,
                                              const KickTarget& target, std::span<const Mover> opponents = {});

}  // namespace agents::skills
