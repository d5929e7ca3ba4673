// The parameter set: defaults, the name table, and agreement with the parameters
// the real rcssserver 19.0.0 printed in the header of a recorded rcg.
#include <gtest/gtest.h>
#include <zlib.h>

#include <map>
#include <regex>
#include <set>
#include <string>

#include "sim/config.hpp"
#include "sim/param_ranges.hpp"
#include "sim/param_table.hpp"
#include "sim/params.hpp"

namespace {

using sim::ParamKind;
using sim::ParamSection;

// The first `count` lines of a gzip-compressed text file.
std::vector<std::string> read_gz_lines(const std::string& path, int count) {
  std::vector<std::string> lines;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return lines;
  std::string line;
  char buf[65536];
  while (static_cast<int>(lines.size()) < count && gzgets(f, buf, sizeof buf)) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      lines.push_back(line);
      line.clear();
    }
  }
  gzclose(f);
  return lines;
}

// "(server_param (a 1)(b "x")...)" → {a: "1", b: "\"x\""}.
std::map<std::string, std::string> parse_param_line(const std::string& line) {
  std::map<std::string, std::string> out;
  static const std::regex item(R"(\((\w+) ([^()]*)\))");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), item); it != std::sregex_iterator(); ++it) {
    out[(*it)[1]] = (*it)[2];
  }
  return out;
}

TEST(Params, DefaultsFromTheSpec) {
  const sim::Params p;
  EXPECT_EQ(p.server.ball_decay, 0.94);
  EXPECT_EQ(p.server.audio_cut_dist, 50.0);
  EXPECT_EQ(p.server.half_time, 300);
  EXPECT_EQ(p.server.simulator_step, 100);
  EXPECT_EQ(p.server.stamina_capacity, 130600.0);
  EXPECT_TRUE(p.server.use_offside);
  EXPECT_EQ(p.server.game_log_dir, "./");
  EXPECT_FALSE(p.player.allow_mult_default_type);
  EXPECT_EQ(p.player.player_types, 18);
  EXPECT_EQ(p.player.random_seed, -1);
  EXPECT_EQ(p.player.new_stamina_inc_max_delta_factor, -6000.0);
}

TEST(Params, HalfTimeInCycles) {
  sim::Params p;
  EXPECT_EQ(p.server.half_time_cycles(), 3000);
  EXPECT_EQ(p.server.extra_half_time_cycles(), 1000);
  p.server.half_time = 30;
  p.server.slow_down_factor = 2;
  EXPECT_EQ(p.server.half_time_cycles(), 600);
}

TEST(ParamTable, KeysAreUniqueAndFindable) {
  std::set<std::string> keys;
  for (const sim::ParamInfo& info : sim::param_table()) {
    EXPECT_TRUE(keys.insert(info.key()).second) << info.key();
    EXPECT_EQ(sim::find_param(info.key()), &info);
    EXPECT_EQ(sim::find_param(info.section, info.name), &info);
  }
  EXPECT_EQ(keys.size(), 231u);
  EXPECT_EQ(sim::find_param("server::no_such_thing"), nullptr);
  EXPECT_EQ(sim::find_param("ball_decay"), nullptr);
  EXPECT_EQ(sim::find_param("player::ball_decay"), nullptr);
}

TEST(ParamTable, KindsFollowTheFieldTypes) {
  EXPECT_EQ(sim::find_param("server::ball_decay")->kind, ParamKind::Double);
  EXPECT_EQ(sim::find_param("server::half_time")->kind, ParamKind::Int);
  EXPECT_EQ(sim::find_param("server::use_offside")->kind, ParamKind::Bool);
  EXPECT_EQ(sim::find_param("server::game_log_dir")->kind, ParamKind::String);
  EXPECT_EQ(sim::find_param("player::allow_mult_default_type")->kind, ParamKind::Bool);
  EXPECT_EQ(sim::find_param("player::random_seed")->kind, ParamKind::Int);
}

TEST(ParamTable, ReferencesReachTheFields) {
  sim::Params p;
  *std::get<double*>(sim::find_param("server::ball_decay")->ref(p)) = 0.5;
  *std::get<int*>(sim::find_param("player::pt_max")->ref(p)) = 3;
  EXPECT_EQ(p.server.ball_decay, 0.5);
  EXPECT_EQ(p.player.pt_max, 3);
  EXPECT_EQ(sim::param_as_double(p, *sim::find_param("player::pt_max")), 3.0);
}

TEST(ParamTable, FormatsInConfSyntax) {
  sim::Params p;
  p.server.game_log_dir = "it's";
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::ball_decay")), "0.94");
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::stamina_capacity")), "130600");
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::half_time")), "300");
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::use_offside")), "true");
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::coach_msg_file")), "''");
  EXPECT_EQ(sim::format_param_value(p, *sim::find_param("server::game_log_dir")), "\"it's\"");
}

