// The planner's race for a ball (spec wrighteagle-agents §4, §6.1, §11.2): who of the players
// of a planned state first reaches a ball rolling from a kick, by a closed-form lower bound on
// each player's reach cycles, and how likely the side that wins that race on paper really gets
// the ball (a function of the cycle advantage, race_probability).
//
// The planner evaluates thousands of hypothetical kicks from hypothetical states per decision
// (a receiver's pass from where it will receive), so it cannot run the interception table of
// agents/skills on each; the table stays the judge of the real ball (the root state's loose
// ball, the kicks the agent finally sends). Here a player at `pos` with top speed `speed`
// covers reach + speed·(t − delay) in t cycles (delay: the cycles it needs to turn and
// accelerate), the safe side of the table's counts for a player already facing the ball.
#pragma once
#include <array>
#include <limits>

#include "sim/vec2.hpp"

namespace agents::maxq {

/// Never reached within the horizon.
inline constexpr int kNever = std::numeric_limits<int>::max();
/// A lead this large is a certainty for the race (and the clamp of the advantage).
inline constexpr int kSureLead = 12;
/// Cycles of a ball path followed (a kick at 3 m/cycle has rolled 95 % of its way by then).
inline constexpr int kPathCycles = 48;

/// A player as the race sees it.
struct Racer {
  sim::Vec2 pos;
  double speed = 1.05;  ///< top speed (player_speed_max of its type), m/cycle
  double reach = 1.085; ///< kickable area (the goalie in its area: its sure catch reach)
  int delay = 1;        ///< cycles before it runs at top speed
};

/// The ball after each cycle of a kick from `from` at `vel` (decay applied every cycle, as
/// rcss moves it); `out` is the first cycle it is off the pitch (kNever: it stays on).
struct BallPath {
  std::array<sim::Vec2, kPathCycles + 1> at{};  ///< at[0] = from
  std::array<double, kPathCycles + 1> speed{};  ///< the ball's speed over the cycle after at[t]
  int out = kNever;
  int goal = kNever;  ///< the first cycle past the goal line x = +52.5 between the posts (own frame)
  sim::Vec2 dir;      ///< the unit direction of the kick (the path is straight)
};

/// The path of a ball kicked at `vel` from `from`. `goal_half_width`: half the goal mouth.
BallPath ball_path(sim::Vec2 from, sim::Vec2 vel, double decay, double goal_half_width);

/// The first cycle t ≥ 1 at which `r` can have the ball of `path` within reach (the ball at
/// rest after the horizon is reached in closed form); kNever when the ball is off the pitch
/// first, or when it is not reached by cycle `limit` (a race already won by someone else
/// that early need not be searched further).
int first_reach(const BallPath& path, const Racer& r, int limit = kNever);

/// The first cycle at which `r` can be within reach of the fixed point `p` (0 when already).
int cycles_to(const Racer& r, sim::Vec2 p);

/// The advantages race_probability tells apart: simulated passes are won about as often at
/// every advantage below kRaceLowLead as at kRaceLowLead (a floor near 0.15: a chaser's
/// lower bound is met less often than a receiver's), and about as often above kRaceHighLead
/// as at it (a ceiling near 0.95); README, "The planner's race".
inline constexpr int kRaceLowLead = -1;
inline constexpr int kRaceHighLead = 2;

/// The advantage as race_probability's logistic sees it: clamped to [kRaceLowLead, kRaceHighLead].
int race_lead(int advantage);

/// Probability that the side ahead on paper by `advantage` cycles (the other side's first
/// reach minus its own) really gets the ball first: a logistic in race_lead(advantage),
/// fitted from simulated passes (README, "The planner's race"); certain (0 or 1) at
/// |advantage| ≥ kSureLead (a race not run).
double race_probability(int advantage);

/// Probability that a player keeps (or wins) a ball at its feet when the nearest opponent can
/// be at it `margin` cycles after it (a dribble's run, a hold, a press: cycles_to margins,
/// not a kicked ball's race). Not fitted yet: the logistic −0.5 + 0.9·margin that the pass
/// fit replaced (simulated passes do not apply: an opponent at the ball tackles, it need not
/// control a rolling ball).
double keep_probability(int margin);

/// The advantage of a side that reaches at `ours` over one that reaches at `theirs` (kNever
/// stands for a race not run: a large lead).
int advantage(int ours, int theirs);

}  // namespace agents::maxq
