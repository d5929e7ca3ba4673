// Bad input to `pitch batch`, `merge` and `report`, through the binary: rows of another run,
// seeds that are not seeds, numbers beyond double, headers of huge runs, runs too big to
// size up front, and outputs that are special files.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/pitch_binary.hpp"
#include "tests/support/sanitizers.hpp"
#include "tests/support/test_files.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

using pitch::testing::pitch_binary;
using pitch::testing::run_pitch;
const char* const kShort = pitch::testing::kShortMatch;

std::string text_of(const fs::path& p) { return pitch::testing::read_text(p.string()); }

std::vector<std::string> lines_of(const fs::path& p) {
  std::istringstream in(text_of(p));
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void write_lines(const fs::path& p, const std::vector<std::string>& lines) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
}

class BatchBadInput : public pitch::testing::BinaryTest {
 protected:
  BatchBadInput() : BinaryTest("pitch_batch_bad") {}
};

TEST_F(BatchBadInput, RowsOfAnotherRunAreRefusedNamingFileLineAndSeed) {
  ASSERT_EQ(run_pitch("batch --matches 2 --jobs 1 --seed 7 --out " + p("r7.jsonl") + kShort, p("o"), p("e")), 0)
      << text_of(p("e"));
  ASSERT_EQ(run_pitch("batch --matches 2 --jobs 1 --seed 9 --out " + p("r9.jsonl") + kShort, p("o"), p("e")), 0)
      << text_of(p("e"));
  const auto r7 = lines_of(path("r7.jsonl"));
  const auto r9 = lines_of(path("r9.jsonl"));
  ASSERT_EQ(r7.size(), 3u);
  ASSERT_EQ(r9.size(), 3u);

  // A --seed 9 row inside a --seed 7 file.
  write_lines(path("mixed.jsonl"), {r7[0], r7[1], r9[2]});
  for (const std::string& cmd : std::vector<std::string>{"merge", "report --png " + p("mixed.png")}) {
    EXPECT_EQ(run_pitch(cmd + " " + p("mixed.jsonl"), p("o"), p("e")), 2) << cmd;
    EXPECT_NE(text_of(p("e")).find(p("mixed.jsonl") + ":3: key 'seed'"), std::string::npos) << text_of(p("e"));
  }
  EXPECT_FALSE(fs::exists(path("mixed.png")));

  // A --seed 9 header over --seed 7 rows.
  nlohmann::json h = nlohmann::json::parse(r9[0]);
  write_lines(path("header9.jsonl"), {h.dump(), r7[1], r7[2]});
  EXPECT_EQ(run_pitch("merge " + p("header9.jsonl"), p("o"), p("e")), 2);
  EXPECT_NE(text_of(p("e")).find(p("header9.jsonl") + ":2: key 'seed'"), std::string::npos) << text_of(p("e"));

  // --resume of the --seed 7 run over a file holding a --seed 9 row: refused, file untouched.
  write_lines(path("resume.jsonl"), {r7[0], r9[2]});
  const std::string before = text_of(path("resume.jsonl"));
  EXPECT_EQ(run_pitch("batch --resume --matches 2 --jobs 1 --seed 7 --out " + p("resume.jsonl") + kShort, p("o"),
                      p("e")),
            2);
  EXPECT_NE(text_of(p("e")).find(p("resume.jsonl") + ":2: key 'seed'"), std::string::npos) << text_of(p("e"));
  EXPECT_EQ(text_of(path("resume.jsonl")), before);
}

TEST_F(BatchBadInput, SeedsThatAreNotSeedsAreRefused) {
  for (const char* seed : {"-1", "18446744073709551616", "1e23", "7x", ""}) {
    EXPECT_EQ(run_pitch(std::string("batch --matches 1 --seed '") + seed + "' --out " + p("s.jsonl") + kShort, p("o"),
                        p("e")),
              2)
        << seed;
    EXPECT_NE(text_of(p("e")).find("is not a seed"), std::string::npos) << seed << ": " << text_of(p("e"));
    EXPECT_FALSE(fs::exists(path("s.jsonl"))) << seed;
    EXPECT_EQ(run_pitch(std::string("match --seed '") + seed + "' --log " + p("m.rcg") + kShort, p("o"), p("e")), 2)
        << seed;
    EXPECT_NE(text_of(p("e")).find("is not a seed"), std::string::npos) << seed << ": " << text_of(p("e"));
  }
}

