// The other players as one player believes them to be: where each was last seen, how long
// ago, and what the see said of its velocity and body (spec §8.3, §8.5), with the variance of
// position and velocity: set by the quantization of the see that placed it
// (sighting_variance.hpp), grown while unseen by what the player could have done (a dash at
// its type's top acceleration, up to its top speed) and the rcss motion noise. Sightings
// without a uniform number are matched to the track of their team (or, for a close (P) entry,
// of either team) whose prediction they fit best given its variance.
#pragma once
#include <array>

#include "agents/world_model/ball_belief.hpp"
#include "agents/world_model/motion_variance.hpp"
#include "agents/world_model/self_localization.hpp"
#include "sim/params.hpp"
#include "sim/percept.hpp"
#include "sim/player_type.hpp"
#include "sim/world.hpp"

namespace agents::world_model {

struct PlayerBelief {
  bool seen = false;           ///< seen (or heard of) at least once
  int age = kNeverSeen;        ///< cycles since last seen (0: this cycle) or placed by a teammate's message
  sim::Vec2 pos, vel;          ///< global frame; vel from the change terms (else 0)
  double body = 0.0;           ///< global body angle (rad), valid when body_known
  bool body_known = false;
  int body_age = kNeverSeen;
  bool goalie = false;         ///< seen with "goalie"
  char action = 0;             ///< 'k' kicked, 't' tackling: as of the last sighting
  /// Variances per coordinate of position and velocity (m², (m/cycle)²), and their covariance.
  MotionVariance var{kUnknownPosVariance, 0.0, 0.0};

  /// Variance of each coordinate of a player never located (m²): anywhere on the pitch.
  static constexpr double kUnknownPosVariance = 1e4;

  double pos_sigma() const { return var.pos_sigma(); }
  double vel_sigma() const { return var.vel_sigma(); }
};

/// The eleven players of one side, index unum-1.
using TeamBelief = std::array<PlayerBelief, sim::kTeamSize>;

/// What an unseen player of some type may do in one cycle.
struct PlayerMotion {
  double decay = 0.4;        ///< player_decay
  double accel = 0.6;        ///< the largest push of one dash (m/cycle²)
  double speed_max = 1.05;   ///< player_speed_max
  double rand = 0.1;         ///< player_rand
};

/// The motion of a player of `type` under `sp`.
PlayerMotion player_motion(const sim::PlayerType& type, const sim::ServerParams& sp);

/// One cycle without a sighting: ages grow, the last velocity decays into the position.
void predict(PlayerBelief& p, double player_decay);
/// The same, the variances growing by what a player moving as `m` could do unseen.
void predict(PlayerBelief& p, const PlayerMotion& m);

/// Places and updates `p` from a see entry (seen from `self`, moving at `self_vel`, with own
/// position and velocity variances `self_pos_var`, `self_vel_var`). `quantize_step` is the
/// server's quantize_step. Without change terms the velocity is taken as 0 with variance
/// `unknown_vel_var`.
void observe(PlayerBelief& p, const sim::SeenObject& seen, const Pose& self, sim::Vec2 self_vel, double quantize_step,
             double self_pos_var = 0.0, double self_vel_var = 0.0, double unknown_vel_var = 0.0);

/// Where a sighting puts its player (global), for matching.
sim::Vec2 sighted_position(const sim::SeenObject& seen, const Pose& self, double quantize_step);

/// The track a sighting without a uniform number belongs to, among `team`'s unums not yet
/// updated this see (`taken`, index unum-1) and not `skip` (oneself, 0 for none). Each track
/// is scored by how likely it is to be seen at `at` (a sighting with variance `sight_var` per
/// coordinate): d²/(2S) + ln S with S the track's position variance plus the sighting's, the
/// lowest score best (lowest unum on ties). A track fits when d² ≤ kTrackGate²·S. Without
/// `allow_new`, the best fitting track that has been seen, or 0; with it, the best of the
/// fitting tracks and those unseen for kStaleTrackCycles or more, where a track never seen (or
/// unseen long enough to be anywhere) scores as a player anywhere on the pitch: a sighting far
/// from every fresh track starts or takes over one of those, and is left out only when every
/// free track is fresh and none fits. `score` (if given) receives the chosen track's score.
int match_track(const TeamBelief& team, const std::array<bool, sim::kTeamSize>& taken, int skip, sim::Vec2 at,
                double sight_var, bool allow_new, double* score = nullptr);

/// match_track's score of one track for a sighting at `at` with variance `sight_var`, and
/// whether the sighting fits it (never, for a track that could be anywhere).
double track_score(const PlayerBelief& p, sim::Vec2 at, double sight_var, bool* fits = nullptr);

/// How many standard deviations off a sighting may be and still fit a track.
inline constexpr double kTrackGate = 3.5;
/// A track unseen this many cycles may be taken over by a sighting that does not fit it.
inline constexpr int kStaleTrackCycles = 5;

}  // namespace agents::world_model
