// The statistics of many logs on worker threads. Each log is read and computed on its own;
// the outcomes are handed over in the order of the paths (a finished log waits for those
// before it), so the output does not depend on the number of threads. A damaged log is an
// outcome with its error ("FILE:LINE: problem"), and the others go on.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "tools/stats/log_stats.hpp"
#include "tools/stats/measures.hpp"

namespace pitch {

struct LogOutcome {
  std::string path;
  bool ok = false;
  LogStats stats;      ///< when ok
  std::string error;   ///< when not ok: FILE:LINE: problem
};

/// Called under a lock, in path order, once per log; `done` counts the logs handed over.
using LogReady = std::function<void(const LogOutcome& outcome, int done, int total)>;

/// Computes every log with `jobs` threads (0: the hardware's cores) and returns the
/// outcomes in path order.
std::vector<LogOutcome> stats_of_logs(const std::vector<std::string>& paths, int jobs, const LogReady& ready = {});

/// True when the file is a batch results file (its first byte is '{'); anything else is read as a log.
bool is_results_file(const std::string& path);

/// The matches of a set of logs and batch results files (`pitch stats --compare`), in the
/// order given (a results file's rows in file order), and the errors of the inputs that
/// could not be read (each skipped: a whole results file, or one log).
struct MatchSet {
  std::vector<MatchMeasures> matches;
  std::vector<std::string> errors;
};
MatchSet read_match_set(const std::vector<std::string>& paths, int jobs, const Perspective& view,
                        const LogReady& ready = {});

}  // namespace pitch
