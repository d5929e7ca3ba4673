// The statistics of a batch of matches between team A and team B, per team (sides are
// swapped in half the matches): wins/draws/losses, win rate and points rate with 95 %
// Wilson score intervals, mean goal difference with a 95 % Student t interval, an Elo
// difference with the interval transformed from the Wilson bounds, and the side bias.
// The statistical routines are exact formulas (the t quantile is the inverse of the t CDF
// computed through the regularized incomplete beta function, not a normal approximation).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "tools/batch/batch_row.hpp"

namespace pitch {

/// The two-sided 95 % standard normal quantile, z_{0.975}.
inline constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// Wilson score interval for `successes` out of `n` (successes may be fractional, e.g.
/// W + D/2 for a score fraction): centre (p + z²/2n) / (1 + z²/n), half-width
/// z / (1 + z²/n) · sqrt(p(1−p)/n + z²/4n²). n must be > 0.
Interval wilson_interval(double successes, double n, double z = kZ95);

/// Regularized incomplete beta I_x(a, b), a, b > 0, 0 <= x <= 1 (continued fraction).
double regularized_incomplete_beta(double a, double b, double x);
/// Student t CDF with `df` > 0 degrees of freedom.
double student_t_cdf(double t, double df);
/// The p-quantile of Student t (0 < p < 1): the t with student_t_cdf(t, df) = p, by bisection.
double student_t_quantile(double p, double df);

/// Elo difference for a score fraction p: 400·log10(p / (1 − p)); −inf at 0, +inf at 1.
double elo_from_score(double p);

/// A sample mean with its two-sided 95 % t interval mean ± t_{0.975, n−1} · s / sqrt(n)
/// (s: the n−1 standard deviation). No interval for fewer than 2 values.
struct MeanInterval {
  double mean = 0.0;
  double sd = 0.0;
  bool has_interval = false;
  Interval ci;
};
MeanInterval mean_t_interval(const std::vector<double>& values);

/// How a match ended for team A: goals decide, then the shoot-out when one was played.
enum class Outcome { Win, Draw, Loss };
Outcome outcome_for_a(const MatchRow& row);

/// Per-match means of one team's counts.
struct TeamMeans {
  double goals = 0, shots = 0, possession = 0, passes = 0, offsides = 0, fouls = 0, yellow_cards = 0,
         red_cards = 0, corner_kicks = 0, free_kicks = 0;
  double pass_attempts = 0;
  double pass_completion = 0;  ///< passes completed over passes attempted, all matches together (0: none)
  double back_pass_catches = 0, catch_faults = 0, free_kick_faults = 0;
  double lowest_stamina = 0;   ///< mean over matches of the match's lowest team-mean stamina
  agents::DecisionHistogram decisions;  ///< every planned decision of the team (measured)
};

/// The summary of a set of rows of one run.
struct BatchSummary {
  RunInfo run;
  int n = 0;                 ///< matches counted
  int wins = 0, draws = 0, losses = 0;  ///< of team A
  double win_rate = 0.0;
  Interval win_ci;           ///< Wilson, W of N
  double points_rate = 0.0;  ///< (W + D/2) / N
  Interval points_ci;        ///< Wilson on the score fraction W + D/2 of N
  double elo = 0.0;          ///< from points_rate
  Interval elo_ci;           ///< elo_from_score of the points_ci bounds
  MeanInterval goal_diff;    ///< goals of A − goals of B (shoot-out excluded)
  int left_wins = 0, right_wins = 0;  ///< by side, to show side bias
  double left_win_share = 0.5;        ///< left_wins / (left_wins + right_wins); 0.5 when none
  Interval left_win_share_ci;         ///< Wilson; [0, 1] when none
  std::array<TeamMeans, 2> means;     ///< [A, B]
  double mean_cycles = 0.0;
  int stuck_spells = 0;               ///< summed over matches (PlayChecks)
  int set_play_timeouts = 0;          ///< summed over matches
  double wall_s = 0.0;                ///< summed over matches (measured)
  double cpu_s = 0.0;                 ///< summed over matches (measured)
  std::map<int, int> goal_diff_histogram;  ///< A − B → matches
  std::map<int, int> total_goals_histogram;  ///< goals of both → matches
};

/// Summarizes rows of `run` (any order; the result depends only on the set of rows).
BatchSummary summarize(const RunInfo& run, const std::vector<MatchRow>& rows);

/// The human table.
std::string format_summary(const BatchSummary& s);
/// The summary as one JSON object (no newline); infinite Elo bounds are written as null.
std::string summary_json(const BatchSummary& s);

}  // namespace pitch
