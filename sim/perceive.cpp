// The Perception driver: after each step, every enabled player's percept in the order a v19
// client receives it (spec §10.2): referee messages, sense_body, fullstate, hear, see. The
// percept buffers are reused from cycle to cycle, so a cycle without announcements or says
// allocates nothing here.
#include "sim/perceive.hpp"

#include "sim/fullstate.hpp"
#include "sim/hear.hpp"
#include "sim/referee/referee.hpp"
#include "sim/see.hpp"

#include <span>

namespace sim {

Perception::Perception(std::uint64_t seed) {
  for (int slot = 0; slot < kNumPlayers; ++slot)
    see_rng_[static_cast<std::size_t>(slot)] = Rng(seed, StreamId::SeeNoiseBase, slot);
}

void Perception::sense(Simulator& sim) {
  // Drained once; every player gets its own copy.
  const std::vector<RefereeMessage> announcements = sim.take_announcements();
  // The range test of hear measures at the time of the says, before the step moved anyone.
  const std::array<Vec2, kNumPlayers>& say_pos = sim.say_positions();
  // The substitutions made since the last sense, told to every player (teammates learn the type).
  std::span<const referee::Substitution> subs;
  if (const Referee* ref = sim.referee()) {
    const std::vector<referee::Substitution>& all = ref->substitutions();
    if (substitutions_delivered_ > all.size()) substitutions_delivered_ = 0;  // taken by someone else
    subs = std::span<const referee::Substitution>(all).subspan(substitutions_delivered_);
    substitutions_delivered_ = all.size();
  }

  for (int slot = 0; slot < kNumPlayers; ++slot) {
    Percept& p = percepts_[static_cast<std::size_t>(slot)];
    Rng& rng = see_rng_[static_cast<std::size_t>(slot)];
    p.player_types.clear();
    p.referee.clear();
    p.hears.clear();
    // Take back the last see's storage, so this cycle's see reuses its capacity.
    See& storage = see_storage_[static_cast<std::size_t>(slot)];
    if (p.see) {
      std::swap(storage, *p.see);
      p.see.reset();
    }
    const Player& player = sim.world().at(slot);
    if (!player.enabled) {
      p.fullstate.reset();
      p.sense_body = SenseBody{};
      continue;
    }
    if (player.version >= 7) {
      for (const referee::Substitution& s : subs) {
        const Player& changed = sim.world().at(s.slot);
        p.player_types.push_back({changed.unum, changed.side == player.side ? s.type : -1});
      }
    }
    append_referee_hears(announcements, p.referee);
    p.sense_body = make_sense_body(sim, slot);
    if (fullstate_on(sim.sp(), player.side)) {
      if (!p.fullstate) p.fullstate.emplace();
      fill_fullstate(sim, slot, *p.fullstate);
    } else {
      p.fullstate.reset();
    }
    make_hears(sim, slot, say_pos, Ear{player.ear_complete, player.ear_partial}, rng, p.hears);
    if (make_see_into(sim, slot, rng, storage)) {
      p.see.emplace();
      std::swap(*p.see, storage);
    }
  }
}

}  // namespace sim
