// The rcssserver game log (rcg, text versions 5 and 6) writer (spec §11.1, §11.2).
// Output is byte-identical to what rcssserver 19.0.0 writes for the same world sequence:
// header lines, then per logged step the playmode/team/show lines, msg lines, and at close
// the result message and the final team line. The file is written under a temporary name
// (incomplete-NAME next to the target) and renamed at close, as rcssserver does with
// incomplete.rcg, so a crashed run never leaves a half file under the final name.
#pragma once
#include <array>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/world.hpp"

namespace sim {

/// A game log could not be written (open, write, flush, close or rename failed).
class RcgWriteError : public std::runtime_error {
 public:
  RcgWriteError(const std::string& path, const std::string& what);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// --- number text ---------------------------------------------------------------------------

/// Appends `v` exactly as `std::ostream << v` prints it with the default flags and
/// precision 6 (printf "%.6g": "0.2353", "-0", "130555", "1e-05", "inf", "nan").
void rcg_append_double(std::string& out, double v);
/// Appends a decimal integer.
void rcg_append_int(std::string& out, long long v);

// --- match result and file name ---------------------------------------------------------

/// The team fields the team line shows (names, scores, shoot-out counts).
struct RcgTeamState {
  std::array<std::string, 2> names{"", ""};
  std::array<int, 2> score{0, 0};
  std::array<int, 2> pen_score{0, 0};
  std::array<int, 2> pen_miss{0, 0};
  bool pen_taken = false;  ///< World::pen_taken: a shoot-out kick was taken
  bool operator==(const RcgTeamState&) const = default;

  static RcgTeamState of(const World& world);
  /// rcss penaltyTaken() per team: goals + misses.
  int taken(int side_index) const { return pen_score[side_index] + pen_miss[side_index]; }
  /// The shoot-out fields are written once any kick was taken.
  bool shows_penalties() const { return pen_taken || taken(0) > 0 || taken(1) > 0; }
};

/// One team as rcssserver's result string sees it (Logger::renameLogs).
struct RcgTeamResult {
  std::string name;        ///< empty: the team never connected, written "null"
  std::string coach;       ///< online coach name, empty when none
  int score = 0;
  int pen_taken = 0;       ///< shoot-out kicks taken
  int pen_score = 0;       ///< shoot-out goals
  bool pen_won = false;    ///< this team won the shoot-out
};

/// The teams of a world at its current state; `pen_taken` = pen_score + pen_miss and the
/// shoot-out winner is the side with more shoot-out goals unless `penalty_winner` says otherwise
/// (a coin toss with pen_random_winner).
std::array<RcgTeamResult, 2> rcg_team_results(const RcgTeamState& team,
                                               const std::array<std::string, 2>& coach_names = {},
                                               std::optional<Side> penalty_winner = std::nullopt);

/// rcssserver's name-and-score string: `LEFT[_COACH]_LSCORE[_PEN[w]]-vs-RIGHT[_COACH]_RSCORE[_PEN[w]]`.
/// The shoot-out part is added only when the scores are level and both teams took kicks;
/// a team without a name is written `null` (no score).
std::string rcg_name_score(const RcgTeamResult& left, const RcgTeamResult& right);

/// The result message text `(result YYYYMMDDhhmm NAME_SCORE)` for the date of the match end.
std::string rcg_result_message(const std::tm& date, const RcgTeamResult& left, const RcgTeamResult& right);

/// rcssserver's dated log file name: strftime(date_format) + name-and-score + ".rcg",
/// e.g. `20261213154700-HELIOS_L_5-vs-HELIOS_R_2.rcg` with the default log_date_format.
std::string rcg_file_name(const std::tm& date, const RcgTeamResult& left, const RcgTeamResult& right,
                          std::string_view date_format = "%Y%m%d%H%M%S-");
/// The same for plain names and scores (no coaches, no shoot-out).
std::string rcg_file_name(const std::tm& date, const std::string& left_name, int left_score,
                          const std::string& right_name, int right_score);

// --- line text (each appends one line without the newline) ---------------------------------

/// `(server_param (name value)...)`: every server parameter, alphabetical, booleans 0/1,
/// strings quoted.
void rcg_append_server_params(std::string& out, const ServerParams& sp);
/// `(player_param (name value)...)`.
void rcg_append_player_params(std::string& out, const PlayerParams& pp);
/// `(player_type (id N)(player_speed_max v)...)` with every v19 field.
void rcg_append_player_type(std::string& out, const PlayerType& type);
/// `(playmode T MODE)`.
void rcg_append_playmode(std::string& out, int time, PlayMode mode);
/// `(team T LNAME RNAME LSCORE RSCORE[ LPS LPM RPS RPM])`.
void rcg_append_team(std::string& out, int time, const RcgTeamState& team);
/// One player element ` ((l 1) TYPE STATE X Y ...)` (with its leading blank) for log `version`
/// 5 or 6. A slot that is not enabled (and not sent off) is written as rcssserver writes a
/// never-connected slot: state 0 at its parking position with the initial values.
void rcg_append_player(std::string& out, const Player& player, const Params& params, int version);
/// `(show T ((b) X Y VX VY) PLAYER x22)`.
void rcg_append_show(std::string& out, const World& world, const Params& params, int version);
/// `(msg T BOARD "TEXT")`; newlines in the text become spaces, as rcssserver does.
void rcg_append_msg(std::string& out, int time, int board, std::string_view text);

// --- the writer -----------------------------------------------------------------------------

/// What close() needs beyond the last world: the real date and the result details.
struct RcgCloseInfo {
  std::tm date{};                              ///< date of the match end, for the result stamp
                                               ///< (the caller's clock: fix it for reproducible files)
  std::array<std::string, 2> coach_names{};    ///< online coach names (left, right), empty if none
  std::optional<Side> penalty_winner;          ///< overrides the shoot-out winner (coin toss)
  std::string final_path;                      ///< rename target; empty: the constructor's path
};

/// Message boards of the msg line.
inline constexpr int kRcgMessageBoard = 1;
inline constexpr int kRcgLogBoard = 2;

/// Writes one game log. Call write_header once, then write_cycle after every simulation step
/// (it applies rcssserver's rules: nothing in before_kick_off, time_over only once), any
/// write_message in between, and close at the end. A path ending in ".gz" is gzip-compressed.
class RcgWriter {
 public:
  /// Opens the temporary file next to `path`. version: 5 or 6 (ULG5 / ULG6). gz_level (1..9)
  /// is the zlib level for a ".gz" path (rcss game_log_compression); level 6 writes a full
  /// match (23 MB of text) in about 1 s, level 1 in about 0.35 s, plain text in 0.15 s.
  /// Concurrent writers need distinct paths (the temporary name derives from it).
  explicit RcgWriter(std::string path, int version = 6, int gz_level = 6);
  /// Closes the temporary file without renaming it when close() was not called.
  ~RcgWriter();
  RcgWriter(const RcgWriter&) = delete;
  RcgWriter& operator=(const RcgWriter&) = delete;

