// `pitch study`: several variants of a team, each in a batch against the same opponent, in one
// command and one table (the depth study of the maxq team: maxq:depth=1..4 against rules, the
// analogue of Tables 1 and 2 of Zhang & Chen 2013). Each variant's batch is an ordinary
// `pitch batch` run (its own results file, resumable), so every row can be checked on its own.
#pragma once
#include <string>
#include <vector>

#include "tools/batch/batch.hpp"
#include "tools/batch/batch_stats.hpp"

namespace pitch {

struct StudyConfig {
  std::vector<std::string> variants;  ///< team A of each batch (e.g. maxq:depth=1)
  std::string against = "rules";      ///< team B of every batch
  int matches = 400;
  std::uint64_t seed = 1;             ///< the same run seed for every variant (the same match seeds)
  int jobs = 0;
  std::string out_dir = "study";      ///< DIR/variant-K.jsonl, K = 1, 2, ...
  bool resume = false;
  std::string config_dir;
  std::vector<std::string> overrides;
};

/// The results file of variant `k` (0-based).
std::string study_file(const StudyConfig& config, int k);

/// Plays every variant's batch in order (or resumes it) and returns the summaries.
/// Throws as run_batch does; std::invalid_argument for no variants.
std::vector<BatchSummary> run_study(const StudyConfig& config, const BatchProgress& progress = {});

/// The table: per variant, W/D/L, win rate with its 95 % Wilson interval, goals for and
/// against, and the variant's decision CPU (mean, p99, max ms).
std::string format_study(const std::vector<BatchSummary>& rows);

}  // namespace pitch
