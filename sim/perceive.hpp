// The sensors: after each step, what every player receives (spec §8, §10.2). Each player's see
// noise and random see choices draw from its own stream (StreamId::SeeNoiseBase + slot), so
// perception never changes the physics. sense_body is in sim/sense_body.cpp, see in
// sim/see.cpp, hear in sim/hear.cpp, fullstate in sim/fullstate.cpp.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "sim/percept.hpp"
#include "sim/rng.hpp"
#include "sim/simulator.hpp"

namespace sim {

class Perception {
 public:
  /// `seed` is the match seed; stream ids make each player's stream distinct.
  explicit Perception(std::uint64_t seed);

  /// Builds every enabled player's percept for the cycle the simulator has just stepped to.
  /// Call once after each Simulator::step(), before the next commands; it consumes the
  /// simulator's announcements and the says of the cycle just simulated.
  void sense(Simulator& sim);

  /// The percept of player `slot` built by the last sense().
  const Percept& percept(int slot) const { return percepts_[static_cast<std::size_t>(slot)]; }

  /// The random streams, for sim/state_visit.hpp. The percepts are not part of the state
  /// walked: a match state is taken between a step and the sensing of it, when the next
  /// percepts still follow from the rest of the state.
  template <class V, class Self>
  static void visit_state(V& v, Self& p) {
    visit(v, "see_rng", p.see_rng_);
  }

 private:
  std::array<Rng, kNumPlayers> see_rng_;
  /// How many of the referee's substitutions have been delivered (the referee keeps them).
  std::size_t substitutions_delivered_ = 0;
  std::array<Percept, kNumPlayers> percepts_;
  /// Per player, the storage of the last see, reused so that building a see does not allocate.
  std::array<See, kNumPlayers> see_storage_;
};

// The pieces, each in its own file; all read the post-step world.
// (make_see allocates a fresh See; Perception uses make_see_into from sim/see.hpp with reused storage.)
SenseBody make_sense_body(const Simulator& sim, int slot);
/// The see message of `slot` if one is due this cycle (advances the see schedule counter).
std::optional<See> make_see(Simulator& sim, int slot, Rng& see_rng);
FullState make_fullstate(const Simulator& sim, int slot);

}  // namespace sim
