// Frames of a live match: the observer draws the cycles --every and --snapshot ask for,
// the first time the match reaches them, with the ball trail carried across steps.
#include "tools/render_jobs/match_frames.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/image.hpp"
#include "tests/support/test_files.hpp"
#include "tools/match/match.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

pitch::MatchConfig short_match() {
  pitch::MatchConfig c;
  c.seed = 4;
  c.write_log = false;
  c.overrides = {"server::half_time=10", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  return c;
}

std::vector<std::string> names(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) out.push_back(fs::path(p).filename().string());
  return out;
}

TEST(MatchFrames, EveryAndSnapshots) {
  const TempDir dir("match_frames");
  pitch::LiveFrameOptions o;
  o.dir = (dir.path / "live").string();  // made when missing
  o.every = 60;
  o.snapshots = {77, 100, 5000};
  o.size = {320, 208};
  pitch::LiveFrameWriter writer(o);
  std::vector<int> times_with_stoppage;
  const pitch::MatchResult r = pitch::run_match(short_match(), [&](const sim::Simulator& s) {
    writer.observe(s);
    if (s.world().stoppage > 0) times_with_stoppage.push_back(s.world().time);
  });
  ASSERT_EQ(r.cycles, 200);
  // Cycle 0 is the step before the kick-off (players in place); 100 is the half-time
  // cycle, reached and drawn although no show line is logged there.
  EXPECT_EQ(names(writer.written()),
            (std::vector<std::string>{"frame-000000-00.png", "frame-000060-00.png", "frame-000077-00.png", "frame-000100-00.png",
                                      "frame-000120-00.png", "frame-000180-00.png"}));
  EXPECT_EQ(writer.missed_snapshots(), (std::vector<int>{5000}));
  for (const std::string& f : writer.written()) {
    const render::Image img = render::read_png(f);
    EXPECT_EQ(img.width, 320) << f;
    EXPECT_EQ(img.height, 208) << f;
  }
  std::vector<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(o.dir)) on_disk.push_back(e.path().filename().string());
  EXPECT_EQ(on_disk.size(), writer.written().size());
}

// A frame is the world of the first step that reaches its cycle: the same picture as the
// renderer draws of that world, trail included.
TEST(MatchFrames, FrameIsTheFirstStepOfItsCycle) {
  const TempDir dir("match_frames");
  pitch::LiveFrameOptions o;
  o.dir = dir.path.string();
  o.snapshots = {150};
  o.size = {256, 166};
  pitch::LiveFrameWriter writer(o);
  render::MatchRenderOptions ro;
  ro.canvas.width = 256;
  ro.canvas.height = 166;
  render::MatchRenderer renderer(ro);
  render::BallTrail trail(static_cast<std::size_t>(ro.ball_trail));
  render::Image expected;
  int first_steps_at_150 = 0;
  pitch::run_match(short_match(), [&](const sim::Simulator& s) {
    writer.observe(s);
    render::Frame f = render::make_frame(s.world(), s.params(), s.types());
    trail.apply(f);
    if (s.world().time == 150 && first_steps_at_150++ == 0) {
      EXPECT_FALSE(f.ball_trail.empty());
      expected = renderer.draw(f);
    }
  });
  ASSERT_EQ(writer.written().size(), 1u);
  EXPECT_TRUE(writer.missed_snapshots().empty());
  const render::Image got = render::read_png(writer.written()[0]);
  ASSERT_EQ(got.width, expected.width);
  ASSERT_EQ(got.height, expected.height);
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < got.rgba.size(); ++i)
    if (got.rgba[i] != expected.rgba[i] && differ++ == 0) first = i;
  EXPECT_EQ(differ, 0u) << "first at pixel " << first / 4 % 256 << "," << first / 4 / 256;
}

TEST(MatchFrames, DirectoryThatCannotBeMade) {
  const TempDir dir("match_frames");
  { std::ofstream(dir.path / "file") << "x"; }
  pitch::LiveFrameOptions o;
  o.dir = (dir.path / "file").string();
  o.every = 10;
  try {
    pitch::LiveFrameWriter w(o);
    FAIL();
  } catch (const pitch::RenderInputError& e) {
    EXPECT_NE(std::string(e.what()).find("--frames " + o.dir + ": cannot create the directory"), std::string::npos)
        << e.what();
  }
}

}  // namespace
