// The batch runner: seeds, shards, rows independent of --jobs, stop and resume (also after
// a cut-off last line), merged shards equal one run, and malformed results files.
#include "tools/batch/batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/test_files.hpp"
#include "tools/batch/batch_stats.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::testing::TempDir;

// Short matches: two halves of 60 cycles, no extra time, no shoot-out.
pitch::BatchConfig short_run(const fs::path& out, int matches, int jobs) {
  pitch::BatchConfig c;
  c.run.seed = 20261213;
  c.run.matches = matches;
  c.run.overrides = {"server::half_time=6", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  c.jobs = jobs;
  c.out = out.string();
  return c;
}

std::vector<pitch::MatchRow> by_index(std::vector<pitch::MatchRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  return rows;
}

void expect_same_rows(const std::vector<pitch::MatchRow>& a_in, const std::vector<pitch::MatchRow>& b_in) {
  const auto a = by_index(a_in), b = by_index(b_in);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(a[i].same_match(b[i])) << pitch::row_line(a[i]) << "\n" << pitch::row_line(b[i]);
}

std::string read_all(const fs::path& p) { return pitch::testing::read_text(p.string()); }

void write_all(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The summary JSON without the measured times.
nlohmann::json summary_without_times(const pitch::BatchSummary& s) {
  nlohmann::json j = nlohmann::json::parse(pitch::summary_json(s));
  j.erase("wall_s");
  j.erase("cpu_s");
  return j;
}

TEST(BatchSeeds, SplitMix64OfTheRunSeedAndIndex) {
  // The reference SplitMix64 (Vigna) seeded 1234567 outputs 6457827717110365317,
  // 3203168211198807973, 9817491932198370423; the other values from the same Python code.
  EXPECT_EQ(pitch::match_seed(1234567, 0), 6457827717110365317ull);
  EXPECT_EQ(pitch::match_seed(1234567, 1), 3203168211198807973ull);
  EXPECT_EQ(pitch::match_seed(1234567, 2), 9817491932198370423ull);
  EXPECT_EQ(pitch::match_seed(1, 0), 10451216379200822465ull);
  EXPECT_EQ(pitch::match_seed(0, 0), 16294208416658607535ull);
  EXPECT_EQ(pitch::match_seed(~0ull, 41), 12881119797704222842ull);
}

TEST(BatchShards, DisjointAndCovering) {
  std::multiset<int> seen;
  for (int k = 1; k <= 3; ++k)
    for (int i : pitch::shard_indices(10, pitch::Shard{k, 3})) seen.insert(i);
  EXPECT_EQ(seen.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(seen.count(i), 1u) << i;
  EXPECT_EQ(pitch::shard_indices(10, pitch::Shard{2, 3}), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(pitch::parse_shard("2/8"), (pitch::Shard{2, 8}));
  EXPECT_THROW(pitch::parse_shard("0/8"), std::invalid_argument);
  EXPECT_THROW(pitch::parse_shard("9/8"), std::invalid_argument);
  EXPECT_THROW(pitch::parse_shard("2-8"), std::invalid_argument);
}

TEST(BatchRun, RowsDoNotDependOnJobs) {
  const TempDir dir("pitch_batch");
  const auto one = pitch::run_batch(short_run(dir.path / "one.jsonl", 6, 1));
  const auto two = pitch::run_batch(short_run(dir.path / "two.jsonl", 6, 2));
  EXPECT_EQ(one.played, 6);
  EXPECT_EQ(two.played, 6);
  expect_same_rows(one.rows, two.rows);
  // What the file holds is what the run returned.
  expect_same_rows(pitch::read_results((dir.path / "two.jsonl").string(), false).rows, two.rows);
  const auto rows = by_index(one.rows);
  for (int i = 0; i < 6; ++i) {
    const auto& r = rows[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.seed, pitch::match_seed(20261213, i));
    EXPECT_EQ(r.a_left, i % 2 == 0);
    EXPECT_EQ(r.cycles, 120);
    EXPECT_GT(r.cpu_s, 0.0);
    EXPECT_EQ(r.stats.team[0].goals, r.score[0]);
  }
  // Another seed gives other matches.
  auto other = short_run(dir.path / "other.jsonl", 2, 1);
  other.run.seed = 7;
  const auto o = pitch::run_batch(other);
  EXPECT_NE(by_index(o.rows)[0].seed, rows[0].seed);
}

// The planning team too: its matches do not depend on the worker threads (its planners keep
// nothing from one decision to the next that another thread could change).
TEST(BatchRun, MaxqRowsDoNotDependOnJobs) {
  const TempDir dir("pitch_batch_maxq");
  auto config = [&](const char* name, int jobs) {
    pitch::BatchConfig c = short_run(dir.path / name, 4, jobs);
    c.run.team_a = "maxq";
    c.run.team_b = "maxq:search=maxq-op,depth=2";
    return c;
  };
  const auto one = pitch::run_batch(config("one.jsonl", 1));
  const auto two = pitch::run_batch(config("two.jsonl", 2));
  expect_same_rows(one.rows, two.rows);
  int passes = 0;
  for (const auto& r : one.rows) passes += r.stats.team[0].passes + r.stats.team[1].passes;
  EXPECT_GT(passes, 0);  // the planners played the ball
}

TEST(BatchRun, StoppedThenResumedEqualsOneRun) {
  const TempDir dir("pitch_batch");
  const auto full = pitch::run_batch(short_run(dir.path / "full.jsonl", 7, 2));
  for (int jobs : {1, 2}) {
    const fs::path out = dir.path / ("part" + std::to_string(jobs) + ".jsonl");
    std::atomic<bool> stop{false};
    // A stop request after the second row: no new matches; the running ones are written.
    const auto first = pitch::run_batch(
        short_run(out, 7, jobs), [&](const pitch::MatchRow&, int done, int) { if (done == 2) stop = true; }, &stop);
    EXPECT_TRUE(first.stopped);
    EXPECT_GE(first.played, 2);
    EXPECT_LE(first.played, 2 + jobs - 1);
    EXPECT_EQ(pitch::read_results(out.string(), false).rows.size(), static_cast<std::size_t>(first.played));
    auto again = short_run(out, 7, jobs);
    again.resume = true;
    const auto second = pitch::run_batch(again);
    EXPECT_EQ(second.resumed, first.played);
    EXPECT_EQ(second.played, 7 - first.played);
    EXPECT_FALSE(second.stopped);
    expect_same_rows(second.rows, full.rows);
    expect_same_rows(pitch::read_results(out.string(), false).rows, full.rows);
    // Resuming a finished run plays nothing.
    const auto third = pitch::run_batch(again);
    EXPECT_EQ(third.played, 0);
    EXPECT_EQ(third.resumed, 7);
  }
}

TEST(BatchRun, ResultsTextInMemoryReadsAsTheFileWould) {
  // parse_results (the fuzz target's entry) gives read_results' rows, and the same errors.
  const TempDir dir("pitch_batch");
  const fs::path path = dir.path / "r.jsonl";
  pitch::run_batch(short_run(path, 2, 1));
  const std::string text = read_all(path);
  const pitch::ResultsFile file = pitch::read_results(path.string(), false);
  const pitch::ResultsFile mem = pitch::parse_results(text, "mem.jsonl", false);
  EXPECT_EQ(mem.run, file.run);
  expect_same_rows(mem.rows, file.rows);
  EXPECT_EQ(mem.row_lines, file.row_lines);
  EXPECT_EQ(mem.complete_bytes, text.size());
  const std::string cut = text.substr(0, text.size() - 10);
  EXPECT_TRUE(pitch::parse_results(cut, "mem.jsonl", true).truncated_tail);
  try {
    pitch::parse_results(cut, "mem.jsonl", false);
    ADD_FAILURE() << "no error";
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("mem.jsonl:3: the last line is incomplete"), std::string::npos) << e.what();
  }
}

TEST(BatchRun, ACutOffLastLineIsDroppedOnResume) {
  const TempDir dir("pitch_batch");
  const fs::path full_path = dir.path / "full.jsonl";
  const auto full = pitch::run_batch(short_run(full_path, 5, 1));
  const std::vector<std::string> lines = lines_of(read_all(full_path));
  ASSERT_EQ(lines.size(), 6u);
  // A hard kill in the middle of the fourth row's write: header, three rows, half a line.
  const fs::path out = dir.path / "killed.jsonl";
  write_all(out, lines[0] + "\n" + lines[1] + "\n" + lines[2] + "\n" + lines[3] + "\n" +
                     lines[4].substr(0, lines[4].size() / 2));
  // Read strictly, the cut line is an error naming the file and its line.
  try {
    pitch::read_results(out.string(), false);
    ADD_FAILURE() << "no error";
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("killed.jsonl:5: the last line is incomplete"), std::string::npos) << e.what();
  }
  auto again = short_run(out, 5, 2);
  again.resume = true;
  const auto resumed = pitch::run_batch(again);
  EXPECT_TRUE(resumed.dropped_truncated);
  EXPECT_EQ(resumed.resumed, 3);
  EXPECT_EQ(resumed.played, 2);
  expect_same_rows(pitch::read_results(out.string(), false).rows, full.rows);
  const std::vector<std::string> after = lines_of(read_all(out));
  EXPECT_EQ(after.size(), 6u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(after[i], lines[i]);  // the complete rows kept as they were

  // Killed while writing the header itself: --resume starts the run afresh.
  const fs::path header_cut = dir.path / "header.jsonl";
  write_all(header_cut, lines[0].substr(0, 20));
  auto fresh = short_run(header_cut, 5, 2);
  fresh.resume = true;
  const auto restarted = pitch::run_batch(fresh);
  EXPECT_TRUE(restarted.dropped_truncated);
  EXPECT_EQ(restarted.resumed, 0);
  EXPECT_EQ(restarted.played, 5);
  expect_same_rows(pitch::read_results(header_cut.string(), false).rows, full.rows);
}

TEST(BatchRun, RefusesToOverwriteOrToResumeAnotherRun) {
  const TempDir dir("pitch_batch");
  const fs::path out = dir.path / "r.jsonl";
  pitch::run_batch(short_run(out, 2, 1));
  try {
    pitch::run_batch(short_run(out, 2, 1));
    ADD_FAILURE() << "overwrote";
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("already exists; pass --resume"), std::string::npos) << e.what();
  }
  auto other = short_run(out, 2, 1);
  other.resume = true;
  other.run.seed = 99;
  try {
    pitch::run_batch(other);
    ADD_FAILURE() << "resumed another run";
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl:1: key 'seed'"), std::string::npos) << e.what();
  }
  auto sharded = short_run(out, 2, 1);
  sharded.resume = true;
  sharded.run.shard = {1, 2};
  EXPECT_THROW(pitch::run_batch(sharded), pitch::ResultFileError);
  auto unknown = short_run(dir.path / "u.jsonl", 2, 1);
  unknown.run.team_b = "nobody";
  EXPECT_THROW(pitch::run_batch(unknown), pitch::MatchInputError);
  EXPECT_FALSE(fs::exists(dir.path / "u.jsonl"));  // bad input is found before the file is made
}

TEST(BatchRun, MergedShardsEqualOneRun) {
  const TempDir dir("pitch_batch");
  const auto whole = pitch::run_batch(short_run(dir.path / "whole.jsonl", 8, 2));
  std::vector<std::string> files;
  for (int k = 1; k <= 3; ++k) {
    auto c = short_run(dir.path / ("shard" + std::to_string(k) + ".jsonl"), 8, 1);
    c.run.shard = {k, 3};
    const auto part = pitch::run_batch(c);
    for (const auto& r : part.rows) EXPECT_EQ(r.index % 3, k - 1);
    files.push_back(c.out);
  }
  const pitch::MergedResults merged = pitch::merge_results(files);
  EXPECT_TRUE(merged.warnings.empty());
  expect_same_rows(merged.rows, whole.rows);
  const auto whole_run = short_run("", 8, 1).run;
  EXPECT_EQ(summary_without_times(pitch::summarize(merged.run, merged.rows)),
            summary_without_times(pitch::summarize(whole_run, whole.rows)));
  EXPECT_EQ(pitch::format_summary(pitch::summarize(merged.run, merged.rows)).substr(0, 200),
            pitch::format_summary(pitch::summarize(whole_run, whole.rows)).substr(0, 200));

  // A missing shard is reported; the same shard twice is a duplicate naming both places.
  const auto partial = pitch::merge_results({files[0], files[1]});
  ASSERT_EQ(partial.warnings.size(), 1u);
  EXPECT_NE(partial.warnings[0].find("2 of the run's 8 matches are in none of the files (indices 2, 5)"),
            std::string::npos)
      << partial.warnings[0];
  try {
    pitch::merge_results({files[0], files[1], files[0]});
    ADD_FAILURE() << "no error";
  } catch (const pitch::ResultFileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("shard1.jsonl:2: key 'index': duplicate index"), std::string::npos) << m;
    EXPECT_NE(m.find("(also at " + files[0] + ":2)"), std::string::npos) << m;
  }
  // A file of another run.
  auto other = short_run(dir.path / "other.jsonl", 8, 1);
  other.run.overrides.push_back("server::ball_decay=0.9");
  other.run.shard = {3, 3};
  other.run.matches = 8;
  pitch::run_batch(other);
  try {
    pitch::merge_results({files[0], files[1], other.out});
    ADD_FAILURE() << "no error";
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("other.jsonl:1: key 'overrides'"), std::string::npos) << e.what();
  }
}

