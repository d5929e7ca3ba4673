// The batch statistics against known values. Expected numbers were computed independently
// with mpmath 1.3.0 at 30 significant digits (Python 3.11): the Wilson bounds from the
// closed formula with z = 1.959963984540054, the t quantiles with
// mpmath.findroot on 1 − I_{df/(df+t²)}(df/2, 1/2)/2 = p (mpmath.betainc, regularized),
// and the Elo values as 400·log10(p/(1−p)). Exact closed forms where they exist are noted.
#include "tools/batch/batch_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using pitch::Interval;

TEST(BatchStats, WilsonKnownValues) {
  Interval w = pitch::wilson_interval(8, 10);
  EXPECT_NEAR(w.lo, 0.49016247153664174, 1e-14);
  EXPECT_NEAR(w.hi, 0.94331784854562474, 1e-14);
  w = pitch::wilson_interval(0, 10);
  EXPECT_EQ(w.lo, 0.0);
  EXPECT_NEAR(w.hi, 0.2775327998628892, 1e-14);
  w = pitch::wilson_interval(10, 10);
  EXPECT_NEAR(w.lo, 0.7224672001371108, 1e-14);
  EXPECT_EQ(w.hi, 1.0);
  w = pitch::wilson_interval(50, 100);
  EXPECT_NEAR(w.lo, 0.40383153036599564, 1e-14);
  EXPECT_NEAR(w.hi, 0.59616846963400436, 1e-14);
  // A score fraction: 7 wins and 1 draw of 10 = 7.5 points.
  w = pitch::wilson_interval(7.5, 10);
  EXPECT_NEAR(w.lo, 0.44218142427854985, 1e-14);
  EXPECT_NEAR(w.hi, 0.91905217579000555, 1e-14);
  w = pitch::wilson_interval(1, 1);
  EXPECT_NEAR(w.lo, 0.20654931437723743, 1e-14);
  EXPECT_EQ(w.hi, 1.0);
  EXPECT_THROW(pitch::wilson_interval(0, 0), std::invalid_argument);
}

TEST(BatchStats, StudentTQuantiles) {
  // Two-sided 95 %: the 0.975 quantile. df 1: tan(0.475π) exactly; df 2: 0.95·sqrt(2/0.0975).
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 1), std::tan(0.475 * M_PI), 1e-11);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 1), 12.706204736174705, 1e-11);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 2), 0.95 * std::sqrt(2.0 / 0.0975), 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 2), 4.3026527297494639, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 3), 3.1824463052837096, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 5), 2.5705818356363155, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 10), 2.2281388519862747, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 30), 2.0422724563012383, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 1000), 1.9623390808264085, 1e-12);
  // The table values the brief gives, to their 4 decimals.
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 1), 12.7062, 5e-5);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 2), 4.3027, 5e-5);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 5), 2.5706, 5e-5);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 30), 2.0423, 5e-5);
  EXPECT_NEAR(pitch::student_t_quantile(0.975, 1000), 1.9623, 5e-5);
  // Other levels, and the symmetry.
  EXPECT_NEAR(pitch::student_t_quantile(0.9, 4), 1.5332062740589441, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.995, 7), 3.4994832973504933, 1e-12);
  EXPECT_NEAR(pitch::student_t_quantile(0.1, 4), -1.5332062740589441, 1e-12);
  EXPECT_EQ(pitch::student_t_quantile(0.5, 9), 0.0);
  // Far from the normal: the normal quantile would be 1.96 for every df.
  EXPECT_GT(pitch::student_t_quantile(0.975, 5) - 1.959963984540054, 0.6);
}

TEST(BatchStats, TCdfAndIncompleteBeta) {
  // I_x(1, 1) = x; I_x(2, 1) = x²; I_0.5(a, a) = 0.5.
  EXPECT_NEAR(pitch::regularized_incomplete_beta(1, 1, 0.3), 0.3, 1e-15);
  EXPECT_NEAR(pitch::regularized_incomplete_beta(2, 1, 0.3), 0.09, 1e-15);
  EXPECT_NEAR(pitch::regularized_incomplete_beta(3.5, 3.5, 0.5), 0.5, 1e-15);
  // Cauchy (df 1): F(1) = 3/4.
  EXPECT_NEAR(pitch::student_t_cdf(1.0, 1), 0.75, 1e-15);
  EXPECT_NEAR(pitch::student_t_cdf(-1.0, 1), 0.25, 1e-15);
  EXPECT_NEAR(pitch::student_t_cdf(2.5705818356363155, 5), 0.975, 1e-15);
}

TEST(BatchStats, EloFromScore) {
  EXPECT_NEAR(pitch::elo_from_score(0.75), 190.84850188786497, 1e-11);
  EXPECT_EQ(pitch::elo_from_score(0.5), 0.0);
  EXPECT_TRUE(std::isinf(pitch::elo_from_score(0.0)) && pitch::elo_from_score(0.0) < 0);
  EXPECT_TRUE(std::isinf(pitch::elo_from_score(1.0)) && pitch::elo_from_score(1.0) > 0);
  // The Wilson bounds of 8/10 transformed.
  const Interval w = pitch::wilson_interval(8, 10);
  EXPECT_NEAR(pitch::elo_from_score(w.lo), -6.836697194360744, 1e-9);
  EXPECT_NEAR(pitch::elo_from_score(w.hi), 488.48469025673066, 1e-9);
}

