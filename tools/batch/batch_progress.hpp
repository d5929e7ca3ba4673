// The progress display of `pitch batch`: on a terminal one bar redrawn in place with \r
// (matches done/N, rate, ETA, running W/D/L of team A); otherwise plain lines, one per
// finished match for up to 200 matches, else one per percent. Rates and ETAs are measured
// wall time, shown only.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

#include "tools/batch/batch_row.hpp"

namespace pitch {

class BatchProgressDisplay {
 public:
  BatchProgressDisplay(std::FILE* out, bool terminal, int total);

  /// Counts a resumed row into W/D/L without printing.
  void count_resumed(const MatchRow& row);
  /// One more finished match (done includes the resumed ones).
  void finished(const MatchRow& row, int done);
  /// Ends the bar's line on a terminal.
  void close();

  /// The bar / line text for a state (for tests): done of total, elapsed seconds since start,
  /// played now (the rate counts these only), W/D/L of team A.
  static std::string bar_text(int done, int total, int played, double elapsed_s, int w, int d, int l, int width);

 private:
  void count(const MatchRow& row);

  std::FILE* out_;
  bool terminal_;
  int total_;
  int played_ = 0;
  int wins_ = 0, draws_ = 0, losses_ = 0;
  int last_percent_ = -1;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pitch
