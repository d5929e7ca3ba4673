// `pitch conform` on damaged traces, through the binary: a cycle row without one of the
// keys the format always holds is an input error (exit 2) naming FILE:LINE and the key,
// never PASS on fewer comparisons, nor FAIL rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/pitch_binary.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(PITCH_TEST_DATA) + "/conform/";

struct ConformRun {
  int rc = -1;
  std::string out, err;
};

ConformRun conform(const std::string& file) {
  const pitch::testing::TempDir dir("pitch_conform_damaged");  // its own: ctest runs tests at once
  const fs::path out = dir.path / "out.txt", err = dir.path / "err.txt";
  ConformRun r;
  r.rc = pitch::testing::run_pitch("conform " + file, out, err);
  r.out = pitch::testing::read_text(out.string());
  r.err = pitch::testing::read_text(err.string());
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