TEST(BatchRun, LogsAndCsv) {
  const TempDir dir("pitch_batch");
  auto c = short_run(dir.path / "r.jsonl", 3, 2);
  c.logs_dir = (dir.path / "logs").string();
  c.csv = (dir.path / "r.csv").string();
  const auto out = pitch::run_batch(c);
  for (const auto& r : out.rows) {
    EXPECT_EQ(r.log, (dir.path / "logs" / ("match-0000" + std::to_string(r.index) + ".rcg")).string());
    EXPECT_TRUE(fs::exists(r.log)) << r.log;
  }
  const auto csv = lines_of(read_all(dir.path / "r.csv"));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0], pitch::csv_header());
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (std::size_t i = 1; i < csv.size(); ++i) EXPECT_EQ(commas(csv[i]), commas(csv[0])) << csv[i];
  // The logs make no difference to the match.
  const auto plain = pitch::run_batch(short_run(dir.path / "plain.jsonl", 3, 1));
  for (const auto& r : by_index(plain.rows)) {
    const auto it = std::find_if(out.rows.begin(), out.rows.end(), [&](const auto& x) { return x.index == r.index; });
    ASSERT_NE(it, out.rows.end());
    EXPECT_EQ(it->score, r.score);
    EXPECT_EQ(it->stats, r.stats);
  }
}

