#include "tools/taxi/taxi_table.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/value_iteration.hpp"

namespace {

namespace fs = std::filesystem;
using pitch::TaxiPlanner;
using pitch::TaxiTableConfig;
using planner::taxi::Taxi;

TaxiTableConfig small(std::vector<TaxiPlanner> planners, int episodes = 30, std::uint64_t seed = 3) {
  TaxiTableConfig c;
  c.planners = std::move(planners);
  c.episodes = episodes;
  c.seed = seed;
  return c;
}

TEST(TaxiTable, RowFiguresAreTheStatisticsOfTheEpisodes) {
  const auto t = pitch::run_taxi_table(small({TaxiPlanner::kMaxqOp, TaxiPlanner::kOptimal}));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.max_steps, 128);
  EXPECT_NEAR(t.optimal_value, 3.9546, 5e-5);
  for (const auto& r : t.rows) {
    ASSERT_EQ(r.returns.size(), 30u);
    double sum = 0.0, sq = 0.0;
    std::int64_t steps = 0;
    for (std::size_t i = 0; i < r.returns.size(); ++i) {
      sum += r.returns[i];
      steps += r.steps[i];
    }
    const double mean = sum / 30.0;
    for (double x : r.returns) sq += (x - mean) * (x - mean);
    EXPECT_DOUBLE_EQ(r.reward_mean, mean);
    EXPECT_NEAR(r.reward_ci95, 1.96 * std::sqrt(sq / 30.0) / std::sqrt(30.0), 1e-12);
    EXPECT_EQ(r.decisions, steps);
    EXPECT_EQ(r.delivered, 30);  // both play optimally (taxi_test / maxq_op_test check it decision by decision)
    EXPECT_GT(r.ms_per_episode_mean, 0.0);
    EXPECT_GE(r.first_decision_ms, 0.0);
    // A delivered episode of n steps returns 20 − (n − 1) at best (one Putdown, every other step −1).
    for (std::size_t i = 0; i < r.returns.size(); ++i) EXPECT_LE(r.returns[i], 20.0 - (r.steps[i] - 1));
  }
  EXPECT_EQ(t.rows[0].planner, "maxq-op");
  EXPECT_EQ(t.rows[1].planner, "optimal");
  EXPECT_DOUBLE_EQ(t.rows[1].evaluations_per_decision, 1.0);
}

TEST(TaxiTable, EveryPlannerGetsTheSameSeededStarts) {
  const Taxi taxi;
  const auto t = pitch::run_taxi_table(small({TaxiPlanner::kOptimal}, 40, 9));
  EXPECT_EQ(t.starts, pitch::taxi_start_states(taxi, 9, 40));
  EXPECT_NE(t.starts, pitch::taxi_start_states(taxi, 10, 40));
  // The same run twice: the same returns (all streams seeded).
  const auto again = pitch::run_taxi_table(small({TaxiPlanner::kOptimal}, 40, 9));
  EXPECT_EQ(t.rows[0].returns, again.rows[0].returns);
  // Two optimal planners that break ties the same way see the same environment draws.
  const auto both = pitch::run_taxi_table(small({TaxiPlanner::kOptimal, TaxiPlanner::kLrtdp}, 40, 9));
  EXPECT_EQ(both.rows[0].returns, both.rows[1].returns);
}

TEST(TaxiTable, TheReferenceWallsTakeTheirOptimumAndCap) {
  auto c = small({TaxiPlanner::kOptimal}, 5);
  c.walls = planner::taxi::TaxiWalls::Reference2015;
  const auto t = pitch::run_taxi_table(c);
  EXPECT_EQ(t.max_steps, 1024);
  EXPECT_NEAR(t.optimal_value, 3.9275, 5e-5);
}

TEST(TaxiTable, PerEpisodeCachesCostMoreEvaluations) {
  auto c = small({TaxiPlanner::kMaxqOp}, 20);
  const auto persistent = pitch::run_taxi_table(c);
  c.persistent = false;
  const auto fresh = pitch::run_taxi_table(c);
  EXPECT_GT(fresh.rows[0].evaluations_per_decision, 3.0 * persistent.rows[0].evaluations_per_decision);
  EXPECT_EQ(fresh.rows[0].delivered, 20);
}

