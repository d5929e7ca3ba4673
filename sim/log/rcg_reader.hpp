// Reader of rcssserver text game logs (rcg versions 5 and 6, plain or gzip; spec §11.1, §11.2)
// into plain structs: header parameters as name -> text maps, player types, one frame per show
// line (with the stoppage repeat index a viewer counts), and the msg lines.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/playmode.hpp"
#include "sim/world.hpp"

namespace sim {

/// A log could not be read: names the file, the 1-based line (0: the file as a whole) and the problem.
class RcgError : public std::runtime_error {
 public:
  RcgError(std::string file, int line, std::string problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

/// One `(name value)` list of the header, in file order. String values are unquoted.
struct RcgParams {
  std::map<std::string, std::string> values;
  std::vector<std::string> order;  ///< names in the order they appear
  int line = 0;                    ///< the line it was read from

  /// The value text, or nullptr.
  const std::string* find(const std::string& name) const;
};

/// One player element of a show line.
struct RcgPlayer {
  Side side = Side::Left;
  int unum = 0;
  int type = 0;
  std::uint32_t state = 0;            ///< StateBit mask; 0: disconnected slot
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0, neck = 0;          ///< degrees; neck relative to body
  bool pointing = false;
  double point_x = 0, point_y = 0;    ///< absolute arm target while pointing
  bool view_high = true;
  double view_width = 0;              ///< degrees
  bool has_focus_point = false;       ///< (fp ...) present (v6)
  double focus_dist = 0, focus_dir = 0;  ///< focus_dir in degrees
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  Side attention_side = Side::Neutral;   ///< (f l|r UNUM); Neutral when absent
  int attention_unum = 0;
  /// KICK DASH TURN CATCH MOVE TURN_NECK CHANGE_VIEW SAY TACKLE POINTTO ATTENTIONTO CHANGE_FOCUS
  /// (CHANGE_FOCUS is 0 in a v5 log).
  std::array<int, 12> counts{};
};

/// One show line with the play mode and team record in force when it was written.
struct RcgFrame {
  int time = 0;
  int stoppage = 0;        ///< 0 for the first show line at `time`, 1 for the next (T,1), ...
  PlayMode mode = PlayMode::BeforeKickOff;
  std::array<std::string, 2> team_names{"", ""};  ///< "null" in the file reads as ""
  std::array<int, 2> score{0, 0};
  bool has_penalties = false;                     ///< the team line had shoot-out fields
  std::array<int, 2> pen_score{0, 0};
  std::array<int, 2> pen_miss{0, 0};
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::array<RcgPlayer, kNumPlayers> players{};   ///< l1..l11, r1..r11
};

/// A `(msg T BOARD "TEXT")` line.
struct RcgMessage {
  int time = 0;
  int board = 0;
  std::string text;
  int frame = 0;  ///< number of show lines before it (the frame it follows)
};

/// A `(playmode T MODE)` or `(team ...)` record, kept in order for tools that need the changes.
struct RcgTeamRecord {
  int time = 0;
  std::array<std::string, 2> names{"", ""};
  std::array<int, 2> score{0, 0};
  bool has_penalties = false;
  std::array<int, 2> pen_score{0, 0};
  std::array<int, 2> pen_miss{0, 0};
};

/// A whole log.
struct RcgLog {
  std::string path;
  int version = 0;                         ///< 5 or 6
  RcgParams server_params;
  RcgParams player_params;
  std::vector<RcgParams> player_types;     ///< one per player_type line, in file order
  std::vector<RcgFrame> frames;            ///< one per show line
  std::vector<RcgMessage> messages;
  std::vector<RcgTeamRecord> team_records; ///< every team line, including the final one
  std::vector<std::string> team_graphics;  ///< team_graphic_l|r lines, raw
  bool has_result = false;                 ///< the final (result ...) message was seen
  std::string result;                      ///< its text, e.g. "(result 202612131547 A_5-vs-B_2)"
};

/// Reads a v5 or v6 text log, plain or gzip (detected from the content, not the name).
/// Throws RcgError naming the file and line for a truncated or malformed log.
RcgLog read_rcg(const std::string& path);

/// Parses log text held in memory; `name` is used in error messages.
RcgLog parse_rcg(const std::string& text, const std::string& name);

// --- conversions back to the simulator's types ---------------------------------------------

/// Params with every header value the log holds applied over the defaults.
/// Throws RcgError (line 2 or 3) for a value that does not parse as the parameter's type.
Params params_from_log(const RcgLog& log);

/// The player types of the log's player_type lines.
std::vector<PlayerType> player_types_from_log(const RcgLog& log);

/// A World holding what a frame shows (angles converted to radians, view width and
/// synch-see recovered from the degrees using `params.server.visible_angle`, arm timer set
/// to 0 while pointing and to point_to_duration otherwise). Fields a log does not hold keep
/// their defaults.
World world_from_frame(const RcgFrame& frame, const Params& params);

}  // namespace sim
