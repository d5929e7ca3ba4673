// Tests of the rcg writer: number text identical to std::ostream, byte-exact lines against the
// real rcssserver 19.0.0 logs, the writer's logging rules, file handling and naming.
#include "sim/log/rcg_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/log/rcg_reader.hpp"
#include "sim/rng.hpp"

#include "tests/support/test_files.hpp"

namespace sim {
namespace {

namespace fs = std::filesystem;

const std::string kData = PITCH_TEST_DATA;
const std::string kLog600 = kData + "/rcg/helios-vs-helios-600cycles.rcg.gz";
const std::string kLogFull = kData + "/rcg/helios-vs-helios-full.rcg.gz";

// Per-test temporary directories.
struct TempDir : pitch::testing::TempDir {
  TempDir() : pitch::testing::TempDir("pitch_rcg_writer") {}
};

using pitch::testing::read_text;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string ostream_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string fmt(double v) {
  std::string s;
  rcg_append_double(s, v);
  return s;
}

// The date in "(result YYYYMMDDhhmm ...)".
std::tm result_date(const std::string& result) {
  const std::string stamp = result.substr(8, 12);
  std::tm tm{};
  tm.tm_year = std::stoi(stamp.substr(0, 4)) - 1900;
  tm.tm_mon = std::stoi(stamp.substr(4, 2)) - 1;
  tm.tm_mday = std::stoi(stamp.substr(6, 2));
  tm.tm_hour = std::stoi(stamp.substr(8, 2));
  tm.tm_min = std::stoi(stamp.substr(10, 2));
  return tm;
}

std::tm date(int y, int mo, int d, int h, int mi, int s) {
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  return tm;
}

// A world with every slot connected at a distinct place, as a simple input sequence.
World sample_world(int time, PlayMode mode) {
  World w;
  w.time = time;
  w.mode = mode;
  w.team_names = {"Alpha", "Beta"};
  w.ball.pos = {0.1 * time, -0.05 * time};
  w.ball.vel = {0.3, -0.2};
  for (int i = 0; i < kNumPlayers; ++i) {
    Player& p = w.at(i);
    p.side = i < kTeamSize ? Side::Left : Side::Right;
    p.unum = i % kTeamSize + 1;
    p.enabled = true;
    p.state = STAND;
    p.pos = {(p.side == Side::Left ? -1.0 : 1.0) * (5.0 + p.unum), 0.25 * p.unum + 0.01 * time};
    p.body = 0.1 * p.unum;
    p.count.dash = time;
  }
  return w;
}

// --- number text ---------------------------------------------------------------------------

TEST(RcgNumberText, MatchesOstreamOnSpecialValues) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, 0.2353, -37.0001, 130555.0, 130600.0, 7948.07,
                           1e-5, 1e-4, 0.0001, 123456.0, 1234567.0, 999999.5, 9999995.0, 0.5, 1.05,
                           125.09596316435179, 0.0012, -0.004, 6000.0, 1e300, -1e-300, 5e-324,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  for (double v : values) EXPECT_EQ(fmt(v), ostream_text(v)) << "value " << v;
  EXPECT_EQ(fmt(-0.0), "-0");
  EXPECT_EQ(fmt(1e-5), "1e-05");
  EXPECT_EQ(fmt(1234567.0), "1.23457e+06");
  EXPECT_EQ(fmt(125.09596316435179), "125.096");
}

TEST(RcgNumberText, MatchesOstreamOnManyValues) {
  Rng rng(12345, 7);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    // Field-sized values, quantized as the log does, and values of every magnitude.
    const double field = rng.drand(-60.0, 60.0);
    const double quantized = std::rint(field / 0.0001) * 0.0001;
    const double angle = std::rint(rng.drand(-180.0, 180.0) / 0.001) * 0.001;
    const int exponent = static_cast<int>(rng.next() % 200) - 100;  // drawn first: gcc's order of the two arguments
    const double wide = std::ldexp(rng.drand(-1.0, 1.0), exponent);
    std::uint64_t bits = rng.next();
    double raw = 0.0;
    std::memcpy(&raw, &bits, sizeof raw);
    if (std::isnan(raw)) raw = 0.5;  // NaN payload and sign printing is not what logs hold
    for (double v : {field, quantized, angle, wide, raw}) {
      ASSERT_EQ(fmt(v), ostream_text(v)) << "bits of " << v;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000000);
}

TEST(RcgNumberText, Integers) {
  std::string s;
  rcg_append_int(s, -37);
  rcg_append_int(s, 0);
  rcg_append_int(s, 2147483647);
  EXPECT_EQ(s, "-3702147483647");
}

// --- player and show elements ------------------------------------------------------------------

TEST(RcgPlayerElement, SpecTestRunElement) {
  // spec §11.1: ((l 1) 0 0x1 -2.4118 -37.0001 0.2353 -0 0 0 (v h 120) (fp 0 0) (s 7945 1 1 130555) (c 0 49 ...))
  Params params;
  Player p;
  p.side = Side::Left;
  p.unum = 1;
  p.enabled = true;
  p.state = STAND;
  p.pos = {-2.41181, -37.00009};
  p.vel = {0.23531, -0.000004};  // quantizes to -0
  p.view_width = ViewWidth::Normal;
  p.synch_see = true;
  p.stamina = 7945.0;
  p.capacity = 130555.0;
  p.count.dash = 49;
  std::string out;
  rcg_append_player(out, p, params, 6);
  EXPECT_EQ(out,
            " ((l 1) 0 0x1 -2.4118 -37.0001 0.2353 -0 0 0 (v h 120) (fp 0 0) (s 7945 1 1 130555) "
            "(c 0 49 0 0 0 0 0 0 0 0 0 0))");
}

TEST(RcgPlayerElement, ArmFocusAttentionLowQualityAndAllCounters) {
  Params params;
  Player p;
  p.side = Side::Right;
  p.unum = 7;
  p.enabled = true;
  p.goalie = false;
  p.type = 12;
  p.state = STAND | KICK | YELLOW_CARD;
  p.pos = {10.123449, -20.5};
  p.vel = {-0.00004, 0.00016};          // quantized: -0 and 0.0002
  p.body = -kPi / 2;                     // -90
  p.neck = 0.5;                          // 28.6479 deg -> 28.648
  p.arm_timer = 3;                       // < point_to_duration: pointing
  p.arm_target = {-3.25, 40.00004};
  p.view_high = false;
  p.view_width = ViewWidth::Narrow;
  p.synch_see = false;                   // classic narrow: 45
  p.focus_dist = 12.34567;
  p.focus_dir = -0.25;                   // -14.3239449 deg -> -14.3239
  p.stamina = 6543.219;
  p.effort = 0.869256;
  p.recovery = 0.75;
  p.capacity = 25208.5;
  p.attention_side = Side::Left;
  p.attention_unum = 9;
  p.count = Counters{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  std::string v6, v5;
  rcg_append_player(v6, p, params, 6);
  rcg_append_player(v5, p, params, 5);
  EXPECT_EQ(v6,
            " ((r 7) 12 0x40003 10.1234 -20.5 -0 0.0002 -90 28.648 -3.25 40 (v l 45) (fp 12.3457 -14.3239) "
            "(s 6543.22 0.869256 0.75 25208.5) (f l 9) (c 1 2 3 4 5 6 7 8 9 10 11 12))");
  EXPECT_EQ(v5,
            " ((r 7) 12 0x40003 10.1234 -20.5 -0 0.0002 -90 28.648 -3.25 40 (v l 45) "
            "(s 6543.22 0.869256 0.75 25208.5) (f l 9) (c 1 2 3 4 5 6 7 8 9 10 11))");

  // Not pointing once the timer reaches point_to_duration; no (f ...) without a target.
  p.arm_timer = params.server.point_to_duration;
  p.attention_side = Side::Neutral;
  p.view_high = true;
  p.view_width = ViewWidth::Wide;
  std::string plain;
  rcg_append_player(plain, p, params, 6);
  EXPECT_EQ(plain,
            " ((r 7) 12 0x40003 10.1234 -20.5 -0 0.0002 -90 28.648 (v h 180) (fp 12.3457 -14.3239) "
            "(s 6543.22 0.869256 0.75 25208.5) (c 1 2 3 4 5 6 7 8 9 10 11 12))");
}

TEST(RcgPlayerElement, ViewAnglesOfEveryMode) {
  Params params;
  auto width = [&](ViewWidth w, bool synch) {
    Player p;
    p.enabled = true;
    p.state = STAND;
    p.view_width = w;
    p.synch_see = synch;
    std::string s;
    rcg_append_player(s, p, params, 6);
    const auto at = s.find("(v h ");
    return s.substr(at + 5, s.find(')', at) - at - 5);
  };
  EXPECT_EQ(width(ViewWidth::Narrow, true), "60");
  EXPECT_EQ(width(ViewWidth::Normal, true), "120");
  EXPECT_EQ(width(ViewWidth::Wide, true), "180");
  EXPECT_EQ(width(ViewWidth::Narrow, false), "45");
  EXPECT_EQ(width(ViewWidth::Normal, false), "90");
  EXPECT_EQ(width(ViewWidth::Wide, false), "180");
}

TEST(RcgPlayerElement, DisconnectedSlotIsParkedWithInitialValues) {
  Params params;
  Player p;  // never connected: whatever the struct holds, the log shows the parked initial slot
  p.side = Side::Left;
  p.unum = 3;
  p.pos = {12.0, 5.0};
  p.stamina = 100.0;
  p.count.dash = 5;
  p.attention_side = Side::Right;
  p.attention_unum = 2;
  std::string v6, v5, right;
  rcg_append_player(v6, p, params, 6);
  rcg_append_player(v5, p, params, 5);
  EXPECT_EQ(v6, " ((l 3) 0 0 -9 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0))");
  EXPECT_EQ(v5, " ((l 3) 0 0 -9 -37 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))");
  p.side = Side::Right;
  p.unum = 11;
  rcg_append_player(right, p, params, 6);
  EXPECT_EQ(right, " ((r 11) 0 0 33 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0))");
}

TEST(RcgShowLine, EveryShowLineOfTheRealLogsIsReproducedByteForByte) {
  for (const std::string& path : {kLog600, kLogFull}) {
    const RcgLog log = read_rcg(path);
    const Params params = params_from_log(log);
    std::vector<std::string> shows;
    for (const std::string& l : lines_of(read_text(path)))
      if (l.rfind("(show ", 0) == 0) shows.push_back(l);
    ASSERT_EQ(shows.size(), log.frames.size()) << path;
    std::string out;
    for (std::size_t i = 0; i < shows.size(); ++i) {
      out.clear();
      rcg_append_show(out, world_from_frame(log.frames[i], params), params, 6);
      ASSERT_EQ(out, shows[i]) << path << " show line " << i;
    }
  }
}

// --- header lines --------------------------------------------------------------------------------

TEST(RcgHeader, DefaultServerParamsWithTheRunsOverridesEqualTheRealLogLine) {
  const std::vector<std::string> real = lines_of(read_text(kLog600));
  Params p;  // defaults, then what that run set on the command line
  p.server.auto_mode = true;
  p.server.coach_port = 27601;
  p.server.connect_wait = 3000;
  p.server.game_log_dir = "/tmp/perf-anchor/runs/rt_600";
  p.server.game_log_fixed = true;
  p.server.game_log_fixed_name = "match";
  p.server.game_over_wait = 10;
  p.server.half_time = 30;
  p.server.keepaway_log_dir = "/tmp/perf-anchor/runs/rt_600";
  p.server.kick_off_wait = 50;
  p.server.log_times = true;
  p.server.nr_extra_halfs = 0;
  p.server.olcoach_port = 27602;
  p.server.penalty_shoot_outs = false;
  p.server.port = 27600;
  p.server.text_log_dir = "/tmp/perf-anchor/runs/rt_600";
  p.server.text_log_fixed = true;
  p.server.text_log_fixed_name = "match";
  p.player.random_seed = 1797177211;
  std::string sp, pp;
  rcg_append_server_params(sp, p.server);
  rcg_append_player_params(pp, p.player);
  EXPECT_EQ(sp, real[1]);
  EXPECT_EQ(pp, real[2]);
  // The internal parameters are there, and the first entries read as rcss writes them.
  EXPECT_NE(sp.find("(max_monitors -1)"), std::string::npos);
  EXPECT_NE(sp.find("(coach_msg_file \"\")"), std::string::npos);
  EXPECT_EQ(sp.rfind("(server_param (audio_cut_dist 50)(auto_mode 1)", 0), 0u);
}

TEST(RcgHeader, PlayerTypeLinesOfTheRealLog) {
  const std::vector<std::string> real = lines_of(read_text(kLog600));
  const RcgLog log = read_rcg(kLog600);
  const std::vector<PlayerType> types = player_types_from_log(log);
  ASSERT_EQ(types.size(), 18u);
  for (std::size_t i = 0; i < types.size(); ++i) {
    std::string line;
    rcg_append_player_type(line, types[i]);
    EXPECT_EQ(line, real[3 + i]) << "type " << i;
  }
  // Type 0 from the defaults prints like the log's type 0.
  std::string def;
  rcg_append_player_type(def, PlayerType{});
  EXPECT_EQ(def, real[3]);
}

// --- the writer ---------------------------------------------------------------------------------

TEST(RcgWriter, WholeRealLogsAreReproducedByteForByte) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  for (const std::string& path : {kLog600, kLogFull}) {
    const RcgLog log = read_rcg(path);
    const Params params = params_from_log(log);
    const std::string target = (dir / "copy.rcg").string();
    RcgWriter w(target, 6);
    w.write_header(params, player_types_from_log(log));
    for (const RcgFrame& f : log.frames) w.write_cycle(world_from_frame(f, params), params);
    RcgCloseInfo info;
    info.date = result_date(log.result);
    EXPECT_EQ(w.close(info), target);
    EXPECT_EQ(w.shows_written(), static_cast<int>(log.frames.size()));
    const std::string written = read_text(target);
    const std::string original = read_text(path);
    ASSERT_EQ(written.size(), original.size()) << path;
    EXPECT_TRUE(written == original) << path;
  }
}

TEST(RcgWriter, LoggingRulesForModesTeamsAndTimeOver) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string target = (dir / "rules.rcg").string();
  Params params;
  RcgWriter w(target, 6);
  w.write_header(params, {PlayerType{}});
  w.write_cycle(sample_world(0, PlayMode::BeforeKickOff), params);  // not logged
  w.write_cycle(sample_world(1, PlayMode::KickOff_Left), params);
  w.write_cycle(sample_world(2, PlayMode::KickOff_Left), params);
  World goal = sample_world(3, PlayMode::AfterGoal_Left);
  goal.score = {1, 0};
  w.write_cycle(goal, params);
  w.write_message(3, kRcgMessageBoard, "(referee goal_l_1)\nsecond line");
  w.write_cycle(goal, params);  // stoppage: same time again
  World half = sample_world(4, PlayMode::BeforeKickOff);
  half.score = {1, 0};
  w.write_cycle(half, params);  // not logged
  World over = sample_world(5, PlayMode::TimeOver);
  over.score = {1, 0};
  w.write_cycle(over, params);
  over.time = 6;
  w.write_cycle(over, params);  // time_over only once
  EXPECT_TRUE(fs::exists(w.temp_path()));
  EXPECT_EQ(fs::path(w.temp_path()).filename().string(), "incomplete-rules.rcg");
  EXPECT_FALSE(fs::exists(target));
  RcgCloseInfo info;
  info.date = date(2026, 1, 2, 3, 4, 5);
  w.close(info);
  EXPECT_FALSE(fs::exists(w.temp_path()));

