// What a coach asks of a match beyond the batch row's counts, read from the same sequence
// of worlds as MatchStatsCollector (a live match or a replayed log):
//  - goals by half: each rise of World::score, in the half its game time falls in: normal
//    half k (1-based) holds times in ((k-1)·H, k·H] for H = half_time in cycles; times after
//    the last normal half are extra time (all extra halves together). Shoot-out goals are not counted.
//  - ball thirds: steps that end in play_on, by the ball's x: the left third x < -17.5 m
//    (a third of the 105 m pitch), the right third x > 17.5 m, the middle third between
//    (both lines included). Which is a team's attacking third depends on its side.
//  - kick-offs: entries into kick_off_l / kick_off_r, for the team kicking off; the
//    kick-off of a half that starts in the mode the last half ended in is an entry too (the
//    before_kick_off wait stands between them).
#pragma once
#include <array>
#include <vector>

#include "sim/params.hpp"
#include "sim/world.hpp"

namespace pitch {

/// The counts, [left, right] per team unless said otherwise.
struct MatchExtras {
  std::vector<std::array<int, 2>> goals_by_half;  ///< nr_normal_halfs entries, then extra time
  std::array<long, 3> ball_third_cycles{0, 0, 0}; ///< play_on steps with the ball in the left, middle, right third
  std::array<int, 2> kick_offs{0, 0};
  friend bool operator==(const MatchExtras&, const MatchExtras&) = default;
};

/// The half a game time belongs to: 0-based normal half, or `nr_normal_halfs` for extra time.
/// Time 0 (before the first kick-off) counts in the first half.
int half_of_time(int time, int half_time_cycles, int nr_normal_halfs);

class MatchExtrasCollector {
 public:
  /// Takes half_time (in cycles) and nr_normal_halfs from the parameters.
  explicit MatchExtrasCollector(const sim::ServerParams& sp);

  /// Reads the world after one step (the first call compares with before_kick_off, 0-0).
  void observe(const sim::World& world);

  const MatchExtras& extras() const { return extras_; }

 private:
  int half_time_cycles_;
  int normal_halves_;
  MatchExtras extras_;
  sim::PlayMode prev_mode_ = sim::PlayMode::BeforeKickOff;
  std::array<int, 2> prev_score_{0, 0};
};

}  // namespace pitch
