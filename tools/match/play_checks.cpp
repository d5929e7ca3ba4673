#include "tools/match/play_checks.hpp"

#include <algorithm>

namespace pitch {
namespace {

using sim::PlayMode;
using sim::Side;

bool is_set_play(PlayMode m) {
  switch (m) {
    case PlayMode::KickOff_Left: case PlayMode::KickOff_Right: case PlayMode::KickIn_Left:
    case PlayMode::KickIn_Right: case PlayMode::CornerKick_Left: case PlayMode::CornerKick_Right:
    case PlayMode::GoalKick_Left: case PlayMode::GoalKick_Right: case PlayMode::FreeKick_Left:
    case PlayMode::FreeKick_Right: case PlayMode::IndFreeKick_Left: case PlayMode::IndFreeKick_Right:
      return true;
    default:
      return false;
  }
}

// Adds one to `counts` for the side of `m` when it is `left_variant` or its right one.
void count_family(PlayMode m, PlayMode left_variant, std::array<int, 2>& counts) {
  if (m == left_variant) ++counts[0];
  if (m == sim::sided(left_variant, Side::Right)) ++counts[1];
}

}  // namespace

void PlayChecksCollector::observe(const sim::World& world) {
  const PlayMode m = world.mode;
  if (m != prev_mode_) {
    if (m == PlayMode::Drop_Ball && is_set_play(prev_mode_)) ++checks_.set_play_timeouts;
    count_family(m, PlayMode::Back_Pass_Left, checks_.back_pass_catches);
    count_family(m, PlayMode::CatchFault_Left, checks_.catch_faults);
    count_family(m, PlayMode::Free_Kick_Fault_Left, checks_.free_kick_faults);
  }
  prev_mode_ = m;

  if (m == PlayMode::PlayOn && world.ball.vel.r() < kStillSpeed) {
    if (++still_ > kStuckCycles && !counted_) {
      ++checks_.stuck_spells;
      counted_ = true;
    }
  } else {
    still_ = 0;
    counted_ = false;
  }

  std::array<double, 2> sum{0.0, 0.0};
  std::array<int, 2> n{0, 0};
  for (const sim::Player& p : world.players) {
    if (!p.enabled) continue;
    const auto i = static_cast<std::size_t>(sim::side_index(p.side));
    sum[i] += p.stamina;
    ++n[i];
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (n[i] == 0) continue;
    const double mean = sum[i] / n[i];
    checks_.lowest_stamina[i] = seen_ ? std::min(checks_.lowest_stamina[i], mean) : mean;
  }
  seen_ = seen_ || n[0] > 0 || n[1] > 0;
}

}  // namespace pitch
