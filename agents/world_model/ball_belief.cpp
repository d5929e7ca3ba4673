#include "agents/world_model/ball_belief.hpp"

#include <algorithm>
#include <cmath>

#include "agents/world_model/seen_quantities.hpp"
#include "agents/world_model/sighting_variance.hpp"

namespace agents::world_model {
namespace {

using sim::Vec2;

// The head angle is known to a fraction of a degree: allow that on top of the rounding.
constexpr double kHeadSlackDeg = 0.3;
// Own position jitter between sees, on top of the belief's own error.
constexpr double kPositionSlack = 0.1;
constexpr double kVelocitySlack = 0.02;
// A ball that should have been seen where believed and was not is somewhere else: at least
// this variance per coordinate (m²), about a 5 m spread.
constexpr double kLostPosVariance = 25.0;

// How far `v` lies outside [r.lo, r.hi].
double outside(const Range& r, double v) { return v < r.lo ? r.lo - v : (v > r.hi ? v - r.hi : 0.0); }

}  // namespace

void BallBelief::predict(double ball_decay, double ball_rand, double ball_speed_max) {
  surprised = false;
  var.step(ball_decay, motion_noise_variance(ball_rand, vel.r()), max_velocity_variance(ball_speed_max));
  pos += vel;
  vel *= ball_decay;
  const double noise = ball_rand * vel.r() / std::max(ball_decay, 1e-9);
  vel_error = std::min(vel_error + noise, 3.0);
  pos_error = std::min(pos_error + vel_error, 100.0);
  if (pos_age < kNeverSeen) ++pos_age;
  if (vel_age < kNeverSeen) ++vel_age;
  if (seen_age < kNeverSeen) ++seen_age;
}

void BallBelief::place(Vec2 at) {
  pos = at;
  vel = {0.0, 0.0};
  known = true;
  lost = false;
  pos_age = 0;  // as good as seen
  seen_age = 0;
  seen_pos = at;
  seen_error = 0.0;
  pos_error = 0.0;
  vel_error = 0.0;
  var = MotionVariance{};
  heard = false;
}

void BallBelief::observe(const sim::SeenObject& seen, const Pose& self, Vec2 self_vel, double quantize_step,
                         double ball_decay, double self_pos_var, double self_vel_var) {
  if (!seen.has_dist) return;  // low quality: a direction alone does not place it
  const SightingVariance sv = sighting_variance(seen, quantize_step, self_pos_var, self_vel_var);
  const MotionVariance prior = var;
  const Range dist = seen_distance_range(seen.dist, quantize_step);
  const Range dir{sim::deg2rad(seen.dir - 0.5 - kHeadSlackDeg), sim::deg2rad(seen.dir + 0.5 + kHeadSlackDeg)};

  // Position: the prediction if the see allows it, else the middle of what the see allows.
  const Vec2 rel_pred = pos - self.pos;
  const double r_pred = rel_pred.r();
  const double a_pred = sim::normalize_angle(rel_pred.th() - self.head);
  const double off = std::hypot(outside(dist, r_pred), outside(dir, a_pred) * r_pred);
  const bool keep = known && !lost && off <= pos_error + kPositionSlack;
  surprised = known && !lost && !keep;
  // Kept, the prediction moved into the see's intervals is no worse than either alone (the
  // quantization errors of successive sees of a slow ball repeat: they do not average out).
  const double r = keep ? dist.clamp(r_pred) : dist.mid();
  const double a = keep ? dir.clamp(a_pred) : sim::deg2rad(seen.dir);
  pos = self.pos + Vec2::polar(r, self.head + a);
  pos_error = std::max(dist.half_width(), r * (dir.half_width()));
  const double prior_seen_pos_var = seen_var;
  var.pos = keep ? std::min(prior.pos, sv.pos) : sv.pos;
  var.cov = 0.0;

  if (seen.has_change) {
    // Relative velocity along the sight line (radial) and across it (tangential, +90°).
    const double th = self.head + a;
    const Vec2 e = Vec2::polar(1.0, th);
    const Vec2 n{-e.y, e.x};
    const Range ratio = dist_change_ratio_range(seen.dist_change, seen.dist);
    const Range radial{ratio.lo * r - kVelocitySlack, ratio.hi * r + kVelocitySlack};
    const Range dchg = dir_change_range(seen.dir_change);
    const Range tangential{sim::deg2rad(dchg.lo) * r - kVelocitySlack, sim::deg2rad(dchg.hi) * r + kVelocitySlack};
    const Vec2 rel_vel = vel - self_vel;
    const double vr = rel_vel.dot(e), vt = rel_vel.dot(n);
    const double voff = std::hypot(outside(radial, vr), outside(tangential, vt));
    const bool keep_vel = keep && vel_age < kNeverSeen && voff <= vel_error;
    surprised = surprised || (keep && vel_age < kNeverSeen && !keep_vel);
    const double rr = keep_vel ? radial.clamp(vr) : radial.mid();
    const double tt = keep_vel ? tangential.clamp(vt) : tangential.mid();
    vel = self_vel + e * rr + n * tt;
    vel_error = std::max(radial.half_width(), tangential.half_width());
    var.vel = keep_vel ? std::min(prior.vel, sv.vel) : sv.vel;
    vel_age = 0;
  } else {
    // No change terms (a close (B) entry, or far away): seen last cycle too, the ball moved
    // by its velocity before the decay since (spec §3.4).
    const bool consecutive = known && !lost && seen_age == 1;
    const double diff_error = (pos_error + seen_error) * ball_decay;
    const Vec2 diff_vel = (pos - seen_pos) * ball_decay;
    // No ball moves faster than ball_speed_max (3): a larger step was a jump of the belief.
    if (consecutive && diff_vel.r() <= 3.0 * ball_decay + diff_error && (!keep || diff_error < vel_error)) {
      vel = diff_vel;
      vel_error = diff_error;
      var.vel = (var.pos + prior_seen_pos_var) * ball_decay * ball_decay;
    } else if (!keep) {
      // Moved unexpectedly and nothing tells how fast: assume it rests.
      vel = {0.0, 0.0};
      vel_error = 3.0;
      vel_age = kNeverSeen;
      var.vel = kUnknownVelVariance;
    }
  }
  seen_pos = pos;
  seen_error = pos_error;
  seen_var = var.pos;
  known = true;
  lost = false;
  heard = false;
  pos_age = 0;
  seen_age = 0;
}

void BallBelief::missed(const Pose& self, double view_half_angle, double visible_distance) {
  if (!known || lost) return;
  const Vec2 rel = pos - self.pos;
  const double r = rel.r();
  const double slack = std::max(pos_error, 0.2);
  const bool near = r + slack < visible_distance;
  const double margin = r > slack ? std::asin(std::min(1.0, slack / r)) + sim::deg2rad(1.0) : sim::kPi;
  const bool in_cone = std::fabs(sim::normalize_angle(rel.th() - self.head)) < view_half_angle - margin;
  if (near || in_cone) {
    lost = true;
    var.at_least(kLostPosVariance, kUnknownVelVariance);
  }
}

}  // namespace agents::world_model
