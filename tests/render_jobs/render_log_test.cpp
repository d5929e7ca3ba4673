// `pitch render`'s work: frames of the real rcssserver log and of a pitch log (names,
// count, size read back), the ball trail carried across frames, a truncated or malformed
// log (the error's file and line, the frames before it intact), the sheet file.
#include "tools/render_jobs/render_log.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/image.hpp"
#include "tests/support/test_files.hpp"
#include "tools/match/match.hpp"
#include "tools/render_jobs/render_frames.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

const std::string kRealLog = std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz";

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

void write_gzip(const fs::path& p, const std::string& text) {
  gzFile gz = gzopen(p.string().c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
  gzclose(gz);
}

// The 1-based line of the first line that starts with `prefix`.
int line_starting(const std::string& text, const std::string& prefix, std::size_t* offset = nullptr) {
  std::istringstream in(text);
  std::string line;
  std::size_t at = 0;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.rfind(prefix, 0) == 0) {
      if (offset) *offset = at;
      return n;
    }
    at += line.size() + 1;
  }
  return 0;
}

TEST(LoadLog, RealLogReadsWhole) {
  const pitch::LoadedLog l = pitch::load_log(kRealLog);
  EXPECT_FALSE(l.error);
  EXPECT_EQ(l.log.version, 6);
  EXPECT_EQ(l.log.frames.size(), 629u);
  // 100:400:10 holds 31 cycles; rcssserver wrote no show line at 300 (half time).
  EXPECT_EQ(pitch::select_frames(l.log, pitch::parse_cycles("100:400:10")).size(), 30u);
  // Cycle 339 is a foul stoppage: 31 show lines.
  const auto at339 = pitch::select_frames(l.log, pitch::parse_cycles("339:339"));
  ASSERT_EQ(at339.size(), 31u);
  EXPECT_EQ(l.log.frames[at339.back()].stoppage, 30);
  EXPECT_TRUE(pitch::select_frames(l.log, pitch::parse_cycles("700:800")).empty());
}

