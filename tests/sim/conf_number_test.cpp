// rcssserver's reading of decimal numbers in its conf files (sim/conf_number.hpp).
#include <gtest/gtest.h>

#include "sim/conf_number.hpp"
#include "sim/param_table.hpp"

namespace sim {
namespace {

TEST(RcssConfReal, FractionScaledByAPowerOfTen) {
  // One unit in the last place above the nearest double, as the server holds them.
  EXPECT_EQ(rcss_conf_real("0.3"), 0.30000000000000004);
  EXPECT_NE(*rcss_conf_real("0.3"), 0.3);
  EXPECT_EQ(rcss_conf_real("0.94"), 0.9400000000000001);
  EXPECT_EQ(rcss_conf_real("0.7"), 0.7000000000000001);
  EXPECT_EQ(rcss_conf_real("-0.0012"), -0.0012000000000000001);
  // These come out as the nearest double.
  EXPECT_EQ(rcss_conf_real("0.006"), 0.006);
  EXPECT_EQ(rcss_conf_real("0.4"), 0.4);
  EXPECT_EQ(rcss_conf_real("0.085"), 0.085);
  EXPECT_EQ(rcss_conf_real("14.02"), 14.02);
  EXPECT_EQ(rcss_conf_real("+2.5"), 2.5);
  EXPECT_EQ(rcss_conf_real("5."), 5.0);
  EXPECT_EQ(rcss_conf_real(".5"), 0.5);
  EXPECT_EQ(rcss_conf_real("1e-10"), 1e-10);
  EXPECT_EQ(rcss_conf_real("1.5e2"), 150.0);
}

TEST(RcssConfReal, OnlyRealNumbers) {
  EXPECT_FALSE(rcss_conf_real("3"));  // an integer is read exactly elsewhere
  EXPECT_FALSE(rcss_conf_real(""));
  EXPECT_FALSE(rcss_conf_real("."));
  EXPECT_FALSE(rcss_conf_real("-"));
  EXPECT_FALSE(rcss_conf_real("1e"));
  EXPECT_FALSE(rcss_conf_real("0.5x"));
  EXPECT_FALSE(rcss_conf_real("inf"));
  EXPECT_FALSE(rcss_conf_real("nan"));
}

TEST(AsReadFromConf, EveryDoubleThroughThePrintedText) {
  const Params defaults;
  const Params read = as_read_from_conf(defaults);
  EXPECT_EQ(read.server.player_size, 0.30000000000000004);
  EXPECT_EQ(read.server.ball_decay, 0.9400000000000001);
  EXPECT_EQ(read.server.kickable_margin, 0.7000000000000001);
  EXPECT_EQ(read.server.player_decay, defaults.server.player_decay);          // 0.4
  EXPECT_EQ(read.server.dash_power_rate, defaults.server.dash_power_rate);    // 0.006
  EXPECT_EQ(read.server.half_time, defaults.server.half_time);                // an int
  EXPECT_EQ(read.server.ball_speed_max, defaults.server.ball_speed_max);      // integral: exact
  // Reading back what was read changes nothing more: the printed text is the same.
  const Params twice = as_read_from_conf(read);
  for (const ParamInfo& info : param_table()) EXPECT_TRUE(param_equal(read, twice, info)) << info.key();
}

}  // namespace
}  // namespace sim