  const std::vector<std::string> lines = lines_of(read_text(target));
  std::vector<std::string> heads;
  for (const std::string& l : lines) {
    if (l.rfind("(show ", 0) == 0) heads.push_back(l.substr(0, l.find(" ((b)")));
    else if (l.rfind("(server_param", 0) == 0 || l.rfind("(player_", 0) == 0) heads.push_back(l.substr(0, 13));
    else heads.push_back(l);
  }
  const std::vector<std::string> expected = {
      "ULG6", "(server_param", "(player_param", "(player_type ",
      "(playmode 1 kick_off_l)", "(team 1 Alpha Beta 0 0)", "(show 1", "(show 2",
      "(playmode 3 goal_l)", "(team 3 Alpha Beta 1 0)", "(show 3",
      "(msg 3 1 \"(referee goal_l_1) second line\")", "(show 3",
      "(playmode 5 time_over)", "(show 5",
      "(msg 6 1 \"(result 202601020304 Alpha_1-vs-Beta_0)\")", "(team 6 Alpha Beta 1 0)"};
  EXPECT_EQ(heads, expected);

  // Every show line has the 22 slots.
  const RcgLog log = read_rcg(target);
  ASSERT_EQ(log.frames.size(), 5u);
  EXPECT_EQ(log.frames[3].stoppage, 1);
  EXPECT_EQ(log.frames[4].mode, PlayMode::TimeOver);
}

