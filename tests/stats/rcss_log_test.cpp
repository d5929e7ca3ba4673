// `pitch stats` on the two real rcssserver logs of tests/data/rcg, checked against the log's
// own lines, read here with a plain text scan independent of the rcg reader: goals and the
// score at the end of each half from the team lines, kick-offs from the playmode lines (and
// the show times, which jump over the unlogged before_kick_off wait of a half), fouls,
// offsides and corner kicks from the playmode lines, yellow cards from the players' state bits
// in the show lines. And damaged logs: file and line.
#include "tools/stats/log_stats.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/support/test_files.hpp"
#include "tools/stats/stats_row.hpp"

namespace {

const std::string kData = PITCH_TEST_DATA;
const std::string kFull = kData + "/rcg/helios-vs-helios-full.rcg.gz";
const std::string kShort = kData + "/rcg/helios-vs-helios-600cycles.rcg.gz";

// What the raw lines say.
struct LineCounts {
  std::map<std::string, int> mode_entries;  // playmode name → lines
  std::array<int, 2> score_at_half_time{0, 0};
  std::array<int, 2> final_score{0, 0};
  int half_time_kick_offs = 0;  // a show time jump over a half boundary
  int free_kicks_after_fouls = 0;  // (indirect_)free_kick lines right after a foul_charge line
  int free_kick_lines = 0;
  std::array<int, 2> yellow_rises{0, 0};  // players whose state gains the YELLOW_CARD bit 0x40000
};

// The STATE of every player element "((l 7) TYPE STATE ..." of a show line, by slot.
std::array<unsigned long, 22> states_of(const std::string& show) {
  std::array<unsigned long, 22> states{};
  for (std::size_t at = show.find("((", 1); at != std::string::npos; at = show.find("((", at + 2)) {
    const char side = show[at + 2];
    if (side != 'l' && side != 'r') continue;  // the ball "((b)"
    std::istringstream player(show.substr(at + 4, 40));
    int unum = 0, type = 0;
    std::string state;
    char close = 0;
    player >> unum >> close >> type >> state;
    states[static_cast<std::size_t>((side == 'r' ? 11 : 0) + unum - 1)] = std::stoul(state, nullptr, 16);
  }
  return states;
}

LineCounts scan(const std::string& path, int half_time_cycles) {
  LineCounts c;
  std::istringstream in(pitch::testing::read_text(path));
  int last_show = -1;
  std::array<unsigned long, 22> last_states{};
  std::string last_mode;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string head;
    int time = 0;
    words >> head >> time;
    if (head == "(playmode") {
      std::string mode;
      words >> mode;
      mode = mode.substr(0, mode.size() - 1);  // drop the ')'
      ++c.mode_entries[mode];
      if (mode.find("free_kick_") != std::string::npos) {
        ++c.free_kick_lines;
        if (last_mode.rfind("foul_charge_", 0) == 0) ++c.free_kicks_after_fouls;
      }
      last_mode = mode;
    } else if (head == "(team") {
      std::string l, r;
      int sl = 0, sr = 0;
      words >> l >> r >> sl >> sr;
      c.final_score = {sl, sr};
      if (time <= half_time_cycles) c.score_at_half_time = {sl, sr};
    } else if (head == "(show") {
      if (last_show >= 0 && time > last_show + 1) ++c.half_time_kick_offs;
      last_show = time;
      const auto states = states_of(line);
      for (std::size_t slot = 0; slot < states.size(); ++slot)
        if ((states[slot] & 0x40000) != 0 && (last_states[slot] & 0x40000) == 0) ++c.yellow_rises[slot < 11 ? 0 : 1];
      last_states = states;
    }
  }
  return c;
}

