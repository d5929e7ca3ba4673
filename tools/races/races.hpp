// The planner's race against the simulator: passes kicked as the `maxq` team kicks them
// (target and first speed of SoccerDomain::pass, the kick skill, the server's kick and motion
// noise), then raced on sim::Simulator by the receiver and 1–3 opponents, each running the
// interception skill of agents/skills every cycle from the true state (no belief: what is
// measured is the race model, not perception). Each pass is recorded with the cycle
// advantage SoccerDomain::pass computed at the kick and with who got the ball; the logistic
// of race_probability is fitted to them by maximum likelihood (`pitch races`, README "The
// planner's race").
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace pitch {

struct RaceOptions {
  int passes = 20'000;          ///< passes raced (situations whose pass the domain refuses are drawn again)
  std::uint64_t seed = 1;       ///< the situations, the simulator's noise and its player types
  double hetero_share = 0.5;    ///< share of the players given a random heterogeneous type (else type 0)
  /// Share of the drawn passes kept whose advantage lies beyond race_probability's clamp
  /// ([kRaceLowLead, kRaceHighLead]): the passes the logistic tells apart are the ones raced
  /// most (the others are kept to weigh the clamp's ends as the situations have them).
  double tail_share = 0.35;
};

/// How a simulated pass ended.
enum class PassEnd : std::uint8_t {
  Received,    ///< the receiver had the ball within its kickable area first
  Taken,       ///< an opponent had it first
  Tie,         ///< both in the same cycle (lost: the opponent contests it)
  Out,         ///< the ball left the pitch first (lost)
  Unresolved,  ///< nobody within kMaxRaceCycles (lost)
};

/// Cycles after the kick after which a race counts as unresolved.
inline constexpr int kMaxRaceCycles = 150;

struct SimulatedPass {
  int advantage = 0;  ///< SoccerDomain::pass's cycle advantage at the kick
  double p = 0.0;     ///< its completion probability (race_probability of the advantage)
  PassEnd end = PassEnd::Unresolved;
  int opponents = 0;
  int kicks = 0;      ///< kick commands until the ball left the kicker
  int cycles = 0;     ///< from the first kick to the end
  bool received() const { return end == PassEnd::Received; }
};

struct RaceData {
  std::vector<SimulatedPass> passes;
  std::int64_t refused = 0;   ///< situations whose pass the domain does not make (offside, range, ...)
  std::int64_t thinned = 0;   ///< passes beyond the clamp left out (RaceOptions::tail_share)
  std::int64_t unkicked = 0;  ///< passes the kicker could not get away in 3 kicks (not raced)
};

/// Races `options.passes` passes (deterministic in the options).
RaceData simulate_passes(const RaceOptions& options);

/// One advantage's passes.
struct AdvantageRow {
  int advantage = 0;
  int passes = 0;
  int received = 0;
  double observed() const { return passes > 0 ? static_cast<double>(received) / passes : 0.0; }
};
/// The passes by advantage, every advantage from -kSureLead to kSureLead (empty rows too).
std::vector<AdvantageRow> by_advantage(std::span<const SimulatedPass> passes);

/// The logistic p = 1 / (1 + exp(-(bias + slope·race_lead(advantage)))) of the largest
/// likelihood over the passes with |advantage| < kSureLead (certain by definition).
struct RaceFit {
  double bias = 0.0, slope = 0.0;
  double log_likelihood = 0.0;
  int passes = 0;
  int iterations = 0;
  double probability(int advantage) const;
};
RaceFit fit_race(std::span<const AdvantageRow> rows);

/// Passes by predicted probability (bins of width 1/bins; p = 1 goes in the last).
struct ProbabilityBin {
  double lo = 0.0, hi = 0.0;
  int passes = 0;
  int received = 0;
  double predicted = 0.0;  ///< mean predicted probability
  double observed() const { return passes > 0 ? static_cast<double>(received) / passes : 0.0; }
};
std::vector<ProbabilityBin> by_probability(std::span<const SimulatedPass> passes, int bins = 10);

/// The passes as CSV, one a line: advantage,p,end,opponents,kicks,cycles (end: received,
/// taken, tie, out, unresolved), under a header line.
std::string races_csv(std::span<const SimulatedPass> passes);

/// The report of `pitch races`: counts, the advantage table (passes, observed, model, fit),
/// the fitted constants and the probability bins.
std::string format_races(const RaceOptions& options, const RaceData& data, double seconds);

}  // namespace pitch