// Formatting then reading back through the override path gives the same value
// for every parameter (so a Params can be written out and read in losslessly).
TEST(ParamTable, FormatReadRoundTrip) {
  sim::Params src;
  src.server.ball_decay = 0.1 + 0.2;  // not a short decimal
  src.server.simulator_step = 50;
  src.server.use_offside = false;
  src.server.landmark_file = "a b";
  for (const sim::ParamInfo& info : sim::param_table()) {
    sim::Params dst;
    sim::apply_override(dst, info.key() + "=" + sim::format_param_value(src, info));
    EXPECT_TRUE(sim::param_equal(src, dst, info)) << info.key();
  }
}

TEST(ParamRanges, EveryRuleNamesAParameter) {
  for (const sim::ParamRangeRule& rule : sim::param_range_rules()) {
    const sim::ParamInfo* info = sim::find_param(rule.section, rule.name);
    ASSERT_NE(info, nullptr) << rule.name;
    EXPECT_NE(info->kind, ParamKind::String) << rule.name;
  }
  for (const sim::ParamOrderRule& rule : sim::param_order_rules()) {
    EXPECT_NE(sim::find_param(rule.section, rule.low), nullptr) << rule.low;
    EXPECT_NE(sim::find_param(rule.section, rule.high), nullptr) << rule.high;
  }
}

TEST(ParamRanges, DefaultsAreValid) { EXPECT_NO_THROW(sim::validate(sim::Params{})); }

TEST(ParamRanges, Boundaries) {
  const sim::ParamInfo& decay = *sim::find_param("server::ball_decay");
  EXPECT_EQ(sim::range_violation(decay, 0.0), "");
  EXPECT_EQ(sim::range_violation(decay, 1.0), "");
  EXPECT_EQ(sim::range_violation(decay, 1.0000001), "must be in [0, 1]");
  EXPECT_EQ(sim::range_violation(decay, -1e-300), "must be in [0, 1]");
  const sim::ParamInfo& step = *sim::find_param("server::simulator_step");
  EXPECT_EQ(sim::range_violation(step, 0.0), "must be in [1, 32767] (milliseconds)");
  EXPECT_EQ(sim::range_violation(step, 1.0), "");
  EXPECT_NE(sim::range_violation(step, 32768.0), "");
  // Time values a match can play: a half of 0 s never ends (rcss: no time limit).
  const sim::ParamInfo& half = *sim::find_param("server::half_time");
  EXPECT_NE(sim::range_violation(half, 0.0), "");
  EXPECT_EQ(sim::range_violation(half, 1.0), "");
  EXPECT_NE(sim::range_violation(half, 86401.0), "");
  EXPECT_NE(sim::range_violation(*sim::find_param("server::nr_normal_halfs"), 101.0), "");
  EXPECT_NE(sim::range_violation(*sim::find_param("server::kick_off_wait"), 10001.0), "");
  const sim::ParamInfo& types = *sim::find_param("player::player_types");
  EXPECT_EQ(sim::range_violation(types, 0.0), "must be in [1, 1000]");
  EXPECT_EQ(sim::range_violation(types, 1001.0), "must be in [1, 1000]");
  // No rule: anything of the right kind goes (a negative capacity means unlimited in rcss).
  EXPECT_EQ(sim::range_violation(*sim::find_param("server::stamina_capacity"), -1.0), "");
}

// The real server printed its whole parameter set in the rcg header. Our table has
// exactly the same names, and every default agrees except the values that the
// recording run set on its command line.
TEST(Params, MatchTheRealServerParameterSet) {
  const auto lines = read_gz_lines(std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz", 3);
  ASSERT_EQ(lines.size(), 3u);
  ASSERT_TRUE(lines[1].starts_with("(server_param "));
  ASSERT_TRUE(lines[2].starts_with("(player_param "));
  const auto server = parse_param_line(lines[1]);
  const auto player = parse_param_line(lines[2]);

  const std::set<std::string> set_by_the_recording = {
      "server::auto_mode", "server::coach_port", "server::connect_wait", "server::game_log_dir",
      "server::game_log_fixed", "server::game_log_fixed_name", "server::game_over_wait",
      "server::half_time", "server::keepaway_log_dir", "server::kick_off_wait", "server::log_times",
      "server::nr_extra_halfs", "server::olcoach_port", "server::penalty_shoot_outs", "server::port",
      "server::text_log_dir", "server::text_log_fixed", "server::text_log_fixed_name",
      "player::random_seed"};

  const sim::Params defaults;
  std::size_t seen = 0;
  for (const sim::ParamInfo& info : sim::param_table()) {
    const auto& printed = info.section == ParamSection::Server ? server : player;
    const auto it = printed.find(std::string(info.name));
    ASSERT_NE(it, printed.end()) << info.key() << " is not in the real server's list";
    ++seen;
    // Read the printed value through our own override path (bools print as 0/1,
    // strings in double quotes).
    sim::Params real;
    sim::apply_override(real, info.key() + "=" + it->second);
    if (set_by_the_recording.count(info.key())) {
      EXPECT_FALSE(sim::param_equal(defaults, real, info)) << info.key();
    } else {
      EXPECT_TRUE(sim::param_equal(defaults, real, info))
          << info.key() << ": ours " << sim::format_param_value(defaults, info) << ", server " << it->second;
    }
  }
  EXPECT_EQ(seen, server.size() + player.size());
}

}  // namespace