TEST(RcgWriter, NoTeamLineWhileNamesAndScoresAreStillTheInitialOnes) {
  // rcss starts its comparison from empty names and 0-0: an unnamed 0-0 start writes no team line.
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string target = (dir / "anon.rcg").string();
  Params params;
  RcgWriter w(target, 6);
  w.write_header(params, {});
  World a = sample_world(1, PlayMode::KickOff_Left);
  a.team_names = {"", ""};
  w.write_cycle(a, params);
  a.team_names = {"", "Beta"};
  a.time = 2;
  w.write_cycle(a, params);
  w.close(RcgCloseInfo{date(2026, 5, 6, 7, 8, 9), {}, std::nullopt, ""});
  const std::vector<std::string> lines = lines_of(read_text(target));
  ASSERT_EQ(lines.size(), 9u);
  EXPECT_EQ(lines[3], "(playmode 1 kick_off_l)");
  EXPECT_EQ(lines[4].substr(0, 8), "(show 1 ");
  EXPECT_EQ(lines[5], "(team 2 null Beta 0 0)");
  EXPECT_EQ(lines[6].substr(0, 8), "(show 2 ");
  EXPECT_EQ(lines[7], "(msg 2 1 \"(result 202605060708 null-vs-Beta_0)\")");
  EXPECT_EQ(lines[8], "(team 2 null Beta 0 0)");
}

