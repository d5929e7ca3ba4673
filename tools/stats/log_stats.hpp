// The statistics of one match computed from its rcg log: the batch row's counts (the same
// MatchStatsCollector, fed by replay_log) plus pass attempts and MatchExtras. For a log
// pitch wrote, the counts equal the batch row of the same match (tests/stats); where the
// log is less exact than the live match, the README's `pitch stats` section says how.
#pragma once
#include <array>
#include <string>

#include "sim/log/rcg_reader.hpp"
#include "tools/match/match_stats.hpp"
#include "tools/stats/log_extras.hpp"

namespace pitch {

/// One log's statistics; arrays are [left, right].
struct LogStats {
  std::string path;
  int version = 0;                        ///< rcg version, 5 or 6
  std::array<std::string, 2> teams;       ///< names as the log's team line gives them
  std::array<int, 2> score{0, 0};         ///< the final team line
  std::array<int, 2> penalty_score{0, 0};
  bool penalties = false;                 ///< the final team line has shoot-out fields
  MatchStats stats;
  std::array<int, 2> pass_attempts{0, 0};
  MatchExtras extras;
  int cycles = 0;                         ///< game time of the final team line (else the last show)
  int shows = 0;                          ///< show lines read

  /// passes / pass attempts of a side; NaN when it made no attempt.
  double pass_completion(int side_index) const;
};

/// Computes the statistics of a log read with sim::read_rcg. Throws sim::RcgError for a log
/// without show lines or a header value that does not parse.
LogStats stats_of_log(const sim::RcgLog& log);

/// Reads and computes; throws sim::RcgError (file and line) for a damaged log.
LogStats read_log_stats(const std::string& path);

}  // namespace pitch
