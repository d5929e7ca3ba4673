// A recorded rcssserver trace (.jsonl, format in tests/data/rcss/README.md), read into
// plain structs: the header's parameters and players, every round's trainer and player
// commands and recorded state, and the segments. Reading checks the whole file, so the
// replay never meets a malformed value; any problem is a TraceError naming file and line.
#pragma once
#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/command.hpp"
#include "sim/params.hpp"
#include "sim/player_type.hpp"
#include "sim/playmode.hpp"
#include "sim/vec2.hpp"

namespace pitch::conform {

/// An unreadable or malformed trace. what() is "FILE:LINE: detail" (LINE left out when 0).
class TraceError : public std::runtime_error {
 public:
  TraceError(std::string file, int line, std::string detail);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

/// The command counters in the order sim::Counters declares them; counts_order is mapped onto it.
inline constexpr int kNumCounters = 12;

/// One player of the header's `players` list.
struct TracePlayer {
  std::string id;        ///< "l1", "r2", ...
  std::string team;      ///< team name ("Left", "Right"), as trainer commands name it
  sim::Side side = sim::Side::Left;
  int unum = 1;
  bool goalie = false;
  int version = 19;      ///< protocol version (v18+ start in synch-see mode)
  int slot = 0;          ///< sim::slot_of(side, unum)
};

struct BallState {
  double x = 0, y = 0, vx = 0, vy = 0;
};

/// One player's recorded state (angles in degrees, neck relative to body).
struct PlayerState {
  int type = 0;
  std::uint32_t state = 0;
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0, neck = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  bool view_high = true;
  double view_width_deg = 0;
  double focus_dist = 0, focus_dir_deg = 0;
  std::array<int, kNumCounters> counts{};  ///< kick, dash, turn, catch, move, turn_neck, change_view, say, tackle, pointto, attentionto, change_focus
};

/// The state of one cycle row (or of a segment's `final`).
struct RecordedState {
  int time = 0;
  std::optional<sim::PlayMode> mode;
  std::optional<std::array<int, 2>> score;
  std::optional<BallState> ball;                   ///< absent when the ball is not recorded
  std::vector<std::optional<PlayerState>> players;  ///< by TracePlayer index; absent when not recorded
};

/// One trainer command: (move (ball) x y [dir [vx vy]]), (move (player T U) x y [body [vx vy]]),
/// (recover), (change_mode MODE).
struct TrainerCommand {
  enum class Kind { MoveBall, MovePlayer, Recover, ChangeMode };
  Kind kind = Kind::Recover;
  sim::Vec2 pos;
  std::optional<double> dir;      ///< ball: parsed and ignored (as rcss does); player: body (deg)
  std::optional<sim::Vec2> vel;
  int slot = 0;                   ///< MovePlayer
  sim::PlayMode mode = sim::PlayMode::PlayOn;  ///< ChangeMode
  std::string text;               ///< as recorded
};

/// One round: the state recorded at its start and the commands sent in it.
struct Round {
  int round = 0;
  int line = 0;                   ///< line in the file
  std::string seg;
  std::optional<RecordedState> state;  ///< absent for round 0 (before_kick_off)
  std::vector<TrainerCommand> trainer;
  std::vector<sim::Commands> commands;  ///< by TracePlayer index, in the order sent
};

/// One `segment` line.
struct Segment {
  std::string name;
  int line = 0;
  int first_round = 0, last_round = 0, result_round = 0;
  std::optional<int> rep;          ///< params.rep, or N of a name "repN" (noise files)
  RecordedState final_state;
};

/// The whole file.
struct Trace {
  std::string path;
  std::string scenario;
  bool noise = false;              ///< header noise != "off"
  bool referee_enabled = false;
  bool see_recorded = false;       ///< header recorded.see: the rows hold see messages
  bool rows_have_ball = true;      ///< header recorded.cycle_row_objects lists "ball" (or is absent)
  bool rows_have_players = true;   ///< ... lists "players" (or is absent)
  std::uint64_t seed = 0;          ///< simulator_random_seed
  int n_rounds_declared = -1;      ///< header n_rounds (-1 when absent); must match the cycle rows
  std::vector<TracePlayer> players;
  sim::Params params;              ///< defaults, then every header server_param / player_param
  sim::PlayerType type0;           ///< player type 0 (see read_trace)
  std::vector<std::string> warnings;  ///< header keys not known to sim, and similar
  std::vector<Round> rounds;       ///< rounds[r].round == r
  std::vector<Segment> segments;   ///< in file order
};

/// Reads and checks a trace. Throws TraceError (file, line, key) for anything malformed:
/// bad JSON, a missing or mistyped field, an unknown player id, a command that does not
/// parse, rounds out of order, a segment outside the rounds.
///
/// Parameters: each header server_param / player_param key is set through sim's name
/// table; keys sim does not know are listed in `warnings` (and otherwise ignored).
/// Type 0 is sim::default_player_type of those parameters; the header's player_type_0 is
/// printed to 6 significant digits, so a header value is taken only where it differs from
/// the derived one by more than that rounding (a warning says so).
Trace read_trace(const std::string& path);
/// The same for trace text held in memory, or read from a stream; `path` names it in errors.
Trace parse_trace(const std::string& text, const std::string& path);
Trace read_trace(std::istream& in, const std::string& path);

/// Parses one trainer command. (player TEAM U) takes a team name of `players` or Left/Right.
/// False with `error` set when the text is not one of the four forms.
bool parse_trainer_command(const std::string& text, const std::vector<TracePlayer>& players,
                           TrainerCommand& out, std::string& error);

}  // namespace pitch::conform