TEST(RcgWriter, ShootOutFieldsResultAndRenameTarget) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  Params params;
  RcgWriter w((dir / "placeholder.rcg").string(), 6);
  w.write_header(params, {});
  World wd = sample_world(6000, PlayMode::PenaltyScore_Left);
  wd.score = {2, 2};
  wd.pen_score = {4, 3};
  wd.pen_miss = {1, 2};
  wd.pen_taken = true;
  w.write_cycle(wd, params);
  RcgCloseInfo info;
  info.date = date(2026, 12, 13, 15, 47, 0);
  info.coach_names = {"CoachA", ""};
  const auto teams = rcg_team_results(RcgTeamState::of(wd), info.coach_names, std::nullopt);
  info.final_path = (dir / rcg_file_name(info.date, teams[0], teams[1])).string();
  const std::string final_path = w.close(info);
  EXPECT_EQ(fs::path(final_path).filename().string(), "20261213154700-Alpha_CoachA_2_4w-vs-Beta_2_3.rcg");
  EXPECT_TRUE(fs::exists(final_path));
  EXPECT_FALSE(fs::exists(dir / "placeholder.rcg"));
  const std::vector<std::string> lines = lines_of(read_text(final_path));
  EXPECT_EQ(lines[3], "(playmode 6000 penalty_score_l)");
  EXPECT_EQ(lines[4], "(team 6000 Alpha Beta 2 2 4 1 3 2)");
  EXPECT_EQ(lines[6], "(msg 6000 1 \"(result 202612131547 Alpha_CoachA_2_4w-vs-Beta_2_3)\")");
  EXPECT_EQ(lines[7], "(team 6000 Alpha Beta 2 2 4 1 3 2)");
}

