// The other players as one player believes them to be: where each was last seen, how long
// ago, and what the see said of its velocity and body (spec §8.3, §8.5). Sightings without a
// uniform number are matched to the track of their team (or, for a close (P) entry, of either
// team) whose prediction lies nearest within what the player could have run since.
#pragma once
#include <array>

#include "agents/world_model/ball_belief.hpp"
#include "agents/world_model/self_localization.hpp"
#include "sim/percept.hpp"
#include "sim/world.hpp"

namespace agents::world_model {

struct PlayerBelief {
  bool seen = false;           ///< seen at least once
  int age = kNeverSeen;        ///< cycles since last seen (0: this cycle)
  sim::Vec2 pos, vel;          ///< global frame; vel from the change terms (else 0)
  double body = 0.0;           ///< global body angle (rad), valid when body_known
  bool body_known = false;
  int body_age = kNeverSeen;
  bool goalie = false;         ///< seen with "goalie"
  char action = 0;             ///< 'k' kicked, 't' tackling: as of the last sighting
};

/// The eleven players of one side, index unum-1.
using TeamBelief = std::array<PlayerBelief, sim::kTeamSize>;

/// One cycle without a sighting: ages grow, the last velocity decays into the position.
void predict(PlayerBelief& p, double player_decay);

/// Places and updates `p` from a see entry (seen from `self`, moving at `self_vel`).
/// `quantize_step` is the server's quantize_step.
void observe(PlayerBelief& p, const sim::SeenObject& seen, const Pose& self, sim::Vec2 self_vel, double quantize_step);

/// Where a sighting puts its player (global), for matching.
sim::Vec2 sighted_position(const sim::SeenObject& seen, const Pose& self, double quantize_step);

/// The track a sighting without a uniform number belongs to: among `team`'s unums not yet
/// updated this see (`taken`, index unum-1) and not `skip` (oneself, 0 for none), the
/// nearest prediction within reach of someone running at `speed` since last seen; failing
/// that (and if `allow_stale`), the longest unseen track if unseen for 5 cycles or more
/// (lowest unum on ties); else 0. `distance` (if given) receives the nearest match's distance.
int match_track(const TeamBelief& team, const std::array<bool, sim::kTeamSize>& taken, int skip, sim::Vec2 at,
                double speed, bool allow_stale = true, double* distance = nullptr);

}  // namespace agents::world_model
