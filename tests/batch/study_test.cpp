// `pitch study`: variants of a team, a batch each against one opponent, one table.
#include "tools/batch/study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "tests/support/test_files.hpp"

namespace {

namespace fs = std::filesystem;

pitch::StudyConfig tiny(const fs::path& dir) {
  pitch::StudyConfig c;
  c.variants = {"maxq:depth=1", "rules"};
  c.against = "chaser";
  c.matches = 2;
  c.seed = 5;
  c.jobs = 1;
  c.out_dir = dir.string();
  c.overrides = {"server::half_time=6", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  return c;
}

TEST(Study, EachVariantIsABatchOfItsOwnAndResumes) {
  const pitch::testing::TempDir dir("pitch_study");
  const pitch::StudyConfig c = tiny(dir.path / "out");
  const auto rows = pitch::run_study(c);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].run.team_a, "maxq:depth=1");
  EXPECT_EQ(rows[1].run.team_a, "rules");
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(rows[static_cast<std::size_t>(k)].n, 2);
    EXPECT_EQ(rows[static_cast<std::size_t>(k)].run.team_b, "chaser");
    EXPECT_TRUE(fs::exists(pitch::study_file(c, k)));
  }
  // The planning variant has decision times; the rules team none (a dash in the table).
  EXPECT_GT(rows[0].means[0].decisions.count, 0);
  EXPECT_EQ(rows[1].means[0].decisions.count, 0);
  const std::string table = pitch::format_study(rows);
  EXPECT_NE(table.find("maxq:depth=1"), std::string::npos) << table;
  EXPECT_NE(table.find("against chaser, run seed 5, 2 matches each"), std::string::npos) << table;
  // Resumed: nothing is played again, the same summaries come back.
  pitch::StudyConfig again = c;
  again.resume = true;
  const auto resumed = pitch::run_study(again);
  ASSERT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed[0].wins, rows[0].wins);
  EXPECT_EQ(resumed[0].means[0].goals, rows[0].means[0].goals);
  EXPECT_EQ(pitch::format_study(resumed), table);
  // Without --resume an existing results file is not overwritten.
  EXPECT_THROW(pitch::run_study(c), pitch::ResultFileError);
}

TEST(Study, NoVariantsIsAnError) {
  const pitch::testing::TempDir dir("pitch_study_none");
  pitch::StudyConfig c = tiny(dir.path);
  c.variants.clear();
  EXPECT_THROW(pitch::run_study(c), std::invalid_argument);
}

}  // namespace
