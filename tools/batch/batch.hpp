// The batch runner: N seeded matches between team A and team B on J worker threads, one
// JSON Lines row per finished match appended to a results file (tools/batch/batch_row.hpp).
//
// Determinism: match i is seeded with match_seed(S, i) and, for odd i, team B plays on the
// left; nothing else about a match depends on i, so every row is the same whatever J and
// the scheduling (only the measured wall_s / cpu_s differ, and the order of the rows).
// Durability: each row is one write() of a complete line, flushed (fsync with
// BatchConfig::fsync); a hard kill can at worst cut the last line short, which --resume
// detects and drops. Stop requests (SIGINT / SIGTERM in the command) stop handing out new
// matches; the matches running then finish and are written.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/batch/batch_row.hpp"
#include "tools/match/match.hpp"

namespace pitch {

/// Seed of match `index` of a run seeded `run_seed`: output number `index` (0-based) of a
/// SplitMix64 generator started at `run_seed`, i.e. the SplitMix64 finalizer of
/// run_seed + (index + 1) · 0x9E3779B97F4A7C15 (mod 2^64).
std::uint64_t match_seed(std::uint64_t run_seed, int index);

/// One batch run (or one shard of it).
struct BatchConfig {
  RunInfo run;                 ///< teams, seed, matches, overrides, shard
  int jobs = 0;                ///< worker threads; 0: std::thread::hardware_concurrency()
  std::string out = "results.jsonl";
  std::string logs_dir;        ///< empty: no game logs; else DIR/match-00042.rcg per match
  bool resume = false;         ///< continue the run in `out`, skipping its finished indices
  bool fsync = false;          ///< fsync after every row
  std::string config_dir;      ///< MatchConfig::config_dir
  std::string csv;             ///< also write the rows of `out` as CSV here, at the end
};

/// What a run found and did.
struct BatchOutcome {
  std::vector<MatchRow> rows;   ///< every row of `out` afterwards (resumed ones first)
  int resumed = 0;              ///< rows found finished in `out`
  bool dropped_truncated = false;  ///< a cut-off last line was found and removed
  int played = 0;               ///< matches played now
  int planned = 0;              ///< matches this shard still had to play at the start
  bool stopped = false;         ///< a stop request ended the run early
};

/// Called under the writer's lock after each row is written (done counts resumed rows too).
using BatchProgress = std::function<void(const MatchRow& row, int done, int total)>;

/// The row of match `index` of `run` as run_batch plays it (MatchConfig and collector as
/// there), without writing anything; for tests and for replaying one match.
MatchRow play_batch_match(const BatchConfig& config, int index);

/// Plays the run. Throws MatchInputError for bad teams/params (before any match),
/// ResultFileError for an unusable `out` (exists without --resume, other run, bad rows),
/// std::runtime_error for I/O failures. `stop`, when given, is polled between matches.
/// `on_resume` is told about the resumed state before the first match (for messages).
BatchOutcome run_batch(const BatchConfig& config, const BatchProgress& progress = {},
                       const std::atomic<bool>* stop = nullptr,
                       const std::function<void(const BatchOutcome&)>& on_resume = {});

/// The indices of `shard` among 0..matches-1, ascending.
std::vector<int> shard_indices(int matches, const Shard& shard);

/// How many of 0..matches-1 are in `shard` (the size of shard_indices, without building it).
int shard_size(int matches, const Shard& shard);

/// Writes rows as CSV (header + one line per row, in the given order). Throws std::runtime_error.
void write_csv(const std::string& path, const std::vector<MatchRow>& rows);

}  // namespace pitch
