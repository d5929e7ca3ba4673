// Tests of the rcg reader on the real rcssserver 19.0.0 logs, and its errors for damaged logs.
#include "sim/log/rcg_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/support/test_files.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

const std::string kData = PITCH_TEST_DATA;
const std::string kLog600 = kData + "/rcg/helios-vs-helios-600cycles.rcg.gz";
const std::string kLogFull = kData + "/rcg/helios-vs-helios-full.rcg.gz";

// Per-test temporary directories.
struct TempDir : pitch::testing::TempDir {
  TempDir() : pitch::testing::TempDir("pitch_rcg_reader") {}
};

using pitch::testing::read_text;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// The first `n` lines of a text, each with its newline.
std::string first_lines(const std::string& text, int n) {
  std::size_t pos = 0;
  for (int i = 0; i < n; ++i) pos = text.find('\n', pos) + 1;
  return text.substr(0, pos);
}

// The 1-based line of a text.
std::string line_at(const std::string& text, int n) {
  std::size_t pos = 0;
  for (int i = 1; i < n; ++i) pos = text.find('\n', pos) + 1;
  return text.substr(pos, text.find('\n', pos) - pos);
}

// Expects parse_rcg(text) to fail at `line` with a problem containing `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  try {
    parse_rcg(text, "bad.rcg");
    ADD_FAILURE() << "no error; expected line " << line << ": " << what;
  } catch (const RcgError& e) {
    EXPECT_EQ(e.file(), "bad.rcg");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.problem().find(what), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.rcg:" + std::to_string(line) + ": ", 0), 0u) << e.what();
  }
}

// A small valid v6 log: the 600-cycle log's header and its first show lines.
std::string small_log(int shows) { return first_lines(read_text(kLog600), 21 + 2 + shows); }

// --- the real logs ------------------------------------------------------------------------------

TEST(RcgReader, FullMatchLog) {
  const RcgLog log = read_rcg(kLogFull);
  EXPECT_EQ(log.version, 6);
  EXPECT_EQ(log.frames.size(), 6799u);  // the README's count of show lines
  EXPECT_EQ(log.frames.front().time, 1);
  EXPECT_EQ(log.frames.back().time, 6000);
  EXPECT_EQ(log.frames.front().mode, PlayMode::KickOff_Left);
  EXPECT_EQ(log.frames.back().mode, PlayMode::TimeOver);
  EXPECT_EQ(log.frames.back().team_names, (std::array<std::string, 2>{"HELIOS_L", "HELIOS_R"}));
  EXPECT_EQ(log.frames.back().score, (std::array<int, 2>{5, 2}));
  EXPECT_FALSE(log.frames.back().has_penalties);
  ASSERT_TRUE(log.has_result);
  EXPECT_EQ(log.result, "(result 202612131547 HELIOS_L_5-vs-HELIOS_R_2)");
  ASSERT_EQ(log.messages.size(), 1u);
  EXPECT_EQ(log.messages[0].time, 6000);
  EXPECT_EQ(log.messages[0].board, 1);
  EXPECT_EQ(log.messages[0].frame, 6799);
  // Team lines: the first, one per goal (7), and the final one.
  ASSERT_EQ(log.team_records.size(), 9u);
  EXPECT_EQ(log.team_records.front().time, 1);
  EXPECT_EQ(log.team_records.back().time, 6000);
  EXPECT_EQ(log.team_records.back().score, (std::array<int, 2>{5, 2}));
  EXPECT_EQ(log.team_records[1].time, 2252);
  EXPECT_EQ(log.team_records[1].score, (std::array<int, 2>{1, 0}));

  EXPECT_EQ(log.server_params.order.size(), 202u);
  EXPECT_EQ(log.server_params.order.front(), "audio_cut_dist");
  EXPECT_EQ(log.server_params.order.back(), "wind_random");
  EXPECT_EQ(*log.server_params.find("coach_msg_file"), "");
  EXPECT_EQ(*log.server_params.find("max_monitors"), "-1");
  EXPECT_EQ(*log.server_params.find("game_log_fixed_name"), "match");
  EXPECT_EQ(log.player_params.order.size(), 29u);
  EXPECT_EQ(*log.player_params.find("random_seed"), "1797176847");
  ASSERT_EQ(log.player_types.size(), 18u);
  EXPECT_EQ(*log.player_types[17].find("id"), "17");
  EXPECT_EQ(log.player_types[17].order.size(), 30u);
}

