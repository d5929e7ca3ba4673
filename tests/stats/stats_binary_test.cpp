// `pitch stats` and `pitch stats --compare` end to end through the binary, on short batches
// played once for the suite: rows in the order given whatever --jobs, a damaged and a missing
// log reported with file:line and skipped (exit 2), CSV, the summary; two batches of the same
// seeds (no difference), logs against the batch rows of the same matches (no difference), and
// a batch of exhausted players (a weaker setup: its passes differ).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/test_files.hpp"

namespace {

namespace fs = std::filesystem;

// Short matches: two halves of 300 cycles, no extra time, no shoot-out.
const char* kShort = " server::half_time=30 server::nr_extra_halfs=0 server::penalty_shoot_outs=false";
// Players that tire at once: stamina 1500 refilled by 5 a cycle (rcss: 8000 and 45).
const char* kExhausted = " server::stamina_max=1500 server::stamina_inc_max=5";
constexpr int kMatches = 8;

fs::path pitch_binary() {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
}

int run_pitch(const std::string& args, const fs::path& out, const fs::path& err) {
  std::string cmd = pitch_binary().string();
  cmd += ' ';
  cmd += args;
  cmd += " >";
  cmd += out.string();
  cmd += " 2>";
  cmd += err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Words joined by blanks (appending: GCC 12 warns, wrongly, on "literal" + std::string temporaries).
std::string words(std::initializer_list<std::string> parts) {
  std::string out;
  for (const std::string& p : parts) {
    if (!out.empty()) out += ' ';
    out += p;
  }
  return out;
}

std::string text_of(const fs::path& p) { return pitch::testing::read_text(p.string()); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class StatsBinary : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("pitch_stats_bin_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    ASSERT_EQ(run_pitch(words({fmt_batch(11, "a.jsonl"), "--logs", path("logs"), kShort}), *dir_ / "o", *dir_ / "e"), 0)
        << text_of(*dir_ / "e");
    ASSERT_EQ(run_pitch(words({fmt_batch(11, "same.jsonl"), kShort}), *dir_ / "o", *dir_ / "e"), 0);
    ASSERT_EQ(run_pitch(words({fmt_batch(11, "weak.jsonl"), kShort, kExhausted}), *dir_ / "o", *dir_ / "e"), 0);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
  }
  static std::string fmt_batch(int seed, const std::string& out) {
    return words({"batch --matches", std::to_string(kMatches), "--jobs 2 --seed", std::to_string(seed), "--out",
                  path(out)});
  }
  static std::string path(const std::string& leaf) { return (*dir_ / leaf).string(); }
  static std::string log(int index) {
    std::string name = "logs/match-0000";
    name += std::to_string(index);
    name += ".rcg";
    return path(name);
  }
  static std::string all_logs() {
    std::string s;
    for (int i = 0; i < kMatches; ++i) s = words({s, log(i)});
    return s;
  }
  static fs::path* dir_;
};

fs::path* StatsBinary::dir_ = nullptr;

TEST_F(StatsBinary, RowsInOrderDamagedLogsSkippedExitTwo) {
  // A copy of log 0 cut in the middle of its line 500, and a file that does not exist.
  const std::string text = text_of(log(0));
  std::size_t pos = 0;
  for (int line = 1; line < 500; ++line) pos = text.find('\n', pos) + 1;
  {
    std::ofstream out(path("cut.rcg"), std::ios::binary);
    out << text.substr(0, pos + 30);
  }
  const std::string inputs = words({log(2), path("cut.rcg"), log(0), path("missing.rcg"), log(1)});
  const int rc = run_pitch(words({"stats", inputs, "--jobs 2 --out", path("rows2.jsonl"), "--csv", path("rows.csv")}),
                           path("out.txt"), path("err.txt"));
  const std::string err = text_of(path("err.txt")), out = text_of(path("out.txt"));
  EXPECT_EQ(rc, 2) << err;
  EXPECT_NE(err.find(words({path("cut.rcg")}).append(":500: ")), std::string::npos) << err;
  EXPECT_NE(err.find(words({path("missing.rcg")}).append(":0: cannot open")), std::string::npos) << err;
  EXPECT_NE(err.find("(skipped)"), std::string::npos) << err;
  EXPECT_NE(err.find("2 of 5 logs could not be read or used"), std::string::npos) << err;
  // The summary goes to stdout when the rows go to a file.
  EXPECT_NE(out.find("pitch stats: 3 matches"), std::string::npos) << out;
  EXPECT_NE(out.find("passes_attempted_l"), std::string::npos) << out;
  const auto rows = lines_of(text_of(path("rows2.jsonl")));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> order{log(2), log(0), log(1)};
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(nlohmann::json::parse(rows[k])["log"], order[k]);
  EXPECT_EQ(lines_of(text_of(path("rows.csv"))).size(), 4u);
  // One thread: the same rows.
  ASSERT_EQ(
      run_pitch(words({"stats", inputs, "--jobs 1 --out", path("rows1.jsonl")}), path("out.txt"), path("err.txt")), 2);
  EXPECT_EQ(text_of(path("rows1.jsonl")), text_of(path("rows2.jsonl")));
}

TEST_F(StatsBinary, RowsEqualTheBatchRowsAndStdoutIsJsonLines) {
  ASSERT_EQ(run_pitch(words({"stats", all_logs()}), path("out.txt"), path("err.txt")), 0) << text_of(path("err.txt"));
  const auto rows = lines_of(text_of(path("out.txt")));
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kMatches));
  EXPECT_NE(text_of(path("err.txt")).find("pitch stats: 8 matches"), std::string::npos);
  const auto batch = lines_of(text_of(path("a.jsonl")));
  ASSERT_EQ(batch.size(), static_cast<std::size_t>(kMatches) + 1);
  for (std::size_t k = 1; k < batch.size(); ++k) {
    const nlohmann::json b = nlohmann::json::parse(batch[k]);
    const nlohmann::json s = nlohmann::json::parse(rows[static_cast<std::size_t>(b["index"].get<int>())]);
    for (const char* key : {"left", "right", "score", "penalty_score", "penalties", "shots", "possession",
                            "possession_cycles", "passes", "offsides", "fouls", "yellow_cards", "red_cards",
                            "corner_kicks", "free_kicks", "play_on_cycles", "cycles"})
      EXPECT_EQ(s[key], b[key]) << key << " of match " << b["index"];
  }
}

