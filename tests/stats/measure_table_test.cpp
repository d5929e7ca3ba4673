// Sets of per-match numbers: columns (values without NaN), the summary, and the comparison of
// two sets on constructed matches with the known values of sample_tests_test.cpp.
#include "tools/stats/measure_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

std::vector<pitch::MatchMeasures> set_of(const std::vector<double>& x, const std::vector<double>& y,
                                         double constant) {
  std::vector<pitch::MatchMeasures> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    pitch::MatchMeasures m;
    m.source = "match " + std::to_string(i);
    m.values = {{"x", x[i]}, {"y", i < y.size() ? y[i] : std::nan("")}, {"zero", constant}};
    out.push_back(m);
  }
  return out;
}

TEST(MeasureTable, ColumnsLeaveOutMissingValues) {
  const auto set = set_of({1, 2, 3}, {5, 7}, 0);
  const auto cols = pitch::columns_of(set);
  ASSERT_EQ(cols.size(), 3u);
  EXPECT_EQ(cols[0].name, "x");
  EXPECT_EQ(cols[1].values, (std::vector<double>{5, 7}));
  const auto lines = pitch::summarize_columns(cols);
  EXPECT_DOUBLE_EQ(lines[0].mean.mean, 2.0);
  EXPECT_EQ(lines[1].n, 2);
  // mean 2, s = 1, t_{0.975, 2} = 4.302653: 2 ± 2.484138.
  EXPECT_NEAR(lines[0].mean.ci.lo, 2.0 - 4.302652729911275 / std::sqrt(3.0), 1e-9);
  const std::string table = pitch::format_stats_summary(lines, 3);
  EXPECT_NE(table.find("3 matches"), std::string::npos) << table;
  EXPECT_NE(table.find("x"), std::string::npos) << table;
}

TEST(MeasureTable, ComparisonWithHolmOverTheTestedStatistics) {
  // x: the samples A and B of sample_tests_test.cpp (Welch p 0.00600586, exact M-W p 4/462);
  // y: identical samples (p = 1); zero: 0 in every match (not tested).
  const auto a = set_of({1.2, 3.4, 2.2, 5.0, 4.1}, {1, 2, 3, 4, 5}, 0);
  const auto b = set_of({6.3, 5.5, 7.1, 4.8, 6.0, 8.2}, {1, 2, 3, 4, 5}, 0);
  const pitch::Comparison c = pitch::compare_sets(a, b);
  ASSERT_EQ(c.lines.size(), 3u);
  const auto& x = c.lines[0];
  EXPECT_TRUE(x.tested);
  EXPECT_NEAR(x.difference, 37.9 / 6.0 - 3.18, 1e-12);
  EXPECT_NEAR(x.welch.p, 0.00600586369230887, 1e-12);
  EXPECT_NEAR(x.mann_whitney.p, 4.0 / 462.0, 1e-15);
  // Two tested statistics: Holm doubles the smaller p (0.0120, 0.0173: above 0.01).
  EXPECT_NEAR(x.welch_holm, 2 * 0.00600586369230887, 1e-12);
  EXPECT_NEAR(x.mann_whitney_holm, 8.0 / 462.0, 1e-15);
  EXPECT_TRUE(c.lines[1].tested);
  EXPECT_NEAR(c.lines[1].welch.p, 1.0, 1e-12);
  EXPECT_TRUE(c.lines[2].constant);
  EXPECT_FALSE(c.lines[2].tested);
  EXPECT_TRUE(c.differ_welch().empty());
  // At α = 0.05 x differs by both tests.
  const pitch::Comparison loose = pitch::compare_sets(a, b, 0.05);
  EXPECT_EQ(loose.differ_welch(), (std::vector<std::string>{"x"}));
  EXPECT_EQ(loose.differ_mann_whitney(), (std::vector<std::string>{"x"}));
  const std::string text = pitch::format_comparison(loose);
  EXPECT_NE(text.find("Welch: x; Mann–Whitney: x"), std::string::npos) << text;
  EXPECT_NE(text.find("not tested): zero (0)"), std::string::npos) << text;
}

TEST(MeasureTable, StatisticsOfOneSetOnlyAreNamed) {
  std::vector<pitch::MatchMeasures> a(2), b(2);
  for (auto& m : a) m.values = {{"goals_l", 1}, {"kick_offs_l", 2}};
  for (auto& m : b) m.values = {{"goals_l", 1}};
  const pitch::Comparison c = pitch::compare_sets(a, b);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.only_one, (std::vector<std::string>{"kick_offs_l"}));
}

}  // namespace