TEST(TaxiTable, JsonHasOneObjectPerPlanner) {
  const auto t = pitch::run_taxi_table(small({TaxiPlanner::kLrtdp, TaxiPlanner::kOptimal}, 10));
  const auto j = pitch::taxi_table_json(t);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  for (const char* key : {"reward_mean", "reward_ci95", "ms_per_decision_mean", "ms_per_decision_sd",
                          "ms_per_episode_mean", "first_decision_ms", "cpu_ms_per_decision_mean", "optimal_value"})
    EXPECT_TRUE(j[0][key].is_number()) << key;
  EXPECT_EQ(j[0]["planner"], "lrtdp");
  EXPECT_EQ(j[1]["planner"], "optimal");
  EXPECT_EQ(j[1]["episodes"], 10);
  EXPECT_EQ(j[1]["cache"], "persistent");
  EXPECT_EQ(j[1]["walls"], "standard");
}

TEST(TaxiTable, TheTextSaysWhatTheIntervalIs) {
  const auto text = pitch::format_taxi_table(pitch::run_taxi_table(small({TaxiPlanner::kOptimal}, 5)));
  EXPECT_NE(text.find("95% CI (1.96·SE"), std::string::npos) << text;
  EXPECT_NE(text.find("upper bound"), std::string::npos);
  EXPECT_NE(text.find("3.9546"), std::string::npos);
}

TEST(TaxiTable, BadConfigsThrow) {
  EXPECT_THROW(pitch::run_taxi_table(small({TaxiPlanner::kOptimal}, 0)), std::invalid_argument);
  EXPECT_THROW(pitch::run_taxi_table(small({}, 5)), std::invalid_argument);
  EXPECT_THROW(pitch::parse_taxi_planner("mcts"), std::invalid_argument);
  EXPECT_EQ(pitch::parse_taxi_planner("best-first"), TaxiPlanner::kBestFirst);
}

// --- through the binary -------------------------------------------------------------------

fs::path pitch_binary() {
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
}

int run_pitch(const std::string& args, std::string& output) {
  const fs::path out = fs::temp_directory_path() / ("taxi_table_test_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = pitch_binary().string() + " " + args + " >" + out.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  output = ss.str();
  fs::remove(out);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(TaxiCommand, BadArgumentsExitTwoWithAMessage) {
  ASSERT_TRUE(fs::exists(pitch_binary())) << pitch_binary();
  std::string out;
  EXPECT_EQ(run_pitch("taxi --episodes 0", out), 2);
  EXPECT_NE(out.find("--episodes"), std::string::npos) << out;
  EXPECT_EQ(run_pitch("taxi --planner mcts", out), 2);
  EXPECT_NE(out.find("--planner"), std::string::npos) << out;
  EXPECT_EQ(run_pitch("taxi --walls dietterich", out), 2);
  EXPECT_NE(out.find("--walls"), std::string::npos) << out;
  EXPECT_EQ(run_pitch("taxi --cache sometimes", out), 2);
  EXPECT_EQ(run_pitch("taxi --episodes many", out), 2);
}

TEST(TaxiCommand, PrintsJson) {
  std::string out;
  ASSERT_EQ(run_pitch("taxi --planner optimal --episodes 5 --seed 2 --json", out), 0) << out;
  const auto j = nlohmann::json::parse(out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["planner"], "optimal");
  EXPECT_EQ(j[0]["episodes"], 5);
  EXPECT_EQ(j[0]["seed"], 2);
  ASSERT_EQ(run_pitch("taxi --planner optimal --episodes 5 --walls reference2015 --cache per-episode", out), 0);
  EXPECT_NE(out.find("reference2015 walls (cap 1024 steps)"), std::string::npos) << out;
  EXPECT_NE(out.find("per-episode"), std::string::npos) << out;
}

}  // namespace