TEST_F(StatsBinary, ProgressLinesOnManyLogs) {
  // 20 logs (one log named 20 times): not a terminal, so one line per tenth on stderr.
  std::string twenty;
  for (int i = 0; i < 20; ++i) twenty = words({twenty, log(0)});
  ASSERT_EQ(run_pitch(words({"stats", twenty, "--out", path("twenty.jsonl")}), path("out.txt"), path("err.txt")), 0);
  const std::string err = text_of(path("err.txt"));
  int progress = 0;
  for (const std::string& line : lines_of(err))
    progress += line.rfind("pitch stats: ", 0) == 0 && line.find("/20 logs") != std::string::npos;
  EXPECT_EQ(progress, 10) << err;
  EXPECT_NE(err.find("pitch stats: 20/20 logs"), std::string::npos) << err;
  EXPECT_EQ(lines_of(text_of(path("twenty.jsonl"))).size(), 20u);
  ASSERT_EQ(run_pitch(words({"stats -q", twenty, "--out", path("twenty.jsonl")}), path("out.txt"), path("err.txt")), 0);
  EXPECT_EQ(text_of(path("err.txt")), "");
}

TEST_F(StatsBinary, CompareSameSeedsFindsNoDifference) {
  ASSERT_EQ(run_pitch(words({"stats --compare", path("a.jsonl"), "--", path("same.jsonl")}), path("out.txt"),
                      path("err.txt")),
            0)
      << text_of(path("err.txt"));
  const std::string out = text_of(path("out.txt"));
  EXPECT_NE(out.find("A 8 matches, B 8 matches"), std::string::npos) << out;
  EXPECT_NE(out.find("Welch: none; Mann–Whitney: none"), std::string::npos) << out;
  // The logs against the batch rows of the same matches: the same, and the log-only
  // statistics are named as not compared.
  ASSERT_EQ(
      run_pitch(words({"stats --compare", all_logs(), "--", path("a.jsonl")}), path("out.txt"), path("err.txt")), 0)
      << text_of(path("err.txt"));
  const std::string logs_vs_rows = text_of(path("out.txt"));
  EXPECT_NE(logs_vs_rows.find("Welch: none; Mann–Whitney: none"), std::string::npos) << logs_vs_rows;
  EXPECT_NE(logs_vs_rows.find("not in both sets (not compared): passes_attempted_l"), std::string::npos)
      << logs_vs_rows;
}

TEST_F(StatsBinary, CompareAWeakerSetupFindsItsPasses) {
  ASSERT_EQ(run_pitch(words({"stats --compare", path("a.jsonl"), "--", path("weak.jsonl")}), path("out.txt"),
                      path("err.txt")),
            0)
      << text_of(path("err.txt"));
  const std::string out = text_of(path("out.txt"));
  const std::size_t line = out.find("differ at");
  ASSERT_NE(line, std::string::npos) << out;
  const std::string verdict = out.substr(line);
  EXPECT_NE(verdict.find("Welch: passes_l, passes_r"), std::string::npos) << out;
  EXPECT_NE(verdict.find("Mann–Whitney: passes_l, passes_r"), std::string::npos) << out;
  // From one team's view (chaser plays both sides: the left one is taken).
  ASSERT_EQ(run_pitch(words({"stats --team chaser --compare", path("a.jsonl"), "--", path("weak.jsonl")}),
                      path("out.txt"), path("err.txt")),
            0);
  EXPECT_NE(text_of(path("out.txt")).find("passes_team"), std::string::npos);
  // A team that played in no match: every input is reported, exit 2.
  EXPECT_EQ(run_pitch(words({"stats --team nobody --compare", path("a.jsonl"), "--", path("weak.jsonl")}),
                      path("out.txt"), path("err.txt")),
            2);
  EXPECT_NE(text_of(path("err.txt")).find("a.jsonl:2: team 'nobody' played neither side"), std::string::npos)
      << text_of(path("err.txt"));
  // Set B missing.
  EXPECT_EQ(run_pitch(words({"stats --compare", path("a.jsonl")}), path("out.txt"), path("err.txt")), 2);
}

}  // namespace
