// One match as one value, and one cycle of it in one function (Match::play_cycle).
//
// A Match holds everything that changes while a match is played: the simulator (world,
// physics stream, referees' state, pending announcements and says), every player's
// perception stream, the stream that orders the commands, and the auto-mode kick-off
// counter. Parameters and player types are the shared, immutable sim::Model. `Match b = a;`
// branches a match: both then play on exactly alike. What decides the commands (agents,
// a recorded trace) and what watches the match (logs, observers, comparisons) are not in it:
// they are a CycleDriver, passed to each cycle.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/command.hpp"
#include "sim/perceive.hpp"
#include "sim/referee/components.hpp"
#include "sim/rng.hpp"
#include "sim/simulator.hpp"
#include "sim/state_visit.hpp"

namespace sim {

/// How the cycles of a match are played (not rcss parameters).
struct MatchOptions {
  /// rcss auto mode: kick off once kick_off_wait steps have passed in before_kick_off, at
  /// time 0 and at every half boundary (spec §7.2). Replays, whose trainer kicks off: false.
  bool auto_kick_off = true;
  /// Build every enabled player's percepts after each step. Replays that sense on their
  /// own schedule: false.
  bool perceive = true;
  /// The slots whose commands are taken and executed, in this order, every cycle (replays:
  /// the recorded order). Empty: all 22 slots, in an order drawn every cycle from the
  /// match's CommandOrder stream, as rcssserver receives its clients in an order set by
  /// timing (a fixed order would let one side's kick or catch always act first).
  std::vector<int> fixed_order;
};

class Match;

/// The parts of a cycle that differ between its callers. Only decide() is required.
class CycleDriver {
 public:
  virtual ~CycleDriver() = default;
  /// Trainer (offline coach) commands of this cycle: they reach the server before any player's.
  virtual void before_commands(Match& /*match*/) {}
  /// Appends the commands player `slot` sends this cycle to `out` (empty on entry). The
  /// player decides on what it received after the last step: match.percepts().
  virtual void decide(const Match& match, int slot, Commands& out) = 0;
  /// Called just before `command` of player `slot` is executed (replays force recorded draws).
  virtual void before_execute(Match& /*match*/, int /*slot*/, const Command& /*command*/) {}
  /// After every command and the auto kick-off, before the step (classic-mode sees).
  virtual void after_commands(Match& /*match*/) {}
  /// After the step, before its percepts are built (unless a driver builds them here with
  /// match.sense()): logs, observers, comparisons, state snapshots.
  virtual void after_step(Match& /*match*/) {}
};

class Match {
 public:
  /// A match on `model`; `seed` seeds the physics, perception and command order streams.
  Match(std::shared_ptr<const Model> model, std::uint64_t seed, MatchOptions options = {});
  /// A match over an existing stadium (set up by the caller: connections, names, types).
  Match(Simulator sim, std::uint64_t seed, MatchOptions options = {});

  Simulator& sim() { return sim_; }
  const Simulator& sim() const { return sim_; }
  const World& world() const { return sim_.world(); }
  const MatchOptions& options() const { return options_; }
  /// Steps played so far (stoppages included).
  long steps() const { return steps_; }

  /// The percepts built by the last sense(): what every player received after the last
  /// step. nullptr while the state has not been sensed since it last changed by a step, and
  /// before the first step, when only the connection messages have arrived.
  const Perception* percepts() const { return sensed_ ? &perception_ : nullptr; }
  /// The order in which the last cycle's commands were executed (when drawn).
  const std::array<int, kNumPlayers>& order() const { return order_; }
  /// True when the percepts of the state as it is now have been built.
  bool sensed() const { return sensed_; }
  /// Runs the sensors on the state as it is now: every enabled player's sense_body, hears
  /// (consuming the announcements and says) and see when one is due. play_cycle calls it
  /// once after each step; tests call it after moving things by hand.
  void sense();

  /// One cycle, in the rcss order:
  ///   percepts of the last step (when options().perceive and not yet built)
  ///   driver.before_commands            trainer commands
  ///   driver.decide, for every slot      each player's commands, on its own percepts
  ///   execute, slot by slot in the drawn (or fixed) order; commands act when received
  ///   auto kick-off                      rcss auto mode, at half boundaries
  ///   driver.after_commands
  ///   sim.step()                         move, collide, time, referees, stamina (spec §3.3)
  ///   driver.after_step                  log, observers
  void play_cycle(CycleDriver& driver);

  /// Every member of the state, for sim/state_visit.hpp: the simulator, the streams and
  /// the counters. Walked between a step and its sensing (see sensed()).
  template <class V, class Self>
  static void visit_state(V& v, Self& m) {
    visit(v, "sim", m.sim_);
    visit(v, "perception", m.perception_);
    visit(v, "order_rng", m.order_rng_);
    visit(v, "order", m.order_);
    v.leaf("waited_before_kick_off", m.waited_before_kick_off_);
    v.leaf("steps", m.steps_);
    v.leaf("sensed", m.sensed_);
  }

 private:
  MatchOptions options_;
  Simulator sim_;
  Perception perception_;
  Rng order_rng_;
  std::array<int, kNumPlayers> order_{};  ///< the last drawn order: each draw shuffles it further
  int waited_before_kick_off_ = 0;
  long steps_ = 0;
  bool sensed_ = false;
  std::array<Commands, kNumPlayers> commands_;  ///< one cycle's commands (a reused buffer, not state)
};

template <class V, class Self>
void Simulator::visit_state(V& v, Self& s) {
  visit(v, "world", s.world_);
  visit(v, "rng", s.rng_);
  // Whether there are referees is the model's (options.referee_enabled), not state.
  if (s.referee_) visit(v, "referee", s.referee_->core());
  visit(v, "pending_announcements", s.pending_announcements_);
  visit(v, "said", s.said_);
  visit(v, "say_positions", s.say_positions_);
  visit(v, "forced_tackle", s.forced_tackle_);
  v.leaf("reset_pending", s.reset_pending_);
  visit(v, "types_fixed", s.types_fixed_);
}

template <class V, Is<Simulator::Said> T>
void visit_fields(V& v, T& s) {
  v.leaf("slot", s.slot);
  v.leaf("message", s.message);
}

}  // namespace sim