  /// ULG line, server_param, player_param and one player_type line per type.
  void write_header(const Params& params, const std::vector<PlayerType>& types);
  /// The records of one simulation step: playmode if changed since the last written one,
  /// team if names/scores/shoot-out counts changed, and the show line.
  void write_cycle(const World& world, const Params& params);
  /// `(msg T BOARD "TEXT")`. The caller decides what is recorded (record_messages, spec §11.1.6).
  void write_message(int time, int board, std::string_view text);
  /// Writes the result message and the final team line (from the last world given to
  /// write_cycle), closes the file, renames it to the final path and returns that path.
  std::string close(const RcgCloseInfo& info);

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  int version() const { return version_; }
  bool is_open() const { return file_ != nullptr || gz_ != nullptr; }
  /// Show lines written so far.
  int shows_written() const { return shows_; }

 private:
  void emit();                         // writes buf_ to the file and clears it
  void require_open(const char* what) const;
  void close_file();                   // closes without throwing (destructor path)
  [[noreturn]] void fail_removing(const std::string& what);  // closes, removes the temporary file, throws

  std::string path_;
  std::string temp_path_;
  int version_;
  std::FILE* file_ = nullptr;
  void* gz_ = nullptr;  // gzFile, kept opaque so zlib.h stays out of this header
  std::string buf_;

  bool header_written_ = false;
  bool mode_written_ = false;
  PlayMode last_mode_ = PlayMode::BeforeKickOff;
  RcgTeamState last_team_;          // as last written (rcss starts from empty names, zero scores)
  bool wrote_time_over_ = false;
  int shows_ = 0;
  int last_time_ = 0;            // the latest world time given to write_cycle, for close()
  RcgTeamState current_team_;       // the latest world's team state, for close()
};

}  // namespace sim
