// The decision-time records of a planning team: the exact summary of one match and the
// quarter-octave histogram a batch merges over matches.
#include "agents/decision_times.hpp"

#include <gtest/gtest.h>

namespace {

using agents::DecisionHistogram;

TEST(DecisionTimes, SummaryIsExactAndP99IsTheNearestRank) {
  agents::DecisionTimes t;
  for (int i = 1; i <= 200; ++i) t.add(static_cast<std::int64_t>(i) * 10000);  // 0.01 .. 2.00 ms
  const agents::DecisionSummary s = agents::summarize({&t, nullptr});
  EXPECT_EQ(s.count, 200);
  EXPECT_NEAR(s.mean_ms, 1.005, 1e-12);
  EXPECT_NEAR(s.p99_ms, 1.98, 1e-12);  // the 198th of 200
  EXPECT_NEAR(s.max_ms, 2.0, 1e-12);
}

TEST(DecisionTimes, HistogramBucketsAreQuarterOctaves) {
  EXPECT_EQ(DecisionHistogram::bucket_of(500), 0);         // under a microsecond
  EXPECT_EQ(DecisionHistogram::bucket_of(1000), 1);        // 1 µs
  EXPECT_EQ(DecisionHistogram::bucket_of(1999), 4);
  EXPECT_EQ(DecisionHistogram::bucket_of(2000), 5);        // 2 µs: one octave up
  EXPECT_EQ(DecisionHistogram::bucket_of(1000000000000), DecisionHistogram::kBuckets - 1);
  // Every time lies below its bucket's upper edge, within a quarter octave of it.
  for (std::int64_t ns = 1000; ns < 100000000; ns = ns * 13 / 10) {
    const int k = DecisionHistogram::bucket_of(ns);
    EXPECT_LT(static_cast<double>(ns) / 1e6, DecisionHistogram::upper_edge_ms(k));
    EXPECT_GE(static_cast<double>(ns) / 1e6 * 1.1893, DecisionHistogram::upper_edge_ms(k));
  }
}

TEST(DecisionTimes, MergedHistogramsGiveTheQuantileOfAll) {
  agents::DecisionTimes a, b;
  for (int i = 0; i < 990; ++i) a.add(50000);  // 0.05 ms
  for (int i = 0; i < 10; ++i) b.add(3000000);  // 3 ms: the slowest 1 %
  DecisionHistogram h = agents::histogram({&a});
  h.merge(agents::histogram({&b}));
  EXPECT_EQ(h.count, 1000);
  EXPECT_NEAR(h.max_ms, 3.0, 1e-12);
  EXPECT_LT(h.quantile_ms(0.99), 0.06);  // the 990th is still a fast one
  EXPECT_GT(h.quantile_ms(0.99), 0.05);
  EXPECT_NEAR(h.quantile_ms(0.995), 3.0, 1e-12);  // capped at the maximum
  EXPECT_EQ(DecisionHistogram{}.quantile_ms(0.99), 0.0);
}

}  // namespace