TEST(RcgReader, StoppageRepeatsAreNumbered) {
  const RcgLog log = read_rcg(kLogFull);
  // 5999 distinct times (3000 is never logged) and 800 repeated lines.
  int repeats = 0, distinct = 0;
  for (const RcgFrame& f : log.frames) (f.stoppage > 0 ? repeats : distinct) += 1;
  EXPECT_EQ(distinct, 5999);
  EXPECT_EQ(repeats, 800);
  // The first goal: 51 lines at 2252 (2252, 2252,1 ... 2252,50), then kick_off_r at 2253.
  std::size_t i = 0;
  while (log.frames[i].time != 2252) ++i;
  EXPECT_EQ(log.frames[i - 1].time, 2251);
  EXPECT_EQ(log.frames[i - 1].mode, PlayMode::PlayOn);
  for (int k = 0; k < 51; ++k) {
    EXPECT_EQ(log.frames[i + k].time, 2252);
    EXPECT_EQ(log.frames[i + k].stoppage, k);
    EXPECT_EQ(log.frames[i + k].mode, PlayMode::AfterGoal_Left);
    EXPECT_EQ(log.frames[i + k].score[0], 1);
  }
  EXPECT_EQ(log.frames[i + 51].time, 2253);
  EXPECT_EQ(log.frames[i + 51].stoppage, 0);
  EXPECT_EQ(log.frames[i + 51].mode, PlayMode::KickOff_Right);
  // A foul called after the play_on line at 1267 was written: 30 more lines at 1267 (1267,1 ...
  // 1267,30) in foul_charge_l, then free_kick_r at 1268.
  std::size_t j = 0;
  while (log.frames[j].time != 1267) ++j;
  EXPECT_EQ(log.frames[j].mode, PlayMode::PlayOn);
  EXPECT_EQ(log.frames[j + 1].stoppage, 1);
  EXPECT_EQ(log.frames[j + 1].mode, PlayMode::Foul_Charge_Left);
  EXPECT_EQ(log.frames[j + 30].time, 1267);
  EXPECT_EQ(log.frames[j + 30].stoppage, 30);
  EXPECT_EQ(log.frames[j + 31].time, 1268);
  EXPECT_EQ(log.frames[j + 31].stoppage, 0);
  EXPECT_EQ(log.frames[j + 31].mode, PlayMode::FreeKick_Right);
  // The half boundary: 2999 is followed by 3001, same kick-off mode carried over.
  std::size_t h = 0;
  while (log.frames[h].time != 2999) ++h;
  EXPECT_EQ(log.frames[h + 1].time, 3001);
  EXPECT_EQ(log.frames[h + 1].stoppage, 0);
}

TEST(RcgReader, ExactValuesFromTheFile) {
  const RcgLog log = read_rcg(kLogFull);
  // (show 1 ... ((r 1) 0 0x9 49.269 0.0191 0.1076 0.0076 3.961 86 (v h 180) (fp 0 0) (s 8000 1 1 130555)
  //  (c 0 1 53 0 1 55 1 1 0 0 1 0))
  const RcgPlayer& r1 = log.frames[0].players[slot_of(Side::Right, 1)];
  EXPECT_EQ(r1.side, Side::Right);
  EXPECT_EQ(r1.unum, 1);
  EXPECT_EQ(r1.type, 0);
  EXPECT_EQ(r1.state, STAND | GOALIE);
  EXPECT_EQ(r1.x, 49.269);
  EXPECT_EQ(r1.y, 0.0191);
  EXPECT_EQ(r1.vx, 0.1076);
  EXPECT_EQ(r1.vy, 0.0076);
  EXPECT_EQ(r1.body, 3.961);
  EXPECT_EQ(r1.neck, 86.0);
  EXPECT_FALSE(r1.pointing);
  EXPECT_TRUE(r1.view_high);
  EXPECT_EQ(r1.view_width, 180.0);
  EXPECT_TRUE(r1.has_focus_point);
  EXPECT_EQ(r1.focus_dist, 0.0);
  EXPECT_EQ(r1.stamina, 8000.0);
  EXPECT_EQ(r1.capacity, 130555.0);
  EXPECT_EQ(r1.attention_side, Side::Neutral);
  EXPECT_EQ(r1.counts, (std::array<int, 12>{0, 1, 53, 0, 1, 55, 1, 1, 0, 0, 1, 0}));

  // (show 6000 ((b) -51.2377 14.6255 0.0986 -0.3365) ((l 1) 0 0x9 -51.1092 6.4608 -0 0 -9.849 80
  //  (v h 60) (fp 0 0) (s 8000 1 1 118516) (f l 5) (c 2 754 6144 2 12 6914 146 528 0 0 6443 0)) ((l 2) 15 ...
  const RcgFrame& last = log.frames.back();
  EXPECT_EQ(last.ball_x, -51.2377);
  EXPECT_EQ(last.ball_y, 14.6255);
  EXPECT_EQ(last.ball_vx, 0.0986);
  EXPECT_EQ(last.ball_vy, -0.3365);
  const RcgPlayer& l1 = last.players[0];
  EXPECT_EQ(l1.x, -51.1092);
  EXPECT_EQ(l1.vx, 0.0);
  EXPECT_TRUE(std::signbit(l1.vx));  // "-0"
  EXPECT_EQ(l1.body, -9.849);
  EXPECT_EQ(l1.view_width, 60.0);
  EXPECT_EQ(l1.capacity, 118516.0);
  EXPECT_EQ(l1.attention_side, Side::Left);
  EXPECT_EQ(l1.attention_unum, 5);
  EXPECT_EQ(l1.counts, (std::array<int, 12>{2, 754, 6144, 2, 12, 6914, 146, 528, 0, 0, 6443, 0}));
  EXPECT_EQ(last.players[1].type, 15);
  EXPECT_EQ(last.players[1].capacity, 25208.5);
}