TEST_F(BatchBadInput, NumberBeyondDoubleNamesFileAndLine) {
  ASSERT_EQ(run_pitch("batch --matches 1 --jobs 1 --out " + p("r.jsonl") + kShort, p("o"), p("e")), 0);
  auto lines = lines_of(path("r.jsonl"));
  const std::size_t at = lines[1].find("\"wall_s\":");
  ASSERT_NE(at, std::string::npos);
  lines[1] = lines[1].substr(0, at) + "\"wall_s\":1e400," + lines[1].substr(lines[1].find(',', at) + 1);
  write_lines(path("huge.jsonl"), lines);
  EXPECT_EQ(run_pitch("merge " + p("huge.jsonl"), p("o"), p("e")), 2);
  EXPECT_NE(text_of(p("e")).find(p("huge.jsonl") + ":2:"), std::string::npos) << text_of(p("e"));
}

TEST_F(BatchBadInput, MergeReadsTheHeadersBatchWrites) {
  ASSERT_EQ(run_pitch("batch --matches 2 --jobs 1 --out " + p("r.jsonl") + kShort, p("o"), p("e")), 0);
  auto lines = lines_of(path("r.jsonl"));
  nlohmann::json h = nlohmann::json::parse(lines[0]);
  h["matches"] = 2000000000;  // batch takes --matches up to 2147483647
  lines[0] = h.dump();
  write_lines(path("big.jsonl"), lines);
  EXPECT_EQ(run_pitch("merge " + p("big.jsonl"), p("o"), p("e")), 0) << text_of(p("e"));
  EXPECT_NE(text_of(p("e")).find("1999999998 of the run's 2000000000 matches"), std::string::npos) << text_of(p("e"));
  h["matches"] = 2147483648LL;
  lines[0] = h.dump();
  write_lines(path("bigger.jsonl"), lines);
  EXPECT_EQ(run_pitch("merge " + p("bigger.jsonl"), p("o"), p("e")), 2);
  EXPECT_NE(text_of(p("e")).find(":1: key 'matches': out of range"), std::string::npos) << text_of(p("e"));
}

TEST_F(BatchBadInput, TheLargestRunStartsWithoutSizingItsRows) {
  // With 2^31 - 1 matches nothing may be sized by --matches: under a 3 GB address-space limit
  // the first row is written, then SIGINT stops the run as usual. (Sanitized, the limit is
  // ASan's: no allocation over 3 GB, and the process killed once it holds 3 GB.)
  const std::string out = p("huge.jsonl");
  const std::string limit =
      pitch::testing::kAddressSanitizer
          ? "ASAN_OPTIONS=\"$ASAN_OPTIONS:max_allocation_size_mb=3000:hard_rss_limit_mb=3000:allocator_may_return_null=0\" "
          : "ulimit -v 3000000; ";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = limit + "exec " + pitch_binary().string() +
                            " batch --matches 2147483647 --jobs 1 --out " + out + kShort + " >" + p("co") + " 2>" +
                            p("ce");
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool first_row = false, exited = false;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!first_row && !exited && std::chrono::steady_clock::now() < deadline) {
    first_row = fs::exists(out) && lines_of(out).size() >= 2;
    exited = waitpid(pid, &status, WNOHANG) == pid;
    if (!first_row && !exited) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!exited) {
    kill(pid, SIGINT);
    waitpid(pid, &status, 0);
  }
  EXPECT_TRUE(first_row) << text_of(p("ce"));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << text_of(p("ce"));
}

TEST_F(BatchBadInput, ASpecialFileIsNotReplacedByTheReport) {
  ASSERT_EQ(run_pitch("batch --matches 2 --jobs 1 --out " + p("r.jsonl") + kShort, p("o"), p("e")), 0);
  ASSERT_EQ(::mknod(p("null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << "mknod needs root";
  EXPECT_EQ(run_pitch("report " + p("r.jsonl") + " --png " + p("null"), p("o"), p("e")), 1);
  EXPECT_NE(text_of(p("e")).find(p("null") + ": exists and is a character device"), std::string::npos)
      << text_of(p("e"));
  struct stat st {};
  ASSERT_EQ(::stat(p("null").c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(fs::exists(p("null") + ".tmp"));
  // --csv of merge likewise.
  ASSERT_EQ(::mkfifo(p("fifo").c_str(), 0644), 0);
  EXPECT_EQ(run_pitch("merge " + p("r.jsonl") + " --csv " + p("fifo"), p("o"), p("e")), 1);
  EXPECT_NE(text_of(p("e")).find(p("fifo") + ": exists and is a FIFO"), std::string::npos) << text_of(p("e"));
  ASSERT_EQ(::stat(p("fifo").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

}  // namespace
