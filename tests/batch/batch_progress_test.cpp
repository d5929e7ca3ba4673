// The progress text of `pitch batch`: bar, counts, rate, ETA and team A's W/D/L; plain
// lines when not on a terminal (one per match up to 200 matches).
#include "tools/batch/batch_progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

TEST(BatchProgress, BarText) {
  // 25 of 100 in 50 s: 0.5 matches/s, 75 left: 150 s.
  EXPECT_EQ(pitch::BatchProgressDisplay::bar_text(25, 100, 25, 50.0, 10, 5, 10, 20),
            "[#####...............] 25/100  0.50 matches/s  ETA 2:30  A W/D/L 10/5/10");
  // Resumed rows count as done but not in the rate: 40 done, 10 played in 20 s, 60 left: 120 s.
  EXPECT_EQ(pitch::BatchProgressDisplay::bar_text(40, 100, 10, 20.0, 1, 2, 3, 0),
            "40/100  0.50 matches/s  ETA 2:00  A W/D/L 1/2/3");
  // Nothing played yet: no rate, no ETA; hours when long.
  EXPECT_EQ(pitch::BatchProgressDisplay::bar_text(0, 10, 0, 0.0, 0, 0, 0, 0), "0/10  0.00 matches/s  ETA --:--  A W/D/L 0/0/0");
  EXPECT_EQ(pitch::BatchProgressDisplay::bar_text(1, 10001, 1, 1.0, 1, 0, 0, 0),
            "1/10001  1.00 matches/s  ETA 2:46:40  A W/D/L 1/0/0");
}

TEST(BatchProgress, PlainLinesOnePerMatchWithTheOutcomeOfA) {
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&buf, &size);
  ASSERT_NE(f, nullptr);
  {
    pitch::BatchProgressDisplay d(f, /*terminal=*/false, 3);
    pitch::MatchRow r;
    r.index = 1;
    r.a_left = false;
    r.teams = {"x", "y"};
    r.score = {2, 1};  // B (left) wins
    d.finished(r, 1);
    r.index = 2;
    r.a_left = true;
    d.finished(r, 2);  // A (left) wins
    d.close();
  }
  std::fclose(f);
  const std::string text(buf, size);
  std::free(buf);
  EXPECT_NE(text.find("batch: 1/3 "), std::string::npos) << text;
  EXPECT_NE(text.find("A W/D/L 0/0/1  (match 1: x 2 - 1 y, A right)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("A W/D/L 1/0/1  (match 2: x 2 - 1 y, A left)\n"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

}  // namespace
