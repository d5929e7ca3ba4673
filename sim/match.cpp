// One cycle of a match (Match::play_cycle): the rcss order, written once for every caller.
#include "sim/match.hpp"

#include <numeric>
#include <span>

namespace sim {

Match::Match(std::shared_ptr<const Model> model, std::uint64_t seed, MatchOptions options)
    : Match(Simulator(std::move(model), seed), seed, std::move(options)) {}

Match::Match(Simulator sim, std::uint64_t seed, MatchOptions options)
    : options_(std::move(options)),
      sim_(std::move(sim)),
      perception_(seed),
      order_rng_(seed, StreamId::CommandOrder) {
  std::iota(order_.begin(), order_.end(), 0);
}

void Match::sense() {
  perception_.sense(sim_);
  sensed_ = true;
}

void Match::play_cycle(CycleDriver& driver) {
  const ServerParams& sp = sim_.sp();
  // What every player received after the last step (before the first step: nothing yet).
  if (options_.perceive && steps_ > 0 && !sensed_) sense();

  driver.before_commands(*this);

  // Every player decides on its own percepts; then the commands reach the server one client
  // after another, and each acts when it arrives (spec §3.2).
  static constexpr std::array<int, kNumPlayers> kAllSlots = [] {
    std::array<int, kNumPlayers> a{};
    for (int i = 0; i < kNumPlayers; ++i) a[static_cast<std::size_t>(i)] = i;
    return a;
  }();
  const bool drawn = options_.fixed_order.empty();
  const std::span<const int> deciders = drawn ? std::span<const int>(kAllSlots) : std::span<const int>(options_.fixed_order);
  for (int slot : deciders) {
    Commands& c = commands_[static_cast<std::size_t>(slot)];
    c.clear();
    driver.decide(*this, slot, c);
  }
  if (drawn) order_rng_.shuffle(order_.begin(), order_.end());
  for (int slot : drawn ? std::span<const int>(order_) : deciders) {
    for (const Command& c : commands_[static_cast<std::size_t>(slot)]) {
      driver.before_execute(*this, slot, c);
      sim_.execute(slot, c);
    }
  }

  // rcss auto mode: kick off once kick_off_wait steps have passed in before_kick_off,
  // at time 0 and at every half boundary (spec §7.2).
  if (options_.auto_kick_off && sim_.world().mode == PlayMode::BeforeKickOff) {
    if (waited_before_kick_off_ >= sp.kick_off_wait) {
      sim_.kick_off();
      waited_before_kick_off_ = 0;
    } else {
      ++waited_before_kick_off_;
    }
  }
  driver.after_commands(*this);

  sim_.step();
  ++steps_;
  sensed_ = false;
  driver.after_step(*this);
}

}  // namespace sim
