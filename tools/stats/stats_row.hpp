// The output of `pitch stats` for one log: a JSON line with the batch row's keys where the
// statistic is the same (tools/batch/batch_row.hpp) and the log-only ones after them, and
// the CSV form of the same values (per-side columns *_l, *_r).
//   {"log":"match.rcg","version":6,"left":"HELIOS_L","right":"HELIOS_R","score":[5,2],
//    "penalty_score":[0,0],"penalties":false,"shots":[9,4],"possession":[0.55,0.45],
//    "possession_cycles":[2890,2365],"passes":[60,41],"offsides":[0,1],"fouls":[3,6],
//    "yellow_cards":[0,0],"red_cards":[0,0],"corner_kicks":[3,0],"free_kicks":[6,3],
//    "play_on_cycles":5255,"cycles":6000,"passes_attempted":[80,66],
//    "pass_completion":[0.75,0.62],"kick_offs":[3,6],"goals_by_half":[[2,0],[3,2],[0,0]],
//    "ball_third_cycles":[1201,2302,1752]}
// pass_completion is null for a side without attempts; goals_by_half has one [left, right]
// per normal half, then extra time.
#pragma once
#include <string>

#include "tools/stats/log_stats.hpp"

namespace pitch {

/// The JSON line (no newline).
std::string stats_line(const LogStats& s);

/// The CSV header and one row (no newline).
std::string stats_csv_header();
std::string stats_csv_row(const LogStats& s);

}  // namespace pitch
