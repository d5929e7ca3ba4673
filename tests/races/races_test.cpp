// tools/races: the planner's race (agents/maxq/race.hpp) against passes raced on the
// simulator — passes predicted at p are received at p ± 0.05 in every bin of predicted
// probability that holds 2,000 passes (issue 12) — and the fit and tables behind `pitch races`.
#include "tools/races/races.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "agents/maxq/race.hpp"

namespace {

using agents::maxq::kRaceHighLead;
using agents::maxq::kRaceLowLead;
using agents::maxq::kSureLead;
using agents::maxq::race_probability;
using pitch::AdvantageRow;
using pitch::PassEnd;
using pitch::SimulatedPass;

/// Passes of the calibration test and its seed (not the fit's: `pitch races --seed 1`).
constexpr int kPasses = 14'000;
constexpr std::uint64_t kSeed = 7;
constexpr int kBinPasses = 2'000;
constexpr double kTolerance = 0.05;

TEST(Races, PassesPredictedAtPAreReceivedAtP) {
  pitch::RaceOptions options;
  options.passes = kPasses;
  options.seed = kSeed;
  const auto start = std::chrono::steady_clock::now();
  const pitch::RaceData data = pitch::simulate_passes(options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(static_cast<int>(data.passes.size()), kPasses);
  std::printf("%d passes raced in %.1f s\n", kPasses, seconds);
  // Every record's probability is the race's of its advantage (the domain's pass model).
  int advantages_seen = 0;
  for (int a = -6; a <= 8; ++a) {
    int n = 0;
    for (const SimulatedPass& p : data.passes) n += p.advantage == a ? 1 : 0;
    advantages_seen += n >= 20 ? 1 : 0;
  }
  EXPECT_EQ(advantages_seen, 15) << "every advantage from -6 to +8 occurs";
  for (const SimulatedPass& p : data.passes) ASSERT_DOUBLE_EQ(p.p, race_probability(p.advantage));
  int full = 0;
  for (const pitch::ProbabilityBin& b : pitch::by_probability(data.passes, 10)) {
    if (b.passes == 0) continue;
    std::printf("p in [%.1f, %.1f): %5d passes, predicted %.3f, received %.3f\n", b.lo, b.hi, b.passes, b.predicted,
                b.observed());
    if (b.passes < kBinPasses) continue;
    ++full;
    EXPECT_NEAR(b.observed(), b.predicted, kTolerance) << "bin [" << b.lo << ", " << b.hi << ")";
  }
  EXPECT_GE(full, 3) << "bins of at least " << kBinPasses << " passes";
}

TEST(Races, TheSameOptionsRaceTheSamePasses) {
  pitch::RaceOptions options;
  options.passes = 60;
  options.seed = 3;
  const pitch::RaceData a = pitch::simulate_passes(options), b = pitch::simulate_passes(options);
  ASSERT_EQ(a.passes.size(), b.passes.size());
  for (std::size_t i = 0; i < a.passes.size(); ++i) {
    EXPECT_EQ(a.passes[i].advantage, b.passes[i].advantage);
    EXPECT_EQ(a.passes[i].end, b.passes[i].end);
    EXPECT_EQ(a.passes[i].cycles, b.passes[i].cycles);
  }
  EXPECT_EQ(a.refused, b.refused);
  options.seed = 4;
  const pitch::RaceData c = pitch::simulate_passes(options);
  int same = 0;
  for (std::size_t i = 0; i < a.passes.size(); ++i)
    same += a.passes[i].advantage == c.passes[i].advantage && a.passes[i].cycles == c.passes[i].cycles ? 1 : 0;
  EXPECT_LT(same, 30) << "another seed, other passes";
}

TEST(Races, TheFitFindsTheLogisticOfItsData) {
  // Rows received exactly at a known logistic in race_lead(advantage), with the clamp's
  // ends and rows outside the clamp: the fit returns its constants.
  const double bias = -0.3, slope = 1.2;
  std::vector<AdvantageRow> rows;
  for (int a = -kSureLead; a <= kSureLead; ++a) {
    const int n = 1'000'000;
    const double z = bias + slope * std::clamp(a, kRaceLowLead, kRaceHighLead);
    const double p = std::abs(a) >= kSureLead ? 0.5 : 1.0 / (1.0 + std::exp(-z));  // the ends do not count
    rows.push_back({a, n, static_cast<int>(std::lround(p * n))});
  }
  const pitch::RaceFit fit = pitch::fit_race(rows);
  EXPECT_NEAR(fit.bias, bias, 1e-4);
  EXPECT_NEAR(fit.slope, slope, 1e-4);
  EXPECT_EQ(fit.passes, 23'000'000);
  EXPECT_NEAR(fit.probability(-7), 1.0 / (1.0 + std::exp(-(bias + slope * kRaceLowLead))), 1e-4);
}

TEST(Races, TablesCountByAdvantageAndByPrediction) {
  std::vector<SimulatedPass> passes;
  auto add = [&](int advantage, PassEnd end) {
    SimulatedPass p;
    p.advantage = advantage;
    p.p = race_probability(advantage);
    p.end = end;
    passes.push_back(p);
  };
  add(0, PassEnd::Received);
  add(0, PassEnd::Taken);
  add(0, PassEnd::Tie);
  add(kSureLead, PassEnd::Received);
  add(-3, PassEnd::Out);
  const auto rows = pitch::by_advantage(passes);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(2 * kSureLead + 1));
  const AdvantageRow& tie = rows[static_cast<std::size_t>(kSureLead)];
  EXPECT_EQ(tie.advantage, 0);
  EXPECT_EQ(tie.passes, 3);
  EXPECT_EQ(tie.received, 1);
  EXPECT_EQ(rows.back().passes, 1);
  EXPECT_EQ(rows.back().received, 1);
  const auto bins = pitch::by_probability(passes, 10);
  EXPECT_EQ(bins[9].passes, 1);  // p = 1 in the last bin
  const int tie_bin = static_cast<int>(race_probability(0) * 10);
  EXPECT_EQ(bins[static_cast<std::size_t>(tie_bin)].passes, 3);
  EXPECT_NEAR(bins[static_cast<std::size_t>(tie_bin)].observed(), 1.0 / 3.0, 1e-12);
  const std::string csv = pitch::races_csv(passes);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.rfind("-3,", std::string::npos) == std::string::npos, false);
  EXPECT_NE(csv.find("\n-3,0.", 0), std::string::npos);
}

}  // namespace