TEST(RcgReader, ShortLogModesAndConversions) {
  const RcgLog log = read_rcg(kLog600);
  EXPECT_EQ(log.frames.size(), 629u);
  EXPECT_EQ(log.frames.back().time, 600);
  EXPECT_EQ(log.result, "(result 202612131553 HELIOS_L_0-vs-HELIOS_R_0)");
  // Modes follow the playmode lines: kick_off_l from 1, play_on from its line on.
  std::size_t i = 0;
  while (log.frames[i].mode == PlayMode::KickOff_Left) ++i;
  EXPECT_GT(i, 0u);
  EXPECT_EQ(log.frames[i].mode, PlayMode::PlayOn);

  const Params params = params_from_log(log);
  EXPECT_EQ(params.server.half_time, 30);
  EXPECT_TRUE(params.server.auto_mode);
  EXPECT_EQ(params.server.game_log_dir, "/tmp/perf-anchor/runs/rt_600");
  EXPECT_EQ(params.player.random_seed, 1797177211);
  EXPECT_EQ(params.server.ball_decay, 0.94);
  const std::vector<PlayerType> types = player_types_from_log(log);
  ASSERT_EQ(types.size(), 18u);
  EXPECT_EQ(types[1].id, 1);
  EXPECT_EQ(types[1].player_decay, 0.435467);
  EXPECT_EQ(types[2].catchable_area_l_stretch, 1.16079);

  // (show 1 ... ((l 1) 0 0x9 -49 0 0 0 179.551 -90 (v h 180) ...) ((l 2) 11 0x1 ... (f l 1) ...)
  const World w = world_from_frame(log.frames[0], params);
  EXPECT_EQ(w.time, 1);
  EXPECT_EQ(w.mode, PlayMode::KickOff_Left);
  EXPECT_TRUE(w.players[0].enabled);
  EXPECT_TRUE(w.players[0].goalie);
  EXPECT_EQ(w.players[0].pos.x, -49.0);
  EXPECT_NEAR(w.players[0].body, 179.551 * kPi / 180.0, 1e-15);
  EXPECT_EQ(w.players[0].view_width, ViewWidth::Wide);
  EXPECT_EQ(w.players[1].type, 11);
  EXPECT_EQ(w.players[1].attention_side, Side::Left);
  EXPECT_EQ(w.players[1].attention_unum, 1);
  EXPECT_EQ(w.players[1].count.turn, 53);
}

TEST(RcgReader, PlainTextAndGzipReadAlike) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_bytes(dir / "plain.rcg", read_text(kLog600));
  const RcgLog plain = read_rcg((dir / "plain.rcg").string());
  const RcgLog gz = read_rcg(kLog600);
  ASSERT_EQ(plain.frames.size(), gz.frames.size());
  EXPECT_EQ(plain.frames[100].players[7].x, gz.frames[100].players[7].x);
  EXPECT_EQ(plain.result, gz.result);
}

TEST(RcgReader, FullLogReadsFast) {
  const auto t0 = std::chrono::steady_clock::now();
  const RcgLog log = read_rcg(kLogFull);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(log.frames.size(), 6799u);
  // About 0.4 s on the shared 2-core build machine (23 MB of text); generous bound for load.
  EXPECT_LT(s, 2.0) << "reading the full log took " << s << " s";
}

// --- damaged logs -------------------------------------------------------------------------------

TEST(RcgReaderErrors, LineCutInTheMiddle) {
  const std::string text = small_log(10);  // lines 1..33
  const std::string cut = text.substr(0, text.size() - line_at(text, 33).size() / 2 - 1);
  expect_error(cut, 33, "unexpected end of line");
}

