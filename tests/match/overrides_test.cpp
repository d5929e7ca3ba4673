#include "tools/match/overrides.hpp"

#include <gtest/gtest.h>

namespace {

using pitch::parameter_overrides;

TEST(Overrides, AcceptsEveryRcssSpelling) {
  const std::vector<std::string> out = parameter_overrides(
      {"server::ball_decay=0.9", "--server::half_time=30", "-player::pt_max=2", "server::drop_ball_time", "100"});
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0], "server::ball_decay=0.9");
  EXPECT_EQ(out[1], "server::half_time=30");
  EXPECT_EQ(out[2], "player::pt_max=2");
  EXPECT_EQ(out[3], "server::drop_ball_time=100");
}

TEST(Overrides, RejectsOtherArgumentsNamingThem) {
  try {
    parameter_overrides({"server::ball_decay=0.9", "--bogus"});
    FAIL() << "accepted --bogus";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'--bogus'"), std::string::npos) << e.what();
  }
  try {
    parameter_overrides({"server::ball_decay"});
    FAIL() << "accepted a key without a value";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("has no value"), std::string::npos) << e.what();
  }
}

}  // namespace
