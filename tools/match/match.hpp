// The match runner: one whole match in process, as rcssserver in auto mode plays it,
// with two teams of agents, written to an rcg game log.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/decision_times.hpp"
#include "sim/params.hpp"
#include "sim/simulator.hpp"

namespace agents {
class Agent;
}
namespace sim {
class Match;
}

namespace pitch {

/// Bad input to a match (unknown team, bad config or override, unwritable log): the
/// message says what and where; the command exits with kExitBadInput.
class MatchInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One match to play.
struct MatchConfig {
  std::string left_team = "chaser";
  std::string right_team = "chaser";
  std::uint64_t seed = 1;               ///< simulator seed: physics noise, player types, referee draws
  std::string config_dir;               ///< holds server.conf / player.conf; empty: find configs/
  bool read_config_files = true;        ///< false: rcss defaults and overrides only (pitch bench)
  std::vector<std::string> overrides;   ///< "server::name=value" (or "--server::..."), applied in order
  std::string log_path;                 ///< fixed rcg path; empty: rcss naming in server::game_log_dir
  bool write_log = true;                ///< false: no game log, whatever the parameters say
  /// Player types per team: "auto" (rcssserver's assignment at the first kick-off, spec §2.4),
  /// one type id for all eleven ("0", the default), or eleven comma-separated ids for unums 1..11.
  std::string left_types = "0";
  std::string right_types = "0";
  /// Start from this saved state (sim/state_file.hpp) instead of a new match: its model,
  /// teams' names, seed and state; the agents start afresh, as clients that reconnect.
  std::string from_state;
  /// Write the state to this file after the first step that reaches game time save_at.
  std::string save_state;
  int save_at = 0;
};

/// Parses a team type configuration (see MatchConfig::left_types); nullopt for "auto".
/// Throws MatchInputError naming `what` on malformed text.
std::optional<std::array<int, 11>> parse_team_types(const std::string& text, const std::string& what);

/// How a match ended.
struct MatchResult {
  std::array<std::string, 2> teams;     ///< left, right names
  std::array<int, 2> score{0, 0};
  std::array<int, 2> pen_score{0, 0};   ///< shoot-out goals
  std::array<int, 2> pen_miss{0, 0};    ///< shoot-out misses
  bool penalties = false;               ///< a shoot-out was played
  std::uint64_t seed = 0;
  int cycles = 0;                       ///< final game time
  long steps = 0;                       ///< simulation steps, stoppages included
  int drop_balls = 0;                   ///< drop balls the referee called (set-play timeouts, stuck ball)
  double wall_seconds = 0.0;            ///< measured, never used to decide anything
  std::string log_path;                 ///< the rcg written; empty when none
  /// Per team (left, right): the CPU time of its planned decisions (count 0: it plans none).
  std::array<agents::DecisionSummary, 2> decisions{};
  std::array<agents::DecisionHistogram, 2> decision_histograms{};  ///< the same times, binned
};

/// Called after every step (after the log record is written), before the step is sensed.
using StepObserver = std::function<void(const sim::Simulator&)>;
/// Called after each agent has decided (its belief then describes the world as it is): the
/// match, the agent's slot (0..21), the agent (read-only) and the commands it sends this cycle,
/// to which a measurement may append (e.g. the say a team would add).
using DecideObserver = std::function<void(const sim::Match&, int slot, const agents::Agent&, sim::Commands& out)>;

/// The config directory to use: `config_dir` when given, else the first of ./configs,
/// and configs/ beside or above the running executable that holds server.conf.
/// Throws MatchInputError when none is found.
std::string resolve_config_dir(const std::string& config_dir);

/// Defaults, config files and overrides, as the match will use them. Throws MatchInputError.
sim::Params match_params(const MatchConfig& config);

/// Plays the match to time_over (sim::Match::play_cycle, with the agents deciding): connects
/// 2×11 players (unum 1 goalie), names the teams, kicks off at every half boundary. Same
/// config and seed give a byte-identical log. Throws MatchInputError for bad input found
/// before the first step (and for a state that cannot be saved).
MatchResult run_match(const MatchConfig& config, const StepObserver& observer = {},
                      const DecideObserver& decided = {});

/// The one result line `pitch match` prints.
std::string format_result_line(const MatchResult& result);

}  // namespace pitch
