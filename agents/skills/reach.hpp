// The reach model (spec wrighteagle-agents §6.3 CycleNeedToPoint, rcss §3.4, §4.1, §4.2, §5):
// how many cycles a player needs to bring its centre within a radius of a point, and the
// first command of the fastest way. The ways compared ("plans"):
//   - Dash: no turn; dash every cycle toward the point in whatever rcss direction points at
//     it (forward, sideways, backward: omni-direction, rates of spec §4.1);
//   - Turn k: k turns (1 .. max_turns) that face the point, then dashes as above;
//   - TurnBack k: k turns that put the back to the point, then backward dashes.
// Each plan is simulated cycle by cycle with body_physics (the server's caps, decay, effort,
// stamina and recovery; the stamina-capped power of stamina_budget), so its count is exact
// for the noise-free server. The plan set is closed under its own continuation: after the
// first command of a plan the rest of it is again a plan, which is what makes NavTo (which
// sends that first command every cycle) arrive in the predicted number of cycles.
#pragma once
#include <cstdint>
#include <limits>
#include <optional>

#include "agents/skills/mover.hpp"
#include "sim/command.hpp"
#include "sim/params.hpp"

namespace agents::skills {

/// The count of a point that cannot be reached within the limit.
inline constexpr int kUnreachable = std::numeric_limits<int>::max();
/// Cycles a reach search looks ahead by default: the pitch's diagonal at a tired player's pace.
inline constexpr int kReachHorizon = 400;
/// Turns a plan may take before it dashes (a half turn at top speed takes 3 to 4).
inline constexpr int kMaxTurns = 4;

/// Where a reach ends: the centre within `radius` of `point`, or, when `catchable`, the
/// point inside the goalie's sure catch area (catch_area.hpp) as the body then stands.
struct ReachGoal {
  sim::Vec2 point;
  double radius = 0.0;
  bool catchable = false;
};

/// Which dashes the plans may use.
struct DashPolicy {
  double power = 100.0;       ///< the wanted power, before the stamina cap
  bool back = true;           ///< dashes with |dir| > 90°, and the TurnBack plans
  bool omni = true;           ///< dashes in directions other than 0° and 180°
  int max_turns = kMaxTurns;  ///< the most turns a plan takes
};

/// How a plan moves.
enum class Approach : std::uint8_t {
  Dash,      ///< no turn: omni-direction dashes toward the point
  Turn,      ///< turns to face the point, then dashes
  TurnBack,  ///< turns the back to the point, then dashes backwards
};

/// The fastest plan found.
struct Reach {
  int cycles = kUnreachable;          ///< cycles until the goal holds (0: it holds now)
  int idle = 0;                       ///< of which the player cannot act (Mover::idle_cycles)
  Approach approach = Approach::Dash;
  int turns = 0;                      ///< turns of the plan
  std::optional<sim::Command> first;  ///< the command to send now; none when there is
                                      ///< nothing to do (arrived, idle or unreachable)
  bool reachable() const { return cycles != kUnreachable; }
};

/// The fastest plan of `m` to `goal`, at most `limit` cycles (kUnreachable beyond). Ties go
/// to the plan listed first: Dash, then Turn 1.., then TurnBack 1...
Reach reach(const Mover& m, const ReachGoal& goal, const sim::ServerParams& sp, const DashPolicy& policy = {},
            int limit = kReachHorizon);

/// The fastest plan that has `m` meet `goal` at cycle `deadline`: it arrives by then, and
/// holding at the point as NavTo does once arrived (dash_toward every cycle) keeps the goal
/// every cycle up to the deadline. Unreachable otherwise (a player passing the point too
/// fast to stay, or drifting out of it). The count is the arrival's.
Reach reach_by(const Mover& m, const ReachGoal& goal, int deadline, const sim::ServerParams& sp,
               const DashPolicy& policy = {});

/// True when `goal` holds for `m` as it stands.
bool goal_reached(const Mover& m, const ReachGoal& goal, const sim::ServerParams& sp);

/// An upper bound on the acceleration, per unit of a forward dash's, that any dash direction
/// gives along a line `angle` (rad) off the body: max over directions d of dir_rate(d)·
/// cos(d − angle) (1 straight on, about 0.52 at 90°, back_dash_rate behind). Bounds the
/// progress of a player that dashes without turning.
double dash_reach_rate(double angle, const sim::ServerParams& sp);

/// The same bound for the angle whose cosine is `cosine` (coarser near 0° and 180°; no
/// trigonometry).
double dash_reach_rate_cos(double cosine, const sim::ServerParams& sp);

/// One dash of the plans: its power and stepped direction (degrees, relative to the body).
struct DashStep {
  double power = 0.0;
  double dir = 0.0;
};

/// Which directions a dash of a plan may take.
enum class Hemisphere : std::uint8_t { Any, Back };

/// The dash the plans send toward `point` (`radius` the goal's): straight ahead (or back)
/// when that line passes close enough to the point, else the rcss direction closest to the
/// point; full stamina-capped power, less when full power would carry the next position
/// past the point along the dash. `back` plans keep to |dir| ≥ 90°.
DashStep dash_toward(const Mover& m, sim::Vec2 point, double radius, Hemisphere hemisphere, const DashPolicy& policy,
                     const sim::ServerParams& sp);

}  // namespace agents::skills
