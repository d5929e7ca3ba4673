// The CPU time of an agent's decisions, for the reports (pitch match, pitch batch): measured
// around each decision as the thread's CPU time, kept here and never read by the decision
// itself (so that the match stays the same whatever the machine's speed).
#pragma once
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

}  // namespace agents