TEST(RcgWriter, SameWorldSequenceGivesIdenticalBytes) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  Params params;
  std::string texts[2];
  for (int run = 0; run < 2; ++run) {
    const std::string target = (dir / ("det" + std::to_string(run) + ".rcg")).string();
    RcgWriter w(target, 6);
    w.write_header(params, {PlayerType{}});
    for (int t = 1; t <= 50; ++t) w.write_cycle(sample_world(t, t < 10 ? PlayMode::KickOff_Left : PlayMode::PlayOn), params);
    w.close(RcgCloseInfo{date(2026, 1, 1, 0, 0, 0), {}, std::nullopt, ""});
    texts[run] = read_text(target);
  }
  EXPECT_GT(texts[0].size(), 10000u);
  EXPECT_EQ(texts[0], texts[1]);
}

TEST(RcgWriter, Version5RoundTripAndCompressedOutput) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  Params params;
  for (const char* name : {"v5.rcg", "v5.rcg.gz"}) {
    const std::string target = (dir / name).string();
    RcgWriter w(target, 5);
    w.write_header(params, {PlayerType{}});
    World a = sample_world(1, PlayMode::KickOff_Left);
    a.players[4].count = Counters{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    a.players[4].focus_dist = 3.0;  // not in v5
    w.write_cycle(a, params);
    w.close(RcgCloseInfo{date(2026, 1, 1, 0, 0, 0), {}, std::nullopt, ""});
    const RcgLog log = read_rcg(target);
    EXPECT_EQ(log.version, 5);
    ASSERT_EQ(log.frames.size(), 1u);
    const RcgPlayer& p = log.frames[0].players[4];
    EXPECT_FALSE(p.has_focus_point);
    EXPECT_EQ(p.counts, (std::array<int, 12>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0}));
    EXPECT_TRUE(log.has_result);
  }
  // The .gz file really is compressed.
  std::ifstream gz(dir / "v5.rcg.gz", std::ios::binary);
  unsigned char magic[2] = {0, 0};
  gz.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);
  EXPECT_EQ(magic[1], 0x8b);
}

