// For pitch's own logs the log's statistics are the live match's: the batch row of the same
// match (batch fields), and the live collectors run alongside the match (everything,
// pass attempts and the extras included), over several seeds of full-length matches.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/test_files.hpp"
#include "tools/batch/batch.hpp"
#include "tools/match/match.hpp"
#include "tools/stats/log_extras.hpp"
#include "tools/stats/log_stats.hpp"
#include "tools/stats/stats_row.hpp"

namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kRunSeed = 24;  // its first three chaser matches have a corner kick and a shoot-out

pitch::BatchConfig batch_with_logs(const fs::path& logs) {
  pitch::BatchConfig c;
  c.run.seed = kRunSeed;
  c.run.matches = 4;
  c.logs_dir = logs.string();
  return c;
}

TEST(PitchLogs, EqualTheBatchRowsOfTheSameMatches) {
  pitch::testing::TempDir dir("pitch_stats_rows");
  const pitch::BatchConfig config = batch_with_logs(dir.path / "logs");
  fs::create_directories(config.logs_dir);
  int goals = 0, corner_kicks = 0, shootouts = 0;
  for (int index = 0; index < 3; ++index) {
    const pitch::MatchRow row = pitch::play_batch_match(config, index);
    ASSERT_FALSE(row.log.empty());
    const pitch::LogStats s = pitch::read_log_stats(row.log);
    SCOPED_TRACE(pitch::row_line(row) + "\n" + pitch::stats_line(s));
    EXPECT_EQ(s.teams, row.teams);
    EXPECT_EQ(s.score, row.score);
    EXPECT_EQ(s.penalty_score, row.penalty_score);
    EXPECT_EQ(s.penalties, row.penalties);
    EXPECT_EQ(s.cycles, row.cycles);
    for (int t = 0; t < 2; ++t) {
      const pitch::TeamStats& a = s.stats.team[static_cast<std::size_t>(t)];
      const pitch::TeamStats& b = row.stats.team[static_cast<std::size_t>(t)];
      EXPECT_EQ(a.goals, b.goals);
      EXPECT_EQ(a.shots, b.shots);
      EXPECT_EQ(a.passes, b.passes);
      EXPECT_EQ(a.offsides, b.offsides);
      EXPECT_EQ(a.fouls, b.fouls);
      EXPECT_EQ(a.yellow_cards, b.yellow_cards);
      EXPECT_EQ(a.red_cards, b.red_cards);
      EXPECT_EQ(a.corner_kicks, b.corner_kicks);
      EXPECT_EQ(a.free_kicks, b.free_kicks);
      EXPECT_EQ(a.possession_cycles, b.possession_cycles);
      goals += b.goals;
      corner_kicks += b.corner_kicks;
    }
    EXPECT_EQ(s.stats.play_on_cycles, row.stats.play_on_cycles);
    EXPECT_EQ(s.stats, row.stats);
    shootouts += row.penalties ? 1 : 0;
  }
  // The matches exercise the counts compared (not a comparison of zeros): goals, corners, and
  // match 1 goes to extra time and a shoot-out. (chaser commits no fouls: the rcssserver logs'
  // test covers fouls, free kicks and cards.)
  EXPECT_GT(goals, 0);
  EXPECT_GT(corner_kicks, 0);
  EXPECT_GT(shootouts, 0);
}

TEST(PitchLogs, EqualTheLiveCollectorsIncludingPassAttemptsAndExtras) {
  pitch::testing::TempDir dir("pitch_stats_live");
  pitch::MatchConfig m;
  m.seed = pitch::match_seed(kRunSeed, 3);
  m.log_path = (dir.path / "live.rcg").string();
  const sim::Params params = pitch::match_params(m);
  pitch::MatchStatsCollector counts(params.server);
  pitch::MatchExtrasCollector extras(params.server);
  const pitch::MatchResult result = pitch::run_match(m, [&](const sim::Simulator& s) {
    counts(s);
    extras.observe(s.world());
  });
  const pitch::LogStats s = pitch::read_log_stats(result.log_path);
  SCOPED_TRACE(pitch::stats_line(s));
  EXPECT_EQ(s.stats, counts.stats());
  EXPECT_EQ(s.pass_attempts, counts.pass_attempts());
  EXPECT_EQ(s.extras, extras.extras());
  EXPECT_EQ(s.score, result.score);
  // Without extra time: two halves, so kick-offs = goals + 2 (one per half).
  if (result.cycles == 2 * params.server.half_time_cycles()) {
    EXPECT_EQ(s.extras.kick_offs[0] + s.extras.kick_offs[1], result.score[0] + result.score[1] + 2);
  }
  // Attempts >= passes > 0.
  for (int t = 0; t < 2; ++t) {
    EXPECT_GT(counts.stats().team[static_cast<std::size_t>(t)].passes, 0);
    EXPECT_GE(s.pass_attempts[static_cast<std::size_t>(t)], s.stats.team[static_cast<std::size_t>(t)].passes);
  }
}

}  // namespace
