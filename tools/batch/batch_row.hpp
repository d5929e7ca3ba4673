// The batch results file (JSON Lines): one run-header line, then one row per finished
// match, in completion order. Writing, reading with file/line/key errors, and the CSV
// export of the same rows.
//
// Line 1, the run header (identifies the run; --resume and merge compare it):
//   {"pitch_batch":1,"team_a":"chaser","team_b":"chaser","seed":1,"matches":100,
//    "overrides":["server::half_time=30"],"shard":"1/1"}
// Every other line, one match:
//   {"index":42,"seed":...,"left":"chaser","right":"chaser","a_side":"left",
//    "score":[2,1],"penalty_score":[0,0],"penalties":false,"shots":[5,3],
//    "possession":[0.53,0.47],"passes":[40,35],"offsides":[1,0],"fouls":[0,1],
//    "yellow_cards":[0,1],"red_cards":[0,0],"corner_kicks":[2,1],"free_kicks":[3,4],
//    "play_on_cycles":5210,"pass_attempts":[60,52],"stuck_spells":0,"set_play_timeouts":0,
//    "back_pass_catches":[0,0],"catch_faults":[0,0],"free_kick_faults":[0,0],
//    "lowest_stamina":[5210.4,4880.2],"cycles":6000,"wall_s":0.91,"cpu_s":0.90,"log":"logs/match-00042.rcg"}
// The keys from pass_attempts to lowest_stamina were added later: rows without them read as 0.
// A team that plans (maxq) adds its measured decision times per side:
//    "decision_ms":[{"n":27000,"sum":1404.2,"max":2.39,"hist":{"30":120,...}},{"n":0,...}]
// (hist: quarter-octave bucket → decisions, agents::DecisionHistogram).
// Arrays are [left, right] (sides, not teams; a_side says where team A played).
// "log" is present only when logs were kept. wall_s and cpu_s are measurements; they
// never decide anything and are ignored when rows are compared.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/decision_times.hpp"
#include "tools/match/match_stats.hpp"
#include "tools/match/play_checks.hpp"

namespace pitch {

/// A results file that cannot be used: the message names the file, the line and the key.
class ResultFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most matches of one run (`pitch batch --matches`, and the header a results file may hold).
inline constexpr int kMaxMatches = 2147483647;

/// Which part of the indices a run plays: the indices i with i % count == number - 1.
struct Shard {
  int number = 1;  ///< K of K/N, 1-based
  int count = 1;   ///< N of K/N
  bool contains(int index) const { return index % count == number - 1; }
  std::string text() const { return std::to_string(number) + "/" + std::to_string(count); }
  friend bool operator==(const Shard&, const Shard&) = default;
};

/// Parses "K/N" (1 <= K <= N); throws std::invalid_argument with the reason.
Shard parse_shard(const std::string& text);

/// What identifies a run: two files are parts of the same run when these agree (the shard aside).
struct RunInfo {
  std::string team_a = "chaser";
  std::string team_b = "chaser";
  std::uint64_t seed = 1;
  int matches = 100;
  std::vector<std::string> overrides;
  Shard shard;
  friend bool operator==(const RunInfo&, const RunInfo&) = default;
};

/// The first key in which two runs differ, ignoring the shard; empty when they agree.
std::string run_difference(const RunInfo& a, const RunInfo& b);

/// One finished match.
struct MatchRow {
  int index = 0;
  std::uint64_t seed = 0;
  std::array<std::string, 2> teams;  ///< left, right
  bool a_left = true;                ///< team A played on the left
  std::array<int, 2> score{0, 0};
  std::array<int, 2> penalty_score{0, 0};
  bool penalties = false;
  MatchStats stats;                  ///< per side; possession as cycles
  std::array<int, 2> pass_attempts{0, 0};  ///< per side (MatchStatsCollector::pass_attempts)
  PlayChecks checks;                 ///< stuck play, set-play timeouts, illegal actions, stamina
  int cycles = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::array<agents::DecisionHistogram, 2> decisions{};  ///< per side, measured (count 0: no planner)
  std::string log;                   ///< empty: no log kept

  /// Equal in everything but the measured times.
  bool same_match(const MatchRow& o) const;
};

/// The header line (no newline).
std::string header_line(const RunInfo& run);
/// One row line (no newline).
std::string row_line(const MatchRow& row);

/// A results file read back.
struct ResultsFile {
  RunInfo run;
  std::vector<MatchRow> rows;      ///< in file order
  std::vector<int> row_lines;      ///< the 1-based line of each row
  std::uint64_t complete_bytes = 0;  ///< bytes up to the end of the last complete line
  bool truncated_tail = false;     ///< the last line had no newline (a hard kill mid-write)
  bool has_header = true;          ///< false only when the cut-off line was the header itself
};

/// Reads a results file. A last line without its newline is dropped and reported through
/// truncated_tail when `allow_truncated_tail` (if that line was the header, has_header is
/// false and there are no rows), else it is an error. Any other bad line,
/// a missing or wrong-typed key, or a repeated index throws ResultFileError("FILE:LINE: ...").
ResultsFile read_results(const std::string& path, bool allow_truncated_tail);
/// The same for the text of a results file held in memory; `path` names it in errors.
ResultsFile parse_results(const std::string& text, const std::string& path, bool allow_truncated_tail);

/// Several results files of one run (shards, or parts of one) read together.
struct MergedResults {
  RunInfo run;                        ///< the run, shard 1/1
  std::vector<MatchRow> rows;         ///< every row, by index
  std::vector<std::string> warnings;  ///< e.g. matches of the run missing from all files
};

/// Reads and merges results files. Throws ResultFileError for a bad file, a file of another
/// run (naming the key that differs and both files), or an index found twice (both places).
MergedResults merge_results(const std::vector<std::string>& paths);

/// The CSV header and one CSV row per match (per-side columns *_l, *_r).
std::string csv_header();
std::string csv_row(const MatchRow& row);

}  // namespace pitch
