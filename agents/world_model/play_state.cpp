#include "agents/world_model/play_state.hpp"

#include <charconv>

#include "sim/field.hpp"

namespace agents::world_model {
namespace {

// "l" or "r" as a side; Neutral otherwise.
sim::Side side_of(std::string_view s) {
  if (s == "l") return sim::Side::Left;
  if (s == "r") return sim::Side::Right;
  return sim::Side::Neutral;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

RefereeEvent PlayState::hear(std::string_view message) {
  if (starts_with(message, "goalie_catch_ball_")) {
    holder = side_of(message.substr(18));
    return holder == sim::Side::Neutral ? RefereeEvent::None : RefereeEvent::GoalieCatch;
  }
  if (starts_with(message, "penalty_onfield_")) {
    const sim::Side s = side_of(message.substr(16));
    if (s == sim::Side::Neutral) return RefereeEvent::None;
    // The shoot-out ball lies at (-pen_side·42.5, 0): penalty_onfield_l uses the left goal.
    shootout_goal_x = s == sim::Side::Left ? -sim::field::kPitchHalfLength : sim::field::kPitchHalfLength;
    return RefereeEvent::Onfield;
  }
  if (starts_with(message, "goal_") && message.size() > 7 && message[6] == '_') {
    // goal_X_N: side X scored its N-th goal; the mode is goal_X (AfterGoal).
    const sim::Side s = side_of(message.substr(5, 1));
    int n = 0;
    const std::string_view num = message.substr(7);
    const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), n);
    if (s == sim::Side::Neutral || ec != std::errc() || end != num.data() + num.size()) return RefereeEvent::None;
    (s == sim::Side::Left ? score_left : score_right) = n;
    mode = sim::sided(sim::PlayMode::AfterGoal_Left, s);
    holder = sim::Side::Neutral;
    return RefereeEvent::Mode;
  }
  const auto m = sim::playmode_from_name(message);
  if (!m) return RefereeEvent::None;
  mode = *m;
  // The hold lasts through the catcher's free kick only (spec §7.8).
  const bool holders_free_kick = holder != sim::Side::Neutral && mode == sim::sided(sim::PlayMode::FreeKick_Left, holder);
  if (!holders_free_kick) holder = sim::Side::Neutral;
  return RefereeEvent::Mode;
}

}  // namespace agents::world_model
