// `pitch batch` and `pitch merge` end to end through the binary: rows, progress lines,
// summary table and JSON, CSV, shards merged, Ctrl-C then --resume, and exit code 2 with
// file/line/key for malformed result files.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/pitch_binary.hpp"
#include "tests/support/test_files.hpp"
#include "tools/batch/batch_row.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

using pitch::testing::pitch_binary;
using pitch::testing::run_pitch;
const char* const kShort = pitch::testing::kShortMatch;

std::string text_of(const fs::path& p) { return pitch::testing::read_text(p.string()); }

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

nlohmann::json without_times(nlohmann::json j) {
  j.erase("wall_s");
  j.erase("cpu_s");
  return j;
}

class BatchBinary : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(pitch_binary())) << pitch_binary() << " is missing: build the pitch_bin target";
    dir = std::make_unique<TempDir>("pitch_batch_bin");
  }
  std::string path(const std::string& leaf) const { return (dir->path / leaf).string(); }
  std::unique_ptr<TempDir> dir;
};

TEST_F(BatchBinary, PlaysWritesAndSummarizes) {
  const int rc = run_pitch("batch --matches 4 --jobs 2 --seed 5 --out " + path("r.jsonl") + " --csv " + path("r.csv") +
                               " --summary-json " + path("s.json") + kShort,
                           path("out.txt"), path("err.txt"));
  ASSERT_EQ(rc, 0) << text_of(path("err.txt"));
  const std::string out = text_of(path("out.txt")), err = text_of(path("err.txt"));
  EXPECT_NE(out.find("team A wins / draws / losses"), std::string::npos) << out;
  EXPECT_NE(out.find("95% Wilson ["), std::string::npos) << out;
  EXPECT_NE(out.find("95% t ["), std::string::npos) << out;
  // Not a terminal: one plain progress line per match.
  EXPECT_EQ(count_lines(err), 4) << err;
  EXPECT_NE(err.find("batch: 4/4"), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos);
  EXPECT_EQ(count_lines(text_of(path("r.jsonl"))), 5);
  EXPECT_EQ(count_lines(text_of(path("r.csv"))), 5);
  const auto summary = nlohmann::json::parse(text_of(path("s.json")));
  EXPECT_EQ(summary["n"], 4);
  EXPECT_EQ(summary["wins"].get<int>() + summary["draws"].get<int>() + summary["losses"].get<int>(), 4);

  // The shards of the same run, merged, give the same summary.
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(run_pitch("batch --matches 4 --jobs 1 --seed 5 --shard " + std::to_string(k) + "/2 --out " +
                            path("s" + std::to_string(k) + ".jsonl") + kShort,
                        path("o.txt"), path("e.txt")),
              0)
        << text_of(path("e.txt"));
  }
  ASSERT_EQ(run_pitch("merge " + path("s1.jsonl") + " " + path("s2.jsonl") + " --json", path("m.txt"), path("e.txt")),
            0)
      << text_of(path("e.txt"));
  EXPECT_EQ(without_times(nlohmann::json::parse(text_of(path("m.txt")))), without_times(summary));
  // The merged table equals the one run's table up to the measured line.
  ASSERT_EQ(run_pitch("merge " + path("s2.jsonl") + " " + path("s1.jsonl"), path("t.txt"), path("e.txt")), 0);
  const std::string table = text_of(path("t.txt"));
  EXPECT_EQ(table.substr(0, table.find("  cycles per match")), out.substr(0, out.find("  cycles per match")));

  // The same shard twice: a duplicate, exit 2, naming both places.
  EXPECT_EQ(run_pitch("merge " + path("s1.jsonl") + " " + path("s1.jsonl"), path("t.txt"), path("e.txt")), 2);
  EXPECT_NE(text_of(path("e.txt")).find("s1.jsonl:2: key 'index': duplicate index"), std::string::npos)
      << text_of(path("e.txt"));
  // The existing results file is not overwritten.
  EXPECT_EQ(run_pitch("batch --matches 4 --seed 5 --out " + path("r.jsonl") + kShort, path("o.txt"), path("e.txt")),
            2);
  EXPECT_NE(text_of(path("e.txt")).find("already exists"), std::string::npos);
}