TEST(RcssLogs, FullMatchAgreesWithItsLines) {
  const pitch::LogStats s = pitch::read_log_stats(kFull);
  const LineCounts lines = scan(kFull, 3000);
  EXPECT_EQ(s.version, 6);
  EXPECT_EQ(s.teams[0], "HELIOS_L");
  EXPECT_EQ(s.teams[1], "HELIOS_R");
  EXPECT_EQ(s.cycles, 6000);
  // Goals: 5-2 (the result message "HELIOS_L_5-vs-HELIOS_R_2"), 2-0 at half time
  // (team lines at 2252 and 2975), so 3-2 in the second half.
  EXPECT_EQ(lines.final_score, (std::array<int, 2>{5, 2}));
  EXPECT_EQ(lines.score_at_half_time, (std::array<int, 2>{2, 0}));
  EXPECT_EQ(s.score, lines.final_score);
  EXPECT_EQ(s.stats.team[0].goals, 5);
  EXPECT_EQ(s.stats.team[1].goals, 2);
  ASSERT_EQ(s.extras.goals_by_half.size(), 3u);
  EXPECT_EQ(s.extras.goals_by_half[0], lines.score_at_half_time);
  EXPECT_EQ(s.extras.goals_by_half[1], (std::array<int, 2>{3, 2}));
  EXPECT_EQ(s.extras.goals_by_half[2], (std::array<int, 2>{0, 0}));
  EXPECT_FALSE(s.penalties);
  // Kick-offs: 3 kick_off_l lines (1, 3144, 5307) and 5 kick_off_r lines; the second half
  // starts in kick_off_r as the first half ended in it (no playmode line; the show times
  // jump from 2999 to 3001). Each goal is followed by the other team's kick-off: 1 + 2 and 5 + 1.
  EXPECT_EQ(lines.mode_entries.at("kick_off_l"), 3);
  EXPECT_EQ(lines.mode_entries.at("kick_off_r"), 5);
  EXPECT_EQ(lines.half_time_kick_offs, 1);
  EXPECT_EQ(s.extras.kick_offs, (std::array<int, 2>{3, 6}));
  // Mode entries: fouls (the team that fouled), corners (the team awarded), offsides.
  EXPECT_EQ(s.stats.team[0].fouls, lines.mode_entries.at("foul_charge_l"));
  EXPECT_EQ(s.stats.team[1].fouls, lines.mode_entries.at("foul_charge_r"));
  EXPECT_EQ(s.stats.team[0].fouls, 7);
  EXPECT_EQ(s.stats.team[1].fouls, 8);
  EXPECT_EQ(s.stats.team[0].corner_kicks, lines.mode_entries.at("corner_kick_l"));
  EXPECT_EQ(s.stats.team[0].corner_kicks, 3);
  EXPECT_EQ(s.stats.team[1].corner_kicks, 0);
  EXPECT_EQ(s.stats.team[0].offsides + s.stats.team[1].offsides, 0);
  // Free kicks: 18 free kick lines, 15 right after a foul line; the other 3 (627, 909, 1080)
  // are goalie catches (the goalie's catch counter rises in that show line), not counted.
  EXPECT_EQ(lines.free_kick_lines, 18);
  EXPECT_EQ(lines.free_kicks_after_fouls, 15);
  EXPECT_EQ(s.stats.team[0].free_kicks + s.stats.team[1].free_kicks, lines.free_kicks_after_fouls);
  // Cards: one left player's state gains the YELLOW_CARD bit; nobody is sent off.
  EXPECT_EQ(lines.yellow_rises, (std::array<int, 2>{1, 0}));
  EXPECT_EQ(s.stats.team[0].yellow_cards, lines.yellow_rises[0]);
  EXPECT_EQ(s.stats.team[1].yellow_cards, lines.yellow_rises[1]);
  EXPECT_EQ(s.stats.team[0].red_cards + s.stats.team[1].red_cards, 0);
  // Internal consistency of the counts.
  const auto& th = s.extras.ball_third_cycles;
  EXPECT_EQ(th[0] + th[1] + th[2], s.stats.play_on_cycles);
  EXPECT_LE(s.stats.team[0].possession_cycles + s.stats.team[1].possession_cycles, s.stats.play_on_cycles);
  for (int t = 0; t < 2; ++t) {
    EXPECT_GE(s.stats.team[t].shots, s.stats.team[t].goals);
    EXPECT_LE(s.stats.team[t].passes, s.pass_attempts[t]);
    EXPECT_GT(s.stats.team[t].passes, 10);
  }
}

