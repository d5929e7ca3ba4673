// `pitch conform` on damaged traces, through the binary: a cycle row without one of the
// keys the format always holds is an input error (exit 2) naming FILE:LINE and the key,
// never PASS on fewer comparisons, nor FAIL rows.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(PITCH_TEST_DATA) + "/conform/";

fs::path pitch_binary() {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
}

struct ConformRun {
  int rc = -1;
  std::string out, err;
};

ConformRun conform(const std::string& file) {
  // Files of their own: ctest runs the tests of this file at the same time, in processes of
  // their own.
  const fs::path dir = fs::path(::testing::TempDir());
  const std::string tag = std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                          std::to_string(::getpid()) + "_" + fs::path(file).stem().string();
  const fs::path out = dir / ("conform_damaged_out_" + tag + ".txt"), err = dir / ("conform_damaged_err_" + tag + ".txt");
  const std::string cmd = pitch_binary().string() + " conform " + file + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  ConformRun r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = read(out);
  r.err = read(err);
  return r;
}

TEST(ConformDamaged, TheUndamagedTracePasses) {
  const ConformRun r = conform(kData + "tiny_roll.jsonl");
  EXPECT_EQ(r.rc, 0) << r.out << r.err;
}

TEST(ConformDamaged, AMissingKeyIsAnInputErrorNamingFileLineAndKey) {
  for (const char* key : {"players", "ball", "received", "server_log_key", "commands"}) {
    const std::string file = kData + "damaged_no_" + key + ".jsonl";
    const ConformRun r = conform(file);
    EXPECT_EQ(r.rc, 2) << key << ": " << r.out << r.err;
    EXPECT_NE(r.err.find(file + ":4: " + key + ": missing"), std::string::npos) << key << ": " << r.err;
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << key << ": " << r.out;
    EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << key << ": " << r.out;
  }
}

TEST(ConformDamaged, ANumberBeyondDoubleNamesFileAndLine) {
  const std::string file = kData + "damaged_huge_number.jsonl";
  const ConformRun r = conform(file);
  EXPECT_EQ(r.rc, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(file + ":4: "), std::string::npos) << r.err;
}

}  // namespace
