// The CPU time of an agent's decisions, for the reports (pitch match, pitch batch): measured
// around each decision as the thread's CPU time, kept here and never read by the decision
// itself (so that the match stays the same whatever the machine's speed).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace agents {

/// The CPU time the calling thread has used so far (ns; CLOCK_THREAD_CPUTIME_ID).
std::int64_t thread_cpu_ns();

/// One agent's decision times.
struct DecisionTimes {
  std::vector<std::int64_t> ns;  ///< one per decision, in order
  void add(std::int64_t t) { ns.push_back(t); }
};

/// A team's decisions summed up.
struct DecisionSummary {
  std::int64_t count = 0;
  double mean_ms = 0.0;
  double p99_ms = 0.0;  ///< the decision time 99 % of the decisions do not exceed (nearest rank)
  double max_ms = 0.0;
};

/// The summary of every decision in `times` (null entries skipped).
DecisionSummary summarize(const std::vector<const DecisionTimes*>& times);

/// Decision times binned in quarter octaves (bucket k: [2^(k/4), 2^((k+1)/4)) µs, the first
/// from 0, the last to infinity), with their exact count, sum and maximum: what a batch keeps
/// per match and side, so that its p99 over many matches can be had without every time.
struct DecisionHistogram {
  static constexpr int kBuckets = 96;
  std::array<std::int64_t, kBuckets> counts{};
  std::int64_t count = 0;
  double sum_ms = 0.0;
  double max_ms = 0.0;

  void add(std::int64_t ns);
  void merge(const DecisionHistogram& o);
  /// The upper edge (ms) of the bucket that holds the q-quantile (nearest rank), within a
  /// quarter octave above the true value, and never above max_ms; 0 when empty.
  double quantile_ms(double q) const;
  static int bucket_of(std::int64_t ns);
  static double upper_edge_ms(int bucket);
  friend bool operator==(const DecisionHistogram&, const DecisionHistogram&) = default;
};

/// The histogram of every decision in `times` (null entries skipped).
DecisionHistogram histogram(const std::vector<const DecisionTimes*>& times);

}  // namespace agents
