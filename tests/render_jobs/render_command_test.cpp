// `pitch render` and `pitch match --frames` through the binary: frames, sheet, the exit
// code and message of every kind of bad input, --mp4 without (and, where installed, with)
// ffmpeg.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "render/image.hpp"
#include "tests/support/test_files.hpp"
#include "tools/render_jobs/render_video.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

const std::string kRealLog = std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz";

// build/tests/test_tools → build/tools/pitch.
std::string pitch_binary() {
  return (fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch").string();
}

struct PitchRun {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

PitchRun run(const std::string& args, const std::string& env = "") {
  PitchRun r;
  FILE* pipe = popen((env + " '" + pitch_binary() + "' " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::size_t count_files(const fs::path& dir) {
  if (!fs::is_directory(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(pitch_binary())) << pitch_binary() << ": build pitch_bin"; }
};

TEST_F(RenderCommand, FramesAndSheet) {
  const TempDir dir("render_command");
  const fs::path out = dir.path / "frames";
  const fs::path sheet = dir.path / "sheet.png";
  const PitchRun r = run("render '" + kRealLog + "' --cycles 1:301:100 --out '" + out.string() + "' --size 640x416 --sheet '" +
                    sheet.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("rendered 4 frames of 640x416 to " + out.string()), std::string::npos) << r.output;
  // Cycles 1 to 301: the first kick-off, the end of the first half, the second kick-off.
  EXPECT_NE(r.output.find("sheet " + sheet.string() + ": 3 moments"), std::string::npos) << r.output;
  const render::Image s = render::read_png(sheet.string());
  EXPECT_EQ(s.width, 3 * 480 + 4 * 12);
  EXPECT_EQ(s.height, 44 + 312 + 30 + 12 + 12);
  for (const char* n : {"frame-000001-00.png", "frame-000101-00.png", "frame-000201-00.png", "frame-000301-00.png"}) {
    const render::Image img = render::read_png((out / n).string());
    EXPECT_EQ(img.width, 640) << n;
    EXPECT_EQ(img.height, 416) << n;
  }
  EXPECT_EQ(count_files(out), 4u);
}

TEST_F(RenderCommand, BadArgumentsExitWithTwo) {
  const TempDir dir("render_command");
  const std::string out = " --out '" + (dir.path / "f").string() + "'";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--cycles 400:100" + out, "pitch render: --cycles '400:100': the first cycle 400 is after the last cycle 100"},
      {"--cycles 1:x" + out, "pitch render: --cycles '1:x': the last cycle 'x' is not a non-negative whole number"},
      {"--cycles 10" + out, "pitch render: --cycles '10': expected A:B or A:B:STEP"},
      {"--cycles 1:5:0" + out, "pitch render: --cycles '1:5:0': the step must be at least 1"},
      {"--size 1280" + out, "pitch render: --size '1280': expected WIDTHxHEIGHT in pixels, e.g. 1280x832"},
      {"--size 20x20" + out, "pitch render: --size '20x20': the width 20 is outside 64..8192 pixels"},
      {"--size 640x9000" + out, "pitch render: --size '640x9000': the height 9000 is outside 64..8192 pixels"},
      {"--fps 0 --mp4 x.mp4", "pitch render: --fps 0: expected 1..240 frames per second"},
      {"--cycles 900:950" + out, "pitch render: --cycles 900:950:1 selects no frame of " + kRealLog +
                                      " (it holds cycles 1 to 600)"},
      {"", "pitch render: nothing to write: give --out DIR, --sheet FILE.png and/or --mp4 FILE.mp4"},
  };
  for (const Case& c : cases) {
    const PitchRun r = run("render '" + kRealLog + "' " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_EQ(count_files(dir.path / "f"), 0u);
  const PitchRun missing = run("render '" + (dir.path / "none.rcg").string() + "' --out '" + (dir.path / "f").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find((dir.path / "none.rcg").string() + ":0: cannot open"), std::string::npos)
      << missing.output;
  EXPECT_EQ(run("render").exit_code, 2);  // the log is required
}

// A truncated log: the message names the file and line, the exit code is 2, and the
// frames before the cut are on disk and whole.
TEST_F(RenderCommand, TruncatedLogExitsWithTheLineAndKeepsEarlierFrames) {
  const TempDir dir("render_command");
  const std::string text = pitch::testing::read_text(kRealLog);
  const std::size_t at = text.find("\n(show 131 ");
  ASSERT_NE(at, std::string::npos);
  int line = 2;  // the line after the newline at `at`
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  const fs::path cut = dir.path / "cut.rcg";
  std::ofstream(cut, std::ios::binary) << text.substr(0, at + 200);
  const fs::path out = dir.path / "f";
  const PitchRun r = run("render '" + cut.string() + "' --cycles 100:400:10 --size 320x208 --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pitch render: " + cut.string() + ":" + std::to_string(line) + ": "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(4 frames before it were written)"), std::string::npos) << r.output;
  ASSERT_EQ(count_files(out), 4u);
  for (const char* n : {"frame-000100-00.png", "frame-000110-00.png", "frame-000120-00.png", "frame-000130-00.png"})
    EXPECT_EQ(render::read_png((out / n).string()).width, 320) << n;
}

// Without ffmpeg on PATH: the message, exit 2, and the frames still written.
TEST_F(RenderCommand, Mp4WithoutFfmpeg) {
  const TempDir dir("render_command");
  const fs::path bin = dir.path / "bin";  // a PATH with no ffmpeg in it
  fs::create_directories(bin);
  const fs::path out = dir.path / "f";
  const PitchRun r = run("render '" + kRealLog + "' --cycles 100:120:10 --size 320x208 --out '" + out.string() + "' --mp4 '" +
                        (dir.path / "v.mp4").string() + "'",
                    "PATH='" + bin.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pitch render: ffmpeg not found on PATH; install the Debian package ffmpeg"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count_files(out), 3u);
  EXPECT_FALSE(fs::exists(dir.path / "v.mp4"));
}

TEST(RenderVideo, FindOnPath) {
  const TempDir dir("render_command");
  const fs::path a = dir.path / "a", b = dir.path / "b";
  fs::create_directories(a);
  fs::create_directories(b);
  std::ofstream(b / "tool") << "#!/bin/sh\n";
  fs::permissions(b / "tool", fs::perms::owner_all);
  std::ofstream(a / "tool") << "not executable";
  EXPECT_EQ(pitch::find_on_path("tool", a.string() + ":" + b.string()), (b / "tool").string());
  EXPECT_EQ(pitch::find_on_path("tool", a.string()), std::nullopt);
  EXPECT_EQ(pitch::find_on_path("tool", ""), std::nullopt);
  EXPECT_EQ(pitch::ffmpeg_command("/usr/bin/ffmpeg", 1280, 832, 10, "it's.mp4"),
            "'/usr/bin/ffmpeg' -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s 1280x832 -r 10 -i - "
            "-pix_fmt yuv420p 'it'\\''s.mp4'");
}

// With ffmpeg installed: a tiny video that is not empty.
TEST_F(RenderCommand, Mp4WithFfmpeg) {
  const char* path = std::getenv("PATH");
  if (!pitch::find_on_path("ffmpeg", path ? path : "")) GTEST_SKIP() << "ffmpeg is not installed";
  const TempDir dir("render_command");
  const fs::path video = dir.path / "v.mp4";
  const PitchRun r = run("render '" + kRealLog + "' --cycles 100:130 --size 320x208 --fps 10 --mp4 '" + video.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("video " + video.string() + ": 31 frames at 10 fps"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(video));
  EXPECT_GT(fs::file_size(video), 1000u);
  // An odd size cannot be yuv420p: refused with exit 2.
  const PitchRun odd = run("render '" + kRealLog + "' --cycles 100:101 --size 321x208 --mp4 '" + video.string() + "'");
  EXPECT_EQ(odd.exit_code, 2) << odd.output;
  EXPECT_NE(odd.output.find("must be even"), std::string::npos) << odd.output;
}

TEST_F(RenderCommand, MatchWritesLiveFrames) {
  const TempDir dir("render_command");
  const fs::path out = dir.path / "live";
  const std::string match = "match --seed 2 --log '" + (dir.path / "m.rcg").string() +
                            "' server::half_time=5 --server::nr_extra_halfs=0 --server::penalty_shoot_outs=false";
  const PitchRun r = run(match + " --frames '" + out.string() + "' --every 40 --snapshot 55,99 --frame-size 320x208");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames: 5 PNG files in " + out.string()), std::string::npos) << r.output;
  for (const char* n : {"frame-000000-00.png", "frame-000040-00.png", "frame-000055-00.png", "frame-000080-00.png", "frame-000099-00.png"})
    EXPECT_EQ(render::read_png((out / n).string()).height, 208) << n;

  const PitchRun missed = run(match + " --frames '" + out.string() + "' --snapshot 50,500,600");
  EXPECT_EQ(missed.exit_code, 2) << missed.output;
  EXPECT_NE(missed.output.find("pitch match: --snapshot 500,600: the match ended at cycle 100 without reaching them"),
            std::string::npos)
      << missed.output;
  const PitchRun no_dir = run(match + " --every 10");
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_NE(no_dir.output.find("pitch match: --every and --snapshot need --frames DIR"), std::string::npos)
      << no_dir.output;
  const PitchRun bad_list = run(match + " --frames '" + out.string() + "' --snapshot 10,x");
  EXPECT_EQ(bad_list.exit_code, 2);
  EXPECT_NE(bad_list.output.find("pitch match: --snapshot '10,x': 'x' is not a cycle"), std::string::npos)
      << bad_list.output;
  const PitchRun bad_size = run(match + " --frames '" + out.string() + "' --frame-size 10x10");
  EXPECT_EQ(bad_size.exit_code, 2);
  EXPECT_NE(bad_size.output.find("pitch match: --frame-size '10x10': the width 10 is outside"), std::string::npos)
      << bad_size.output;
}

// --overlay plan draws the maxq team's decisions: the same match's frames with the overlay
// differ from those without it (and only for a planning team), and bad overlay options are
// named with exit 2.
TEST_F(RenderCommand, MatchDrawsThePlanOverlay) {
  const TempDir dir("render_overlay");
  const std::string match = "match --left maxq --seed 2 --log '" + (dir.path / "m.rcg").string() +
                            "' server::half_time=5 --server::nr_extra_halfs=0 --server::penalty_shoot_outs=false";
  const fs::path plain = dir.path / "plain", drawn = dir.path / "drawn";
  ASSERT_EQ(run(match + " --frames '" + plain.string() + "' --every 10 --frame-size 320x208").exit_code, 0);
  const PitchRun r = run(match + " --frames '" + drawn.string() + "' --every 10 --frame-size 320x208 --overlay plan");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int differ = 0;
  for (const auto& e : fs::directory_iterator(plain)) {
    const render::Image a = render::read_png(e.path().string());
    const render::Image b = render::read_png((drawn / e.path().filename()).string());
    differ += a.rgba != b.rgba;
  }
  EXPECT_GT(differ, 0);
  // A player's own plan (right:9 of the rules team plans nothing: the frames stay plain).
  const fs::path rules = dir.path / "rules";
  ASSERT_EQ(run(match + " --frames '" + rules.string() + "' --every 10 --frame-size 320x208 --overlay plan "
                        "--overlay-player right:9").exit_code,
            0);
  for (const auto& e : fs::directory_iterator(plain))
    EXPECT_EQ(render::read_png(e.path().string()).rgba, render::read_png((rules / e.path().filename()).string()).rgba)
        << e.path().filename();

  const PitchRun no_frames = run(match + " --overlay plan");
  EXPECT_EQ(no_frames.exit_code, 2);
  EXPECT_NE(no_frames.output.find("--overlay needs --frames DIR"), std::string::npos) << no_frames.output;
  const PitchRun unknown = run(match + " --frames '" + drawn.string() + "' --overlay heat");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--overlay 'heat': the overlays are: plan"), std::string::npos) << unknown.output;
  const PitchRun bad_player = run(match + " --frames '" + drawn.string() + "' --overlay plan --overlay-player centre:3");
  EXPECT_EQ(bad_player.exit_code, 2);
  EXPECT_NE(bad_player.output.find("--overlay-player 'centre:3': expected left:N or right:N"), std::string::npos)
      << bad_player.output;
  EXPECT_EQ(run(match + " --frames '" + drawn.string() + "' --overlay plan --overlay-player left:12").exit_code, 2);
}

}  // namespace
