#include "agents/maxq/race.hpp"

#include <algorithm>
#include <cmath>

#include "sim/field.hpp"

namespace agents::maxq {
namespace {

namespace field = sim::field;

/// The logistic of race_probability: p = 1 / (1 + exp(-(kRaceBias + kRaceSlope·race_lead(advantage)))).
/// Fitted by maximum likelihood to 40,000 passes raced on the simulator (`pitch races
/// --passes 40000 --seed 1`; README, "The planner's race"): p = 0.16 at an advantage of -1
/// or less, 0.44 at a tie on paper, 0.77 at +1, 0.93 at +2 or more (a tie of the simulated
/// race, the receiver and an opponent within reach in the same cycle, counts as lost).
constexpr double kRaceBias = -0.2247;
constexpr double kRaceSlope = 1.4159;

/// keep_probability's logistic (a prior, not fitted).
constexpr double kKeepBias = -0.5;
constexpr double kKeepSlope = 0.9;

bool off_pitch(sim::Vec2 p) {
  return std::fabs(p.x) > field::kPitchHalfLength || std::fabs(p.y) > field::kPitchHalfWidth;
}

}  // namespace

BallPath ball_path(sim::Vec2 from, sim::Vec2 vel, double decay, double goal_half_width) {
  BallPath path;
  path.at[0] = from;
  path.speed[kPathCycles] = 0.0;
  path.dir = vel.normalized(1.0);
  sim::Vec2 p = from, v = vel;
  double speed = vel.r();
  for (int t = 1; t <= kPathCycles; ++t) {
    path.speed[static_cast<std::size_t>(t - 1)] = speed;  // (the skip in first_reach only needs a bound)
    speed *= decay;
    p += v;
    v *= decay;
    path.at[static_cast<std::size_t>(t)] = p;
    if (path.out == kNever && off_pitch(p)) {
      path.out = t;
      if (p.x > field::kPitchHalfLength && std::fabs(p.y) < goal_half_width) path.goal = t;
    }
  }
  return path;
}

int cycles_to(const Racer& r, sim::Vec2 p) {
  const double gap = (p - r.pos).r() - r.reach;
  if (gap <= 0.0) return 0;
  return r.delay + static_cast<int>(std::ceil(gap / r.speed));
}

int first_reach(const BallPath& path, const Racer& r, int limit) {
  const int last = std::min({kPathCycles, path.out == kNever ? kPathCycles : path.out - 1, limit});
  // No point of the straight path is nearer than the player's distance to its line: the
  // cycles that distance needs are a first lower bound.
  const sim::Vec2 rel = r.pos - path.at[0];
  const double off_line = std::fabs(path.dir.x * rel.y - path.dir.y * rel.x);
  int t = 1;
  if (off_line > r.reach) t = std::max(t, r.delay + static_cast<int>((off_line - r.reach) / r.speed));
  while (t <= last) {
    const double run = r.reach + r.speed * std::max(0, t - r.delay);
    const sim::Vec2 d = path.at[static_cast<std::size_t>(t)] - r.pos;
    const double d2 = d.x * d.x + d.y * d.y;
    if (d2 <= run * run) return t;
    // The gap closes by at most the ball's speed (falling) and the player's each cycle: the
    // cycles it cannot close are skipped.
    const double gap = std::sqrt(d2) - run;
    const double closing = path.speed[static_cast<std::size_t>(t)] * (1.0 + 1e-9) + r.speed;
    t += std::max(1, static_cast<int>(gap / closing));
  }
  if (path.out != kNever || limit <= kPathCycles) return kNever;
  // The ball at the end of the horizon hardly moves on: reached where it lies.
  return std::max(kPathCycles + 1, cycles_to(r, path.at[kPathCycles]));
}

int advantage(int ours, int theirs) {
  if (ours == kNever) return theirs == kNever ? 0 : -kSureLead;
  if (theirs == kNever) return kSureLead;
  return std::clamp(theirs - ours, -kSureLead, kSureLead);
}

int race_lead(int adv) { return std::clamp(adv, kRaceLowLead, kRaceHighLead); }

double race_probability(int adv) {
  if (adv >= kSureLead) return 1.0;
  if (adv <= -kSureLead) return 0.0;
  return 1.0 / (1.0 + std::exp(-(kRaceBias + kRaceSlope * race_lead(adv))));
}

double keep_probability(int margin) {
  if (margin >= kSureLead) return 1.0;
  if (margin <= -kSureLead) return 0.0;
  return 1.0 / (1.0 + std::exp(-(kKeepBias + kKeepSlope * margin)));
}

}  // namespace agents::maxq
