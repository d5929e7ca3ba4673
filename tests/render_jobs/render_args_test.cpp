// The rendering commands' arguments: --cycles, --size, --snapshot lists and the frame
// file names.
#include "tools/render_jobs/render_args.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using pitch::CycleRange;
using pitch::FrameSize;
using pitch::RenderInputError;

std::string error_of(void (*f)(const std::string&), const std::string& text) {
  try {
    f(text);
  } catch (const RenderInputError& e) {
    return e.what();
  }
  return "(no error)";
}
void cycles(const std::string& t) { pitch::parse_cycles(t); }
void size(const std::string& t) { pitch::parse_size(t); }
void list(const std::string& t) { pitch::parse_cycle_list(t, "--snapshot"); }

TEST(RenderArgs, CyclesParse) {
  EXPECT_EQ(pitch::parse_cycles("100:400:10"), (CycleRange{100, 400, 10}));
  EXPECT_EQ(pitch::parse_cycles("0:600"), (CycleRange{0, 600, 1}));
  EXPECT_EQ(pitch::parse_cycles("7:7:3"), (CycleRange{7, 7, 3}));
  const CycleRange r = pitch::parse_cycles("100:400:10");
  EXPECT_TRUE(r.contains(100));
  EXPECT_TRUE(r.contains(390));
  EXPECT_TRUE(r.contains(400));
  EXPECT_FALSE(r.contains(105));
  EXPECT_FALSE(r.contains(90));
  EXPECT_FALSE(r.contains(410));
  // The default range holds every cycle.
  EXPECT_TRUE(CycleRange{}.contains(0));
  EXPECT_TRUE(CycleRange{}.contains(123456));
}

TEST(RenderArgs, BadCyclesSayWhatIsWrong) {
  EXPECT_EQ(error_of(cycles, "400:100"), "--cycles '400:100': the first cycle 400 is after the last cycle 100");
  EXPECT_EQ(error_of(cycles, "1:2:0"), "--cycles '1:2:0': the step must be at least 1");
  EXPECT_EQ(error_of(cycles, "100"),
            "--cycles '100': expected A:B or A:B:STEP (first cycle, last cycle, step), e.g. 100:400:10");
  EXPECT_EQ(error_of(cycles, "1:2:3:4"),
            "--cycles '1:2:3:4': expected A:B or A:B:STEP (first cycle, last cycle, step), e.g. 100:400:10");
  EXPECT_EQ(error_of(cycles, "a:400"),
            "--cycles 'a:400': the first cycle 'a' is not a non-negative whole number (expected A:B[:STEP], e.g. "
            "100:400:10)");
  EXPECT_EQ(error_of(cycles, "-5:400"),
            "--cycles '-5:400': the first cycle '-5' is not a non-negative whole number (expected A:B[:STEP], e.g. "
            "100:400:10)");
  EXPECT_NE(error_of(cycles, "1:").find("the last cycle '' is not"), std::string::npos);
  EXPECT_NE(error_of(cycles, "1:9:x").find("the step 'x' is not"), std::string::npos);
  EXPECT_NE(error_of(cycles, "1:99999999999").find("the last cycle '99999999999' is above 2147483647"), std::string::npos);
}

TEST(RenderArgs, SizeParse) {
  EXPECT_EQ(pitch::parse_size("1280x832"), (FrameSize{1280, 832}));
  EXPECT_EQ(pitch::parse_size("64x8192"), (FrameSize{64, 8192}));
  EXPECT_EQ(error_of(size, "1280"), "--size '1280': expected WIDTHxHEIGHT in pixels, e.g. 1280x832");
  EXPECT_EQ(error_of(size, "1280x"), "--size '1280x': expected WIDTHxHEIGHT in pixels, e.g. 1280x832");
  EXPECT_EQ(error_of(size, "1280x832x3"), "--size '1280x832x3': expected WIDTHxHEIGHT in pixels, e.g. 1280x832");
  EXPECT_EQ(error_of(size, "63x100"), "--size '63x100': the width 63 is outside 64..8192 pixels");
  EXPECT_EQ(error_of(size, "100x8193"), "--size '100x8193': the height 8193 is outside 64..8192 pixels");
  EXPECT_EQ(error_of(size, "0x0"), "--size '0x0': the width 0 is outside 64..8192 pixels");
  try {
    pitch::parse_size("5x5", "--frame-size");
    FAIL();
  } catch (const RenderInputError& e) {
    EXPECT_EQ(std::string(e.what()), "--frame-size '5x5': the width 5 is outside 64..8192 pixels");
  }
}

TEST(RenderArgs, SnapshotListIsSortedWithoutRepeats) {
  EXPECT_EQ(pitch::parse_cycle_list("3000,1500,3000", "--snapshot"), (std::vector<int>{1500, 3000}));
  EXPECT_EQ(pitch::parse_cycle_list("0", "--snapshot"), (std::vector<int>{0}));
  EXPECT_EQ(error_of(list, "1500,,3000"),
            "--snapshot '1500,,3000': '' is not a cycle (expected non-negative whole numbers separated by commas, "
            "e.g. 1500,3000)");
  EXPECT_NE(error_of(list, "15x0").find("'15x0' is not a cycle"), std::string::npos);
}

TEST(RenderArgs, FrameNamesSortInPlayOrder) {
  EXPECT_EQ(pitch::frame_file_name(100, 0), "frame-000100-00.png");
  EXPECT_EQ(pitch::frame_file_name(339, 30), "frame-000339-30.png");
  EXPECT_EQ(pitch::frame_file_name(5, 7, 3), "frame-000005-007.png");
  EXPECT_EQ(pitch::digits_for(0, 2), 2);
  EXPECT_EQ(pitch::digits_for(99, 2), 2);
  EXPECT_EQ(pitch::digits_for(100, 2), 3);
  EXPECT_EQ(pitch::digits_for(123456, 1), 6);
  // Play order: cycle, then the stoppage repeats of that cycle, then the next cycle.
  const std::vector<std::string> play = {pitch::frame_file_name(9, 0),   pitch::frame_file_name(10, 0),
                                         pitch::frame_file_name(10, 1),  pitch::frame_file_name(10, 12),
                                         pitch::frame_file_name(11, 0),  pitch::frame_file_name(100, 0),
                                         pitch::frame_file_name(6000, 0)};
  std::vector<std::string> sorted = play;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, play);
  // All names of a log have one length, so every collation agrees with byte order.
  for (const std::string& n : play) EXPECT_EQ(n.size(), play.front().size()) << n;
}

}  // namespace
