#include "tools/stats/log_extras.hpp"

#include <algorithm>
#include <cstddef>

#include "sim/field.hpp"

namespace pitch {
namespace {

// The lines between the thirds of the 105 m pitch, at x = ±17.5 m (a third of the length
// is 35 m, half of which lies on each side of the centre).
constexpr double kThirdLine = sim::field::kPitchLength / 6.0;

}  // namespace

int half_of_time(int time, int half_time_cycles, int nr_normal_halfs) {
  if (half_time_cycles <= 0 || nr_normal_halfs <= 0) return std::max(nr_normal_halfs, 0);
  if (time > half_time_cycles * nr_normal_halfs) return nr_normal_halfs;
  if (time <= 0) return 0;
  return (time - 1) / half_time_cycles;
}

MatchExtrasCollector::MatchExtrasCollector(const sim::ServerParams& sp)
    : half_time_cycles_(sp.half_time_cycles()), normal_halves_(std::max(sp.nr_normal_halfs, 0)) {
  extras_.goals_by_half.assign(static_cast<std::size_t>(normal_halves_) + 1, {0, 0});
}

void MatchExtrasCollector::observe(const sim::World& world) {
  const auto half = static_cast<std::size_t>(half_of_time(world.time, half_time_cycles_, normal_halves_));
  for (std::size_t t = 0; t < 2; ++t) {
    if (world.score[t] > prev_score_[t]) extras_.goals_by_half[half][t] += world.score[t] - prev_score_[t];
    prev_score_[t] = world.score[t];
  }
  if (world.mode == sim::PlayMode::PlayOn) {
    const double x = world.ball.pos.x;
    ++extras_.ball_third_cycles[x < -kThirdLine ? 0 : (x > kThirdLine ? 2 : 1)];
  }
  if (world.mode != prev_mode_) {
    if (world.mode == sim::PlayMode::KickOff_Left) ++extras_.kick_offs[0];
    if (world.mode == sim::PlayMode::KickOff_Right) ++extras_.kick_offs[1];
  }
  prev_mode_ = world.mode;
}

}  // namespace pitch
