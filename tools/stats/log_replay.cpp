#include "tools/stats/log_replay.hpp"

#include <cstddef>
#include <cstdint>

namespace pitch {
namespace {

using sim::PlayMode;

// The state bits that outlast a step (resetState keeps them); the rest describe one step.
constexpr std::uint32_t kKeptWhileWaiting =
    sim::STAND | sim::GOALIE | sim::DISCARD | sim::YELLOW_CARD | sim::RED_CARD;

bool is_free_kick(PlayMode m) { return m == PlayMode::FreeKick_Left || m == PlayMode::FreeKick_Right; }

// Follows World::ball_holder from one logged step to the next.
class HolderTracker {
 public:
  /// `prev`: the world before the step (its mode is the mode the step started in).
  int next(const sim::World& prev, const sim::World& now) {
    if (sim::is_stoppage_mode(prev.mode) || prev.mode == PlayMode::BeforeKickOff) holder_ = -1;
    if (holder_ >= 0 && (now.at(holder_).state & sim::STAND) == 0) holder_ = -1;  // sent off
    for (std::size_t slot = 0; slot < now.players.size(); ++slot) {
      const sim::Player& a = prev.players[slot];
      const sim::Player& b = now.players[slot];
      const bool kicked = b.count.kick > a.count.kick;
      const bool tackled = b.count.tackle > a.count.tackle && (b.state & sim::TACKLE) != 0 &&
                           (b.state & sim::TACKLE_FAULT) == 0;
      if (kicked || tackled) holder_ = -1;
    }
    for (std::size_t slot = 0; slot < now.players.size(); ++slot) {
      const sim::Player& a = prev.players[slot];
      const sim::Player& b = now.players[slot];
      const bool caught = b.count.catch_ > a.count.catch_ && (b.state & sim::CATCH) != 0 &&
                          (b.state & sim::CATCH_FAULT) == 0;
      if (caught && is_free_kick(now.mode)) holder_ = static_cast<int>(slot);
    }
    return holder_;
  }

 private:
  int holder_ = -1;
};

sim::World world_of(const sim::RcgFrame& frame, const sim::Params& params) {
  sim::World w = sim::world_from_frame(frame, params);
  for (sim::Player& p : w.players) {
    p.enabled = (p.state & sim::STAND) != 0;
    p.yellow_cards = (p.state & sim::YELLOW_CARD) != 0 ? 1 : 0;
  }
  return w;
}

}  // namespace

void replay_log(const sim::RcgLog& log, const sim::Params& params,
                const std::function<void(const sim::World&)>& observe) {
  HolderTracker holder;
  sim::World prev;  // before the first step: before_kick_off, nothing counted yet
  bool first = true;
  for (const sim::RcgFrame& frame : log.frames) {
    sim::World now = world_of(frame, params);
    if (!first && frame.time > prev.time + 1) {
      // Steps ending in before_kick_off were left out: one such world stands for them.
      sim::World wait = prev;
      wait.mode = PlayMode::BeforeKickOff;
      wait.time = frame.time - 1;
      wait.ball_holder = -1;
      for (sim::Player& p : wait.players) p.state &= kKeptWhileWaiting;
      holder.next(prev, wait);
      observe(wait);
      prev = wait;
    }
    now.ball_holder = holder.next(prev, now);
    observe(now);
    prev = std::move(now);
    first = false;
  }
}

}  // namespace pitch