TEST(BatchStats, MeanWithTInterval) {
  // 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), half-width t(0.975, 4)·sqrt(2.5)/sqrt(5) = 2.7764451051977944·sqrt(0.5).
  const pitch::MeanInterval m = pitch::mean_t_interval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_DOUBLE_EQ(m.sd, std::sqrt(2.5));
  ASSERT_TRUE(m.has_interval);
  EXPECT_NEAR(m.ci.lo, 3.0 - 2.7764451051977944 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m.ci.hi, 3.0 + 2.7764451051977944 * std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(pitch::mean_t_interval({4}).has_interval);
}

pitch::MatchRow row(int index, int left_goals, int right_goals) {
  pitch::MatchRow r;
  r.index = index;
  r.a_left = index % 2 == 0;
  r.teams = {"chaser", "chaser"};
  r.score = {left_goals, right_goals};
  r.stats.team[0].shots = left_goals + 1;
  r.stats.team[1].shots = right_goals;
  r.stats.team[0].possession_cycles = 60;
  r.stats.team[1].possession_cycles = 40;
  r.cycles = 6000;
  return r;
}

TEST(BatchStats, SummaryIsPerTeamNotPerSide) {
  pitch::RunInfo run;
  run.matches = 10;
  // Indices 0, 2, 4: A left; 1, 3: A right.
  std::vector<pitch::MatchRow> rows = {row(0, 2, 0), row(1, 0, 1), row(2, 1, 1), row(3, 3, 1), row(4, 0, 2)};
  // Index 5 is level on goals and decided by a shoot-out: A (right) wins 4-3 on penalties.
  pitch::MatchRow pen = row(5, 1, 1);
  pen.penalties = true;
  pen.penalty_score = {3, 4};
  rows.push_back(pen);
  const pitch::BatchSummary s = pitch::summarize(run, rows);
  // A: 0 win 2-0, 1 win 1-0 (A right), 2 draw, 3 loss 1-3 (A right), 4 loss 0-2, 5 win on penalties.
  EXPECT_EQ(s.n, 6);
  EXPECT_EQ(s.wins, 3);
  EXPECT_EQ(s.draws, 1);
  EXPECT_EQ(s.losses, 2);
  EXPECT_DOUBLE_EQ(s.win_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.points_rate, 3.5 / 6.0);
  const Interval w = pitch::wilson_interval(3.5, 6);
  EXPECT_DOUBLE_EQ(s.points_ci.lo, w.lo);
  EXPECT_DOUBLE_EQ(s.elo, 400.0 * std::log10(3.5 / 2.5));
  EXPECT_DOUBLE_EQ(s.elo_ci.hi, pitch::elo_from_score(w.hi));
  // Goal differences of A: +2, +1, 0, −2, −2, 0 → mean −1/6.
  EXPECT_DOUBLE_EQ(s.goal_diff.mean, -1.0 / 6.0);
  const pitch::MeanInterval m = pitch::mean_t_interval({2, 1, 0, -2, -2, 0});
  EXPECT_DOUBLE_EQ(s.goal_diff.ci.lo, m.ci.lo);
  // Winners by side: 0 left, 1 right, 3 left, 4 right, 5 right (2 is a draw).
  EXPECT_EQ(s.left_wins, 2);
  EXPECT_EQ(s.right_wins, 3);
  EXPECT_DOUBLE_EQ(s.left_win_share, 0.4);
  // Per-team means de-swap the sides: A's goals 2 + 1 + 1 + 1 + 0 + 1 = 6 over 6 matches.
  EXPECT_DOUBLE_EQ(s.means[0].goals, 1.0);
  EXPECT_DOUBLE_EQ(s.means[1].goals, (0 + 0 + 1 + 3 + 2 + 1) / 6.0);
  // Possession: A had the 60 % side in 0, 2, 4 and the 40 % side in 1, 3, 5.
  EXPECT_DOUBLE_EQ(s.means[0].possession, 0.5);
  EXPECT_EQ(s.goal_diff_histogram.at(-2), 2);
  EXPECT_EQ(s.total_goals_histogram.at(2), 4);
  // The order of the rows does not matter.
  std::vector<pitch::MatchRow> reversed(rows.rbegin(), rows.rend());
  EXPECT_EQ(pitch::summary_json(pitch::summarize(run, reversed)), pitch::summary_json(s));
  EXPECT_NE(pitch::format_summary(s).find("3 / 1 / 2"), std::string::npos) << pitch::format_summary(s);
}

TEST(BatchStats, AllWinsGiveAnInfiniteEloBoundWrittenAsNull) {
  pitch::RunInfo run;
  run.matches = 2;
  const pitch::BatchSummary s = pitch::summarize(run, {row(0, 1, 0), row(1, 0, 1)});
  EXPECT_EQ(s.wins, 2);
  EXPECT_TRUE(std::isinf(s.elo));
  const std::string j = pitch::summary_json(s);
  EXPECT_NE(j.find("\"elo\":null"), std::string::npos) << j;
  EXPECT_NE(pitch::format_summary(s).find("+inf"), std::string::npos);
}

}  // namespace
