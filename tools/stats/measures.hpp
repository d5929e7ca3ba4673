// The per-match numbers that `pitch stats` summarises and `pitch stats --compare` tests:
// named values from a log's statistics or from a batch row, per side or from one team's view.
//
// Per team (suffix _l / _r by side, or _team / _opp with a team perspective): goals, shots,
// possession (share of the possession cycles), passes (completed), offsides, fouls,
// yellow_cards, red_cards, corner_kicks, free_kicks; from logs only: passes_attempted,
// pass_completion (passes / attempts; no value when no attempt), kick_offs,
// goals_first_half, goals_second_half (with two normal halves), attacking_third (share of
// the play_on steps with the ball in the third the team attacks).
// Per match: play_on_cycles, cycles; from logs only: middle_third (share as above).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "tools/batch/batch_row.hpp"
#include "tools/stats/log_stats.hpp"

namespace pitch {

/// Whose view the per-team numbers take.
struct Perspective {
  std::string team;  ///< empty: by side (_l, _r); else this team (_team) and its opponent (_opp)
};

/// One match's numbers in a fixed order; NaN: no value for this match.
struct MatchMeasures {
  std::string source;  ///< the log, or FILE:LINE of a batch row
  std::vector<std::pair<std::string, double>> values;
};

/// A team perspective that fits neither side of a match.
class PerspectiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The numbers of a log. Throws PerspectiveError when the perspective's team played neither side
/// (with the same name on both sides, the left one is taken).
MatchMeasures measures_of(const LogStats& stats, const Perspective& view);
/// The numbers of a batch row (the batch row's statistics only).
MatchMeasures measures_of(const MatchRow& row, const Perspective& view, const std::string& source);

}  // namespace pitch
