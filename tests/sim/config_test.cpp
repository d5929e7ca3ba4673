// Reading conf files and command-line overrides: the accepted syntax, precedence,
// origins, and the shipped configs/ files holding exactly the compiled-in defaults.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/config.hpp"
#include "sim/param_table.hpp"

namespace {

namespace fs = std::filesystem;

// A fresh directory per test under the gtest temp dir.
class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / (std::string("pitch_config_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string dir() const { return dir_.string(); }

 private:
  fs::path dir_;
};

const std::string kConfigs = std::string(PITCH_SOURCE_DIR) + "/configs";

// The shipped files list every parameter of their section, and reading them
// changes nothing: they cannot drift from params_list.hpp.
TEST(ShippedConfigs, HoldEveryParameterAtItsDefault) {
  sim::Params p;
  sim::ParamOrigins server_origins, player_origins;
  sim::load_conf_file(p, kConfigs + "/server.conf", &server_origins);
  sim::load_conf_file(p, kConfigs + "/player.conf", &player_origins);
  const sim::Params defaults;
  for (const sim::ParamInfo& info : sim::param_table()) {
    const auto& own = info.section == sim::ParamSection::Server ? server_origins : player_origins;
    const auto& other = info.section == sim::ParamSection::Server ? player_origins : server_origins;
    EXPECT_NE(own.find(info.key()), nullptr) << info.key() << " is missing from its file";
    EXPECT_EQ(other.find(info.key()), nullptr) << info.key() << " is in the wrong file";
    EXPECT_TRUE(sim::param_equal(p, defaults, info))
        << info.key() << ": file " << sim::format_param_value(p, info) << ", default "
        << sim::format_param_value(defaults, info);
  }
}

// Proves the test above can fail: a file value that differs from the default is seen.
TEST(ShippedConfigs, LoadParamsReadsThem) {
  sim::ParamOrigins origins;
  const sim::Params p = sim::load_params(kConfigs, {"--server::ball_decay=0.5"}, &origins);
  EXPECT_EQ(p.server.ball_decay, 0.5);
  const sim::ParamOrigin* o = origins.find("server::ball_decay");
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->file, "command line");
  const sim::ParamOrigin* f = origins.find("server::ball_size");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->file, kConfigs + "/server.conf");
  EXPECT_GT(f->line, 0);
}

TEST_F(ConfigTest, AcceptedSyntax) {
  const std::string path = write("custom.conf",
                                 "# a comment\n"
                                 "// another comment\n"
                                 "\n"
                                 "   server::ball_decay = 0.9   \n"
                                 "server::ball_rand : 0.02\n"
                                 "server::ball_size=0.1 # trailing comment\n"
                                 "server::ball_speed_max = +2.5e0 // trailing comment\n"
                                 "server::half_time = 10\r\n"
                                 "server::game_log_dir = '/tmp/a b'\n"
                                 "server::text_log_dir = \"it's\"\n"
                                 "server::landmark_file = bare_word\n"
                                 "server::coach_msg_file = ''\n"
                                 "server::use_offside = off\n"
                                 "server::golden_goal = TRUE\n"
                                 "server::coach = 1\n"
                                 "server::verbose = on\n"
                                 "player::player_types = 5\n"
                                 "server::version = '19.0.0'\n"
                                 "\tplayer::random_seed\t=\t-7\n");
  sim::Params p;
  p.server.coach_msg_file = "not empty";
  sim::load_conf_file(p, path);
  EXPECT_EQ(p.server.ball_decay, 0.9);
  EXPECT_EQ(p.server.ball_rand, 0.02);
  EXPECT_EQ(p.server.ball_size, 0.1);
  EXPECT_EQ(p.server.ball_speed_max, 2.5);
  EXPECT_EQ(p.server.half_time, 10);
  EXPECT_EQ(p.server.game_log_dir, "/tmp/a b");
  EXPECT_EQ(p.server.text_log_dir, "it's");
  EXPECT_EQ(p.server.landmark_file, "bare_word");
  EXPECT_EQ(p.server.coach_msg_file, "");
  EXPECT_FALSE(p.server.use_offside);
  EXPECT_TRUE(p.server.golden_goal);
  EXPECT_TRUE(p.server.coach);
  EXPECT_TRUE(p.server.verbose);
  EXPECT_EQ(p.player.player_types, 5);
  EXPECT_EQ(p.player.random_seed, -7);
}

