#include "tools/stats/log_stats.hpp"

#include <cmath>
#include <cstddef>

#include "tools/stats/log_replay.hpp"

namespace pitch {

double LogStats::pass_completion(int side_index) const {
  const auto s = static_cast<std::size_t>(side_index);
  if (pass_attempts[s] == 0) return std::nan("");
  return static_cast<double>(stats.team[s].passes) / static_cast<double>(pass_attempts[s]);
}

LogStats stats_of_log(const sim::RcgLog& log) {
  if (log.frames.empty()) throw sim::RcgError(log.path, 0, "no show lines: the log holds no match");
  const sim::Params params = sim::params_from_log(log);
  MatchStatsCollector counts(params.server);
  MatchExtrasCollector extras(params.server);
  replay_log(log, params, [&](const sim::World& w) {
    counts.observe(w);
    extras.observe(w);
  });
  LogStats s;
  s.path = log.path;
  s.version = log.version;
  s.stats = counts.stats();
  s.pass_attempts = counts.pass_attempts();
  s.extras = extras.extras();
  s.shows = static_cast<int>(log.frames.size());
  const sim::RcgFrame& last = log.frames.back();
  s.teams = last.team_names;
  s.score = last.score;
  s.penalty_score = last.pen_score;
  s.penalties = last.has_penalties;
  s.cycles = last.time;
  if (!log.team_records.empty()) {
    // The final team line (written at close) has the last word.
    const sim::RcgTeamRecord& t = log.team_records.back();
    s.teams = t.names;
    s.score = t.score;
    s.penalty_score = t.pen_score;
    s.penalties = t.has_penalties;
    if (t.time > s.cycles) s.cycles = t.time;
  }
  return s;
}

LogStats read_log_stats(const std::string& path) { return stats_of_log(sim::read_rcg(path)); }

}  // namespace pitch