TEST_F(BatchBinary, MalformedResultsExitTwoNamingFileLineAndKey) {
  ASSERT_EQ(run_pitch("batch --matches 2 --jobs 1 --out " + path("r.jsonl") + kShort, path("o.txt"), path("e.txt")), 0);
  std::istringstream in(text_of(path("r.jsonl")));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  nlohmann::json j = nlohmann::json::parse(row);
  j.erase("shots");
  std::ofstream(path("bad.jsonl")) << header << "\n" << j.dump() << "\n";
  EXPECT_EQ(run_pitch("merge " + path("bad.jsonl"), path("o.txt"), path("e.txt")), 2);
  EXPECT_NE(text_of(path("e.txt")).find(path("bad.jsonl") + ":2: key 'shots': missing"), std::string::npos)
      << text_of(path("e.txt"));
  std::ofstream(path("bad2.jsonl")) << header << "\nnot json\n";
  EXPECT_EQ(run_pitch("merge " + path("bad2.jsonl"), path("o.txt"), path("e.txt")), 2);
  EXPECT_NE(text_of(path("e.txt")).find(path("bad2.jsonl") + ":2: bad JSON"), std::string::npos);
  EXPECT_EQ(run_pitch("batch --matches 2 --left nobody --out " + path("x.jsonl"), path("o.txt"), path("e.txt")), 2);
  EXPECT_NE(text_of(path("e.txt")).find("nobody"), std::string::npos);
  EXPECT_EQ(run_pitch("batch --matches 2 --shard 3/2 --out " + path("x.jsonl"), path("o.txt"), path("e.txt")), 2);
  EXPECT_EQ(run_pitch("batch --matches 2 stray --out " + path("x.jsonl"), path("o.txt"), path("e.txt")), 2);
}

TEST_F(BatchBinary, InterruptThenResumeEqualsOneRun) {
  // Enough matches that the signal, sent as soon as the first row is on disk, always lands
  // mid-run: the ~14 matches still to play take far longer than the 2 ms polling step.
  constexpr int kMatches = 16;
  const std::string args = " --matches " + std::to_string(kMatches) + " --jobs 1 --seed 9" + kShort;
  ASSERT_EQ(run_pitch("batch --out " + path("full.jsonl") + args, path("o.txt"), path("e.txt")), 0);

  // Start a run, send SIGINT once its first row is on disk.
  const std::string out = path("cut.jsonl");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cmd = "exec " + pitch_binary().string() + " batch --out " + out + args + " >" + path("co.txt") +
                            " 2>" + path("ce.txt");
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool first_row = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!first_row && std::chrono::steady_clock::now() < deadline) {
    first_row = fs::exists(out) && count_lines(text_of(out)) >= 2;
    if (!first_row) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(first_row) << "no row written within 60 s: " << text_of(path("ce.txt"));
  ASSERT_TRUE(WIFEXITED(status));
  // Stopped mid-run: exit 130, the resume hint, and some matches left to play.
  EXPECT_EQ(WEXITSTATUS(status), 130) << text_of(path("ce.txt"));
  EXPECT_NE(text_of(path("ce.txt")).find("--resume"), std::string::npos) << text_of(path("ce.txt"));
  EXPECT_LT(count_lines(text_of(out)) - 1, kMatches);
  // Every line on disk is complete.
  EXPECT_NO_THROW(pitch::read_results(out, false));

  ASSERT_EQ(run_pitch("batch --resume --out " + out + args, path("o.txt"), path("e.txt")), 0) << text_of(path("e.txt"));
  auto full = pitch::read_results(path("full.jsonl"), false).rows;
  auto resumed = pitch::read_results(out, false).rows;
  ASSERT_EQ(resumed.size(), full.size());
  auto by_index = [](auto& v) { std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.index < b.index; }); };
  by_index(full);
  by_index(resumed);
  for (std::size_t i = 0; i < full.size(); ++i) EXPECT_TRUE(full[i].same_match(resumed[i])) << i;
}

}  // namespace
