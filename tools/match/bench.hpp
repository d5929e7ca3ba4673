// `pitch bench`: a fixed set of seeded short matches whose state hash is the
// behaviour signature. A change in the signature is a change in behaviour; the value is
// pinned in tests/match/match_test.cpp (Bench.SignatureIsPinned) and changes in the commit
// that changes behaviour, which names it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tools/match/match.hpp"

namespace pitch {

/// One bench match and its own signature.
struct BenchMatch {
  MatchResult result;
  std::uint64_t signature = 0;
};

/// All bench matches and the combined signature (one hash over every step of every match).
struct BenchResult {
  std::vector<BenchMatch> matches;
  std::uint64_t signature = 0;
  long steps = 0;
  int positions = 0;  ///< planner decisions on fixed positions in the signature
  double wall_seconds = 0.0;
};

/// Fixed positions per search depth whose maxq decisions enter the signature.
inline constexpr int kBenchPositions = 32;

/// The bench matches: chaser vs chaser, seeds 5, 7 and 12; rules vs chaser, seed 3; rules vs
/// rules, seed 4; maxq vs rules, seed 6; maxq (search=maxq-op) vs maxq, seed 8; 600 cycles
/// each (server::half_time=30, no extra time, no shoot-out), rcss defaults (no config files),
/// no log.
std::vector<MatchConfig> bench_matches();

/// Plays the bench matches in order and hashes every step's whole simulator state
/// (sim::state_hash: world, physics stream, referees, pending messages), then the maxq
/// planner's choice and value on kBenchPositions sampled positions at each depth 1..4.
BenchResult run_bench();

}  // namespace pitch
