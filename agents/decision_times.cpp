#include "agents/decision_times.hpp"

#include <algorithm>
#include <ctime>

namespace agents {

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

DecisionSummary summarize(const std::vector<const DecisionTimes*>& times) {
  std::vector<std::int64_t> all;
  for (const DecisionTimes* t : times)
    if (t != nullptr) all.insert(all.end(), t->ns.begin(), t->ns.end());
  DecisionSummary s;
  if (all.empty()) return s;
  std::sort(all.begin(), all.end());
  s.count = static_cast<std::int64_t>(all.size());
  double sum = 0.0;
  for (const std::int64_t v : all) sum += static_cast<double>(v);
  s.mean_ms = sum / static_cast<double>(all.size()) / 1e6;
  // Nearest rank: the ceil(0.99·n)-th smallest.
  const std::size_t rank = (99 * all.size() + 99) / 100;
  s.p99_ms = static_cast<double>(all[std::max<std::size_t>(rank, 1) - 1]) / 1e6;
  s.max_ms = static_cast<double>(all.back()) / 1e6;
  return s;
}

}  // namespace agents