TEST(RcgWriter, RoundTripOfAWorldSequence) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string target = (dir / "rt.rcg").string();
  Params params;
  std::vector<World> worlds;
  for (int t = 1; t <= 20; ++t) {
    World w = sample_world(t, t < 5 ? PlayMode::KickOff_Left : PlayMode::PlayOn);
    w.players[2].arm_timer = t % 3 == 0 ? 2 : params.server.point_to_duration;
    w.players[2].arm_target = {1.5, -2.5};
    w.players[15].attention_side = Side::Left;
    w.players[15].attention_unum = 4;
    w.players[15].focus_dist = 7.5;
    w.players[15].focus_dir = 0.1;
    w.players[20].enabled = false;
    w.players[20].state = 0;
    worlds.push_back(w);
  }
  RcgWriter writer(target, 6);
  writer.write_header(params, {PlayerType{}});
  for (const World& w : worlds) writer.write_cycle(w, params);
  writer.close(RcgCloseInfo{date(2026, 1, 1, 0, 0, 0), {}, std::nullopt, ""});

  const RcgLog log = read_rcg(target);
  ASSERT_EQ(log.frames.size(), worlds.size());
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const World& w = worlds[i];
    const RcgFrame& f = log.frames[i];
    EXPECT_EQ(f.time, w.time);
    EXPECT_EQ(f.mode, w.mode);
    EXPECT_EQ(f.team_names, w.team_names);
    EXPECT_NEAR(f.ball_x, w.ball.pos.x, 5e-5);
    EXPECT_NEAR(f.ball_y, w.ball.pos.y, 5e-5);
    for (int s = 0; s < kNumPlayers; ++s) {
      const Player& p = w.at(s);
      const RcgPlayer& r = f.players[static_cast<std::size_t>(s)];
      EXPECT_EQ(r.side, p.side);
      EXPECT_EQ(r.unum, p.unum);
      if (!p.enabled) {
        EXPECT_EQ(r.state, 0u);
        EXPECT_EQ(r.x, 3.0 * p.unum);
        EXPECT_EQ(r.y, -37.0);
        continue;
      }
      EXPECT_EQ(r.state, p.state);
      EXPECT_NEAR(r.x, p.pos.x, 5e-5);
      EXPECT_NEAR(r.y, p.pos.y, 5e-5);
      EXPECT_NEAR(r.body, p.body * 180.0 / kPi, 5e-4);
      EXPECT_EQ(r.counts[1], p.count.dash);
      EXPECT_EQ(r.pointing, p.arm_timer < params.server.point_to_duration);
    }
    EXPECT_EQ(f.players[15].attention_side, Side::Left);
    EXPECT_EQ(f.players[15].attention_unum, 4);
    EXPECT_DOUBLE_EQ(f.players[15].focus_dist, 7.5);
    EXPECT_NEAR(f.players[15].focus_dir, 0.1 * 180.0 / kPi, 5e-5);
    // Back to a World and out again gives the same line.
    std::string a, b;
    rcg_append_show(a, w, params, 6);
    rcg_append_show(b, world_from_frame(f, params), params, 6);
    EXPECT_EQ(a, b) << "frame " << i;
  }
}