TEST(RcgReaderErrors, TruncatedCompressedFile) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string bytes = read_bytes(kLog600);
  write_bytes(dir / "cut.rcg.gz", bytes.substr(0, bytes.size() / 2));
  try {
    read_rcg((dir / "cut.rcg.gz").string());
    FAIL() << "a truncated gzip file was accepted";
  } catch (const RcgError& e) {
    EXPECT_EQ(e.file(), (dir / "cut.rcg.gz").string());
    EXPECT_GT(e.line(), 100);
    EXPECT_NE(e.problem().find("truncated"), std::string::npos) << e.what();
  }
}

TEST(RcgReaderErrors, MissingFile) {
  try {
    read_rcg("/nonexistent/dir/x.rcg");
    FAIL();
  } catch (const RcgError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.rcg"), std::string::npos);
  }
}

TEST(RcgReaderErrors, MalformedLines) {
  const std::string head = small_log(1);  // 24 lines
  const std::string show = line_at(head, 24);

  expect_error("ULG4\n", 1, "unsupported rcg version");
  expect_error("hello\n", 1, "not a text game log");
  expect_error("", 1, "empty file");
  expect_error(head + "(bogus 1 2)\n", 25, "unknown record '(bogus 1 2)'");

  // 21 player entries: drop the last one.
  const std::size_t last_player = show.rfind(" ((r 11)");
  expect_error(head + show.substr(0, last_player) + ")\n", 25, "21 player entries, expected 22");
  // 23 player entries.
  const std::string extra = show.substr(last_player, show.size() - 1 - last_player);
  expect_error(head + show.substr(0, show.size() - 1) + extra + ")\n", 25, "more than 22 player entries");
  // A player listed twice.
  std::string twice = show;
  twice.replace(twice.find("((l 2)"), 6, "((l 1)");
  expect_error(head + twice + "\n", 25, "listed twice");
  // A number that is not one.
  std::string bad = show;
  bad.replace(bad.find("-49 "), 3, "x49");
  expect_error(head + bad + "\n", 25, "expected a number in player element, found 'x49'");
  // Eleven counts in a v6 log.
  std::string counts = show;
  const std::string twelve = "(c 0 0 60 0 1 61 1 1 0 0 1 0)";
  ASSERT_NE(counts.find(twelve), std::string::npos);
  counts.replace(counts.find(twelve), twelve.size(), "(c 0 0 60 0 1 61 1 1 0 0 1)");
  expect_error(head + counts + "\n", 25, "count element has 11 values, expected 12");
  // (fp ...) in a v5 log.
  expect_error("ULG5\n" + show + "\n", 2, "(fp ...) element in a version 5 log");
  // Time going back.
  expect_error(head + "(show 0" + show.substr(7) + "\n", 25, "goes back");
  // Unknown play mode and bad team line.
  expect_error(head + "(playmode 2 kick_off_x)\n", 25, "unknown play mode 'kick_off_x'");
  expect_error(head + "(team 2 A B 1)\n", 25, "expected an integer in team line, found ')'");
  // An unterminated message and a broken header list.
  expect_error(head + "(msg 2 1 \"(referee play_on)\n", 25, "unterminated string in msg line");
  expect_error("ULG6\n(server_param (a 1)(b 2)\n", 2, "unexpected end of line in server_param");
}

TEST(RcgReaderErrors, BadHeaderValueNamesTheParameter) {
  RcgLog log = parse_rcg("ULG6\n(server_param (half_time 3x)(ball_decay 0.9))\n", "hdr.rcg");
  try {
    params_from_log(log);
    FAIL();
  } catch (const RcgError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.problem().find("server::half_time"), std::string::npos) << e.what();
  }
}

TEST(RcgReader, MessagesWithQuotesAndTheFrameTheyFollow) {
  const std::string head = small_log(2);
  const RcgLog log = parse_rcg(head + "(msg 2 2 \"Recv A_1: (say \"hi\")\")\n" + "(msg 2 1 \"(referee goal_l_1)\")\n",
                               "m.rcg");
  ASSERT_EQ(log.messages.size(), 2u);
  EXPECT_EQ(log.messages[0].text, "Recv A_1: (say \"hi\")");
  EXPECT_EQ(log.messages[0].board, 2);
  EXPECT_EQ(log.messages[0].frame, 2);
  EXPECT_EQ(log.messages[1].text, "(referee goal_l_1)");
  EXPECT_FALSE(log.has_result);
}

}  // namespace
}  // namespace sim
