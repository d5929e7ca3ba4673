// Malformed configuration files and command-line overrides: each stops with one
// line that names the file, the line and the key, so a user can fix it at once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <cstdio>

#include "sim/config.hpp"

namespace {

namespace fs = std::filesystem;

class ConfigErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = (fs::path(::testing::TempDir()) / (std::string("pitch_config_errors_") + info->name())).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ + "/server.conf", fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << text;
  }

  // The message of the ConfigError that load_params throws, or "" when it succeeds.
  std::string error_of(const std::vector<std::string>& overrides = {}) {
    try {
      sim::load_params(dir_, overrides);
    } catch (const sim::ConfigError& e) {
      last_ = e;
      return e.what();
    }
    return "";
  }

  // The error for a server.conf holding `text`.
  std::string server_conf_error(const std::string& text) {
    write("server.conf", text);
    return error_of();
  }

  std::string server_conf() const { return dir_ + "/server.conf"; }

  std::string dir_;
  std::optional<sim::ConfigError> last_;
};

std::string override_error(const std::string& arg) {
  sim::Params p;
  try {
    sim::apply_override(p, arg);
  } catch (const sim::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST_F(ConfigErrors, UnknownKeySuggestsTheNearestName) {
  EXPECT_EQ(server_conf_error("# header\n\nserver::ball_decy = 0.9\n"),
            server_conf() + ":3: server::ball_decy: unknown parameter (did you mean server::ball_decay?)");
  ASSERT_TRUE(last_);
  EXPECT_EQ(last_->file(), server_conf());
  EXPECT_EQ(last_->line(), 3);
  EXPECT_EQ(last_->key(), "server::ball_decy");
}

TEST_F(ConfigErrors, UnknownKeyWithNothingClose) {
  EXPECT_EQ(server_conf_error("server::frobnicate_everything = 1\n"),
            server_conf() + ":1: server::frobnicate_everything: unknown parameter");
}

TEST_F(ConfigErrors, ParameterInTheOtherSection) {
  // random_seed is not a server parameter in 19.0.0 (spec §12 Q11).
  EXPECT_EQ(server_conf_error("server::random_seed = 5\n"),
            server_conf() + ":1: server::random_seed: unknown parameter (did you mean player::random_seed?)");
}

TEST_F(ConfigErrors, NotANumber) {
  EXPECT_EQ(server_conf_error("server::ball_size = 0.085\nserver::ball_decay = abc\n"),
            server_conf() + ":2: server::ball_decay: value 'abc' is not a number");
}

TEST_F(ConfigErrors, NotAFiniteNumber) {
  EXPECT_EQ(server_conf_error("server::ball_decay = nan\n"),
            server_conf() + ":1: server::ball_decay: value 'nan' is not a finite number");
}

TEST_F(ConfigErrors, NotAnInteger) {
  EXPECT_EQ(server_conf_error("server::half_time = 1.5\n"),
            server_conf() + ":1: server::half_time: value '1.5' is not an integer");
}

TEST_F(ConfigErrors, IntegerTooLarge) {
  EXPECT_EQ(server_conf_error("server::half_time = 99999999999\n"),
            server_conf() + ":1: server::half_time: value '99999999999' is out of range for an integer");
}

TEST_F(ConfigErrors, NotABoolean) {
  EXPECT_EQ(server_conf_error("server::use_offside = maybe\n"),
            server_conf() + ":1: server::use_offside: value 'maybe' is not a boolean (true/false, on/off, 1/0)");
}

TEST_F(ConfigErrors, QuotedNumber) {
  EXPECT_EQ(server_conf_error("server::ball_decay = '0.9'\n"),
            server_conf() + ":1: server::ball_decay: value '0.9' is a quoted string, but the parameter takes a number");
}

TEST_F(ConfigErrors, OutOfRangeInAFile) {
  EXPECT_EQ(server_conf_error("server::ball_decay = 1.5\n"),
            server_conf() + ":1: server::ball_decay: value '1.5' is out of range: must be in [0, 1]");
}

TEST_F(ConfigErrors, ZeroStep) {
  EXPECT_EQ(server_conf_error("server::simulator_step = 0\n"),
            server_conf() + ":1: server::simulator_step: value '0' is out of range: must be in [1, 32767] (milliseconds)");
}

TEST_F(ConfigErrors, MissingSeparator) {
  EXPECT_EQ(server_conf_error("server::ball_decay 0.9\n"),
            server_conf() + ":1: server::ball_decay: expected '=' after the parameter name, found '0.9'");
}

TEST_F(ConfigErrors, MissingValue) {
  EXPECT_EQ(server_conf_error("server::ball_decay =   # nothing\n"),
            server_conf() + ":1: server::ball_decay: missing value");
}

TEST_F(ConfigErrors, UnterminatedString) {
  EXPECT_EQ(server_conf_error("server::game_log_dir = './logs\n"),
            server_conf() + ":1: server::game_log_dir: unterminated string './logs");
}

TEST_F(ConfigErrors, TextAfterTheValue) {
  EXPECT_EQ(server_conf_error("server::ball_decay = 0.9 0.8\n"),
            server_conf() + ":1: server::ball_decay: unexpected text '0.8' after the value");
}

TEST_F(ConfigErrors, NotAnAssignment) {
  EXPECT_EQ(server_conf_error("= 0.9\n"), server_conf() + ":1: expected 'server::name = value', found '= 0.9'");
}

TEST_F(ConfigErrors, UnknownSection) {
  EXPECT_EQ(server_conf_error("serv::ball_decay = 0.9\n"),
            server_conf() + ":1: serv::ball_decay: unknown section 'serv' (expected server:: or player::)");
}

TEST_F(ConfigErrors, PlayerConfTooFewTypes) {
  write("player.conf", "player::player_types = 0\n");
  EXPECT_EQ(error_of(), dir_ + "/player.conf:1: player::player_types: value '0' is out of range: must be in [1, 1000]");
}

TEST_F(ConfigErrors, BrokenPairNamesTheLineThatBrokeIt) {
  EXPECT_EQ(server_conf_error("server::maxpower = 100\nserver::minpower = 200\n"),
            server_conf() + ":2: server::minpower: value 200 is greater than server::maxpower (100)");
}

TEST_F(ConfigErrors, ConfigDirectoryMissing) {
  const std::string missing = dir_ + "/nope";
  try {
    sim::load_params(missing, {});
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": config directory does not exist");
  }
}

TEST_F(ConfigErrors, ConfFileIsADirectory) {
  fs::create_directories(server_conf());
  EXPECT_EQ(error_of(), server_conf() + ": is a directory, not a conf file");
}

TEST(CommandLineErrors, NotANumber) {
  EXPECT_EQ(override_error("--server::ball_decay=abc"), "command line: server::ball_decay: value 'abc' is not a number");
}

TEST(CommandLineErrors, OutOfRange) {
  EXPECT_EQ(override_error("--server::catch_probability=2"),
            "command line: server::catch_probability: value '2' is out of range: must be in [0, 1]");
}

TEST(CommandLineErrors, MissingEquals) {
  EXPECT_EQ(override_error("--server::ball_decay"),
            "command line: server::ball_decay: expected server::name=value or player::name=value, got "
            "'--server::ball_decay'");
}

TEST(CommandLineErrors, UnknownKey) {
  EXPECT_EQ(override_error("--player::pt_maxx=2"),
            "command line: player::pt_maxx: unknown parameter (did you mean player::pt_max?)");
}

TEST(CommandLineErrors, MissingPrefix) {
  EXPECT_EQ(override_error("--ball_decay=0.9"),
            "command line: ball_decay: a parameter name needs its prefix, server:: or player:: (did you mean "
            "server::ball_decay?)");
}

TEST(CommandLineErrors, MissingValue) {
  EXPECT_EQ(override_error("--server::half_time="), "command line: server::half_time: missing value");
}

TEST(CommandLineErrors, NotAKey) {
  EXPECT_EQ(override_error("--server ball_decay=1"),
            "command line: server ball_decay: expected server::name=value or player::name=value, got "
            "'--server ball_decay=1'");
}

TEST_F(ConfigErrors, OverrideBreakingAPairThroughLoadParams) {
  write("server.conf", "server::max_dash_power = 50\n");
  EXPECT_EQ(error_of({"--server::min_dash_power=60"}),
            "command line: server::min_dash_power: value 60 is greater than server::max_dash_power (50)");
  ASSERT_TRUE(last_);
  EXPECT_EQ(last_->line(), 0);
  EXPECT_EQ(last_->file(), "command line");
}

// The pitch binary beside this test (build/tools/pitch next to build/tests/test_tools),
// or "" when it has not been built.
std::string pitch_binary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path pitch = self.parent_path().parent_path() / "tools" / "pitch";
  return fs::exists(pitch, ec) ? pitch.string() : "";
}

struct RunResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

RunResult run(const std::string& command) {
  RunResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Through the real command: `pitch match` stops with exit code 2 and the one-line message.
TEST_F(ConfigErrors, PitchMatchExitsWithTheMessage) {
  const std::string pitch = pitch_binary();
  if (pitch.empty()) GTEST_SKIP() << "build the pitch_bin target to run this test";
  write("server.conf", "server::ball_decay = 0.94\nserver::ball_rand = lots\n");
  const RunResult bad_file = run("'" + pitch + "' match --config-dir '" + dir_ + "'");
  EXPECT_EQ(bad_file.exit_code, 2);
  EXPECT_NE(bad_file.output.find(server_conf() + ":2: server::ball_rand: value 'lots' is not a number"),
            std::string::npos)
      << bad_file.output;

  write("server.conf", "server::ball_decay = 0.94\n");
  const RunResult bad_arg = run("'" + pitch + "' match --config-dir '" + dir_ + "' --server::half_time=abc");
  EXPECT_EQ(bad_arg.exit_code, 2);
  EXPECT_NE(bad_arg.output.find("command line: server::half_time: value 'abc' is not an integer"),
            std::string::npos)
      << bad_arg.output;
}

}  // namespace
