// Bad input to `pitch match` through the binary: time parameters in their old ranges that
// no match can play, a megabyte key, --every 0, a special file as --log, and a log that
// cannot be written in full.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/pitch_binary.hpp"
#include "tests/support/test_files.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

using pitch::testing::pitch_binary;
const char* const kShort = pitch::testing::kShortMatch;

// The whole command runs under `timeout`: a refused value must be refused at once, and a
// command that plays instead is cut off (exit 124) rather than holding the suite.
int run_pitch(const std::string& args, const fs::path& out, const fs::path& err, int seconds = 60,
              const std::string& prefix = "") {
  return pitch::testing::run_pitch(args, out, err, prefix + "timeout " + std::to_string(seconds) + " ");
}

std::string text_of(const fs::path& p) { return pitch::testing::read_text(p.string()); }

class MatchBadInput : public pitch::testing::BinaryTest {
 protected:
  MatchBadInput() : BinaryTest("pitch_match_bad") {}
};

TEST_F(MatchBadInput, TimeValuesNoMatchCanPlayAreRefusedNamingKeyAndValue) {
  struct Case {
    const char* arg;
    const char* key;
    const char* value;
  };
  for (const Case& c : {Case{"server::half_time=0", "server::half_time", "value '0'"},
                        Case{"server::half_time=2147483647", "server::half_time", "value '2147483647'"},
                        Case{"server::simulator_step=2147483647", "server::simulator_step", "value '2147483647'"},
                        Case{"server::kick_off_wait=2147483647", "server::kick_off_wait", "value '2147483647'"},
                        Case{"server::nr_normal_halfs=2147483647", "server::nr_normal_halfs", "value '2147483647'"},
                        Case{"server::half_time=60000", "server::half_time", "value 60000"},
                        Case{"server::half_time=1 server::simulator_step=5000", "server::simulator_step",
                             "value 5000"}}) {
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(run_pitch(std::string("match --log ") + p("m.rcg") + " " + c.arg, p("o"), p("e"), 30), 2) << c.arg;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10)) << c.arg;
    const std::string err = text_of(p("e"));
    EXPECT_NE(err.find(c.key), std::string::npos) << c.arg << ": " << err;
    EXPECT_NE(err.find(c.value), std::string::npos) << c.arg << ": " << err;
    EXPECT_FALSE(fs::exists(path("m.rcg"))) << c.arg;
    EXPECT_FALSE(fs::exists(path("incomplete-m.rcg"))) << c.arg;
  }
}

TEST_F(MatchBadInput, AMegabyteKeyIsRefusedAtOnceAndNotEchoedWhole) {
  fs::create_directories(path("conf"));
  const fs::path configs = fs::path(PITCH_SOURCE_DIR) / "configs";
  fs::copy_file(configs / "server.conf", path("conf") / "server.conf");
  fs::copy_file(configs / "player.conf", path("conf") / "player.conf");
  int lines = 0;
  {
    std::ifstream in(path("conf") / "server.conf");
    for (std::string l; std::getline(in, l);) ++lines;
  }
  std::ofstream(path("conf") / "server.conf", std::ios::app) << "server::" << std::string(1 << 20, 'x') << " = 1\n";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(run_pitch("match --config-dir " + p("conf") + " --log " + p("m.rcg"), p("o"), p("e"), 30), 2);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  const std::string err = text_of(p("e"));
  EXPECT_LT(err.size(), 1000u) << err.size();
  EXPECT_NE(err.find("server.conf:" + std::to_string(lines + 1)), std::string::npos) << err.substr(0, 300);
  EXPECT_NE(err.find("unknown parameter"), std::string::npos) << err.substr(0, 300);
}

TEST_F(MatchBadInput, EveryZeroIsRefused) {
  EXPECT_EQ(run_pitch("match --frames " + p("f") + " --every 0 --log " + p("m.rcg") + kShort, p("o"), p("e"), 30), 2);
  EXPECT_NE(text_of(p("e")).find("--every 0"), std::string::npos) << text_of(p("e"));
  EXPECT_FALSE(fs::exists(path("m.rcg")));
}

TEST_F(MatchBadInput, ASpecialFileAsTheLogIsRefused) {
  ASSERT_EQ(::mknod(p("null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  EXPECT_EQ(run_pitch("match --log " + p("null") + kShort, p("o"), p("e")), 2);
  EXPECT_NE(text_of(p("e")).find(p("null") + ": exists and is a character device"), std::string::npos)
      << text_of(p("e"));
  struct stat st {};
  ASSERT_EQ(::stat(p("null").c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(fs::exists(path("incomplete-null")));
}

TEST_F(MatchBadInput, ALogThatCannotBeWrittenIsRemoved) {
  // A file-size limit of 200 KB stands in for a full disk: the log's writes fail (EFBIG).
  EXPECT_EQ(run_pitch("match --log " + p("m.rcg") + kShort, p("o"), p("e"), 60, "trap \"\" XFSZ; ulimit -f 200; "), 1)
      << text_of(p("e"));
  EXPECT_NE(text_of(p("e")).find("the partial file was removed"), std::string::npos) << text_of(p("e"));
  EXPECT_FALSE(fs::exists(path("incomplete-m.rcg")));
  EXPECT_FALSE(fs::exists(path("m.rcg")));
}

TEST_F(MatchBadInput, CyclesUpToTheLargestIntAreRead) {
  const std::string log = std::string(PITCH_TEST_DATA) + "/rcg/helios-vs-helios-600cycles.rcg.gz";
  EXPECT_EQ(run_pitch("render " + log + " --cycles 1:2147483647:2147483647 --size 320x208 --out " + p("f"), p("o"),
                      p("e")),
            0)
      << text_of(p("e"));
  EXPECT_EQ(text_of(p("e")).find("--cycles"), std::string::npos) << text_of(p("e"));
  EXPECT_EQ(run_pitch("render " + log + " --cycles 0:2147483648 --out " + p("g"), p("o"), p("e")), 2);
  EXPECT_NE(text_of(p("e")).find("the last cycle '2147483648' is above 2147483647"), std::string::npos)
      << text_of(p("e"));
}

}  // namespace
