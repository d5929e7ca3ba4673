// The chaser plays sensible full matches: goals, set plays taken, the match always ends.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "tools/match/match.hpp"

namespace {

using sim::PlayMode;

bool is_set_play(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right: case PlayMode::KickIn_Left:
    case PlayMode::KickIn_Right: case PlayMode::FreeKick_Left: case PlayMode::FreeKick_Right:
    case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right: case PlayMode::GoalKick_Left:
    case PlayMode::GoalKick_Right: case PlayMode::IndFreeKick_Left: case PlayMode::IndFreeKick_Right:
      return true;
    default:
      return false;
  }
}

struct MatchStats {
  pitch::MatchResult result;
  int set_plays = 0;
  int longest_set_play = 0;                  // steps
  std::map<std::string, int> entered;        // mode name -> times entered
};

MatchStats play(std::uint64_t seed) {
  pitch::MatchConfig c;
  c.seed = seed;
  c.read_config_files = false;  // rcss defaults: a full match, extra time and shoot-out on a draw
  c.write_log = false;
  MatchStats s;
  PlayMode last = PlayMode::BeforeKickOff;
  int run = 0;
  s.result = pitch::run_match(c, [&](const sim::Simulator& sim) {
    const PlayMode m = sim.world().mode;
    if (m != last) {
      ++s.entered[std::string(sim::playmode_name(m))];
      if (is_set_play(m)) ++s.set_plays;
      run = 0;
      last = m;
    }
    if (is_set_play(m)) s.longest_set_play = std::max(s.longest_set_play, ++run);
  });
  return s;
}

TEST(ChaserMatch, PlaysSensibleFullMatches) {
  int goals = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const MatchStats s = play(seed);
    const pitch::MatchResult& r = s.result;
    std::string modes;
    for (const auto& [name, n] : s.entered) modes += " " + name + "×" + std::to_string(n);
    SCOPED_TRACE("seed " + std::to_string(seed) + ":" + modes);
    // Played to the end: 6000 cycles, or extra time (and a shoot-out) after a draw.
    EXPECT_GE(r.cycles, 6000);
    EXPECT_TRUE(r.score[0] != r.score[1] || r.penalties || r.cycles == 8000);
    // Set plays are taken: none lasts until the 100-cycle drop-ball timer.
    EXPECT_GT(s.set_plays, 3);
    EXPECT_LT(s.longest_set_play, 100);
    // The taker never touches its own set-play ball again after dashing.
    EXPECT_EQ(s.entered.count("free_kick_fault_l") + s.entered.count("free_kick_fault_r"), 0u);
    // The goalie catches only in its area and never a teammate's pass.
    EXPECT_EQ(s.entered.count("catch_fault_l") + s.entered.count("catch_fault_r"), 0u);
    EXPECT_EQ(s.entered.count("back_pass_l") + s.entered.count("back_pass_r"), 0u);
    goals += r.score[0] + r.score[1];
    std::cout << "seed " << seed << ": " << pitch::format_result_line(r) << " drop balls " << r.drop_balls
              << " longest set play " << s.longest_set_play << "\n   " << modes << "\n";
  }
  EXPECT_GE(goals, 3);
}

}  // namespace