// A log cut in the middle of a show line: the lines before it are a log, the error names
// the file and the cut line. Plain and gzip (cut in the compressed stream) alike.
TEST(LoadLog, TruncatedLogKeepsTheFramesBeforeTheBadLine) {
  const TempDir dir("render_log");
  const std::string text = pitch::testing::read_text(kRealLog);
  std::size_t at = 0;
  const int line = line_starting(text, "(show 120 ", &at);
  ASSERT_GT(line, 0);
  const fs::path plain = dir.path / "cut.rcg";
  write_text(plain, text.substr(0, at + 300));
  const pitch::LoadedLog l = pitch::load_log(plain.string());
  ASSERT_TRUE(l.error);
  EXPECT_EQ(l.error->file(), plain.string());
  EXPECT_EQ(l.error->line(), line);
  ASSERT_FALSE(l.log.frames.empty());
  EXPECT_EQ(l.log.frames.back().time, 119);

  // A malformed value in the middle of the log.
  const int bad_line = line_starting(text, "(show 200 ", &at);
  std::string broken = text;
  broken.replace(at, 10, "(show 2x0 ");
  const fs::path bad = dir.path / "bad.rcg";
  write_text(bad, broken);
  const pitch::LoadedLog b = pitch::load_log(bad.string());
  ASSERT_TRUE(b.error);
  EXPECT_EQ(b.error->line(), bad_line);
  EXPECT_EQ(b.log.frames.back().time, 199);

  // A gzip file cut short: zlib gives what it can; the reader says where the data stops.
  const fs::path gz = dir.path / "whole.rcg.gz";
  write_gzip(gz, text);
  std::string bytes;
  {
    std::ifstream in(gz, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    bytes = s.str();
  }
  const fs::path cutgz = dir.path / "cut.rcg.gz";
  write_text(cutgz, bytes.substr(0, bytes.size() / 2));
  const pitch::LoadedLog g = pitch::load_log(cutgz.string());
  ASSERT_TRUE(g.error);
  EXPECT_EQ(g.error->file(), cutgz.string());
  EXPECT_GT(g.error->line(), 100);
  EXPECT_NE(g.error->problem().find("truncated"), std::string::npos) << g.error->what();
  ASSERT_FALSE(g.log.frames.empty());
  EXPECT_LT(g.log.frames.size(), 629u);

  // Nothing readable at all: an error, no log.
  write_text(dir.path / "junk.rcg", "hello\n");
  EXPECT_THROW(pitch::load_log((dir.path / "junk.rcg").string()), sim::RcgError);
  EXPECT_THROW(pitch::load_log((dir.path / "missing.rcg").string()), sim::RcgError);
}

// The trail of a frame is the same whether the frames before it were drawn or skipped.
TEST(LogFrames, TrailIsCarriedAcrossSkippedFrames) {
  const sim::RcgLog log = sim::read_rcg(kRealLog);
  pitch::LogFrames every(log, 10);
  render::Frame f;
  std::size_t i = 0;
  for (; log.frames[i].time < 150; ++i) f = every.frame(i);
  f = every.frame(i);
  pitch::LogFrames jump(log, 10);
  const render::Frame g = jump.frame(i);
  EXPECT_EQ(g.time, 150);
  ASSERT_FALSE(f.ball_trail.empty());
  ASSERT_EQ(f.ball_trail.size(), g.ball_trail.size());
  for (std::size_t k = 0; k < f.ball_trail.size(); ++k) {
    EXPECT_EQ(f.ball_trail[k].x, g.ball_trail[k].x);
    EXPECT_EQ(f.ball_trail[k].y, g.ball_trail[k].y);
  }
  // The newest trail point is the ball one show line earlier.
  EXPECT_EQ(g.ball_trail.back().x, log.frames[i - 1].ball_x);
  EXPECT_EQ(g.ball_trail.back().y, log.frames[i - 1].ball_y);
  // Backwards works too (a fresh run-up).
  const render::Frame h = jump.frame(i);
  EXPECT_EQ(h.ball_trail.size(), g.ball_trail.size());
}

TEST(RenderLog, FramesOfTheRealLog) {
  const TempDir dir("render_log");
  pitch::RenderLogOptions o;
  o.log_path = kRealLog;
  o.cycles = pitch::parse_cycles("100:400:10");
  o.cycles_given = true;
  o.out_dir = (dir.path / "frames").string();
  std::ostringstream messages;
  const pitch::RenderLogReport r = pitch::render_log(o, messages);
  EXPECT_EQ(messages.str(), "");
  EXPECT_FALSE(r.log_error);
  EXPECT_EQ(r.frames_selected, 30);
  const std::vector<std::string> names = files_in(o.out_dir);
  ASSERT_EQ(names.size(), 30u);
  EXPECT_EQ(names.front(), "frame-000100-00.png");
  EXPECT_EQ(names[19], "frame-000290-00.png");
  EXPECT_EQ(names[20], "frame-000310-00.png");
  EXPECT_EQ(names.back(), "frame-000400-00.png");
  ASSERT_EQ(r.frame_files.size(), 30u);
  EXPECT_EQ(r.frame_files.front(), (fs::path(o.out_dir) / "frame-000100-00.png").string());
  for (const std::string& n : {names.front(), names[15], names.back()}) {
    const render::Image img = render::read_png((fs::path(o.out_dir) / n).string());
    EXPECT_EQ(img.width, 1280) << n;
    EXPECT_EQ(img.height, 832) << n;
  }
  EXPECT_GT(r.draw_seconds, 0.0);
  EXPECT_GT(r.write_seconds, 0.0);
}

// The stoppage repeats of a cycle get their index; a smaller size is honoured; a sheet of
// a range without a moment is refused (after the frames are written).
TEST(RenderLog, StoppageFramesSizeAndSheet) {
  const TempDir dir("render_log");
  pitch::RenderLogOptions o;
  o.log_path = kRealLog;
  o.cycles = pitch::parse_cycles("338:340");
  o.cycles_given = true;
  o.size = pitch::parse_size("320x208");
  o.out_dir = (dir.path / "f").string();
  o.sheet_path = (dir.path / "sheet.png").string();
  std::ostringstream messages;
  try {
    pitch::render_log(o, messages);
    FAIL() << "a sheet without moments";
  } catch (const pitch::RenderInputError& e) {
    EXPECT_EQ(std::string(e.what()), "--sheet: cycles 338 to 340 of " + kRealLog +
                                         " hold no kick-off, goal or half end");
  }
  EXPECT_FALSE(fs::exists(o.sheet_path));
  const std::vector<std::string> names = files_in(o.out_dir);
  ASSERT_EQ(names.size(), 33u);
  EXPECT_EQ(names[0], "frame-000338-00.png");
  EXPECT_EQ(names[1], "frame-000339-00.png");
  EXPECT_EQ(names[31], "frame-000339-30.png");
  EXPECT_EQ(names[32], "frame-000340-00.png");
  const render::Image img = render::read_png((fs::path(o.out_dir) / names[5]).string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 208);
}

TEST(RenderLog, SheetOfTheWholeLog) {
  const TempDir dir("render_log");
  pitch::RenderLogOptions o;
  o.log_path = kRealLog;
  o.sheet_path = (dir.path / "sheet.png").string();
  std::ostringstream messages;
  const pitch::RenderLogReport r = pitch::render_log(o, messages);
  EXPECT_EQ(r.sheet_moments, 4);
  EXPECT_TRUE(r.frame_files.empty());
  const render::Image sheet = render::read_png(o.sheet_path);
  EXPECT_EQ(sheet.width, 4 * 480 + 5 * 12);
  EXPECT_EQ(sheet.height, 44 + 312 + 30 + 12 + 12);
}

// A log cut in its middle: the frames before the cut are written and read back whole,
// the report carries the error with its line, nothing after it is drawn.
TEST(RenderLog, TruncatedLogWritesTheFramesBeforeTheError) {
  const TempDir dir("render_log");
  const std::string text = pitch::testing::read_text(kRealLog);
  std::size_t at = 0;
  const int line = line_starting(text, "(show 125 ", &at);
  const fs::path cut = dir.path / "cut.rcg";
  write_text(cut, text.substr(0, at + 500));
  pitch::RenderLogOptions o;
  o.log_path = cut.string();
  o.cycles = pitch::parse_cycles("100:400:10");
  o.cycles_given = true;
  o.size = pitch::parse_size("320x208");
  o.out_dir = (dir.path / "f").string();
  std::ostringstream messages;
  const pitch::RenderLogReport r = pitch::render_log(o, messages);
  ASSERT_TRUE(r.log_error);
  EXPECT_EQ(r.log_error->line(), line);
  EXPECT_EQ(files_in(o.out_dir), (std::vector<std::string>{"frame-000100-00.png", "frame-000110-00.png",
                                                           "frame-000120-00.png"}));
  for (const std::string& f : r.frame_files) EXPECT_EQ(render::read_png(f).width, 320);
  // No temporaries left beside them.
  EXPECT_EQ(files_in(o.out_dir).size(), 3u);
}

TEST(RenderLog, BadRangeAndDirectory) {
  const TempDir dir("render_log");
  pitch::RenderLogOptions o;
  o.log_path = kRealLog;
  o.cycles = pitch::parse_cycles("700:800");
  o.out_dir = (dir.path / "f").string();
  std::ostringstream messages;
  try {
    pitch::render_log(o, messages);
    FAIL();
  } catch (const pitch::RenderInputError& e) {
    EXPECT_EQ(std::string(e.what()), "--cycles 700:800:1 selects no frame of " + kRealLog +
                                         " (it holds cycles 1 to 600)");
  }
  write_text(dir.path / "file", "x");
  o.cycles = pitch::parse_cycles("100:100");
  o.out_dir = (dir.path / "file").string();
  EXPECT_THROW(pitch::render_log(o, messages), pitch::RenderInputError);
}

// A log written by pitch's own match runner renders the same way.
TEST(RenderLog, PitchLog) {
  const TempDir dir("render_log");
  pitch::MatchConfig c;
  c.seed = 13;
  c.log_path = (dir.path / "m.rcg").string();
  c.overrides = {"server::half_time=10", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  const pitch::MatchResult result = pitch::run_match(c);
  ASSERT_EQ(result.cycles, 200);
  pitch::RenderLogOptions o;
  o.log_path = c.log_path;
  o.cycles = pitch::parse_cycles("0:200:50");
  o.cycles_given = true;
  o.size = pitch::parse_size("640x416");
  o.out_dir = (dir.path / "f").string();
  o.sheet_path = (dir.path / "sheet.png").string();
  std::ostringstream messages;
  const pitch::RenderLogReport r = pitch::render_log(o, messages);
  EXPECT_FALSE(r.log_error);
  // Seed 13 scores in cycle 99: the goal's kick-off is logged at 100, the half-time cycle
  // (for which rcssserver and pitch otherwise write no show line).
  EXPECT_EQ(result.score[0] + result.score[1], 1);
  EXPECT_EQ(files_in(o.out_dir), (std::vector<std::string>{"frame-000050-00.png", "frame-000100-00.png",
                                                           "frame-000150-00.png", "frame-000200-00.png"}));
  EXPECT_EQ(render::read_png(r.frame_files[2]).height, 416);
  // Two kick-offs and two half ends, plus one kick-off per goal.
  EXPECT_EQ(r.sheet_moments, 4 + 2 * (result.score[0] + result.score[1]));
  EXPECT_EQ(render::read_png(o.sheet_path).width, 4 * 480 + 5 * 12);
}

// A version 5 log, gzip-compressed, as pitch writes it with server::game_log_version=5.
TEST(RenderLog, PitchLogVersion5Gzip) {
  const TempDir dir("render_log");
  pitch::MatchConfig c;
  c.seed = 6;
  c.log_path = (dir.path / "m5.rcg.gz").string();
  c.overrides = {"server::half_time=3", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false",
                 "server::game_log_version=5"};
  pitch::run_match(c);
  const pitch::LoadedLog l = pitch::load_log(c.log_path);
  EXPECT_EQ(l.log.version, 5);
  EXPECT_FALSE(l.error);
  pitch::RenderLogOptions o;
  o.log_path = c.log_path;
  o.cycles = pitch::parse_cycles("10:50:10");
  o.size = pitch::parse_size("256x166");
  o.out_dir = (dir.path / "f").string();
  std::ostringstream messages;
  const pitch::RenderLogReport r = pitch::render_log(o, messages);
  // 30 is the half-time cycle: no show line.
  EXPECT_EQ(files_in(o.out_dir), (std::vector<std::string>{"frame-000010-00.png", "frame-000020-00.png",
                                                           "frame-000040-00.png", "frame-000050-00.png"}));
  EXPECT_EQ(render::read_png(r.frame_files[0]).width, 256);
}

}  // namespace
