// The match runner: determinism of the game log, log naming, bad input, and the pitch
// binary's exit codes end to end.
#include "tools/match/match.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include "sim/log/rcg_reader.hpp"
#include "tools/match/bench.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory for one test's files, removed afterwards. The name carries the
// process id: ctest runs tests of this binary in parallel processes.
struct TempDir {
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("pitch_match_test_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path operator/(const std::string& leaf) const { return path / leaf; }
  std::string string() const { return path.string(); }
  fs::path path;
};

// A short match: two halves of 150 cycles, no extra time, no shoot-out.
pitch::MatchConfig short_match(std::uint64_t seed, const fs::path& log) {
  pitch::MatchConfig c;
  c.seed = seed;
  c.log_path = log.string();
  c.overrides = {"server::half_time=15", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  return c;
}

TEST(Match, SameSeedWritesTheSameBytes) {
  const TempDir dir("determinism");
  const auto a = pitch::run_match(short_match(7, dir / "a.rcg"));
  const auto b = pitch::run_match(short_match(7, dir / "b.rcg"));
  const auto c = pitch::run_match(short_match(8, dir / "c.rcg"));
  EXPECT_EQ(a.cycles, 300);
  EXPECT_EQ(a.log_path, (dir / "a.rcg").string());
  const std::string la = read_file(dir / "a.rcg");
  ASSERT_GT(la.size(), 100000u);
  EXPECT_EQ(la, read_file(dir / "b.rcg"));
  // Another seed draws other player types and other noise: another log.
  EXPECT_NE(la, read_file(dir / "c.rcg"));
  EXPECT_FALSE(fs::exists(dir / "incomplete-a.rcg"));
}

TEST(Match, LogHasTheRcssShape) {
  const TempDir dir("shape");
  const auto r = pitch::run_match(short_match(3, dir / "m.rcg"));
  std::istringstream in(read_file(dir / "m.rcg"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ULG6");
  int shows = 0;
  std::string first_show, last;
  while (std::getline(in, line)) {
    if (line.rfind("(show ", 0) == 0) {
      if (shows++ == 0) first_show = line;
    }
    last = line;
  }
  // The first logged step is t = 1 (the kick-off happens in before_kick_off), and the
  // last step of a half (t = 150) is never logged (spec §7.2).
  EXPECT_EQ(first_show.rfind("(show 1 ", 0), 0u);
  EXPECT_GE(shows, 299);
  EXPECT_EQ(last.rfind("(team 300 chaser chaser", 0), 0u) << last;
  // Plus kick_off_wait (100) steps in before_kick_off before each half, and any stoppages.
  EXPECT_GE(r.steps, 300 + 2 * 100);
}

TEST(Match, LogReadsBackAsThePlayedMatch) {
  const TempDir dir("readback");
  sim::World last;
  int logged_steps = 0;
  const auto r = pitch::run_match(short_match(4, dir / "m.rcg"), [&](const sim::Simulator& s) {
    if (s.world().mode != sim::PlayMode::BeforeKickOff) ++logged_steps;
    last = s.world();
  });
  const sim::RcgLog log = sim::read_rcg((dir / "m.rcg").string());
  EXPECT_EQ(log.version, 6);
  EXPECT_EQ(log.player_types.size(), 18u);
  // One show per step outside before_kick_off (time_over once).
  EXPECT_EQ(static_cast<int>(log.frames.size()), logged_steps);
  const sim::RcgFrame& f = log.frames.back();
  EXPECT_EQ(f.time, r.cycles);
  EXPECT_EQ(f.mode, sim::PlayMode::TimeOver);
  EXPECT_EQ(f.score, r.score);
  EXPECT_NEAR(f.ball_x, last.ball.pos.x, 1e-4);
  EXPECT_NEAR(f.players[13].x, last.players[13].pos.x, 1e-4);
  ASSERT_TRUE(log.has_result);
  EXPECT_EQ(log.result, "(result 197001010000 chaser_" + std::to_string(r.score[0]) + "-vs-chaser_" +
                            std::to_string(r.score[1]) + ")");
}

TEST(Match, DatedLogNameFollowsRcss) {
  const TempDir dir("dated");
  pitch::MatchConfig c = short_match(5, "");
  c.overrides.push_back("server::game_log_dir=" + dir.string());
  const auto r = pitch::run_match(c);
  const std::string name = fs::path(r.log_path).filename().string();
  EXPECT_TRUE(std::regex_match(name, std::regex(R"(\d{14}-chaser_\d+-vs-chaser_\d+\.rcg)"))) << name;
  EXPECT_TRUE(fs::exists(r.log_path));
  EXPECT_FALSE(fs::exists(dir / "incomplete-match.rcg"));
}

TEST(Match, BadInputIsAMatchInputError) {
  const TempDir dir("bad");
  pitch::MatchConfig c = short_match(1, dir / "x.rcg");
  c.left_team = "nobody";
  EXPECT_THROW(pitch::run_match(c), pitch::MatchInputError);
  c = short_match(1, dir / "x.rcg");
  c.overrides.push_back("server::no_such_param=1");
  try {
    pitch::run_match(c);
    FAIL() << "no error";
  } catch (const pitch::MatchInputError& e) {
    EXPECT_NE(std::string(e.what()).find("server::no_such_param"), std::string::npos) << e.what();
  }
  c = short_match(1, dir / "no_such_dir" / "x.rcg");
  EXPECT_THROW(pitch::run_match(c), pitch::MatchInputError);
  c = short_match(1, dir / "x.rcg");
  c.config_dir = (dir / "no_configs_here").string();
  EXPECT_THROW(pitch::run_match(c), pitch::MatchInputError);
}

TEST(Match, FindsTheRepositoryConfigs) {
  const fs::path dir = pitch::resolve_config_dir("");
  EXPECT_TRUE(fs::exists(dir / "server.conf")) << dir;
}

TEST(Match, ResultLineSaysEverything) {
  pitch::MatchResult r;
  r.teams = {"a", "b"};
  r.score = {2, 2};
  r.pen_score = {4, 3};
  r.penalties = true;
  r.seed = 9;
  r.cycles = 8000;
  r.wall_seconds = 1.234;
  r.log_path = "x.rcg";
  EXPECT_EQ(pitch::format_result_line(r),
            "a 2 - 2 b (penalties 4 - 3)  seed 9  cycles 8000  wall 1.23 s  log x.rcg");
}

TEST(Match, PlaysWithTheDebugFullstateOnAndStaysDeterministic) {
  const TempDir dir("fullstate");
  pitch::MatchConfig a = short_match(4, dir / "a.rcg");
  a.overrides.push_back("server::fullstate_l=true");
  pitch::MatchConfig b = a;
  b.log_path = (dir / "b.rcg").string();
  const auto ra = pitch::run_match(a);
  const auto rb = pitch::run_match(b);
  EXPECT_EQ(ra.cycles, 300);
  EXPECT_EQ(read_file(dir / "a.rcg"), read_file(dir / "b.rcg"));
  // Without fullstate the left team plays from percepts: a different match.
  pitch::MatchConfig c = short_match(4, dir / "c.rcg");
  pitch::run_match(c);
  EXPECT_NE(read_file(dir / "a.rcg"), read_file(dir / "c.rcg"));
}

TEST(Bench, SignatureIsStableRunToRun) {
  const pitch::BenchResult a = pitch::run_bench();
  const pitch::BenchResult b = pitch::run_bench();
  ASSERT_EQ(a.matches.size(), 7u);
  EXPECT_EQ(a.signature, b.signature);
  for (std::size_t i = 0; i < a.matches.size(); ++i) {
    EXPECT_EQ(a.matches[i].signature, b.matches[i].signature);
    EXPECT_EQ(a.matches[i].result.cycles, 600);
  }
  EXPECT_NE(a.matches[0].signature, a.matches[1].signature);
}

// The behaviour signature, pinned (as Stockfish pins its bench node count): any change of
// behaviour anywhere in a match changes it, and the commit that makes the change updates this
// value and names the old and new signatures in its message.
TEST(Bench, SignatureIsPinned) {
  const pitch::BenchResult b = pitch::run_bench();
  EXPECT_EQ(fmt::format("{:016x}", b.signature), "ddfb99c1a2e33757");
  // The bench matches score, so goals and the restarts after them are in the signature.
  int goals = 0;
  for (const auto& m : b.matches) goals += m.result.score[0] + m.result.score[1];
  EXPECT_GE(goals, 3);
  EXPECT_EQ(b.steps, 5930);
  EXPECT_EQ(b.positions, 4 * pitch::kBenchPositions);
}

TEST(Match, SavedStatePlaysOn) {
  const TempDir dir("state");
  pitch::MatchConfig full = short_match(6, dir / "full.rcg");
  full.save_state = (dir / "m.state").string();
  full.save_at = 100;
  const auto whole = pitch::run_match(full);
  ASSERT_TRUE(fs::is_regular_file(dir / "m.state"));
  EXPECT_EQ(read_file(dir / "full.rcg"), read_file(pitch::run_match(short_match(6, dir / "plain.rcg")).log_path))
      << "saving a state must not change the match";

  pitch::MatchConfig resume;
  resume.from_state = (dir / "m.state").string();
  resume.log_path = (dir / "r1.rcg").string();
  const auto r1 = pitch::run_match(resume);
  resume.log_path = (dir / "r2.rcg").string();
  const auto r2 = pitch::run_match(resume);
  EXPECT_EQ(r1.seed, 6u);
  EXPECT_EQ(r1.cycles, 300);
  EXPECT_LT(r1.steps, whole.steps);
  EXPECT_GT(r1.steps, 150);
  EXPECT_EQ(read_file(dir / "r1.rcg"), read_file(dir / "r2.rcg"));
  // The resumed log starts at the saved cycle: its first show is the first step after it.
  const std::string log = read_file(dir / "r1.rcg");
  EXPECT_NE(log.find("(show 101 "), std::string::npos);
  EXPECT_EQ(log.find("(show 50 "), std::string::npos);

  pitch::MatchConfig late = short_match(6, dir / "late.rcg");
  late.save_state = (dir / "late.state").string();
  late.save_at = 5000;
  EXPECT_THROW(pitch::run_match(late), pitch::MatchInputError);
}

// --- the pitch binary ---------------------------------------------------------------------

// build/tests/test_tools → build/tools/pitch.
fs::path pitch_binary() {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
}

int run_pitch(const std::string& args, const fs::path& out) {
  const std::string cmd = pitch_binary().string() + " " + args + " >" + out.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class PitchBinary : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(pitch_binary())) << pitch_binary() << " is missing: build the pitch_bin target";
    dir = std::make_unique<TempDir>("binary");
  }
  fs::path path(const std::string& leaf) const { return *dir / leaf; }
  std::unique_ptr<TempDir> dir;
};

TEST_F(PitchBinary, PlaysAMatchAndPrintsOneLine) {
  const fs::path out = path("out.txt");
  EXPECT_EQ(run_pitch("match --seed 2 --log " + path("m.rcg").string() +
                          " server::half_time=5 --server::nr_extra_halfs=0 --server::penalty_shoot_outs=false",
                      out),
            0);
  const std::string text = read_file(out);
  EXPECT_TRUE(std::regex_match(text, std::regex(R"(chaser \d+ - \d+ chaser  seed 2  cycles 100  wall [0-9.]+ s  log .*m\.rcg\n)")))
      << text;
}

TEST_F(PitchBinary, FromStateRefusesWhatTheStateFixes) {
  const fs::path out = path("out.txt");
  ASSERT_EQ(run_pitch("match --seed 2 --log " + path("m.rcg").string() + " --save-state " + path("m.state").string() +
                          " --save-at 20 server::half_time=5 --server::nr_extra_halfs=0 --server::penalty_shoot_outs=false",
                      out),
            0)
      << read_file(out);
  EXPECT_EQ(run_pitch("match --from-state " + path("m.state").string() + " --seed 3", out), 2);
  EXPECT_NE(read_file(out).find("--seed excludes --from-state"), std::string::npos) << read_file(out);
  EXPECT_EQ(run_pitch("match --from-state " + path("m.state").string() + " server::half_time=9", out), 2);
  EXPECT_NE(read_file(out).find("the parameters come from the state file"), std::string::npos) << read_file(out);
  // A damaged state names the file, the line and the key.
  std::string text = read_file(path("m.state"));
  const std::size_t at = text.find("match.sim.world.ball.pos.y ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "match.sim.world.ball.pos.y left");
  std::ofstream(path("bad.state"), std::ios::binary) << text;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_EQ(run_pitch("match --from-state " + path("bad.state").string() + " --log " + path("b.rcg").string(), out), 2);
  EXPECT_NE(read_file(out).find("bad.state:" + std::to_string(line) +
                                ": match.sim.world.ball.pos.y: expected a number, found 'left'"),
            std::string::npos)
      << read_file(out);
  EXPECT_FALSE(fs::exists(path("b.rcg")));
  EXPECT_EQ(run_pitch("match --from-state " + path("m.state").string() + " --log " + path("r.rcg").string(), out), 0)
      << read_file(out);
  EXPECT_NE(read_file(out).find("cycles 100"), std::string::npos) << read_file(out);
}

TEST_F(PitchBinary, UnknownTeamExitsWithTwo) {
  const fs::path out = path("out.txt");
  EXPECT_EQ(run_pitch("match --left nobody", out), 2);
  EXPECT_NE(read_file(out).find("unknown team 'nobody'"), std::string::npos) << read_file(out);
}

TEST_F(PitchBinary, BadTeamOptionExitsWithTwoNamingIt) {
  const fs::path out = path("out.txt");
  EXPECT_EQ(run_pitch("match --left maxq:depth=9", out), 2);
  EXPECT_NE(read_file(out).find("maxq:depth=9"), std::string::npos) << read_file(out);
  EXPECT_NE(read_file(out).find("1..4"), std::string::npos) << read_file(out);
  EXPECT_EQ(run_pitch("batch --left maxq:search=uct --right rules --matches 1", out), 2);
  EXPECT_NE(read_file(out).find("search='uct'"), std::string::npos) << read_file(out);
}

TEST_F(PitchBinary, BadParameterExitsWithTwo) {
  const fs::path out = path("out.txt");
  EXPECT_EQ(run_pitch("match server::half_time=soon", out), 2);
  EXPECT_NE(read_file(out).find("server::half_time"), std::string::npos) << read_file(out);
  EXPECT_EQ(run_pitch("match --server::no_such_param=3", out), 2);
  EXPECT_NE(read_file(out).find("server::no_such_param"), std::string::npos) << read_file(out);
  EXPECT_EQ(run_pitch("match stray", out), 2);
}

TEST_F(PitchBinary, UnwritableLogExitsWithTwo) {
  const fs::path out = path("out.txt");
  EXPECT_EQ(run_pitch("match --log " + (path("missing") / "x.rcg").string(), out), 2);
  EXPECT_NE(read_file(out).find("cannot write the game log"), std::string::npos) << read_file(out);
}

}  // namespace

namespace {

// Team type configuration (default all type 0; "auto" is rcssserver's kick-off assignment).
std::array<int, 11> types_after_kick_off(const std::string& left, const std::string& right) {
  pitch::MatchConfig c;
  c.write_log = false;
  c.left_types = left;
  c.right_types = right;
  c.overrides = {"server::half_time=1", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  std::array<int, 11> seen{};
  bool captured = false;
  pitch::run_match(c, [&](const sim::Simulator& s) {
    if (!captured && s.world().time >= 1) {
      for (int u = 1; u <= 11; ++u) seen[static_cast<std::size_t>(u - 1)] = s.world().player(sim::Side::Left, u).type;
      captured = true;
    }
  });
  EXPECT_TRUE(captured);
  return seen;
}

TEST(MatchTypes, DefaultIsAllTypeZero) {
  EXPECT_EQ(types_after_kick_off("0", "0"), (std::array<int, 11>{}));
}

TEST(MatchTypes, AutoIsTheServerAssignment) {
  // The goalie first, then unums in order: each gets the lowest type not yet used (pt_max 1).
  EXPECT_EQ(types_after_kick_off("auto", "0"), (std::array<int, 11>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
}

TEST(MatchTypes, ExplicitListIsKept) {
  EXPECT_EQ(types_after_kick_off("0,17,16,15,14,13,12,11,0,0,1", "auto"),
            (std::array<int, 11>{0, 17, 16, 15, 14, 13, 12, 11, 0, 0, 1}));
}

TEST(MatchTypes, MalformedOrIllegalListsAreInputErrors) {
  EXPECT_THROW(pitch::parse_team_types("1,2", "--left-types"), pitch::MatchInputError);
  EXPECT_THROW(pitch::parse_team_types("x", "--left-types"), pitch::MatchInputError);
  EXPECT_THROW(pitch::parse_team_types("1,,2,3,4,5,6,7,8,9,10", "--left-types"), pitch::MatchInputError);
  EXPECT_FALSE(pitch::parse_team_types("auto", "--left-types").has_value());
  pitch::MatchConfig c;
  c.write_log = false;
  c.left_types = "3";  // type 3 eleven times breaks pt_max = 1
  try {
    pitch::run_match(c);
    ADD_FAILURE() << "no error";
  } catch (const pitch::MatchInputError& e) {
    EXPECT_NE(std::string(e.what()).find("--left-types '3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pt_max"), std::string::npos) << e.what();
  }
  c.left_types = "18";  // only types 0..17 exist
  EXPECT_THROW(pitch::run_match(c), pitch::MatchInputError);
}

}  // namespace
