// The batch report picture: size, the histogram bars where the counts put them, the
// interval drawn over the right span of the rate scale, and a PNG through the binary.
#include "tools/batch/batch_report.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "render/image.hpp"
#include "tests/support/test_files.hpp"

namespace {

namespace fs = std::filesystem;

pitch::BatchSummary example_summary() {
  pitch::RunInfo run;
  run.matches = 10;
  std::vector<pitch::MatchRow> rows;
  // A: +1 four times, 0 twice, −2 once (A left in even indices), 7 matches.
  const int diffs[] = {1, 1, 1, 1, 0, 0, -2};
  for (int i = 0; i < 7; ++i) {
    pitch::MatchRow r;
    r.index = i;
    r.a_left = i % 2 == 0;
    const int a = diffs[i] > 0 ? diffs[i] : 0, b = diffs[i] < 0 ? -diffs[i] : 0;
    r.score = r.a_left ? std::array<int, 2>{a, b} : std::array<int, 2>{b, a};
    rows.push_back(r);
  }
  return pitch::summarize(run, rows);
}

bool is_bar_blue(const render::Image& img, double x, double y) {
  const std::uint8_t* p = img.at(static_cast<int>(x), static_cast<int>(y));
  return p[2] > 140 && p[0] < 90;
}

bool is_interval_red(const render::Image& img, double x, double y) {
  const std::uint8_t* p = img.at(static_cast<int>(x), static_cast<int>(y));
  return p[0] > 170 && p[1] < 80 && p[2] < 80;
}

TEST(BatchReport, DrawsTheHistogramAndTheIntervals) {
  const pitch::BatchSummary s = example_summary();
  ASSERT_EQ(s.goal_diff_histogram.at(1), 4);
  const pitch::ReportOptions o;
  const render::Image img = pitch::draw_report(s, o);
  ASSERT_EQ(img.width, o.width);
  ASSERT_EQ(img.height, o.height);
  const pitch::ReportLayout l = pitch::report_layout(o);
  // Goal differences −2..1: four slots; the +1 bar (count 4, the tallest) fills its slot's
  // height, the −1 slot is empty.
  const double slot = (l.hist_x1 - l.hist_x0) / 4.0;
  const double base = l.hist_y1 - 3;
  EXPECT_TRUE(is_bar_blue(img, l.hist_x0 + 3.5 * slot, base));
  EXPECT_TRUE(is_bar_blue(img, l.hist_x0 + 3.5 * slot, l.hist_y0 + 3));
  EXPECT_FALSE(is_bar_blue(img, l.hist_x0 + 1.5 * slot, base));
  // −2 (count 1): a quarter of the height.
  EXPECT_TRUE(is_bar_blue(img, l.hist_x0 + 0.5 * slot, base));
  EXPECT_FALSE(is_bar_blue(img, l.hist_x0 + 0.5 * slot, l.hist_y1 - (l.hist_y1 - l.hist_y0) * 0.5));
  // The win rate 4/7 with its Wilson interval: red between the bounds on its row, not outside.
  const pitch::Interval w = pitch::wilson_interval(4, 7);
  const double row_y = l.rate_y0 + (l.rate_y1 - l.rate_y0) / 3.0 * 0.55;
  EXPECT_TRUE(is_interval_red(img, pitch::rate_x(l, (w.lo + s.win_rate) / 2), row_y));
  EXPECT_TRUE(is_interval_red(img, pitch::rate_x(l, (w.hi + s.win_rate) / 2), row_y));
  EXPECT_FALSE(is_interval_red(img, pitch::rate_x(l, w.lo) - 12, row_y));
  EXPECT_FALSE(is_interval_red(img, pitch::rate_x(l, w.hi) + 12, row_y));
  // Another summary, another picture.
  pitch::BatchSummary other = s;
  other.goal_diff_histogram = {{3, 2}};
  const render::Image img2 = pitch::draw_report(other, o);
  EXPECT_NE(img.rgba, img2.rgba);
}

TEST(BatchReport, ThroughTheBinary) {
  const pitch::testing::TempDir dir("pitch_batch_report");
  const fs::path pitch = fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
  const std::string out = (dir.path / "r.jsonl").string(), png = (dir.path / "r.png").string();
  const std::string quiet = " >" + (dir.path / "o.txt").string() + " 2>&1";
  int status = std::system((pitch.string() + " batch --matches 3 --out " + out +
                            " server::half_time=5 server::nr_extra_halfs=0 server::penalty_shoot_outs=false" + quiet)
                               .c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << pitch::testing::read_text((dir.path / "o.txt").string());
  status = std::system((pitch.string() + " report " + out + " --png " + png + " --width 900 --height 600" + quiet).c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << pitch::testing::read_text((dir.path / "o.txt").string());
  const render::Image img = render::read_png(png);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 600);
  // A broken results file: exit 2.
  status = std::system((pitch.string() + " report " + png + " --png " + png + quiet).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