TEST_F(ConfigTest, StringsKeepCommentMarksInsideQuotes) {
  sim::Params p;
  sim::load_conf_file(p, write("a.conf", "server::log_date_format = '%Y#%m//' # c\n"));
  EXPECT_EQ(p.server.log_date_format, "%Y#%m//");
}

TEST_F(ConfigTest, UnprefixedNamesTakeTheSectionOfTheFileName) {
  sim::Params p;
  sim::load_conf_file(p, write("server.conf", "ball_decay = 0.8\nplayer::pt_max = 2\n"));
  sim::load_conf_file(p, write("player.conf", "subs_max = 5\nserver::ball_rand = 0.3\n"));
  EXPECT_EQ(p.server.ball_decay, 0.8);
  EXPECT_EQ(p.player.pt_max, 2);
  EXPECT_EQ(p.player.subs_max, 5);
  EXPECT_EQ(p.server.ball_rand, 0.3);
  // Elsewhere the prefix is required.
  EXPECT_THROW(sim::load_conf_file(p, write("other.conf", "ball_decay = 0.8\n")), sim::ConfigError);
}

TEST_F(ConfigTest, TextInMemoryReadsAsTheFileWould) {
  // parse_conf_text (the fuzz target's entry) and load_conf_file agree: the name implies the
  // section, a last line without its newline counts, errors name the name, line and key.
  const std::string text = "ball_decay = 0.8\n# c\n\nplayer::pt_max = 2";
  sim::Params from_file, from_text;
  sim::ParamOrigins file_origins, text_origins;
  sim::load_conf_file(from_file, write("server.conf", text), &file_origins);
  sim::parse_conf_text(from_text, text, "server.conf", &text_origins);
  EXPECT_EQ(from_text.server.ball_decay, 0.8);
  EXPECT_EQ(from_text.player.pt_max, 2);
  EXPECT_EQ(from_file.server.ball_decay, from_text.server.ball_decay);
  EXPECT_EQ(from_file.player.pt_max, from_text.player.pt_max);
  ASSERT_NE(text_origins.find("player::pt_max"), nullptr);
  EXPECT_EQ(text_origins.find("player::pt_max")->line, 4);
  EXPECT_EQ(file_origins.find("player::pt_max")->line, 4);
  try {
    sim::parse_conf_text(from_text, "server::ball_decay = 0.8\r\nserver::ball_decay = x\n", "mem.conf");
    ADD_FAILURE() << "a bad value was accepted";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.file(), "mem.conf");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "server::ball_decay");
  }
  EXPECT_THROW(sim::parse_conf_text(from_text, "ball_decay = 0.8\n", "other.conf"), sim::ConfigError);
}

TEST_F(ConfigTest, LaterAssignmentsWin) {
  sim::Params p;
  sim::ParamOrigins origins;
  sim::load_conf_file(p, write("a.conf", "server::ball_decay = 0.8\n\nserver::ball_decay = 0.7\n"), &origins);
  EXPECT_EQ(p.server.ball_decay, 0.7);
  ASSERT_NE(origins.find("server::ball_decay"), nullptr);
  EXPECT_EQ(origins.find("server::ball_decay")->line, 3);
  EXPECT_EQ(origins.find("server::ball_rand"), nullptr);
}

