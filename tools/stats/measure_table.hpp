// Sets of MatchMeasures by statistic: the values of each named number over the matches of a
// set (matches without a value for it left out), the summary table of one set (means with 95 %
// t intervals), and the comparison of two sets (both means, difference, Welch's t and
// Mann–Whitney U p-values, Holm over the statistics at a given α). A statistic with one
// value in every match of both sets (e.g. no fouls at all) is shown but not tested, so it
// does not weaken the Holm correction of the others.
#pragma once
#include <string>
#include <vector>

#include "tools/batch/batch_stats.hpp"
#include "tools/stats/measures.hpp"
#include "tools/stats/sample_tests.hpp"

namespace pitch {

/// The family-wise level of `pitch stats --compare`.
inline constexpr double kCompareAlpha = 0.01;

/// One statistic's values over a set of matches.
struct Column {
  std::string name;
  std::vector<double> values;  ///< in match order; NaN values left out
};

/// The columns of a set, names in first-seen order.
std::vector<Column> columns_of(const std::vector<MatchMeasures>& matches);

/// One row of the summary.
struct SummaryLine {
  std::string name;
  MeanInterval mean;
  int n = 0;
};
std::vector<SummaryLine> summarize_columns(const std::vector<Column>& columns);
/// "statistic  n  mean  95% t interval" lines, with a title line naming the matches.
std::string format_stats_summary(const std::vector<SummaryLine>& lines, int matches);

/// One statistic compared.
struct ComparisonLine {
  std::string name;
  SummaryLine a, b;
  double difference = 0.0;  ///< mean of B − mean of A
  WelchResult welch;
  MannWhitneyResult mann_whitney;
  double welch_holm = 1.0;  ///< Holm-adjusted over the tested statistics
  double mann_whitney_holm = 1.0;
  bool constant = false;    ///< every value of both sets is the same (nothing to test)
  bool tested = false;      ///< both sets have at least 2 values and not constant
};

struct Comparison {
  std::vector<ComparisonLine> lines;   ///< statistics both sets have, in A's order
  std::vector<std::string> only_one;   ///< statistics only one set has (not compared)
  int matches_a = 0, matches_b = 0;
  double alpha = kCompareAlpha;
  /// The names that differ at alpha after Holm, by Welch / by Mann–Whitney.
  std::vector<std::string> differ_welch() const;
  std::vector<std::string> differ_mann_whitney() const;
};

Comparison compare_sets(const std::vector<MatchMeasures>& a, const std::vector<MatchMeasures>& b,
                        double alpha = kCompareAlpha);
std::string format_comparison(const Comparison& c);

}  // namespace pitch