TEST(RcssLogs, SixHundredCyclesAgreeWithTheirLines) {
  const pitch::LogStats s = pitch::read_log_stats(kShort);
  const LineCounts lines = scan(kShort, 300);
  EXPECT_EQ(s.cycles, 600);
  EXPECT_EQ(s.score, (std::array<int, 2>{0, 0}));
  EXPECT_EQ(lines.final_score, s.score);
  // Halves of 300 cycles: kick_off_l at 1, kick_off_r at 301 (a playmode line: play_on ended the half).
  EXPECT_EQ(s.extras.kick_offs, (std::array<int, 2>{1, 1}));
  EXPECT_EQ(lines.mode_entries.at("kick_off_l") + lines.mode_entries.at("kick_off_r"), 2);
  EXPECT_EQ(s.stats.team[0].fouls, lines.mode_entries.at("foul_charge_l"));
  EXPECT_EQ(s.stats.team[0].fouls, 1);
  EXPECT_EQ(s.stats.team[1].free_kicks, 1);
  EXPECT_EQ(s.stats.team[0].free_kicks, 0);
  EXPECT_EQ(s.extras.goals_by_half[0], (std::array<int, 2>{0, 0}));
}

TEST(RcssLogs, TheJsonLineHasTheBatchRowKeys) {
  const pitch::LogStats s = pitch::read_log_stats(kFull);
  const std::string line = pitch::stats_line(s);
  for (const char* key : {"\"score\":[5,2]", "\"penalty_score\":[0,0]", "\"shots\":", "\"possession\":",
                          "\"possession_cycles\":", "\"passes\":", "\"offsides\":[0,0]", "\"fouls\":[7,8]",
                          "\"yellow_cards\":", "\"red_cards\":", "\"corner_kicks\":[3,0]", "\"free_kicks\":",
                          "\"play_on_cycles\":", "\"cycles\":6000", "\"passes_attempted\":", "\"pass_completion\":",
                          "\"kick_offs\":[3,6]", "\"goals_by_half\":[[2,0],[3,2],[0,0]]", "\"ball_third_cycles\":"})
    EXPECT_NE(line.find(key), std::string::npos) << key << " in " << line;
  // The CSV row has as many fields as its header.
  const std::string header = pitch::stats_csv_header(), row = pitch::stats_csv_row(s);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
}

TEST(DamagedLogs, NameTheFileAndTheLine) {
  pitch::testing::TempDir dir("pitch_stats_damaged");
  // The full log cut in the middle of its 2000th line.
  const std::string text = pitch::testing::read_text(kFull);
  std::size_t pos = 0;
  for (int line = 1; line < 2000; ++line) pos = text.find('\n', pos) + 1;
  const std::string cut = (dir.path / "cut.rcg").string();
  {
    std::ofstream out(cut, std::ios::binary);
    out << text.substr(0, pos + 40);
  }
  try {
    pitch::read_log_stats(cut);
    FAIL() << "a cut log was read";
  } catch (const sim::RcgError& e) {
    EXPECT_EQ(e.file(), cut);
    EXPECT_EQ(e.line(), 2000);
  }
  // A log with a header and no show line holds no match.
  const std::string empty = (dir.path / "empty.rcg").string();
  {
    std::ofstream out(empty, std::ios::binary);
    out << text.substr(0, text.find("\n(playmode"));
    out << "\n";
  }
  EXPECT_THROW(pitch::read_log_stats(empty), sim::RcgError);
}

}  // namespace
