// What must never happen in a match of sensible teams, counted from the world after every
// step (a run_match StepObserver, like MatchStatsCollector): play that is stuck, set plays
// nobody takes, and the agents' illegal actions. Arrays are [left, right].
//  - stuck spells: stretches of more than kStuckCycles consecutive play_on steps in which
//    the ball lay still (speed below kStillSpeed); each stretch counts once.
//  - set-play timeouts: entries into drop_ball straight from a set play (kick-off, kick-in,
//    corner kick, goal kick, free kick, indirect free kick): the referee's timer ran out
//    because nobody took it (drop_ball_time).
//  - back-pass catches and catch faults: entries into back_pass_X / catch_fault_X, for the
//    team X whose goalie did it (a catch after a teammate's pass; a catch outside the area).
//  - free-kick faults: entries into free_kick_fault_X (a taker touching the ball twice).
//  - lowest stamina: the least team-mean stamina seen after any step (no team collapses).
#pragma once
#include <array>

#include "sim/simulator.hpp"
#include "sim/world.hpp"

namespace pitch {

/// A still ball in play for more than this many steps is stuck play.
inline constexpr int kStuckCycles = 100;
/// The ball counts as still below this speed (m/cycle).
inline constexpr double kStillSpeed = 0.01;

struct PlayChecks {
  int stuck_spells = 0;
  int set_play_timeouts = 0;
  std::array<int, 2> back_pass_catches{0, 0};
  std::array<int, 2> catch_faults{0, 0};
  std::array<int, 2> free_kick_faults{0, 0};
  std::array<double, 2> lowest_stamina{0.0, 0.0};  ///< team means; 0 before any step
  friend bool operator==(const PlayChecks&, const PlayChecks&) = default;
};

class PlayChecksCollector {
 public:
  void observe(const sim::World& world);
  void operator()(const sim::Simulator& sim) { observe(sim.world()); }
  const PlayChecks& checks() const { return checks_; }

 private:
  PlayChecks checks_;
  sim::PlayMode prev_mode_ = sim::PlayMode::BeforeKickOff;
  int still_ = 0;
  bool counted_ = false;
  bool seen_ = false;
};

}  // namespace pitch
