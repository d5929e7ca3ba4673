#include "agents/world_model/player_belief.hpp"

#include <algorithm>
#include <cmath>

#include "agents/world_model/seen_quantities.hpp"
#include "agents/world_model/sighting_variance.hpp"

namespace agents::world_model {

using sim::Vec2;

PlayerMotion player_motion(const sim::PlayerType& type, const sim::ServerParams& sp) {
  PlayerMotion m;
  m.decay = type.player_decay;
  m.accel = std::min(sp.max_dash_power * type.dash_power_rate * type.effort_max, sp.player_accel_max);
  m.speed_max = type.player_speed_max;
  m.rand = sp.player_rand;
  return m;
}

void predict(PlayerBelief& p, double player_decay) {
  if (!p.seen) return;
  p.pos += p.vel;
  p.vel *= player_decay;
  if (p.age < kNeverSeen) ++p.age;
  if (p.body_age < kNeverSeen) ++p.body_age;
  p.action = 0;
}

void predict(PlayerBelief& p, const PlayerMotion& m) {
  if (!p.seen) return;
  // Unseen, it may have dashed any way at up to its top push, on top of the motion noise.
  const double noise = motion_noise_variance(m.rand, p.vel.r()) +
                       max_velocity_variance(m.accel);
  p.var.step(m.decay, noise, max_velocity_variance(m.speed_max));
  predict(p, m.decay);
}

Vec2 sighted_position(const sim::SeenObject& seen, const Pose& self, double quantize_step) {
  const double r = seen_distance_range(seen.dist, quantize_step).mid();
  return self.pos + Vec2::polar(r, self.head + sim::deg2rad(seen.dir));
}

void observe(PlayerBelief& p, const sim::SeenObject& seen, const Pose& self, Vec2 self_vel, double quantize_step,
             double self_pos_var, double self_vel_var, double unknown_vel_var) {
  if (!seen.has_dist) return;
  const SightingVariance sv = sighting_variance(seen, quantize_step, self_pos_var, self_vel_var);
  const double r = seen_distance_range(seen.dist, quantize_step).mid();
  const double th = self.head + sim::deg2rad(seen.dir);
  p.pos = self.pos + Vec2::polar(r, th);
  p.var.pos = sv.pos;
  p.var.cov = 0.0;
  if (seen.has_change) {
    const Vec2 e = Vec2::polar(1.0, th);
    const Vec2 n{-e.y, e.x};
    const double radial = dist_change_ratio_range(seen.dist_change, seen.dist).mid() * r;
    const double tangential = sim::deg2rad(seen.dir_change) * r;
    p.vel = self_vel + e * radial + n * tangential;
    p.var.vel = sv.vel;
  } else {
    p.vel = {0.0, 0.0};
    p.var.vel = unknown_vel_var;
  }
  if (seen.has_body_head) {
    p.body = sim::normalize_angle(self.head + sim::deg2rad(seen.body_dir));
    p.body_known = true;
    p.body_age = 0;
  }
  if (seen.unum > 0) p.goalie = seen.goalie;
  p.action = seen.action;
  p.seen = true;
  p.age = 0;
}

double track_score(const PlayerBelief& p, Vec2 at, double sight_var, bool* fits) {
  // A track never seen, or grown vaguer than the pitch, is a player anywhere.
  const bool located = p.seen && p.var.pos < PlayerBelief::kUnknownPosVariance;
  const double var = (located ? p.var.pos : PlayerBelief::kUnknownPosVariance) + sight_var;
  const double d2 = located ? (p.pos - at).r2() : 0.0;
  if (fits != nullptr) *fits = located && d2 <= kTrackGate * kTrackGate * var;
  return d2 / (2.0 * var) + std::log(var);
}

int match_track(const TeamBelief& team, const std::array<bool, sim::kTeamSize>& taken, int skip, Vec2 at,
                double sight_var, bool allow_new, double* score) {
  int best = 0;
  double best_score = 0.0;
  for (int unum = 1; unum <= sim::kTeamSize; ++unum) {
    const std::size_t i = static_cast<std::size_t>(unum - 1);
    if (unum == skip || taken[i]) continue;
    bool fits = false;
    const double s = track_score(team[i], at, sight_var, &fits);
    // A track it does not fit is taken over only if it has not been seen for a while.
    const PlayerBelief& p = team[i];
    const bool stale = !p.seen || p.age >= kStaleTrackCycles;
    if (!fits && !(allow_new && stale)) continue;
    if (best == 0 || s < best_score) {
      best = unum;
      best_score = s;
    }
  }
  if (score != nullptr) *score = best_score;
  return best;
}

}  // namespace agents::world_model