TEST(Override, Forms) {
  sim::Params p;
  sim::apply_override(p, "server::ball_decay=0.9");
  EXPECT_EQ(p.server.ball_decay, 0.9);
  sim::apply_override(p, "--server::ball_decay=0.8");
  EXPECT_EQ(p.server.ball_decay, 0.8);
  sim::apply_override(p, "--player::random_seed=42");
  EXPECT_EQ(p.player.random_seed, 42);
  sim::apply_override(p, "--server::game_log_dir=/tmp/with space");
  EXPECT_EQ(p.server.game_log_dir, "/tmp/with space");
  sim::apply_override(p, "--server::team_l_start='x y'");
  EXPECT_EQ(p.server.team_l_start, "x y");
  sim::apply_override(p, "--server::team_r_start=");
  EXPECT_EQ(p.server.team_r_start, "");
  sim::apply_override(p, "--server::synch_mode=true");
  EXPECT_TRUE(p.server.synch_mode);
  sim::apply_override(p, "--server::player_weight=1e2");
  EXPECT_EQ(p.server.player_weight, 100.0);
}

TEST(Override, RecordsItsOrigin) {
  sim::Params p;
  sim::ParamOrigins origins;
  sim::apply_override(p, "--server::half_time=20", &origins);
  const sim::ParamOrigin* o = origins.find("server::half_time");
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->file, "command line");
  EXPECT_EQ(o->line, 0);
}

TEST_F(ConfigTest, LoadParamsOrder) {
  write("server.conf", "server::ball_decay = 0.8\nserver::ball_rand = 0.2\n");
  write("player.conf", "player::pt_max = 3\n");
  const sim::Params p = sim::load_params(dir(), {"--server::ball_decay=0.6"});
  EXPECT_EQ(p.server.ball_decay, 0.6);  // the command line beats the file
  EXPECT_EQ(p.server.ball_rand, 0.2);
  EXPECT_EQ(p.player.pt_max, 3);
  EXPECT_EQ(p.server.ball_size, 0.085);  // untouched default
}

TEST_F(ConfigTest, MissingFilesMeanDefaults) {
  const sim::Params p = sim::load_params(dir(), {});
  for (const sim::ParamInfo& info : sim::param_table()) {
    EXPECT_TRUE(sim::param_equal(p, sim::Params{}, info)) << info.key();
  }
  EXPECT_NO_THROW(sim::load_params("", {"--server::ball_decay=0.5"}));
}

TEST_F(ConfigTest, ValidateNamesTheOriginOfTheValue) {
  // A pair broken by the later value blames that value, wherever it came from.
  write("server.conf", "server::maxpower = 50\n");
  try {
    sim::load_params(dir(), {"--server::minpower=60"});
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.file(), "command line");
    EXPECT_EQ(e.key(), "server::minpower");
    EXPECT_EQ(std::string(e.what()), "command line: server::minpower: value 60 is greater than server::maxpower (50)");
  }
  try {
    sim::load_params(dir(), {"--server::minpower=-60", "--server::maxpower=-70"});
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "command line: server::maxpower: value -70 is less than server::minpower (-60)");
  }
}

TEST(Validate, ProgrammaticValuesNameOnlyTheKey) {
  sim::Params p;
  p.server.simulator_step = 0;
  try {
    sim::validate(p);
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "server::simulator_step");
    EXPECT_EQ(std::string(e.what()), "server::simulator_step: value 0 is out of range: must be in [1, 32767] (milliseconds)");
  }
  p = sim::Params{};
  p.server.effort_min = 0.9;
  p.server.effort_init = 0.8;
  EXPECT_THROW(sim::validate(p), sim::ConfigError);
}

TEST(ConfigErrorMessage, Shapes) {
  EXPECT_STREQ(sim::ConfigError("f.conf", 12, "server::x", "bad").what(), "f.conf:12: server::x: bad");
  EXPECT_STREQ(sim::ConfigError("f.conf", 0, "", "cannot be read").what(), "f.conf: cannot be read");
  EXPECT_STREQ(sim::ConfigError("", 0, "server::x", "bad").what(), "server::x: bad");
}

}  // namespace
