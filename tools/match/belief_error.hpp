// How right the agents' beliefs are: every agent's belief (agents::Agent::belief) against the
// true world, each cycle, at the moment the agent decides (its percepts describe the world as
// it is then). Errors are distances in metres (m/cycle for the ball's velocity); each item is
// summarised over all its samples, over those seen this cycle and over those not seen for 5
// cycles or more, with the share of errors inside the belief's own 95 % circle (its variance
// honest: about 0.95).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "agents/world_model/world_model.hpp"
#include "sim/world.hpp"
#include "tools/match/match.hpp"

namespace pitch {

/// What is measured.
enum class BeliefItem { OwnPosition, Ball, BallVelocity, Teammates, Opponents };
inline constexpr int kBeliefItems = 5;

/// Which samples of an item.
enum class BeliefSubset { All, SeenNow, Unseen5 };
inline constexpr int kBeliefSubsets = 3;
/// "Not seen for this many cycles or more".
inline constexpr int kUnseenCycles = 5;

/// One item over one subset.
struct ErrorSummary {
  long n = 0;
  double median = 0.0, p95 = 0.0;
  double in95 = 0.0;  ///< share of errors within 2.45 standard deviations (the 95 % circle of a 2-D normal)
};

/// The errors of many beliefs, sample by sample.
class BeliefErrors {
 public:
  /// One agent's belief (of player `slot`) against `world`, the state it was formed in.
  void add(const sim::World& world, int slot, const agents::world_model::WorldModel& wm);
  ErrorSummary summary(BeliefItem item, BeliefSubset subset) const;
  /// Samples where the belief had nothing (not located, ball unknown, player never seen).
  long missing(BeliefItem item) const { return missing_[static_cast<std::size_t>(item)]; }

 private:
  struct Samples {
    std::vector<float> errors;
    long inside = 0;  // within the 95 % circle
  };
  void sample(BeliefItem item, double error, double variance, int age);
  std::array<std::array<Samples, kBeliefSubsets>, kBeliefItems> samples_{};
  std::array<long, kBeliefItems> missing_{};
};

/// A match with its beliefs measured.
struct BeliefReport {
  MatchResult result;
  BeliefErrors errors;
  long decisions = 0;            ///< agent decisions measured
  long without_belief = 0;       ///< decisions by agents that expose no belief (not measured)
  bool said = false;             ///< the agents were made to say say_this_cycle's message
  long heard = 0;                ///< teammates' messages the beliefs took in
};

/// Plays the match of `config` (no game log) and measures every agent's belief every cycle.
/// With `say`, every agent with a belief that sends no say of its own also says what
/// agents::world_model::say_this_cycle decides (as a team using it would). Throws
/// MatchInputError as run_match does.
BeliefReport measure_belief(const MatchConfig& config, bool say = false);

/// The report as a table, one row per item.
std::string format_belief_report(const BeliefReport& report);

}  // namespace pitch
