#include "agents/decision_times.hpp"

#include <algorithm>
#include <cmath>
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

int DecisionHistogram::bucket_of(std::int64_t ns) {
  const double us = static_cast<double>(ns) / 1000.0;
  if (us < 1.0) return 0;
  return std::min(kBuckets - 1, 1 + static_cast<int>(std::floor(4.0 * std::log2(us))));
}

double DecisionHistogram::upper_edge_ms(int bucket) { return std::exp2(static_cast<double>(bucket) / 4.0) / 1000.0; }

void DecisionHistogram::add(std::int64_t ns) {
  ++counts[static_cast<std::size_t>(bucket_of(ns))];
  ++count;
  const double ms = static_cast<double>(ns) / 1e6;
  sum_ms += ms;
  max_ms = std::max(max_ms, ms);
}

void DecisionHistogram::merge(const DecisionHistogram& o) {
  for (int k = 0; k < kBuckets; ++k) counts[static_cast<std::size_t>(k)] += o.counts[static_cast<std::size_t>(k)];
  count += o.count;
  sum_ms += o.sum_ms;
  max_ms = std::max(max_ms, o.max_ms);
}

double DecisionHistogram::quantile_ms(double q) const {
  if (count == 0) return 0.0;
  const auto rank = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count)));
  std::int64_t seen = 0;
  for (int k = 0; k < kBuckets; ++k) {
    seen += counts[static_cast<std::size_t>(k)];
    if (seen >= std::max<std::int64_t>(rank, 1)) return std::min(max_ms, upper_edge_ms(k));
  }
  return max_ms;
}

DecisionHistogram histogram(const std::vector<const DecisionTimes*>& times) {
  DecisionHistogram h;
  for (const DecisionTimes* t : times)
    if (t != nullptr)
      for (const std::int64_t ns : t->ns) h.add(ns);
  return h;
}

}  // namespace agents
