// The contact sheet: which moments a log gives (the real rcssserver log, a pitch log's
// shape, synthetic logs with goals and a cut-off end), their labels, and the sheet image.
#include "tools/render_jobs/render_sheet.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "render/match_renderer.hpp"
#include "tools/render_jobs/render_frames.hpp"

namespace {

using pitch::Moment;
using pitch::MomentKind;
using sim::PlayMode;
using sim::Side;

const std::string kRealLog = std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz";

const sim::RcgLog& real_log() {
  static const sim::RcgLog log = sim::read_rcg(kRealLog);
  return log;
}

// A frame of a synthetic log.
sim::RcgFrame frame(int time, int stoppage, PlayMode mode, int left = 0, int right = 0) {
  sim::RcgFrame f;
  f.time = time;
  f.stoppage = stoppage;
  f.mode = mode;
  f.team_names = {"Ants", "Bees"};
  f.score = {left, right};
  return f;
}

std::vector<int> boundaries_of(const sim::RcgLog& log) {
  return pitch::half_boundaries(sim::params_from_log(log).server);
}

TEST(SheetMoments, HalfBoundaries) {
  EXPECT_EQ(pitch::half_boundaries(sim::Params{}.server), (std::vector<int>{3000, 6000, 7000, 8000}));
  // The 600-cycle log was played with half_time 30 s and no extra halves.
  EXPECT_EQ(boundaries_of(real_log()), (std::vector<int>{300, 600}));
  sim::Params p;
  p.server.half_time = -1;
  EXPECT_TRUE(pitch::half_boundaries(p.server).empty());
  p.server.half_time = 10;
  p.server.nr_extra_halfs = 0;
  EXPECT_EQ(pitch::half_boundaries(p.server), (std::vector<int>{100, 200}));
}

TEST(SheetMoments, RealLogKickOffsAndHalfEnds) {
  const sim::RcgLog& log = real_log();
  const std::vector<Moment> m = pitch::sheet_moments(log.frames, boundaries_of(log));
  ASSERT_EQ(m.size(), 4u);
  // The log starts at the kick-off of cycle 1; the first half's last show line is 299
  // (rcssserver writes no show line at 300), the second half kicks off at 301, and
  // time_over comes at 600.
  EXPECT_EQ(m[0].kind, MomentKind::KickOff);
  EXPECT_EQ(m[0].side, Side::Left);
  EXPECT_EQ(log.frames[m[0].frame].time, 1);
  EXPECT_EQ(m[1].kind, MomentKind::HalfEnd);
  EXPECT_EQ(m[1].half, 1);
  EXPECT_EQ(log.frames[m[1].frame].time, 299);
  EXPECT_EQ(m[2].kind, MomentKind::KickOff);
  EXPECT_EQ(m[2].side, Side::Right);
  EXPECT_EQ(m[2].half, 2);
  EXPECT_EQ(log.frames[m[2].frame].time, 301);
  EXPECT_EQ(m[3].kind, MomentKind::HalfEnd);
  EXPECT_EQ(m[3].half, 2);
  EXPECT_EQ(log.frames[m[3].frame].time, 599);
  EXPECT_EQ(log.frames[m[3].frame + 1].mode, PlayMode::TimeOver);
  EXPECT_EQ(pitch::moment_label(m[0], log.frames[m[0].frame]), "cycle 1 \u00b7 kick-off HELIOS_L \u00b7 0-0");
  EXPECT_EQ(pitch::moment_label(m[1], log.frames[m[1].frame]), "cycle 299 \u00b7 end of half 1 \u00b7 0-0");
  EXPECT_EQ(pitch::moment_label(m[2], log.frames[m[2].frame]), "cycle 301 \u00b7 kick-off HELIOS_R \u00b7 0-0");
}

// Before kick-off, kick-off, a goal with its stoppage (time stands still until the
// kick-off), the half end, the second half, time over.
TEST(SheetMoments, GoalsKickOffsAndHalvesOfASyntheticLog) {
  const std::vector<sim::RcgFrame> f = {
      frame(0, 0, PlayMode::BeforeKickOff),      // 0
      frame(0, 1, PlayMode::KickOff_Left),       // 1
      frame(1, 0, PlayMode::KickOff_Left),       // 2
      frame(2, 0, PlayMode::PlayOn),             // 3
      frame(3, 0, PlayMode::AfterGoal_Left, 1),  // 4
      frame(3, 1, PlayMode::AfterGoal_Left, 1),  // 5
      frame(3, 2, PlayMode::KickOff_Right, 1),   // 6
      frame(4, 0, PlayMode::PlayOn, 1),          // 7
      frame(5, 0, PlayMode::FreeKick_Right, 1),  // 8
      frame(6, 0, PlayMode::PlayOn, 1),          // 9: the first half's last frame
      frame(7, 0, PlayMode::BeforeKickOff, 1),   // 10
      frame(7, 1, PlayMode::KickOff_Right, 1),   // 11
      frame(8, 0, PlayMode::PlayOn, 1),          // 12
      frame(9, 0, PlayMode::AfterGoal_Right, 1, 1),  // 13
      frame(9, 1, PlayMode::KickOff_Left, 1, 1),     // 14
      frame(10, 0, PlayMode::PlayOn, 1, 1),          // 15: the second half's last frame
      frame(11, 0, PlayMode::TimeOver, 1, 1),        // 16
  };
  const std::vector<Moment> m = pitch::sheet_moments(f, {6, 10});
  EXPECT_EQ(pitch::sheet_moments(f, {}), m);  // the breaks alone say it here
  const std::vector<Moment> expected = {
      {1, MomentKind::KickOff, Side::Left, 1},  {4, MomentKind::Goal, Side::Left, 1},
      {6, MomentKind::KickOff, Side::Right, 1}, {9, MomentKind::HalfEnd, Side::Neutral, 1},
      {11, MomentKind::KickOff, Side::Right, 2}, {13, MomentKind::Goal, Side::Right, 2},
      {14, MomentKind::KickOff, Side::Left, 2}, {15, MomentKind::HalfEnd, Side::Neutral, 2},
  };
  EXPECT_EQ(m, expected);
  EXPECT_EQ(pitch::moment_label(m[1], f[4]), "cycle 3 \u00b7 goal Ants \u00b7 1-0");
  EXPECT_EQ(pitch::moment_label(m[2], f[6]), "cycle 3 (stoppage 2) \u00b7 kick-off Bees \u00b7 1-0");
  EXPECT_EQ(pitch::moment_label(m[5], f[13]), "cycle 9 \u00b7 goal Bees \u00b7 1-1");
  EXPECT_EQ(pitch::moment_label(m[7], f[15]), "cycle 10 \u00b7 end of half 2 \u00b7 1-1");
}

// A pitch log goes straight from play_on to the next half's kick-off (no before_kick_off
// show line); a log cut short ends with a "log ends" moment.
TEST(SheetMoments, HalfEndIntoKickOffAndACutLog) {
  const std::vector<sim::RcgFrame> f = {
      frame(1, 0, PlayMode::KickOff_Left), frame(2, 0, PlayMode::PlayOn), frame(3, 0, PlayMode::PlayOn),
      frame(4, 0, PlayMode::KickOff_Right), frame(5, 0, PlayMode::PlayOn), frame(6, 0, PlayMode::KickIn_Left)};
  const std::vector<Moment> expected = {{0, MomentKind::KickOff, Side::Left, 1},
                                        {2, MomentKind::HalfEnd, Side::Neutral, 1},
                                        {3, MomentKind::KickOff, Side::Right, 2},
                                        {5, MomentKind::LogEnd, Side::Neutral, 2}};
  EXPECT_EQ(pitch::sheet_moments(f, {3, 6}), expected);
  EXPECT_EQ(pitch::moment_label(expected[3], f[5]), "cycle 6 \u00b7 log ends \u00b7 0-0");
  EXPECT_TRUE(pitch::sheet_moments({}, {3000}).empty());
  // A goal in the last cycle of the half (pitch log, seed 5): its kick-off is the half's
  // last frame, the other side kicks off the second half.
  const std::vector<sim::RcgFrame> late = {
      frame(98, 0, PlayMode::PlayOn),           frame(99, 0, PlayMode::AfterGoal_Right, 0, 1),
      frame(99, 1, PlayMode::AfterGoal_Right, 0, 1), frame(100, 0, PlayMode::KickOff_Left, 0, 1),
      frame(101, 0, PlayMode::KickOff_Right, 0, 1),  frame(102, 0, PlayMode::PlayOn, 0, 1)};
  const std::vector<Moment> late_expected = {{1, MomentKind::Goal, Side::Right, 1},
                                             {3, MomentKind::KickOff, Side::Left, 1},
                                             {3, MomentKind::HalfEnd, Side::Neutral, 1},
                                             {4, MomentKind::KickOff, Side::Right, 2},
                                             {5, MomentKind::LogEnd, Side::Neutral, 2}};
  EXPECT_EQ(pitch::sheet_moments(late, {100, 200}), late_expected);
  // The real full match: a goal at 2975, its kick-off waits from 2976 to 3032, across the
  // half time (no show line at 3000): the half still ends at 2999 and the second half's
  // kick-off is a moment though the mode never changed.
  const std::vector<sim::RcgFrame> across = {
      frame(2975, 0, PlayMode::AfterGoal_Left, 2), frame(2976, 0, PlayMode::KickOff_Right, 2),
      frame(2999, 0, PlayMode::KickOff_Right, 2),  frame(3001, 0, PlayMode::KickOff_Right, 2),
      frame(3032, 0, PlayMode::PlayOn, 2)};
  const std::vector<Moment> across_expected = {{0, MomentKind::Goal, Side::Left, 1},
                                               {1, MomentKind::KickOff, Side::Right, 1},
                                               {2, MomentKind::HalfEnd, Side::Neutral, 1},
                                               {3, MomentKind::KickOff, Side::Right, 2},
                                               {4, MomentKind::LogEnd, Side::Neutral, 2}};
  EXPECT_EQ(pitch::sheet_moments(across, {3000, 6000}), across_expected);
  // Unnamed teams are called by their side; a shoot-out adds its score.
  sim::RcgFrame g = frame(9, 0, PlayMode::AfterGoal_Right, 0, 2);
  g.team_names = {"", ""};
  g.has_penalties = true;
  g.pen_score = {3, 4};
  EXPECT_EQ(pitch::moment_label({0, MomentKind::Goal, Side::Right, 5}, g), "cycle 9 \u00b7 goal right \u00b7 0-2 (pen 3-4)");
}

// The real full match (5-2): 7 goals, 9 kick-offs, 2 half ends, in play order.
TEST(SheetMoments, RealFullMatch) {
  const sim::RcgLog log = sim::read_rcg(std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-full.rcg.gz");
  const std::vector<Moment> m = pitch::sheet_moments(log.frames, boundaries_of(log));
  std::string got;
  for (const Moment& x : m) got += pitch::moment_label(x, log.frames[x.frame]) + "\n";
  EXPECT_EQ(got,
            "cycle 1 \u00b7 kick-off HELIOS_L \u00b7 0-0\n"
            "cycle 2252 \u00b7 goal HELIOS_L \u00b7 1-0\n"
            "cycle 2253 \u00b7 kick-off HELIOS_R \u00b7 1-0\n"
            "cycle 2975 \u00b7 goal HELIOS_L \u00b7 2-0\n"
            "cycle 2976 \u00b7 kick-off HELIOS_R \u00b7 2-0\n"
            "cycle 2999 \u00b7 end of half 1 \u00b7 2-0\n"
            "cycle 3001 \u00b7 kick-off HELIOS_R \u00b7 2-0\n"
            "cycle 3143 \u00b7 goal HELIOS_R \u00b7 2-1\n"
            "cycle 3144 \u00b7 kick-off HELIOS_L \u00b7 2-1\n"
            "cycle 3500 \u00b7 goal HELIOS_L \u00b7 3-1\n"
            "cycle 3501 \u00b7 kick-off HELIOS_R \u00b7 3-1\n"
            "cycle 4549 \u00b7 goal HELIOS_L \u00b7 4-1\n"
            "cycle 4550 \u00b7 kick-off HELIOS_R \u00b7 4-1\n"
            "cycle 4810 \u00b7 goal HELIOS_L \u00b7 5-1\n"
            "cycle 4811 \u00b7 kick-off HELIOS_R \u00b7 5-1\n"
            "cycle 5306 \u00b7 goal HELIOS_R \u00b7 5-2\n"
            "cycle 5307 \u00b7 kick-off HELIOS_L \u00b7 5-2\n"
            "cycle 5999 \u00b7 end of half 2 \u00b7 5-2\n");
}

// The sheet: one row of four cells for the real log; each cell holds exactly the picture
// the match renderer draws of that moment, on the sheet's background.
TEST(ContactSheet, CellsHoldTheMomentsPictures) {
  const sim::RcgLog& log = real_log();
  const std::vector<Moment> m = pitch::sheet_moments(log.frames, boundaries_of(log));
  pitch::SheetOptions so;
  so.thumbnail = {240, 156};
  so.columns = 3;
  so.title = "HELIOS_L 0 - 0 HELIOS_R";
  const render::Image sheet = pitch::contact_sheet(log, m, so);
  // 3 columns, 2 rows: 12-pixel margins, a 44-pixel title band, 30-pixel label bands.
  ASSERT_EQ(sheet.width, 3 * 240 + 4 * 12);
  ASSERT_EQ(sheet.height, 44 + 2 * (156 + 30 + 12) + 12);
  const std::uint8_t* corner = sheet.at(2, sheet.height - 2);
  EXPECT_EQ(corner[0], 27);
  EXPECT_EQ(corner[1], 31);
  EXPECT_EQ(corner[2], 36);

  render::MatchRenderOptions ro;
  ro.canvas.width = 240;
  ro.canvas.height = 156;
  render::MatchRenderer renderer(ro);
  pitch::LogFrames frames(log, 10);
  for (std::size_t k = 0; k < m.size(); ++k) {
    const render::Image thumb = renderer.draw(frames.frame(m[k].frame));
    const int x0 = 12 + static_cast<int>(k % 3) * (240 + 12);
    const int y0 = 44 + static_cast<int>(k / 3) * (156 + 30 + 12);
    for (int y = 0; y < 156; ++y)
      ASSERT_EQ(std::memcmp(sheet.at(x0, y0 + y), thumb.at(0, y), 240 * 4), 0) << "moment " << k << " row " << y;
  }
  // Labels are drawn in the band under each picture: some pixel there is not background.
  bool ink = false;
  for (int x = 12; x < 12 + 240 && !ink; ++x)
    for (int y = 44 + 156; y < 44 + 156 + 30 && !ink; ++y) ink = sheet.at(x, y)[0] > 100;
  EXPECT_TRUE(ink);
  EXPECT_THROW(pitch::contact_sheet(log, {}, so), pitch::RenderInputError);
}

}  // namespace

namespace {

// A label longer than its cell is drawn smaller: no ink beyond the cell's right edge.
TEST(ContactSheet, LongLabelsStayInTheirCell) {
  sim::RcgLog log = real_log();
  for (sim::RcgFrame& f : log.frames) {
    f.team_names = {"A_TEAM_WITH_A_VERY_LONG_NAME_INDEED", "ANOTHER_TEAM_WITH_A_LONG_NAME"};
    f.has_penalties = true;
  }
  const std::vector<Moment> m = {{0, MomentKind::KickOff, Side::Left, 1}};
  pitch::SheetOptions so;
  so.thumbnail = {160, 104};
  const render::Image sheet = pitch::contact_sheet(log, m, so);
  ASSERT_EQ(sheet.width, 160 + 2 * 12);
  const int band_top = 44 + 104, band_bottom = 44 + 104 + 30;
  int ink_inside = 0;
  for (int y = band_top; y < band_bottom; ++y) {
    for (int x = 12 + 160 + 1; x < sheet.width; ++x) {
      const std::uint8_t* p = sheet.at(x, y);
      EXPECT_TRUE(p[0] == 27 && p[1] == 31 && p[2] == 36) << "ink at " << x << "," << y;
      if (!(p[0] == 27 && p[1] == 31 && p[2] == 36)) return;
    }
    for (int x = 12; x < 12 + 160; ++x) ink_inside += sheet.at(x, y)[0] > 100;
  }
  EXPECT_GT(ink_inside, 0);
}

}  // namespace