// --- malformed results files -------------------------------------------------------------

class MalformedResults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::make_unique<TempDir>("pitch_batch");
    const fs::path good = dir->path / "good.jsonl";
    pitch::run_batch(short_run(good, 2, 1));
    lines = lines_of(read_all(good));
    ASSERT_EQ(lines.size(), 3u);
  }
  // Expects read_results of `text` to fail with a message containing `needle`.
  void expect_error(const std::string& text, const std::string& needle) {
    const fs::path p = dir->path / "bad.jsonl";
    write_all(p, text);
    try {
      pitch::read_results(p.string(), false);
      ADD_FAILURE() << "no error for " << text;
    } catch (const pitch::ResultFileError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  std::string with_key(std::size_t line, const std::string& key, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(lines[line]);
    if (value.is_discarded()) j.erase(key);
    else j[key] = value;
    return j.dump();
  }
  std::unique_ptr<TempDir> dir;
  std::vector<std::string> lines;
};

TEST_F(MalformedResults, ErrorsNameFileLineAndKey) {
  const std::string path = (dir->path / "bad.jsonl").string();
  expect_error(lines[0] + "\n" + lines[1] + "\n{\"index\": 1, oops\n", path + ":3: bad JSON");
  expect_error(lines[0] + "\n" + with_key(1, "shots", nlohmann::json(nlohmann::json::value_t::discarded)) + "\n",
               path + ":2: key 'shots': missing");
  expect_error(lines[0] + "\n" + with_key(1, "score", "2-1") + "\n", path + ":2: key 'score': expected [left, right]");
  expect_error(lines[0] + "\n" + with_key(1, "cycles", 1.5) + "\n", path + ":2: key 'cycles': expected an integer");
  expect_error(lines[0] + "\n" + with_key(1, "index", 5) + "\n", path + ":2: key 'index': out of range");
  expect_error(lines[0] + "\n" + with_key(1, "a_side", "middle") + "\n", path + ":2: key 'a_side'");
  expect_error(lines[0] + "\n" + lines[1] + "\n" + lines[1] + "\n", path + ":3: key 'index': duplicate index");
  expect_error(lines[1] + "\n", path + ":1: key 'pitch_batch': missing");
  expect_error("", path + ":1: empty file");
  expect_error(with_key(0, "seed", "one") + "\n", path + ":1: key 'seed'");
  expect_error(with_key(0, "shard", "4/3") + "\n", path + ":1: key 'shard'");
  expect_error(lines[0] + "\n[1, 2]\n", path + ":2: not a JSON object");
  // Decision times: two sides, and the histogram must add up to the count.
  const nlohmann::json side = {{"n", 3}, {"sum", 1.5}, {"max", 0.9}, {"hist", {{"40", 2}, {"41", 1}}}};
  expect_error(lines[0] + "\n" + with_key(1, "decision_ms", nlohmann::json::array({side})) + "\n",
               path + ":2: key 'decision_ms': expected an array of two objects");
  nlohmann::json short_hist = side;
  short_hist["hist"]["41"] = 0;
  expect_error(lines[0] + "\n" + with_key(1, "decision_ms", nlohmann::json::array({side, short_hist})) + "\n",
               path + ":2: key 'decision_ms': hist counts add up to 2, not n");
  nlohmann::json far_bucket = side;
  far_bucket["hist"] = {{"400", 3}};
  expect_error(lines[0] + "\n" + with_key(1, "decision_ms", nlohmann::json::array({side, far_bucket})) + "\n",
               path + ":2: key 'decision_ms': hist bucket '400' out of range");
  try {
    pitch::read_results((dir->path / "none.jsonl").string(), false);
    ADD_FAILURE();
  } catch (const pitch::ResultFileError& e) {
    EXPECT_NE(std::string(e.what()).find("none.jsonl: cannot open"), std::string::npos) << e.what();
  }
}

// A planning team's decision times go into its rows and come back from the file exactly; the
// summary merges them per team.
TEST(BatchRun, DecisionTimesOfAPlanningTeamRoundTrip) {
  TempDir dir("pitch_batch_decisions");
  const fs::path out = dir.path / "r.jsonl";
  pitch::BatchConfig c = short_run(out, 2, 1);
  c.run.team_a = "maxq";
  c.run.team_b = "rules";
  pitch::run_batch(c);
  const pitch::ResultsFile file = pitch::read_results(out.string(), false);
  ASSERT_EQ(file.rows.size(), 2u);
  for (const pitch::MatchRow& r : file.rows) {
    const std::size_t maxq_side = r.a_left ? 0 : 1;
    EXPECT_GT(r.decisions[maxq_side].count, 100);
    EXPECT_EQ(r.decisions[1 - maxq_side].count, 0);  // the rules team plans nothing
    EXPECT_EQ(pitch::row_line(pitch::read_results(out.string(), false).rows[0]), pitch::row_line(file.rows[0]));
  }
  const pitch::BatchSummary s = pitch::summarize(file.run, file.rows);
  EXPECT_EQ(s.means[0].decisions.count, file.rows[0].decisions[0].count + file.rows[1].decisions[1].count);
  EXPECT_NE(pitch::format_summary(s).find("decision CPU of team A"), std::string::npos);
  EXPECT_EQ(pitch::format_summary(s).find("decision CPU of team B"), std::string::npos);
}

}  // namespace