TEST(RcgWriter, ErrorsNameThePath) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string missing = (dir / "no_such_dir" / "x.rcg").string();
  try {
    RcgWriter w(missing, 6);
    FAIL() << "opened a file in a missing directory";
  } catch (const RcgWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir/incomplete-x.rcg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RcgWriter((dir / "v7.rcg").string(), 7), std::invalid_argument);
  EXPECT_THROW(RcgWriter((dir / "l0.rcg.gz").string(), 6, 0), std::invalid_argument);

  Params params;
  RcgWriter w((dir / "ok.rcg").string(), 6);
  EXPECT_THROW(w.write_cycle(sample_world(1, PlayMode::PlayOn), params), RcgWriteError);  // no header yet
  w.write_header(params, {});
  RcgCloseInfo info;
  info.final_path = (dir / "gone" / "final.rcg").string();
  try {
    w.close(info);
    FAIL() << "renamed into a missing directory";
  } catch (const RcgWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("gone/final.rcg"), std::string::npos) << e.what();
  }
  // The data stays under the temporary name.
  EXPECT_TRUE(fs::exists(w.temp_path()));
}

TEST(RcgWriter, DestroyedWithoutCloseLeavesOnlyTheTemporaryFile) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  const std::string target = (dir / "crash.rcg").string();
  std::string temp;
  {
    Params params;
    RcgWriter w(target, 6);
    temp = w.temp_path();
    w.write_header(params, {});
    w.write_cycle(sample_world(1, PlayMode::KickOff_Left), params);
  }
  EXPECT_FALSE(fs::exists(target));
  ASSERT_TRUE(fs::exists(temp));
  const RcgLog log = read_rcg(temp);
  EXPECT_EQ(log.frames.size(), 1u);
  EXPECT_FALSE(log.has_result);
}

// --- names ------------------------------------------------------------------------------------

TEST(RcgFileName, RcssNamingRules) {
  const std::tm d = date(2026, 12, 13, 15, 47, 9);
  EXPECT_EQ(rcg_file_name(d, "HELIOS_L", 5, "HELIOS_R", 2), "20261213154709-HELIOS_L_5-vs-HELIOS_R_2.rcg");
  EXPECT_EQ(rcg_file_name(d, "", 0, "B", 3), "20261213154709-null-vs-B_3.rcg");

  RcgTeamResult l{"A", "", 1, 5, 4, true};
  RcgTeamResult r{"B", "", 1, 5, 3, false};
  EXPECT_EQ(rcg_name_score(l, r), "A_1_4w-vs-B_1_3");
  // Not level: no shoot-out part even if kicks were taken.
  l.score = 2;
  EXPECT_EQ(rcg_name_score(l, r), "A_2-vs-B_1");
  // Level but only one team took kicks: none either.
  l.score = 1;
  r.pen_taken = 0;
  EXPECT_EQ(rcg_name_score(l, r), "A_1-vs-B_1");
  EXPECT_EQ(rcg_result_message(d, l, r), "(result 202612131547 A_1-vs-B_1)");
  EXPECT_EQ(rcg_file_name(d, l, r, "%Y-%m-%d_"), "2026-12-13_A_1-vs-B_1.rcg");

  // Winner from the world, or a coin toss given by the caller.
  World w;
  w.team_names = {"A", "B"};
  w.score = {0, 0};
  w.pen_score = {3, 3};
  w.pen_miss = {2, 2};
  auto teams = rcg_team_results(RcgTeamState::of(w));
  EXPECT_EQ(rcg_name_score(teams[0], teams[1]), "A_0_3-vs-B_0_3");
  teams = rcg_team_results(RcgTeamState::of(w), {}, Side::Right);
  EXPECT_EQ(rcg_name_score(teams[0], teams[1]), "A_0_3-vs-B_0_3w");
}

}  // namespace
}  // namespace sim
